//! The unit's whole state is in `TireFe` (what fmi2Get/SetFMUstate copy and
//! fmi2SerializeFMUstate writes as postcard bytes): a deserialized copy
//! taken mid-roll continues bit for bit.

mod common;

use common::Harness;
use nalgebra::Vector3;
use tailhook_interfaces::harness::UnitHarness;
use tailhook_tire_fe::TireFe;

fn drive(h: &mut UnitHarness<TireFe>, steps: usize) {
    let dt = 1e-4;
    for _ in 0..steps {
        let t = h.t;
        let z = (0.391 - 2.0 * t).max(0.345);
        let vz = if z > 0.345 { -2.0 } else { 0.0 };
        h.set("axle.r[1]", 60.0 * t);
        h.set("axle.r[3]", z);
        h.set("axle.v[3]", vz);
        h.set_derivatives("axle.r[1]", [60.0, 0.0]);
        h.set_derivatives("axle.r[3]", [vz, 0.0]);
        h.step(dt).unwrap();
    }
}

#[test]
fn serialized_state_continues_bit_for_bit() {
    let mut a = Harness::new();
    a.set_level_axle(0.0, 0.391, Vector3::new(60.0, 0.0, -2.0));
    a.initialize().unwrap();
    let mut a = a.inner;
    // 30 ms: touched down (3 ms), spinning up, sliding and sticking nodes.
    drive(&mut a, 300);
    assert!(a.get("vertical_load") > 1e4 && a.get("spin_rate") > 10.0);
    let bytes = postcard::to_stdvec(a.unit.as_ref().unwrap()).unwrap();
    let mut b = UnitHarness::<TireFe>::new();
    b.values = a.values.clone();
    b.t = a.t;
    b.unit = Some(postcard::from_bytes(&bytes).unwrap());
    drive(&mut a, 50);
    drive(&mut b, 50);
    assert_eq!(a.values.reals, b.values.reals, "outputs after the restored state");
    println!("state: {} bytes", bytes.len());
}

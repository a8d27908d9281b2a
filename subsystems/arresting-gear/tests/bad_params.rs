//! Test 5: bad parameters give errors that name the field.

use tailhook_arresting_gear::{ArrestingGear, ArrestingGearParams};

fn error_of(p: ArrestingGearParams) -> String {
    let e = p.validate().expect_err("must be rejected");
    // The constructor refuses it too, with the same message.
    assert_eq!(ArrestingGear::new(p).expect_err("must be rejected"), e);
    e
}

#[test]
fn defaults_are_valid() {
    ArrestingGearParams::default().validate().unwrap();
}

#[test]
fn reeving_ratio_below_one() {
    let e = error_of(ArrestingGearParams { reeving_ratio: 0, ..Default::default() });
    assert!(e.contains("\"reeving_ratio\"") && e.contains(">= 1"), "{e}");
}

#[test]
fn non_positive_ea() {
    for ea in [0.0, -45e6, f64::NAN] {
        let e = error_of(ArrestingGearParams { cable_ea: ea, ..Default::default() });
        assert!(e.contains("\"cable_ea\"") && e.contains("> 0"), "{e}");
    }
}

#[test]
fn accumulator_smaller_than_the_displaced_volume() {
    let d = ArrestingGearParams::default();
    let displaced = d.ram_area * d.ram_stroke;
    for v in [0.9 * displaced, displaced] {
        let e = error_of(ArrestingGearParams { accumulator_volume: v, ..d });
        assert!(e.contains("\"accumulator_volume\"") && e.contains("ram_area * ram_stroke"), "{e}");
    }
    // Just above is fine.
    ArrestingGearParams { accumulator_volume: 1.01 * displaced, ..d }.validate().unwrap();
}

#[test]
fn non_positive_weight_setting() {
    for m in [0.0, -16500.0] {
        let e = error_of(ArrestingGearParams { weight_setting: m, ..Default::default() });
        assert!(e.contains("\"weight_setting\"") && e.contains("> 0"), "{e}");
    }
}

#[test]
fn impossible_design_names_its_parameter() {
    // A tension cap too low to stop the design aircraft within the runout.
    let e = error_of(ArrestingGearParams { design_tension_cap: 50e3, ..Default::default() });
    assert!(e.contains("\"design_tension_cap\""), "{e}");
    let e = error_of(ArrestingGearParams {
        sheave_damper: tailhook_arresting_gear::damper::SpringDamper {
            mass: 0.0,
            ..tailhook_arresting_gear::damper::SpringDamper::sheave_default()
        },
        ..Default::default()
    });
    assert!(e.contains("\"sheave_damper.mass\""), "{e}");
}

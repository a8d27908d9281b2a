//! Where the aircraft starts: with `x0_reference = 1`, (x0, y0) place the
//! touchdown point, not the CG, so a scenario puts the hook point a
//! distance d before the cable by setting x0 = -d.

use tailhook_interfaces::harness::UnitHarness;
use tailhook_uav::Uav6Dof;

/// The touchdown point chosen as the hook hardpoint, pitched and rolled:
/// the hardpoint output sits at (x0, y0, touchdown_height) exactly (to
/// rounding); with the default reference the CG does instead.
#[test]
fn x0_places_the_touchdown_point_when_asked() {
    let mut h = UnitHarness::<Uav6Dof>::new();
    for (k, x) in [-4.5, 0.0, -0.5].iter().enumerate() {
        h.set(&format!("touchdown_point_body[{}]", k + 1), *x);
    }
    h.set("roll", 0.07);
    h.set("touchdown_height", 0.3);
    h.set("x0", -8.0);
    h.set("y0", 1.0);
    h.set_integer("x0_reference", 1);
    h.set_vec("hook.f", &[0.0; 3]);
    h.initialize().unwrap();
    let r = h.get3("hook.r");
    assert!((r[0] + 8.0).abs() < 1e-12 && (r[1] - 1.0).abs() < 1e-12 && (r[2] - 0.3).abs() < 1e-12, "{r:?}");

    let mut cg = UnitHarness::<Uav6Dof>::new();
    cg.set("x0", -8.0);
    cg.initialize().unwrap();
    assert!((cg.get("cg_position[1]") + 8.0).abs() < 1e-12);

    let mut bad = UnitHarness::<Uav6Dof>::new();
    bad.set_integer("x0_reference", 2);
    assert!(bad.initialize().expect_err("refused").message.contains("\"x0_reference\""));
}

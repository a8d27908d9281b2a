//! Ports identical to `tire-point`'s, and bad parameters refused with the
//! parameter's name.

mod common;

use common::Harness;
use nalgebra::Vector3;
use tailhook_interfaces::export::Description;
use tailhook_interfaces::model_description::Causality;
use tailhook_tire::TirePoint;
use tailhook_tire_fe::TireFe;

/// Every input and output of tire-point exists in tire-fe with the same
/// unit and causality, and so does every parameter except the vertical law
/// , magic-formula and rolling-resistance ones (a mesh has its own
/// load-deflection, slip and hysteresis).
#[test]
fn ports_match_tire_point() {
    let point = Description::<TirePoint>::build().model.variables;
    let fe = Description::<TireFe>::build().model.variables;
    let not_for_a_mesh = [
        "stiffness_model",
        "carcass_stiffness",
        "vertical_stiffness",
        "vertical_damping",
        "B_x",
        "C_x",
        "B_y",
        "C_y",
        "rolling_resistance",
    ];
    for v in &point {
        if v.causality == Causality::Parameter && not_for_a_mesh.contains(&v.name.as_str()) {
            continue;
        }
        let w = fe.iter().find(|w| w.name == v.name).unwrap_or_else(|| panic!("tire-fe lacks {}", v.name));
        assert_eq!(w.causality, v.causality, "{}", v.name);
        assert_eq!(w.unit, v.unit, "{}", v.name);
        assert_eq!(w.base_type, v.base_type, "{}", v.name);
    }
    for extra in ["gas_pressure", "cavity_volume", "contact_pressure", "added_mass", "profile_x[36]", "profile_z[1]"] {
        assert!(fe.iter().any(|w| w.name == extra), "{extra}");
    }
    assert_eq!(<TireFe as tailhook_interfaces::Unit>::INFO.model_identifier, "tire_fe");
}

fn refused(set: impl FnOnce(&mut Harness)) -> String {
    let mut h = Harness::new();
    h.set_level_axle(0.0, 1.0, Vector3::zeros());
    set(&mut h);
    h.initialize().expect_err("must be refused").message
}

#[test]
fn bad_parameters_name_the_parameter() {
    let m = refused(|h| h.set("rim_diameter", 0.8));
    assert!(m.contains("\"rim_diameter\"") && m.contains("below outside_diameter"), "{m}");
    // A rim so large the crown's rubber does not fit the section: the
    // flange tips move up with it, so the data book's bottoming radius is
    // refused first, naming the sheet's row.
    let m = refused(|h| h.set("rim_diameter", 0.6));
    assert!(m.contains("\"loaded_radius_bottoming\"") && m.contains("flange"), "{m}");
    let m = refused(|h| h.set("tread_thickness", 0.08));
    assert!(m.contains("\"rim_diameter\"") && m.contains("section height"), "{m}");
    let m = refused(|h| h.set("rim_width", 0.3));
    assert!(m.contains("\"rim_width\""), "{m}");
    let m = refused(|h| h.set("wheel_inertia", 1.0));
    assert!(m.contains("\"wheel_inertia\"") && m.contains("meshed tire"), "{m}");
    for nu in [0.5, 0.6] {
        let m = refused(|h| h.set("poisson_ratio", nu));
        assert!(m.contains("\"poisson_ratio\"") && m.contains("< 0.5"), "{m}");
    }
    for name in ["circumferential_elements", "across_elements", "thickness_elements"] {
        let m = refused(|h| h.set_integer(name, 0));
        assert!(m.contains(&format!("\"{name}\"")) && m.contains("element count"), "{m}");
    }
    let m = refused(|h| h.set("mooney_rivlin_a", -1.0));
    assert!(m.contains("\"mooney_rivlin_a\""), "{m}");
    let m = refused(|h| h.set("inflation_pressure", f64::NAN));
    assert!(m.contains("\"inflation_pressure\"") && m.contains("finite"), "{m}");
    let m = refused(|h| h.set("gas_polytropic_exponent", 0.5));
    assert!(m.contains("\"gas_polytropic_exponent\""), "{m}");
}

/// Starting with the tread deep in the deck is refused with the numbers a
/// user needs, not left to crush the mesh in the first step.
#[test]
fn initial_penetration_is_refused() {
    let m = refused(|h| h.set_level_axle(0.0, 0.35, Vector3::zeros()));
    assert!(m.contains("into the deck") && m.contains("axle.r[3] = 0.35"), "{m}");
}

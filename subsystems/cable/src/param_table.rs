//! The unit's parameters as FMI variables: one table row per field of
//! [`CableParams`] and of the gear's `ArrestingGearParams` (prefixed
//! `gear.`), in the one parameter mechanism every unit uses
//! ([`ParameterTable`]), so declaring and reading back cannot drift apart.
//! Units, defaults and source tags are the fields' doc comments (params.rs
//! here and in tailhook-arresting-gear).

use crate::params::CableParams;
use tailhook_arresting_gear::ArrestingGearParams;
use tailhook_arresting_gear::damper::SpringDamper;
use tailhook_interfaces::ParameterTable;

/// A field accessor: the place of one value in a parameter struct.
type Access<P, T> = fn(&mut P) -> &mut T;

/// A Real field: name, unit, description, accessor.
type Field<P> = (&'static str, &'static str, &'static str, Access<P, f64>);

/// A named field with its unit.
type Named<P> = (&'static str, &'static str, Access<P, f64>);

macro_rules! field {
    ($name:expr, $unit:expr, $what:expr, $($path:tt)+) => {
        ($name, $unit, $what, (|p: &mut CableParams| &mut p.$($path)+) as fn(&mut CableParams) -> &mut f64)
    };
}

/// Every parameter of the pendant.
pub fn cable_table() -> ParameterTable<CableParams> {
    let mut t = ParameterTable::new();
    for (name, unit, what, field) in cable_fields() {
        t.real(name, unit, what, field);
    }
    t
}

/// Every parameter of the gear, named `gear.<field>` (dampers
/// `gear.sheave_damper.<field>`, `gear.anchor_damper.<field>`), Real ones
/// first, then the counts.
pub fn gear_table() -> ParameterTable<ArrestingGearParams> {
    type G = ArrestingGearParams;
    let mut t = ParameterTable::new();
    let described = |n: &str| format!("arresting gear {n} (tailhook-arresting-gear params)");
    for (name, unit, field) in gear_top_fields() {
        t.real(format!("gear.{name}"), unit, described(name), field);
    }
    for (prefix, outer) in [
        ("sheave_damper", (|p: &mut G| &mut p.sheave_damper) as fn(&mut G) -> &mut SpringDamper),
        ("anchor_damper", (|p: &mut G| &mut p.anchor_damper) as fn(&mut G) -> &mut SpringDamper),
    ] {
        let mut damper = ParameterTable::new();
        for (name, unit, field) in damper_fields() {
            damper.real(name, unit, described(&format!("{prefix}.{name}")), field);
        }
        t.nest(&format!("gear.{prefix}"), damper, outer);
    }
    for (name, field) in gear_integer_fields() {
        t.count(name, "arresting gear integer parameter", field);
    }
    t
}

/// Every Real parameter of the pendant.
fn cable_fields() -> Vec<Field<CableParams>> {
    vec![
        field!("sheave_height", "m", "cable centre height at the deck sheaves", sheave_height),
        field!("element_length", "m", "target element length", element_length),
        field!(
            "coarse_element_length",
            "m",
            "element length outside the fine middle (0: uniform)",
            coarse_element_length
        ),
        field!("fine_half_width", "m", "half-width of the fine middle", fine_half_width),
        field!("axial_stiffness", "N", "pendant axial stiffness EA", axial_stiffness),
        field!("mass_per_length", "kg/m", "pendant mass per metre", mass_per_length),
        field!("diameter", "m", "pendant rope diameter", diameter),
        field!("bending_stiffness", "N.m2", "pendant bending stiffness EI (cable-fe)", bending_stiffness),
        field!("pretension", "N", "pendant tension at rest", pretension),
        field!("breaking_strength", "N", "pendant minimum breaking force (reported)", breaking_strength),
        field!("support_y[1]", "m", "wire rope support 1 station along y", support_y[0]),
        field!("support_y[2]", "m", "wire rope support 2 station along y", support_y[1]),
        field!("support_y[3]", "m", "wire rope support 3 station along y", support_y[2]),
        field!("support_y[4]", "m", "wire rope support 4 station along y", support_y[3]),
        field!("support_height", "m", "cable centre height on an unloaded support", support_height),
        field!("support_stiffness", "N/m", "leaf spring stiffness of one support", support_stiffness),
        field!("support_damping", "N.s/m", "damper of one support", support_damping),
        field!("deck_stiffness", "N/m", "cable-deck penalty stiffness per node", deck.stiffness),
        field!("deck_damping", "1", "cable-deck damping ratio (eq. 4)", deck.damping_ratio),
        field!("deck_friction", "1", "cable-deck friction coefficient", deck.friction),
        field!("hook_stiffness", "N/m", "hook-cable penalty stiffness per element", hook.stiffness),
        field!("hook_damping", "1", "hook-cable damping ratio (eq. 4)", hook.damping_ratio),
        field!("hook_friction", "1", "hook-cable friction coefficient", hook.friction),
        field!(
            "throat_slide_speed",
            "m/s",
            "fastest slide of the caught pendant over the hook (0: no sliding contact)",
            throat_slide_speed
        ),
        field!("tire_stiffness", "N/m", "tire-cable stiffness across the tire width", tire.stiffness),
        field!("tire_damping", "1", "tire-cable damping ratio (eq. 4)", tire.damping_ratio),
        field!("tire_friction", "1", "tire-cable friction coefficient", tire.friction),
        field!("contact_thickness", "m", "contact thickness H_cont of eq. 3", contact_thickness),
        field!("contact_thickness_factor", "1", "stiffening factor eps of eq. 3", contact_thickness_factor),
        field!("axial_damping", "1", "axial damping ratio of an element's own mode", axial_damping),
        field!("mass_damping", "1/s", "mass-proportional damping alpha", mass_damping),
        field!(
            "lead_radiation",
            "1",
            "lead dashpot as a fraction of the purchase cable's wave impedance (0: reflecting terminals)",
            lead_radiation
        ),
        field!("gravity", "m/s2", "gravitational acceleration along -z", gravity),
        field!("settle_time", "s", "settling time onto the supports at initialization", settle_time),
        field!("max_substep", "s", "largest central difference sub-step", max_substep),
        field!("deck_height", "m", "deck surface height", deck_height),
    ]
}

fn damper_fields() -> [Named<SpringDamper>; 7] {
    [
        ("mass", "kg", |d| &mut d.mass),
        ("stroke", "m", |d| &mut d.stroke),
        ("preload", "N", |d| &mut d.preload),
        ("stiffness", "N/m", |d| &mut d.stiffness),
        ("damping", "N.s/m", |d| &mut d.damping),
        ("stop_stiffness", "N/m", |d| &mut d.stop_stiffness),
        ("stop_damping", "N.s/m", |d| &mut d.stop_damping),
    ]
}

/// The gear's own Real fields (not the dampers').
fn gear_top_fields() -> Vec<Named<ArrestingGearParams>> {
    vec![
        ("half_span", "m", |p| &mut p.half_span),
        ("sheave_friction", "1", |p| &mut p.sheave_friction),
        ("sheave_pin_ratio", "1", |p| &mut p.sheave_pin_ratio),
        ("sheave_equivalent_mass", "kg", |p| &mut p.sheave_equivalent_mass),
        ("cable_ea", "N", |p| &mut p.cable_ea),
        ("cable_bedding_strain", "1", |p| &mut p.cable_bedding_strain),
        ("cable_mass_per_length", "kg/m", |p| &mut p.cable_mass_per_length),
        ("cable_breaking_strength", "N", |p| &mut p.cable_breaking_strength),
        ("lead_length", "m", |p| &mut p.lead_length),
        ("block_spacing", "m", |p| &mut p.block_spacing),
        ("ram_area", "m2", |p| &mut p.ram_area),
        ("ram_stroke", "m", |p| &mut p.ram_stroke),
        ("crosshead_mass", "kg", |p| &mut p.crosshead_mass),
        ("ram_stop_stiffness", "N/m", |p| &mut p.ram_stop_stiffness),
        ("ram_stop_damping", "N.s/m", |p| &mut p.ram_stop_damping),
        ("fluid_density", "kg/m3", |p| &mut p.fluid_density),
        ("discharge_coefficient", "1", |p| &mut p.discharge_coefficient),
        ("valve_area_max", "m2", |p| &mut p.valve_area_max),
        ("valve_area_min", "m2", |p| &mut p.valve_area_min),
        ("accumulator_precharge", "Pa", |p| &mut p.accumulator_precharge),
        ("accumulator_volume", "m3", |p| &mut p.accumulator_volume),
        ("polytropic_exponent", "1", |p| &mut p.polytropic_exponent),
        ("atmospheric_pressure", "Pa", |p| &mut p.atmospheric_pressure),
        ("weight_setting", "kg", |p| &mut p.weight_setting),
        ("design_engagement_speed", "m/s", |p| &mut p.design_engagement_speed),
        ("design_runout", "m", |p| &mut p.design_runout),
        ("design_thrust", "N", |p| &mut p.design_thrust),
        ("design_tension_cap", "N", |p| &mut p.design_tension_cap),
    ]
}

/// The gear's integer parameters, named `gear.<field>`.
fn gear_integer_fields() -> Vec<(&'static str, Access<ArrestingGearParams, u32>)> {
    vec![
        ("gear.reeving_ratio", |p| &mut p.reeving_ratio),
        ("gear.lead_sheaves", |p| &mut p.lead_sheaves),
        ("gear.damper_sheave_position", |p| &mut p.damper_sheave_position),
    ]
}

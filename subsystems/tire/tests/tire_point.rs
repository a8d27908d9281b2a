//! `tire-point` driven through the `Unit` trait: vertical load, spin-up,
//! free rolling, lateral force, axle moment, energy balance, bad parameters.

mod common;

use common::Harness;
use nalgebra::{UnitQuaternion, Vector3};
use tailhook_interfaces::Unit;
use tailhook_interfaces::export::Description;
use tailhook_tire::TirePoint;

/// Defaults of the unit (the 30x11.5-14.5 main tire's data book): outer
/// radius 29.75 in / 2.
const R0: f64 = 0.377_825;
const MU: f64 = 0.7;
const INERTIA: f64 = 4.72;
/// The pressure-footprint law's hand case (vertical.rs): 30 in x 11.5 in at 2.4 MPa.
const DIAMETER: f64 = 0.762;
const WIDTH: f64 = 0.292;
const PRESSURE: f64 = 2.4e6;

/// Selects the pressure-footprint law on the hand case's tire.
fn footprint_law(h: &mut Harness) {
    h.set_integer("stiffness_model", 2);
    h.set("outside_diameter", DIAMETER);
    h.set("section_width", WIDTH);
    h.set("inflation_pressure", PRESSURE);
}

/// A level axle (spin axis +y) with its centre `delta` below the free-tire height.
fn level(h: &mut Harness, delta: f64, v: Vector3<f64>) {
    h.set_axle(Vector3::new(0.0, 0.0, R0 - delta), UnitQuaternion::identity(), v, Vector3::zeros());
}

fn effective_radius(h: &Harness) -> f64 {
    R0 - h.get("deflection") / 3.0
}

#[test]
fn model_description_is_valid() {
    let d = Description::<TirePoint>::build();
    assert_eq!(TirePoint::INFO.name, "tire-point");
    assert_eq!(TirePoint::INFO.model_identifier, "tire_point");
    const { assert!(TirePoint::INFO.can_interpolate_inputs) };
    let names: Vec<&str> = d.model.variables.iter().map(|v| v.name.as_str()).collect();
    for n in ["axle.r[3]", "axle.q[4]", "axle.f[1]", "axle.m[3]", "B_x", "stiffness_model", "centre[2]", "axis[3]"] {
        assert!(names.contains(&n), "{n} missing");
    }
}

/// Vertical load through the unit: the default (data-book) law carries the
/// sheet's rated load at its rated loaded radius and the bottoming load at
/// the bottoming radius (1e-9: rounding of the inch conversions only); the
/// footprint law at delta = 0.05 m gives the hand value 156 487.19 N (see
/// vertical.rs) and, before touchdown, the stiffness p pi sqrt(D W).
#[test]
fn vertical_load_law_through_the_unit() {
    const LBF: f64 = 4.448_221_615_260_5;
    for (radius, load) in [(0.3175, 25_000.0 * LBF), (0.264_16, 75_000.0 * LBF)] {
        let mut sheet = Harness::new();
        sheet.set_axle(Vector3::new(0.0, 0.0, radius), UnitQuaternion::identity(), Vector3::zeros(), Vector3::zeros());
        sheet.initialize().unwrap();
        assert!((sheet.get("vertical_load") / load - 1.0).abs() < 1e-9, "{radius}: {}", sheet.get("vertical_load"));
        assert!((sheet.get("loaded_radius") - radius).abs() < 1e-15);
    }
    let mut h = Harness::new();
    footprint_law(&mut h);
    h.set_axle(Vector3::new(0.0, 0.0, 0.381 - 0.05), UnitQuaternion::identity(), Vector3::zeros(), Vector3::zeros());
    h.initialize().unwrap();
    assert_eq!(h.get("in_contact"), 1.0);
    assert!((h.get("vertical_load") / 156_487.192_322 - 1.0).abs() < 1e-9);
    assert!((h.get("axle.f[3]") - h.get("vertical_load")).abs() < 1e-9);
    assert!((h.get("loaded_radius") - (0.381 - 0.05)).abs() < 1e-15);

    let mut air = Harness::new();
    footprint_law(&mut air);
    level(&mut air, -0.1, Vector3::zeros());
    air.initialize().unwrap();
    let k0 = PRESSURE * std::f64::consts::PI * (DIAMETER * WIDTH).sqrt();
    assert_eq!(air.get("in_contact"), 0.0);
    assert_eq!(air.get("vertical_load"), 0.0);
    assert!((air.get("equivalent_stiffness") / k0 - 1.0).abs() < 1e-12);

    // Linear law: F = k_v delta.
    let mut lin = Harness::new();
    lin.set_integer("stiffness_model", 1);
    lin.set("vertical_stiffness", 2.2e6);
    level(&mut lin, 0.063, Vector3::zeros());
    lin.initialize().unwrap();
    assert!((lin.get("vertical_load") - 2.2e6 * 0.063).abs() < 1e-6);
    assert_eq!(lin.get("equivalent_stiffness"), 2.2e6);
}

struct SpinUp {
    omega: Vec<f64>,
    work: f64,
    impulse: f64,
    harness: Harness,
    t_spun: Option<f64>,
}

/// Rolls at constant `speed` with the axle height held (delta = 0.045 m,
/// F_z about 69 kN on the data-book law), from a non-rotating wheel, for `duration` in macro
/// steps `dt`. Axle work and angular impulse are summed from the outputs
/// at each macro step's end, as a master would see them.
fn spin_up(speed: f64, dt: f64, duration: f64, max_substep: f64) -> SpinUp {
    let mut h = Harness::new();
    h.set("max_substep", max_substep);
    // The spin integration alone: no rolling resistance, so the spin's
    // limit is free rolling exactly.
    h.set("rolling_resistance", 0.0);
    level(&mut h, 0.045, Vector3::new(speed, 0.0, 0.0));
    h.initialize().unwrap();
    assert_eq!(h.get("slip_ratio"), -1.0);
    assert!(h.get("longitudinal_force") < 0.0, "a non-rotating wheel is dragged");
    let target = speed / effective_radius(&h);
    let (mut work, mut impulse, mut t_spun, mut omega) = (0.0, 0.0, None, vec![h.get("spin_rate")]);
    let steps = (duration / dt).round() as usize;
    for _ in 0..steps {
        h.step(dt).unwrap();
        work += dt * h.axle_power();
        impulse += dt * -effective_radius(&h) * h.get("longitudinal_force");
        omega.push(h.get("spin_rate"));
        if t_spun.is_none() && h.get("spin_rate") > 0.999 * target {
            t_spun = Some(h.inner.t);
        }
    }
    SpinUp { omega, work, impulse, harness: h, t_spun }
}

/// Spin-up at 60 m/s: the spin reaches v / R_e; the angular impulse of the
/// contact torque equals the final angular momentum I omega (the outputs
/// sampled at step ends differ from the force the sub-step applied by
/// O(h / spin-up time) ~ 1e-3 at most); the axle work equals
/// -(dissipated) - (spin energy gained) (same reason); and, as for any
/// friction spin-up at constant speed, the dissipated energy equals the spin
/// energy gained.
#[test]
fn spin_up_from_rest_at_constant_speed() {
    let run = spin_up(60.0, 2e-5, 0.1, 2e-5);
    let h = &run.harness;
    let target = 60.0 / effective_radius(h);
    let omega = h.get("spin_rate");
    let momentum = INERTIA * omega;
    let ke = h.get("spin_kinetic_energy");
    let dissipated = h.get("energy_dissipated");
    println!(
        "spin-up: F_z {:.0} N, omega {omega:.4} rad/s (target {target:.4}), 99.9 % at {:.2} ms, \
         impulse {:.2} N.m.s vs I omega {momentum:.2}, axle work {:.1} J, dissipated {dissipated:.1} J, \
         spin energy {ke:.1} J",
        h.get("vertical_load"),
        run.t_spun.unwrap() * 1e3,
        run.impulse,
        run.work
    );
    println!(
        "relative: omega {:.2e}, impulse {:.2e}, axle work off the books {:.2e}, dissipated over spin energy {:.2e}",
        omega / target - 1.0,
        run.impulse / momentum - 1.0,
        (run.work + dissipated + ke) / run.work.abs(),
        dissipated / ke - 1.0
    );
    // Measured with the slip curve that slides at mu (calibration 26): omega
    // -2.5e-12 of v / R_e, impulse -1.1e-6 of I omega, axle work +1.1e-6 of
    // its own size off the books, dissipated +4.9e-12 of the spin energy;
    // bounds about 10x each. (With C_x 1.9, whose curve peaked near 11 %
    // slip, they were 6.3e-5, 2.9e-4, 2.9e-4 and 1.3e-4.)
    assert!((omega / target - 1.0).abs() < 3e-11, "omega {omega}, target {target}");
    assert!((run.impulse / momentum - 1.0).abs() < 1.2e-5);
    assert!((run.work + dissipated + ke).abs() < 1.2e-5 * run.work.abs());
    assert!((dissipated / ke - 1.0).abs() < 5e-11);
    assert!(run.omega.windows(2).all(|w| w[1] >= w[0]), "the spin-up is monotonic");
    // Rolling freely at the end: the drag is below 1 % of mu F_z.
    assert!(h.get("longitudinal_force").abs() < 1e-2 * MU * h.get("vertical_load"));
}

/// Regression (issue 19, docs/calibration.md 26): a locked wheel slides at
/// the template's friction, as tire-fe's tread does. With the earlier C_x
/// of 1.9 the curve fell to sin(1.9 atan(10)) = 0.34 of mu F_z at kappa =
/// -1, so a wheel spinning up at touchdown dragged at a third of it. Now
/// sin(C_x atan(B_x)) with the defaults C_x 1, B_x 19: 0.99862 mu F_z, to
/// rounding (the slip is exactly -1 and the load far from the floor).
#[test]
fn a_locked_wheel_drags_at_the_template_friction() {
    let mut h = Harness::new();
    level(&mut h, 0.045, Vector3::new(60.0, 0.0, 0.0));
    h.initialize().unwrap();
    assert_eq!(h.get("slip_ratio"), -1.0);
    let drag = -h.get("longitudinal_force") / (MU * h.get("vertical_load"));
    let closed = (1.0 * 19.0_f64.atan()).sin();
    assert!((drag - closed).abs() < 1e-9, "drag over mu F_z {drag}, closed form {closed}");
}

/// Sub-steps up to 250 times the default (5 ms, longer than the 1 ms
/// spin-up time constant) stay stable and monotonic and end at v / R_e
/// (0.1 %); the macro step does not change the result at fixed sub-steps:
/// omega at 20 ms with 1 ms macro steps equals the 20 us run to 1e-3.
#[test]
fn spin_integration_is_stable_and_step_independent() {
    let coarse = spin_up(60.0, 5e-3, 0.5, 5e-3);
    let target = 60.0 / effective_radius(&coarse.harness);
    assert!(coarse.omega.windows(2).all(|w| w[1] >= w[0] && w[1] <= target * (1.0 + 1e-12)));
    assert!((coarse.omega.last().unwrap() / target - 1.0).abs() < 1e-3);

    let fine = spin_up(60.0, 2e-5, 0.02, 2e-5);
    let macro_1ms = spin_up(60.0, 1e-3, 0.02, 2e-5);
    let (a, b) = (fine.harness.get("spin_rate"), macro_1ms.harness.get("spin_rate"));
    println!("omega at 20 ms: 20 us macro steps {a:.5}, 1 ms macro steps {b:.5} rad/s");
    assert!((a / b - 1.0).abs() < 1e-3);
}

/// A level wheel at deflection `delta` started at free rolling (omega = v /
/// R_e, 60 m/s) with rolling resistance `f_r`, after 0.1 s of 1 ms steps.
fn rolling_freely(f_r: f64, delta: f64) -> Harness {
    let mut h = Harness::new();
    h.set("rolling_resistance", f_r);
    h.set("initial_spin", 60.0 / (R0 - delta / 3.0));
    level(&mut h, delta, Vector3::new(60.0, 0.0, 0.0));
    h.initialize().unwrap();
    for _ in 0..100 {
        h.step(1e-3).unwrap();
    }
    h
}

/// A wheel rolling freely (omega = v / R_e) at steady state without rolling
/// resistance: |F_long| below 1e-9 of mu F_z (measured 0 N: the slip is
/// zero to rounding), and its spin holds.
#[test]
fn free_rolling_wheel_has_no_drag() {
    let delta = 0.03;
    let h = rolling_freely(0.0, delta);
    let (f, fz) = (h.get("longitudinal_force"), h.get("vertical_load"));
    println!("free rolling: F_long {f:.3e} N at F_z {fz:.0} N");
    assert!(f.abs() < 1e-9 * MU * fz, "F_long {f} N");
    assert!((h.get("spin_rate") * (R0 - delta / 3.0) / 60.0 - 1.0).abs() < 1e-9);
}

/// With the default rolling resistance f_r = 0.02, the steady rolling wheel
/// drags with f_r F_z (the tread's force balances the footprint torque
/// f_r F_z R_e): to 1e-3 (measured below 1e-4), and the energy it
/// dissipates per second is the drag's power f_r F_z v to 1e-3.
/// Regression: the rolling-resistance decrement came after the tread's step
/// in each sub-step, so the load published at the step's end had not
/// answered it (0.45 % off here), and the landing's tire books missed 1.1 %
/// of the rolling loss (2.2 kJ a main tire).
#[test]
fn rolling_resistance_drags_with_f_r_times_the_load() {
    let mut h = rolling_freely(0.02, 0.03);
    let e0 = h.get("energy_dissipated");
    for _ in 0..100 {
        h.step(1e-3).unwrap();
    }
    let (f, fz) = (h.get("longitudinal_force"), h.get("vertical_load"));
    println!("rolling resistance: F_long {f:.1} N at F_z {fz:.0} N, ratio {:.5}", -f / fz);
    assert!((-f / fz / 0.02 - 1.0).abs() < 1e-3, "F_long {f}, F_z {fz}");
    let power = (h.get("energy_dissipated") - e0) / 0.1;
    assert!((power / (0.02 * fz * 60.0) - 1.0).abs() < 1e-3, "dissipation {power} W");
}

/// A wheel sliding left (v_y = +3 m/s at 60 m/s, rolling freely) gets a force
/// to the right, -mu F_z sin(C_y atan(B_y alpha)) with alpha = atan(3/60)
/// (1e-9 relative: the same closed form, no combined-slip scaling at
/// kappa = 0); sliding right gives the mirror image.
#[test]
fn slip_angle_gives_a_restoring_lateral_force() {
    for side in [1.0, -1.0] {
        let mut h = Harness::new();
        let delta = 0.03;
        h.set("initial_spin", 60.0 / (R0 - delta / 3.0));
        level(&mut h, delta, Vector3::new(60.0, 3.0 * side, 0.0));
        h.initialize().unwrap();
        h.step(1e-3).unwrap();
        let alpha = (3.0f64 * side).atan2(60.0);
        let expected = -MU * h.get("vertical_load") * (1.3 * (8.0 * alpha).atan()).sin();
        assert!((h.get("slip_angle") - alpha).abs() < 1e-12);
        assert!(h.get("lateral_force") * side < 0.0 && h.get("axle.f[2]") * side < 0.0);
        assert!((h.get("lateral_force") / expected - 1.0).abs() < 1e-9);
        assert!((h.get("axle.f[2]") - expected).abs() < 1e-9 * expected.abs());
    }
}

/// Rolled, pitched and yawed axle, sliding sideways and sinking, rotating,
/// mid spin-up: the moment on the axle has no component along the spin axis
/// (1e-12 of its magnitude: rounding). With bearing friction that component
/// is exactly the friction torque's reaction.
#[test]
fn axle_moment_has_no_spin_axis_component() {
    for torque in [0.0, 50.0] {
        let mut h = Harness::new();
        h.set("bearing_friction_torque", torque);
        h.set("initial_spin", 40.0);
        let q = UnitQuaternion::from_euler_angles(6f64.to_radians(), 3f64.to_radians(), 10f64.to_radians());
        h.set_axle(Vector3::new(5.0, 1.0, 0.34), q, Vector3::new(55.0, 4.0, -1.0), Vector3::new(0.2, -0.5, 0.3));
        h.initialize().unwrap();
        for _ in 0..20 {
            h.step(1e-3).unwrap();
            let (m, axis) = (h.vec3("axle.m"), h.vec3("axis"));
            assert!((axis - q * Vector3::y()).norm() < 1e-12);
            assert!(h.get("in_contact") == 1.0 && m.norm() > 1e3);
            let along = m.dot(&axis);
            let expected = torque * h.get("spin_rate").signum();
            assert!((along - expected).abs() < 1e-12 * m.norm(), "m . n_a = {along}, expected {expected}");
        }
    }
}

/// Touchdown while rolling at 60 m/s and sinking at 1.5 m/s (the axle
/// position interpolated from the input derivative, 5 sub-steps per 0.1 ms
/// macro step), spinning up from rest, for 30 ms: the axle work (trapezoidal
/// from the outputs) equals -(elastic energy) - (dissipated) - (spin energy)
/// to 1 % (trapezoid error and the difference between the applied and the
/// sampled force, both O(1e-3)).
#[test]
fn energy_balance_at_touchdown() {
    let mut h = Harness::new();
    h.set("max_substep", 2e-5);
    let (v, sink, z0) = (60.0, 1.5, R0 + 0.002);
    let velocity = Vector3::new(v, 0.0, -sink);
    h.set_axle(Vector3::new(0.0, 0.0, z0), UnitQuaternion::identity(), velocity, Vector3::zeros());
    h.initialize().unwrap();
    let dt = 1e-4;
    let mut work = 0.0;
    let mut power = h.axle_power();
    for n in 0..300 {
        let t = n as f64 * dt;
        h.set_vec3("axle.r", Vector3::new(v * t, 0.0, z0 - sink * t));
        h.set_rate("axle.r[1]", v);
        h.set_rate("axle.r[3]", -sink);
        h.step(dt).unwrap();
        let p = h.axle_power();
        work += 0.5 * dt * (power + p);
        power = p;
    }
    let (elastic, dissipated, spin) =
        (h.get("elastic_energy"), h.get("energy_dissipated"), h.get("spin_kinetic_energy"));
    println!(
        "touchdown: deflection {:.4} m, F_z {:.0} N, axle work {work:.1} J = -(elastic {elastic:.1} \
         + dissipated {dissipated:.1} + spin {spin:.1}) -> residual {:.2} J",
        h.get("deflection"),
        h.get("vertical_load"),
        work + elastic + dissipated + spin
    );
    assert!(h.get("deflection") > 0.04);
    // Measured 8.0e-4 of the axle work (11.7 J of 14.7 kJ); bound 8e-3.
    assert!((work + elastic + dissipated + spin).abs() < 8e-3 * work.abs());
}

/// Each bad value is refused with an error naming its parameter.
#[test]
fn bad_parameters_are_refused_by_name() {
    let cases: [(&str, f64); 16] = [
        ("outside_diameter", 0.0),
        ("outside_diameter", -0.6),
        ("section_width", 0.0),
        ("section_width", 0.8),
        ("inflation_pressure", -1e5),
        ("carcass_stiffness", -1.0),
        ("vertical_damping", -1.0),
        ("wheel_inertia", 0.0),
        ("friction_coefficient", -0.1),
        ("B_x", 0.0),
        ("C_x", 2.5),
        ("C_y", -1.0),
        ("slip_velocity_floor", 0.0),
        ("bearing_friction_torque", -5.0),
        ("max_substep", 0.0),
        ("deck_height", f64::NAN),
    ];
    for (name, value) in cases {
        let mut h = Harness::new();
        h.set(name, value);
        let err = h.initialize().expect_err(name).message;
        assert!(err.contains(&format!("\"{name}\"")), "{name} = {value}: {err}");
    }
    let mut h = Harness::new();
    h.set_integer("stiffness_model", 3);
    assert!(h.initialize().unwrap_err().message.contains("\"stiffness_model\""));
    let mut h = Harness::new();
    h.set_integer("stiffness_model", 1);
    h.set("vertical_stiffness", 0.0);
    assert!(h.initialize().unwrap_err().message.contains("\"vertical_stiffness\""));
    let mut h = Harness::new();
    h.set("inflation_pressure", 0.0);
    assert!(h.initialize().unwrap_err().message.contains("\"inflation_pressure\""));
    // The defaults are accepted with the axle above the deck; the axle's
    // own default (the deck's plane: the tire deflected by its whole
    // radius) is refused, naming the input and where to put it (issue 18:
    // run alone it reported 419 kN).
    let mut h = Harness::new();
    h.set("axle.r[3]", 0.4);
    assert!(h.initialize().is_ok());
    let err = Harness::new().initialize().unwrap_err().message;
    assert!(err.contains("past its bottoming deflection") && err.contains("axle.r[3]"), "{err}");
}

/// The same balance with everything on: a cambered, rotating axle (q and r
/// follow w and v exactly at each macro step, with first derivatives for the
/// sub-steps), bearing friction, sideways sliding, a part-spun wheel: axle
/// work F . v + m . w = -(elastic + dissipated + spin energy change) to 1 %.
#[test]
fn energy_balance_with_rotating_cambered_axle_and_bearing_friction() {
    let mut h = Harness::new();
    h.set("bearing_friction_torque", 100.0);
    h.set("initial_spin", 50.0);
    let q0 = UnitQuaternion::from_euler_angles(5f64.to_radians(), 2f64.to_radians(), 3f64.to_radians());
    let (w, v) = (Vector3::new(0.3, 0.2, 0.1), Vector3::new(60.0, 2.0, -1.0));
    let r0 = Vector3::new(0.0, 0.0, R0 - 0.002);
    let pose = |t: f64| (r0 + v * t, UnitQuaternion::from_scaled_axis(w * t) * q0);
    h.set_axle(r0, q0, v, w);
    h.initialize().unwrap();
    let spin0 = h.get("spin_kinetic_energy");
    let dt = 1e-4;
    let (mut work, mut power) = (0.0, h.axle_power());
    for n in 0..200 {
        let (r, q) = pose(n as f64 * dt);
        h.set_axle(r, q, v, w);
        // dq/dt = 0.5 (0, w) q, w in the deck frame.
        let dq = nalgebra::Quaternion::from_imag(w) * q.into_inner() * 0.5;
        for (i, c) in [dq.w, dq.i, dq.j, dq.k].into_iter().enumerate() {
            h.set_rate(&format!("axle.q[{}]", i + 1), c);
        }
        for i in 0..3 {
            h.set_rate(&format!("axle.r[{}]", i + 1), v[i]);
        }
        h.step(dt).unwrap();
        let p = h.axle_power();
        work += 0.5 * dt * (power + p);
        power = p;
    }
    let (elastic, dissipated, spin) =
        (h.get("elastic_energy"), h.get("energy_dissipated"), h.get("spin_kinetic_energy") - spin0);
    let residual = work + elastic + dissipated + spin;
    println!(
        "rotating axle: deflection {:.4} m, axle work {work:.1} J = -(elastic {elastic:.1} + dissipated \
         {dissipated:.1} + spin {spin:.1}) -> residual {residual:.2} J",
        h.get("deflection")
    );
    assert!(h.get("deflection") > 0.015 && h.get("lateral_force").abs() > 1e3);
    // Measured 7.3e-4 of the axle work (3.65 J of 5.0 kJ); bound 7e-3.
    assert!(residual.abs() < 7e-3 * work.abs());
}

/// Node `cable`: the wheel's kinematics and geometry go out unchanged, the
/// cable's force on an airborne wheel reaches the axle whole, and its moment
/// about the spin axis spins the wheel up by I dOmega = T dt (free bearing,
/// no deck contact: the closed form of a torque on a free wheel, to 1e-9)
/// while the transverse moment passes to the axle.
#[test]
fn cable_load_passes_to_the_axle_and_its_axial_torque_spins_the_wheel() {
    let mut h = Harness::new();
    h.set("bearing_friction_torque", 0.0);
    let q = UnitQuaternion::from_euler_angles(0.1, 0.0, 0.2);
    let (r, v) = (Vector3::new(3.0, -1.0, 1.5), Vector3::new(50.0, 0.0, -1.0));
    h.set_axle(r, q, v, Vector3::zeros());
    let (f, torque) = (Vector3::new(-2.0e3, 500.0, -8.0e3), 300.0);
    let axis = q * Vector3::y();
    let transverse = Vector3::new(0.0, 0.0, 700.0) - Vector3::new(0.0, 0.0, 700.0).dot(&axis) * axis;
    h.set_vec3("cable.f", f);
    h.set_vec3("cable.m", transverse + torque * axis);
    h.initialize().unwrap();
    assert!((h.vec3("cable.r") - r).norm() < 1e-12 && (h.vec3("cable.v") - v).norm() < 1e-12);
    assert!((h.get("cable.outer_radius[1]") - R0).abs() < 1e-15);
    assert_eq!(h.get("in_contact"), 0.0);
    let inertia = h.get("wheel_inertia");
    let dt = 1e-3;
    for _ in 0..10 {
        h.set_vec3("axle.r", h.vec3("axle.r") + v * dt);
        h.step(dt).unwrap();
    }
    assert!((h.vec3("axle.f") - f).norm() < 1e-9 * f.norm(), "axle.f {:?}", h.vec3("axle.f"));
    assert!((h.vec3("axle.m") - transverse).norm() < 1e-9 * transverse.norm(), "axle.m {:?}", h.vec3("axle.m"));
    let expected = torque * 10.0 * dt / inertia;
    assert!((h.get("cable.spin_rate[1]") - expected).abs() < 1e-9 * expected, "spin {}", h.get("cable.spin_rate[1]"));
}

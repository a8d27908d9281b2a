//! The gas cavity: volume from the mesh against a closed form, and the
//! pressure of a squeezed cavity against the gas law.

mod common;

use common::Harness;
use nalgebra::{UnitQuaternion, Vector3};
use std::f64::consts::TAU;
use tailhook_tire_fe::model::Model;
use tailhook_tire_template::geometry::Kinematics;

/// Exact volume of the mesh's cavity when it is rotationally symmetric: each
/// ring of the meridian polygon is a regular n-gon and the faces between two
/// rings are planar trapezoids, so the section at height y is a regular
/// n-gon of circumradius linear in y along each meridian segment and
/// `V = (n/2) sin(2 pi/n) |loop integral rho^2 dy|`, integrated exactly per
/// segment: `(y1 - y0)(rho0^2 + rho0 rho1 + rho1^2)/3`.
fn symmetric_volume(model: &Model, centre: &Vector3<f64>) -> f64 {
    let s = &model.mesh.spec;
    let meridian: Vec<(f64, f64)> = (0..=s.across)
        .map(|j| {
            let p = model.x[s.node(0, j, 0)] - centre;
            (p.x.hypot(p.z), p.y)
        })
        .collect();
    let mut sum = 0.0;
    for j in 0..meridian.len() {
        let (r0, y0) = meridian[j];
        let (r1, y1) = meridian[(j + 1) % meridian.len()];
        sum += (y1 - y0) * (r0 * r0 + r0 * r1 + r1 * r1) / 3.0;
    }
    let n = s.circumferential as f64;
    0.5 * n * (TAU / n).sin() * sum.abs()
}

/// The default inflation pressure: the main tire's rated 245 psi, Pa.
const P0: f64 = 245.0 * 6_894.757_293_168;

fn inflated(exponent: f64) -> (Harness, Kinematics) {
    let mut h = Harness::new();
    h.set("gas_polytropic_exponent", exponent);
    // Far above the deck: no contact.
    h.set_level_axle(0.0, 2.0, Vector3::zeros());
    h.initialize().unwrap();
    let k = Kinematics {
        r: Vector3::new(0.0, 0.0, 2.0),
        q: UnitQuaternion::identity(),
        v: Vector3::zeros(),
        w: Vector3::zeros(),
    };
    (h, k)
}

/// The inflated cavity's volume equals the closed form of its polyhedron
/// (to 1e-9 relative: rounding and the inflation's departure from exact
/// symmetry), and the pressure output is the inflation pressure (the gas
/// amount is fixed there; 1e-9 relative).
#[test]
fn cavity_volume_matches_closed_form() {
    let (h, k) = inflated(1.0);
    let model = &h.inner.unit.as_ref().unwrap().model;
    let exact = symmetric_volume(model, &k.r);
    let v = h.get("cavity_volume");
    println!("cavity volume {v:.6e} m3, closed form {exact:.6e} m3");
    assert!((v / exact - 1.0).abs() < 1e-9, "{v} vs {exact}");
    assert!((h.get("gas_pressure") / P0 - 1.0).abs() < 1e-9);
}

/// Squeeze: the carcass nodes pushed 10 mm towards the axis (tread and rim
/// held), the volume falls to the closed form's value (1e-9), and the
/// pressure is p0 (V0/V)^n to 1e-9 for n = 1 and 1.4, well inside the 1 %
/// the issue asks, with a rise of several percent so the check has teeth.
#[test]
fn squeezed_cavity_follows_the_gas_law() {
    for n in [1.0, 1.4] {
        let (mut h, k) = inflated(n);
        let model = &mut h.inner.unit.as_mut().unwrap().model;
        let v0 = model.eval.volume;
        let s = model.mesh.spec;
        for i in 0..s.circumferential {
            for j in 1..s.across {
                let a = s.node(i, j, 0);
                let p = model.x[a] - k.r;
                let rho = p.x.hypot(p.z);
                let scale = (rho - 0.01) / rho;
                model.x[a] = k.r + Vector3::new(p.x * scale, p.y, p.z * scale);
            }
        }
        let exact = symmetric_volume(model, &k.r);
        model.forces(&k, model.stable_step).unwrap();
        let (v, p) = (model.eval.volume, model.eval.pressure);
        let ambient = 101_325.0;
        let law = (P0 + ambient) * (v0 / v).powf(n) - ambient;
        println!("n {n}: V {v0:.5e} -> {v:.5e} m3, p {p:.5e} Pa, gas law {law:.5e} Pa");
        assert!((v / exact - 1.0).abs() < 1e-9, "volume {v} vs {exact}");
        assert!(v < 0.95 * v0, "a real squeeze");
        assert!((p / law - 1.0).abs() < 1e-9, "pressure {p} vs {law}");
        assert!(p > 1.05 * P0);
    }
}

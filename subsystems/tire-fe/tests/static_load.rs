//! Static vertical load-deflection and footprint of the default tire
//! (30x11.5-14.5 at 2.4 MPa), against `tire-point`'s two vertical laws.

mod common;

use common::Harness;
use nalgebra::Vector3;
use tailhook_interfaces::harness::UnitHarness;
use tailhook_tire::TirePoint;

/// Rated load, N: `tire-point`'s linear law, rated load over rated
/// deflection, 2.2e6 N/m at the 63 mm of docs/parameters.md ("Tires").
const RATED_LOAD: f64 = 2.2e6 * 0.063;
const RIM_RADIUS: f64 = 0.184;

struct Curve {
    /// (deflection m, vertical load N, axle force z N, contact pressure Pa,
    /// gas pressure Pa, load-weighted contact pressure Pa)
    points: Vec<[f64; 6]>,
    inflated_radius: f64,
    /// Axle height at the end, m.
    final_height: f64,
    /// Loaded profile at the end (x, z) in the axle frame, m.
    profile: Vec<(f64, f64)>,
    /// Work of the axle on the tire, J (trapezoidal in the step-end outputs).
    work: f64,
    /// Elastic + kinetic (relative to the centre) + dissipated energy at the end, J.
    energy: f64,
}

/// Lowers the axle at 0.25 m/s from 3 mm above the tire's touch to 85 mm of
/// deflection. Quasi-static: the tire's own dynamics (first vertical mode
/// about 50 Hz) are much faster than the 0.35 s loading, so the axle force
/// and the deck's load agree within a few percent (checked below).
fn lowering() -> Curve {
    let mut h = Harness::new();
    let z0 = 0.391;
    h.set_level_axle(0.0, z0, Vector3::zeros());
    h.initialize().unwrap();
    let r_inf = h.get("inflated_radius");
    let speed = 0.25;
    let dt = 1e-4;
    let mut points = Vec::new();
    let mut work = 0.0;
    let mut previous = h.get("axle.f[3]");
    while h.get("deflection") < 0.085 {
        let z = z0 - speed * h.inner.t;
        h.set_vec3("axle.r", Vector3::new(0.0, 0.0, z));
        h.set_vec3("axle.v", Vector3::new(0.0, 0.0, -speed));
        h.inner.set_derivatives("axle.r[3]", [-speed, 0.0]);
        h.step(dt).unwrap();
        // The axle moves down at `speed`; the tire's load on it is +z.
        work += 0.5 * (previous + h.get("axle.f[3]")) * speed * dt;
        previous = h.get("axle.f[3]");
        if h.get("deflection") > 0.0 {
            points.push([
                h.get("deflection"),
                h.get("vertical_load"),
                h.get("axle.f[3]"),
                h.get("contact_pressure"),
                h.get("gas_pressure"),
                h.get("contact_pressure_weighted"),
            ]);
        }
    }
    let profile = (1..=36).map(|k| (h.get(&format!("profile_x[{k}]")), h.get(&format!("profile_z[{k}]")))).collect();
    let energy = h.get("elastic_energy") + h.get("spin_kinetic_energy") + h.get("energy_dissipated");
    Curve { points, inflated_radius: r_inf, final_height: h.get("axle.r[3]"), profile, work, energy }
}

/// Mean of the samples within 2 mm of `delta` (the coarse mesh's nodes
/// entering contact make the load step: average over a few of them).
fn at(c: &Curve, delta: f64, column: usize) -> f64 {
    let near: Vec<f64> = c.points.iter().filter(|p| (p[0] - delta).abs() < 2e-3).map(|p| p[column]).collect();
    near.iter().sum::<f64>() / near.len() as f64
}

fn tire_point(delta: f64, linear: bool) -> f64 {
    let mut h = UnitHarness::<TirePoint>::new();
    if linear {
        h.set_integer("stiffness_model", 1);
    }
    h.set("axle.q[1]", 1.0);
    h.set("axle.r[3]", 0.381 - delta);
    h.initialize().unwrap();
    h.get("vertical_load")
}

#[test]
fn load_deflection_and_footprint() {
    let c = lowering();
    let height = c.inflated_radius - RIM_RADIUS;
    println!("inflated radius {:.4} m, section height {height:.4} m", c.inflated_radius);
    println!("deflection  FE load   axle Fz   tire-point pressure law   linear law   contact p   gas p");
    for d in [0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.063, 0.07, 0.08] {
        println!(
            "{:.3} m  {:8.0} N {:8.0} N  {:8.0} N  {:8.0} N  {:.3e} Pa {:.4e} Pa",
            d,
            at(&c, d, 1),
            at(&c, d, 2),
            tire_point(d, false),
            tire_point(d, true),
            at(&c, d, 3),
            at(&c, d, 4)
        );
    }
    // Deflection at the rated load: first crossing of the smoothed curve.
    let rated = (10..85)
        .map(|mm| mm as f64 * 1e-3)
        .find(|&d| at(&c, d, 1) >= RATED_LOAD)
        .expect("the tire reaches the rated load within 85 mm");
    let fraction = rated / height;
    println!("rated load {RATED_LOAD:.0} N at {rated:.3} m = {:.1} % of the section height", 100.0 * fraction);
    // Data sheet: 32-35 % at rated load. The default parameters reach
    // 35-37 % (see the closing note): the band asserted is 30-40 %, so a
    // change that moves the stiffness by more than about 15 % fails here.
    assert!((0.30..0.40).contains(&fraction), "deflection {:.1} % of the section height", 100.0 * fraction);
    // Softer than the pressure-footprint law at every deflection (its
    // geometric chords overestimate the footprint, tire-point's docs say),
    // and within 25 % of the linear law (rated load / rated deflection) over
    // the range around the rated deflection, 50-70 mm (below it the FE curve is
    // progressive, as measured tire curves are, and the linear law is not).
    for d in [0.05, 0.06, 0.07] {
        let fe = at(&c, d, 1);
        assert!(fe < tire_point(d, false), "{d}: FE {fe} above the pressure law");
        let linear = tire_point(d, true);
        assert!((fe / linear - 1.0).abs() < 0.25, "{d}: FE {fe} vs linear {linear}");
        // Quasi-static: the axle sees the deck's load within 5 %.
        assert!((at(&c, d, 2) / fe - 1.0).abs() < 0.05, "{d}: axle {} vs deck {fe}", at(&c, d, 2));
    }
    // Footprint: mean contact pressure over the nodes' tributary area
    // against the inflation pressure. The coarse mesh counts a full
    // tributary area for every node touching, which overstates the area by
    // about half a cell at each edge, so the mean sits below the inflation
    // pressure; a membrane tire would be near 1, a stiff carcass above.
    let ratio = at(&c, rated, 3) / 2.4e6;
    let weighted = at(&c, rated, 5) / 2.4e6;
    println!(
        "footprint pressure at rated load over the inflation pressure: mean {ratio:.2}, load-weighted {weighted:.2}"
    );
    assert!((0.5..1.3).contains(&ratio), "footprint pressure ratio {ratio}");
    // The load-weighted mean discounts the edge nodes: it should sit near
    // the inflation pressure (the carcass and tread add their own share).
    assert!((0.8..1.5).contains(&weighted), "load-weighted footprint pressure ratio {weighted}");
    // The cavity is squeezed by a few percent at most: pressure rise 2-6 %.
    let rise = at(&c, rated, 4) / 2.4e6 - 1.0;
    assert!((0.0..0.08).contains(&rise), "gas pressure rise {rise}");
    // Loaded profile (10 degree points from forward, turning down): the
    // lowest point (k = 10) lies on the deck to within 3 mm (penalty
    // penetration, well under 1 mm, plus the chord between ring nodes), and
    // the top (k = 28) rises by 0-15 mm: the stiff carcass keeps its length,
    // so flattening the footprint pushes the free part out (measured about
    // 10 mm at 85 mm of deflection).
    let bottom = c.profile[9];
    assert!(bottom.0.abs() < 1e-9 && (bottom.1 + c.final_height).abs() < 3e-3, "bottom {bottom:?}");
    let top = c.profile[27];
    let rise = top.1 - c.inflated_radius;
    assert!((0.0..0.015).contains(&rise), "top {top:?}");
    // Energy: the axle's work equals the elastic (rubber, cords, gas,
    // contact), kinetic and dissipated energy the unit reports, to 0.5 %
    // (measured 0.05 %: the step-end sampling of the work and the lagged
    // damping's bookkeeping).
    println!("axle work {:.1} J, tire energy {:.1} J", c.work, c.energy);
    assert!((c.energy / c.work - 1.0).abs() < 0.005, "energy {} J vs work {} J", c.energy, c.work);
    println!("profile: bottom {bottom:?}, top {top:?}, forward {:?}", c.profile[0]);
}

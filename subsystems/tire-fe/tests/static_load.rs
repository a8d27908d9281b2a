//! Static vertical load-deflection and footprint of the FE tire against its
//! data book: the 30x11.5-14.5 (the default) and the 22x6.6-10 (its set in
//! scenarios/tires/), each at its rated pressure, pressed to the sheet's
//! rated and bottoming loads.

mod common;

use common::Harness;
use nalgebra::Vector3;

/// The main tire's sheet (docs/parameters.md "Tires"): rated load 25 000
/// lbf at 245 psi, loaded radius 12.5 in; bottoming 75 000 lbf at 10.4 in.
const RATED_LOAD: f64 = 25_000.0 * 4.448_221_615_260_5;
const BOTTOMING_LOAD: f64 = 75_000.0 * 4.448_221_615_260_5;
const P0: f64 = 245.0 * 6_894.757_293_168;
const RIM_RADIUS: f64 = 0.5 * 14.5 * 0.0254;

struct Curve {
    /// (deflection m, vertical load N, axle force z N, contact pressure Pa,
    /// gas pressure Pa, load-weighted contact pressure Pa, loaded radius m)
    points: Vec<[f64; 7]>,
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

/// Lowers the axle at 0.25 m/s from a few mm above the tire's touch to
/// `depth` of deflection, with the parameters `set` (a data-book set). Quasi-static: the tire's own dynamics (first vertical mode
/// about 50 Hz) are much faster than the 0.35 s loading, so the axle force
/// and the deck's load agree within a few percent (checked below).
fn lowering(set: &[(&str, f64)], depth: f64) -> Curve {
    let mut h = Harness::new();
    for (name, x) in set {
        if *name == "ply_rating" { h.set_integer(name, *x as i32) } else { h.set(name, *x) }
    }
    let z0 = 0.5 * h.get("outside_diameter") + 0.013;
    h.set_level_axle(0.0, z0, Vector3::zeros());
    h.initialize().unwrap();
    let r_inf = h.get("inflated_radius");
    let speed = 0.25;
    let dt = 1e-4;
    let mut points = Vec::new();
    let mut work = 0.0;
    let mut previous = h.get("axle.f[3]");
    while h.get("deflection") < depth {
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
                h.get("loaded_radius"),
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

/// Loaded radius where the vertical load first reaches `load`, interpolated
/// between the two samples around it, m.
fn loaded_radius_at(c: &Curve, load: f64) -> f64 {
    let i = c.points.iter().position(|p| p[1] >= load).expect("the press reaches the load");
    let (a, b) = (c.points[i - 1], c.points[i]);
    a[6] + (b[6] - a[6]) * (load - a[1]) / (b[1] - a[1])
}

/// The issue's check: pressed at its rated pressure, the FE tire carries the
/// rated load at the sheet's loaded radius and the bottoming load at the
/// bottoming radius. The issue asks 5 %; the sidewall and rubber are matched
/// to this tire's sheet (docs/calibration.md 22, 23), so the bound is 1 %,
/// about 10x what the match left (measured +0.06 % and -0.06 %).
#[test]
#[ignore = "slow (25 s): the full suite runs it, cargo test --release --workspace -- --include-ignored"]
fn load_deflection_and_footprint() {
    let c = lowering(&[], 0.135);
    let rated_radius = loaded_radius_at(&c, RATED_LOAD);
    let bottoming_radius = loaded_radius_at(&c, BOTTOMING_LOAD);
    println!(
        "main tire: rated load at {rated_radius:.4} m (sheet 0.3175), bottoming load at {bottoming_radius:.4} m \
         (sheet 0.2642)"
    );
    assert!((rated_radius / 0.3175 - 1.0).abs() < 0.01, "rated loaded radius {rated_radius}");
    assert!((bottoming_radius / 0.264_16 - 1.0).abs() < 0.01, "bottoming loaded radius {bottoming_radius}");
    let height = c.inflated_radius - RIM_RADIUS;
    println!("inflated radius {:.6} m, section height {height:.4} m", c.inflated_radius);
    // The mesh is moulded smaller by its inflation growth, so the inflated
    // crown sits at the sheet's outside radius, 29.75 in / 2.
    let sheet_radius = 0.5 * 29.75 * 0.0254;
    assert!((c.inflated_radius - sheet_radius).abs() < 5e-4, "inflated radius {} m", c.inflated_radius);
    println!("deflection  FE load   axle Fz   contact p   gas p");
    for d in [0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.1, 0.12] {
        println!(
            "{d:.3} m  {:8.0} N {:8.0} N  {:.3e} Pa {:.4e} Pa",
            at(&c, d, 1),
            at(&c, d, 2),
            at(&c, d, 3),
            at(&c, d, 4)
        );
    }
    let rated = c.points.iter().find(|p| p[1] >= RATED_LOAD).expect("rated load reached")[0];
    let fraction = rated / height;
    println!("rated load {RATED_LOAD:.0} N at {rated:.3} m = {:.1} % of the section height", 100.0 * fraction);
    for d in [0.05, 0.06, 0.07] {
        // Quasi-static: the axle sees the deck's load within 5 %.
        let fe = at(&c, d, 1);
        assert!((at(&c, d, 2) / fe - 1.0).abs() < 0.05, "{d}: axle {} vs deck {fe}", at(&c, d, 2));
    }
    // Footprint: mean contact pressure over the nodes' tributary area
    // against the inflation pressure. The coarse mesh counts a full
    // tributary area for every node touching, which overstates the area by
    // about half a cell at each edge, so the mean sits below the inflation
    // pressure; a membrane tire would be near 1, a stiff carcass above.
    let ratio = at(&c, rated, 3) / P0;
    let weighted = at(&c, rated, 5) / P0;
    println!(
        "footprint pressure at rated load over the inflation pressure: mean {ratio:.2}, load-weighted {weighted:.2}"
    );
    assert!((0.5..1.3).contains(&ratio), "footprint pressure ratio {ratio}");
    // The load-weighted mean discounts the edge nodes: it should sit near
    // the inflation pressure (the carcass and tread add their own share).
    assert!((0.8..1.5).contains(&weighted), "load-weighted footprint pressure ratio {weighted}");
    // The cavity is squeezed by a few percent at most: pressure rise 2-6 %.
    let rise = at(&c, rated, 4) / P0 - 1.0;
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

/// The nose tire 22x6.6-10 from its set (scenarios/tires/22x6.6-10.toml,
/// its `[tire-fe]` rows included): rated and bottoming loads at the sheet's
/// loaded radii (9.4 in, 7.2 in) within 1 % (the issue asks 5 %; measured
/// +0.14 % and -0.05 %).
#[test]
#[ignore = "slow (20 s): the full suite runs it, cargo test --release --workspace -- --include-ignored"]
fn nose_tire_meets_its_data_book() {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios/tires/22x6.6-10.toml")).unwrap();
    let set: Vec<(String, f64)> = text
        .lines()
        .filter_map(|l| l.split('#').next()?.split_once('='))
        .filter_map(|(k, v)| Some((k.trim().to_string(), v.trim().parse::<f64>().ok()?)))
        .collect();
    let set: Vec<(&str, f64)> = set.iter().map(|(k, v)| (k.as_str(), *v)).collect();
    let c = lowering(&set, 0.105);
    let rated = loaded_radius_at(&c, 12_000.0 * 4.448_221_615_260_5);
    let bottoming = loaded_radius_at(&c, 36_000.0 * 4.448_221_615_260_5);
    println!("nose tire: rated load at {rated:.4} m (sheet 0.2388), bottoming load at {bottoming:.4} m (sheet 0.1829)");
    assert!((rated / 0.238_76 - 1.0).abs() < 0.01, "rated loaded radius {rated}");
    assert!((bottoming / 0.182_88 - 1.0).abs() < 0.01, "bottoming loaded radius {bottoming}");
}

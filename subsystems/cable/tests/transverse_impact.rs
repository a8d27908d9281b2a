//! Transverse impact on a long straight pendant (ends held far away, no
//! supports, no gravity): the centre node is driven sideways at a constant
//! V. Against the closed form for a linear elastic string (Smith, McCrackin
//! and Schiefer 1958; Cristescu), with c = sqrt(EA/m0) and initial strain
//! eps0: V^2 = c^2 [2 (eps - eps0) sqrt(eps (1 + eps)) - (eps - eps0)^2],
//! U = c [sqrt(eps (1 + eps)) - (eps - eps0)], U the kink's laboratory speed.

use nalgebra::Vector3;
use tailhook_cable::rope::Rope;

const EA: f64 = 40e6;
const M: f64 = 4.4;
const T0: f64 = 5e3;

/// The strain behind the kink for impact speed `v` (bisection on the
/// closed form, monotonic in eps above eps0).
fn closed_form(v: f64) -> (f64, f64) {
    let c = (EA / M).sqrt();
    let eps0 = T0 / EA;
    let speed2 = |e: f64| c * c * (2.0 * (e - eps0) * (e * (1.0 + e)).sqrt() - (e - eps0).powi(2));
    let (mut lo, mut hi) = (eps0, 0.1);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if speed2(mid) > v * v { hi = mid } else { lo = mid }
    }
    let eps = 0.5 * (lo + hi);
    (eps, c * ((eps * (1.0 + eps)).sqrt() - (eps - eps0)))
}

/// Where the straight leg between the driven point and the kink meets the
/// undisturbed line: a least-squares line x(y) through the nodes between
/// 30 % and 70 % of the way to the estimated kink, and its zero.
fn kink_position(rope: &Rope, centre: usize, guess: f64) -> f64 {
    let y0 = rope.x[centre].y;
    let pts: Vec<(f64, f64)> =
        rope.x.iter().map(|p| (p.y - y0, p.x)).filter(|(y, _)| *y > 0.3 * guess && *y < 0.7 * guess).collect();
    let n = pts.len() as f64;
    let (sy, sx) = pts.iter().fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
    let (my, mx) = (sy / n, sx / n);
    let slope =
        pts.iter().map(|p| (p.0 - my) * (p.1 - mx)).sum::<f64>() / pts.iter().map(|p| (p.0 - my).powi(2)).sum::<f64>();
    my - mx / slope
}

/// Runs the impact at `v` and returns (strain, tension, kink speed).
fn simulate(v: f64) -> (f64, f64, f64) {
    // 200 m at 0.05 m: the longitudinal front (3 km/s) reflects off the held
    // ends and is back at the kink after about 64 ms; measure before that.
    let (length, element): (f64, f64) = (200.0, 0.05);
    let n = (length / element).round() as usize;
    let mut rope = Rope::straight(Vector3::new(0.0, -100.0, 0.0), Vector3::new(0.0, 100.0, 0.0), n, EA, M, 0.0, T0);
    let centre = n / 2;
    // Held: it keeps the drive's velocity and moves with it.
    rope.inv_mass[centre] = 0.0;
    rope.v[centre] = Vector3::new(v, 0.0, 0.0);
    let dt = rope.stable_step(0.0);
    let (_, u_guess) = closed_form(v);
    let mut t = 0.0;
    let mut kinks = Vec::new();
    for t_probe in [0.02, 0.04] {
        while t < t_probe {
            let h = dt.min(t_probe - t);
            rope.internal_forces();
            rope.step(h, 0.0);
            t += h;
        }
        kinks.push(kink_position(&rope, centre, u_guess * t));
    }
    // Strain of the leg's element halfway between the driven point and the kink.
    let e = centre + ((0.5 * kinks[1]) / (length / n as f64)) as usize;
    let strain = (rope.x[e + 1] - rope.x[e]).norm() / rope.rest[e] - 1.0;
    rope.internal_forces();
    (strain, rope.tension[e], (kinks[1] - kinks[0]) / 0.02)
}

#[test]
fn strain_tension_and_kink_speed_match_the_closed_form_at_30_and_60_m_per_s() {
    for v in [30.0, 60.0] {
        let (eps, u) = closed_form(v);
        let (strain, tension, speed) = simulate(v);
        let rel = |a: f64, b: f64| (a - b).abs() / b;
        println!(
            "V = {v} m/s: strain {strain:.5e} vs {eps:.5e} ({:.2} %), tension {tension:.0} vs {:.0} N ({:.2} %), \
             kink speed {speed:.2} vs {u:.2} m/s ({:.2} %)",
            100.0 * rel(strain, eps),
            EA * eps,
            100.0 * rel(tension, EA * eps),
            100.0 * rel(speed, u)
        );
        // Measured at most 1.6e-4 (the strain at 30 m/s; issue 6 asked
        // for 3 %); bound 1.5e-3, about 10x.
        const BOUND: f64 = 1.5e-3;
        assert!(rel(strain, eps) < BOUND && rel(tension, EA * eps) < BOUND && rel(speed, u) < BOUND);
    }
}

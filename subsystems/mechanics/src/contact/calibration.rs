//! Choosing the contact parameters: the penalty stiffness from the mass and
//! the step, and the damping ratio from a coefficient of restitution.

use std::f64::consts::PI;

/// Damping ratio of a linear spring-dashpot contact that rebounds with the
/// coefficient of restitution `e` (0 < e <= 1):
/// xi = -ln(e) / sqrt(pi^2 + ln(e)^2) (docs/parameters.md, "Arresting
/// hook").
///
/// It inverts e = exp(-pi xi / sqrt(1 - xi^2)): the velocity ratio of a
/// damped oscillator over the half period it spends in contact, the contact
/// ending when the penetration returns to zero. That is the law of seed
/// eq. 2 as written (the viscous force acts until separation, and pulls in
/// its last part). With a tension cut-off, see
/// [`restitution_with_tension_cutoff`].
pub fn damping_ratio_for_restitution(e: f64) -> f64 {
    let l = e.ln();
    -l / (PI * PI + l * l).sqrt()
}

/// Coefficient of restitution of the linear spring-dashpot contact with
/// damping ratio `xi` (0 <= xi < 1) when the normal force is cut off at zero
/// (it may not pull): the body leaves when the force vanishes, at the
/// maximum of its outward speed, so
/// e = exp(-xi (pi - 2 asin xi) / sqrt(1 - xi^2)), larger than the
/// uncut value (Schwager and Poeschel, "Coefficient of restitution and
/// linear-dashpot model revisited", Granular Matter 9 (2007) 465-469).
pub fn restitution_with_tension_cutoff(xi: f64) -> f64 {
    (-xi * (PI - 2.0 * xi.asin()) / (1.0 - xi * xi).sqrt()).exp()
}

/// The inverse of [`restitution_with_tension_cutoff`]: the damping ratio,
/// in [0, 1), for restitution `e` (0 < e <= 1), by bisection (e falls
/// monotonically with xi; 60 halvings leave 1e-18).
pub fn damping_ratio_for_restitution_with_cutoff(e: f64) -> f64 {
    let (mut lo, mut hi) = (0.0f64, 1.0 - 1e-12);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if restitution_with_tension_cutoff(mid) > e { lo = mid } else { hi = mid }
    }
    0.5 * (lo + hi)
}

/// Penalty stiffness from the slave mass and the step, k = f m / dt^2, N/m
/// (docs/parameters.md, "Contact and time step": f about 0.1).
///
/// Why this form: the contact's own frequency is then sqrt(f) / dt, so the
/// contact is resolved with 2 pi / sqrt(f) steps per period (about 20 at
/// f = 0.1) and stays well inside the central difference's limit
/// omega dt < 2 (sqrt(f) < 2, i.e. f < 4) — with the margin the stick spring
/// of eq. 5 (about 2 k) and the stiffening of eq. 3 need.
pub fn penalty_stiffness_from_mass(mass: f64, dt: f64, f: f64) -> f64 {
    f * mass / (dt * dt)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn restitution_formulas() {
        // The uncut formula and its inverse.
        for e in [0.2, 0.5, 0.8, 0.99] {
            let xi = damping_ratio_for_restitution(e);
            let back = (-PI * xi / (1.0 - xi * xi).sqrt()).exp();
            assert!((back - e).abs() < 1e-14, "{e}: {back}");
            let xc = damping_ratio_for_restitution_with_cutoff(e);
            assert!((restitution_with_tension_cutoff(xc) - e).abs() < 1e-12);
            assert!(xc > xi, "the cut-off needs more damping for the same e");
        }
        assert_eq!(damping_ratio_for_restitution(1.0), 0.0);
        assert_eq!(restitution_with_tension_cutoff(0.0), 1.0);
        assert!((penalty_stiffness_from_mass(20.0, 1e-5, 0.1) - 2e10).abs() < 1.0);
    }
}

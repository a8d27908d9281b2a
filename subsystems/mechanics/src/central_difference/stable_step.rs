//! The stable (CFL) step of the central difference.
//!
//! The scheme is stable for omega_max dt < 2 (omega_max the highest
//! circular frequency of the lumped system); the highest element frequency
//! bounds omega_max from above, so the smallest element step is safe, and
//! solvers take 0.9 of it (docs/parameters.md, "Contact and time step").
//!
//! Beam element step: 2 / omega_e with omega_e the exact highest frequency
//! of one free element on its own lumped mass ([`crate::beam::Beam::lumped_mass`]:
//! m = rho A l0 / 2, I_r = s rho I l0 / 2 per node, I = max(I_y, I_z)). Its
//! modes decouple: axial 4 c^2 / l0^2; bending with the nodes moving
//! apart and turning together, 48 E I / (rho A l0^4) + 12 c^2 / (s l0^2);
//! bending by rotation alone, 4 c^2 / (s l0^2); torsion,
//! 4 G J / (s E I) c^2 / l0^2 (both below the others). Hence
//!
//! ```text
//! dt_e = min( l0 / c,  2 l0 / (c sqrt(48 (r / l0)^2 + 12 / s)) ),   c = sqrt(E / rho),  r = sqrt(I / A)
//! ```
//!
//! - l0 / c is the bar step of the data sheet;
//! - the second is the bending step. For s -> infinity it tends to
//!   l0^2 / (sqrt(12) c r), the lumped Hermite beam's highest translational
//!   mode (nodes alternating, no rotation, omega^2 = 48 E I / (rho A l0^4)).
//!   The data sheet's "about l0^2 / (2 c r)" is the finite-difference beam's
//!   value (stencil eigenvalue 16 in place of 48): 1.73 times too large for
//!   this element, and unstable for elements shorter than about 3.5 r (a
//!   hook head's) — tests/stable_step.rs shows it.
//!
//! Why the element's exact frequency and not a chain estimate: the element
//! eigenvalue theorem makes it a guaranteed bound for any mesh of these
//! elements, with free ends and joints. Measured (tests/stable_step.rs):
//! the true limit 2 / omega_max of straight and curved meshes lies between
//! 1.00 and 1.14 times dt_e (the excess for stubby elements, l0 = 2..5 r,
//! where the end element's bending and rotation add up); slender elements
//! (l0 > 7 r at s = 4) run at the bar step.
//!
//! The damping of [`super::CentralDifference`] is centred, so it does not
//! lower this limit.

use crate::beam::Beam;

/// Fraction of the smallest element step that is used.
pub const SAFETY_FACTOR: f64 = 0.9;

/// The critical step of one beam element, s (no safety factor).
pub fn beam_step(beam: &Beam) -> f64 {
    let s = &beam.section;
    let c = s.bar_wave_speed();
    let l = beam.length0;
    let r_l = s.max_radius_of_gyration() / l;
    let bar = l / c;
    let bending = 2.0 * l / (c * (48.0 * r_l * r_l + 12.0 / beam.rotary_scale).sqrt());
    bar.min(bending)
}

/// The stable step of a mesh, s: SAFETY_FACTOR times the smallest element
/// step; infinite for no elements.
pub fn stable_step(beams: &[Beam]) -> f64 {
    SAFETY_FACTOR * beams.iter().map(beam_step).fold(f64::INFINITY, f64::min)
}

/// The critical step 2 sqrt(m / k), s, of a mass `m` (kg) on a spring `k`
/// (N/m): for a contact spring a unit adds to a node, to be combined with the
/// mesh's step (times SAFETY_FACTOR, like the elements).
pub fn spring_step(stiffness: f64, mass: f64) -> f64 {
    2.0 * (mass / stiffness).sqrt()
}

/// A step that exceeds the stable step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepError {
    /// The step asked for, s.
    pub step: f64,
    /// The stable step, s.
    pub stable: f64,
}

impl std::fmt::Display for StepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "time step {:.3e} s exceeds the stable step {:.3e} s of the central difference: sub-step at or below it",
            self.step, self.stable
        )
    }
}

impl std::error::Error for StepError {}

/// `Err` if `step` exceeds `stable` (both s): how a unit says it would go
/// unstable with the step it is given.
pub fn check_step(step: f64, stable: f64) -> Result<(), StepError> {
    if step <= stable { Ok(()) } else { Err(StepError { step, stable }) }
}

//! Beam stress along the shank (the outputs the FE level reports too).
//!
//! The shank is a straight round tube from the pivot (s = 0) to the hook
//! point (s = L). The section at s carries the load on the part beyond it:
//! the tip load (contact plus cable) and the cable moment at r_tip, and the
//! shank's own weight and inertia, q(s') = (m / L)(g - a(s')) per unit
//! length with a(s') = a_P + alpha x r(s') + omega x (omega x r(s'))
//! (uniform mass per length for the stress; the dynamics use cg_distance).
//! The resultant F(s), M(s) is split into the axial force N = e.F, torsion
//! T = e.M and the bending moment M_b = |M - e (e.M)|; the extreme fibre has
//! sigma = |N| / A + M_b c / I and tau = |T| r / J, von Mises
//! sqrt(sigma^2 + 3 tau^2). Transverse shear is left out (zero at the
//! extreme fibre).

use crate::dynamics::{Drive, Evaluation};
use crate::params::HookParams;
use nalgebra::Vector3;
use tailhook_mechanics::section::Section;

/// Stations along the shank where the stress is evaluated.
const STATIONS: usize = 32;
/// Integration segments of the distributed load per shank length.
const SEGMENTS: usize = 256;

/// The steel tube section (density 7850 kg/m^3: unused by the rigid hook,
/// whose mass is a parameter).
pub fn section(p: &HookParams) -> Section {
    let inner = p.section_outer_diameter - 2.0 * p.section_wall_thickness;
    Section::tube(p.youngs_modulus, p.poisson_ratio, 7850.0, p.section_outer_diameter, inner.max(0.0))
}

/// Von Mises stress (Pa) of the shank section at `s` metres from the pivot.
pub fn von_mises_at(p: &HookParams, sec: &Section, e: &Evaluation, d: &Drive, s: f64) -> f64 {
    let shank = e.frame.shank;
    let len = p.length;
    let gvec = Vector3::new(0.0, 0.0, -p.gravity);
    let tip_load = e.contact.force + d.f_head;
    let ds = len / SEGMENTS as f64;
    let q_at = |s: f64| {
        let r = shank * s;
        let a = d.acc + e.alpha.cross(&r) + e.omega.cross(&e.omega.cross(&r));
        (gvec - a) * (p.mass / len)
    };
    let mut force = tip_load;
    let mut moment = shank.cross(&tip_load) * (len - s) + d.m_head;
    let first = (s / ds).floor() as usize;
    for j in first..SEGMENTS {
        let lo = (j as f64 * ds).max(s);
        let hi = (j + 1) as f64 * ds;
        if hi <= lo {
            continue;
        }
        let mid = 0.5 * (lo + hi);
        let f = q_at(mid) * (hi - lo);
        force += f;
        moment += shank.cross(&f) * (mid - s);
    }
    let axial = shank.dot(&force);
    let torsion = shank.dot(&moment);
    let bending = (moment - shank * torsion).norm();
    let sigma = axial.abs() / sec.area + bending * sec.cz / sec.iy;
    let tau = torsion.abs() * sec.torsion_radius / sec.torsion_constant;
    (sigma * sigma + 3.0 * tau * tau).sqrt()
}

/// Peak von Mises stress over the shank (Pa) and its distance from the pivot (m).
pub fn peak_von_mises(p: &HookParams, sec: &Section, e: &Evaluation, d: &Drive) -> (f64, f64) {
    let mut best = (0.0, 0.0);
    for k in 0..STATIONS {
        let s = p.length * k as f64 / STATIONS as f64;
        let vm = von_mises_at(p, sec, e, d, s);
        if vm > best.0 {
            best = (vm, s);
        }
    }
    best
}

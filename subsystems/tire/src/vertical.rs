//! The tire's elastic normal load as a function of its deflection `delta` (m),
//! the depth of the undeformed wheel circle's lowest point below the deck.
//!
//! Three laws (parameter `stiffness_model`):
//!
//! - 0, data book (the default): the lowest-order polynomial through the
//!   origin and the sheet's two static points at rated pressure, (rated
//!   deflection, rated load) and (bottoming deflection, bottoming load),
//!   `F = a delta + b delta^2`, so the tire carries what its data book says
//!   at both points exactly ([`VerticalLaw::through_data_book`]). Other
//!   pressures scale the load by `(p + p_c) / (p_rated + p_c)`: the load of
//!   an aircraft tire grows with the inflation pressure plus a carcass
//!   share p_c (Smiley and Horne, NASA TR R-64, 1960, whose vertical-force
//!   formula carries `p + p_r`, p_r about 0.08 of the rated pressure for
//!   type VII tires); tailhook takes p_c = 0.08 p_rated [S/E: the form is
//!   theirs, the figure as recalled, not checked against the report's text
//!   here]. At rated pressure the factor is 1 whatever p_c is. Beyond the
//!   bottoming deflection the polynomial continues (the rim is not
//!   modelled by a point tire).
//! - 2, pressure footprint (an engineering estimate): the deck carries the
//!   inflation pressure over the footprint, and the footprint is the ellipse
//!   whose axes are the chords the deck plane cuts from the undeformed tire,
//!   length `l = 2 sqrt(D delta - delta^2)` (D = 2 R0, the outer diameter) and
//!   width `w = 2 sqrt(W delta - delta^2)` (W, the section width):
//!   `F = p_i (pi/4) l w + k_c delta`. Each chord stops growing at its maximum
//!   (D or W, reached at half the dimension), the carcass term `k_c delta`
//!   stands for the sidewalls' own stiffness. For small deflections
//!   `F ~ p_i pi sqrt(D W) delta`. The geometric chords overestimate the real
//!   footprint somewhat (the tread bulges rather than being cut off), so this
//!   law is stiffer than a measured curve: calibrate `inflation_pressure` or use
//!   the linear law when a load-deflection curve is known.
//! - 1, linear: `F = k_v delta`, with `k_v` = rated load / rated deflection.
//!
//! Damping and the no-pull condition are the unit's business: this module is
//! the elastic part only, with its tangent stiffness and stored energy.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// An elastic normal-load law; every method returns 0 for `delta <= 0`
/// (no contact) except [`VerticalLaw::stiffness`], which returns its
/// small-deflection limit there.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum VerticalLaw {
    /// F = a delta + b delta^2 through the data book's two points.
    DataBook {
        /// Linear coefficient a, N/m.
        linear: f64,
        /// Quadratic coefficient b, N/m2.
        quadratic: f64,
    },
    /// Inflation pressure times elliptic footprint area, plus a carcass term.
    PressureFootprint {
        /// Inflation pressure (gauge), Pa.
        pressure: f64,
        /// Outer diameter D = 2 R0, m.
        diameter: f64,
        /// Section width W (<= D), m.
        width: f64,
        /// Carcass stiffness k_c, N/m.
        carcass_stiffness: f64,
    },
    /// F = k_v delta.
    Linear {
        /// Vertical stiffness k_v, N/m.
        stiffness: f64,
    },
}

/// Half of the chord the plane at depth `delta` cuts from a circle of
/// diameter `size`: `sqrt(size delta - delta^2)`, held at its maximum `size/2`
/// beyond `delta = size/2`, m.
fn half_chord(delta: f64, size: f64) -> f64 {
    if delta >= 0.5 * size { 0.5 * size } else { (size * delta - delta * delta).max(0.0).sqrt() }
}

/// 8-point Gauss-Legendre nodes on [-1, 1] (positive half) and weights.
const GAUSS_NODES: [f64; 4] =
    [0.183_434_642_495_649_8, 0.525_532_409_916_329, 0.796_666_477_413_626_7, 0.960_289_856_497_536_3];
const GAUSS_WEIGHTS: [f64; 4] =
    [0.362_683_783_378_362, 0.313_706_645_877_887_3, 0.222_381_034_453_374_5, 0.101_228_536_290_376_3];

/// Integral of `f` over [a, b] by 8-point Gauss-Legendre: exact to rounding
/// for the smooth integrand it is used on (analytic well beyond the interval).
fn gauss_legendre(a: f64, b: f64, f: impl Fn(f64) -> f64) -> f64 {
    let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
    let sum: f64 =
        GAUSS_NODES.iter().zip(&GAUSS_WEIGHTS).map(|(x, w)| w * (f(mid - half * x) + f(mid + half * x))).sum();
    half * sum
}

/// The carcass's share of the load as an equivalent pressure, over the
/// rated pressure, 1 (Smiley and Horne's p_r / p_rated for type VII tires).
pub const CARCASS_PRESSURE_SHARE: f64 = 0.08;

impl VerticalLaw {
    /// The data-book law of `sheet` at gauge pressure `pressure` (Pa), or
    /// the message saying why the sheet's two points admit no law that
    /// stiffens monotonically from the origin (a < 0 or b < 0).
    pub fn through_data_book(sheet: &tailhook_tire_template::DataBookTire, pressure: f64) -> Result<Self, String> {
        let (d1, f1) = (sheet.rated_deflection(), sheet.rated_load);
        let (d2, f2) = (sheet.bottoming_deflection(), sheet.bottoming_load);
        // a + b d = F / d at both points.
        let quadratic = (f2 / d2 - f1 / d1) / (d2 - d1);
        let linear = f1 / d1 - quadratic * d1;
        if linear <= 0.0 || quadratic < 0.0 {
            return Err(format!(
                "the sheet's points ({d1:.4} m, {f1:.0} N) and ({d2:.4} m, {f2:.0} N) give F = a delta + b delta^2 \
                 with a = {linear:.4e} N/m, b = {quadratic:.4e} N/m2: expected a > 0 and b >= 0 (a tire that \
                 stiffens as it deflects)"
            ));
        }
        let p_c = CARCASS_PRESSURE_SHARE * sheet.rated_pressure;
        let scale = (pressure + p_c) / (sheet.rated_pressure + p_c);
        Ok(Self::DataBook { linear: scale * linear, quadratic: scale * quadratic })
    }

    /// Footprint length and width (m) of the pressure law at deflection `delta`.
    pub fn footprint(diameter: f64, width: f64, delta: f64) -> (f64, f64) {
        if delta <= 0.0 {
            return (0.0, 0.0);
        }
        (2.0 * half_chord(delta, diameter), 2.0 * half_chord(delta, width))
    }

    /// Elastic normal load, N.
    pub fn load(&self, delta: f64) -> f64 {
        if delta <= 0.0 {
            return 0.0;
        }
        match *self {
            Self::PressureFootprint { pressure, diameter, width, carcass_stiffness } => {
                let (l, w) = Self::footprint(diameter, width, delta);
                pressure * (PI / 4.0) * l * w + carcass_stiffness * delta
            }
            Self::Linear { stiffness } => stiffness * delta,
            Self::DataBook { linear, quadratic } => (linear + quadratic * delta) * delta,
        }
    }

    /// Tangent stiffness dF/d(delta), N/m; at `delta <= 0` the limit from above
    /// (`p_i pi sqrt(D W) + k_c` for the pressure law), so a step-size rule
    /// can use it before touchdown.
    pub fn stiffness(&self, delta: f64) -> f64 {
        match *self {
            Self::PressureFootprint { pressure, diameter: d, width: w, carcass_stiffness } => {
                let x = delta.max(0.0);
                let area_rate = if x < 0.5 * w {
                    // pi a_D a_W = pi x sqrt((D - x)(W - x)), differentiated;
                    // regular at x = 0, unlike the chords themselves.
                    let g = ((d - x) * (w - x)).sqrt();
                    PI * (g - x * (d + w - 2.0 * x) / (2.0 * g))
                } else if x < 0.5 * d {
                    // Width saturated at W: pi (W/2) sqrt(D x - x^2).
                    PI * 0.5 * w * (d - 2.0 * x) / (2.0 * half_chord(x, d))
                } else {
                    0.0
                };
                pressure * area_rate + carcass_stiffness
            }
            Self::Linear { stiffness } => stiffness,
            Self::DataBook { linear, quadratic } => linear + 2.0 * quadratic * delta.max(0.0),
        }
    }

    /// Elastic energy stored at deflection `delta`, the integral of
    /// [`VerticalLaw::load`] from 0, J.
    pub fn energy(&self, delta: f64) -> f64 {
        if delta <= 0.0 {
            return 0.0;
        }
        match *self {
            Self::PressureFootprint { pressure, diameter: d, width: w, carcass_stiffness } => {
                // Up to W/2 both chords grow: integrate pi x sqrt((D-x)(W-x)).
                let x1 = delta.min(0.5 * w);
                let mut area_integral = gauss_legendre(0.0, x1, |x| PI * x * ((d - x) * (w - x)).sqrt());
                // Between W/2 and D/2 only the length grows: pi (W/2) sqrt(D x - x^2),
                // whose integral is a circle-segment area in closed form.
                if delta > 0.5 * w {
                    let r = 0.5 * d;
                    let segment = |x: f64| {
                        let u = (x - r).clamp(-r, r);
                        0.5 * (u * (r * r - u * u).max(0.0).sqrt() + r * r * (u / r).asin())
                    };
                    let x2 = delta.min(r);
                    area_integral += PI * 0.5 * w * (segment(x2) - segment(0.5 * w));
                    // Beyond D/2 the area stays at pi D W / 4.
                    area_integral += PI * 0.25 * d * w * (delta - r).max(0.0);
                }
                pressure * area_integral + 0.5 * carcass_stiffness * delta * delta
            }
            Self::Linear { stiffness } => 0.5 * stiffness * delta * delta,
            Self::DataBook { linear, quadratic } => (0.5 * linear + quadratic * delta / 3.0) * delta * delta,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MAIN: VerticalLaw =
        VerticalLaw::PressureFootprint { pressure: 2.4e6, diameter: 0.762, width: 0.292, carcass_stiffness: 0.0 };

    /// Hand computation at delta = 0.05 m: l = 2 sqrt(0.762*0.05 - 0.0025)
    /// = 0.377359 m, w = 2 sqrt(0.292*0.05 - 0.0025) = 0.22 m,
    /// F = 2.4e6 * pi/4 * 0.377359 * 0.22 = 156 487.19 N. Tolerance 1e-9
    /// relative: the same closed form, rounding only.
    #[test]
    fn pressure_load_matches_hand_value() {
        let (l, w) = VerticalLaw::footprint(0.762, 0.292, 0.05);
        assert!((l - 0.377_359_245).abs() < 1e-8 && (w - 0.22).abs() < 1e-12, "l {l}, w {w}");
        let f = MAIN.load(0.05);
        assert!((f / 156_487.192_322 - 1.0).abs() < 1e-9, "F = {f}");
        // The carcass term adds k_c delta.
        let with_carcass =
            VerticalLaw::PressureFootprint { pressure: 2.4e6, diameter: 0.762, width: 0.292, carcass_stiffness: 1e5 };
        assert!((with_carcass.load(0.05) - f - 5e3).abs() < 1e-6);
    }

    /// Small-deflection stiffness p pi sqrt(D W) = 3.556 559e6 N/m: the tangent
    /// at 0 equals it to rounding (1e-12), and the secant at 1 micron agrees to
    /// 1e-5 (its relative deviation is about delta (D + W) / (2 D W) = 2.4e-6).
    #[test]
    fn pressure_small_deflection_stiffness() {
        let k0 = 2.4e6 * PI * (0.762f64 * 0.292).sqrt();
        assert!((k0 / 3_556_559.066_868 - 1.0).abs() < 1e-12);
        assert!((MAIN.stiffness(0.0) / k0 - 1.0).abs() < 1e-12);
        assert!((MAIN.stiffness(-1.0) / k0 - 1.0).abs() < 1e-12);
        let secant = MAIN.load(1e-6) / 1e-6;
        assert!((secant / k0 - 1.0).abs() < 1e-5, "secant {secant}, k0 {k0}");
        assert_eq!(MAIN.load(0.0), 0.0);
        assert_eq!(MAIN.load(-0.01), 0.0);
    }

    /// Stiffness and energy are the derivative and integral of the load: central
    /// differences with step 1e-6 m agree to 1e-6 relative (their truncation
    /// error is ~ (1e-6 / 0.05)^2), in both regimes of the chords.
    #[test]
    fn stiffness_and_energy_are_consistent_with_load() {
        let sheet = VerticalLaw::through_data_book(&tailhook_tire_template::DataBookTire::default(), 1.69e6).unwrap();
        let laws = [MAIN, VerticalLaw::Linear { stiffness: 2.2e6 }, sheet];
        for law in laws {
            for delta in [0.01, 0.063, 0.12, 0.2, 0.3] {
                let e = 1e-6;
                let k_fd = (law.load(delta + e) - law.load(delta - e)) / (2.0 * e);
                let f_fd = (law.energy(delta + e) - law.energy(delta - e)) / (2.0 * e);
                assert!((law.stiffness(delta) / k_fd - 1.0).abs() < 1e-6, "{law:?} k at {delta}");
                assert!((law.load(delta) / f_fd - 1.0).abs() < 1e-6, "{law:?} E' at {delta}");
            }
        }
        // Saturated beyond D/2: constant load pi D W p / 4.
        let full = 2.4e6 * PI / 4.0 * 0.762 * 0.292;
        assert!((MAIN.load(0.5) / full - 1.0).abs() < 1e-12);
        assert_eq!(MAIN.stiffness(0.5), 0.0);
    }

    /// The data-book law passes through both sheet points of the main tire
    /// at rated pressure to rounding (1e-12), and at 2.4 MPa scales both by
    /// (2.4 + 0.135) / (1.689 + 0.135) MPa.
    #[test]
    fn data_book_law_passes_through_the_sheet() {
        let t = tailhook_tire_template::DataBookTire::default();
        let law = VerticalLaw::through_data_book(&t, t.rated_pressure).unwrap();
        assert!((law.load(t.rated_deflection()) / t.rated_load - 1.0).abs() < 1e-12);
        assert!((law.load(t.bottoming_deflection()) / t.bottoming_load - 1.0).abs() < 1e-12);
        let hot = VerticalLaw::through_data_book(&t, 2.4e6).unwrap();
        let p_c = 0.08 * t.rated_pressure;
        let expected = (2.4e6 + p_c) / (t.rated_pressure + p_c);
        assert!((hot.load(0.05) / law.load(0.05) / expected - 1.0).abs() < 1e-12);
        // A sheet whose bottoming point lies below the rated secant is refused.
        let mut odd = t;
        odd.bottoming_load = 1.05 * t.rated_load;
        assert!(VerticalLaw::through_data_book(&odd, t.rated_pressure).unwrap_err().contains("expected a > 0"));
    }

    #[test]
    fn linear_law() {
        let law = VerticalLaw::Linear { stiffness: 2.2e6 };
        assert!((law.load(0.063) - 138_600.0).abs() < 1e-6);
        assert!((law.energy(0.063) - 0.5 * 2.2e6 * 0.063 * 0.063).abs() < 1e-9);
        assert_eq!(law.stiffness(0.0), 2.2e6);
    }
}

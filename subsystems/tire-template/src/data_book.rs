//! A tire as its manufacturer's data book describes it: size, ply rating,
//! rated load and pressure, the static loaded radii at the rated and the
//! bottoming load, and the rim. Every tire level reads the same set, so a
//! scenario that swaps `tire-point` for `tire-fe` keeps the tire and
//! changes only the fidelity.
//!
//! Defaults: the F/A-18A-D main tire 30x11.5-14.5, 24 ply (Michelin's data
//! as transcribed in the Aircraft-Tire-Selector data set; docs/parameters.md
//! "Tires"). Shipped sets: scenarios/tires/*.toml.

use serde::{Deserialize, Serialize};
use tailhook_interfaces::{ParameterTable, UnitError};

/// Newtons per pound-force (exact by definition of the lbf).
pub const NEWTONS_PER_LBF: f64 = 4.448_221_615_260_5;
/// Pascals per psi.
pub const PASCALS_PER_PSI: f64 = 6_894.757_293_168;
/// Metres per inch (exact).
pub const METRES_PER_INCH: f64 = 0.0254;

/// One tire's data-book sheet, SI.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DataBookTire {
    /// Outside diameter of the new inflated tire, m: the sheet's maximum.
    /// Default 0.75565 (29.75 in) [S].
    pub outside_diameter: f64,
    /// Section width, m. Default 0.2921 (11.5 in) [S].
    pub section_width: f64,
    /// Rim (bead seat) diameter, m. Default 0.3683 (14.5 in) [S].
    pub rim_diameter: f64,
    /// Rim width between the flanges, m. Default 0.24765 (9.75 in) [S].
    pub rim_width: f64,
    /// Rim flange height above the bead seat, m. Default 0.03175 (1.25 in) [S].
    pub flange_height: f64,
    /// Ply rating, 1 (reported; no law reads it). Default 24 [S].
    pub ply_rating: u32,
    /// Rated load, N. Default 111 205.5 (25 000 lbf) [S].
    pub rated_load: f64,
    /// Rated inflation pressure (gauge, unloaded), Pa. Default 1.689e6 (245 psi) [S].
    pub rated_pressure: f64,
    /// Static loaded radius at the rated load and pressure, m. Default
    /// 0.3175 (12.5 in) [S].
    pub loaded_radius_rated: f64,
    /// Bottoming load at the rated pressure, N. Default 333 616.6 (75 000 lbf) [S].
    pub bottoming_load: f64,
    /// Static loaded radius at the bottoming load, m. Default 0.26416 (10.4 in) [S].
    pub loaded_radius_bottoming: f64,
}

impl DataBookTire {
    /// The 30x11.5-14.5, 24 ply (F/A-18A-D main tire).
    pub const MAIN_30X11_5_14_5: Self = Self {
        outside_diameter: 29.75 * METRES_PER_INCH,
        section_width: 11.5 * METRES_PER_INCH,
        rim_diameter: 14.5 * METRES_PER_INCH,
        rim_width: 9.75 * METRES_PER_INCH,
        flange_height: 1.25 * METRES_PER_INCH,
        ply_rating: 24,
        rated_load: 25_000.0 * NEWTONS_PER_LBF,
        rated_pressure: 245.0 * PASCALS_PER_PSI,
        loaded_radius_rated: 12.5 * METRES_PER_INCH,
        bottoming_load: 75_000.0 * NEWTONS_PER_LBF,
        loaded_radius_bottoming: 10.4 * METRES_PER_INCH,
    };

    /// Unloaded outer radius, m.
    pub fn radius(&self) -> f64 {
        0.5 * self.outside_diameter
    }

    /// Bead-seat radius, m.
    pub fn rim_radius(&self) -> f64 {
        0.5 * self.rim_diameter
    }

    /// Radius of the flange tips, m: where a bottoming tire meets the rim.
    pub fn flange_radius(&self) -> f64 {
        self.rim_radius() + self.flange_height
    }

    /// Section height, outer radius minus bead seat, m.
    pub fn section_height(&self) -> f64 {
        self.radius() - self.rim_radius()
    }

    /// Deflection at the rated load, m.
    pub fn rated_deflection(&self) -> f64 {
        self.radius() - self.loaded_radius_rated
    }

    /// Deflection at the bottoming load, m.
    pub fn bottoming_deflection(&self) -> f64 {
        self.radius() - self.loaded_radius_bottoming
    }

    /// The sheet's rows as parameters, named as the fields.
    pub fn table() -> ParameterTable<Self> {
        let mut t = ParameterTable::new();
        let rows: [crate::RealRow<Self>; 10] = [
            ("outside_diameter", "m", "data book: outside diameter of the inflated tire (maximum)", |p| {
                &mut p.outside_diameter
            }),
            ("section_width", "m", "data book: section width", |p| &mut p.section_width),
            ("rim_diameter", "m", "data book: rim (bead seat) diameter", |p| &mut p.rim_diameter),
            ("rim_width", "m", "data book: rim width between the flanges", |p| &mut p.rim_width),
            ("flange_height", "m", "data book: rim flange height above the bead seat", |p| &mut p.flange_height),
            ("rated_load", "N", "data book: rated load", |p| &mut p.rated_load),
            ("rated_pressure", "Pa", "data book: rated inflation pressure (gauge)", |p| &mut p.rated_pressure),
            ("loaded_radius_rated", "m", "data book: static loaded radius at the rated load", |p| {
                &mut p.loaded_radius_rated
            }),
            ("bottoming_load", "N", "data book: bottoming load at the rated pressure", |p| &mut p.bottoming_load),
            ("loaded_radius_bottoming", "m", "data book: static loaded radius at the bottoming load", |p| {
                &mut p.loaded_radius_bottoming
            }),
        ];
        for (name, unit, what, field) in rows {
            t.real(name, unit, what, field);
        }
        t.count("ply_rating", "data book: ply rating (reported)", |p| &mut p.ply_rating);
        t
    }

    /// Refuses a sheet that is not a tire: each value positive, the radii
    /// in the order rim flange < bottoming < rated < outer, the bottoming
    /// load above the rated one, the rim narrower than the section.
    pub fn check(&self) -> Result<(), UnitError> {
        let fields = [
            ("outside_diameter", self.outside_diameter),
            ("section_width", self.section_width),
            ("rim_diameter", self.rim_diameter),
            ("rim_width", self.rim_width),
            ("flange_height", self.flange_height),
            ("rated_load", self.rated_load),
            ("rated_pressure", self.rated_pressure),
            ("loaded_radius_rated", self.loaded_radius_rated),
            ("bottoming_load", self.bottoming_load),
            ("loaded_radius_bottoming", self.loaded_radius_bottoming),
        ];
        for (name, x) in fields {
            if !(x.is_finite() && x > 0.0) {
                return Err(UnitError::parameter(name, x, "a positive finite data-book value (SI)"));
            }
        }
        let bound = |name: &str, x: f64, expected: String| Err(UnitError::parameter(name, x, &expected));
        if self.rim_diameter >= self.outside_diameter {
            return bound(
                "rim_diameter",
                self.rim_diameter,
                format!("below outside_diameter {}", self.outside_diameter),
            );
        }
        if self.section_width > self.outside_diameter {
            return bound(
                "section_width",
                self.section_width,
                format!("at most outside_diameter {}", self.outside_diameter),
            );
        }
        if self.rim_width >= self.section_width {
            return bound("rim_width", self.rim_width, format!("below section_width {}", self.section_width));
        }
        if self.loaded_radius_rated >= self.radius() {
            return bound(
                "loaded_radius_rated",
                self.loaded_radius_rated,
                format!("below the unloaded radius outside_diameter / 2 = {}", self.radius()),
            );
        }
        if self.loaded_radius_bottoming >= self.loaded_radius_rated {
            return bound(
                "loaded_radius_bottoming",
                self.loaded_radius_bottoming,
                format!("below loaded_radius_rated {}", self.loaded_radius_rated),
            );
        }
        if self.loaded_radius_bottoming <= self.flange_radius() {
            return bound(
                "loaded_radius_bottoming",
                self.loaded_radius_bottoming,
                format!(
                    "above the flange tips, rim_diameter / 2 + flange_height = {} (the tire bottoms on them)",
                    self.flange_radius()
                ),
            );
        }
        if self.bottoming_load <= self.rated_load {
            return bound("bottoming_load", self.bottoming_load, format!("above rated_load {}", self.rated_load));
        }
        Ok(())
    }
}

impl Default for DataBookTire {
    fn default() -> Self {
        Self::MAIN_30X11_5_14_5
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The figures for the main tire: 2.375 in of deflection at the
    /// rated load, 31 % of the 7.625 in section height (exact conversions,
    /// so to rounding).
    #[test]
    fn main_tire_rated_deflection_is_the_sheet_s() {
        let t = DataBookTire::MAIN_30X11_5_14_5;
        assert!((t.rated_deflection() / METRES_PER_INCH - 2.375).abs() < 1e-12);
        assert!((t.section_height() / METRES_PER_INCH - 7.625).abs() < 1e-12);
        assert!((t.rated_deflection() / t.section_height() - 0.3115).abs() < 1e-4);
        assert!((t.rated_load - 111_205.54).abs() < 0.01 && (t.rated_pressure - 1.689_215_5e6).abs() < 1.0);
        t.check().unwrap();
    }

    #[test]
    fn a_sheet_out_of_order_is_refused_by_name() {
        let t = DataBookTire { loaded_radius_bottoming: 0.2, ..Default::default() };
        let e = t.check().unwrap_err().message;
        assert!(e.contains("\"loaded_radius_bottoming\"") && e.contains("flange"), "{e}");
        let t = DataBookTire { bottoming_load: DataBookTire::default().rated_load, ..Default::default() };
        assert!(t.check().unwrap_err().message.contains("\"bottoming_load\""));
    }
}

//! The parameters every tire level has and means the same by: the
//! data-book sheet ([`DataBookTire`]) and how the tire is run (inflation,
//! wheel inertia, friction, deck, initial spin). A level's own parameter
//! struct nests a [`TireTemplate`] under no prefix, so the same names reach
//! both levels and a swap by plugin name keeps every one of them.

use crate::data_book::DataBookTire;
use serde::{Deserialize, Serialize};
use tailhook_interfaces::{ParameterTable, UnitError};

/// The shared parameters, SI.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TireTemplate {
    /// The tire's data-book sheet. Default the 30x11.5-14.5.
    pub data_book: DataBookTire,
    /// `inflation_pressure`, gauge, unloaded, Pa. Default 1.689e6, the
    /// sheet's rated 245 psi [S].
    pub inflation_pressure: f64,
    /// `wheel_inertia`: polar moment of inertia of the whole wheel (rim,
    /// hub, rotating brake parts and the tire), kg.m2. Default 4.72 [E]:
    /// tire-fe's mesh of the sheet's section (41 kg of rubber at 1400
    /// kg/m3) has 4.12 kg.m2 about its axis, and the rim, hub and brake add
    /// about 0.6 (15 kg at a 0.2 m radius of gyration). tire-fe takes the
    /// rim's share as this minus its mesh's own inertia.
    pub wheel_inertia: f64,
    /// `friction_coefficient`, tire-deck, 1. Default 0.7 [E: non-skid deck coating].
    pub friction_coefficient: f64,
    /// `slip_velocity_floor`, m/s: the lowest speed the slips are
    /// normalized by (keeps them finite at standstill). Default 1.0.
    pub slip_velocity_floor: f64,
    /// `bearing_friction_torque`, Coulomb, against the spin, N.m. Default 0.
    pub bearing_friction_torque: f64,
    /// `deck_height`, m, in the deck frame. Default 0.
    pub deck_height: f64,
    /// `initial_spin`, wheel spin relative to the axle at the start, rad/s.
    /// Default 0 (a wheel at rest at touchdown).
    pub initial_spin: f64,
}

impl Default for TireTemplate {
    fn default() -> Self {
        let data_book = DataBookTire::default();
        Self {
            inflation_pressure: data_book.rated_pressure,
            data_book,
            wheel_inertia: 4.72,
            friction_coefficient: 0.7,
            slip_velocity_floor: 1.0,
            bearing_friction_torque: 0.0,
            deck_height: 0.0,
            initial_spin: 0.0,
        }
    }
}

impl TireTemplate {
    /// The sheet's rows, then the running ones.
    pub fn table() -> ParameterTable<Self> {
        let mut t = ParameterTable::new();
        t.nest("", DataBookTire::table(), |p: &mut Self| &mut p.data_book);
        let rows: [crate::RealRow<Self>; 7] = [
            ("inflation_pressure", "Pa", "inflation pressure, gauge, unloaded", |p| &mut p.inflation_pressure),
            ("wheel_inertia", "kg.m2", "polar moment of inertia of the whole wheel and tire", |p| &mut p.wheel_inertia),
            ("friction_coefficient", "1", "tire-deck friction coefficient", |p| &mut p.friction_coefficient),
            ("slip_velocity_floor", "m/s", "lowest speed the slips are normalized by", |p| &mut p.slip_velocity_floor),
            (
                "bearing_friction_torque",
                "N.m",
                "friction torque of the wheel bearing against the spin (Coulomb)",
                |p| &mut p.bearing_friction_torque,
            ),
            ("deck_height", "m", "height of the deck surface in the deck frame", |p| &mut p.deck_height),
            ("initial_spin", "rad/s", "wheel spin relative to the axle at the start (about +spin axis)", |p| {
                &mut p.initial_spin
            }),
        ];
        for (name, unit, what, field) in rows {
            t.real(name, unit, what, field);
        }
        t
    }

    /// Refuses non-physical values, naming the parameter.
    pub fn check(&self) -> Result<(), UnitError> {
        self.data_book.check()?;
        let rule = |name: &str, x: f64, ok: bool, expected: &str| {
            if x.is_finite() && ok { Ok(()) } else { Err(UnitError::parameter(name, x, expected)) }
        };
        rule(
            "inflation_pressure",
            self.inflation_pressure,
            self.inflation_pressure > 0.0,
            "a finite gauge pressure > 0 in Pa",
        )?;
        rule("wheel_inertia", self.wheel_inertia, self.wheel_inertia > 0.0, "a positive inertia in kg.m2")?;
        rule(
            "friction_coefficient",
            self.friction_coefficient,
            self.friction_coefficient >= 0.0,
            "a finite coefficient >= 0",
        )?;
        rule("slip_velocity_floor", self.slip_velocity_floor, self.slip_velocity_floor > 0.0, "a speed > 0 in m/s")?;
        rule(
            "bearing_friction_torque",
            self.bearing_friction_torque,
            self.bearing_friction_torque >= 0.0,
            "a torque >= 0 in N.m",
        )?;
        rule("deck_height", self.deck_height, true, "a finite height in m")?;
        rule("initial_spin", self.initial_spin, true, "a finite spin rate in rad/s")
    }
}

//! The FE tire's state and its explicit central-difference sub-step.
//!
//! Nodes live in the deck frame D. The bead nodes are the rigid rim's: their
//! positions are prescribed from the axle kinematics and the wheel's spin
//! angle, `x = c + R(q) R_y(theta) X_w`; every other node is free, with a
//! lumped mass. The spin is the rim's degree of freedom: `I dOmega/dt` is the
//! moment of the forces the tire puts on the rim nodes about the axis (plus
//! the cable's and the bearing's), advanced with the same central difference
//! (half-step spin, as the node velocities). Integrating in D rather than in
//! a wheel frame costs nothing (the hexahedra and the gas law are frame
//! invariant) and needs no fictitious forces.
//!
//! One sub-step (Belytschko, Liu and Moran, box 6.1; seed eq. 1):
//! forces at x_n (elements, cords, gas, damping, deck contact) ->
//! `v_{n+1/2} = v_{n-1/2} + h_n f_n / m` -> `x_{n+1} = x_n + dt v_{n+1/2}`,
//! rim nodes from the kinematics at t_{n+1}. The forces at x_{n+1} are kept
//! for the next sub-step and for the outputs.
//!
//! The tire's translation is the gear's: gear-oleo's unsprung mass counts
//! the tire (as it must for the massless tire-point), so each sub-step
//! first carries every free node with the change of the wheel centre's
//! velocity since the last (`v_a += v_c(t_{n+1}) - v_c(t_n)`). The load the
//! tire returns then holds the inertia of its deformation and spin, not of
//! its mass riding with the axle, and its books (kinetic energy relative to
//! the centre) balance the work through the axle: integrated absolutely,
//! a swap to tire-fe added the mesh's 43.3 kg (main) and 13.4 kg (nose) to
//! the gears' unsprung masses a second time, and each tire's ledger missed
//! its translation's kinetic energy (12.7 kJ per main tire over the
//! accelerating 1 s roll-0 landing).
//!
//! Damping: mass-proportional on the velocity relative to the rim's rigid
//! motion `v_c + w_abs x (x - c)` (absolute mass damping would brake a tire
//! rolling at 60 m/s), lagged by half a step (alpha dt << 1 here).

use crate::cavity::{self, Gas};
use crate::mesh::Mesh;
use crate::parameters::TireFeParameters;
use crate::stable_step;
use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use tailhook_deck::{DeckFrame, DeckReaction};
use tailhook_interfaces::UnitError;
use tailhook_mechanics::central_difference::SAFETY_FACTOR;
use tailhook_mechanics::contact::{ContactPoint, NormalLaw, PenaltyContact, TangentialState};
use tailhook_tire_template::geometry::Kinematics;

/// Mass damping during the inflation, 1/s: about twice the lowest inflation
/// mode's circular frequency (~50 Hz), so it settles in a few of its periods.
const INFLATION_DAMPING: f64 = 600.0;

/// Largest free-node force left when the inflation stops, relative to the
/// largest force the inflation pressure puts on a node of the moulded
/// shape, 1: what the full `inflation_time` (0.04 s) reached before this
/// criterion ended it earlier (9.3e-3 N of 1.9 kN on the nose tire).
const INFLATION_RESIDUAL: f64 = 5e-6;

/// The same for the first inflation, which only measures the growth that
/// the moulded radius takes off, 1: at 1e-4 the inflated radius has
/// settled to 1e-7 m (the nose tire), a hundredth of what moves the mould.
const GROWTH_RESIDUAL: f64 = 1e-4;

/// Sub-steps between the inflation's residual checks, 1.
const RESIDUAL_CHECK: usize = 25;

/// Deepest tread penetration accepted at the start, m.
const MAX_INITIAL_PENETRATION: f64 = 1e-3;

/// Sums of one force evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Evaluation {
    /// Hyperelastic + hourglass + cord energy, J.
    pub strain: f64,
    /// Elastic energy of the contact springs, J.
    pub contact_elastic: f64,
    /// Cavity volume, m3.
    pub volume: f64,
    /// Gauge pressure, Pa.
    pub pressure: f64,
    /// Deck's force on the tread, D, N.
    pub contact_force: Vector3<f64>,
    /// Tread nodes in contact.
    pub contact_nodes: usize,
    /// Their reference tributary area, m2.
    pub contact_area: f64,
    /// sum of F_i^2 / A_i over the contact nodes (normal force F_i,
    /// tributary area A_i), N2/m2: over the load it is the load-weighted
    /// mean nodal pressure.
    pub contact_pressure_moment: f64,
    /// Force of the tire on the rim nodes, D, N.
    pub rim_force: Vector3<f64>,
    /// Its moment about the wheel centre, D, N.m.
    pub rim_moment: Vector3<f64>,
    /// Sum of the normal forces between the cavity wall and the flange tips, N.
    #[serde(default)]
    pub rim_contact_force: f64,
}

/// The model.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Model {
    pub p: TireFeParameters,
    pub mesh: Mesh,
    /// Lumped (scaled) nodal masses, kg.
    pub mass: Vec<f64>,
    /// Physical tire mass, kg.
    pub tire_mass: f64,
    /// Mass added by mass scaling, kg.
    pub added_mass: f64,
    hourglass_stiffness: Vec<f64>,
    /// Rim node positions in the wheel frame, m (the reference: they never deform).
    wheel: Vec<Vector3<f64>>,
    pub x: Vec<Vector3<f64>>,
    /// Half-step velocities, m/s.
    pub v: Vec<Vector3<f64>>,
    /// Nodal forces at x, N.
    pub f: Vec<Vector3<f64>>,
    /// Penalty stiffness per tread node, N/m.
    contact_stiffness: Vec<f64>,
    /// Free nodes of the cavity's wall with their penalty stiffness
    /// against the rim's flange tips, N/m ([`Model::forces`]).
    #[serde(default)]
    inner: Vec<(usize, f64)>,
    tangential: Vec<TangentialState>,
    pub gas: Gas,
    /// CFL sub-step, s.
    pub stable_step: f64,
    /// Spin angle of the rim relative to the axle frame, rad.
    pub theta: f64,
    /// Absolute spin of the rim about its axis (half step), rad/s.
    pub spin: f64,
    previous_step: f64,
    /// The wheel centre's velocity at the last sub-step, m/s: what the free
    /// nodes were last carried with.
    #[serde(default)]
    carried_velocity: Vector3<f64>,
    /// Strain energy of the inflated, unloaded tire, J.
    strain0: f64,
    /// Energy dissipated by contact damping and friction, mass damping and the bearing, J.
    pub dissipated: f64,
    /// The dissipation's parts: mass damping, contact friction, contact damping, bearing, J.
    pub dissipated_parts: [f64; 4],
    /// Outer radius after inflation (crown), m.
    pub inflated_radius: f64,
    pub eval: Evaluation,
    contact_on: bool,
    /// The arresting cable's load on the tire for the coming sub-steps:
    /// forces on tread nodes ([`Model::place_cable_load`]).
    #[serde(default)]
    pub cable_load: Vec<(usize, Vector3<f64>)>,
    /// The deck at the coming sub-step (set by the unit before
    /// [`Model::advance`]); the tread meets the plane z = deck_height of
    /// its surface frame, with velocities relative to the deck's.
    #[serde(default)]
    pub deck: DeckFrame,
    /// The tread's load on the deck over the macro step.
    #[serde(default)]
    pub deck_reaction: DeckReaction,
}

fn error(message: String) -> UnitError {
    UnitError::new(message)
}

impl Model {
    /// Builds, inflates and places the tire at the axle pose `k`. The
    /// data book's outside diameter is the inflated tire's, so the mesh is
    /// moulded smaller by the growth a first inflation measures and
    /// inflated again: the inflated crown then sits at the sheet's radius to
    /// a small fraction of the growth (the growth barely depends on the
    /// radius).
    pub fn new(p: TireFeParameters, k: &Kinematics) -> Result<Self, UnitError> {
        Self::on_deck(p, k, DeckFrame::STILL)
    }

    /// As [`Model::new`], over the deck `deck` (the start's depth check is
    /// against its surface).
    pub fn on_deck(p: TireFeParameters, k: &Kinematics, deck: DeckFrame) -> Result<Self, UnitError> {
        let target = p.mesh.radius;
        let first = Self::inflated(p.clone(), None, GROWTH_RESIDUAL)?;
        let growth = first.inflated_radius - target;
        let mut moulded = p;
        if growth.abs() > 1e-5 {
            moulded.mesh.radius = target - growth;
        }
        // Started from the first inflation's displacements (the same mesh
        // topology on a slightly smaller mould), the second converges in
        // 64-83 % of the sub-steps a cold start takes.
        let mut model = Self::inflated(moulded, Some(&first), INFLATION_RESIDUAL)?;
        model.set_spectral_step()?;
        // The rim's share of the whole wheel's inertia: what the mesh (its
        // nodes about the spin axis, in the inflated wheel frame) leaves.
        let mesh_inertia: f64 = (0..model.x.len())
            .filter(|&a| !model.mesh.on_rim[a])
            .map(|a| model.mass[a] * model.wheel[a].x.hypot(model.wheel[a].z).powi(2))
            .sum();
        model.p.wheel_inertia = model.p.total_wheel_inertia - mesh_inertia;
        if model.p.wheel_inertia < 0.05 * model.p.total_wheel_inertia {
            return Err(error(format!(
                "parameter \"wheel_inertia\" = {} kg.m2: expected the whole wheel's polar inertia, above the \
                 meshed tire's own {mesh_inertia:.3} kg.m2 by at least 5 % (the rim, hub and brake)",
                model.p.total_wheel_inertia
            )));
        }
        model.deck = deck;
        model.place(k);
        // A tread already deep in the deck would meet the full penalty
        // stiffness at once and crush the elements in the first sub-step.
        let depth = model
            .mesh
            .tread
            .iter()
            .map(|&(a, _)| model.p.deck_height - model.deck.to_local(&model.x[a]).z)
            .fold(0.0, f64::max);
        if depth > MAX_INITIAL_PENETRATION {
            return Err(error(format!(
                "the inflated tire starts {:.1} mm into the deck (axle.r[3] = {} m, inflated radius {:.4} m, \
                 deck_height {} m): expected the axle at least the inflated radius above the deck; start it \
                 above and let the master lower it",
                1e3 * depth,
                k.r.z,
                model.inflated_radius,
                model.p.deck_height
            )));
        }
        Ok(model)
    }

    /// Builds the mesh of `p` and inflates it in the wheel frame until its
    /// residual is below `residual` ([`INFLATION_RESIDUAL`]), from the
    /// inflated displacements of `warm` (a model of the same mesh counts)
    /// if given. The step is the bound's until [`Model::set_spectral_step`].
    fn inflated(p: TireFeParameters, warm: Option<&Model>, residual: f64) -> Result<Self, UnitError> {
        let mesh = Mesh::build(p.mesh, p.carcass_meridional, p.carcass_circumferential).map_err(|e| {
            error(format!(
                "parameters \"tread_thickness\"/\"sidewall_thickness\"/\"rim_width\": the section gives an inverted \
                 element ({e:?}); expected thinner rubber or a wider section"
            ))
        })?;
        let n = mesh.positions.len();
        let (mu, _) = p.material.lame();
        let lumped = stable_step::lump(&mesh, p.density, p.material.p_wave_modulus(), p.target_step);
        let mass = lumped.mass;
        let hourglass_stiffness = mesh.hexahedra.iter().map(|h| h.hourglass_stiffness(p.hourglass, mu)).collect();
        let stable_step = (SAFETY_FACTOR * lumped.critical_step).min(p.max_substep);
        let contact_stiffness =
            mesh.tread.iter().map(|&(a, _)| p.contact_penalty_factor * mass[a] / stable_step.powi(2)).collect();
        let wheel = mesh.positions.clone();
        let ntread = mesh.tread.len();
        // Wall nodes that start inside the flange cylinder (beside the
        // beads) are the rim's neighbours, not a bottoming tire: left out.
        let outside_flange = |a: usize| mesh.positions[a].x.hypot(mesh.positions[a].z) > p.flange_radius;
        let mut inner: Vec<usize> =
            mesh.cavity.iter().flatten().copied().filter(|&a| !mesh.on_rim[a] && outside_flange(a)).collect();
        inner.sort_unstable();
        inner.dedup();
        let inner = inner.into_iter().map(|a| (a, p.contact_penalty_factor * mass[a] / stable_step.powi(2))).collect();
        let mut model = Self {
            x: mesh.positions.clone(),
            v: vec![Vector3::zeros(); n],
            f: vec![Vector3::zeros(); n],
            mass,
            tire_mass: lumped.physical,
            added_mass: lumped.added,
            hourglass_stiffness,
            wheel,
            contact_stiffness,
            inner,
            tangential: vec![TangentialState::default(); ntread],
            gas: Gas {
                exponent: p.gas_exponent,
                ambient: p.ambient_pressure,
                pressure0: p.inflation_pressure + p.ambient_pressure,
                volume0: 1.0,
            },
            stable_step,
            theta: 0.0,
            spin: 0.0,
            previous_step: 0.0,
            carried_velocity: Vector3::zeros(),
            strain0: 0.0,
            dissipated: 0.0,
            dissipated_parts: [0.0; 4],
            inflated_radius: p.mesh.radius,
            eval: Evaluation::default(),
            contact_on: false,
            cable_load: Vec::new(),
            deck: DeckFrame::STILL,
            deck_reaction: DeckReaction::default(),
            mesh,
            p,
        };
        if let Some(w) = warm.filter(|w| w.x.len() == model.x.len()) {
            for (a, x) in model.x.iter_mut().enumerate() {
                if !model.mesh.on_rim[a] {
                    *x += w.x[a] - w.mesh.positions[a];
                }
            }
        }
        model.inflate(residual)?;
        Ok(model)
    }

    /// The run's step: the inflated tire's own spectrum with the contact
    /// and bottoming springs (whose stiffness stays the bound step's).
    fn set_spectral_step(&mut self) -> Result<(), UnitError> {
        let lambda = self.largest_eigenvalue()?;
        let penalty_omega2 = self.p.contact_penalty_factor / self.stable_step.powi(2);
        self.stable_step = stable_step::spectral_step(lambda, penalty_omega2, SAFETY_FACTOR).min(self.p.max_substep);
        Ok(())
    }

    /// Largest eigenvalue of M^-1 K of the free nodes about the current
    /// (inflated, unloaded) shape, 1/s2: K v by central differences of the
    /// nodal forces (elements, cords, gas) at x +- 1e-8 v, with the mass
    /// damping off; the state is left as it was.
    fn largest_eigenvalue(&mut self) -> Result<f64, UnitError> {
        let at_rest =
            Kinematics { r: Vector3::zeros(), q: UnitQuaternion::identity(), v: Vector3::zeros(), w: Vector3::zeros() };
        let eps = 1e-8;
        let x0 = self.x.clone();
        let (mass, free): (Vec<f64>, Vec<bool>) =
            (self.mass.clone(), self.mesh.on_rim.iter().map(|&rim| !rim).collect());
        let (alpha, dissipated, parts) = (self.p.mass_damping, self.dissipated, self.dissipated_parts);
        self.p.mass_damping = 0.0;
        let lambda = stable_step::largest_eigenvalue(&mass, &free, stable_step::POWER_ITERATIONS, |v, kv| {
            for (a, x) in self.x.iter_mut().enumerate() {
                *x = x0[a] + v[a] * eps;
            }
            self.forces(&at_rest, self.stable_step)?;
            kv.copy_from_slice(&self.f);
            for (a, x) in self.x.iter_mut().enumerate() {
                *x = x0[a] - v[a] * eps;
            }
            self.forces(&at_rest, self.stable_step)?;
            for (k, f) in kv.iter_mut().zip(&self.f) {
                *k = (*f - *k) / (2.0 * eps);
            }
            Ok(())
        });
        self.x = x0;
        self.p.mass_damping = alpha;
        (self.dissipated, self.dissipated_parts) = (dissipated, parts);
        self.forces(&at_rest, self.stable_step)?;
        lambda
    }

    /// Damped inflation at constant pressure about a fixed rim, in the wheel
    /// frame, for at most `inflation_time` and until the largest free-node
    /// force is below `residual` times the largest the pressure puts on a
    /// node of the moulded shape (checked every [`RESIDUAL_CHECK`]
    /// sub-steps); then the gas amount is fixed at the inflated volume.
    fn inflate(&mut self, residual: f64) -> Result<(), UnitError> {
        let at_rest =
            Kinematics { r: Vector3::zeros(), q: UnitQuaternion::identity(), v: Vector3::zeros(), w: Vector3::zeros() };
        let mut pressure_force = vec![Vector3::zeros(); self.x.len()];
        cavity::add_pressure_forces(
            &self.mesh.cavity,
            &self.mesh.positions,
            &Vector3::zeros(),
            self.p.inflation_pressure,
            &mut pressure_force,
        );
        let tolerance = residual * pressure_force.iter().map(|f| f.norm()).fold(0.0, f64::max);
        self.gas.volume0 = cavity::volume(&self.mesh.cavity, &self.x, &Vector3::zeros());
        let steps = (self.p.inflation_time / self.stable_step).ceil() as usize;
        let damping = self.p.mass_damping;
        self.p.mass_damping = INFLATION_DAMPING;
        // Constant pressure (exponent 0) while the tire takes its inflated shape.
        let gas = self.gas;
        self.gas.exponent = 0.0;
        self.forces(&at_rest, self.stable_step)?;
        for i in 1..=steps {
            self.advance(self.stable_step, &at_rest, 0.0)?;
            if i % RESIDUAL_CHECK == 0 && self.largest_free_force() < tolerance {
                break;
            }
        }
        self.p.mass_damping = damping;
        self.gas = gas;
        self.gas.volume0 = cavity::volume(&self.mesh.cavity, &self.x, &Vector3::zeros());
        self.forces(&at_rest, self.stable_step)?;
        self.strain0 = self.eval.strain;
        self.inflated_radius =
            self.mesh.mid_rings[0].iter().map(|&a| self.x[a].x.hypot(self.x[a].z)).fold(0.0, f64::max);
        self.wheel.clone_from(&self.x);
        self.previous_step = 0.0;
        self.dissipated = 0.0;
        self.dissipated_parts = [0.0; 4];
        Ok(())
    }

    /// The largest force on a free node at the last evaluation, N.
    fn largest_free_force(&self) -> f64 {
        self.f.iter().zip(&self.mesh.on_rim).filter(|(_, rim)| !**rim).map(|(f, _)| f.norm()).fold(0.0, f64::max)
    }

    /// Moves the inflated tire (positions in the wheel frame) to the pose `k`
    /// with the rigid velocity field of the axle and the initial spin.
    fn place(&mut self, k: &Kinematics) {
        let axis = k.q * Vector3::y();
        self.spin = self.p.initial_spin + k.w.dot(&axis);
        let w_abs = self.absolute_angular_velocity(k);
        for a in 0..self.x.len() {
            self.x[a] = k.r + k.q * self.wheel[a];
            self.v[a] = k.v + w_abs.cross(&(self.x[a] - k.r));
        }
        self.carried_velocity = k.v;
        self.contact_on = true;
        self.tangential.iter_mut().for_each(|s| *s = TangentialState::default());
    }

    fn absolute_angular_velocity(&self, k: &Kinematics) -> Vector3<f64> {
        let axis = k.q * Vector3::y();
        k.w + axis * (self.spin - k.w.dot(&axis))
    }

    /// Evaluates the nodal forces at the current positions into `f` and `eval`.
    pub fn forces(&mut self, k: &Kinematics, dt: f64) -> Result<(), UnitError> {
        let w_abs = self.absolute_angular_velocity(k);
        let f = &mut self.f;
        let x = &self.x;
        f.iter_mut().for_each(|v| *v = Vector3::zeros());
        let mut e = Evaluation::default();
        for (i, h) in self.mesh.hexahedra.iter().enumerate() {
            let energy = h.add_forces(x, &self.p.material, self.hourglass_stiffness[i], f).ok_or_else(|| {
                error(format!("hexahedron {i} inverted (det F <= 0): the tire is crushed or the sub-step is unstable"))
            })?;
            e.strain += energy.strain + energy.hourglass;
        }
        for c in &self.mesh.cords {
            let [a, b] = c.nodes;
            let d = x[b] - x[a];
            let l = d.norm();
            let t = c.axial_stiffness * (l - c.length) / c.length;
            f[a] += d * (t / l);
            f[b] -= d * (t / l);
            e.strain += 0.5 * c.axial_stiffness * (l - c.length).powi(2) / c.length;
        }
        e.volume = cavity::volume(&self.mesh.cavity, x, &k.r);
        if e.volume.is_nan() || e.volume <= 0.0 {
            return Err(error(format!("cavity volume {} m3 is not positive: the mesh folded", e.volume)));
        }
        e.pressure = self.gas.gauge_pressure(e.volume);
        cavity::add_pressure_forces(&self.mesh.cavity, x, &k.r, e.pressure, f);
        let alpha = self.p.mass_damping;
        let mut damping_power = 0.0;
        // The damper acts between each node and the rim's rigid motion: its
        // reaction goes to the rim (force and moment), or the damper would
        // push the tire against nothing and the axle work would not balance.
        let (mut reaction, mut reaction_moment) = (Vector3::zeros(), Vector3::zeros());
        if alpha > 0.0 {
            for a in 0..x.len() {
                if !self.mesh.on_rim[a] {
                    let rel = self.v[a] - k.v - w_abs.cross(&(x[a] - k.r));
                    let d = rel * (alpha * self.mass[a]);
                    f[a] -= d;
                    reaction += d;
                    reaction_moment += (x[a] - k.r).cross(&d);
                    damping_power += alpha * self.mass[a] * rel.norm_squared();
                }
            }
        }
        let mut parts = [damping_power * dt, 0.0, 0.0, 0.0];
        if self.contact_on {
            let normal = nalgebra::Unit::new_unchecked(self.deck.normal());
            for (t, &(a, area)) in self.mesh.tread.iter().enumerate() {
                let gap = self.deck.to_local(&x[a]).z - self.p.deck_height;
                if gap >= 0.0 && self.tangential[t] == TangentialState::default() {
                    continue;
                }
                let law = PenaltyContact {
                    normal: NormalLaw {
                        stiffness: self.contact_stiffness[t],
                        thickness: f64::INFINITY,
                        thickness_factor: 1.0,
                        damping_ratio: self.p.contact_damping_ratio,
                    },
                    friction: self.p.friction,
                    poisson_ratio: self.p.poisson_ratio,
                    tension_cutoff: true,
                };
                let relative_velocity = self.v[a] - self.deck.velocity_at(&x[a]);
                let point = ContactPoint { gap, normal, relative_velocity, mass: self.mass[a] };
                let c = law.evaluate(&point, dt, &mut self.tangential[t]);
                if c.normal > 0.0 || c.tangential != Vector3::zeros() {
                    f[a] += c.force;
                    self.deck_reaction.add(&self.deck, &x[a], &c.force, dt);
                    e.contact_force += c.force;
                    e.contact_nodes += 1;
                    e.contact_area += area;
                    e.contact_pressure_moment += c.normal * c.normal / area;
                    e.contact_elastic += c.elastic_energy;
                    parts[1] += c.friction_work;
                    parts[2] -= c.viscous * relative_velocity.dot(&normal) * dt;
                }
            }
        }
        // Bottoming: the cavity's wall meets the rim's flange tips, the
        // cylinder of the flange radius between the flanges (the rim well
        // below it is not modelled: only the tips stop a crushed tire).
        // Frictionless penalty; the reaction goes to the rim.
        let axis = k.q * Vector3::y();
        let half_rim = 0.5 * self.p.mesh.rim_width;
        for &(a, stiffness) in &self.inner {
            let d = x[a] - k.r;
            let along = d.dot(&axis);
            if along.abs() > half_rim {
                continue;
            }
            let radial = d - axis * along;
            let r = radial.norm();
            let gap = r - self.p.flange_radius;
            if gap < 0.0 && r > 0.0 {
                let force = radial * (-stiffness * gap / r);
                f[a] += force;
                reaction -= force;
                reaction_moment -= d.cross(&force);
                e.contact_elastic += 0.5 * stiffness * gap * gap;
                e.rim_contact_force += -stiffness * gap;
            }
        }
        for &(a, force) in &self.cable_load {
            f[a] += force;
        }
        self.dissipated += parts.iter().sum::<f64>();
        for (total, part) in self.dissipated_parts.iter_mut().zip(parts) {
            *total += part;
        }
        e.rim_force = reaction;
        e.rim_moment = reaction_moment;
        for a in 0..x.len() {
            if self.mesh.on_rim[a] {
                e.rim_force += f[a];
                e.rim_moment += (x[a] - k.r).cross(&f[a]);
            }
        }
        self.eval = e;
        Ok(())
    }

    /// Puts the cable's load on the wheel (force `f`, moment `m` about the
    /// wheel centre, N and N.m) on the tread, as the pendant lies: across
    /// the tread's width, on the ring of tread nodes nearest where the
    /// force's line of action enters the tire (the cable presses from
    /// outside) and the ring beside it, shared between the two by their
    /// distances to the line (so the load moves smoothly as the wheel turns)
    /// and over each ring's crown by the nodes' areas. The tread, carcass and gas
    /// carry it to the rim as they carry the deck's load. Returns the moment
    /// those forces do not make about the centre, for the rim. No force:
    /// nothing on the tread, all of `m` to the rim.
    pub fn place_cable_load(&mut self, k: &Kinematics, f: Vector3<f64>, m: Vector3<f64>) -> Vector3<f64> {
        self.cable_load.clear();
        let f2 = f.norm_squared();
        if f2 < 1e-12 {
            return m;
        }
        let dir = f / f2.sqrt();
        let through = k.r + f.cross(&m) / f2;
        let distance = |a: usize| {
            let r = self.x[a] - through;
            let along = r.dot(&dir);
            ((r.norm_squared() - along * along).max(0.0).sqrt(), along)
        };
        let tread = &self.mesh.tread;
        let pick = |entering_only: bool| {
            (0..tread.len())
                .filter(|&t| !entering_only || distance(tread[t].0).1 <= 0.0)
                .min_by(|&a, &b| distance(tread[a].0).0.total_cmp(&distance(tread[b].0).0))
        };
        let t = pick(true).or_else(|| pick(false)).expect("a tire has tread nodes");
        let per_ring = self.mesh.spec.across - 1;
        let rings = tread.len() / per_ring;
        let ring_distance = |ring: usize| {
            tread[ring * per_ring..(ring + 1) * per_ring]
                .iter()
                .map(|&(a, _)| distance(a).0)
                .fold(f64::INFINITY, f64::min)
        };
        let ring = t / per_ring;
        let (before, after) = ((ring + rings - 1) % rings, (ring + 1) % rings);
        let other = if ring_distance(before) < ring_distance(after) { before } else { after };
        let (d_near, d_other) = (ring_distance(ring), ring_distance(other));
        let near_share = if d_near + d_other > 0.0 { d_other / (d_near + d_other) } else { 1.0 };
        // The pendant is straight across the tread, so it bears on the crown:
        // the ring's nodes within a tenth of the section height of its
        // outermost one.
        let axis = k.q * Vector3::y();
        let radial = |a: usize| {
            let d = self.x[a] - k.r;
            (d - axis * d.dot(&axis)).norm()
        };
        let depth = 0.1 * (self.p.mesh.radius - self.p.mesh.rim_radius);
        let mut moment = m;
        for (r, share) in [(ring, near_share), (other, 1.0 - near_share)] {
            let nodes = &tread[r * per_ring..(r + 1) * per_ring];
            let outer = nodes.iter().map(|&(a, _)| radial(a)).fold(0.0, f64::max);
            let crown: Vec<(usize, f64)> = nodes.iter().copied().filter(|&(a, _)| radial(a) >= outer - depth).collect();
            let area: f64 = crown.iter().map(|&(_, a)| a).sum();
            for (a, node_area) in crown {
                let force = f * (share * node_area / area);
                moment -= (self.x[a] - k.r).cross(&force);
                self.cable_load.push((a, force));
            }
        }
        moment
    }

    /// One sub-step of `dt` to the kinematics `k` at its end, with the
    /// cable's torque about the spin axis (N.m); the forces at the start
    /// must be in `f` (from [`Model::forces`]). Ends with the forces at the
    /// new positions. Returns the bearing's torque on the rim, N.m.
    pub fn advance(&mut self, dt: f64, k: &Kinematics, cable_torque: f64) -> Result<f64, UnitError> {
        let h = 0.5 * (self.previous_step + dt);
        let axis = k.q * Vector3::y();
        let torque = self.eval.rim_moment.dot(&axis) + cable_torque;
        let inertia = self.p.wheel_inertia;
        let trial = self.spin + h * torque / inertia - k.w.dot(&axis);
        let stop = self.p.bearing_friction_torque * h / inertia;
        let omega = if trial.abs() <= stop { 0.0 } else { trial - stop.copysign(trial) };
        let bearing = inertia * (omega - trial) / h;
        self.dissipated += -bearing * omega * dt;
        self.dissipated_parts[3] += -bearing * omega * dt;
        self.spin = omega + k.w.dot(&axis);
        let carried = k.v - self.carried_velocity;
        self.carried_velocity = k.v;
        for a in 0..self.x.len() {
            if !self.mesh.on_rim[a] {
                self.v[a] += carried + self.f[a] * (h / self.mass[a]);
                self.x[a] += self.v[a] * dt;
            }
        }
        self.theta += dt * omega;
        let pose = k.q * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), self.theta);
        let w_abs = self.absolute_angular_velocity(k);
        for a in 0..self.x.len() {
            if self.mesh.on_rim[a] {
                self.x[a] = k.r + pose * self.wheel[a];
                self.v[a] = k.v + w_abs.cross(&(self.x[a] - k.r));
            }
        }
        self.previous_step = dt;
        self.forces(k, dt)?;
        Ok(bearing)
    }

    /// Kinetic energy of the rim's spin and of the tire relative to the wheel centre, J.
    pub fn spin_kinetic_energy(&self, k: &Kinematics) -> f64 {
        let tire: f64 = (0..self.x.len())
            .filter(|&a| !self.mesh.on_rim[a])
            .map(|a| 0.5 * self.mass[a] * (self.v[a] - k.v).norm_squared())
            .sum();
        0.5 * self.p.wheel_inertia * self.spin * self.spin + tire
    }

    /// Elastic energy relative to the inflated unloaded tire (rubber,
    /// hourglass, cords, contact springs, gas), J.
    pub fn elastic_energy(&self) -> f64 {
        self.eval.strain - self.strain0 + self.eval.contact_elastic + self.gas.energy(self.eval.volume)
    }
}

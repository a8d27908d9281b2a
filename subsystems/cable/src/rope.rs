//! The pendant as a chain of 3-DoF lumped masses: tension-only axial springs
//! (both levels) and, for `cable-fe`, discrete bending springs, integrated by
//! the explicit central difference (seed eq. 1, section 3).
//!
//! Axial: element e between nodes e and e+1 with rest length L_e carries the
//! tension T_e = EA (l_e - L_e) / L_e when l_e > L_e, else 0 (a rope takes no
//! compression); stored energy EA (l_e - L_e)^2 / (2 L_e).
//!
//! Bending (the "equivalent discrete rod" of issue 6): at each interior node
//! i the second difference b_i = x_{i-1} - 2 x_i + x_{i+1} stores
//! EI |b_i|^2 / (2 L^3), the energy EI kappa^2 / 2 of the Euler-Bernoulli beam
//! over one element with kappa = |b_i| / L^2. It is invariant under rigid
//! motions (|b_i| is), zero on a straight, evenly stretched chain, linear in
//! x (so exactly conservative), and its dispersion is the continuum's
//! omega^2 = (T k^2 + EI k^4) / m up to the lattice's O((kL)^2) terms. Unlike
//! the 6-DoF co-rotational beam of tailhook-mechanics it needs no rotations
//! per node, which is what makes 1e8 element updates per second possible; a
//! rope's torsion is not modelled (nothing here drives it).
//!
//! Axial damping (optional): a dashpot c_e = 2 xi_a sqrt(k_e m_r) in
//! parallel with each taut element, xi_a the damping ratio of the element's
//! own (highest) mode. It stands for the rope's inter-wire friction and,
//! numerically, takes out the ringing a slack element makes when it snaps
//! taut within one step (explicit integration overshoots such a snap by up
//! to the relative node speed times dt, and with strains of a few per cent
//! that energy error grows: a pluck of 3.8 % strain released from rest is
//! unstable at 0.9 of the bar step without it). Its ratio falls with the
//! wave number: xi(k) = xi_a sin(k L / 2), so waves of 20 elements and more
//! see under 0.16 xi_a. Lagged (half-step) velocity: the step limit becomes
//! (2 / omega)(sqrt(1 + xi_a^2) - xi_a), 0.95 of it at xi_a = 0.05.
//!
//! Integration: the half-step velocity form of tailhook-mechanics'
//! `CentralDifference`, specialised to translations, with centred
//! mass-proportional damping (stable for omega dt < 2 whatever alpha):
//! v_{n+1/2} = ((1 - alpha h/2) v_{n-1/2} + h f_n / m) / (1 + alpha h/2),
//! h = (dt_{n-1} + dt_n) / 2, x_{n+1} = x_n + dt_n v_{n+1/2}. Nodes with
//! zero inverse mass are held: they keep their velocity and move with it
//! (at rest: the sheave ends; moving: a kinematic driver in the tests).

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use tailhook_mechanics::central_difference::SAFETY_FACTOR;

/// The chain's state and constants.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Rope {
    /// Node positions, deck frame, m.
    pub x: Vec<Vector3<f64>>,
    /// Node velocities at the last half step, m/s.
    pub v: Vec<Vector3<f64>>,
    /// Lumped node masses, kg.
    pub mass: Vec<f64>,
    /// 1 / mass, 1/kg; 0 for a held node.
    pub inv_mass: Vec<f64>,
    /// Element rest lengths, m (change them with [`Rope::set_rest`]).
    pub rest: Vec<f64>,
    /// Element stiffnesses EA / L_e, N/m.
    pub stiffness: Vec<f64>,
    /// Constant node loads (gravity), N, that [`Rope::internal_forces`]
    /// starts from.
    pub base_load: Vec<Vector3<f64>>,
    /// Axial stiffness EA, N.
    pub ea: f64,
    /// Bending stiffness EI, N.m2 (0: no bending, the `cable-string` level).
    pub ei: f64,
    /// Per node i, from the rest lengths l_(i-1), l_i at construction:
    /// (1 / l_(i-1), 1 / l_i, EI / L_i) with L_i their mean. The bending
    /// energy at i is EI / (2 L_i) |d_i|^2 with d_i = (x_(i+1) - x_i) / l_i -
    /// (x_i - x_(i-1)) / l_(i-1), the change of the stretched tangent (the
    /// curvature times L_i): on a uniform chain EI / (2 L^3) |x_(i-1) - 2 x_i
    /// + x_(i+1)|^2, and zero on a straight chain of unequal elements too.
    pub bend: Vec<[f64; 3]>,
    /// Axial damping ratio xi_a of each element's own mode, 1 (0: none).
    pub damping_ratio: f64,
    /// Element dampers c_e = 2 xi_a sqrt(k_e m_r), N.s/m (k_e = EA / L_e,
    /// m_r the reduced mass of the element's nodes).
    pub damper: Vec<f64>,
    /// Power the element dampers took out over the last step, W: their
    /// forces of [`Rope::internal_forces`] times the step's centred
    /// velocities, known after [`Rope::step`] (the half-step velocities the
    /// forces were evaluated with overstate it wherever the chain rings near
    /// its highest frequency, where consecutive half-step velocities have
    /// opposite signs).
    #[serde(skip)]
    pub damper_power: f64,
    /// Each element's damper force on its left node, N (minus it on the right).
    #[serde(skip)]
    pub damper_force: Vec<Vector3<f64>>,
    /// The last step's centred node velocities, m/s.
    #[serde(skip)]
    pub centred_velocity: Vec<Vector3<f64>>,
    /// Axis-aligned box around the node positions, m (lower, upper
    /// corner): the broad phase that lets a contact far from the whole
    /// pendant skip its node loop. Kept by [`Rope::step`] and
    /// [`Rope::ensure_scratch`].
    #[serde(skip)]
    pub bounds: [Vector3<f64>; 2],
    /// Interior nodes that carry a bending spring: lo..hi.
    pub bend_range: (usize, usize),
    /// Nodes lo..=hi whose bending springs are off for now: where the
    /// pendant passes over the hook's throat (contact/throat.rs), whose
    /// radius, not the chain, sets the bend there.
    #[serde(default)]
    pub bend_skip: Option<(usize, usize)>,
    /// Node loads of the current step (filled by the caller after
    /// [`Rope::internal_forces`]), N.
    #[serde(skip)]
    pub force: Vec<Vector3<f64>>,
    /// Element tensions of the last [`Rope::internal_forces`], N.
    #[serde(skip)]
    pub tension: Vec<f64>,
    /// The previous step, s (0 before the first).
    pub previous_step: f64,
    /// The longest interior element (all but the two end elements, which
    /// carry the lead to the sheaves and the payout) at the last
    /// [`Rope::internal_forces`], m: between nodes 1 and n - 2 no node lies
    /// further than k of these from the node k places before it, which lets
    /// a contact skip runs of far elements.
    #[serde(skip)]
    pub longest_element: f64,
}

impl Rope {
    /// A straight chain of `elements` equal elements from `a` to `b` whose
    /// rest length makes the tension `pretension` there; mass per unstretched
    /// metre `m`, EA `ea` and bending stiffness `ei` (N.m2, 0 for none).
    /// Both end nodes are held.
    pub fn straight(
        a: Vector3<f64>,
        b: Vector3<f64>,
        elements: usize,
        ea: f64,
        m: f64,
        ei: f64,
        pretension: f64,
    ) -> Self {
        assert!(elements >= 2, "a rope needs at least two elements");
        let x = (0..=elements).map(|i| a + (b - a) * (i as f64 / elements as f64)).collect();
        Self::through(x, ea, m, ei, pretension)
    }

    /// A chain through the points `x` whose element rest lengths make the
    /// tension `pretension` in that shape; masses lumped from the rest
    /// lengths (half an element to each node); both end nodes held.
    pub fn through(x: Vec<Vector3<f64>>, ea: f64, m: f64, ei: f64, pretension: f64) -> Self {
        let n = x.len();
        assert!(n >= 3, "a rope needs at least two elements");
        let rest: Vec<f64> = (0..n - 1).map(|e| (x[e + 1] - x[e]).norm() / (1.0 + pretension / ea)).collect();
        let mut mass = vec![0.0; n];
        for (e, l) in rest.iter().enumerate() {
            mass[e] += 0.5 * m * l;
            mass[e + 1] += 0.5 * m * l;
        }
        let mut inv_mass: Vec<f64> = mass.iter().map(|m| 1.0 / m).collect();
        inv_mass[0] = 0.0;
        inv_mass[n - 1] = 0.0;
        let mut bend = vec![[0.0; 3]; n];
        for i in 1..n - 1 {
            let (l, r) = (rest[i - 1], rest[i]);
            bend[i] = [1.0 / l, 1.0 / r, ei / (0.5 * (l + r))];
        }
        Self {
            v: vec![Vector3::zeros(); n],
            mass,
            inv_mass,
            ea,
            ei,
            bend,
            bend_range: (1, n - 1),
            bend_skip: None,
            force: vec![Vector3::zeros(); n],
            tension: vec![0.0; rest.len()],
            damping_ratio: 0.0,
            damper: vec![0.0; rest.len()],
            damper_power: 0.0,
            damper_force: vec![Vector3::zeros(); rest.len()],
            centred_velocity: vec![Vector3::zeros(); n],
            bounds: bounding_box(&x),
            stiffness: rest.iter().map(|l| ea / l).collect(),
            base_load: vec![Vector3::zeros(); n],
            rest,
            x,
            previous_step: 0.0,
            longest_element: f64::INFINITY,
        }
    }

    /// Sets the axial damping ratio and recomputes every element damper.
    pub fn set_damping_ratio(&mut self, xi: f64) {
        self.damping_ratio = xi;
        for e in 0..self.rest.len() {
            self.update_damper(e);
        }
    }

    /// Sets element `e`'s rest length (m) with its stiffness and damper.
    pub fn set_rest(&mut self, e: usize, length: f64) {
        self.rest[e] = length;
        self.stiffness[e] = self.ea / length;
        self.update_damper(e);
    }

    /// Sets the axial stiffness EA (N) with every element's stiffness and
    /// damper, the rest lengths kept.
    pub fn set_axial_stiffness(&mut self, ea: f64) {
        self.ea = ea;
        for e in 0..self.rest.len() {
            self.set_rest(e, self.rest[e]);
        }
    }

    /// Sets the constant load of gravity `g` (m/s2, along -z) on every node.
    pub fn set_gravity(&mut self, g: f64) {
        for (b, m) in self.base_load.iter_mut().zip(&self.mass) {
            *b = Vector3::new(0.0, 0.0, -m * g);
        }
    }

    /// Recomputes element `e`'s damper (after its rest length changed).
    fn update_damper(&mut self, e: usize) {
        let (a, b) = (self.mass[e], self.mass[e + 1]);
        let reduced = a * b / (a + b);
        self.damper[e] = 2.0 * self.damping_ratio * (self.ea / self.rest[e] * reduced).sqrt();
    }

    pub fn nodes(&self) -> usize {
        self.x.len()
    }

    pub fn elements(&self) -> usize {
        self.rest.len()
    }

    /// Recomputes the bounding box (after the nodes were moved from outside).
    pub fn refresh_bounds(&mut self) {
        self.bounds = bounding_box(&self.x);
    }

    /// Restores the scratch arrays after deserialization.
    pub fn ensure_scratch(&mut self) {
        if self.force.len() != self.x.len() || self.tension.len() != self.rest.len() {
            self.force.resize(self.x.len(), Vector3::zeros());
            self.tension.resize(self.rest.len(), 0.0);
        }
        if self.damper_force.len() != self.rest.len() || self.centred_velocity.len() != self.x.len() {
            self.damper_force.resize(self.rest.len(), Vector3::zeros());
            self.centred_velocity.resize(self.x.len(), Vector3::zeros());
            self.bounds = bounding_box(&self.x);
        }
    }

    /// Resets the loads to the constant loads plus the element forces at
    /// the current positions, and records the element tensions.
    ///
    /// One sweep over the elements: each element's force goes to its left
    /// node (whose sum is then complete) and is carried to the right node,
    /// so every node's load is written once; one square root and one
    /// division per element.
    pub fn internal_forces(&mut self) {
        self.ensure_scratch();
        let n = self.x.len();
        let x = &self.x[..n];
        let v = &self.v[..n];
        let f = &mut self.force[..n];
        let base = &self.base_load[..n];
        let ne = n - 1;
        let (stiffness, rest, damper, tension) =
            (&self.stiffness[..ne], &self.rest[..ne], &self.damper[..ne], &mut self.tension[..ne]);
        let damper_force = &mut self.damper_force[..ne];
        let damped = self.damping_ratio > 0.0;
        let mut carry = Vector3::zeros();
        let mut longest = 0.0f64;
        for e in 0..ne {
            let d = x[e + 1] - x[e];
            let l = d.norm();
            // Interior: 1 <= e <= ne - 2, in one comparison. A comparison,
            // not f64::max, whose NaN rule costs a branch per element here
            // (a NaN length fails the step anyway: the unit checks the
            // positions after it).
            if e.wrapping_sub(1) < ne - 2 && l > longest {
                longest = l;
            }
            let stretch = l - rest[e];
            let mut fe = Vector3::zeros();
            if stretch > 0.0 {
                let t = stiffness[e] * stretch;
                tension[e] = t;
                let inv_l = 1.0 / l;
                let mut total = t;
                damper_force[e] = Vector3::zeros();
                if damped {
                    // Extension rate from the half-step velocities; the
                    // total stays tension-only.
                    let rate = d.dot(&(v[e + 1] - v[e])) * inv_l;
                    let fd = damper[e] * rate;
                    let fd = if fd < -t { -t } else { fd };
                    damper_force[e] = d * (fd * inv_l);
                    total += fd;
                }
                fe = d * (total * inv_l);
            } else {
                tension[e] = 0.0;
                damper_force[e] = Vector3::zeros();
            }
            f[e] = base[e] + carry + fe;
            carry = -fe;
        }
        f[ne] = base[ne] + carry;
        self.longest_element = longest;
        if self.ei > 0.0 {
            let (lo, hi) = self.bend_range;
            let (skip_lo, skip_hi) = self.bend_skip.unwrap_or((usize::MAX, 0));
            for i in lo..hi {
                if i >= skip_lo && i <= skip_hi {
                    continue;
                }
                let [al, ar, k] = self.bend[i];
                let b = ((x[i + 1] - x[i]) * ar - (x[i] - x[i - 1]) * al) * k;
                f[i - 1] -= b * al;
                f[i] += b * (al + ar);
                f[i + 1] -= b * ar;
            }
        }
    }

    /// One central difference step of `dt` under the loads in `force`, with
    /// mass-proportional damping `alpha` (1/s). Returns the energy the
    /// damping removed, J (the centred velocity times the damping force).
    pub fn step(&mut self, dt: f64, alpha: f64) -> f64 {
        let h = 0.5 * (self.previous_step + dt);
        self.previous_step = dt;
        let n = self.x.len();
        let (x, v, f, w) = (&mut self.x[..n], &mut self.v[..n], &self.force[..n], &self.inv_mass[..n]);
        let vc = &mut self.centred_velocity[..n];
        let (mut lo, mut hi) = (Vector3::repeat(f64::INFINITY), Vector3::repeat(f64::NEG_INFINITY));
        if alpha == 0.0 {
            // A held node (w = 0) keeps its velocity and moves with it.
            for i in 0..n {
                let v0 = v[i];
                v[i] += f[i] * (h * w[i]);
                vc[i] = 0.5 * (v0 + v[i]);
                x[i] += v[i] * dt;
                widen(&mut lo, &mut hi, &x[i]);
            }
            self.bounds = [lo, hi];
            self.damper_power = self.centred_damper_power();
            return 0.0;
        }
        let a = 0.5 * alpha * h;
        let (keep, scale) = ((1.0 - a) / (1.0 + a), h / (1.0 + a));
        let mut damped = 0.0;
        for i in 0..n {
            if w[i] == 0.0 {
                vc[i] = v[i];
                x[i] += v[i] * dt;
            } else {
                let v0 = v[i];
                let v1 = v0 * keep + f[i] * (scale * w[i]);
                vc[i] = 0.5 * (v0 + v1);
                damped += alpha * self.mass[i] * vc[i].norm_squared() * h;
                v[i] = v1;
                x[i] += v1 * dt;
            }
            widen(&mut lo, &mut hi, &x[i]);
        }
        self.bounds = [lo, hi];
        self.damper_power = self.centred_damper_power();
        damped
    }

    /// The element dampers' power with the centred velocities, W.
    fn centred_damper_power(&self) -> f64 {
        if self.damping_ratio == 0.0 {
            return 0.0;
        }
        let vc = &self.centred_velocity;
        self.damper_force.iter().enumerate().map(|(e, fd)| fd.dot(&(vc[e + 1] - vc[e]))).sum()
    }

    /// Kinetic energy with the half-step velocities, J.
    pub fn kinetic_energy(&self) -> f64 {
        self.v
            .iter()
            .zip(&self.inv_mass)
            .zip(&self.mass)
            .filter(|((_, w), _)| **w > 0.0)
            .map(|((v, _), m)| 0.5 * m * v.norm_squared())
            .sum()
    }

    /// Axial strain energy, J.
    pub fn axial_energy(&self) -> f64 {
        (0..self.rest.len())
            .map(|e| {
                let l = (self.x[e + 1] - self.x[e]).norm();
                let s = (l - self.rest[e]).max(0.0);
                0.5 * self.ea * s * s / self.rest[e]
            })
            .sum()
    }

    /// Bending strain energy, J.
    pub fn bending_energy(&self) -> f64 {
        if self.ei == 0.0 {
            return 0.0;
        }
        let (lo, hi) = self.bend_range;
        let x = &self.x;
        let (skip_lo, skip_hi) = self.bend_skip.unwrap_or((usize::MAX, 0));
        (lo..hi)
            .filter(|&i| !(i >= skip_lo && i <= skip_hi))
            .map(|i| {
                let [al, ar, k] = self.bend[i];
                0.5 * k * ((x[i + 1] - x[i]) * ar - (x[i] - x[i - 1]) * al).norm_squared()
            })
            .sum()
    }

    /// Gravitational potential energy m g z of the free nodes, J.
    pub fn gravity_energy(&self, g: f64) -> f64 {
        self.x
            .iter()
            .zip(&self.mass)
            .zip(&self.inv_mass)
            .filter(|(_, w)| **w > 0.0)
            .map(|((x, m), _)| m * g * x.z)
            .sum()
    }

    /// Highest circular frequency bound of the chain alone (Gershgorin over
    /// the lumped stiffness): per node, 2 (k_left + k_right) / m from the
    /// axial springs plus 16 EI / (l^3 m) from the bending stencil
    /// (coefficients 1, -2, 1 convolved: row sum 16), l the shortest
    /// element at the node (exact for a uniform chain, an upper bound on a
    /// graded one), rad/s.
    pub fn max_frequency(&self) -> f64 {
        let mut w2 = 0.0f64;
        let (lo, hi) = self.bend_range;
        for i in 0..self.x.len() {
            if self.inv_mass[i] == 0.0 {
                continue;
            }
            let k_left = if i > 0 { self.ea / self.rest[i - 1] } else { 0.0 };
            let k_right = if i < self.rest.len() { self.ea / self.rest[i] } else { 0.0 };
            let bending = if self.ei > 0.0 && (lo..hi).contains(&i) {
                let [al, ar, _] = self.bend[i];
                16.0 * self.ei * al.max(ar).powi(3)
            } else {
                0.0
            };
            let w = (2.0 * (k_left + k_right) + bending) * self.inv_mass[i];
            w2 = w2.max(w);
        }
        w2.sqrt()
    }

    /// The stable step with `extra_stiffness` (N/m) of contact springs on the
    /// lightest free node, with the solver's safety factor, s.
    pub fn stable_step(&self, extra_stiffness: f64) -> f64 {
        let w_max = self.inv_mass.iter().copied().fold(0.0, f64::max);
        let w = (self.max_frequency().powi(2) + extra_stiffness * w_max).sqrt();
        let xi = self.damping_ratio;
        SAFETY_FACTOR * 2.0 / w * ((1.0 + xi * xi).sqrt() - xi)
    }
}

/// The smallest axis-aligned box around `x`: lower and upper corner, m.
fn bounding_box(x: &[Vector3<f64>]) -> [Vector3<f64>; 2] {
    let lo = x.iter().fold(Vector3::repeat(f64::INFINITY), |a, p| a.inf(p));
    let hi = x.iter().fold(Vector3::repeat(f64::NEG_INFINITY), |a, p| a.sup(p));
    [lo, hi]
}

/// Widens the box (`lo`, `hi`) to hold `p`. Plain comparisons: nalgebra's
/// `inf` / `sup` went through simba's NaN-aware ordering and cost a quarter
/// of [`Rope::step`] (measured with callgrind); a NaN position fails the
/// step anyway.
#[inline(always)]
fn widen(lo: &mut Vector3<f64>, hi: &mut Vector3<f64>, p: &Vector3<f64>) {
    for c in 0..3 {
        if p[c] < lo[c] {
            lo[c] = p[c];
        }
        if p[c] > hi[c] {
            hi[c] = p[c];
        }
    }
}

/// Whether the sphere (`centre`, `radius`) reaches into `bounds`.
pub fn sphere_meets_box(centre: &Vector3<f64>, radius: f64, bounds: &[Vector3<f64>; 2]) -> bool {
    let nearest = centre.sup(&bounds[0]).inf(&bounds[1]);
    (centre - nearest).norm_squared() <= radius * radius
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The broad phase is exact for a box: a sphere beside a face, off an
    /// edge (distance sqrt(2) * 0.5 from the corner line) and inside.
    #[test]
    fn sphere_meets_box_by_the_nearest_point() {
        let b = [Vector3::zeros(), Vector3::new(1.0, 1.0, 1.0)];
        assert!(!sphere_meets_box(&Vector3::new(2.0, 0.5, 0.5), 0.99, &b));
        assert!(sphere_meets_box(&Vector3::new(2.0, 0.5, 0.5), 1.01, &b));
        let edge = Vector3::new(1.5, 1.5, 0.5);
        assert!(!sphere_meets_box(&edge, 0.70, &b) && sphere_meets_box(&edge, 0.71, &b));
        assert!(sphere_meets_box(&Vector3::new(0.5, 0.5, 0.5), 0.0, &b));
    }

    /// A chain of 0.05 m elements between 0.2 m ones, pretensioned (so the
    /// nodes' spacing is not the rest lengths'): straight, its bending
    /// forces vanish (to round-off) and its bending energy is 0; laid on a
    /// circle of radius R it stores EI / (2 R^2) per metre of arc, the
    /// closed form of a bent beam (within 0.5 %: the chords' sagitta).
    #[test]
    fn graded_chain_bends_like_a_beam() {
        let ei = 500.0;
        let ys = crate::model::stations(3.0, 0.05, 0.2, 1.0);
        let steps: Vec<f64> = ys.windows(2).map(|w| w[1] - w[0]).collect();
        assert!(ys[0] == -3.0 && *ys.last().unwrap() == 3.0 && ys.len() == 1 + 40 + 2 * 10);
        assert!(steps.iter().all(|d| (d - 0.05).abs() < 1e-12 || (d - 0.2).abs() < 1e-12));
        let straight: Vec<_> = ys.iter().map(|&y| Vector3::new(0.0, y, 0.1)).collect();
        let mut r = Rope::through(straight, 40e6, 4.4, ei, 5e3);
        r.ensure_scratch();
        r.internal_forces();
        let largest = r.force.iter().skip(1).take(r.nodes() - 2).map(|f| f.norm()).fold(0.0, f64::max);
        assert!(largest < 1e-9, "bending force on a straight graded chain {largest} N");
        assert_eq!(r.bending_energy(), 0.0);
        let radius = 4.0;
        let arc: Vec<_> = ys
            .iter()
            .map(|&y| Vector3::new(radius * (1.0 - (y / radius).cos()), radius * (y / radius).sin(), 0.0))
            .collect();
        let r = Rope::through(arc, 40e6, 4.4, ei, 0.0);
        // Nodes 1..n-1 carry a bending spring: the arc between nodes 1 and
        // n-2 plus half an element beyond each.
        let (lo, hi) = r.bend_range;
        let length: f64 = (lo..hi).map(|i| 0.5 * (r.rest[i - 1] + r.rest[i])).sum();
        let exact = ei / (2.0 * radius * radius) * length;
        let e = r.bending_energy();
        assert!((e / exact - 1.0).abs() < 5e-3, "{e} J vs {exact} J");
    }

    /// The box the step keeps is the nodes' box after the step.
    #[test]
    fn step_keeps_the_bounding_box() {
        let mut r = Rope::straight(Vector3::new(0.0, -1.0, 0.0), Vector3::new(0.0, 1.0, 0.0), 8, 1e6, 1.0, 0.0, 100.0);
        r.ensure_scratch();
        r.v[3] = Vector3::new(0.0, 0.0, 2.0);
        r.internal_forces();
        r.step(1e-3, 0.0);
        assert_eq!(r.bounds, bounding_box(&r.x));
        assert!(r.bounds[1].z > 0.0);
    }
}

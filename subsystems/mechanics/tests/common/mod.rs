//! Shared helpers for the integration tests: straight meshes, the linearized
//! stiffness, and a static solve by dynamic relaxation.

#![allow(dead_code)]

use nalgebra::{DMatrix, UnitQuaternion, Vector3};
use tailhook_mechanics::beam::{add_beam_loads, lumped_masses};
use tailhook_mechanics::central_difference::{CentralDifference, stable_step};
use tailhook_mechanics::rotation::exp_map;
use tailhook_mechanics::{Beam, NodalLoad, NodalMass, NodeState, Section};

/// Steel of the hook (docs/parameters.md, "Arresting hook").
pub const E: f64 = 210e9;
pub const NU: f64 = 0.3;
pub const RHO: f64 = 7850.0;

/// `n` equal elements of `section` from the origin along +x over `length`
/// (m), local y along deck y; nodes at rest with identity orientation.
pub fn straight_mesh(section: Section, length: f64, n: usize) -> (Vec<Beam>, Vec<NodeState>) {
    let nodes: Vec<NodeState> = (0..=n)
        .map(|i| NodeState::at_rest(Vector3::new(length * i as f64 / n as f64, 0.0, 0.0), UnitQuaternion::identity()))
        .collect();
    let beams = (0..n).map(|i| Beam::new([i, i + 1], section, &nodes, &Vector3::y()).unwrap()).collect();
    (beams, nodes)
}

/// Loads on the nodes (element loads plus `external`).
pub fn loads(beams: &[Beam], nodes: &[NodeState], external: &[NodalLoad]) -> Vec<NodalLoad> {
    let mut l = external.to_vec();
    add_beam_loads(beams, nodes, &mut l).unwrap();
    l
}

/// The linearized stiffness K = -d(load)/d(dof) at `nodes` by central
/// differences, over the DoFs of the nodes not in `fixed` (6 per node:
/// translations, then spins in the deck frame), with the matching lumped
/// mass diagonal.
pub fn linearized(beams: &[Beam], nodes: &[NodeState], fixed: &[usize], scale: f64) -> (DMatrix<f64>, Vec<f64>) {
    let masses = lumped_masses(beams, nodes.len()).unwrap();
    let free: Vec<usize> = (0..nodes.len()).filter(|i| !fixed.contains(i)).collect();
    let n = 6 * free.len();
    let mut k = DMatrix::zeros(n, n);
    let zero = vec![NodalLoad::default(); nodes.len()];
    let perturb = |i: usize, d: usize, h: f64| {
        let mut p = nodes.to_vec();
        let mut e = Vector3::zeros();
        e[d % 3] = h;
        if d < 3 {
            p[i].position += e * scale;
        } else {
            p[i].orientation = exp_map(&e) * p[i].orientation;
        }
        p
    };
    let h = 1e-7;
    for (ci, &i) in free.iter().enumerate() {
        for d in 0..6 {
            let lp = loads(beams, &perturb(i, d, h), &zero);
            let lm = loads(beams, &perturb(i, d, -h), &zero);
            let step = if d < 3 { 2.0 * h * scale } else { 2.0 * h };
            for (ri, &j) in free.iter().enumerate() {
                for e in 0..6 {
                    let (p, m) = if e < 3 {
                        (lp[j].force[e], lm[j].force[e])
                    } else {
                        (lp[j].moment[e - 3], lm[j].moment[e - 3])
                    };
                    k[(6 * ri + e, 6 * ci + d)] = -(p - m) / step;
                }
            }
        }
    }
    let mass = free
        .iter()
        .flat_map(|&i| {
            let m = masses[i];
            [m.mass, m.mass, m.mass, m.rotary_inertia, m.rotary_inertia, m.rotary_inertia]
        })
        .collect();
    (k, mass)
}

/// Highest circular frequency, rad/s, of the lumped linearized system.
pub fn omega_max(k: &DMatrix<f64>, mass: &[f64]) -> f64 {
    let n = mass.len();
    let a = DMatrix::from_fn(n, n, |i, j| 0.5 * (k[(i, j)] + k[(j, i)]) / (mass[i] * mass[j]).sqrt());
    a.symmetric_eigenvalues().max().sqrt()
}

/// Static equilibrium under `external` with the nodes in `fixed` held, by
/// dynamic relaxation: central difference with mass damping `alpha` (1/s)
/// at the stable step until the largest nodal velocity is below `v_tol`
/// (m/s) and the residual force below `f_tol` (N), or `max_steps`.
/// Returns the number of steps taken.
pub fn relax(
    beams: &[Beam],
    nodes: &mut [NodeState],
    fixed: &[usize],
    external: &[NodalLoad],
    alpha: f64,
    tol: (f64, f64),
    max_steps: usize,
) -> usize {
    let mut masses = lumped_masses(beams, nodes.len()).unwrap();
    for &i in fixed {
        masses[i] = NodalMass::FIXED;
    }
    let dt = stable_step(beams);
    let mut cd = CentralDifference::new(0.0, alpha);
    for step in 0..max_steps {
        let l = loads(beams, nodes, external);
        if step > 100 {
            let vmax = nodes.iter().map(|n| n.velocity.norm()).fold(0.0, f64::max);
            let rmax = (0..nodes.len()).filter(|i| !fixed.contains(i)).map(|i| l[i].force.norm()).fold(0.0, f64::max);
            if vmax < tol.0 && rmax < tol.1 {
                return step;
            }
        }
        cd.step(dt, nodes, &masses, &l);
    }
    max_steps
}

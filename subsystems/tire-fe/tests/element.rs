//! The hexahedron and the material: patch test and uniaxial tension.

use nalgebra::{Matrix3, Vector3};
use tailhook_tire_fe::hexahedron::{Hexahedron, NATURAL};
use tailhook_tire_fe::material::MooneyRivlin;

const A: f64 = 0.7e6;
const B: f64 = 0.175e6;

/// Nodes of a 2x2x2 patch of the unit cube, every node off the corners
/// moved by a fixed pseudo-random offset of up to 0.08 (distorted elements).
fn patch() -> (Vec<Vector3<f64>>, Vec<Hexahedron>, usize) {
    let id = |i: usize, j: usize, k: usize| (i * 3 + j) * 3 + k;
    let mut x = vec![Vector3::zeros(); 27];
    for i in 0..3 {
        for j in 0..3 {
            for k in 0..3 {
                let n = id(i, j, k);
                let mut p = Vector3::new(i as f64, j as f64, k as f64) * 0.5;
                let corner = [i, j, k].iter().all(|&c| c != 1);
                if !corner {
                    let s = n as f64;
                    let off = Vector3::new((1.7 * s).sin(), (2.3 * s).cos(), (0.9 * s + 1.0).sin()) * 0.08;
                    // Keep boundary nodes on their boundary planes.
                    for (c, idx) in [i, j, k].iter().enumerate() {
                        if *idx == 1 {
                            p[c] += off[c];
                        }
                    }
                }
                x[n] = p;
            }
        }
    }
    let mut hexes = Vec::new();
    for i in 0..2 {
        for j in 0..2 {
            for k in 0..2 {
                let nodes = NATURAL.map(|n| {
                    let o = n.map(|c| if c > 0.0 { 1 } else { 0 });
                    id(i + o[0], j + o[1], k + o[2])
                });
                let xs = nodes.map(|n| x[n]);
                hexes.push(Hexahedron::new(nodes, &xs).unwrap());
            }
        }
    }
    (x, hexes, id(1, 1, 1))
}

/// Patch test: under x = G X + c (a finite strain with rotation) every
/// distorted element has F = G to rounding (1e-12), the hourglass energy is
/// zero (1e-18 J, rounding of q ~ 1e-16 m squared times k), and the interior
/// node is in equilibrium: its force is zero to 1e-9 of the largest nodal force.
#[test]
fn patch_test_constant_strain() {
    let (x0, hexes, interior) = patch();
    let material = MooneyRivlin::new(A, B, 0.49);
    for g in [
        Matrix3::new(1.001, 0.0005, 0.0, 0.0, 0.999, 0.0002, 0.0003, 0.0, 1.0),
        Matrix3::new(1.3, 0.2, -0.1, 0.05, 0.8, 0.15, -0.1, 0.1, 1.1),
    ] {
        let x: Vec<Vector3<f64>> = x0.iter().map(|p| g * p + Vector3::new(3.0, -1.0, 2.0)).collect();
        let mut f = vec![Vector3::zeros(); x.len()];
        for h in &hexes {
            assert!((h.deformation_gradient(&x) - g).abs().max() < 1e-12);
            let k = h.hourglass_stiffness(0.1, 2.0 * (A + B));
            let e = h.add_forces(&x, &material, k, &mut f).unwrap();
            assert!(e.hourglass < 1e-18, "hourglass energy {}", e.hourglass);
        }
        let largest = f.iter().map(|v| v.norm()).fold(0.0, f64::max);
        assert!(largest > 100.0, "a real load: {largest} N");
        assert!(f[interior].norm() < 1e-9 * largest, "interior force {:?}", f[interior]);
    }
}

/// A non-linear field excites the hourglass modes: the control must resist it.
#[test]
fn hourglass_mode_is_resisted() {
    let (x0, hexes, _) = patch();
    let h = &hexes[0];
    let mut x = x0.clone();
    for (a, &n) in h.nodes.iter().enumerate() {
        let s = NATURAL[a];
        x[n].x += 0.01 * s[1] * s[2];
    }
    let material = MooneyRivlin::new(A, B, 0.49);
    let mut f = vec![Vector3::zeros(); x.len()];
    let e = h.add_forces(&x, &material, h.hourglass_stiffness(0.1, 2.0 * (A + B)), &mut f).unwrap();
    assert!(e.hourglass > 0.0);
}

/// Uniaxial stress on one unit cube: stretch lambda along x, the lateral
/// stretch found by bisection so that the lateral faces carry no force.
/// Nominal stress = x-force on the face x = 1 over its unit area, against
/// the closed-form incompressible Mooney-Rivlin 2 (lambda - lambda^-2)
/// (A + B / lambda) at nu = 0.4995 (volume change about 1e-3: its effect on
/// the stress is well below 1 %, the tolerance), and the lateral stretch
/// against lambda^-1/2 within 1 %.
#[test]
fn uniaxial_tension_matches_closed_form() {
    let material = MooneyRivlin::new(A, B, 0.4995);
    let cube: [Vector3<f64>; 8] = NATURAL.map(|n| Vector3::from(n.map(|c| 0.5 * (c + 1.0))));
    let h = Hexahedron::new(std::array::from_fn(|a| a), &cube).unwrap();
    let forces = |l: f64, lt: f64| {
        let g = Matrix3::from_diagonal(&Vector3::new(l, lt, lt));
        let x: Vec<Vector3<f64>> = cube.iter().map(|p| g * p).collect();
        let mut f = vec![Vector3::zeros(); 8];
        h.add_forces(&x, &material, 0.0, &mut f).unwrap();
        let on_face = |c: usize| (0..8).filter(|&a| NATURAL[a][c] > 0.0).map(|a| f[a][c]).sum::<f64>();
        // f is the force on the nodes from the element: the applied load is its opposite.
        (-on_face(0), -on_face(1))
    };
    for l in [0.7, 1.2, 1.5, 2.0] {
        let (mut lo, mut hi) = (0.3, 1.5);
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            // Lateral load positive: the lateral faces are pulled out: shrink them.
            if forces(l, mid).1 > 0.0 { hi = mid } else { lo = mid }
        }
        let lt = 0.5 * (lo + hi);
        let nominal = forces(l, lt).0;
        let closed = 2.0 * (l - l.powi(-2)) * (A + B / l);
        assert!((nominal / closed - 1.0).abs() < 0.01, "lambda {l}: {nominal} vs {closed} Pa");
        assert!((lt * l.sqrt() - 1.0).abs() < 0.01, "lambda {l}: lateral {lt}");
        println!("lambda {l}: nominal stress {nominal:.1} Pa, closed form {closed:.1} Pa, lateral stretch {lt:.5}");
    }
}

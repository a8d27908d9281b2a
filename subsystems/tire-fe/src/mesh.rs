//! The parametric tire mesh in the wheel frame W (origin at the wheel
//! centre, y the spin axis, x forward and z up when the wheel has not
//! turned).
//!
//! Section (meridian) shape: the outer contour is the arc of an ellipse
//! centred on the wheel axis' radius `r_c`, semi-axes `a` (radial) and
//! `b = W/2` (lateral), running from one bead through the crown to the
//! other. Its crown is at the outer radius R0, its widest point gives the
//! section width W, and it ends at the rim flange, radius `r_rim`, lateral
//! `+-w_rim/2`:
//!
//! ```text
//! rho(phi) = r_c + a cos phi,  y(phi) = b sin phi,  |phi| <= phi_b = pi - asin(w_rim / W)
//! a = H / (1 + sqrt(1 - (w_rim/W)^2)),  r_c = R0 - a,  H = R0 - r_rim (section height)
//! ```
//!
//! The inner contour lies a thickness `t(phi)` inside along the normal:
//! `t = t_side + (t_tread - t_side) cos^2 phi` over the crown (|phi| < 90
//! deg), `t_side` on the sidewalls. Why an ellipse: three numbers of the data
//! sheet (D, W, rim) fix it, it is smooth (no kinks for the carcass cords)
//! and its crown is flat enough to give a footprint of the right shape.
//!
//! Counts: `n_c` elements around, `n_a` across (bead to bead), `n_t`
//! through the thickness. Node (i, j, k): i around, j across (0 and n_a the
//! beads, tied to the rim), k through (0 inner surface: carcass and cavity,
//! n_t outer surface: tread and deck contact).

use crate::hexahedron::{Degenerate, Hexahedron};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// What the mesh is built from (validated by [`crate::parameters`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MeshSpec {
    /// Outer radius R0, m.
    pub radius: f64,
    /// Section width W, m.
    pub width: f64,
    /// Rim (bead seat) radius, m.
    pub rim_radius: f64,
    /// Rim width between the flanges, m.
    pub rim_width: f64,
    /// Thickness at the crown, m.
    pub tread_thickness: f64,
    /// Thickness of the sidewalls, m.
    pub sidewall_thickness: f64,
    /// Elements around.
    pub circumferential: usize,
    /// Elements across, bead to bead.
    pub across: usize,
    /// Elements through the thickness.
    pub through: usize,
}

/// A carcass cord segment between two inner-surface nodes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Cord {
    pub nodes: [usize; 2],
    /// Reference length, m.
    pub length: f64,
    /// Axial stiffness EA: membrane stiffness times the width the segment
    /// stands for, N.
    pub axial_stiffness: f64,
}

/// The mesh: reference positions, elements, carcass, cavity and tread surface.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Mesh {
    pub spec: MeshSpec,
    /// Reference node positions in W, m.
    pub positions: Vec<Vector3<f64>>,
    pub hexahedra: Vec<Hexahedron>,
    /// True for the bead nodes, which move with the rim.
    pub on_rim: Vec<bool>,
    /// Quadrilaterals enclosing the gas: the inner surface and the rim strip
    /// between the beads, ordered with their normal out of the cavity.
    pub cavity: Vec<[usize; 4]>,
    /// Outer surface nodes (deck contact) and their reference tributary area, m2.
    pub tread: Vec<(usize, f64)>,
    /// Meridional (bead to bead) cords, then circumferential ones.
    pub cords: Vec<Cord>,
    /// Outer-surface node rings in the wheel's mid-plane (one ring for an
    /// even `across`, the two nearest rings for an odd one), for the profile.
    pub mid_rings: Vec<Vec<usize>>,
}

/// Why a mesh could not be built.
#[derive(Debug, Clone, PartialEq)]
pub enum MeshError {
    /// An element with a non-positive Jacobian: the section is too thin or
    /// too thick for its size.
    Inverted { element: usize },
}

impl MeshSpec {
    /// Section height H = R0 - r_rim, m.
    pub fn section_height(&self) -> f64 {
        self.radius - self.rim_radius
    }

    /// Node index of (i, j, k), i taken around the circumference.
    pub fn node(&self, i: usize, j: usize, k: usize) -> usize {
        ((i % self.circumferential) * (self.across + 1) + j) * (self.through + 1) + k
    }

    pub fn node_count(&self) -> usize {
        self.circumferential * (self.across + 1) * (self.through + 1)
    }

    /// Section point (radius, lateral) of contour parameter `phi` at the
    /// depth fraction `s` (0 inner surface, 1 outer), m.
    fn section_point(&self, phi: f64, s: f64) -> (f64, f64) {
        let h = self.section_height();
        let ratio = self.rim_width / self.width;
        let a = h / (1.0 + (1.0 - ratio * ratio).sqrt());
        let b = 0.5 * self.width;
        let rc = self.radius - a;
        let (rho, y) = (rc + a * phi.cos(), b * phi.sin());
        let (nr, ny) = (phi.cos() / a, phi.sin() / b);
        let norm = nr.hypot(ny);
        let crown = if phi.abs() < 0.5 * PI { phi.cos().powi(2) } else { 0.0 };
        let t = self.sidewall_thickness + (self.tread_thickness - self.sidewall_thickness) * crown;
        let depth = t * (1.0 - s);
        (rho - depth * nr / norm, y - depth * ny / norm)
    }

    /// Bead angle phi_b, rad.
    fn bead_angle(&self) -> f64 {
        PI - (self.rim_width / self.width).asin()
    }
}

/// Unit radial direction at wheel angle theta: R_y(theta) e_x.
fn radial(theta: f64) -> Vector3<f64> {
    Vector3::new(theta.cos(), 0.0, -theta.sin())
}

fn quad_area(p: [Vector3<f64>; 4]) -> f64 {
    0.5 * (p[2] - p[0]).cross(&(p[3] - p[1])).norm()
}

impl Mesh {
    /// Builds the mesh; `meridional` and `circumferential` are the carcass
    /// membrane stiffnesses along the cords, N/m.
    pub fn build(spec: MeshSpec, meridional: f64, circumferential: f64) -> Result<Self, MeshError> {
        let (nc, na, nt) = (spec.circumferential, spec.across, spec.through);
        let phi_b = spec.bead_angle();
        let mut positions = vec![Vector3::zeros(); spec.node_count()];
        let mut on_rim = vec![false; spec.node_count()];
        for i in 0..nc {
            let theta = 2.0 * PI * i as f64 / nc as f64;
            for j in 0..=na {
                let phi = -phi_b + 2.0 * phi_b * j as f64 / na as f64;
                for k in 0..=nt {
                    let (rho, y) = spec.section_point(phi, k as f64 / nt as f64);
                    let n = spec.node(i, j, k);
                    positions[n] = radial(theta) * rho + Vector3::y() * y;
                    on_rim[n] = j == 0 || j == na;
                }
            }
        }
        let mut hexahedra = Vec::with_capacity(nc * na * nt);
        for i in 0..nc {
            for j in 0..na {
                for k in 0..nt {
                    let nodes = [
                        spec.node(i, j, k),
                        spec.node(i + 1, j, k),
                        spec.node(i + 1, j + 1, k),
                        spec.node(i, j + 1, k),
                        spec.node(i, j, k + 1),
                        spec.node(i + 1, j, k + 1),
                        spec.node(i + 1, j + 1, k + 1),
                        spec.node(i, j + 1, k + 1),
                    ];
                    let x = nodes.map(|n| positions[n]);
                    let hex = Hexahedron::new(nodes, &x)
                        .map_err(|Degenerate| MeshError::Inverted { element: hexahedra.len() })?;
                    hexahedra.push(hex);
                }
            }
        }
        let mut cavity = Vec::with_capacity(nc * (na + 1));
        for i in 0..nc {
            for j in 0..na {
                cavity.push([
                    spec.node(i, j, 0),
                    spec.node(i + 1, j, 0),
                    spec.node(i + 1, j + 1, 0),
                    spec.node(i, j + 1, 0),
                ]);
            }
            cavity.push([spec.node(i, na, 0), spec.node(i + 1, na, 0), spec.node(i + 1, 0, 0), spec.node(i, 0, 0)]);
        }
        let mut area = vec![0.0; spec.node_count()];
        for i in 0..nc {
            for j in 0..na {
                let q = [
                    spec.node(i, j, nt),
                    spec.node(i + 1, j, nt),
                    spec.node(i + 1, j + 1, nt),
                    spec.node(i, j + 1, nt),
                ];
                let a = quad_area(q.map(|n| positions[n]));
                q.iter().for_each(|&n| area[n] += 0.25 * a);
            }
        }
        let tread = (0..nc).flat_map(|i| (1..na).map(move |j| (i, j))).map(|(i, j)| spec.node(i, j, nt));
        let tread = tread.map(|n| (n, area[n])).collect();
        let cords = Self::cords(&spec, &positions, meridional, circumferential);
        let mid: Vec<usize> = if na % 2 == 0 { vec![na / 2] } else { vec![na / 2, na / 2 + 1] };
        let mid_rings = mid.iter().map(|&j| (0..nc).map(|i| spec.node(i, j, nt)).collect()).collect();
        Ok(Self { spec, positions, hexahedra, on_rim, cavity, tread, cords, mid_rings })
    }

    /// Carcass cords along the inner surface's mesh lines. A meridional
    /// segment stands for the circumferential width between the midpoints
    /// of its neighbours (the arc at its mean radius over one element
    /// angle); a circumferential one for half of each adjacent meridional
    /// segment. Circumferential cords between bead nodes are left out: the
    /// rim carries that ring.
    fn cords(spec: &MeshSpec, x: &[Vector3<f64>], meridional: f64, circumferential: f64) -> Vec<Cord> {
        let (nc, na) = (spec.circumferential, spec.across);
        let dtheta = 2.0 * PI / nc as f64;
        let radius = |p: &Vector3<f64>| p.x.hypot(p.z);
        let mut cords = Vec::new();
        let seg = |a: usize, b: usize| (x[b] - x[a]).norm();
        for i in 0..nc {
            for j in 0..na {
                let (a, b) = (spec.node(i, j, 0), spec.node(i, j + 1, 0));
                let width = 0.5 * (radius(&x[a]) + radius(&x[b])) * dtheta;
                let length = seg(a, b);
                cords.push(Cord { nodes: [a, b], length, axial_stiffness: meridional * width });
            }
        }
        for i in 0..nc {
            for j in 1..na {
                let (a, b) = (spec.node(i, j, 0), spec.node(i + 1, j, 0));
                let width = 0.5 * (seg(spec.node(i, j - 1, 0), a) + seg(a, spec.node(i, j + 1, 0)));
                cords.push(Cord { nodes: [a, b], length: seg(a, b), axial_stiffness: circumferential * width });
            }
        }
        cords
    }
}

//! The hook's beam mesh: a straight chain of co-rotational beam elements
//! from the pivot (node 0) to the hook point (the last node), with a node at
//! the hold-down damper's attachment and at every region boundary of the
//! head geometry, each element carrying its region's section.
//!
//! Node frames start as the hook frame (x towards the pivot, z the hook
//! normal), so the last node's frame is the head frame of the `head` node
//! and node 0's frame is the joint part's, which the joints drive.

use super::params::FeParams;
use crate::head::HEAD_REGIONS;
use crate::kinematics::HookFrame;
use crate::params::HookParams;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use tailhook_interfaces::UnitError;
use tailhook_mechanics::beam::{Beam, lumped_masses};
use tailhook_mechanics::{NodalMass, NodeState, Section};

/// The mesh and the bookkeeping that maps it back onto the hook.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct HookMesh {
    pub beams: Vec<Beam>,
    /// Lumped masses of every node (node 0's too: the joint equations and
    /// the pivot load use it).
    pub masses: Vec<NodalMass>,
    /// Reference distance of each node from the pivot, m.
    pub stations: Vec<f64>,
    /// Region (index into HEAD_REGIONS) of each element.
    pub regions: Vec<usize>,
    /// Node the hold-down damper acts on.
    pub attach_node: usize,
}

/// Mass properties of the mesh about the pivot (straight, undeformed).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    /// kg
    pub mass: f64,
    /// Pivot to centre of mass, m.
    pub cg_distance: f64,
    /// About the pivot, perpendicular to the shank (pitch and yaw alike for
    /// isotropic nodal rotary inertia), kg.m^2.
    pub inertia: f64,
}

impl HookMesh {
    /// Index of the hook point node.
    pub fn tip(&self) -> usize {
        self.stations.len() - 1
    }

    pub fn mass_properties(&self) -> MassProperties {
        let mass: f64 = self.masses.iter().map(|m| m.mass).sum();
        let first: f64 = self.masses.iter().zip(&self.stations).map(|(m, s)| m.mass * s).sum();
        let inertia: f64 = self.masses.iter().zip(&self.stations).map(|(m, s)| m.mass * s * s + m.rotary_inertia).sum();
        MassProperties { mass, cg_distance: first / mass, inertia }
    }

    /// The element containing reference distance `s` from the pivot and the
    /// fraction along it (clamped to the hook).
    pub fn locate(&self, s: f64) -> (usize, f64) {
        let n = self.beams.len();
        let k = self.stations.windows(2).position(|w| s <= w[1]).unwrap_or(n - 1);
        let (a, b) = (self.stations[k], self.stations[k + 1]);
        (k, ((s - a) / (b - a)).clamp(0.0, 1.0))
    }
}

/// Splits [a, b] into n equal parts, appending the interior and end points.
fn split(points: &mut Vec<f64>, a: f64, b: f64, n: usize) {
    for i in 1..=n {
        points.push(a + (b - a) * i as f64 / n as f64);
    }
}

/// Builds the mesh for the hook at joint state (theta, psi) on a pivot at
/// `pivot` moving with `velocity`, its nodes moving rigidly with the hook's
/// angular velocity `omega` (deck frame).
pub fn build(
    p: &HookParams,
    fe: &FeParams,
    frame: &HookFrame,
    pivot: &Vector3<f64>,
    velocity: &Vector3<f64>,
    omega: &Vector3<f64>,
) -> Result<(HookMesh, Vec<NodeState>), UnitError> {
    let len = p.length;
    // Region boundaries from the hook point: head, groove, junction.
    let ends =
        [fe.head_length, fe.head_length + fe.groove_length, fe.head_length + fe.groove_length + fe.junction_length];
    let junction_end = ends[ends.len() - 1];
    if junction_end >= len || junction_end.is_nan() {
        return Err(UnitError::parameter(
            "length",
            len,
            &format!("more than head_length + groove_length + junction_length = {junction_end} m"),
        ));
    }
    let shank_end = len - junction_end;
    let mut stations = vec![0.0];
    let n_shank = fe.shank_elements as usize;
    let attach = p.damper.attach_distance;
    if p.damper.enabled() && attach > 0.0 && attach < shank_end && n_shank >= 2 {
        let n1 = ((n_shank as f64 * attach / shank_end).round() as usize).clamp(1, n_shank - 1);
        split(&mut stations, 0.0, attach, n1);
        split(&mut stations, attach, shank_end, n_shank - n1);
    } else {
        split(&mut stations, 0.0, shank_end, n_shank);
    }
    let mut regions = vec![HEAD_REGIONS.len() - 1; n_shank];
    // Junction, groove, head from the pivot side towards the hook point.
    let mut start = shank_end;
    for r in (0..ends.len()).rev() {
        let stop = if r == 0 { len } else { len - ends[r - 1] };
        split(&mut stations, start, stop, fe.head_elements as usize);
        regions.extend(std::iter::repeat_n(r, fe.head_elements as usize));
        start = stop;
    }
    let (e, nu, rho) = (p.youngs_modulus, p.poisson_ratio, fe.density);
    let inner = p.section_outer_diameter - 2.0 * p.section_wall_thickness;
    let sections = [
        Section::rectangle(e, nu, rho, fe.head_width, fe.head_height),
        Section::rectangle(e, nu, rho, fe.groove_width, fe.groove_height),
        Section::tube(e, nu, rho, fe.junction_diameter, 0.0),
        Section::tube(e, nu, rho, p.section_outer_diameter, inner.max(0.0)),
    ];
    let states: Vec<NodeState> = stations
        .iter()
        .map(|s| {
            let r = frame.shank * *s;
            NodeState {
                position: pivot + r,
                orientation: frame.q,
                velocity: velocity + omega.cross(&r),
                angular_velocity: *omega,
            }
        })
        .collect();
    let hint = frame.q * Vector3::y();
    let beams = (0..regions.len())
        .map(|k| Beam::new([k, k + 1], sections[regions[k]], &states, &hint))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|err| UnitError::new(format!("hook-fe mesh: {err}")))?;
    let masses = lumped_masses(&beams, states.len()).map_err(|err| UnitError::new(format!("hook-fe mesh: {err}")))?;
    let attach_node = stations
        .iter()
        .enumerate()
        .min_by(|a, b| (a.1 - attach).abs().total_cmp(&(b.1 - attach).abs()))
        .map_or(1, |(i, _)| i.max(1));
    Ok((HookMesh { beams, masses, stations, regions, attach_node }, states))
}

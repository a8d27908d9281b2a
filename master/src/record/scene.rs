//! The 3D replay: a scenario's `[scene]` turned into Foxglove scene
//! messages in the recording, so a run replays in Foxglove's 3D panel.
//!
//! ```toml
//! [[scene.boxes]]                 # a cube, fixed or moving
//! name = "deck"
//! size = [300.0, 40.0, 0.05]      # m, along its own x, y, z
//! position = [-100.0, 0.0, -0.025] # m in the deck frame, or a vector output prefix ("uav.r")
//! orientation = "uav.q"           # optional quaternion output prefix (w, x, y, z); identity if absent
//! color = [0.4, 0.4, 0.45, 1.0]   # r, g, b, a in [0, 1]
//!
//! [[scene.cylinders]]             # a wheel: axis along the frame's y (axis = "y") or z
//! [[scene.spheres]]               # size = [diameter, diameter, diameter]
//! [[scene.lines]]                 # a polyline: through `points` (fixed or vector
//!                                 # prefixes) or along array outputs `x`, `y`, `z`
//! ```
//!
//! Channels: `/scene` (schema `foxglove.SceneUpdate`, one entity per item,
//! in frame `deck`) and `/tf` (schema `foxglove.FrameTransforms`: a frame
//! per item with a moving orientation, child of `deck`). Foxglove recognises
//! both by schema name; timestamps are the simulation time in ns, which
//! Foxglove shows as Unix time from 1970-01-01T00:00:00.

use crate::scenario::ScenarioError;
use crate::system::System;
use serde::Deserialize;
use serde_json::{Value, json};
use std::path::Path;

/// A position or direction: fixed numbers or a vector output prefix.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum VectorSource {
    Fixed([f64; 3]),
    Signal(String),
}

/// One scene item as written in the scenario.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ItemSpec {
    pub name: String,
    #[serde(default)]
    pub size: Option<[f64; 3]>,
    #[serde(default)]
    pub position: Option<VectorSource>,
    #[serde(default)]
    pub orientation: Option<String>,
    /// Cylinders: the axis in the item's frame, "z" (default) or "y".
    #[serde(default)]
    pub axis: Option<String>,
    #[serde(default)]
    pub color: Option<[f64; 4]>,
    /// Lines: the points (fixed or vector prefixes) ...
    #[serde(default)]
    pub points: Vec<VectorSource>,
    /// ... or array outputs, one per coordinate (`cable.node_x`).
    #[serde(default)]
    pub x: Option<String>,
    #[serde(default)]
    pub y: Option<String>,
    #[serde(default)]
    pub z: Option<String>,
    /// Lines: width, m.
    #[serde(default)]
    pub thickness: Option<f64>,
}

/// The `[scene]` table.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneSpec {
    #[serde(default)]
    pub boxes: Vec<ItemSpec>,
    #[serde(default)]
    pub cylinders: Vec<ItemSpec>,
    #[serde(default)]
    pub spheres: Vec<ItemSpec>,
    #[serde(default)]
    pub lines: Vec<ItemSpec>,
}

/// Where a value comes from: a number or an output (unit, output index).
#[derive(Debug, Clone, Copy)]
enum Source {
    Fixed(f64),
    Output(usize, usize),
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Shape {
    Cube,
    Cylinder,
    Sphere,
    Line,
}

#[derive(Debug, Clone)]
struct Item {
    name: String,
    shape: Shape,
    size: [f64; 3],
    position: [Source; 3],
    /// (w, x, y, z); None: identity.
    orientation: Option<[Source; 4]>,
    /// Extra rotation of the shape in its frame (w, x, y, z): a cylinder
    /// along y.
    local: [f64; 4],
    color: [f64; 4],
    points: Vec<[Source; 3]>,
    thickness: f64,
}

/// The scene resolved against the system's outputs.
#[derive(Debug, Clone, Default)]
pub struct Scene {
    items: Vec<Item>,
}

fn vector(sys: &System, v: &VectorSource, n: usize, key: &str, file: &Path) -> Result<Vec<Source>, ScenarioError> {
    match v {
        VectorSource::Fixed(x) => Ok(x.iter().map(|c| Source::Fixed(*c)).collect()),
        VectorSource::Signal(prefix) => (1..=n)
            .map(|i| {
                let name = format!("{prefix}[{i}]");
                sys.find_output(&name).map(|(u, o)| Source::Output(u, o)).ok_or_else(|| {
                    ScenarioError::at(file, key, format!("\"{name}\" is not an output (expected a {n}-vector prefix)"))
                })
            })
            .collect(),
    }
}

/// The outputs `prefix[1]`, `prefix[2]`, ... while they exist.
fn array(sys: &System, prefix: &str, key: &str, file: &Path) -> Result<Vec<Source>, ScenarioError> {
    let found: Vec<Source> =
        (1..).map_while(|i| sys.find_output(&format!("{prefix}[{i}]")).map(|(u, o)| Source::Output(u, o))).collect();
    if found.is_empty() {
        return Err(ScenarioError::at(
            file,
            key,
            format!("\"{prefix}[1]\" is not an output (expected an array output)"),
        ));
    }
    Ok(found)
}

impl Scene {
    pub fn resolve(spec: &SceneSpec, sys: &System, file: &Path) -> Result<Self, ScenarioError> {
        let mut items = Vec::new();
        let groups = [
            ("boxes", Shape::Cube, &spec.boxes),
            ("cylinders", Shape::Cylinder, &spec.cylinders),
            ("spheres", Shape::Sphere, &spec.spheres),
            ("lines", Shape::Line, &spec.lines),
        ];
        for (group, shape, list) in groups {
            for (i, s) in list.iter().enumerate() {
                let key = |k: &str| format!("scene.{group}[{i}].{k}");
                let position = match &s.position {
                    Some(p) => {
                        let v = vector(sys, p, 3, &key("position"), file)?;
                        [v[0], v[1], v[2]]
                    }
                    None => [Source::Fixed(0.0); 3],
                };
                let orientation = match &s.orientation {
                    Some(q) => {
                        let v = vector(sys, &VectorSource::Signal(q.clone()), 4, &key("orientation"), file)?;
                        Some([v[0], v[1], v[2], v[3]])
                    }
                    None => None,
                };
                let half = std::f64::consts::FRAC_1_SQRT_2;
                let local = match s.axis.as_deref() {
                    None | Some("z") => [1.0, 0.0, 0.0, 0.0],
                    // Turn the shape's z onto the frame's y: -90 deg about x.
                    Some("y") => [half, -half, 0.0, 0.0],
                    Some(other) => {
                        return Err(ScenarioError::at(
                            file,
                            key("axis"),
                            format!("\"{other}\": expected \"y\" or \"z\""),
                        ));
                    }
                };
                let mut points = Vec::new();
                if shape == Shape::Line {
                    for (k, p) in s.points.iter().enumerate() {
                        let v = vector(sys, p, 3, &key(&format!("points[{k}]")), file)?;
                        points.push([v[0], v[1], v[2]]);
                    }
                    if let (Some(x), Some(y), Some(z)) = (&s.x, &s.y, &s.z) {
                        let (xs, ys, zs) = (
                            array(sys, x, &key("x"), file)?,
                            array(sys, y, &key("y"), file)?,
                            array(sys, z, &key("z"), file)?,
                        );
                        if xs.len() != ys.len() || xs.len() != zs.len() {
                            return Err(ScenarioError::at(file, key("x"), "the x, y and z arrays differ in length"));
                        }
                        points.extend(xs.into_iter().zip(ys).zip(zs).map(|((x, y), z)| [x, y, z]));
                    }
                    if points.len() < 2 {
                        return Err(ScenarioError::at(
                            file,
                            key("points"),
                            "a line needs two or more `points`, or the arrays `x`, `y` and `z`",
                        ));
                    }
                } else if s.size.is_none() {
                    return Err(ScenarioError::at(file, key("size"), "expected [x, y, z] in m"));
                }
                items.push(Item {
                    name: s.name.clone(),
                    shape,
                    size: s.size.unwrap_or([0.0; 3]),
                    position,
                    orientation,
                    local,
                    color: s.color.unwrap_or([0.7, 0.7, 0.7, 1.0]),
                    points,
                    thickness: s.thickness.unwrap_or(0.03),
                });
            }
        }
        Ok(Self { items })
    }

    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// The scene update and the frame transforms at `ticks` (ns).
    pub fn messages(&self, ticks: i64, sys: &System) -> (Value, Value) {
        let value = |s: &Source| match *s {
            Source::Fixed(x) => x,
            Source::Output(u, o) => sys.units[u].output_values[o],
        };
        let stamp = json!({"sec": ticks.div_euclid(1_000_000_000), "nsec": ticks.rem_euclid(1_000_000_000)});
        let xyz = |p: &[Source; 3]| json!({"x": value(&p[0]), "y": value(&p[1]), "z": value(&p[2])});
        let mut entities = Vec::new();
        let mut transforms = Vec::new();
        for it in &self.items {
            let q = it.orientation.map_or([1.0, 0.0, 0.0, 0.0], |q| {
                let q = q.map(|c| value(&c));
                let n = q.iter().map(|c| c * c).sum::<f64>().sqrt().max(1e-12);
                q.map(|c| c / n)
            });
            let pose_q = multiply(q, it.local);
            let quat = |q: [f64; 4]| json!({"x": q[1], "y": q[2], "z": q[3], "w": q[0]});
            let pose = json!({"position": xyz(&it.position), "orientation": quat(pose_q)});
            let color = json!({"r": it.color[0], "g": it.color[1], "b": it.color[2], "a": it.color[3]});
            let size = json!({"x": it.size[0], "y": it.size[1], "z": it.size[2]});
            let mut e = json!({
                "timestamp": stamp, "frame_id": "deck", "id": it.name, "lifetime": {"sec": 0, "nsec": 0},
                "frame_locked": false, "metadata": [], "arrows": [], "cubes": [], "spheres": [], "cylinders": [],
                "lines": [], "triangles": [], "texts": [], "models": [],
            });
            match it.shape {
                Shape::Cube => e["cubes"] = json!([{"pose": pose, "size": size, "color": color}]),
                Shape::Sphere => e["spheres"] = json!([{"pose": pose, "size": size, "color": color}]),
                Shape::Cylinder => {
                    e["cylinders"] =
                        json!([{"pose": pose, "size": size, "bottom_scale": 1.0, "top_scale": 1.0, "color": color}])
                }
                Shape::Line => {
                    let points: Vec<Value> = it.points.iter().map(xyz).collect();
                    e["lines"] = json!([{
                        "type": 0, "pose": {"position": {"x": 0.0, "y": 0.0, "z": 0.0}, "orientation": quat([1.0, 0.0, 0.0, 0.0])},
                        "thickness": it.thickness, "scale_invariant": false, "points": points, "color": color,
                        "colors": [], "indices": [],
                    }])
                }
            }
            entities.push(e);
            if it.orientation.is_some() {
                transforms.push(json!({
                    "timestamp": stamp, "parent_frame_id": "deck", "child_frame_id": it.name,
                    "translation": xyz(&it.position), "rotation": quat(q),
                }));
            }
        }
        (json!({"deletions": [], "entities": entities}), json!({"transforms": transforms}))
    }
}

/// Hamilton product a b of (w, x, y, z) quaternions.
fn multiply(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    [
        a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
        a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
        a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
        a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
    ]
}

/// Minimal JSON schemas naming the Foxglove types (Foxglove matches the
/// schema name; the schema documents the fields tailhook writes).
pub const SCENE_UPDATE_SCHEMA: &str = r#"{"title":"foxglove.SceneUpdate","type":"object","properties":{"deletions":{"type":"array"},"entities":{"type":"array"}}}"#;
pub const FRAME_TRANSFORMS_SCHEMA: &str =
    r#"{"title":"foxglove.FrameTransforms","type":"object","properties":{"transforms":{"type":"array"}}}"#;

#[cfg(test)]
mod tests {
    use super::multiply;

    /// The cylinder turn (-90 deg about x) takes the shape's z axis onto y:
    /// q z q* = (0, 1, 0).
    #[test]
    fn cylinder_turn_takes_z_onto_y() {
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let q = [h, -h, 0.0, 0.0];
        let v = multiply(multiply(q, [0.0, 0.0, 0.0, 1.0]), [q[0], -q[1], -q[2], -q[3]]);
        assert!(v[0].abs() < 1e-15 && v[1].abs() < 1e-15 && (v[2] - 1.0).abs() < 1e-15 && v[3].abs() < 1e-15, "{v:?}");
    }
}

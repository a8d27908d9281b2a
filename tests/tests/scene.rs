//! The 3D replay: the landing scenario's `[scene]` becomes Foxglove
//! SceneUpdate and FrameTransforms messages in the recording, whose poses
//! are the units' own outputs at the same instant; a scene item naming a
//! missing output is refused by `check` with its key.

use tailhook_master::scenario::{key_path, load_with};
use tailhook_tests::{ensure_plugins, mcap_summary, read_mcap, workspace_root};

#[test]
fn landing_scene_replays_the_units_outputs() {
    ensure_plugins();
    let file = workspace_root().join("scenarios/paper/landing_roll_4.toml");
    let edits = vec![(key_path("master.stop_time").unwrap(), toml::Value::Float(0.05))];
    let scenario = load_with(&file, &edits).unwrap();
    let d = tempfile::tempdir().unwrap();
    let opts = tailhook_master::RunOptions { out_dir: d.path().to_path_buf(), ..Default::default() };
    let outcome = tailhook_master::run(&scenario, &opts).unwrap();
    assert!(outcome.failure.is_none());
    let summary = mcap_summary(&outcome.recording_path);
    let names: Vec<String> = summary.schemas.values().map(|s| s.name.clone()).collect();
    assert!(names.contains(&"foxglove.SceneUpdate".to_string()), "{names:?}");
    assert!(names.contains(&"foxglove.FrameTransforms".to_string()), "{names:?}");
    let messages = read_mcap(&outcome.recording_path);
    let last = |topic: &str| messages.iter().rev().find(|(t, _, _)| t == topic).expect(topic).clone();
    let (_, t_scene, scene) = last("/scene");
    let (_, t_tire, tire) = last("/units/tire_mlg_left");
    assert_eq!(t_scene, t_tire);
    let entities = scene["entities"].as_array().unwrap();
    assert_eq!(entities.len(), 9);
    let wheel = entities.iter().find(|e| e["id"] == "wheel_mlg_left").unwrap();
    let p = &wheel["cylinders"][0]["pose"]["position"];
    let r = &tire["cable"]["r"];
    for (k, axis) in ["x", "y", "z"].iter().enumerate() {
        assert_eq!(p[axis].as_f64(), r[k].as_f64(), "{axis}");
    }
    let strut = entities.iter().find(|e| e["id"] == "strut_mlg_left").unwrap();
    assert_eq!(strut["lines"][0]["points"].as_array().unwrap().len(), 2);
    let (_, _, tf) = last("/tf");
    let frames: Vec<&str> =
        tf["transforms"].as_array().unwrap().iter().map(|f| f["child_frame_id"].as_str().unwrap()).collect();
    assert!(frames.contains(&"fuselage") && frames.contains(&"wheel_nlg") && !frames.contains(&"deck"), "{frames:?}");
    // The messages are written as text, not through a JSON tree: every
    // field Foxglove reads is there, with the scenario's values.
    let deck = entities.iter().find(|e| e["id"] == "deck").unwrap();
    assert_eq!(deck["frame_id"], "deck");
    assert_eq!(deck["timestamp"]["sec"].as_i64(), Some(0));
    assert_eq!(deck["timestamp"]["nsec"].as_u64(), Some(t_scene));
    for group in ["arrows", "spheres", "cylinders", "lines", "triangles", "texts", "models", "metadata"] {
        assert_eq!(deck[group].as_array().map(Vec::len), Some(0), "deck {group}");
    }
    let cube = &deck["cubes"][0];
    let color: Vec<f64> = ["r", "g", "b", "a"].iter().map(|k| cube["color"][k].as_f64().unwrap()).collect();
    assert_eq!(color, [0.35, 0.37, 0.4, 1.0]);
    let unit_norm =
        |q: &serde_json::Value| ["x", "y", "z", "w"].iter().map(|k| q[k].as_f64().unwrap().powi(2)).sum::<f64>();
    assert!((unit_norm(&cube["pose"]["orientation"]) - 1.0).abs() < 1e-12, "{cube}");
    assert!(cube["size"]["z"].as_f64().is_some());
    let wheel_cylinder = &wheel["cylinders"][0];
    assert_eq!(wheel_cylinder["bottom_scale"].as_f64(), Some(1.0));
    assert!((unit_norm(&wheel_cylinder["pose"]["orientation"]) - 1.0).abs() < 1e-12, "{wheel_cylinder}");
    let line = &strut["lines"][0];
    assert!(line["thickness"].as_f64().unwrap() > 0.0 && line["color"]["a"].as_f64().is_some(), "{line}");
    let fuselage = tf["transforms"].as_array().unwrap().iter().find(|f| f["child_frame_id"] == "fuselage").unwrap();
    assert_eq!(fuselage["parent_frame_id"], "deck");
    assert!((unit_norm(&fuselage["rotation"]) - 1.0).abs() < 1e-12, "{fuselage}");
    assert!(fuselage["translation"]["z"].as_f64().is_some(), "{fuselage}");
}

#[test]
fn a_scene_item_naming_a_missing_output_is_refused_by_key() {
    ensure_plugins();
    let file = workspace_root().join("scenarios/paper/landing_roll_0.toml");
    let mut scene = toml::Table::new();
    let mut item = toml::Table::new();
    item.insert("name".into(), "x".into());
    item.insert("size".into(), toml::Value::Array(vec![1.0.into(), 1.0.into(), 1.0.into()]));
    item.insert("position".into(), "uav.no_such".into());
    scene.insert("boxes".into(), toml::Value::Array(vec![toml::Value::Table(item)]));
    let scenario = load_with(&file, &[(vec!["scene".into()], toml::Value::Table(scene))]).unwrap();
    let e = tailhook_master::check(&scenario, &[]).err().expect("refused").to_string();
    assert!(e.contains("scene.boxes[0].position") && e.contains("uav.no_such[1]"), "{e}");
}

//! Parameter sets: a unit's `parameter_set = "FILE.toml"` names a file of
//! `name = value` rows (the tire template's data-book sets in
//! scenarios/tires/, for one), read once, when the scenario is, into the
//! unit's `parameters`. Values the scenario writes beside it win, so a
//! scenario takes a tire's sheet and changes one row. The file is read
//! against the folder of the scenario that names it (a base's set stays
//! its base's: [`super::load`] anchors it).
//!
//! A table in the set, named after a plugin (`[tire-fe]`), holds rows only
//! that fidelity level reads: its values for that tire, chosen with the
//! level (a calibration the other level has no parameter for). They apply
//! when the unit's plugin, after any `--set UNIT.plugin=` swap, is that
//! level, and beside the shared rows, so a swap by the plugin name keeps
//! the tire and brings each level's own values with it.

use super::ScenarioError;
use std::path::Path;

/// Writes every unit's parameter set into its `parameters` table.
pub fn expand(table: &mut toml::Table, file: &Path, dir: &Path) -> Result<(), ScenarioError> {
    let Some(toml::Value::Table(units)) = table.get_mut("units") else { return Ok(()) };
    for (name, unit) in units.iter_mut() {
        let Some(unit) = unit.as_table_mut() else { continue };
        let key = format!("units.{name}.parameter_set");
        let set_file = match unit.get("parameter_set") {
            None => continue,
            Some(toml::Value::String(s)) => dir.join(s),
            Some(_) => {
                return Err(ScenarioError::at(file, key, "expected the path of a parameter-set file as a string"));
            }
        };
        let text = std::fs::read_to_string(&set_file).map_err(|e| {
            ScenarioError::at(file, &key, format!("cannot read the parameter set {}: {e}", set_file.display()))
        })?;
        let rows: toml::Table = toml::from_str(&text).map_err(|e| {
            ScenarioError::at(&set_file, "", format!("TOML syntax error in a parameter set: {}", e.message().trim()))
        })?;
        let plugin = unit.get("plugin").and_then(|p| p.as_str()).unwrap_or_default().to_string();
        let params = unit.entry("parameters").or_insert_with(|| toml::Value::Table(toml::Table::new()));
        let toml::Value::Table(params) = params else {
            return Err(ScenarioError::at(file, format!("units.{name}.parameters"), "expected a table"));
        };
        for (k, v) in rows {
            match v {
                toml::Value::Table(level_rows) => {
                    if !is_plugin_name(&k) {
                        return Err(ScenarioError::at(
                            &set_file,
                            k,
                            "expected a table named after a plugin (a fidelity level such as tire-fe: \
                             lowercase letters, digits and dashes) holding that level's own rows",
                        ));
                    }
                    for (lk, lv) in level_rows {
                        check_value(&set_file, &format!("{k}.{lk}"), &lv)?;
                        if k == plugin {
                            params.entry(lk).or_insert(lv);
                        }
                    }
                }
                v => {
                    check_value(&set_file, &k, &v)?;
                    params.entry(k).or_insert(v);
                }
            }
        }
    }
    Ok(())
}

/// A plugin's name: lowercase letters, digits and dashes, starting with a letter.
fn is_plugin_name(k: &str) -> bool {
    k.starts_with(|c: char| c.is_ascii_lowercase())
        && k.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-')
}

/// Refuses a row that is not a parameter value.
fn check_value(set_file: &Path, key: &str, v: &toml::Value) -> Result<(), ScenarioError> {
    if matches!(v, toml::Value::Float(_) | toml::Value::Integer(_) | toml::Value::Boolean(_) | toml::Value::String(_)) {
        Ok(())
    } else {
        Err(ScenarioError::at(
            set_file,
            key,
            "expected a parameter value (number, boolean or string), not a table or an array",
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scenario(set: &str, own: &str) -> (tempfile::TempDir, toml::Table) {
        let d = tempfile::tempdir().unwrap();
        std::fs::write(d.path().join("set.toml"), set).unwrap();
        let table = toml::from_str(&format!(
            "[units.tire]\nplugin = \"tire-point\"\nparameter_set = \"set.toml\"\n[units.tire.parameters]\n{own}"
        ))
        .unwrap();
        (d, table)
    }

    #[test]
    fn a_set_fills_the_parameters_and_the_scenario_s_own_values_win() {
        let (d, mut t) = scenario("rated_load = 53378.66\nrim_width = 0.146\n", "rim_width = 0.15\n");
        expand(&mut t, Path::new("s.toml"), d.path()).unwrap();
        let p = t["units"]["tire"]["parameters"].as_table().unwrap();
        assert_eq!(p["rated_load"].as_float(), Some(53378.66));
        assert_eq!(p["rim_width"].as_float(), Some(0.15));
    }

    #[test]
    fn a_level_s_own_rows_apply_to_that_level_only() {
        let set = "rated_load = 1.0\n[tire-fe]\nsidewall_thickness = 0.02\n[tire-point]\nvertical_damping = 600.0\n";
        let (d, mut t) = scenario(set, "");
        expand(&mut t, Path::new("s.toml"), d.path()).unwrap();
        let p = t["units"]["tire"]["parameters"].as_table().unwrap();
        assert_eq!(p["vertical_damping"].as_float(), Some(600.0));
        assert!(!p.contains_key("sidewall_thickness") && p["rated_load"].as_float() == Some(1.0), "{p:?}");
        // The same set under the other level (as `--set tire.plugin=tire-fe` leaves it).
        let (d, mut t) = scenario(set, "");
        t["units"]["tire"].as_table_mut().unwrap().insert("plugin".into(), "tire-fe".into());
        expand(&mut t, Path::new("s.toml"), d.path()).unwrap();
        let p = t["units"]["tire"]["parameters"].as_table().unwrap();
        assert!(p.contains_key("sidewall_thickness") && !p.contains_key("vertical_damping"), "{p:?}");
    }

    #[test]
    fn a_missing_set_or_a_table_row_is_refused_naming_file_and_key() {
        let (d, mut t) = scenario("[Oops]\nx = 1\n", "");
        let e = expand(&mut t, Path::new("s.toml"), d.path()).unwrap_err();
        assert!(e.file.ends_with("set.toml") && e.key == "Oops" && e.message.contains("plugin"), "{e:?}");
        let (d, mut t) = scenario("[tire-fe]\nx = [1]\n", "");
        let e = expand(&mut t, Path::new("s.toml"), d.path()).unwrap_err();
        assert!(e.key == "tire-fe.x", "{e:?}");
        let (d, mut t) = scenario("", "");
        std::fs::remove_file(d.path().join("set.toml")).unwrap();
        let e = expand(&mut t, Path::new("s.toml"), d.path()).unwrap_err();
        assert!(e.key == "units.tire.parameter_set" && e.message.contains("cannot read"), "{e:?}");
    }
}

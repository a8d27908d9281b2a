//! Parameter sets: a unit's `parameter_set = "FILE.toml"` names a file of
//! `name = value` rows (the tire template's data-book sets in
//! scenarios/tires/, for one), read once, when the scenario is, into the
//! unit's `parameters`. Values the scenario writes beside it win, so a
//! scenario takes a tire's sheet and changes one row. The file is read
//! against the folder of the scenario that names it (a base's set stays
//! its base's: [`super::load`] anchors it).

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
        let params = unit.entry("parameters").or_insert_with(|| toml::Value::Table(toml::Table::new()));
        let toml::Value::Table(params) = params else {
            return Err(ScenarioError::at(file, format!("units.{name}.parameters"), "expected a table"));
        };
        for (k, v) in rows {
            if !matches!(
                v,
                toml::Value::Float(_) | toml::Value::Integer(_) | toml::Value::Boolean(_) | toml::Value::String(_)
            ) {
                return Err(ScenarioError::at(
                    &set_file,
                    k,
                    "expected a parameter value (number, boolean or string), not a table or an array",
                ));
            }
            params.entry(k).or_insert(v);
        }
    }
    Ok(())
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
    fn a_missing_set_or_a_table_row_is_refused_naming_file_and_key() {
        let (d, mut t) = scenario("[oops]\nx = 1\n", "");
        let e = expand(&mut t, Path::new("s.toml"), d.path()).unwrap_err();
        assert!(e.file.ends_with("set.toml") && e.key == "oops", "{e:?}");
        let (d, mut t) = scenario("", "");
        std::fs::remove_file(d.path().join("set.toml")).unwrap();
        let e = expand(&mut t, Path::new("s.toml"), d.path()).unwrap_err();
        assert!(e.key == "units.tire.parameter_set" && e.message.contains("cannot read"), "{e:?}");
    }
}

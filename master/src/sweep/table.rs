//! The results table of a sweep: one CSV row per run, and the merge of the
//! shard tables into one.
//!
//! Columns: `run`, the swept keys (as written in the sweep file), `status`
//! (`ok`, `failed`: a unit failed and the run stopped early, `error`: the
//! run could not start), `message`, then every metric of the scenario in its
//! order, `coupling_energy_error_j`, when the scenario keeps an energy
//! ledger `energy_ledger_closure`, and when it has `[[limits]]` the
//! verdict's `safe` (true / false) and `violated` (JSON list). Numbers are written so they read
//! back to the same f64; list metrics as JSON arrays. No wall times: the
//! table is a function of the sweep alone, so shards merged equal the
//! unsharded table byte for byte (timings go to the manifest).

use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::path::{Path, PathBuf};

/// One run's row.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    pub index: usize,
    pub values: Vec<String>,
    pub status: &'static str,
    pub message: String,
    /// One cell per metric column, empty if the run did not produce it.
    pub cells: Vec<String>,
}

/// The manifest written beside each table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    pub sweep: PathBuf,
    pub scenario: PathBuf,
    pub total_runs: usize,
    /// (K, N) of the shard, or None for the whole sweep.
    pub shard: Option<(usize, usize)>,
    pub runs_in_table: usize,
    pub failed: usize,
    pub jobs: usize,
    pub wall_time_s: f64,
    /// Wall time of each run in the table, s, by run number.
    pub run_wall_time_s: Vec<(usize, f64)>,
    /// A merge of a partial folder: the shards (K of N) it did not find,
    /// whose runs the table lacks.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub missing_shards: Vec<usize>,
    /// The table's statistics (whole sweeps and merges, not single shards).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub statistics: Option<super::statistics::Statistics>,
}

/// A TOML value as a cell: strings bare, numbers round-trip.
pub fn value_cell(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => s.clone(),
        toml::Value::Float(x) => format!("{x:?}"),
        other => other.to_string(),
    }
}

/// A summary.json value as a cell: strings bare, everything else as JSON.
pub fn json_cell(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// (safe runs, runs with a verdict) of a results table, or None if the
/// scenario has no `[[limits]]` (no `safe` column). A run that could not
/// start has no verdict.
pub fn count_safe(path: &Path) -> Result<Option<(usize, usize)>, String> {
    let err = |e: csv::Error| format!("{}: {e}", path.display());
    let mut r = csv::Reader::from_path(path).map_err(err)?;
    let Some(col) = r.headers().map_err(err)?.iter().position(|h| h == "safe") else { return Ok(None) };
    let (mut safe, mut judged) = (0, 0);
    for row in r.records() {
        match row.map_err(err)?.get(col) {
            Some("true") => (safe, judged) = (safe + 1, judged + 1),
            Some("false") => judged += 1,
            _ => {}
        }
    }
    Ok(Some((safe, judged)))
}

/// The table's file name in the output folder.
pub fn table_name(shard: Option<(usize, usize)>) -> String {
    match shard {
        None => "results.csv".into(),
        Some((k, n)) => format!("results.shard-{k}-of-{n}.csv"),
    }
}

/// The manifest's file name in the output folder.
pub fn manifest_name(shard: Option<(usize, usize)>) -> String {
    match shard {
        None => "sweep.json".into(),
        Some((k, n)) => format!("sweep.shard-{k}-of-{n}.json"),
    }
}

/// Writes the header and the rows (sorted by run number) to `path`.
pub fn write(path: &Path, keys: &[String], metrics: &[String], rows: &[Row]) -> Result<(), String> {
    let err = |e: csv::Error| format!("{}: {e}", path.display());
    let mut w = csv::Writer::from_path(path).map_err(err)?;
    let mut header = vec!["run".to_string()];
    header.extend(keys.iter().cloned());
    header.extend(["status".to_string(), "message".to_string()]);
    header.extend(metrics.iter().cloned());
    w.write_record(&header).map_err(err)?;
    let mut sorted: Vec<&Row> = rows.iter().collect();
    sorted.sort_by_key(|r| r.index);
    for r in sorted {
        let mut rec = vec![r.index.to_string()];
        rec.extend(r.values.iter().cloned());
        rec.extend([r.status.to_string(), r.message.clone()]);
        rec.extend(r.cells.iter().cloned());
        w.write_record(&rec).map_err(err)?;
    }
    w.flush().map_err(|e| format!("{}: {e}", path.display()))
}

/// What [`merge`] joined.
#[derive(Debug, Clone)]
pub struct Merged {
    /// The merged manifest (shard None), without statistics.
    pub manifest: Manifest,
    /// N, the shard count.
    pub shards: usize,
}

/// Joins the shard tables of one sweep in `dir` into `dir/results.csv`:
/// every shard present of the same N, same header, each present shard's
/// run numbers exactly once. Missing shards are listed in the manifest
/// ([`Manifest::missing_shards`]) and their runs left out, so a folder an
/// interrupted job array left behind still gives a table of what ran.
pub fn merge(dir: &Path) -> Result<Merged, String> {
    let mut manifests = Vec::new();
    let entries = std::fs::read_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().to_string();
        if name.starts_with("sweep.shard-") && name.ends_with(".json") {
            let text = std::fs::read_to_string(e.path()).map_err(|err| format!("{}: {err}", e.path().display()))?;
            let m: Manifest = serde_json::from_str(&text).map_err(|err| format!("{}: {err}", e.path().display()))?;
            manifests.push(m);
        }
    }
    let Some(first) = manifests.first().cloned() else {
        return Err(format!("{}: no shard manifests (sweep.shard-K-of-N.json) to merge", dir.display()));
    };
    let n = first.shard.map_or(0, |s| s.1);
    for m in &manifests {
        if m.shard.map(|s| s.1) != Some(n) || m.total_runs != first.total_runs || m.sweep != first.sweep {
            return Err(format!(
                "{}: the shard manifests are not of one sweep (shard counts, run totals or sweep files differ)",
                dir.display()
            ));
        }
    }
    manifests.sort_by_key(|m| m.shard.map(|s| s.0));
    manifests.dedup_by_key(|m| m.shard.map(|s| s.0));
    let present: Vec<usize> = manifests.iter().filter_map(|m| m.shard.map(|s| s.0)).collect();
    let missing: Vec<usize> = (1..=n).filter(|k| !present.contains(k)).collect();
    let mut header: Option<csv::StringRecord> = None;
    let mut rows: Vec<(usize, csv::StringRecord)> = Vec::new();
    for &k in &present {
        let path = dir.join(table_name(Some((k, n))));
        let err = |e: csv::Error| format!("{}: {e}", path.display());
        let mut r = csv::Reader::from_path(&path).map_err(err)?;
        let h = r.headers().map_err(err)?.clone();
        match &header {
            None => header = Some(h),
            Some(h0) if *h0 != h => {
                return Err(format!("{}: its columns differ from shard {}'s", path.display(), present[0]));
            }
            Some(_) => {}
        }
        for rec in r.records() {
            let rec = rec.map_err(err)?;
            let index: usize = rec
                .get(0)
                .and_then(|s| s.parse().ok())
                .ok_or_else(|| format!("{}: a row without a run number", path.display()))?;
            rows.push((index, rec));
        }
    }
    rows.sort_by_key(|(i, _)| *i);
    let indices: Vec<usize> = rows.iter().map(|(i, _)| *i).collect();
    let expected: Vec<usize> = (0..first.total_runs).filter(|i| present.contains(&(i % n + 1))).collect();
    if indices != expected {
        return Err(format!(
            "{}: the shards {present:?} of {n} hold runs {indices:?}, expected each of {expected:?} once",
            dir.display()
        ));
    }
    let out = dir.join(table_name(None));
    let err = |e: csv::Error| format!("{}: {e}", out.display());
    let mut w = csv::Writer::from_path(&out).map_err(err)?;
    w.write_record(header.as_ref().expect("at least one shard")).map_err(err)?;
    for (_, rec) in &rows {
        w.write_record(rec).map_err(err)?;
    }
    w.flush().map_err(|e| format!("{}: {e}", out.display()))?;
    let mut run_wall_time_s: Vec<(usize, f64)> = manifests.iter().flat_map(|m| m.run_wall_time_s.clone()).collect();
    run_wall_time_s.sort_by_key(|r| r.0);
    let manifest = Manifest {
        sweep: first.sweep.clone(),
        scenario: first.scenario.clone(),
        total_runs: first.total_runs,
        shard: None,
        runs_in_table: rows.len(),
        failed: manifests.iter().map(|m| m.failed).sum(),
        jobs: manifests.iter().map(|m| m.jobs).sum(),
        // The shards ran side by side: the sweep took its longest.
        wall_time_s: manifests.iter().map(|m| m.wall_time_s).fold(0.0, f64::max),
        run_wall_time_s,
        missing_shards: missing,
        statistics: None,
    };
    Ok(Merged { manifest, shards: n })
}

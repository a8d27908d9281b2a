//! The run's folder: its summary written atomically, and what an earlier
//! run left there that this one would not replace removed first.

use serde_json::Value;

/// Writes `value` to `path` through a temporary file renamed over it, so
/// that a reader sees the old summary or the new one, never half of one.
pub(super) fn write_atomically(path: &std::path::Path, value: &Value) -> std::io::Result<()> {
    let text = serde_json::to_string_pretty(value).expect("a JSON value always serializes") + "\n";
    let partial = path.with_extension("json.partial");
    std::fs::write(&partial, text)?;
    std::fs::rename(&partial, path)
}

/// Removes what an earlier run left in `out` that this one would not
/// replace: its CSV (when this run writes none) and its plots, so a folder
/// never mixes two runs' files (issue 16: a run that died left the previous
/// run's summary and plots beside its own truncated recording).
pub(super) fn clear_previous_run(out: &std::path::Path, csv: bool) -> std::io::Result<()> {
    let remove_file = |p: std::path::PathBuf| match std::fs::remove_file(p) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(e),
        _ => Ok(()),
    };
    if !csv {
        remove_file(out.join("recording.csv"))?;
    }
    match std::fs::remove_dir_all(out.join("plots")) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(e),
        _ => Ok(()),
    }
}

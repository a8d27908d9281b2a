//! `tailhook plot DIR`: the figures of a run folder (the scenario's
//! `[[plots]]`) or of a sweep folder (the sweep's `[[plots]]` and the
//! scenario's time plots, one line per run).

use crate::Outcome;
use std::path::Path;
use tailhook_master::sweep::{Sweep, plots, table::Manifest};
use tailhook_master::{figures, scenario};

pub fn main(dir: &Path, quiet: bool) -> Result<Outcome, String> {
    let written = if dir.join("sweep.json").is_file() {
        let path = dir.join("sweep.json");
        let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let manifest: Manifest = serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
        let sweep = Sweep::load(&manifest.sweep).map_err(|e| e.to_string())?;
        plots::render(&sweep, dir)?
    } else {
        run_plots(dir)?
    };
    if !quiet {
        for p in &written {
            eprintln!("wrote {}", p.display());
        }
        if written.is_empty() {
            eprintln!("{}: the scenario asks for no plots ([[plots]])", dir.display());
        }
    }
    Ok(Outcome::Done)
}

/// The figures of one run folder.
pub fn run_plots(dir: &Path) -> Result<Vec<std::path::PathBuf>, String> {
    let path = dir.join("summary.json");
    let text = std::fs::read_to_string(&path).map_err(|e| {
        format!("{}: {e} (expected a run folder with summary.json, or a sweep folder with sweep.json)", path.display())
    })?;
    let summary: serde_json::Value = serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    let file = summary["scenario_path"]
        .as_str()
        .ok_or_else(|| format!("{}: no scenario_path (recorded by an older tailhook?)", path.display()))?;
    let scenario = scenario::load(Path::new(file)).map_err(|e| e.to_string())?;
    let r = figures::render_run(&scenario, dir)?;
    for e in &r.skipped {
        eprintln!("warning: {e}");
    }
    Ok(r.written)
}

//! The sweep file: which scenario, which keys to vary and how to combine
//! them into runs.
//!
//! ```toml
//! scenario = "engagement.toml"         # relative to this file
//! description = "touchdown distance d"
//! expand = "grid"                      # grid (every combination) | zip (k-th of each)
//! timeout_s = 600                      # optional: wall time per run before it is stopped
//!
//! [parameters]                         # scenario keys (TOML dotted keys) -> values
//! "units.uav.parameters.touchdown_distance" = [0.0, 1.0, 2.0]
//! "units.hook.plugin" = ["hook-rigid", "hook-fe"]
//!
//! [labels]                             # optional: how plots show a column
//! "units.uav.parameters.touchdown_distance" = { name = "d", unit = "m" }
//! ```
//!
//! A key is any key of the scenario after its `base` chain is merged, so a
//! sweep varies parameters, fidelity levels (plugin names) or master
//! settings alike. Grid order: the first key varies slowest, so run numbers
//! read like nested loops in the file's order.
//!
//! A sampled study draws its runs from distributions instead of lists
//! ([`super::sampling`]):
//!
//! ```toml
//! expand = "monte-carlo"               # or "latin-hypercube" (samples = N), "morris"
//! samples = 400                        # monte-carlo, latin-hypercube: runs
//! trajectories = 20                    # morris: runs = trajectories x (keys + 1)
//! levels = 4                           # morris: quantile levels per key (even, default 4)
//! seed = 1                             # the study's random stream
//!
//! [distributions]
//! "units.uav.parameters.vz0" = { kind = "truncated-normal", mean = -4.5, sd = 0.5, min = -6.0, max = -3.0 }
//! "units.hook.plugin" = { kind = "discrete", values = ["hook-rigid", "hook-fe"], weights = [3, 1] }
//! ```

use super::sampling::{self, Distribution, Trajectory};
use crate::labels::Labels;
use crate::scenario::{Edit, ScenarioError, key_path};
use indexmap::IndexMap;
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// How the parameter lists combine.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Expand {
    /// Every combination (cartesian product).
    #[default]
    Grid,
    /// The k-th value of every list together; the lists have equal lengths.
    Zip,
    /// `samples` independent draws from `[distributions]`.
    MonteCarlo,
    /// `samples` draws from `[distributions]`, one in each of N
    /// equal-probability cells per key.
    LatinHypercube,
    /// Morris's elementary effects: `trajectories` one-at-a-time walks
    /// through `[distributions]`' quantile levels, for screening.
    Morris,
}

impl Expand {
    fn sampled(self) -> bool {
        !matches!(self, Self::Grid | Self::Zip)
    }
}

/// How the runs were made, as the statistics need to know it.
#[derive(Debug, Clone, PartialEq)]
pub enum Design {
    /// Grid or zip of listed values.
    Listed,
    /// Monte Carlo or Latin hypercube: each run a draw of equal weight.
    Sampled,
    /// Morris trajectories (the runs in trajectory order).
    Morris(Vec<Trajectory>),
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct SweepFile {
    scenario: PathBuf,
    #[serde(default)]
    description: Option<String>,
    #[serde(default)]
    expand: Expand,
    #[serde(default)]
    parameters: IndexMap<String, Vec<toml::Value>>,
    #[serde(default)]
    distributions: IndexMap<String, Distribution>,
    #[serde(default)]
    samples: Option<usize>,
    #[serde(default)]
    trajectories: Option<usize>,
    #[serde(default)]
    levels: Option<usize>,
    #[serde(default)]
    seed: Option<u64>,
    #[serde(default)]
    plots: Vec<SweepPlot>,
    #[serde(default)]
    labels: Labels,
    #[serde(default)]
    timeout_s: Option<f64>,
}

/// One `[[plots]]` entry of a sweep: metrics (results-table columns)
/// against a swept key, one line per value of the other keys.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SweepPlot {
    /// File stem: plots/<name>.png.
    pub name: String,
    #[serde(default)]
    pub title: Option<String>,
    /// A swept key (as written under [parameters]).
    pub x: String,
    /// Metric columns.
    pub y: Vec<String>,
    #[serde(default)]
    pub y_label: Option<String>,
    /// What the figure shows (default `lines`).
    #[serde(default)]
    pub kind: PlotKind,
}

/// The kinds of sweep figure.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum PlotKind {
    /// The `y` metrics against the swept key `x`, one line per combination
    /// of the other keys.
    #[default]
    Lines,
    /// Each run at (`x`, `y[0]`), two swept keys, marked safe or not by its
    /// verdict: where in the inputs the failures lie.
    Verdict,
}

/// One run of a sweep: its number (0-based, stable across shards) and the
/// values it sets.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSpec {
    pub index: usize,
    pub values: Vec<toml::Value>,
}

/// A loaded sweep.
#[derive(Debug, Clone)]
pub struct Sweep {
    pub file: PathBuf,
    pub scenario: PathBuf,
    pub description: Option<String>,
    /// Scenario keys as written and as paths.
    pub keys: Vec<String>,
    pub paths: Vec<Vec<String>>,
    pub runs: Vec<RunSpec>,
    /// How `expand` made the runs.
    pub expand: Expand,
    pub design: Design,
    /// The sampled keys' distributions, in key order (empty for listed
    /// values).
    pub distributions: Vec<Distribution>,
    pub plots: Vec<SweepPlot>,
    /// How the plots show the swept keys and plotted metrics.
    pub labels: Labels,
    /// Wall time one run may take [s] before it is stopped and marked
    /// `timeout` (runs in processes of their own only). Default: no limit.
    pub timeout_s: Option<f64>,
}

impl Sweep {
    pub fn load(file: &Path) -> Result<Self, ScenarioError> {
        let text = std::fs::read_to_string(file)
            .map_err(|e| ScenarioError::at(file, "", format!("cannot read the sweep file: {e}")))?;
        let de = toml::Deserializer::parse(&text)
            .map_err(|e| ScenarioError::at(file, "", format!("TOML syntax error: {}", e.message().trim())))?;
        let spec: SweepFile = serde_path_to_error::deserialize(de).map_err(|e| {
            let key = e.path().to_string();
            ScenarioError::at(file, if key == "." { String::new() } else { key }, e.into_inner().message().trim())
        })?;
        let (keys, runs, design) =
            if spec.expand.sampled() { sampled_runs(file, &spec)? } else { listed_runs(file, &spec)? };
        let mut paths = Vec::new();
        for key in &keys {
            let table = if spec.expand.sampled() { "distributions" } else { "parameters" };
            paths.push(key_path(key).map_err(|m| ScenarioError::at(file, format!("{table}.\"{key}\""), m))?);
        }
        for (i, p) in spec.plots.iter().enumerate() {
            if !keys.contains(&p.x) {
                return Err(ScenarioError::at(
                    file,
                    format!("plots[{i}].x"),
                    format!("\"{}\" is not a swept key (one of {keys:?})", p.x),
                ));
            }
            if p.kind == PlotKind::Verdict && !(p.y.len() == 1 && keys.contains(&p.y[0])) {
                return Err(ScenarioError::at(
                    file,
                    format!("plots[{i}].y"),
                    format!("kind = \"verdict\" plots two swept keys: expected y = [one of {keys:?}]"),
                ));
            }
        }
        let plotted: Vec<&String> = keys.iter().chain(spec.plots.iter().flat_map(|p| &p.y)).collect();
        for key in spec.labels.0.keys() {
            if !plotted.contains(&key) && !spec.expand.sampled() {
                return Err(ScenarioError::at(
                    file,
                    format!("labels.\"{key}\""),
                    format!("not a swept key or a plotted metric (one of {plotted:?})"),
                    // (a sampled study also labels the metrics of its histograms)
                ));
            }
        }
        let labels = spec.labels;
        if let Some((key, message)) = labels.check() {
            return Err(ScenarioError::at(file, format!("labels.\"{key}\""), message));
        }
        if let Some(t) = spec.timeout_s {
            if !(t.is_finite() && t > 0.0) {
                return Err(ScenarioError::at(file, "timeout_s", format!("{t}: expected a wall time > 0 s")));
            }
        }
        let dir = file.parent().unwrap_or(Path::new("."));
        Ok(Self {
            file: file.into(),
            scenario: dir.join(&spec.scenario),
            description: spec.description,
            keys,
            paths,
            runs: runs.into_iter().enumerate().map(|(index, values)| RunSpec { index, values }).collect(),
            expand: spec.expand,
            design,
            distributions: spec.distributions.into_values().collect(),
            plots: spec.plots,
            labels,
            timeout_s: spec.timeout_s,
        })
    }

    /// The scenario edits of one run.
    pub fn edits(&self, run: &RunSpec) -> Vec<Edit> {
        self.paths.iter().cloned().zip(run.values.iter().cloned()).collect()
    }
}

type Expanded = (Vec<String>, Vec<Vec<toml::Value>>, Design);

/// The runs of `grid` and `zip`: `[parameters]` lists, no distributions.
fn listed_runs(file: &Path, spec: &SweepFile) -> Result<Expanded, ScenarioError> {
    let expand = if spec.expand == Expand::Grid { "grid" } else { "zip" };
    if let Some(key) = sampled_only_key(spec) {
        return Err(ScenarioError::at(
            file,
            key,
            format!(
                "belongs to a sampled study (expand = \"monte-carlo\", \"latin-hypercube\" or \"morris\"), not expand = \"{expand}\""
            ),
        ));
    }
    if spec.parameters.is_empty() {
        return Err(ScenarioError::at(file, "parameters", "expected at least one scenario key with a list of values"));
    }
    if let Some((key, _)) = spec.parameters.iter().find(|(_, v)| v.is_empty()) {
        return Err(ScenarioError::at(file, format!("parameters.\"{key}\""), "expected a non-empty list of values"));
    }
    let lists: Vec<&Vec<toml::Value>> = spec.parameters.values().collect();
    let runs = match spec.expand {
        Expand::Zip => {
            let n = lists[0].len();
            if let Some((key, l)) = spec.parameters.iter().find(|(_, l)| l.len() != n) {
                return Err(ScenarioError::at(
                    file,
                    format!("parameters.\"{key}\""),
                    format!("expand = \"zip\" needs lists of equal length: {} values, the first list has {n}", l.len()),
                ));
            }
            (0..n).map(|k| lists.iter().map(|l| l[k].clone()).collect()).collect()
        }
        _ => grid(&lists),
    };
    Ok((spec.parameters.keys().cloned().collect(), runs, Design::Listed))
}

/// The key a listed sweep must not have, if it has one.
fn sampled_only_key(spec: &SweepFile) -> Option<&'static str> {
    if !spec.distributions.is_empty() {
        Some("distributions")
    } else if spec.samples.is_some() {
        Some("samples")
    } else if spec.trajectories.is_some() {
        Some("trajectories")
    } else if spec.levels.is_some() {
        Some("levels")
    } else if spec.seed.is_some() {
        Some("seed")
    } else {
        None
    }
}

/// The runs of a sampled study, drawn from `[distributions]`.
fn sampled_runs(file: &Path, spec: &SweepFile) -> Result<Expanded, ScenarioError> {
    let at = |key: &str, m: String| ScenarioError::at(file, key, m);
    if !spec.parameters.is_empty() {
        return Err(at(
            "parameters",
            "a sampled study draws every key from [distributions]; give fixed values in the scenario \
             and listed choices as kind = \"discrete\""
                .into(),
        ));
    }
    if spec.distributions.is_empty() {
        return Err(at("distributions", "expected at least one scenario key with a distribution".into()));
    }
    for (key, d) in &spec.distributions {
        d.check().map_err(|m| at(&format!("distributions.\"{key}\""), m))?;
    }
    let seed = spec
        .seed
        .ok_or_else(|| at("seed", "expected seed = S (an integer): the study's random stream, so it repeats".into()))?;
    let dists: Vec<Distribution> = spec.distributions.values().cloned().collect();
    let keys: Vec<String> = spec.distributions.keys().cloned().collect();
    if spec.expand == Expand::Morris {
        if let Some(key) = spec.samples.map(|_| "samples") {
            return Err(at(key, "morris takes trajectories = R (runs: R x (keys + 1)), not samples".into()));
        }
        let r = spec
            .trajectories
            .ok_or_else(|| at("trajectories", "expected trajectories = R >= 2 for expand = \"morris\"".into()))?;
        if r < 2 {
            return Err(at(
                "trajectories",
                format!("{r}: expected at least 2 trajectories (an effect's spread needs two)"),
            ));
        }
        let levels = spec.levels.unwrap_or(4);
        if levels < 2 || levels % 2 != 0 {
            return Err(at("levels", format!("{levels}: expected an even number of levels >= 2")));
        }
        let (runs, walks) = sampling::morris(&dists, r, levels, seed);
        return Ok((keys, runs, Design::Morris(walks)));
    }
    for key in ["trajectories", "levels"] {
        let given = if key == "trajectories" { spec.trajectories.is_some() } else { spec.levels.is_some() };
        if given {
            return Err(at(
                key,
                "belongs to expand = \"morris\"; monte-carlo and latin-hypercube take samples = N".into(),
            ));
        }
    }
    let n = spec.samples.ok_or_else(|| at("samples", "expected samples = N >= 1 (the number of runs)".into()))?;
    if n == 0 {
        return Err(at("samples", "0: expected at least one sample".into()));
    }
    let runs = if spec.expand == Expand::MonteCarlo {
        sampling::monte_carlo(&dists, n, seed)
    } else {
        sampling::latin_hypercube(&dists, n, seed)
    };
    Ok((keys, runs, Design::Sampled))
}

/// Every combination, the first list varying slowest.
fn grid(lists: &[&Vec<toml::Value>]) -> Vec<Vec<toml::Value>> {
    let mut out: Vec<Vec<toml::Value>> = vec![Vec::new()];
    for list in lists {
        out = out
            .into_iter()
            .flat_map(|prefix| list.iter().map(move |v| [prefix.clone(), vec![v.clone()]].concat()))
            .collect();
    }
    out
}

/// A shard `K/N` (1 <= K <= N): the runs whose index is K - 1 modulo N, so
/// every shard gets a spread of the sweep rather than one corner of it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub k: usize,
    pub n: usize,
}

impl Shard {
    pub fn parse(text: &str) -> Result<Self, String> {
        let bad = || format!("--shard {text}: expected K/N with 1 <= K <= N (e.g. 2/8)");
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let (k, n): (usize, usize) = (k.trim().parse().map_err(|_| bad())?, n.trim().parse().map_err(|_| bad())?);
        if k == 0 || k > n {
            return Err(bad());
        }
        Ok(Self { k, n })
    }

    pub fn contains(&self, index: usize) -> bool {
        index % self.n == self.k - 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_varies_the_first_key_slowest() {
        let a = vec![toml::Value::Integer(1), toml::Value::Integer(2)];
        let b = vec![toml::Value::from("x"), toml::Value::from("y"), toml::Value::from("z")];
        let g = grid(&[&a, &b]);
        assert_eq!(g.len(), 6);
        assert_eq!(g[0], vec![a[0].clone(), b[0].clone()]);
        assert_eq!(g[2], vec![a[0].clone(), b[2].clone()]);
        assert_eq!(g[3], vec![a[1].clone(), b[0].clone()]);
    }

    /// A sampled study's file, loaded; Err is the message.
    fn sampled(body: &str) -> Result<Sweep, String> {
        let d = tempfile::tempdir().unwrap();
        let file = d.path().join("study.toml");
        std::fs::write(&file, format!("scenario = \"s.toml\"\n{body}")).unwrap();
        Sweep::load(&file).map_err(|e| e.to_string())
    }

    /// Each bad sampled study is refused naming its key and what was expected.
    #[test]
    fn bad_sampled_studies_name_the_key() {
        let dist = "[distributions]\n\"units.a.parameters.x\" = { kind = \"uniform\", min = 0.0, max = 1.0 }\n";
        let cases = [
            (format!("expand = \"monte-carlo\"\nsamples = 4\n{dist}"), "seed", "expected seed = S"),
            (format!("expand = \"monte-carlo\"\nseed = 1\n{dist}"), "samples", "expected samples = N"),
            (format!("expand = \"morris\"\nseed = 1\ntrajectories = 4\nlevels = 3\n{dist}"), "levels", "even"),
            (format!("expand = \"morris\"\nseed = 1\nsamples = 4\n{dist}"), "samples", "trajectories"),
            (format!("expand = \"grid\"\nseed = 1\n{dist}"), "distributions", "sampled study"),
            (
                "expand = \"latin-hypercube\"\nsamples = 4\nseed = 1\n[distributions]\n\"k\" = { kind = \"normal\", mean = 1.0, sd = 0.0 }\n"
                    .into(),
                "distributions.\"k\"",
                "sd > 0",
            ),
            (
                "expand = \"monte-carlo\"\nsamples = 4\nseed = 1\n[distributions]\n\"k\" = { kind = \"beta\", a = 1.0 }\n"
                    .into(),
                "distributions.k",
                "unknown variant",
            ),
            (
                format!("expand = \"monte-carlo\"\nsamples = 4\nseed = 1\n[parameters]\n\"units.a.parameters.y\" = [1.0]\n{dist}"),
                "parameters",
                "discrete",
            ),
            (
                format!(
                    "expand = \"monte-carlo\"\nsamples = 4\nseed = 1\n{dist}[[plots]]\nname = \"v\"\nkind = \"verdict\"\nx = \"units.a.parameters.x\"\ny = [\"runout_m\"]\n"
                ),
                "plots[0].y",
                "two swept keys",
            ),
        ];
        for (body, key, expected) in cases {
            let e = sampled(&body).expect_err(&body);
            assert!(e.contains("study.toml") && e.contains(key) && e.contains(expected), "{body}\n-> {e}");
        }
        let ok = sampled(&format!("expand = \"morris\"\nseed = 1\ntrajectories = 3\n{dist}")).unwrap();
        assert_eq!(ok.runs.len(), 3 * 2);
        assert!(matches!(ok.design, Design::Morris(ref w) if w.len() == 3));
    }

    #[test]
    fn shards_partition_the_runs() {
        let shards: Vec<Shard> = (1..=3).map(|k| Shard::parse(&format!("{k}/3")).unwrap()).collect();
        for i in 0..10 {
            assert_eq!(shards.iter().filter(|s| s.contains(i)).count(), 1);
        }
        assert!(Shard::parse("0/3").is_err() && Shard::parse("4/3").is_err() && Shard::parse("x").is_err());
    }
}

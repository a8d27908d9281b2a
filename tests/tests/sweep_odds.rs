//! Sampled studies (issue 22): a Monte Carlo and a Latin hypercube estimate
//! of a probability known in closed form, Morris effects of a linear model
//! against its exact coefficients, and sampled runs that do not depend on
//! the shard count or the worker threads.

use std::path::{Path, PathBuf};
use std::process::Command;
use tailhook_master::sweep::statistics::Statistics;
use tailhook_master::sweep::{Runner, Sweep, SweepOptions, run_sweep};
use tailhook_tests::{ensure_plugins, tailhook_binary, workspace_root};

/// Spring stiffness of the free mass [N/m] and its mass [kg]: ω = sqrt(10) rad/s.
const K1: f64 = 10.0;
/// The amplitude limit [m].
const LIMIT_M: f64 = 7.905694150420948;
/// Largest initial velocity [m/s]: v ~ U(0, V_MAX).
const V_MAX: f64 = 100.0;

/// One mass on a spring, its force input held at 0:
/// x1(t) = v / ω sin(ω t), integrated exactly by the unit. Over 0.6 s (past
/// the quarter period, 0.497 s) on the 1 ms grid its largest |x1| is v / ω
/// to 1.3e-6, so the run is safe (amplitude <= LIMIT_M) exactly when
/// v <= LIMIT_M ω, and with v ~ U(0, V_MAX), P(safe) = LIMIT_M ω / V_MAX
/// = 0.25.
fn free_mass_scenario(dir: &Path) -> PathBuf {
    free_mass_scenario_with(dir, "")
}

/// [`free_mass_scenario`] with `extra` appended (more metrics and limits).
fn free_mass_scenario_with(dir: &Path, extra: &str) -> PathBuf {
    let text = format!(
        r#"description = "a free mass on a spring, x1 = v / omega sin(omega t)"
[master]
algorithm = "jacobi"
macro_step = 1e-3
stop_time = 0.6
record_every = 0.1

[units.left]
plugin = "twomass-left"
parameters = {{ m1 = 1.0, k1 = {K1}, x1_0 = 0.0, v1_0 = 1.0 }}
inputs = {{ F = 0.0 }}

[[metrics]]
name = "amplitude_m"
kind = "max-abs"
signal = "left.x1"

[[limits]]
metric = "amplitude_m"
max = {LIMIT_M}
why = "the test's amplitude bound: safe when v <= 25 m/s"
{extra}"#
    );
    let file = dir.join("free_mass.toml");
    std::fs::write(&file, text).unwrap();
    file
}

fn study(dir: &Path, name: &str, body: &str) -> PathBuf {
    let file = dir.join(format!("{name}.toml"));
    std::fs::write(&file, body).unwrap();
    file
}

/// Runs `file` in this process on `jobs` threads; the statistics of sweep.json.
fn run_in_process(file: &Path, out: &Path, jobs: usize) -> Statistics {
    ensure_plugins();
    let sweep = Sweep::load(file).unwrap();
    let opts = SweepOptions {
        out_dir: out.into(),
        jobs,
        shard: None,
        progress: false,
        verbosity: tailhook_interfaces::import::Verbosity::Quiet,
        runner: Runner::InThread,
    };
    let report = run_sweep(&sweep, &opts).unwrap();
    assert_eq!(report.manifest.failed, 0);
    report.manifest.statistics.expect("a whole sweep has statistics")
}

fn velocity_study(expand: &str, samples: usize, seed: u64) -> String {
    format!(
        r#"scenario = "free_mass.toml"
expand = "{expand}"
samples = {samples}
seed = {seed}

[distributions]
"units.left.parameters.v1_0" = {{ kind = "uniform", min = 0.0, max = {V_MAX} }}
"#
    )
}

/// Monte Carlo: the true 0.25 inside the 95 % Wilson interval of 400 runs,
/// and the interval as wide as the binomial's sampling error says (half
/// width 1.96 sqrt(p (1 - p) / n) = 0.042, within 15 %). Latin hypercube:
/// one run per 1/400 of the velocity range, so only the run in the cell
/// holding v = 25 m/s can be misjudged: its estimate is within 1/400 of
/// 0.25.
#[test]
fn sampled_studies_estimate_a_closed_form_probability() {
    let d = tempfile::tempdir().unwrap();
    free_mass_scenario(d.path());
    let p_true = LIMIT_M * K1.sqrt() / V_MAX;
    assert!((p_true - 0.25).abs() < 1e-12);

    let mc = study(d.path(), "mc", &velocity_study("monte-carlo", 400, 11));
    let s = run_in_process(&mc, &d.path().join("mc"), 2);
    let safe = s.safe.expect("limits give a verdict");
    assert_eq!(safe.of, 400);
    let [lo, hi] = safe.interval_95;
    eprintln!("Monte Carlo: {} [{lo}, {hi}]", safe.probability);
    assert!(lo < p_true && p_true < hi, "{safe:?}");
    let half = 1.959963984540054 * (p_true * (1.0 - p_true) / 400.0).sqrt();
    assert!(((hi - lo) / 2.0 / half - 1.0).abs() < 0.15, "half width {} against {half}", (hi - lo) / 2.0);
    assert_eq!(s.violations.len(), 1);
    assert_eq!(s.violations[0].limit, "amplitude_m");
    assert_eq!(s.violations[0].odds.count, 400 - safe.count);
    // The amplitude's quantiles are v / ω's: its median is that of U(0,
    // 100) / sqrt(10) = 15.81 m, within the sampling error of a median
    // (about 1.25 / sqrt(400) of the range: 1.0 m).
    let q50 = s.metrics["amplitude_m"].q50;
    assert!((q50 - 50.0 / K1.sqrt()).abs() < 1.0, "median {q50}");
    // The input drives the amplitude one to one in rank.
    let rho = s.rank_correlation["amplitude_m"]["units.left.parameters.v1_0"];
    assert!((rho - 1.0).abs() < 1e-12, "{rho}");

    let lhs = study(d.path(), "lhs", &velocity_study("latin-hypercube", 400, 11));
    let s = run_in_process(&lhs, &d.path().join("lhs"), 2);
    let p = s.safe.unwrap().probability;
    eprintln!("Latin hypercube: {p}");
    assert!((p - p_true).abs() <= 1.0 / 400.0 + 1e-12, "{p}");
}

/// The two-mass oscillator's x1 at 1 s is linear in the four initial
/// conditions, x1(T) = sum a_i s_i, so every elementary effect of input i
/// is a_i times its range: Morris's mu is that exactly, mu* its magnitude,
/// sigma zero. The a_i come from the modal solution of M x'' + K x = 0
/// (nalgebra's eigen-decomposition, independent of the master). Measured:
/// the co-simulation's effects (macro step 0.1 ms) within 3.2e-6 of the
/// exact ones, relative to the largest, and their spread 3.6e-14 (round-off);
/// bounds 3e-5 and 1e-12.
#[test]
fn morris_effects_of_a_linear_model_are_its_coefficients() {
    let d = tempfile::tempdir().unwrap();
    let scenario = workspace_root().join("scenarios/verification/two_mass_oscillator.toml");
    let ranges = [
        ("units.left.parameters.x1_0", -0.1, 0.1),
        ("units.left.parameters.v1_0", 50.0, 150.0),
        ("units.right.parameters.x2_0", -0.05, 0.15),
        ("units.right.parameters.v2_0", -150.0, -50.0),
    ];
    let mut text = format!(
        "scenario = \"{}\"\nexpand = \"morris\"\ntrajectories = 8\nlevels = 4\nseed = 5\n\n[distributions]\n",
        scenario.display()
    );
    for (k, lo, hi) in ranges {
        text += &format!("\"{k}\" = {{ kind = \"uniform\", min = {lo}, max = {hi} }}\n");
    }
    text += "\"master.stop_time\" = { kind = \"discrete\", values = [1.0] }\n";
    text += "\"master.macro_step\" = { kind = \"discrete\", values = [1e-4] }\n";
    let file = study(d.path(), "morris", &text);
    let s = run_in_process(&file, &d.path().join("morris"), 2);
    assert_eq!(s.runs, 8 * 7);

    let (k1, kc, k2, t) = (10.0, 100.0, 1000.0, 1.0);
    let k = nalgebra::Matrix2::<f64>::new(k1 + kc, -kc, -kc, kc + k2);
    let eig = nalgebra::SymmetricEigen::new(k);
    let v = eig.eigenvectors;
    let coefficient = |row: usize, velocity: bool| -> f64 {
        (0..2)
            .map(|j| {
                let w = eig.eigenvalues[j].sqrt();
                v[(0, j)] * v[(row, j)] * if velocity { (w * t).sin() / w } else { (w * t).cos() }
            })
            .sum()
    };
    let exact = [coefficient(0, false), coefficient(0, true), coefficient(1, false), coefficient(1, true)];
    let effects = &s.morris["x1_final_m"];
    let scale = ranges.iter().zip(&exact).map(|((_, lo, hi), a)| (a * (hi - lo)).abs()).fold(0.0, f64::max);
    for ((key, lo, hi), a) in ranges.iter().zip(exact) {
        let e = &effects[*key];
        let want = a * (hi - lo);
        eprintln!("{key}: mu {} (exact {want}), sigma {}", e.mu, e.sigma);
        assert_eq!(e.effects, 8);
        assert!((e.mu - want).abs() < 3e-5 * scale, "{key}: mu {} against {want}", e.mu);
        assert!((e.mu_star - want.abs()).abs() < 3e-5 * scale, "{key}: mu* {}", e.mu_star);
        assert!(e.sigma < 1e-12 * scale, "{key}: sigma {}", e.sigma);
    }
    // The discrete inputs with one value never move anything.
    for key in ["master.stop_time", "master.macro_step"] {
        assert_eq!(effects[key].mu_star, 0.0);
    }
}

/// The same seed gives the same runs and the same table whatever the
/// shard count or the worker threads: three shards (one thread each)
/// merged equal the unsharded table (two threads) byte for byte, and its
/// statistics; a partial folder (shard 2 of 3 missing) merges into the
/// table of what ran and names the missing shard.
#[test]
fn sampled_runs_do_not_depend_on_shards_or_threads() {
    ensure_plugins();
    let d = tempfile::tempdir().unwrap();
    free_mass_scenario(d.path());
    let text = velocity_study("latin-hypercube", 10, 3)
        + "\"units.left.parameters.k1\" = { kind = \"truncated-normal\", mean = 10.0, sd = 2.0, min = 5.0, max = 20.0 }\n";
    let file = study(d.path(), "lhs", &text);
    let cli = |args: &[&str]| {
        let o = Command::new(tailhook_binary()).arg("-q").arg("sweep").args(args).output().unwrap();
        (
            o.status.code(),
            String::from_utf8_lossy(&o.stdout).to_string(),
            String::from_utf8_lossy(&o.stderr).to_string(),
        )
    };
    let f = file.to_str().unwrap();
    let whole = d.path().join("whole");
    let (code, stdout, err) = cli(&[f, "--out", whole.to_str().unwrap(), "--jobs", "2"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(stdout.contains("P(safe) = "), "{stdout}");
    let sharded = d.path().join("sharded");
    for k in 1..=3 {
        let (code, _, err) = cli(&[f, "--out", sharded.to_str().unwrap(), "--jobs", "1", "--shard", &format!("{k}/3")]);
        assert_eq!(code, Some(0), "{err}");
    }
    let o = Command::new(tailhook_binary()).args(["-q", "sweep", "merge", sharded.to_str().unwrap()]).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let read = |p: &Path| std::fs::read_to_string(p).unwrap();
    assert_eq!(read(&whole.join("results.csv")), read(&sharded.join("results.csv")));
    let stats = |p: &Path| -> serde_json::Value {
        serde_json::from_str::<serde_json::Value>(&read(&p.join("sweep.json"))).unwrap()["statistics"].clone()
    };
    assert_eq!(stats(&whole), stats(&sharded));
    assert!(whole.join("plots/histogram_amplitude_m.png").is_file());
    assert!(whole.join("plots/tornado_safe.png").is_file());

    // Shard 2 of 3 gone: the rows of 1 and 3, the missing one named, exit 1.
    std::fs::remove_file(sharded.join("sweep.shard-2-of-3.json")).unwrap();
    let o = Command::new(tailhook_binary()).args(["sweep", "merge", sharded.to_str().unwrap()]).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("shards [2] of 3 are missing"), "{err}");
    let table = read(&sharded.join("results.csv"));
    let runs: Vec<&str> = table.lines().skip(1).map(|l| l.split(',').next().unwrap()).collect();
    assert_eq!(runs, ["0", "2", "3", "5", "6", "8", "9"]);
    let merged: serde_json::Value = serde_json::from_str(&read(&sharded.join("sweep.json"))).unwrap();
    assert_eq!(merged["missing_shards"], serde_json::json!([2]));
    assert_eq!(merged["statistics"]["runs"], 7);
}

/// Regression: a limit that no run violated was left out of the statistics
/// (only violated limits were counted), so the command printed neither its
/// odds nor the inputs' effects on its metric, the answer a study whose runs
/// are all safe exists to give. Every limit is listed now; one no run can
/// violate (the speed never exceeds its initial 100 m/s at most) has 0 of
/// N and Wilson's upper bound z^2 / (N + z^2) = 0.08764 at N = 40.
#[test]
fn a_limit_no_run_violates_is_listed_with_its_upper_bound() {
    let d = tempfile::tempdir().unwrap();
    let never = r#"
[[metrics]]
name = "peak_speed_m_s"
kind = "max-abs"
signal = "left.v1"

[[limits]]
metric = "peak_speed_m_s"
max = 1000.0
why = "above any initial velocity drawn"
"#;
    free_mass_scenario_with(d.path(), never);
    let mc = study(d.path(), "mc", &velocity_study("monte-carlo", 40, 5));
    let s = run_in_process(&mc, &d.path().join("mc"), 2);
    let names: Vec<&str> = s.violations.iter().map(|v| v.limit.as_str()).collect();
    assert_eq!(names, ["amplitude_m", "peak_speed_m_s"], "{:?}", s.violations);
    let never = &s.violations[1].odds;
    let z2 = 1.959963984540054_f64.powi(2);
    assert_eq!((never.count, never.of), (0, 40));
    assert!((never.interval_95[1] - z2 / (40.0 + z2)).abs() < 1e-12, "{never:?}");
    assert!(s.rank_correlation.contains_key("peak_speed_m_s"));
}

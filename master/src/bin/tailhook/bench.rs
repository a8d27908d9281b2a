//! `tailhook bench`: the master's cost per macro step beside other masters
//! running the same exported FMUs (Ecos, FMPy, libcosim, where their Python
//! packages are installed), and with `--arrest` the arrested landing at
//! each fidelity combination with each unit's share of the wall time.
//!
//! The two-mass oscillator (the built-in scenario, two units, three wires)
//! is exported as an SSP archive, so every master runs the same FMU
//! binaries. Each master's figure is the wall time of a block of macro
//! steps divided by their number, after the same number of steps of
//! warm-up in the Python masters; tailhook's is the run's macro-step loop
//! alone (`stepping_wall_time_s` of its summary). The fastest of R blocks
//! counts. Speed is measured here, never asserted in a test.

use crate::Outcome;
use std::path::Path;
use std::process::Command;
use tailhook_master::{RunOptions, scenario};

/// The built-in scenario `tailhook run` runs when given none.
const TWO_MASS: &str = include_str!("../../../../scenarios/verification/two_mass_oscillator.toml");

/// Macro step of every two-mass run, s (the scenario's).
const STEP: f64 = 1e-3;

/// The Python masters, each timed over N steps after N steps of warm-up
/// (the fastest of R blocks);
/// prints one line `name seconds_per_step` per master it could import, or
/// `name missing: why`.
const PYTHON_MASTERS: &str = r#"
import sys, time, zipfile, tempfile, os
ssp, n, h, repeat = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
def fastest(block):
    # The shortest of `repeat` timed blocks: this VM's wall times vary by
    # up to 2x from one block to the next.
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter(); block(); best = min(best, time.perf_counter() - t0)
    return best / n
def report(name, run):
    try:
        print(name, repr(run()), flush=True)
    except ImportError as e:
        print(name, "missing:", e, flush=True)
    except Exception as e:
        print(name, "failed:", repr(e), flush=True)
def ecos():
    from ecospy import EcosSimulation
    sim = EcosSimulation(ssp_path=ssp, step_size=h)
    sim.init()
    sim.step(n)
    s = fastest(lambda: sim.step(n))
    sim.terminate()
    return s
def libcosim():
    from libcosimpy.CosimLogging import log_output_level, CosimLogLevel
    log_output_level(CosimLogLevel.ERROR)
    from libcosimpy.CosimExecution import CosimExecution
    ex = CosimExecution.from_ssp_file(ssp, step_size=int(round(h * 1e9)))
    ex.step(n)
    return fastest(lambda: ex.step(n))
def fmpy():
    # FMPy is an FMU runner, not a master: the loop below is the master
    # a Python user writes with it (Jacobi, inputs held over the step).
    from fmpy import read_model_description, extract
    from fmpy.fmi2 import FMU2Slave
    d = tempfile.mkdtemp()
    with zipfile.ZipFile(ssp) as z:
        z.extractall(d)
    units = {}
    for name in ("left", "right"):
        # The units' defaults, not the .ssv values: a step costs the same.
        path = os.path.join(d, "resources", name + ".fmu")
        md = read_model_description(path)
        s = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        s.instantiate(); s.setupExperiment(startTime=0.0); s.enterInitializationMode(); s.exitInitializationMode()
        units[name] = (s, {v.name: v.valueReference for v in md.modelVariables})
    (l, lv), (r, rv) = units["left"], units["right"]
    lx, rin, rfc, lf = [lv["x1"], lv["v1"]], [rv["x1"], rv["v1"]], [rv["Fc"]], [lv["F"]]
    clock = [0.0]
    def steps():
        t = clock[0]
        for _ in range(n):
            x = l.getReal(lx); f = r.getReal(rfc)
            r.setReal(rin, x); l.setReal(lf, f)
            l.doStep(t, h); r.doStep(t, h); t += h
        clock[0] = t
    steps()
    return fastest(steps)
report("Ecos", ecos)
report("FMPy", fmpy)
report("libcosim", libcosim)
"#;

pub fn main(
    steps: u64,
    repeat: u32,
    python: Option<&Path>,
    arrest: Option<&Path>,
    quiet: bool,
) -> Result<Outcome, String> {
    if steps == 0 || repeat == 0 {
        return Err("--steps and --repeat: expected positive numbers".into());
    }
    let dir = tempfile::tempdir().map_err(|e| format!("no scratch folder: {e}"))?;
    println!(
        "Master cost per macro step, split two-mass oscillator (2 units, 3 wires, h = 1 ms), fastest of {repeat} blocks of {steps} steps:"
    );
    println!("{:<50} {:>10} {:>15} {:>14}", "master", "us / step", "us / unit-step", "x tailhook bare");
    let fastest = |text: &str| -> Result<f64, String> {
        (0..repeat).map(|_| tailhook_per_step(text, steps, dir.path())).try_fold(f64::INFINITY, |a, s| Ok(a.min(s?)))
    };
    let full = fastest(&two_mass(false)?)?;
    let bare = fastest(&two_mass(true)?)?;
    let row = |name: &str, s: f64| {
        println!("{name:<50} {:>10.3} {:>15.3} {:>13.2}x", s * 1e6, s * 1e6 / 2.0, s / bare);
    };
    row("tailhook, Gauss-Seidel, extrapolation 1, metrics", full);
    row("tailhook bare: Jacobi, held inputs, no metrics", bare);
    let ssp = dir.path().join("two_mass.ssp");
    let bare_scenario =
        scenario::parse(&two_mass(true)?, Path::new("<two-mass bench>"), Path::new(".")).map_err(|e| e.to_string())?;
    tailhook_master::ssp::export::write(&bare_scenario, &[], &ssp)?;
    let python = python.map(Path::to_path_buf).unwrap_or_else(default_python);
    match Command::new(&python)
        .arg("-c")
        .arg(PYTHON_MASTERS)
        .arg(&ssp)
        .arg(steps.to_string())
        .arg(STEP.to_string())
        .arg(repeat.to_string())
        .output()
    {
        Ok(o) => {
            // Only the script's own lines (a master may log to stdout too).
            for line in String::from_utf8_lossy(&o.stdout).lines() {
                let (name, rest) = line.split_once(' ').unwrap_or((line, ""));
                if !["Ecos", "FMPy", "libcosim"].contains(&name) {
                    continue;
                }
                match rest.trim().parse::<f64>() {
                    Ok(s) => row(name, s),
                    Err(_) => println!("{name:<50} {rest}"),
                }
            }
            if !o.status.success() && !quiet {
                eprintln!("{}: {}", python.display(), String::from_utf8_lossy(&o.stderr).trim());
            }
        }
        Err(e) => println!("(no Python masters: {} does not run: {e})", python.display()),
    }
    if let Some(file) = arrest {
        arrest_table(file, dir.path())?;
    }
    Ok(Outcome::Done)
}

/// The FMPy virtual environment the tests make, else `python3`.
fn default_python() -> std::path::PathBuf {
    let venv = Path::new("target/fmpy-venv/bin/python");
    if venv.is_file() { venv.to_path_buf() } else { "python3".into() }
}

/// The two-mass scenario text; `bare`: Jacobi with held inputs and no
/// metrics or closed-form reference, what the other masters do.
fn two_mass(bare: bool) -> Result<String, String> {
    let mut doc: toml::Table = toml::from_str(TWO_MASS).map_err(|e| e.to_string())?;
    if bare {
        let master = doc.get_mut("master").and_then(|m| m.as_table_mut()).ok_or("the scenario has no [master]")?;
        master.insert("algorithm".into(), "jacobi".into());
        master.insert("extrapolation".into(), 0.into());
        doc.remove("metrics");
        doc.remove("reference");
    }
    toml::to_string(&doc).map_err(|e| e.to_string())
}

/// Seconds per macro step of `text` over `steps` steps: the run's
/// `stepping_wall_time_s` (its macro-step loop alone) over the steps (one
/// sample recorded, at the stop).
fn tailhook_per_step(text: &str, steps: u64, dir: &Path) -> Result<f64, String> {
    let stop = steps as f64 * STEP;
    let mut doc: toml::Table = toml::from_str(text).map_err(|e| e.to_string())?;
    if let Some(m) = doc.get_mut("master").and_then(|m| m.as_table_mut()) {
        m.insert("stop_time".into(), stop.into());
        m.insert("record_every".into(), stop.into());
    }
    let text = toml::to_string(&doc).map_err(|e| e.to_string())?;
    let s = scenario::parse(&text, Path::new("<two-mass bench>"), Path::new(".")).map_err(|e| e.to_string())?;
    let opts = RunOptions { out_dir: dir.join("tailhook"), ..Default::default() };
    let outcome = tailhook_master::run(&s, &opts).map_err(|e| e.to_string())?;
    if let Some(f) = outcome.failure {
        return Err(format!("the two-mass bench run failed: {f:?}"));
    }
    let stepping = outcome.summary["stepping_wall_time_s"].as_f64().ok_or("no stepping_wall_time_s in the summary")?;
    Ok(stepping / steps as f64)
}

/// The arrested landing at each hook and cable level (point tires): wall
/// time, real-time factor and each unit's share.
fn arrest_table(file: &Path, dir: &Path) -> Result<(), String> {
    println!();
    println!("The arrested landing, {} (point tires):", file.display());
    println!(
        "{:<26} {:>8} {:>9} {:>7} {:>7} {:>7} {:>7} {:>7}",
        "hook + cable", "wall s", "x real", "cable", "hook", "others", "master", "init"
    );
    for hook in ["hook-rigid", "hook-fe"] {
        for cable in ["cable-string", "cable-fe"] {
            let edits = [
                (scenario::key_path("units.hook.plugin")?, toml::Value::from(hook)),
                (scenario::key_path("units.cable.plugin")?, toml::Value::from(cable)),
            ];
            let s = scenario::load_with(file, &edits).map_err(|e| e.to_string())?;
            let opts = RunOptions { out_dir: dir.join(format!("{hook}-{cable}")), ..Default::default() };
            let outcome = tailhook_master::run(&s, &opts).map_err(|e| e.to_string())?;
            let summary = &outcome.summary;
            let wall = summary["wall_time_s"].as_f64().unwrap_or(f64::NAN);
            let simulated = summary["simulated_time_s"].as_f64().unwrap_or(f64::NAN);
            let stepping = summary["stepping_wall_time_s"].as_f64().unwrap_or(f64::NAN);
            let units = summary["units"].as_object().cloned().unwrap_or_default();
            let share = |name: &str| units.get(name).and_then(|u| u["wall_time_s"].as_f64()).unwrap_or(0.0);
            let all: f64 = units.values().filter_map(|u| u["wall_time_s"].as_f64()).sum();
            let (c, h) = (share("cable"), share("hook"));
            let pct = |x: f64| format!("{:.0} %", 100.0 * x / wall);
            println!(
                "{:<26} {:>8.2} {:>9.2} {:>7} {:>7} {:>7} {:>7} {:>7}",
                format!("{hook} + {cable}"),
                wall,
                simulated / wall,
                pct(c),
                pct(h),
                pct(all - c - h),
                pct((stepping - all).max(0.0)),
                pct((wall - stepping).max(0.0))
            );
        }
    }
    println!("(shares of the wall time: the units' steps; master: the rest of the macro-step loop (coupling, books,");
    println!(" recording); init: loading, initializing (the pendant settles on its supports) and the summary;");
    println!(" x real = simulated / wall seconds)");
    Ok(())
}

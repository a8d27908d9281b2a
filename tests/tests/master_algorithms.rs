//! Master algorithms beyond a fixed-step explicit exchange: iterative
//! coupling with rollback, algebraic-loop handling, rollback trust,
//! parallel Jacobi, and macro-step control on a contact event.

use tailhook_tests::{build_c_fixture, run_text, two_mass_scenario, write_scenario};

fn iterative_two_mass(h: f64, tolerance: f64) -> (f64, serde_json::Value) {
    let mut text = two_mass_scenario("iterative", 2, h, 10.0);
    text.push_str(&format!("\n[master.iteration]\ntolerance = {tolerance:e}\nmax_iterations = 50\n"));
    let d = tempfile::tempdir().unwrap();
    let out = run_text(d.path(), &text).unwrap();
    assert!(out.failure.is_none(), "{:?}", out.failure);
    (out.summary["metrics"]["max_abs_error_x1_m"].as_f64().unwrap(), out.summary["algorithm_report"].clone())
}

#[test]
fn iterative_coupling_converges_to_the_monolithic_solution_as_the_tolerance_falls() {
    // The monolithic unit reproduces the closed form to round-off (see
    // two_mass_convergence), so the closed-form error is the distance to it.
    let h = 1e-3;
    let tolerances = [1e-2, 1e-4, 1e-6, 1e-8, 1e-10];
    let runs: Vec<(f64, serde_json::Value)> = tolerances.iter().map(|&t| iterative_two_mass(h, t)).collect();
    for ((e, report), tol) in runs.iter().zip(tolerances) {
        eprintln!("tolerance {tol:e}: error {e:e} m, {report}");
        assert_eq!(report["steps_at_iteration_cap"], 0, "tolerance {tol}: {report}");
    }
    let errs: Vec<f64> = runs.iter().map(|r| r.0).collect();
    // Loose tolerances stop early and are off by more; from 1e-6 on the
    // iteration has converged and the error no longer changes (within 2 %).
    assert!(errs[0] > 10.0 * errs[4] && errs[1] > 10.0 * errs[4], "{errs:?}");
    for e in &errs[2..] {
        assert!((e / errs[4] - 1.0).abs() < 0.02, "{errs:?}");
    }
    // What remains at convergence is the interpolation of the interface
    // inside a step, O(h^3): halving h divides it by about 8.
    let (finer, _) = iterative_two_mass(h / 2.0, 1e-10);
    let order = (errs[4] / finer).log2();
    assert!(order > 2.7, "converged iterative coupling order {order:.2} ({} -> {finer})", errs[4]);
    // And converged iteration beats the explicit Gauss-Seidel at the same step.
    let d = tempfile::tempdir().unwrap();
    let gs = run_text(d.path(), &two_mass_scenario("gauss-seidel", 2, h, 10.0)).unwrap();
    let gs_error = gs.summary["metrics"]["max_abs_error_x1_m"].as_f64().unwrap();
    assert!(errs[4] < gs_error / 5.0, "iterative {} vs gauss-seidel {gs_error}", errs[4]);
}

/// Two static gains wired into each other: y1 = g1 y2 + o1, y2 = g2 y1 + o2.
fn gain_loop(algorithm: &str, g1: f64, g2: f64, extra: &str) -> String {
    format!(
        r#"
[master]
algorithm = "{algorithm}"
macro_step = 1e-2
stop_time = 0.1
{extra}
[units.a]
plugin = "linear-gain"
parameters = {{ gain = {g1:e}, offset = 1.0 }}
[units.b]
plugin = "linear-gain"
parameters = {{ gain = {g2:e}, offset = 2.0 }}
[[connections]]
from = "a.y"
to = "b.u"
[[connections]]
from = "b.y"
to = "a.u"
[[metrics]]
name = "y1"
kind = "final"
signal = "a.y"
[[metrics]]
name = "y2"
kind = "final"
signal = "b.y"
"#
    )
}

#[test]
fn a_direct_feedthrough_loop_is_refused_by_the_explicit_algorithms() {
    for algorithm in ["jacobi", "gauss-seidel"] {
        let d = tempfile::tempdir().unwrap();
        let file = write_scenario(d.path(), "loop.toml", &gain_loop(algorithm, 0.5, -0.8, ""));
        tailhook_tests::ensure_plugins();
        let s = tailhook_master::scenario::load(&file).unwrap();
        let e = tailhook_master::check(&s, &[]).err().expect("the loop must be refused").to_string();
        assert!(
            e.contains("key `master.algorithm`")
                && e.contains("direct-feedthrough loop")
                && e.contains("use algorithm = \"iterative\""),
            "{e}"
        );
        assert!(e.contains("a.y -> b.u -> b.y -> a.u -> a.y") || e.contains("b.y -> a.u -> a.y -> b.u -> b.y"), "{e}");
    }
}

#[test]
fn iterative_coupling_solves_the_loop() {
    let (g1, g2) = (0.5, -0.8);
    let exact1 = (g1 * 2.0 + 1.0) / (1.0 - g1 * g2);
    let exact2 = g2 * exact1 + 2.0;
    for relaxation in ["constant", "aitken"] {
        let extra =
            format!("[master.iteration]\ntolerance = 1e-12\nmax_iterations = 100\nrelaxation = \"{relaxation}\"\n");
        let d = tempfile::tempdir().unwrap();
        let out = run_text(d.path(), &gain_loop("iterative", g1, g2, &extra)).unwrap();
        assert!(out.failure.is_none(), "{:?}", out.failure);
        let m = &out.summary["metrics"];
        let (e1, e2) = ((m["y1"].as_f64().unwrap() - exact1).abs(), (m["y2"].as_f64().unwrap() - exact2).abs());
        eprintln!("{relaxation}: errors {e1:e} / {e2:e}; {}", out.summary["algorithm_report"]);
        // Converged to 1e-12 relative, the last iteration lands on the fixed
        // point to round-off: measured 5.1e-15 / 4.0e-15 (constant), 6.9e-15 /
        // 3.6e-15 (Aitken); bound 7e-14, 10x the largest.
        assert!(e1 < 7e-14, "{relaxation}: {m} vs {exact1}");
        assert!(e2 < 7e-14, "{relaxation}: {m} vs {exact2}");
    }
}

fn loop_iterations(g1: f64, g2: f64, relaxation: &str, omega: f64, cap: u32) -> Result<(f64, u64), String> {
    let extra = format!(
        "[master.iteration]\ntolerance = 1e-10\nmax_iterations = {cap}\nrelaxation = \"{relaxation}\"\nomega = {omega}\non_cap = \"fail\"\n"
    );
    let d = tempfile::tempdir().unwrap();
    let out = run_text(d.path(), &gain_loop("iterative", g1, g2, &extra)).unwrap();
    if let Some(f) = out.failure {
        assert_eq!(f.unit, "master");
        return Err(f.message);
    }
    let y1 = out.summary["metrics"]["y1"].as_f64().unwrap();
    Ok((y1, out.summary["algorithm_report"]["iterations_per_step_max"].as_u64().unwrap()))
}

#[test]
fn relaxation_solves_a_loop_plain_iteration_cannot() {
    // g1 g2 = -1.5: the Jacobi-type fixed-point map has eigenvalues of
    // modulus sqrt(1.5) > 1, so plain iteration diverges. Relaxation with
    // omega = 0.4 brings them to sqrt(0.6) (the optimum for this map); Aitken
    // finds a working factor by itself.
    let (g1, g2) = (1.5, -1.0);
    let exact1 = (g1 * 2.0 + 1.0) / (1.0 - g1 * g2);
    let e = loop_iterations(g1, g2, "constant", 1.0, 150).expect_err("plain iteration must hit its cap");
    assert!(e.contains("did not converge in 150 iterations"), "{e}");
    for (relaxation, omega) in [("constant", 0.4), ("aitken", 1.0)] {
        let (y1, iterations) = loop_iterations(g1, g2, relaxation, omega, 150).unwrap();
        eprintln!("{relaxation} omega {omega}: {iterations} iterations, error {:e}", (y1 - exact1).abs());
        // To the 1e-10 tolerance: measured 4.2e-11 (omega 0.4) and 1.3e-11
        // (Aitken); bound 4e-10, 10x the larger.
        assert!((y1 - exact1).abs() < 4e-10, "{relaxation}: {y1} vs {exact1}");
    }
}

#[test]
fn aitken_relaxation_accelerates_a_slow_loop() {
    // g1 g2 = 0.81: plain iteration converges at 0.9 per iteration (about
    // 200 iterations to 1e-10); Aitken extrapolates the geometric error away.
    let (_, plain) = loop_iterations(0.9, 0.9, "constant", 1.0, 400).unwrap();
    let (y1, aitken) = loop_iterations(0.9, 0.9, "aitken", 1.0, 400).unwrap();
    let exact1 = (0.9 * 2.0 + 1.0) / (1.0 - 0.81);
    eprintln!("plain {plain} iterations, aitken {aitken}, error {:e}", (y1 - exact1).abs());
    // Measured 1.6e-13 (Aitken, 11 iterations against plain's 204); bound
    // 2e-12, about 10x.
    assert!((y1 - exact1).abs() < 2e-12, "{y1} vs {exact1}");
    assert!(aitken * 5 < plain, "aitken {aitken} vs plain {plain} iterations");
}

#[test]
fn a_unit_whose_rollback_lies_is_caught_before_it_is_relied_on() {
    let text = r#"
[master]
algorithm = "iterative"
macro_step = 1e-3
stop_time = 0.01
[units.liar]
plugin = "fault-unit"
parameters = { mode = 4, fail_at = 100.0 }
inputs = { u = 0.0 }
"#;
    let d = tempfile::tempdir().unwrap();
    let out = run_text(d.path(), text).unwrap();
    let f = out.failure.expect("the rollback check must fail");
    assert_eq!(f.unit, "liar");
    assert!(
        f.message.contains("claims canGetAndSetFMUstate, but a step retaken from a restored state differs"),
        "{}",
        f.message
    );
    assert_eq!(out.summary["macro_steps"], 0);
}

#[test]
fn rollback_algorithms_refuse_units_that_cannot_roll_back() {
    let d = tempfile::tempdir().unwrap();
    build_c_fixture(&d.path().join("osc"), &[]);
    for master in [
        "algorithm = \"iterative\"",
        "algorithm = \"jacobi\"\n[master.step_control]\ntolerance = 1e-4\nmin_step = 1e-6\nmax_step = 1e-2",
    ] {
        let (head, tail) = master.split_once('\n').unwrap_or((master, ""));
        let text = format!(
            "[master]\n{head}\nmacro_step = 1e-3\nstop_time = 0.1\n{tail}\n[units.osc]\nplugin = \"./osc\"\ninputs = {{ F = 0.0 }}\n"
        );
        let file = write_scenario(d.path(), "s.toml", &text);
        let s = tailhook_master::scenario::load(&file).unwrap();
        let e = tailhook_master::check(&s, &[]).err().expect("must be refused").to_string();
        assert!(e.contains("needs every unit to roll back") && e.contains("osc (./osc)"), "{e}");
    }
}

#[test]
fn parallel_jacobi_is_bit_identical_to_serial() {
    let run = |threads: usize| {
        let mut text = two_mass_scenario("jacobi", 2, 1e-3, 2.0)
            .replace("[master]\n", &format!("[master]\nthreads = {threads}\n"));
        text.push_str("\n[record]\ncsv = true\n");
        let d = tempfile::tempdir().unwrap();
        let out = run_text(d.path(), &text).unwrap();
        assert!(out.failure.is_none());
        std::fs::read_to_string(out.recording_path.with_file_name("recording.csv")).unwrap()
    };
    let serial = run(1);
    assert!(serial.lines().count() > 2000);
    for threads in [2, 0] {
        assert!(run(threads) == serial, "threads = {threads}: recording differs from the serial run");
    }
}

/// Gauss-Seidel with two threads steps each run of neighbours in its order
/// that read nothing from one another at once (issue 21), where that pays:
/// on the roll-0 landing the three gears, which read only the airframe, and
/// the three tires, which read only their gears. With FE tires (about a
/// millisecond a step each) the tires' group goes to the pool after the
/// first 200 steps; the point tires' and the gears' steps cost too little
/// for the pool's round trip. A unit of such a group sees none of its
/// group's end-of-step outputs in the serial pass either, so every value
/// recorded at every macro step is the serial run's to the bit.
#[test]
#[ignore = "slow (15 s): the full suite runs it, cargo test --release --workspace -- --include-ignored"]
fn gauss_seidel_steps_independent_neighbours_concurrently_to_the_serial_bit() {
    let base = tailhook_tests::shipped_text("scenarios/paper/landing_roll_0.toml");
    assert!(base.contains("stop_time = 1.0") && base.contains("record_every = 1e-3"), "the scenario moved");
    let run = |threads: usize, fe: bool| {
        let mut text = base
            .replace("stop_time = 1.0", "stop_time = 0.05")
            .replace("record_every = 1e-3", "record_every = 1e-4")
            .replace("[master]\n", &format!("[master]\nthreads = {threads}\n"))
            + "\n[record]\ncsv = true\n";
        if fe {
            text = text.replace("plugin = \"tire-point\"", "plugin = \"tire-fe\"");
        }
        let d = tempfile::tempdir().unwrap();
        let out = run_text(d.path(), &text).unwrap();
        assert!(out.failure.is_none(), "{:?}", out.failure);
        let csv = std::fs::read_to_string(out.recording_path.with_file_name("recording.csv")).unwrap();
        (csv, out.summary["algorithm_report"].clone())
    };
    let (_, point) = run(2, false);
    assert_eq!(point["independent_groups"], 2, "{point}");
    assert_eq!(point["concurrent_groups"], serde_json::json!([]), "{point}");
    let (serial, report1) = run(1, true);
    let (parallel, report2) = run(2, true);
    assert_eq!(report1["concurrent_groups"], serde_json::json!([]), "{report1}");
    let groups: Vec<Vec<String>> = serde_json::from_value(report2["concurrent_groups"].clone()).unwrap();
    assert_eq!(groups, [["tire_nlg", "tire_mlg_left", "tire_mlg_right"]], "{report2}");
    assert!(serial.lines().count() > 490);
    assert!(parallel == serial, "the two-thread recording differs from the serial one");
}

/// Regression (issue 16, item 9): `master.threads = 100000` spawned 17,000
/// spinning threads. A pool never has more workers than the scenario has
/// units (two here), and the run is the serial one.
#[test]
fn jacobi_threads_are_capped_at_the_unit_count() {
    let text = two_mass_scenario("jacobi", 1, 1e-3, 0.1).replace("[master]\n", "[master]\nthreads = 100000\n");
    let d = tempfile::tempdir().unwrap();
    let out = run_text(d.path(), &text).unwrap();
    assert!(out.failure.is_none());
    assert_eq!(out.summary["algorithm_report"]["threads"], 2, "{}", out.summary["algorithm_report"]);
}

fn bouncing(extra_master: &str, macro_step: f64) -> (f64, u64, serde_json::Value) {
    let base = std::fs::read_to_string(
        tailhook_tests::workspace_root().join("scenarios/verification/bouncing_point_mass.toml"),
    )
    .unwrap();
    let text = base
        .replace("macro_step = 1e-4", &format!("macro_step = {macro_step:e}"))
        .replace("record_every = 1e-2", &format!("record_every = 1e-1\n{extra_master}"));
    let d = tempfile::tempdir().unwrap();
    let out = run_text(d.path(), &text).unwrap();
    assert!(out.failure.is_none(), "{:?}", out.failure);
    let s = out.summary;
    // The drop starts with m g z0 = 9.80665 J; without damping it ends with it.
    let de = s["metrics"]["energy_after_rebound_j"].as_f64().unwrap() - 9.80665;
    (de, s["macro_steps"].as_u64().unwrap(), s)
}

#[test]
fn step_control_meets_its_tolerance_with_fewer_steps_than_fixed_steps() {
    let fixed: Vec<(f64, f64, u64)> =
        [1e-3, 5e-4, 2e-4, 1e-4, 5e-5, 2e-5, 1e-5].iter().map(|&h| (h, bouncing("", h).0, bouncing("", h).1)).collect();
    for tol in [1e-4, 1e-6] {
        let control = format!("[master.step_control]\ntolerance = {tol:e}\nmin_step = 1e-7\nmax_step = 1e-1\n");
        let (de, steps, s) = bouncing(&control, 1e-3);
        eprintln!("tolerance {tol:e}: energy error {de:e} J in {steps} steps; {}", s["step_control"]);
        // The estimate is relative; measured on this case, the relative
        // energy error it leaves stays below the tolerance.
        assert!(de.abs() / 9.80665 <= tol, "tolerance {tol}: relative energy error {}", de.abs() / 9.80665);
        // The audit sees the same energy the coupling created (within 20 %).
        let audit = s["coupling_energy_error_j"].as_f64().unwrap();
        assert!((audit - de).abs() <= 0.2 * de.abs(), "audit {audit} vs measured {de}");
        // Fixed steps need many more macro steps to be as accurate.
        let as_good = fixed.iter().filter(|(_, e, _)| e.abs() <= de.abs()).map(|(_, _, n)| *n).min();
        eprintln!("fixed steps as accurate: {as_good:?}; fixed runs {fixed:?}");
        match as_good {
            Some(n) => assert!(steps * 10 < n, "step control {steps} steps vs fixed {n}"),
            None => assert!(fixed.iter().all(|(_, _, n)| steps < *n)),
        }
    }
}

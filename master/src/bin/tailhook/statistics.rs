//! The answer of a sweep on standard output: the odds of a safe arrest
//! with their interval, what fails how often, each metric's spread and,
//! for screening studies, which inputs matter. sweep.json has all of it.

use tailhook_master::labels::significant;
use tailhook_master::sweep::statistics::{Proportion, Statistics};

fn odds(p: &Proportion) -> String {
    format!(
        "{} (95 % interval {}-{}; {} of {} runs with a verdict)",
        significant(p.probability, 3),
        significant(p.interval_95[0], 3),
        significant(p.interval_95[1], 3),
        p.count,
        p.of
    )
}

/// Prints `s`: the effects on `safe` and on each limited metric (every
/// metric's are in sweep.json).
pub fn print(s: &Statistics) {
    if let Some(safe) = &s.safe {
        println!("P(safe) = {}", odds(safe));
        if safe.of < s.runs {
            println!("  ({} of {} runs have no verdict: interrupted or not started)", s.runs - safe.of, s.runs);
        }
        for v in &s.violations {
            println!("  P({} violated) = {}", v.limit, odds(&v.odds));
        }
    }
    if !s.metrics.is_empty() {
        let width = s.metrics.keys().map(String::len).max().unwrap_or(0);
        println!(
            "{:width$}  {:>11} {:>11} {:>11} {:>11} {:>11}  runs",
            "metric", "min", "5 %", "median", "95 %", "max"
        );
        for (name, m) in &s.metrics {
            let f = |x: f64| significant(x, 4);
            println!(
                "{name:width$}  {:>11} {:>11} {:>11} {:>11} {:>11}  {}",
                f(m.min),
                f(m.q05),
                f(m.q50),
                f(m.q95),
                f(m.max),
                m.runs
            );
        }
    }
    let shown = |metric: &str| metric == "safe" || s.violations.iter().any(|v| v.limit == metric);
    for (metric, effects) in s.morris.iter().filter(|(m, _)| shown(m)) {
        if effects.values().all(|e| e.mu_star == 0.0) {
            println!("Morris effects on {metric}: none (every run gave the same value)");
            continue;
        }
        println!("Morris effects on {metric} (mean |effect| mu*, spread sigma, over the input's quantile range):");
        let mut sorted: Vec<_> = effects.iter().collect();
        sorted.sort_by(|a, b| b.1.mu_star.total_cmp(&a.1.mu_star));
        for (input, e) in sorted {
            println!(
                "  {input}: mu* = {}, mu = {}, sigma = {} ({} effects)",
                significant(e.mu_star, 3),
                significant(e.mu, 3),
                significant(e.sigma, 3),
                e.effects
            );
        }
    }
    if s.safe.is_some() && !s.rank_correlation.is_empty() && !s.rank_correlation.contains_key("safe") {
        println!("rank correlation with safe: none (every run has the same verdict)");
    }
    for (metric, rho) in s.rank_correlation.iter().filter(|(m, _)| shown(m)) {
        println!("rank correlation of each input with {metric}:");
        let mut sorted: Vec<_> = rho.iter().collect();
        sorted.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
        for (input, r) in sorted {
            println!("  {input}: {}", significant(*r, 3));
        }
    }
}

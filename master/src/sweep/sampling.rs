//! Sampled sweeps: the input distributions of a Monte Carlo, Latin
//! hypercube or Morris study, and the designs that draw runs from them.
//!
//! Every design works in quantile space: a run's input is the inverse CDF
//! of its distribution at a probability u in (0, 1). Monte Carlo draws u
//! independently; a Latin hypercube puts one u in each of N equal cells per
//! input, in an independent random order per input; Morris walks
//! trajectories on a grid of quantile levels. So one inverse CDF per
//! distribution serves all three, and a discrete input (a plugin name, a
//! tire set) is sampled like a number.
//!
//! The stream of random numbers is ChaCha8 seeded with the sweep's `seed`
//! (portable and fixed by its specification, unlike a platform's default
//! generator), consumed in the file's key order, and every run is drawn
//! before any runs: a run's inputs depend on the seed and the design alone,
//! never on the shard it lands in or the number of worker threads.

use rand::RngCore;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::Deserialize;
use statrs::function::erf::{erfc, erfc_inv};

/// One input's distribution (`[distributions]` in a sweep file), by `kind`.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum Distribution {
    /// Uniform on [min, max], in the key's unit.
    Uniform { min: f64, max: f64 },
    /// Normal with this mean and standard deviation `sd` (> 0), in the key's unit.
    Normal { mean: f64, sd: f64 },
    /// A normal (`mean`, `sd` of the untruncated one) cut to [min, max]
    /// and renormalized: a scatter with physical bounds.
    TruncatedNormal { mean: f64, sd: f64, min: f64, max: f64 },
    /// ln X normal: `median` (> 0, the key's unit) = exp of its mean, `sigma`
    /// (> 0, dimensionless) its standard deviation. For positive factors
    /// known to a ratio (a damping coefficient "within a factor of 2").
    Lognormal { median: f64, sigma: f64 },
    /// One of `values` (any TOML values: numbers, plugin names), with
    /// `weights` (>= 0, any scale; default equal).
    Discrete {
        values: Vec<toml::Value>,
        #[serde(default)]
        weights: Option<Vec<f64>>,
    },
}

/// The standard normal CDF.
fn phi(x: f64) -> f64 {
    0.5 * erfc(-x / std::f64::consts::SQRT_2)
}

/// The standard normal quantile, for p in (0, 1).
fn phi_inv(p: f64) -> f64 {
    -std::f64::consts::SQRT_2 * erfc_inv(2.0 * p)
}

impl Distribution {
    /// Why the parameters cannot describe a distribution, if they cannot.
    pub fn check(&self) -> Result<(), String> {
        let finite = |xs: &[f64]| xs.iter().all(|x| x.is_finite());
        match self {
            Self::Uniform { min, max } if !(finite(&[*min, *max]) && min < max) => {
                Err(format!("uniform: expected finite min < max, got min = {min}, max = {max}"))
            }
            Self::Normal { mean, sd } if !(finite(&[*mean, *sd]) && *sd > 0.0) => {
                Err(format!("normal: expected a finite mean and sd > 0, got mean = {mean}, sd = {sd}"))
            }
            Self::TruncatedNormal { mean, sd, min, max } => {
                if !(finite(&[*mean, *sd, *min, *max]) && *sd > 0.0 && min < max) {
                    return Err(format!(
                        "truncated-normal: expected sd > 0 and min < max, all finite, got mean = {mean}, sd = {sd}, min = {min}, max = {max}"
                    ));
                }
                let (a, b) = ((min - mean) / sd, (max - mean) / sd);
                if (phi(b) - phi(a)).max(phi(-a) - phi(-b)) < 1e-12 {
                    return Err(format!(
                        "truncated-normal: [{min}, {max}] is more than 7 sd from the mean {mean}: no probability left"
                    ));
                }
                Ok(())
            }
            Self::Lognormal { median, sigma } if !(finite(&[*median, *sigma]) && *median > 0.0 && *sigma > 0.0) => {
                Err(format!("lognormal: expected median > 0 and sigma > 0, got median = {median}, sigma = {sigma}"))
            }
            Self::Discrete { values, weights } => {
                if values.is_empty() {
                    return Err("discrete: expected a non-empty list of values".into());
                }
                if let Some(w) = weights {
                    if w.len() != values.len() {
                        return Err(format!("discrete: {} weights for {} values", w.len(), values.len()));
                    }
                    if !(w.iter().all(|x| x.is_finite() && *x >= 0.0) && w.iter().sum::<f64>() > 0.0) {
                        return Err(format!("discrete: expected finite weights >= 0 with a positive sum, got {w:?}"));
                    }
                }
                Ok(())
            }
            _ => Ok(()),
        }
    }

    /// The value at probability `u` in (0, 1): the inverse CDF.
    pub fn quantile(&self, u: f64) -> toml::Value {
        let x = match self {
            Self::Uniform { min, max } => min + (max - min) * u,
            Self::Normal { mean, sd } => mean + sd * phi_inv(u),
            Self::TruncatedNormal { mean, sd, min, max } => {
                let (a, b) = ((min - mean) / sd, (max - mean) / sd);
                // In the upper tail the CDF rounds to 1; work with the
                // survival function there, mirrored.
                let z = if a > 0.0 {
                    let (qa, qb) = (phi(-a), phi(-b));
                    -phi_inv(qa - u * (qa - qb))
                } else {
                    let (pa, pb) = (phi(a), phi(b));
                    phi_inv(pa + u * (pb - pa))
                };
                (mean + sd * z).clamp(*min, *max)
            }
            Self::Lognormal { median, sigma } => median * (sigma * phi_inv(u)).exp(),
            Self::Discrete { values, weights } => {
                let w = |i: usize| weights.as_ref().map_or(1.0, |w| w[i]);
                let total: f64 = (0..values.len()).map(w).sum();
                let mut acc = 0.0;
                for (i, v) in values.iter().enumerate() {
                    acc += w(i) / total;
                    if u < acc {
                        return v.clone();
                    }
                }
                // u rounds past the last cumulative weight: the last value
                // with a weight.
                let last = (0..values.len()).rev().find(|&i| w(i) > 0.0).unwrap_or(0);
                return values[last].clone();
            }
        };
        toml::Value::Float(x)
    }
}

/// A uniform probability strictly inside (0, 1): 53 random bits, centred
/// in their cell, so no inverse CDF is asked for 0 or 1.
fn unit(rng: &mut ChaCha8Rng) -> f64 {
    ((rng.next_u64() >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
}

/// An index in 0..n, without the modulo bias.
fn below(rng: &mut ChaCha8Rng, n: usize) -> usize {
    let n = n as u64;
    let zone = u64::MAX - u64::MAX % n;
    loop {
        let x = rng.next_u64();
        if x < zone {
            return (x % n) as usize;
        }
    }
}

/// `samples` runs of independent draws: row i, column j is input j of run i.
pub fn monte_carlo(dists: &[Distribution], samples: usize, seed: u64) -> Vec<Vec<toml::Value>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..samples).map(|_| dists.iter().map(|d| d.quantile(unit(&mut rng))).collect()).collect()
}

/// `samples` runs of a Latin hypercube: for every input, one run in each of
/// the `samples` equal-probability cells, at a random point of its cell,
/// the cells in an independent random order per input. An estimate of a
/// mean converges faster than Monte Carlo's for inputs that act additively.
pub fn latin_hypercube(dists: &[Distribution], samples: usize, seed: u64) -> Vec<Vec<toml::Value>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut columns = Vec::with_capacity(dists.len());
    for d in dists {
        let mut cells: Vec<usize> = (0..samples).collect();
        for i in (1..samples).rev() {
            cells.swap(i, below(&mut rng, i + 1));
        }
        let column: Vec<toml::Value> =
            cells.iter().map(|&c| d.quantile((c as f64 + unit(&mut rng)) / samples as f64)).collect();
        columns.push(column);
    }
    (0..samples).map(|i| columns.iter().map(|c| c[i].clone()).collect()).collect()
}

/// One Morris trajectory: its first run (index into the sweep's runs) and,
/// for each following run, which input moved and by how much in quantile
/// space (+-1/2).
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    pub first_run: usize,
    pub steps: Vec<(usize, f64)>,
}

/// A Morris design: `trajectories` walks of k + 1 runs for k inputs, on `levels` (even,
/// >= 2) quantile levels per input.
///
/// The levels are the centres of `levels` equal-probability cells, u_j =
/// (j + 1/2) / levels, so an unbounded distribution has finite levels; each
/// step moves one input by levels / 2 levels, Δu = 1/2, up from the lower
/// half of the levels and down from the upper half, the inputs in a random
/// order per trajectory (Morris 1991, with Campolongo et al.'s random
/// directions). The elementary effect of input i is Δy / Δu: for y linear in
/// a uniform input, its slope times the input's range.
pub fn morris(
    dists: &[Distribution],
    trajectories: usize,
    levels: usize,
    seed: u64,
) -> (Vec<Vec<toml::Value>>, Vec<Trajectory>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let k = dists.len();
    let jump = levels / 2;
    let level_u = |j: usize| (j as f64 + 0.5) / levels as f64;
    let mut runs = Vec::with_capacity(trajectories * (k + 1));
    let mut walks = Vec::with_capacity(trajectories);
    for _ in 0..trajectories {
        let mut at: Vec<usize> = (0..k).map(|_| below(&mut rng, levels)).collect();
        let mut order: Vec<usize> = (0..k).collect();
        for i in (1..k).rev() {
            order.swap(i, below(&mut rng, i + 1));
        }
        let point =
            |at: &[usize]| -> Vec<toml::Value> { dists.iter().zip(at).map(|(d, &j)| d.quantile(level_u(j))).collect() };
        let first_run = runs.len();
        runs.push(point(&at));
        let mut steps = Vec::with_capacity(k);
        for &i in &order {
            let up = at[i] + jump < levels;
            at[i] = if up { at[i] + jump } else { at[i] - jump };
            steps.push((i, if up { 0.5 } else { -0.5 }));
            runs.push(point(&at));
        }
        walks.push(Trajectory { first_run, steps });
    }
    (runs, walks)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f(v: &toml::Value) -> f64 {
        v.as_float().unwrap()
    }

    #[test]
    fn inverse_cdfs_against_their_closed_forms() {
        // Φ^-1(0.975) = 1.959963984540054 (tabulated).
        let n = Distribution::Normal { mean: 10.0, sd: 2.0 };
        assert!((f(&n.quantile(0.975)) - (10.0 + 2.0 * 1.959963984540054)).abs() < 1e-9);
        assert!((f(&n.quantile(0.5)) - 10.0).abs() < 1e-12);
        let l = Distribution::Lognormal { median: 3.0, sigma: 0.5 };
        assert!((f(&l.quantile(0.975)) - 3.0 * (0.5f64 * 1.959963984540054).exp()).abs() < 1e-8);
        // Truncated to [mean, inf-ish): the half-normal's median is
        // Φ^-1(0.75) = 0.6744897501960817 sd above the mean.
        let t = Distribution::TruncatedNormal { mean: 0.0, sd: 1.0, min: 0.0, max: 40.0 };
        assert!((f(&t.quantile(0.5)) - 0.6744897501960817).abs() < 1e-9);
        // Far in the upper tail (the survival branch): [5, 6] sd.
        let tail = Distribution::TruncatedNormal { mean: 0.0, sd: 1.0, min: 5.0, max: 6.0 };
        let x = f(&tail.quantile(0.5));
        assert!(x > 5.0 && x < 5.2, "{x}");
        let d = Distribution::Discrete {
            values: vec!["a".into(), "b".into(), "c".into()],
            weights: Some(vec![1.0, 0.0, 3.0]),
        };
        assert_eq!(d.quantile(0.2), toml::Value::from("a"));
        assert_eq!(d.quantile(0.26), toml::Value::from("c"));
    }

    #[test]
    fn bad_parameters_are_refused() {
        assert!(Distribution::Uniform { min: 1.0, max: 1.0 }.check().is_err());
        assert!(Distribution::Normal { mean: 0.0, sd: 0.0 }.check().is_err());
        assert!(Distribution::TruncatedNormal { mean: 0.0, sd: 1.0, min: 9.0, max: 10.0 }.check().is_err());
        assert!(Distribution::Lognormal { median: -1.0, sigma: 1.0 }.check().is_err());
        assert!(Distribution::Discrete { values: vec![1.into()], weights: Some(vec![]) }.check().is_err());
        assert!(Distribution::Discrete { values: vec![1.into()], weights: Some(vec![-1.0]) }.check().is_err());
    }

    /// Every input of a Latin hypercube has exactly one run in each of its
    /// N cells.
    #[test]
    fn latin_hypercube_fills_every_cell_once() {
        let d = vec![Distribution::Uniform { min: 0.0, max: 1.0 }; 3];
        let runs = latin_hypercube(&d, 50, 7);
        for j in 0..3 {
            let mut cells: Vec<usize> = runs.iter().map(|r| (f(&r[j]) * 50.0) as usize).collect();
            cells.sort_unstable();
            assert_eq!(cells, (0..50).collect::<Vec<_>>());
        }
    }

    #[test]
    fn monte_carlo_moments_within_their_sampling_error() {
        let d = [Distribution::Normal { mean: 2.0, sd: 3.0 }];
        let runs = monte_carlo(&d, 20_000, 1);
        let x: Vec<f64> = runs.iter().map(|r| f(&r[0])).collect();
        let mean = x.iter().sum::<f64>() / x.len() as f64;
        let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (x.len() - 1) as f64;
        // Standard errors: 3 / sqrt(2e4) = 0.021 on the mean, about 0.7 %
        // on the sd; bounds at 4 standard errors.
        assert!((mean - 2.0).abs() < 0.085, "{mean}");
        assert!((var.sqrt() / 3.0 - 1.0).abs() < 0.03, "{}", var.sqrt());
    }

    /// Each step of a trajectory moves one input by half the quantile range
    /// and every input moves once.
    #[test]
    fn morris_steps_move_one_input_each() {
        let d = vec![Distribution::Uniform { min: 0.0, max: 8.0 }; 4];
        let (runs, walks) = morris(&d, 5, 4, 3);
        assert_eq!(runs.len(), 5 * 5);
        for w in &walks {
            let mut moved: Vec<usize> = w.steps.iter().map(|s| s.0).collect();
            for (s, &(i, du)) in w.steps.iter().enumerate() {
                let (a, b) = (&runs[w.first_run + s], &runs[w.first_run + s + 1]);
                for j in 0..4 {
                    let dx = f(&b[j]) - f(&a[j]);
                    if j == i {
                        assert!((dx - 8.0 * du).abs() < 1e-12);
                    } else {
                        assert_eq!(dx, 0.0);
                    }
                }
            }
            moved.sort_unstable();
            assert_eq!(moved, vec![0, 1, 2, 3]);
        }
    }
}

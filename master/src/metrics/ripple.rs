//! The ripple statistic: how much a load rattles about what a structure
//! follows (issue 15), from the (t, x) samples a `ripple` metric kept.

use std::collections::VecDeque;

/// rms of x minus its centred moving mean (the samples within average / 2
/// either side, cut at the record's ends) over the samples up to
/// `before_stop` s before the last, as a fraction of their mean; None
/// without samples or with a zero mean.
pub(super) fn value(samples: &VecDeque<(f64, f64)>, average: f64, before_stop: f64) -> Option<f64> {
    let t_end = samples.back()?.0 - before_stop;
    let prefix: Vec<f64> = std::iter::once(0.0)
        .chain(samples.iter().scan(0.0, |sum, &(_, x)| {
            *sum += x;
            Some(*sum)
        }))
        .collect();
    let half = 0.5 * average;
    let (mut lo, mut hi) = (0, 0);
    let (mut sum, mut squares, mut count) = (0.0, 0.0, 0usize);
    for &(t, x) in samples.iter().take_while(|(t, _)| *t <= t_end) {
        while samples[lo].0 < t - half {
            lo += 1;
        }
        while hi < samples.len() && samples[hi].0 <= t + half {
            hi += 1;
        }
        let mean = (prefix[hi] - prefix[lo]) / (hi - lo) as f64;
        sum += x;
        squares += (x - mean).powi(2);
        count += 1;
    }
    let mean = sum / count as f64;
    (count > 0 && mean != 0.0).then(|| (squares / count as f64).sqrt() / mean.abs())
}

//! A warning, early in a run, when its recording is on course to be larger
//! than a user would want to find on their disk.
//!
//! The forecast is the file's size so far scaled by the share of the run's
//! simulated time it holds: the recording's rate is nearly constant (the
//! same outputs at every recording instant), so this is what the finished
//! file will weigh, less its index.

/// Size above which a recording earns the warning [bytes]: 1 GiB, or
/// `$TAILHOOK_RECORDING_WARN_BYTES`.
pub const DEFAULT_WARN_BYTES: u64 = 1 << 30;

/// Forecasts a recording's size from its growth.
#[derive(Debug)]
pub struct SizeForecast {
    start: i64,
    stop: i64,
    threshold: u64,
    warned: bool,
}

impl SizeForecast {
    /// A forecast for a run over `[start, stop]` (ticks).
    pub fn new(start: i64, stop: i64) -> Self {
        let threshold = std::env::var("TAILHOOK_RECORDING_WARN_BYTES")
            .ok()
            .and_then(|v| v.trim().parse().ok())
            .unwrap_or(DEFAULT_WARN_BYTES);
        Self { start, stop, threshold, warned: false }
    }

    /// With `bytes` on disk at `ticks`: the warning to give, once, if the
    /// finished file is forecast above the threshold.
    pub fn check(&mut self, ticks: i64, bytes: u64) -> Option<String> {
        let done = (ticks - self.start) as f64 / (self.stop - self.start).max(1) as f64;
        if self.warned || done <= 0.0 {
            return None;
        }
        let forecast = bytes as f64 / done.min(1.0);
        if forecast <= self.threshold as f64 {
            return None;
        }
        self.warned = true;
        Some(format!(
            "the recording is on course for about {} ({} for the first {:.3} s of {:.3} s); a larger \
             master.record_every makes it smaller",
            human(forecast),
            human(bytes as f64),
            crate::scenario::Clock::seconds(ticks - self.start),
            crate::scenario::Clock::seconds(self.stop - self.start)
        ))
    }
}

/// Bytes in the binary unit that keeps three significant figures.
fn human(bytes: f64) -> String {
    let units = ["B", "KiB", "MiB", "GiB", "TiB"];
    let mut x = bytes;
    let mut k = 0;
    while x >= 1024.0 && k + 1 < units.len() {
        x /= 1024.0;
        k += 1;
    }
    format!("{x:.3} {}", units[k])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quarter_of_the_run_in_300_mib_forecasts_1_2_gib_once() {
        let mut f = SizeForecast { start: 0, stop: 4_000, threshold: DEFAULT_WARN_BYTES, warned: false };
        let message = f.check(1_000, 300 << 20).expect("over 1 GiB");
        assert!(message.contains("1.172 GiB") && message.contains("300.000 MiB"), "{message}");
        assert!(f.check(2_000, 600 << 20).is_none(), "warned once");
        let mut small = SizeForecast { start: 0, stop: 4_000, threshold: DEFAULT_WARN_BYTES, warned: false };
        assert!(small.check(1_000, 200 << 20).is_none(), "800 MiB stays under 1 GiB");
        assert!(small.check(0, 1 << 40).is_none(), "nothing forecast from no simulated time");
    }
}

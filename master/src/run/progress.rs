//! The progress bar: simulated time and the real-time factor, on a
//! terminal only, updated about 200 times a run.

use crate::scenario::Clock;
use std::time::Instant;

pub(super) struct Progress {
    bar: indicatif::ProgressBar,
    start: i64,
    every: i64,
    next: i64,
}

impl Progress {
    pub(super) fn new(wanted: bool, clock: &Clock) -> Self {
        use std::io::IsTerminal;
        let steps = (clock.stop - clock.start).max(1) as u64;
        let bar = if wanted && std::io::stderr().is_terminal() {
            let bar = indicatif::ProgressBar::new(steps);
            bar.set_style(
                indicatif::ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {percent:>3}% {msg}")
                    .expect("template is valid")
                    .progress_chars("=> "),
            );
            bar
        } else {
            indicatif::ProgressBar::hidden()
        };
        Self { bar, start: clock.start, every: ((clock.stop - clock.start) / 200).max(1), next: clock.start }
    }

    /// At simulated time `t` (ticks), `wall` since the run began.
    pub(super) fn update(&mut self, t: i64, wall: Instant) {
        if t < self.next {
            return;
        }
        self.next += self.every;
        let elapsed = wall.elapsed().as_secs_f64().max(1e-9);
        self.bar.set_position((t - self.start) as u64);
        self.bar.set_message(format!(
            "t = {:.4} s, {:.2}x real time",
            Clock::seconds(t),
            Clock::seconds(t - self.start) / elapsed
        ));
    }

    pub(super) fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

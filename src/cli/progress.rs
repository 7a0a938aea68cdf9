//! Progress of a long computation on standard error: nothing for the first
//! [`DELAY`] (most plans finish sooner), then a spinner on a terminal, or a
//! plain line every [`EVERY`] otherwise (a log), with the draws the plans
//! have read ([`landing::plan::draws_read`]) and the time spent.

use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressStyle};

use super::io::to_stderr;

/// Quiet this long (the environment variable `LANDING_PROGRESS_DELAY_S`, in
/// seconds, overrides it: the tests set 0).
const DELAY: Duration = Duration::from_secs(2);

/// A plain progress line this often when standard error is not a terminal.
const EVERY: Duration = Duration::from_secs(5);

/// A progress display running beside the work; [`Ticker::stop`] clears it.
pub struct Ticker {
    done: Arc<AtomicBool>,
    thread: Option<JoinHandle<()>>,
}

impl Ticker {
    /// Start showing progress of `what` (e.g. "plan paper-double").
    pub fn start(what: String) -> Ticker {
        let done = Arc::new(AtomicBool::new(false));
        let delay = std::env::var("LANDING_PROGRESS_DELAY_S")
            .ok()
            .and_then(|v| v.parse::<f64>().ok())
            .filter(|s| s.is_finite() && *s >= 0.0)
            .map_or(DELAY, Duration::from_secs_f64);
        let flag = Arc::clone(&done);
        let thread = std::thread::spawn(move || show(&what, delay, &flag));
        Ticker {
            done,
            thread: Some(thread),
        }
    }

    /// Stop and clear the display (a plain log keeps its lines).
    pub fn stop(mut self) {
        self.finish();
    }

    fn finish(&mut self) {
        self.done.store(true, Ordering::Relaxed);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

impl Drop for Ticker {
    fn drop(&mut self) {
        self.finish();
    }
}

/// The display's loop: wait out `delay`, then show until `done`.
fn show(what: &str, delay: Duration, done: &AtomicBool) {
    let start = Instant::now();
    let first = landing::plan::draws_read();
    let tick = Duration::from_millis(50);
    while start.elapsed() < delay {
        if done.load(Ordering::Relaxed) {
            return;
        }
        std::thread::sleep(tick);
    }
    let status = || {
        let draws = landing::plan::draws_read() - first;
        format!(
            "{what}: {:.1} million sample evaluations, {:.0} s",
            draws as f64 / 1e6,
            start.elapsed().as_secs_f64()
        )
    };
    if std::io::stderr().is_terminal() {
        let bar = ProgressBar::new_spinner();
        if let Ok(style) = ProgressStyle::with_template("{spinner} {msg}") {
            bar.set_style(style);
        }
        while !done.load(Ordering::Relaxed) {
            bar.set_message(status());
            bar.tick();
            std::thread::sleep(Duration::from_millis(200));
        }
        bar.finish_and_clear();
    } else {
        let mut next = Instant::now();
        while !done.load(Ordering::Relaxed) {
            if Instant::now() >= next {
                to_stderr(&status());
                next += EVERY;
            }
            std::thread::sleep(tick);
        }
    }
}

//! A progress bar with the rate and the time left, on stderr, only when stderr
//! is a terminal (a log file or a pipe gets nothing).

use std::io::{IsTerminal, Write};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

pub struct Progress {
    total: u64,
    /// Runs already done when the bar started (a resumed campaign).
    first: u64,
    done: AtomicU64,
    started: Instant,
    /// When the bar was last drawn; None: the bar is off.
    last: Option<Mutex<Instant>>,
}

impl Progress {
    /// A bar for `total` runs of which `done` are done, drawn if stderr is a terminal.
    pub fn new(total: u64, done: u64) -> Self {
        let on = std::io::stderr().is_terminal();
        Progress {
            total,
            first: done,
            done: AtomicU64::new(done),
            started: Instant::now(),
            last: on.then(|| Mutex::new(Instant::now())),
        }
    }

    /// Counts without drawing.
    pub fn hidden() -> Self {
        Progress { total: 0, first: 0, done: AtomicU64::new(0), started: Instant::now(), last: None }
    }

    pub fn advance(&self, runs: u64) {
        let done = self.done.fetch_add(runs, Ordering::Relaxed) + runs;
        let Some(last) = &self.last else { return };
        let Ok(mut last) = last.try_lock() else { return };
        if last.elapsed() < Duration::from_millis(100) && done < self.total {
            return;
        }
        *last = Instant::now();
        let elapsed = self.started.elapsed().as_secs_f64();
        let rate = (done - self.first) as f64 / elapsed.max(1e-9);
        let left = (self.total.saturating_sub(done)) as f64 / rate.max(1e-9);
        let width = 30;
        let filled = (width as u64 * done / self.total.max(1)) as usize;
        eprint!(
            "\r[{}{}] {done}/{} {:5.1} %  {rate:8.1} runs/s  ETA {left:6.1} s ",
            "#".repeat(filled),
            " ".repeat(width - filled.min(width)),
            self.total,
            100.0 * done as f64 / self.total.max(1) as f64
        );
        let _ = std::io::stderr().flush();
    }

    /// Ends the bar's line.
    pub fn finish(&self) {
        if self.last.is_some() {
            eprintln!();
        }
    }
}

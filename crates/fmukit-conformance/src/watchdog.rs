//! Every call under a time limit: a call that does not return in time is a
//! hang, which no test can recover from in-process. The watchdog thread
//! prints the call (the FMU, the interface, the sequence) and aborts the
//! test process, so that a hang fails with a message instead of stalling.

use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};
use std::thread::ThreadId;
use std::time::{Duration, Instant};

struct Watched {
    since: Instant,
    limit: Duration,
    what: String,
}

fn calls() -> &'static Mutex<HashMap<ThreadId, Watched>> {
    static CALLS: OnceLock<Mutex<HashMap<ThreadId, Watched>>> = OnceLock::new();
    CALLS.get_or_init(|| {
        std::thread::Builder::new()
            .name("fmukit-conformance watchdog".into())
            .spawn(|| loop {
                std::thread::sleep(Duration::from_millis(50));
                let Ok(map) = calls().lock() else { continue };
                if let Some(w) = map.values().find(|w| w.since.elapsed() > w.limit) {
                    eprintln!(
                        "\nfmukit-conformance: HANG: a call did not return within {:?} (an FMU must never hang):\n{}\n",
                        w.limit, w.what
                    );
                    std::process::abort();
                }
            })
            .expect("the watchdog thread starts");
        Mutex::new(HashMap::new())
    })
}

/// Watches the calls made while it lives.
pub struct Guard;

impl Drop for Guard {
    fn drop(&mut self) {
        if let Ok(mut map) = calls().lock() {
            map.remove(&std::thread::current().id());
        }
    }
}

/// Starts watching this thread's call, described by `what` if it hangs.
pub fn watch(limit: Duration, what: impl FnOnce() -> String) -> Guard {
    if let Ok(mut map) = calls().lock() {
        map.insert(std::thread::current().id(), Watched { since: Instant::now(), limit, what: what() });
    }
    Guard
}

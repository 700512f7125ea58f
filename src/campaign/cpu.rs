//! The CPU time of this process (user + system, all threads), for the
//! per-run figures a campaign reports (BENCHMARKS.md): a loaded machine
//! stretches the wall clock of a run, much less its CPU time.

/// CPU seconds this process has used so far, where the platform has
/// `getrusage` (POSIX); None elsewhere.
#[cfg(unix)]
pub fn seconds() -> Option<f64> {
    use std::ffi::{c_int, c_long};
    /// `struct timeval` of 64-bit Linux and macOS.
    #[repr(C)]
    #[derive(Default, Clone, Copy)]
    struct TimeVal {
        seconds: i64,
        microseconds: c_long,
    }
    /// `struct rusage`: the two times, then 14 longs.
    #[repr(C)]
    #[derive(Default)]
    struct Usage {
        user: TimeVal,
        system: TimeVal,
        rest: [c_long; 14],
    }
    extern "C" {
        fn getrusage(who: c_int, usage: *mut Usage) -> c_int;
    }
    const RUSAGE_SELF: c_int = 0;
    let mut usage = Usage::default();
    // SAFETY: `usage` is a live struct of the layout getrusage writes.
    if unsafe { getrusage(RUSAGE_SELF, &mut usage) } != 0 {
        return None;
    }
    let time = |t: TimeVal| t.seconds as f64 + t.microseconds as f64 * 1e-6;
    Some(time(usage.user) + time(usage.system))
}

#[cfg(not(unix))]
pub fn seconds() -> Option<f64> {
    None
}

#[cfg(test)]
mod tests {
    #[test]
    #[cfg(unix)]
    fn cpu_time_grows_with_work() {
        let before = super::seconds().expect("getrusage");
        let mut x = 0u64;
        let start = std::time::Instant::now();
        while start.elapsed().as_millis() < 50 {
            x = x.wrapping_mul(6364136223846793005).wrapping_add(std::hint::black_box(1));
        }
        std::hint::black_box(x);
        let after = super::seconds().expect("getrusage");
        assert!(after > before, "{before} -> {after}");
    }
}

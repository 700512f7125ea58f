//! Periodic schedules that start at the start time: controller samples,
//! noise samples, turbulence samples, and the Model Exchange time events
//! made of them (`origin + k·T`).
//!
//! A schedule exists only where double precision can tell its instants
//! apart. Near `t = 1e15` neighbouring doubles are 0.125 s apart, so a
//! 0.01 s schedule would put many samples on one instant, and a loop that
//! waits for the next sample to lie after the current time would spin for
//! ever (at `1e300` the next instant *is* the origin for 10²⁸⁶ samples).
//! Such a start time is refused when the schedule is built, with a message
//! that says which period it cannot resolve and where the limit lies.

use super::config::Config;

/// A period must span at least this many spacings of the doubles near the
/// start time: the instants are then placed to 1/1024 of a period or better,
/// far inside the steps' event tolerance. (With 0.01 s, start times up to
/// ±6.9e10 s, more than 2,000 years, qualify.)
pub const MIN_SPACINGS_PER_PERIOD: f64 = 1024.0;

/// The distance from `|t|` to the next larger double (`∞` for the largest).
pub fn spacing(t: f64) -> f64 {
    let magnitude = t.abs();
    f64::from_bits(magnitude.to_bits() + 1) - magnitude
}

/// The largest |start time| (exclusive) at which a schedule of `period` is
/// resolved: `2^(⌊log2(period / 1024)⌋ + 53)`.
pub fn largest_origin(period: f64) -> f64 {
    2f64.powi((period / MIN_SPACINGS_PER_PERIOD).log2().floor() as i32 + 53)
}

/// Whether the schedule `origin + k·period` (origin finite, period > 0) can be
/// resolved; the error names `what` the period is (e.g. `sample_period = 0.01 s`).
pub fn check_resolvable(origin: f64, period: f64, what: &str) -> Result<(), String> {
    if spacing(origin) * MIN_SPACINGS_PER_PERIOD <= period {
        return Ok(());
    }
    Err(format!(
        "{what} cannot be scheduled from startTime = {origin:e} s: doubles near it are {:e} s apart, and a period \
         must span at least {MIN_SPACINGS_PER_PERIOD} of those spacings (|startTime| < {:e} s for this period)",
        spacing(origin),
        largest_origin(period)
    ))
}

/// The schedules `config` starts at `start_time` — the digital controller's
/// samples, and the noise samples where the controller sees the noise — can
/// be resolved there (see [`check_resolvable`]).
pub(super) fn check_config(config: &Config, start_time: f64) -> Result<(), String> {
    if config.is_digital() {
        let what = format!("the digital controller's sample_period = {} s", config.sample_period);
        check_resolvable(start_time, config.sample_period, &what)?;
    }
    if config.controller_enabled && config.noise_std.iter().any(|&s| s != 0.0) {
        let what = format!("the measurement noise's noise_period = {} s", config.noise_period);
        check_resolvable(start_time, config.noise_period, &what)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spacing_is_the_unit_in_the_last_place() {
        assert_eq!(spacing(1.0), f64::EPSILON);
        assert_eq!(spacing(-1.0), f64::EPSILON);
        assert_eq!(spacing(1e15), 0.125);
        assert_eq!(spacing(1e17), 16.0);
        assert_eq!(spacing(f64::MAX), f64::INFINITY);
        assert!(spacing(0.0) > 0.0);
    }

    #[test]
    fn the_limit_is_where_the_spacing_outgrows_the_period() {
        // 0.01 / 1024 = 9.8e-6: the spacing is 2^-17 = 7.6e-6 below 2^36, 2^-16 at it.
        assert_eq!(largest_origin(0.01), 2f64.powi(36));
        for period in [1e-6, 0.01, 0.02, 0.05, 1.0] {
            let limit = largest_origin(period);
            let below = f64::from_bits(limit.to_bits() - 1);
            assert!(check_resolvable(below, period, "p").is_ok(), "{period}: {below:e}");
            assert!(check_resolvable(-below, period, "p").is_ok(), "{period}: -{below:e}");
            assert!(check_resolvable(limit, period, "p").is_err(), "{period}: {limit:e}");
            assert!(check_resolvable(-limit, period, "p").is_err(), "{period}: -{limit:e}");
        }
    }

    #[test]
    fn huge_start_times_are_refused_with_the_limit() {
        for origin in [1e15, 1e17, 1e300, f64::MAX, -1e300, -f64::MAX] {
            let message = check_resolvable(origin, 0.01, "sample_period = 0.01 s").unwrap_err();
            assert!(message.contains("sample_period = 0.01 s"), "{message}");
            assert!(message.contains("6.8719476736e10"), "{message}");
        }
        for origin in [0.0, 1e6, -1e6, 1.7e9] {
            check_resolvable(origin, 0.01, "p").unwrap();
        }
    }
}

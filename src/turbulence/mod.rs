//! Dryden turbulence (MIL-F-8785C §3.7 and MIL-HDBK-1797, low-altitude model):
//! gust velocities `u_gust v_gust w_gust` (ft/s, body axes) for a helicopter
//! flying at `airspeed` through frozen turbulence at `altitude`, the physics
//! of `Turbulence.fmu`.
//!
//! - [`dryden`]: parameters and their valid range, scale lengths, intensities
//!   and the spectra the output is tested against;
//! - [`filter`]: the shaping filters as state-space systems, the held white
//!   noise and its scaling, the exact (matrix-exponential) discretisation;
//! - [`snapshot`]: the plain-data state, its validation and its byte form.
//!
//! # Conventions, in one place
//!
//! Spectra `Φ(ω)` are one-sided in rad/s (`∫₀^∞ Φ dω = σ²`; in Hz `G(f) = 2π
//! Φ(2π f)`). The filters are driven by unit-intensity white noise, realised as
//! independent standard-normal samples `z_k` per axis scaled by `1/√T` and held
//! for one `sample_period` `T` (sample `k` on `[t₀ + kT, t₀ + (k+1)T)`, with
//! `t₀` the start time). The output spectrum is then `G(f) sinc²(f T)`, the
//! Dryden spectrum for `f ≪ 1/T`. The filters start in a state drawn from their
//! stationary distribution, so the output is stationary from the start.
//!
//! Stepping is exact: between sample instants the input is constant and the
//! filters are advanced with their exact ZOH transition, so the gusts at a
//! time do not depend on how the way there was cut into steps.

pub mod dryden;
pub mod filter;
pub mod snapshot;

pub use dryden::{DrydenScales, TurbulenceParameters};
pub use snapshot::{open, seal, TurbulenceSnapshot};

use crate::sim::noise::Pcg32;
use crate::sim::schedule::check_resolvable;
use filter::ShapingFilters;
use snapshot::sample_start;

/// The stream selector of the turbulence noise (distinct from the measurement
/// noise's); the seed picks the start state.
pub const TURBULENCE_SEQUENCE: u64 = 0x4845_4c49_5455_5242; // "HELITURB"

/// Most sample instants one step may cross before it is refused: each costs
/// ~0.17 µs (a filter advance and three normal draws), so the longest accepted
/// step takes ~0.2 s on the test machine, ~0.3 s when it is loaded (issue 24: a
/// call returns within about a second; docs/IMPORTERS.md,
/// `examples/call_bounds.rs`). Was 10⁷ (1.7 s).
pub const MAX_SAMPLES_PER_STEP: u64 = 1_000_000;

/// Why a generator could not be built, stepped or restored; the messages name
/// the cause as an FMU user can act on it.
#[derive(Debug, Clone, PartialEq)]
pub enum TurbulenceError {
    /// A parameter is out of range; `parameter` is its FMU name.
    InvalidParameter { parameter: &'static str, message: String },
    /// The step (or start time) was refused; the generator is unchanged.
    InvalidStep(String),
    /// The sample schedule cannot start at this start time (`sim::schedule`).
    StartTime(String),
    /// A snapshot was refused; the generator is unchanged.
    InvalidState(String),
}

impl std::fmt::Display for TurbulenceError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TurbulenceError::InvalidParameter { parameter, message } => {
                write!(f, "invalid parameter {parameter}: {message}")
            }
            TurbulenceError::InvalidStep(message) => write!(f, "step refused: {message}"),
            TurbulenceError::StartTime(message) => write!(f, "{message}"),
            TurbulenceError::InvalidState(message) => write!(f, "state refused: {message}"),
        }
    }
}

impl std::error::Error for TurbulenceError {}

/// One Dryden turbulence generator.
#[derive(Debug, Clone, PartialEq)]
pub struct Turbulence {
    scales: DrydenScales,
    filters: ShapingFilters,
    /// Everything that changes while stepping (the snapshot is the state itself).
    state: TurbulenceSnapshot,
}

impl Turbulence {
    /// A generator started at `start_time`: the filter state drawn from the
    /// stationary distribution, then sample 0 drawn (both from the seed).
    pub fn new(parameters: TurbulenceParameters, start_time: f64) -> Result<Self, TurbulenceError> {
        parameters.validate()?;
        if !start_time.is_finite() {
            return Err(TurbulenceError::InvalidStep(format!("start time {start_time} is not finite")));
        }
        let what = format!("the turbulence's sample_period = {} s", parameters.sample_period);
        check_resolvable(start_time, parameters.sample_period, &what).map_err(TurbulenceError::StartTime)?;
        let scales = parameters.scales();
        let filters = ShapingFilters::new(scales.length, scales.sigma, parameters.airspeed, parameters.sample_period);
        let mut rng = Pcg32::new(parameters.seed as i64 as u64, TURBULENCE_SEQUENCE);
        let filter = filters.stationary_state(&mut rng);
        let mut state = TurbulenceSnapshot {
            parameters,
            time: start_time,
            origin: start_time,
            sample_index: 0,
            sample: [0.0; 3],
            filter,
            rng,
        };
        draw(&mut state);
        Ok(Turbulence { scales, filters, state })
    }

    pub fn parameters(&self) -> &TurbulenceParameters {
        &self.state.parameters
    }

    /// Scale lengths and intensities of the parameters.
    pub fn scales(&self) -> &DrydenScales {
        &self.scales
    }

    pub fn filters(&self) -> &ShapingFilters {
        &self.filters
    }

    pub fn time(&self) -> f64 {
        self.state.time
    }

    /// The index of the noise sample held now.
    pub fn sample_index(&self) -> u64 {
        self.state.sample_index
    }

    /// The gust velocities `[u, v, w]` (ft/s, body axes) at the current time.
    #[inline]
    pub fn gusts(&self) -> [f64; 3] {
        filter::output(&self.state.filter)
    }

    /// Advances by `h > 0` seconds; on error nothing changes.
    pub fn step(&mut self, h: f64) -> Result<(), TurbulenceError> {
        if !(h > 0.0 && h.is_finite()) {
            return Err(TurbulenceError::InvalidStep(format!("step size h = {h} must be finite and > 0")));
        }
        self.step_to(self.state.time + h)
    }

    /// Advances to the time `end ≥ time()` exactly, splitting the way at every
    /// sample instant; `end = time()` changes nothing. Refused, with nothing
    /// changed: a non-finite or earlier `end`, or one that would cross more than
    /// [`MAX_SAMPLES_PER_STEP`] sample instants.
    pub fn step_to(&mut self, end: f64) -> Result<(), TurbulenceError> {
        let now = self.state.time;
        if !end.is_finite() {
            return Err(TurbulenceError::InvalidStep(format!("end time {end} is not finite")));
        }
        if end < now {
            return Err(TurbulenceError::InvalidStep(format!("time would run backwards ({now} to {end})")));
        }
        let period = self.state.parameters.sample_period;
        let crossings = ((end - self.state.origin) / period).floor() - self.state.sample_index as f64;
        if crossings > MAX_SAMPLES_PER_STEP as f64 {
            return Err(TurbulenceError::InvalidStep(format!(
                "the step to {end:e} s crosses {crossings:.3e} noise samples (sample_period = {period} s); \
                 at most {MAX_SAMPLES_PER_STEP} per step"
            )));
        }
        // All work is done on a copy, committed only on success.
        let mut s = self.state;
        // `crossings` and the loop's test use the same boundaries up to
        // rounding: allow a couple more before calling the step inconsistent.
        let mut budget = MAX_SAMPLES_PER_STEP + 2;
        loop {
            let boundary = sample_start(s.origin, period, s.sample_index + 1);
            if boundary > end {
                break;
            }
            if budget == 0 {
                return Err(TurbulenceError::InvalidStep(format!(
                    "the step to {end:e} s crosses more than {MAX_SAMPLES_PER_STEP} noise samples"
                )));
            }
            budget -= 1;
            self.filters.advance(&mut s.filter, &s.sample, boundary - s.time);
            s.time = boundary;
            s.sample_index += 1;
            draw(&mut s);
        }
        self.filters.advance(&mut s.filter, &s.sample, end - s.time);
        s.time = end;
        if !s.filter.iter().all(|v| v.is_finite()) {
            return Err(TurbulenceError::InvalidStep(format!("the filter state overflows on the step to {end:e} s")));
        }
        self.state = s;
        Ok(())
    }

    /// The whole state as plain data (parameters, time, filter states,
    /// generator, sample index and held sample).
    pub fn snapshot(&self) -> TurbulenceSnapshot {
        self.state
    }

    /// Puts the generator in the state of `snapshot` (also with other
    /// parameters); a snapshot that fails [`TurbulenceSnapshot::validate`] is
    /// refused and nothing changes.
    pub fn restore(&mut self, snapshot: &TurbulenceSnapshot) -> Result<(), TurbulenceError> {
        *self = Turbulence::from_snapshot(snapshot)?;
        Ok(())
    }

    /// A generator in the state of `snapshot`.
    pub fn from_snapshot(snapshot: &TurbulenceSnapshot) -> Result<Self, TurbulenceError> {
        snapshot.validate().map_err(|e| TurbulenceError::InvalidState(e.to_string()))?;
        let parameters = snapshot.parameters;
        let scales = parameters.scales();
        let filters = ShapingFilters::new(scales.length, scales.sigma, parameters.airspeed, parameters.sample_period);
        Ok(Turbulence { scales, filters, state: *snapshot })
    }
}

/// Draws the held sample of the current sample index: one standard-normal
/// deviate per axis, in the order `u v w`.
fn draw(state: &mut TurbulenceSnapshot) {
    for z in &mut state.sample {
        *z = state.rng.next_standard_normal();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_step_landing_on_a_sample_instant_draws_the_next_sample() {
        let p = TurbulenceParameters { sample_period: 0.25, ..TurbulenceParameters::default() };
        let mut t = Turbulence::new(p, 0.0).unwrap();
        t.step_to(0.25).unwrap();
        assert_eq!(t.sample_index(), 1);
        t.step_to(0.3).unwrap();
        assert_eq!(t.sample_index(), 1);
        t.step_to(1.0).unwrap();
        assert_eq!(t.sample_index(), 4);
        t.snapshot().validate().unwrap();
    }

    #[test]
    fn a_zero_step_changes_nothing() {
        let mut t = Turbulence::new(TurbulenceParameters::default(), 2.0).unwrap();
        let before = t.snapshot();
        t.step_to(2.0).unwrap();
        assert_eq!(t.snapshot(), before);
    }

    #[test]
    fn zero_wind_gives_zero_gusts_and_the_same_draws() {
        let calm = TurbulenceParameters { wind_20ft: 0.0, ..TurbulenceParameters::default() };
        let mut a = Turbulence::new(calm, 0.0).unwrap();
        let mut b = Turbulence::new(TurbulenceParameters::default(), 0.0).unwrap();
        a.step_to(3.0).unwrap();
        b.step_to(3.0).unwrap();
        assert_eq!(a.gusts(), [0.0; 3]);
        assert_eq!(a.snapshot().rng, b.snapshot().rng);
    }

    #[test]
    fn start_time_must_resolve_the_sample_period() {
        let p = TurbulenceParameters::default();
        assert!(matches!(Turbulence::new(p, 1e300), Err(TurbulenceError::StartTime(_))));
        assert!(matches!(Turbulence::new(p, f64::NAN), Err(TurbulenceError::InvalidStep(_))));
    }
}

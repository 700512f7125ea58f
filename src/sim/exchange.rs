//! Model Exchange (FMI 2.0, chapter 3): the simulation with the importer owning
//! time and states.
//!
//! Between events the system is the one of the module comment, `x' = F x + G e`
//! with `e = [δ_e; g]` held. Here it is evaluated rather than discretised: the
//! importer's integrator sets the time and the states, and
//! [`Simulation::exchange_derivatives`] returns `A x + B δ + E g` with `δ` the
//! applied control of the acting law (`δ_e − K x` for the continuous loop, the
//! held `δ_e` for the digital loop and the open loop), which is `F x + G e`.
//!
//! Events are the instants where a held input changes, exactly those at which
//! Co-Simulation splits a step: noise-sample boundaries (continuous loop with
//! noise) and controller samples (digital). [`Simulation::exchange_event`]
//! (`fmi2NewDiscreteStates`) handles the events due at the current time with the
//! stepping's own [`Simulation::handle_events`] and the same tolerance, and
//! names the next one. Nothing at an event depends on another discrete change
//! of the same instant, so one call settles it.
//!
//! Time rules (checked by [`Simulation::set_exchange_time`]): the time may go
//! back within the current interval (an integrator retrying a step) but not
//! before the last handled event, whose held inputs are gone. It may pass the
//! next event: an integrator evaluates the right-hand side beyond its output
//! point (CVode in `CV_NORMAL` mode, whose first step can be long), and the
//! derivatives there are those of the current interval. The importer has to
//! stop at each time event and call `fmi2NewDiscreteStates`; if it enters
//! event mode later, the overdue events are handled then, in order, at most
//! [`MAX_NOISE_SAMPLES_PER_STEP`] of them. An FMU state can be taken only
//! within one period of the pending event
//! ([`Simulation::exchange_state_is_savable`]): a snapshot's noise and sample
//! indices must match its time.

use super::{ExogenousVector, SimError, Simulation, StateVector, MAX_NOISE_SAMPLES_PER_STEP};
use crate::model::layout::{N_INPUTS, N_STATES};
use crate::model::{ExogenousMatrix, FlightCondition, Plant, SystemMatrix, Variant};
use std::sync::OnceLock;

/// `A` and `G = [B E]` of one plant.
#[derive(Clone)]
struct OpenLoop {
    a: SystemMatrix,
    g: ExogenousMatrix,
}

/// The open-loop matrices of the configured plant. Table 3 is fixed, so the four
/// plants (flight condition × variant) are built once per process and shared by
/// every instance: no per-instance memory, no rebuilding on the hot path.
fn open_loop(flight: FlightCondition, variant: Variant) -> &'static OpenLoop {
    static PLANTS: OnceLock<Vec<OpenLoop>> = OnceLock::new();
    let plants = PLANTS.get_or_init(|| {
        let mut all = Vec::with_capacity(FlightCondition::ALL.len() * Variant::ALL.len());
        for flight in FlightCondition::ALL {
            for variant in Variant::ALL {
                let plant = Plant::new(flight, variant);
                all.push(OpenLoop { a: plant.a, g: plant.exogenous_matrix() });
            }
        }
        all
    });
    // The order of `FlightCondition::ALL` and `Variant::ALL`, as built above.
    let f = match flight {
        FlightCondition::Axial => 0,
        FlightCondition::Forward => 1,
    };
    let v = match variant {
        Variant::Paper => 0,
        Variant::Physical => 1,
    };
    &plants[f * Variant::ALL.len() + v]
}

/// The open-loop matrices of the flown plant of `config`: the shared table for
/// nominal scales, else built from the scaled Table 3 on the stack (no
/// allocation either way; the scaled case costs a rebuild per call).
fn flown_open_loop(config: &super::Config) -> std::borrow::Cow<'static, OpenLoop> {
    if crate::model::scales::is_nominal(&config.plant_scales) {
        std::borrow::Cow::Borrowed(open_loop(config.flight, config.variant))
    } else {
        let plant = config.flown_plant();
        std::borrow::Cow::Owned(OpenLoop { a: plant.a, g: plant.exogenous_matrix() })
    }
}

#[cold]
fn time_refused(message: String) -> SimError {
    SimError::InvalidStep(message)
}

impl Simulation {
    /// Whether the continuous LQR acts (`δ = δ_e − K x`).
    #[inline]
    fn continuous_law(&self) -> bool {
        self.config.controller_enabled && self.digital.is_none()
    }

    /// `x' = A x + B δ + E g` at the current states and held inputs, into `out`
    /// (13 entries). Allocation-free: the plant's matrices are shared statics.
    #[inline]
    pub fn exchange_derivatives(&self, out: &mut [f64]) {
        let plant = flown_open_loop(&self.config);
        let mut e: ExogenousVector = self.held;
        if self.continuous_law() {
            // δ = δ_e − K x (by reference: `self.gain * self.x` would copy K).
            #[allow(clippy::op_ref)]
            let kx = &self.gain * &self.x;
            for (delta, k) in e.iter_mut().zip(kx.iter()) {
                *delta -= k;
            }
        }
        #[allow(clippy::op_ref)]
        let mut dx: StateVector = &plant.g * &e;
        dx.gemv(1.0, &plant.a, &self.x, 1.0);
        out.copy_from_slice(dx.as_slice());
    }

    /// Sets the continuous states (13 finite values); on error nothing changes.
    #[inline]
    pub fn set_exchange_states(&mut self, x: &[f64]) -> Result<(), SimError> {
        if x.len() != N_STATES {
            return Err(SimError::InvalidStep(format!("{} states given, the plant has {N_STATES}", x.len())));
        }
        if self.config.plant_outside {
            return Err(SimError::InvalidStep("the states are the measured inputs of this controller".into()));
        }
        // `v · 0` is NaN for NaN and ±Inf, 0 otherwise.
        if x.iter().fold(0.0, |sum, v| sum + v * 0.0) != 0.0 {
            return Err(SimError::InvalidStep("the states must be finite".into()));
        }
        self.x.copy_from_slice(x);
        Ok(())
    }

    /// The event tolerance of the stepping (`advance_through_events`) for
    /// intervals of at least one period: a millionth of the shortest period plus
    /// the rounding of the time itself.
    fn event_tolerance(&self, t: f64) -> f64 {
        let shortest = self.event_period();
        let rounding = 4.0 * f64::EPSILON * t.abs();
        if shortest.is_finite() {
            1e-6 * shortest + rounding
        } else {
            rounding
        }
    }

    /// The period of the time events (noise samples or controller samples; ∞: none).
    fn event_period(&self) -> f64 {
        let mut shortest = f64::INFINITY;
        if self.noise_splits {
            shortest = shortest.min(self.noise.period);
        }
        if let Some(digital) = &self.digital {
            shortest = shortest.min(digital.period());
        }
        shortest
    }

    /// The instant of the last event handled (the start time before the first):
    /// where the held inputs of the current interval began.
    fn interval_start(&self) -> f64 {
        let mut start = self.noise.origin;
        if self.noise_splits {
            start = start.max(self.noise.origin + self.noise.sample_index as f64 * self.noise.period);
        }
        if let Some(digital) = &self.digital {
            if let Some(last) = digital.state.next_sample.checked_sub(1) {
                start = start.max(digital.instant(last));
            }
        }
        start
    }

    /// `fmi2SetTime`: moves the time (finite, checked by the caller) within the
    /// rules of the module comment; on error nothing changes.
    #[inline]
    pub fn set_exchange_time(&mut self, t: f64) -> Result<(), SimError> {
        if t == self.time {
            return Ok(());
        }
        if !t.is_finite() {
            return Err(time_refused(format!("time {t} is not finite")));
        }
        if !self.noise_splits && self.digital.is_none() {
            // No events: only the start time bounds the time.
            if t < self.noise.origin - self.event_tolerance(t) {
                return Err(self.before_interval(t, self.noise.origin));
            }
            self.time = t;
            return Ok(());
        }
        let tolerance = self.event_tolerance(t);
        let start = self.interval_start();
        if t < start - tolerance {
            return Err(self.before_interval(t, start));
        }
        self.time = t;
        if t > start + tolerance {
            // Not at the sample instant any more: references set now count for the next sample.
            if let Some(digital) = self.digital.as_mut() {
                digital.state.at_sample = false;
            }
        }
        Ok(())
    }

    #[cold]
    fn before_interval(&self, t: f64, start: f64) -> SimError {
        time_refused(format!(
            "time {t} precedes {start}, the last event (or the start time): the inputs held before it are gone; use \
             fmi2SetFMUstate to go back"
        ))
    }

    /// How many time events are due at the current time (within the tolerance).
    fn events_due(&self, tolerance: f64) -> f64 {
        let next = self.next_event();
        if next > self.time + tolerance {
            0.0
        } else {
            ((self.time + tolerance - next) / self.event_period()).floor() + 1.0
        }
    }

    /// `fmi2NewDiscreteStates`: handles every event due at the current time
    /// (within the stepping's tolerance), in order, as Co-Simulation does when a
    /// step reaches it — noise sample first, then the controller sample with its
    /// delay and saturation — and returns the next event time (`None`: none).
    /// On error (too many overdue events) nothing changes.
    pub fn exchange_event(&mut self) -> Result<Option<f64>, SimError> {
        let tolerance = self.event_tolerance(self.time);
        let due = self.events_due(tolerance);
        if due > MAX_NOISE_SAMPLES_PER_STEP as f64 {
            return Err(time_refused(format!(
                "{due:.3e} time events are overdue at time {} (the next was at {}); at most \
                 {MAX_NOISE_SAMPLES_PER_STEP} are handled at once: stop at each nextEventTime",
                self.time,
                self.next_event()
            )));
        }
        // The digital controller draws the noise samples up to each of its
        // samples (they are no events of their own): as many as Co-Simulation's
        // step would, and bounded the same way.
        let noise_due = if self.noise_active && !self.noise_splits && self.digital.is_some() {
            ((self.time + tolerance - self.noise.next_boundary()) / self.noise.period).max(0.0)
        } else {
            0.0
        };
        if noise_due > MAX_NOISE_SAMPLES_PER_STEP as f64 {
            return Err(time_refused(format!(
                "{noise_due:.3e} noise samples (noise_period = {}) are overdue at time {}; at most \
                 {MAX_NOISE_SAMPLES_PER_STEP} are drawn at once: stop at each nextEventTime",
                self.noise.period, self.time
            )));
        }
        // Bounded by the count (one event of the single source per pass), with
        // a margin for the rounding of that count.
        for _ in 0..(due as u64 + 2) {
            if self.next_event() > self.time + tolerance {
                break;
            }
            self.handle_events(tolerance);
        }
        Ok(self.next_time_event())
    }

    /// Whether an FMU state can be taken now: the time is within one event
    /// period of the pending event, so that the snapshot's noise and sample
    /// indices match its time (the snapshot format allows one sample of slack).
    pub fn exchange_state_is_savable(&self) -> Result<(), SimError> {
        let next = self.next_event();
        let period = self.event_period();
        if next.is_finite() && self.time >= next + period {
            return Err(time_refused(format!(
                "the time {} is past the pending time event at {next} by more than one period ({period} s): \
                 handle the event (fmi2EnterEventMode, fmi2NewDiscreteStates) before saving the state",
                self.time
            )));
        }
        Ok(())
    }

    /// The next time event after the current one, if any.
    pub fn next_time_event(&self) -> Option<f64> {
        let next = self.next_event();
        next.is_finite().then_some(next)
    }

    /// `fmi2EnterContinuousTimeMode`: the discrete states freeze. The digital
    /// command of the sample just taken is no longer recomputed when references
    /// change (in event mode it was); they count for the next sample.
    pub fn enter_continuous_time(&mut self) {
        if let Some(digital) = self.digital.as_mut() {
            digital.state.at_sample = false;
        }
        // Builds the shared plant table (once per process) here, not in the
        // integrator's first call: the calls of continuous-time mode never allocate.
        open_loop(self.config.flight, self.config.variant);
    }

    /// `∂x'_i/∂x_k` between events: `(A − B K)[i, k]` for the continuous loop,
    /// `A[i, k]` for the digital loop (its control is held) and the open loop.
    pub fn state_jacobian(&self) -> SystemMatrix {
        let plant = flown_open_loop(&self.config);
        if self.continuous_law() {
            let b = plant.g.fixed_columns::<N_INPUTS>(0);
            plant.a - b * self.gain
        } else {
            plant.a
        }
    }

    /// `G = [B E]` of the plant: `∂x'/∂[δ; g]`.
    pub fn exogenous_jacobian(&self) -> ExogenousMatrix {
        flown_open_loop(&self.config).g
    }
}

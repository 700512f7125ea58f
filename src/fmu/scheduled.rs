//! Scheduled Execution (FMI 3.0.2, chapter 5) for a model whose one model
//! partition is its sample: the importer (an RTOS-like scheduler) activates
//! the partition at each tick of the FMU's input clock, a time-based periodic
//! clock of constant interval (`description::clock`), whose ticks are
//! `t_k = startTime + k·interval`, `t_0` included.
//!
//! One tick, as the scheduler drives it: it sets the partition's clocked
//! inputs for `t_k`, calls `fmi3ActivateModelPartition(clock, t_k)` and reads
//! the outputs. The activation computes the sample of `t_k` from the inputs
//! set for it (§5.2.1: "fmi3ActivateModelPartition will compute the variables
//! of the model partition for the current activationTime"): the model steps
//! to `t_k` (the same core call as a Co-Simulation step to `t_k`, so the same
//! numbers) and then closes the sample, so that inputs set afterwards count
//! for the next tick. At `t_0` the model is already there: its sample stays
//! open (the inputs set before the activation enter it) until the activation
//! at `t_0` closes it.
//!
//! §5.2.1: "Consecutive calls to fmi3ActivateModelPartition for a
//! clockReference must have strictly monotonically increasing activationTime"
//! and "must only be called once for the same Clock and time"; a periodic
//! clock ticks at its grid. So an activation must be the next tick: a repeated
//! or earlier one, one off the grid or one that skips ticks is refused, and
//! changes nothing.

use super::instance::{allowed, CallError, CallResult, Instance, Interface};
use super::model::Model;
use crate::description::Fmi3Clock;

/// Ticks closer than this fraction of the interval to the grid are on it:
/// an importer computes `t0 + k·T` (or adds `T` k times) with rounding.
const TICK_TOLERANCE: f64 = 1e-9;

impl<M: Model> Instance<M> {
    /// The FMU's clock, named by `vr`.
    pub fn clock(&self, vr: u32) -> CallResult<&'static Fmi3Clock> {
        match &M::description().fmi3.clock {
            Some(clock) if clock.value_reference == vr => Ok(clock),
            Some(clock) => Err(CallError::error(format!(
                "value reference {vr} is not a clock (the clock \"{}\" has value reference {})",
                clock.name, clock.value_reference
            ))),
            None => Err(CallError::error(format!("value reference {vr} is not a clock: this FMU has no clocks"))),
        }
    }

    /// The index of the next tick to activate: the tick at the current time
    /// while its sample is open (before the activation at the start time),
    /// else the one after it.
    fn next_tick(&self, clock: &Fmi3Clock) -> CallResult<f64> {
        let model = self.model.as_ref().ok_or_else(|| CallError::error("internal error: no running model"))?;
        let current = ((model.time() - self.start_time) / clock.interval).round();
        Ok(if model.sample_open() { current } else { current + 1.0 })
    }

    /// `fmi3ActivateModelPartition`: computes the sample of the tick `time`.
    pub fn activate_model_partition(&mut self, clock: u32, time: f64) -> CallResult {
        self.require_interface("ActivateModelPartition", Interface::ScheduledExecution)?;
        self.require("ActivateModelPartition", allowed::ACTIVATE_MODEL_PARTITION)?;
        let clock = self.clock(clock)?;
        if !time.is_finite() {
            return Err(CallError::error(format!("activationTime = {time} is not finite")));
        }
        let (start, interval) = (self.start_time, clock.interval);
        let next = self.next_tick(clock)?;
        let next_time = start + next * interval;
        let wanted = ((time - start) / interval).round();
        let on_grid = (time - (start + wanted * interval)).abs() <= TICK_TOLERANCE * interval;
        let schedule = || format!("the clock \"{}\" ticks every {interval} s from startTime = {start}", clock.name);
        if !on_grid {
            return Err(CallError::error(format!(
                "activationTime = {time} is not a tick of the clock \"{}\" ({}; the next tick is {next_time})",
                clock.name,
                schedule()
            )));
        }
        if wanted < 0.0 {
            return Err(CallError::error(format!(
                "activationTime = {time} is before startTime = {start}: the clock \"{}\" ticks first at startTime, \
                 and activation times must increase (FMI 3.0.2 §5.2.1); the next tick is {next_time}",
                clock.name
            )));
        }
        if wanted < next {
            return Err(CallError::error(format!(
                "activationTime = {time}: the tick at {} was already activated; consecutive activations must have \
                 strictly increasing activationTime, once per tick (FMI 3.0.2 §5.2.1, fmi3ActivateModelPartition); \
                 the next tick is {next_time}",
                start + wanted * interval
            )));
        }
        if wanted > next {
            return Err(CallError::error(format!(
                "activationTime = {time} skips the tick at {next_time}: {}, and each tick is activated in order \
                 (a periodic clock of constant interval, FMI 3.0.2 §2.2.8)",
                schedule()
            )));
        }
        let model = self.running_model()?;
        if !model.sample_open() {
            // The grid instant itself, so that the model's samples and the
            // Co-Simulation steps to the same instants coincide.
            model.step_to(next_time)?;
        }
        model.close_sample();
        Ok(())
    }
}

/// `fmi3IntervalQualifier` (FMI 3.0.2 §2.2.8, `fmi3GetIntervalDecimal`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(i32)]
pub enum IntervalQualifier {
    /// A value qualified `Changed` was already returned, and it has not changed since.
    Unchanged = 1,
    /// The interval is reported (for the first time, here).
    Changed = 2,
}

impl<M: Model> Instance<M> {
    /// The FMU's clock, which every one of `vrs` must name; `function` names
    /// the call for an FMU without clocks.
    fn clock_of_all(&self, function: &str, vrs: &[u32]) -> CallResult<&'static Fmi3Clock> {
        let Some(clock) = &M::description().fmi3.clock else {
            return Err(CallError::error(format!(
                "{}: this FMU declares no clocks (its modelDescription.xml has no <Clock>)",
                self.options.edition.function(function)
            )));
        };
        for &vr in vrs {
            self.clock(vr)?;
        }
        Ok(clock)
    }

    /// Refuses a clock query outside Initialization Mode: the clock is a
    /// constant periodic clock, whose interval and shift the table "Overview
    /// of Clock types" (FMI 3.0.2 §2.2.8) lets the importer query in
    /// Initialization Mode; §5.2.1 allows `fmi3GetInterval*` in Clock
    /// Activation Mode for tunable and changing clocks only.
    fn require_clock_query(&self, function: &str, clock: &Fmi3Clock) -> CallResult {
        if self.phase == super::instance::Phase::InitializationMode {
            return Ok(());
        }
        Err(CallError::error(format!(
            "{} is not allowed in state \"{}\": the clock \"{}\" is a constant periodic clock (intervalDecimal = {} \
             s, no shift, in modelDescription.xml), queried in Initialization Mode only (FMI 3.0.2 §2.2.8, \
             Overview of Clock types; in Clock Activation Mode §5.2.1 allows it for tunable and changing clocks only)",
            self.options.edition.function(function),
            self.options.phase_name(self.phase),
            clock.name,
            clock.interval
        )))
    }

    /// `fmi3GetIntervalDecimal`: the clock's constant interval, in
    /// Initialization Mode. The first report of an instance (since it was
    /// instantiated or reset) is qualified `fmi3IntervalChanged`, later ones
    /// `fmi3IntervalUnchanged` (the interval never changes).
    pub fn get_interval_decimal(
        &mut self,
        vrs: &[u32],
        intervals: &mut [f64],
        qualifiers: &mut [IntervalQualifier],
    ) -> CallResult {
        let clock = self.clock_of_all("GetIntervalDecimal", vrs)?;
        self.require_clock_query("GetIntervalDecimal", clock)?;
        let qualifier = if self.interval_reported { IntervalQualifier::Unchanged } else { IntervalQualifier::Changed };
        intervals.fill(clock.interval);
        qualifiers.fill(qualifier);
        self.interval_reported |= !vrs.is_empty();
        Ok(())
    }

    /// `fmi3GetShiftDecimal`: the clock declares no shift (`shiftDecimal`
    /// defaults to 0, §2.4.4): its first tick is at the start time.
    pub fn get_shift_decimal(&mut self, vrs: &[u32], shifts: &mut [f64]) -> CallResult {
        let clock = self.clock_of_all("GetShiftDecimal", vrs)?;
        self.require_clock_query("GetShiftDecimal", clock)?;
        shifts.fill(0.0);
        Ok(())
    }

    /// `fmi3GetClock` / `fmi3SetClock`: refused on every instance here. In
    /// Model Exchange and Co-Simulation they act in Event Mode on clocks,
    /// and these FMUs' Model Exchange and Co-Simulation interfaces have none;
    /// in Scheduled Execution the clock is an input clock, whose ticks the
    /// scheduler signals with `fmi3ActivateModelPartition` "but not the input
    /// Clocks" (§2.2.8), and `fmi3GetClock` serves output clocks in Clock
    /// Update Mode only (§5.2.2), which these FMUs never enter.
    pub fn refuse_clock_access(&self, function: &str, vrs: &[u32]) -> CallError {
        let clock = match self.clock_of_all(function, vrs) {
            Ok(clock) => clock,
            Err(e) => return e,
        };
        let why = if function == "GetClock" {
            "fmi3GetClock reads output clocks, in Clock Update Mode (FMI 3.0.2 §5.2.2), and this FMU has none"
        } else {
            "fmi3SetClock activates clocks in Event Mode (Model Exchange, Co-Simulation), which Scheduled Execution \
             has not; an input clock's tick is signalled by activating its partition (FMI 3.0.2 §2.2.8, §5.2.1)"
        };
        CallError::error(format!(
            "{}: the clock \"{}\" is an input clock of Scheduled Execution, activated with \
             fmi3ActivateModelPartition: {why}",
            self.options.edition.function(function),
            clock.name
        ))
    }
}

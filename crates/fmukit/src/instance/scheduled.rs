//! Scheduled Execution (FMI 3.0 chapter 5) for any model that offers it: the
//! importer's scheduler activates the model partition of an input clock at
//! each of its ticks with `fmi3ActivateModelPartition`.
//!
//! fmukit checks what FMI 3.0.2 §5.2.1 requires of every activation before the
//! model sees it: a Scheduled Execution instance in Clock Activation Mode, an
//! input clock with a partition, a finite activation time not before the start
//! time and later than the previous activation of the same clock (once per
//! clock and time, strictly increasing); for a clock of constant interval also
//! that the time is a tick of its grid `startTime + shift + k·interval`
//! (§2.2.8.2, periodic clocks; within 1e-9 of the interval) and the next one
//! (no tick skipped: the scheduler activates every tick).
//!
//! Only periodic clocks have a grid (§2.2.8.2). A triggered input clock ticks
//! when the importer decides, and a countdown clock at `t_event + interval`
//! after the FMU announced the interval (read with `fmi3GetIntervalDecimal`,
//! qualifier `fmi3IntervalChanged`): both are checked only to increase, and a
//! countdown tick is not compared with its announcement.

use super::{allowed, CallError, CallResult, Instance, Interface};
use crate::model::{Interval, Model};
use crate::slots::{Capabilities, ScheduledSlot};
use crate::variables::{Causality, ClockAttributes, IntervalVariability, ValueType, Variable};

/// Ticks closer than this fraction of the interval to the grid are on it.
const TICK_TOLERANCE: f64 = 1e-9;

/// The last activation of one clock.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Activation {
    pub clock: u32,
    pub time: f64,
    /// The tick index of a constant clock.
    pub tick: Option<i64>,
}

impl<M: Model, C: Capabilities<M>> Instance<M, C> {
    /// The clock named by `vr`.
    pub fn clock(&self, vr: u32) -> CallResult<&'static Variable<M::Binding>> {
        let table = &self.description.variables;
        match table.by_value_reference(vr) {
            Some(v) if v.value_type == ValueType::Clock => Ok(v),
            Some(v) => Err(CallError::error(format!("value reference {vr} is \"{}\", not a clock", v.name))),
            None => {
                let clocks: Vec<String> =
                    table.clocks().map(|c| format!("\"{}\" = {}", c.name, c.value_reference)).collect();
                Err(CallError::error(if clocks.is_empty() {
                    format!("value reference {vr} is not a clock: this FMU has no clocks")
                } else {
                    format!("value reference {vr} is not a clock (the clocks: {})", clocks.join(", "))
                }))
            }
        }
    }

    /// `fmi3ActivateModelPartition`: runs the partition of `clock` at `time`.
    pub fn activate_model_partition(&mut self, clock: u32, time: f64) -> CallResult {
        self.require_interface("ActivateModelPartition", Interface::ScheduledExecution)?;
        self.require("ActivateModelPartition", allowed::ACTIVATE_MODEL_PARTITION)?;
        let variable = self.clock(clock)?;
        if variable.causality != Causality::Input || !C::Se::partitions().contains(&variable.binding) {
            return Err(CallError::error(format!(
                "\"{}\" is not an input clock with a model partition: only those are activated",
                variable.name
            )));
        }
        if !time.is_finite() {
            return Err(CallError::error(format!("activationTime = {time} is not finite")));
        }
        if time < self.start_time {
            return Err(CallError::error(format!("activationTime = {time} is before startTime = {}", self.start_time)));
        }
        let last = self.activations.iter().find(|a| a.clock == clock).copied();
        if let Some(last) = last {
            if time <= last.time {
                return Err(CallError::error(format!(
                    "activationTime = {time} does not follow the previous activation of \"{}\" at {} (FMI 3.0 §5.2.1: activation times increase)",
                    variable.name, last.time
                )));
            }
        }
        let tick = self.tick_of(variable, time, last)?;
        // A tick of a constant clock is its grid instant exactly (the
        // importer's time may differ from it by rounding).
        let instant = match (tick, variable.clock) {
            (Some(k), Some(ClockAttributes { interval: Some(interval), shift, .. })) => {
                self.start_time + shift.unwrap_or(0.0) + k as f64 * interval
            }
            _ => time,
        };
        ScheduledSlotCall::<M, C>::activate(&mut self.model, variable, instant)?;
        self.time = instant;
        let activation = Activation { clock, time: instant, tick };
        match self.activations.iter_mut().find(|a| a.clock == clock) {
            Some(slot) => *slot = activation,
            None => self.activations.push(activation),
        }
        Ok(())
    }

    /// The tick index of `time` on a constant clock's grid, checked to be the next one.
    fn tick_of(&self, clock: &Variable<M::Binding>, time: f64, last: Option<Activation>) -> CallResult<Option<i64>> {
        let Some(attributes) = clock.clock else { return Ok(None) };
        if attributes.interval_variability != IntervalVariability::Constant {
            return Ok(None);
        }
        let Some(interval) = attributes.interval else { return Ok(None) };
        let origin = self.start_time + attributes.shift.unwrap_or(0.0);
        let k = ((time - origin) / interval).round();
        let on_grid = (time - (origin + k * interval)).abs() <= TICK_TOLERANCE * interval;
        let expected = last.and_then(|a| a.tick).map_or(0, |t| t + 1);
        if !on_grid || k as i64 != expected {
            return Err(CallError::error(format!(
                "activationTime = {time} is not the next tick of the clock \"{}\": that is {} (ticks every {interval} s from \
                 {origin}; one activation per tick, in order)",
                clock.name,
                origin + expected as f64 * interval
            )));
        }
        Ok(Some(expected))
    }

    /// `fmi3GetIntervalDecimal`: the interval of each clock (constant: the
    /// declared one; otherwise the model's), and its qualifier. Every clock is
    /// checked before the model is asked (reading a new interval changes its
    /// qualifier), so a refused call changes nothing.
    ///
    /// FMI 3.0.2 §5.2.1 lists this function in Clock Activation Mode for
    /// tunable and changing clocks, and §5.2.2 for countdown clocks in Clock
    /// Update Mode, which fmukit does not enter (it calls no
    /// `fmi3ClockUpdateCallback`): so a countdown clock's interval is read here,
    /// in Clock Activation Mode, after the activation that announced it.
    pub fn intervals(&mut self, vrs: &[u32]) -> CallResult<Vec<(f64, IntervalQualifier)>> {
        let se = self.options.interface == Interface::ScheduledExecution;
        self.require("GetIntervalDecimal", if se { allowed::GET_INTERVAL_SE } else { allowed::GET_INTERVAL })?;
        let mut clocks = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            let clock = self.clock(vr)?;
            let attributes =
                clock.clock.ok_or_else(|| CallError::error("internal error: a clock without attributes"))?;
            if attributes.interval_variability == IntervalVariability::Triggered {
                return Err(CallError::error(format!("\"{}\" is a triggered clock: it has no interval", clock.name)));
            }
            if attributes.interval_variability == IntervalVariability::Constant
                && self.phase != super::Phase::InitializationMode
            {
                return Err(CallError::error(format!(
                    "\"{}\" is a constant clock (intervalDecimal in modelDescription.xml): its interval is queried in \
                     Initialization Mode only (FMI 3.0.2 §2.2.8, table \"Overview of Clock types\"), not in \"{}\"",
                    clock.name,
                    self.options.phase_name(self.phase)
                )));
            }
            clocks.push((clock, attributes));
        }
        let mut out = Vec::with_capacity(vrs.len());
        // Committed only when the whole call succeeds.
        let mut reported = Vec::new();
        for (clock, attributes) in clocks {
            let entry = match (attributes.interval_variability, attributes.interval) {
                // Changed the first time this instance reports it (nothing was
                // reported before, §2.2.8.4), Unchanged after.
                (IntervalVariability::Constant, Some(interval)) => {
                    let vr = clock.value_reference;
                    if self.reported_intervals.contains(&vr) || reported.contains(&vr) {
                        (interval, IntervalQualifier::Unchanged)
                    } else {
                        reported.push(vr);
                        (interval, IntervalQualifier::Changed)
                    }
                }
                _ => match ScheduledSlotCall::<M, C>::interval(&mut self.model, clock)? {
                    Interval::NotYetKnown => (0.0, IntervalQualifier::NotYetKnown),
                    Interval::Unchanged(interval) => (checked_interval(clock, interval)?, IntervalQualifier::Unchanged),
                    Interval::Changed(interval) => (checked_interval(clock, interval)?, IntervalQualifier::Changed),
                },
            };
            out.push(entry);
        }
        self.reported_intervals.extend(reported);
        Ok(out)
    }

    /// `fmi3GetClock`: whether each output clock ticked (every clock checked
    /// before the model is asked: reading a tick resets it).
    pub fn output_clocks(&mut self, vrs: &[u32]) -> CallResult<Vec<bool>> {
        let se = self.options.interface == Interface::ScheduledExecution;
        self.require("GetClock", if se { allowed::GET_CLOCK_SE } else { allowed::GET_CLOCK })?;
        let mut clocks = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            let clock = self.clock(vr)?;
            if clock.causality != Causality::Output {
                return Err(CallError::error(format!(
                    "\"{}\" is an input clock: in Scheduled Execution the scheduler activates it with fmi3ActivateModelPartition, and it is not read",
                    clock.name
                )));
            }
            clocks.push(clock);
        }
        clocks.into_iter().map(|clock| ScheduledSlotCall::<M, C>::output_clock(&mut self.model, clock)).collect()
    }
}

impl<M: Model, C: Capabilities<M>> Instance<M, C> {
    /// `fmi3GetShiftDecimal`: the shift of each constant clock, its
    /// `shiftDecimal` (default 0.0, FMI 3.0.2 §2.4.4), in Initialization Mode:
    /// the table "Overview of Clock types" (§2.2.8) lists fmi3GetShift there for
    /// constant clocks. The shift of a fixed or tunable clock without
    /// `intervalDecimal`, which the model would decide, is not offered (fmukit
    /// has no model function for it); the other clocks have none to read.
    pub fn shifts(&mut self, vrs: &[u32]) -> CallResult<Vec<f64>> {
        self.require("GetShiftDecimal", &[super::Phase::InitializationMode])?;
        vrs.iter()
            .map(|&vr| {
                let clock = self.clock(vr)?;
                match clock.clock {
                    Some(ClockAttributes { interval_variability: IntervalVariability::Constant, shift, .. }) => {
                        Ok(shift.unwrap_or(0.0))
                    }
                    _ => Err(CallError::error(format!(
                        "\"{}\" is not a constant clock: fmukit reads the shift of constant clocks only (FMI 3.0.2 §2.2.8, table \"Overview of Clock types\")",
                        clock.name
                    ))),
                }
            })
            .collect()
    }
}

/// A model's interval, checked: finite and not negative (FMI 3.0.2 §2.2.8.2:
/// `T_interval ≥ 0` for aperiodic clocks, `> 0` for periodic ones).
fn checked_interval<B>(clock: &Variable<B>, interval: f64) -> CallResult<f64> {
    let periodic = clock
        .clock
        .is_some_and(|c| matches!(c.interval_variability, IntervalVariability::Fixed | IntervalVariability::Tunable));
    if interval.is_finite() && (interval > 0.0 || (!periodic && interval == 0.0)) {
        return Ok(interval);
    }
    Err(CallError::error(format!(
        "the model reports the interval {interval} for \"{}\": it must be finite and {}",
        clock.name,
        if periodic { "> 0" } else { ">= 0" }
    )))
}

/// `fmi3IntervalQualifier`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IntervalQualifier {
    NotYetKnown = 0,
    Unchanged = 1,
    Changed = 2,
}

/// The Scheduled Execution slot of `C`, spelled once.
struct ScheduledSlotCall<M, C>(std::marker::PhantomData<(M, C)>);

impl<M: Model, C: Capabilities<M>> ScheduledSlotCall<M, C> {
    fn activate(model: &mut M, clock: &Variable<M::Binding>, time: f64) -> CallResult {
        Ok(<C::Se as ScheduledSlot<M>>::activate(model, clock, time)?)
    }
    fn interval(model: &mut M, clock: &Variable<M::Binding>) -> CallResult<Interval> {
        Ok(<C::Se as ScheduledSlot<M>>::interval(model, clock)?)
    }
    fn output_clock(model: &mut M, clock: &Variable<M::Binding>) -> CallResult<bool> {
        Ok(<C::Se as ScheduledSlot<M>>::output_clock(model, clock)?)
    }
}

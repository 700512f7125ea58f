//! The FMI 3.0 input clock of `HelicopterController.fmu`'s Scheduled
//! Execution: its sample, a time-based clock ticking every `sample_period`
//! seconds (its start value) from the start time (FMI 3.0 §2.4.7.5.3
//! `<Clock>`, `intervalVariability = "constant"`). The clock exists in FMI
//! 3.0 only: the FMI 2.0 table stays as it is, and the clock takes the first
//! value reference after it.

use crate::description::vocabulary::{Binding, Table};
use fmukit::{Causality, ClockAttributes, IntervalVariability, Start};

/// The controller's sample period's start value, which the clock's interval is.
pub fn interval(t: &Table) -> f64 {
    let period = t.variables().iter().find(|v| v.binding == Binding::SamplePeriod);
    match period.and_then(|v| v.start) {
        Some(Start::Real(interval)) => interval,
        _ => 0.01,
    }
}

/// Appends the clock `sample` (after every other variable).
pub fn sample_clock(t: &mut Table) {
    let interval = interval(t);
    let attributes = ClockAttributes {
        interval_variability: IntervalVariability::Constant,
        interval: Some(interval),
        shift: None,
        priority: None,
        can_be_deactivated: false,
    };
    t.clock("sample", Causality::Input, attributes, Binding::SampleClock).with_description(format!(
        "The controller's sample in Scheduled Execution: fmi3ActivateModelPartition at each tick runs one \
         sample (ticks every {interval} s from startTime; sample_period must stay {interval} s)"
    ));
}

//! The FMI 3.0 input clock of `HelicopterControllerSE.fmu`: its sample, a
//! time-based periodic clock ticking every `interval` seconds from the start
//! time (FMI 3.0.2 §2.4.7.5 `<Clock>`, `intervalVariability = "constant"`:
//! the interval is the FMU's, declared as `intervalDecimal`; no shift), and
//! the partition's variables clocked by it (`clocks`, §2.4.7.4).

use crate::description::vocabulary::{Binding, Table};
use fmukit::{Causality, ClockAttributes, IntervalVariability};

/// Appends the clock `sample` of constant `interval` (s) after every other
/// variable, and makes each variable bound to one of `clocked` a clocked
/// variable of it.
pub fn sample_clock(t: &mut Table, interval: f64, clocked: &[Binding]) {
    let attributes = ClockAttributes {
        interval_variability: IntervalVariability::Constant,
        interval: Some(interval),
        shift: None,
        // Mandatory for input clocks in Scheduled Execution (§2.4.4, the
        // ClockType attributes); the only clock, so 0.
        priority: Some(0),
        can_be_deactivated: false,
    };
    let clock = t.clock("sample", Causality::Input, attributes, Binding::SampleClock).with_description(format!(
        "The controller's sample: fmi3ActivateModelPartition at each tick t_k = startTime + k*{interval} s, t_0 \
         included, computes the command from the clocked inputs set for that tick and outputs the command of the \
         previous tick (one sample of computation delay)"
    ));
    let vr = clock.value_reference;
    for &binding in clocked {
        if let Some(v) = t.by_binding_mut(binding) {
            v.with_clocks(&[vr]);
        }
    }
}

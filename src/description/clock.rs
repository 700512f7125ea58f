//! The FMI 3.0 input clock of an FMU that offers Scheduled Execution: its
//! sample, a time-based periodic clock ticking every `interval` seconds from
//! the start time (FMI 3.0.2 §2.4.7.5 `<Clock>`, `intervalVariability =
//! "constant"`: the interval is the FMU's, declared as `intervalDecimal`;
//! no shift). The clock exists in FMI 3.0 only and takes the first value
//! reference after the variable table's.
//!
//! Compiled by the library and by `build.rs`: std only.

use crate::description::variables::Variables;

/// The input clock of Scheduled Execution.
#[derive(Debug, Clone, PartialEq)]
pub struct Fmi3Clock {
    pub name: &'static str,
    /// The first value reference after the variable table's.
    pub value_reference: u32,
    /// `intervalDecimal` in s: the constant interval between ticks.
    pub interval: f64,
    /// `priority` (§2.4.4, the ClockType attributes: mandatory for input clocks in Scheduled
    /// Execution); the only clock, so 0.
    pub priority: u32,
    pub description: String,
}

/// The sample clock of `table`'s FMU, if it offers Scheduled Execution.
pub fn sample_clock<B: Copy + PartialEq>(table: &Variables<B>) -> Option<Fmi3Clock> {
    let interval = table.info.sample_clock?;
    Some(Fmi3Clock {
        name: "sample",
        value_reference: u32::try_from(table.len()).ok()?,
        interval,
        priority: 0,
        description: format!(
            "The controller's sample: fmi3ActivateModelPartition at each tick t_k = startTime + k*{interval} s, \
             t_0 included, computes the command from the clocked inputs set for that tick and outputs the command \
             of the previous tick (one sample of computation delay)"
        ),
    })
}

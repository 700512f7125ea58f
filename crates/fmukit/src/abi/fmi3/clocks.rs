//! Clocks and Scheduled Execution (FMI 3.0 §2.2.9, chapter 5):
//! `fmi3InstantiateScheduledExecution`, `fmi3ActivateModelPartition`, and the
//! clock functions. The importer's scheduler activates the model partition
//! of an input clock at its ticks; output clocks are read with
//! `fmi3GetClock`; constant intervals are reported as declared, others by the
//! model; the shifts of constant clocks as declared. Other shifts and
//! fractional intervals are not offered (fmi3Error with a message), nor are
//! tunable intervals set by the importer.
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use super::functions::{call, instantiate};
use super::types::*;
use crate::abi::c_abi::{input_slice, output_slice};
use crate::instance::{CallError, CallResult, Interface, Options};
use crate::registry::Registry;
use crate::Edition;

/// `fmi3InstantiateScheduledExecution` for the FMUs of `registry`.
#[allow(clippy::too_many_arguments)]
pub unsafe fn fmi3InstantiateScheduledExecution(
    registry: &Registry,
    instance_name: Fmi3String,
    instantiation_token: Fmi3String,
    resource_path: Fmi3String,
    _visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    environment: Fmi3InstanceEnvironment,
    log_message: Option<LogMessageCallback>,
    // Not called: output clocks are read with fmi3GetClock, and a countdown
    // clock's interval with fmi3GetIntervalDecimal, after an activation (no
    // Clock Update Mode, FMI 3.0.2 §5.2.2); partitions are computed whole
    // within their call, so nothing is preempted inside the FMU.
    _clock_update: UnusedCallback,
    _lock_preemption: UnusedCallback,
    _unlock_preemption: UnusedCallback,
) -> Fmi3Instance {
    let options = Options {
        interface: Interface::ScheduledExecution,
        edition: Edition::Fmi3,
        event_mode_used: false,
        early_return_allowed: false,
    };
    unsafe {
        instantiate(
            registry,
            "fmi3InstantiateScheduledExecution",
            instance_name,
            instantiation_token,
            resource_path,
            logging_on,
            environment,
            log_message,
            options,
        )
    }
}

pub unsafe extern "C" fn fmi3ActivateModelPartition(
    instance: Fmi3Instance,
    clock_reference: Fmi3ValueReference,
    activation_time: Fmi3Float64,
) -> Status {
    unsafe {
        call(instance, "fmi3ActivateModelPartition", |i| i.activate_model_partition(clock_reference, activation_time))
    }
}

pub unsafe extern "C" fn fmi3GetIntervalDecimal(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n: usize,
    intervals: *mut Fmi3Float64,
    qualifiers: *mut i32,
) -> Status {
    unsafe {
        call(instance, "fmi3GetIntervalDecimal", |i| {
            let vrs = input_slice(vrs, n, "valueReferences")?;
            let answers = i.intervals(vrs)?;
            let intervals = output_slice(intervals, n, "intervals")?;
            let qualifiers = output_slice(qualifiers, n, "qualifiers")?;
            for ((interval, qualifier), (value, kind)) in intervals.iter_mut().zip(qualifiers.iter_mut()).zip(answers) {
                *interval = value;
                *qualifier = kind as i32;
            }
            Ok(())
        })
    }
}

pub unsafe extern "C" fn fmi3GetClock(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n: usize,
    values: *mut Fmi3Clock,
) -> Status {
    unsafe {
        call(instance, "fmi3GetClock", |i| {
            let vrs = input_slice(vrs, n, "valueReferences")?;
            let ticks = i.output_clocks(vrs)?;
            let out = output_slice(values, n, "values")?;
            out.iter_mut().zip(ticks).for_each(|(o, t)| *o = fmi3_boolean(t));
            Ok(())
        })
    }
}

pub unsafe extern "C" fn fmi3SetClock(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n: usize,
    _values: *const Fmi3Clock,
) -> Status {
    unsafe {
        call(instance, "fmi3SetClock", |i| {
            i.check_clocks(input_slice(vrs, n, "valueReferences")?)?;
            Err(CallError::error(match i.options().interface {
                Interface::ScheduledExecution => {
                    "in Scheduled Execution an input clock ticks through fmi3ActivateModelPartition, not fmi3SetClock (FMI 3.0 §5.2)"
                }
                _ => "clocks are offered in Scheduled Execution only by this FMU",
            }))
        })
    }
}

fn not_offered(i: &dyn crate::component::AnyInstance, vrs: &[u32], what: &str) -> CallResult {
    i.check_clocks(vrs)?;
    Err(CallError::error(format!("{what}; this FMU's modelDescription.xml declares none")))
}

pub unsafe extern "C" fn fmi3GetIntervalFraction(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n: usize,
    _counters: *mut u64,
    _resolutions: *mut u64,
    _qualifiers: *mut i32,
) -> Status {
    unsafe {
        call(instance, "fmi3GetIntervalFraction", |i| {
            not_offered(
                i,
                input_slice(vrs, n, "valueReferences")?,
                "no clock has a fractional interval (supportsFraction)",
            )
        })
    }
}

pub unsafe extern "C" fn fmi3SetIntervalFraction(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n: usize,
    _counters: *const u64,
    _resolutions: *const u64,
) -> Status {
    unsafe {
        call(instance, "fmi3SetIntervalFraction", |i| {
            not_offered(i, input_slice(vrs, n, "valueReferences")?, "no clock has an interval the importer sets")
        })
    }
}

pub unsafe extern "C" fn fmi3SetIntervalDecimal(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n: usize,
    _intervals: *const f64,
) -> Status {
    unsafe {
        call(instance, "fmi3SetIntervalDecimal", |i| {
            not_offered(i, input_slice(vrs, n, "valueReferences")?, "no clock has an interval the importer sets")
        })
    }
}

pub unsafe extern "C" fn fmi3GetShiftDecimal(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n: usize,
    shifts: *mut f64,
) -> Status {
    unsafe {
        call(instance, "fmi3GetShiftDecimal", |i| {
            let answers = i.shifts(input_slice(vrs, n, "valueReferences")?)?;
            output_slice(shifts, n, "shifts")?.copy_from_slice(&answers);
            Ok(())
        })
    }
}

pub unsafe extern "C" fn fmi3GetShiftFraction(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n: usize,
    _counters: *mut u64,
    _resolutions: *mut u64,
) -> Status {
    unsafe {
        call(instance, "fmi3GetShiftFraction", |i| {
            not_offered(i, input_slice(vrs, n, "valueReferences")?, "no clock has a fractional shift")
        })
    }
}

pub unsafe extern "C" fn fmi3SetShiftDecimal(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n: usize,
    _shifts: *const f64,
) -> Status {
    unsafe {
        call(instance, "fmi3SetShiftDecimal", |i| {
            not_offered(i, input_slice(vrs, n, "valueReferences")?, "no clock has a shift the importer sets")
        })
    }
}

pub unsafe extern "C" fn fmi3SetShiftFraction(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n: usize,
    _counters: *const u64,
    _resolutions: *const u64,
) -> Status {
    unsafe {
        call(instance, "fmi3SetShiftFraction", |i| {
            not_offered(i, input_slice(vrs, n, "valueReferences")?, "no clock has a shift the importer sets")
        })
    }
}

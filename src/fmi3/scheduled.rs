//! Scheduled Execution (FMI 3.0.2, chapter 5): `HelicopterControllerSE`
//! offers its sample as a time-based input clock; the importer's scheduler
//! calls `fmi3ActivateModelPartition` at each tick ([`crate::fmu::scheduled`]),
//! and may query the clock's constant interval and shift in Initialization
//! Mode. `fmi3GetClock` and `fmi3SetClock` are refused with the reason
//! (no FMU here has a clock they could act on).
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use super::exports::{call, instantiate};
use super::types::*;
use crate::c_abi::{input_slice, output_slice};
use crate::fmu::instance::{Interface, Options};
use crate::fmu::scheduled::IntervalQualifier;
use crate::fmu::Edition;

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instance_name: Fmi3String,
    instantiation_token: Fmi3String,
    _resource_path: Fmi3String,
    _visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    environment: Fmi3InstanceEnvironment,
    log_message: Option<LogMessageCallback>,
    // Never called: the one model partition is activated by the importer and
    // the FMU has no output clocks to report (clockUpdate), nor preemption
    // to lock (one partition cannot preempt itself).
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
            "fmi3InstantiateScheduledExecution",
            instance_name,
            instantiation_token,
            logging_on,
            environment,
            log_message,
            options,
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    instance: Fmi3Instance,
    clock_reference: Fmi3ValueReference,
    activation_time: Fmi3Float64,
) -> Status {
    unsafe {
        call(instance, "fmi3ActivateModelPartition", |i| i.activate_model_partition(clock_reference, activation_time))
    }
}

#[no_mangle]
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
            let intervals = output_slice(intervals, n, "intervals")?;
            let qualifiers = output_slice(qualifiers, n, "qualifiers")?;
            let mut reported = vec![IntervalQualifier::Unchanged; n];
            i.get_interval_decimal(vrs, intervals, &mut reported)?;
            for (slot, qualifier) in qualifiers.iter_mut().zip(reported) {
                *slot = qualifier as i32;
            }
            Ok(())
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetShiftDecimal(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n: usize,
    shifts: *mut Fmi3Float64,
) -> Status {
    unsafe {
        call(instance, "fmi3GetShiftDecimal", |i| {
            let vrs = input_slice(vrs, n, "valueReferences")?;
            let shifts = output_slice(shifts, n, "shifts")?;
            i.get_shift_decimal(vrs, shifts)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetClock(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n: usize,
    _values: *mut Fmi3Boolean,
) -> Status {
    unsafe {
        call(instance, "fmi3GetClock", |i| {
            let vrs = input_slice(vrs, n, "valueReferences")?;
            Err(i.refuse_clock_access("GetClock", vrs))
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetClock(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n: usize,
    _values: *const Fmi3Boolean,
) -> Status {
    unsafe {
        call(instance, "fmi3SetClock", |i| {
            let vrs = input_slice(vrs, n, "valueReferences")?;
            Err(i.refuse_clock_access("SetClock", vrs))
        })
    }
}

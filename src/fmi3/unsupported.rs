//! The FMI 3.0 functions of features these FMUs do not offer: they exist (an
//! importer may look every symbol up) and return fmi3Error with a message
//! saying why. None of the FMUs has structural parameters or output
//! derivatives (`maxOutputDerivativeOrder` is not declared); the one clock
//! (HelicopterControllerSE's sample, [`super::scheduled`]) is periodic with a
//! constant decimal interval and no shift, and declares no `supportsFraction`.
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use super::exports::call;
use super::types::*;
use crate::fmu::instance::{CallError, CallResult};

fn not_offered(what: &str) -> CallResult {
    Err(CallError::error(format!("{what}; this FMU's modelDescription.xml declares none")))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: Fmi3Instance) -> Status {
    unsafe { call(instance, "fmi3EnterConfigurationMode", |_| not_offered("there are no structural parameters")) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: Fmi3Instance) -> Status {
    unsafe { call(instance, "fmi3ExitConfigurationMode", |_| not_offered("there are no structural parameters")) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: Fmi3Instance,
    _vrs: *const Fmi3ValueReference,
    _n_vrs: usize,
    _orders: *const i32,
    _values: *mut Fmi3Float64,
    _n_values: usize,
) -> Status {
    unsafe {
        call(instance, "fmi3GetOutputDerivatives", |_| {
            not_offered("output derivatives are not provided (maxOutputDerivativeOrder is not declared)")
        })
    }
}

/// Clock functions for kinds of clock no FMU here has.
macro_rules! no_such_clocks {
    ($($name:ident($($arg:ident: $ty:ty),*) => $why:literal;)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: Fmi3Instance, $($arg: $ty),*) -> Status {
            $(let _ = $arg;)*
            unsafe { call(instance, stringify!($name), |_| not_offered($why)) }
        }
    )*};
}

no_such_clocks! {
    fmi3GetIntervalFraction(vrs: *const Fmi3ValueReference, n: usize, counters: *mut u64, resolutions: *mut u64, qualifiers: *mut i32)
        => "no clock declares supportsFraction = true (FMI 3.0.2 §2.4.4), which the fraction functions need";
    fmi3SetIntervalFraction(vrs: *const Fmi3ValueReference, n: usize, counters: *const u64, resolutions: *const u64)
        => "no clock declares supportsFraction = true (FMI 3.0.2 §2.4.4), which the fraction functions need";
    fmi3SetIntervalDecimal(vrs: *const Fmi3ValueReference, n: usize, intervals: *const f64)
        => "the sample clock's interval is constant (intervalVariability = constant): fmi3SetInterval* serves fixed and tunable clocks only (FMI 3.0.2 §2.2.8, Overview of Clock types)";
    fmi3GetShiftFraction(vrs: *const Fmi3ValueReference, n: usize, counters: *mut u64, resolutions: *mut u64)
        => "no clock declares supportsFraction = true (FMI 3.0.2 §2.4.4), which the fraction functions need";
    fmi3SetShiftDecimal(vrs: *const Fmi3ValueReference, n: usize, shifts: *const f64)
        => "the sample clock is constant, with no shift to set (FMI 3.0.2 §2.2.8, Overview of Clock types)";
    fmi3SetShiftFraction(vrs: *const Fmi3ValueReference, n: usize, counters: *const u64, resolutions: *const u64)
        => "no clock declares supportsFraction = true (FMI 3.0.2 §2.4.4), which the fraction functions need";
}

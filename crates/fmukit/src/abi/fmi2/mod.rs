//! The FMI 2.0 C ABI: the 44 `fmi2*` functions over the edition-neutral
//! core ([`crate::instance`]), and the C types of `fmi2TypesPlatform.h` /
//! `fmi2FunctionTypes.h`. The exported symbols are the model crate's
//! ([`crate::export_fmus!`]).
#![allow(non_snake_case, clippy::missing_safety_doc)]

mod functions;
pub mod logging;
pub mod types;

pub use functions::*;

use std::ffi::{c_char, c_int};
use types::*;

crate::__fmi2_functions!(__api_struct!({
    fmi2Instantiate: unsafe extern "C" fn(
        Fmi2String, c_int, Fmi2String, Fmi2String, *const CallbackFunctions, Fmi2Boolean, Fmi2Boolean
    ) -> Fmi2Component,
}));

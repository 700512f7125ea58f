//! The FMI 3.0 C ABI: every function of `fmi3Functions.h` over the
//! edition-neutral core ([`crate::instance`]), and the C types of
//! `fmi3PlatformTypes.h` / `fmi3FunctionTypes.h`. The exported symbols are
//! the model crate's ([`crate::export_fmus!`]).
//!
//! - [`functions`]: instantiation, the life cycle, FMU states, derivatives,
//!   dependencies, configuration mode;
//! - [`stepping`]: event mode, Co-Simulation (early return) and Model Exchange;
//! - [`values`]: `fmi3Get*` / `fmi3Set*` of every type, arrays included;
//! - [`clocks`]: Scheduled Execution and the clock functions.
#![allow(non_snake_case, clippy::missing_safety_doc)]

pub mod clocks;
pub mod functions;
pub mod logging;
pub mod stepping;
pub mod types;
pub mod values;

pub use clocks::*;
pub use functions::*;
pub use stepping::*;
pub use values::*;

use std::ffi::c_char;
use types::*;

crate::__fmi3_functions!(__api_struct!({
    fmi3InstantiateModelExchange: unsafe extern "C" fn(
        Fmi3String, Fmi3String, Fmi3String, Fmi3Boolean, Fmi3Boolean, Fmi3InstanceEnvironment, Option<LogMessageCallback>
    ) -> Fmi3Instance,
    fmi3InstantiateCoSimulation: unsafe extern "C" fn(
        Fmi3String, Fmi3String, Fmi3String, Fmi3Boolean, Fmi3Boolean, Fmi3Boolean, Fmi3Boolean,
        *const Fmi3ValueReference, usize, Fmi3InstanceEnvironment, Option<LogMessageCallback>, UnusedCallback
    ) -> Fmi3Instance,
    fmi3InstantiateScheduledExecution: unsafe extern "C" fn(
        Fmi3String, Fmi3String, Fmi3String, Fmi3Boolean, Fmi3Boolean, Fmi3InstanceEnvironment,
        Option<LogMessageCallback>, UnusedCallback, UnusedCallback, UnusedCallback
    ) -> Fmi3Instance,
}));

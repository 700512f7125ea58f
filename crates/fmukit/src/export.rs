//! [`export_fmus!`]: the one line in a model crate that exports its FMUs
//! through both C APIs.
//!
//! The macro writes, in the crate it is invoked in (a `cdylib`):
//! - `FMUKIT_FMUS` and `FMUKIT_REGISTRY`, the crate's registered FMUs;
//! - `pub mod fmi2` with the 44 `#[no_mangle] extern "C"` functions of FMI 2.0
//!   and `pub mod fmi3` with the 75 of FMI 3.0, each calling the function of
//!   the same name in [`crate::abi`] (with the registry for the instantiate
//!   functions), and each module's `API`: the same functions as a table, for
//!   tests and harnesses in the same process ([`crate::abi::fmi2::Api`]);
//! - `FMUKIT`, everything at once ([`Export`]);
//! - a unit test that builds and checks every FMU's description, so that an
//!   inconsistent model fails `cargo test` with a message, not an importer.
//!
//! Every function is exported whatever an FMU offers (importers look every
//! symbol up at load); what it does not offer answers fmi*Error with a message.

use crate::registry::Registry;

/// What a model crate exports: its registry and both editions' function tables.
#[derive(Clone, Copy)]
pub struct Export {
    pub registry: &'static Registry,
    pub fmi2: crate::abi::fmi2::Api,
    pub fmi3: crate::abi::fmi3::Api,
}

/// The FMI 2.0 functions but `fmi2Instantiate`, as `name(arguments) -> result;`.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_functions {
    ($callback:ident!($($prefix:tt)*)) => {
        $crate::$callback! { $($prefix)*
            fmi2GetTypesPlatform() -> *const c_char;
            fmi2GetVersion() -> *const c_char;
            fmi2SetDebugLogging(c: Fmi2Component, logging_on: Fmi2Boolean, n: usize, categories: *const Fmi2String) -> Status;
            fmi2FreeInstance(c: Fmi2Component);
            fmi2SetupExperiment(c: Fmi2Component, tolerance_defined: Fmi2Boolean, tolerance: Fmi2Real, start_time: Fmi2Real, stop_time_defined: Fmi2Boolean, stop_time: Fmi2Real) -> Status;
            fmi2EnterInitializationMode(c: Fmi2Component) -> Status;
            fmi2ExitInitializationMode(c: Fmi2Component) -> Status;
            fmi2Terminate(c: Fmi2Component) -> Status;
            fmi2Reset(c: Fmi2Component) -> Status;
            fmi2GetReal(c: Fmi2Component, vr: *const Fmi2ValueReference, nvr: usize, value: *mut Fmi2Real) -> Status;
            fmi2GetInteger(c: Fmi2Component, vr: *const Fmi2ValueReference, nvr: usize, value: *mut Fmi2Integer) -> Status;
            fmi2GetBoolean(c: Fmi2Component, vr: *const Fmi2ValueReference, nvr: usize, value: *mut Fmi2Boolean) -> Status;
            fmi2GetString(c: Fmi2Component, vr: *const Fmi2ValueReference, nvr: usize, value: *mut Fmi2String) -> Status;
            fmi2SetReal(c: Fmi2Component, vr: *const Fmi2ValueReference, nvr: usize, value: *const Fmi2Real) -> Status;
            fmi2SetInteger(c: Fmi2Component, vr: *const Fmi2ValueReference, nvr: usize, value: *const Fmi2Integer) -> Status;
            fmi2SetBoolean(c: Fmi2Component, vr: *const Fmi2ValueReference, nvr: usize, value: *const Fmi2Boolean) -> Status;
            fmi2SetString(c: Fmi2Component, vr: *const Fmi2ValueReference, nvr: usize, value: *const Fmi2String) -> Status;
            fmi2GetFMUstate(c: Fmi2Component, fmu_state: *mut Fmi2FmuState) -> Status;
            fmi2SetFMUstate(c: Fmi2Component, fmu_state: Fmi2FmuState) -> Status;
            fmi2FreeFMUstate(c: Fmi2Component, fmu_state: *mut Fmi2FmuState) -> Status;
            fmi2SerializedFMUstateSize(c: Fmi2Component, fmu_state: Fmi2FmuState, size: *mut usize) -> Status;
            fmi2SerializeFMUstate(c: Fmi2Component, fmu_state: Fmi2FmuState, bytes: *mut Fmi2Byte, size: usize) -> Status;
            fmi2DeSerializeFMUstate(c: Fmi2Component, bytes: *const Fmi2Byte, size: usize, fmu_state: *mut Fmi2FmuState) -> Status;
            fmi2GetDirectionalDerivative(c: Fmi2Component, unknown_refs: *const Fmi2ValueReference, n_unknown: usize, known_refs: *const Fmi2ValueReference, n_known: usize, dv_known: *const Fmi2Real, dv_unknown: *mut Fmi2Real) -> Status;
            fmi2SetRealInputDerivatives(c: Fmi2Component, vr: *const Fmi2ValueReference, nvr: usize, order: *const Fmi2Integer, value: *const Fmi2Real) -> Status;
            fmi2GetRealOutputDerivatives(c: Fmi2Component, vr: *const Fmi2ValueReference, nvr: usize, order: *const Fmi2Integer, value: *mut Fmi2Real) -> Status;
            fmi2DoStep(c: Fmi2Component, current_communication_point: Fmi2Real, communication_step_size: Fmi2Real, no_set_fmu_state_prior_to_current_point: Fmi2Boolean) -> Status;
            fmi2CancelStep(c: Fmi2Component) -> Status;
            fmi2GetStatus(c: Fmi2Component, kind: c_int, value: *mut Status) -> Status;
            fmi2GetRealStatus(c: Fmi2Component, kind: c_int, value: *mut Fmi2Real) -> Status;
            fmi2GetIntegerStatus(c: Fmi2Component, kind: c_int, value: *mut Fmi2Integer) -> Status;
            fmi2GetBooleanStatus(c: Fmi2Component, kind: c_int, value: *mut Fmi2Boolean) -> Status;
            fmi2GetStringStatus(c: Fmi2Component, kind: c_int, value: *mut Fmi2String) -> Status;
            fmi2EnterEventMode(c: Fmi2Component) -> Status;
            fmi2NewDiscreteStates(c: Fmi2Component, event_info: *mut EventInfo) -> Status;
            fmi2EnterContinuousTimeMode(c: Fmi2Component) -> Status;
            fmi2CompletedIntegratorStep(c: Fmi2Component, no_set_fmu_state_prior_to_current_point: Fmi2Boolean, enter_event_mode: *mut Fmi2Boolean, terminate_simulation: *mut Fmi2Boolean) -> Status;
            fmi2SetTime(c: Fmi2Component, time: Fmi2Real) -> Status;
            fmi2SetContinuousStates(c: Fmi2Component, x: *const Fmi2Real, nx: usize) -> Status;
            fmi2GetDerivatives(c: Fmi2Component, derivatives: *mut Fmi2Real, nx: usize) -> Status;
            fmi2GetEventIndicators(c: Fmi2Component, indicators: *mut Fmi2Real, ni: usize) -> Status;
            fmi2GetContinuousStates(c: Fmi2Component, x: *mut Fmi2Real, nx: usize) -> Status;
            fmi2GetNominalsOfContinuousStates(c: Fmi2Component, x_nominal: *mut Fmi2Real, nx: usize) -> Status;
        }
    };
}

/// The FMI 3.0 functions but the three `fmi3Instantiate*`, as `name(arguments) -> result;`.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_functions {
    ($callback:ident!($($prefix:tt)*)) => {
        $crate::$callback! { $($prefix)*
            fmi3GetVersion() -> *const c_char;
            fmi3SetDebugLogging(instance: Fmi3Instance, logging_on: Fmi3Boolean, n_categories: usize, categories: *const Fmi3String) -> Status;
            fmi3FreeInstance(instance: Fmi3Instance);
            fmi3EnterInitializationMode(instance: Fmi3Instance, tolerance_defined: Fmi3Boolean, tolerance: Fmi3Float64, start_time: Fmi3Float64, stop_time_defined: Fmi3Boolean, stop_time: Fmi3Float64) -> Status;
            fmi3ExitInitializationMode(instance: Fmi3Instance) -> Status;
            fmi3EnterEventMode(instance: Fmi3Instance) -> Status;
            fmi3Terminate(instance: Fmi3Instance) -> Status;
            fmi3Reset(instance: Fmi3Instance) -> Status;
            fmi3GetFMUState(instance: Fmi3Instance, state: *mut Fmi3FmuState) -> Status;
            fmi3SetFMUState(instance: Fmi3Instance, state: Fmi3FmuState) -> Status;
            fmi3FreeFMUState(instance: Fmi3Instance, state: *mut Fmi3FmuState) -> Status;
            fmi3SerializedFMUStateSize(instance: Fmi3Instance, state: Fmi3FmuState, size: *mut usize) -> Status;
            fmi3SerializeFMUState(instance: Fmi3Instance, state: Fmi3FmuState, bytes: *mut Fmi3Byte, size: usize) -> Status;
            fmi3DeserializeFMUState(instance: Fmi3Instance, bytes: *const Fmi3Byte, size: usize, state: *mut Fmi3FmuState) -> Status;
            fmi3GetDirectionalDerivative(instance: Fmi3Instance, unknowns: *const Fmi3ValueReference, n_unknowns: usize, knowns: *const Fmi3ValueReference, n_knowns: usize, seed: *const Fmi3Float64, n_seed: usize, sensitivity: *mut Fmi3Float64, n_sensitivity: usize) -> Status;
            fmi3GetAdjointDerivative(instance: Fmi3Instance, unknowns: *const Fmi3ValueReference, n_unknowns: usize, knowns: *const Fmi3ValueReference, n_knowns: usize, seed: *const Fmi3Float64, n_seed: usize, sensitivity: *mut Fmi3Float64, n_sensitivity: usize) -> Status;
            fmi3GetNumberOfVariableDependencies(instance: Fmi3Instance, vr: Fmi3ValueReference, n_dependencies: *mut usize) -> Status;
            fmi3GetVariableDependencies(instance: Fmi3Instance, dependent: Fmi3ValueReference, element_indices_of_dependent: *mut usize, independents: *mut Fmi3ValueReference, element_indices_of_independents: *mut usize, dependency_kinds: *mut i32, n_dependencies: usize) -> Status;
            fmi3EnterConfigurationMode(instance: Fmi3Instance) -> Status;
            fmi3ExitConfigurationMode(instance: Fmi3Instance) -> Status;
            fmi3GetOutputDerivatives(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, orders: *const i32, values: *mut Fmi3Float64, n_values: usize) -> Status;
            fmi3UpdateDiscreteStates(instance: Fmi3Instance, discrete_states_need_update: *mut Fmi3Boolean, terminate_simulation: *mut Fmi3Boolean, nominals_changed: *mut Fmi3Boolean, values_changed: *mut Fmi3Boolean, next_event_time_defined: *mut Fmi3Boolean, next_event_time: *mut Fmi3Float64) -> Status;
            fmi3EvaluateDiscreteStates(instance: Fmi3Instance) -> Status;
            fmi3EnterStepMode(instance: Fmi3Instance) -> Status;
            fmi3DoStep(instance: Fmi3Instance, current_communication_point: Fmi3Float64, communication_step_size: Fmi3Float64, no_set_fmu_state_prior_to_current_point: Fmi3Boolean, event_handling_needed: *mut Fmi3Boolean, terminate_simulation: *mut Fmi3Boolean, early_return: *mut Fmi3Boolean, last_successful_time: *mut Fmi3Float64) -> Status;
            fmi3EnterContinuousTimeMode(instance: Fmi3Instance) -> Status;
            fmi3CompletedIntegratorStep(instance: Fmi3Instance, no_set_fmu_state_prior_to_current_point: Fmi3Boolean, enter_event_mode: *mut Fmi3Boolean, terminate_simulation: *mut Fmi3Boolean) -> Status;
            fmi3SetTime(instance: Fmi3Instance, time: Fmi3Float64) -> Status;
            fmi3SetContinuousStates(instance: Fmi3Instance, x: *const Fmi3Float64, nx: usize) -> Status;
            fmi3GetContinuousStateDerivatives(instance: Fmi3Instance, derivatives: *mut Fmi3Float64, nx: usize) -> Status;
            fmi3GetEventIndicators(instance: Fmi3Instance, indicators: *mut Fmi3Float64, n: usize) -> Status;
            fmi3GetContinuousStates(instance: Fmi3Instance, x: *mut Fmi3Float64, nx: usize) -> Status;
            fmi3GetNominalsOfContinuousStates(instance: Fmi3Instance, nominals: *mut Fmi3Float64, nx: usize) -> Status;
            fmi3GetNumberOfContinuousStates(instance: Fmi3Instance, n: *mut usize) -> Status;
            fmi3GetNumberOfEventIndicators(instance: Fmi3Instance, n: *mut usize) -> Status;
            fmi3GetBoolean(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *mut Fmi3Boolean, n_values: usize) -> Status;
            fmi3SetBoolean(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *const Fmi3Boolean, n_values: usize) -> Status;
            fmi3GetString(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *mut Fmi3String, n_values: usize) -> Status;
            fmi3SetString(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *const Fmi3String, n_values: usize) -> Status;
            fmi3GetBinary(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, value_sizes: *mut usize, values: *mut *const Fmi3Byte, n_values: usize) -> Status;
            fmi3SetBinary(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, value_sizes: *const usize, values: *const *const Fmi3Byte, n_values: usize) -> Status;
            fmi3ActivateModelPartition(instance: Fmi3Instance, clock_reference: Fmi3ValueReference, activation_time: Fmi3Float64) -> Status;
            fmi3GetIntervalDecimal(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n: usize, intervals: *mut Fmi3Float64, qualifiers: *mut i32) -> Status;
            fmi3GetClock(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n: usize, values: *mut Fmi3Clock) -> Status;
            fmi3SetClock(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n: usize, values: *const Fmi3Clock) -> Status;
            fmi3GetIntervalFraction(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n: usize, counters: *mut u64, resolutions: *mut u64, qualifiers: *mut i32) -> Status;
            fmi3SetIntervalFraction(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n: usize, counters: *const u64, resolutions: *const u64) -> Status;
            fmi3SetIntervalDecimal(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n: usize, intervals: *const f64) -> Status;
            fmi3GetShiftDecimal(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n: usize, shifts: *mut f64) -> Status;
            fmi3GetShiftFraction(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n: usize, counters: *mut u64, resolutions: *mut u64) -> Status;
            fmi3SetShiftDecimal(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n: usize, shifts: *const f64) -> Status;
            fmi3SetShiftFraction(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n: usize, counters: *const u64, resolutions: *const u64) -> Status;
            fmi3GetFloat64(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *mut Fmi3Float64, n_values: usize) -> Status;
            fmi3SetFloat64(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *const Fmi3Float64, n_values: usize) -> Status;
            fmi3GetFloat32(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *mut Fmi3Float32, n_values: usize) -> Status;
            fmi3SetFloat32(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *const Fmi3Float32, n_values: usize) -> Status;
            fmi3GetInt8(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *mut Fmi3Int8, n_values: usize) -> Status;
            fmi3SetInt8(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *const Fmi3Int8, n_values: usize) -> Status;
            fmi3GetUInt8(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *mut Fmi3UInt8, n_values: usize) -> Status;
            fmi3SetUInt8(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *const Fmi3UInt8, n_values: usize) -> Status;
            fmi3GetInt16(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *mut Fmi3Int16, n_values: usize) -> Status;
            fmi3SetInt16(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *const Fmi3Int16, n_values: usize) -> Status;
            fmi3GetUInt16(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *mut Fmi3UInt16, n_values: usize) -> Status;
            fmi3SetUInt16(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *const Fmi3UInt16, n_values: usize) -> Status;
            fmi3GetInt32(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *mut Fmi3Int32, n_values: usize) -> Status;
            fmi3SetInt32(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *const Fmi3Int32, n_values: usize) -> Status;
            fmi3GetUInt32(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *mut Fmi3UInt32, n_values: usize) -> Status;
            fmi3SetUInt32(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *const Fmi3UInt32, n_values: usize) -> Status;
            fmi3GetInt64(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *mut Fmi3Int64, n_values: usize) -> Status;
            fmi3SetInt64(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *const Fmi3Int64, n_values: usize) -> Status;
            fmi3GetUInt64(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *mut Fmi3UInt64, n_values: usize) -> Status;
            fmi3SetUInt64(instance: Fmi3Instance, vrs: *const Fmi3ValueReference, n_vrs: usize, values: *const Fmi3UInt64, n_values: usize) -> Status;
        }
    };
}

/// `#[no_mangle]` wrappers of `$module`'s functions.
#[doc(hidden)]
#[macro_export]
macro_rules! __wrappers {
    ($module:ident; $($name:ident($($arg:ident: $ty:ty),*) $(-> $ret:ty)?;)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $name($($arg: $ty),*) $(-> $ret)? {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe { $crate::abi::$module::$name($($arg),*) }
            }
        )*
    };
}

/// The `Api` table type of `$module`'s functions (with its instantiate functions).
#[doc(hidden)]
#[macro_export]
macro_rules! __api_struct {
    ({$($extra:ident: $extra_ty:ty,)*} $($name:ident($($arg:ident: $ty:ty),*) $(-> $ret:ty)?;)*) => {
        /// Every function of this edition's C API as a function pointer: the
        /// `#[no_mangle]` exports of a model crate ([`crate::export_fmus!`]'s
        /// `API`), or a library loaded at run time.
        #[derive(Clone, Copy)]
        #[allow(non_snake_case)]
        pub struct Api {
            $(pub $extra: $extra_ty,)*
            $(pub $name: unsafe extern "C" fn($($ty),*) $(-> $ret)?,)*
        }
    };
}

/// The `Api` value of the wrappers in scope.
#[doc(hidden)]
#[macro_export]
macro_rules! __api_value {
    ({$($extra:ident),*} $($name:ident($($arg:ident: $ty:ty),*) $(-> $ret:ty)?;)*) => {
        Api { $($extra,)* $($name,)* }
    };
}

/// Counts its arguments.
#[doc(hidden)]
#[macro_export]
macro_rules! __count {
    () => { 0usize };
    ($head:expr $(, $tail:expr)*) => { 1usize + $crate::__count!($($tail),*) };
}

/// Exports the FMUs of this crate through the FMI 2.0 and FMI 3.0 C APIs:
/// one line in the model crate's `lib.rs` (a `cdylib`), each FMU a
/// [`fmu`](crate::fmu) registration.
///
/// ```ignore
/// fmukit::export_fmus!(fmukit::fmu::<Dahlquist>().model_exchange().co_simulation_by_solver(0.1).build());
/// ```
#[macro_export]
macro_rules! export_fmus {
    ($($fmu:expr),+ $(,)?) => {
        /// The FMUs this library exports, in packaging order.
        pub static FMUKIT_FMUS: [$crate::Fmu; $crate::__count!($($fmu),+)] = [$($fmu),+];
        /// Their registry: the instantiate functions pick an FMU from it by its identity.
        pub static FMUKIT_REGISTRY: $crate::Registry = $crate::Registry::new(&FMUKIT_FMUS);
        /// This library's FMUs and both editions' function tables.
        pub static FMUKIT: $crate::Export =
            $crate::Export { registry: &FMUKIT_REGISTRY, fmi2: fmi2::API, fmi3: fmi3::API };

        /// The 44 functions of the FMI 2.0 C API, exported (`#[no_mangle]`).
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub mod fmi2 {
            pub use $crate::abi::fmi2::types::*;
            pub use $crate::abi::fmi2::Api;
            #[allow(unused_imports)]
            use ::std::ffi::{c_char, c_int, c_uint, c_void};

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                instance_name: Fmi2String,
                fmu_type: c_int,
                fmu_guid: Fmi2String,
                fmu_resource_location: Fmi2String,
                functions: *const CallbackFunctions,
                visible: Fmi2Boolean,
                logging_on: Fmi2Boolean,
            ) -> Fmi2Component {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe {
                    $crate::abi::fmi2::fmi2Instantiate(
                        &super::FMUKIT_REGISTRY,
                        instance_name,
                        fmu_type,
                        fmu_guid,
                        fmu_resource_location,
                        functions,
                        visible,
                        logging_on,
                    )
                }
            }

            $crate::__fmi2_functions!(__wrappers!(fmi2;));

            /// These functions as a table.
            pub const API: Api = $crate::__fmi2_functions!(__api_value!({fmi2Instantiate}));
        }

        /// The 75 functions of the FMI 3.0 C API, exported (`#[no_mangle]`).
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub mod fmi3 {
            pub use $crate::abi::fmi3::types::*;
            pub use $crate::abi::fmi3::Api;
            #[allow(unused_imports)]
            use ::std::ffi::{c_char, c_void};

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                instance_name: Fmi3String,
                instantiation_token: Fmi3String,
                resource_path: Fmi3String,
                visible: Fmi3Boolean,
                logging_on: Fmi3Boolean,
                environment: Fmi3InstanceEnvironment,
                log_message: Option<LogMessageCallback>,
            ) -> Fmi3Instance {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe {
                    $crate::abi::fmi3::fmi3InstantiateModelExchange(
                        &super::FMUKIT_REGISTRY,
                        instance_name,
                        instantiation_token,
                        resource_path,
                        visible,
                        logging_on,
                        environment,
                        log_message,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                instance_name: Fmi3String,
                instantiation_token: Fmi3String,
                resource_path: Fmi3String,
                visible: Fmi3Boolean,
                logging_on: Fmi3Boolean,
                event_mode_used: Fmi3Boolean,
                early_return_allowed: Fmi3Boolean,
                required_intermediate_variables: *const Fmi3ValueReference,
                n_required_intermediate_variables: usize,
                environment: Fmi3InstanceEnvironment,
                log_message: Option<LogMessageCallback>,
                intermediate_update: UnusedCallback,
            ) -> Fmi3Instance {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe {
                    $crate::abi::fmi3::fmi3InstantiateCoSimulation(
                        &super::FMUKIT_REGISTRY,
                        instance_name,
                        instantiation_token,
                        resource_path,
                        visible,
                        logging_on,
                        event_mode_used,
                        early_return_allowed,
                        required_intermediate_variables,
                        n_required_intermediate_variables,
                        environment,
                        log_message,
                        intermediate_update,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                instance_name: Fmi3String,
                instantiation_token: Fmi3String,
                resource_path: Fmi3String,
                visible: Fmi3Boolean,
                logging_on: Fmi3Boolean,
                environment: Fmi3InstanceEnvironment,
                log_message: Option<LogMessageCallback>,
                clock_update: UnusedCallback,
                lock_preemption: UnusedCallback,
                unlock_preemption: UnusedCallback,
            ) -> Fmi3Instance {
                // SAFETY: the importer's arguments, passed on unchanged.
                unsafe {
                    $crate::abi::fmi3::fmi3InstantiateScheduledExecution(
                        &super::FMUKIT_REGISTRY,
                        instance_name,
                        instantiation_token,
                        resource_path,
                        visible,
                        logging_on,
                        environment,
                        log_message,
                        clock_update,
                        lock_preemption,
                        unlock_preemption,
                    )
                }
            }

            $crate::__fmi3_functions!(__wrappers!(fmi3;));

            /// These functions as a table.
            pub const API: Api = $crate::__fmi3_functions!(__api_value!({
                fmi3InstantiateModelExchange, fmi3InstantiateCoSimulation, fmi3InstantiateScheduledExecution
            }));
        }

        #[cfg(test)]
        mod fmukit_registration {
            /// Every FMU's description builds and passes fmukit's checks
            /// (written by `fmukit::export_fmus!`).
            #[test]
            fn every_fmu_is_consistent() {
                if let Err(message) = super::FMUKIT_REGISTRY.check() {
                    panic!("{message}");
                }
            }
        }
    };
}

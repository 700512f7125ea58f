//! The functions of the FMI 3.0 C API (`fmi3Functions.h`) for instantiation,
//! the life cycle, FMU states, derivatives and dependencies, once for every
//! model: the instantiation token picks the model from the product's
//! [`Registry`], and every later call goes through [`AnyInstance`]. Stepping
//! is in [`super::stepping`], the typed get/set functions in
//! [`super::values`], clocks and Scheduled Execution in [`super::clocks`].
//!
//! Each entry point catches panics, checks every pointer and hands safe
//! slices to the instance, which checks the state machine; failures return
//! fmi3Error with a message through the logger.
// The C signatures are the standard's, however many arguments they take.
#![allow(clippy::too_many_arguments)]
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use super::logging::Fmi3Sink;
use super::types::*;
use crate::abi::c_abi::{free_handle, input_slice, into_handle, out, output_slice, resource_folder, text};
use crate::component::AnyInstance;
use crate::instance::{allowed, CallError, CallResult, Interface, Options};
use crate::logging::{LogSink, Logger};
use crate::registry::Registry;
use crate::Edition;
use std::ffi::c_char;
use std::panic::catch_unwind;
use std::ptr;

/// Runs `body` on the FMI 3.0 instance behind `instance` ([`crate::abi::c_abi::call`]).
#[inline(always)]
pub(super) unsafe fn call(
    instance: Fmi3Instance,
    function: &str,
    body: impl FnOnce(&mut dyn AnyInstance) -> CallResult,
) -> Status {
    // SAFETY: as `crate::abi::c_abi::call` requires: the importer's pointer.
    unsafe { crate::abi::c_abi::call(instance, Edition::Fmi3, function, body) }
}

// ---------------------------------------------------------------- common

pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: Fmi3Instance,
    logging_on: Fmi3Boolean,
    n_categories: usize,
    categories: *const Fmi3String,
) -> Status {
    unsafe {
        call(instance, "fmi3SetDebugLogging", |i| {
            i.require("SetDebugLogging", allowed::ANY)?;
            let pointers = input_slice(categories, n_categories, "categories")?;
            let names = pointers.iter().map(|&p| text(p, "a category name")).collect::<CallResult<Vec<_>>>()?;
            i.logger_mut().set_categories(boolean(logging_on), &names).map_err(CallError::error)
        })
    }
}

/// What every `fmi3Instantiate*` function does: checks the name and the
/// token, picks the model, and makes the instance (NULL on refusal, with the
/// reason logged when there is a logger; FMI 3.0 allows `logMessage` = NULL).
#[allow(clippy::too_many_arguments)]
pub(super) unsafe fn instantiate(
    registry: &Registry,
    function: &str,
    instance_name: Fmi3String,
    token: Fmi3String,
    resource_path: Fmi3String,
    logging_on: Fmi3Boolean,
    environment: Fmi3InstanceEnvironment,
    log_message: Option<LogMessageCallback>,
    options: Options,
) -> Fmi3Instance {
    let result = catch_unwind(|| {
        // SAFETY: a NULL name is refused below; otherwise NUL-terminated.
        let name = unsafe { text(instance_name, "instanceName") };
        let sink = log_message.map(|callback| Box::new(Fmi3Sink { callback, environment }) as Box<dyn LogSink>);
        let mut logger = Logger::new(sink, name.as_deref().unwrap_or(function), boolean(logging_on));
        if !boolean(logging_on) {
            // FMI 3.0.2 §2.3.1: "If loggingOn = fmi3False, then any logging is disabled and
            // the logMessage callback function must not be called by the FMU" (errors too,
            // until fmi3SetDebugLogging turns categories on).
            let _ = logger.set_categories(false, &[]);
        }
        let refuse = |message: String| {
            logger.log(Status::Error, || format!("{function}: {message}"));
            ptr::null_mut()
        };
        match name {
            Err(e) => return refuse(e.message),
            Ok(n) if n.trim().is_empty() => {
                return refuse(format!(
                    "instanceName \"{n}\" is blank: it must have at least one character that is not white space"
                ))
            }
            Ok(_) => {}
        }
        // SAFETY: as for the name.
        let token = match unsafe { text(token, "instantiationToken") } {
            Ok(token) => token,
            Err(e) => return refuse(e.message),
        };
        let Some(fmu) = registry.find(Edition::Fmi3, token) else {
            return refuse(format!(
                "instantiationToken {token} is none of this library's FMI 3.0 FMUs ({}): the modelDescription.xml belongs to another build or edition",
                registry.identities(Edition::Fmi3)
            ));
        };
        let description = match fmu.description() {
            Ok(d) => d,
            Err(e) => return refuse(e),
        };
        let interfaces = description.interfaces();
        let (offered, element) = match options.interface {
            Interface::ModelExchange => (interfaces.model_exchange, "ModelExchange"),
            Interface::CoSimulation => (interfaces.co_simulation.is_some(), "CoSimulation"),
            Interface::ScheduledExecution => (interfaces.scheduled_execution, "ScheduledExecution"),
        };
        if !offered {
            return refuse(format!(
                "{} offers no {} (its modelDescription.xml has no <{element}>)",
                description.model_identifier(),
                options.interface.name()
            ));
        }
        // SAFETY: NULL is legal (no resources); otherwise NUL-terminated.
        let resources = if resource_path.is_null() {
            None
        } else {
            unsafe { text(resource_path, "resourcePath") }.ok().and_then(|p| resource_folder(p, false))
        };
        let name = name.unwrap_or_default();
        match fmu.instantiate(logger, options, resources, name) {
            Ok(instance) => {
                instance.logger().log(Status::Ok, || {
                    format!(
                        "instantiated {} {} for {} (eventModeUsed = {}, earlyReturnAllowed = {})",
                        description.model_identifier(),
                        description.instantiation_token(),
                        options.interface.name(),
                        options.event_mode_used,
                        options.early_return_allowed
                    )
                });
                into_handle(instance)
            }
            Err((logger, e)) => {
                logger.log(Status::Error, || format!("{function}: {}", e.message));
                ptr::null_mut()
            }
        }
    });
    result.unwrap_or(ptr::null_mut())
}

/// `fmi3InstantiateModelExchange` for the FMUs of `registry`.
pub unsafe fn fmi3InstantiateModelExchange(
    registry: &Registry,
    instance_name: Fmi3String,
    instantiation_token: Fmi3String,
    resource_path: Fmi3String,
    _visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    environment: Fmi3InstanceEnvironment,
    log_message: Option<LogMessageCallback>,
) -> Fmi3Instance {
    let options = Options {
        interface: Interface::ModelExchange,
        edition: Edition::Fmi3,
        event_mode_used: false,
        early_return_allowed: false,
    };
    unsafe {
        instantiate(
            registry,
            "fmi3InstantiateModelExchange",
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

/// `fmi3InstantiateCoSimulation` for the FMUs of `registry`.
pub unsafe fn fmi3InstantiateCoSimulation(
    registry: &Registry,
    instance_name: Fmi3String,
    instantiation_token: Fmi3String,
    resource_path: Fmi3String,
    _visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    event_mode_used: Fmi3Boolean,
    early_return_allowed: Fmi3Boolean,
    _required_intermediate_variables: *const Fmi3ValueReference,
    n_required_intermediate_variables: usize,
    environment: Fmi3InstanceEnvironment,
    log_message: Option<LogMessageCallback>,
    _intermediate_update: UnusedCallback,
) -> Fmi3Instance {
    let function = "fmi3InstantiateCoSimulation";
    if n_required_intermediate_variables > 0 {
        // providesIntermediateUpdate = false: no variable is ever updated
        // during a step, so a request for some cannot be honoured.
        if let Some(callback) = log_message {
            let logger = Logger::new(Some(Box::new(Fmi3Sink { callback, environment })), function, true);
            logger.log(Status::Error, || {
                format!(
                    "{function}: {n_required_intermediate_variables} requiredIntermediateVariables were asked for, but this FMU provides no intermediate update (providesIntermediateUpdate = false)"
                )
            });
        }
        return ptr::null_mut();
    }
    let options = Options {
        interface: Interface::CoSimulation,
        edition: Edition::Fmi3,
        event_mode_used: boolean(event_mode_used),
        early_return_allowed: boolean(early_return_allowed),
    };
    unsafe {
        instantiate(
            registry,
            function,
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

pub unsafe extern "C" fn fmi3FreeInstance(instance: Fmi3Instance) {
    // SAFETY: `instance` is what fmi3Instantiate* returned (or anything: left alone).
    unsafe { free_handle(instance, Edition::Fmi3) }
}

pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: Fmi3Instance,
    _tolerance_defined: Fmi3Boolean,
    _tolerance: Fmi3Float64,
    start_time: Fmi3Float64,
    stop_time_defined: Fmi3Boolean,
    stop_time: Fmi3Float64,
) -> Status {
    unsafe {
        call(instance, "fmi3EnterInitializationMode", |i| {
            // FMI 3.0 merges fmi2SetupExperiment into this call; both need the
            // instantiated state, so a refused setup leaves it unchanged.
            i.require("EnterInitializationMode", allowed::ENTER_INITIALIZATION)?;
            i.setup_experiment(start_time, boolean(stop_time_defined).then_some(stop_time))?;
            i.enter_initialization_mode()
        })
    }
}

pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: Fmi3Instance) -> Status {
    unsafe { call(instance, "fmi3ExitInitializationMode", |i| i.exit_initialization_mode()) }
}

pub unsafe extern "C" fn fmi3EnterEventMode(instance: Fmi3Instance) -> Status {
    unsafe { call(instance, "fmi3EnterEventMode", |i| i.enter_event_mode()) }
}

pub unsafe extern "C" fn fmi3Terminate(instance: Fmi3Instance) -> Status {
    unsafe { call(instance, "fmi3Terminate", |i| i.terminate()) }
}

pub unsafe extern "C" fn fmi3Reset(instance: Fmi3Instance) -> Status {
    unsafe { call(instance, "fmi3Reset", |i| i.reset()) }
}

// ---------------------------------------------------------------- FMU state

pub unsafe extern "C" fn fmi3GetFMUState(instance: Fmi3Instance, state: *mut Fmi3FmuState) -> Status {
    unsafe { call(instance, "fmi3GetFMUState", |i| i.get_fmu_state(out(state, "FMUState")?)) }
}

pub unsafe extern "C" fn fmi3SetFMUState(instance: Fmi3Instance, state: Fmi3FmuState) -> Status {
    unsafe { call(instance, "fmi3SetFMUState", |i| i.set_fmu_state(state)) }
}

pub unsafe extern "C" fn fmi3FreeFMUState(instance: Fmi3Instance, state: *mut Fmi3FmuState) -> Status {
    unsafe { call(instance, "fmi3FreeFMUState", |i| i.free_fmu_state(out(state, "FMUState")?)) }
}

pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: Fmi3Instance,
    state: Fmi3FmuState,
    size: *mut usize,
) -> Status {
    unsafe {
        call(instance, "fmi3SerializedFMUStateSize", |i| {
            let size = out(size, "size")?;
            *size = i.serialize_fmu_state(state)?.len();
            Ok(())
        })
    }
}

pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: Fmi3Instance,
    state: Fmi3FmuState,
    bytes: *mut Fmi3Byte,
    size: usize,
) -> Status {
    unsafe {
        call(instance, "fmi3SerializeFMUState", |i| {
            let blob = i.serialize_fmu_state(state)?;
            if size < blob.len() {
                return Err(CallError::error(format!(
                    "size = {size} is too small: the state needs {} bytes",
                    blob.len()
                )));
            }
            output_slice(bytes, blob.len(), "serializedState")?.copy_from_slice(&blob);
            Ok(())
        })
    }
}

pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: Fmi3Instance,
    bytes: *const Fmi3Byte,
    size: usize,
    state: *mut Fmi3FmuState,
) -> Status {
    unsafe {
        call(instance, "fmi3DeserializeFMUState", |i| {
            let slot = out(state, "FMUState")?;
            i.deserialize_fmu_state(input_slice(bytes, size, "serializedState")?, slot)
        })
    }
}

// ---------------------------------------------------------------- derivatives

pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: Fmi3Instance,
    unknowns: *const Fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const Fmi3ValueReference,
    n_knowns: usize,
    seed: *const Fmi3Float64,
    n_seed: usize,
    sensitivity: *mut Fmi3Float64,
    n_sensitivity: usize,
) -> Status {
    unsafe {
        call(instance, "fmi3GetDirectionalDerivative", |i| {
            let unknowns = input_slice(unknowns, n_unknowns, "unknowns")?;
            let knowns = input_slice(knowns, n_knowns, "knowns")?;
            let seed = input_slice(seed, n_seed, "seed")?;
            let sensitivity = output_slice(sensitivity, n_sensitivity, "sensitivity")?;
            i.directional_derivative(unknowns, knowns, seed, sensitivity)
        })
    }
}

pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: Fmi3Instance,
    unknowns: *const Fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const Fmi3ValueReference,
    n_knowns: usize,
    seed: *const Fmi3Float64,
    n_seed: usize,
    sensitivity: *mut Fmi3Float64,
    n_sensitivity: usize,
) -> Status {
    unsafe {
        call(instance, "fmi3GetAdjointDerivative", |i| {
            let unknowns = input_slice(unknowns, n_unknowns, "unknowns")?;
            let knowns = input_slice(knowns, n_knowns, "knowns")?;
            let seed = input_slice(seed, n_seed, "seed")?;
            let sensitivity = output_slice(sensitivity, n_sensitivity, "sensitivity")?;
            i.adjoint_derivative(unknowns, knowns, seed, sensitivity)
        })
    }
}

// ---------------------------------------------------------------- dependencies

pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: Fmi3Instance,
    vr: Fmi3ValueReference,
    n_dependencies: *mut usize,
) -> Status {
    unsafe {
        call(instance, "fmi3GetNumberOfVariableDependencies", |i| {
            let n = out(n_dependencies, "nDependencies")?;
            *n = i.dependencies(vr)?.len();
            Ok(())
        })
    }
}

pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: Fmi3Instance,
    dependent: Fmi3ValueReference,
    element_indices_of_dependent: *mut usize,
    independents: *mut Fmi3ValueReference,
    element_indices_of_independents: *mut usize,
    dependency_kinds: *mut i32,
    n_dependencies: usize,
) -> Status {
    unsafe {
        call(instance, "fmi3GetVariableDependencies", |i| {
            let list = i.dependencies(dependent)?;
            if n_dependencies != list.len() {
                return Err(CallError::error(format!(
                    "nDependencies = {n_dependencies}, but the dependencies have {} elements",
                    list.len()
                )));
            }
            let dependent_elements =
                output_slice(element_indices_of_dependent, n_dependencies, "elementIndicesOfDependent")?;
            let independent_vrs = output_slice(independents, n_dependencies, "independents")?;
            let independent_elements =
                output_slice(element_indices_of_independents, n_dependencies, "elementIndicesOfIndependents")?;
            let kinds = output_slice(dependency_kinds, n_dependencies, "dependencyKinds")?;
            for (k, (of_dependent, independent, of_independent)) in list.into_iter().enumerate() {
                dependent_elements[k] = of_dependent;
                independent_vrs[k] = independent;
                independent_elements[k] = of_independent;
                // "dependent" is the kind every importer must accept.
                kinds[k] = FMI3_DEPENDENT;
            }
            Ok(())
        })
    }
}

// ---------------------------------------------------------------- configuration mode

pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: Fmi3Instance) -> Status {
    unsafe { call(instance, "fmi3EnterConfigurationMode", |i| i.enter_configuration_mode()) }
}

pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: Fmi3Instance) -> Status {
    unsafe { call(instance, "fmi3ExitConfigurationMode", |i| i.exit_configuration_mode()) }
}

pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: Fmi3Instance,
    _vrs: *const Fmi3ValueReference,
    _n_vrs: usize,
    _orders: *const i32,
    _values: *mut Fmi3Float64,
    _n_values: usize,
) -> Status {
    unsafe {
        call(instance, "fmi3GetOutputDerivatives", |i| {
            i.require_interface("GetOutputDerivatives", Interface::CoSimulation)?;
            i.require("GetOutputDerivatives", allowed::OUTPUT_DERIVATIVES)?;
            Err(CallError::error(
                "output derivatives are not provided (maxOutputDerivativeOrder is not declared); this FMU's modelDescription.xml declares none",
            ))
        })
    }
}

//! What a model implements to become an FMU: the Rust counterpart of a
//! Reference FMU's `model.c`. The C ABIs of both editions, the state
//! machines, the FMU-state store and the logging (the rest of `fmu/`,
//! `fmi2/`, `fmi3/`) are written once over it; a model knows no edition.
//!
//! A model never sees a pointer, a phase or a status: it gets checked,
//! typed values and answers with `Result<_, String>` (the message the
//! importer's logger receives).

use crate::description::{Description, Variable};

/// A value of one of the base types the models use: FMI 2.0 Real / Integer /
/// Boolean, FMI 3.0 Float64 / Int32 / Boolean (Enumerations travel as
/// Integer here; the FMI 3.0 ABI widens them to Int64).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// The result of a model's operation: the error is the message to log.
pub type ModelResult<T = ()> = Result<T, String>;

/// Model Exchange: what `fmi2NewDiscreteStates` reports after an event.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EventUpdate {
    /// The continuous states jumped (never for these models: only inputs change at events).
    pub states_changed: bool,
    /// The next time event, if any.
    pub next_event_time: Option<f64>,
}

/// One FMU's model.
///
/// Life cycle, as the FMI layer drives it: `Parameters` and `Inputs` start at
/// the table's start values and are changed by `fmi2Set*` through
/// [`store_parameter`] and [`store_input`] (on copies: a refused batch changes
/// nothing); [`start`] builds the running
/// model when initialization needs it; from then on [`set_inputs`],
/// [`read`], [`step_to`], [`save`] / [`restore`] act on it.
///
/// [`store_parameter`]: Model::store_parameter
/// [`store_input`]: Model::store_input
/// [`start`]: Model::start
/// [`set_inputs`]: Model::set_inputs
/// [`read`]: Model::read
/// [`step_to`]: Model::step_to
/// [`save`]: Model::save
/// [`restore`]: Model::restore
pub trait Model: Sized + Clone + Send + 'static {
    /// The fixed parameters.
    type Parameters: Clone + PartialEq + Send + std::fmt::Debug;
    /// The inputs (held over a step).
    type Inputs: Copy + PartialEq + Send + std::fmt::Debug;
    /// Everything needed to continue bit for bit: parameters, inputs and the
    /// dynamic state (`fmi2GetFMUstate`, `fmi3GetFMUState`).
    type Saved: Clone + PartialEq + Send + std::fmt::Debug;

    /// The FMU's table of variables and generated description.
    fn description() -> &'static Description;

    /// Parameters and inputs before the table's start values are applied
    /// (the FMI layer then applies every start value through the `store_*` methods).
    fn defaults() -> (Self::Parameters, Self::Inputs);

    /// Checks `value` for the parameter `variable` and stores it (the FMI
    /// layer has checked finiteness, `min`/`max` and enumeration items).
    /// Also the start value of an output with `initial = exact` (an initial
    /// state), which is fixed before the model starts as a parameter is.
    fn store_parameter(parameters: &mut Self::Parameters, variable: &Variable, value: Value) -> ModelResult;

    /// Checks `value` for the input `variable` and stores it.
    fn store_input(inputs: &mut Self::Inputs, variable: &Variable, value: Value) -> ModelResult;

    /// The value of a parameter or input as stored.
    fn load(parameters: &Self::Parameters, inputs: &Self::Inputs, variable: &Variable) -> ModelResult<Value>;

    /// Builds the running model (designs controllers, checks the parameters
    /// together) at `start_time`, at rest.
    fn start(parameters: &Self::Parameters, inputs: &Self::Inputs, start_time: f64) -> ModelResult<Self>;

    /// As [`Model::start`], where `previous` is the model this instance ran
    /// before (it was reset, or its parameters changed): a model may take
    /// from it what it computed from the same parameters (designs), as long
    /// as the result is the same as [`Model::start`]'s. Default: start anew.
    fn start_after(
        previous: Option<&Self>,
        parameters: &Self::Parameters,
        inputs: &Self::Inputs,
        start_time: f64,
    ) -> ModelResult<Self> {
        let _ = previous;
        Self::start(parameters, inputs, start_time)
    }

    /// One line for the log after initialization.
    fn summary(parameters: &Self::Parameters) -> String;

    /// Settings that are legal but known to misbehave, one message each,
    /// logged as warnings at initialization (default: none).
    fn warnings(_parameters: &Self::Parameters) -> Vec<String> {
        Vec::new()
    }

    /// Passes new inputs to the running model; on error nothing changes.
    fn set_inputs(&mut self, inputs: &Self::Inputs) -> ModelResult;

    /// Reads an output, local or calculated parameter of the running model.
    fn read(&mut self, variable: &Variable) -> ModelResult<Value>;

    /// The model time.
    fn time(&self) -> f64;

    /// Advances to `end` (> time, finite); on error nothing changes.
    fn step_to(&mut self, end: f64) -> ModelResult;

    /// `∂ unknown / ∂ known` at the current point (linear models: constant).
    /// The FMI layer has checked the causalities.
    fn partial(&self, unknown: &Variable, known: &Variable) -> f64;

    /// The whole state of the running model.
    fn save(&self) -> Self::Saved;

    /// The state of a model not yet started: its parameters and inputs at `start_time`.
    fn save_unstarted(parameters: &Self::Parameters, inputs: &Self::Inputs, start_time: f64) -> Self::Saved;

    /// The parameters and inputs inside a saved state.
    fn saved_settings(saved: &Self::Saved) -> (Self::Parameters, Self::Inputs);

    /// The model time of a saved state.
    fn saved_time(saved: &Self::Saved) -> f64;

    /// The running model in the state `saved`, reusing `current`'s designs
    /// when the parameters are the same.
    fn restore(current: Option<&Self>, saved: &Self::Saved) -> ModelResult<Self>;

    /// Serialises `saved` for the FMU `identity` (its GUID, or its FMI 3.0
    /// instantiation token), with the FMI layer's own `caller` data inside.
    fn encode(saved: &Self::Saved, identity: &str, caller: &[u8]) -> Vec<u8>;

    /// The inverse of [`Model::encode`]: validated, or an error naming what is wrong.
    fn decode(bytes: &[u8], identity: &str) -> ModelResult<(Self::Saved, Vec<u8>)>;

    // ------------------------------------------------------------ Model Exchange
    // Defaults for a Co-Simulation-only model; the FMI layer refuses Model
    // Exchange instantiation unless the description offers it. In Model
    // Exchange the importer owns time and states: `fmi2SetTime` and
    // `fmi2SetContinuousStates` move them, `step_to` is never called.

    /// The continuous states, in the order of the `der()` variables.
    fn continuous_states(&self, _out: &mut [f64]) -> ModelResult {
        Err("this model has no continuous states (Co-Simulation only)".into())
    }

    /// Sets the continuous states (finite, one per `der()` variable); on error nothing changes.
    fn set_continuous_states(&mut self, _x: &[f64]) -> ModelResult {
        Err("this model has no continuous states (Co-Simulation only)".into())
    }

    /// The time derivatives of the continuous states at the current time, states and inputs.
    fn derivatives(&self, _out: &mut [f64]) -> ModelResult {
        Err("this model has no continuous states (Co-Simulation only)".into())
    }

    /// Typical magnitudes of the continuous states (for the integrator's error
    /// control); available before the model runs.
    fn nominals(_parameters: &Self::Parameters, _out: &mut [f64]) -> ModelResult {
        Err("this model has no continuous states (Co-Simulation only)".into())
    }

    /// Sets the time (finite; Model Exchange: the integrator's time, between
    /// events); on error nothing changes.
    fn set_time(&mut self, _time: f64) -> ModelResult {
        Err("this model has no continuous states (Co-Simulation only)".into())
    }

    /// Handles the events due at the current time (held inputs switch) and names the next one.
    fn update_discrete_states(&mut self) -> ModelResult<EventUpdate> {
        Err("this model has no continuous states (Co-Simulation only)".into())
    }

    /// `fmi2EnterContinuousTimeMode`: the discrete states freeze until the next event.
    fn enter_continuous_time_mode(&mut self) -> ModelResult {
        Err("this model has no continuous states (Co-Simulation only)".into())
    }

    /// The time of the next time event (after the current time), if any.
    fn next_event_time(&self) -> Option<f64> {
        None
    }

    /// Whether `fmi2GetFMUstate` may save the running model now (Model
    /// Exchange: the importer may have set a time past a pending event).
    fn check_savable(&self) -> ModelResult {
        Ok(())
    }

    // ------------------------------------------------------- Scheduled Execution
    // Defaults for a model without a sample clock (the FMI layer refuses
    // Scheduled Execution unless the description declares one).

    /// Whether the sample at the current time is still open: inputs set now
    /// count for it (after initialization, until the tick at the start time
    /// is activated).
    fn sample_open(&self) -> bool {
        false
    }

    /// Closes the sample at the current time: inputs set from now on count
    /// for the next one (`fmi3ActivateModelPartition`, after its sample).
    fn close_sample(&mut self) {}

    /// `∂ unknown / ∂ known` in Model Exchange, where the unknowns include the
    /// state derivatives and the knowns the continuous states (the FMI layer
    /// has checked the causalities). Default: as in Co-Simulation.
    fn exchange_partial(&self, unknown: &Variable, known: &Variable) -> f64 {
        self.partial(unknown, known)
    }
}

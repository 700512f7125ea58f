//! How this product's models meet fmukit: each has parameters and inputs
//! that the importer sets one by one before the model exists, and a running
//! model that [`StagedModel::start`] builds from them (designing the
//! controller, discretising the plant) when initialization needs it. The
//! [`Staged`] adapter holds the staged values and the running model and
//! implements fmukit's traits over any [`StagedModel`]: a set changes the
//! staged values (parameters drop the running model; inputs reach it at
//! once), a read of an output builds the model if needed.

use fmukit::codec::{Reader, Writer};
use fmukit::{
    CoSimulation, Context, Derivatives, EventUpdate, Interface, Model, ModelExchange, ModelResult, ScheduledExecution,
    Snapshot, Value,
};

use crate::description::{Binding, ModelInfo, Variable};

/// One of this product's models, in the staged form (parameters and inputs
/// first, the running model built from them).
pub trait StagedModel: Sized + Clone + Send + 'static {
    /// The fixed parameters.
    type Parameters: Clone + PartialEq + Send + std::fmt::Debug;
    /// The inputs (held over a step).
    type Inputs: Copy + PartialEq + Send + std::fmt::Debug;
    /// Everything needed to continue bit for bit: parameters, inputs and the
    /// dynamic state.
    type Saved: Clone + Send + 'static;

    /// The FMU's table.
    const INFO: &'static ModelInfo;

    /// Parameters and inputs before the table's start values are applied.
    fn defaults() -> (Self::Parameters, Self::Inputs);
    /// Checks `value` for the parameter `variable` and stores it (fmukit has
    /// checked finiteness, `min`/`max` and enumeration items).
    fn store_parameter(parameters: &mut Self::Parameters, variable: &Variable, value: Value) -> ModelResult;
    /// Checks `value` for the input `variable` and stores it.
    fn store_input(inputs: &mut Self::Inputs, variable: &Variable, value: Value) -> ModelResult;
    /// The value of a parameter or input as stored.
    fn load(parameters: &Self::Parameters, inputs: &Self::Inputs, variable: &Variable) -> ModelResult<Value<'static>>;
    /// Builds the running model at `start_time`, at rest.
    fn start(parameters: &Self::Parameters, inputs: &Self::Inputs, start_time: f64) -> ModelResult<Self>;
    /// As [`StagedModel::start`], where `previous` is the model this instance
    /// ran before (it was reset, restarted or its parameters changed): a model
    /// may take from it what it computed from the same parameters (designs),
    /// as long as the result equals [`StagedModel::start`]'s. Default: anew.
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
    /// Settings that are legal but known to misbehave.
    fn warnings(_parameters: &Self::Parameters) -> Vec<String> {
        Vec::new()
    }

    /// Passes new inputs to the running model; on error nothing changes.
    fn set_inputs(&mut self, inputs: &Self::Inputs) -> ModelResult;
    /// Reads an output, local or calculated parameter of the running model.
    fn read(&mut self, variable: &Variable) -> ModelResult<Value<'static>>;
    /// The model time.
    fn time(&self) -> f64;
    /// Advances to `end` (> time, finite); on error nothing changes.
    fn step_to(&mut self, end: f64) -> ModelResult;
    /// The next sample (early return, event mode, time events).
    fn next_event_time(&self) -> Option<f64> {
        None
    }
    /// `∂ unknown / ∂ known` at the current point.
    fn partial(&self, unknown: &Variable, known: &Variable) -> f64;
    /// The same in Model Exchange (states and state derivatives too).
    fn exchange_partial(&self, unknown: &Variable, known: &Variable) -> f64 {
        self.partial(unknown, known)
    }

    fn save(&self) -> Self::Saved;
    fn save_unstarted(parameters: &Self::Parameters, inputs: &Self::Inputs, start_time: f64) -> Self::Saved;
    fn saved_settings(saved: &Self::Saved) -> (Self::Parameters, Self::Inputs);
    fn saved_start_time(saved: &Self::Saved) -> f64;
    /// The running model in the state `saved`, reusing `current`'s designs.
    fn restore(current: Option<&Self>, saved: &Self::Saved) -> ModelResult<Self>;
    /// The model's bytes of a serialised state.
    fn encode(saved: &Self::Saved, w: &mut Writer);
    /// The inverse of [`StagedModel::encode`], validated.
    fn decode(r: &mut Reader<'_>) -> ModelResult<Self::Saved>;

    // Model Exchange (the models without states keep the defaults: fmukit
    // refuses Model Exchange for the FMUs not registered with it).
    fn continuous_states(&self, _out: &mut [f64]) -> ModelResult {
        Err("this model has no continuous states (Co-Simulation only)".into())
    }
    fn set_continuous_states(&mut self, _x: &[f64]) -> ModelResult {
        Err("this model has no continuous states (Co-Simulation only)".into())
    }
    fn derivatives(&self, _out: &mut [f64]) -> ModelResult {
        Err("this model has no continuous states (Co-Simulation only)".into())
    }
    fn nominals(_parameters: &Self::Parameters, _out: &mut [f64]) -> ModelResult {
        Err("this model has no continuous states (Co-Simulation only)".into())
    }
    fn set_time(&mut self, _time: f64) -> ModelResult {
        Err("this model has no continuous states (Co-Simulation only)".into())
    }
    fn update_discrete_states(&mut self) -> ModelResult<EventUpdate> {
        Err("this model has no continuous states (Co-Simulation only)".into())
    }
    fn enter_continuous_time_mode(&mut self) -> ModelResult {
        Err("this model has no continuous states (Co-Simulation only)".into())
    }
    fn check_savable(&self) -> ModelResult {
        Ok(())
    }

    // Scheduled Execution (the sample as the one model partition).
    /// Whether the sample at the current time is still open: inputs set now
    /// count for it (after initialization, until the tick at the start time
    /// is activated).
    fn sample_open(&self) -> bool {
        false
    }
    /// Closes the sample at the current time: inputs set from now on count
    /// for the next one (after an activation has taken its sample).
    fn close_sample(&mut self) {}
}

/// A [`StagedModel`] behind fmukit: the staged values and, once built, the running model.
pub struct Staged<S: StagedModel> {
    parameters: S::Parameters,
    inputs: S::Inputs,
    start_time: f64,
    interface: Interface,
    running: Option<S>,
    /// Whether initialization has ended: an output set now is a continuous
    /// state (Model Exchange), one set before is an initial state.
    initialized: bool,
    /// The model dropped last, kept only for [`StagedModel::start_after`] to
    /// reuse its designs; nothing of it is visible through the API.
    retired: Option<S>,
}

impl<S: StagedModel> Clone for Staged<S> {
    fn clone(&self) -> Self {
        Staged {
            parameters: self.parameters.clone(),
            inputs: self.inputs,
            start_time: self.start_time,
            interface: self.interface,
            running: self.running.clone(),
            initialized: self.initialized,
            // A cache: a copy builds its designs anew if it needs them.
            retired: None,
        }
    }
}

impl<S: StagedModel> Default for Staged<S> {
    fn default() -> Self {
        let (parameters, inputs) = S::defaults();
        Staged {
            parameters,
            inputs,
            start_time: 0.0,
            interface: Interface::CoSimulation,
            running: None,
            initialized: false,
            retired: None,
        }
    }
}

#[cold]
fn no_model() -> String {
    "internal error: no model".to_string()
}

impl<S: StagedModel> Staged<S> {
    /// The running model, built from the staged values if needed. The build
    /// is out of line so that this stays a test and a load on every step.
    #[inline(always)]
    pub fn running(&mut self) -> ModelResult<&mut S> {
        if self.running.is_none() {
            self.start()?;
        }
        self.running.as_mut().ok_or_else(no_model)
    }

    /// Builds the running model from the staged values (and the retired
    /// model's designs).
    #[cold]
    #[inline(never)]
    fn start(&mut self) -> ModelResult {
        self.running = Some(S::start_after(self.retired.as_ref(), &self.parameters, &self.inputs, self.start_time)?);
        Ok(())
    }

    /// Drops the running model (the next need builds it anew), keeping it
    /// for [`StagedModel::start_after`].
    fn retire(&mut self) {
        if let Some(model) = self.running.take() {
            self.retired = Some(model);
        }
    }

    /// The running model, if it was built.
    pub fn model(&self) -> Option<&S> {
        self.running.as_ref()
    }
}

impl<S: StagedModel> Model for Staged<S> {
    type Binding = Binding;
    const INFO: &'static ModelInfo = S::INFO;

    fn instantiated(&mut self, context: &Context<'_>) -> ModelResult {
        self.interface = context.interface;
        Ok(())
    }

    #[inline]
    fn get(&mut self, variable: &Variable, _element: usize) -> ModelResult<Value<'_>> {
        match variable.causality {
            fmukit::Causality::Parameter | fmukit::Causality::Input => {
                S::load(&self.parameters, &self.inputs, variable)
            }
            _ => self.running()?.read(variable),
        }
    }

    fn set(&mut self, variable: &Variable, element: usize, value: Value<'_>) -> ModelResult {
        self.set_batch(&[(variable, element, value)])
    }

    /// Inputs alone (the per-step case) are staged without copying the
    /// parameters; a refused value changes nothing.
    #[inline]
    fn set_batch(&mut self, batch: &[(&Variable, usize, Value<'_>)]) -> ModelResult {
        let mut inputs = self.inputs;
        let mut parameters: Option<S::Parameters> = None;
        let mut states: Option<Vec<f64>> = None;
        for &(variable, _, value) in batch {
            match variable.causality {
                fmukit::Causality::Input => S::store_input(&mut inputs, variable, value)?,
                // fmukit lets an output be set only as a continuous state after
                // initialization (Model Exchange, FMI 2.0.5 §3.2.3, FMI 3.0.2
                // §3.2.1) or, before, for its exact start value: the initial
                // state, fixed before the model starts as a parameter is.
                fmukit::Causality::Output if self.initialized => {
                    let table = &fmukit::description::registered::<Self>()?.variables;
                    let continuous = table.continuous_states();
                    let index = continuous.iter().position(|v| v.value_reference == variable.value_reference);
                    let (Some(k), Value::Real(x)) = (index, value) else {
                        return Err(format!("{} is not a continuous state", variable.name));
                    };
                    let states = match states.as_mut() {
                        Some(states) => states,
                        None => {
                            let mut x = vec![0.0; continuous.len()];
                            self.running()?.continuous_states(&mut x)?;
                            states.insert(x)
                        }
                    };
                    states[k] = x;
                }
                _ => {
                    let parameters = parameters.get_or_insert_with(|| self.parameters.clone());
                    S::store_parameter(parameters, variable, value)?;
                }
            }
        }
        if let Some(x) = &states {
            // As fmi*SetContinuousStates would: nothing else changes.
            self.running()?.set_continuous_states(x)?;
        }
        if let Some(model) = self.running.as_mut() {
            if inputs != self.inputs {
                model.set_inputs(&inputs)?;
            }
        }
        if let Some(parameters) = parameters {
            if parameters != self.parameters {
                self.retire();
            }
            self.parameters = parameters;
        }
        self.inputs = inputs;
        Ok(())
    }

    fn enter_initialization_mode(&mut self, start_time: f64, _stop_time: Option<f64>) -> ModelResult {
        self.start_time = start_time;
        self.initialized = false;
        self.retire();
        Ok(())
    }

    fn exit_initialization_mode(&mut self) -> ModelResult {
        self.running()?;
        self.initialized = true;
        Ok(())
    }

    fn summary(&self) -> String {
        S::summary(&self.parameters)
    }

    fn warnings(&self) -> Vec<String> {
        S::warnings(&self.parameters)
    }

    fn reset_from(&mut self, previous: Self) {
        self.retired = previous.running.or(previous.retired);
    }
}

impl<S: StagedModel> CoSimulation for Staged<S> {
    const HAS_EVENT_MODE: bool = true;
    const MIGHT_RETURN_EARLY: bool = true;

    #[inline(always)]
    fn step_to(&mut self, _now: f64, end: f64) -> ModelResult {
        self.running()?.step_to(end)
    }

    #[inline]
    fn next_event_time(&self) -> Option<f64> {
        self.running.as_ref().and_then(S::next_event_time)
    }

    /// The step that reached this instant has taken its sample already:
    /// nothing is left to update, and the next sample is reported.
    fn update_discrete_states(&mut self) -> ModelResult<EventUpdate> {
        let model = self.running()?;
        Ok(EventUpdate { next_event_time: model.next_event_time(), ..EventUpdate::default() })
    }
}

impl<S: StagedModel> ModelExchange for Staged<S> {
    fn continuous_states(&mut self, out: &mut [f64]) -> ModelResult {
        self.running()?.continuous_states(out)
    }
    #[inline]
    fn set_continuous_states(&mut self, x: &[f64]) -> ModelResult {
        self.running()?.set_continuous_states(x)
    }
    #[inline]
    fn derivatives(&mut self, out: &mut [f64]) -> ModelResult {
        self.running()?.derivatives(out)
    }
    fn event_indicators(&mut self, _out: &mut [f64]) -> ModelResult {
        Ok(())
    }
    fn nominals(&mut self, out: &mut [f64]) -> ModelResult {
        S::nominals(&self.parameters, out)
    }
    #[inline]
    fn set_time(&mut self, time: f64) -> ModelResult {
        self.running()?.set_time(time)
    }
    fn update_discrete_states(&mut self) -> ModelResult<EventUpdate> {
        self.running()?.update_discrete_states()
    }
    fn enter_continuous_time_mode(&mut self) -> ModelResult {
        self.running()?.enter_continuous_time_mode()
    }
    fn next_event_time(&self) -> Option<f64> {
        self.running.as_ref().and_then(S::next_event_time)
    }
    fn check_savable(&self) -> ModelResult {
        self.running.as_ref().map_or(Ok(()), S::check_savable)
    }
}

impl<S: StagedModel> Derivatives for Staged<S> {
    #[inline]
    fn partial(&mut self, unknown: (&Variable, usize), known: (&Variable, usize), exchange: bool) -> ModelResult<f64> {
        let model = self.running()?;
        Ok(if exchange { model.exchange_partial(unknown.0, known.0) } else { model.partial(unknown.0, known.0) })
    }
}

impl<S: StagedModel> Snapshot for Staged<S> {
    type Saved = S::Saved;

    fn save(&self) -> S::Saved {
        match &self.running {
            Some(model) if self.initialized => model.save(),
            // Before initialization ends the staged values are the whole
            // state: a model built early (to answer a read) is what they
            // start, so the bytes do not depend on whether a read built it.
            _ => S::save_unstarted(&self.parameters, &self.inputs, self.start_time),
        }
    }

    fn restore(&mut self, saved: &S::Saved, initialized: bool) -> ModelResult {
        let running = if initialized { Some(S::restore(self.running.as_ref(), saved)?) } else { None };
        let (parameters, inputs) = S::saved_settings(saved);
        self.parameters = parameters;
        self.inputs = inputs;
        self.start_time = S::saved_start_time(saved);
        self.running = running;
        self.initialized = initialized;
        Ok(())
    }

    fn encode(saved: &S::Saved, w: &mut Writer) {
        S::encode(saved, w)
    }

    fn decode(r: &mut Reader<'_>) -> ModelResult<S::Saved> {
        S::decode(r)
    }
}

/// Scheduled Execution of a model whose one partition is its sample: the
/// clock `sample` ticks at `t_k = startTime + k·interval`, `t_0` included
/// (fmukit has checked that `time` is the next tick, FMI 3.0.2 §5.2.1). The
/// activation computes the sample of `t_k` from the inputs set for it
/// (§5.2.1: it "will compute the variables of the model partition for the
/// current activationTime"): the model steps to `t_k` — the same call as a
/// Co-Simulation step to `t_k`, so the same numbers — and closes the sample,
/// so that inputs set afterwards count for the next tick. At `t_0` the model
/// is already there, its sample open since initialization: the inputs set
/// before the activation enter it, and the activation closes it.
impl<S: StagedModel> ScheduledExecution for Staged<S> {
    fn partitions() -> &'static [Binding] {
        &[Binding::SampleClock]
    }

    fn activate_model_partition(&mut self, _clock: &Variable, time: f64) -> ModelResult {
        let model = self.running()?;
        if !model.sample_open() {
            model.step_to(time)?;
        }
        model.close_sample();
        Ok(())
    }
}

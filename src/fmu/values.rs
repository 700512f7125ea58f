//! `fmi2Get*` / `fmi2Set*` dispatch: from a value reference through the
//! model's one variable table to its parameters, inputs or running model.

use super::instance::{allowed, CallError, CallResult, Instance, Interface, Phase};
use super::model::{Model, Value};
use super::Edition;
use crate::description::{Causality, Initial, ValueType, Variable, Variables};

/// The base type family of `fmi2Get*` / `fmi2Set*` a call belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Family {
    Real,
    Integer,
    Boolean,
    String,
}

impl Family {
    fn name(self) -> &'static str {
        match self {
            Family::Real => "Real",
            Family::Integer => "Integer",
            Family::Boolean => "Boolean",
            Family::String => "String",
        }
    }

    fn of(value_type: ValueType) -> Family {
        match value_type {
            ValueType::Real => Family::Real,
            ValueType::Integer | ValueType::Enumeration(_) => Family::Integer,
            ValueType::Boolean => Family::Boolean,
        }
    }
}

/// The variable behind `vr`, checked to belong to `family`.
pub fn variable(table: &Variables, vr: u32, family: Family) -> CallResult<&Variable> {
    let variable = table
        .by_value_reference(vr)
        .ok_or_else(|| CallError::error(format!("unknown value reference {vr} (this FMU has 0..{})", table.len())))?;
    if Family::of(variable.value_type) != family {
        return Err(CallError::error(format!(
            "value reference {vr} is {} variable \"{}\", not a {} variable",
            Family::of(variable.value_type).name(),
            variable.name,
            family.name()
        )));
    }
    Ok(variable)
}

/// Refuses value references of a family that has no variables (String).
pub fn no_variables_of(table: &Variables, family: Family, vrs: &[u32]) -> CallResult {
    match vrs.first() {
        None => Ok(()),
        Some(&vr) => variable(table, vr, family).map(|_| ()),
    }
}

/// The checks every model shares before its own `store`: finite Reals within
/// the table's `min`/`max`, and Enumeration values that name an item.
fn check_value(variable: &Variable, value: Value) -> CallResult {
    let name = &variable.name;
    let number = match value {
        Value::Real(v) if !v.is_finite() => {
            return Err(CallError::error(format!("{name} = {v}: values must be finite")));
        }
        Value::Real(v) => v,
        Value::Integer(v) => f64::from(v),
        Value::Boolean(_) => return Ok(()),
    };
    if let ValueType::Enumeration(ty) = variable.value_type {
        if ty.item(number as i32).is_none() {
            let legal: Vec<String> = ty.items.iter().map(|i| format!("{} = {}", i.value, i.name)).collect();
            return Err(CallError::error(format!(
                "{name} = {number} is not a legal {} ({})",
                ty.name,
                legal.join(", ")
            )));
        }
    }
    if let Some(min) = variable.min {
        if number < min {
            return Err(CallError::error(format!("{name} = {number} is below its minimum {min}")));
        }
    }
    if let Some(max) = variable.max {
        if number > max {
            return Err(CallError::error(format!("{name} = {number} is above its maximum {max}")));
        }
    }
    Ok(())
}

impl<M: Model> Instance<M> {
    /// Reads one variable (after the phase check of the caller).
    fn read(&mut self, variable: &Variable) -> CallResult<Value> {
        match variable.causality {
            // The independent variable is the core's own: no model is asked.
            Causality::Independent => Ok(Value::Real(self.time())),
            Causality::Parameter | Causality::Input => Ok(M::load(&self.parameters, &self.inputs, variable)?),
            _ => Ok(self.model()?.read(variable)?),
        }
    }

    /// `fmi2Get{Real,Integer,Boolean}`: fills `out` with one value per `vrs` entry.
    pub fn get<T>(
        &mut self,
        function: &str,
        family: Family,
        vrs: &[u32],
        out: &mut [T],
        convert: impl Fn(Value) -> Option<T>,
    ) -> CallResult {
        self.require(function, allowed::GET)?;
        let table = &M::description().variables;
        for (&vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let variable = variable(table, vr, family)?;
            let value = self.read(variable)?;
            *slot = convert(value)
                .ok_or_else(|| CallError::error(format!("internal error: {} has the wrong type", variable.name)))?;
        }
        Ok(())
    }

    /// `fmi2Set{Real,Integer,Boolean}`: checks every value first, then applies
    /// them all, so a refused call changes nothing.
    pub fn set(
        &mut self,
        function: &str,
        family: Family,
        vrs: &[u32],
        values: impl Iterator<Item = Value>,
    ) -> CallResult {
        let phases = match (self.options.edition, family) {
            (_, Family::Real) => allowed::SET_REAL,
            (Edition::Fmi2, _) => allowed::SET_DISCRETE,
            (Edition::Fmi3, _) => allowed::SET_FMI3,
        };
        self.require(function, phases)?;
        let table = &M::description().variables;
        // Inputs alone (the per-step case) are staged without copying the parameters.
        let mut inputs = self.inputs;
        let mut parameters: Option<M::Parameters> = None;
        let mut states: Option<Vec<f64>> = None;
        for (&vr, value) in vrs.iter().zip(values) {
            let variable = variable(table, vr, family)?;
            let target = self.settable(variable)?;
            if self.phase == Phase::ContinuousTimeMode && family != Family::Real {
                // FMI 3.0 only (FMI 2.0 refused the call above): continuous inputs alone.
                return Err(CallError::error(format!(
                    "{} is discrete: in continuous-time mode only continuous inputs can be set",
                    variable.name
                )));
            }
            check_value(variable, value)?;
            match (target, value) {
                (Target::Start, _) => {
                    let parameters = parameters.get_or_insert_with(|| self.parameters.clone());
                    M::store_parameter(parameters, variable, value)?;
                }
                (Target::Input, _) => M::store_input(&mut inputs, variable, value)?,
                (Target::ContinuousState(k), Value::Real(x)) => {
                    let states = match states.as_mut() {
                        Some(states) => states,
                        None => states.insert(self.current_continuous_states()?),
                    };
                    states[k] = x;
                }
                (Target::ContinuousState(_), _) => {
                    return Err(CallError::error(format!("internal error: {} is not Real", variable.name)));
                }
            }
        }
        if let Some(model) = self.model.as_mut() {
            if let Some(x) = &states {
                // As fmi3SetContinuousStates would: nothing else changes.
                model.set_continuous_states(x)?;
            }
            if inputs != self.inputs {
                model.set_inputs(&inputs)?;
            }
        }
        if let Some(parameters) = parameters {
            if parameters != self.parameters {
                self.retire_model();
            }
            self.parameters = parameters;
        }
        self.inputs = inputs;
        Ok(())
    }

    /// The running model's continuous states (Model Exchange).
    fn current_continuous_states(&mut self) -> CallResult<Vec<f64>> {
        let mut x = vec![0.0; M::description().variables.n_continuous_states()];
        self.running_model()?.continuous_states(&mut x)?;
        Ok(x)
    }

    /// Whether `variable` may be set now, and what setting it changes (FMI
    /// 2.0.5 §2.2.7 and the tables of §3.2.3 and §4.2.4; FMI 3.0.2 §2.3 and
    /// §3.2.1, each state's "Allowed Function Calls"):
    ///
    /// - inputs always (the FMU is lenient in Instantiated);
    /// - parameters (all fixed) and the exact start values of outputs (the
    ///   initial states) in Instantiated and Initialization Mode;
    /// - in Model Exchange after initialization, a continuous state (a state
    ///   output) in Continuous-Time Mode (FMI 2.0.5 §3.2.3 note 5, FMI 3.0.2
    ///   §3.2.1: "and continuous-time states") and, FMI 3.0, in Event Mode
    ///   (§2.3.5: "continuous-time states with reinit = false"; these declare
    ///   no `reinit`, which defaults to false): it sets that state, as
    ///   `fmi2SetContinuousStates` / `fmi3SetContinuousStates` would.
    fn settable(&self, variable: &Variable) -> CallResult<Target> {
        let before_start = matches!(self.phase, Phase::Instantiated | Phase::InitializationMode);
        let exact_output = variable.causality == Causality::Output && variable.initial == Some(Initial::Exact);
        match variable.causality {
            Causality::Input => return Ok(Target::Input),
            Causality::Parameter if before_start => return Ok(Target::Start),
            Causality::Output if exact_output && before_start => return Ok(Target::Start),
            _ => {}
        }
        let state = self.continuous_state_index(variable);
        if let Some(k) = state {
            let state_settable = matches!(
                (self.phase, self.options.edition),
                (Phase::ContinuousTimeMode, _) | (Phase::EventMode, Edition::Fmi3)
            );
            if state_settable {
                return Ok(Target::ContinuousState(k));
            }
        }
        let ends = self.options.edition.function("ExitInitializationMode");
        let phase = self.options.phase_name(self.phase);
        Err(CallError::error(match variable.causality {
            Causality::Parameter => format!(
                "{} is a fixed parameter: it can be set only before {ends} (state is \"{phase}\")",
                variable.name
            ),
            Causality::Output if exact_output => {
                let also = match (state, self.options.edition) {
                    (Some(_), Edition::Fmi2) => ", and as a continuous state in continuous-time mode",
                    (Some(_), Edition::Fmi3) => ", and as a continuous state in Event and Continuous-Time Mode",
                    (None, _) => "",
                };
                format!(
                    "{} is an output whose start value (initial = exact) is the initial state: it can be set only \
                     before {ends}{also} (state is \"{phase}\")",
                    variable.name
                )
            }
            other => format!(
                "{} is {}: it cannot be set",
                variable.name,
                match other {
                    Causality::CalculatedParameter => "a calculated parameter",
                    Causality::Output => "an output",
                    Causality::Local => "a local variable",
                    _ => "the independent variable",
                }
            ),
        }))
    }

    /// The position of `variable` among the continuous states of a Model
    /// Exchange instance (the order of the `der()` variables), if it is one.
    fn continuous_state_index(&self, variable: &Variable) -> Option<usize> {
        if self.options.interface != Interface::ModelExchange {
            return None;
        }
        M::description()
            .variables
            .all()
            .iter()
            .filter_map(|v| v.derivative_of)
            .position(|state| state == variable.value_reference)
    }
}

/// What setting a variable changes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Target {
    /// A parameter or an exact start value: the model is built from it.
    Start,
    Input,
    /// Model Exchange: continuous state `k`.
    ContinuousState(usize),
}

//! `fmi2Get*` / `fmi2Set*` dispatch: from a value reference through the
//! model's one variable table to its parameters, inputs or running model.

use super::instance::{allowed, CallError, CallResult, Instance, Phase};
use super::model::{Model, Value};
use super::Edition;
use crate::description::{Causality, ValueType, Variable, Variables};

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
        for (&vr, value) in vrs.iter().zip(values) {
            let variable = variable(table, vr, family)?;
            self.check_settable(variable)?;
            if self.phase == Phase::ContinuousTimeMode && family != Family::Real {
                // FMI 3.0 only (FMI 2.0 refused the call above): continuous inputs alone.
                return Err(CallError::error(format!(
                    "{} is discrete: in continuous-time mode only continuous inputs can be set",
                    variable.name
                )));
            }
            check_value(variable, value)?;
            if variable.causality == Causality::Parameter {
                let parameters = parameters.get_or_insert_with(|| self.parameters.clone());
                M::store_parameter(parameters, variable, value)?;
            } else {
                M::store_input(&mut inputs, variable, value)?;
            }
        }
        if let Some(model) = self.model.as_mut() {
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

    /// Whether `variable` may be set now (FMI 2.0, sections 3.2.3 and 4.2.4:
    /// parameters with variability fixed until the end of initialization,
    /// inputs always).
    fn check_settable(&self, variable: &Variable) -> CallResult {
        match variable.causality {
            Causality::Input => Ok(()),
            Causality::Parameter if matches!(self.phase, Phase::Instantiated | Phase::InitializationMode) => Ok(()),
            Causality::Parameter => Err(CallError::error(format!(
                "{} is a fixed parameter: it can be set only before {} (state is \"{}\")",
                variable.name,
                self.options.edition.function("ExitInitializationMode"),
                self.options.phase_name(self.phase)
            ))),
            other => Err(CallError::error(format!(
                "{} is {}: it cannot be set",
                variable.name,
                match other {
                    Causality::CalculatedParameter => "a calculated parameter",
                    Causality::Output => "an output",
                    Causality::Local => "a local variable",
                    _ => "the independent variable",
                }
            ))),
        }
    }
}

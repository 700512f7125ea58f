//! One FMU's description: its table, what it offers ([`Interfaces`]), its
//! `modelDescription.xml` in each edition it exists in, and their identities
//! (the FMI 2.0 GUID, the FMI 3.0 instantiation token: a hash of the
//! description itself, so an identity changes exactly when its description does).
//!
//! Built once per FMU when it is first needed, and checked then
//! ([`crate::checks`]): a model whose table contradicts itself or what it
//! offers is refused with a message by its registration (the test that
//! [`crate::export_fmus!`] writes, and `cargo fmukit bundle`), never at an
//! importer's call.

use crate::arrays::{fmi3_variables, Fmi3Variable};
use crate::variables::{ModelInfo, Variable, Variables};

/// What an FMU offers, as its registration says ([`crate::registry::Fmu`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interfaces {
    /// Whether the FMU exists in FMI 2.0 and in FMI 3.0.
    pub fmi2: bool,
    pub fmi3: bool,
    pub co_simulation: Option<CoSimulationAttributes>,
    pub model_exchange: bool,
    pub scheduled_execution: bool,
    /// `canGetAndSetFMUstate` and `canSerializeFMUstate`.
    pub fmu_state: bool,
    /// `providesDirectionalDerivative(s)` and (FMI 3.0) `providesAdjointDerivatives`.
    pub derivatives: bool,
}

/// How the FMU steps in Co-Simulation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoSimulationAttributes {
    /// `canHandleVariableCommunicationStepSize`.
    pub variable_step_size: bool,
    /// FMI 3.0 `hasEventMode`.
    pub has_event_mode: bool,
    /// FMI 3.0 `mightReturnEarlyFromDoStep`.
    pub might_return_early: bool,
    /// `fixedInternalStepSize` (FMI 3.0) of a model stepped by fmukit's solver.
    pub fixed_internal_step: Option<f64>,
}

/// One FMU: its table, interfaces, descriptions and identities.
pub struct Description<B: 'static> {
    pub variables: Variables<B>,
    pub interfaces: Interfaces,
    /// The FMI 3.0 variables in ascending value reference.
    pub fmi3_variables: Vec<Fmi3Variable>,
    /// The FMI 2.0 `modelDescription.xml` and its `guid` (if the FMU exists in FMI 2.0).
    pub fmi2: Option<Edition2>,
    /// The FMI 3.0 `modelDescription.xml` and its `instantiationToken`.
    pub fmi3: Option<Edition3>,
}

/// The FMI 2.0 edition of an FMU.
pub struct Edition2 {
    pub xml: String,
    pub guid: String,
}

/// The FMI 3.0 edition of an FMU.
pub struct Edition3 {
    pub xml: String,
    pub instantiation_token: String,
}

impl<B: Copy + PartialEq + Send + Sync + 'static> Description<B> {
    /// Builds and checks the description of `info` offering `interfaces`, and
    /// renders its XML; the message says what is inconsistent.
    pub fn build(info: &'static ModelInfo<B>, interfaces: Interfaces) -> Result<Description<B>, String> {
        let variables = Variables::build(info)?;
        crate::checks::check(&variables, &interfaces)?;
        let fmi3_variables = fmi3_variables(&variables);
        let fmi2 = if interfaces.fmi2 {
            let generated = crate::xml2::generate(&variables, &interfaces)
                .map_err(|e| format!("rendering the FMI 2.0 modelDescription.xml failed: {e}"))?;
            Some(Edition2 { xml: generated.xml, guid: generated.guid })
        } else {
            None
        };
        let fmi3 = if interfaces.fmi3 {
            let generated = crate::xml3::generate(&variables, &fmi3_variables, &interfaces)
                .map_err(|e| format!("rendering the FMI 3.0 modelDescription.xml failed: {e}"))?;
            Some(Edition3 { xml: generated.xml, instantiation_token: generated.instantiation_token })
        } else {
            None
        };
        Ok(Description { variables, interfaces, fmi3_variables, fmi2, fmi3 })
    }

    /// The description of `info` with `interfaces`, built once per process
    /// (the first registration of a model fixes what it offers).
    pub fn of(info: &'static ModelInfo<B>, interfaces: Interfaces) -> Result<&'static Description<B>, String> {
        let built = info.cache.get_or_init(|| Description::build(info, interfaces));
        match built {
            Ok(description) if description.interfaces == interfaces => Ok(description),
            Ok(_) => Err(format!(
                "{} is registered twice with different interfaces: register each model once",
                info.model_identifier
            )),
            Err(message) => Err(format!("{}: {message}", info.model_identifier)),
        }
    }
}

impl<B: 'static> Description<B> {
    pub fn info(&self) -> &'static ModelInfo<B> {
        self.variables.info
    }

    pub fn model_identifier(&self) -> &'static str {
        self.variables.info.model_identifier
    }

    /// The FMI 2.0 GUID ("" if the FMU has no FMI 2.0 edition).
    pub fn guid(&self) -> &str {
        self.fmi2.as_ref().map_or("", |e| e.guid.as_str())
    }

    /// The FMI 3.0 instantiation token ("" if the FMU has no FMI 3.0 edition).
    pub fn instantiation_token(&self) -> &str {
        self.fmi3.as_ref().map_or("", |e| e.instantiation_token.as_str())
    }

    /// The FMI 3.0 variable (scalar, run or array) whose `valueReference` is
    /// `vr`; `None` for any other number, also for the value reference of an
    /// element of a run other than the first. O(log n).
    pub fn fmi3_variable(&self, vr: u32) -> Option<&Fmi3Variable> {
        let index = self.fmi3_variables.binary_search_by_key(&vr, |v| v.value_reference).ok()?;
        self.fmi3_variables.get(index)
    }

    /// The table's variable behind a value reference in FMI 2.0.
    #[inline]
    pub fn fmi2_variable(&self, vr: u32) -> Option<&Variable<B>> {
        self.variables.by_value_reference(vr).filter(|v| v.editions.has_fmi2())
    }
}

/// The description `M` was registered with (built by its first registration).
pub fn registered<M: crate::Model>() -> Result<&'static Description<M::Binding>, String> {
    match M::INFO.cache.get() {
        Some(Ok(description)) => Ok(description),
        Some(Err(message)) => Err(message.clone()),
        None => Err(format!("{} is not registered (fmukit::fmu::<…>().build())", M::INFO.model_identifier)),
    }
}

/// The Float64 values of the variables `which` picks from `M`'s table, every
/// element of each, through [`crate::Model::get`]: the default continuous
/// states, derivatives and event indicators of [`crate::ModelExchange`].
pub fn table_values<M: crate::Model>(
    model: &mut M,
    out: &mut [f64],
    which: impl Fn(&'static Variables<M::Binding>) -> Vec<&'static Variable<M::Binding>>,
) -> crate::ModelResult {
    let description = registered::<M>()?;
    let mut slots = out.iter_mut();
    for variable in which(&description.variables) {
        let n = crate::instance::extent(model, description, variable)?;
        for element in 0..n {
            let slot = slots.next().ok_or("internal error: too few places for the values")?;
            *slot = match model.get(variable, element)? {
                crate::Value::Real(v) => v,
                crate::Value::Float32(v) => f64::from(v),
                other => return Err(format!("{} is {}, not a float", variable.name, other.type_name())),
            };
        }
    }
    Ok(())
}

/// The `nominal` attributes of the continuous states (1 where a state has
/// none), element by element: the default of
/// [`crate::ModelExchange::nominals`].
pub fn table_nominals<M: crate::Model>(model: &mut M, out: &mut [f64]) -> crate::ModelResult {
    let description = registered::<M>()?;
    let mut slots = out.iter_mut();
    for variable in description.variables.continuous_states() {
        let n = crate::instance::extent(model, description, variable)?;
        for _ in 0..n {
            *slots.next().ok_or("internal error: too few places for the nominals")? = variable.nominal.unwrap_or(1.0);
        }
    }
    Ok(())
}

/// Sets the variables `which` picks to `values`, element by element, through
/// [`crate::Model::set_batch`] (so that nothing changes on error).
pub fn set_table_values<M: crate::Model>(
    model: &mut M,
    values: &[f64],
    which: impl Fn(&'static Variables<M::Binding>) -> Vec<&'static Variable<M::Binding>>,
) -> crate::ModelResult {
    let description = registered::<M>()?;
    let mut batch = Vec::with_capacity(values.len());
    let mut values = values.iter();
    for variable in which(&description.variables) {
        let n = crate::instance::extent(model, description, variable)?;
        for element in 0..n {
            let value = *values.next().ok_or("internal error: too few values")?;
            batch.push((variable, element, crate::Value::Real(value)));
        }
    }
    model.set_batch(&batch)
}

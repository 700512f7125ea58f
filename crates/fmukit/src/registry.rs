//! Registering FMUs: each a [`Model`] with the capabilities it offers, built
//! by [`fmu`]'s chain of `const fn`s — a capability can be registered only
//! when the model implements its trait, which the compiler checks — and found
//! by the identity the importer passes to `fmi2Instantiate` (GUID) or
//! `fmi3Instantiate*` (instantiation token).
//!
//! ```
//! # use fmukit::prelude::*;
//! # #[derive(Clone, Default)] struct Nothing;
//! # #[derive(Clone, Copy, PartialEq, Eq, Debug)] enum V { Time }
//! # static INFO: ModelInfo<V> = ModelInfo::new("Nothing", "Does nothing", |t| { t.time(V::Time); });
//! # impl Model for Nothing {
//! #     type Binding = V;
//! #     const INFO: &'static ModelInfo<V> = &INFO;
//! #     fn get(&mut self, _: &Variable<V>, _: usize) -> ModelResult<Value<'_>> { Err("none".into()) }
//! #     fn set(&mut self, _: &Variable<V>, _: usize, _: Value<'_>) -> ModelResult { Err("none".into()) }
//! # }
//! # impl CoSimulation for Nothing { fn step_to(&mut self, _: f64, _: f64) -> ModelResult { Ok(()) } }
//! static FMUS: [Fmu; 1] = [fmu::<Nothing>().co_simulation().build()];
//! Registry::new(&FMUS).check().unwrap();
//! ```

use std::marker::PhantomData;
use std::path::PathBuf;

use crate::component::AnyInstance;
use crate::description::{Description, Interfaces};
use crate::instance::{CallError, Instance, Options};
use crate::logging::Logger;
use crate::model::{CoSimulation, Derivatives, Model, ModelExchange, ScheduledExecution, Snapshot};
use crate::slots::{
    Caps, CoSimulationSlot, DerivativesSlot, ModelExchangeSlot, Off, On, ScheduledSlot, SnapshotSlot, Solver,
};
use crate::variables::{Causality, Variable};
use crate::Edition;

/// The edition-independent view of one FMU's description.
pub trait DescriptionInfo: Send + Sync {
    fn model_identifier(&self) -> &'static str;
    fn model_description(&self) -> &'static str;
    fn interfaces(&self) -> Interfaces;
    /// The FMI 2.0 `modelDescription.xml`, if the FMU exists in FMI 2.0.
    fn fmi2_xml(&self) -> Option<&str>;
    fn fmi3_xml(&self) -> Option<&str>;
    fn guid(&self) -> &str;
    fn instantiation_token(&self) -> &str;
    /// The table without the model's bindings (for documentation and tools).
    fn variables(&self) -> Vec<Variable<()>>;
    /// The FMI 3.0 variables.
    fn fmi3_variables(&self) -> &[crate::arrays::Fmi3Variable];
    fn default_experiment(&self) -> Option<crate::variables::DefaultExperiment>;
    fn units(&self) -> &'static [crate::variables::Unit];
    fn documentation(&self) -> crate::variables::Documentation;
    fn authorship(&self) -> crate::variables::Authorship;
    fn resources(&self) -> &'static [(&'static str, &'static [u8])];
    /// The FMI 3.0 description of a run of scalars (see [`crate::arrays::array_description`]).
    fn fmi3_description(&self, variable: &crate::arrays::Fmi3Variable) -> String;
}

impl<B: Copy + PartialEq + Send + Sync + 'static> DescriptionInfo for Description<B> {
    fn model_identifier(&self) -> &'static str {
        Description::model_identifier(self)
    }
    fn model_description(&self) -> &'static str {
        self.info().description
    }
    fn interfaces(&self) -> Interfaces {
        self.interfaces
    }
    fn fmi2_xml(&self) -> Option<&str> {
        self.fmi2.as_ref().map(|e| e.xml.as_str())
    }
    fn fmi3_xml(&self) -> Option<&str> {
        self.fmi3.as_ref().map(|e| e.xml.as_str())
    }
    fn guid(&self) -> &str {
        Description::guid(self)
    }
    fn instantiation_token(&self) -> &str {
        Description::instantiation_token(self)
    }
    fn variables(&self) -> Vec<Variable<()>> {
        self.variables
            .all()
            .iter()
            .map(|v| Variable {
                name: v.name.clone(),
                value_reference: v.value_reference,
                causality: v.causality,
                variability: v.variability,
                initial: v.initial,
                value_type: v.value_type,
                editions: v.editions,
                unit: v.unit,
                display_unit: v.display_unit,
                display_unit_chosen: v.display_unit_chosen,
                min: v.min,
                max: v.max,
                nominal: v.nominal,
                start: v.start,
                array_start: v.array_start.clone(),
                description: v.description.clone(),
                binding: (),
                derivative_of: v.derivative_of,
                reinit: v.reinit,
                dimensions: v.dimensions.clone(),
                clocks: v.clocks.clone(),
                clock: v.clock,
                event_indicator: v.event_indicator,
                aliases: v.aliases.clone(),
                output_dependencies: v.output_dependencies.clone(),
                derivative_dependencies: v.derivative_dependencies.clone(),
                initial_dependencies: v.initial_dependencies.clone(),
            })
            .collect()
    }
    fn fmi3_variables(&self) -> &[crate::arrays::Fmi3Variable] {
        &self.fmi3_variables
    }
    fn default_experiment(&self) -> Option<crate::variables::DefaultExperiment> {
        self.info().default_experiment
    }
    fn units(&self) -> &'static [crate::variables::Unit] {
        self.info().units
    }
    fn documentation(&self) -> crate::variables::Documentation {
        self.info().documentation
    }
    fn authorship(&self) -> crate::variables::Authorship {
        self.info().authorship
    }
    fn resources(&self) -> &'static [(&'static str, &'static [u8])] {
        self.info().resources
    }
    fn fmi3_description(&self, variable: &crate::arrays::Fmi3Variable) -> String {
        crate::arrays::array_description(&self.variables, variable)
    }
}

type Describe = fn(bool, bool, f64) -> Result<&'static dyn DescriptionInfo, String>;
type Instantiate =
    fn(bool, bool, f64, Logger, Options, Option<PathBuf>, &str) -> Result<Box<dyn AnyInstance>, (Logger, CallError)>;

/// One registered FMU: its description and how to make an instance of it.
#[derive(Clone, Copy)]
pub struct Fmu {
    fmi2: bool,
    fmi3: bool,
    solver_step: f64,
    describe: Describe,
    instantiate: Instantiate,
}

impl Fmu {
    /// The FMU's description, built and checked at the first call.
    pub fn description(&self) -> Result<&'static dyn DescriptionInfo, String> {
        (self.describe)(self.fmi2, self.fmi3, self.solver_step)
    }

    /// The FMU's identity in `edition` ("" if it has none there, or its description fails).
    pub fn identity(&self, edition: Edition) -> &'static str {
        match self.description() {
            Ok(d) if edition == Edition::Fmi2 && self.fmi2 => d.guid(),
            Ok(d) if edition == Edition::Fmi3 && self.fmi3 => d.instantiation_token(),
            _ => "",
        }
    }

    pub fn instantiate(
        &self,
        logger: Logger,
        options: Options,
        resources: Option<PathBuf>,
        instance_name: &str,
    ) -> Result<Box<dyn AnyInstance>, (Logger, CallError)> {
        (self.instantiate)(self.fmi2, self.fmi3, self.solver_step, logger, options, resources, instance_name)
    }
}

/// Starts the registration of the model `M`: chain the capabilities it
/// offers, then [`FmuBuilder::build`].
pub const fn fmu<M: Model>() -> FmuBuilder<M, Off, Off, Off, Off, Off> {
    FmuBuilder { fmi2: true, fmi3: true, solver_step: 0.0, kind: PhantomData }
}

/// An FMU being registered: the model `M` and its slots.
pub struct FmuBuilder<M, Cs, Me, Se, Dd, St> {
    fmi2: bool,
    fmi3: bool,
    /// The internal step of fmukit's solver (Co-Simulation by the solver).
    solver_step: f64,
    #[allow(clippy::type_complexity)]
    kind: PhantomData<fn() -> (M, Cs, Me, Se, Dd, St)>,
}

impl<M: Model, Me, Se, Dd, St> FmuBuilder<M, Off, Me, Se, Dd, St> {
    /// Co-Simulation by the model's own stepping.
    pub const fn co_simulation(self) -> FmuBuilder<M, On, Me, Se, Dd, St>
    where
        M: CoSimulation,
    {
        FmuBuilder { fmi2: self.fmi2, fmi3: self.fmi3, solver_step: self.solver_step, kind: PhantomData }
    }

    /// Co-Simulation by fmukit's fixed-step forward Euler over the model's
    /// Model Exchange ([`crate::solver`]), with internal steps of `step` seconds.
    pub const fn co_simulation_by_solver(self, step: f64) -> FmuBuilder<M, Solver, Me, Se, Dd, St>
    where
        M: ModelExchange,
    {
        FmuBuilder { fmi2: self.fmi2, fmi3: self.fmi3, solver_step: step, kind: PhantomData }
    }
}

impl<M: Model, Cs, Se, Dd, St> FmuBuilder<M, Cs, Off, Se, Dd, St> {
    pub const fn model_exchange(self) -> FmuBuilder<M, Cs, On, Se, Dd, St>
    where
        M: ModelExchange,
    {
        FmuBuilder { fmi2: self.fmi2, fmi3: self.fmi3, solver_step: self.solver_step, kind: PhantomData }
    }
}

impl<M: Model, Cs, Me, Dd, St> FmuBuilder<M, Cs, Me, Off, Dd, St> {
    /// Scheduled Execution (FMI 3.0 only).
    pub const fn scheduled_execution(self) -> FmuBuilder<M, Cs, Me, On, Dd, St>
    where
        M: ScheduledExecution,
    {
        FmuBuilder { fmi2: self.fmi2, fmi3: self.fmi3, solver_step: self.solver_step, kind: PhantomData }
    }
}

impl<M: Model, Cs, Me, Se, St> FmuBuilder<M, Cs, Me, Se, Off, St> {
    pub const fn derivatives(self) -> FmuBuilder<M, Cs, Me, Se, On, St>
    where
        M: Derivatives,
    {
        FmuBuilder { fmi2: self.fmi2, fmi3: self.fmi3, solver_step: self.solver_step, kind: PhantomData }
    }
}

impl<M: Model, Cs, Me, Se, Dd> FmuBuilder<M, Cs, Me, Se, Dd, Off> {
    pub const fn fmu_states(self) -> FmuBuilder<M, Cs, Me, Se, Dd, On>
    where
        M: Snapshot,
    {
        FmuBuilder { fmi2: self.fmi2, fmi3: self.fmi3, solver_step: self.solver_step, kind: PhantomData }
    }
}

impl<M, Cs, Me, Se, Dd, St> FmuBuilder<M, Cs, Me, Se, Dd, St>
where
    M: Model,
    Cs: CoSimulationSlot<M>,
    Me: ModelExchangeSlot<M>,
    Se: ScheduledSlot<M>,
    Dd: DerivativesSlot<M>,
    St: SnapshotSlot<M>,
{
    /// The FMU exists in FMI 3.0 only.
    pub const fn only_fmi3(mut self) -> Self {
        self.fmi2 = false;
        self
    }

    /// The FMU exists in FMI 2.0 only.
    pub const fn only_fmi2(mut self) -> Self {
        self.fmi3 = false;
        self
    }

    pub const fn build(self) -> Fmu {
        Fmu {
            fmi2: self.fmi2,
            fmi3: self.fmi3,
            solver_step: self.solver_step,
            describe: describe::<M, Cs, Me, Se, Dd, St>,
            instantiate: instantiate::<M, Cs, Me, Se, Dd, St>,
        }
    }
}

fn interfaces<M, Cs, Me, Se, Dd, St>(fmi2: bool, fmi3: bool, solver_step: f64) -> Interfaces
where
    M: Model,
    Cs: CoSimulationSlot<M>,
    Me: ModelExchangeSlot<M>,
    Se: ScheduledSlot<M>,
    Dd: DerivativesSlot<M>,
    St: SnapshotSlot<M>,
{
    let co_simulation = Cs::ATTRIBUTES.map(|mut attributes| {
        attributes.variable_step_size &= M::INFO.variable_step_size;
        if attributes.fixed_internal_step.is_none() && solver_step > 0.0 {
            attributes.fixed_internal_step = Some(solver_step);
        }
        attributes
    });
    Interfaces {
        fmi2,
        fmi3,
        co_simulation,
        model_exchange: Me::OFFERED,
        scheduled_execution: Se::OFFERED,
        fmu_state: St::OFFERED,
        derivatives: Dd::OFFERED,
    }
}

fn describe<M, Cs, Me, Se, Dd, St>(
    fmi2: bool,
    fmi3: bool,
    solver_step: f64,
) -> Result<&'static dyn DescriptionInfo, String>
where
    M: Model,
    Cs: CoSimulationSlot<M>,
    Me: ModelExchangeSlot<M>,
    Se: ScheduledSlot<M>,
    Dd: DerivativesSlot<M>,
    St: SnapshotSlot<M>,
{
    let description = Description::of(M::INFO, interfaces::<M, Cs, Me, Se, Dd, St>(fmi2, fmi3, solver_step))?;
    check_partitions::<M>(description, Se::partitions())
        .map_err(|e| format!("{}: {e}", description.model_identifier()))?;
    Ok(description)
}

/// Every input clock has a partition and every partition is an input clock.
fn check_partitions<M: Model>(description: &Description<M::Binding>, partitions: &[M::Binding]) -> Result<(), String> {
    let table = &description.variables;
    if !description.interfaces.scheduled_execution {
        return Ok(());
    }
    for clock in table.clocks().filter(|c| c.causality == Causality::Input) {
        if !partitions.contains(&clock.binding) {
            return Err(format!("the input clock \"{}\" has no model partition", clock.name));
        }
    }
    for binding in partitions {
        match table.by_binding(*binding) {
            Some(v) if v.value_type == crate::ValueType::Clock && v.causality == Causality::Input => {}
            Some(v) => {
                return Err(format!("the partition {binding:?} is bound to \"{}\", which is no input clock", v.name))
            }
            None => return Err(format!("the partition {binding:?} is bound to no variable")),
        }
    }
    Ok(())
}

fn instantiate<M, Cs, Me, Se, Dd, St>(
    fmi2: bool,
    fmi3: bool,
    solver_step: f64,
    logger: Logger,
    options: Options,
    resources: Option<PathBuf>,
    instance_name: &str,
) -> Result<Box<dyn AnyInstance>, (Logger, CallError)>
where
    M: Model,
    Cs: CoSimulationSlot<M>,
    Me: ModelExchangeSlot<M>,
    Se: ScheduledSlot<M>,
    Dd: DerivativesSlot<M>,
    St: SnapshotSlot<M>,
{
    let description = match Description::of(M::INFO, interfaces::<M, Cs, Me, Se, Dd, St>(fmi2, fmi3, solver_step)) {
        Ok(d) => d,
        Err(e) => return Err((logger, CallError::error(e))),
    };
    let instance =
        Instance::<M, Caps<Cs, Me, Se, Dd, St>>::new(logger, options, description, resources, instance_name)?;
    Ok(Box::new(instance))
}

/// Every FMU of a product, in packaging order.
#[derive(Clone, Copy)]
pub struct Registry {
    fmus: &'static [Fmu],
}

impl Registry {
    pub const fn new(fmus: &'static [Fmu]) -> Registry {
        Registry { fmus }
    }

    pub fn fmus(&self) -> &'static [Fmu] {
        self.fmus
    }

    /// Builds and checks every FMU's description; the first inconsistency, as a message.
    pub fn check(&self) -> Result<(), String> {
        let mut identifiers = Vec::new();
        for fmu in self.fmus {
            let description = fmu.description()?;
            if identifiers.contains(&description.model_identifier()) {
                return Err(format!("{} is registered twice", description.model_identifier()));
            }
            identifiers.push(description.model_identifier());
        }
        Ok(())
    }

    /// The FMU whose identity in `edition` is `wanted`.
    pub fn find(&self, edition: Edition, wanted: &str) -> Option<&'static Fmu> {
        self.fmus.iter().find(|fmu| !wanted.is_empty() && fmu.identity(edition) == wanted)
    }

    /// The FMU called `model_identifier`.
    pub fn by_identifier(&self, model_identifier: &str) -> Option<&'static Fmu> {
        self.fmus.iter().find(|fmu| fmu.description().is_ok_and(|d| d.model_identifier() == model_identifier))
    }

    /// `"Dahlquist {…}, BouncingBall {…}"`: what a refused identity is compared with.
    pub fn identities(&self, edition: Edition) -> String {
        let list: Vec<String> = self
            .fmus
            .iter()
            .filter_map(|fmu| {
                let d = fmu.description().ok()?;
                let identity = fmu.identity(edition);
                (!identity.is_empty()).then(|| format!("{} {identity}", d.model_identifier()))
            })
            .collect();
        list.join(", ")
    }
}

//! The building blocks of every FMU's variable table: names, value references,
//! causality, units, start values, descriptions, and what each variable is
//! (its binding `B`, which the product's models dispatch on). Each FMU has one
//! table (`helicopter.rs`, `plant.rs`, …), built from a [`ModelInfo`]; its
//! `modelDescription.xml` is generated from the same table.
//!
//! Nothing here names the helicopter: the binding type, the units and the
//! enumerations are the product's (`vocabulary.rs`), so this file could move
//! into a crate of its own as it is.
//!
//! Compiled twice: by the library and by `build.rs` (which reproduces the
//! `crate::model::layout` and `crate::control::weights` paths). So: std only,
//! plus those two self-contained files.

use std::collections::HashMap;

/// FMI 2.0 `causality`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// FMI 2.0 `variability`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// One item of an enumeration type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EnumerationItem {
    /// Equal to the `name()` of the matching Rust enum (`FlightCondition`, ...).
    pub name: &'static str,
    pub value: i32,
    pub description: &'static str,
}

/// A `TypeDefinitions/SimpleType` with an `Enumeration`.
#[derive(Debug, PartialEq, Eq)]
pub struct EnumerationType {
    pub name: &'static str,
    pub description: &'static str,
    pub items: &'static [EnumerationItem],
}

impl EnumerationType {
    /// The item with this value: the runtime's check of an `fmi2SetInteger`.
    pub fn item(&self, value: i32) -> Option<&'static EnumerationItem> {
        self.items.iter().find(|item| item.value == value)
    }

    /// The value of the item called `name` (0 if there is none).
    pub fn value_of(&self, name: &str) -> i32 {
        self.items.iter().find(|item| item.name == name).map_or(0, |item| item.value)
    }

    /// `"1 axial, 2 forward"`: the items as a description lists them.
    pub fn legend(&self) -> String {
        let items: Vec<String> = self.items.iter().map(|i| format!("{} {}", i.value, i.name)).collect();
        items.join(", ")
    }
}

pub const fn item(name: &'static str, value: i32, description: &'static str) -> EnumerationItem {
    EnumerationItem { name, value, description }
}

/// Type of a variable, and so which `fmi2Get*` / `fmi2Set*` family accesses it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ValueType {
    Real,
    Integer,
    Boolean,
    /// Accessed as Integer; the type lists the legal values.
    Enumeration(&'static EnumerationType),
}

/// A start value (Enumerations use `Integer`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// One `ScalarVariable`; `B` says what it is.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable<B> {
    pub name: String,
    /// Equal to the variable's index in its table.
    pub value_reference: u32,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub value_type: ValueType,
    /// A unit of the FMU's [`ModelInfo::units`].
    pub unit: Option<&'static str>,
    /// A display unit of that unit (filled in by [`Variables::new`] from
    /// [`ModelInfo::units`]).
    pub display_unit: Option<&'static str>,
    /// Smallest legal value (inclusive) where there is one.
    pub min: Option<f64>,
    /// Largest legal value (inclusive) where there is one.
    pub max: Option<f64>,
    /// `nominal` attribute (Real only): the typical magnitude, declared for the
    /// continuous states (`fmi2GetNominalsOfContinuousStates` returns the same).
    pub nominal: Option<f64>,
    pub start: Option<Start>,
    pub description: String,
    pub binding: B,
    /// `derivative` attribute: the value reference of the state this is `der()` of.
    pub derivative_of: Option<u32>,
    /// `ModelStructure/Outputs` entry (outputs only).
    pub output_dependencies: Option<Dependencies>,
    /// `ModelStructure/Derivatives` entry (derivatives only).
    pub derivative_dependencies: Option<Dependencies>,
    /// `ModelStructure/InitialUnknowns` entry.
    pub initial_dependencies: Option<Dependencies>,
    /// FMI 3.0: a clocked variable of the FMU's input clock (`clocks` attribute,
    /// [`ModelInfo::sample_clock`]): set before and read after its activations.
    pub clocked: bool,
}

/// Whom an unknown depends on, in `ModelStructure`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Dependencies {
    /// On every known (the `dependencies` attribute is omitted).
    All,
    /// On exactly these value references (ascending; may be empty).
    Only(Vec<u32>),
}

/// A `UnitDefinitions/Unit`: SI base-unit exponents, `factor`, one display unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    pub name: &'static str,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
    pub factor: f64,
    /// `(name, factor)`: value in display unit = factor * value in `name`.
    pub display_unit: Option<(&'static str, f64)>,
}

/// `LogCategories`: the names `fmi2SetDebugLogging` accepts, with descriptions
/// (the same for every FMU).
pub static LOG_CATEGORIES: [(&str, &str); 7] = [
    ("logEvents", "Instantiation, initialization, parameter changes, resets and termination"),
    ("logStatusWarning", "Calls that return fmi2Warning"),
    ("logStatusDiscard", "Calls that return fmi2Discard"),
    ("logStatusError", "Calls that return fmi2Error, with the reason"),
    ("logStatusFatal", "Calls that return fmi2Fatal"),
    ("logStatusPending", "Calls that return fmi2Pending"),
    ("logAll", "Every category above"),
];

/// The log categories, as the runtime needs them.
pub fn log_categories() -> &'static [(&'static str, &'static str)] {
    &LOG_CATEGORIES
}

/// `DefaultExperiment`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
}

/// What makes one FMU: its identity, interfaces and the functions that build its table.
pub struct ModelInfo<B: 'static> {
    /// `modelIdentifier`: the shared library's base name inside the `.fmu`.
    pub model_identifier: &'static str,
    pub description: &'static str,
    /// Whether the FMU exists in FMI 2.0 too (false: an FMI 3.0 FMU only,
    /// whose FMI 2.0 description and GUID are empty).
    pub fmi2: bool,
    /// Whether `<CoSimulation>` is offered.
    pub co_simulation: bool,
    /// Whether `<ModelExchange>` is offered.
    pub model_exchange: bool,
    /// FMI 3.0 Scheduled Execution: the constant interval (s) of the FMU's
    /// input clock, if the FMU offers `<ScheduledExecution>`
    /// (`crate::description::clock`).
    pub sample_clock: Option<f64>,
    pub default_experiment: DefaultExperiment,
    /// Every unit a variable may use (`UnitDefinitions` lists those used).
    pub units: &'static [Unit],
    /// Hand-written FMI 3.0 descriptions of whole arrays, by base name
    /// (`crate::description::arrays::array_description`).
    pub array_descriptions: &'static [(&'static str, &'static str)],
    /// Appends the variables (in value-reference order).
    pub build: fn(&mut Table<B>),
    /// `ModelStructure` entries of one variable, given the whole table.
    pub structure: fn(&[Variable<B>], &Variable<B>) -> Structure,
}

/// The `ModelStructure` entries of one variable.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Structure {
    pub output: Option<Dependencies>,
    pub derivative: Option<Dependencies>,
    pub initial: Option<Dependencies>,
}

/// One FMU's complete table of variables, with its look-ups.
pub struct Variables<B: 'static> {
    pub info: &'static ModelInfo<B>,
    list: Vec<Variable<B>>,
    by_name: HashMap<String, u32>,
    /// How many variables carry a `derivative` attribute (Model Exchange's `nx`).
    n_continuous_states: usize,
}

impl<B: Copy + PartialEq> Variables<B> {
    /// Builds the table of `info`, its display units and its `ModelStructure`.
    pub fn new(info: &'static ModelInfo<B>) -> Variables<B> {
        let mut table = Table(Vec::new());
        (info.build)(&mut table);
        let mut list = table.0;
        let structures: Vec<Structure> = list.iter().map(|v| (info.structure)(&list, v)).collect();
        for (v, s) in list.iter_mut().zip(structures) {
            v.display_unit = v.unit.and_then(|unit| display_unit_of(info.units, unit));
            v.output_dependencies = s.output;
            v.derivative_dependencies = s.derivative;
            v.initial_dependencies = s.initial;
        }
        let by_name = list.iter().map(|v| (v.name.clone(), v.value_reference)).collect();
        let n_continuous_states = list.iter().filter(|v| v.derivative_of.is_some()).count();
        Variables { info, list, by_name, n_continuous_states }
    }

    pub fn all(&self) -> &[Variable<B>] {
        &self.list
    }

    pub fn len(&self) -> usize {
        self.list.len()
    }

    pub fn is_empty(&self) -> bool {
        self.list.is_empty()
    }

    /// O(1): value references are dense.
    pub fn by_value_reference(&self, vr: u32) -> Option<&Variable<B>> {
        self.list.get(usize::try_from(vr).ok()?)
    }

    pub fn by_name(&self, name: &str) -> Option<&Variable<B>> {
        self.by_value_reference(*self.by_name.get(name)?)
    }

    pub fn by_binding(&self, binding: B) -> Option<&Variable<B>> {
        self.list.iter().find(|v| v.binding == binding)
    }

    /// The enumeration types the variables use, in order of first use.
    pub fn enumeration_types(&self) -> Vec<&'static EnumerationType> {
        let mut types: Vec<&'static EnumerationType> = Vec::new();
        for v in &self.list {
            if let ValueType::Enumeration(ty) = v.value_type {
                if !types.iter().any(|t| std::ptr::eq(*t, ty)) {
                    types.push(ty);
                }
            }
        }
        types
    }

    /// The units the variables use, in the order of [`ModelInfo::units`].
    pub fn units(&self) -> Vec<&'static Unit> {
        self.info.units.iter().filter(|u| self.list.iter().any(|v| v.unit == Some(u.name))).collect()
    }

    /// The number of continuous states (Model Exchange's `nx`; 0 for Co-Simulation only).
    pub fn n_continuous_states(&self) -> usize {
        self.n_continuous_states
    }

    /// The continuous states (Model Exchange): the variables some `der()` names, in derivative order.
    pub fn continuous_states(&self) -> Vec<&Variable<B>> {
        self.list.iter().filter_map(|v| v.derivative_of).filter_map(|vr| self.by_value_reference(vr)).collect()
    }
}

/// The value references of the variables in `table` whose binding passes `keep`.
pub fn value_references_where<B>(table: &[Variable<B>], mut keep: impl FnMut(&Variable<B>) -> bool) -> Vec<u32> {
    table.iter().filter(|v| keep(v)).map(|v| v.value_reference).collect()
}

fn display_unit_of(units: &'static [Unit], unit: &str) -> Option<&'static str> {
    units.iter().find(|u| u.name == unit).and_then(|u| u.display_unit).map(|(name, _)| name)
}

/// Appends variables, numbering them in order; one method per kind of variable.
pub struct Table<B>(Vec<Variable<B>>);

/// `(causality, variability, initial)` of one kind of variable.
type Kind = (Causality, Variability, Option<Initial>);

impl<B: Copy + PartialEq> Table<B> {
    pub fn push(&mut self, name: String, kind: Kind, value_type: ValueType, binding: B) -> &mut Variable<B> {
        let value_reference = u32::try_from(self.0.len()).expect("fewer than 2^32 variables");
        let (causality, variability, initial) = kind;
        self.0.push(Variable {
            name,
            value_reference,
            causality,
            variability,
            initial,
            value_type,
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            nominal: None,
            start: None,
            description: String::new(),
            binding,
            derivative_of: None,
            output_dependencies: None,
            derivative_dependencies: None,
            initial_dependencies: None,
            clocked: false,
        });
        self.0.last_mut().expect("just pushed")
    }

    /// The variables so far.
    pub fn variables(&self) -> &[Variable<B>] {
        &self.0
    }

    /// The variable with `binding`, to add attributes after a group was appended.
    pub fn by_binding_mut(&mut self, binding: B) -> Option<&mut Variable<B>> {
        self.0.iter_mut().find(|v| v.binding == binding)
    }

    /// The independent variable `time` (value reference 0 in every FMU).
    pub fn time(&mut self, binding: B) -> &mut Variable<B> {
        let independent = (Causality::Independent, Variability::Continuous, None);
        self.push("time".into(), independent, ValueType::Real, binding)
            .with_unit("s")
            .with_description("Simulation time")
    }

    /// Fixed before initialization, start value exact.
    pub fn parameter(
        &mut self,
        name: impl Into<String>,
        value_type: ValueType,
        start: Start,
        binding: B,
    ) -> &mut Variable<B> {
        let kind = (Causality::Parameter, Variability::Fixed, Some(Initial::Exact));
        self.push(name.into(), kind, value_type, binding).with_start(start)
    }

    /// Continuous Real input, start 0. No `initial`: FMI 2.0 forbids it on inputs.
    pub fn input(&mut self, name: impl Into<String>, binding: B) -> &mut Variable<B> {
        let kind = (Causality::Input, Variability::Continuous, None);
        self.push(name.into(), kind, ValueType::Real, binding).with_start(Start::Real(0.0))
    }

    /// Continuous Real output, calculated by the runtime during initialization.
    pub fn output(&mut self, name: impl Into<String>, binding: B) -> &mut Variable<B> {
        let kind = (Causality::Output, Variability::Continuous, Some(Initial::Calculated));
        self.push(name.into(), kind, ValueType::Real, binding)
    }

    /// Continuous Real output whose start value is exact (FMI 2.0 §2.2.7, FMI
    /// 3.0 §2.4.7.4: settable in Instantiated and Initialization Mode, the
    /// variable's value when initialization ends): a state that starts where
    /// the importer says.
    pub fn exact_output(&mut self, name: impl Into<String>, start: f64, binding: B) -> &mut Variable<B> {
        let kind = (Causality::Output, Variability::Continuous, Some(Initial::Exact));
        self.push(name.into(), kind, ValueType::Real, binding).with_start(Start::Real(start))
    }

    /// FMI 3.0 clocked Real input of the input clock: discrete, start 0.
    pub fn clocked_input(&mut self, name: impl Into<String>, binding: B) -> &mut Variable<B> {
        let kind = (Causality::Input, Variability::Discrete, None);
        let v = self.push(name.into(), kind, ValueType::Real, binding).with_start(Start::Real(0.0));
        v.clocked = true;
        v
    }

    /// FMI 3.0 clocked Real output of the input clock: discrete, calculated.
    pub fn clocked_output(&mut self, name: impl Into<String>, binding: B) -> &mut Variable<B> {
        let kind = (Causality::Output, Variability::Discrete, Some(Initial::Calculated));
        let v = self.push(name.into(), kind, ValueType::Real, binding);
        v.clocked = true;
        v
    }

    /// Discrete Integer output, calculated by the runtime during initialization.
    pub fn discrete_output(&mut self, name: impl Into<String>, binding: B) -> &mut Variable<B> {
        let kind = (Causality::Output, Variability::Discrete, Some(Initial::Calculated));
        self.push(name.into(), kind, ValueType::Integer, binding)
    }

    /// `der(state)`: a continuous local variable with the `derivative` attribute.
    pub fn derivative(&mut self, of: u32, name: impl Into<String>, binding: B) -> &mut Variable<B> {
        let kind = (Causality::Local, Variability::Continuous, Some(Initial::Calculated));
        let v = self.push(name.into(), kind, ValueType::Real, binding);
        v.derivative_of = Some(of);
        v
    }

    /// Real calculated parameter: fixed, computed from the parameters.
    pub fn calculated(&mut self, name: impl Into<String>, binding: B) -> &mut Variable<B> {
        let kind = (Causality::CalculatedParameter, Variability::Fixed, Some(Initial::Calculated));
        self.push(name.into(), kind, ValueType::Real, binding)
    }
}

/// Setters for the optional attributes, chained after a `Table` method.
impl<B> Variable<B> {
    pub fn with_unit(&mut self, unit: &'static str) -> &mut Self {
        self.unit = Some(unit);
        self
    }

    pub fn with_optional_unit(&mut self, unit: Option<&'static str>) -> &mut Self {
        match unit {
            Some(unit) => self.with_unit(unit),
            None => self,
        }
    }

    pub fn with_start(&mut self, start: Start) -> &mut Self {
        self.start = Some(start);
        self
    }

    pub fn with_min(&mut self, min: f64) -> &mut Self {
        self.min = Some(min);
        self
    }

    pub fn with_max(&mut self, max: f64) -> &mut Self {
        self.max = Some(max);
        self
    }

    pub fn with_nominal(&mut self, nominal: f64) -> &mut Self {
        self.nominal = Some(nominal);
        self
    }

    pub fn with_description(&mut self, description: impl Into<String>) -> &mut Self {
        self.description = description.into();
        self
    }

    /// Makes the variable a clocked variable of the FMU's input clock (FMI 3.0).
    pub fn clocked(&mut self) -> &mut Self {
        self.clocked = true;
        self
    }
}

/// `"Lateral cyclic"` → `"lateral cyclic"`.
pub fn lowercase_first(text: &str) -> String {
    let mut chars = text.chars();
    match chars.next() {
        Some(first) => first.to_lowercase().chain(chars).collect(),
        None => String::new(),
    }
}

//! The building blocks of a model's one table of variables: names, value
//! references, causality, variability, types, units, start values,
//! dimensions, clocks and what each variable is to the model (its binding
//! `B`, an enum of the model's own that it matches on). The runtime
//! dispatches on the table, and both editions' `modelDescription.xml` and the
//! FMU's documentation are generated from it: one source of truth.
//!
//! A table lists *scalars and arrays*:
//! - a variable of both editions is an FMI 2.0 scalar; a run of them named
//!   `base[i]` / `base[i,j]` is one FMI 3.0 array ([`crate::arrays`]), so an
//!   FMU keeps its FMI 2.0 names and value references and gains arrays in 3.0;
//! - a variable of one edition only ([`Editions`]) may use what only that
//!   edition has: FMI 3.0's Float32, Int8 … UInt64, Binary and Clock types,
//!   structural parameters, and arrays whose [`Dimension`]s are fixed or set by
//!   a structural parameter.

use std::collections::HashMap;
use std::sync::OnceLock;

/// `causality` (FMI 2.0 §2.2.7, FMI 3.0 §2.4.7.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    /// FMI 3.0 only: a parameter that sets the size of arrays (§2.4.7.4).
    StructuralParameter,
    Input,
    Output,
    Local,
    Independent,
}

impl Causality {
    /// Whether values of this causality are parameters an importer may set.
    pub fn is_parameter(self) -> bool {
        matches!(self, Causality::Parameter | Causality::StructuralParameter)
    }
}

/// `variability`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// `initial`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// Which editions of FMI a variable exists in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Editions {
    Both,
    Fmi2Only,
    Fmi3Only,
}

impl Editions {
    pub fn has_fmi2(self) -> bool {
        self != Editions::Fmi3Only
    }
    pub fn has_fmi3(self) -> bool {
        self != Editions::Fmi2Only
    }
}

/// One item of an enumeration type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EnumerationItem {
    pub name: &'static str,
    pub value: i32,
    pub description: &'static str,
}

/// A `TypeDefinitions` enumeration (FMI 2.0 `SimpleType/Enumeration`, FMI 3.0 `EnumerationType`).
#[derive(Debug, PartialEq, Eq)]
pub struct EnumerationType {
    pub name: &'static str,
    pub description: &'static str,
    pub items: &'static [EnumerationItem],
}

impl EnumerationType {
    /// The item with this value: the runtime's check of a set.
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

/// An enumeration item, for `static` tables of items.
pub const fn item(name: &'static str, value: i32, description: &'static str) -> EnumerationItem {
    EnumerationItem { name, value, description }
}

/// The type of a variable, and so which `fmi2Get*` / `fmi3Get*` functions access it.
/// FMI 2.0 knows `Real` (Float64), `Integer` (Int32), `Boolean`, `String` and
/// `Enumeration`; the other types exist in FMI 3.0 only.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ValueType {
    /// FMI 2.0 Real, FMI 3.0 Float64.
    Real,
    Float32,
    Int8,
    UInt8,
    Int16,
    UInt16,
    /// FMI 2.0 Integer, FMI 3.0 Int32.
    Integer,
    UInt32,
    Int64,
    UInt64,
    Boolean,
    String,
    /// FMI 3.0 only.
    Binary,
    /// FMI 2.0: accessed as Integer; FMI 3.0: as Int64. The type lists the legal values.
    Enumeration(&'static EnumerationType),
    /// FMI 3.0 only: a clock ([`ClockAttributes`]).
    Clock,
}

impl ValueType {
    /// The FMI 3.0 element name (`Float64`, `Int32`, `Enumeration`, …).
    pub fn fmi3_name(self) -> &'static str {
        match self {
            ValueType::Real => "Float64",
            ValueType::Float32 => "Float32",
            ValueType::Int8 => "Int8",
            ValueType::UInt8 => "UInt8",
            ValueType::Int16 => "Int16",
            ValueType::UInt16 => "UInt16",
            ValueType::Integer => "Int32",
            ValueType::UInt32 => "UInt32",
            ValueType::Int64 => "Int64",
            ValueType::UInt64 => "UInt64",
            ValueType::Boolean => "Boolean",
            ValueType::String => "String",
            ValueType::Binary => "Binary",
            ValueType::Enumeration(_) => "Enumeration",
            ValueType::Clock => "Clock",
        }
    }

    /// The FMI 2.0 element name, if the type exists in FMI 2.0.
    pub fn fmi2_name(self) -> Option<&'static str> {
        match self {
            ValueType::Real => Some("Real"),
            ValueType::Integer => Some("Integer"),
            ValueType::Boolean => Some("Boolean"),
            ValueType::String => Some("String"),
            ValueType::Enumeration(_) => Some("Enumeration"),
            _ => None,
        }
    }

    /// Whether values are numbers with a magnitude (`min`, `max` apply).
    pub fn is_numeric(self) -> bool {
        !matches!(self, ValueType::Boolean | ValueType::String | ValueType::Binary | ValueType::Clock)
    }

    /// Whether this is Float32 or Float64 (the types with `unit`, `nominal`, derivatives).
    pub fn is_float(self) -> bool {
        matches!(self, ValueType::Real | ValueType::Float32)
    }
}

/// A start value. Enumerations use `Integer`; the FMI 3.0 integer types
/// narrower than 64 bits use `Integer` or `Int64` (checked against the type's range).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    Real(f64),
    Float32(f32),
    Integer(i32),
    Int64(i64),
    UInt64(u64),
    Boolean(bool),
    String(&'static str),
    Binary(&'static [u8]),
}

/// One extent of an FMI 3.0 array (§2.4.7.5 `<Dimension>`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dimension {
    Fixed(usize),
    /// Set by the structural parameter with this value reference.
    Parameter(u32),
}

/// `intervalVariability` of a clock (FMI 3.0 §2.4.7.5.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IntervalVariability {
    Constant,
    Fixed,
    Tunable,
    Changing,
    Countdown,
    Triggered,
}

impl IntervalVariability {
    pub fn name(self) -> &'static str {
        match self {
            IntervalVariability::Constant => "constant",
            IntervalVariability::Fixed => "fixed",
            IntervalVariability::Tunable => "tunable",
            IntervalVariability::Changing => "changing",
            IntervalVariability::Countdown => "countdown",
            IntervalVariability::Triggered => "triggered",
        }
    }

    /// Whether the clock ticks on a time grid the importer knows.
    pub fn is_time_based(self) -> bool {
        self != IntervalVariability::Triggered
    }
}

/// The attributes of a `<Clock>` (FMI 3.0 §2.4.7.5.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClockAttributes {
    pub interval_variability: IntervalVariability,
    /// `intervalDecimal`: the interval of a constant clock (s).
    pub interval: Option<f64>,
    /// `shiftDecimal` (s).
    pub shift: Option<f64>,
    /// `priority`: Scheduled Execution's order among clocks (0 is the highest).
    pub priority: Option<u32>,
    /// `canBeDeactivated`.
    pub can_be_deactivated: bool,
}

/// One variable of the table; `B` says what it is to the model.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable<B> {
    pub name: String,
    pub value_reference: u32,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub value_type: ValueType,
    pub editions: Editions,
    /// A unit of the FMU's [`ModelInfo::units`].
    pub unit: Option<&'static str>,
    /// A display unit of that unit: its first, filled in by [`Variables::new`],
    /// unless [`Variable::with_display_unit`] chose one or none.
    pub display_unit: Option<&'static str>,
    /// Whether [`Variable::with_display_unit`] chose the display unit.
    pub display_unit_chosen: bool,
    /// Smallest legal value (inclusive), numeric types.
    pub min: Option<f64>,
    /// Largest legal value (inclusive), numeric types.
    pub max: Option<f64>,
    /// `nominal` (floats): the typical magnitude.
    pub nominal: Option<f64>,
    /// The start value of a scalar.
    pub start: Option<Start>,
    /// The start values of an array of this table (row-major; one value
    /// repeated for every element when it has one).
    pub array_start: Vec<Start>,
    pub description: String,
    pub binding: B,
    /// `derivative`: the value reference of the state this is `der()` of.
    pub derivative_of: Option<u32>,
    /// FMI 3.0 `reinit`: the state may jump at events.
    pub reinit: bool,
    /// The extents of an array of one edition (empty: a scalar).
    pub dimensions: Vec<Dimension>,
    /// FMI 3.0 `clocks`: the clocks whose ticks this variable changes at.
    pub clocks: Vec<u32>,
    /// A clock's attributes (`value_type` = Clock).
    pub clock: Option<ClockAttributes>,
    /// Whether the variable is an event indicator (FMI 3.0 `<EventIndicator>`).
    pub event_indicator: bool,
    /// FMI 3.0 `<Alias>` elements: other names of this variable.
    pub aliases: Vec<Alias>,
    /// `ModelStructure` entries (filled in by [`Variables::new`] from [`ModelInfo::structure`]).
    pub output_dependencies: Option<Dependencies>,
    pub derivative_dependencies: Option<Dependencies>,
    pub initial_dependencies: Option<Dependencies>,
}

impl<B> Variable<B> {
    /// Whether this is an array of one edition (has [`Dimension`]s).
    pub fn is_array(&self) -> bool {
        !self.dimensions.is_empty()
    }

    /// Whether the variable is a continuous-time state derivative.
    pub fn is_derivative(&self) -> bool {
        self.derivative_of.is_some()
    }
}

/// Another name of a variable in FMI 3.0 (FMI 3.0.2 §2.4.7.3 Alias variables): the
/// same value reference, a name unique among all variables and aliases, its
/// own description and, for floats, its own display unit. FMI 2.0 has no such
/// element (its aliases are variables sharing a value reference), so the
/// FMI 2.0 description does not list it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Alias {
    pub name: &'static str,
    pub description: &'static str,
    /// A display unit of the variable's unit.
    pub display_unit: Option<&'static str>,
}

/// Whom an unknown depends on, in `ModelStructure`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Dependencies {
    /// On every known (the `dependencies` attribute is omitted).
    All,
    /// On exactly these value references (ascending; may be empty).
    Only(Vec<u32>),
}

/// The SI base-unit exponents of a unit and its conversion to them
/// (FMI 2.0 §2.2.2, FMI 3.0 §2.4.3): value in SI = `factor` · value + `offset`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BaseUnit {
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub k: i32,
    pub mol: i32,
    pub cd: i32,
    pub rad: i32,
    pub factor: f64,
    pub offset: f64,
}

impl BaseUnit {
    /// A dimensionless unit with factor 1.
    pub const ONE: BaseUnit =
        BaseUnit { kg: 0, m: 0, s: 0, a: 0, k: 0, mol: 0, cd: 0, rad: 0, factor: 1.0, offset: 0.0 };

    /// `(attribute name, exponent)` in the schema's order.
    pub fn exponents(&self) -> [(&'static str, i32); 8] {
        [
            ("kg", self.kg),
            ("m", self.m),
            ("s", self.s),
            ("A", self.a),
            ("K", self.k),
            ("mol", self.mol),
            ("cd", self.cd),
            ("rad", self.rad),
        ]
    }
}

/// A `DisplayUnit`: value in display unit = `factor` · value + `offset`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DisplayUnit {
    pub name: &'static str,
    pub factor: f64,
    pub offset: f64,
}

/// A `UnitDefinitions/Unit`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    pub name: &'static str,
    pub base: BaseUnit,
    /// The first is the variables' `displayUnit`.
    pub display_units: &'static [DisplayUnit],
}

impl Unit {
    /// A unit of `m`, `s`, `rad` exponents and a factor (the common case), with
    /// at most one display unit.
    pub const fn simple(name: &'static str, m: i32, s: i32, rad: i32, factor: f64) -> Unit {
        Unit { name, base: BaseUnit { m, s, rad, factor, ..BaseUnit::ONE }, display_units: &[] }
    }
}

/// `LogCategories`: the names `fmi*SetDebugLogging` accepts, with descriptions.
/// The `logStatus*` categories are those of the statuses; `logEvents` the
/// life cycle; `logAll` every category.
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
    /// `stepSize`, optional in both editions (FMI 2.0.5 §2.2.5, FMI 3.0.2 §2.4.6):
    /// without it an importer chooses its own output interval.
    pub step_size: Option<f64>,
}

/// The attributes of `fmiModelDescription` that say who made the FMU.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Authorship {
    pub author: Option<&'static str>,
    /// The FMU's version (the model crate's `CARGO_PKG_VERSION`, usually).
    pub version: Option<&'static str>,
    pub license: Option<&'static str>,
    pub copyright: Option<&'static str>,
    /// `generationTool`; default: `"fmukit <version>"`.
    pub generation_tool: Option<&'static str>,
}

/// What makes one FMU's description: its identity and the functions that
/// build its table. A `static` of the model's ([`crate::Model::info`]).
pub struct ModelInfo<B: 'static> {
    /// `modelIdentifier`: the shared library's base name inside the `.fmu`.
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub authorship: Authorship,
    pub default_experiment: Option<DefaultExperiment>,
    /// Every unit a variable may use (`UnitDefinitions` lists those used).
    pub units: &'static [Unit],
    /// Hand-written FMI 3.0 descriptions of runs of scalars that form arrays,
    /// by base name ([`crate::arrays::array_description`]).
    pub array_descriptions: &'static [(&'static str, &'static str)],
    /// Appends the variables.
    pub build: fn(&mut Table<B>),
    /// `ModelStructure` entries of one variable, given the whole table.
    pub structure: fn(&[Variable<B>], &Variable<B>) -> Structure,
    /// The magic that opens this FMU's serialized FMU states (8 bytes).
    pub state_magic: [u8; 8],
    /// The version of this FMU's serialized FMU-state layout (bump on any change).
    pub state_version: u32,
    /// Co-Simulation: `canHandleVariableCommunicationStepSize`.
    pub variable_step_size: bool,
    /// The FMU's `documentation/index.html`: its title and hand-written parts.
    pub documentation: Documentation,
    /// Files packed into the FMU's `resources/` folder: `(name, contents)`.
    pub resources: &'static [(&'static str, &'static [u8])],
    /// The description, built once with the capabilities of the FMU's registration.
    pub(crate) cache: OnceLock<Result<crate::description::Description<B>, String>>,
}

/// The magic of serialized FMU states unless a model chooses its own.
pub const FMUKIT_STATE_MAGIC: [u8; 8] = *b"FMUKIT\0\0";

impl<B: 'static> ModelInfo<B> {
    /// A model called `model_identifier`, described by `description`, whose
    /// table `build` appends. Everything else takes its default; change it with
    /// the `with_*` functions (all `const`, for a `static`).
    pub const fn new(model_identifier: &'static str, description: &'static str, build: fn(&mut Table<B>)) -> Self {
        ModelInfo {
            model_identifier,
            description,
            authorship: Authorship {
                author: None,
                version: None,
                license: None,
                copyright: None,
                generation_tool: None,
            },
            default_experiment: None,
            units: &[],
            array_descriptions: &[],
            build,
            structure: default_structure::<B>,
            state_magic: FMUKIT_STATE_MAGIC,
            state_version: 1,
            variable_step_size: true,
            documentation: Documentation { title: "", introduction: "", fmi3_introduction: "" },
            resources: &[],
            cache: OnceLock::new(),
        }
    }

    pub const fn with_default_experiment(mut self, start_time: f64, stop_time: f64, step_size: f64) -> Self {
        self.default_experiment = Some(DefaultExperiment { start_time, stop_time, step_size: Some(step_size) });
        self
    }

    /// A `DefaultExperiment` without `stepSize`.
    pub const fn with_default_start_and_stop(mut self, start_time: f64, stop_time: f64) -> Self {
        self.default_experiment = Some(DefaultExperiment { start_time, stop_time, step_size: None });
        self
    }

    pub const fn with_units(mut self, units: &'static [Unit]) -> Self {
        self.units = units;
        self
    }

    pub const fn with_authorship(mut self, authorship: Authorship) -> Self {
        self.authorship = authorship;
        self
    }

    pub const fn with_array_descriptions(mut self, descriptions: &'static [(&'static str, &'static str)]) -> Self {
        self.array_descriptions = descriptions;
        self
    }

    pub const fn with_structure(mut self, structure: fn(&[Variable<B>], &Variable<B>) -> Structure) -> Self {
        self.structure = structure;
        self
    }

    pub const fn with_state_format(mut self, magic: [u8; 8], version: u32) -> Self {
        self.state_magic = magic;
        self.state_version = version;
        self
    }

    pub const fn with_variable_step_size(mut self, variable: bool) -> Self {
        self.variable_step_size = variable;
        self
    }

    pub const fn with_documentation(mut self, documentation: Documentation) -> Self {
        self.documentation = documentation;
        self
    }

    pub const fn with_resources(mut self, resources: &'static [(&'static str, &'static [u8])]) -> Self {
        self.resources = resources;
        self
    }
}

/// The hand-written parts of an FMU's `documentation/index.html` (HTML);
/// the variable tables are generated from the table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Documentation {
    /// After the model identifier in the page's heading (may be empty).
    pub title: &'static str,
    /// The introduction of both editions' pages.
    pub introduction: &'static str,
    /// What the FMI 3.0 page adds (before and after the introduction:
    /// split by the first `<h2>` of this text; may be empty).
    pub fmi3_introduction: &'static str,
}

/// The `ModelStructure` entries a table gets unless its model says otherwise:
/// every output and state derivative depends on every known, and the initial
/// unknowns are the outputs, state derivatives and calculated parameters with
/// `initial = calculated` or `approx`, each depending on every known — always
/// valid, if conservative ([`ModelInfo::with_structure`] declares less).
pub fn default_structure<B>(_table: &[Variable<B>], v: &Variable<B>) -> Structure {
    let initial_unknown = matches!(v.initial, Some(Initial::Calculated | Initial::Approx))
        && matches!(v.causality, Causality::Output | Causality::CalculatedParameter)
        || (v.derivative_of.is_some() && v.initial != Some(Initial::Exact));
    Structure {
        output: (v.causality == Causality::Output).then_some(Dependencies::All),
        derivative: v.derivative_of.map(|_| Dependencies::All),
        initial: initial_unknown.then_some(Dependencies::All),
    }
}

/// The `ModelStructure` entries of one variable.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Structure {
    pub output: Option<Dependencies>,
    pub derivative: Option<Dependencies>,
    pub initial: Option<Dependencies>,
}

/// Where a value reference leads in one edition.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Slot {
    None,
    Index(u32),
}

/// A value reference → index map: dense where the references are (the usual
/// case: O(1) without hashing), a hash map otherwise.
#[derive(Debug, Clone)]
enum Lookup {
    Dense(Vec<Slot>),
    Sparse(HashMap<u32, u32>),
}

impl Lookup {
    fn new(pairs: impl Iterator<Item = (u32, u32)> + Clone) -> Lookup {
        let (count, max) = pairs.clone().fold((0usize, 0u32), |(n, m), (vr, _)| (n + 1, m.max(vr)));
        if (max as usize) < 4 * count + 64 {
            let mut dense = vec![Slot::None; max as usize + 1];
            for (vr, index) in pairs {
                dense[vr as usize] = Slot::Index(index);
            }
            Lookup::Dense(dense)
        } else {
            Lookup::Sparse(pairs.collect())
        }
    }

    #[inline]
    fn get(&self, vr: u32) -> Option<usize> {
        match self {
            Lookup::Dense(slots) => match slots.get(vr as usize) {
                Some(Slot::Index(i)) => Some(*i as usize),
                _ => None,
            },
            Lookup::Sparse(map) => map.get(&vr).map(|&i| i as usize),
        }
    }
}

/// One FMU's complete table of variables, with its look-ups.
pub struct Variables<B: 'static> {
    pub info: &'static ModelInfo<B>,
    list: Vec<Variable<B>>,
    by_name: HashMap<String, u32>,
    /// Value reference → index in `list`, for every variable.
    by_vr: Lookup,
}

impl<B: Copy + PartialEq> Variables<B> {
    /// Builds the table of `info`, its display units and its `ModelStructure`.
    /// Panics on duplicate value references (use [`Variables::build`] for a message).
    pub fn new(info: &'static ModelInfo<B>) -> Variables<B> {
        Self::build(info).unwrap_or_else(|e| panic!("{}: {e}", info.model_identifier))
    }

    /// Builds the table of `info`, or says why it cannot be one (a value
    /// reference or a name used twice).
    pub fn build(info: &'static ModelInfo<B>) -> Result<Variables<B>, String> {
        let mut table = Table { list: Vec::new(), next_value_reference: 0 };
        (info.build)(&mut table);
        let mut list = table.list;
        let structures: Vec<Structure> = list.iter().map(|v| (info.structure)(&list, v)).collect();
        for (v, s) in list.iter_mut().zip(structures) {
            if !v.display_unit_chosen {
                v.display_unit = v.unit.and_then(|unit| display_unit_of(info.units, unit));
            }
            v.output_dependencies = s.output;
            v.derivative_dependencies = s.derivative;
            v.initial_dependencies = s.initial;
        }
        let mut by_name = HashMap::new();
        let mut seen = HashMap::new();
        for (index, v) in list.iter().enumerate() {
            if let Some(other) = seen.insert(v.value_reference, index) {
                return Err(format!(
                    "value reference {} is used by both \"{}\" and \"{}\"",
                    v.value_reference, list[other].name, v.name
                ));
            }
            if by_name.insert(v.name.clone(), v.value_reference).is_some() {
                return Err(format!("the name \"{}\" is used twice", v.name));
            }
        }
        let by_vr = Lookup::new(list.iter().enumerate().map(|(i, v)| (v.value_reference, i as u32)));
        Ok(Variables { info, list, by_name, by_vr })
    }

    pub fn by_binding(&self, binding: B) -> Option<&Variable<B>> {
        self.list.iter().find(|v| v.binding == binding)
    }
}

impl<B: 'static> Variables<B> {
    /// Every variable, in the order the table was built.
    pub fn all(&self) -> &[Variable<B>] {
        &self.list
    }

    pub fn len(&self) -> usize {
        self.list.len()
    }

    pub fn is_empty(&self) -> bool {
        self.list.is_empty()
    }

    /// The variable with value reference `vr`, whichever its edition.
    #[inline]
    pub fn by_value_reference(&self, vr: u32) -> Option<&Variable<B>> {
        self.list.get(self.by_vr.get(vr)?)
    }

    pub fn by_name(&self, name: &str) -> Option<&Variable<B>> {
        self.by_value_reference(*self.by_name.get(name)?)
    }

    /// The variables of FMI 2.0, in value-reference order.
    pub fn fmi2(&self) -> Vec<&Variable<B>> {
        let mut list: Vec<&Variable<B>> = self.list.iter().filter(|v| v.editions.has_fmi2()).collect();
        list.sort_by_key(|v| v.value_reference);
        list
    }

    /// The enumeration types the variables of `edition_filter` use, in order of first use.
    pub fn enumeration_types_where(&self, keep: impl Fn(&Variable<B>) -> bool) -> Vec<&'static EnumerationType> {
        let mut types: Vec<&'static EnumerationType> = Vec::new();
        for v in self.list.iter().filter(|v| keep(v)) {
            if let ValueType::Enumeration(ty) = v.value_type {
                if !types.iter().any(|t| std::ptr::eq(*t, ty)) {
                    types.push(ty);
                }
            }
        }
        types
    }

    /// The enumeration types every variable uses, in order of first use.
    pub fn enumeration_types(&self) -> Vec<&'static EnumerationType> {
        self.enumeration_types_where(|_| true)
    }

    /// The units the variables of `keep` use, in the order of [`ModelInfo::units`].
    pub fn units_where(&self, keep: impl Fn(&Variable<B>) -> bool) -> Vec<&'static Unit> {
        self.info.units.iter().filter(|u| self.list.iter().any(|v| keep(v) && v.unit == Some(u.name))).collect()
    }

    /// The units every variable uses, in the order of [`ModelInfo::units`].
    pub fn units(&self) -> Vec<&'static Unit> {
        self.units_where(|_| true)
    }

    /// The state derivatives (`der()` variables), in table order.
    pub fn derivatives(&self) -> impl Iterator<Item = &Variable<B>> {
        self.list.iter().filter(|v| v.derivative_of.is_some())
    }

    /// The number of scalar continuous states of a table without arrays of
    /// states (with them, the number depends on structural parameters:
    /// see [`crate::Instance`]).
    pub fn n_continuous_states(&self) -> usize {
        self.derivatives().count()
    }

    /// The continuous states: the variables some `der()` names, in derivative order.
    pub fn continuous_states(&self) -> Vec<&Variable<B>> {
        self.continuous_states_inner()
    }

    fn continuous_states_inner(&self) -> Vec<&Variable<B>> {
        self.derivatives().filter_map(|v| v.derivative_of).filter_map(|vr| self.by_value_reference(vr)).collect()
    }

    /// The event indicators, in table order.
    pub fn event_indicators(&self) -> impl Iterator<Item = &Variable<B>> {
        self.list.iter().filter(|v| v.event_indicator)
    }

    /// The clocks (FMI 3.0), in table order.
    pub fn clocks(&self) -> impl Iterator<Item = &Variable<B>> {
        self.list.iter().filter(|v| v.value_type == ValueType::Clock)
    }
}

/// The value references of the variables in `table` that pass `keep`.
pub fn value_references_where<B>(table: &[Variable<B>], mut keep: impl FnMut(&Variable<B>) -> bool) -> Vec<u32> {
    table.iter().filter(|v| keep(v)).map(|v| v.value_reference).collect()
}

fn display_unit_of(units: &'static [Unit], unit: &str) -> Option<&'static str> {
    units.iter().find(|u| u.name == unit).and_then(|u| u.display_units.first()).map(|d| d.name)
}

/// Appends variables; each gets the next free value reference unless it is
/// given its own ([`Table::at`]). One method per common kind of variable;
/// [`Table::push`] for any other.
pub struct Table<B> {
    list: Vec<Variable<B>>,
    next_value_reference: u32,
}

/// `(causality, variability, initial)` of one kind of variable.
pub type Kind = (Causality, Variability, Option<Initial>);

impl<B: Copy + PartialEq> Table<B> {
    /// The next variable gets value reference `vr` (and those after it `vr + 1`, …).
    pub fn at(&mut self, vr: u32) -> &mut Self {
        self.next_value_reference = vr;
        self
    }

    pub fn push(&mut self, name: impl Into<String>, kind: Kind, value_type: ValueType, binding: B) -> &mut Variable<B> {
        let value_reference = self.next_value_reference;
        self.next_value_reference = value_reference.checked_add(1).expect("value references below 2^32 - 1");
        let (causality, variability, initial) = kind;
        self.list.push(Variable {
            name: name.into(),
            value_reference,
            causality,
            variability,
            initial,
            value_type,
            editions: Editions::Both,
            unit: None,
            display_unit: None,
            display_unit_chosen: false,
            min: None,
            max: None,
            nominal: None,
            start: None,
            array_start: Vec::new(),
            description: String::new(),
            binding,
            derivative_of: None,
            reinit: false,
            dimensions: Vec::new(),
            clocks: Vec::new(),
            clock: None,
            event_indicator: false,
            aliases: Vec::new(),
            output_dependencies: None,
            derivative_dependencies: None,
            initial_dependencies: None,
        });
        self.list.last_mut().expect("just pushed")
    }

    /// The variables so far.
    pub fn variables(&self) -> &[Variable<B>] {
        &self.list
    }

    /// The variable with `binding`, to add attributes after a group was appended.
    pub fn by_binding_mut(&mut self, binding: B) -> Option<&mut Variable<B>> {
        self.list.iter_mut().find(|v| v.binding == binding)
    }

    /// The independent variable `time` (add `.with_unit("s")` when the model's units have "s").
    pub fn time(&mut self, binding: B) -> &mut Variable<B> {
        let independent = (Causality::Independent, Variability::Continuous, None);
        self.push("time", independent, ValueType::Real, binding).with_description("Simulation time")
    }

    /// A fixed parameter, start value exact.
    pub fn parameter(
        &mut self,
        name: impl Into<String>,
        value_type: ValueType,
        start: Start,
        binding: B,
    ) -> &mut Variable<B> {
        let kind = (Causality::Parameter, Variability::Fixed, Some(Initial::Exact));
        self.push(name, kind, value_type, binding).with_start(start)
    }

    /// A tunable parameter (may change in Event Mode and between steps), start value exact.
    pub fn tunable_parameter(
        &mut self,
        name: impl Into<String>,
        value_type: ValueType,
        start: Start,
        binding: B,
    ) -> &mut Variable<B> {
        let kind = (Causality::Parameter, Variability::Tunable, Some(Initial::Exact));
        self.push(name, kind, value_type, binding).with_start(start)
    }

    /// FMI 3.0: a structural parameter (tunable in Configuration Mode), start value exact.
    pub fn structural_parameter(
        &mut self,
        name: impl Into<String>,
        value_type: ValueType,
        start: Start,
        binding: B,
    ) -> &mut Variable<B> {
        let kind = (Causality::StructuralParameter, Variability::Tunable, None);
        self.push(name, kind, value_type, binding).with_start(start).only_fmi3()
    }

    /// Continuous Real input, start 0. No `initial`: FMI 2.0 forbids it on inputs.
    pub fn input(&mut self, name: impl Into<String>, binding: B) -> &mut Variable<B> {
        let kind = (Causality::Input, Variability::Continuous, None);
        self.push(name, kind, ValueType::Real, binding).with_start(Start::Real(0.0))
    }

    /// An input of any type (discrete unless Real or Float32 and `continuous`).
    pub fn typed_input(
        &mut self,
        name: impl Into<String>,
        value_type: ValueType,
        variability: Variability,
        start: Start,
        binding: B,
    ) -> &mut Variable<B> {
        self.push(name, (Causality::Input, variability, None), value_type, binding).with_start(start)
    }

    /// Continuous Real output, calculated by the model during initialization.
    pub fn output(&mut self, name: impl Into<String>, binding: B) -> &mut Variable<B> {
        let kind = (Causality::Output, Variability::Continuous, Some(Initial::Calculated));
        self.push(name, kind, ValueType::Real, binding)
    }

    /// An output of any type, calculated.
    pub fn typed_output(
        &mut self,
        name: impl Into<String>,
        value_type: ValueType,
        variability: Variability,
        binding: B,
    ) -> &mut Variable<B> {
        self.push(name, (Causality::Output, variability, Some(Initial::Calculated)), value_type, binding)
    }

    /// A continuous Real output whose start value the importer may set before
    /// initialization (`initial = exact`): a state with its initial value.
    pub fn state_output(&mut self, name: impl Into<String>, start: f64, binding: B) -> &mut Variable<B> {
        let kind = (Causality::Output, Variability::Continuous, Some(Initial::Exact));
        self.push(name, kind, ValueType::Real, binding).with_start(Start::Real(start))
    }

    /// Discrete Integer output, calculated by the model during initialization.
    pub fn discrete_output(&mut self, name: impl Into<String>, binding: B) -> &mut Variable<B> {
        let kind = (Causality::Output, Variability::Discrete, Some(Initial::Calculated));
        self.push(name, kind, ValueType::Integer, binding)
    }

    /// A continuous local variable whose start value is exact (a state that is not an output).
    pub fn state_local(&mut self, name: impl Into<String>, start: f64, binding: B) -> &mut Variable<B> {
        let kind = (Causality::Local, Variability::Continuous, Some(Initial::Exact));
        self.push(name, kind, ValueType::Real, binding).with_start(Start::Real(start))
    }

    /// `der(state)`: a continuous local variable with the `derivative` attribute.
    pub fn derivative(&mut self, of: u32, name: impl Into<String>, binding: B) -> &mut Variable<B> {
        let kind = (Causality::Local, Variability::Continuous, Some(Initial::Calculated));
        let v = self.push(name, kind, ValueType::Real, binding);
        v.derivative_of = Some(of);
        v
    }

    /// Real calculated parameter: fixed, computed from the parameters.
    pub fn calculated(&mut self, name: impl Into<String>, binding: B) -> &mut Variable<B> {
        let kind = (Causality::CalculatedParameter, Variability::Fixed, Some(Initial::Calculated));
        self.push(name, kind, ValueType::Real, binding)
    }

    /// A constant (`variability = constant`, a local with its value as start).
    pub fn constant(
        &mut self,
        name: impl Into<String>,
        value_type: ValueType,
        value: Start,
        binding: B,
    ) -> &mut Variable<B> {
        let kind = (Causality::Local, Variability::Constant, None);
        self.push(name, kind, value_type, binding).with_start(value)
    }

    /// FMI 3.0: a clock of `causality` (input or output).
    pub fn clock(
        &mut self,
        name: impl Into<String>,
        causality: Causality,
        clock: ClockAttributes,
        binding: B,
    ) -> &mut Variable<B> {
        let v = self.push(name, (causality, Variability::Discrete, None), ValueType::Clock, binding).only_fmi3();
        v.clock = Some(clock);
        v
    }
}

/// Setters for the optional attributes, chained after a `Table` method.
impl<B> Variable<B> {
    pub fn with_unit(&mut self, unit: &'static str) -> &mut Self {
        self.unit = Some(unit);
        self
    }

    /// The display unit (a display unit of the variable's unit), or none: the
    /// variable is displayed in its unit (default: the unit's first display unit).
    pub fn with_display_unit(&mut self, display_unit: Option<&'static str>) -> &mut Self {
        self.display_unit = display_unit;
        self.display_unit_chosen = true;
        self
    }

    /// FMI 3.0: another name of this variable ([`Alias`]).
    pub fn with_alias(
        &mut self,
        name: &'static str,
        description: &'static str,
        display_unit: Option<&'static str>,
    ) -> &mut Self {
        self.aliases.push(Alias { name, description, display_unit });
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

    pub fn with_initial(&mut self, initial: Option<Initial>) -> &mut Self {
        self.initial = initial;
        self
    }

    pub fn with_variability(&mut self, variability: Variability) -> &mut Self {
        self.variability = variability;
        self
    }

    /// The variable exists in FMI 3.0 only.
    pub fn only_fmi3(&mut self) -> &mut Self {
        self.editions = Editions::Fmi3Only;
        self
    }

    /// The variable exists in FMI 2.0 only.
    pub fn only_fmi2(&mut self) -> &mut Self {
        self.editions = Editions::Fmi2Only;
        self
    }

    /// FMI 3.0 only: an array of these extents, with its start values
    /// (row-major; one value for all elements, or none).
    pub fn with_dimensions(&mut self, dimensions: &[Dimension], start: &[Start]) -> &mut Self {
        self.dimensions = dimensions.to_vec();
        self.array_start = start.to_vec();
        self.start = None;
        self.only_fmi3()
    }

    /// FMI 3.0 only: changes at the ticks of these clocks.
    pub fn with_clocks(&mut self, clocks: &[u32]) -> &mut Self {
        self.clocks = clocks.to_vec();
        self.only_fmi3()
    }

    /// The state may jump at events (FMI 3.0 `reinit`).
    pub fn with_reinit(&mut self) -> &mut Self {
        self.reinit = true;
        self
    }

    /// The variable is an event indicator (its value crossing zero is a state event).
    pub fn as_event_indicator(&mut self) -> &mut Self {
        self.event_indicator = true;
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

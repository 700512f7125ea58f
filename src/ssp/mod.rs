//! SSP 1.0 packages (`.ssp`): a zip of `SystemStructure.ssd` (the system: FMU
//! components, their connectors and the connections between them), one `.ssv`
//! parameter set per binding, and the FMUs, all under `resources/`.
//!
//! The caller describes the system as data ([`System`]), typically built from
//! the FMUs' variable tables ([`Connector::from_variable`], [`Unit::from`]);
//! [`write_ssp`] checks it and writes the archive. The XML follows the element
//! order of the SSP 1.0 schemas in `schemas/ssp-1.0/`.
//!
//! The output is also what libcosim (the OSP master, libcosimpy) can load, which
//! constrains it beyond the standard:
//!
//! - libcosim reads elements by their literal qualified names, so the prefixes
//!   are always `ssd:`, `ssc:`, `ssv:` and `osp:`.
//! - libcosim aborts the process on `ssc:Enumeration` connectors and
//!   `ssv:Enumeration` values, and it ignores FMI Enumeration variables: neither
//!   exists in this API ([`Connector::from_variable`] skips Enumeration variables).
//! - The master's step size is the OSP annotation
//!   `osp:Algorithm/osp:FixedStepAlgorithm@baseStepSize` in `DefaultExperiment`;
//!   without it libcosim's `cosim_ssp_execution_create` crashes. It is always written.
//! - OMSimulator ignores `DefaultExperiment`'s OSP annotation and reads its master
//!   only from its own annotation in `ssd:System`:
//!   `ssc:Annotation[@type="org.openmodelica"]/oms:Annotations/oms:SimulationInformation/oms:FixedStepMaster@stepSize`.
//!   It is written with the same step, so both engines run the same system.
//! - libcosim applies only component-level `ParameterBinding`s and ignores their
//!   `prefix`: every parameter of a bound `.ssv` goes to every component that binds
//!   it, by bare name ([`ParameterFiles`]).
//! - A parameter value must have the variable's exact type (`Real` for an FMI Real,
//!   ...), or libcosim drops it with a warning; declared connectors are checked here.
//!
//! Same input, same bytes: entries in a fixed order with a fixed timestamp.

use std::collections::{HashMap, HashSet};
use std::fmt;
use std::fs::{self, File};
use std::io::{self, Write};
use std::path::{Path, PathBuf};

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use crate::description::{self, Causality, ValueType, Variable};

mod xml;
use xml::{render_ssd, render_ssv};

/// The system description's entry in the archive (the name libcosim looks for).
pub const SSD_ENTRY: &str = "SystemStructure.ssd";
/// Folder of the FMUs and parameter sets inside the archive.
pub const RESOURCES: &str = "resources";

pub const SSD_NAMESPACE: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
pub const SSC_NAMESPACE: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
pub const SSV_NAMESPACE: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
/// Namespace of the OSP (libcosim) annotations.
pub const OSP_NAMESPACE: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";
/// `type` of the annotation libcosim reads in `DefaultExperiment`.
pub const OSP_ANNOTATION_TYPE: &str = "com.opensimulationplatform";
/// Namespace of OpenModelica's OMSimulator annotations (the `targetNamespace` of
/// OMSimulator's `schema/oms.xsd`).
pub const OMS_NAMESPACE: &str = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd";
/// `type` of the annotation OMSimulator reads in `ssd:System`: it learns the
/// system's master from `oms:SimulationInformation` there and from nothing else.
pub const OMS_ANNOTATION_TYPE: &str = "org.openmodelica";
/// OMSimulator's name of its fixed-step co-simulation master (`oms-ma`).
pub const OMS_FIXED_STEP_MASTER: &str = "oms-ma";
/// `relativeTolerance` of `oms:FixedStepMaster`, required by `oms.xsd`; the
/// fixed-step master does not use it (the FMUs are stepped exactly).
pub const OMS_RELATIVE_TOLERANCE: &str = "1e-4";
/// `type` of a component that is an FMU.
pub const FMU_COMPONENT_TYPE: &str = "application/x-fmu-sharedlibrary";

const GENERATION_TOOL: &str = "heli-fmu";

/// A system of FMU components: the content of one `.ssp`.
#[derive(Debug, Clone, PartialEq)]
pub struct System {
    /// Name of the system description and of its `ssd:System`.
    pub name: String,
    pub description: Option<String>,
    /// In document order; at least one.
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    /// Values applied before initialization, in `.ssv` order.
    pub parameters: Vec<Parameter>,
    pub parameter_files: ParameterFiles,
    /// Definitions of the units connectors may reference; only the referenced
    /// ones are written (in this order).
    pub units: Vec<Unit>,
    pub experiment: Experiment,
}

/// One FMU instance.
#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    /// The element name, which libcosim uses as the instance name. Letters,
    /// digits, `_`, `-`, `.` (it names the component's `.ssv` file).
    pub name: String,
    /// The FMU on disk; packed as `resources/<file name>`, once even when
    /// several components use it.
    pub fmu_path: PathBuf,
    pub connectors: Vec<Connector>,
}

impl Component {
    /// The `source` attribute: the FMU's entry in the archive, relative to the SSD.
    pub fn source(&self) -> String {
        format!("{RESOURCES}/{}", file_name(&self.fmu_path))
    }
}

/// An FMU variable exposed by a component.
#[derive(Debug, Clone, PartialEq)]
pub struct Connector {
    /// The FMU variable's name.
    pub name: String,
    pub kind: ConnectorKind,
    pub ty: SignalType,
    /// Only for `Real`; must be one of [`System::units`].
    pub unit: Option<String>,
    pub description: Option<String>,
}

impl Connector {
    /// The connector of an FMU variable of the crate's variable table, or `None`
    /// for what an SSP for libcosim cannot carry: the independent variable and
    /// Enumeration variables.
    pub fn from_variable(v: &Variable) -> Option<Connector> {
        let kind = match v.causality {
            Causality::Parameter => ConnectorKind::Parameter,
            Causality::CalculatedParameter => ConnectorKind::CalculatedParameter,
            Causality::Input => ConnectorKind::Input,
            Causality::Output => ConnectorKind::Output,
            // The independent variable (time) and locals are not connectors.
            _ => return None,
        };
        let ty = match v.value_type {
            ValueType::Real => SignalType::Real,
            ValueType::Integer => SignalType::Integer,
            ValueType::Boolean => SignalType::Boolean,
            // Enumerations (libcosim ignores them) and the types of FMI 3.0 only.
            _ => return None,
        };
        Some(Connector {
            name: v.name.clone(),
            kind,
            ty,
            unit: if ty == SignalType::Real { v.unit.map(str::to_string) } else { None },
            description: Some(v.description.clone()).filter(|d| !d.is_empty()),
        })
    }
}

/// `kind` of a connector (SSP 1.0 also has `inout`, which FMI 2.0 variables never are).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConnectorKind {
    Input,
    Output,
    Parameter,
    CalculatedParameter,
}

/// The connector's type element (`ssc:Real`, ...).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SignalType {
    Real,
    Integer,
    Boolean,
    String,
}

/// An output (or calculated parameter) of one component feeding an input of another.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Connection {
    pub start_element: String,
    pub start_connector: String,
    pub end_element: String,
    pub end_connector: String,
}

impl Connection {
    pub fn new(start_element: &str, start_connector: &str, end_element: &str, end_connector: &str) -> Connection {
        Connection {
            start_element: start_element.to_string(),
            start_connector: start_connector.to_string(),
            end_element: end_element.to_string(),
            end_connector: end_connector.to_string(),
        }
    }
}

/// A start value of a component's parameter or input.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    pub element: String,
    pub name: String,
    pub value: Value,
}

impl Parameter {
    pub fn new(element: &str, name: &str, value: Value) -> Parameter {
        Parameter { element: element.to_string(), name: name.to_string(), value }
    }
}

/// A parameter value; its type must be the FMU variable's type.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    fn signal_type(&self) -> SignalType {
        match self {
            Value::Real(_) => SignalType::Real,
            Value::Integer(_) => SignalType::Integer,
            Value::Boolean(_) => SignalType::Boolean,
            Value::String(_) => SignalType::String,
        }
    }
}

/// How the parameter values are laid out in `.ssv` files.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ParameterFiles {
    /// `resources/<component>.ssv` for each component with parameters, bound by
    /// that component only. Works for any names.
    PerComponent,
    /// One `resources/<file name>` (e.g. `HelicopterSystem.ssv`) with bare names,
    /// bound by every component with parameters. libcosim applies each value to
    /// every binding component that has a variable of that name, so the writer
    /// refuses two values for one name and a bound component that declares a
    /// parameter or input of a name in the file without a value of its own.
    Shared(String),
}

/// A unit definition (`ssc:Unit`): exponents of the SI base units, factor, offset.
#[derive(Debug, Clone, PartialEq)]
pub struct Unit {
    pub name: String,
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

impl From<&description::Unit> for Unit {
    fn from(u: &description::Unit) -> Unit {
        Unit {
            name: u.name.to_string(),
            kg: u.base.kg,
            m: u.base.m,
            s: u.base.s,
            a: u.base.a,
            k: u.base.k,
            mol: u.base.mol,
            cd: u.base.cd,
            rad: u.base.rad,
            factor: u.base.factor,
            offset: u.base.offset,
        }
    }
}

/// `DefaultExperiment`, in seconds. libcosim uses `start` and `step` (the OSP
/// fixed-step annotation) and ignores `stop`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
}

/// The rendered package: XML texts and the FMUs to copy, by archive entry.
#[derive(Debug, Clone, PartialEq)]
pub struct Package {
    pub ssd: String,
    /// `(entry, XML)`, e.g. `("resources/A.ssv", ...)`.
    pub parameter_sets: Vec<(String, String)>,
    /// `(entry, FMU on disk)`, one per distinct FMU file.
    pub fmus: Vec<(String, PathBuf)>,
}

/// Why an `.ssp` could not be written.
#[derive(Debug)]
pub enum SspError {
    /// The system breaks a rule of SSP 1.0 or of libcosim's loader.
    Invalid(String),
    /// Reading an FMU or writing the archive failed.
    Io { path: PathBuf, source: io::Error },
    /// The zip encoder failed.
    Zip { path: PathBuf, source: zip::result::ZipError },
}

impl fmt::Display for SspError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SspError::Invalid(message) => write!(f, "invalid system: {message}"),
            SspError::Io { path, source } => write!(f, "{}: {source}", path.display()),
            SspError::Zip { path, source } => write!(f, "{}: zip: {source}", path.display()),
        }
    }
}

impl std::error::Error for SspError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            SspError::Invalid(_) => None,
            SspError::Io { source, .. } => Some(source),
            SspError::Zip { source, .. } => Some(source),
        }
    }
}

fn invalid<T>(message: String) -> Result<T, SspError> {
    Err(SspError::Invalid(message))
}

/// Writes the `.ssp` at `out`: `SystemStructure.ssd`, the `.ssv` files, then
/// the FMUs (stored, not recompressed). Written beside `out` and renamed into
/// place, so a failure never leaves a truncated package.
pub fn write_ssp(system: &System, out: &Path) -> Result<(), SspError> {
    let package = render(system)?;
    let io_error = |path: &Path| {
        let path = path.to_path_buf();
        move |source| SspError::Io { path, source }
    };
    let mut fmus = Vec::new();
    for (entry, path) in &package.fmus {
        fmus.push((entry.as_str(), fs::read(path).map_err(io_error(path))?));
    }
    if let Some(folder) = out.parent().filter(|p| !p.as_os_str().is_empty()) {
        fs::create_dir_all(folder).map_err(io_error(folder))?;
    }
    let mut partial_name = out.file_name().unwrap_or_default().to_os_string();
    partial_name.push(".partial");
    let partial = out.with_file_name(partial_name);
    let result =
        write_archive(&partial, &package, &fmus).and_then(|()| fs::rename(&partial, out).map_err(io_error(out)));
    if result.is_err() {
        // Best effort: the original error is the one worth reporting.
        let _ = fs::remove_file(&partial);
    }
    result
}

fn write_archive(path: &Path, package: &Package, fmus: &[(&str, Vec<u8>)]) -> Result<(), SspError> {
    let io_error = |source| SspError::Io { path: path.to_path_buf(), source };
    let zip_error = |source| SspError::Zip { path: path.to_path_buf(), source };
    // A fixed timestamp: the same inputs give the same archive, byte for byte.
    let text = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default());
    let binary = text.compression_method(CompressionMethod::Stored);
    let mut zip = ZipWriter::new(File::create(path).map_err(io_error)?);
    let texts = std::iter::once((SSD_ENTRY, package.ssd.as_bytes()))
        .chain(package.parameter_sets.iter().map(|(entry, xml)| (entry.as_str(), xml.as_bytes())));
    for (name, contents) in texts {
        zip.start_file(name, text).map_err(zip_error)?;
        zip.write_all(contents).map_err(io_error)?;
    }
    for (name, contents) in fmus {
        zip.start_file(*name, binary).map_err(zip_error)?;
        zip.write_all(contents).map_err(io_error)?;
    }
    let file = zip.finish().map_err(zip_error)?;
    file.sync_all().map_err(io_error)
}

/// Checks the system and renders its XML files (no file is read or written).
pub fn render(system: &System) -> Result<Package, SspError> {
    check(system)?;
    let sets = parameter_sets(system);
    let bindings: HashMap<&str, String> =
        sets.iter().flat_map(|set| set.bound_by.iter().map(move |&component| (component, set.entry.clone()))).collect();
    let ssd = render_ssd(system, &bindings).map_err(xml_error)?;
    let parameter_sets = sets
        .iter()
        .map(|set| Ok((set.entry.clone(), render_ssv(&set.name, &set.parameters).map_err(xml_error)?)))
        .collect::<Result<Vec<_>, SspError>>()?;
    let mut fmus: Vec<(String, PathBuf)> = Vec::new();
    for component in &system.components {
        let entry = component.source();
        if !fmus.iter().any(|(e, _)| *e == entry) {
            fmus.push((entry, component.fmu_path.clone()));
        }
    }
    Ok(Package { ssd, parameter_sets, fmus })
}

fn xml_error(source: io::Error) -> SspError {
    SspError::Io { path: PathBuf::from("<xml>"), source }
}

// --------------------------------------------------------------------------- checks

/// Every rule [`write_ssp`] enforces, with the first violation as the error.
pub fn check(system: &System) -> Result<(), SspError> {
    if system.name.is_empty() {
        return invalid("the system has no name".into());
    }
    if system.components.is_empty() {
        // libcosim requires ssd:Elements.
        return invalid("the system has no components".into());
    }
    let Experiment { start, stop, step } = system.experiment;
    if !(start.is_finite() && stop.is_finite() && step.is_finite() && stop > start && step > 0.0) {
        return invalid(format!(
            "experiment start {start}, stop {stop}, step {step}: need finite start < stop, step > 0"
        ));
    }

    let mut units = HashSet::new();
    for unit in &system.units {
        if unit.name.is_empty() || !units.insert(unit.name.as_str()) {
            return invalid(format!("unit {:?} is empty or defined twice", unit.name));
        }
        if !(unit.factor.is_finite() && unit.factor != 0.0 && unit.offset.is_finite()) {
            return invalid(format!("unit {}: factor {} / offset {}", unit.name, unit.factor, unit.offset));
        }
    }

    let mut components: HashMap<&str, HashMap<&str, &Connector>> = HashMap::new();
    let mut fmu_files: HashMap<String, &Path> = HashMap::new();
    for component in &system.components {
        let name = &component.name;
        if !is_safe_name(name) {
            return invalid(format!("component name {name:?}: use letters, digits, '_', '-', '.' (not first)"));
        }
        let file = file_name(&component.fmu_path);
        if !is_safe_name(&file) || !file.ends_with(".fmu") {
            return invalid(format!("component {name}: FMU file name {file:?} must be a plain name ending in .fmu"));
        }
        if let Some(other) = fmu_files.insert(file.clone(), &component.fmu_path) {
            if other != component.fmu_path {
                return invalid(format!(
                    "component {name}: {} and {} would both be {RESOURCES}/{file}",
                    other.display(),
                    component.fmu_path.display()
                ));
            }
        }
        let mut connectors = HashMap::new();
        for c in &component.connectors {
            if c.name.is_empty() || connectors.insert(c.name.as_str(), c).is_some() {
                return invalid(format!("component {name}: connector {:?} is empty or declared twice", c.name));
            }
            match (&c.unit, c.ty) {
                (None, _) => {}
                (Some(unit), SignalType::Real) if units.contains(unit.as_str()) => {}
                (Some(unit), SignalType::Real) => {
                    return invalid(format!("{name}.{}: unit {unit:?} is not among the system's units", c.name))
                }
                (Some(_), ty) => return invalid(format!("{name}.{}: a unit on a {ty:?} connector", c.name)),
            }
        }
        if components.insert(name.as_str(), connectors).is_some() {
            return invalid(format!("component {name} declared twice"));
        }
    }

    let connector = |element: &str, name: &str| -> Result<&Connector, SspError> {
        let connectors = components.get(element).ok_or_else(|| SspError::Invalid(format!("no component {element}")))?;
        connectors
            .get(name)
            .copied()
            .ok_or_else(|| SspError::Invalid(format!("component {element} has no connector {name}")))
    };
    let mut connected_inputs = HashSet::new();
    for c in &system.connections {
        let start = connector(&c.start_element, &c.start_connector)?;
        let end = connector(&c.end_element, &c.end_connector)?;
        let label = format!("{}.{} -> {}.{}", c.start_element, c.start_connector, c.end_element, c.end_connector);
        if !matches!(start.kind, ConnectorKind::Output | ConnectorKind::CalculatedParameter) {
            return invalid(format!("{label}: the start is a {:?} connector, not an output", start.kind));
        }
        if end.kind != ConnectorKind::Input {
            return invalid(format!("{label}: the end is a {:?} connector, not an input", end.kind));
        }
        if start.ty != end.ty {
            return invalid(format!("{label}: {:?} to {:?}", start.ty, end.ty));
        }
        if !connected_inputs.insert((c.end_element.as_str(), c.end_connector.as_str())) {
            return invalid(format!("{label}: the input is already connected"));
        }
    }

    let mut assigned = HashSet::new();
    for p in &system.parameters {
        let label = format!("parameter {}.{}", p.element, p.name);
        let Some(connectors) = components.get(p.element.as_str()) else {
            return invalid(format!("{label}: no component {}", p.element));
        };
        if p.name.is_empty() || !assigned.insert((p.element.as_str(), p.name.as_str())) {
            return invalid(format!("{label}: empty or given twice"));
        }
        if let Value::Real(x) = p.value {
            if !x.is_finite() {
                return invalid(format!("{label}: {x} (xs:double would allow it, libcosim cannot read it)"));
            }
        }
        if let Some(c) = connectors.get(p.name.as_str()) {
            if !matches!(c.kind, ConnectorKind::Parameter | ConnectorKind::Input) {
                return invalid(format!("{label}: a {:?} connector cannot be given a value", c.kind));
            }
            if c.ty != p.value.signal_type() {
                return invalid(format!("{label}: a {:?} value for a {:?} connector", p.value.signal_type(), c.ty));
            }
        }
    }

    if let ParameterFiles::Shared(file) = &system.parameter_files {
        if !is_safe_name(file) || !file.ends_with(".ssv") {
            return invalid(format!("parameter file {file:?} must be a plain name ending in .ssv"));
        }
        let mut values: HashMap<&str, &Value> = HashMap::new();
        for p in &system.parameters {
            if let Some(previous) = values.insert(p.name.as_str(), &p.value) {
                if *previous != p.value {
                    return invalid(format!(
                        "shared parameter file: {} has two values ({previous:?}, {:?}); use ParameterFiles::PerComponent",
                        p.name, p.value
                    ));
                }
            }
        }
        for component in bound_components(system) {
            for c in &component.connectors {
                let settable = matches!(c.kind, ConnectorKind::Parameter | ConnectorKind::Input);
                if settable
                    && values.contains_key(c.name.as_str())
                    && !assigned.contains(&(component.name.as_str(), c.name.as_str()))
                {
                    return invalid(format!(
                        "shared parameter file: {} would also set {}.{}; give it that value too or use \
                         ParameterFiles::PerComponent",
                        c.name, component.name, c.name
                    ));
                }
            }
        }
    }
    Ok(())
}

/// Components with at least one parameter, in document order.
fn bound_components(system: &System) -> impl Iterator<Item = &Component> {
    system.components.iter().filter(|c| system.parameters.iter().any(|p| p.element == c.name))
}

fn is_safe_name(name: &str) -> bool {
    !name.is_empty()
        && !name.starts_with('.')
        && name.chars().all(|ch| ch.is_ascii_alphanumeric() || matches!(ch, '_' | '-' | '.'))
}

fn file_name(path: &Path) -> String {
    path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default()
}

// --------------------------------------------------------------------------- XML

type XmlWriter = Writer<Vec<u8>>;

struct ParameterSetFile<'a> {
    /// Archive entry, e.g. `resources/A.ssv`.
    entry: String,
    /// `ssv:ParameterSet@name`.
    name: String,
    parameters: Vec<(&'a str, &'a Value)>,
    bound_by: Vec<&'a str>,
}

fn parameter_sets(system: &System) -> Vec<ParameterSetFile<'_>> {
    match &system.parameter_files {
        ParameterFiles::PerComponent => bound_components(system)
            .map(|component| ParameterSetFile {
                entry: format!("{RESOURCES}/{}.ssv", component.name),
                name: component.name.clone(),
                parameters: system
                    .parameters
                    .iter()
                    .filter(|p| p.element == component.name)
                    .map(|p| (p.name.as_str(), &p.value))
                    .collect(),
                bound_by: vec![component.name.as_str()],
            })
            .collect(),
        ParameterFiles::Shared(file) => {
            let bound_by: Vec<&str> = bound_components(system).map(|c| c.name.as_str()).collect();
            if bound_by.is_empty() {
                return Vec::new();
            }
            // check() made equal names carry equal values: write each name once.
            let mut seen = HashSet::new();
            let parameters =
                system.parameters.iter().filter(|p| seen.insert(p.name.as_str())).map(|p| (p.name.as_str(), &p.value));
            vec![ParameterSetFile {
                entry: format!("{RESOURCES}/{file}"),
                name: system.name.clone(),
                parameters: parameters.collect(),
                bound_by,
            }]
        }
    }
}

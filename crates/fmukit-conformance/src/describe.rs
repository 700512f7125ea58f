//! What the harness knows of an FMU: only its description (the registry's
//! [`fmukit::DescriptionInfo`]: the variables without bindings, the FMI 3.0
//! variables, the identities, and the `modelDescription.xml` texts, whose
//! capability flags are read from the XML as an importer reads them), and
//! the files its `resources/` folder holds, which the harness unpacks as an
//! importer unpacks the `.fmu` ([`Resources`]).

use fmukit::{Causality, ClockAttributes, DescriptionInfo, Dimension, Initial, Start, ValueType, Variability};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

/// The C type a variable travels as in an edition.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Ty {
    F64,
    F32,
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    I64,
    U64,
    Bool,
    Str,
    Bin,
    Clock,
}

impl Ty {
    /// The FMI 3.0 function suffix (`fmi3GetFloat64`).
    pub fn fmi3_name(self) -> &'static str {
        match self {
            Ty::F64 => "Float64",
            Ty::F32 => "Float32",
            Ty::I8 => "Int8",
            Ty::U8 => "UInt8",
            Ty::I16 => "Int16",
            Ty::U16 => "UInt16",
            Ty::I32 => "Int32",
            Ty::U32 => "UInt32",
            Ty::I64 => "Int64",
            Ty::U64 => "UInt64",
            Ty::Bool => "Boolean",
            Ty::Str => "String",
            Ty::Bin => "Binary",
            Ty::Clock => "Clock",
        }
    }

    /// The FMI 2.0 function suffix (`fmi2GetReal`).
    pub fn fmi2_name(self) -> &'static str {
        match self {
            Ty::F64 => "Real",
            Ty::I32 => "Integer",
            Ty::Bool => "Boolean",
            Ty::Str => "String",
            _ => "?",
        }
    }

    pub const FMI3: [Ty; 13] = [
        Ty::F64,
        Ty::F32,
        Ty::I8,
        Ty::U8,
        Ty::I16,
        Ty::U16,
        Ty::I32,
        Ty::U32,
        Ty::I64,
        Ty::U64,
        Ty::Bool,
        Ty::Str,
        Ty::Bin,
    ];
    pub const FMI2: [Ty; 4] = [Ty::F64, Ty::I32, Ty::Bool, Ty::Str];

    /// The representable range of an integer type.
    pub fn int_range(self) -> Option<(i128, i128)> {
        Some(match self {
            Ty::I8 => (i8::MIN.into(), i8::MAX.into()),
            Ty::U8 => (0, u8::MAX.into()),
            Ty::I16 => (i16::MIN.into(), i16::MAX.into()),
            Ty::U16 => (0, u16::MAX.into()),
            Ty::I32 => (i32::MIN.into(), i32::MAX.into()),
            Ty::U32 => (0, u32::MAX.into()),
            Ty::I64 => (i64::MIN.into(), i64::MAX.into()),
            Ty::U64 => (0, u64::MAX.into()),
            _ => return None,
        })
    }
}

/// One value of any type (integers widened; compared bit for bit).
#[derive(Debug, Clone, PartialEq)]
pub enum Val {
    F64(f64),
    F32(f32),
    Int(i128),
    Bool(bool),
    Str(String),
    Bin(Vec<u8>),
}

impl Val {
    /// Bitwise equality (NaN equals NaN of the same bits, -0 differs from 0).
    pub fn same(&self, other: &Val) -> bool {
        match (self, other) {
            (Val::F64(a), Val::F64(b)) => a.to_bits() == b.to_bits(),
            (Val::F32(a), Val::F32(b)) => a.to_bits() == b.to_bits(),
            (a, b) => a == b,
        }
    }

    pub fn as_f64(&self) -> Option<f64> {
        match *self {
            Val::F64(x) => Some(x),
            Val::F32(x) => Some(f64::from(x)),
            Val::Int(n) => Some(n as f64),
            _ => None,
        }
    }
}

/// One variable as an edition's importer sees it.
#[derive(Debug, Clone)]
pub struct Var {
    pub name: String,
    pub vr: u32,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub ty: Ty,
    /// The start value of each element (empty: no start value).
    pub start: Vec<Val>,
    /// The number of elements (1 for a scalar).
    pub n: usize,
    /// FMI 3.0 extents (empty for a scalar), as the start values of the
    /// structural parameters make them.
    pub dims: Vec<usize>,
    /// For each dimension, the structural parameter that sizes it (None: a fixed extent).
    pub dim_refs: Vec<Option<u32>>,
    /// FMI 3.0: the value references the description gives its elements
    /// beyond `vr` (a run of FMI 2.0 scalars served as one array); none of
    /// them is an FMI 3.0 value reference unless another variable has it.
    pub element_vrs: Vec<u32>,
    /// The least and greatest legal value: the variable's `min`/`max`, and
    /// for an enumeration without them its type's least and greatest item.
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Listed in `ModelStructure/InitialUnknown(s)`: an unknown of the
    /// derivative functions in Initialization Mode (FMI 3.0.2 §2.2.12, §2.4.8).
    pub initial_unknown: bool,
    /// A continuous state (a `der()` names it).
    pub state: bool,
    pub reinit: bool,
    /// Clock: an input clock (activated by the importer).
    pub input_clock: bool,
    /// Clock: its attributes (the kind of clock, FMI 3.0.2 §2.2.8, table "Overview of Clock types").
    pub clock: Option<ClockAttributes>,
}

impl Var {
    pub fn is_parameter(&self) -> bool {
        self.causality == Causality::Parameter
    }
    pub fn tunable(&self) -> bool {
        self.variability == Variability::Tunable
    }
    pub fn constant(&self) -> bool {
        self.variability == Variability::Constant
    }
    pub fn input(&self) -> bool {
        self.causality == Causality::Input
    }
    /// The names of its elements as FMI 2.0 spells scalars of a run (`Q[2]`, `A[1,2]`).
    pub fn element_names(&self) -> Vec<String> {
        if self.dims.is_empty() {
            return vec![self.name.clone()];
        }
        let mut names = Vec::with_capacity(self.n);
        for flat in 0..self.n {
            let mut rest = flat;
            let mut indices = vec![0; self.dims.len()];
            for (k, &extent) in self.dims.iter().enumerate().rev() {
                indices[k] = rest % extent.max(1) + 1;
                rest /= extent.max(1);
            }
            let list: Vec<String> = indices.iter().map(|i| i.to_string()).collect();
            names.push(format!("{}[{}]", self.name, list.join(",")));
        }
        names
    }
}

/// The attributes of one XML element (`<CoSimulation …>`), as text.
#[derive(Debug, Clone, Default)]
pub struct Attributes(pub BTreeMap<String, String>);

impl Attributes {
    /// The first `<tag …>` of `xml` (None if it has none).
    pub fn of(xml: &str, tag: &str) -> Option<Attributes> {
        let open = format!("<{tag}");
        let mut search = xml;
        loop {
            let at = search.find(&open)?;
            let rest = &search[at + open.len()..];
            if rest.starts_with(|c: char| c.is_whitespace() || c == '>' || c == '/') {
                let end = rest.find('>').unwrap_or(rest.len());
                return Some(Attributes(parse_attributes(&rest[..end])));
            }
            search = rest;
        }
    }
    pub fn flag(&self, name: &str) -> bool {
        self.0.get(name).is_some_and(|v| v == "true")
    }
    pub fn number(&self, name: &str) -> Option<f64> {
        self.0.get(name).and_then(|v| v.parse().ok())
    }
}

fn parse_attributes(text: &str) -> BTreeMap<String, String> {
    let mut map = BTreeMap::new();
    let mut rest = text;
    while let Some(eq) = rest.find("=\"") {
        let name = rest[..eq].trim().rsplit(char::is_whitespace).next().unwrap_or("").to_string();
        let after = &rest[eq + 2..];
        let close = after.find('"').unwrap_or(after.len());
        map.insert(name, after[..close].to_string());
        rest = &after[(close + 1).min(after.len())..];
    }
    map
}

/// What one edition of an FMU declares.
#[derive(Debug, Clone)]
pub struct EditionInfo {
    pub xml: String,
    /// GUID (FMI 2.0) or instantiation token (FMI 3.0).
    pub identity: String,
    pub vars: Vec<Var>,
    pub co_simulation: Option<Attributes>,
    pub model_exchange: Option<Attributes>,
    pub scheduled_execution: Option<Attributes>,
    /// The continuous states' count (elements) and the event indicators' count.
    pub nx: usize,
    pub nz: usize,
    /// Where the FMU's unpacked resources are, as this edition names them at
    /// instantiation (FMI 2.0 `fmuResourceLocation`, a `file:` URI; FMI 3.0
    /// `resourcePath`, an absolute path ending in a separator); None for an
    /// FMU without resources (NULL is passed).
    pub resource_location: Option<String>,
}

impl EditionInfo {
    /// Any of the interface elements' flag (they repeat the common ones).
    pub fn flag(&self, name: &str) -> bool {
        [&self.co_simulation, &self.model_exchange, &self.scheduled_execution]
            .into_iter()
            .flatten()
            .any(|a| a.flag(name))
    }
    /// FMU states can be taken and serialized.
    pub fn fmu_states(&self) -> bool {
        (self.flag("canGetAndSetFMUstate") || self.flag("canGetAndSetFMUState"))
            && (self.flag("canSerializeFMUstate") || self.flag("canSerializeFMUState"))
    }
    pub fn by_vr(&self, vr: u32) -> Option<&Var> {
        self.vars.iter().find(|v| v.vr == vr)
    }
    pub fn has_structural_parameters(&self) -> bool {
        self.vars.iter().any(|v| v.causality == Causality::StructuralParameter)
    }
    pub fn has_tunable_structural_parameters(&self) -> bool {
        self.vars.iter().any(|v| v.causality == Causality::StructuralParameter && v.tunable())
    }
    /// This edition with the arrays sized by `structural` (the structural
    /// parameters' current values by value reference; those not listed keep
    /// their start): element counts, extents and the continuous states' count
    /// follow, and an array whose extents changed has no start value any more
    /// ("Changing any dimension of a variable … invalidates the variable's
    /// current value (including its start value)", FMI 3.0.2 §2.4.7.2).
    pub fn resized(&self, structural: &BTreeMap<u32, u64>) -> EditionInfo {
        let mut resized = self.clone();
        for v in resized.vars.iter_mut().filter(|v| v.dim_refs.iter().any(Option::is_some)) {
            let dims: Vec<usize> = v
                .dims
                .iter()
                .zip(&v.dim_refs)
                .map(|(&extent, r)| match r.and_then(|vr| structural.get(&vr)) {
                    Some(&value) => usize::try_from(value).unwrap_or(usize::MAX),
                    None => extent,
                })
                .collect();
            if dims != v.dims {
                v.n = dims.iter().try_fold(1usize, |n, &d| n.checked_mul(d)).unwrap_or(usize::MAX);
                v.dims = dims;
                v.start.clear();
            }
        }
        resized.nx = resized.vars.iter().filter(|v| v.state).map(|v| v.n).sum();
        resized
    }

    /// A value reference no variable has.
    pub fn unknown_vr(&self) -> u32 {
        (0..u32::MAX).rev().find(|vr| self.by_vr(*vr).is_none()).unwrap_or(u32::MAX)
    }
}

/// One FMU of the registry, as the harness sees it.
#[derive(Debug, Clone)]
pub struct FmuInfo {
    pub name: String,
    pub fmi2: Option<EditionInfo>,
    pub fmi3: Option<EditionInfo>,
    /// DefaultExperiment: start, stop, step.
    pub experiment: Option<(f64, f64, f64)>,
    /// The unpacked `resources/` folder (removed when the last copy goes).
    pub resources: Option<Arc<Resources>>,
}

/// An FMU's `resources/` folder, unpacked into a temporary directory of its
/// own as an importer unpacks the `.fmu` (FMI 2.0.5 §2.3, FMI 3.0.2 §2.5.1:
/// the FMU reads its files from the location passed at instantiation).
#[derive(Debug)]
pub struct Resources {
    /// The `resources` folder itself.
    pub folder: PathBuf,
    /// The temporary directory that holds it.
    root: PathBuf,
}

impl Resources {
    /// Writes `files` (paths relative to `resources/`) into a new temporary directory.
    pub fn unpack(model_identifier: &str, files: &[(&str, &[u8])]) -> std::io::Result<Resources> {
        static UNPACKED: AtomicUsize = AtomicUsize::new(0);
        let n = UNPACKED.fetch_add(1, Ordering::Relaxed);
        let root =
            std::env::temp_dir().join(format!("fmukit-conformance-{}-{model_identifier}-{n}", std::process::id()));
        let folder = root.join("resources");
        std::fs::create_dir_all(&folder)?;
        let resources = Resources { folder, root };
        for (name, bytes) in files {
            let path = resources.folder.join(name);
            if let Some(parent) = path.parent() {
                std::fs::create_dir_all(parent)?;
            }
            std::fs::write(&path, bytes)?;
        }
        Ok(resources)
    }

    /// FMI 2.0 `fmuResourceLocation`: the folder as a `file:` URI (FMI 2.0.5 §2.1.5, RFC 3986).
    pub fn uri(&self) -> String {
        file_uri(&self.folder)
    }

    /// FMI 3.0 `resourcePath`: "the absolute file path (with a trailing file separator)" (FMI 3.0.2 §2.3.1).
    pub fn path(&self) -> String {
        let mut path = self.folder.display().to_string();
        path.push(std::path::MAIN_SEPARATOR);
        path
    }
}

impl Drop for Resources {
    fn drop(&mut self) {
        // A temporary directory of the harness's own; a failure to remove it loses nothing.
        let _ = std::fs::remove_dir_all(&self.root);
    }
}

/// `file:///…` with every byte outside RFC 3986's unreserved set and `/` percent-encoded.
pub fn file_uri(path: &Path) -> String {
    let mut uri = String::from("file://");
    let text = path.display().to_string();
    if !text.starts_with('/') {
        uri.push('/');
    }
    for byte in text.replace('\\', "/").bytes() {
        if byte.is_ascii_alphanumeric() || b"-._~/".contains(&byte) {
            uri.push(char::from(byte));
        } else {
            uri.push_str(&format!("%{byte:02X}"));
        }
    }
    uri
}

fn start_value(ty: Ty, start: Start) -> Val {
    match (ty, start) {
        (Ty::F64, Start::Real(x)) => Val::F64(x),
        (Ty::F32, Start::Float32(x)) => Val::F32(x),
        (Ty::F32, Start::Real(x)) => Val::F32(x as f32),
        (_, Start::Integer(n)) => Val::Int(n.into()),
        (_, Start::Int64(n)) => Val::Int(n.into()),
        (_, Start::UInt64(n)) => Val::Int(n.into()),
        (_, Start::Boolean(b)) => Val::Bool(b),
        (_, Start::String(s)) => Val::Str(s.to_string()),
        (_, Start::Binary(b)) => Val::Bin(b.to_vec()),
        (_, Start::Real(x)) => Val::F64(x),
        (_, Start::Float32(x)) => Val::F32(x),
    }
}

fn ty_of(value_type: ValueType, fmi3: bool) -> Ty {
    match value_type {
        ValueType::Real => Ty::F64,
        ValueType::Float32 => Ty::F32,
        ValueType::Int8 => Ty::I8,
        ValueType::UInt8 => Ty::U8,
        ValueType::Int16 => Ty::I16,
        ValueType::UInt16 => Ty::U16,
        ValueType::Integer => Ty::I32,
        ValueType::UInt32 => Ty::U32,
        ValueType::Int64 => Ty::I64,
        ValueType::UInt64 => Ty::U64,
        ValueType::Boolean => Ty::Bool,
        ValueType::String => Ty::Str,
        ValueType::Binary => Ty::Bin,
        ValueType::Enumeration(_) if fmi3 => Ty::I64,
        ValueType::Enumeration(_) => Ty::I32,
        ValueType::Clock => Ty::Clock,
    }
}

/// Reads an FMU's description.
/// The least and greatest item of an enumeration variable's type (its legal
/// values, FMI 3.0.2 §2.4.4; FMI 2.0.5 §2.2.3): a value outside them is refused.
fn enumeration_range(v: &fmukit::Variable<()>) -> Option<(f64, f64)> {
    match v.value_type {
        ValueType::Enumeration(t) => {
            let values = t.items.iter().map(|i| i.value);
            Some((values.clone().min()? as f64, values.max()? as f64))
        }
        _ => None,
    }
}

pub fn describe(info: &dyn DescriptionInfo) -> FmuInfo {
    let resources = if info.resources().is_empty() {
        None
    } else {
        match Resources::unpack(info.model_identifier(), info.resources()) {
            Ok(r) => Some(Arc::new(r)),
            Err(e) => {
                eprintln!(
                    "fmukit-conformance: {}: cannot unpack its resources into a temporary directory ({e}): no resource location is passed",
                    info.model_identifier()
                );
                None
            }
        }
    };
    let table = info.variables();
    let states: Vec<u32> = table.iter().filter_map(|v| v.derivative_of).collect();
    let nz_of =
        |keep: &dyn Fn(&fmukit::Variable<()>) -> bool| table.iter().filter(|v| v.event_indicator && keep(v)).count();
    let interfaces = info.interfaces();
    let attributes = |xml: &str| {
        (
            Attributes::of(xml, "CoSimulation"),
            Attributes::of(xml, "ModelExchange"),
            Attributes::of(xml, "ScheduledExecution"),
        )
    };
    let fmi2 = info.fmi2_xml().filter(|_| interfaces.fmi2).map(|xml| {
        let vars: Vec<Var> = table
            .iter()
            .filter(|v| v.editions.has_fmi2())
            .map(|v| {
                let ty = ty_of(v.value_type, false);
                Var {
                    name: v.name.clone(),
                    vr: v.value_reference,
                    causality: v.causality,
                    variability: v.variability,
                    initial: v.initial,
                    ty,
                    start: v.start.map(|s| vec![start_value(ty, s)]).unwrap_or_default(),
                    n: 1,
                    dims: vec![],
                    dim_refs: vec![],
                    element_vrs: vec![],
                    min: v.min.or(enumeration_range(v).map(|r| r.0)),
                    max: v.max.or(enumeration_range(v).map(|r| r.1)),
                    initial_unknown: v.initial_dependencies.is_some(),
                    state: states.contains(&v.value_reference),
                    reinit: v.reinit,
                    input_clock: false,
                    clock: None,
                }
            })
            .collect();
        let (co_simulation, model_exchange, scheduled_execution) = attributes(xml);
        EditionInfo {
            xml: xml.to_string(),
            identity: info.guid().to_string(),
            nx: vars.iter().filter(|v| v.state).count(),
            nz: nz_of(&|v| v.editions.has_fmi2()),
            vars,
            co_simulation,
            model_exchange,
            scheduled_execution,
            resource_location: resources.as_ref().map(|r| r.uri()),
        }
    });
    let fmi3 = info.fmi3_xml().filter(|_| interfaces.fmi3).map(|xml| {
        let by_vr = |vr: u32| table.iter().find(|v| v.value_reference == vr && v.editions.has_fmi3());
        let start_of = |vr: u32| by_vr(vr).and_then(|v| v.start);
        let vars: Vec<Var> = info
            .fmi3_variables()
            .iter()
            .filter_map(|f| {
                let head = by_vr(f.value_reference)?;
                let ty = ty_of(head.value_type, true);
                let dims: Vec<usize> = f
                    .dimensions
                    .iter()
                    .map(|d| match *d {
                        Dimension::Fixed(n) => n,
                        Dimension::Parameter(vr) => match start_of(vr) {
                            Some(Start::Integer(n)) => n.max(0) as usize,
                            Some(Start::Int64(n)) => n.max(0) as usize,
                            Some(Start::UInt64(n)) => n as usize,
                            _ => 0,
                        },
                    })
                    .collect();
                let n = if f.is_array() { dims.iter().product() } else { 1 };
                let start: Vec<Val> = if f.is_run() {
                    f.elements.iter().filter_map(|&vr| start_of(vr)).map(|s| start_value(ty, s)).collect()
                } else if head.is_array() {
                    match head.array_start.len() {
                        0 => vec![],
                        1 => vec![start_value(ty, head.array_start[0]); n],
                        _ => head.array_start.iter().map(|s| start_value(ty, *s)).collect(),
                    }
                } else {
                    head.start.map(|s| vec![start_value(ty, s)]).unwrap_or_default()
                };
                let is_state = f.elements.iter().any(|vr| states.contains(vr)) || states.contains(&f.value_reference);
                Some(Var {
                    name: f.name.clone(),
                    vr: f.value_reference,
                    causality: head.causality,
                    variability: head.variability,
                    initial: head.initial,
                    ty,
                    start,
                    n,
                    dims: if f.is_array() { dims } else { vec![] },
                    dim_refs: if f.is_array() {
                        f.dimensions
                            .iter()
                            .map(|d| match *d {
                                Dimension::Parameter(vr) => Some(vr),
                                Dimension::Fixed(_) => None,
                            })
                            .collect()
                    } else {
                        vec![]
                    },
                    element_vrs: f.elements.iter().copied().filter(|&vr| vr != f.value_reference).collect(),
                    min: head.min.or(enumeration_range(head).map(|r| r.0)),
                    max: head.max.or(enumeration_range(head).map(|r| r.1)),
                    initial_unknown: head.initial_dependencies.is_some(),
                    state: is_state,
                    reinit: head.reinit,
                    input_clock: head.value_type == ValueType::Clock && head.causality == Causality::Input,
                    clock: head.clock,
                })
            })
            .collect();
        let (co_simulation, model_exchange, scheduled_execution) = attributes(xml);
        EditionInfo {
            xml: xml.to_string(),
            identity: info.instantiation_token().to_string(),
            nx: vars.iter().filter(|v| v.state).map(|v| v.n).sum(),
            nz: nz_of(&|v| v.editions.has_fmi3()),
            vars,
            co_simulation,
            model_exchange,
            scheduled_execution,
            resource_location: resources.as_ref().map(|r| r.path()),
        }
    });
    FmuInfo {
        name: info.model_identifier().to_string(),
        fmi2,
        fmi3,
        // Without a stepSize (optional, FMI 3.0.2 §2.4.6), a hundredth of the experiment.
        experiment: info
            .default_experiment()
            .map(|e| (e.start_time, e.stop_time, e.step_size.unwrap_or((e.stop_time - e.start_time) / 100.0))),
        resources,
    }
}

/// Where two serialized FMU states first differ, for a failure message.
pub fn blob_difference(before: &[u8], after: Option<&[u8]>) -> String {
    let Some(after) = after else { return "the state can no longer be serialized".into() };
    match before.iter().zip(after).position(|(a, b)| a != b) {
        Some(at) => format!("first difference at byte {at} of {} / {}", before.len(), after.len()),
        None => format!("{} bytes before, {} after", before.len(), after.len()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn array(name: &str, vr: u32, dims: &[usize], dim_refs: &[Option<u32>], state: bool) -> Var {
        let n = dims.iter().product();
        Var {
            name: name.into(),
            vr,
            causality: Causality::Local,
            variability: Variability::Continuous,
            initial: None,
            ty: Ty::F64,
            start: vec![Val::F64(1.0); n],
            n,
            dims: dims.to_vec(),
            dim_refs: dim_refs.to_vec(),
            element_vrs: vec![],
            min: None,
            max: None,
            initial_unknown: false,
            state,
            reinit: false,
            input_clock: false,
            clock: None,
        }
    }

    fn edition(vars: Vec<Var>) -> EditionInfo {
        EditionInfo {
            xml: String::new(),
            identity: String::new(),
            nx: vars.iter().filter(|v| v.state).map(|v| v.n).sum(),
            nz: 0,
            vars,
            co_simulation: None,
            model_exchange: None,
            scheduled_execution: None,
            resource_location: None,
        }
    }

    #[test]
    fn arrays_follow_their_structural_parameters() {
        // x: n × 2 (n the structural parameter 1, start 3), a state; y: 4 fixed.
        let e = edition(vec![array("x", 10, &[3, 2], &[Some(1), None], true), array("y", 11, &[4], &[None], false)]);
        assert_eq!(e.nx, 6);
        let resized = e.resized(&BTreeMap::from([(1, 5)]));
        let x = resized.by_vr(10).unwrap();
        assert_eq!((x.n, x.dims.clone()), (10, vec![5, 2]));
        assert!(x.start.is_empty(), "a resized array has no start value any more");
        assert_eq!(resized.nx, 10);
        assert_eq!(resized.by_vr(11).unwrap().n, 4);
        // Vanishing (min 0 allowed): no elements.
        assert_eq!(e.resized(&BTreeMap::from([(1, 0)])).by_vr(10).unwrap().n, 0);
        // The same size keeps the start values; another parameter changes nothing.
        let same = e.resized(&BTreeMap::from([(1, 3), (2, 7)]));
        assert_eq!(same.by_vr(10).unwrap().start.len(), 6);
    }

    #[test]
    fn resource_locations_as_each_edition_names_them() {
        assert_eq!(file_uri(Path::new("/tmp/a b/résumé/resources")), "file:///tmp/a%20b/r%C3%A9sum%C3%A9/resources");
        let resources = Resources::unpack("Test", &[("y.txt", b"a"), ("sub/z.bin", &[0, 1])]).unwrap();
        assert_eq!(std::fs::read(resources.folder.join("y.txt")).unwrap(), b"a");
        assert_eq!(std::fs::read(resources.folder.join("sub/z.bin")).unwrap(), [0, 1]);
        assert!(resources.uri().starts_with("file:///") && resources.uri().ends_with("/resources"));
        assert!(resources.path().ends_with(&format!("resources{}", std::path::MAIN_SEPARATOR)));
        let root = resources.root.clone();
        drop(resources);
        assert!(!root.exists(), "the temporary directory goes with the last copy");
    }
}

//! Renders an FMU's FMI 2.0 `modelDescription.xml` (Co-Simulation and Model
//! Exchange, as offered) from its variable table, in the element order of the
//! FMI 2.0 schema. The GUID is the FNV-1a 128 hash of the description
//! rendered with an empty GUID, so equal descriptions get equal GUIDs on every
//! machine and any change gives a new one.

use std::io;

use quick_xml::events::{BytesDecl, BytesText, Event};
use quick_xml::Writer;

use crate::description::Interfaces;
use crate::variables::{
    log_categories, Causality, Dependencies, Initial, Start, ValueType, Variability, Variable, Variables,
};

/// The generated description and the GUID inside it.
pub struct ModelDescription {
    pub xml: String,
    pub guid: String,
}

/// Renders the FMI 2.0 description of `table` offering `interfaces`.
pub fn generate<B: Copy + PartialEq>(table: &Variables<B>, interfaces: &Interfaces) -> io::Result<ModelDescription> {
    let guid = guid_of(&render(table, interfaces, "")?);
    let xml = render(table, interfaces, &guid)?;
    Ok(ModelDescription { xml, guid })
}

pub(crate) type XmlWriter = Writer<Vec<u8>>;

/// The FMI 2.0 variables of `table` in value-reference order, with their
/// 1-based indices (`ModelStructure` and `derivative` refer to them by index).
struct Fmi2List<'a, B: 'static> {
    variables: Vec<&'a Variable<B>>,
}

impl<'a, B: Copy + PartialEq> Fmi2List<'a, B> {
    fn new(table: &'a Variables<B>) -> Self {
        Fmi2List { variables: table.fmi2() }
    }

    /// The 1-based index of the variable with value reference `vr`.
    fn index_of(&self, vr: u32) -> Option<usize> {
        self.variables.binary_search_by_key(&vr, |v| v.value_reference).ok().map(|i| i + 1)
    }
}

/// `fmiModelDescription`'s attributes: who made the FMU.
pub(crate) fn authorship_attributes<B>(table: &Variables<B>) -> Vec<(&'static str, String)> {
    let a = table.info.authorship;
    let mut attributes = Vec::new();
    let mut push = |name: &'static str, value: Option<&str>| {
        if let Some(value) = value {
            attributes.push((name, value.to_string()));
        }
    };
    push("author", a.author);
    push("version", a.version);
    push("copyright", a.copyright);
    push("license", a.license);
    let tool = a.generation_tool.map_or_else(|| format!("fmukit {}", env!("CARGO_PKG_VERSION")), str::to_string);
    attributes.push(("generationTool", tool));
    attributes
}

fn render<B: Copy + PartialEq>(table: &Variables<B>, interfaces: &Interfaces, guid: &str) -> io::Result<String> {
    let info = table.info;
    let list = Fmi2List::new(table);
    let indicators: usize = list.variables.iter().filter(|v| v.event_indicator).count();
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let authorship = authorship_attributes(table);
    w.create_element("fmiModelDescription")
        .new_line()
        .with_attribute(("fmiVersion", "2.0"))
        .with_attribute(("modelName", info.model_identifier))
        .with_attribute(("guid", guid))
        .with_attribute(("description", info.description))
        .with_attributes(authorship.iter().map(|(k, v)| (*k, v.as_str())))
        .with_attribute(("variableNamingConvention", "structured"))
        .with_attribute(("numberOfEventIndicators", indicators.to_string().as_str()))
        .write_inner_content(|w| {
            if interfaces.model_exchange {
                write_model_exchange(w, info.model_identifier, interfaces)?;
            }
            if let Some(cs) = interfaces.co_simulation {
                write_co_simulation(w, info.model_identifier, interfaces, cs.variable_step_size)?;
            }
            write_unit_definitions(w, &table.units_where(|v| v.editions.has_fmi2()))?;
            write_type_definitions(w, table)?;
            write_log_categories(w)?;
            if let Some(e) = info.default_experiment {
                write_default_experiment(w, e)?;
            }
            write_model_variables(w, &list, interfaces.model_exchange)?;
            write_model_structure(w, &list)
        })?;
    let mut xml = String::from_utf8(w.into_inner()).map_err(|e| io::Error::new(io::ErrorKind::InvalidData, e))?;
    xml.push('\n');
    Ok(xml)
}

fn flag(b: bool) -> &'static str {
    if b {
        "true"
    } else {
        "false"
    }
}

/// Capabilities both interfaces share.
fn common_capabilities(interfaces: &Interfaces) -> [(&'static str, &'static str); 5] {
    [
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canGetAndSetFMUstate", flag(interfaces.fmu_state)),
        ("canSerializeFMUstate", flag(interfaces.fmu_state)),
        ("providesDirectionalDerivative", flag(interfaces.derivatives)),
    ]
}

fn write_model_exchange(w: &mut XmlWriter, model_identifier: &str, interfaces: &Interfaces) -> io::Result<()> {
    w.create_element("ModelExchange")
        .new_line()
        .with_attribute(("modelIdentifier", model_identifier))
        .with_attribute(("completedIntegratorStepNotNeeded", "true"))
        .with_attributes(common_capabilities(interfaces))
        .write_empty()?;
    Ok(())
}

fn write_co_simulation(
    w: &mut XmlWriter,
    model_identifier: &str,
    interfaces: &Interfaces,
    variable_step_size: bool,
) -> io::Result<()> {
    w.create_element("CoSimulation")
        .new_line()
        .with_attributes([
            ("modelIdentifier", model_identifier),
            ("canHandleVariableCommunicationStepSize", flag(variable_step_size)),
            ("canInterpolateInputs", "false"),
            ("maxOutputDerivativeOrder", "0"),
        ])
        .with_attributes(common_capabilities(interfaces))
        .write_empty()?;
    Ok(())
}

/// `UnitDefinitions` (the same in both editions): SI exponents, `factor` and
/// `offset` where not the defaults, and the display units.
pub(crate) fn write_unit_definitions(w: &mut XmlWriter, units: &[&crate::variables::Unit]) -> io::Result<()> {
    if units.is_empty() {
        return Ok(());
    }
    w.create_element("UnitDefinitions").write_inner_content(|w| {
        for unit in units {
            w.create_element("Unit").with_attribute(("name", unit.name)).write_inner_content(|w| {
                let mut base = w.create_element("BaseUnit");
                // Zero exponents, factor 1 and offset 0 are the schema defaults.
                for (attribute, exponent) in unit.base.exponents() {
                    if exponent != 0 {
                        base = base.with_attribute((attribute, exponent.to_string().as_str()));
                    }
                }
                if unit.base.factor != 1.0 {
                    base = base.with_attribute(("factor", real(unit.base.factor).as_str()));
                }
                if unit.base.offset != 0.0 {
                    base = base.with_attribute(("offset", real(unit.base.offset).as_str()));
                }
                base.write_empty()?;
                for display in unit.display_units {
                    let mut element = w
                        .create_element("DisplayUnit")
                        .with_attribute(("name", display.name))
                        .with_attribute(("factor", real(display.factor).as_str()));
                    if display.offset != 0.0 {
                        element = element.with_attribute(("offset", real(display.offset).as_str()));
                    }
                    element.write_empty()?;
                }
                Ok(())
            })?;
        }
        Ok(())
    })?;
    Ok(())
}

fn write_type_definitions<B: Copy + PartialEq>(w: &mut XmlWriter, table: &Variables<B>) -> io::Result<()> {
    let types = table.enumeration_types_where(|v| v.editions.has_fmi2());
    if types.is_empty() {
        return Ok(());
    }
    w.create_element("TypeDefinitions").write_inner_content(|w| {
        for ty in types {
            w.create_element("SimpleType")
                .with_attribute(("name", ty.name))
                .with_attribute(("description", ty.description))
                .write_inner_content(|w| {
                    w.create_element("Enumeration").write_inner_content(|w| {
                        for item in ty.items {
                            w.create_element("Item")
                                .with_attribute(("name", item.name))
                                .with_attribute(("value", item.value.to_string().as_str()))
                                .with_attribute(("description", item.description))
                                .write_empty()?;
                        }
                        Ok(())
                    })?;
                    Ok(())
                })?;
        }
        Ok(())
    })?;
    Ok(())
}

fn write_log_categories(w: &mut XmlWriter) -> io::Result<()> {
    w.create_element("LogCategories").write_inner_content(|w| {
        for &(name, description) in log_categories() {
            w.create_element("Category")
                .with_attribute(("name", name))
                .with_attribute(("description", description))
                .write_empty()?;
        }
        Ok(())
    })?;
    Ok(())
}

pub(crate) fn write_default_experiment(w: &mut XmlWriter, e: crate::variables::DefaultExperiment) -> io::Result<()> {
    let [start, stop] = [e.start_time, e.stop_time].map(plain_number);
    let mut element = w
        .create_element("DefaultExperiment")
        .with_attributes([("startTime", start.as_str()), ("stopTime", stop.as_str())]);
    let step = e.step_size.map(plain_number);
    if let Some(step) = &step {
        element = element.with_attribute(("stepSize", step.as_str()));
    }
    element.write_empty()?;
    Ok(())
}

/// `0`, `20`, `0.01`: integers without a fraction, as people write them.
pub(crate) fn plain_number(x: f64) -> String {
    if x.fract() == 0.0 && x.abs() < 1e15 {
        format!("{x:.0}")
    } else {
        real(x)
    }
}

fn write_model_variables<B: Copy + PartialEq>(
    w: &mut XmlWriter,
    list: &Fmi2List<'_, B>,
    model_exchange: bool,
) -> io::Result<()> {
    w.create_element("ModelVariables").write_inner_content(|w| {
        for (position, v) in list.variables.iter().enumerate() {
            // ModelStructure refers to variables by this 1-based index.
            let comment = format!(" index {} ", position + 1);
            w.write_event(Event::Comment(BytesText::from_escaped(comment)))?;
            write_scalar_variable(w, list, v, model_exchange)?;
        }
        Ok(())
    })?;
    Ok(())
}

fn write_scalar_variable<B: Copy + PartialEq>(
    w: &mut XmlWriter,
    list: &Fmi2List<'_, B>,
    v: &Variable<B>,
    model_exchange: bool,
) -> io::Result<()> {
    let mut element = w
        .create_element("ScalarVariable")
        .with_attribute(("name", v.name.as_str()))
        .with_attribute(("valueReference", v.value_reference.to_string().as_str()))
        .with_attribute(("description", v.description.as_str()))
        .with_attribute(("causality", causality(v.causality)))
        .with_attribute(("variability", variability(v.variability)));
    if let Some(i) = v.initial {
        element = element.with_attribute(("initial", initial(i)));
    }
    element.write_inner_content(|w| {
        let tag = v.value_type.fmi2_name().unwrap_or("Real");
        let mut attributes: Vec<(&str, String)> = Vec::new();
        if let ValueType::Enumeration(ty) = v.value_type {
            attributes.push(("declaredType", ty.name.to_string()));
        }
        if let Some(unit) = v.unit {
            attributes.push(("unit", unit.to_string()));
        }
        if let Some(display_unit) = v.display_unit {
            attributes.push(("displayUnit", display_unit.to_string()));
        }
        let bound = |x: f64| if v.value_type == ValueType::Real { real(x) } else { format!("{}", x as i64) };
        if let Some(min) = v.min {
            attributes.push(("min", bound(min)));
        }
        if let Some(max) = v.max {
            attributes.push(("max", bound(max)));
        }
        if let Some(nominal) = v.nominal {
            attributes.push(("nominal", real(nominal)));
        }
        if let Some(start) = v.start {
            attributes.push(("start", start_value(start)));
        }
        if let Some(state) = v.derivative_of {
            let index = list.index_of(state).unwrap_or(0);
            attributes.push(("derivative", index.to_string()));
        }
        // FMI 2.0.5 §2.2.7: `reinit` only where the FMU offers Model Exchange.
        if v.reinit && model_exchange {
            attributes.push(("reinit", "true".to_string()));
        }
        w.create_element(tag)
            .with_attributes(attributes.iter().map(|(key, value)| (*key, value.as_str())))
            .write_empty()?;
        Ok(())
    })?;
    Ok(())
}

fn write_model_structure<B: Copy + PartialEq>(w: &mut XmlWriter, list: &Fmi2List<'_, B>) -> io::Result<()> {
    w.create_element("ModelStructure").write_inner_content(|w| {
        let vars = &list.variables;
        let outputs: Vec<_> = vars
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .filter_map(|v| Some((*v, v.output_dependencies.as_ref()?)))
            .collect();
        let derivatives: Vec<_> = vars
            .iter()
            .filter(|v| v.derivative_of.is_some())
            .filter_map(|v| Some((*v, v.derivative_dependencies.as_ref()?)))
            .collect();
        let initial_unknowns: Vec<_> =
            vars.iter().filter_map(|v| Some((*v, v.initial_dependencies.as_ref()?))).collect();
        // The schema forbids empty lists: write an element only when it has entries.
        for (element, unknowns) in
            [("Outputs", outputs), ("Derivatives", derivatives), ("InitialUnknowns", initial_unknowns)]
        {
            if unknowns.is_empty() {
                continue;
            }
            w.create_element(element).write_inner_content(|w| {
                for (v, dependencies) in &unknowns {
                    write_unknown(w, list, v, dependencies)?;
                }
                Ok(())
            })?;
        }
        Ok(())
    })?;
    Ok(())
}

fn write_unknown<B: Copy + PartialEq>(
    w: &mut XmlWriter,
    list: &Fmi2List<'_, B>,
    v: &Variable<B>,
    dependencies: &Dependencies,
) -> io::Result<()> {
    let index = list.index_of(v.value_reference).unwrap_or(0).to_string();
    let element = w.create_element("Unknown").with_attribute(("index", index.as_str()));
    match dependencies {
        // An absent attribute means "depends on all knowns".
        Dependencies::All => element.write_empty()?,
        Dependencies::Only(vrs) => {
            let list: Vec<String> = vrs.iter().filter_map(|&vr| list.index_of(vr)).map(|i| i.to_string()).collect();
            element.with_attribute(("dependencies", list.join(" ").as_str())).write_empty()?
        }
    };
    Ok(())
}

pub(crate) fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::StructuralParameter => "structuralParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

pub(crate) fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

pub(crate) fn initial(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

/// A start value as the XML writes it (Binary: hexadecimal).
pub(crate) fn start_value(start: Start) -> String {
    match start {
        Start::Real(x) => real(x),
        Start::Float32(x) => format!("{x:?}"),
        Start::Integer(n) => n.to_string(),
        Start::Int64(n) => n.to_string(),
        Start::UInt64(n) => n.to_string(),
        Start::Boolean(b) => b.to_string(),
        Start::String(s) => s.to_string(),
        Start::Binary(bytes) => bytes.iter().map(|b| format!("{b:02x}")).collect(),
    }
}

/// Shortest text that reads back as the same f64, in `xs:double` syntax
/// (`Debug` switches to exponent notation for very large or small values).
pub(crate) fn real(x: f64) -> String {
    format!("{x:?}")
}

const FNV_OFFSET_BASIS: u128 = 0x6c62272e_07bb0142_62b82175_6295c58d;
const FNV_PRIME: u128 = 0x00000000_01000000_00000000_0000013b;

/// `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}` from the FNV-1a 128 hash of `text`.
pub fn guid_of(text: &str) -> String {
    let hash = text.bytes().fold(FNV_OFFSET_BASIS, |h, byte| (h ^ u128::from(byte)).wrapping_mul(FNV_PRIME));
    let hex = format!("{hash:032x}");
    format!("{{{}-{}-{}-{}-{}}}", &hex[0..8], &hex[8..12], &hex[12..16], &hex[16..20], &hex[20..32])
}

//! Renders an FMU's FMI 3.0 `modelDescription.xml` from the same variable
//! table as the FMI 2.0 one (`xml.rs`), with the runs of indexed scalars as
//! arrays ([`crate::description::arrays`]), in the element order of the FMI
//! 3.0.2 schema (`schemas/fmi3/fmi3ModelDescription.xsd`).
//!
//! Compiled only by `build.rs`, like `xml.rs`, whose unit, experiment and
//! number writers it reuses: those parts read the same in both editions.

use std::io;

use quick_xml::events::{BytesDecl, Event};

use crate::description::arrays::{array_description, fmi3_variables, Fmi3Variable};
use crate::description::clock::{sample_clock, Fmi3Clock};
use crate::description::variables::{Causality, Dependencies, Start, ValueType, Variable, Variables, LOG_CATEGORIES};
use crate::description::xml::{
    causality, guid_of, initial, real, start_value, variability, write_default_experiment, write_unit_definitions,
    XmlWriter,
};

/// The generated FMI 3.0 description and the instantiation token inside it.
pub struct Fmi3ModelDescription {
    pub xml: String,
    pub instantiation_token: String,
}

/// Renders the FMI 3.0 description for crate `version`. The instantiation
/// token is computed as the FMI 2.0 GUID is: the FNV-1a 128 hash of the
/// description rendered with an empty token, in `{8-4-4-4-12}` form.
pub fn generate<B: Copy + PartialEq>(table: &Variables<B>, version: &str) -> io::Result<Fmi3ModelDescription> {
    let instantiation_token = guid_of(&render(table, "", version)?);
    let xml = render(table, &instantiation_token, version)?;
    Ok(Fmi3ModelDescription { xml, instantiation_token })
}

fn render<B: Copy + PartialEq>(table: &Variables<B>, instantiation_token: &str, version: &str) -> io::Result<String> {
    let info = table.info;
    let variables = fmi3_variables(table);
    let clock = sample_clock(table);
    let mut w = quick_xml::Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    w.create_element("fmiModelDescription")
        .new_line()
        .with_attribute(("fmiVersion", "3.0"))
        .with_attribute(("modelName", info.model_identifier))
        .with_attribute(("instantiationToken", instantiation_token))
        .with_attribute(("description", info.description))
        .with_attribute(("author", "heli-fmu"))
        .with_attribute(("version", version))
        .with_attribute(("license", "MIT"))
        .with_attribute(("generationTool", "heli-fmu build.rs"))
        .with_attribute(("variableNamingConvention", "structured"))
        .write_inner_content(|w| {
            // The interfaces, in schema order.
            if info.model_exchange {
                write_model_exchange(w, info.model_identifier)?;
            }
            if info.co_simulation {
                write_co_simulation(w, info.model_identifier)?;
            }
            if clock.is_some() {
                write_scheduled_execution(w, info.model_identifier)?;
            }
            write_unit_definitions(w, table)?;
            write_type_definitions(w, table)?;
            write_log_categories(w)?;
            write_default_experiment(w, table)?;
            write_model_variables(w, table, &variables, clock.as_ref())?;
            write_model_structure(w, table, &variables)
        })?;
    let mut xml = String::from_utf8(w.into_inner()).map_err(|e| io::Error::new(io::ErrorKind::InvalidData, e))?;
    xml.push('\n');
    Ok(xml)
}

/// Capabilities every interface declares (FMI 3.0 §2.4.2 `fmi3InterfaceType`).
const COMMON_CAPABILITIES: [(&str, &str); 5] = [
    ("canBeInstantiatedOnlyOncePerProcess", "false"),
    ("canGetAndSetFMUState", "true"),
    ("canSerializeFMUState", "true"),
    ("providesDirectionalDerivatives", "true"),
    ("providesAdjointDerivatives", "true"),
];

fn write_model_exchange(w: &mut XmlWriter, model_identifier: &str) -> io::Result<()> {
    w.create_element("ModelExchange")
        .new_line()
        .with_attribute(("modelIdentifier", model_identifier))
        .with_attributes(COMMON_CAPABILITIES)
        // Nothing happens at the end of an integrator step: there is no state to update there.
        .with_attribute(("needsCompletedIntegratorStep", "false"))
        .write_empty()?;
    Ok(())
}

fn write_co_simulation(w: &mut XmlWriter, model_identifier: &str) -> io::Result<()> {
    w.create_element("CoSimulation")
        .new_line()
        .with_attribute(("modelIdentifier", model_identifier))
        .with_attributes(COMMON_CAPABILITIES)
        .with_attributes([
            ("canHandleVariableCommunicationStepSize", "true"),
            // Event mode lets a master stop at a controller or noise sample and
            // update the discrete states there (fmi3UpdateDiscreteStates).
            ("hasEventMode", "true"),
            // No intermediate-update callback: a step is computed in one piece.
            ("providesIntermediateUpdate", "false"),
            // A step returns early at a sample instant inside it, when the importer allows it.
            ("mightReturnEarlyFromDoStep", "true"),
            ("canReturnEarlyAfterIntermediateUpdate", "false"),
        ])
        .write_empty()?;
    Ok(())
}

/// Scheduled Execution (FMI 3.0 chapter 5): the model partition of the
/// input clock, activated by the importer (`crate::fmu::scheduled`).
fn write_scheduled_execution(w: &mut XmlWriter, model_identifier: &str) -> io::Result<()> {
    w.create_element("ScheduledExecution")
        .new_line()
        .with_attribute(("modelIdentifier", model_identifier))
        .with_attributes(COMMON_CAPABILITIES)
        .write_empty()?;
    Ok(())
}

/// The input clock, after the variables of the table (§2.4.7.5 `<Clock>`: a
/// time-based periodic input clock of constant interval, with the `priority`
/// Scheduled Execution requires of input clocks, §2.4.4).
fn write_clock(w: &mut XmlWriter, clock: &Fmi3Clock) -> io::Result<()> {
    let value_reference = clock.value_reference.to_string();
    let interval = real(clock.interval);
    let priority = clock.priority.to_string();
    w.create_element("Clock")
        .with_attribute(("name", clock.name))
        .with_attribute(("valueReference", value_reference.as_str()))
        .with_attribute(("description", clock.description.as_str()))
        .with_attribute(("causality", "input"))
        .with_attribute(("variability", "discrete"))
        .with_attribute(("intervalVariability", "constant"))
        .with_attribute(("intervalDecimal", interval.as_str()))
        .with_attribute(("priority", priority.as_str()))
        .write_empty()?;
    Ok(())
}

fn write_type_definitions<B: Copy + PartialEq>(w: &mut XmlWriter, table: &Variables<B>) -> io::Result<()> {
    let types = table.enumeration_types();
    if types.is_empty() {
        return Ok(());
    }
    w.create_element("TypeDefinitions").write_inner_content(|w| {
        for ty in types {
            w.create_element("EnumerationType")
                .with_attribute(("name", ty.name))
                .with_attribute(("description", ty.description))
                .write_inner_content(|w| {
                    for item in ty.items {
                        w.create_element("Item")
                            .with_attribute(("name", item.name))
                            .with_attribute(("value", item.value.to_string().as_str()))
                            .with_attribute(("description", item.description))
                            .write_empty()?;
                    }
                    Ok(())
                })?;
        }
        Ok(())
    })?;
    Ok(())
}

/// The FMI 3.0 log categories: those of FMI 2.0 with the status names of FMI
/// 3.0, without `logStatusPending` (FMI 3.0 has no pending status: fmi3Status
/// ends at fmi3Fatal).
pub fn fmi3_log_categories() -> Vec<(&'static str, String)> {
    LOG_CATEGORIES
        .iter()
        .filter(|(name, _)| *name != "logStatusPending")
        .map(|&(name, description)| (name, description.replace("fmi2", "fmi3")))
        .collect()
}

fn write_log_categories(w: &mut XmlWriter) -> io::Result<()> {
    w.create_element("LogCategories").write_inner_content(|w| {
        for (name, description) in fmi3_log_categories() {
            w.create_element("Category")
                .with_attribute(("name", name))
                .with_attribute(("description", description.as_str()))
                .write_empty()?;
        }
        Ok(())
    })?;
    Ok(())
}

fn write_model_variables<B: Copy + PartialEq>(
    w: &mut XmlWriter,
    table: &Variables<B>,
    variables: &[Fmi3Variable],
    clock: Option<&Fmi3Clock>,
) -> io::Result<()> {
    let owners = owners(table, variables);
    w.create_element("ModelVariables").write_inner_content(|w| {
        for v in variables {
            write_variable(w, table, &owners, clock, v)?;
        }
        if let Some(clock) = clock {
            write_clock(w, clock)?;
        }
        Ok(())
    })?;
    Ok(())
}

/// For each FMI 2.0 value reference, the FMI 3.0 value reference of the
/// variable it is an element of.
fn owners<B: Copy + PartialEq>(table: &Variables<B>, variables: &[Fmi3Variable]) -> Vec<u32> {
    let mut owners = vec![0; table.len()];
    for v in variables {
        for &element in &v.elements {
            owners[element as usize] = v.value_reference;
        }
    }
    owners
}

/// The value of `attribute` shared by every element, `None` if any differs or is absent.
fn common<T: PartialEq + Copy, B: Copy + PartialEq>(
    elements: &[&Variable<B>],
    attribute: impl Fn(&Variable<B>) -> Option<T>,
) -> Option<T> {
    let first = attribute(elements.first()?)?;
    elements.iter().all(|e| attribute(e) == Some(first)).then_some(first)
}

fn write_variable<B: Copy + PartialEq>(
    w: &mut XmlWriter,
    table: &Variables<B>,
    owners: &[u32],
    clock: Option<&Fmi3Clock>,
    v: &Fmi3Variable,
) -> io::Result<()> {
    let elements: Vec<&Variable<B>> = v.elements.iter().filter_map(|&vr| table.by_value_reference(vr)).collect();
    let head = elements[0];
    let (tag, declared_type) = match head.value_type {
        ValueType::Real => ("Float64", None),
        ValueType::Integer => ("Int32", None),
        ValueType::Boolean => ("Boolean", None),
        ValueType::Enumeration(ty) => ("Enumeration", Some(ty.name)),
    };
    let mut attributes: Vec<(&str, String)> = vec![
        ("name", v.name.clone()),
        ("valueReference", v.value_reference.to_string()),
        ("description", array_description(table, v)),
        ("causality", causality(head.causality).to_string()),
        ("variability", variability(head.variability).to_string()),
    ];
    if let Some(i) = head.initial {
        attributes.push(("initial", initial(i).to_string()));
    }
    // A clocked variable of the input clock (§2.4.7.4 `clocks`).
    if let Some(clock) = clock.filter(|_| head.clocked) {
        attributes.push(("clocks", clock.value_reference.to_string()));
    }
    if let Some(ty) = declared_type {
        attributes.push(("declaredType", ty.to_string()));
    }
    // An array has one unit: the LQR weights and gains, whose unit varies with
    // the state, declare none (their descriptions say the unit of each element).
    if let Some(unit) = common(&elements, |e| e.unit) {
        attributes.push(("unit", unit.to_string()));
        if let Some(display_unit) = common(&elements, |e| e.display_unit) {
            attributes.push(("displayUnit", display_unit.to_string()));
        }
    }
    let bound = |x: f64| if head.value_type == ValueType::Real { real(x) } else { format!("{}", x as i64) };
    if let Some(min) = common(&elements, |e| e.min) {
        attributes.push(("min", bound(min)));
    }
    if let Some(max) = common(&elements, |e| e.max) {
        attributes.push(("max", bound(max)));
    }
    if let Some(nominal) = common(&elements, |e| e.nominal) {
        attributes.push(("nominal", real(nominal)));
    }
    let starts: Option<Vec<Start>> = elements.iter().map(|e| e.start).collect();
    if let Some(starts) = starts {
        // Arrays: the elements' start values in row-major order (FMI 3.0 §2.2.7.1).
        let list: Vec<String> = starts.into_iter().map(start_value).collect();
        attributes.push(("start", list.join(" ")));
    }
    if let Some(state) = head.derivative_of {
        // FMI 3.0 names the state by its value reference (FMI 2.0: by index).
        attributes.push(("derivative", owners[state as usize].to_string()));
    }
    let element = w.create_element(tag).with_attributes(attributes.iter().map(|(key, value)| (*key, value.as_str())));
    if v.is_array() {
        element.write_inner_content(|w| {
            for extent in &v.dimensions {
                w.create_element("Dimension").with_attribute(("start", extent.to_string().as_str())).write_empty()?;
            }
            Ok(())
        })?;
    } else {
        element.write_empty()?;
    }
    Ok(())
}

/// Which dependencies of an FMI 2.0 variable one `ModelStructure` list shows
/// (`None`: the variable is not in that list).
type DependenciesOf<B> = fn(&Variable<B>) -> Option<&Dependencies>;

/// `ModelStructure` (FMI 3.0 §2.4.8): every output, every continuous-state
/// derivative, and the initial unknowns (outputs, calculated parameters and
/// derivatives with initial = calculated), each once per FMI 3.0 variable, its
/// dependencies being those of its elements in FMI 2.0, mapped to FMI 3.0
/// value references.
///
/// The FMI 2.0 lists name inputs and continuous states (FMI 2.0's knowns).
/// FMI 3.0 also counts parameters and time as knowns of `<Output>` and
/// `<ContinuousStateDerivative>`; they are not listed because every parameter
/// here is fixed (constant once initialization ends) and no output depends
/// on time explicitly, so the lists say what an importer can vary after
/// initialization, and `fmi3GetDirectionalDerivative` offers exactly those knowns.
fn write_model_structure<B: Copy + PartialEq>(
    w: &mut XmlWriter,
    table: &Variables<B>,
    variables: &[Fmi3Variable],
) -> io::Result<()> {
    let owners = owners(table, variables);
    let clock = sample_clock(table);
    let lists: [(&str, DependenciesOf<B>); 3] = [
        ("Output", |v| v.output_dependencies.as_ref().filter(|_| v.causality == Causality::Output)),
        ("ContinuousStateDerivative", |v| v.derivative_dependencies.as_ref().filter(|_| v.derivative_of.is_some())),
        ("InitialUnknown", |v| v.initial_dependencies.as_ref()),
    ];
    w.create_element("ModelStructure").write_inner_content(|w| {
        for (tag, dependencies_of) in lists {
            for v in variables {
                let elements: Vec<&Variable<B>> =
                    v.elements.iter().filter_map(|&vr| table.by_value_reference(vr)).collect();
                let per_element: Option<Vec<&Dependencies>> = elements.iter().map(|e| dependencies_of(e)).collect();
                let Some(per_element) = per_element else { continue };
                let element =
                    w.create_element(tag).with_attribute(("valueReference", v.value_reference.to_string().as_str()));
                let mut merged = merged_dependencies(&per_element, &owners);
                // §2.4.8: "all dependencies must be listed, also the
                // dependencies of clocked variables on their clocks".
                if let (Some(list), Some(clock), "Output") = (merged.as_mut(), &clock, tag) {
                    if elements.iter().any(|e| e.clocked) {
                        list.push(clock.value_reference);
                    }
                }
                match merged {
                    // An absent attribute means "depends on all knowns".
                    None => element.write_empty()?,
                    Some(list) => {
                        let list: Vec<String> = list.iter().map(u32::to_string).collect();
                        element.with_attribute(("dependencies", list.join(" ").as_str())).write_empty()?
                    }
                };
            }
        }
        Ok(())
    })?;
    Ok(())
}

/// The dependencies of a variable whose elements have `per_element`, as FMI
/// 3.0 value references: ascending and without duplicates (an array known
/// stands for all its elements, FMI 3.0 §2.4.8). `None` when some element
/// depends on every known.
fn merged_dependencies(per_element: &[&Dependencies], owners: &[u32]) -> Option<Vec<u32>> {
    let mut merged = Vec::new();
    for dependencies in per_element {
        match dependencies {
            Dependencies::All => return None,
            Dependencies::Only(vrs) => merged.extend(vrs.iter().map(|&vr| owners[vr as usize])),
        }
    }
    merged.sort_unstable();
    merged.dedup();
    Some(merged)
}

//! Renders an FMU's FMI 3.0 `modelDescription.xml` from the same variable
//! table as the FMI 2.0 one ([`crate::xml2`]): runs of scalars as arrays
//! ([`crate::arrays`]), the variables of FMI 3.0 only as they are, in the
//! element order of the FMI 3.0.2 schema (`fmi3ModelDescription.xsd`).

use std::io;

use quick_xml::events::{BytesDecl, Event};

use crate::arrays::{array_description, Fmi3Variable};
use crate::description::Interfaces;
use crate::variables::{Causality, Dependencies, Dimension, Start, ValueType, Variable, Variables, LOG_CATEGORIES};
use crate::xml2::{
    authorship_attributes, causality, guid_of, initial, real, start_value, variability, write_default_experiment,
    write_unit_definitions, XmlWriter,
};

/// The generated FMI 3.0 description and the instantiation token inside it.
pub struct Fmi3ModelDescription {
    pub xml: String,
    pub instantiation_token: String,
}

/// Renders the FMI 3.0 description. The instantiation token is computed as the
/// FMI 2.0 GUID is: the FNV-1a 128 hash of the description rendered with an
/// empty token, in `{8-4-4-4-12}` form.
pub fn generate<B: Copy + PartialEq>(
    table: &Variables<B>,
    variables: &[Fmi3Variable],
    interfaces: &Interfaces,
) -> io::Result<Fmi3ModelDescription> {
    let instantiation_token = guid_of(&render(table, variables, interfaces, "")?);
    let xml = render(table, variables, interfaces, &instantiation_token)?;
    Ok(Fmi3ModelDescription { xml, instantiation_token })
}

fn render<B: Copy + PartialEq>(
    table: &Variables<B>,
    variables: &[Fmi3Variable],
    interfaces: &Interfaces,
    instantiation_token: &str,
) -> io::Result<String> {
    let info = table.info;
    let mut w = quick_xml::Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let authorship = authorship_attributes(table);
    w.create_element("fmiModelDescription")
        .new_line()
        .with_attribute(("fmiVersion", "3.0"))
        .with_attribute(("modelName", info.model_identifier))
        .with_attribute(("instantiationToken", instantiation_token))
        .with_attribute(("description", info.description))
        .with_attributes(authorship.iter().map(|(k, v)| (*k, v.as_str())))
        .with_attribute(("variableNamingConvention", "structured"))
        .write_inner_content(|w| {
            // The interfaces, in schema order.
            if interfaces.model_exchange {
                write_model_exchange(w, info.model_identifier, interfaces)?;
            }
            if interfaces.co_simulation.is_some() {
                write_co_simulation(w, info.model_identifier, interfaces)?;
            }
            if interfaces.scheduled_execution {
                write_scheduled_execution(w, info.model_identifier, interfaces)?;
            }
            write_unit_definitions(w, &table.units_where(|v| v.editions.has_fmi3()))?;
            write_type_definitions(w, table)?;
            write_log_categories(w)?;
            if let Some(e) = info.default_experiment {
                write_default_experiment(w, e)?;
            }
            write_model_variables(w, table, variables)?;
            write_model_structure(w, table, variables)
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

/// Capabilities every interface declares (FMI 3.0 §2.4.2 `fmi3InterfaceType`).
fn common_capabilities(interfaces: &Interfaces) -> [(&'static str, &'static str); 5] {
    [
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canGetAndSetFMUState", flag(interfaces.fmu_state)),
        ("canSerializeFMUState", flag(interfaces.fmu_state)),
        ("providesDirectionalDerivatives", flag(interfaces.derivatives)),
        ("providesAdjointDerivatives", flag(interfaces.derivatives)),
    ]
}

fn write_model_exchange(w: &mut XmlWriter, model_identifier: &str, interfaces: &Interfaces) -> io::Result<()> {
    w.create_element("ModelExchange")
        .new_line()
        .with_attribute(("modelIdentifier", model_identifier))
        .with_attributes(common_capabilities(interfaces))
        // Nothing happens at the end of an integrator step.
        .with_attribute(("needsCompletedIntegratorStep", "false"))
        .write_empty()?;
    Ok(())
}

fn write_co_simulation(w: &mut XmlWriter, model_identifier: &str, interfaces: &Interfaces) -> io::Result<()> {
    let Some(cs) = interfaces.co_simulation else { return Ok(()) };
    let fixed_step = cs.fixed_internal_step.map(real);
    let mut element = w
        .create_element("CoSimulation")
        .new_line()
        .with_attribute(("modelIdentifier", model_identifier))
        .with_attributes(common_capabilities(interfaces))
        .with_attributes([
            ("canHandleVariableCommunicationStepSize", flag(cs.variable_step_size)),
            ("hasEventMode", flag(cs.has_event_mode)),
            // No intermediate-update callback: a step is computed in one piece.
            ("providesIntermediateUpdate", "false"),
            ("mightReturnEarlyFromDoStep", flag(cs.might_return_early)),
            ("canReturnEarlyAfterIntermediateUpdate", "false"),
        ]);
    if let Some(step) = &fixed_step {
        element = element.with_attribute(("fixedInternalStepSize", step.as_str()));
    }
    element.write_empty()?;
    Ok(())
}

/// Scheduled Execution (FMI 3.0 chapter 5): the model partitions of the input clocks.
fn write_scheduled_execution(w: &mut XmlWriter, model_identifier: &str, interfaces: &Interfaces) -> io::Result<()> {
    w.create_element("ScheduledExecution")
        .new_line()
        .with_attribute(("modelIdentifier", model_identifier))
        .with_attributes(common_capabilities(interfaces))
        .write_empty()?;
    Ok(())
}

fn write_type_definitions<B: Copy + PartialEq>(w: &mut XmlWriter, table: &Variables<B>) -> io::Result<()> {
    let types = table.enumeration_types_where(|v| v.editions.has_fmi3());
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
/// 3.0, without `logStatusPending` (FMI 3.0 has no pending status).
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
) -> io::Result<()> {
    let owners = Owners::new(variables);
    w.create_element("ModelVariables").write_inner_content(|w| {
        for v in variables {
            write_variable(w, table, &owners, v)?;
        }
        Ok(())
    })?;
    Ok(())
}

/// For each value reference of the table, the FMI 3.0 value reference of the
/// variable it belongs to (a run's elements: the run's).
pub(crate) struct Owners(std::collections::HashMap<u32, u32>);

impl Owners {
    pub(crate) fn new(variables: &[Fmi3Variable]) -> Owners {
        Owners(variables.iter().flat_map(|v| v.elements.iter().map(move |&e| (e, v.value_reference))).collect())
    }

    pub(crate) fn of(&self, vr: u32) -> Option<u32> {
        self.0.get(&vr).copied()
    }
}

/// The value of `attribute` shared by every element, `None` if any differs or is absent.
fn common<T: PartialEq + Copy, B: Copy + PartialEq>(
    elements: &[&Variable<B>],
    attribute: impl Fn(&Variable<B>) -> Option<T>,
) -> Option<T> {
    let first = attribute(elements.first()?)?;
    elements.iter().all(|e| attribute(e) == Some(first)).then_some(first)
}

fn bound_text(value_type: ValueType, x: f64) -> String {
    if value_type.is_float() {
        real(x)
    } else {
        format!("{}", x as i64)
    }
}

fn write_variable<B: Copy + PartialEq>(
    w: &mut XmlWriter,
    table: &Variables<B>,
    owners: &Owners,
    v: &Fmi3Variable,
) -> io::Result<()> {
    let elements: Vec<&Variable<B>> = v.elements.iter().filter_map(|&vr| table.by_value_reference(vr)).collect();
    let head = elements[0];
    let tag = head.value_type.fmi3_name();
    let mut attributes: Vec<(&str, String)> = vec![
        ("name", v.name.clone()),
        ("valueReference", v.value_reference.to_string()),
        ("description", array_description(table, v)),
        ("causality", causality(head.causality).to_string()),
        ("variability", variability(head.variability).to_string()),
    ];
    if head.value_type != ValueType::Clock {
        if let Some(i) = head.initial {
            attributes.push(("initial", initial(i).to_string()));
        }
    }
    if !head.clocks.is_empty() {
        let list: Vec<String> = head.clocks.iter().map(u32::to_string).collect();
        attributes.push(("clocks", list.join(" ")));
    }
    if let ValueType::Enumeration(ty) = head.value_type {
        attributes.push(("declaredType", ty.name.to_string()));
    }
    // A run has one unit: a run whose elements' units differ declares none
    // (its description should say the unit of each element).
    if let Some(unit) = common(&elements, |e| e.unit) {
        attributes.push(("unit", unit.to_string()));
        if let Some(display_unit) = common(&elements, |e| e.display_unit) {
            attributes.push(("displayUnit", display_unit.to_string()));
        }
    }
    if head.value_type.is_numeric() {
        if let Some(min) = common(&elements, |e| e.min) {
            attributes.push(("min", bound_text(head.value_type, min)));
        }
        if let Some(max) = common(&elements, |e| e.max) {
            attributes.push(("max", bound_text(head.value_type, max)));
        }
    }
    if let Some(nominal) = common(&elements, |e| e.nominal) {
        attributes.push(("nominal", real(nominal)));
    }
    let child_starts = matches!(head.value_type, ValueType::String | ValueType::Binary);
    let starts: Vec<Start> = if v.is_run() {
        elements.iter().map(|e| e.start).collect::<Option<Vec<_>>>().unwrap_or_default()
    } else if head.is_array() {
        head.array_start.clone()
    } else {
        head.start.into_iter().collect()
    };
    if !starts.is_empty() && !child_starts {
        // Arrays: the elements' start values in row-major order (FMI 3.0 §2.2.7.1).
        let list: Vec<String> = starts.iter().copied().map(start_value).collect();
        attributes.push(("start", list.join(" ")));
    }
    if let Some(state) = head.derivative_of {
        // FMI 3.0 names the state by its value reference (FMI 2.0: by index).
        attributes.push(("derivative", owners.of(state).unwrap_or(state).to_string()));
    }
    if head.reinit {
        attributes.push(("reinit", "true".to_string()));
    }
    if let Some(clock) = head.clock {
        attributes.push(("intervalVariability", clock.interval_variability.name().to_string()));
        if let Some(interval) = clock.interval {
            attributes.push(("intervalDecimal", real(interval)));
        }
        if let Some(shift) = clock.shift {
            attributes.push(("shiftDecimal", real(shift)));
        }
        if let Some(priority) = clock.priority {
            attributes.push(("priority", priority.to_string()));
        }
        if clock.can_be_deactivated {
            attributes.push(("canBeDeactivated", "true".to_string()));
        }
    }
    let element = w.create_element(tag).with_attributes(attributes.iter().map(|(key, value)| (*key, value.as_str())));
    // A run's elements have no aliases (the checks refuse them): only a scalar's or an array's own.
    let aliases = if v.is_run() { &[][..] } else { &head.aliases[..] };
    let has_children = v.is_array() || (child_starts && !starts.is_empty()) || !aliases.is_empty();
    if has_children {
        element.write_inner_content(|w| {
            for extent in &v.dimensions {
                match extent {
                    Dimension::Fixed(n) => {
                        w.create_element("Dimension").with_attribute(("start", n.to_string().as_str())).write_empty()?
                    }
                    Dimension::Parameter(vr) => w
                        .create_element("Dimension")
                        .with_attribute(("valueReference", vr.to_string().as_str()))
                        .write_empty()?,
                };
            }
            if child_starts {
                for start in &starts {
                    w.create_element("Start").with_attribute(("value", start_value(*start).as_str())).write_empty()?;
                }
            }
            // After <Dimension> and <Start>, as the schema orders them (fmi3Variable.xsd).
            for alias in aliases {
                let mut element = w
                    .create_element("Alias")
                    .with_attribute(("name", alias.name))
                    .with_attribute(("description", alias.description));
                if let Some(display_unit) = alias.display_unit {
                    element = element.with_attribute(("displayUnit", display_unit));
                }
                element.write_empty()?;
            }
            Ok(())
        })?;
    } else {
        element.write_empty()?;
    }
    Ok(())
}

/// Which dependencies of a table variable one `ModelStructure` list shows
/// (`None`: the variable is not in that list).
type DependenciesOf<B> = fn(&Variable<B>) -> Option<&Dependencies>;

/// `ModelStructure` (FMI 3.0 §2.4.8): every output, every continuous-state
/// derivative, the initial unknowns and the event indicators, each once per
/// FMI 3.0 variable, its dependencies being those of its elements in the
/// table, mapped to FMI 3.0 value references.
fn write_model_structure<B: Copy + PartialEq>(
    w: &mut XmlWriter,
    table: &Variables<B>,
    variables: &[Fmi3Variable],
) -> io::Result<()> {
    let owners = Owners::new(variables);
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
                match merged_dependencies(&per_element, &owners) {
                    // An absent attribute means "depends on all knowns".
                    None => element.write_empty()?,
                    Some(list) => {
                        let list: Vec<String> = list.iter().map(u32::to_string).collect();
                        element.with_attribute(("dependencies", list.join(" ").as_str())).write_empty()?
                    }
                };
            }
        }
        for v in variables {
            let is_indicator =
                v.elements.iter().filter_map(|&vr| table.by_value_reference(vr)).any(|e| e.event_indicator);
            if is_indicator {
                w.create_element("EventIndicator")
                    .with_attribute(("valueReference", v.value_reference.to_string().as_str()))
                    .write_empty()?;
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
fn merged_dependencies(per_element: &[&Dependencies], owners: &Owners) -> Option<Vec<u32>> {
    let mut merged = Vec::new();
    for dependencies in per_element {
        match dependencies {
            Dependencies::All => return None,
            Dependencies::Only(vrs) => merged.extend(vrs.iter().map(|&vr| owners.of(vr).unwrap_or(vr))),
        }
    }
    merged.sort_unstable();
    merged.dedup();
    Some(merged)
}

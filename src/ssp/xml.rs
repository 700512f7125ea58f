//! The XML of an SSP package: `SystemStructure.ssd` (SSP 1.0 `ssd:`, in schema
//! order) and the `.ssv` parameter sets, written with quick-xml from the checked
//! [`System`].

use super::*;

fn finish(w: XmlWriter) -> io::Result<String> {
    let mut xml = String::from_utf8(w.into_inner()).map_err(|e| io::Error::new(io::ErrorKind::InvalidData, e))?;
    xml.push('\n');
    Ok(xml)
}

pub(super) fn render_ssd(system: &System, bindings: &HashMap<&str, String>) -> io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let units = referenced_units(system);
    w.create_element("ssd:SystemStructureDescription")
        .new_line()
        .with_attribute(("xmlns:ssd", SSD_NAMESPACE))
        .with_attribute(("xmlns:ssc", SSC_NAMESPACE))
        .with_attribute(("xmlns:osp", OSP_NAMESPACE))
        .with_attribute(("xmlns:oms", OMS_NAMESPACE))
        .with_attribute(("version", "1.0"))
        .with_attribute(("name", system.name.as_str()))
        .with_attribute(("generationTool", GENERATION_TOOL))
        .write_inner_content(|w| {
            write_system(w, system, bindings, &system.experiment)?;
            if !units.is_empty() {
                w.create_element("ssd:Units").write_inner_content(|w| {
                    for unit in &units {
                        write_unit(w, unit)?;
                    }
                    Ok(())
                })?;
            }
            write_default_experiment(w, &system.experiment)
        })?;
    finish(w)
}

fn write_system(
    w: &mut XmlWriter,
    system: &System,
    bindings: &HashMap<&str, String>,
    experiment: &Experiment,
) -> io::Result<()> {
    let mut element = w.create_element("ssd:System").with_attribute(("name", system.name.as_str()));
    if let Some(description) = &system.description {
        element = element.with_attribute(("description", description.as_str()));
    }
    element.write_inner_content(|w| {
        w.create_element("ssd:Elements").write_inner_content(|w| {
            for component in &system.components {
                write_component(w, component, bindings.get(component.name.as_str()))?;
            }
            Ok(())
        })?;
        if !system.connections.is_empty() {
            w.create_element("ssd:Connections").write_inner_content(|w| {
                for c in &system.connections {
                    w.create_element("ssd:Connection")
                        .with_attributes([
                            ("startElement", c.start_element.as_str()),
                            ("startConnector", c.start_connector.as_str()),
                            ("endElement", c.end_element.as_str()),
                            ("endConnector", c.end_connector.as_str()),
                        ])
                        .write_empty()?;
                }
                Ok(())
            })?;
        }
        // TSystem: Annotations come last, after Connections.
        write_oms_annotation(w, experiment)
    })?;
    Ok(())
}

/// OMSimulator's master for this system: its fixed-step master at the step of
/// `DefaultExperiment` (the same step libcosim takes from the OSP annotation).
fn write_oms_annotation(w: &mut XmlWriter, experiment: &Experiment) -> io::Result<()> {
    w.create_element("ssd:Annotations").write_inner_content(|w| {
        w.create_element("ssc:Annotation").with_attribute(("type", OMS_ANNOTATION_TYPE)).write_inner_content(|w| {
            w.create_element("oms:Annotations").write_inner_content(|w| {
                w.create_element("oms:SimulationInformation").write_inner_content(|w| {
                    w.create_element("oms:FixedStepMaster")
                        .with_attribute(("description", OMS_FIXED_STEP_MASTER))
                        .with_attribute(("stepSize", real(experiment.step).as_str()))
                        .with_attribute(("relativeTolerance", OMS_RELATIVE_TOLERANCE))
                        .write_empty()?;
                    Ok(())
                })?;
                Ok(())
            })?;
            Ok(())
        })?;
        Ok(())
    })?;
    Ok(())
}

fn write_component(w: &mut XmlWriter, component: &Component, binding: Option<&String>) -> io::Result<()> {
    let source = component.source();
    let element = w.create_element("ssd:Component").with_attributes([
        ("name", component.name.as_str()),
        ("type", FMU_COMPONENT_TYPE),
        ("source", source.as_str()),
        ("implementation", "CoSimulation"),
    ]);
    if component.connectors.is_empty() && binding.is_none() {
        element.write_empty()?;
        return Ok(());
    }
    element.write_inner_content(|w| {
        // TElement order: Connectors, ElementGeometry, ParameterBindings.
        if !component.connectors.is_empty() {
            w.create_element("ssd:Connectors").write_inner_content(|w| {
                for c in &component.connectors {
                    write_connector(w, c)?;
                }
                Ok(())
            })?;
        }
        if let Some(source) = binding {
            w.create_element("ssd:ParameterBindings").write_inner_content(|w| {
                w.create_element("ssd:ParameterBinding").with_attribute(("source", source.as_str())).write_empty()?;
                Ok(())
            })?;
        }
        Ok(())
    })?;
    Ok(())
}

fn write_connector(w: &mut XmlWriter, c: &Connector) -> io::Result<()> {
    let mut element = w.create_element("ssd:Connector").with_attribute(("name", c.name.as_str()));
    if let Some(description) = &c.description {
        element = element.with_attribute(("description", description.as_str()));
    }
    element.with_attribute(("kind", kind(c.kind))).write_inner_content(|w| {
        let mut ty = w.create_element(type_element("ssc", c.ty));
        if let Some(unit) = &c.unit {
            ty = ty.with_attribute(("unit", unit.as_str()));
        }
        ty.write_empty()?;
        Ok(())
    })?;
    Ok(())
}

fn referenced_units(system: &System) -> Vec<&Unit> {
    let used: HashSet<&str> =
        system.components.iter().flat_map(|c| &c.connectors).filter_map(|c| c.unit.as_deref()).collect();
    system.units.iter().filter(|u| used.contains(u.name.as_str())).collect()
}

fn write_unit(w: &mut XmlWriter, unit: &Unit) -> io::Result<()> {
    w.create_element("ssc:Unit").with_attribute(("name", unit.name.as_str())).write_inner_content(|w| {
        let exponents = [
            ("kg", unit.kg),
            ("m", unit.m),
            ("s", unit.s),
            ("A", unit.a),
            ("K", unit.k),
            ("mol", unit.mol),
            ("cd", unit.cd),
            ("rad", unit.rad),
        ];
        let mut attributes: Vec<(&str, String)> =
            exponents.iter().filter(|(_, e)| *e != 0).map(|(name, e)| (*name, e.to_string())).collect();
        // Factor 1 and offset 0 are the schema defaults.
        if unit.factor != 1.0 {
            attributes.push(("factor", real(unit.factor)));
        }
        if unit.offset != 0.0 {
            attributes.push(("offset", real(unit.offset)));
        }
        w.create_element("ssc:BaseUnit")
            .with_attributes(attributes.iter().map(|(k, v)| (*k, v.as_str())))
            .write_empty()?;
        Ok(())
    })?;
    Ok(())
}

fn write_default_experiment(w: &mut XmlWriter, experiment: &Experiment) -> io::Result<()> {
    w.create_element("ssd:DefaultExperiment")
        .with_attribute(("startTime", real(experiment.start).as_str()))
        .with_attribute(("stopTime", real(experiment.stop).as_str()))
        .write_inner_content(|w| {
            w.create_element("ssd:Annotations").write_inner_content(|w| {
                w.create_element("ssc:Annotation").with_attribute(("type", OSP_ANNOTATION_TYPE)).write_inner_content(
                    |w| {
                        w.create_element("osp:Algorithm").write_inner_content(|w| {
                            w.create_element("osp:FixedStepAlgorithm")
                                .with_attribute(("baseStepSize", real(experiment.step).as_str()))
                                .write_empty()?;
                            Ok(())
                        })?;
                        Ok(())
                    },
                )?;
                Ok(())
            })?;
            Ok(())
        })?;
    Ok(())
}

pub(super) fn render_ssv(name: &str, parameters: &[(&str, &Value)]) -> io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    w.create_element("ssv:ParameterSet")
        .new_line()
        .with_attribute(("xmlns:ssv", SSV_NAMESPACE))
        .with_attribute(("version", "1.0"))
        .with_attribute(("name", name))
        .with_attribute(("generationTool", GENERATION_TOOL))
        .write_inner_content(|w| {
            w.create_element("ssv:Parameters").write_inner_content(|w| {
                for &(name, value) in parameters {
                    w.create_element("ssv:Parameter").with_attribute(("name", name)).write_inner_content(|w| {
                        let text = match value {
                            Value::Real(x) => real(*x),
                            Value::Integer(n) => n.to_string(),
                            Value::Boolean(b) => b.to_string(),
                            Value::String(s) => s.clone(),
                        };
                        w.create_element(type_element("ssv", value.signal_type()))
                            .with_attribute(("value", text.as_str()))
                            .write_empty()?;
                        Ok(())
                    })?;
                }
                Ok(())
            })?;
            Ok(())
        })?;
    finish(w)
}

fn type_element(prefix: &str, ty: SignalType) -> String {
    let name = match ty {
        SignalType::Real => "Real",
        SignalType::Integer => "Integer",
        SignalType::Boolean => "Boolean",
        SignalType::String => "String",
    };
    format!("{prefix}:{name}")
}

fn kind(k: ConnectorKind) -> &'static str {
    match k {
        ConnectorKind::Input => "input",
        ConnectorKind::Output => "output",
        ConnectorKind::Parameter => "parameter",
        ConnectorKind::CalculatedParameter => "calculatedParameter",
    }
}

/// Shortest text that reads back as the same f64, in `xs:double` syntax
/// (finite values only: [`check`] refuses the others).
fn real(x: f64) -> String {
    format!("{x:?}")
}

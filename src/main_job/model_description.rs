//! The parts of an FMU's `modelDescription.xml` the main job needs: value
//! references, types and enumeration items by name, and the GUID. Read with
//! quick-xml, as an external importer reads it (not from the Rust table).

use std::collections::HashMap;

use quick_xml::events::{BytesStart, Event};
use quick_xml::{Reader, XmlVersion};

/// The base type of a `ScalarVariable`: decides which fmi2Get/Set function to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    /// Set and read through fmi2SetInteger / fmi2GetInteger.
    Enumeration,
    String,
}

#[derive(Debug, Clone)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub var_type: VarType,
    pub causality: String,
    /// The `initial` attribute, where declared.
    pub initial: Option<String>,
    pub declared_type: Option<String>,
    pub unit: Option<String>,
    pub start: Option<String>,
}

/// What the main job needs from `modelDescription.xml`.
#[derive(Debug, Clone, Default)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    /// From the `<CoSimulation>` element: names the shared library.
    pub model_identifier: String,
    /// In document order (the order a reader of the XML sees).
    pub variables: Vec<Variable>,
    /// Enumeration type name → its items (name, value).
    pub enumerations: HashMap<String, Vec<(String, i32)>>,
}

impl ModelDescription {
    pub fn parse(xml: &str) -> Result<Self, String> {
        let mut md = ModelDescription::default();
        let mut reader = Reader::from_str(xml);
        let mut has_cosimulation = false;
        // The SimpleType whose items are being read, and the open ScalarVariable.
        let mut simple_type: Option<String> = None;
        let mut variable: Option<Variable> = None;
        loop {
            let event = reader.read_event().map_err(|e| format!("modelDescription.xml: {e}"))?;
            match event {
                Event::Start(ref e) | Event::Empty(ref e) => {
                    let empty = matches!(event, Event::Empty(_));
                    let attrs = attributes(e)?;
                    let get = |k: &str| attrs.get(k).cloned();
                    match e.local_name().as_ref() {
                        "fmiModelDescription" => {
                            md.fmi_version = get("fmiVersion").unwrap_or_default();
                            md.model_name = get("modelName").unwrap_or_default();
                            md.guid = get("guid").ok_or("modelDescription.xml has no guid")?;
                        }
                        "CoSimulation" => {
                            has_cosimulation = true;
                            md.model_identifier =
                                get("modelIdentifier").ok_or("<CoSimulation> has no modelIdentifier")?;
                        }
                        "SimpleType" => simple_type = get("name"),
                        "Item" => {
                            if let (Some(t), Some(name), Some(value)) = (&simple_type, get("name"), get("value")) {
                                let value = value.parse().map_err(|_| format!("bad enumeration value {value:?}"))?;
                                md.enumerations.entry(t.clone()).or_default().push((name, value));
                            }
                        }
                        "ScalarVariable" => {
                            let name = get("name").ok_or("ScalarVariable without name")?;
                            let vr = get("valueReference")
                                .and_then(|v| v.parse().ok())
                                .ok_or_else(|| format!("{name}: bad valueReference"))?;
                            let v = Variable {
                                name,
                                value_reference: vr,
                                var_type: VarType::Real,
                                causality: get("causality").unwrap_or_else(|| "local".into()),
                                initial: get("initial"),
                                declared_type: None,
                                unit: None,
                                start: None,
                            };
                            if empty {
                                return Err(format!("{}: ScalarVariable has no type", v.name));
                            }
                            variable = Some(v);
                        }
                        tag @ ("Real" | "Integer" | "Boolean" | "Enumeration" | "String") => {
                            // Type elements also occur inside TypeDefinitions; only
                            // those inside a ScalarVariable describe a variable.
                            if let Some(v) = variable.as_mut() {
                                v.var_type = match tag {
                                    "Real" => VarType::Real,
                                    "Integer" => VarType::Integer,
                                    "Boolean" => VarType::Boolean,
                                    "Enumeration" => VarType::Enumeration,
                                    _ => VarType::String,
                                };
                                v.declared_type = get("declaredType");
                                v.unit = get("unit");
                                v.start = get("start");
                            }
                        }
                        _ => {}
                    }
                }
                Event::End(ref e) => match e.local_name().as_ref() {
                    "ScalarVariable" => {
                        if let Some(v) = variable.take() {
                            md.variables.push(v);
                        }
                    }
                    "SimpleType" => simple_type = None,
                    _ => {}
                },
                Event::Eof => break,
                _ => {}
            }
        }
        if !has_cosimulation {
            return Err("the FMU does not support Co-Simulation".into());
        }
        Ok(md)
    }

    pub fn variable(&self, name: &str) -> Result<&Variable, String> {
        self.variables.iter().find(|v| v.name == name).ok_or_else(|| format!("the FMU has no variable named {name:?}"))
    }

    /// All variables with `causality="output"`, in document order.
    pub fn outputs(&self) -> Vec<&Variable> {
        self.variables.iter().filter(|v| v.causality == "output").collect()
    }

    /// Names of all variables with `causality="output"`, in document order.
    #[allow(dead_code)] // for tests/main_job.rs
    pub fn output_names(&self) -> Vec<String> {
        self.outputs().into_iter().map(|v| v.name.clone()).collect()
    }

    /// The integer value of an enumeration item, looked up by name so that the
    /// scenarios do not depend on how the FMU numbers its items.
    pub fn enum_value(&self, variable: &str, item: &str) -> Result<i32, String> {
        let v = self.variable(variable)?;
        let t = v.declared_type.as_ref().ok_or_else(|| format!("{variable} has no declaredType"))?;
        self.enumerations
            .get(t)
            .and_then(|items| items.iter().find(|(n, _)| n == item))
            .map(|(_, value)| *value)
            .ok_or_else(|| format!("enumeration {t} has no item {item:?}"))
    }
}

fn attributes(e: &BytesStart) -> Result<HashMap<String, String>, String> {
    let mut out = HashMap::new();
    for attr in e.attributes() {
        let attr = attr.map_err(|err| format!("modelDescription.xml: {err}"))?;
        let key = attr.key.as_ref().to_string();
        let value =
            attr.normalized_value(XmlVersion::Implicit1_0).map_err(|err| format!("modelDescription.xml: {err}"))?;
        out.insert(key, value.into_owned());
    }
    Ok(out)
}

//! The SSP writer (`heli_fmu::ssp`): XML structure and element order, escaping,
//! the rules it enforces, and byte-for-byte determinism of the archive.
//! (`tests/python/test_ssp.py` validates the output against the SSP 1.0 XSDs and
//! runs it in libcosim.)

use std::fs;
use std::io::Read;
use std::path::{Path, PathBuf};

use heli_fmu::description::{self, UNITS};
use heli_fmu::ssp::{
    check, render, write_ssp, Component, Connection, Connector, ConnectorKind, Experiment, Parameter, ParameterFiles,
    SignalType, SspError, System, Unit, Value, SSD_ENTRY,
};
use quick_xml::events::Event;
use quick_xml::{Reader, XmlVersion};

fn connector(name: &str, kind: ConnectorKind, ty: SignalType, unit: Option<&str>) -> Connector {
    Connector { name: name.to_string(), kind, ty, unit: unit.map(str::to_string), description: None }
}

/// A temporary folder of its own per test (removed at the end of the test).
struct TempDir(PathBuf);

impl TempDir {
    fn new(tag: &str) -> TempDir {
        let path = std::env::temp_dir().join(format!("heli-fmu-ssp-{tag}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&path);
        fs::create_dir_all(&path).unwrap();
        TempDir(path)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.0);
    }
}

/// Plant and controller in the shape of the split system (FMU files need not exist to render).
fn system(fmu_dir: &Path) -> System {
    let plant = Component {
        name: "Plant".into(),
        fmu_path: fmu_dir.join("HelicopterPlant.fmu"),
        connectors: vec![
            connector("delta_lat", ConnectorKind::Input, SignalType::Real, Some("rad")),
            connector("u", ConnectorKind::Output, SignalType::Real, Some("ft/s")),
            connector("seed", ConnectorKind::Parameter, SignalType::Integer, None),
        ],
    };
    let mut controller_connectors = vec![
        connector("u", ConnectorKind::Input, SignalType::Real, Some("ft/s")),
        connector("delta_lat", ConnectorKind::Output, SignalType::Real, Some("rad")),
        connector("saturated_channels", ConnectorKind::Output, SignalType::Integer, None),
        connector("enabled", ConnectorKind::Parameter, SignalType::Boolean, None),
        connector("label", ConnectorKind::Parameter, SignalType::String, None),
    ];
    controller_connectors[0].description = Some("measured u <&> \"quoted\" 'apostrophe'".into());
    let controller = Component {
        name: "Controller".into(),
        fmu_path: fmu_dir.join("HelicopterController.fmu"),
        connectors: controller_connectors,
    };
    System {
        name: "HelicopterSystem".into(),
        description: Some("plant & controller".into()),
        components: vec![plant, controller],
        connections: vec![
            Connection::new("Controller", "delta_lat", "Plant", "delta_lat"),
            Connection::new("Plant", "u", "Controller", "u"),
        ],
        parameters: vec![
            Parameter::new("Plant", "seed", Value::Integer(-3)),
            Parameter::new("Controller", "enabled", Value::Boolean(false)),
            Parameter::new("Controller", "label", Value::String("a<b & \"c\"".into())),
            Parameter::new("Controller", "Q[1]", Value::Real(1e-7)),
        ],
        parameter_files: ParameterFiles::PerComponent,
        units: UNITS.iter().map(Unit::from).collect(),
        experiment: Experiment { start: 0.0, stop: 20.0, step: 0.01 },
    }
}

/// `(depth, qualified name, attributes)` of one start or empty element.
type Element = (usize, String, Vec<(String, String)>);

/// Every start / empty element, in document order.
fn elements(xml: &str) -> Vec<Element> {
    let mut reader = Reader::from_str(xml);
    let mut depth = 0;
    let mut out = Vec::new();
    loop {
        match reader.read_event().unwrap() {
            Event::Start(e) => {
                out.push((depth, name_of(&e), attributes(&e)));
                depth += 1;
            }
            Event::Empty(e) => out.push((depth, name_of(&e), attributes(&e))),
            Event::End(_) => depth -= 1,
            Event::Eof => break,
            _ => {}
        }
    }
    assert_eq!(depth, 0, "unbalanced XML");
    out
}

fn name_of(e: &quick_xml::events::BytesStart) -> String {
    e.name().as_ref().to_string()
}

fn attributes(e: &quick_xml::events::BytesStart) -> Vec<(String, String)> {
    e.attributes()
        .map(|a| {
            let a = a.unwrap();
            let key = a.key.as_ref().to_string();
            (key, a.normalized_value(XmlVersion::Implicit1_0).unwrap().into_owned())
        })
        .collect()
}

fn attribute<'a>(attributes: &'a [(String, String)], key: &str) -> Option<&'a str> {
    attributes.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str())
}

/// The children (names) of the first element called `parent`.
fn children(tree: &[Element], parent: &str) -> Vec<String> {
    let start = tree.iter().position(|(_, name, _)| name == parent).unwrap_or_else(|| panic!("no {parent}"));
    let depth = tree[start].0;
    tree[start + 1..]
        .iter()
        .take_while(|(d, _, _)| *d > depth)
        .filter(|(d, _, _)| *d == depth + 1)
        .map(|(_, n, _)| n.clone())
        .collect()
}

#[test]
fn ssd_has_the_schema_element_order_and_the_osp_step_size() {
    let package = render(&system(Path::new("/fmus"))).unwrap();
    let tree = elements(&package.ssd);
    let (_, root, root_attributes) = &tree[0];
    assert_eq!(root, "ssd:SystemStructureDescription");
    assert_eq!(attribute(root_attributes, "version"), Some("1.0"));
    assert_eq!(
        attribute(root_attributes, "xmlns:ssd"),
        Some("http://ssp-standard.org/SSP1/SystemStructureDescription")
    );
    assert_eq!(attribute(root_attributes, "xmlns:ssc"), Some("http://ssp-standard.org/SSP1/SystemStructureCommon"));
    assert_eq!(children(&tree, "ssd:SystemStructureDescription"), ["ssd:System", "ssd:Units", "ssd:DefaultExperiment"]);
    // TSystem: Elements, Connections, then Annotations (OMSimulator's master).
    assert_eq!(children(&tree, "ssd:System"), ["ssd:Elements", "ssd:Connections", "ssd:Annotations"]);
    assert_eq!(children(&tree, "ssd:Elements"), ["ssd:Component", "ssd:Component"]);
    // TElement: Connectors before ParameterBindings.
    assert_eq!(children(&tree, "ssd:Component"), ["ssd:Connectors", "ssd:ParameterBindings"]);

    let components: Vec<_> = tree.iter().filter(|(_, n, _)| n == "ssd:Component").collect();
    assert_eq!(attribute(&components[0].2, "name"), Some("Plant"));
    assert_eq!(attribute(&components[0].2, "source"), Some("resources/HelicopterPlant.fmu"));
    assert_eq!(attribute(&components[0].2, "type"), Some("application/x-fmu-sharedlibrary"));
    assert_eq!(attribute(&components[1].2, "source"), Some("resources/HelicopterController.fmu"));

    let bindings: Vec<_> = tree
        .iter()
        .filter(|(_, n, _)| n == "ssd:ParameterBinding")
        .map(|(_, _, a)| attribute(a, "source").unwrap())
        .collect();
    assert_eq!(bindings, ["resources/Plant.ssv", "resources/Controller.ssv"]);

    // Connector types: Real with its unit, the others without.
    let types: Vec<_> = tree
        .iter()
        .filter(|(_, n, _)| n.starts_with("ssc:") && n != "ssc:Unit" && n != "ssc:BaseUnit" && n != "ssc:Annotation")
        .map(|(_, n, a)| (n.as_str(), attribute(a, "unit")))
        .collect();
    assert_eq!(
        types,
        [
            ("ssc:Real", Some("rad")),
            ("ssc:Real", Some("ft/s")),
            ("ssc:Integer", None),
            ("ssc:Real", Some("ft/s")),
            ("ssc:Real", Some("rad")),
            ("ssc:Integer", None),
            ("ssc:Boolean", None),
            ("ssc:String", None)
        ]
    );
    // Only the referenced units, in the table's order, with their SI base units.
    let units: Vec<_> =
        tree.iter().filter(|(_, n, _)| n == "ssc:Unit").map(|(_, _, a)| attribute(a, "name").unwrap()).collect();
    assert_eq!(units, ["ft/s", "rad"]);
    let ft_per_s = tree.iter().find(|(_, n, _)| n == "ssc:BaseUnit").unwrap();
    assert_eq!(ft_per_s.2, [("m".into(), "1".into()), ("s".into(), "-1".into()), ("factor".into(), "0.3048".into())]);

    let connections: Vec<_> = tree.iter().filter(|(_, n, _)| n == "ssd:Connection").collect();
    assert_eq!(
        connections[0].2,
        [
            ("startElement".into(), "Controller".into()),
            ("startConnector".into(), "delta_lat".into()),
            ("endElement".into(), "Plant".into()),
            ("endConnector".into(), "delta_lat".into())
        ]
    );

    // libcosim's step size: DefaultExperiment/Annotations/Annotation[@type]/osp:Algorithm/osp:FixedStepAlgorithm.
    let experiment = tree.iter().position(|(_, n, _)| n == "ssd:DefaultExperiment").unwrap();
    let path: Vec<_> = tree[experiment..].iter().map(|(d, n, a)| (*d, n.as_str(), a.clone())).collect();
    assert_eq!(path[0].2, [("startTime".into(), "0.0".into()), ("stopTime".into(), "20.0".into())]);
    assert_eq!(
        path[1..].iter().map(|(d, n, _)| (*d, *n)).collect::<Vec<_>>(),
        [(2, "ssd:Annotations"), (3, "ssc:Annotation"), (4, "osp:Algorithm"), (5, "osp:FixedStepAlgorithm")]
    );
    assert_eq!(attribute(&path[2].2, "type"), Some("com.opensimulationplatform"));
    assert_eq!(attribute(&path[4].2, "baseStepSize"), Some("0.01"));
    assert!(package.ssd.contains("xmlns:osp=\"http://opensimulationplatform.com/SSP/OSPAnnotations\""));
}

#[test]
fn ssd_system_carries_omsimulators_fixed_step_master_at_the_same_step() {
    // OMSimulator (System.cpp, SystemWC.cpp) reads ssd:System/ssd:Annotations/
    // ssc:Annotation[@type="org.openmodelica"]/oms:Annotations/oms:SimulationInformation/
    // oms:FixedStepMaster; oms.xsd requires description, stepSize and relativeTolerance.
    let package = render(&system(Path::new("/fmus"))).unwrap();
    let tree = elements(&package.ssd);
    let system = tree.iter().position(|(_, n, _)| n == "ssd:System").unwrap();
    let annotations = tree[system + 1..]
        .iter()
        .position(|(d, n, _)| *d == 2 && n == "ssd:Annotations")
        .map(|i| system + 1 + i)
        .expect("ssd:System has no ssd:Annotations");
    let path: Vec<_> = tree[annotations..annotations + 5].iter().map(|(d, n, a)| (*d, n.as_str(), a.clone())).collect();
    assert_eq!(
        path.iter().map(|(d, n, _)| (*d, *n)).collect::<Vec<_>>(),
        [
            (2, "ssd:Annotations"),
            (3, "ssc:Annotation"),
            (4, "oms:Annotations"),
            (5, "oms:SimulationInformation"),
            (6, "oms:FixedStepMaster")
        ]
    );
    assert_eq!(attribute(&path[1].2, "type"), Some("org.openmodelica"));
    assert_eq!(
        path[4].2,
        [
            ("description".into(), "oms-ma".into()),
            ("stepSize".into(), "0.01".into()),
            ("relativeTolerance".into(), "1e-4".into())
        ]
    );
    let (_, _, root_attributes) = &tree[0];
    assert_eq!(
        attribute(root_attributes, "xmlns:oms"),
        Some("https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd")
    );
}

#[test]
fn ssv_files_hold_typed_values_per_component() {
    let package = render(&system(Path::new("/fmus"))).unwrap();
    let entries: Vec<_> = package.parameter_sets.iter().map(|(e, _)| e.as_str()).collect();
    assert_eq!(entries, ["resources/Plant.ssv", "resources/Controller.ssv"]);
    let tree = elements(&package.parameter_sets[1].1);
    assert_eq!(tree[0].1, "ssv:ParameterSet");
    assert_eq!(attribute(&tree[0].2, "version"), Some("1.0"));
    assert_eq!(attribute(&tree[0].2, "name"), Some("Controller"));
    assert_eq!(attribute(&tree[0].2, "xmlns:ssv"), Some("http://ssp-standard.org/SSP1/SystemStructureParameterValues"));
    let values: Vec<_> = tree
        .windows(2)
        .filter(|w| w[0].1 == "ssv:Parameter")
        .map(|w| (attribute(&w[0].2, "name").unwrap(), w[1].1.as_str(), attribute(&w[1].2, "value").unwrap()))
        .collect();
    assert_eq!(
        values,
        [("enabled", "ssv:Boolean", "false"), ("label", "ssv:String", "a<b & \"c\""), ("Q[1]", "ssv:Real", "1e-7")]
    );
    let plant = &package.parameter_sets[0].1;
    assert!(plant.contains("<ssv:Integer value=\"-3\"/>"), "{plant}");
}

#[test]
fn text_is_escaped_and_reads_back_unchanged() {
    let package = render(&system(Path::new("/fmus"))).unwrap();
    assert!(package.ssd.contains("description=\"plant &amp; controller\""), "{}", package.ssd);
    assert!(!package.ssd.contains("<&>"));
    let tree = elements(&package.ssd);
    let described =
        tree.iter().find(|(_, n, a)| n == "ssd:Connector" && attribute(a, "description").is_some()).unwrap();
    assert_eq!(attribute(&described.2, "description"), Some("measured u <&> \"quoted\" 'apostrophe'"));
    let ssv = &package.parameter_sets[1].1;
    assert!(!ssv.contains("a<b"));
}

#[test]
fn shared_parameter_file_is_bound_by_every_component_with_parameters() {
    let mut s = system(Path::new("/fmus"));
    s.parameter_files = ParameterFiles::Shared("HelicopterSystem.ssv".into());
    let package = render(&s).unwrap();
    assert_eq!(package.parameter_sets.len(), 1);
    assert_eq!(package.parameter_sets[0].0, "resources/HelicopterSystem.ssv");
    assert_eq!(package.ssd.matches("<ssd:ParameterBinding source=\"resources/HelicopterSystem.ssv\"/>").count(), 2);
    assert!(package.parameter_sets[0].1.contains("name=\"HelicopterSystem\""));

    // libcosim would also give Plant's seed to a controller that has a parameter `seed`.
    s.components[1].connectors.push(connector("seed", ConnectorKind::Parameter, SignalType::Integer, None));
    let error = check(&s).unwrap_err().to_string();
    assert!(error.contains("would also set Controller.seed"), "{error}");
    // Equal values for both are fine (written once); different ones are not.
    s.parameters.push(Parameter::new("Controller", "seed", Value::Integer(-3)));
    let package = render(&s).unwrap();
    assert_eq!(package.parameter_sets[0].1.matches("name=\"seed\"").count(), 1);
    s.parameters.last_mut().unwrap().value = Value::Integer(4);
    assert!(check(&s).unwrap_err().to_string().contains("two values"));
}

fn rejected(edit: impl FnOnce(&mut System), expected: &str) {
    let mut s = system(Path::new("/fmus"));
    edit(&mut s);
    match check(&s) {
        Err(SspError::Invalid(message)) => assert!(message.contains(expected), "{message:?} lacks {expected:?}"),
        other => panic!("expected an Invalid error containing {expected:?}, got {other:?}"),
    }
}

#[test]
fn inconsistent_systems_are_refused() {
    rejected(|s| s.connections.push(Connection::new("Plant", "nope", "Controller", "u")), "no connector nope");
    rejected(|s| s.connections.push(Connection::new("Ghost", "u", "Controller", "u")), "no component Ghost");
    rejected(|s| s.connections.push(Connection::new("Controller", "delta_lat", "Plant", "u")), "not an input");
    rejected(|s| s.connections.push(Connection::new("Plant", "delta_lat", "Controller", "u")), "not an output");
    rejected(|s| s.connections.push(Connection::new("Plant", "u", "Controller", "u")), "already connected");
    rejected(
        |s| s.connections[0] = Connection::new("Controller", "saturated_channels", "Plant", "delta_lat"),
        "Integer to Real",
    );
    rejected(|s| s.parameters.push(Parameter::new("Plant", "seed", Value::Integer(1))), "given twice");
    rejected(|s| s.parameters[0].value = Value::Real(1.0), "a Real value for a Integer connector");
    rejected(|s| s.parameters.push(Parameter::new("Plant", "u", Value::Real(1.0))), "Output connector");
    rejected(|s| s.parameters.push(Parameter::new("Plant", "x", Value::Real(f64::NAN))), "NaN");
    rejected(|s| s.parameters.push(Parameter::new("Nobody", "x", Value::Real(1.0))), "no component Nobody");
    rejected(|s| s.components[0].connectors[0].unit = Some("furlong".into()), "unit \"furlong\"");
    rejected(|s| s.components[0].connectors[2].unit = Some("s".into()), "a unit on a Integer connector");
    rejected(|s| s.components[1].name = "Plant".into(), "declared twice");
    rejected(|s| s.components[1].name = "Con troller".into(), "component name");
    rejected(|s| s.components[1].fmu_path = PathBuf::from("/elsewhere/HelicopterPlant.fmu"), "would both be");
    rejected(|s| s.components[1].fmu_path = PathBuf::from("/fmus/controller.zip"), "ending in .fmu");
    rejected(
        |s| s.components[0].connectors.push(connector("u", ConnectorKind::Input, SignalType::Real, None)),
        "twice",
    );
    rejected(|s| s.experiment.step = 0.0, "step");
    rejected(|s| s.experiment.stop = -1.0, "start < stop");
    rejected(|s| s.components.clear(), "no components");
    rejected(|s| s.parameter_files = ParameterFiles::Shared("../x.ssv".into()), "plain name");
}

#[test]
fn two_components_of_one_fmu_share_its_resource() {
    let mut s = system(Path::new("/fmus"));
    s.components[1].fmu_path = s.components[0].fmu_path.clone();
    let package = render(&s).unwrap();
    assert_eq!(
        package.fmus,
        [("resources/HelicopterPlant.fmu".to_string(), PathBuf::from("/fmus/HelicopterPlant.fmu"))]
    );
}

#[test]
fn connectors_from_the_variable_table_skip_time_and_enumerations() {
    let table = description::helicopter().variables.all();
    let connectors: Vec<Connector> = table.iter().filter_map(Connector::from_variable).collect();
    let names: Vec<&str> = connectors.iter().map(|c| c.name.as_str()).collect();
    for absent in ["time", "flight_condition", "model_variant", "tracking"] {
        assert!(!names.contains(&absent), "{absent} became a connector");
    }
    let find = |name: &str| connectors.iter().find(|c| c.name == name).unwrap_or_else(|| panic!("no {name}"));
    assert_eq!(find("u").kind, ConnectorKind::Output);
    assert_eq!(find("u").unit.as_deref(), Some("ft/s"));
    assert_eq!(find("pilot_lat").kind, ConnectorKind::Input);
    assert_eq!(find("controller_enabled").ty, SignalType::Boolean);
    assert_eq!(find("noise_seed").ty, SignalType::Integer);
    assert_eq!(find("K[1,1]").kind, ConnectorKind::CalculatedParameter);
    assert!(connectors.iter().all(|c| c.ty == SignalType::Real || c.unit.is_none()));
}

fn read_zip(path: &Path) -> Vec<(String, Vec<u8>, zip::CompressionMethod)> {
    let mut archive = zip::ZipArchive::new(fs::File::open(path).unwrap()).unwrap();
    (0..archive.len())
        .map(|i| {
            let mut entry = archive.by_index(i).unwrap();
            let mut bytes = Vec::new();
            entry.read_to_end(&mut bytes).unwrap();
            (entry.name().unwrap().into_owned(), bytes, entry.compression())
        })
        .collect()
}

#[test]
fn the_archive_is_deterministic_and_holds_every_file() {
    let dir = TempDir::new("archive");
    fs::write(dir.0.join("HelicopterPlant.fmu"), b"plant bytes").unwrap();
    fs::write(dir.0.join("HelicopterController.fmu"), b"controller bytes").unwrap();
    let s = system(&dir.0);
    let (first, second) = (dir.0.join("first.ssp"), dir.0.join("out/second.ssp"));
    write_ssp(&s, &first).unwrap();
    write_ssp(&s, &second).unwrap();
    assert_eq!(fs::read(&first).unwrap(), fs::read(&second).unwrap(), "two writes differ");
    assert!(!dir.0.join("first.ssp.partial").exists());

    let entries = read_zip(&first);
    let names: Vec<&str> = entries.iter().map(|(n, _, _)| n.as_str()).collect();
    assert_eq!(
        names,
        [
            SSD_ENTRY,
            "resources/Plant.ssv",
            "resources/Controller.ssv",
            "resources/HelicopterPlant.fmu",
            "resources/HelicopterController.fmu"
        ]
    );
    let rendered = render(&s).unwrap();
    assert_eq!(entries[0].1, rendered.ssd.as_bytes());
    assert_eq!(entries[3].1, b"plant bytes");
    assert_eq!(entries[3].2, zip::CompressionMethod::Stored, "FMUs are zips already");
    assert_eq!(entries[0].2, zip::CompressionMethod::Deflated);
}

#[test]
fn a_missing_fmu_is_an_io_error_and_leaves_no_file() {
    let dir = TempDir::new("missing");
    let out = dir.0.join("system.ssp");
    match write_ssp(&system(&dir.0), &out) {
        Err(SspError::Io { path, .. }) => assert!(path.ends_with("HelicopterPlant.fmu"), "{}", path.display()),
        other => panic!("expected an Io error, got {other:?}"),
    }
    assert!(!out.exists());
}

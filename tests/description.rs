//! The variable table, the generated modelDescription.xml, its committed copy,
//! and the `.fmu` packaging.

use std::collections::BTreeSet;
use std::fs;
use std::io::Read;
use std::path::{Path, PathBuf};

use heli_fmu::control::weights::{PAPER_Q_DIAG, PAPER_R_DIAG};
use heli_fmu::description::{
    helicopter, log_categories, Binding, Causality, Dependencies, Initial, Start, ValueType, Variability, Variable,
    UNITS,
};
use heli_fmu::model::layout::{INPUTS, REFERENCES, STATES};
use heli_fmu::package::{write_edition_fmu, write_fmu, write_fmu_for, Edition, PackageError, Platform};

const COMMITTED_COPY: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription/modelDescription.xml");
const MODEL_IDENTIFIER: &str = "Helicopter";

fn variables() -> &'static [Variable] {
    helicopter().variables.all()
}

fn by_name(name: &str) -> Option<&'static Variable> {
    helicopter().variables.by_name(name)
}

fn by_value_reference(vr: u32) -> Option<&'static Variable> {
    helicopter().variables.by_value_reference(vr)
}

#[test]
fn committed_copy_is_current() {
    if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some_and(|v| v == "1") {
        fs::write(COMMITTED_COPY, helicopter().xml).expect("write the committed copy");
        return;
    }
    let committed = fs::read_to_string(COMMITTED_COPY).unwrap_or_default();
    let first_difference = committed
        .lines()
        .zip(helicopter().xml.lines())
        .position(|(old, new)| old != new)
        .map_or("at the end".to_string(), |i| format!("from line {}", i + 1));
    assert!(
        committed == helicopter().xml,
        "modelDescription/modelDescription.xml is stale or missing (differs {first_difference}). \
         Refresh it with\n\n    UPDATE_MODEL_DESCRIPTION=1 cargo test --test description\n\nand commit it."
    );
}

#[test]
fn value_references_are_dense_and_names_unique() {
    let mut names = BTreeSet::new();
    for (i, v) in variables().iter().enumerate() {
        assert_eq!(v.value_reference as usize, i, "{}", v.name);
        assert_eq!(by_value_reference(v.value_reference), Some(v));
        assert_eq!(by_name(&v.name), Some(v));
        assert!(names.insert(v.name.as_str()), "duplicate name {}", v.name);
    }
    assert!(by_value_reference(variables().len() as u32).is_none());
    assert!(by_name("no_such_variable").is_none());
}

#[test]
fn layout_is_time_parameters_inputs_outputs_calculated() {
    let count = |c: Causality| variables().iter().filter(|v| v.causality == c).count();
    // Parameters: flight, variant, tracking, controller_enabled, Q, R, noise seed/std/period; then the
    // digital controller: controller_type, sample_period, control_delay, actuator_limits, delta_max,
    // weights, x_max.
    // weights, x_max; then the uncertainty scales of the flown and the design plant (44 each, issue 18).
    let parameters = 4 + 13 + 4 + 1 + 13 + 1 + (3 + 1 + 4 + 1 + 13) + 2 * 44;
    let calculated = 4 * 13 + 4 * 17 + 13 + 13;
    assert_eq!(count(Causality::Independent), 1);
    assert_eq!(count(Causality::Parameter), parameters);
    assert_eq!(count(Causality::Input), 6 + 4 + 3);
    assert_eq!(count(Causality::Output), 13 + 4 + 1);
    assert_eq!(count(Causality::CalculatedParameter), calculated);
    // Model Exchange: one local der(x) per state, each naming its state with `derivative`.
    assert_eq!(count(Causality::Local), 13);
    for (k, s) in STATES.iter().enumerate() {
        let der = by_name(&format!("der({})", s.name)).expect("der variable");
        assert_eq!((der.causality, der.binding), (Causality::Local, Binding::Derivative(k)), "{}", der.name);
        assert_eq!(der.derivative_of, Some(by_name(s.name).unwrap().value_reference), "{}", der.name);
    }
    assert_eq!(variables().len(), 1 + parameters + 13 + 18 + calculated + 13);
    assert_eq!(variables()[0].name, "time");
    assert_eq!(variables()[0].binding, Binding::Time);
    let ranks = |c: Causality| match c {
        Causality::Independent => 0,
        Causality::Parameter => 1,
        Causality::Input => 2,
        Causality::Output => 3,
        Causality::CalculatedParameter => 4,
        Causality::Local => 5,
        Causality::StructuralParameter => 6,
    };
    assert!(variables().windows(2).all(|w| ranks(w[0].causality) <= ranks(w[1].causality)));
}

#[test]
fn every_variable_has_a_description() {
    for v in variables() {
        assert!(!v.description.trim().is_empty(), "{} has no description", v.name);
    }
}

#[test]
fn pinned_names_exist_with_their_kind() {
    let expect = |name: &str, causality: Causality, binding: Binding| {
        let v = by_name(name).unwrap_or_else(|| panic!("{name} missing"));
        assert_eq!((v.causality, v.binding), (causality, binding), "{name}");
    };
    use Causality::*;
    expect("flight_condition", Parameter, Binding::FlightCondition);
    expect("model_variant", Parameter, Binding::ModelVariant);
    expect("tracking", Parameter, Binding::Tracking);
    expect("controller_enabled", Parameter, Binding::ControllerEnabled);
    expect("Q[1]", Parameter, Binding::Q(0));
    expect("Q[13]", Parameter, Binding::Q(12));
    expect("R[4]", Parameter, Binding::R(3));
    expect("noise_seed", Parameter, Binding::NoiseSeed);
    expect("noise_std[13]", Parameter, Binding::NoiseStd(12));
    expect("noise_period", Parameter, Binding::NoisePeriod);
    for (k, name) in ["u_ref", "v_ref", "w_ref", "r_ref", "phi_ref", "theta_ref"].into_iter().enumerate() {
        expect(name, Input, Binding::Reference(k));
    }
    for (k, name) in ["pilot_lat", "pilot_lon", "pilot_ped", "pilot_col"].into_iter().enumerate() {
        expect(name, Input, Binding::Pilot(k));
    }
    let states = ["u", "v", "p", "q", "phi", "theta", "a", "b", "w", "r", "r_fb", "c", "d"];
    for (k, name) in states.into_iter().enumerate() {
        expect(name, Output, Binding::State(k));
    }
    for (k, name) in ["delta_lat", "delta_lon", "delta_ped", "delta_col"].into_iter().enumerate() {
        expect(name, Output, Binding::Control(k));
    }
    expect("K[1,1]", CalculatedParameter, Binding::Gain(0, 0));
    expect("K[4,13]", CalculatedParameter, Binding::Gain(3, 12));
    expect("eig_re[1]", CalculatedParameter, Binding::EigRe(0));
    expect("eig_im[13]", CalculatedParameter, Binding::EigIm(12));
}

#[test]
fn states_and_signals_come_from_the_layout() {
    for (k, s) in STATES.iter().enumerate() {
        let v = by_name(s.name).expect("state");
        assert_eq!(v.unit, Some(s.unit));
        assert!(v.description.starts_with(s.description), "{}: {}", s.name, v.description);
        assert_eq!(by_name(&format!("noise_std[{}]", k + 1)).expect("noise_std").unit, Some(s.unit));
    }
    for s in REFERENCES {
        assert_eq!(by_name(s.name).expect("reference").unit, Some(s.unit));
    }
    for s in INPUTS {
        assert_eq!(by_name(&format!("pilot_{}", s.name)).expect("pilot").unit, Some(s.unit));
        assert_eq!(by_name(&format!("delta_{}", s.name)).expect("control").unit, Some(s.unit));
    }
}

#[test]
fn start_values_and_attribute_combinations() {
    for (k, &q) in PAPER_Q_DIAG.iter().enumerate() {
        assert_eq!(by_name(&format!("Q[{}]", k + 1)).unwrap().start, Some(Start::Real(q)));
    }
    for (k, &r) in PAPER_R_DIAG.iter().enumerate() {
        assert_eq!(by_name(&format!("R[{}]", k + 1)).unwrap().start, Some(Start::Real(r)));
    }
    let start = |name: &str| by_name(name).unwrap().start;
    assert_eq!(start("flight_condition"), Some(Start::Integer(2)));
    assert_eq!(start("model_variant"), Some(Start::Integer(1)));
    assert_eq!(start("tracking"), Some(Start::Integer(1)));
    assert_eq!(start("controller_enabled"), Some(Start::Boolean(true)));
    assert_eq!(start("noise_seed"), Some(Start::Integer(1)));
    assert_eq!(start("noise_period"), Some(Start::Real(0.01)));

    for v in variables() {
        let (initial, has_start) = (v.initial, v.start.is_some());
        match v.causality {
            Causality::Parameter => {
                assert_eq!((v.variability, initial, has_start), (Variability::Fixed, Some(Initial::Exact), true))
            }
            Causality::Input => {
                assert_eq!((v.variability, initial, v.start), (Variability::Continuous, None, Some(Start::Real(0.0))))
            }
            // The state outputs' start values are the initial states (initial = exact, start 0: trim).
            Causality::Output if matches!(v.binding, Binding::State(_)) => {
                assert_eq!(
                    (v.variability, initial, v.start),
                    (Variability::Continuous, Some(Initial::Exact), Some(Start::Real(0.0))),
                    "{}",
                    v.name
                )
            }
            Causality::Output => assert_eq!((initial, has_start), (Some(Initial::Calculated), false), "{}", v.name),
            Causality::CalculatedParameter => {
                assert_eq!((v.variability, initial, has_start), (Variability::Fixed, Some(Initial::Calculated), false))
            }
            Causality::Independent => assert_eq!((initial, has_start), (None, false)),
            Causality::Local => assert_eq!((initial, has_start), (Some(Initial::Calculated), false), "{}", v.name),
            Causality::StructuralParameter => panic!("{}: these FMUs have no structural parameters", v.name),
        }
        // Enumeration start values must name an item.
        if let (ValueType::Enumeration(ty), Some(Start::Integer(n))) = (v.value_type, v.start) {
            assert!(ty.item(n).is_some(), "{}", v.name);
        }
    }
}

#[test]
fn every_unit_is_defined() {
    for v in variables() {
        if let Some(unit) = v.unit {
            let definition = UNITS.iter().find(|u| u.name == unit);
            let definition = definition.unwrap_or_else(|| panic!("{}: unit {unit} not in UNITS", v.name));
            assert!(helicopter().xml.contains(&format!("<Unit name=\"{unit}\">")), "{unit}");
            assert_eq!(v.display_unit, definition.display_units.first().map(|d| d.name), "{}", v.name);
        }
        let needs_unit = matches!(v.causality, Causality::Input | Causality::Output)
            || matches!(v.binding, Binding::Time | Binding::NoiseStd(_) | Binding::NoisePeriod);
        if v.value_type == ValueType::Real && needs_unit {
            assert!(v.unit.is_some(), "{} has no unit", v.name);
        }
    }
}

#[test]
fn model_structure_lists_every_output_and_initial_unknown() {
    let index = |v: &Variable| v.value_reference + 1;
    let outputs: BTreeSet<u32> = variables().iter().filter(|v| v.causality == Causality::Output).map(index).collect();
    let initial_unknowns: BTreeSet<u32> = variables()
        .iter()
        .filter(|v| {
            v.causality == Causality::CalculatedParameter
                || (v.causality == Causality::Output && v.initial != Some(Initial::Exact))
                || matches!(v.binding, Binding::Derivative(_))
        })
        .map(index)
        .collect();
    let derivatives: BTreeSet<u32> =
        variables().iter().filter(|v| matches!(v.binding, Binding::Derivative(_))).map(index).collect();
    assert_eq!(derivatives.len(), 13);
    assert_eq!(unknown_indices(section("Outputs")), outputs);
    assert_eq!(unknown_indices(section("Derivatives")), derivatives);
    assert_eq!(unknown_indices(section("InitialUnknowns")), initial_unknowns);
}

/// Every FMU of the library: ModelStructure lists exactly its outputs, its derivatives,
/// and as initial unknowns its outputs (but those with initial = exact, the initial
/// states, which are knowns), calculated parameters and derivatives (FMI 2.0 §2.2.8),
/// read from its generated XML.
#[test]
fn every_fmu_lists_its_unknowns() {
    for model in heli_fmu::models::ALL {
        let d = model.description();
        let id = d.model_identifier();
        let of = |keep: &dyn Fn(&Variable) -> bool| -> BTreeSet<u32> {
            d.variables.all().iter().filter(|v| keep(v)).map(|v| v.value_reference + 1).collect()
        };
        let section_of = |name: &str| -> BTreeSet<u32> {
            let open = format!("<{name}>");
            match d.xml.find(&open) {
                Some(start) => {
                    let rest = &d.xml[start + open.len()..];
                    unknown_indices(&rest[..rest.find(&format!("</{name}>")).expect("closed")])
                }
                None => BTreeSet::new(),
            }
        };
        let outputs = of(&|v| v.causality == Causality::Output);
        let derivatives = of(&|v| matches!(v.binding, Binding::Derivative(_)));
        let initial = of(&|v| {
            (v.causality == Causality::Output && v.initial != Some(Initial::Exact))
                || v.causality == Causality::CalculatedParameter
                || matches!(v.binding, Binding::Derivative(_))
        });
        assert!(!outputs.is_empty(), "{id}");
        assert_eq!(section_of("Outputs"), outputs, "{id}: Outputs");
        assert_eq!(section_of("Derivatives"), derivatives, "{id}: Derivatives");
        assert_eq!(section_of("InitialUnknowns"), initial, "{id}: InitialUnknowns");
        assert_eq!(derivatives.is_empty(), !d.info().model_exchange, "{id}: derivatives iff Model Exchange");
    }
}

#[test]
fn dependencies_name_only_allowed_knowns() {
    let check = |dependencies: Option<Dependencies>, allowed: &dyn Fn(&Variable) -> bool| {
        if let Some(Dependencies::Only(vrs)) = dependencies {
            assert!(vrs.windows(2).all(|w| w[0] < w[1]), "ascending");
            assert!(vrs.iter().all(|&vr| allowed(by_value_reference(vr).unwrap())));
        }
    };
    // FMI 2.0 §2.2.8: an output or derivative may depend on inputs and continuous states; an initial
    // unknown on inputs, states and exact parameters.
    let is_state = |known: &Variable| variables().iter().any(|v| v.derivative_of == Some(known.value_reference));
    for v in variables() {
        check(v.output_dependencies.clone(), &|known| known.causality == Causality::Input || is_state(known));
        check(v.derivative_dependencies.clone(), &|known| known.causality == Causality::Input || is_state(known));
        check(v.initial_dependencies.clone(), &|known| {
            known.causality == Causality::Input || known.initial == Some(Initial::Exact) || is_state(known)
        });
    }
    let delta_lat = by_name("delta_lat").unwrap().output_dependencies.clone();
    // The control law reads the references, the pilot's own channel and (a known in Model Exchange) the
    // 13 states.
    let mut expected: Vec<u32> = ["u_ref", "v_ref", "w_ref", "r_ref", "phi_ref", "theta_ref", "pilot_lat"]
        .iter()
        .chain(STATES.iter().map(|s| &s.name))
        .map(|n| by_name(n).unwrap().value_reference)
        .collect();
    expected.sort_unstable();
    assert_eq!(delta_lat, Some(Dependencies::Only(expected)));
    // A state as an output is its own continuous state: it depends on itself only, on no input.
    let u = by_name("u").unwrap().value_reference;
    assert_eq!(by_name("u").unwrap().output_dependencies.clone(), Some(Dependencies::Only(vec![u])));
}

#[test]
fn log_categories_are_in_the_description() {
    assert_eq!(log_categories().len(), 7);
    for (name, description) in log_categories() {
        assert!(!description.is_empty());
        assert!(helicopter().xml.contains(&format!("<Category name=\"{name}\"")), "{name}");
    }
}

#[test]
fn guid_is_the_hash_of_the_description() {
    let guid = helicopter().guid;
    let hex: String = guid.chars().filter(|c| c.is_ascii_hexdigit()).collect();
    assert_eq!(guid.len(), 38, "{guid}");
    assert!(guid.starts_with('{') && guid.ends_with('}') && hex.len() == 32, "{guid}");
    let with_guid = format!("guid=\"{guid}\"");
    assert_eq!(helicopter().xml.matches(&with_guid).count(), 1);
    let unhashed = helicopter().xml.replacen(&with_guid, "guid=\"\"", 1);
    assert_eq!(format!("{:032x}", fnv1a_128(unhashed.as_bytes())), hex);
}

#[test]
fn header_names_the_model() {
    for attribute in [
        "fmiVersion=\"2.0\"".to_string(),
        format!("modelIdentifier=\"{MODEL_IDENTIFIER}\""),
        format!("version=\"{}\"", env!("CARGO_PKG_VERSION")),
        "variableNamingConvention=\"structured\"".to_string(),
        "<DefaultExperiment startTime=\"0\" stopTime=\"20\" stepSize=\"0.01\"/>".to_string(),
    ] {
        assert!(helicopter().xml.contains(&attribute), "{attribute}");
    }
}

#[test]
fn package_holds_description_binary_and_documentation() {
    let dir = scratch_dir("package");
    let library = dir.join("libheli_fmu.so");
    fs::write(&library, b"not really a shared library").unwrap();
    let fmu = dir.join("Helicopter.fmu");
    write_fmu(helicopter(), &library, &fmu).expect("write_fmu");

    let mut archive = zip::ZipArchive::new(fs::File::open(&fmu).unwrap()).unwrap();
    let mut names: Vec<String> = archive.file_names().map(|name| name.expect("entry name").into_owned()).collect();
    names.sort_unstable();
    assert_eq!(names, ["binaries/linux64/Helicopter.so", "documentation/index.html", "modelDescription.xml"]);
    let mut read = |name: &str| {
        let mut text = String::new();
        archive.by_name(name).unwrap().read_to_string(&mut text).unwrap();
        text
    };
    assert_eq!(read("modelDescription.xml"), helicopter().xml);
    assert_eq!(read("binaries/linux64/Helicopter.so"), "not really a shared library");
    let html = read("documentation/index.html");
    assert!(html.starts_with("<!DOCTYPE html>") && html.trim_end().ends_with("</html>"));
    for v in variables() {
        assert!(html.contains(&format!("<code>{}</code>", v.name)), "{} not documented", v.name);
    }
    assert_eq!(fs::read_dir(&dir).unwrap().count(), 2, "no partial archive left behind");
    fs::remove_dir_all(&dir).ok();
}

#[test]
fn package_holds_one_binary_per_platform_under_fmi_names() {
    // FMI 2.0, section 2.3: binaries/<platform>/<modelIdentifier>.<dll|so|dylib>.
    let dir = scratch_dir("platforms");
    let files = [
        (Platform::Linux64, "a.so", "elf"),
        (Platform::Win64, "b.dll", "pe"),
        (Platform::Darwin64, "c.dylib", "macho"),
    ];
    for (_, name, content) in files {
        fs::write(dir.join(name), content).unwrap();
    }
    let paths: Vec<_> = files.iter().map(|(p, name, _)| (*p, dir.join(name))).collect();
    let binaries: Vec<_> = paths.iter().map(|(p, path)| (*p, path.as_path())).collect();
    let fmu = dir.join("Helicopter.fmu");
    write_fmu_for(helicopter(), &binaries, &fmu).expect("write_fmu_for");
    let mut archive = zip::ZipArchive::new(fs::File::open(&fmu).unwrap()).unwrap();
    let mut names: Vec<String> = archive.file_names().map(|name| name.expect("entry name").into_owned()).collect();
    names.sort_unstable();
    assert_eq!(
        names,
        [
            "binaries/darwin64/Helicopter.dylib",
            "binaries/linux64/Helicopter.so",
            "binaries/win64/Helicopter.dll",
            "documentation/index.html",
            "modelDescription.xml"
        ]
    );
    for (entry, content) in [
        ("binaries/linux64/Helicopter.so", "elf"),
        ("binaries/win64/Helicopter.dll", "pe"),
        ("binaries/darwin64/Helicopter.dylib", "macho"),
    ] {
        let mut text = String::new();
        archive.by_name(entry).unwrap().read_to_string(&mut text).unwrap();
        assert_eq!(text, content, "{entry}");
    }
    fs::remove_dir_all(&dir).ok();
}

#[test]
fn package_reports_a_missing_library() {
    let dir = scratch_dir("missing");
    let fmu = dir.join("Helicopter.fmu");
    let error = write_fmu(helicopter(), &dir.join("absent.so"), &fmu).expect_err("no library");
    assert!(matches!(error, PackageError::Io { .. }));
    assert!(error.to_string().contains("absent.so"), "{error}");
    assert!(!fmu.exists());
    fs::remove_dir_all(&dir).ok();
}

/// The text between `<name>` and `</name>` of the generated description.
fn section(name: &str) -> &'static str {
    let open = format!("<{name}>");
    let start = helicopter().xml.find(&open).unwrap_or_else(|| panic!("no {open}")) + open.len();
    let end = helicopter().xml[start..].find(&format!("</{name}>")).expect("closed");
    &helicopter().xml[start..start + end]
}

fn unknown_indices(section: &str) -> BTreeSet<u32> {
    section.split("<Unknown index=\"").skip(1).map(|rest| rest[..rest.find('"').unwrap()].parse().unwrap()).collect()
}

fn fnv1a_128(bytes: &[u8]) -> u128 {
    const OFFSET_BASIS: u128 = 0x6c62272e_07bb0142_62b82175_6295c58d;
    const PRIME: u128 = 0x00000000_01000000_00000000_0000013b;
    bytes.iter().fold(OFFSET_BASIS, |h, &b| (h ^ u128::from(b)).wrapping_mul(PRIME))
}

fn scratch_dir(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("heli-fmu-description-{test}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    assert!(Path::new(&dir).is_dir());
    dir
}

// ------------------------------------------------------------------ FMI 3.0

/// `modelDescription/fmi3/<modelIdentifier>.xml`: the committed copy of each FMU's FMI 3.0 description.
fn fmi3_committed_copy(model_identifier: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription/fmi3").join(format!("{model_identifier}.xml"))
}

#[test]
fn fmi3_committed_copies_are_current() {
    let update = std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some_and(|v| v == "1");
    for model in heli_fmu::models::fmi3() {
        let d = model.description();
        let path = fmi3_committed_copy(d.model_identifier());
        if update {
            fs::create_dir_all(path.parent().unwrap()).expect("create modelDescription/fmi3");
            fs::write(&path, d.fmi3.xml).expect("write the committed FMI 3.0 copy");
            continue;
        }
        let committed = fs::read_to_string(&path).unwrap_or_default();
        let first_difference = committed
            .lines()
            .zip(d.fmi3.xml.lines())
            .position(|(old, new)| old != new)
            .map_or("at the end".to_string(), |i| format!("from line {}", i + 1));
        assert!(
            committed == d.fmi3.xml,
            "{} is stale or missing (differs {first_difference}). Refresh it with\n\n    \
             UPDATE_MODEL_DESCRIPTION=1 cargo test --test description\n\nand commit it.",
            path.display()
        );
    }
}

#[test]
fn fmi3_instantiation_token_is_the_hash_of_the_description() {
    for model in heli_fmu::models::fmi3() {
        let d = model.description();
        let token = d.fmi3.instantiation_token;
        let hex: String = token.chars().filter(|c| c.is_ascii_hexdigit()).collect();
        assert!(token.len() == 38 && token.starts_with('{') && token.ends_with('}') && hex.len() == 32, "{token}");
        let with_token = format!("instantiationToken=\"{token}\"");
        assert_eq!(d.fmi3.xml.matches(&with_token).count(), 1);
        let unhashed = d.fmi3.xml.replacen(&with_token, "instantiationToken=\"\"", 1);
        assert_eq!(format!("{:032x}", fnv1a_128(unhashed.as_bytes())), hex);
        assert_ne!(token, d.guid, "{}: the editions are told apart by their tokens", d.model_identifier());
    }
}

#[test]
fn fmi3_header_and_interfaces() {
    for model in heli_fmu::models::fmi3() {
        let d = model.description();
        let xml = d.fmi3.xml;
        // Scheduled Execution: HelicopterControllerSE alone (FMI 3.0 only, no
        // Co-Simulation), its sample as the one clock.
        let scheduled = d.model_identifier() == "HelicopterControllerSE";
        let co_simulation =
            ["hasEventMode=\"true\"", "providesIntermediateUpdate=\"false\"", "mightReturnEarlyFromDoStep=\"true\""];
        for attribute in [
            "fmiVersion=\"3.0\"".to_string(),
            format!("modelName=\"{}\"", d.model_identifier()),
            format!("version=\"{}\"", env!("CARGO_PKG_VERSION")),
            "variableNamingConvention=\"structured\"".to_string(),
            "providesAdjointDerivatives=\"true\"".to_string(),
        ]
        .into_iter()
        .chain(co_simulation.iter().filter(|_| !scheduled).map(|a| a.to_string()))
        {
            assert!(xml.contains(&attribute), "{}: {attribute}", d.model_identifier());
        }
        assert_eq!(xml.contains("<ModelExchange"), d.info().model_exchange, "{}", d.model_identifier());
        assert_eq!(xml.contains("<CoSimulation"), !scheduled, "{}", d.model_identifier());
        assert_eq!(d.has_fmi2(), !scheduled, "{}: the SE controller exists in FMI 3.0 only", d.model_identifier());
        assert_eq!(xml.contains("<ScheduledExecution"), scheduled, "{}", d.model_identifier());
        assert_eq!(xml.matches("<Clock ").count(), scheduled as usize, "{}", d.model_identifier());
        if scheduled {
            assert!(xml.contains(
                "causality=\"input\" variability=\"discrete\" intervalVariability=\"constant\" intervalDecimal=\"0.01\" priority=\"0\""
            ));
            let clock = d.fmi3.clock.as_ref().map(|c| c.value_reference);
            // The last variable, after every variable of the FMI 2.0-style table.
            assert_eq!(clock, Some(d.variables.len() as u32 - 1));
            // Every input and output is a clocked variable of it, discrete (§2.4.7.4 clocks).
            let clocked = format!("clocks=\"{}\"", clock.unwrap());
            for v in d.variables.all() {
                if matches!(v.causality, Causality::Input | Causality::Output) && v.value_type != ValueType::Clock {
                    assert!(!v.clocks.is_empty() && v.variability == Variability::Discrete, "{}", v.name);
                    let open = xml.find(&format!("name=\"{}\"", v.name)).unwrap();
                    let element = &xml[open..open + xml[open..].find("/>").unwrap()];
                    assert!(element.contains(&clocked), "{}: {element}", v.name);
                } else {
                    assert!(v.clocks.is_empty(), "{}", v.name);
                }
            }
            assert!(d.xml.is_empty() && d.guid.is_empty(), "no FMI 2.0 description");
        }
        assert!(!xml.contains("fmi2") && !xml.contains("logStatusPending"), "no FMI 2.0 names in FMI 3.0");
    }
}

#[test]
fn fmi3_arrays_declare_their_dimensions_and_row_major_starts() {
    let d = helicopter();
    let q_start: Vec<String> = PAPER_Q_DIAG.iter().map(|q| format!("{q:?}")).collect();
    let q = d.fmi3_variable(by_name("Q[1]").unwrap().value_reference).expect("Q");
    assert_eq!(
        (q.name.as_str(), q.dimensions.as_slice()),
        ("Q", [heli_fmu::description::Dimension::Fixed(13)].as_slice())
    );
    let element = |name: &str| -> &'static str {
        let open = d.fmi3.xml.find(&format!("name=\"{name}\"")).unwrap_or_else(|| panic!("no {name}"));
        let start = d.fmi3.xml[..open].rfind('<').unwrap();
        let end = start + d.fmi3.xml[start..].find("</Float64>").unwrap();
        &d.fmi3.xml[start..end]
    };
    assert!(element("Q").contains(&format!("start=\"{}\"", q_start.join(" "))));
    assert!(element("Q").contains("<Dimension start=\"13\"/>"));
    assert!(element("K").contains("<Dimension start=\"4\"/>\n      <Dimension start=\"13\"/>"));
    assert!(element("Kd").contains("<Dimension start=\"4\"/>\n      <Dimension start=\"17\"/>"));
    // The FMI 2.0 names of the elements are not variables of FMI 3.0.
    assert!(!d.fmi3.xml.contains("name=\"Q[1]\"") && !d.fmi3.xml.contains("name=\"K[1,1]\""));
    // Only the first element's value reference names the array.
    assert!(d.fmi3_variable(by_name("Q[2]").unwrap().value_reference).is_none());
    assert_eq!(d.fmi3_variable(0).map(|v| v.name.as_str()), Some("time"));
    assert!(d.fmi3_variable(variables().len() as u32).is_none());
}

/// FMI 3.0 §2.4.8: one `<Output>` per output, one `<ContinuousStateDerivative>` per
/// derivative, and as `<InitialUnknown>` the outputs, calculated parameters and
/// derivatives, each naming an FMI 3.0 variable; dependencies name FMI 3.0 variables.
#[test]
fn fmi3_model_structure_names_fmi3_variables() {
    for model in heli_fmu::models::fmi3() {
        let d = model.description();
        let id = d.model_identifier();
        // The clock is a known too (a clocked output depends on it).
        let fmi3_vrs: BTreeSet<u32> = d
            .fmi3
            .variables
            .iter()
            .map(|v| v.value_reference)
            .chain(d.fmi3.clock.as_ref().map(|c| c.value_reference))
            .collect();
        let of = |keep: &dyn Fn(&Variable) -> bool| -> BTreeSet<u32> {
            d.fmi3
                .variables
                .iter()
                .filter(|v| keep(d.variables.by_value_reference(v.value_reference).unwrap()))
                .map(|v| v.value_reference)
                .collect()
        };
        let listed = |tag: &str| -> BTreeSet<u32> {
            let open = format!("<{tag} valueReference=\"");
            let entries: Vec<&str> = d.fmi3.xml.split(&open).skip(1).collect();
            for entry in &entries {
                let entry = &entry[..entry.find("/>").unwrap()];
                if let Some(list) = entry.split("dependencies=\"").nth(1) {
                    let list: Vec<u32> =
                        list[..list.find('"').unwrap()].split_whitespace().map(|n| n.parse().unwrap()).collect();
                    assert!(list.windows(2).all(|w| w[0] < w[1]), "{id} {tag}: ascending, no duplicates");
                    assert!(list.iter().all(|vr| fmi3_vrs.contains(vr)), "{id} {tag}: {list:?}");
                }
            }
            let vrs: BTreeSet<u32> = entries.iter().map(|e| e[..e.find('"').unwrap()].parse().unwrap()).collect();
            assert_eq!(vrs.len(), entries.len(), "{id} {tag}: each once");
            vrs
        };
        let derivatives = of(&|v| v.derivative_of.is_some());
        assert_eq!(listed("Output"), of(&|v| v.causality == Causality::Output), "{id}");
        assert_eq!(listed("ContinuousStateDerivative"), derivatives, "{id}");
        // Clocked outputs are no initial unknowns (FMI 3.0 §2.4.8).
        let initial = of(&|v| {
            (v.causality == Causality::Output && v.initial != Some(Initial::Exact) && v.clocks.is_empty())
                || v.causality == Causality::CalculatedParameter
                || v.derivative_of.is_some()
        });
        assert_eq!(listed("InitialUnknown"), initial, "{id}");
    }
}

/// A thin 64-bit Mach-O header of `cpu` (little-endian) followed by `marker`.
fn thin_macho(cpu: u32, marker: &str) -> Vec<u8> {
    let mut bytes = 0xFEED_FACFu32.to_le_bytes().to_vec();
    bytes.extend(cpu.to_le_bytes());
    bytes.extend([0u8; 24]);
    bytes.extend(marker.as_bytes());
    bytes
}

/// A universal Mach-O (big-endian fat header, `lipo`'s layout) of `slices`
/// `(cpu, bytes)`, each at a 4096-byte boundary.
fn fat_macho(slices: &[(u32, Vec<u8>)]) -> Vec<u8> {
    let mut bytes = 0xCAFE_BABEu32.to_be_bytes().to_vec();
    bytes.extend((slices.len() as u32).to_be_bytes());
    let mut offset = 4096u32;
    for (cpu, slice) in slices {
        for field in [*cpu, 0, offset, slice.len() as u32, 12] {
            bytes.extend(field.to_be_bytes());
        }
        offset += 4096;
    }
    for (k, (_, slice)) in slices.iter().enumerate() {
        bytes.resize(4096 * (k + 1), 0);
        bytes.extend(slice);
    }
    bytes
}

const CPU_X86_64: u32 = 0x0100_0007;
const CPU_ARM64: u32 = 0x0100_000C;

#[test]
fn fmi3_package_holds_its_description_and_one_library_per_fmi3_platform() {
    // FMI 3.0 §2.5.1.4: binaries/<arch>-<os>/; each macOS folder holds the
    // thin slice of its architecture, cut from the universal dylib.
    let dir = scratch_dir("fmi3");
    let x86 = thin_macho(CPU_X86_64, "x86_64 slice");
    let arm = thin_macho(CPU_ARM64, "arm64 slice");
    // A third CPU type (i386) is ignored, as FMI 3.0 has no folder for it here.
    let universal = fat_macho(&[(CPU_X86_64, x86.clone()), (7, thin_macho(7, "i386")), (CPU_ARM64, arm.clone())]);
    fs::write(dir.join("a.so"), "elf").unwrap();
    fs::write(dir.join("b.dll"), "pe").unwrap();
    fs::write(dir.join("c.dylib"), &universal).unwrap();
    let files = [(Platform::Linux64, "a.so"), (Platform::Win64, "b.dll"), (Platform::Darwin64, "c.dylib")];
    let paths: Vec<_> = files.iter().map(|(p, name)| (*p, dir.join(name))).collect();
    let binaries: Vec<_> = paths.iter().map(|(p, path)| (*p, path.as_path())).collect();
    let fmu = Edition::Fmi3.fmu_path(&dir, MODEL_IDENTIFIER);
    assert!(fmu.ends_with("fmi3/Helicopter.fmu"));
    assert_eq!(Edition::Fmi2.fmu_path(&dir, MODEL_IDENTIFIER), dir.join("Helicopter.fmu"), "2.0 names unchanged");
    write_edition_fmu(helicopter(), Edition::Fmi3, &binaries, &fmu).expect("write_edition_fmu");
    let mut archive = zip::ZipArchive::new(fs::File::open(&fmu).unwrap()).unwrap();
    let mut names: Vec<String> = archive.file_names().map(|name| name.expect("entry name").into_owned()).collect();
    names.sort_unstable();
    assert_eq!(
        names,
        [
            "binaries/aarch64-darwin/Helicopter.dylib",
            "binaries/x86_64-darwin/Helicopter.dylib",
            "binaries/x86_64-linux/Helicopter.so",
            "binaries/x86_64-windows/Helicopter.dll",
            "documentation/index.html",
            "modelDescription.xml"
        ]
    );
    let mut bytes = |name: &str| {
        let mut data = Vec::new();
        archive.by_name(name).unwrap().read_to_end(&mut data).unwrap();
        data
    };
    assert_eq!(bytes("binaries/x86_64-darwin/Helicopter.dylib"), x86);
    assert_eq!(bytes("binaries/aarch64-darwin/Helicopter.dylib"), arm);
    let mut read = |name: &str| String::from_utf8(bytes(name)).unwrap();
    assert_eq!(read("modelDescription.xml"), helicopter().fmi3.xml);
    let html = read("documentation/index.html");
    assert!(html.contains("FMI 3.0") && !html.contains("(FMI 2.0 ") && html.contains("Array variables"));
    assert!(html.contains(helicopter().fmi3.instantiation_token));
    for v in helicopter().fmi3.variables {
        assert!(html.contains(&format!("<code>{}</code>", v.name)), "{} not documented", v.name);
    }
    fs::remove_dir_all(&dir).ok();
}

#[test]
fn fmi3_macos_folders_take_only_what_the_library_holds() {
    let dir = scratch_dir("fmi3-darwin");
    let fmu = Edition::Fmi3.fmu_path(&dir, MODEL_IDENTIFIER);
    let entries = |library: &[u8]| -> Result<Vec<(String, Vec<u8>)>, String> {
        let path = dir.join("lib.dylib");
        fs::write(&path, library).unwrap();
        write_edition_fmu(helicopter(), Edition::Fmi3, &[(Platform::Darwin64, &path)], &fmu)
            .map_err(|e| e.to_string())?;
        let mut archive = zip::ZipArchive::new(fs::File::open(&fmu).unwrap()).unwrap();
        let names: Vec<String> =
            archive.file_names().map(|n| n.unwrap().into_owned()).filter(|n| n.starts_with("binaries/")).collect();
        Ok(names
            .into_iter()
            .map(|n| {
                let mut data = Vec::new();
                archive.by_name(&n).unwrap().read_to_end(&mut data).unwrap();
                (n, data)
            })
            .collect())
    };
    // A library built on and for one Mac (thin): only its architecture's folder.
    let arm = thin_macho(CPU_ARM64, "arm64 only");
    assert_eq!(entries(&arm).unwrap(), [("binaries/aarch64-darwin/Helicopter.dylib".to_string(), arm)]);
    // Not a Mach-O, a slice outside the file, a slice of another CPU type: refused, nothing written.
    fs::remove_file(&fmu).unwrap();
    let error = entries(b"macho").unwrap_err();
    assert!(error.contains("not a Mach-O library"), "{error}");
    let mut cut = fat_macho(&[(CPU_X86_64, thin_macho(CPU_X86_64, "x"))]);
    cut.truncate(4100);
    assert!(entries(&cut).unwrap_err().contains("outside the file"));
    let lying = fat_macho(&[(CPU_X86_64, thin_macho(CPU_ARM64, "arm"))]);
    assert!(entries(&lying).unwrap_err().contains("not a 64-bit Mach-O of that CPU type"));
    assert!(!fmu.exists(), "a refused library left an archive");
    fs::remove_dir_all(&dir).ok();
}

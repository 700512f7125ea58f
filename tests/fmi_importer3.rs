//! The packaged FMI 3.0 FMUs (`target/fmu/fmi3/*.fmu`) driven through an
//! independent importer, the rust-fmi `fmi` crate's FMI 3.0 side, against
//! the FMI 2.0 FMUs (`target/fmu/*.fmu`) through its FMI 2.0 side: the same
//! outputs bit for bit in Co-Simulation (every FMU, the paper's and the
//! digital scenario), the same derivatives in Model Exchange, a whole array
//! (`Q`) set in one call giving the design its 13 scalars give, and
//! HelicopterControllerSE in Scheduled Execution equal to the Co-Simulation
//! controller sample by sample.
//!
//! The FMUs are built by `cargo run --release -- package` (`scripts/test.sh`
//! runs it before `cargo test`); if they are missing these tests FAIL.
//!
//! rust-fmi 0.8.0 (the latest release) parses FMI 3.0 `<Float64>` strictly
//! and its schema has no `unit`, `displayUnit` or `nominal` attributes (FMI
//! 3.0 §2.4.7.2 has them), so it refuses every FMI 3.0 FMU that declares
//! units, ours included ("UnknownField { name: FmiFloat64, field: unit }").
//! The test therefore imports a copy of each FMU whose modelDescription.xml
//! drops exactly those attributes of `<Float64>`; the binary, the token, the
//! variables and everything the importer calls are the packaged ones.
#![cfg(not(windows))] // loads the linux64 binaries of the packaged FMUs; see Cargo.toml

use std::path::PathBuf;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::instance::InstanceCS;
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet, ModelExchange, ScheduledExecution};
use fmi::traits::FmiImport;

const H: f64 = 0.01;
const FMUS: [&str; 4] = ["Helicopter", "HelicopterPlant", "HelicopterController", "Turbulence"];

fn packaged(relative: &str) -> PathBuf {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu").join(relative);
    assert!(
        path.is_file(),
        "the FMU {} does not exist: build it with `cargo run --release -- package` \
         (scripts/test.sh packages it before running cargo test)",
        path.display()
    );
    path
}

fn fmi3(id: &str) -> Fmi3Import {
    let copy = without_float_units(&packaged(&format!("fmi3/{id}.fmu")));
    let import = fmi::import::from_path::<Fmi3Import>(&copy).expect("rust-fmi imports the FMI 3.0 FMU");
    // rust-fmi has unpacked it into a folder of its own.
    std::fs::remove_dir_all(copy.parent().expect("the copy's folder")).expect("remove the copy");
    import
}

/// A copy of the FMU at `path` (in the test's temporary folder) whose
/// modelDescription.xml has no `unit`, `displayUnit` or `nominal` on
/// `<Float64>` elements (see the module comment); every other entry as is.
fn without_float_units(path: &std::path::Path) -> PathBuf {
    use std::io::{Read, Write};
    let mut archive = zip::ZipArchive::new(std::fs::File::open(path).expect("open the FMU")).expect("a zip");
    // One folder per call: the tests run on parallel threads and may copy the
    // same FMU at once (a shared file was overwritten while another test read it).
    static COPIES: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = COPIES.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let folder = std::env::temp_dir().join(format!("heli-fmu-rust-fmi-{}-{n}", std::process::id()));
    std::fs::create_dir_all(&folder).expect("temporary folder");
    let copy = folder.join(path.file_name().expect("a file name"));
    let mut writer = zip::ZipWriter::new(std::fs::File::create(&copy).expect("create the copy"));
    for index in 0..archive.len() {
        let mut entry = archive.by_index(index).expect("an entry");
        let name = entry.name().expect("an entry name").to_string();
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).expect("read the entry");
        if name == "modelDescription.xml" {
            let xml = String::from_utf8(bytes).expect("UTF-8");
            bytes = strip_float_attributes(&xml).into_bytes();
        }
        writer.start_file(name, zip::write::SimpleFileOptions::default()).expect("start an entry");
        writer.write_all(&bytes).expect("write the entry");
    }
    writer.finish().expect("finish the copy");
    copy
}

/// Drops ` unit="…"`, ` displayUnit="…"` and ` nominal="…"` inside `<Float64 …>` tags.
fn strip_float_attributes(xml: &str) -> String {
    let mut out = String::with_capacity(xml.len());
    let mut rest = xml;
    while let Some(open) = rest.find("<Float64 ") {
        out.push_str(&rest[..open]);
        let close = open + rest[open..].find('>').expect("a closed tag");
        let mut tag = rest[open..close].to_string();
        for attribute in [" unit=\"", " displayUnit=\"", " nominal=\""] {
            if let Some(at) = tag.find(attribute) {
                let end = at + attribute.len() + tag[at + attribute.len()..].find('"').expect("a quoted value") + 1;
                tag.replace_range(at..end, "");
            }
        }
        out.push_str(&tag);
        rest = &rest[close..];
    }
    out.push_str(rest);
    out
}

fn fmi2(id: &str) -> Fmi2Import {
    fmi::import::from_path::<Fmi2Import>(packaged(&format!("{id}.fmu"))).expect("rust-fmi imports the FMI 2.0 FMU")
}

fn vr3(import: &Fmi3Import, name: &str) -> u32 {
    let md = import.model_description();
    md.model_variables.find_by_name(name).unwrap_or_else(|| panic!("no `{name}`")).value_reference()
}

fn vr2(import: &Fmi2Import, name: &str) -> u32 {
    import.model_description().model_variable_by_name(name).unwrap_or_else(|_| panic!("no `{name}`")).value_reference
}

/// The Float64 outputs of an FMI 3.0 description, `(name, vr)`, in description order.
fn outputs3(import: &Fmi3Import) -> Vec<(String, u32)> {
    let md = import.model_description();
    md.model_variables
        .float64()
        .iter()
        .filter(|v| format!("{:?}", fmi::fmi3::schema::AbstractVariableTrait::causality(**v)) == "Output")
        .map(|v| {
            (
                fmi::fmi3::schema::AbstractVariableTrait::name(*v).to_string(),
                fmi::fmi3::schema::AbstractVariableTrait::value_reference(*v),
            )
        })
        .collect()
}

fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|x| x.to_bits()).collect()
}

/// Co-Simulation, 300 steps of 0.01 s, every FMU, with the start values and
/// with `controller_type` = digital where it exists: FMI 3.0 equals FMI 2.0.
#[test]
fn co_simulation_equals_fmi2_through_rust_fmi() {
    for id in FMUS {
        let (three, two) = (fmi3(id), fmi2(id));
        assert_eq!(three.model_description().fmi_version, "3.0");
        assert_ne!(three.model_description().instantiation_token, two.model_description().guid);
        let outputs = outputs3(&three);
        assert!(!outputs.is_empty(), "{id} has outputs");
        let vrs3: Vec<u32> = outputs.iter().map(|(_, vr)| *vr).collect();
        let vrs2: Vec<u32> = outputs.iter().map(|(name, _)| vr2(&two, name)).collect();
        let digital = three.model_description().model_variables.find_by_name("controller_type").is_some();
        for scenario in if digital { &["start values", "digital"][..] } else { &["start values"][..] } {
            let mut a =
                three.instantiate_cs("cs3", false, true, false, false, &[]).expect("fmi3InstantiateCoSimulation");
            let mut b = two.instantiate_cs("cs2", false, true).expect("fmi2Instantiate");
            if *scenario == "digital" {
                a.set_int64(&[vr3(&three, "controller_type")], &[2]).expect("fmi3SetInt64");
                b.set_integer(&[vr2(&two, "controller_type")], &[2]).expect("fmi2SetInteger");
            }
            a.enter_initialization_mode(None, 0.0, None).expect("fmi3EnterInitializationMode");
            a.exit_initialization_mode().expect("fmi3ExitInitializationMode");
            b.setup_experiment(None, 0.0, None).expect("fmi2SetupExperiment");
            b.enter_initialization_mode().expect("fmi2EnterInitializationMode");
            b.exit_initialization_mode().expect("fmi2ExitInitializationMode");
            if let Some(reference) = three.model_description().model_variables.find_by_name("u_ref") {
                a.set_float64(&[reference.value_reference()], &[10.0]).expect("set u_ref");
                b.set_real(&[vr2(&two, "u_ref")], &[10.0]).expect("set u_ref");
            }
            for n in 0..300 {
                let t = n as f64 * H;
                let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
                a.do_step(t, H, true, &mut event, &mut terminate, &mut early, &mut last).expect("fmi3DoStep");
                assert!(!early && !terminate && last == t + H);
                b.do_step(t, H, true).expect("fmi2DoStep");
                let (mut y3, mut y2) = (vec![0.0; vrs3.len()], vec![0.0; vrs2.len()]);
                a.get_float64(&vrs3, &mut y3).expect("fmi3GetFloat64");
                b.get_real(&vrs2, &mut y2).expect("fmi2GetReal");
                assert_eq!(bits(&y3), bits(&y2), "{id} ({scenario}) at t = {}", t + H);
            }
        }
    }
}

/// `Q` set as one array (13 values, one value reference) gives the gain `K`
/// (a 4×13 array) that the 13 scalars `Q[1]..Q[13]` give in FMI 2.0.
#[test]
fn an_array_is_set_in_one_call() {
    let (three, two) = (fmi3("Helicopter"), fmi2("Helicopter"));
    let weights: Vec<f64> = (1..=13).map(|k| 10.0 * k as f64).collect();
    let mut a: InstanceCS = three.instantiate_cs("q3", false, true, false, false, &[]).expect("instantiate");
    a.enter_initialization_mode(None, 0.0, None).expect("init");
    a.set_float64(&[vr3(&three, "Q")], &weights).expect("fmi3SetFloat64 of the whole array");
    let mut read = vec![0.0; 13];
    a.get_float64(&[vr3(&three, "Q")], &mut read).expect("fmi3GetFloat64 of Q");
    assert_eq!(read, weights);
    a.exit_initialization_mode().expect("exit");
    let mut gain3 = vec![0.0; 52];
    a.get_float64(&[vr3(&three, "K")], &mut gain3).expect("fmi3GetFloat64 of K");

    let mut b = two.instantiate_cs("q2", false, true).expect("instantiate");
    let q2: Vec<u32> = (1..=13).map(|k| vr2(&two, &format!("Q[{k}]"))).collect();
    b.set_real(&q2, &weights).expect("fmi2SetReal of Q[*]");
    b.setup_experiment(None, 0.0, None).expect("setup");
    b.enter_initialization_mode().expect("init");
    b.exit_initialization_mode().expect("exit");
    let k2: Vec<u32> =
        (1..=4).flat_map(|i| (1..=13).map(move |j| (i, j))).map(|(i, j)| vr2(&two, &format!("K[{i},{j}]"))).collect();
    let mut gain2 = vec![0.0; 52];
    b.get_real(&k2, &mut gain2).expect("fmi2GetReal of K[*,*]");
    assert_eq!(bits(&gain3), bits(&gain2), "row-major K equals the FMI 2.0 scalars in order");
    assert!(gain3.iter().any(|&k| k != 0.0));
}

/// Model Exchange through rust-fmi: the derivatives at the initial point and
/// after moving the states equal FMI 2.0's.
#[test]
fn model_exchange_derivatives_equal_fmi2() {
    for id in ["Helicopter", "HelicopterPlant"] {
        let three = fmi3(id);
        let mut a = three.instantiate_me("me3", false, true).expect("fmi3InstantiateModelExchange");
        a.enter_initialization_mode(None, 0.0, None).expect("init");
        a.exit_initialization_mode().expect("exit");
        let nx = a.get_number_of_continuous_states().expect("nContinuousStates");
        assert_eq!(nx, 13);
        let mut flags = Default::default();
        a.update_discrete_states(&mut flags).expect("fmi3UpdateDiscreteStates");
        a.enter_continuous_time_mode().expect("fmi3EnterContinuousTimeMode");
        let x: Vec<f64> = (0..nx).map(|k| 0.01 * (k as f64 + 1.0)).collect();
        a.set_continuous_states(&x).expect("fmi3SetContinuousStates");
        let mut dx = vec![0.0; nx];
        a.get_continuous_state_derivatives(&mut dx).expect("fmi3GetContinuousStateDerivatives");
        assert!(dx.iter().any(|&d| d != 0.0), "{id}: the states move");

        // The same point through heli-fmu's own FMI 2.0 Model Exchange, via rust-fmi.
        let two = fmi2(id);
        let mut b = two.instantiate_me("me2", false, true).expect("fmi2Instantiate ME");
        use fmi::fmi2::instance::ModelExchange as _;
        b.setup_experiment(None, 0.0, None).expect("setup");
        b.enter_initialization_mode().expect("init");
        b.exit_initialization_mode().expect("exit");
        let mut info = Default::default();
        b.new_discrete_states(&mut info).expect("fmi2NewDiscreteStates");
        b.enter_continuous_time_mode().expect("fmi2EnterContinuousTimeMode");
        b.set_continuous_states(&x).expect("fmi2SetContinuousStates");
        let mut dx2 = vec![0.0; nx];
        b.get_derivatives(&mut dx2).expect("fmi2GetDerivatives");
        assert_eq!(bits(&dx), bits(&dx2), "{id}");
    }
}

/// HelicopterControllerSE in Scheduled Execution (rust-fmi's importer):
/// after the measured inputs of `t_k` are set, one activation at `t_k` gives,
/// sample by sample, the commands the Co-Simulation HelicopterController
/// applies from `t_k` on the same inputs (one sample of delay: the command
/// computed at `t_{k-1}`), and the Co-Simulation controller then steps to `t_{k+1}`.
#[test]
fn scheduled_execution_equals_co_simulation() {
    let three = fmi3("HelicopterControllerSE");
    let controller = fmi3("HelicopterController");
    let md = three.model_description();
    assert!(md.scheduled_execution.is_some() && md.co_simulation.is_none());
    assert!(controller.model_description().scheduled_execution.is_none(), "Co-Simulation only");
    let clock = vr3(&three, "sample");
    let outputs: Vec<(String, u32)> = outputs3(&three);
    let inputs: Vec<(String, u32)> = md
        .model_variables
        .float64()
        .iter()
        .filter(|v| format!("{:?}", fmi::fmi3::schema::AbstractVariableTrait::causality(**v)) == "Input")
        .map(|v| {
            (
                fmi::fmi3::schema::AbstractVariableTrait::name(*v).to_string(),
                fmi::fmi3::schema::AbstractVariableTrait::value_reference(*v),
            )
        })
        .collect();
    assert_eq!((inputs.len(), outputs.len()), (19, 4), "13 measured states and 6 references in, 4 commands out");
    // The same names in the Co-Simulation controller (its value references differ).
    let cs_inputs: Vec<u32> = inputs.iter().map(|(name, _)| vr3(&controller, name)).collect();
    let cs_outputs: Vec<u32> = outputs.iter().map(|(name, _)| vr3(&controller, name)).collect();
    let (inputs, outputs): (Vec<u32>, Vec<u32>) =
        (inputs.iter().map(|v| v.1).collect(), outputs.iter().map(|v| v.1).collect());
    let mut se = three.instantiate_se("se", false, true).expect("fmi3InstantiateScheduledExecution");
    let mut cs = controller.instantiate_cs("cs", false, true, false, false, &[]).expect("fmi3InstantiateCoSimulation");
    se.enter_initialization_mode(None, 0.0, None).expect("init");
    se.exit_initialization_mode().expect("exit: clock activation mode");
    cs.enter_initialization_mode(None, 0.0, None).expect("init");
    cs.exit_initialization_mode().expect("exit");
    let mut moved = false;
    for k in 0..=200 {
        let measured: Vec<f64> = (0..inputs.len()).map(|j| 0.05 * ((k * (j + 3)) as f64).sin()).collect();
        se.set_float64(&inputs, &measured).expect("set inputs (SE)");
        cs.set_float64(&cs_inputs, &measured).expect("set inputs (CS)");
        se.activate_model_partition(clock, k as f64 * H).expect("fmi3ActivateModelPartition");
        let (mut y_se, mut y_cs) = (vec![0.0; outputs.len()], vec![0.0; outputs.len()]);
        se.get_float64(&outputs, &mut y_se).expect("get (SE)");
        cs.get_float64(&cs_outputs, &mut y_cs).expect("get (CS)");
        assert_eq!(bits(&y_se), bits(&y_cs), "sample {k}");
        moved |= y_se.iter().any(|&y| y != 0.0);
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        cs.do_step(k as f64 * H, H, true, &mut event, &mut terminate, &mut early, &mut last).expect("fmi3DoStep");
    }
    assert!(moved, "the commands moved");
}

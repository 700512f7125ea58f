//! Resource reads `y` from the resource folder the importer names, and says
//! why when it cannot; its Co-Simulation steps (0.1 s) are shorter than the
//! solver's internal step (1 s).
use std::path::PathBuf;

use fmukit::component::AnyInstance;
use fmukit::logging::Logger;
use fmukit::{Edition, Interface, Options, Phase};

const Y: u32 = 1;

fn instance(edition: Edition, interface: Interface, resources: Option<PathBuf>) -> Box<dyn AnyInstance> {
    let options = Options { interface, edition, event_mode_used: false, early_return_allowed: false };
    let fmu = &resource::FMUKIT_REGISTRY.fmus()[0];
    match fmu.instantiate(Logger::new(None, "resource", false), options, resources, "resource") {
        Ok(i) => i,
        Err((_, e)) => panic!("instantiate: {}", e.message),
    }
}

fn initialize(i: &mut dyn AnyInstance) -> Result<(), String> {
    i.setup_experiment(0.0, Some(1.0)).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().map_err(|e| e.message)
}

fn y(i: &mut dyn AnyInstance) -> i32 {
    let mut out = [0];
    i.get_i32("GetInteger", &[Y], &mut out).unwrap();
    out[0]
}

/// The crate's own `resources/` folder, as an importer unpacks it.
fn packed_resources() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("resources")
}

#[test]
fn y_is_the_first_byte_of_y_txt_in_both_editions() {
    for edition in [Edition::Fmi2, Edition::Fmi3] {
        let mut i = instance(edition, Interface::CoSimulation, Some(packed_resources()));
        initialize(&mut *i).unwrap();
        assert_eq!(y(&mut *i), i32::from(b'a'));
        // Ten communication steps of 0.1 s; the solver's one internal step of 1 s ends the last.
        for n in 0..10 {
            i.do_step(f64::from(n) * 0.1, 0.1).unwrap();
            assert_eq!(y(&mut *i), 97);
        }
        assert_eq!(i.time(), 1.0);
    }
}

#[test]
fn without_a_resource_location_initialization_fails_and_says_why() {
    let mut i = instance(Edition::Fmi3, Interface::ModelExchange, None);
    let refused = initialize(&mut *i).unwrap_err();
    assert!(refused.contains("no resource location"), "{refused}");
    assert_eq!(i.phase(), Phase::InitializationMode);
}

#[test]
fn a_missing_or_empty_file_is_an_error_that_names_it() {
    let folder = std::env::temp_dir().join(format!("resource-port-test-{}", std::process::id()));
    std::fs::create_dir_all(&folder).unwrap();
    let mut missing = instance(Edition::Fmi2, Interface::ModelExchange, Some(folder.clone()));
    let refused = initialize(&mut *missing).unwrap_err();
    assert!(refused.contains("cannot read") && refused.contains("y.txt"), "{refused}");
    std::fs::write(folder.join("y.txt"), b"").unwrap();
    let mut empty = instance(Edition::Fmi2, Interface::ModelExchange, Some(folder.clone()));
    let refused = initialize(&mut *empty).unwrap_err();
    assert!(refused.contains("is empty"), "{refused}");
    // A byte above 127 is its value, not a negative char.
    std::fs::write(folder.join("y.txt"), [0xE9u8, b'x']).unwrap();
    let mut high = instance(Edition::Fmi2, Interface::ModelExchange, Some(folder.clone()));
    initialize(&mut *high).unwrap();
    assert_eq!(y(&mut *high), 0xE9);
    std::fs::remove_dir_all(&folder).unwrap();
}

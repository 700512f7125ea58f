//! The fmukit conformance harness on this library's five FMUs, every edition
//! and interface each offers (`crates/fmukit-conformance`): the state tables of
//! FMI 2.0.5 and FMI 3.0.2 function by function, its call-sequence fuzzer,
//! instances on threads against the serial run, FMI 2.0 against FMI 3.0, and
//! the leak cycles under valgrind. These tests see the FMUs only through
//! their C function tables, as an importer does; the helicopter's own tests
//! (`state_table*.rs`, `fuzz_*.rs`, …) check what the harness cannot know
//! (the model's numbers, its documented refusals).

use fmukit_conformance::Options;

/// The helicopter's own errors on values the fuzzer sets (each documented
/// and tested by its own tests): a controller design with no solution for
/// fuzzed weights or scalings (docs/CONTROLLER.md, "Bad input"), and a sample
/// period the doubles near a huge start time cannot tell apart
/// (docs/IMPORTERS.md, "Any start time"). Leak cycles 5 against 60: the
/// full-size check of these FMUs is scripts/leak_check.sh's (valgrind).
fn options() -> Options {
    Options {
        model_errors: vec!["controller design failed", "cannot be scheduled from startTime"],
        leak_cycles: (5, 60),
        ..Options::default()
    }
}

#[test]
fn conformance() {
    fmukit_conformance::check(&heli_fmu::FMUKIT, &options());
}

/// Instantiate … free cycles under valgrind, 10 against 200 (skipped without valgrind).
#[test]
fn leaks() {
    fmukit_conformance::leak_check(&heli_fmu::FMUKIT, "leaks", &options());
}

//! The fmukit conformance harness on the Clocks FMU (FMI 3.0 Scheduled Execution).

#[test]
fn conformance() {
    fmukit_conformance::check(&clocks::FMUKIT, &fmukit_conformance::Options::default());
}

/// Instantiate … free cycles under valgrind, 10 against 200 (skipped without valgrind).
#[test]
fn leaks() {
    fmukit_conformance::leak_check(&clocks::FMUKIT, "leaks", &fmukit_conformance::Options::default());
}

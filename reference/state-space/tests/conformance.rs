//! The fmukit conformance harness on the StateSpace FMU (FMI 3.0, every interface).

#[test]
fn conformance() {
    fmukit_conformance::check(&state_space::FMUKIT, &fmukit_conformance::Options::default());
}

/// Instantiate … free cycles under valgrind, 10 against 200 (skipped without valgrind).
#[test]
fn leaks() {
    fmukit_conformance::leak_check(&state_space::FMUKIT, "leaks", &fmukit_conformance::Options::default());
}

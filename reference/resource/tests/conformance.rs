//! The fmukit conformance harness on the Resource FMU (both editions, every interface).

#[test]
fn conformance() {
    fmukit_conformance::check(&resource::FMUKIT, &fmukit_conformance::Options::default());
}

/// Instantiate … free cycles under valgrind, 10 against 200 (skipped without valgrind).
#[test]
fn leaks() {
    fmukit_conformance::leak_check(&resource::FMUKIT, "leaks", &fmukit_conformance::Options::default());
}

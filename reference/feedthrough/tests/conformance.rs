//! The fmukit conformance harness on the Feedthrough FMU (both editions, every interface).

#[test]
fn conformance() {
    fmukit_conformance::check(&feedthrough::FMUKIT, &fmukit_conformance::Options::default());
}

/// Instantiate … free cycles under valgrind, 10 against 200 (skipped without valgrind).
#[test]
fn leaks() {
    fmukit_conformance::leak_check(&feedthrough::FMUKIT, "leaks", &fmukit_conformance::Options::default());
}

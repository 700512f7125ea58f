//! The fmukit conformance harness on the BouncingBall FMU (both editions, every interface).

#[test]
fn conformance() {
    fmukit_conformance::check(&bouncing_ball::FMUKIT, &fmukit_conformance::Options::default());
}

/// Instantiate … free cycles under valgrind, 10 against 200 (skipped without valgrind).
#[test]
fn leaks() {
    fmukit_conformance::leak_check(&bouncing_ball::FMUKIT, "leaks", &fmukit_conformance::Options::default());
}

//! # fmukit-conformance: check your FMUs against the FMI standard
//!
//! A model crate that exports its FMUs with `fmukit::export_fmus!` runs this
//! harness on itself from its own tests, with one call:
//!
//! ```no_run
//! // tests/conformance.rs of a model crate `dahlquist` (whose lib.rs ends
//! // with `fmukit::export_fmus!(…)`, which defines `dahlquist::FMUKIT`):
//! # mod dahlquist { pub fn fmukit() -> &'static fmukit::Export { unimplemented!() } }
//! // #[test]
//! fn conformance() {
//!     fmukit_conformance::check(dahlquist::fmukit(), &fmukit_conformance::Options::default());
//! }
//! ```
//!
//! The harness is an importer: it drives every FMU of the crate's registry
//! only through the C function tables [`fmukit::Export`] holds (every `fmi2*`
//! and `fmi3*` function as a pointer), never through fmukit's Rust
//! internals, and knows what to expect only from the FMI standard's text
//! (written out here, function by function and state by state) and the FMU's
//! description (its variables, its `modelDescription.xml`). For every FMU, in
//! every edition and interface it offers — FMI 2.0 Co-Simulation and Model
//! Exchange; FMI 3.0 Co-Simulation without and with event mode and early
//! return, Model Exchange, Scheduled Execution — it checks:
//!
//! 1. **the state tables** ([`table2`], [`table3`]): every function in every
//!    reachable state against FMI 2.0.5 §3.2.3 and §4.2.4 and FMI 3.0.2
//!    §2.3, §3.2, §4.2 and §5.2 ("Allowed Function Calls"): a call the
//!    standard forbids must not succeed, a legal call with legal arguments
//!    must not fail, a refused call changes nothing (the serialized FMU
//!    state is the same bytes), and after `fmi*Reset` every parameter and
//!    input reads back its start value;
//! 2. **a call-sequence fuzzer** per edition ([`fuzz2`], [`fuzz3`]): seeded
//!    random calls with legal and illegal arguments, judged by a model of the
//!    state machine, every call under a time limit;
//! 3. **threads** ([`runs`]): instances on several threads at once give the
//!    results of one after another, bit for bit;
//! 4. **leak cycles** ([`leaks`]): instantiate … free cycles, and a
//!    valgrind run of the test binary for two cycle counts;
//! 5. **FMI 2.0 against FMI 3.0** ([`runs`]): the same Co-Simulation run in
//!    both editions gives the same values of every shared variable.
//!
//! The model of the state machine follows what the FMU reports: the arrays
//! its structural parameters size, the input clocks' activations, and a
//! model that ends the simulation itself (FMI 2.0 stepFailed, FMI 3.0
//! `terminateSimulation`: the runs end there). An FMU with resources has them
//! unpacked into a temporary directory whose location every instance is
//! given, as an importer unpacks the `.fmu` ([`describe::Resources`]).
//!
//! Where an FMU deliberately answers otherwise than the standard, list the
//! cell in [`Options::deviations`] with the section that allows it: the
//! harness then expects the FMU's answer there and prints the list.
//!
//! A failure names the FMU, the edition and interface, the call sequence,
//! what came back and what the standard says; [`check`] collects them all and
//! panics with the list.

// C signatures have many arguments; NaN-aware comparisons (`!(h > 0.0)`) are deliberate.
#![allow(clippy::too_many_arguments, clippy::type_complexity, clippy::neg_cmp_op_on_partial_ord)]

pub mod describe;
pub mod ffi;
pub mod fuzz2;
pub mod fuzz3;
pub mod leaks;
pub mod rng;
pub mod runs;
pub mod table2;
pub mod table3;
pub mod watchdog;

use std::fmt;
use std::time::{Duration, Instant};

pub use leaks::{leak_check, run_cycles};

/// An interface of an edition, as an importer instantiates it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Kind {
    Fmi2CoSimulation,
    Fmi2ModelExchange,
    /// FMI 3.0 Co-Simulation with `eventModeUsed = false`, `earlyReturnAllowed = false`.
    Fmi3CoSimulation,
    /// FMI 3.0 Co-Simulation with `eventModeUsed = true`, `earlyReturnAllowed = true`.
    Fmi3CoSimulationEventMode,
    Fmi3ModelExchange,
    Fmi3ScheduledExecution,
}

impl Kind {
    pub fn is_fmi2(self) -> bool {
        matches!(self, Kind::Fmi2CoSimulation | Kind::Fmi2ModelExchange)
    }
    pub fn is_model_exchange(self) -> bool {
        matches!(self, Kind::Fmi2ModelExchange | Kind::Fmi3ModelExchange)
    }
    pub fn is_co_simulation(self) -> bool {
        matches!(self, Kind::Fmi2CoSimulation | Kind::Fmi3CoSimulation | Kind::Fmi3CoSimulationEventMode)
    }
}

impl fmt::Display for Kind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Kind::Fmi2CoSimulation => "FMI 2.0 Co-Simulation",
            Kind::Fmi2ModelExchange => "FMI 2.0 Model Exchange",
            Kind::Fmi3CoSimulation => "FMI 3.0 Co-Simulation (eventModeUsed = false)",
            Kind::Fmi3CoSimulationEventMode => {
                "FMI 3.0 Co-Simulation (eventModeUsed = true, earlyReturnAllowed = true)"
            }
            Kind::Fmi3ModelExchange => "FMI 3.0 Model Exchange",
            Kind::Fmi3ScheduledExecution => "FMI 3.0 Scheduled Execution",
        })
    }
}

/// The states of the standard's state machines that the harness reaches.
/// FMI 2.0 Co-Simulation's `stepComplete` is [`State::StepMode`], its
/// `stepFailed` (after `fmi2DoStep` returned `fmi2Discard`, FMI 2.0.5 §4.2.4)
/// is [`State::StepFailed`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum State {
    Instantiated,
    ConfigurationMode,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepMode,
    /// FMI 2.0 Co-Simulation: `fmi2DoStep` returned `fmi2Discard` (the fuzzer
    /// and the runs reach it when a model ends the simulation itself).
    StepFailed,
    ClockActivationMode,
    ReconfigurationMode,
    Terminated,
}

/// A cell where an FMU deliberately answers otherwise than the standard's
/// table, with the section that allows it.
#[derive(Debug, Clone, Copy)]
pub struct Deviation {
    /// The model identifier ("" for every FMU of the registry).
    pub fmu: &'static str,
    /// The interfaces it concerns (empty: all).
    pub kinds: &'static [Kind],
    /// The C name of the function (`"fmi3EvaluateDiscreteStates"`).
    pub function: &'static str,
    pub state: State,
    /// The FMU's answer there: true if it accepts (OK), false if it refuses (Error).
    pub accepts: bool,
    /// Why, with the section of the standard that allows it.
    pub section: &'static str,
}

/// What the harness runs and how hard.
#[derive(Debug, Clone)]
pub struct Options {
    /// The fuzzer's seed (each FMU and interface derives its own from it).
    pub seed: u64,
    /// Calls per FMU and interface in the fuzzer.
    pub fuzz_calls: usize,
    /// The longest any single call may take (a hang is a failure).
    pub call_time_limit: Duration,
    /// Threads in the thread test.
    pub threads: usize,
    /// At most this many communication steps in the runs (threads, editions).
    pub max_steps: usize,
    /// The cells where the FMUs deliberately differ from the standard.
    pub deviations: Vec<Deviation>,
    /// Leak cycles: the two counts valgrind compares.
    pub leak_cycles: (usize, usize),
    /// The model's own errors, by a part of their message: a call the state
    /// machine allows that returns Error with one of these in its last log
    /// message is the model refusing the fuzzer's values (an unsolvable design,
    /// a start time its sampling cannot represent), which FMI allows any
    /// function to do (fmi2Error, FMI 2.0.5 §2.1.3; fmi3Error, FMI 3.0.2
    /// §2.2.3). The fuzzer counts it and goes on with a fresh instance, as an
    /// importer must after Error. Empty: every such Error is a failure.
    pub model_errors: Vec<&'static str>,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            seed: 0x5eed_f0f1_2024,
            fuzz_calls: 4000,
            call_time_limit: Duration::from_secs(5),
            threads: 4,
            max_steps: 200,
            deviations: Vec::new(),
            leak_cycles: (10, 200),
            model_errors: Vec::new(),
        }
    }
}

impl Options {
    /// Whether `message` is one of the model's own errors ([`Options::model_errors`]).
    pub fn is_model_error(&self, message: &str) -> bool {
        self.model_errors.iter().any(|part| message.contains(part))
    }

    /// The listed deviation of `fmu` at (`kind`, `function`, `state`), if any.
    pub fn deviation(&self, fmu: &str, kind: Kind, function: &str, state: State) -> Option<&Deviation> {
        self.deviations.iter().find(|d| {
            (d.fmu.is_empty() || d.fmu == fmu)
                && (d.kinds.is_empty() || d.kinds.contains(&kind))
                && d.function == function
                && d.state == state
        })
    }
}

/// The failures found, one clear message each.
#[derive(Debug, Default)]
pub struct Report {
    pub failures: Vec<String>,
    /// Cells checked, calls made (for the summary).
    pub cells: usize,
    pub calls: usize,
    /// Legal calls the model refused with one of [`Options::model_errors`].
    pub model_errors: usize,
}

impl Report {
    pub fn fail(&mut self, message: String) {
        self.failures.push(message);
    }
    pub fn merge(&mut self, other: Report) {
        self.failures.extend(other.failures);
        self.cells += other.cells;
        self.calls += other.calls;
        self.model_errors += other.model_errors;
    }
}

/// Every FMU of the registry, with its description as the harness reads it.
pub fn fmus(export: &fmukit::Export) -> Vec<describe::FmuInfo> {
    export
        .registry
        .fmus()
        .iter()
        .filter_map(|fmu| match fmu.description() {
            Ok(d) => Some(describe::describe(d)),
            Err(e) => {
                eprintln!("fmukit-conformance: an FMU's description fails: {e}");
                None
            }
        })
        .collect()
}

/// The interfaces an FMU offers, as its descriptions declare them.
pub fn kinds(fmu: &describe::FmuInfo) -> Vec<Kind> {
    let mut kinds = Vec::new();
    if let Some(e) = &fmu.fmi2 {
        if e.co_simulation.is_some() {
            kinds.push(Kind::Fmi2CoSimulation);
        }
        if e.model_exchange.is_some() {
            kinds.push(Kind::Fmi2ModelExchange);
        }
    }
    if let Some(e) = &fmu.fmi3 {
        if let Some(cs) = &e.co_simulation {
            kinds.push(Kind::Fmi3CoSimulation);
            if cs.flag("hasEventMode") {
                kinds.push(Kind::Fmi3CoSimulationEventMode);
            }
        }
        if e.model_exchange.is_some() {
            kinds.push(Kind::Fmi3ModelExchange);
        }
        if e.scheduled_execution.is_some() {
            kinds.push(Kind::Fmi3ScheduledExecution);
        }
    }
    kinds
}

/// Runs every check but the leak check on every FMU of `export`; prints a
/// summary (with the listed deviations) and panics with every failure.
pub fn check(export: &fmukit::Export, options: &Options) {
    let report = run(export, options);
    if !report.failures.is_empty() {
        panic!("fmukit-conformance: {} failure(s):\n\n{}", report.failures.len(), report.failures.join("\n\n"));
    }
}

/// Runs every check but the leak check and returns what it found.
pub fn run(export: &fmukit::Export, options: &Options) -> Report {
    for d in &options.deviations {
        eprintln!(
            "fmukit-conformance: listed deviation: {} {} in {:?} ({}): the FMU {} — {}",
            if d.fmu.is_empty() { "every FMU:" } else { d.fmu },
            d.function,
            d.state,
            if d.kinds.is_empty() { "every interface".to_string() } else { format!("{:?}", d.kinds) },
            if d.accepts { "accepts" } else { "refuses" },
            d.section
        );
    }
    let mut report = Report::default();
    for fmu in fmus(export) {
        for kind in kinds(&fmu) {
            let started = Instant::now();
            let mut part = if kind.is_fmi2() {
                table2::check(export.fmi2, &fmu, kind, options)
            } else {
                table3::check(export.fmi3, &fmu, kind, options)
            };
            let table_time = started.elapsed();
            let started = Instant::now();
            part.merge(if kind.is_fmi2() {
                fuzz2::fuzz(export.fmi2, &fmu, kind, options)
            } else {
                fuzz3::fuzz(export.fmi3, &fmu, kind, options)
            });
            eprintln!(
                "fmukit-conformance: {} {kind}: state table {:.2} s, fuzzer {:.2} s ({} cells, {} calls, {} failures, {} model errors)",
                fmu.name,
                table_time.as_secs_f64(),
                started.elapsed().as_secs_f64(),
                part.cells,
                part.calls,
                part.failures.len(),
                part.model_errors
            );
            report.merge(part);
        }
        let started = Instant::now();
        report.merge(runs::threads(export, &fmu, options));
        report.merge(runs::editions(export, &fmu, options));
        eprintln!("fmukit-conformance: {}: threads and editions {:.2} s", fmu.name, started.elapsed().as_secs_f64());
    }
    report
}

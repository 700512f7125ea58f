//! Leak cycles: [`run_cycles`] runs N instantiate / initialize / step / get
//! and serialize state / free cycles on every FMU and interface; [`leak_check`]
//! re-runs the current test binary under `valgrind --leak-check=full` for
//! two N and fails if the bytes lost grow with N (memory an FMU keeps per
//! instance or per FMU state and never frees). Without valgrind it prints a
//! note and passes.
//!
//! ```no_run
//! // tests/leaks.rs of a model crate `dahlquist`:
//! # mod dahlquist { pub fn fmukit() -> &'static fmukit::Export { unimplemented!() } }
//! // #[test]
//! fn leaks() {
//!     let options = fmukit_conformance::Options::default();
//!     fmukit_conformance::leak_check(dahlquist::fmukit(), "leaks", &options);
//! }
//! ```

use crate::ffi::{accepted, Instance2, Instance3};
use crate::{kinds, Kind, Options};
use std::process::Command;

/// The variable that tells a re-run test binary how many cycles to run.
pub const CYCLES_VARIABLE: &str = "FMUKIT_CONFORMANCE_CYCLES";

/// `n` full life cycles of every FMU in every interface.
pub fn run_cycles(export: &fmukit::Export, n: usize) {
    for fmu in crate::fmus(export) {
        for kind in kinds(&fmu) {
            for _ in 0..n {
                if kind.is_fmi2() {
                    cycle2(export, &fmu, kind);
                } else {
                    cycle3(export, &fmu, kind);
                }
            }
        }
    }
}

fn cycle2(export: &fmukit::Export, fmu: &crate::describe::FmuInfo, kind: Kind) {
    let Some(e) = fmu.fmi2.as_ref() else { return };
    let me = kind == Kind::Fmi2ModelExchange;
    let Ok(i) = Instance2::new(export.fmi2, e, me, "cycle") else { return };
    let a = &i.api;
    let c = crate::table3::ctx(fmu);
    // SAFETY: the instance's pointer; locals for out-arguments.
    unsafe {
        (a.fmi2SetupExperiment)(i.c, 0, 0.0, c.start, 0, 0.0);
        (a.fmi2EnterInitializationMode)(i.c);
        (a.fmi2ExitInitializationMode)(i.c);
        if me {
            crate::table2::new_discrete_states(&i);
            (a.fmi2EnterContinuousTimeMode)(i.c);
            (a.fmi2SetTime)(i.c, c.start + c.step);
        } else {
            for k in 0..3 {
                (a.fmi2DoStep)(i.c, c.start + k as f64 * c.step, c.step, 1);
            }
        }
        for v in &e.vars {
            i.get(v.ty, &[v.vr]);
        }
        if let Some(bytes) = i.blob() {
            let bytes: Vec<std::ffi::c_char> = bytes.into_iter().map(|b| b as std::ffi::c_char).collect();
            let mut state = std::ptr::null_mut();
            if accepted((a.fmi2DeSerializeFMUstate)(i.c, bytes.as_ptr(), bytes.len(), &mut state)) {
                (a.fmi2SetFMUstate)(i.c, state);
                (a.fmi2FreeFMUstate)(i.c, &mut state);
            }
            // One state left for fmi2FreeInstance to free.
            let mut kept = std::ptr::null_mut();
            (a.fmi2GetFMUstate)(i.c, &mut kept);
        }
        (a.fmi2Terminate)(i.c);
    }
}

fn cycle3(export: &fmukit::Export, fmu: &crate::describe::FmuInfo, kind: Kind) {
    let Some(e) = fmu.fmi3.as_ref() else { return };
    let Ok(i) = Instance3::new(export.fmi3, e, crate::table3::make(kind), "cycle", true) else { return };
    let a = &i.api;
    let c = crate::table3::ctx(fmu);
    // SAFETY: the instance's pointer; locals for out-arguments.
    unsafe {
        (a.fmi3EnterInitializationMode)(i.c, 0, 0.0, c.start, 0, 0.0);
        (a.fmi3ExitInitializationMode)(i.c);
        match kind {
            Kind::Fmi3ModelExchange => {
                i.update_discrete_states();
                (a.fmi3EnterContinuousTimeMode)(i.c);
                (a.fmi3SetTime)(i.c, c.start + c.step);
            }
            Kind::Fmi3CoSimulationEventMode => {
                i.update_discrete_states();
                (a.fmi3EnterStepMode)(i.c);
                i.do_step(c.start, c.step);
            }
            Kind::Fmi3CoSimulation => {
                for k in 0..3 {
                    i.do_step(c.start + k as f64 * c.step, c.step);
                }
            }
            _ => {}
        }
        for v in e.vars.iter().filter(|v| v.ty != crate::describe::Ty::Clock) {
            i.get(v.ty, &[v.vr], v.n);
        }
        if let Some(bytes) = i.blob() {
            let mut state = std::ptr::null_mut();
            if accepted((a.fmi3DeserializeFMUState)(i.c, bytes.as_ptr(), bytes.len(), &mut state)) {
                (a.fmi3SetFMUState)(i.c, state);
                (a.fmi3FreeFMUState)(i.c, &mut state);
            }
            let mut kept = std::ptr::null_mut();
            (a.fmi3GetFMUState)(i.c, &mut kept);
        }
        (a.fmi3Terminate)(i.c);
    }
}

/// Bytes valgrind reports lost (definitely and indirectly). "Possibly lost"
/// is left out: it holds the standard library's per-thread records of the
/// test harness's own threads (`std::thread::current`, mpmc contexts), whose
/// count varies from run to run with the threads that ran, not with cycles.
fn lost_bytes(report: &str) -> Option<u64> {
    let mut total = 0;
    let mut found = false;
    for kind in ["definitely lost:", "indirectly lost:"] {
        if let Some(line) = report.lines().find(|l| l.contains(kind)) {
            let number: String =
                line.split(kind).nth(1)?.split("bytes").next()?.chars().filter(|c| c.is_ascii_digit()).collect();
            total += number.parse::<u64>().ok()?;
            found = true;
        }
    }
    if !found && report.contains("All heap blocks were freed") {
        return Some(0);
    }
    found.then_some(total)
}

/// Inside a re-run: the cycles. Otherwise: the two valgrind runs of this
/// test (`test_name`, as `cargo test` names it) and their comparison.
pub fn leak_check(export: &fmukit::Export, test_name: &str, options: &Options) {
    if let Ok(n) = std::env::var(CYCLES_VARIABLE) {
        run_cycles(export, n.parse().unwrap_or(1));
        return;
    }
    if Command::new("valgrind").arg("--version").output().is_err() {
        eprintln!(
            "fmukit-conformance: valgrind is not installed: the leak check is skipped (apt-get install valgrind)"
        );
        return;
    }
    let exe = std::env::current_exe().expect("the test binary's path");
    let mut lost = Vec::new();
    for n in [options.leak_cycles.0, options.leak_cycles.1] {
        let output = Command::new("valgrind")
            .args(["--leak-check=full", "--error-exitcode=0"])
            .arg(&exe)
            .args(["--exact", test_name, "--nocapture", "--test-threads=1"])
            .env(CYCLES_VARIABLE, n.to_string())
            .output()
            .expect("valgrind runs");
        let text = String::from_utf8_lossy(&output.stderr).into_owned();
        if !text.contains("1 passed") && !String::from_utf8_lossy(&output.stdout).contains("1 passed") {
            panic!("fmukit-conformance: the re-run of {test_name} under valgrind with {n} cycles did not pass one test (is \"{test_name}\" this test's exact name?):\n{text}");
        }
        let bytes = lost_bytes(&text)
            .unwrap_or_else(|| panic!("fmukit-conformance: no leak summary in valgrind's report:\n{text}"));
        eprintln!("fmukit-conformance: {n} cycles: {bytes} bytes lost (valgrind)");
        lost.push((n, bytes, text));
    }
    let (n1, few, _) = &lost[0];
    let (n2, many, report) = &lost[1];
    assert!(
        many <= few,
        "fmukit-conformance: leak: {few} bytes lost after {n1} cycles, {many} after {n2} (instantiate, initialize, step, get and serialize FMU states, free: every cycle must free all it took). valgrind's report:\n{report}"
    );
}

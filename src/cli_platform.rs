//! Commands that run the packaged FMUs with the library of the platform this
//! program runs on (linux64 natively, win64 under Wine): the cross-platform
//! checks of issue 16 (`tests/python/test_cross_platform.py`) and the doStep
//! benchmark beside linux64 in BENCHMARKS.md.
//!
//! - `run-fmus FMU_DIR OUT_DIR`: the main job's scenarios through the FMUs of
//!   FMU_DIR (no packaging), CSVs and the report into OUT_DIR;
//! - `state-save FMU_DIR BLOB CSV`: run scenario 5b, serialise the state half
//!   way into BLOB, write the uninterrupted rest into CSV;
//! - `state-resume FMU_DIR BLOB CSV`: restore BLOB into a fresh instance and
//!   write the rest of the run into CSV;
//! - `bench-dostep FMU_DIR STEPS`: median ns per `fmi2DoStep`.

use std::path::Path;

use crate::main_job::{self, importer::Fmu, state_transfer};

pub const USAGE: &str = "run-fmus FMU_DIR OUT_DIR | state-save FMU_DIR BLOB CSV | state-resume FMU_DIR BLOB CSV | \
                         bench-dostep FMU_DIR STEPS";

/// `command` with its arguments; None if `command` is not one of these.
pub fn run(command: &str, args: &[String]) -> Option<Result<(), String>> {
    let result = match (command, args) {
        ("run-fmus", [fmus, out]) => main_job::run(Path::new(fmus), Path::new(out)),
        ("state-save", [fmus, blob, csv]) => load(fmus, csv).and_then(|fmu| {
            let (bytes, rest) = state_transfer::save(&fmu)?;
            write(blob, &bytes)?;
            write(csv, rest.as_bytes())
        }),
        ("state-resume", [fmus, blob, csv]) => load(fmus, csv).and_then(|fmu| {
            let bytes = std::fs::read(blob).map_err(|e| format!("{blob}: {e}"))?;
            write(csv, state_transfer::resume(&fmu, &bytes)?.as_bytes())
        }),
        ("bench-dostep", [fmus, steps]) => {
            let steps: usize = match steps.parse() {
                Ok(n) if n > 0 => n,
                _ => return Some(Err(format!("bench-dostep: STEPS must be a positive integer, not \"{steps}\""))),
            };
            let work = std::env::temp_dir().join(format!("heli-fmu-bench-{}", std::process::id()));
            let result = load(fmus, &work.to_string_lossy()).and_then(|fmu| {
                for (label, ns) in state_transfer::bench_do_step(&fmu, steps)? {
                    println!("{:<8} {label:<40} {ns:8.1} ns/step", platform());
                }
                Ok(())
            });
            let _ = std::fs::remove_dir_all(format!("{}.unpacked-{}", work.display(), platform()));
            result
        }
        ("run-fmus" | "state-save" | "state-resume" | "bench-dostep", _) => {
            Err(format!("wrong arguments for {command}\nusage: heli-fmu {USAGE}"))
        }
        _ => return None,
    };
    Some(result)
}

fn platform() -> &'static str {
    heli_fmu::package::Platform::host().map_or("?", |p| p.folder())
}

/// Helicopter.fmu of `fmus`, unpacked beside `beside` (a per-run folder).
fn load(fmus: &str, beside: &str) -> Result<Fmu, String> {
    let work = format!("{beside}.unpacked-{}", platform());
    Fmu::load(&Path::new(fmus).join("Helicopter.fmu"), Path::new(&work))
}

fn write(path: &str, bytes: &[u8]) -> Result<(), String> {
    std::fs::write(path, bytes).map_err(|e| format!("{path}: {e}"))
}

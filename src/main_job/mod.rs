//! The main job (issue 4): reproduce the paper through the packaged FMU.
//!
//! [`run`] loads `Helicopter.fmu` as an external importer would ([`importer`]),
//! runs the paper's scenarios and the digital-controller scenarios through the
//! fmi2 C API ([`scenarios`], [`digital`]), runs `HelicopterSystem.ssp` with its
//! own fixed-step master and compares it with the monolith ([`ssp_reader`],
//! [`master`], [`system_run`], [`semantics`]), writes a CSV and a PNG per run
//! ([`plots`]), the FMI cross-check files ([`crosscheck`]) and `REPORT.md` ([`report`]).

pub mod crosscheck;
pub mod digital;
pub mod importer;
pub mod master;
pub mod model_description;
pub mod plots;
pub mod report;
pub mod scenarios;
pub mod semantics;
pub mod ssp_reader;
pub mod state_transfer;
pub mod system_run;

use std::path::{Path, PathBuf};
use std::time::Instant;

use importer::Fmu;
use report::{EndCheck, Run};
use scenarios::{Scenario, Trace};

/// How long the noise-free state-error run continues to show where w ends.
const LONG_STATE_ERROR_TIME: f64 = 200.0;

/// Runs everything with the FMUs of `fmu_dir` (`Helicopter.fmu` and
/// `HelicopterSystem.ssp`) and writes it into `out_dir` (created if missing).
/// Fails if a step fails, if the scenario-3 end-state check does not hold or if
/// split and monolith disagree (after writing every file, so the report shows why).
pub fn run(fmu_dir: &Path, out_dir: &Path) -> Result<(), String> {
    let started = Instant::now();
    let fmu_path = &fmu_dir.join("Helicopter.fmu");
    std::fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    println!("Reproducing the paper through {}", fmu_path.display());

    let fmu = Fmu::load(fmu_path, &out_dir.join("unpacked_fmu"))?;
    let md = &fmu.description;
    println!(
        "  loaded {} (FMI {}, GUID {}, fmi2GetVersion {}, platform {})",
        md.model_identifier,
        md.fmi_version,
        md.guid,
        fmu.version(),
        fmu.types_platform()
    );

    println!("  reading K and the open-loop eigenvalues of the four model configurations");
    let mut calculated = Vec::new();
    for flight in ["forward", "axial"] {
        for variant in ["paper", "physical"] {
            calculated.push((flight, variant, scenarios::calculated(&fmu, flight, variant)?));
        }
    }

    let mut files: Vec<PathBuf> = Vec::new();
    let mut simulate = |scenario: &Scenario| -> Result<Trace, String> {
        let t0 = Instant::now();
        let trace = scenarios::run(&fmu, scenario)?;
        files.push(scenarios::write_csv(&trace, out_dir)?);
        let png = out_dir.join(format!("{}.png", scenario.id));
        plots::render(&plots::scenario_figure(&trace)?, &png)?;
        files.push(png);
        println!(
            "  {:<40} {:>6.1} s simulated, {:>6} steps, {:>6.0} ms",
            scenario.id,
            scenario.stop_time,
            trace.time.len() - 1,
            t0.elapsed().as_secs_f64() * 1e3
        );
        Ok(trace)
    };

    println!("  running the scenarios (h = {} s)", scenarios::STEP);
    let s1 = simulate(&scenarios::open_loop())?;
    let s2 = scenarios::forward_state_error();
    let s2_run = simulate(&s2)?;
    let s2_clean = simulate(&s2.without_noise("s2_forward_state_error_noise_off", s2.stop_time))?;
    let s2_long = simulate(&s2.without_noise("s2_forward_state_error_noise_off_long", LONG_STATE_ERROR_TIME))?;
    let s3_run = simulate(&scenarios::forward_feedforward())?;
    let s3_clean = simulate(&scenarios::forward_feedforward_clean())?;
    let mut s4 = Vec::new();
    for law in ["state_error", "feedforward"] {
        let s = scenarios::axial_climb(law);
        let noisy = simulate(&s)?;
        let clean = simulate(&s.without_noise(&format!("{}_noise_off", s.id), s.stop_time))?;
        s4.push((noisy, clean));
    }

    println!("  running the digital scenarios (forward flight, u_ref = {} ft/s, noise on)", digital::U_REF);
    let mut digital_runs = Vec::new();
    for case in digital::cases() {
        let trace = simulate(&case.scenario)?;
        let stats = digital::DigitalStats::measure(&trace)?;
        digital_runs.push(report::digital::DigitalRun { case, trace, stats });
    }
    let unlimited = simulate(&digital::paper_without_limits())?;
    let paper_unlimited = (digital::DigitalStats::measure(&unlimited).map(|stats| (unlimited, stats)))?;
    let designs = [
        digital::CONTINUOUS_PAPER,
        digital::CONTINUOUS_BRYSON,
        digital_runs[0].case.design,
        digital_runs[1].case.design,
        digital_runs[2].case.design,
    ]
    .into_iter()
    .map(digital::analyse)
    .collect::<Result<Vec<_>, _>>()?;

    println!("  running HelicopterSystem.ssp with the Jacobi master, then the monolith replay");
    let system = system_run::run(&fmu_dir.join(heli_fmu::system::SSP_FILE), &fmu, out_dir)?;
    let png = out_dir.join(format!("{}.png", system.trace.scenario.id));
    plots::render(&plots::scenario_figure(&system.trace)?, &png)?;
    files.push(scenarios::write_csv(&system.trace, out_dir)?);
    files.push(png);
    let (worst_state, worst_difference, worst_time) = system.states.worst();
    println!(
        "  split {:.0} ms, monolith {:.0} ms; largest state difference split vs monolith: {}",
        system.elapsed_split * 1e3,
        system.elapsed_monolith * 1e3,
        if worst_difference == 0.0 {
            "0 (bit-identical)".to_string()
        } else {
            format!("{worst_difference:.2e} ({worst_state} at t = {worst_time:.2} s)")
        }
    );

    let end_check = EndCheck::measure(&s3_clean)?;
    println!("  scenario 3 end state (noise off): {}", end_check.describe());

    let crosscheck = crosscheck::write(&s3_clean, &md.model_identifier, out_dir)?;
    println!(
        "  cross-check files in {} (reference {} bytes, every {} step(s))",
        crosscheck.dir.display(),
        crosscheck.ref_bytes,
        crosscheck.row_stride
    );

    let mut runs = vec![
        Run { notes: report::notes_for(&s1, None, None)?, main: s1, clean: None },
        Run {
            notes: report::notes_for(&s2_run, Some(&s2_clean), Some(&s2_long))?,
            main: s2_run,
            clean: Some(s2_clean),
        },
        Run { notes: report::notes_for(&s3_run, Some(&s3_clean), None)?, main: s3_run, clean: Some(s3_clean) },
    ];
    for (noisy, clean) in s4 {
        runs.push(Run { notes: report::notes_for(&noisy, Some(&clean), None)?, main: noisy, clean: Some(clean) });
    }
    let report_path = report::write(
        &report::Inputs {
            fmu_path,
            guid: &md.guid,
            fmi_version: &fmu.version(),
            types_platform: &fmu.types_platform(),
            calculated: &calculated,
            runs: &runs,
            long_state_error: &s2_long,
            end_check: &end_check,
            crosscheck: &crosscheck,
            digital: &digital_runs,
            paper_unlimited: &paper_unlimited,
            designs: &designs,
            system: &system,
        },
        out_dir,
    )?;

    println!("\nDone in {:.1} s. Written to {}:", started.elapsed().as_secs_f64(), out_dir.display());
    println!("  report       {}", report_path.display());
    for pair in files.chunks(2) {
        let name = |p: &PathBuf| p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        println!("  scenario     {}  {}", name(&pair[0]), pair.get(1).map(name).unwrap_or_default());
    }
    println!("  cross-check  {}", crosscheck.dir.display());
    if !end_check.passed() {
        return Err(format!("scenario 3 end-state check failed: {}", end_check.describe()));
    }
    if !system.passed() {
        return Err(format!(
            "split and monolith disagree: largest state difference {worst_difference:.3e} ({worst_state} at t = \
             {worst_time:.2} s), residuals split {:?}, monolith {:?} (tolerance {:e})",
            system.split_residuals,
            system.monolith_residuals,
            system_run::AGREEMENT_TOLERANCE
        ));
    }
    Ok(())
}

//! `heli-fmu`, the command line (declared with clap in `cli.rs`):
//!
//! - no arguments: the main job — package the FMUs, then run the paper's
//!   scenarios through the packaged FMUs' C API into `target/paper/`, then the
//!   uncertainty campaign;
//! - `package [--platforms DIR]`: write every FMU into `target/fmu/` (FMI 2.0)
//!   and `target/fmu/fmi3/` (FMI 3.0), with the
//!   library of this build for the host platform, or with the three libraries
//!   `DIR/linux64/libheli_fmu.so`, `DIR/win64/heli_fmu.dll` and
//!   `DIR/darwin64/libheli_fmu.dylib` (what `scripts/release.sh` builds);
//! - `analyze [--flight axial|forward] [--variant paper|physical] [--json] …`:
//!   eigenvalues, controllability, LQR gain;
//! - `campaign SPEC.toml [--jobs N] [--scheduler tcp://HOST:PORT] [--out DIR]`:
//!   a Monte-Carlo campaign under uncertain Table 3 derivatives (`src/campaign/`);
//! - `run-fmus`, `state-save`, `state-resume`, `bench-dostep`: the
//!   cross-platform checks ([`cli_platform`]).

mod campaign;
mod cli;
#[path = "cli_analyze.rs"]
mod cli_analyze;
#[path = "cli_platform.rs"]
mod cli_platform;
mod main_job;

use std::path::{Path, PathBuf};

use heli_fmu::package::{Edition, Libraries, Platform};

fn main() {
    let result = cli::dispatch();
    if let Err(message) = result {
        eprintln!("error: {message}");
        std::process::exit(1);
    }
}

/// `target/`, found from this executable (`target/<profile>/heli-fmu`).
pub(crate) fn target_dir() -> Result<PathBuf, String> {
    let exe = std::env::current_exe().map_err(|e| format!("cannot locate this executable: {e}"))?;
    let profile_dir = exe.parent().ok_or("the executable has no parent directory")?;
    Ok(profile_dir.parent().unwrap_or(profile_dir).to_path_buf())
}

/// The FMU's shared library: this crate's `cdylib`, from the same build as this
/// executable.
///
/// Where cargo puts it: the library target is compiled once for both its crate
/// types, `cdylib` and `rlib`, into `target/<profile>/deps/`, and the executable
/// links that `rlib`. Cargo copies (hard-links) the `cdylib` up to
/// `target/<profile>/` only when the library target itself is requested
/// (`cargo build`), not for `cargo run`, which builds just what the binary needs.
/// So on a fresh clone `cargo run --release` leaves no
/// `target/release/libheli_fmu.so`, and after `cargo build`, an edit and
/// `cargo run`, that copy is still the previous build (the rebuilt
/// `deps/libheli_fmu.so` is a new file; the old hard link keeps the old one).
/// The copy in `deps/` is always the latest build of the library, the one this
/// executable was linked with, so it comes first. The file beside the executable
/// is the fallback for an executable run from `deps/` itself, or copied together
/// with the library out of a cargo target directory.
fn shared_library() -> Result<PathBuf, String> {
    let exe = std::env::current_exe().map_err(|e| format!("cannot locate this executable: {e}"))?;
    let dir = exe.parent().ok_or("the executable has no parent directory")?;
    let name = format!("{}heli_fmu{}", std::env::consts::DLL_PREFIX, std::env::consts::DLL_SUFFIX);
    let candidates = [dir.join("deps").join(&name), dir.join(&name)];
    candidates.iter().find(|path| path.is_file()).cloned().ok_or_else(|| {
        format!(
            "the FMU's shared library {name} is neither at {} nor at {}: build it with \
             `cargo build --release` (`cargo run --release` builds it too)",
            candidates[0].display(),
            candidates[1].display()
        )
    })
}

/// The library of this build, for the platform it was built for.
fn host_binary() -> Result<Libraries, String> {
    Platform::host().ok_or_else(|| {
        format!(
            "this build is for {}-{}, which has no FMI 2.0 platform folder (linux64, win64, darwin64)",
            std::env::consts::OS,
            std::env::consts::ARCH
        )
    })?;
    Ok(Libraries::host(&shared_library()?))
}

/// The libraries of a release, `DIR/<platform>/<cargo's file name>`: linux64,
/// win64 and darwin64 (universal) must exist; the thin macOS slices in
/// `DIR/x86_64-darwin/` and `DIR/aarch64-darwin/` fill FMI 3.0's two macOS
/// folders where they were built.
fn platform_binaries(dir: &Path) -> Result<Libraries, String> {
    let libraries = Libraries::from_folder(dir, heli_fmu::package::LIBRARY);
    let missing: Vec<String> = [
        (Platform::Linux64, &libraries.linux64),
        (Platform::Win64, &libraries.win64),
        (Platform::Darwin64, &libraries.darwin_universal),
    ]
    .into_iter()
    .filter(|(_, found)| found.is_none())
    .map(|(p, _)| dir.join(p.folder()).join(heli_fmu::package::cargo_library_name(p)).display().to_string())
    .collect();
    if !missing.is_empty() {
        return Err(format!(
            "--platforms {}: missing {} (scripts/release.sh builds them)",
            dir.display(),
            missing.join(", ")
        ));
    }
    Ok(libraries)
}

/// `package [--platforms DIR]`: the host library, or the three of a release in `DIR`.
fn package_command(platforms: Option<&Path>) -> Result<(), String> {
    let libraries = match platforms {
        None => host_binary()?,
        Some(dir) => platform_binaries(dir)?,
    };
    let fmus = package(&libraries)?;
    fmus.iter().for_each(|fmu| println!("wrote {}", fmu.display()));
    Ok(())
}

/// Every FMU with the host library (the main job's and a campaign's FMUs).
fn package_host() -> Result<Vec<PathBuf>, String> {
    package(&host_binary()?)
}

/// Writes `target/fmu/<modelIdentifier>.fmu` (FMI 2.0) and
/// `target/fmu/fmi3/<modelIdentifier>.fmu` (FMI 3.0) for every FMU (the FMI
/// 3.0 edition only for `HelicopterControllerSE`), with `libraries` (the same library serves both editions), and the system
/// `target/fmu/HelicopterSystem.ssp`, and returns their paths, the FMI 2.0
/// `Helicopter.fmu` first.
fn package(libraries: &Libraries) -> Result<Vec<PathBuf>, String> {
    let folder = target_dir()?.join("fmu");
    let mut written = Edition::ALL
        .iter()
        .flat_map(|&edition| heli_fmu::models::EVERY.iter().map(move |model| (edition, model.description())))
        // HelicopterControllerSE exists in FMI 3.0 only.
        .filter(|(edition, description)| *edition == Edition::Fmi3 || description.has_fmi2())
        .map(|(edition, description)| {
            let fmu = edition.fmu_path(&folder, description.model_identifier());
            heli_fmu::package::write_edition_fmu_with(description, edition, libraries, &fmu)
                .map_err(|e| e.to_string())?;
            Ok(fmu)
        })
        .collect::<Result<Vec<_>, String>>()?;
    let ssp = folder.join(heli_fmu::system::SSP_FILE);
    heli_fmu::ssp::write_ssp(&heli_fmu::system::system(&folder), &ssp).map_err(|e| e.to_string())?;
    written.push(ssp);
    Ok(written)
}

pub(crate) fn run_main_job() -> Result<(), String> {
    println!("[1/3] packaging the FMUs");
    let fmus = package_host()?;
    for fmu in &fmus {
        println!("      {}", fmu.display());
    }
    let fmu_dir = fmus[0].parent().ok_or("the FMU has no folder")?;
    println!("[2/3] running the paper's scenarios through the FMU's C API, then the co-simulated system");
    let out_dir = target_dir()?.join("paper");
    main_job::run(fmu_dir, Path::new(&out_dir))?;
    campaign_report(fmu_dir, &out_dir)
}

/// The main job's uncertainty campaign (issue 18): `campaigns/bryson_20pct.toml`
/// (1,000 runs, ±20 % on every derivative, Bryson digital design at 100 Hz)
/// into `target/paper/campaign/`, and its summary appended to `REPORT.md`.
fn campaign_report(fmu_dir: &Path, out_dir: &Path) -> Result<(), String> {
    const SPEC: &str = include_str!("../campaigns/bryson_20pct.toml");
    let spec = campaign::spec::Spec::parse(SPEC)?;
    let jobs = std::thread::available_parallelism().map_or(1, |n| n.get());
    println!("[3/3] the uncertainty campaign: campaigns/bryson_20pct.toml, {} runs on {jobs} threads", spec.runs);
    let dir = out_dir.join("campaign");
    // Always run anew: the report's time is the campaign's.
    let outputs = campaign::run(&spec, SPEC, fmu_dir, &dir, &campaign::Executor::Local { jobs }, true)?;
    println!("      {} runs in {:.2} s -> {}", outputs.runs, outputs.seconds, dir.display());
    let section = campaign::summary::report_section(&outputs.summary, outputs.seconds, jobs);
    let report = out_dir.join("REPORT.md");
    let mut text = std::fs::read_to_string(&report).map_err(|e| format!("{}: {e}", report.display()))?;
    text.push_str(&section);
    std::fs::write(&report, text).map_err(|e| format!("{}: {e}", report.display()))
}

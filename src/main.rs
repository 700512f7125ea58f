//! `heli-fmu`: the project's command line.
//!
//! - no arguments: the main job — package the FMUs, then run the paper's
//!   scenarios through the packaged FMUs' C API into `target/paper/`;
//! - `package [--platforms DIR]`: write every FMU into `target/fmu/`, with the
//!   library of this build for the host platform, or with the three libraries
//!   `DIR/linux64/libheli_fmu.so`, `DIR/win64/heli_fmu.dll` and
//!   `DIR/darwin64/libheli_fmu.dylib` (what `scripts/release.sh` builds);
//! - `analyze [--flight axial|forward] [--variant paper|physical] [--json]`:
//!   eigenvalues, controllability, LQR gain;
//! - `run-fmus`, `state-save`, `state-resume`, `bench-dostep`: the
//!   cross-platform checks ([`cli_platform`]).

#[path = "cli_analyze.rs"]
mod cli_analyze;
#[path = "cli_platform.rs"]
mod cli_platform;
mod main_job;

use std::path::{Path, PathBuf};

use heli_fmu::package::Platform;

const USAGE: &str = "usage: heli-fmu [package [--platforms DIR] | analyze [--flight axial|forward] [--variant paper|physical] [--json]]";

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        None => run_main_job(),
        Some("package") => package_command(&args[1..]),
        Some("analyze") => cli_analyze::run(&args[1..]),
        Some("-h" | "--help" | "help") => {
            println!("{USAGE}");
            Ok(())
        }
        Some(other) => cli_platform::run(other, &args[1..])
            .unwrap_or_else(|| Err(format!("unknown command \"{other}\"\n{USAGE} | {}", cli_platform::USAGE))),
    };
    if let Err(message) = result {
        eprintln!("error: {message}");
        std::process::exit(1);
    }
}

/// `target/`, found from this executable (`target/<profile>/heli-fmu`).
fn target_dir() -> Result<PathBuf, String> {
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

/// `package [--platforms DIR]`.
fn package_command(args: &[String]) -> Result<(), String> {
    let binaries = match args {
        [] => host_binary()?,
        [flag, dir] if flag == "--platforms" => platform_binaries(Path::new(dir))?,
        _ => return Err(format!("unexpected arguments {args:?}\n{USAGE}")),
    };
    let fmus = package(&binaries)?;
    fmus.iter().for_each(|fmu| println!("wrote {}", fmu.display()));
    Ok(())
}

/// The library of this build, for the platform it was built for.
fn host_binary() -> Result<Vec<(Platform, PathBuf)>, String> {
    let platform = Platform::host().ok_or_else(|| {
        format!(
            "this build is for {}-{}, which has no FMI 2.0 platform folder (linux64, win64, darwin64)",
            std::env::consts::OS,
            std::env::consts::ARCH
        )
    })?;
    Ok(vec![(platform, shared_library()?)])
}

/// The three libraries of a release, `DIR/<platform>/<cargo's file name>`; all must exist.
fn platform_binaries(dir: &Path) -> Result<Vec<(Platform, PathBuf)>, String> {
    let binaries: Vec<_> =
        Platform::ALL.iter().map(|&p| (p, dir.join(p.folder()).join(p.cargo_library_name()))).collect();
    let missing: Vec<String> =
        binaries.iter().filter(|(_, path)| !path.is_file()).map(|(_, path)| path.display().to_string()).collect();
    if !missing.is_empty() {
        return Err(format!(
            "--platforms {}: missing {} (scripts/release.sh builds them)",
            dir.display(),
            missing.join(", ")
        ));
    }
    Ok(binaries)
}

/// Writes `target/fmu/<modelIdentifier>.fmu` for every FMU, with `binaries`
/// (platform, library), and the system `target/fmu/HelicopterSystem.ssp`, and
/// returns their paths, `Helicopter.fmu` first.
fn package(binaries: &[(Platform, PathBuf)]) -> Result<Vec<PathBuf>, String> {
    let binaries: Vec<(Platform, &Path)> = binaries.iter().map(|(p, path)| (*p, path.as_path())).collect();
    let folder = target_dir()?.join("fmu");
    let mut written = heli_fmu::models::ALL
        .iter()
        .map(|model| {
            let description = model.description();
            let fmu = folder.join(format!("{}.fmu", description.model_identifier()));
            heli_fmu::package::write_fmu_for(description, &binaries, &fmu).map_err(|e| e.to_string())?;
            Ok(fmu)
        })
        .collect::<Result<Vec<_>, String>>()?;
    let ssp = folder.join(heli_fmu::system::SSP_FILE);
    heli_fmu::ssp::write_ssp(&heli_fmu::system::system(&folder), &ssp).map_err(|e| e.to_string())?;
    written.push(ssp);
    Ok(written)
}

fn run_main_job() -> Result<(), String> {
    println!("[1/2] packaging the FMUs");
    let fmus = package(&host_binary()?)?;
    for fmu in &fmus {
        println!("      {}", fmu.display());
    }
    let fmu_dir = fmus[0].parent().ok_or("the FMU has no folder")?;
    println!("[2/2] running the paper's scenarios through the FMU's C API, then the co-simulated system");
    let out_dir = target_dir()?.join("paper");
    main_job::run(fmu_dir, Path::new(&out_dir))
}

//! # fmukit-build: `.fmu` archives of fmukit models, for every platform
//!
//! The build side of [`fmukit`]: the FMU's documentation page
//! ([`documentation`]), the `.fmu` archive with its platform folders and
//! resources ([`archive`], [`platform`]), the cross-builds of a model crate's
//! `cdylib` for Linux (glibc ≥ 2.17, by Zig), Windows (mingw-w64) and macOS
//! (universal and thin slices, by Zig) from one Linux host ([`cross`]), and
//! the `cargo fmukit` command that does all of it ([`cli`]):
//!
//! ```sh
//! cargo install fmukit-build            # provides `cargo fmukit`
//! cargo fmukit bundle                    # the host's FMUs in target/fmu/ (FMI 2.0) and target/fmu/fmi3/
//! cargo fmukit bundle --platforms all    # with linux64, win64 and darwin64 binaries
//! ```
//!
//! The model crate's `[lib]` must be `crate-type = ["cdylib", "rlib"]`: the
//! command links it into a small bundler program to read its descriptions.
//! What each platform needs installed (rustup targets, Zig and
//! `cargo-zigbuild`, mingw-w64) is in [`cross`]; a missing tool is named with
//! the command that installs it.
//!
//! The `modelDescription.xml` of each edition and its identity are
//! [`fmukit`]'s (the runtime checks the identity an importer passes against
//! it, so both come from the same code); this crate packs them.

pub mod archive;
pub mod cli;
pub mod cross;
pub mod documentation;
pub mod macho;
pub mod platform;

use std::path::{Path, PathBuf};

pub use archive::{fmu_path, write_fmu, PackageError};
use fmukit::{Edition, Registry};
pub use platform::{Libraries, Platform};

/// Writes every FMU of `registry` in every edition it exists in into `out`
/// (`<out>/<id>.fmu` for FMI 2.0, `<out>/fmi3/<id>.fmu` for FMI 3.0), each
/// with `libraries`; the paths written, in registry order.
pub fn package(registry: &Registry, libraries: &Libraries, out: &Path) -> Result<Vec<PathBuf>, PackageError> {
    registry.check().map_err(PackageError::Description)?;
    let mut written = Vec::new();
    for fmu in registry.fmus() {
        let description = fmu.description().map_err(PackageError::Description)?;
        for edition in [Edition::Fmi2, Edition::Fmi3] {
            let exists = match edition {
                Edition::Fmi2 => description.fmi2_xml().is_some(),
                Edition::Fmi3 => description.fmi3_xml().is_some(),
            };
            if !exists {
                continue;
            }
            let path = fmu_path(edition, out, description.model_identifier());
            write_fmu(description, edition, libraries, &path)?;
            written.push(path);
        }
    }
    Ok(written)
}

/// The body of the bundler program `cargo fmukit bundle` generates for a
/// model crate (`fn main() { std::process::exit(fmukit_build::bundler_main(&model::FMUKIT)) }`):
/// `--out DIR` and the libraries (`--linux64 PATH`, `--win64 PATH`,
/// `--darwin64 PATH`, `--x86_64-darwin PATH`, `--aarch64-darwin PATH`).
pub fn bundler_main(export: &fmukit::Export) -> i32 {
    let mut args = std::env::args().skip(1);
    let mut libraries = Libraries::default();
    let mut out = PathBuf::from("target/fmu");
    while let Some(flag) = args.next() {
        let Some(value) = args.next() else {
            eprintln!("fmukit bundler: {flag} needs a value");
            return 2;
        };
        let path = Some(PathBuf::from(&value));
        match flag.as_str() {
            "--out" => out = PathBuf::from(value),
            "--linux64" => libraries.linux64 = path,
            "--win64" => libraries.win64 = path,
            "--darwin64" => libraries.darwin_universal = path,
            "--x86_64-darwin" => libraries.darwin_x86_64 = path,
            "--aarch64-darwin" => libraries.darwin_aarch64 = path,
            other => {
                eprintln!("fmukit bundler: unknown argument {other}");
                return 2;
            }
        }
    }
    match package(export.registry, &libraries, &out) {
        Ok(written) => {
            for path in written {
                println!("{}", path.display());
            }
            0
        }
        Err(e) => {
            eprintln!("fmukit bundler: {e}");
            1
        }
    }
}

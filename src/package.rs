//! The `.fmu` archives of this library, written by fmukit-build: a zip of
//! `modelDescription.xml`, one shared library per platform folder under
//! `binaries/`, and `documentation/index.html`, in either edition of FMI
//! ([`Edition`]): FMI 2.0 (`target/fmu/<id>.fmu`, folders linux64, win64,
//! darwin64) or FMI 3.0 (`target/fmu/fmi3/<id>.fmu`, folders x86_64-linux,
//! x86_64-windows, x86_64-darwin, aarch64-darwin). Both editions pack the
//! same shared library: it exports the fmi2* and the fmi3* functions (FMI
//! 3.0's macOS folders each the thin slice of the universal dylib, cut by
//! `fmukit_build::macho`).

use std::path::{Path, PathBuf};

use crate::description::Description;

pub use fmukit_build::{Libraries, PackageError, Platform};

/// The name of this crate's library target (`lib<name>.so`, `<name>.dll`, …).
pub const LIBRARY: &str = "heli_fmu";

/// The file cargo gives this crate's `cdylib` on `platform`.
pub fn cargo_library_name(platform: Platform) -> String {
    platform.cargo_library_name(LIBRARY)
}

/// The edition of the FMI standard an `.fmu` follows: which description it
/// carries and how its platform folders are named.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Edition {
    Fmi2,
    Fmi3,
}

impl Edition {
    /// Every edition a package run writes, FMI 2.0 first.
    pub const ALL: [Edition; 2] = [Edition::Fmi2, Edition::Fmi3];

    /// `"FMI 2.0"`, `"FMI 3.0"`: as the documentation names the edition.
    pub fn label(self) -> &'static str {
        fmukit_build::documentation::label(self.fmukit())
    }

    /// fmukit's name of this edition.
    pub fn fmukit(self) -> fmukit::Edition {
        match self {
            Edition::Fmi2 => fmukit::Edition::Fmi2,
            Edition::Fmi3 => fmukit::Edition::Fmi3,
        }
    }

    /// The `modelDescription.xml` of `description` in this edition.
    pub fn model_description(self, description: &Description) -> &'static str {
        match self {
            Edition::Fmi2 => description.xml,
            Edition::Fmi3 => description.fmi3.xml,
        }
    }

    /// Where the `.fmu` of `model_identifier` goes in the package folder `folder`.
    pub fn fmu_path(self, folder: &Path, model_identifier: &str) -> PathBuf {
        fmukit_build::fmu_path(self.fmukit(), folder, model_identifier)
    }

    /// The folders under `binaries/` that receive the library of `platform`
    /// (FMI 3.0 §2.5.1.4 names macOS twice: x86_64 and aarch64).
    pub fn platform_folders(self, platform: Platform) -> &'static [&'static str] {
        match (self, platform) {
            (Edition::Fmi2, Platform::Linux64) => &["linux64"],
            (Edition::Fmi2, Platform::Win64) => &["win64"],
            (Edition::Fmi2, Platform::Darwin64) => &["darwin64"],
            (Edition::Fmi3, Platform::Linux64) => &["x86_64-linux"],
            (Edition::Fmi3, Platform::Win64) => &["x86_64-windows"],
            (Edition::Fmi3, Platform::Darwin64) => &["x86_64-darwin", "aarch64-darwin"],
        }
    }
}

/// Where the shared library of `platform` sits inside the FMI 2.0 archive of
/// the FMU `model_identifier` (FMI 2.0 §2.3).
pub fn binary_entry_name_for(platform: Platform, model_identifier: &str) -> String {
    format!("binaries/{}/{model_identifier}.{}", platform.folder(), platform.suffix())
}

/// The linux64 entry ([`binary_entry_name_for`] with [`Platform::Linux64`]).
pub fn binary_entry_name(model_identifier: &str) -> String {
    binary_entry_name_for(Platform::Linux64, model_identifier)
}

pub use fmukit_build::archive::{DOCUMENTATION_ENTRY, MODEL_DESCRIPTION_ENTRY};

/// The libraries of `binaries` (one per platform; a darwin64 one is the universal dylib).
pub fn libraries(binaries: &[(Platform, &Path)]) -> Libraries {
    let mut libraries = Libraries::default();
    for &(platform, path) in binaries {
        let path = Some(path.to_path_buf());
        match platform {
            Platform::Linux64 => libraries.linux64 = path,
            Platform::Win64 => libraries.win64 = path,
            Platform::Darwin64 => libraries.darwin_universal = path,
        }
    }
    libraries
}

/// Writes the FMI 2.0 `.fmu` of `description` at `out` around `shared_library`
/// (the built `libheli_fmu.so`, stored as `binaries/linux64/<modelIdentifier>.so`).
/// Written beside `out` and renamed into place: a failure never leaves a
/// truncated `.fmu` where an importer would find it.
pub fn write_fmu(description: &Description, shared_library: &Path, out: &Path) -> Result<(), PackageError> {
    write_fmu_for(description, &[(Platform::Linux64, shared_library)], out)
}

/// Writes the FMI 2.0 `.fmu` of `description` at `out` with one shared library per platform.
pub fn write_fmu_for(
    description: &Description,
    binaries: &[(Platform, &Path)],
    out: &Path,
) -> Result<(), PackageError> {
    write_edition_fmu(description, Edition::Fmi2, binaries, out)
}

/// Writes the `edition` `.fmu` of `description` at `out`.
pub fn write_edition_fmu(
    description: &Description,
    edition: Edition,
    binaries: &[(Platform, &Path)],
    out: &Path,
) -> Result<(), PackageError> {
    write_edition_fmu_with(description, edition, &libraries(binaries), out)
}

/// Writes the `edition` `.fmu` of `description` at `out` with `libraries`
/// (the thin macOS slices included, where built).
pub fn write_edition_fmu_with(
    description: &Description,
    edition: Edition,
    libraries: &Libraries,
    out: &Path,
) -> Result<(), PackageError> {
    fmukit_build::write_fmu(description.inner, edition.fmukit(), libraries, out)
}

/// The documentation page of `description` in `edition`.
pub fn documentation_html(description: &Description, edition: Edition) -> String {
    fmukit_build::documentation::index_html(description.inner, edition.fmukit())
}

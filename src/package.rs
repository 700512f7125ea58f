//! The `.fmu` archive: a zip of `modelDescription.xml`, one shared library per
//! platform under `binaries/<platform>/`, and `documentation/index.html`, in
//! either edition of FMI ([`Edition`]): FMI 2.0 (`target/fmu/<id>.fmu`, folders
//! linux64, win64, darwin64) or FMI 3.0 (`target/fmu/fmi3/<id>.fmu`, folders
//! x86_64-linux, x86_64-windows, x86_64-darwin, aarch64-darwin). Both editions
//! pack the same shared library: it exports the fmi2* and the fmi3* functions
//! (FMI 3.0's macOS folders each the thin slice of the universal dylib).

use std::fmt;
use std::fs::{self, File};
use std::io::{self, Write};
use std::path::{Path, PathBuf};

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use crate::description::Description;

// Lives in src/ beside this file (not src/package/): the HTML generator is its
// own concern, used only here.
#[path = "documentation.rs"]
mod documentation;

pub use documentation::index_html as documentation_html;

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
        match self {
            Edition::Fmi2 => "FMI 2.0",
            Edition::Fmi3 => "FMI 3.0",
        }
    }

    /// The `modelDescription.xml` of `description` in this edition.
    pub fn model_description(self, description: &Description) -> &'static str {
        match self {
            Edition::Fmi2 => description.xml,
            Edition::Fmi3 => description.fmi3.xml,
        }
    }

    /// Where the `.fmu` of `model_identifier` goes in the package folder
    /// `folder`: `<folder>/<id>.fmu` (FMI 2.0, the names importers already
    /// use) or `<folder>/fmi3/<id>.fmu`.
    pub fn fmu_path(self, folder: &Path, model_identifier: &str) -> PathBuf {
        match self {
            Edition::Fmi2 => folder.join(format!("{model_identifier}.fmu")),
            Edition::Fmi3 => folder.join("fmi3").join(format!("{model_identifier}.fmu")),
        }
    }

    /// The folders under `binaries/` that may receive the library of `platform`.
    /// FMI 3.0 (§2.5.1.4) names a platform by architecture and OS, so macOS has
    /// two: the release's darwin library is one universal (x86_64 + arm64)
    /// dylib, and each folder receives the thin slice of its architecture
    /// ([`darwin_slices`]); FMI 2.0's `darwin64` keeps the universal file. A
    /// library built on and for one Mac ([`Platform::host`]) holds one
    /// architecture only and fills only that architecture's folder.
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

/// A platform a release builds a library for: named by its FMI 2.0 folder
/// (section 2.3), with the file suffix of its shared libraries. FMI 3.0's
/// folders for it: [`Edition::platform_folders`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Platform {
    Linux64,
    Win64,
    Darwin64,
}

impl Platform {
    /// Every platform a release FMU carries, in archive order.
    pub const ALL: [Platform; 3] = [Platform::Linux64, Platform::Win64, Platform::Darwin64];

    /// The FMI 2.0 folder name under `binaries/` (also the folder of
    /// `package --platforms DIR`).
    pub fn folder(self) -> &'static str {
        match self {
            Platform::Linux64 => "linux64",
            Platform::Win64 => "win64",
            Platform::Darwin64 => "darwin64",
        }
    }

    /// The platform this program was compiled for (None on any other).
    pub fn host() -> Option<Platform> {
        match (std::env::consts::OS, std::env::consts::ARCH) {
            ("linux", "x86_64") => Some(Platform::Linux64),
            ("windows", "x86_64") => Some(Platform::Win64),
            ("macos", "x86_64" | "aarch64") => Some(Platform::Darwin64),
            _ => None,
        }
    }

    /// The file name cargo gives this crate's `cdylib` on this platform.
    pub fn cargo_library_name(self) -> &'static str {
        match self {
            Platform::Linux64 => "libheli_fmu.so",
            Platform::Win64 => "heli_fmu.dll",
            Platform::Darwin64 => "libheli_fmu.dylib",
        }
    }

    fn suffix(self) -> &'static str {
        match self {
            Platform::Linux64 => "so",
            Platform::Win64 => "dll",
            Platform::Darwin64 => "dylib",
        }
    }
}

/// Where the shared library of `platform` sits inside the archive of the FMU
/// `model_identifier` (FMI 2.0, section 2.3).
pub fn binary_entry_name_for(platform: Platform, model_identifier: &str) -> String {
    format!("binaries/{}/{model_identifier}.{}", platform.folder(), platform.suffix())
}

/// Every entry the shared library of `platform` is stored under in the
/// `edition` archive of `model_identifier`: `binaries/<folder>/<id>.<suffix>`.
pub fn binary_entry_names(edition: Edition, platform: Platform, model_identifier: &str) -> Vec<String> {
    let suffix = platform.suffix();
    edition
        .platform_folders(platform)
        .iter()
        .map(|folder| format!("binaries/{folder}/{model_identifier}.{suffix}"))
        .collect()
}

/// Mach-O: a universal ("fat") file's header (big-endian), a 64-bit thin
/// file's (little-endian on x86_64 and arm64), and the CPU types of the two
/// macOS architectures (`<mach/machine.h>`).
const FAT_MAGIC: u32 = 0xCAFE_BABE;
const MH_MAGIC_64: u32 = 0xFEED_FACF;
const CPU_TYPE_X86_64: u32 = 0x0100_0007;
const CPU_TYPE_ARM64: u32 = 0x0100_000C;

/// The FMI 3.0 folder (§2.5.1.4) of a Mach-O CPU type.
fn darwin_folder(cpu_type: u32) -> Option<&'static str> {
    match cpu_type {
        CPU_TYPE_X86_64 => Some("x86_64-darwin"),
        CPU_TYPE_ARM64 => Some("aarch64-darwin"),
        _ => None,
    }
}

fn be32(bytes: &[u8], at: usize) -> Option<u32> {
    Some(u32::from_be_bytes(bytes.get(at..at + 4)?.try_into().ok()?))
}

fn le32(bytes: &[u8], at: usize) -> Option<u32> {
    Some(u32::from_le_bytes(bytes.get(at..at + 4)?.try_into().ok()?))
}

/// The CPU type of a thin 64-bit Mach-O file.
fn thin_cpu_type(bytes: &[u8]) -> Option<u32> {
    (le32(bytes, 0)? == MH_MAGIC_64).then(|| le32(bytes, 4)).flatten()
}

/// The thin Mach-O libraries in a macOS library, with the FMI 3.0 folder of
/// each: every x86_64 and arm64 slice of a universal file (as `lipo -thin`
/// cuts them: the bytes at the slice's offset and size), or a thin file
/// itself. Refused: anything else, a slice outside the file or one whose own
/// header names another CPU type.
pub fn darwin_slices(bytes: &[u8]) -> Result<Vec<(&'static str, &[u8])>, String> {
    if let Some(cpu) = thin_cpu_type(bytes) {
        let folder =
            darwin_folder(cpu).ok_or_else(|| format!("a thin Mach-O of CPU type {cpu:#x}, not x86_64 or arm64"))?;
        return Ok(vec![(folder, bytes)]);
    }
    if be32(bytes, 0) != Some(FAT_MAGIC) {
        return Err("not a Mach-O library (neither universal nor 64-bit thin)".into());
    }
    let count = be32(bytes, 4).ok_or("a universal Mach-O header cut short")? as usize;
    let mut slices = Vec::new();
    for k in 0..count {
        let at = 8 + 20 * k;
        let field = |n: usize| be32(bytes, at + 4 * n).ok_or_else(|| format!("fat_arch {k} cut short"));
        let (cpu, offset, size) = (field(0)?, field(2)? as usize, field(3)? as usize);
        let Some(folder) = darwin_folder(cpu) else { continue };
        let slice = offset
            .checked_add(size)
            .and_then(|end| bytes.get(offset..end))
            .ok_or_else(|| format!("the slice of CPU type {cpu:#x} lies outside the file"))?;
        if thin_cpu_type(slice) != Some(cpu) {
            return Err(format!("the slice of CPU type {cpu:#x} is not a 64-bit Mach-O of that CPU type"));
        }
        slices.push((folder, slice));
    }
    if slices.is_empty() {
        return Err("a universal Mach-O without an x86_64 or arm64 slice".into());
    }
    Ok(slices)
}

/// The entries and contents the library of `platform` (its bytes) gives the
/// `edition` archive of `model_identifier`: the same bytes in every folder,
/// except FMI 3.0's macOS folders, each of which gets its thin slice.
fn library_entries(
    edition: Edition,
    platform: Platform,
    model_identifier: &str,
    bytes: Vec<u8>,
) -> Result<Vec<(String, Vec<u8>)>, String> {
    if (edition, platform) == (Edition::Fmi3, Platform::Darwin64) {
        let suffix = platform.suffix();
        return Ok(darwin_slices(&bytes)?
            .into_iter()
            .map(|(folder, slice)| (format!("binaries/{folder}/{model_identifier}.{suffix}"), slice.to_vec()))
            .collect());
    }
    Ok(binary_entry_names(edition, platform, model_identifier)
        .into_iter()
        .map(|entry| (entry, bytes.clone()))
        .collect())
}

/// The linux64 entry ([`binary_entry_name_for`] with [`Platform::Linux64`]).
pub fn binary_entry_name(model_identifier: &str) -> String {
    binary_entry_name_for(Platform::Linux64, model_identifier)
}

pub const MODEL_DESCRIPTION_ENTRY: &str = "modelDescription.xml";
pub const DOCUMENTATION_ENTRY: &str = "documentation/index.html";

/// Why an `.fmu` could not be written.
#[derive(Debug)]
pub enum PackageError {
    /// Reading the shared library or writing the archive failed.
    Io { path: PathBuf, source: io::Error },
    /// The zip encoder failed.
    Zip { path: PathBuf, source: zip::result::ZipError },
    /// A library is not what its platform needs (a macOS library that is no Mach-O).
    Library { path: PathBuf, message: String },
}

impl fmt::Display for PackageError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PackageError::Io { path, source } => write!(f, "{}: {source}", path.display()),
            PackageError::Zip { path, source } => write!(f, "{}: zip: {source}", path.display()),
            PackageError::Library { path, message } => write!(f, "{}: {message}", path.display()),
        }
    }
}

impl std::error::Error for PackageError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            PackageError::Io { source, .. } => Some(source),
            PackageError::Zip { source, .. } => Some(source),
            PackageError::Library { .. } => None,
        }
    }
}

/// Writes the `.fmu` of `description` at `out` around `shared_library` (the
/// built `libheli_fmu.so`, which serves every FMU of this crate, stored as
/// `binaries/linux64/<modelIdentifier>.so`).
///
/// The archive is written beside `out` and renamed into place, so a failure
/// never leaves a truncated `.fmu` where an importer would find it.
pub fn write_fmu(description: &Description, shared_library: &Path, out: &Path) -> Result<(), PackageError> {
    write_fmu_for(description, &[(Platform::Linux64, shared_library)], out)
}

/// Writes the `.fmu` of `description` at `out` with one shared library per
/// platform: `binaries` lists `(platform, built library)`, each stored as
/// `binaries/<platform>/<modelIdentifier>.<suffix>`. Same atomic write as
/// [`write_fmu`]. FMI 2.0: [`write_edition_fmu`] with [`Edition::Fmi2`].
pub fn write_fmu_for(
    description: &Description,
    binaries: &[(Platform, &Path)],
    out: &Path,
) -> Result<(), PackageError> {
    write_edition_fmu(description, Edition::Fmi2, binaries, out)
}

/// Writes the `edition` `.fmu` of `description` at `out`: that edition's
/// description, documentation and platform folders
/// ([`binary_entry_names`]). Same atomic write as [`write_fmu`].
pub fn write_edition_fmu(
    description: &Description,
    edition: Edition,
    binaries: &[(Platform, &Path)],
    out: &Path,
) -> Result<(), PackageError> {
    let io_error = |path: &Path| {
        let path = path.to_path_buf();
        move |source| PackageError::Io { path, source }
    };
    let libraries = binaries
        .iter()
        .map(|&(platform, path)| {
            let bytes = fs::read(path).map_err(io_error(path))?;
            library_entries(edition, platform, description.model_identifier(), bytes)
                .map_err(|message| PackageError::Library { path: path.to_path_buf(), message })
        })
        .collect::<Result<Vec<_>, _>>()?
        .concat();
    if let Some(folder) = out.parent().filter(|p| !p.as_os_str().is_empty()) {
        fs::create_dir_all(folder).map_err(io_error(folder))?;
    }

    let mut partial_name = out.file_name().unwrap_or_default().to_os_string();
    partial_name.push(".partial");
    let partial = out.with_file_name(partial_name);
    let result = write_archive(description, edition, &partial, &libraries)
        .and_then(|()| fs::rename(&partial, out).map_err(io_error(out)));
    if result.is_err() {
        // Best effort: the original error is the one worth reporting.
        let _ = fs::remove_file(&partial);
    }
    result
}

fn write_archive(
    description: &Description,
    edition: Edition,
    path: &Path,
    libraries: &[(String, Vec<u8>)],
) -> Result<(), PackageError> {
    let io_error = |source| PackageError::Io { path: path.to_path_buf(), source };
    let zip_error = |source| PackageError::Zip { path: path.to_path_buf(), source };

    // A fixed timestamp: the same inputs give the same archive, byte for byte.
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default());
    let mut zip = ZipWriter::new(File::create(path).map_err(io_error)?);
    let documentation = documentation::index_html(description, edition);
    let mut entries: Vec<(&str, &[u8])> =
        vec![(MODEL_DESCRIPTION_ENTRY, edition.model_description(description).as_bytes())];
    entries.extend(libraries.iter().map(|(entry, bytes)| (entry.as_str(), bytes.as_slice())));
    entries.push((DOCUMENTATION_ENTRY, documentation.as_bytes()));
    for (name, contents) in entries {
        zip.start_file(name, options).map_err(zip_error)?;
        zip.write_all(contents).map_err(io_error)?;
    }
    let file = zip.finish().map_err(zip_error)?;
    file.sync_all().map_err(io_error)
}

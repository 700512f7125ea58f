//! The `.fmu` archive (FMI 2.0 §2.3, FMI 3.0 §2.5): a zip of
//! `modelDescription.xml`, one shared library per platform folder under
//! `binaries/`, `documentation/index.html` and the model's `resources/`.
//! Written beside its destination and renamed into place, so a failure never
//! leaves a truncated `.fmu` where an importer would find it; with a fixed
//! timestamp, so the same inputs give the same archive, byte for byte.

use std::fs::{self, File};
use std::io::Write;
use std::path::{Path, PathBuf};

use fmukit::{DescriptionInfo, Edition};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use crate::platform::Libraries;

pub const MODEL_DESCRIPTION_ENTRY: &str = "modelDescription.xml";
pub const DOCUMENTATION_ENTRY: &str = "documentation/index.html";

/// Why an `.fmu` could not be written.
#[derive(Debug)]
pub enum PackageError {
    /// Reading a library or writing the archive failed.
    Io { path: PathBuf, source: std::io::Error },
    /// The zip encoder failed.
    Zip { path: PathBuf, source: zip::result::ZipError },
    /// The FMU does not exist in this edition, or its description fails its checks.
    Description(String),
    /// A library is not what its platform needs (a macOS library that is no Mach-O).
    Library { path: PathBuf, message: String },
}

impl std::fmt::Display for PackageError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PackageError::Io { path, source } => write!(f, "{}: {source}", path.display()),
            PackageError::Library { path, message } => write!(f, "{}: {message}", path.display()),
            PackageError::Zip { path, source } => write!(f, "{}: zip: {source}", path.display()),
            PackageError::Description(message) => f.write_str(message),
        }
    }
}

impl std::error::Error for PackageError {}

/// Where the `.fmu` of `model_identifier` goes in the folder `folder`:
/// `<folder>/<id>.fmu` (FMI 2.0) or `<folder>/fmi3/<id>.fmu`.
pub fn fmu_path(edition: Edition, folder: &Path, model_identifier: &str) -> PathBuf {
    match edition {
        Edition::Fmi2 => folder.join(format!("{model_identifier}.fmu")),
        Edition::Fmi3 => folder.join("fmi3").join(format!("{model_identifier}.fmu")),
    }
}

/// Writes the `edition` `.fmu` of `description` at `out` with `libraries`.
pub fn write_fmu(
    description: &dyn DescriptionInfo,
    edition: Edition,
    libraries: &Libraries,
    out: &Path,
) -> Result<(), PackageError> {
    let io_error = |path: &Path| {
        let path = path.to_path_buf();
        move |source| PackageError::Io { path, source }
    };
    let xml = match edition {
        Edition::Fmi2 => description.fmi2_xml(),
        Edition::Fmi3 => description.fmi3_xml(),
    }
    .ok_or_else(|| {
        PackageError::Description(format!(
            "{} has no {} edition",
            description.model_identifier(),
            crate::documentation::label(edition)
        ))
    })?;
    let mut entries: Vec<(String, Vec<u8>)> = vec![(MODEL_DESCRIPTION_ENTRY.to_string(), xml.as_bytes().to_vec())];
    for (entry, path) in libraries.entries(edition, description.model_identifier()) {
        let bytes = fs::read(&path).map_err(io_error(&path))?;
        // FMI 3.0's macOS folders each get the thin slice of their
        // architecture (a universal dylib is cut; a thin one fills its own
        // folder only); FMI 2.0's darwin64 keeps the file as it is.
        let darwin3 =
            ["x86_64-darwin", "aarch64-darwin"].into_iter().find(|f| entry.starts_with(&format!("binaries/{f}/")));
        match darwin3.filter(|_| edition == Edition::Fmi3) {
            Some(folder) => {
                let library = |message| PackageError::Library { path: path.clone(), message };
                if let Some(slice) = crate::macho::slice_for(folder, &bytes).map_err(library)? {
                    entries.push((entry, slice));
                }
            }
            None => entries.push((entry, bytes)),
        }
    }
    entries
        .push((DOCUMENTATION_ENTRY.to_string(), crate::documentation::index_html(description, edition).into_bytes()));
    for (name, contents) in description.resources() {
        entries.push((format!("resources/{name}"), contents.to_vec()));
    }
    if let Some(folder) = out.parent().filter(|p| !p.as_os_str().is_empty()) {
        fs::create_dir_all(folder).map_err(io_error(folder))?;
    }
    let mut partial_name = out.file_name().unwrap_or_default().to_os_string();
    partial_name.push(".partial");
    let partial = out.with_file_name(partial_name);
    let result = write_archive(&partial, &entries).and_then(|()| fs::rename(&partial, out).map_err(io_error(out)));
    if result.is_err() {
        // Best effort: the original error is the one worth reporting.
        let _ = fs::remove_file(&partial);
    }
    result
}

fn write_archive(path: &Path, entries: &[(String, Vec<u8>)]) -> Result<(), PackageError> {
    let io_error = |source| PackageError::Io { path: path.to_path_buf(), source };
    let zip_error = |source| PackageError::Zip { path: path.to_path_buf(), source };
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default());
    let mut zip = ZipWriter::new(File::create(path).map_err(io_error)?);
    for (name, contents) in entries {
        zip.start_file(name.as_str(), options).map_err(zip_error)?;
        zip.write_all(contents).map_err(io_error)?;
    }
    let file = zip.finish().map_err(zip_error)?;
    file.sync_all().map_err(io_error)
}

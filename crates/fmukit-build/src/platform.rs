//! Platforms and their folders in an `.fmu`. FMI 2.0 (§2.3) names a folder
//! per OS and word size (`linux64`, `win64`, `darwin64`); FMI 3.0 (§2.5.1.4)
//! per architecture and OS (`x86_64-linux`, `x86_64-windows`,
//! `x86_64-darwin`, `aarch64-darwin`), so macOS has two there: each gets the
//! thin slice of its architecture when it was built, else the universal
//! library (which serves both); FMI 2.0's `darwin64` gets the universal one.

use std::path::{Path, PathBuf};

use fmukit::Edition;

/// A platform a release builds a library for, named by its FMI 2.0 folder.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Platform {
    Linux64,
    Win64,
    Darwin64,
}

impl Platform {
    /// Every platform a release FMU carries, in archive order.
    pub const ALL: [Platform; 3] = [Platform::Linux64, Platform::Win64, Platform::Darwin64];

    /// The FMI 2.0 folder name under `binaries/`.
    pub fn folder(self) -> &'static str {
        match self {
            Platform::Linux64 => "linux64",
            Platform::Win64 => "win64",
            Platform::Darwin64 => "darwin64",
        }
    }

    pub fn from_folder(folder: &str) -> Option<Platform> {
        Platform::ALL.into_iter().find(|p| p.folder() == folder)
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

    /// The file cargo gives the `cdylib` of the library target `lib_name` on this platform.
    pub fn cargo_library_name(self, lib_name: &str) -> String {
        match self {
            Platform::Linux64 => format!("lib{lib_name}.so"),
            Platform::Win64 => format!("{lib_name}.dll"),
            Platform::Darwin64 => format!("lib{lib_name}.dylib"),
        }
    }

    pub fn suffix(self) -> &'static str {
        match self {
            Platform::Linux64 => "so",
            Platform::Win64 => "dll",
            Platform::Darwin64 => "dylib",
        }
    }
}

/// The built libraries one FMU is packed with.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Libraries {
    pub linux64: Option<PathBuf>,
    pub win64: Option<PathBuf>,
    /// The universal (x86_64 + arm64) dylib, or the host's on a Mac.
    pub darwin_universal: Option<PathBuf>,
    /// The thin slices for FMI 3.0's two macOS folders.
    pub darwin_x86_64: Option<PathBuf>,
    pub darwin_aarch64: Option<PathBuf>,
}

impl Libraries {
    /// The host's library alone.
    pub fn host(path: &Path) -> Libraries {
        let path = Some(path.to_path_buf());
        match Platform::host() {
            Some(Platform::Win64) => Libraries { win64: path, ..Libraries::default() },
            Some(Platform::Darwin64) => Libraries { darwin_universal: path, ..Libraries::default() },
            _ => Libraries { linux64: path, ..Libraries::default() },
        }
    }

    /// The libraries in the folder layout of `package --platforms DIR`:
    /// `DIR/<FMI 2.0 platform>/<library>` and, for the thin macOS slices,
    /// `DIR/x86_64-darwin/` and `DIR/aarch64-darwin/`.
    pub fn from_folder(dir: &Path, lib_name: &str) -> Libraries {
        let found = |folder: &str, platform: Platform| {
            let path = dir.join(folder).join(platform.cargo_library_name(lib_name));
            path.is_file().then_some(path)
        };
        Libraries {
            linux64: found("linux64", Platform::Linux64),
            win64: found("win64", Platform::Win64),
            darwin_universal: found("darwin64", Platform::Darwin64),
            darwin_x86_64: found("x86_64-darwin", Platform::Darwin64),
            darwin_aarch64: found("aarch64-darwin", Platform::Darwin64),
        }
    }

    /// Whether no library was found.
    pub fn is_empty(&self) -> bool {
        *self == Libraries::default()
    }

    /// The platforms with a library, in archive order.
    pub fn platforms(&self) -> Vec<Platform> {
        let darwin = self.darwin_universal.is_some() || self.darwin_x86_64.is_some() || self.darwin_aarch64.is_some();
        [
            (Platform::Linux64, self.linux64.is_some()),
            (Platform::Win64, self.win64.is_some()),
            (Platform::Darwin64, darwin),
        ]
        .into_iter()
        .filter_map(|(p, present)| present.then_some(p))
        .collect()
    }

    /// `(archive entry, library file)` of every binary of the `edition`
    /// archive of `model_identifier`.
    pub fn entries(&self, edition: Edition, model_identifier: &str) -> Vec<(String, PathBuf)> {
        let entry = |folder: &str, suffix: &str| format!("binaries/{folder}/{model_identifier}.{suffix}");
        let mut list = Vec::new();
        let mut add = |folder: &str, suffix: &str, path: &Option<PathBuf>| {
            if let Some(path) = path {
                list.push((entry(folder, suffix), path.clone()));
            }
        };
        match edition {
            Edition::Fmi2 => {
                add("linux64", "so", &self.linux64);
                add("win64", "dll", &self.win64);
                let darwin = self.darwin_universal.clone().or_else(|| self.darwin_x86_64.clone());
                add("darwin64", "dylib", &darwin);
            }
            Edition::Fmi3 => {
                add("x86_64-linux", "so", &self.linux64);
                add("x86_64-windows", "dll", &self.win64);
                let x86 = self.darwin_x86_64.clone().or_else(|| self.darwin_universal.clone());
                let arm = self.darwin_aarch64.clone().or_else(|| self.darwin_universal.clone());
                add("x86_64-darwin", "dylib", &x86);
                add("aarch64-darwin", "dylib", &arm);
            }
        }
        list
    }
}

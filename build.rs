//! Generates, for every FMU and from the same variable tables the runtime uses
//! (`src/description/`), the FMI 2.0 description `$OUT_DIR/<modelIdentifier>.xml`
//! with its GUID `<modelIdentifier>.guid`, and the FMI 3.0 description
//! `<modelIdentifier>.fmi3.xml` with its instantiation token
//! `<modelIdentifier>.fmi3.token`.
//!
//! The inline modules below reproduce the library's module paths, so that
//! `crate::model::layout`, `crate::control::weights` and
//! `crate::description::variables` / `vocabulary` resolve identically in both crates. Only
//! self-contained files (std only) may be listed here.

use std::path::PathBuf;
use std::{env, fs};

#[path = "src/model"]
#[allow(dead_code)]
mod model {
    pub mod layout;
    pub mod table3;
}

#[path = "src/control"]
#[allow(dead_code)]
mod control {
    pub mod weights;
}

#[path = "src/description"]
#[allow(dead_code)]
mod description {
    pub mod arrays;
    pub mod clock;
    pub mod controller;
    pub mod controller_se;
    pub mod helicopter;
    pub mod parts;
    pub mod plant;
    pub mod scales;
    pub mod turbulence;
    pub mod variables;
    pub mod vocabulary;
    pub mod xml;
    pub mod xml3;

    /// The FMUs, as `src/models/mod.rs` lists them (`EVERY`).
    pub static ALL: [&vocabulary::ModelInfo; 5] =
        [&helicopter::INFO, &plant::INFO, &controller::INFO, &turbulence::INFO, &controller_se::INFO];
}

/// What this script compiles (a folder: any file in it), so that an edit regenerates the XML.
const SOURCES: [&str; 5] =
    ["build.rs", "src/model/layout.rs", "src/model/table3.rs", "src/control/weights.rs", "src/description"];

fn main() {
    for source in SOURCES {
        println!("cargo::rerun-if-changed={source}");
    }
    let version = env::var("CARGO_PKG_VERSION").expect("cargo sets CARGO_PKG_VERSION");
    let out_dir = PathBuf::from(env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));

    for info in description::ALL {
        let table = description::variables::Variables::new(info);
        // An FMU of FMI 3.0 only has no FMI 2.0 description: empty files, so
        // that the library's `include_str!` finds one for every FMU.
        let generated = if info.fmi2 {
            description::xml::generate(&table, &version)
                .unwrap_or_else(|e| panic!("rendering {}'s modelDescription.xml failed: {e}", info.model_identifier))
        } else {
            description::xml::ModelDescription { xml: String::new(), guid: String::new() }
        };
        let fmi3 = description::xml3::generate(&table, &version).unwrap_or_else(|e| {
            panic!("rendering {}'s FMI 3.0 modelDescription.xml failed: {e}", info.model_identifier)
        });
        for (extension, contents) in [
            ("xml", &generated.xml),
            ("guid", &generated.guid),
            ("fmi3.xml", &fmi3.xml),
            ("fmi3.token", &fmi3.instantiation_token),
        ] {
            let path = out_dir.join(format!("{}.{extension}", info.model_identifier));
            fs::write(&path, contents).unwrap_or_else(|e| panic!("cannot write {}: {e}", path.display()));
        }
    }
}

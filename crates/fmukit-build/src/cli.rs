//! `cargo fmukit bundle`: builds a model crate's `cdylib` for the platforms
//! asked for ([`crate::cross`]) and packs its FMUs, both editions, into
//! `.fmu` archives.
//!
//! The descriptions come from the model crate itself: the command writes a
//! small bundler program beside the build (in `<target>/fmukit-bundler/`)
//! that links the model crate and calls [`crate::bundler_main`] with the
//! `FMUKIT` that [`fmukit::export_fmus!`] defines, so the archives hold
//! exactly the descriptions the libraries check identities against.
//!
//! ```text
//! cargo fmukit bundle [-p PACKAGE] [--platforms host|all|linux64,win64,darwin64] [--out DIR] [--profile PROFILE]
//! ```

use std::path::{Path, PathBuf};
use std::process::Command;

use serde_json::Value as Json;

use crate::cross::Build;
use crate::platform::{Libraries, Platform};

/// The options of `cargo fmukit bundle`.
#[derive(Debug, Clone, PartialEq)]
pub struct BundleOptions {
    pub package: Option<String>,
    /// Empty: the host's platform only.
    pub platforms: Vec<Platform>,
    pub out: Option<PathBuf>,
    pub profile: String,
    pub manifest_path: Option<PathBuf>,
}

const USAGE: &str = "usage: cargo fmukit bundle [-p PACKAGE] [--platforms host|all|linux64,win64,darwin64] \
[--out DIR] [--profile PROFILE] [--manifest-path Cargo.toml]";

/// Parses the arguments after `bundle`.
pub fn parse_bundle(args: &[String]) -> Result<BundleOptions, String> {
    let mut options = BundleOptions {
        package: None,
        platforms: Vec::new(),
        out: None,
        profile: "release".into(),
        manifest_path: None,
    };
    let mut args = args.iter();
    while let Some(flag) = args.next() {
        let mut value = || args.next().cloned().ok_or_else(|| format!("{flag} needs a value\n{USAGE}"));
        match flag.as_str() {
            "-p" | "--package" => options.package = Some(value()?),
            "--out" => options.out = Some(PathBuf::from(value()?)),
            "--profile" => options.profile = value()?,
            "--manifest-path" => options.manifest_path = Some(PathBuf::from(value()?)),
            "--platforms" => {
                let list = value()?;
                options.platforms = match list.as_str() {
                    "host" => Vec::new(),
                    "all" => Platform::ALL.to_vec(),
                    _ => list
                        .split(',')
                        .map(|name| {
                            Platform::from_folder(name.trim()).ok_or_else(|| {
                                format!("unknown platform \"{name}\": the platforms are linux64, win64, darwin64 (or host, all)")
                            })
                        })
                        .collect::<Result<_, _>>()?,
                };
            }
            "-h" | "--help" => return Err(USAGE.into()),
            other => return Err(format!("unknown argument {other}\n{USAGE}")),
        }
    }
    Ok(options)
}

/// What `cargo metadata` says of the model crate.
#[derive(Debug, Clone)]
struct Package {
    name: String,
    lib_name: String,
    manifest_dir: PathBuf,
    target_dir: PathBuf,
    /// Where `fmukit-build` comes from: the workspace's own, or crates.io.
    fmukit_build: String,
}

fn metadata(options: &BundleOptions) -> Result<Package, String> {
    let mut command = Command::new("cargo");
    command.args(["metadata", "--format-version", "1", "--no-deps"]);
    if let Some(manifest) = &options.manifest_path {
        command.arg("--manifest-path").arg(manifest);
    }
    let output = command.output().map_err(|e| format!("cannot run cargo metadata: {e}"))?;
    if !output.status.success() {
        return Err(format!("cargo metadata failed: {}", String::from_utf8_lossy(&output.stderr)));
    }
    let json: Json = serde_json::from_slice(&output.stdout).map_err(|e| format!("cargo metadata: {e}"))?;
    let packages = json["packages"].as_array().cloned().unwrap_or_default();
    let with_fmukit =
        |p: &&Json| p["dependencies"].as_array().is_some_and(|deps| deps.iter().any(|d| d["name"] == "fmukit"));
    let package = match &options.package {
        Some(name) => {
            packages.iter().find(|p| p["name"] == name.as_str()).ok_or_else(|| format!("no package {name} here"))?
        }
        None => {
            let candidates: Vec<&Json> = packages.iter().filter(with_fmukit).collect();
            match candidates.as_slice() {
                [one] => *one,
                [] => return Err("no package here depends on fmukit".into()),
                many => {
                    let names: Vec<&str> = many.iter().filter_map(|p| p["name"].as_str()).collect();
                    return Err(format!(
                        "several packages depend on fmukit ({}): choose one with -p",
                        names.join(", ")
                    ));
                }
            }
        }
    };
    let name = package["name"].as_str().unwrap_or_default().to_string();
    let lib = package["targets"]
        .as_array()
        .and_then(|targets| {
            targets.iter().find(|t| t["kind"].as_array().is_some_and(|k| k.iter().any(|k| k == "cdylib")))
        })
        .ok_or_else(|| format!("{name} has no cdylib target: add crate-type = [\"cdylib\", \"rlib\"] to its [lib]"))?;
    let kinds: Vec<&str> =
        lib["kind"].as_array().map(|k| k.iter().filter_map(Json::as_str).collect()).unwrap_or_default();
    if !kinds.contains(&"rlib") && !kinds.contains(&"lib") {
        return Err(format!(
            "{name}'s library must also be an rlib (crate-type = [\"cdylib\", \"rlib\"]): the bundler links it to read its descriptions"
        ));
    }
    let manifest = PathBuf::from(package["manifest_path"].as_str().unwrap_or_default());
    let own_build = packages.iter().find(|p| p["name"] == "fmukit-build").and_then(|p| p["manifest_path"].as_str());
    let fmukit_build = match own_build {
        Some(path) => {
            format!("{{ path = {:?} }}", Path::new(path).parent().unwrap_or(Path::new(".")).display().to_string())
        }
        None => format!("\"={}\"", env!("CARGO_PKG_VERSION")),
    };
    Ok(Package {
        lib_name: lib["name"].as_str().unwrap_or(&name).replace('-', "_"),
        name,
        manifest_dir: manifest.parent().unwrap_or(Path::new(".")).to_path_buf(),
        target_dir: PathBuf::from(json["target_directory"].as_str().unwrap_or("target")),
        fmukit_build,
    })
}

/// Writes the bundler program of `package` and returns its manifest.
fn write_bundler(package: &Package) -> Result<PathBuf, String> {
    let dir = package.target_dir.join("fmukit-bundler").join(&package.name);
    let src = dir.join("src");
    std::fs::create_dir_all(&src).map_err(|e| format!("{}: {e}", src.display()))?;
    let manifest = format!(
        "# Written by `cargo fmukit bundle`: links {name} to pack its FMUs.\n\
         [package]\nname = \"fmukit-bundler-{name}\"\nversion = \"0.0.0\"\nedition = \"2021\"\npublish = false\n\n\
         [workspace]\n\n[dependencies]\n{name} = {{ path = {path:?} }}\nfmukit-build = {build}\n",
        name = package.name,
        path = package.manifest_dir.display().to_string(),
        build = package.fmukit_build,
    );
    let main = format!(
        "fn main() {{\n    std::process::exit(fmukit_build::bundler_main(&{}::FMUKIT));\n}}\n",
        package.lib_name
    );
    let path = dir.join("Cargo.toml");
    std::fs::write(&path, manifest).map_err(|e| format!("{}: {e}", path.display()))?;
    std::fs::write(src.join("main.rs"), main).map_err(|e| format!("{}: {e}", src.display()))?;
    Ok(path)
}

/// `cargo fmukit bundle`: the paths of the FMUs written.
pub fn bundle(options: &BundleOptions) -> Result<Vec<PathBuf>, String> {
    let package = metadata(options)?;
    let build = Build {
        package: package.name.clone(),
        lib_name: package.lib_name.clone(),
        target_dir: package.target_dir.clone(),
        profile: options.profile.clone(),
    };
    let libraries: Libraries = build.libraries(&options.platforms)?;
    let bundler = write_bundler(&package)?;
    let out = options.out.clone().unwrap_or_else(|| package.target_dir.join("fmu"));
    let mut command = Command::new("cargo");
    command
        .args(["run", "--quiet", "--manifest-path"])
        .arg(&bundler)
        .arg("--target-dir")
        .arg(package.target_dir.join("fmukit-bundler").join("target"))
        .arg("--")
        .arg("--out")
        .arg(&out);
    for (flag, path) in [
        ("--linux64", &libraries.linux64),
        ("--win64", &libraries.win64),
        ("--darwin64", &libraries.darwin_universal),
        ("--x86_64-darwin", &libraries.darwin_x86_64),
        ("--aarch64-darwin", &libraries.darwin_aarch64),
    ] {
        if let Some(path) = path {
            command.arg(flag).arg(path);
        }
    }
    let output = command.output().map_err(|e| format!("cannot run the bundler: {e}"))?;
    if !output.status.success() {
        return Err(format!("the bundler failed: {}", String::from_utf8_lossy(&output.stderr).trim()));
    }
    Ok(String::from_utf8_lossy(&output.stdout).lines().map(PathBuf::from).collect())
}

/// The `cargo-fmukit` program: `cargo fmukit bundle …`.
pub fn main() -> i32 {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    // Invoked as `cargo fmukit …`, cargo passes "fmukit" first.
    if args.first().is_some_and(|a| a == "fmukit") {
        args.remove(0);
    }
    match args.split_first() {
        Some((command, rest)) if command == "bundle" => match parse_bundle(rest).and_then(|o| bundle(&o)) {
            Ok(written) => {
                for path in written {
                    println!("{}", path.display());
                }
                0
            }
            Err(e) => {
                eprintln!("cargo fmukit: {e}");
                1
            }
        },
        _ => {
            eprintln!("{USAGE}");
            2
        }
    }
}

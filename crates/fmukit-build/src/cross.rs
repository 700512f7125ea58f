//! Building a model crate's `cdylib` for each platform from one Linux host:
//!
//! | platform | target | linked by |
//! |---|---|---|
//! | linux64 | `x86_64-unknown-linux-gnu.2.17` (glibc ≥ 2.17, manylinux2014) | Zig, through `cargo-zigbuild` |
//! | win64 | `x86_64-pc-windows-gnu` | mingw-w64 gcc (Debian: `gcc-mingw-w64-x86-64`) |
//! | darwin64 | `universal2-apple-darwin` (x86_64 + arm64) and the thin slices | Zig, through `cargo-zigbuild` |
//!
//! What is missing (a rustup target, `cargo-zigbuild`, the mingw linker) is
//! named with the command that installs it; nothing is installed here.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::platform::{Libraries, Platform};

/// The build of one package.
#[derive(Debug, Clone)]
pub struct Build {
    /// The package to build (`cargo -p`).
    pub package: String,
    /// Its library target's name (`lib<name>.so`).
    pub lib_name: String,
    /// Cargo's target directory.
    pub target_dir: PathBuf,
    /// The profile (`release` unless asked otherwise).
    pub profile: String,
}

const LINUX_TARGET: &str = "x86_64-unknown-linux-gnu";
const WIN_TARGET: &str = "x86_64-pc-windows-gnu";
const MAC_TARGETS: [&str; 2] = ["x86_64-apple-darwin", "aarch64-apple-darwin"];

fn run(command: &mut Command) -> Result<(), String> {
    let shown = format!("{command:?}");
    eprintln!("fmukit: {shown}");
    let status = command.status().map_err(|e| format!("cannot run {shown}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{shown} failed ({status})"))
    }
}

fn have(program: &str, argument: &str) -> bool {
    Command::new(program).arg(argument).output().is_ok_and(|o| o.status.success())
}

fn require_target(target: &str) -> Result<(), String> {
    let installed = Command::new("rustup").args(["target", "list", "--installed"]).output();
    match installed {
        Ok(out) if String::from_utf8_lossy(&out.stdout).lines().any(|l| l.trim() == target) => Ok(()),
        Ok(_) => Err(format!("the Rust target {target} is missing: install it with `rustup target add {target}`")),
        Err(_) => Err(format!("rustup not found: the target {target} needs rustup (https://rustup.rs)")),
    }
}

fn require_zigbuild() -> Result<(), String> {
    if have("cargo-zigbuild", "--version") {
        Ok(())
    } else {
        Err("cargo-zigbuild is missing: install it and Zig with `pip install cargo-zigbuild ziglang` (or `cargo install cargo-zigbuild` and a Zig of your own)".into())
    }
}

impl Build {
    fn output(&self, target: Option<&str>, platform: Platform) -> PathBuf {
        let mut dir = self.target_dir.clone();
        if let Some(target) = target {
            dir.push(target);
        }
        // Cargo's folder of a profile: `dev` and `test` build into `debug`, `bench` into `release`.
        dir.push(match self.profile.as_str() {
            "dev" | "test" => "debug",
            "bench" => "release",
            other => other,
        });
        dir.join(platform.cargo_library_name(&self.lib_name))
    }

    fn cargo(&self, tool: &str, subcommand: &str) -> Command {
        let mut command = Command::new(tool);
        command.arg(subcommand).args(["--profile", &self.profile, "-p", &self.package, "--lib"]);
        command
    }

    /// The host's library, built by plain cargo.
    pub fn host(&self) -> Result<PathBuf, String> {
        let platform = Platform::host().ok_or("this host is none of linux64, win64, darwin64")?;
        run(&mut self.cargo("cargo", "build"))?;
        Ok(self.output(None, platform))
    }

    pub fn linux64(&self) -> Result<PathBuf, String> {
        require_target(LINUX_TARGET)?;
        require_zigbuild()?;
        let target = format!("{LINUX_TARGET}.2.17");
        run(self.cargo("cargo-zigbuild", "rustc").args(["--target", &target, "--crate-type", "cdylib"]))?;
        Ok(self.output(Some(LINUX_TARGET), Platform::Linux64))
    }

    pub fn win64(&self) -> Result<PathBuf, String> {
        require_target(WIN_TARGET)?;
        if !have("x86_64-w64-mingw32-gcc", "--version") {
            return Err(
                "x86_64-w64-mingw32-gcc is missing: install it (Debian: `apt-get install gcc-mingw-w64-x86-64`)".into(),
            );
        }
        run(self.cargo("cargo", "rustc").args(["--target", WIN_TARGET, "--crate-type", "cdylib"]))?;
        Ok(self.output(Some(WIN_TARGET), Platform::Win64))
    }

    /// The universal dylib and the two thin slices it is made of.
    pub fn darwin(&self) -> Result<(PathBuf, PathBuf, PathBuf), String> {
        for target in MAC_TARGETS {
            require_target(target)?;
        }
        require_zigbuild()?;
        run(self.cargo("cargo-zigbuild", "zigbuild").args(["--target", "universal2-apple-darwin"]))?;
        Ok((
            self.output(Some("universal2-apple-darwin"), Platform::Darwin64),
            self.output(Some(MAC_TARGETS[0]), Platform::Darwin64),
            self.output(Some(MAC_TARGETS[1]), Platform::Darwin64),
        ))
    }

    /// The libraries of `platforms` (the host alone when empty).
    pub fn libraries(&self, platforms: &[Platform]) -> Result<Libraries, String> {
        if platforms.is_empty() {
            return Ok(Libraries::host(&self.host()?));
        }
        let mut libraries = Libraries::default();
        for platform in platforms {
            match platform {
                Platform::Linux64 => libraries.linux64 = Some(self.linux64()?),
                Platform::Win64 => libraries.win64 = Some(self.win64()?),
                Platform::Darwin64 => {
                    let (universal, x86, arm) = self.darwin()?;
                    libraries.darwin_universal = Some(universal);
                    libraries.darwin_x86_64 = existing(x86);
                    libraries.darwin_aarch64 = existing(arm);
                }
            }
        }
        Ok(libraries)
    }
}

fn existing(path: PathBuf) -> Option<PathBuf> {
    Path::new(&path).is_file().then_some(path)
}

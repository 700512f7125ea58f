//! `cargo fmukit bundle`: see [`fmukit_build::cli`].
fn main() {
    std::process::exit(fmukit_build::cli::main());
}

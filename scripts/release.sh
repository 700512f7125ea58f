#!/usr/bin/env bash
# Release FMUs in one command: target/fmu/*.fmu (FMI 2.0), target/fmu/fmi3/*.fmu
# (FMI 3.0) and HelicopterSystem.ssp, every FMU with all platforms of its edition
# (FMI 2.0 section 2.3; FMI 3.0 section 2.5.1.4):
#
#   FMI 2.0                       FMI 3.0
#   binaries/linux64/<id>.so      binaries/x86_64-linux/<id>.so      x86_64, glibc >= 2.17 (manylinux2014), linked by Zig
#   binaries/win64/<id>.dll       binaries/x86_64-windows/<id>.dll   x86_64-pc-windows-gnu, linked by mingw-w64 gcc
#   binaries/darwin64/<id>.dylib  binaries/x86_64-darwin/<id>.dylib  universal (x86_64 + arm64), linked by Zig;
#                                 binaries/aarch64-darwin/<id>.dylib   built, not run here
#
# One library per platform serves both editions (it exports fmi2* and fmi3*); FMI
# 2.0's darwin64 holds the universal dylib, and each FMI 3.0 macOS folder the thin
# slice of its architecture, cut from it when packaging (crates/fmukit-build/src/macho.rs,
# fmukit_build::macho: the bytes of the x86_64-apple-darwin and aarch64-apple-darwin
# builds that cargo-zigbuild joined). The libraries are built into
# target/platforms/<FMI 2.0 platform>/ and packaged, both editions, with
# `cargo run --release -- package --platforms target/platforms`.
#
# Needs cargo with rustup, python3 with venv, and gcc-mingw-w64-x86-64 (Debian).
# What is missing is installed: rustup targets; Zig and cargo-zigbuild from PyPI
# (scripts/release-requirements.txt) into target/release-tools/venv; as root on
# Debian/Ubuntu the apt package. Otherwise the script names what to install and exits 1.
# The release profile (fat LTO, stripped) for every target; linux64 and win64
# build only the cdylib (`cargo rustc --crate-type cdylib`).
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT=$(pwd)
PYTHON=${PYTHON:-python3}
TARGET_DIR=$(cargo metadata --format-version 1 --no-deps \
    | "$PYTHON" -c 'import json, sys; print(json.load(sys.stdin)["target_directory"])')
TOOLS=$TARGET_DIR/release-tools/venv
OUT=$TARGET_DIR/platforms
LINUX_TARGET=x86_64-unknown-linux-gnu      # built as ${LINUX_TARGET}.2.17 (the glibc floor)
WIN_TARGET=x86_64-pc-windows-gnu
MAC_TARGETS=(x86_64-apple-darwin aarch64-apple-darwin)

timed() { # label command...
    local start=$SECONDS
    echo "---- $1"
    shift
    "$@"
    echo "---- took $((SECONDS - start)) s"
}

# ------------------------------------------------------------------ tools
if ! command -v x86_64-w64-mingw32-gcc >/dev/null 2>&1; then
    if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null 2>&1; then
        DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends gcc-mingw-w64-x86-64 </dev/null \
            || { apt-get update </dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends gcc-mingw-w64-x86-64 </dev/null; }
    else
        echo "scripts/release.sh: x86_64-w64-mingw32-gcc not found: install it with \`sudo apt-get install -y gcc-mingw-w64-x86-64\`" >&2
        exit 1
    fi
fi
if ! command -v rustup >/dev/null 2>&1; then
    echo "scripts/release.sh: rustup not found: the cross targets ($WIN_TARGET ${MAC_TARGETS[*]}) are added with rustup (https://rustup.rs)" >&2
    exit 1
fi
INSTALLED=$(rustup target list --installed)
for target in "$LINUX_TARGET" "$WIN_TARGET" "${MAC_TARGETS[@]}"; do
    grep -qx "$target" <<<"$INSTALLED" || rustup target add "$target"
done
WANT=$(sha256sum scripts/release-requirements.txt | cut -d' ' -f1)
if [ "$(cat "$TOOLS/.stamp" 2>/dev/null || true)" != "$WANT" ]; then
    rm -rf "$TOOLS"
    "$PYTHON" -m venv "$TOOLS"
    "$TOOLS/bin/python" -m pip install --disable-pip-version-check --no-input -q -r scripts/release-requirements.txt
    echo "$WANT" > "$TOOLS/.stamp"
fi
# cargo-zigbuild finds Zig as `python3 -m ziglang` of the venv.
export PATH=$TOOLS/bin:$PATH
echo "tools: $(cargo-zigbuild --version), zig $(python3 -m ziglang version), $(x86_64-w64-mingw32-gcc --version | head -1)"

# ------------------------------------------------------------------ builds
timed "linux64 (glibc 2.17, Zig)" \
    cargo-zigbuild rustc --release --target "$LINUX_TARGET.2.17" --lib --crate-type cdylib
# win64: the cdylib alone. Built together with the rlib (`cargo build --lib`) the
# DLL measured 2.8 MB instead of 1.5 MB here.
timed "win64 (mingw-w64 gcc)" \
    cargo rustc --release --target "$WIN_TARGET" --lib --crate-type cdylib
# universal2 exists only for cargo-zigbuild's own build command: it builds both
# targets and joins them into one fat Mach-O.
timed "darwin64 (universal2, Zig)" \
    cargo-zigbuild zigbuild --release --target universal2-apple-darwin --lib

mkdir -p "$OUT/linux64" "$OUT/win64" "$OUT/darwin64"
cp "$TARGET_DIR/$LINUX_TARGET/release/libheli_fmu.so" "$OUT/linux64/"
cp "$TARGET_DIR/$WIN_TARGET/release/heli_fmu.dll" "$OUT/win64/"
cp "$TARGET_DIR/universal2-apple-darwin/release/libheli_fmu.dylib" "$OUT/darwin64/"
ls -l "$OUT"/*/*

# ------------------------------------------------------------------ package
timed "package" cargo run --release -- package --platforms "$OUT"

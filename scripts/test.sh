#!/usr/bin/env bash
# The test command of heli-fmu (the README's second command; .ci/run calls it).
#
#   1. cargo build --release                 the library (cdylib + rlib) and the CLI
#   2. cargo run --release -- package        target/fmu/Helicopter.fmu
#   3. cargo run --release                   the main job: target/paper/, incl. the cross-check
#                                            files that tests/python/test_crosscheck.py replays
#   4. .venv                                 created / refreshed from tests/python/requirements.txt
#   4b. scripts/bundle_reference_ports.sh    the Reference FMUs' models written anew on fmukit
#                                            (reference/*), bundled by `cargo fmukit bundle`
#                                            into target/reference-fmu/ (issue 23)
#   5. cargo test --workspace                every Rust test of every crate of the workspace: the
#                                            helicopter (unit, integration incl. the rust-fmi
#                                            importer and the call-sequence fuzz tests, doc tests),
#                                            fmukit, fmukit-build, and the conformance harness run
#                                            by each model crate on itself (reference ports and
#                                            the helicopter); profile test-release: the release
#                                            code without its fat LTO (Cargo.toml)
#   5b. cargo test --target x86_64-pc-windows-gnu (issue 16): the C-ABI tests as win64
#                                            programs under Wine (scripts/wine.sh)
#   6. scripts/leak_check.sh                 10,000 C-ABI cycles under valgrind (2,000 ME, 2,000 FMI 3.0), zero leaks
#   6b. cargo publish --dry-run              the generic crates (fmukit, fmukit-build,
#                                            fmukit-conformance) package and build as published
#   7. pytest tests/python                   fmpy, fmutool, libcosimpy, scipy references, and the
#                                            reference ports against the Reference FMUs' results
#   3b. scripts/release.sh                every platform in target/fmu (issue 16), then the
#                                            win64 harness and Wine for the cross-platform tests
#   8. scripts/fresh_clone_check.sh          the repository stands alone: a clone of HEAD
#                                            outside the checkout, with its own empty target/,
#                                            runs the README's first command and produces
#                                            the FMU and the report; no tracked file points
#                                            outside the repository (one more release build)
#
# Before step 1 the script checks the system packages it needs beyond cargo and
# python3 (>= 3.11): libclang with clang's headers (bindgen of the `fmi`
# dev-dependency; package libclang-dev), valgrind, nm (binutils), git, useradd
# (passwd) and runuser (util-linux) for the campaign's workers run as another
# user, and a python3 that can create a venv with pip (python3-venv). Run as root, it installs
# the missing ones with apt-get (Debian/Ubuntu); otherwise it prints one line
# naming them and the command to install them, and exits 1. pip needs network on
# the first run.
#
# Steps 1-4 stop at the first failure; steps 5-8 all run, and the script exits
# non-zero if any of them failed. Environment: PYTHON (interpreter for the venv,
# default python3), VENV (default .venv), PYTEST_ARGS (extra pytest arguments,
# e.g. "-x -k misuse").
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT=$(pwd)
PYTHON=${PYTHON:-python3}
VENV=${VENV:-$ROOT/.venv}
REQUIREMENTS=tests/python/requirements.txt
START=$SECONDS
declare -a SUMMARY=()

# ---------------------------------------------------------------- prerequisites
for tool in cargo "$PYTHON"; do
    if ! command -v "$tool" >/dev/null 2>&1; then
        echo "scripts/test.sh: \`$tool\` not found: the test command needs cargo (https://rustup.rs) and python3 >= 3.11" >&2
        exit 1
    fi
done
if ! "$PYTHON" -c 'import sys; sys.exit(sys.version_info < (3, 11))'; then
    echo "scripts/test.sh: $PYTHON is $("$PYTHON" --version 2>&1); the tests need python3 >= 3.11 (set PYTHON)" >&2
    exit 1
fi

# bindgen (build script of fmi-sys) loads libclang and needs clang's builtin
# headers (stddef.h): both come with libclang-dev. LIBCLANG_PATH, if set, is trusted.
have_libclang() {
    [ -n "${LIBCLANG_PATH:-}" ] && return 0
    local ldconfig
    ldconfig=$(command -v ldconfig || echo /sbin/ldconfig)
    { "$ldconfig" -p 2>/dev/null | grep -qE '^[[:space:]]*libclang(-[0-9.]+)?\.so' \
        || compgen -G '/usr/lib/llvm-*/lib/libclang.so*' >/dev/null \
        || compgen -G '/usr/lib/llvm-*/lib/libclang-[0-9]*.so*' >/dev/null; } \
        && { compgen -G '/usr/lib/llvm-*/lib/clang/*/include/stddef.h' >/dev/null \
            || compgen -G '/usr/lib*/clang/*/include/stddef.h' >/dev/null; }
}
# Debian packages of what is missing, space separated.
missing_packages() {
    local missing=()
    have_libclang || missing+=(libclang-dev)
    command -v valgrind >/dev/null 2>&1 || missing+=(valgrind)   # scripts/leak_check.sh
    command -v nm >/dev/null 2>&1 || missing+=(binutils)         # exported symbols (tests/python)
    command -v git >/dev/null 2>&1 || missing+=(git)             # scripts/fresh_clone_check.sh
    command -v useradd >/dev/null 2>&1 || missing+=(passwd)      # the campaign's isolated dask workers
    command -v runuser >/dev/null 2>&1 || missing+=(util-linux)  # (tests/python/test_campaign_cluster.py)
    "$PYTHON" -c 'import ensurepip, venv' >/dev/null 2>&1 || missing+=(python3-venv)
    echo "${missing[*]}"
}
read -r -a MISSING <<<"$(missing_packages)"
if [ "${#MISSING[@]}" -ne 0 ] && { [ "$(id -u)" -ne 0 ] || ! command -v apt-get >/dev/null 2>&1; }; then
    echo "scripts/test.sh: missing system packages: ${MISSING[*]}; install them with \`sudo apt-get install -y --no-install-recommends ${MISSING[*]}\` (or run scripts/test.sh as root, which installs them)" >&2
    exit 1
fi

section() {
    SECTION_NAME=$1
    SECTION_START=$SECONDS
    SECTION_OPEN=1
    printf '\n==================== %s ====================\n' "$1"
}
section_done() { # status
    local took=$((SECONDS - SECTION_START))
    SECTION_OPEN=0
    SUMMARY+=("$(printf '%-28s %-6s %4ss' "$SECTION_NAME" "$1" "$took")")
}
summary() {
    printf '\n==================== summary ====================\n'
    printf '%s\n' "${SUMMARY[@]}"
    printf 'total %ss\n' "$((SECONDS - START))"
}
SECTION_OPEN=0
trap 'rc=$?; if [ $rc -ne 0 ]; then [ "$SECTION_OPEN" = 1 ] && section_done FAILED; summary; echo "scripts/test.sh: FAILED" >&2; fi' EXIT

section "system packages"
if [ "${#MISSING[@]}" -eq 0 ]; then
    echo "present: libclang (with headers), valgrind, nm, git, useradd, runuser, $PYTHON venv"
else
    echo "installing as root: ${MISSING[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update </dev/null && apt-get install -y --no-install-recommends "${MISSING[@]}" </dev/null
    read -r -a STILL <<<"$(missing_packages)"
    if [ "${#STILL[@]}" -ne 0 ]; then
        echo "error: still missing after apt-get install: ${STILL[*]}" >&2
        exit 1
    fi
fi
section_done ok

section "toolchain"
cargo --version
rustc --version
"$PYTHON" --version
section_done ok

section "cargo build --release"
# The library, the CLI, and the examples the tests run (the leak check's cycles,
# the SSP writer's two-helicopter test system), in one build.
cargo build --release --example leak_cycles --example leak_cycles_me --example leak_cycles_fmi3 --example ssp_two_helicopters --bins --lib
section_done ok

section "package the FMU"
cargo run --release -- package
TARGET_DIR=$(cargo metadata --format-version 1 --no-deps \
    | "$PYTHON" -c 'import json, sys; print(json.load(sys.stdin)["target_directory"])')
FMU=$TARGET_DIR/fmu/Helicopter.fmu
if [ ! -f "$FMU" ]; then
    echo "error: \`cargo run --release -- package\` did not produce $FMU" >&2
    exit 1
fi
ls -l "$FMU"
export HELI_FMU=$FMU   # read by tests/fmi_importer.rs and tests/python/conftest.py
# The SSP writer's test system (tests/python/test_ssp.py), from the example built above.
HELI_SSP_TWO=$TARGET_DIR/ssp/two_helicopters.ssp
"$TARGET_DIR/release/examples/ssp_two_helicopters" "$FMU" "$HELI_SSP_TWO"
export HELI_SSP_TWO
section_done ok

section "main job (target/paper)"
# Writes $TARGET_DIR/paper/crosscheck/, read by tests/python/test_crosscheck.py.
cargo run --release
section_done ok

# ------------------------------------------------- issue 16: every platform
# The release FMUs (scripts/release.sh: linux64 for glibc >= 2.17 and darwin64 by
# Zig, win64 by mingw-w64 gcc) replace the host-only ones in target/fmu, so that
# every test below checks what a release ships. Then the win64 harness
# (`heli-fmu.exe`, for tests/python/test_cross_platform.py) and Wine. Installs, as
# root on Debian, gcc-mingw-w64-x86-64 and wine64; Zig and cargo-zigbuild come
# from PyPI, the targets from rustup (inside scripts/release.sh).
section "platforms: release FMUs"
scripts/release.sh
export HELI_PLATFORMS="linux64 win64 darwin64"   # read by the platform tests
section_done ok

section "platforms: win64 harness, Wine"
if ! command -v wine64 >/dev/null 2>&1 && [ ! -x /usr/lib/wine/wine64 ]; then
    if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null 2>&1; then
        DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends wine64 </dev/null \
            || { apt-get update </dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends wine64 </dev/null; }
    else
        echo "scripts/test.sh: Wine is missing: install it with \`sudo apt-get install -y wine64\`" >&2
        exit 1
    fi
fi
cargo build --release --target x86_64-pc-windows-gnu --bin heli-fmu
scripts/wine.sh cmd /c echo "Wine prefix ready: $(/usr/lib/wine/wine64 --version 2>/dev/null || wine64 --version)"
section_done ok

section "python venv ($VENV)"
# Refreshed when requirements.txt or the interpreter changes (stamp in the venv).
STAMP=$VENV/.requirements.stamp
WANT=$( { "$PYTHON" -c 'import sys; print(sys.version)'; cat "$REQUIREMENTS"; } | sha256sum | cut -d' ' -f1)
if [ ! -x "$VENV/bin/python" ] || ! "$VENV/bin/python" -c 'import sys' 2>/dev/null; then
    rm -rf "$VENV"
    "$PYTHON" -m venv "$VENV"
fi
if [ "$(cat "$STAMP" 2>/dev/null || true)" != "$WANT" ]; then
    "$VENV/bin/python" -m pip install --disable-pip-version-check --no-input -q -r "$REQUIREMENTS"
    echo "$WANT" > "$STAMP"
else
    echo "up to date ($REQUIREMENTS unchanged)"
fi
"$VENV/bin/python" -m pip freeze --disable-pip-version-check \
    | grep -i -E '^(fmpy|fmu.manipulation.toolbox|libcosimpy|numpy|scipy|control|pytest)==' || true
section_done ok

section "reference ports (cargo fmukit bundle)"
# Issue 23: each port's FMUs, both editions, for tests/python/test_reference_ports.py.
PROFILE=test-release scripts/bundle_reference_ports.sh
section_done ok

# From here on failures are collected, so that both test suites always report.
FAILED=0

section "cargo test --workspace"
# Every crate's tests; the release code without fat LTO (profile test-release):
# the FMUs the tests load from target/fmu are the release ones packaged above.
if cargo test --workspace --profile test-release --no-fail-fast; then section_done ok; else section_done FAILED; FAILED=1; fi

section "cargo test under Wine (win64)"
# Issue 16: the C-ABI tests (every function in every state, saved states incl. a blob
# from another process, the ABI's refusals, exact digital stepping against the
# sampled-loop reference; issue 17: the FMI 3.0 ABI against FMI 2.0, bit for bit,
# and the FMI 3.0 state machines)
# built for x86_64-pc-windows-gnu and run under Wine
# (scripts/wine.sh). They link the library statically; the packaged DLL itself is
# driven under Wine by tests/python/test_cross_platform.py.
# One wineserver for the whole section (persistent until killed below): each test
# program's own server shuts down 3 s after it ends, and a program that starts
# then can reach a server that is exiting ("wine client error:0: recvmsg:
# Connection reset by peer", seen once in a fresh-clone run).
WINESERVER=/usr/lib/wine/wineserver64
[ -x "$WINESERVER" ] || WINESERVER=$(command -v wineserver64 || command -v wineserver || echo wineserver)
WINEPREFIX=${WINEPREFIX:-$ROOT/target/wine-prefix} "$WINESERVER" -p >/dev/null 2>&1 || true
if CARGO_TARGET_X86_64_PC_WINDOWS_GNU_RUNNER="$ROOT/scripts/wine.sh" cargo test --profile test-release \
    --target x86_64-pc-windows-gnu --no-fail-fast \
    --test state_table --test saved_states --test fmi2_abi --test digital --test fmi3_abi \
    --test state_table_fmi3; then
    section_done ok
else
    section_done FAILED
    FAILED=1
fi
WINEPREFIX=${WINEPREFIX:-$ROOT/target/wine-prefix} "$WINESERVER" -k >/dev/null 2>&1 || true

section "leak check (valgrind)"
# 10,000 instantiate/initialize/step/get-state/serialize/free cycles (issue 5, proof b).
if scripts/leak_check.sh; then section_done ok; else section_done FAILED; FAILED=1; fi

section "publishable crates (cargo publish --dry-run)"
# Issue 23: the generic crates package and build from their .crate files alone
# (the reference ports and heli-fmu are not published: publish = false / excluded).
if cargo publish --dry-run --workspace --exclude heli-fmu --allow-dirty; then
    section_done ok
else
    section_done FAILED
    FAILED=1
fi

section "pytest tests/python"
# shellcheck disable=SC2086
if "$VENV/bin/python" -m pytest tests/python -q ${PYTEST_ARGS:-}; then
    section_done ok
else
    section_done FAILED
    FAILED=1
fi

section "fresh clone (stands alone)"
# One more release build, from scratch, in a clone of HEAD outside the checkout.
if scripts/fresh_clone_check.sh; then section_done ok; else section_done FAILED; FAILED=1; fi

trap - EXIT
summary
if [ "$FAILED" -ne 0 ]; then
    echo "scripts/test.sh: FAILED" >&2
    exit 1
fi
echo "scripts/test.sh: all tests passed"

#!/usr/bin/env bash
# The Reference FMUs' models written anew on fmukit (reference/<model>/), each
# bundled by `cargo fmukit bundle` (the host's library, $PROFILE) into
# target/reference-fmu/{2.0,3.0}/<Model>.fmu: the layout
# reference/data/make_reference_data.py reads (--fmus), so that
# tests/python/test_reference_ports.py runs the same fmpy cases on them as on
# the Reference FMUs.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
TARGET_DIR=$(cargo metadata --format-version 1 --no-deps \
    | python3 -c 'import json, sys; print(json.load(sys.stdin)["target_directory"])')
OUT=$TARGET_DIR/reference-fmu
PORTS=${PORTS:-$(ls reference | grep -v '^data$')}
# PROFILE: the cargo profile of the ports' libraries (default release; the
# test command uses test-release, the same code without fat LTO).
PROFILE=${PROFILE:-release}
cargo build --release -q -p fmukit-build --bin cargo-fmukit
rm -rf "$OUT"
mkdir -p "$OUT/2.0" "$OUT/3.0"
for port in $PORTS; do
    package=$(sed -n 's/^name = "\(.*\)"/\1/p' "reference/$port/Cargo.toml" | head -1)
    "$TARGET_DIR/release/cargo-fmukit" bundle -p "$package" --profile "$PROFILE" --out "$OUT/bundle-$port" >/dev/null
    for fmu in "$OUT/bundle-$port"/*.fmu; do [ -e "$fmu" ] && mv "$fmu" "$OUT/2.0/"; done
    for fmu in "$OUT/bundle-$port"/fmi3/*.fmu; do [ -e "$fmu" ] && mv "$fmu" "$OUT/3.0/"; done
    rm -rf "$OUT/bundle-$port"
done
ls "$OUT"/2.0 "$OUT"/3.0

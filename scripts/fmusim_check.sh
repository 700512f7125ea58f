#!/usr/bin/env bash
# Runs the packaged FMUs in fmusim 0.8 (modelica/fmusim, the Modelica
# Association's Rust simulator; issue 24 item 0), by hand: it is not part of the
# test command (it needs fmusim built: `cargo install --locked fmusim --version 0.8.0`
# or a checkout's `cargo build --release`). TESTING.md records what it printed.
#
#   FMUSIM=/path/to/fmusim scripts/fmusim_check.sh [FMU_DIR]     (default target/fmu)
#
# Every FMU and interface it offers: FMI 2.0 Co-Simulation of the four FMUs,
# Model Exchange of the two with continuous states, FMI 3.0 Co-Simulation of the
# four and Model Exchange of the two. Prints the exit code, the rows of the result
# and the first error line of each run; exits 1 if a run that must pass failed.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
FMUSIM=${FMUSIM:-fmusim}
DIR=${1:-target/fmu}
OUT=target/fmusim
mkdir -p "$OUT"
command -v "$FMUSIM" >/dev/null || { echo "fmusim_check.sh: no fmusim ($FMUSIM): set FMUSIM" >&2; exit 2; }
echo "$("$FMUSIM" --version) on $DIR"
failed=0
run() { # run FMU INTERFACE LABEL MUST_PASS
    local csv="$OUT/$3.csv" log="$OUT/$3.log" rc
    "$FMUSIM" simulate --interface-type "$2" --output-file "$csv" "$1" >"$log" 2>&1
    rc=$?
    local rows=0
    [ -f "$csv" ] && rows=$(($(wc -l <"$csv") - 1))
    printf '%-44s rc %d, %5d rows %s\n' "$3" "$rc" "$rows" "$( [ "$rc" -eq 0 ] || grep -m1 -iE 'error|fail|not supported' "$log")"
    if [ "$4" = yes ] && [ "$rc" -ne 0 ]; then failed=1; fi
}
for name in Helicopter HelicopterPlant HelicopterController Turbulence; do
    run "$DIR/$name.fmu" cs "${name}_fmi2_cs" yes
    run "$DIR/fmi3/$name.fmu" cs "${name}_fmi3_cs" yes
done
for name in Helicopter HelicopterPlant; do
    run "$DIR/$name.fmu" me "${name}_fmi2_me" yes
    # fmusim 0.8 fails FMI 3.0 Model Exchange right after instantiation for the
    # Reference FMUs' BouncingBall and Dahlquist too (TESTING.md): not required.
    run "$DIR/fmi3/$name.fmu" me "${name}_fmi3_me" no
done
exit $failed

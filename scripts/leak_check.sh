#!/usr/bin/env bash
# Leak check (issue 5, proof (b)): 10,000 instantiate / initialize / step /
# get-state / serialize / free cycles through the C ABI under valgrind, rotating
# through every FMU of the library.
# Fails on any definitely or indirectly lost block, and on "possibly lost"
# memory that grows with the number of cycles (the one-time allocation of the
# static variable table is reported as possibly lost and must stay constant).
set -euo pipefail
cd "$(dirname "$0")/.."
cycles="${1:-10000}"
cargo build --release --quiet --example leak_cycles --example leak_cycles_me --example leak_cycles_fmi3
possibly_lost() { grep -oP 'possibly lost: \K[0-9,]+(?= bytes)' <<<"$1" | tr -d , || echo 0; }
# check EXAMPLE CYCLES LABEL: EXAMPLE under valgrind for 10 and for CYCLES cycles.
check() {
  local run="valgrind --leak-check=full --errors-for-leak-kinds=definite,indirect --error-exitcode=1 ${CARGO_TARGET_DIR:-target}/release/examples/$1"
  local small large
  small=$($run 10 2>&1)
  large=$($run "$2" 2>&1)
  grep -E 'definitely lost|indirectly lost|possibly lost|ERROR SUMMARY' <<<"$large"
  if [ "$(possibly_lost "$small")" != "$(possibly_lost "$large")" ]; then
    echo "leak check$3: possibly-lost memory grows with cycles ($(possibly_lost "$small") -> $(possibly_lost "$large") bytes)"
    exit 1
  fi
  echo "leak check$3: $2 cycles, no leaks"
}

check leak_cycles "$cycles" ""

# Model Exchange (issue 12): the same check over Model Exchange cycles
# (examples/leak_cycles_me.rs: initial event, integrator calls, a time event,
# FMU states, the Jacobian, refused calls), over the FMUs that offer it.
# A fifth as many as the Co-Simulation cycles (2,000 by default, ~50 s under
# valgrind instead of ~230 s): possibly-lost memory is compared between 10 cycles
# and this many, so a leak of a byte per cycle shows as well.
me_and_fmi3_cycles=$((cycles / 5 > 10 ? cycles / 5 : 11))
check leak_cycles_me "$me_and_fmi3_cycles" " (Model Exchange)"

# FMI 3.0 (issue 17): the same check over FMI 3.0 cycles
# (examples/leak_cycles_fmi3.rs: Co-Simulation with and without event mode and
# early return, Model Exchange, Scheduled Execution (HelicopterControllerSE,
# issue 24); FMU states serialised and deserialised, arrays,
# refused calls, terminate, reset), over every FMU and interface it offers.
# An FMI 3.0 cycle does more (every kind of instance of one FMU, states,
# refusals): a fifth as many (2,000 by default, ~50 s under valgrind), as for ME.
check leak_cycles_fmi3 "$me_and_fmi3_cycles" " (FMI 3.0)"

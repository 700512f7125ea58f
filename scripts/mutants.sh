#!/usr/bin/env bash
# Mutation testing with cargo-mutants (issue 13). Not part of the test command or CI:
# the whole set (~4,800 mutants) takes days on a 2-core machine, so it is scoped and
# sharded. TESTING.md records what was run and what it found.
#
#   scripts/mutants.sh                         every mutant of the five folders
#   SHARD=0/40 scripts/mutants.sh              every 40th mutant (a ~2.5 % sample)
#   SHARD=3/10 scripts/mutants.sh crates/fmukit/src  one folder, shard 3 of 10
#   LIST=1 scripts/mutants.sh src/sim          count the mutants only
#   MUTANTS_ARGS=--in-place scripts/mutants.sh  mutate this tree (keeps target/ warm
#                                              between runs: use a scratch clone)
#
# Needs cargo-mutants (`cargo install --locked cargo-mutants`). Results go to
# target/mutants/<shard>/mutants.out (caught.txt, missed.txt, timeout.txt, unviable.txt).
# The five folders: crates/fmukit/src (the generic exporter: both C ABIs, the state
# machines, the instance behind them; what src/fmi2, src/fmi3 and src/fmu held before
# the workspace) and the helicopter's src/sim, src/control, src/description and
# src/models. Mutants are made in the two packages that hold them (--package) and every
# mutant, fmukit's too, is tested by heli-fmu's tests (--test-package): its unit tests
# and every integration test except tests/fmi_importer.rs, tests/fmi_importer3.rs and
# tests/main_job.rs, which load the packaged FMUs (built from the unmutated tree by
# `cargo run -- package`, so they cannot see a mutant, and absent from cargo-mutants'
# copy of the tree). The C-ABI tests of tests/ drive fmukit through the
# helicopter's FMUs.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v cargo-mutants >/dev/null || { echo "scripts/mutants.sh: cargo-mutants not found (cargo install --locked cargo-mutants)" >&2; exit 1; }

folders=("$@")
[ ${#folders[@]} -gt 0 ] || folders=(crates/fmukit/src src/sim src/control src/description src/models)
files=()
for folder in "${folders[@]}"; do files+=(--file "$folder/**/*.rs"); done
packages=(--package heli-fmu --package fmukit)

if [ -n "${LIST:-}" ]; then
    cargo mutants --list "${packages[@]}" "${files[@]}" | wc -l
    exit 0
fi

tests=(--lib)
for t in tests/*.rs; do
    name=$(basename "$t" .rs)
    case "$name" in fmi_importer | fmi_importer3 | main_job) ;; *) tests+=(--test "$name") ;; esac
done

shard=${SHARD:-0/1}
out=target/mutants/${shard/\//-of-}
mkdir -p "$out"
# shellcheck disable=SC2086 # MUTANTS_ARGS is a list of options
cargo mutants --profile mutants --shard "$shard" --sharding round-robin --timeout 300 --output "$out" ${MUTANTS_ARGS:-} \
    "${packages[@]}" --test-package heli-fmu "${files[@]}" -- "${tests[@]}"

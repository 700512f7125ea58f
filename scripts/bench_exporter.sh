#!/usr/bin/env bash
# Issue 23 item 8, the exporter's cost, in one run (BENCHMARKS.md, "Issue 23: the
# exporter"). Not part of the tests. Builds the commit before the move onto fmukit
# (BASE) and this checkout, both with the release profile, and reports:
#   (a) instructions per step of examples/step_cost (fmu, fmu3, digital, digital3),
#       before, after and after / before (callgrind, 110000 minus 10000 steps);
#   (b) criterion medians of the group "step" of benches/fmu.rs, before and after
#       alternated ROUNDS times, and after / before per round;
#   (c) sizes of target/release/libheli_fmu.so and of the packaged FMUs;
#   (d) instructions per fmi2DoStep / fmi3DoStep of each Reference port (bundled by
#       scripts/bundle_reference_ports.sh, release profile) beside the Reference FMU
#       of the same model and edition (examples/fmu_dostep.rs under callgrind with
#       --toggle-collect, the default experiment repeated until PORT_STEPS steps).
#
#   scripts/bench_exporter.sh                          everything (with ROUNDS=1: 19-27 min on 2 loaded cores)
#   BASE=8da29c0 REFERENCE_FMUS=/tmp/reffmus ROUNDS=3 PORT_STEPS=20000 scripts/bench_exporter.sh
#
# The before build lives in target/bench-base/ (a detached worktree of BASE in src/,
# its own target directory in target/). REFERENCE_FMUS is a folder with 2.0/<Model>.fmu
# and 3.0/<Model>.fmu of Reference-FMUs v0.0.39 (not in the repository: the unoptimised
# ones of reference/data/README.md, or the -O3 build of BENCHMARKS.md, "Issue 23: the
# exporter"). Without it, (d) is skipped. Needs valgrind and python3.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT=$PWD
BASE=${BASE:-8da29c0}
REFERENCE_FMUS=${REFERENCE_FMUS:-/tmp/reffmus}
ROUNDS=${ROUNDS:-3}
PORT_STEPS=${PORT_STEPS:-20000}
BASE_DIR=$ROOT/target/bench-base
OUT=$ROOT/target/bench-exporter
mkdir -p "$OUT"
began=$(date +%s)
section() { echo; echo "## $1 ($(( $(date +%s) - began )) s since the start)"; }

echo "## machine"
echo "$(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(free -g | awk '/Mem:/ {print $2}') GiB, $(uname -r), $(rustc --version)"
echo "load average at the start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "before: $(git rev-parse --short "$BASE") ($(git log -1 --format=%s "$BASE" | cut -c1-60)…)"
echo "after:  $(git rev-parse --short HEAD)$([ -z "$(git status --porcelain --untracked-files=no)" ] || echo ' + uncommitted changes')"

section "builds (release profile, nice -n 10)"
if [ ! -e "$BASE_DIR/src/.git" ]; then
    git worktree add --detach "$BASE_DIR/src" "$BASE" >/dev/null
fi
git -C "$BASE_DIR/src" checkout -q -- Cargo.toml
git -C "$BASE_DIR/src" checkout -q --detach "$BASE"
# The before checkout sits inside this workspace: an empty [workspace] makes it its
# own (an uncommitted edit of the throwaway checkout; it changes no code).
if ! grep -q '^\[workspace\]' "$BASE_DIR/src/Cargo.toml"; then
    printf '\n# scripts/bench_exporter.sh: a workspace of its own\n[workspace]\n' >>"$BASE_DIR/src/Cargo.toml"
fi
build() { # build DIR TARGET_DIR
    (cd "$1" && export CARGO_TARGET_DIR=$2 &&
        nice -n 10 cargo build --release --quiet --lib --bins --examples &&
        nice -n 10 cargo bench --quiet --bench fmu --no-run 2>/dev/null &&
        nice -n 10 cargo run --release --quiet -- package >/dev/null)
}
t0=$(date +%s); build "$BASE_DIR/src" "$BASE_DIR/target"; echo "before: $(( $(date +%s) - t0 )) s"
t0=$(date +%s); build "$ROOT" "$ROOT/target"; echo "after: $(( $(date +%s) - t0 )) s"
if [ -d "$REFERENCE_FMUS" ]; then
    t0=$(date +%s)
    PROFILE=release nice -n 10 scripts/bundle_reference_ports.sh >/dev/null
    echo "the Reference ports (scripts/bundle_reference_ports.sh): $(( $(date +%s) - t0 )) s"
fi
BEFORE=$BASE_DIR/target
AFTER=$ROOT/target

section "(a) instructions per step (valgrind --tool=callgrind, step_cost MODE 110000 minus 10000 steps)"
count() { # count TARGET_DIR MODE STEPS
    valgrind --tool=callgrind --callgrind-out-file=/dev/null "$1/release/examples/step_cost" "$2" "$3" 2>&1 \
        | grep -oP 'Collected : \K[0-9]+'
}
printf '| mode | before | after | after / before |\n|---|---|---|---|\n'
for mode in fmu fmu3 digital digital3; do
    b=$(( ($(count "$BEFORE" $mode 110000) - $(count "$BEFORE" $mode 10000)) / 100000 ))
    a=$(( ($(count "$AFTER" $mode 110000) - $(count "$AFTER" $mode 10000)) / 100000 ))
    printf '| %s | %d | %d | %s |\n' "$mode" "$b" "$a" "$(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.3f", a / b }')"
done

section "(b) criterion, group step (cargo bench --bench fmu -- --warm-up-time 2 --measurement-time 5 '^step/'), before and after alternated"
# The median of each benchmark of the group, from criterion's own estimates.json.
medians() { # medians TARGET_DIR LABEL ROUND
    python3 - "$1/criterion/step" "$2" "$3" <<'EOF'
import json, pathlib, sys
root, label, round_ = pathlib.Path(sys.argv[1]), sys.argv[2], sys.argv[3]
for bench in sorted(root.iterdir()):
    if not (bench / "new" / "estimates.json").exists():
        continue
    title = json.loads((bench / "new" / "benchmark.json").read_text())["function_id"]
    median = json.loads((bench / "new" / "estimates.json").read_text())["median"]["point_estimate"]
    print(f"{round_}\t{label}\t{title}\t{median:.2f}")
EOF
}
criterion_run() { # criterion_run DIR TARGET_DIR
    (cd "$1" && CARGO_TARGET_DIR=$2 cargo bench --quiet --bench fmu -- --warm-up-time 2 --measurement-time 5 '^step/' \
        >/dev/null 2>&1)
}
: >"$OUT/criterion.tsv"
for round in $(seq "$ROUNDS"); do
    criterion_run "$BASE_DIR/src" "$BEFORE"; medians "$BEFORE" before "$round" >>"$OUT/criterion.tsv"
    criterion_run "$ROOT" "$AFTER"; medians "$AFTER" after "$round" >>"$OUT/criterion.tsv"
    echo "round $round done, load average $(cut -d' ' -f1-3 /proc/loadavg)"
done
python3 - "$OUT/criterion.tsv" "$ROUNDS" <<'EOF'
import collections, statistics, sys
rows = [line.rstrip("\n").split("\t") for line in open(sys.argv[1])]
rounds = [str(r) for r in range(1, int(sys.argv[2]) + 1)]
ns = collections.defaultdict(dict)
for round_, label, title, median in rows:
    ns[title][(label, round_)] = float(median)
print("| benchmark (ns) | " + " | ".join(f"before {r} | after {r} | ratio {r}" for r in rounds) + " | median ratio |")
print("|---|" + "---|" * (3 * len(rounds) + 1))
for title, m in ns.items():
    cells, ratios = [], []
    for r in rounds:
        b, a = m.get(("before", r)), m.get(("after", r))
        ratio = a / b if a and b else None
        ratios += [ratio] if ratio else []
        cells += [f"{b:.1f}" if b else "", f"{a:.1f}" if a else "", f"{ratio:.3f}" if ratio else ""]
    overall = f"{statistics.median(ratios):.3f}" if ratios else ""
    print(f"| {title} | " + " | ".join(cells) + f" | {overall} |")
EOF

section "(c) sizes (bytes): the library of cargo build --release, the FMUs of cargo run --release -- package"
printf '| file | before | after | after / before |\n|---|---|---|---|\n'
size_row() { # size_row RELATIVE_PATH
    local b a
    b=$(stat -c %s "$BEFORE/$1" 2>/dev/null || echo 0)
    a=$(stat -c %s "$AFTER/$1" 2>/dev/null || echo 0)
    printf '| %s | %d | %d | %s |\n' "$1" "$b" "$a" \
        "$(awk -v a="$a" -v b="$b" 'BEGIN { if (a && b) printf "%.3f", a / b; else print "—" }')"
}
size_row release/libheli_fmu.so
for f in $( (cd "$AFTER" && ls fmu/*.fmu fmu/*.ssp fmu/fmi3/*.fmu; cd "$BEFORE" && ls fmu/*.fmu fmu/*.ssp fmu/fmi3/*.fmu) 2>/dev/null | sort -u); do
    size_row "$f"
done

section "(d) the Reference ports' doStep beside the Reference FMUs' ($REFERENCE_FMUS), instructions per call"
if [ ! -d "$REFERENCE_FMUS" ]; then
    echo "(no $REFERENCE_FMUS: build the Reference FMUs as BENCHMARKS.md says and set REFERENCE_FMUS)"
else
    # The communication step: the DefaultExperiment's stepSize (fmu_dostep takes it from
    # the description), or where there is none the output interval of the model's default
    # fmpy case (reference/data/cases.json; the same as the stepSize where there is one).
    step_of() { # step_of MODEL EDITION: prints the step, or nothing without a case
        python3 -c 'import json, sys
cases = {c["id"]: c for c in json.load(open("reference/data/cases.json"))["cases"]}
case = cases.get(f"{sys.argv[1]}/fmi{sys.argv[2]}_cs_default")
print(case["output_interval"] if case else "")' "$1" "$2"
    }
    # dostep FMU EDITION STEP: prints "<instructions per call> <calls> <step>", or on
    # failure "failed <the driver's last line>" (and the whole log to $OUT/dostep-*.log).
    dostep() {
        local log collected calls step
        if ! log=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null --toggle-collect="fmi$2DoStep" \
            "$AFTER/release/examples/fmu_dostep" "$1" "$2" "$PORT_STEPS" $3 2>&1); then
            printf '%s\n' "$log" >"$OUT/dostep-$(basename "$(dirname "$1")")-$(basename "$1" .fmu).log"
            echo "failed $(grep -v '^==' <<<"$log" | tail -1)"
            return
        fi
        collected=$(grep -oP 'Collected : \K[0-9]+' <<<"$log")
        calls=$(grep -oP '^[0-9]+(?= doSteps)' <<<"$log")
        step=$(grep -oP 'steps of \K[^ ]+(?= s from)' <<<"$log")
        echo "$(( collected / calls )) $calls $step"
    }
    binary_size() { # binary_size FMU: the bytes of its Linux binary
        unzip -l "$1" | awk '/binaries\/(linux64|x86_64-linux)\/.*\.so$/ { print $1; exit }'
    }
    printf '| model | FMI | step (s) | calls | port | Reference | port / Reference | port .so | Reference .so |\n'
    printf '|---|---|---|---|---|---|---|---|---|\n'
    for edition in 2 3; do
        for fmu in "$AFTER/reference-fmu/$edition.0/"*.fmu; do
            model=$(basename "$fmu" .fmu)
            reference="$REFERENCE_FMUS/$edition.0/$model.fmu"
            [ -e "$reference" ] || continue
            if ! unzip -p "$fmu" modelDescription.xml | grep -q '<CoSimulation'; then
                echo "| $model | $edition.0 | — | — | no Co-Simulation (no doStep) | | | | |"
                continue
            fi
            h=$(step_of "$model" "$edition")
            read -r port calls port_h <<<"$(dostep "$fmu" "$edition" "$h")"
            read -r ref ref_calls ref_h <<<"$(dostep "$reference" "$edition" "$h")"
            if [ "$port" = failed ] || [ "$ref" = failed ]; then
                why="port: $([ "$port" = failed ] && echo "$calls $port_h" || echo ok); Reference: $([ "$ref" = failed ] && echo "$ref_calls $ref_h" || echo ok)"
                echo "| $model | $edition.0 | ${h:-—} | — | not measured ($why) | | | | |"
                continue
            fi
            [ "$port_h" = "$ref_h" ] || port_h="$port_h (Reference: $ref_h)"
            [ "$calls" = "$ref_calls" ] || calls="$calls (Reference: $ref_calls)"
            printf '| %s | %s.0 | %s | %s | %s | %s | %s | %s | %s |\n' "$model" "$edition" "$port_h" "$calls" "$port" "$ref" \
                "$(awk -v a="$port" -v b="$ref" 'BEGIN { printf "%.2f", a / b }')" "$(binary_size "$fmu")" "$(binary_size "$reference")"
        done
    done
fi

echo
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg); $(( $(date +%s) - began )) s in all"

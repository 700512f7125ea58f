#!/usr/bin/env bash
# The campaign cost figures of BENCHMARKS.md (issues 18, 25), in one run. Not a test.
#   scripts/bench_campaign.sh [--runs 2000] [--fmpy-runs 20] [--million] [--base DIR]
# Needs the test venv (.venv with fmpy, dask, distributed) and GNU time (--million).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet --bins
cargo run --release --quiet -- package >/dev/null
exec .venv/bin/python benches/campaign_throughput.py "$@"

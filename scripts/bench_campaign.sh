#!/usr/bin/env bash
# The campaign throughput figures of BENCHMARKS.md (issue 18), in one run. Not a test.
#   scripts/bench_campaign.sh [--max-exp 5] [--fmpy-runs 40] [--runs 2000]
# Needs the test venv (.venv with fmpy, dask, distributed) and GNU time.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet --bins
cargo run --release --quiet -- package >/dev/null
exec .venv/bin/python benches/campaign_throughput.py "$@"

#!/usr/bin/env bash
# Builds and runs the legibility benchmark in a release build (build/bench-font), and the README
# figure. Usage: bash bench/legibility/run.sh [legibility_bench options...]
set -euo pipefail
cd "$(dirname "$0")/../.."
source bench/lib.sh
BUILD=${BUILD:-build/bench-font}
bench_build "$BUILD" legibility_bench -DPENSCRIPT_TORCH=OFF
bench_run "$BUILD/bench/legibility/legibility_bench" "$@"

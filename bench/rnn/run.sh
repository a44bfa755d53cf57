#!/usr/bin/env bash
# Builds the network's benchmark in a release build and runs it (speed, runaway share, CER).
# Usage: bash bench/rnn/run.sh [--model FILE] [--figures docs/images] [--biases 0.25,0.75,1.5]
#        [--sentences N] [--runs R] [--threads T] [--runaway-lines N] [--style S]
#        [--cer-seeds N] [--show-ocr] [--no-ocr]
set -euo pipefail
cd "$(dirname "$0")/../.."
source bench/lib.sh
BUILD=${BUILD:-build/bench-rnn}
bench_build "$BUILD" rnn_bench
OMP_THREAD_LIMIT=1 bench_run "$BUILD/bench/rnn/rnn_bench" "$@"

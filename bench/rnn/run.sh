#!/usr/bin/env bash
# Builds the network's benchmark in a release build and runs it (speed, runaway share, CER).
# Usage: bash bench/rnn/run.sh [--model FILE] [--figures docs/images] [--biases 0.25,0.75,1.5]
#        [--sentences N] [--runs R] [--threads T] [--runaway-lines N] [--style S]
#        [--cer-seeds N] [--show-ocr] [--no-ocr]
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=${BUILD:-build/bench-rnn}
LAUNCHER=()
if command -v ccache >/dev/null; then
  LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPENSCRIPT_FIRMWARE=OFF -DBUILD_TESTING=OFF \
  "${LAUNCHER[@]}" >/dev/null
nice -n 15 cmake --build "$BUILD" --target rnn_bench -j2
OMP_WAIT_POLICY=PASSIVE OMP_THREAD_LIMIT=1 nice -n 15 "$BUILD/bench/rnn/rnn_bench" "$@"

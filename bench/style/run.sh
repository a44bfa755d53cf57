#!/usr/bin/env bash
# Builds the personal-style benchmark in a release build and runs it (docs/training.md).
# Usage: bash bench/style/run.sh [--model FILE] [--corpus DIR] [--writers N] [--sizes 5,10,20]
#        [--eval N] [--steps N] [--figure docs/images/style-adapt.svg] [--no-ocr]
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=${BUILD:-build/bench-rnn}
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPENSCRIPT_FIRMWARE=OFF -DBUILD_TESTING=OFF >/dev/null
cmake --build "$BUILD" --target style_bench -j2
OMP_WAIT_POLICY=PASSIVE "$BUILD/bench/style/style_bench" "$@"

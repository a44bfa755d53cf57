#!/usr/bin/env bash
# Builds the human-likeness benchmark in a release build and runs it: feature distributions and a
# classifier test against the UNIPEN test writers, Tesseract CER on new sentences, runaway lines,
# speed, and with --figures a picture (docs/benchmarks.md, "Human-likeness").
# Usage: bash bench/humanlike/run.sh --models [LABEL=]FILE[,...] [--corpus out/unipen-corpus]
#        [--lines 60] [--seed 1] [--out DIR] [--biases 0.25,0.75,1.5] [--bias 0.75] [--style S]
#        [--figures docs/images] [--no-ocr]
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=${BUILD:-build/bench-humanlike}
LAUNCHER=()
if command -v ccache >/dev/null; then
  LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPENSCRIPT_FIRMWARE=OFF -DBUILD_TESTING=OFF \
  "${LAUNCHER[@]}" >/dev/null
nice -n 15 cmake --build "$BUILD" --target humanlike_bench -j2
OMP_WAIT_POLICY=PASSIVE OMP_THREAD_LIMIT=1 nice -n 15 "$BUILD/bench/humanlike/humanlike_bench" "$@"

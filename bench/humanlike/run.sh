#!/usr/bin/env bash
# Builds the human-likeness benchmark in a release build and runs it: feature distributions and a
# classifier test against the UNIPEN test writers, Tesseract CER on new sentences, runaway lines,
# speed, and with --figures a picture (docs/benchmarks.md, "Human-likeness").
# Usage: bash bench/humanlike/run.sh --models [LABEL=]FILE[,...] [--corpus out/unipen-corpus]
#        [--lines 60] [--seed 1] [--out DIR] [--biases 0.25,0.75,1.5] [--bias 0.75] [--style S]
#        [--figures docs/images] [--no-ocr]
set -euo pipefail
cd "$(dirname "$0")/../.."
source bench/lib.sh
BUILD=${BUILD:-build/bench-humanlike}
bench_build "$BUILD" humanlike_bench
OMP_THREAD_LIMIT=1 bench_run "$BUILD/bench/humanlike/humanlike_bench" "$@"

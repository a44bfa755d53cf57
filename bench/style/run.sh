#!/usr/bin/env bash
# Builds the personal-style benchmark in a release build and runs it (docs/training.md).
# Usage: bash bench/style/run.sh [--heldout-font] [--corpus DIR] [--split valid|test]
#        [--model FILE] [--baseline FILE] [--writers N] [--sizes 5,10,20] [--eval N]
#        [--style-steps N] [--style-lr X] [--figure docs/images/style-real-writers.svg] [--no-ocr]
#        (style_bench.cpp lists every option)
# --corpus defaults to out/unipen-corpus (`penscript corpus --unipen DIR -o out/unipen-corpus`).
# --split valid measures the tuning writers (choose settings there), test the evaluation writers
# (report those, with the settings fixed).
# --heldout-font: the writers are those of a corpus written in EMS Society, a stroke font the
# shipped network never saw (bench/style/heldout/data/fonts, not in data/fonts, so never in
# `penscript corpus`'s pretraining data).
set -euo pipefail
cd "$(dirname "$0")/../.."
source bench/lib.sh
BUILD=${BUILD:-build/bench-style}
args=()
heldout=0
corpus=0
for a in "$@"; do
  if [ "$a" = --heldout-font ]; then heldout=1; else args+=("$a"); fi
  if [ "$a" = --corpus ]; then corpus=1; fi
done
if [ "$heldout" = 1 ]; then
  bench_build "$BUILD" "style_bench penscript"
  # 40 writers of the unseen font, 4 of them held out (about 50 lines each); deterministic.
  PENSCRIPT_DATA="$PWD/bench/style/heldout" "$BUILD/penscript" corpus -o "$BUILD/heldout-corpus" \
    --fonts EMSSociety --writers 40 --lines 2000 --seed 3
  args=(--corpus "$BUILD/heldout-corpus" "${args[@]}")
else
  bench_build "$BUILD" style_bench
  if [ "$corpus" = 0 ]; then args=(--corpus out/unipen-corpus "${args[@]}"); fi
fi
bench_run "$BUILD/bench/style/style_bench" "${args[@]}"

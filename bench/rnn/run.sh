#!/usr/bin/env bash
# Builds the network's benchmark in a release build and runs it (speed, runaway share, CER).
# Usage: bash bench/rnn/run.sh [--model FILE] [--figures docs/images] [--biases 0.25,0.75,1.5]
#        [--sentences N] [--runs R] [--threads T] [--runaway-lines N] [--style S]
#        [--cer-seeds N] [--show-ocr] [--no-ocr] [--speed-only]
#        [--baseline-commit SHA]
# --baseline-commit SHA: the sampler's speed against the one at SHA instead. That commit is checked
# out in a git worktree ($BUILD-baseline/src, kept for the next run; `git worktree remove` it when
# done) and its rnn_bench built in release; then the two benchmarks' speed parts run in turn, R
# times each (--runs, default 3), so a burst of load on a shared machine hits both. Compare the
# CPU columns: wall time mostly measures the other processes.
set -euo pipefail
cd "$(dirname "$0")/../.."
source bench/lib.sh
BUILD=${BUILD:-build/bench-rnn}
baseline="" runs=3 args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --baseline-commit)
      [ $# -ge 2 ] || { echo "run.sh: --baseline-commit needs a commit" >&2; exit 2; }
      baseline=$2; shift 2 ;;
    --runs)
      [ $# -ge 2 ] || { echo "run.sh: --runs needs a number" >&2; exit 2; }
      runs=$2; args+=("$1" "$2"); shift 2 ;;
    *) args+=("$1"); shift ;;
  esac
done

run_bench() {
  OMP_THREAD_LIMIT=1 bench_run "$@"
}

bench_build "$BUILD" rnn_bench
if [ -z "$baseline" ]; then
  run_bench "$BUILD/bench/rnn/rnn_bench" "${args[@]}"
  exit
fi

sha=$(git rev-parse --verify "$baseline^{commit}") || { echo "run.sh: no commit $baseline" >&2; exit 2; }
src="$BUILD-baseline/src"
if [ -e "$src" ]; then
  git -C "$src" checkout --quiet --detach "$sha"
else
  git worktree add --detach "$src" "$sha"
fi
(out=$(pwd)/$BUILD-baseline/build && cd "$src" && bench_build "$out" rnn_bench)
base_args=(--no-ocr --runaway-lines 1 --biases 1)  # an rnn_bench without --speed-only
usage=$("$BUILD-baseline/build/bench/rnn/rnn_bench" --help 2>&1 || true)
if [[ $usage == *--speed-only* ]]; then
  base_args=(--speed-only)
fi
# Each run one of each, best of one inside; the model is the same file for both (--model or the
# shipped one of this tree).
model=$(pwd)/models/handwriting.psrnn
for ((i = 0; i < ${#args[@]}; ++i)); do
  [ "${args[$i]}" = --model ] && model=${args[$((i + 1))]}
done
log=$(mktemp -d)
trap 'rm -rf "$log"' EXIT
for ((r = 1; r <= runs; ++r)); do
  echo "== run $r: this tree"
  run_bench "$BUILD/bench/rnn/rnn_bench" --model "$model" --speed-only --runs 1 | tee -a "$log/now"
  echo "== run $r: baseline $sha"
  run_bench "$BUILD-baseline/build/bench/rnn/rnn_bench" --model "$model" "${base_args[@]}" \
    --runs 1 | tee -a "$log/base"
done
# The best CPU ms per character of each side, when both print the summary line.
best() { awk '/^speed cpu_ms_per_char/ { split($3, l, "="); split($4, p, "=");
  lv = l[2] + 0; pv = p[2] + 0; if (!n++ || lv < bl) bl = lv; if (n == 1 || pv < bp) bp = pv }
  END { if (n) print bl, bp }' "$1"; }
read -r now_line now_page <<<"$(best "$log/now")"
read -r base_line base_page <<<"$(best "$log/base")" || true
if [ -n "${base_line:-}" ]; then
  awk -v a="$now_line" -v b="$base_line" -v c="$now_page" -v d="$base_page" 'BEGIN {
    printf "\n| CPU ms/char, best of the runs | this tree | baseline | speed-up |\n|---|---:|---:|---:|\n"
    printf "| one line, 1 thread | %.3f | %.3f | %.2fx |\n", a, b, b / a
    printf "| 30 lines | %.3f | %.3f | %.2fx |\n", c, d, d / c }'
else
  echo "(the baseline prints no summary line: compare its ms/char CPU column with this tree's)"
fi

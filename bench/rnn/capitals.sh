#!/usr/bin/env bash
# Tesseract CER on lines of capitals (bench/rnn/capital_lines.txt: ten shop signs and notes of
# our own, in no training text), seeds 1-3, one line at a time as `penscript synth` writes it
# (docs/benchmarks.md, "Lines of capitals").
#   bash bench/rnn/capitals.sh MODEL.psrnn [BIAS]     a network (its .style.json beside it, if any)
#   bash bench/rnn/capitals.sh font [BIAS]            the font engine
# Needs a release build (build/release/penscript), rsvg-convert and tesseract.
set -euo pipefail
cd "$(dirname "$0")/../.."
MODEL=${1:?usage: bench/rnn/capitals.sh MODEL.psrnn|font [BIAS]}
BIAS=${2:-1.5}
PENSCRIPT=${PENSCRIPT:-build/release/penscript}
for tool in rsvg-convert tesseract; do
  command -v "$tool" >/dev/null || { echo "capitals.sh: $tool is missing" >&2; exit 1; }
done
[ -x "$PENSCRIPT" ] || bash scripts/build.sh
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
ENGINE=(--engine rnn)
[ "$MODEL" = font ] && ENGINE=(--engine font)
for seed in 1 2 3; do
  i=0
  while read -r line; do
    i=$((i + 1))
    if ! said=$(PENSCRIPT_MODEL=$([ "$MODEL" = font ] || echo "$MODEL") OMP_NUM_THREADS=1 \
      "$PENSCRIPT" synth "${ENGINE[@]}" --seed "$seed" --bias "$BIAS" -o "$OUT/$seed-$i.svg" "$line" 2>&1); then
      echo "$said" >&2
      exit 1
    fi
    rsvg-convert -b white -h 160 "$OUT/$seed-$i.svg" -o "$OUT/$seed-$i.png"
    tesseract "$OUT/$seed-$i.png" - --psm 7 2>/dev/null | head -1 >"$OUT/$seed-$i.txt"
  done <bench/rnn/capital_lines.txt
done
python3 - "$OUT" <<'P'
import sys
out = sys.argv[1]
lines = [l for l in open("bench/rnn/capital_lines.txt").read().split("\n") if l]

def distance(a, b):
    row = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        prev, row[0] = row[0], i
        for j, cb in enumerate(b, 1):
            prev, row[j] = row[j], min(row[j] + 1, row[j - 1] + 1, prev + (ca != cb))
    return row[len(b)]

errors = chars = 0
for seed in (1, 2, 3):
    for i, line in enumerate(lines, 1):
        read = open(f"{out}/{seed}-{i}.txt").read().strip()
        errors += distance(read, line)
        chars += len(line)
print(f"Tesseract CER on {3 * len(lines)} lines of capitals: {100 * errors / chars:.1f} %")
P

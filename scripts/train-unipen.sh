#!/usr/bin/env bash
# Trains the handwriting network on people's handwriting (UNIPEN), or resumes that training from
# its checkpoint: the recipe of models/unipen/ (docs/training.md, "Training on UNIPEN").
#
#   bash scripts/train-unipen.sh /path/to/unipen-train_r01_v07 [STEPS]
#
# The corpus is made once (out/unipen-corpus, deterministic from the code and the seed); the first
# run warm-starts from the font-trained network, every later run resumes exactly from
# models/unipen/handwriting.psrnn.ckpt. It checkpoints every 3 minutes, so stopping it (Ctrl-C,
# the end of a session) loses at most that. Commit the model, checkpoint and log to keep them.
#
#   STYLE_SIZE=16 bash scripts/train-unipen.sh /path/to/unipen-train_r01_v07
#
# learns a style vector of 16 numbers per training writer (docs/training.md, "Per-writer style
# vectors"). When the checkpoint has no style inputs yet, that run moves the model, checkpoint and
# log aside into models/unipen/before-style/ and warm-starts from that model, widened with zero
# columns (the same function at step 0), into the same paths; every later run resumes as before.
set -euo pipefail
cd "$(dirname "$0")/.."
UNIPEN=${1:?usage: scripts/train-unipen.sh UNIPEN_DIR [STEPS]}
STEPS=${2:-100000}
CORPUS=${PENSCRIPT_UNIPEN_CORPUS:-out/unipen-corpus}
MODEL=models/unipen/handwriting.psrnn
WARM_START=models/font-trained/handwriting.psrnn

[ -x build/release/penscript ] && [ -x build/release/penscript-torch ] || bash scripts/build.sh
PENSCRIPT=build/release/penscript
if [ ! -f "$CORPUS/meta.json" ]; then
  "$PENSCRIPT" corpus --unipen "$UNIPEN" -o "$CORPUS" --seed 1 --sheet "$CORPUS/sheets"
fi
mkdir -p "$(dirname "$MODEL")"
STYLE_SIZE=${STYLE_SIZE:-0}
# Whether a network file has style inputs: its JSON header (nlohmann, keys sorted) says "style":S.
has_style() { head -c 1048576 "$1" | grep -aq '"style":[1-9]'; }
ASIDE=$(dirname "$MODEL")/before-style
if [ -f "$MODEL.ckpt" ] && { [ "$STYLE_SIZE" -eq 0 ] || has_style "$MODEL.ckpt"; }; then
  START=(--resume)
elif [ -f "$MODEL.ckpt" ]; then
  if [ -e "$ASIDE" ]; then
    echo "$ASIDE exists: a switch to style vectors was begun before; move it away first" >&2
    exit 1
  fi
  mkdir -p "$ASIDE"
  for f in "$MODEL" "$MODEL.ckpt" "$MODEL.log.csv"; do
    if [ -e "$f" ]; then mv "$f" "$ASIDE/"; fi
  done
  FROM="$ASIDE/$(basename "$MODEL")"
  [ -f "$FROM" ] || FROM="$FROM.ckpt"  # the checkpoint holds the same weights
  echo "moved the run without style inputs to $ASIDE; warm start with style vectors of $STYLE_SIZE"
  START=(--init "$FROM" --style-size "$STYLE_SIZE")
elif [ -f "$ASIDE/$(basename "$MODEL")" ]; then
  # The switch was begun and stopped before its first checkpoint: begin it again.
  [ "$STYLE_SIZE" -gt 0 ] || STYLE_SIZE=16
  START=(--init "$ASIDE/$(basename "$MODEL")" --style-size "$STYLE_SIZE")
elif [ "$STYLE_SIZE" -gt 0 ]; then
  START=(--init "$WARM_START" --style-size "$STYLE_SIZE")
else
  START=(--init "$WARM_START")
fi
# One thread: on two shared cores OpenMP's spinning workers cost more than they give.
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
exec "$PENSCRIPT" train --corpus "$CORPUS" -o "$MODEL" --checkpoint "$MODEL.ckpt" \
  --log "$MODEL.log.csv" "${START[@]}" --steps "$STEPS" --batch 16 --seed 1 \
  --lr 0.0003 --lr-from 10000:0.0001 --lr-from 17000:0.00003 --clip 3 --threads 1 --checkpoint-minutes 3 --validate-every 200 --valid-lines 256 \
  --spacing 0 --max-points 800 --max-chars 64

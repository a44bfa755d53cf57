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
set -euo pipefail
cd "$(dirname "$0")/.."
UNIPEN=${1:?usage: scripts/train-unipen.sh UNIPEN_DIR [STEPS]}
STEPS=${2:-100000}
CORPUS=${PENSCRIPT_UNIPEN_CORPUS:-out/unipen-corpus}
MODEL=models/unipen/handwriting.psrnn
WARM_START=models/handwriting.psrnn

[ -x build/release/penscript ] && [ -x build/release/penscript-torch ] || bash scripts/build.sh
PENSCRIPT=build/release/penscript
if [ ! -f "$CORPUS/meta.json" ]; then
  "$PENSCRIPT" corpus --unipen "$UNIPEN" -o "$CORPUS" --seed 1 --sheet "$CORPUS/sheets"
fi
mkdir -p "$(dirname "$MODEL")"
if [ -f "$MODEL.ckpt" ]; then START=(--resume); else START=(--init "$WARM_START"); fi
# One thread: on two shared cores OpenMP's spinning workers cost more than they give.
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
exec "$PENSCRIPT" train --corpus "$CORPUS" -o "$MODEL" --checkpoint "$MODEL.ckpt" \
  --log "$MODEL.log.csv" "${START[@]}" --steps "$STEPS" --batch 16 --seed 1 \
  --lr 0.0003 --clip 3 --threads 1 --checkpoint-minutes 3 --validate-every 200 --valid-lines 256 \
  --spacing 0 --max-points 800 --max-chars 64

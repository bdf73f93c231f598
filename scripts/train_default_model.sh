#!/usr/bin/env bash
# The recipe of the default model (cpu preset) on the v2 data: 500 procedural hairstyles of today's
# generator and bust (seed 2027) → each and its mirror image in 12 random poses at the cpu preset
# (12,000 training pairs, split 80/10/10 by hairstyle), orientation maps with the quadrature
# estimator, one iteration, the mask filled with σ = 4 px (docs/orient.md) → WGAN-GP + content/style
# training from scratch → test-split metrics. models/README.md says which recipe the shipped
# models/hairgan-cpu.pt was trained with.
#
# Every step is resumable and runs in pieces: run the script again after an interruption and it
# continues (complete hairstyles and samples are skipped, shards already merged are kept, training
# resumes from the newest checkpoint). Data generation runs in 8 shards, each finished before the next.
#
# Usage: bash scripts/train_default_model.sh [WORK_DIR] [ITERATIONS] [FINE_TUNE_FROM]
#   WORK_DIR    where hairstyles, pairs and the run go (default: data/v2; about 20 GB)
#   ITERATIONS  total generator steps (default 10000; raise it and rerun to train longer)
#   FINE_TUNE_FROM  from this step on, train at a third of the paper's learning rates (default 4000:
#               at the full rates the v1 run's validation IoU wandered 0.59–0.71 and rose to 0.76
#               within 500 fine-tuning steps). Rerun past that step and it resumes at the lower rates.
# Environment: HAIRGAN (binary, default build/hairgan), HAIRGAN_DEVICE (cpu or cuda),
#   HAIRGAN_COUNT (hairstyles, default 500), HAIRGAN_STAGE (data: stop after the data; all: default),
#   HAIRGAN_SHARDS (which of the 8 shards to make, default "1 2 3 4 5 6 7 8"; fewer give a partial
#   dataset over every hairstyle, e.g. "1" = 1,500 pairs, each hairstyle and its mirror in 3 poses),
#   HAIRGAN_INIT (a generator model file to fine-tune instead of training from scratch).
# About 1 s per pair (3.3 h for the data) and 1.3 s per step (batch 4) on a 2-core CPU; a GPU trains
# with HAIRGAN_DEVICE=cuda. Run it at low priority when sharing the machine: nice -n 19 bash ...
set -euo pipefail
cd "$(dirname "$0")/.."
work="${1:-data/v2}"
iterations="${2:-10000}"
fine_tune_from="${3:-4000}"
hg="${HAIRGAN:-build/hairgan}"
device="${HAIRGAN_DEVICE:-cpu}"
count="${HAIRGAN_COUNT:-500}"
stage="${HAIRGAN_STAGE:-all}"
shards=8
[ -x "$hg" ] || { echo "train_default_model: $hg not built; run bash scripts/setup.sh first" >&2; exit 1; }
mkdir -p "$work"

# The hairstyles (about 10 min; an interrupted run keeps the hairstyles it finished).
if [ ! -f "$work/hairstyles/manifest.json" ]; then
  "$hg" hairstyles --count "$count" --seed 2027 -o "$work/hairstyles"
fi

selected="${HAIRGAN_SHARDS:-$(seq -s ' ' 1 "$shards")}"
partial=()
[ "$(wc -w <<<"$selected")" -lt "$shards" ] && partial=(--partial)
for i in $selected; do
  "$hg" dataset --hairstyles "$work/hairstyles" --preset cpu --poses 12 --seed 2027 -o "$work/pairs" \
    --quadrature --mask-fill 4 --min-iterations 1 --max-iterations 1 \
    --shard "$i/$shards" --previews 24  # complete samples are skipped
done
"$hg" dataset merge "$work/pairs" "${partial[@]}"
[ "$stage" = data ] && { echo "train_default_model: data ready in $work/pairs"; exit 0; }

train() {  # train ITERATIONS [extra options]
  local until="$1"; shift
  local resume=()
  if [ -d "$work/run/checkpoints" ] && [ -n "$(ls -A "$work/run/checkpoints" 2>/dev/null)" ]; then
    resume=(--resume)
  elif [ -n "${HAIRGAN_INIT:-}" ]; then
    resume=(--init-generator "$HAIRGAN_INIT")
  fi
  "$hg" train --data "$work/pairs" --preset cpu -o "$work/run" --iterations "$until" \
    --device "$device" --validate-every 250 --validation-samples 48 --checkpoint-every 250 \
    "${resume[@]}" "$@"
}
newest_step() {
  { ls "$work/run/checkpoints" 2>/dev/null || true; } | sed -n 's/^step_0*\([0-9][0-9]*\)\.pt$/\1/p' | sort -n | tail -1
}
step="$(newest_step || true)"
if [ "${step:-0}" -lt "$fine_tune_from" ]; then train "$(( iterations < fine_tune_from ? iterations : fine_tune_from ))"; fi
if [ "$iterations" -gt "$fine_tune_from" ]; then train "$iterations" --lr-d 1e-4 --lr-g 3e-5; fi
"$hg" evaluate --model "$work/run/best_model.pt" --data "$work/pairs" --split test \
  --json "$work/run/test_metrics.json"
echo "train_default_model: best generator $work/run/best_model.pt (copy it to models/hairgan-cpu.pt)"

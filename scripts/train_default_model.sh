#!/usr/bin/env bash
# The recipe of the shipped default model (models/hairgan-cpu.pt, see models/README.md):
#   300 procedural hairstyles (seed 2026) → each and its mirror image in 12 random poses at the cpu
#   preset (7,200 training pairs, split 80/10/10 by hairstyle) → WGAN-GP + content/style training
#   → test-split metrics. Every step is resumable: run the script again after an interruption and it
#   continues (complete samples are skipped, training resumes from the newest checkpoint).
# Usage: bash scripts/train_default_model.sh [WORK_DIR] [ITERATIONS] [FINE_TUNE_FROM]
#   WORK_DIR    where hairstyles, pairs and the run go (default: data/default; about 12 GB)
#   ITERATIONS  total generator steps (default 10000; raise it and rerun to train longer)
#   FINE_TUNE_FROM  from this step on, train at a third of the paper's learning rates (default 4015,
#               as the shipped model; its validation IoU wandered 0.59–0.71 at the full rates and
#               reached 0.76 within 500 fine-tuning steps). Rerun past that step and it resumes at
#               the lower rates.
# About 2 h for the data and 1.3 s per step (batch 4) on a 2-core CPU; a GPU trains with
# HAIRGAN_DEVICE=cuda.
set -euo pipefail
cd "$(dirname "$0")/.."
work="${1:-data/default}"
iterations="${2:-10000}"
hg="${HAIRGAN:-build/hairgan}"
device="${HAIRGAN_DEVICE:-cpu}"
[ -x "$hg" ] || { echo "train_default_model: $hg not built; run bash scripts/setup.sh first" >&2; exit 1; }
mkdir -p "$work"

[ -f "$work/hairstyles/manifest.json" ] || "$hg" hairstyles --count 300 --seed 2026 -o "$work/hairstyles"
for i in 1 2 3 4; do
  "$hg" dataset --hairstyles "$work/hairstyles" --preset cpu --poses 12 --seed 2026 -o "$work/pairs" \
    --shard "$i/4" --previews 24
done
"$hg" dataset merge "$work/pairs"

fine_tune_from="${3:-4015}"
train() {  # train ITERATIONS [extra options]
  local until="$1"; shift
  local resume=()
  [ -d "$work/run/checkpoints" ] && [ -n "$(ls -A "$work/run/checkpoints" 2>/dev/null)" ] && resume=(--resume)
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

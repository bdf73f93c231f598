#!/usr/bin/env bash
# The synthetic round trip without the network, end to end on the CPU (the photo → 3D path is
# `hairgan reconstruct PHOTO`, README):
#   procedural hairstyle → render → orientation maps → voxelised orientation volume → strands
#   synthesised back from the volume → strand files (.data .hair .usda .ply) + previews.
# Usage: bash scripts/demo.sh [OUT_DIR]   (default out/demo); about a minute on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/demo}"
hg="${HAIRGAN:-build/hairgan}"
[ -x "$hg" ] || { echo "demo: $hg not built; run bash scripts/setup.sh first" >&2; exit 1; }
mkdir -p "$out"
"$hg" hairstyles --count 1 --seed 7 --family shoulder_length -o "$out/hairstyles"
style="$out/hairstyles/$(ls "$out/hairstyles" | grep '\.data$' | head -n 1)"
"$hg" info "$style"
"$hg" render "$style" -o "$out/original_views.png" --views front,left,back,right --size 512 --seed 3
"$hg" voxelize "$style" --preset cpu -o "$out/volume.npy" --vdb "$out/volume.vdb"
"$hg" synthesize --volume "$out/volume.npy" -o "$out/strands" --strands 10000 --points 100 \
  --formats data,hair,usda,ply --rough-shape
echo "demo: wrote $out (original_views.png, volume.npy/.vdb, strands/: hair files + previews)"

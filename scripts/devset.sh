#!/usr/bin/env bash
# Copies the development set's photos (tests/data/hair_masks/README.md) out of the Debian packages
# that scripts/setup.sh installs into one folder, under the names their references expect, and says
# how to measure the automatic hair mask on them.
# Usage: bash scripts/devset.sh OUT_DIR
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:?usage: bash scripts/devset.sh OUT_DIR}"
mkdir -p "$out"
field() { sed -n "s/^  \"$1\": \"\(.*\)\",\$/\1/p" "$2"; }
n=0
for ref in tests/data/hair_masks/*.json; do
  photo="$(field photo "$ref")" path="$(field path "$ref")" package="$(field package "$ref")"
  [ -n "$photo" ] && [ -n "$path" ] || { echo "devset: $ref: no photo or path field" >&2; exit 1; }
  [ -f "$path" ] || { echo "devset: $path missing: install $package (bash scripts/setup.sh)" >&2; exit 1; }
  cp "$path" "$out/$photo"
  n=$((n + 1))
done
echo "devset: $n photos in $out; measure with:"
echo "  build/hairgan evaluate-masks --photos $out --masks tests/data/hair_masks"

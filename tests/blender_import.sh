#!/usr/bin/env bash
# hairgan's output in a real Blender (Debian's blender, installed by scripts/setup.sh), headless:
#  - the default OBJ of `hairgan convert` imports with Blender's default OBJ importer with all its
#    vertices and edges (counts exact, positions within 1e-5 m);
#  - scripts/blender_import_hair.py makes, from a .data and from a .hair file, one Curves object with
#    as many curves and points as the file, points within 1e-5 m of the file's after the y-up → z-up
#    conversion (x, y, z) → (x, −z, y), the widths as radii, parented to the imported bust (whose
#    vertices get the same conversion), saved in a .blend and read back from it;
#  - a truncated strand file makes the script exit with status 1 and a message naming the file.
# The checks run in Blender: tests/blender_check_import.py.
# Usage: blender_import.sh HAIRGAN_BINARY SOURCE_DIR   (HAIRGAN_BLENDER: the blender to run)
set -uo pipefail
hg="$1"
src="$2"
blender="${HAIRGAN_BLENDER:-blender}"
if ! command -v "$blender" >/dev/null; then
  echo "FAIL: $blender not found (bash scripts/setup.sh installs it)"
  exit 1
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }

run_blender() {  # run_blender LOG ARGS...: headless, factory settings, exit 1 on a Python error
  local log="$1"
  shift
  "$blender" --background --factory-startup --python-exit-code 1 "$@" >"$log" 2>&1
}
import_hair() {  # import_hair NAME HAIR_FILE OPTIONS...: the script under test into NAME.blend
  local name="$1" hair="$2"
  shift 2
  if ! run_blender "$tmp/$name.log" --python "$src/scripts/blender_import_hair.py" -- "$hair" \
    --bust "$tmp/bust.obj" --empty-scene --save "$tmp/$name.blend" "$@"; then
    fail "import $name:"; cat "$tmp/$name.log"
  fi
  grep 'blender_import_hair: ' "$tmp/$name.log"
}

# A small hairstyle on the procedural bust plus two 1-point "no hair" strands (first and last),
# which every drawn form leaves out; its default OBJ and .hair (with a segments array, as the
# lengths differ), and the bust.
"$hg" hairstyles --count 1 --seed 5 --strands 400 --points 25 --no-preview -o "$tmp/hs" >/dev/null ||
  exit 1
python3 - "$(ls "$tmp"/hs/*.data | head -n 1)" "$tmp/style.data" <<'EOF' || exit 1
import struct, sys
data = open(sys.argv[1], "rb").read()
root = struct.pack("<i3f", 1, 0.0, 1.9, 0.0)
count = struct.pack("<i", struct.unpack_from("<i", data)[0] + 2)
open(sys.argv[2], "wb").write(count + root + data[4:] + root)
EOF
style="$tmp/style.data"
"$hg" convert "$style" "$tmp/hair.obj" >/dev/null || exit 1
"$hg" convert "$style" "$tmp/hair.hair" >/dev/null || exit 1
"$hg" bust -o "$tmp/bust.obj" --mesh-resolution 0.01 >/dev/null || exit 1
"$hg" info "$style" | sed -n 3,4p

import_hair data "$style"                           # .data: default width 1e-4 m (radius 5e-5)
import_hair hair "$tmp/hair.hair" --tip-width 2e-5  # .hair: root from its thickness 1e-4
for name in data hair; do
  grep -q ': 400 strands, 10000 points (2 strands with < 2 points left out)' "$tmp/$name.log" ||
    fail "import $name: not 400 strands and 10000 points with 2 left out"
done
if ! run_blender "$tmp/check.log" --python "$src/tests/blender_check_import.py" -- \
  --obj "$tmp/hair.obj" --bust "$tmp/bust.obj" \
  --blend "$tmp/data.blend" 5e-5 5e-5 --blend "$tmp/hair.blend" 5e-5 1e-5; then
  fail "checks in Blender:"
fi
grep -E '^(ok|FAIL)' "$tmp/check.log"
grep -q '^ok default OBJ' "$tmp/check.log" || { fail "no OBJ check ran"; cat "$tmp/check.log"; }
[ "$(grep -c '^ok .*\.blend' "$tmp/check.log")" = 2 ] || fail "not both .blend files checked"

# A truncated file: exit status 1, the file named, nothing saved.
head -c 1000 "$style" >"$tmp/truncated.data"
if run_blender "$tmp/truncated.log" --python "$src/scripts/blender_import_hair.py" -- \
  "$tmp/truncated.data" --save "$tmp/truncated.blend"; then
  fail "truncated file: exit status 0"
fi
grep -q "error: $tmp/truncated.data: byte" "$tmp/truncated.log" ||
  { fail "truncated file: no message naming it:"; cat "$tmp/truncated.log"; }
[ ! -e "$tmp/truncated.blend" ] || fail "truncated file: a .blend was saved"

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "all Blender checks passed"

#!/usr/bin/env bash
# `hairgan reconstruct` on two development-set photos from the Debian packages that setup installs
# (tests/data/hair_masks/README.md): facereg.jpg (200 x 200, a 63-px face found by up-sampling)
# and grace_hopper.jpg (a cap: the headwear warning on stdout and in report.json). Each must exit 0
# and write mask.png, person.png and report.json with a "warnings" list.
# Usage: reconstruct_devset.sh HAIRGAN_BINARY
set -uo pipefail
hg="$1"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
run() {  # run NAME PHOTO
  local name="$1" photo="$2"
  [ -f "$photo" ] || { fail "$photo missing: bash scripts/setup.sh"; return; }
  "$hg" reconstruct --quiet "$photo" -o "$tmp/$name" >"$tmp/$name.stdout" 2>"$tmp/$name.stderr" ||
    { fail "$name: exit status $?"; cat "$tmp/$name.stderr"; return; }
  for f in mask.png person.png report.json; do
    [ -s "$tmp/$name/$f" ] || fail "$name: no $f"
  done
  grep -q '"warnings"' "$tmp/$name/report.json" || fail "$name: report.json has no warnings list"
}
run facereg /usr/share/doc/opencv-doc/opencv4/html/facereg.jpg
run grace_hopper /usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg
grep -q "^warning: headwear suspected" "$tmp/grace_hopper.stdout" ||
  fail "grace_hopper: no headwear warning on stdout"
grep -q "headwear suspected" "$tmp/grace_hopper/report.json" ||
  fail "grace_hopper: no headwear warning in report.json"
[ "$failures" -eq 0 ] && echo "reconstruct_devset: all passed"
exit $((failures > 0))

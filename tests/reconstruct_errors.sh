#!/usr/bin/env bash
# Error cases of `hairgan reconstruct` (no face, unreadable / truncated image, a folder as the
# photo, a picture over the pixel limit, image too small, mask of the wrong size, missing model):
# each must print a clear message naming the file, exit with status 1 and leave no output folder
# behind. Then the other commands that read a file, given a folder or garbage.
# Usage: reconstruct_errors.sh HAIRGAN_BINARY EXAMPLE_PHOTO
set -uo pipefail
hg="$1"
photo="$2"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
failures=0

# expect_error NAME MODEL|NONE MESSAGE_FRAGMENT ARGS...: runs reconstruct into $tmp/out_NAME
# (MODEL: with --model of the tiny test model).
expect_error() {
  local name="$1" fragment="$3"
  local args=()
  [ "$2" = MODEL ] && args=(--model "$model")
  shift 3
  local out="$tmp/out_$name"
  "$hg" reconstruct --quiet -o "$out" "${args[@]}" "$@" >"$tmp/$name.stdout" 2>"$tmp/$name.stderr"
  local rc=$?
  if [ "$rc" -ne 1 ]; then
    echo "FAIL $name: exit status $rc, expected 1"; failures=$((failures + 1))
  fi
  if ! grep -qF -- "$fragment" "$tmp/$name.stderr"; then
    echo "FAIL $name: stderr lacks '$fragment':"; cat "$tmp/$name.stderr"; failures=$((failures + 1))
  fi
  if [ -e "$out" ] || ls -a "$tmp" | grep -q partial; then
    echo "FAIL $name: output left behind"; ls -la "$tmp"; failures=$((failures + 1))
  fi
  echo "ok $name: $(head -c 300 "$tmp/$name.stderr" | tr '\n' ' ')"
}

# Pictures made by hairgan itself: strands without a bust (no face), a tiny one, a wrong-size mask.
"$hg" hairstyles --count 1 --seed 3 --strands 300 --points 20 --no-preview -o "$tmp/hs" >/dev/null 2>&1
style="$(ls "$tmp"/hs/*.data | head -n 1)"
"$hg" render "$style" --views front --no-bust --size 256 -o "$tmp/no_face.png" >/dev/null
"$hg" render "$style" --views front --size 40 -o "$tmp/small.png" >/dev/null
"$hg" render "$style" --views front --size 100 -o "$tmp/mask_100.png" >/dev/null
head -c 2000 "$photo" >"$tmp/truncated.png"
# A tiny-preset generator (one training step): the cases after the model check need one.
"$hg" dataset --hairstyles "$tmp/hs" --preset tiny --poses 1 --no-mirror --val 0 --test 0 -o "$tmp/ds" \
  --quiet >/dev/null 2>&1
"$hg" train --data "$tmp/ds" --preset tiny --iterations 1 --batch 1 --validate-every 0 --quiet \
  -o "$tmp/run" >/dev/null 2>&1
model="$tmp/run/model.pt"
[ -f "$model" ] || { echo "FAIL: could not train the tiny test model"; exit 1; }
echo "not an image" >"$tmp/text.jpg"
mkdir "$tmp/a_folder"
# A PNG whose header claims 100000 x 100000 pixels (over the 100 million limit): bytes 16-23 of IHDR.
{ head -c 16 "$tmp/small.png"; printf '\x00\x01\x86\xa0\x00\x01\x86\xa0'
  tail -c +25 "$tmp/small.png"; } >"$tmp/huge.png"

expect_error no_face MODEL "no face found in $tmp/no_face.png" "$tmp/no_face.png"
expect_error truncated MODEL "$tmp/truncated.png" "$tmp/truncated.png"
expect_error not_an_image MODEL "$tmp/text.jpg" "$tmp/text.jpg"
expect_error missing_photo MODEL "$tmp/missing.jpg" "$tmp/missing.jpg"
expect_error folder MODEL "$tmp/a_folder: is a folder, not a file" "$tmp/a_folder"
expect_error huge MODEL \
  "$tmp/huge.png: PNG picture of 100000 x 100000 pixels is larger than hairgan's limit" \
  "$tmp/huge.png"
expect_error too_small MODEL "$tmp/small.png" "$tmp/small.png"
expect_error mask_size MODEL "$tmp/mask_100.png" --mask "$tmp/mask_100.png" "$photo"
expect_error missing_model NONE "model file not found: $tmp/none.pt" --model "$tmp/none.pt" "$photo"

# expect_command_error NAME MESSAGE_FRAGMENT ARGS...: `hairgan ARGS` must exit 1 and say MESSAGE.
expect_command_error() {
  local name="$1" fragment="$2"
  shift 2
  "$hg" "$@" >"$tmp/$name.stdout" 2>"$tmp/$name.stderr"
  local rc=$?
  if [ "$rc" -ne 1 ] || ! grep -qF -- "$fragment" "$tmp/$name.stderr"; then
    echo "FAIL $name: exit status $rc, stderr lacks '$fragment':"; cat "$tmp/$name.stderr"
    failures=$((failures + 1))
    return
  fi
  echo "ok $name: $(head -c 300 "$tmp/$name.stderr" | tr '\n' ' ')"
}
folder="$tmp/a_folder"
is_folder="$folder: is a folder, not a file"
echo "garbage" >"$tmp/garbage.data"
echo "garbage" >"$tmp/garbage.npy"
expect_command_error info_folder "$is_folder" info "$folder"
expect_command_error info_garbage "$tmp/garbage.data: byte 0: strand count" info "$tmp/garbage.data"
expect_command_error convert_folder "$is_folder" convert "$folder" "$tmp/c.ply"
expect_command_error voxelize_folder "$is_folder" voxelize "$folder" -o "$tmp/v.npy"
expect_command_error synthesize_folder "$is_folder" synthesize --volume "$folder" -o "$tmp/s.data"
expect_command_error synthesize_garbage "$tmp/garbage.npy: byte 0: not a .npy file" \
  synthesize --volume "$tmp/garbage.npy" -o "$tmp/s.data"
# predict --input also takes a folder: one that `hairgan orient` or the lab data wrote.
expect_command_error predict_folder "$folder: no x.npy (a \`hairgan orient\` folder) and no Ori.png" \
  predict --model "$model" --input "$folder" -o "$tmp/p.npy"
expect_command_error predict_garbage "$tmp/garbage.npy: byte 0: not a .npy file" \
  predict --model "$model" --input "$tmp/garbage.npy" -o "$tmp/p.npy"
expect_command_error model_folder "$is_folder" \
  predict --model "$folder" --input "$tmp/garbage.npy" -o "$tmp/p.npy"
expect_command_error orient_huge "$tmp/huge.png: PNG picture of 100000 x 100000 pixels" \
  orient "$tmp/huge.png" --mask "$tmp/huge.png" -o "$tmp/o"

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "all reconstruct error cases pass"

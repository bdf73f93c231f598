#!/usr/bin/env bash
# ctest ci.Build*: a reduced configuration of the build (DESIGN.md §8, §12) configures, compiles and
# links, and its hairgan runs with the commands of its layers only. The source tree is configured
# into a temporary folder with HAIRGAN_WITH_TORCH / HAIRGAN_WITH_VISION as given, without tests or
# benchmarks and at -O0 (this checks that the configuration builds, not its speed), and everything
# is built. Then `hairgan version` must report the configuration, the commands that need neither
# libtorch nor OpenCV must be there and the ones that need a missing library must not.
# Usage: check_build_config.sh SOURCE_DIR TORCH(on|off) VISION(on|off)
set -euo pipefail
src=$(cd "$1" && pwd)
torch=$2 vision=$3
build=$(mktemp -d "${TMPDIR:-/tmp}/hairgan-config-XXXXXX")
trap 'rm -rf "$build"' EXIT
flag() { [ "$1" = on ] && echo ON || echo OFF; }
start=$(date +%s)
cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O0 -g0" \
  -DHAIRGAN_WITH_TORCH="$(flag "$torch")" -DHAIRGAN_WITH_VISION="$(flag "$vision")" \
  -DHAIRGAN_BUILD_TESTS=OFF -DHAIRGAN_BUILD_BENCH=OFF >"$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }
ninja -C "$build" -j "${HAIRGAN_CHECK_JOBS:-2}" >"$build/build.log" 2>&1 ||
  { grep -B2 -A12 -m3 'FAILED\|error' "$build/build.log"; exit 1; }
echo "torch=$torch vision=$vision: built in $(($(date +%s) - start)) s"

failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
version=$("$build/hairgan" version)
echo "$version"
grep -qx "build: torch=$torch vision=$vision" <<<"$version" || fail "hairgan version: $version"
commands=$("$build/hairgan" --help | sed -n '/^Subcommands:/,$s/^  \([a-z-]*\) .*/\1/p')
has() { grep -qx "$1" <<<"$commands"; }
for c in convert info render view bust hairstyles synthesize; do
  has "$c" || fail "command $c missing"
done
if [ "$torch" = off ]; then
  for c in model-info train evaluate predict reconstruct evaluate-reconstruction; do
    has "$c" && fail "command $c needs libtorch but is there"
  done
fi
if [ "$vision" = off ]; then
  for c in orient photo reconstruct evaluate-masks; do
    has "$c" && fail "command $c needs OpenCV but is there"
  done
fi
echo "commands: $(tr '\n' ' ' <<<"$commands")"
[ "$failures" -eq 0 ]

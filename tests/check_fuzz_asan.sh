#!/usr/bin/env bash
# ctest ci.FuzzStrandReaders: the strand-file fuzzers under AddressSanitizer and UBSan. The io layer
# is built with clang (HAIRGAN_SANITIZE, HAIRGAN_LIBFUZZER; no libtorch, no OpenCV) in a temporary
# folder; then the mutation tests StrandFuzz.* of hairgan_io_test run, and the libFuzzer target
# (io/strand_libfuzzer.cc: .data and .hair readers, a re-serialisation check) runs for SECONDS
# from a seed corpus of valid files. Any sanitizer report, crash or failed check fails the test.
# Usage: check_fuzz_asan.sh SOURCE_DIR SECONDS
set -euo pipefail
src=$(cd "$1" && pwd)
seconds=${2:-30}
command -v clang++ >/dev/null || { echo "clang++ missing: run bash scripts/setup.sh"; exit 1; }
build=$(mktemp -d "${TMPDIR:-/tmp}/hairgan-fuzz-XXXXXX")
trap 'rm -rf "$build"' EXIT
start=$(date +%s)
cmake -S "$src" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=None \
  -DCMAKE_CXX_FLAGS="-O1 -g" -DHAIRGAN_SANITIZE=ON -DHAIRGAN_LIBFUZZER=ON \
  -DHAIRGAN_WITH_TORCH=OFF -DHAIRGAN_WITH_VISION=OFF -DHAIRGAN_BUILD_BENCH=OFF \
  >"$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
ninja -C "$build" -j "${HAIRGAN_CHECK_JOBS:-2}" hairgan_strand_fuzzer hairgan_io_test \
  >"$build/build.log" 2>&1 || { grep -B2 -A12 -m3 'FAILED\|error' "$build/build.log"; exit 1; }
echo "built with ASan + UBSan in $(($(date +%s) - start)) s"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
"$build/src/hairgan/io/hairgan_io_test" --gtest_filter='StrandFuzz.*' --gtest_brief=1

# Seed corpus of valid files: the first byte picks the reader (even: .data, odd: .hair), the rest
# is the file. .data: strand count, then per strand its point count and x y z floats (little
# endian); .hair: the 128-byte cyHair header (segments and points arrays), segments, points.
corpus="$build/corpus"
mkdir -p "$corpus"
python3 - "$corpus" <<'PY'
import struct, sys
d = sys.argv[1]
strands = [[(0.0, 1.7, 0.1), (0.01, 1.69, 0.11), (0.02, 1.67, 0.12)], [(0.1, 1.8, 0.0)], []]
data = struct.pack('<i', len(strands))
for s in strands:
    data += struct.pack('<i', len(s)) + b''.join(struct.pack('<3f', *p) for p in s)
open(d + '/data', 'wb').write(b'\x00' + data)
drawn = [s for s in strands if s]
points = sum(len(s) for s in drawn)
header = b'HAIR' + struct.pack('<4I', len(drawn), points, 3, 0) + struct.pack('<5f', 1, 1, .5, .5, .5)
header += b'seed'.ljust(128 - len(header), b'\x00')
body = b''.join(struct.pack('<H', len(s) - 1) for s in drawn)
body += b''.join(struct.pack('<3f', *p) for s in drawn for p in s)
open(d + '/hair', 'wb').write(b'\x01' + header + body)
PY
"$build/src/hairgan/io/hairgan_strand_fuzzer" -max_total_time="$seconds" -max_len=65536 \
  -print_final_stats=1 "$corpus" 2>&1 | tail -n 12

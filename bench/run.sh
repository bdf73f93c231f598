#!/usr/bin/env bash
# Runs every benchmark of bench/ (one command): builds the bench targets in build/ (Release) and runs
# each, printing medians over repetitions. Benchmarks compare against a baseline measured in the
# same run (see each file's header); the machines are shared and noisy, so read the ratios.
#   bash bench/run.sh                 all benchmarks
#   bash bench/run.sh render orient   only those whose target name contains a word given
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${HAIRGAN_BUILD_DIR:-build}"
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DHAIRGAN_BUILD_BENCH=ON >/dev/null
targets=$(ninja -C "$build_dir" -t targets all | sed -n 's/^\(hairgan_[a-z]*_bench\): .*/\1/p' | sort -u)
selected=()
for t in $targets; do
  if [ $# -eq 0 ]; then selected+=("$t"); continue; fi
  for w in "$@"; do case "$t" in *"$w"*) selected+=("$t");; esac; done
done
[ ${#selected[@]} -gt 0 ] || { echo "bench: no benchmark matches: $*" >&2; exit 2; }
ninja -C "$build_dir" "${selected[@]}"
for t in "${selected[@]}"; do
  exe=$(find "$build_dir" -type f -name "$t" -perm -u+x | head -n 1)
  echo "=== $t ($exe)"
  if "$exe" --help 2>&1 | grep -q benchmark_repetitions; then
    "$exe" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
  else
    "$exe"
  fi
done

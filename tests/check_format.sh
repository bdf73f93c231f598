#!/usr/bin/env bash
# style.ClangFormat: every C++ file under src/ and bench/ matches .clang-format (`clang-format
# --dry-run -Werror`, Debian's clang-format 14), except the files listed below, which are still to be
# formatted. A listed file that is formatted fails the check too, so the list only shrinks: format a
# file in a commit of its own (formatting only) and take it off the list in the same commit.
# Usage: check_format.sh SOURCE_DIR
set -uo pipefail
cd "${1:-.}"
command -v clang-format >/dev/null || { echo "clang-format missing: run bash scripts/setup.sh"; exit 1; }
to_format=(
)
declare -A listed=()
for f in "${to_format[@]}"; do listed["$f"]=1; done
failures=0 checked=0
while IFS= read -r f; do
  checked=$((checked + 1))
  if clang-format --dry-run -Werror "$f" >/dev/null 2>&1; then
    if [ -n "${listed[$f]:-}" ]; then
      echo "$f is formatted now: take it off the list in tests/check_format.sh"
      failures=$((failures + 1))
    fi
  elif [ -z "${listed[$f]:-}" ]; then
    echo "$f differs from .clang-format (run clang-format -i $f):"
    clang-format --dry-run "$f" 2>&1 | head -n 6
    failures=$((failures + 1))
  fi
done < <(find src bench -name '*.h' -o -name '*.cc' | sort)
echo "$checked files, ${#to_format[@]} still to format, $failures failure(s)"
[ "$failures" -eq 0 ]

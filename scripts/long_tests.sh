#!/usr/bin/env bash
# Prints tests/long_tests.txt as one ctest regular expression (for -R or -E):
#   scripts/long_tests.sh            -> ^(a|b|...)( .*)?$
#   scripts/long_tests.sh --check B  -> also fails (exit 1) if an entry names no test of build B:
#                                       a renamed test would otherwise fall back into the first
#                                       command unnoticed, and its entry would stay behind.
set -euo pipefail
list="$(dirname "$0")/../tests/long_tests.txt"
mapfile -t entries < <(sed -e 's/[[:space:]]*#.*//' -e '/^[[:space:]]*$/d' "$list")
[ ${#entries[@]} -gt 0 ] || { echo "long_tests: $list lists no test" >&2; exit 1; }
if [ "${1:-}" = "--check" ]; then
  build=${2:?"long_tests: --check needs a build directory"}
  for e in "${entries[@]}"; do
    n=$(ctest --test-dir "$build" -N -R "^(${e})( .*)?\$" | sed -n 's/^Total Tests: //p')
    [ "${n:-0}" -gt 0 ] || { echo "long_tests: '$e' (tests/long_tests.txt) names no test in $build" >&2; exit 1; }
  done
fi
# A parameterized test's ctest name goes on after its own: "  # GetParam() = ...".
echo "^($(IFS='|'; echo "${entries[*]}"))( .*)?\$"

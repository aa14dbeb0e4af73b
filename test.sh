#!/usr/bin/env bash
# Builds raylab and runs every test: the dev preset (all tests, warnings as errors), the same under
# AddressSanitizer + UndefinedBehaviorSanitizer, and the fuzzers for a bounded time (clang).
# Each is a CMake workflow (CMakePresets.json); any failure stops the run with a non-zero exit.
#
#   ./test.sh             all three
#   ./test.sh dev asan    only the workflows named
set -euo pipefail
cd "$(dirname "$0")"

workflows=("$@")
[ ${#workflows[@]} -gt 0 ] || workflows=(dev asan fuzz)

for workflow in "${workflows[@]}"; do
  echo "=== test.sh: cmake --workflow --preset ${workflow}"
  start=$(date +%s)
  cmake --workflow --preset "${workflow}"
  echo "=== test.sh: ${workflow} passed in $(( $(date +%s) - start )) s"
done
echo "=== test.sh: all passed (${workflows[*]})"

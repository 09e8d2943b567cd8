#!/usr/bin/env bash
# Every test on a fresh machine: set up, build with warnings as errors, run
# ctest; then the same suite again built with AddressSanitizer and
# UndefinedBehaviorSanitizer, and a short libFuzzer run of every text reader.
# `--quick` skips the sanitizer and fuzz passes.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
quick=0
[ "${1:-}" = "--quick" ] && quick=1

echo "== build and test (warnings as errors)"
BUILD_DIR=$root/build "$root/scripts/build.sh" -DBASINMESH_WERROR=ON
(cd "$root/build" && ctest -j2 --output-on-failure --timeout 600)

if [ $quick -eq 0 ]; then
  echo "== build and test under ASan+UBSan"
  BUILD_DIR=$root/build-asan BUILD_TYPE=Debug "$root/scripts/build.sh" -DBASINMESH_WERROR=ON \
    -DBASINMESH_SANITIZE=address,undefined -DBASINMESH_BENCHMARKS=OFF
  # allocator_may_return_null: a file that lies about its size makes VTK ask for terabytes; VTK handles the
  # failed allocation (and we report it), where ASan would abort by default. Leaks are detected; the
  # suppressions name only third-party ones (OpenMesh's log streams, OPM's embedded Python, VTK's legacy
  # reader on bad files).
  (cd "$root/build-asan" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:allocator_may_return_null=1 \
    LSAN_OPTIONS=suppressions=$root/scripts/lsan.supp UBSAN_OPTIONS=print_stacktrace=1 \
    ctest -j2 --output-on-failure --timeout 900 -LE no_sanitizer)
  echo "== fuzz the readers (${FUZZ_SECONDS:-20} s each)"
  "$root/scripts/fuzz.sh" "${FUZZ_SECONDS:-20}"
fi

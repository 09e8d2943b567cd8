#!/usr/bin/env bash
# Every test on a fresh machine: set up, build with warnings as errors, run
# ctest; then the same suite again built with AddressSanitizer and
# UndefinedBehaviorSanitizer, and a short libFuzzer run of every text reader; clang-tidy
# between the two. `--quick` skips clang-tidy, the sanitizer and the fuzz passes.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
quick=0
[ "${1:-}" = "--quick" ] && quick=1

echo "== build and test (warnings as errors)"
# The options are given whatever the build folder holds (scripts/demo.sh configures it without tests), and
# ctest fails when no test ran: this command cannot pass without running the suite.
BUILD_DIR=$root/build "$root/scripts/build.sh" -DBASINMESH_WERROR=ON -DBASINMESH_TESTS=ON -DBASINMESH_BENCHMARKS=ON
run_ctest() {  # run_ctest DIR ARGS...: ctest in DIR, then the count of tests it ran
  local dir=$1 log
  shift
  log=$(mktemp /tmp/basinmesh-ctest.XXXXXX)
  local status=0
  (cd "$dir" && ctest --no-tests=error "$@") 2>&1 | tee "$log" || status=$?
  echo "ran $(grep -cE '^ *[0-9]+/[0-9]+ Test +#' "$log") tests in $dir"
  rm -f "$log"
  return $status
}
run_ctest "$root/build" -j2 --output-on-failure --timeout 600

if [ $quick -eq 0 ]; then
  echo "== clang-tidy (.clang-tidy's checks)"
  BUILD_DIR=$root/build "$root/scripts/tidy.sh"
  echo "== build and test under ASan+UBSan"
  BUILD_DIR=$root/build-asan BUILD_TYPE=Debug "$root/scripts/build.sh" -DBASINMESH_WERROR=ON -DBASINMESH_TESTS=ON \
    -DBASINMESH_SANITIZE=address,undefined -DBASINMESH_BENCHMARKS=OFF
  # allocator_may_return_null: a file that lies about its size makes VTK ask for terabytes; VTK handles the
  # failed allocation (and we report it), where ASan would abort by default. Leaks are detected; the
  # suppressions name only third-party ones (OpenMesh's log streams, OPM's embedded Python, VTK's legacy
  # reader on bad files).
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:allocator_may_return_null=1 \
    LSAN_OPTIONS=suppressions=$root/scripts/lsan.supp UBSAN_OPTIONS=print_stacktrace=1 \
    run_ctest "$root/build-asan" -j2 --output-on-failure --timeout 900 -LE no_sanitizer
  echo "== fuzz the readers (${FUZZ_SECONDS:-20} s each)"
  "$root/scripts/fuzz.sh" "${FUZZ_SECONDS:-20}"
fi

#!/usr/bin/env bash
# clang-tidy with the checks of .clang-tidy on every source of kernel/, plugins/ and formats/, from the
# compile commands of BUILD_DIR (default build/, configured by scripts/build.sh). Fails on any finding.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
[ -f "$build/compile_commands.json" ] || { echo "tidy: no $build/compile_commands.json (run scripts/build.sh)" >&2; exit 2; }
log=$(mktemp /tmp/basinmesh-tidy.XXXXXX)
trap 'rm -f "$log"' EXIT
status=0
run-clang-tidy -quiet -p "$build" -j "${JOBS:-2}" "^$root/(kernel|plugins|formats|share)/" >"$log" 2>&1 || status=$?
grep -E '(warning|error): .*\[[a-z-]+' "$log" | sed 's/\x1b\[[0-9;]*m//g' | sort -u || true
files=$(grep -c '^clang-tidy' "$log" || true)
echo "tidy: $files files checked, status $status"
exit $status

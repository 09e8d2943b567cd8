#!/usr/bin/env bash
# Builds the readers' libFuzzer targets with clang (ASan+UBSan) and runs each
# for SECONDS (default 30), seeded with tests/corpus/<format>/ and the public
# models in ../shared/data. New inputs go to a temporary folder only.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-30}
build=${FUZZ_BUILD_DIR:-$root/build-fuzz}
"$root/scripts/setup.sh"
command -v clang++ >/dev/null || { echo "fuzz: clang++ is missing"; exit 1; }
CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBASINMESH_FUZZ=ON \
  -DBASINMESH_BENCHMARKS=OFF -DBASINMESH_WERROR=OFF >/dev/null  # warnings are the gcc build's job
targets=$(cd "$build" && ninja -t targets all | sed -n 's/^\(fuzz_[a-z0-9_]*\): .*/\1/p' | sort -u)
if [ -z "$targets" ]; then
  echo "fuzz: no fuzz targets yet"
  exit 0
fi
cmake --build "$build" -j "${JOBS:-2}" --target $targets
work=$(mktemp -d /tmp/basinmesh-fuzz.XXXXXX)
trap 'rm -rf "$work"' EXIT
status=0
for t in $targets; do
  format=${t#fuzz_}
  mkdir -p "$work/$format"
  seeds=()
  corpus=$root/tests/corpus/$format
  [ -d "$corpus" ] || corpus=$root/tests/corpus/${format%%_*}  # irap_binary, irap_ascii -> irap
  if [ -f "$corpus/cases.yaml" ]; then  # a corpus of cases in one file: each case a seed file
    mkdir -p "$work/seeds-$format"
    python3 "$root/tests/corpus/write_cases.py" "$corpus/cases.yaml" "$work/seeds-$format"
    seeds+=("$work/seeds-$format")
  elif [ -d "$corpus" ]; then
    seeds+=("$corpus")
  fi
  [ -f "$root/tests/fuzz/$format.seeds" ] && while read -r s; do
    [ -e "$root/../shared/$s" ] && cp "$root/../shared/$s" "$work/$format/"
  done < "$root/tests/fuzz/$format.seeds"
  echo "== $t for ${seconds}s"
  if ! ASAN_OPTIONS=detect_leaks=1 "$build/bin/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
      -max_len=1048576 -print_final_stats=1 -artifact_prefix="$work/$format-" "$work/$format" "${seeds[@]}" \
      > "$work/$t.log" 2>&1; then
    tail -40 "$work/$t.log"
    mkdir -p "$root/build-fuzz/crashes" && cp "$work/$format-"* "$root/build-fuzz/crashes/" 2>/dev/null || true
    status=1
  else
    grep -E "^stat::number_of_executed_units|^Done" "$work/$t.log" | tr '\n' ' '
    echo
  fi
done
exit $status

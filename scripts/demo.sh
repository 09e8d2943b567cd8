#!/usr/bin/env bash
# The main job on a fresh machine: set up, build, and mesh the bundled sample
# basin (a synthetic faulted basin), writing files ParaView opens.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh" -DBASINMESH_TESTS=OFF -DBASINMESH_BENCHMARKS=OFF
out=${OUT_DIR:-$root/out}
mkdir -p "$out"
"$root/build/bin/basinmesh" run "$root/workflows/sample-basin.yaml" \
  --set surfaces.path="$out/sample-basin.vtp" --set write.path="$out/sample-basin.vtu" \
  --set report.path="$out/sample-basin.quality.json" --report "$out/sample-basin.run.json"
echo
echo "Volume mesh: $out/sample-basin.vtu (open it in ParaView; colour by 'layer', 'block' or 'cell_type')"
echo "Surfaces: $out/sample-basin.vtp (colour by 'surface' or 'role')"
echo "Quality report: $out/sample-basin.quality.json"
echo "Run report: $out/sample-basin.run.json"

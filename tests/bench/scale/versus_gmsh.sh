#!/usr/bin/env bash
# Ours against Gmsh's own layered box, side by side in one run: ten layers over a 10 km x 6 km box,
# N x N cells a side (N*N*10 hexahedra). Gmsh (binary MSH 4.1 out): a transfinite quad surface,
# recombined and extruded in 10 layers, one thread. Ours: tests/bench/scale/chain.yaml, unfaulted and
# with three faults. Prints one line per run: what, N, seconds, peak MB, cells.
#   tests/bench/scale/versus_gmsh.sh [BUILD_DIR] [N...]      (default: build, 316 1000)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../../../build}" && pwd)
shift || true
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(316 1000)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
faults=(--set 'basin.fault_x=[2500,5000,7500]' --set 'basin.fault_y=[3000,3000,3000]'
        --set 'basin.fault_strike=[0,0,180]' --set 'basin.fault_dip=[60,70,80]'
        --set 'basin.fault_throw=[100,80,60]')

measure() {  # what n out command...: runs it under /usr/bin/time, prints the line
  local what=$1 n=$2 out=$3
  shift 3
  /usr/bin/time -f "%e %M" -o "$work/time" "$@" >"$work/log" 2>&1 || { cat "$work/log" >&2; exit 1; }
  read -r seconds kb <"$work/time"
  local cells=$((n * n * 10))  # Gmsh's; ours from the writer's "wrote PATH: P nodes, C cells" line
  local wrote
  wrote=$(sed -n 's/.*wrote [^:]*: [0-9]* nodes, \([0-9]*\) cells.*/\1/p' "$work/log")
  [ -z "$wrote" ] || cells=$wrote
  printf '%-18s %5d %8.1f s %8d MB   %s\n' "$what" "$n" "$seconds" "$((kb / 1024))" "$cells"
  rm -f "$out"
}

for n in "${sizes[@]}"; do
  cat >"$work/box.geo" <<G
SetFactory("Built-in");
Point(1)={0,0,0}; Point(2)={10000,0,0}; Point(3)={10000,6000,0}; Point(4)={0,6000,0};
Line(1)={1,2}; Line(2)={2,3}; Line(3)={3,4}; Line(4)={4,1};
Curve Loop(1)={1,2,3,4}; Plane Surface(1)={1};
Transfinite Curve{1,3}=$((n + 1)); Transfinite Curve{2,4}=$((n + 1));
Transfinite Surface{1}; Recombine Surface{1};
Extrude{0,0,-2000}{ Surface{1}; Layers{10}; Recombine; }
Mesh.Binary=1; Mesh.MshFileVersion=4.1;
G
  measure gmsh "$n" "$work/gmsh.msh" gmsh -3 -nt 1 "$work/box.geo" -o "$work/gmsh.msh"
  measure basinmesh "$n" "$work/ours.msh" "$build/bin/basinmesh" run "$here/chain.yaml" \
    --set "grid.cells=[$n,$n]" --set "write.path=$work/ours.msh"
  measure basinmesh-3-faults "$n" "$work/ours.msh" "$build/bin/basinmesh" run "$here/chain.yaml" \
    --set "grid.cells=[$n,$n]" --set "write.path=$work/ours.msh" "${faults[@]}"
done

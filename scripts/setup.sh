#!/usr/bin/env bash
# Installs the Debian packages basinmesh needs, only those that are missing.
# Safe to run again; needs root (or sudo) only when something is missing.
set -euo pipefail

packages=(
  cmake g++ ninja-build pkg-config git
  libboost-dev libboost-program-options-dev libboost-graph-dev libboost-filesystem-dev
  libeigen3-dev libopenmesh-dev libvtk9-dev libyaml-cpp-dev zlib1g-dev
  libsuitesparse-dev libopenblas0
  libgtest-dev libgmock-dev libbenchmark-dev libcgal-dev libgmp-dev
  tetgen gmsh python3 python3-vtk9 python3-meshio python3-numpy
  python3-yaml libopm-common-dev clang libclang-rt-14-dev clang-format clang-tidy
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "basinmesh setup: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"

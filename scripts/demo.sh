#!/usr/bin/env bash
# The main job on a built-in example: build hexcmap, generate a hex mesh
# with a valence-5 singular edge (a column of 5 sectors), report its
# singularity structure and quality, and write a ParaView file.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh > /dev/null
out=${1:-out}
mkdir -p "$out"
build/hexcmap generate column 5 3 6 -o "$out/column5.mesh"
build/hexcmap info "$out/column5.mesh" -o "$out/column5-info.vtk"
echo "ParaView: open $out/column5-info.vtk (colour by 'valence'; the lines are the singular curves)"

#!/usr/bin/env bash
# The main job on a built-in example: build hexcmap, generate a hex mesh
# with a known misaligned pair of singularities (two pillowed boxes two
# layers apart), align it (remove the misalignment sheet by sheet), check
# the written mesh with `info` and `base-complex`, and write ParaView files
# and the page of the pair for a browser (`hexcmap view`).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh > /dev/null
out=${1:-out}
mkdir -p "$out"
build/hexcmap generate pillow-pair 2 5 2 -o "$out/pair.mesh"
build/hexcmap base-complex "$out/pair.mesh" -o "$out/pair-base-complex.vtk"
build/hexcmap align "$out/pair.mesh" -o "$out/pair-aligned.mesh" --paraview "$out/pair-aligned.vtk"
build/hexcmap info "$out/pair-aligned.mesh" -o "$out/pair-aligned-info.vtk"
build/hexcmap view "$out/pair.mesh" "$out/pair-aligned.mesh" -o "$out/pair.html" --title "pillow pair: input and aligned"
echo "ParaView: open $out/pair-base-complex.vtk and $out/pair-aligned.vtk (colour by 'component';"
echo "          the lines are the base-complex edges, 'singular' = 1 on singular curves)"
echo "Browser:  open $out/pair.html (one file, offline: the pair side by side, components coloured,"
echo "          singular curves, peel slider, scaled Jacobian histogram, Table 1 row)"

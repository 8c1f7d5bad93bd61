#!/usr/bin/env bash
# Builds qtmesh and meshes the bundled example: prints the quality report and writes
# out/uniform_1e3.svg (a picture) and out/uniform_1e3.msh (Gmsh 4.1).
set -euo pipefail
cd "$(dirname "$0")"
scripts/setup-debian.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DQTM_BUILD_BENCH=OFF >/dev/null
cmake --build build -j"$(nproc)" >/dev/null
mkdir -p out
build/qtmesh mesh examples/uniform_1e3.node -o out/uniform_1e3.msh --stats
build/qtmesh mesh examples/uniform_1e3.node -o out/uniform_1e3.svg
echo "wrote out/uniform_1e3.msh and out/uniform_1e3.svg"

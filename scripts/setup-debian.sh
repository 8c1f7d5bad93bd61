#!/usr/bin/env bash
# Installs what building and testing qtmesh needs on Debian 12, if it is missing.
# Needed: a C compiler, cmake, make; for the tests that check the writers against real
# readers (they fail without them): gmsh, python3-meshio and python3-numpy (for
# /usr/bin/python3). Benchmarks also use qhull-bin and libcgal-dev (bench/run.sh
# installs them itself).
set -euo pipefail
need=()
for pkg in gcc make cmake libc6-dev python3 python3-numpy python3-meshio gmsh; do
  dpkg -s "$pkg" >/dev/null 2>&1 || need+=("$pkg")
done
if [ ${#need[@]} -gt 0 ]; then
  echo "setup: installing ${need[*]}" >&2
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q >/dev/null || true
  $SUDO apt-get install -y -q --no-install-recommends "${need[@]}" >/dev/null
fi

#!/usr/bin/env bash
# Installs what building and testing qtmesh needs on Debian 12, if it is missing.
# Needed: a C compiler, cmake, make, libqhull-dev (Theorem 10's Delaunay, linked by the library); python3-venv, -pip, -setuptools, -wheel and -numpy
# for the Python binding's test (tests/test_python.sh); for the tests that check the
# writers against real readers (they fail without them): gmsh, python3-meshio and
# python3-numpy (for /usr/bin/python3). tests/test_install.sh needs pkgconf
# (pkg-config) and binutils (readelf), and renders the man page with groff-base.
# Benchmarks also use qhull-bin and libcgal-dev (bench/run.sh installs them itself).
set -euo pipefail
need=()
for pkg in gcc make cmake libc6-dev binutils pkgconf groff-base python3 python3-numpy \
    python3-meshio gmsh libqhull-dev python3-venv python3-pip python3-setuptools python3-wheel; do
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

#!/usr/bin/env bash
# The Python binding, installed the way README says (a venv over Debian's numpy, pip
# without any package index), then its unittest suite (python/tests).
# Registered like the CLI tests (arguments: qtmesh binary, data folder; both unused).
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
py=/usr/bin/python3
[ -x "$py" ] || { echo "FAIL: $py missing (scripts/setup-debian.sh installs python3)"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# Build from a copy: pip builds in the source directory, and the tree must stay clean.
mkdir "$tmp/src"
cp -r "$src/python" "$src/src" "$src/include" "$tmp/src/"
rm -rf "$tmp/src/python/build" "$tmp/src/python/_csrc" "$tmp/src/python/"*.egg-info
"$py" -m venv --system-site-packages "$tmp/venv"
"$tmp/venv/bin/pip" install -q --no-index --no-build-isolation "$tmp/src/python" \
  >"$tmp/pip.log" 2>&1 || { cat "$tmp/pip.log"; echo "FAIL: pip install ./python"; exit 1; }
cd "$tmp"   # import the installed package, not the source directory
"$tmp/venv/bin/python" -m unittest discover -s "$src/python/tests" -v

#!/usr/bin/env bash
# The size reduction (the default; --coarsen names it, --raw turns it off), in the root
# box: the mesh stays valid with every input point and aspect <= 4 (nonobtuse: max
# angle 90) and is much smaller than the raw construction.
set -u
bin=$1 data=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
count() { sed -n 's/^mesh [^:]*: [0-9]* vertices, \([0-9]*\) triangles.*/\1/p' "$1"; }
for g in aspect nonobtuse; do
  req=aspect4; [ $g = nonobtuse ] && req=nonobtuse
  "$bin" mesh "$data/uniform_1e3.node" -o "$tmp/plain.msh" --guarantee $g --domain root --raw --stats --quiet > "$tmp/plain.txt" || fail=1
  "$bin" mesh "$data/uniform_1e3.node" -o "$tmp/coarse.msh" --guarantee $g --domain root --coarsen --stats --quiet > "$tmp/coarse.txt" || fail=1
  "$bin" check "$tmp/coarse.msh" --input "$data/uniform_1e3.node" --require $req > "$tmp/check.txt" || { echo "FAIL: $g coarsened mesh fails check --require $req"; cat "$tmp/check.txt"; fail=1; }
  a=$(count "$tmp/plain.txt"); b=$(count "$tmp/coarse.txt")
  echo "$g: $a triangles, coarsened $b"
  # nonobtuse: the Theorem 2 mesh is already small (docs/theorem2.md), so a third less
  num=2 den=1; [ $g = nonobtuse ] && num=3 den=2
  if [ -z "$a" ] || [ -z "$b" ] || [ $((b * num)) -gt $((a * den)) ]; then echo "FAIL: $g: coarsening removed less than 1 - $den/$num of the mesh"; fail=1; fi
done
exit $fail

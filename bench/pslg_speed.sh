#!/bin/sh
# pslg_speed.sh QTMESH [SIZES]: CPU time of the polygon mesher (--domain hull and box
# on seeded uniform points, and the two .poly inputs of tests/data) with triangles and
# time per triangle, least user+system time of 3 runs. Points from bench/gen_points.c
# (seed 1). Results: docs/theorem6-8.md, section "Speed".
set -e
Q=${1:?usage: pslg_speed.sh QTMESH [SIZES]}
SIZES=${2:-"1000 10000 100000"}
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cc -O2 -o "$tmp/gen" "$here/gen_points.c" -lm
run() { # name args...
    name=$1
    shift
    best=
    for r in 1 2 3; do
        /usr/bin/time -f "%U %S" -o "$tmp/t" "$Q" mesh "$@" -o "$tmp/o.node" --quiet || { echo "$name: failed"; return 0; }
        t=$(awk '{printf "%.3f", $1 + $2}' "$tmp/t")
        best=$(echo "$t ${best:-$t}" | awk '{print ($1 < $2) ? $1 : $2}')
    done
    ne=$(head -1 "$tmp/o.ele" | awk '{print $1}')
    echo "$name $best $ne" | awk '{printf "%-22s %8.2f s %10d triangles %8.0f ns/triangle\n", $1, $2, $3, 1e9 * $2 / $3}'
}
for n in $SIZES; do
    "$tmp/gen" uniform "$n" 1 "$tmp/u$n.node" >/dev/null
    for d in hull box; do
        run "uniform_${n}_$d" "$tmp/u$n.node" --domain "$d"
    done
done
run naca0012_box "$here/../tests/data/naca0012_box.poly"
run koch4 "$here/../tests/data/poly/koch4.poly"

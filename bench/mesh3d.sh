#!/bin/bash
# Issue 13 item 5: 3D point sets, qtmesh (Theorem 9) next to TetGen measured in the same
# run: `tetgen -qcQ` (quality refinement, radius-edge bound, convex hull kept: on a bare point set TetGen adds no points, measured: its count equals the Delaunay one) and `tetgen -Q` (plain Delaunay).
# Per input: tetrahedra, tetrahedra per point, whole-process wall time and peak RSS
# (/usr/bin/time), time and memory per tetrahedron, and qtmesh's checked quality.
# Usage: bench/mesh3d.sh QTMESH [SIZES...]   (default sizes: 1000 3000 10000)
# Inputs: uniform in the unit cube and 5 clusters of widths 1e-1..1e-5 (awk, fixed seeds).
set -u
Q=${1:?usage: bench/mesh3d.sh QTMESH [SIZES...]}
shift
SIZES=${*:-1000 3000 10000}
command -v tetgen >/dev/null || { echo "tetgen missing (apt-get install tetgen)"; exit 1; }
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
gen() { # kind n file
    awk -v kind="$1" -v n="$2" 'BEGIN { srand(11); print n, 3, 0, 0
        for (i = 1; i <= n; i++) {
            if (kind == "uniform") { x = rand(); y = rand(); z = rand() }
            else { c = i % 5; w = 10 ^ (-1 - c); x = 0.2 + 0.15 * c + w * (rand() + rand() + rand() - 1.5)
                   y = 0.2 + 0.15 * c + w * (rand() + rand() + rand() - 1.5); z = 0.2 + 0.15 * c + w * (rand() + rand() + rand() - 1.5) }
            printf "%d %.17g %.17g %.17g\n", i, x, y, z } }' >"$3"
}
timed() { # out_prefix cmd...: sets W (wall s) and M (peak KB)
    local pre=$1
    shift
    /usr/bin/time -f "%e %M" -o "$T/time" "$@" >"$T/$pre.out" 2>"$T/$pre.err"
    read -r W M <"$T/time"
}
printf "| input | points | qtmesh tets | per point | wall s | ns/tet | peak MB | B/tet | max aspect | dihedral | tetgen -qc tets | per point | wall s | peak MB | tetgen (Delaunay) tets | wall s | qtmesh/tetgen-qc time |\n"
printf "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n"
for kind in uniform clustered; do
    for n in $SIZES; do
        gen "$kind" "$n" "$T/p.node"
        timed q "$Q" mesh "$T/p.node" -o "$T/q.vtu" --quiet
        qw=$W qm=$M
        "$Q" check "$T/q.vtu" --input "$T/p.node" --json >"$T/chk.json" 2>/dev/null
        read -r qt asp dmin dmax <<<"$(/usr/bin/python3 -c "
import json,sys; r=json.load(open('$T/chk.json')); print(r['tetrahedra'], '%.3f' % r['max_aspect'], '%.2f' % r['min_dihedral_deg'], '%.2f' % r['max_dihedral_deg'])")"
        rm -f "$T/q.vtu"
        cp "$T/p.node" "$T/t.node"
        timed tq tetgen -qcQ "$T/t.node"
        tqw=$W tqm=$M
        tqt=$(head -1 "$T/t.1.ele" | awk '{print $1}')
        rm -f "$T"/t.1.*
        timed td tetgen -Q "$T/t.node"
        tdw=$W
        tdt=$(head -1 "$T/t.1.ele" | awk '{print $1}')
        rm -f "$T"/t.1.*
        awk -v k="$kind" -v n="$n" -v qt="$qt" -v qw="$qw" -v qm="$qm" -v asp="$asp" -v dmin="$dmin" -v dmax="$dmax" \
            -v tqt="$tqt" -v tqw="$tqw" -v tqm="$tqm" -v tdt="$tdt" -v tdw="$tdw" 'BEGIN {
            printf "| %s | %d | %d | %.0f | %.2f | %.0f | %.0f | %.0f | %s | [%s, %s] | %d | %.1f | %.2f | %.1f | %d | %.2f | %.0fx |\n",
                k, n, qt, qt / n, qw, 1e9 * qw / qt, qm / 1024, qm * 1024 / qt, asp, dmin, dmax, tqt, tqt / n, tqw, tqm / 1024,
                tdt, tdw, (tqw > 0 ? qw / tqw : 0) }'
    done
done

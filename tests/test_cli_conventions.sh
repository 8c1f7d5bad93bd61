#!/bin/bash
# Triangle's conventions through the CLI (docs/triangle-conventions.md): a "4 2 2 1"
# .node gives "N 2 2 1" with the input's attributes and markers bit-exact; boundary
# vertices and edges get marker 1; -o X.edge writes X.node too (the hull's edges for a
# .node); .neigh output agrees with the .ele; region attributes 1.5 and 3e9 are written
# exactly; mesh -> .poly -> mesh again gives the same domain area (a hole kept), also
# from a mesh read back from a file (convert).
# Usage: bash test_cli_conventions.sh QTMESH DATA_DIR
Q=$1
D=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
say() { echo "FAIL: $*"; fail=1; }

cat >"$T/p.node" <<'N'
# four points, two attributes, markers
4 2 2 1
1 0 0 1.5 -2 0
2 1 0 3000000000 0.1 0
3 1 1 0.30000000000000004 1e-300 7
4 0.25 0.75 4 8 0
N
"$Q" mesh "$T/p.node" -o "$T/o.ele" --quiet || say "mesh p.node"
read -r nv dim na nm <"$T/o.node"
[ "$dim $na $nm" = "2 2 1" ] || say ".node header is '$nv $dim $na $nm', want 'N 2 2 1'"
# the input points come first, their attributes as written (markers: 0 on the hull -> 1)
for i in 1 2 3 4; do
    want=$(grep -v '^#' "$T/p.node" | awk -v i=$i 'NR == i + 1 { m = $6 == 0 ? 1 : $6; print $1, $2, $3, $4, $5, m }')
    got=$(awk -v i=$i 'NR == i + 1' "$T/o.node")
    [ "$got" = "$want" ] || say "vertex $i: '$got', want '$want'"
done
# every vertex line has 6 columns; Steiner attributes within the input's range
awk 'NR > 1 && (NF != 6 || $4 < 0.3 || $4 > 3e9 || $5 < -2 || $5 > 8) { bad++ } END { exit bad > 0 }' "$T/o.node" ||
    say "vertex lines: wrong columns or attribute out of range"
# -o X.edge: X.edge and X.node, the hull's boundary edges with marker 1
"$Q" mesh "$T/p.node" -o "$T/h.edge" --quiet || say "mesh -o h.edge"
[ -s "$T/h.node" ] || say "-o h.edge did not write h.node"
[ ! -e "$T/h.ele" ] || say "-o h.edge wrote h.ele"
read -r ne nm <"$T/h.edge"
[ "$ne" -ge 4 ] && [ "$nm" = 1 ] || say "h.edge header '$ne $nm'"
awk 'NR > 1 && $4 != 1 { bad++ } END { exit bad > 0 }' "$T/h.edge" || say "hull edge marker not 1"
# the boundary edges of the .ele (edges in one triangle) are exactly the .edge ones
awk 'NR > 1 { for (k = 0; k < 3; k++) { a = $(2 + k); b = $(2 + (k + 1) % 3);
        key = a < b ? a " " b : b " " a; n[key]++ } }
    END { for (k in n) if (n[k] == 1) print k }' "$T/o.ele" | sort >"$T/bnd.ele"
awk 'NR > 1 { print ($2 < $3 ? $2 " " $3 : $3 " " $2) }' "$T/h.edge" | sort >"$T/bnd.edge"
cmp -s "$T/bnd.ele" "$T/bnd.edge" || say "h.edge is not the boundary of the mesh"
# an output set that would replace the input is refused
cp "$T/p.node" "$T/q.node"
"$Q" mesh "$T/q.node" -o "$T/q.edge" --quiet 2>"$T/err" && say "-o q.edge over q.node accepted"
cmp -s "$T/p.node" "$T/q.node" || say "q.node was overwritten"
# .neigh: X.node, X.ele, X.neigh; symmetric, -1 on the boundary edges
"$Q" mesh "$T/p.node" -o "$T/n.neigh" --quiet || say "mesh -o n.neigh"
[ -s "$T/n.node" ] && [ -s "$T/n.ele" ] || say "-o n.neigh did not write the pair"
awk 'FNR == 1 { f++; next } f == 1 { for (k = 0; k < 3; k++) v[$1, k] = $(2 + k) }
    f == 2 { for (k = 0; k < 3; k++) nb[$1, k] = $(2 + k); nt = $1 }
    END { for (t = 1; t <= nt; t++) for (k = 0; k < 3; k++) { u = nb[t, k]; if (u == -1) { nb1++; continue }
            ok = 0; for (j = 0; j < 3; j++) if (nb[u, j] == t) ok = 1; if (!ok) bad++ }
          exit bad > 0 || nb1 == 0 }' "$T/n.ele" "$T/n.neigh" || say ".neigh not symmetric"
# regions 1.5 and 3e9 exactly in .ele, .vtu; a square with a hole through .poly
# a 2 x 1 box split at x = 1 (segment marker 5), a 0.4 x 0.4 hole on the right
cat >"$T/r.poly" <<'P'
10 2 0 0
1 0 0
2 1 0
3 2 0
4 2 1
5 1 1
6 0 1
7 1.4 0.3
8 1.8 0.3
9 1.8 0.7
10 1.4 0.7
11 1
1 1 2 0
2 2 3 0
3 3 4 0
4 4 5 0
5 5 6 0
6 6 1 0
7 2 5 5
8 7 8 0
9 8 9 0
10 9 10 0
11 10 7 0
1
1 1.6 0.5
2
1 0.4 0.5 1.5 0
2 1.2 0.5 3e9 0
P
"$Q" mesh "$T/r.poly" -o "$T/r.ele" --quiet || say "mesh r.poly"
# segment markers: 5 on the interior segment, 1 (from 0) on the boundary; vertices
# on the interior segment but not on the boundary 5
awk 'NR > 1 && $4 != 1 && $4 != 5 { bad++ } END { exit bad > 0 }' "$T/r.edge" || say "edge markers not 1 or 5"
grep -q ' 5$' "$T/r.edge" || say "no edge with marker 5"
awk 'NR > 1 && $2 == 1 && $3 > 0 && $3 < 1 && $4 != 5 { bad++ }
     NR > 1 && ($2 == 0 || $2 == 2 || $3 == 0 || $3 == 1) && $4 != 1 { bad++ } END { exit bad > 0 }' "$T/r.node" ||
    say "vertex markers on the segment or the boundary"
awk 'NR > 1 { print $5 }' "$T/r.ele" | sort -u | tr '\n' ' ' >"$T/attrs"
[ "$(cat "$T/attrs")" = "1.5 3000000000 " ] || say "region attributes in .ele: $(cat "$T/attrs")"
"$Q" mesh "$T/r.poly" -o "$T/r.vtu" --quiet || say "mesh r.vtu"
grep -q 'type="Float64" Name="region"' "$T/r.vtu" || say "vtu region not Float64"
"$Q" mesh "$T/r.poly" -o "$T/r2.poly" --quiet || say "mesh -o r2.poly"
"$Q" mesh "$T/r2.poly" -o "$T/r3.ele" --stats >"$T/s3" 2>/dev/null || say "re-mesh r2.poly"
"$Q" mesh "$T/r.poly" -o "$T/r4.ele" --stats >"$T/s1" 2>/dev/null || say "stats r.poly"
a1=$(grep -o 'area: [^ ]*' "$T/s1" | cut -d' ' -f2); a3=$(grep -o 'area: [^ ]*' "$T/s3" | cut -d' ' -f2)
# the same domain (1.84, the hole kept), summed over other triangles: equal to 1e-12
awk -v a="$a1" -v b="$a3" 'BEGIN { d = a - b; e = a - 1.84; exit !(a != "" && d * d < 1e-24 && e * e < 1e-24) }' ||
    say "area through .poly: '$a1' -> '$a3' (want 1.84 both)"
awk 'NR > 1 { print $5 }' "$T/r3.ele" | sort -u | tr '\n' ' ' >"$T/attrs3"
cmp -s "$T/attrs" "$T/attrs3" || say "region attributes changed through .poly"
# a mesh read from a file carries no segments: convert derives them (boundary and the
# region interface), a hole point and the region points, so the domain survives too
"$Q" convert "$T/r.ele" "$T/c.poly" || say "convert r.ele c.poly"
"$Q" mesh "$T/c.poly" -o "$T/c.ele" --stats >"$T/s4" 2>/dev/null || say "mesh the converted .poly"
a4=$(grep -o 'area: [^ ]*' "$T/s4" | cut -d' ' -f2)
awk -v a="$a4" 'BEGIN { e = a - 1.84; exit !(a != "" && e * e < 1e-24) }' || say "converted .poly area '$a4', want 1.84"
awk 'NR > 1 { print $5 }' "$T/c.ele" | sort -u | tr '\n' ' ' >"$T/attrs4"
cmp -s "$T/attrs" "$T/attrs4" || say "region attributes changed through convert .poly: $(cat "$T/attrs4")"
[ $fail -eq 0 ] && echo "test_cli_conventions: all passed"
exit $fail

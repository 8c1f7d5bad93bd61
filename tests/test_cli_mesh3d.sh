#!/bin/bash
# qtmesh mesh on a 3D point set (TetGen .node with 3 coordinates; Theorem 9): every
# tetrahedral output format is written and read back (qtmesh check, meshio, gmsh -check),
# `--stats` and `qtmesh check --input` find it valid with every input point bit-exact and
# the bounds held; options with no 3D construction are refused (exit 4, no output);
# duplicates are merged (or an error with --strict); bad 3D input names file and line.
# Usage: bash test_cli_mesh3d.sh QTMESH DATA_DIR
Q=$1
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
awk 'BEGIN { srand(7); print "120 3 0 0"; for (i = 1; i <= 120; i++) printf "%d %.17g %.17g %.17g\n", i, rand(), rand(), rand() }' >"$T/p.node"
"$Q" mesh "$T/p.node" -o "$T/m.ele" --stats >"$T/stats" 2>"$T/err" || { echo "FAIL: mesh --stats exit $?: $(cat "$T/err")"; fail=1; }
grep -q "result: valid" "$T/stats" || { echo "FAIL: stats: $(cat "$T/stats")"; fail=1; }
grep -q "input_points  *120  (120 present bit-exact)" "$T/stats" || { echo "FAIL: input points: $(cat "$T/stats")"; fail=1; }
grep -q "construction: .*aspect <= 14.1, dihedral angles in \[8.9, 164.6\]: hold" "$T/stats" ||
    { echo "FAIL: construction line: $(grep construction "$T/stats")"; fail=1; }
grep -q "120 points -> .* tetrahedra; root box, raw" "$T/err" || { echo "FAIL: summary: $(cat "$T/err")"; fail=1; }
# the boundary as TetGen's .face: as many faces as the check's boundary faces, outward,
# covering the root box's surface
nb=$(sed -n 's/.* tetrahedra, [0-9]* faces (\([0-9]*\) on the boundary)/\1/p' "$T/stats")
[ -n "$nb" ] && [ "$(head -1 "$T/m.face")" = "$nb 1" ] || { echo "FAIL: m.face header $(head -1 "$T/m.face") vs $nb boundary faces"; fail=1; }
/usr/bin/python3 - "$T" <<'PY' || fail=1
import sys
d = sys.argv[1]
def rows(f):
    with open(f) as h:
        return [l.split() for l in h if l.strip() and not l.startswith("#")]
nodes = rows(d + "/m.node")
pts = {int(r[0]): tuple(map(float, r[1:4])) for r in nodes[1:]}
lo = [min(p[a] for p in pts.values()) for a in range(3)]
hi = [max(p[a] for p in pts.values()) for a in range(3)]
ctr = [(lo[a] + hi[a]) / 2 for a in range(3)]
area = 0.0
for r in rows(d + "/m.face")[1:]:
    a, b, c = (pts[int(x)] for x in r[1:4])
    u = [b[k] - a[k] for k in range(3)]; v = [c[k] - a[k] for k in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    g = [(a[k] + b[k] + c[k]) / 3 - ctr[k] for k in range(3)]
    if sum(n[k] * g[k] for k in range(3)) <= 0:
        print("FAIL: .face %s is not outward" % r[0]); sys.exit(1)
    area += 0.5 * sum(x * x for x in n) ** 0.5
want = 2 * ((hi[0] - lo[0]) * (hi[1] - lo[1]) + (hi[1] - lo[1]) * (hi[2] - lo[2]) + (hi[0] - lo[0]) * (hi[2] - lo[2]))
if abs(area - want) > 1e-9 * want:
    print("FAIL: .face area %g, the box's surface %g" % (area, want)); sys.exit(1)
PY
"$Q" check "$T/m.ele" --input "$T/p.node" >"$T/chk" 2>&1 || { echo "FAIL: check --input: $(tail -3 "$T/chk")"; fail=1; }
"$Q" mesh "$T/p.node" -o "$T/j.ele" --json >"$T/json" 2>/dev/null || { echo "FAIL: --json"; fail=1; }
grep -q '"tetrahedra": [0-9]' "$T/json" && grep -q '"max_aspect": 14.1' "$T/json" || { echo "FAIL: json: $(cat "$T/json")"; fail=1; }
for ext in vtu msh mesh vtk; do
    "$Q" mesh "$T/p.node" -o "$T/o.$ext" --quiet || { echo "FAIL: mesh to .$ext"; fail=1; }
done
for f in o.vtu o.msh; do
    "$Q" check "$T/$f" --input "$T/p.node" >"$T/c2" 2>&1 || { echo "FAIL: check $f: $(tail -3 "$T/c2")"; fail=1; }
done
gmsh -check "$T/o.msh" >"$T/gmsh" 2>&1 || { echo "FAIL: gmsh -check: $(tail -3 "$T/gmsh")"; fail=1; }
/usr/bin/python3 - "$T" <<'PY' || fail=1
import sys, meshio
d = sys.argv[1]
n0 = None
for f in ("o.vtu", "o.msh", "o.mesh", "o.vtk"):
    m = meshio.read(d + "/" + f)
    n = sum(len(c.data) for c in m.cells if c.type == "tetra")
    if n == 0 or (n0 is not None and n != n0):
        print("FAIL: meshio reads %d tetrahedra from %s" % (n, f)); sys.exit(1)
    n0 = n
PY
# refused, not ignored: no 3D construction for these (exit 4, nothing written)
for opts in "--guarantee nonobtuse" "--guarantee acute" "--domain hull" "--domain box"; do
    "$Q" mesh "$T/p.node" -o "$T/r.ele" $opts 2>"$T/e4"
    rc=$?
    [ $rc = 4 ] || { echo "FAIL: $opts on 3D points: exit $rc: $(cat "$T/e4")"; fail=1; }
    [ -e "$T/r.ele" ] && { echo "FAIL: $opts wrote an output"; fail=1; }
done
# duplicates: merged with a warning; --strict: an error naming both
{ echo "3 3 0 0"; echo "1 0 0 0"; echo "2 1 1 1"; echo "3 0 0 0"; } >"$T/d.node"
"$Q" mesh "$T/d.node" -o "$T/dm.ele" 2>"$T/ed" || { echo "FAIL: duplicates: $(cat "$T/ed")"; fail=1; }
grep -q "merged 1 duplicate point" "$T/ed" || { echo "FAIL: no merge warning: $(cat "$T/ed")"; fail=1; }
"$Q" mesh "$T/d.node" -o "$T/sm.ele" --strict 2>"$T/es"
[ $? = 1 ] && grep -q "points 1 and 3 are duplicates" "$T/es" || { echo "FAIL: --strict: $(cat "$T/es")"; fail=1; }
# bad 3D input: NaN, a missing coordinate
{ echo "2 3 0 0"; echo "1 0 0 0"; echo "2 nan 1 1"; } >"$T/n.node"
"$Q" mesh "$T/n.node" -o "$T/nm.ele" 2>"$T/en"
[ $? = 1 ] && grep -q "n.node:3" "$T/en" || { echo "FAIL: NaN: $(cat "$T/en")"; fail=1; }
{ echo "2 3 0 0"; echo "1 0 0 0"; echo "2 1 1"; } >"$T/t.node"
"$Q" mesh "$T/t.node" -o "$T/tm.ele" 2>"$T/et"
[ $? = 1 ] && grep -q "t.node:3" "$T/et" || { echo "FAIL: short line: $(cat "$T/et")"; fail=1; }
[ -e "$T/nm.ele" ] || [ -e "$T/tm.ele" ] && { echo "FAIL: bad input wrote an output"; fail=1; }
[ $fail = 0 ] && echo "test_cli_mesh3d: ok"
exit $fail

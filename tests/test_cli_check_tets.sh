#!/bin/bash
# qtmesh check on tetrahedral meshes (issue 13 item 4, ahead of the 3D mesher): a
# TetGen .node/.ele pair of a unit cube in 6 tetrahedra (Kuhn) is valid, with volume 1,
# 12 boundary faces and dihedral angles 45-90; converted to .vtu, .msh and back to
# .ele it stays valid (and `gmsh -check` and meshio read the .msh / .vtu); the same
# file with one tetrahedron's corners swapped is INVALID (exit 1, "inverted"); a
# tetrahedral mesh with --require is refused (exit 4). (Meshing 3D points:
# test_cli_mesh3d.sh.)
# Usage: bash test_cli_check_tets.sh QTMESH DATA_DIR
Q=$1
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
cat >"$T/k.node" <<'NODE'
8 3 0 0
1 0 0 0
2 1 0 0
3 0 1 0
4 1 1 0
5 0 0 1
6 1 0 1
7 0 1 1
8 1 1 1
NODE
# the six paths 000 -> 111 (corners 1 and 8), oriented positively
cat >"$T/k.ele" <<'ELE'
6 4 0
1 1 2 4 8
2 1 4 3 8
3 1 3 7 8
4 1 7 5 8
5 1 5 6 8
6 1 6 2 8
ELE
"$Q" check "$T/k.ele" >"$T/out" 2>&1 || { echo "FAIL: valid cube: $(cat "$T/out")"; fail=1; }
grep -q "6 tetrahedra, 18 faces (12 on the boundary)" "$T/out" || { echo "FAIL: counts: $(head -1 "$T/out")"; fail=1; }
awk '/^volume:/ { v = $2 + 0; d = v - 1; if (d < 0) d = -d; exit !(d < 1e-12) }' "$T/out" ||
    { echo "FAIL: volume: $(grep volume "$T/out")"; fail=1; }
grep -q "dihedral angles: min 45.000000, max 90.000000" "$T/out" || { echo "FAIL: dihedral: $(grep dihedral "$T/out")"; fail=1; }
"$Q" check "$T/k.ele" --json >"$T/json" || fail=1
grep -q '"tetrahedra": 6' "$T/json" || { echo "FAIL: json: $(cat "$T/json")"; fail=1; }
for ext in vtu msh mesh; do
    "$Q" convert "$T/k.ele" "$T/c.$ext" || { echo "FAIL: convert to .$ext"; fail=1; }
done
for f in c.vtu c.msh; do
    "$Q" check "$T/$f" >"$T/out2" 2>&1 || { echo "FAIL: check $f: $(cat "$T/out2")"; fail=1; }
done
"$Q" convert "$T/c.msh" "$T/back.ele" && "$Q" check "$T/back.ele" >/dev/null || { echo "FAIL: .msh -> .ele"; fail=1; }
gmsh -check "$T/c.msh" >"$T/gmsh" 2>&1 || { echo "FAIL: gmsh -check: $(tail -3 "$T/gmsh")"; fail=1; }
/usr/bin/python3 - "$T" <<'PY' || fail=1
import sys, meshio
for f in ("c.vtu", "c.msh", "c.mesh"):
    m = meshio.read(sys.argv[1] + "/" + f)
    n = sum(len(c.data) for c in m.cells if c.type == "tetra")
    if n != 6:
        print("FAIL: meshio reads %d tetrahedra from %s" % (n, f)); sys.exit(1)
PY
sed 's/^1 1 2 4 8$/1 2 1 4 8/' "$T/k.ele" >"$T/bad.ele"
cp "$T/k.node" "$T/bad.node"
"$Q" check "$T/bad.ele" >"$T/out3" 2>&1
rc=$?
[ $rc = 1 ] || { echo "FAIL: inverted exit $rc"; fail=1; }
grep -q "inverted  *1  FAIL" "$T/out3" && grep -q "result: INVALID" "$T/out3" || { echo "FAIL: $(cat "$T/out3")"; fail=1; }
"$Q" check "$T/k.ele" --require acute >"$T/out4" 2>&1
rc=$?
[ $rc = 4 ] || { echo "FAIL: --require on tetrahedra: exit $rc: $(cat "$T/out4")"; fail=1; }
[ $fail = 0 ] && echo "test_cli_check_tets: ok"
exit $fail

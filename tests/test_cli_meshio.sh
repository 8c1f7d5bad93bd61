#!/bin/bash
# The .msh and .vtu writers checked by an independent reader (meshio): same points
# (bit-exact), same triangles, region data. Skips (passes with SKIP) without meshio.
# Usage: bash test_cli_meshio.sh QTMESH DATA_DIR
Q=$1
D=$2
PY=
for p in /usr/bin/python3 python3; do
    if command -v $p >/dev/null && $p -c 'import meshio, numpy' 2>/dev/null; then PY=$p; break; fi
done
if [ -z "$PY" ]; then echo "SKIP: python3-meshio is not installed"; exit 0; fi
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
# a small mesh with ugly coordinates and two regions, written by hand
cat >"$T/r.node" <<'N'
5 2 0 0
1 0.1 -3.3000000000000003
2 1e-7 2.5
3 123456.78901234567 0.30000000000000004
4 -0.0 1
5 7 1.7976931348623157e300
N
cat >"$T/r.ele" <<'E'
3 3 1
1 1 3 2 4
2 2 3 4 4
3 3 5 4 9
E
fail=0
for ext in msh vtu vtk mesh off; do
    "$Q" convert "$T/r.ele" "$T/r.$ext" || { echo "FAIL convert r.$ext"; fail=1; }
done
"$PY" - "$T" <<'P' || fail=1
import sys, meshio, numpy as np
t = sys.argv[1]
pts = np.array([[float(v) for v in l.split()[1:3]] for l in open(t + "/r.node").read().split("\n")[1:6]])
tri = np.array([[int(v) - 1 for v in l.split()[1:4]] for l in open(t + "/r.ele").read().split("\n")[1:4]])
reg = np.array([4, 4, 9])
for ext in ("msh", "vtu", "vtk", "mesh", "off"):
    m = meshio.read(t + "/r." + ext)
    assert np.array_equal(m.points[:, :2].view(np.int64), pts.view(np.int64)), (ext, m.points)
    assert m.points.shape[1] == 2 or np.all(m.points[:, 2] == 0)
    cells = np.concatenate([c.data for c in m.cells if c.type == "triangle"])
    if ext == "msh":
        regions = np.concatenate(m.cell_data["gmsh:physical"])
    elif ext == "mesh":
        regions = np.concatenate(m.cell_data["medit:ref"])
    elif ext == "off":
        regions = reg
    else:
        regions = m.cell_data["region"][0]
    got = sorted(map(tuple, np.column_stack([cells, regions]).tolist()))
    want = sorted(map(tuple, np.column_stack([tri, reg]).tolist()))
    assert got == want, (ext, got, want)
print("meshio reads .msh .vtu .vtk .mesh .off: points bit-exact, triangles and regions match")
P
# MSH 2.2 written by meshio (gmsh22) reads back the same points, triangles, regions
"$PY" - "$T" <<'P' || fail=1
import sys, meshio
t = sys.argv[1]
m = meshio.read(t + "/r.msh")
meshio.write(t + "/r22.msh", m, file_format="gmsh22", binary=False)
P
"$Q" convert "$T/r22.msh" "$T/r22.ele" || { echo "FAIL: reading meshio's MSH 2.2"; fail=1; }
"$Q" convert "$T/r.msh" "$T/r41.ele" || fail=1
cmp -s "$T/r22.node" "$T/r41.node" || { echo "FAIL: MSH 2.2 points differ"; fail=1; }
tail -n +2 "$T/r22.ele" | cut -d" " -f2- | sort >"$T/a"
tail -n +2 "$T/r41.ele" | cut -d" " -f2- | sort >"$T/b"
cmp -s "$T/a" "$T/b" || { echo "FAIL: MSH 2.2 triangles/regions differ"; diff "$T/a" "$T/b"; fail=1; }
# a generated mesh, if the mesher is available
if "$Q" mesh "$D/uniform_1e3.node" -o "$T/u.msh" --quiet 2>/dev/null; then
    "$Q" convert "$T/u.msh" "$T/u.vtu" && "$Q" convert "$T/u.msh" "$T/u.ele" || fail=1
    "$PY" - "$T" <<'P' || fail=1
import sys, meshio, numpy as np
t = sys.argv[1]
a, b = meshio.read(t + "/u.msh"), meshio.read(t + "/u.vtu")
lines = open(t + "/u.node").read().split("\n")
n = int(lines[0].split()[0])
pts = np.array([[float(v) for v in l.split()[1:3]] for l in lines[1:1 + n]])
assert np.array_equal(a.points[:, :2], pts) and np.array_equal(b.points[:, :2], pts)
assert np.array_equal(a.cells[0].data, b.cells[0].data)
print("generated mesh: %d points, %d triangles identical in .msh, .vtu, .node" % (n, len(a.cells[0].data)))
P
fi
[ $fail -eq 0 ] && echo "test_cli_meshio: all passed"
exit $fail

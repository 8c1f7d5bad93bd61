#!/bin/bash
# The .msh, .vtu, .vtk, .mesh and .off writers checked by an independent reader
# (meshio): same points (bit-exact), same triangles, region data; for a .poly mesh the
# segment edges are line cells (one per edge, the same node pairs) tagged with their
# markers in .msh (gmsh:physical), .vtu ("marker"; "region" 0 on lines, "marker" 0
# on triangles) and .mesh (medit:ref). The .vtu files meshio writes (binary
# uncompressed and zlib, ASCII) and one written as ParaView does (appended raw, zlib in
# blocks) read back through our reader (bit-exact but for meshio's 12-digit ASCII). Fails without meshio and numpy for /usr/bin/python3
# (scripts/setup-debian.sh installs python3-meshio and python3-numpy).
# Usage: bash test_cli_meshio.sh QTMESH DATA_DIR
Q=$1
D=$2
PY=/usr/bin/python3
if ! $PY -c 'import meshio, numpy' 2>/dev/null; then
    echo "FAIL: $PY cannot import meshio and numpy (scripts/setup-debian.sh installs them)"
    exit 1
fi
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
# a generated mesh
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
tri = lambda m: np.concatenate([c.data for c in m.cells if c.type == "triangle"])
assert np.array_equal(tri(a), tri(b))
print("generated mesh: %d points, %d triangles identical in .msh, .vtu, .node" % (n, len(tri(a))))
P
else
    echo "FAIL: mesh uniform_1e3"; fail=1
fi
# segment edges as line cells with their markers, in .msh, .vtu and .mesh
for src in "$D/poly/two_regions.poly" "$D/square_holes.poly"; do
    b=$(basename "$src" .poly)
    for ext in msh vtu mesh ele edge; do
        "$Q" mesh "$src" -o "$T/$b.$ext" --quiet || { echo "FAIL: mesh $b.$ext"; fail=1; }
    done
    "$PY" - "$T" "$b" <<'P' || fail=1
import sys, meshio, numpy as np
t, b = sys.argv[1], sys.argv[2]
def table(path, cols):
    lines = open(path).read().split("\n")
    n = int(lines[0].split()[0])
    return np.array([[float(v) for v in l.split()[1:1 + cols]] for l in lines[1:1 + n]])
pts = table(t + "/" + b + ".node", 2)
tri = table(t + "/" + b + ".ele", 3).astype(int) - 1
ed = table(t + "/" + b + ".edge", 3).astype(int)
edges = ed[:, :2] - 1
marks = ed[:, 2]
want = sorted((min(p), max(p), int(k)) for p, k in zip(edges.tolist(), marks))
assert len(want) > 0
def lines_of(m, tags):
    got = []
    for c, tg in zip(m.cells, tags):
        if c.type == "line":
            got += [(min(p), max(p), int(k)) for p, k in zip(c.data.tolist(), tg)]
    return sorted(got)
def cells_of(m, kind):
    return sum(len(c.data) for c in m.cells if c.type == kind)
# .msh: physical tag = marker when all markers are positive, else 1, 2, ... in order
m = meshio.read(t + "/" + b + ".msh")
assert np.array_equal(m.points[:, :2], pts), "msh points"
assert cells_of(m, "line") == len(edges), ("msh lines", cells_of(m, "line"), len(edges))
assert cells_of(m, "triangle") == len(tri)
distinct = sorted(set(marks.tolist()))
phys = {k: (k if min(distinct) > 0 else i + 1) for i, k in enumerate(distinct)}
got = lines_of(m, m.cell_data["gmsh:physical"])
assert got == sorted((a, c, phys[k]) for a, c, k in want), "msh line tags"
for k in distinct:
    assert "boundary %d" % k in m.field_data and m.field_data["boundary %d" % k][1] == 1, ("msh name", k)
# .vtu: "marker" on lines, 0 on triangles; "region" 0 on lines
m = meshio.read(t + "/" + b + ".vtu")
assert np.array_equal(m.points[:, :2], pts), "vtu points"
assert [c.type for c in m.cells] == ["triangle", "line"], [c.type for c in m.cells]
assert len(m.cells[1].data) == len(edges)
assert lines_of(m, m.cell_data["marker"]) == want, "vtu markers"
assert np.all(m.cell_data["marker"][0] == 0)
if "region" in m.cell_data:
    assert np.all(m.cell_data["region"][1] == 0)
    assert len(m.cell_data["region"][0]) == len(tri)
# .mesh: Edges with ref = marker
m = meshio.read(t + "/" + b + ".mesh")
assert np.array_equal(m.points[:, :2], pts), "mesh points"
assert cells_of(m, "line") == len(edges)
assert lines_of(m, m.cell_data["medit:ref"]) == want, "medit refs"
# what meshio writes as .vtu reads back through our reader
for name, kw in (("bin", dict(binary=True, compression=None)), ("asc", dict(binary=False)),
                 ("zip", {})):
    meshio.write(t + "/" + b + "." + name + ".vtu", meshio.read(t + "/" + b + ".vtu"), **kw)
# as ParaView writes: appended raw data, zlib in blocks (here 1000 bytes), UInt64 headers
import zlib
m = meshio.read(t + "/" + b + ".vtu")
cells = np.concatenate([np.concatenate([c.data for c in m.cells if c.type == "triangle"]).ravel(),
                        edges.ravel()]).astype("<i8")
ntri = len(tri)
arrays = [("Points", "Float64", 3, m.points.astype("<f8")),
          ("connectivity", "Int64", 1, cells),
          ("offsets", "Int64", 1, np.concatenate([3 * np.arange(1, ntri + 1), 3 * ntri + 2 * np.arange(1, len(edges) + 1)]).astype("<i8")),
          ("types", "UInt8", 1, np.array([5] * ntri + [3] * len(edges), dtype="u1")),
          ("marker", "Int32", 1, np.concatenate([np.zeros(ntri), marks]).astype("<i4"))]
if "region" in m.cell_data:
    arrays.append(("region", "Int32", 1, np.concatenate(m.cell_data["region"]).astype("<i4")))
ncell = len(arrays)
if "marker" in m.point_data:  # Triangle's vertex markers, as point data
    arrays.append(("marker", "Int32", 1, m.point_data["marker"].astype("<i4")))
blob, tags = b"", []
for name, ty, nc, a in arrays:
    raw = a.tobytes()
    blocks = [raw[i:i + 1000] for i in range(0, len(raw), 1000)]
    comp = [zlib.compress(x, 6) for x in blocks]
    head = np.array([len(blocks), 1000, len(blocks[-1]) % 1000] + [len(c) for c in comp], dtype="<u8")
    tags.append('<DataArray type="%s" Name="%s" NumberOfComponents="%d" format="appended" offset="%d"/>' % (ty, name, nc, len(blob)))
    blob += head.tobytes() + b"".join(comp)
xml = ('<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" '
       'header_type="UInt64" compressor="vtkZLibDataCompressor">\n<UnstructuredGrid>\n'
       '<Piece NumberOfPoints="%d" NumberOfCells="%d">\n<Points>\n%s\n</Points>\n<Cells>\n%s\n</Cells>\n'
       '<CellData>\n%s\n</CellData>\n<PointData>\n%s\n</PointData>\n</Piece>\n</UnstructuredGrid>\n'
       '<AppendedData encoding="raw">\n_'
       % (len(m.points), ntri + len(edges), tags[0], "\n".join(tags[1:4]), "\n".join(tags[4:ncell]),
          "\n".join(tags[ncell:])))
open(t + "/" + b + ".pv.vtu", "wb").write(xml.encode() + blob + b"\n</AppendedData>\n</VTKFile>\n")
print("%s: %d segment edges as line cells with markers in .msh .vtu .mesh" % (b, len(edges)))
P
    # meshio's binary .vtu: bit-exact; its ASCII one: 12 digits, same triangles and edges
    "$Q" convert "$T/$b.bin.vtu" "$T/$b.bin.ele" 2>"$T/err" || { echo "FAIL: meshio's binary .vtu"; cat "$T/err"; fail=1; }
    "$Q" convert "$T/$b.bin.vtu" "$T/$b.bin.edge" || fail=1
    for e in node ele edge; do
        cmp -s "$T/$b.$e" "$T/$b.bin.$e" || { echo "FAIL: $b.$e differs after meshio's binary .vtu"; fail=1; }
    done
    "$Q" convert "$T/$b.asc.vtu" "$T/$b.asc.ele" 2>"$T/err" || { echo "FAIL: meshio's ASCII .vtu"; cat "$T/err"; fail=1; }
    "$Q" convert "$T/$b.asc.vtu" "$T/$b.asc.edge" || fail=1
    for e in ele edge; do
        cmp -s "$T/$b.$e" "$T/$b.asc.$e" || { echo "FAIL: $b.$e differs after meshio's ASCII .vtu"; fail=1; }
    done
    # meshio's default (zlib, inline base64) and ParaView's (zlib, appended raw): bit-exact
    for v in zip pv; do
        "$Q" convert "$T/$b.$v.vtu" "$T/$b.$v.ele" 2>"$T/err" || { echo "FAIL: $b.$v.vtu (zlib)"; cat "$T/err"; fail=1; }
        "$Q" convert "$T/$b.$v.vtu" "$T/$b.$v.edge" || fail=1
        for e in node ele edge; do
            cmp -s "$T/$b.$e" "$T/$b.$v.$e" || { echo "FAIL: $b.$e differs after $b.$v.vtu"; fail=1; }
        done
    done
    "$Q" check "$T/$b.pv.vtu" | grep -q "result: valid" || { echo "FAIL: check $b.pv.vtu"; fail=1; }
done
[ $fail -eq 0 ] && echo "test_cli_meshio: all passed"
exit $fail

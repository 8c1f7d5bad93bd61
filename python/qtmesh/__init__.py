"""qtmesh: provably good quadtree triangle meshes (Bern, Eppstein, Gilbert 1994).

    import numpy as np, qtmesh
    m = qtmesh.mesh(np.random.rand(100, 2))              # point set, its convex hull
    m = qtmesh.mesh(pts, segments=segs, holes=[[0.5, 0.5]])  # a polygon with a hole
    m.vertices, m.triangles, m.info["max_aspect"], m.quality()["min_angle_deg"]
    m.to_meshio().write("out.vtu")

Every guarantee is the C library's (include/qtmesh.h); this module converts arrays and
raises QtmeshError with the library's own message when it refuses an input.
"""
import ctypes

import numpy as np

from . import _native

__all__ = ["mesh", "Mesh", "QtmeshError", "version", "GUARANTEES", "DOMAINS"]

GUARANTEES = {"aspect": 0, "nonobtuse": 1, "acute": 2}
DOMAINS = {"root": 0, "box": 1, "hull": 2, "auto": 3}
_DOMAIN_NAMES = {0: "root", 1: "box", 2: "hull", 3: "auto", 4: "polygon"}
_GUARANTEE_NAMES = {v: k for k, v in GUARANTEES.items()}
_STATUS_NAMES = {1: "input", 2: "usage", 3: "nomem", 4: "limit", 5: "internal", 6: "cancelled",
                 7: "unsupported", 8: "io"}

_lib = _native.load()


class QtmeshError(Exception):
    """The library refused or failed: .status is the qtm_status code, .kind its name
    ("input", "usage", "nomem", "limit", "internal", "cancelled", "unsupported", "io"),
    str(e) the library's message."""

    def __init__(self, status, message):
        self.status = status
        self.kind = _STATUS_NAMES.get(status, "unknown")
        super().__init__(message)


def version():
    """The library's version string."""
    return _lib.qtm_version().decode()


def _points_array(a, name, width):
    arr = np.ascontiguousarray(a, dtype=np.float64)
    if arr.ndim != 2 or arr.shape[1] != width:
        raise ValueError("%s must have shape (n, %d), got %s" % (name, width, arr.shape))
    return arr


def _as(arr, ctype):
    return arr.ctypes.data_as(ctypes.POINTER(ctype))


def _copy(ptr, count, dtype):
    """Copies `count` values from a borrowed C pointer (NULL or count 0: empty)."""
    if count == 0 or not ptr:
        return np.zeros(count if ptr else 0, dtype=dtype)
    return np.ctypeslib.as_array(ptr, shape=(count,)).astype(dtype, copy=True)


class Mesh:
    """A generated mesh; every array is a copy owned by Python.

    vertices (nv, 2) float64: the input points first, bit-identical, in input order
    after merging duplicates; triangles (ne, 3) int64, counterclockwise, 0-based;
    input_map (n_input,) int64: the vertex of each input point; segments (k, 2) and
    segment_markers (k,): mesh edges on input segments and the domain boundary;
    vertex_markers (nv,), vertex_attributes (nv, a), triangle_attributes (ne,) or None;
    info: the construction's claimed bounds (domain, reduced, guarantee, max_aspect,
    min_angle_deg, max_angle_deg, input_angle_deg); warnings: the library's text.
    """

    def __init__(self, ptr, warnings, n_raw):
        lib = _lib
        nv = lib.qtm_mesh_num_vertices(ptr)
        dim = lib.qtm_mesh_dim(ptr)
        ne = lib.qtm_mesh_num_elements(ptr)
        npe = lib.qtm_mesh_nodes_per_element(ptr)
        self.vertices = _copy(lib.qtm_mesh_vertices(ptr), nv * dim, np.float64).reshape(nv, dim)
        self.triangles = _copy(lib.qtm_mesh_elements(ptr), ne * npe, np.int64).reshape(ne, npe)
        n_input = lib.qtm_mesh_num_input_vertices(ptr)
        imap = lib.qtm_mesh_input_map(ptr)
        self.num_duplicates_merged = int(lib.qtm_mesh_num_duplicates_merged(ptr))
        if imap:
            self.input_map = _copy(imap, n_raw, np.int64)
        else:
            self.input_map = np.arange(n_input, dtype=np.int64)
        info = _native.MeshInfo()
        lib.qtm_mesh_get_info(ptr, ctypes.byref(info))
        self.info = {
            "domain": _DOMAIN_NAMES.get(info.domain, str(info.domain)),
            "reduced": bool(info.reduced),
            "guarantee": _GUARANTEE_NAMES.get(info.guarantee, str(info.guarantee)),
            "max_aspect": info.max_aspect,
            "min_angle_deg": info.min_angle_deg,
            "max_angle_deg": info.max_angle_deg,
            "input_angle_deg": info.input_angle_deg,
        }
        self.warnings = warnings
        self.neighbors = None
        k = lib.qtm_mesh_num_segment_edges(ptr)
        self.segments = _copy(lib.qtm_mesh_segment_edges(ptr), 2 * k, np.int64).reshape(k, 2)
        self.segment_markers = _copy(lib.qtm_mesh_segment_edge_markers(ptr), k, np.int32)
        vm = lib.qtm_mesh_vertex_markers(ptr)
        self.vertex_markers = _copy(vm, nv, np.int32) if vm else None
        a = lib.qtm_mesh_num_vertex_attributes(ptr)
        self.vertex_attributes = _copy(lib.qtm_mesh_vertex_attributes(ptr), nv * a, np.float64).reshape(nv, a)
        ea = lib.qtm_mesh_element_attributes(ptr)
        self.triangle_attributes = _copy(ea, ne, np.float64) if ea else None
        self._quality = None
        self._ptr = ptr  # freed in close(); quality and neighbors read it

    def _need(self):
        if self._ptr is None:
            raise ValueError("the mesh was closed")
        return self._ptr

    def quality(self):
        """Measured quality (angles in degrees, the paper's aspect ratio, obtuse
        count, 10-degree angle histogram, area) as a dict."""
        if self._quality is None:
            q = _native.Quality()
            ctx = _Context()
            try:
                ctx.check(_lib.qtm_mesh_quality(ctx.ptr, self._need(), ctypes.byref(q)))
            finally:
                ctx.free()
            self._quality = {
                "num_vertices": q.num_vertices, "num_elements": q.num_elements,
                "min_angle_deg": q.min_angle_deg, "max_angle_deg": q.max_angle_deg,
                "max_aspect": q.max_aspect, "mean_aspect": q.mean_aspect,
                "num_obtuse": q.num_obtuse, "num_right": q.num_right,
                "angle_hist": list(q.angle_hist), "area": q.area,
                "num_degenerate": q.num_degenerate,
            }
        return self._quality

    def neighbor_table(self):
        """(ne, 3) int64: the triangle across the edge opposite each vertex, or -1."""
        if self.neighbors is None:
            out = np.empty(3 * len(self.triangles), dtype=np.int64)
            ctx = _Context()
            try:
                ctx.check(_lib.qtm_mesh_neighbors(ctx.ptr, self._need(), _as(out, ctypes.c_int64)))
            finally:
                ctx.free()
            self.neighbors = out.reshape(-1, 3)
        return self.neighbors

    def to_meshio(self):
        """A meshio.Mesh with the triangles (and the segment edges as "line" cells),
        cell data "region" / "marker", and point data "marker" when present."""
        import meshio

        pts = np.column_stack([self.vertices, np.zeros(len(self.vertices))])
        cells = [("triangle", self.triangles)]
        region = self.triangle_attributes if self.triangle_attributes is not None else np.zeros(len(self.triangles))
        cell_data = {"region": [region], "marker": [np.zeros(len(self.triangles), dtype=np.int32)]}
        if len(self.segments):
            cells.append(("line", self.segments))
            cell_data["region"].append(np.zeros(len(self.segments)))
            cell_data["marker"].append(self.segment_markers)
        point_data = {}
        if self.vertex_markers is not None:
            point_data["marker"] = self.vertex_markers
        for j in range(self.vertex_attributes.shape[1]):
            point_data["attribute_%d" % (j + 1)] = self.vertex_attributes[:, j]
        return meshio.Mesh(pts, cells, point_data=point_data, cell_data=cell_data)

    def close(self):
        if self._ptr is not None:
            _lib.qtm_mesh_free(self._ptr)
            self._ptr = None

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass

    def __repr__(self):
        return "<qtmesh.Mesh %d vertices, %d triangles, %s domain, %s>" % (
            len(self.vertices), len(self.triangles), self.info["domain"],
            "reduced" if self.info["reduced"] else "raw")


class _Context:
    def __init__(self):
        self.ptr = _lib.qtm_context_new()
        if not self.ptr:
            raise MemoryError("qtmesh: out of memory creating a context")

    def check(self, status):
        if status != 0:
            msg = _lib.qtm_context_message(self.ptr)
            raise QtmeshError(status, msg.decode(errors="replace") if msg else "qtmesh error %d" % status)

    def free(self):
        if self.ptr:
            _lib.qtm_context_free(self.ptr)
            self.ptr = None


def mesh(points, segments=None, holes=None, regions=None, guarantee="aspect", domain="auto",
         size=None, raw=False, max_vertices=0, strict=False, segment_markers=None,
         point_attributes=None, point_markers=None, split_crossings=False, size_field=None):
    """Meshes a point set or a planar straight-line graph.

    points: (n, 2) coordinates. segments: (m, 2) 0-based point indices (Triangle -p);
    segment_markers: (m,) ints. holes: (h, 2) points inside holes. regions: (r, 3) or
    (r, 4) rows x, y, attribute[, max_area]. guarantee: "aspect" (Theorems 1 / 6-8),
    "nonobtuse" (Theorem 2) or "acute" (Theorem 4). domain: "auto", "hull", "box" or
    "root" for point sets. size: no edge longer than this. raw: the paper's
    construction without the size reduction. max_vertices: refuse larger meshes.
    point_attributes (n, a) / point_markers (n,): Triangle .node columns.
    split_crossings: segments that cross get a vertex at the (rounded) crossing and are
    split there, as Triangle does; otherwise crossing segments raise QtmeshError.
    size_field: the wanted edge length per place (docs/size-field.md): a callable
    h(x, y) -> length (inf: no constraint), or a background mesh (vertices (n, 2),
    triangles (t, 3) counterclockwise, h (n,)) interpolated linearly (no constraint
    outside it); every edge is then at most h at its midpoint.
    Returns a Mesh; raises QtmeshError (library message) or ValueError (bad arrays).
    """
    if guarantee not in GUARANTEES:
        raise ValueError("guarantee must be one of %s" % ", ".join(GUARANTEES))
    if domain not in DOMAINS:
        raise ValueError("domain must be one of %s" % ", ".join(DOMAINS))
    pts = _points_array(points, "points", 2)
    ctx = _Context()
    inp = ctypes.c_void_p()
    out = ctypes.c_void_p()
    split_warnings = ""
    field = ctypes.c_void_p()
    callback = None  # kept alive until generate returns
    try:
        ctx.check(_lib.qtm_input_new(ctx.ptr, 2, ctypes.byref(inp)))
        ctx.check(_lib.qtm_input_add_points(ctx.ptr, inp, len(pts), _as(pts, ctypes.c_double)))
        if point_attributes is not None:
            pa = np.ascontiguousarray(point_attributes, dtype=np.float64)
            if pa.ndim == 1:
                pa = pa.reshape(-1, 1)
            if pa.shape[0] != len(pts):
                raise ValueError("point_attributes must have one row per point")
            ctx.check(_lib.qtm_input_set_point_attributes(ctx.ptr, inp, pa.shape[1], _as(pa, ctypes.c_double)))
        if point_markers is not None:
            pm = np.ascontiguousarray(point_markers, dtype=np.int32)
            if pm.shape != (len(pts),):
                raise ValueError("point_markers must have one value per point")
            ctx.check(_lib.qtm_input_set_point_markers(ctx.ptr, inp, _as(pm, ctypes.c_int32)))
        if segments is not None:
            seg = np.asarray(segments)
            if seg.ndim != 2 or seg.shape[1] != 2:
                raise ValueError("segments must have shape (m, 2)")
            if len(seg) and (seg.min() < 0 or seg.max() >= len(pts)):
                raise ValueError("segment endpoints must be point indices in 0..%d" % (len(pts) - 1))
            seg = np.ascontiguousarray(seg, dtype=np.uint32)
            mk = None
            if segment_markers is not None:
                mk = np.ascontiguousarray(segment_markers, dtype=np.int32)
                if mk.shape != (len(seg),):
                    raise ValueError("segment_markers must have one value per segment")
            ctx.check(_lib.qtm_input_add_segments(ctx.ptr, inp, len(seg), _as(seg, ctypes.c_uint32),
                                                  _as(mk, ctypes.c_int32) if mk is not None else None))
        if holes is not None:
            h = _points_array(holes, "holes", 2)
            ctx.check(_lib.qtm_input_add_holes(ctx.ptr, inp, len(h), _as(h, ctypes.c_double)))
        if regions is not None:
            r = np.ascontiguousarray(regions, dtype=np.float64)
            if r.ndim != 2 or r.shape[1] not in (3, 4):
                raise ValueError("regions must have shape (r, 3) or (r, 4): x, y, attribute[, max_area]")
            xy = np.ascontiguousarray(r[:, :2])
            attr = np.ascontiguousarray(r[:, 2])
            area = np.ascontiguousarray(r[:, 3]) if r.shape[1] == 4 else None
            ctx.check(_lib.qtm_input_add_regions(ctx.ptr, inp, len(r), _as(xy, ctypes.c_double),
                                                 _as(attr, ctypes.c_double),
                                                 _as(area, ctypes.c_double) if area is not None else None))
        if split_crossings and segments is not None:
            split = ctypes.c_void_p()
            ctx.check(_lib.qtm_input_split_crossings(ctx.ptr, inp, ctypes.byref(split), None))
            _lib.qtm_input_free(inp)
            inp = split
            # generate starts a new warning list: keep the split's
            split_warnings = (_lib.qtm_context_warnings(ctx.ptr) or b"").decode(errors="replace")
        opt = _native.Options()
        _lib.qtm_options_init_size(ctypes.byref(opt), ctypes.sizeof(opt))
        opt.guarantee = GUARANTEES[guarantee]
        opt.domain = DOMAINS[domain]
        opt.coarsen = 0 if raw else 1
        opt.max_vertices = int(max_vertices)
        opt.strict = 1 if strict else 0
        if size is not None:
            opt.max_size = float(size)
        if callable(size_field):
            def h_of(x, dim, user, f=size_field):
                return float(f(x[0], x[1]))
            callback = _native.SizeFn(h_of)
            opt.size_field = ctypes.cast(callback, ctypes.c_void_p).value
        elif size_field is not None:
            if len(size_field) != 3:
                raise ValueError("size_field must be a callable h(x, y) or (vertices, triangles, h)")
            bv = _points_array(size_field[0], "size_field vertices", 2)
            bt = np.asarray(size_field[1])
            bh = np.ascontiguousarray(size_field[2], dtype=np.float64)
            if bt.ndim != 2 or bt.shape[1] != 3 or (len(bt) and (bt.min() < 0 or bt.max() >= len(bv))):
                raise ValueError("size_field triangles must have shape (t, 3) with vertex indices")
            if bh.shape != (len(bv),):
                raise ValueError("size_field h must have one value per vertex")
            bt = np.ascontiguousarray(bt, dtype=np.uint32)
            ctx.check(_lib.qtm_size_field_new(ctx.ptr, len(bv), _as(bv, ctypes.c_double), _as(bh, ctypes.c_double),
                                              len(bt), _as(bt, ctypes.c_uint32), ctypes.byref(field)))
            opt.size_field = ctypes.cast(_lib.qtm_size_field_eval, ctypes.c_void_p).value
            opt.size_field_user = field.value
        ctx.check(_lib.qtm_generate(ctx.ptr, inp, ctypes.byref(opt), ctypes.byref(out)))
        warnings = split_warnings + (_lib.qtm_context_warnings(ctx.ptr) or b"").decode(errors="replace")
        result = Mesh(out.value, warnings, len(pts))
        out = None
        return result
    finally:
        if out is not None and out.value:
            _lib.qtm_mesh_free(out)
        if inp.value:
            _lib.qtm_input_free(inp)
        if field.value:
            _lib.qtm_size_field_free(field)
        ctx.free()

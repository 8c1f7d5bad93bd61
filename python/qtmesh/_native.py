"""ctypes declarations of libqtmesh's public API (include/qtmesh.h).

Only this module knows the C signatures; qtmesh/__init__.py builds the Python API on
top. The library is the one built into this package by setup.py, or the file named
by the environment variable QTMESH_LIBRARY (e.g. build/libqtmesh.so of a CMake build).
"""
import ctypes
import glob
import os

c_double_p = ctypes.POINTER(ctypes.c_double)
c_u32_p = ctypes.POINTER(ctypes.c_uint32)
c_i32_p = ctypes.POINTER(ctypes.c_int32)
c_i64_p = ctypes.POINTER(ctypes.c_int64)
c_void_p = ctypes.c_void_p
c_size_t = ctypes.c_size_t
status_t = ctypes.c_int


class Options(ctypes.Structure):
    """qtm_options, field for field (include/qtmesh.h)."""

    _fields_ = [
        ("struct_size", c_size_t),
        ("guarantee", ctypes.c_int),
        ("max_vertices", c_size_t),
        ("strict", ctypes.c_int),
        ("max_size", ctypes.c_double),
        ("coarsen", ctypes.c_int),
        ("domain", ctypes.c_int),
        ("threads", ctypes.c_int),
        ("size_field", c_void_p),       # a qtm_size_fn (SizeFn or qtm_size_field_eval)
        ("size_field_user", c_void_p),
    ]


# qtm_size_fn: double (*)(const double *x, int dim, void *user)
SizeFn = ctypes.CFUNCTYPE(ctypes.c_double, c_double_p, ctypes.c_int, c_void_p)


class MeshInfo(ctypes.Structure):
    """qtm_mesh_info."""

    _fields_ = [
        ("domain", ctypes.c_int),
        ("reduced", ctypes.c_int),
        ("guarantee", ctypes.c_int),
        ("max_aspect", ctypes.c_double),
        ("min_angle_deg", ctypes.c_double),
        ("max_angle_deg", ctypes.c_double),
        ("input_angle_deg", ctypes.c_double),
    ]


class Quality(ctypes.Structure):
    """qtm_quality."""

    _fields_ = [
        ("num_vertices", c_size_t),
        ("num_elements", c_size_t),
        ("min_angle_deg", ctypes.c_double),
        ("max_angle_deg", ctypes.c_double),
        ("max_aspect", ctypes.c_double),
        ("mean_aspect", ctypes.c_double),
        ("num_obtuse", c_size_t),
        ("num_right", c_size_t),
        ("angle_hist", c_size_t * 18),
        ("area", ctypes.c_double),
        ("num_degenerate", c_size_t),
    ]


# name: (restype, argtypes) of every function the binding calls.
_SIGNATURES = {
    "qtm_version": (ctypes.c_char_p, []),
    "qtm_context_new": (c_void_p, []),
    "qtm_context_free": (None, [c_void_p]),
    "qtm_context_message": (ctypes.c_char_p, [c_void_p]),
    "qtm_context_warnings": (ctypes.c_char_p, [c_void_p]),
    "qtm_input_new": (status_t, [c_void_p, ctypes.c_int, ctypes.POINTER(c_void_p)]),
    "qtm_input_free": (None, [c_void_p]),
    "qtm_input_split_crossings": (status_t, [c_void_p, c_void_p, ctypes.POINTER(c_void_p),
                                             ctypes.POINTER(c_size_t)]),
    "qtm_input_add_points": (status_t, [c_void_p, c_void_p, c_size_t, c_double_p]),
    "qtm_input_add_segments": (status_t, [c_void_p, c_void_p, c_size_t, c_u32_p, c_i32_p]),
    "qtm_input_add_holes": (status_t, [c_void_p, c_void_p, c_size_t, c_double_p]),
    "qtm_input_add_regions": (status_t, [c_void_p, c_void_p, c_size_t, c_double_p, c_double_p, c_double_p]),
    # qtm_options_init is a macro over this: the size tells a newer library which
    # fields this binding knows (the others keep the library's defaults)
    "qtm_options_init_size": (None, [ctypes.POINTER(Options), c_size_t]),
    "qtm_size_field_new": (status_t, [c_void_p, c_size_t, c_double_p, c_double_p, c_size_t, c_u32_p,
                                      ctypes.POINTER(c_void_p)]),
    "qtm_size_field_free": (None, [c_void_p]),
    "qtm_size_field_eval": (ctypes.c_double, [c_double_p, ctypes.c_int, c_void_p]),
    "qtm_generate": (status_t, [c_void_p, c_void_p, ctypes.POINTER(Options), ctypes.POINTER(c_void_p)]),
    "qtm_mesh_free": (None, [c_void_p]),
    "qtm_mesh_dim": (ctypes.c_int, [c_void_p]),
    "qtm_mesh_num_vertices": (c_size_t, [c_void_p]),
    "qtm_mesh_vertices": (c_double_p, [c_void_p]),
    "qtm_mesh_num_elements": (c_size_t, [c_void_p]),
    "qtm_mesh_nodes_per_element": (ctypes.c_int, [c_void_p]),
    "qtm_mesh_elements": (c_u32_p, [c_void_p]),
    "qtm_mesh_num_input_vertices": (c_size_t, [c_void_p]),
    "qtm_mesh_input_map": (c_u32_p, [c_void_p]),
    "qtm_mesh_num_duplicates_merged": (c_size_t, [c_void_p]),
    "qtm_mesh_get_info": (None, [c_void_p, ctypes.POINTER(MeshInfo)]),
    "qtm_mesh_quality": (status_t, [c_void_p, c_void_p, ctypes.POINTER(Quality)]),
    "qtm_input_set_point_attributes": (status_t, [c_void_p, c_void_p, c_size_t, c_double_p]),
    "qtm_input_set_point_markers": (status_t, [c_void_p, c_void_p, c_i32_p]),
    "qtm_mesh_element_attributes": (c_double_p, [c_void_p]),
    "qtm_mesh_vertex_markers": (c_i32_p, [c_void_p]),
    "qtm_mesh_num_vertex_attributes": (c_size_t, [c_void_p]),
    "qtm_mesh_vertex_attributes": (c_double_p, [c_void_p]),
    "qtm_mesh_num_segment_edges": (c_size_t, [c_void_p]),
    "qtm_mesh_segment_edges": (c_u32_p, [c_void_p]),
    "qtm_mesh_segment_edge_markers": (c_i32_p, [c_void_p]),
    "qtm_mesh_neighbors": (status_t, [c_void_p, c_void_p, c_i64_p]),
}


def _library_path():
    env = os.environ.get("QTMESH_LIBRARY")
    if env:
        return env
    here = os.path.dirname(os.path.abspath(__file__))
    built = sorted(glob.glob(os.path.join(here, "_libqtmesh*.so")))
    if built:
        return built[0]
    raise ImportError("qtmesh: the compiled library is missing from %s; install the package with "
                      "'pip install ./python' from the qtmesh source tree, or set QTMESH_LIBRARY" % here)


def load():
    lib = ctypes.CDLL(_library_path())
    for name, (restype, argtypes) in _SIGNATURES.items():
        fn = getattr(lib, name)
        fn.restype, fn.argtypes = restype, argtypes
    return lib

/* Mesh readers: Triangle .node + .ele pair, Gmsh MSH 4.1 / 2.2 ASCII and VTK XML .vtu.
 * Errors: QTM_ERR_INPUT "FILE:LINE: what is wrong", QTM_ERR_USAGE for an unknown
 * extension, QTM_ERR_NOMEM. */
#ifndef QTM_IO_MESH_READER_H
#define QTM_IO_MESH_READER_H

#include "../core.h"

/* Reads a mesh, choosing the format by extension: BASE.ele or BASE.node (reads both
 * BASE.node and BASE.ele), .msh or .vtu. On failure *out is NULL. The mesh has n_input = 0
 * (a file does not say which vertices were input points). */
qtm_status qtm_io_read_mesh(qtm_context *ctx, const char *path, qtm_mesh **out);

/* The Triangle pair: base is the path without extension. */
qtm_status qtm_io_read_triangle_mesh(qtm_context *ctx, const char *base, qtm_mesh **out);

/* Gmsh MSH 4.1 ASCII ($Nodes/$Elements with entity blocks) or 2.2 ASCII (tags on the
 * element lines: the first is the physical tag). Triangles (type 2) make a
 * 2D mesh (all z must be 0), with the lines (type 1) as segment edges (marker = the
 * physical tag, 0 without); if tetrahedra (type 4) are present they are the elements
 * (a 3D mesh) and triangles and lines are skipped; points are skipped; other types are
 * an error. The first physical tag of an element's entity, if any, goes to elem_attr
 * (none when all elements are in physical group 1 named "domain": what the writer
 * writes for a mesh without regions). $PhysicalNames go to m->names. */
qtm_status qtm_io_read_msh(qtm_context *ctx, const char *path, qtm_mesh **out);

/* VTK XML UnstructuredGrid (.vtu), one <Piece>: DataArrays in ascii, binary (inline
 * base64) or appended (raw or base64) format, uncompressed or zlib-compressed (other
 * compressors are an error for binary arrays), either byte order, UInt32 or UInt64
 * headers. Triangles (VTK type 5)
 * make a 2D mesh (all z must be 0), with the lines (type 3) as segment edges; if
 * tetrahedra (10) are present they are the elements (a 3D mesh) and the rest is
 * skipped; vertices (1) are skipped; other types are an error. Cell data "region" goes
 * to elem_attr (dropped unless every value is an integer), "marker" to the edge markers
 * (1 without it); meshio's "gmsh:physical" stands in for either when it is absent. */
qtm_status qtm_io_read_vtu(qtm_context *ctx, const char *path, qtm_mesh **out);

/* 1 if path ends with ext (e.g. ".msh", compared case-insensitively). */
int qtm_io_has_ext(const char *path, const char *ext);

#endif

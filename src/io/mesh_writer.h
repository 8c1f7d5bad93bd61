/* Mesh writers. Every writer writes to a temporary file next to the target and renames
 * it on success; on failure no output file is left behind (and an existing target is
 * untouched). Coordinates are written so that they read back bit-exact.
 * Errors: QTM_ERR_INPUT "PATH: cannot create/write ...: reason", QTM_ERR_USAGE (unknown
 * extension, or a mesh the format cannot hold), QTM_ERR_NOMEM. */
#ifndef QTM_IO_MESH_WRITER_H
#define QTM_IO_MESH_WRITER_H

#include "../core.h"
#include "qtmesh_io.h" /* qtm_svg_view */

/* Chooses the format by extension: .node or .ele (writes the BASE.node + BASE.ele pair),
 * .edge (BASE.edge and the BASE.node it names), .neigh (BASE.node, .ele and .neigh),
 * .msh (Gmsh 4.1 ASCII), .vtu (VTK XML, ASCII), .vtk (legacy VTK), .mesh (MEDIT),
 * .off, .svg (picture). */
qtm_status qtm_io_write_mesh(qtm_context *ctx, const qtm_mesh *m, const char *path);

/* Triangle's pair BASE.node + BASE.ele, and BASE.edge when the mesh has segment edges:
 * 1-based; .node with the vertex attributes and always a marker column (0 when the
 * mesh has no markers), .ele with the region attribute (exact) when present. */
qtm_status qtm_io_write_triangle(qtm_context *ctx, const qtm_mesh *m, const char *base);
/* Any set of Triangle's files for BASE, all or nothing: QTM_IO_NODE, _ELE, _EDGE (the
 * segment edges, or the boundary edges when the mesh has none), _EDGE_IF_ANY (only
 * when the mesh has segment edges, not only the boundary of a root box), _NEIGH (neighbours, -1 for none). */
enum { QTM_IO_NODE = 1, QTM_IO_ELE = 2, QTM_IO_EDGE = 4, QTM_IO_EDGE_IF_ANY = 8, QTM_IO_NEIGH = 16 };
qtm_status qtm_io_write_triangle_set(qtm_context *ctx, const qtm_mesh *m, const char *base, unsigned parts);
/* Gmsh MSH 4.1 ASCII, z = 0; one surface entity, or one per region attribute (with
 * physical tag = the attribute when all are positive, else 1, 2, ... in sorted order);
 * the segment edges as line elements in one curve entity per marker (physical tag
 * likewise), named "boundary M"; docs/output-formats.md. */
qtm_status qtm_io_write_msh(qtm_context *ctx, const qtm_mesh *m, const char *path);
/* VTK XML UnstructuredGrid, ASCII; the segment edges as VTK_LINE cells after the
 * triangles; cell data "region" when elem_attr is present (0 on lines) and "marker"
 * when there are segment edges (0 on triangles). */
qtm_status qtm_io_write_vtu(qtm_context *ctx, const qtm_mesh *m, const char *path);
/* SVG picture, about 1000 px: triangles filled by smallest angle (red 0 deg -> green
 * 30 deg -> blue 60 deg), thin edges, input vertices as dots. 2D triangles only.
 * Shows the whole mesh (QTM_SVG_VIEW_MESH, what qtm_io_write_svg does) or the input
 * points with a 5% margin (QTM_SVG_VIEW_INPUT; triangles beyond it are cut off). */
qtm_status qtm_io_write_svg(qtm_context *ctx, const qtm_mesh *m, const char *path);
qtm_status qtm_io_write_svg_view(qtm_context *ctx, const qtm_mesh *m, const char *path, int view);

/* Legacy VTK ASCII unstructured grid (cell data "region" when present). */
qtm_status qtm_io_write_vtk(qtm_context *ctx, const qtm_mesh *m, const char *path);
/* MEDIT .mesh (MeshVersionFormatted 2): 1-based, vertex refs = markers, element refs =
 * region attributes (0 when absent), Edges = the segment edges with ref = marker. */
qtm_status qtm_io_write_medit(qtm_context *ctx, const qtm_mesh *m, const char *path);
/* OFF: 0-based faces, z = 0 for 2D meshes. */
qtm_status qtm_io_write_off(qtm_context *ctx, const qtm_mesh *m, const char *path);

/* Triangle .poly of the output: all vertices (attributes, markers), the segment edges
 * as segments (the boundary edges when the mesh has none), the input's holes and
 * regions, so that meshing it again meshes the same domain. A mesh that carries no
 * segments (read from a file) gets derived ones: its boundary (marker 1) and the edges
 * between region attributes (marker 0), a hole point beside each clockwise boundary
 * loop and a region point per connected region (src/io/poly_domain.c). */
qtm_status qtm_io_write_poly(qtm_context *ctx, const qtm_mesh *m, const char *path);

#endif

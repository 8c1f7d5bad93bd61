/* Mesh writers. Every writer writes to a temporary file next to the target and renames
 * it on success; on failure no output file is left behind (and an existing target is
 * untouched). Coordinates are written so that they read back bit-exact.
 * Errors: QTM_ERR_INPUT "PATH: cannot create/write ...: reason", QTM_ERR_USAGE (unknown
 * extension, or a mesh the format cannot hold), QTM_ERR_NOMEM. */
#ifndef QTM_IO_MESH_WRITER_H
#define QTM_IO_MESH_WRITER_H

#include "../core.h"

/* Chooses the format by extension: .node or .ele (writes the BASE.node + BASE.ele pair),
 * .msh (Gmsh 4.1 ASCII), .vtu (VTK XML, ASCII), .vtk (legacy VTK), .mesh (MEDIT),
 * .off, .svg (picture). */
qtm_status qtm_io_write_mesh(qtm_context *ctx, const qtm_mesh *m, const char *path);

/* Triangle's pair BASE.node + BASE.ele: 1-based, markers and the first region
 * attribute when present. */
qtm_status qtm_io_write_triangle(qtm_context *ctx, const qtm_mesh *m, const char *base);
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
 * 30 deg -> blue 60 deg), thin edges, input vertices as dots. 2D triangles only. */
qtm_status qtm_io_write_svg(qtm_context *ctx, const qtm_mesh *m, const char *path);

/* Legacy VTK ASCII unstructured grid (cell data "region" when present). */
qtm_status qtm_io_write_vtk(qtm_context *ctx, const qtm_mesh *m, const char *path);
/* MEDIT .mesh (MeshVersionFormatted 2): 1-based, vertex refs = markers, element refs =
 * region attributes (0 when absent), Edges = the segment edges with ref = marker. */
qtm_status qtm_io_write_medit(qtm_context *ctx, const qtm_mesh *m, const char *path);
/* OFF: 0-based faces, z = 0 for 2D meshes. */
qtm_status qtm_io_write_off(qtm_context *ctx, const qtm_mesh *m, const char *path);

/* Triangle .edge: the mesh's segment edges (m->edges) with their markers, 1-based. */
qtm_status qtm_io_write_edge(qtm_context *ctx, const qtm_mesh *m, const char *path);
/* Triangle .poly of the output: all vertices, the segment edges as segments, no holes. */
qtm_status qtm_io_write_poly(qtm_context *ctx, const qtm_mesh *m, const char *path);

#endif

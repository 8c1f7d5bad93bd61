/* qtmesh file I/O: Triangle, Gmsh, VTK, MEDIT, OFF and SVG files (companion of
 * qtmesh.h, same conventions: a status per call, the message in the context).
 * MIT licence, see LICENSE. */
#ifndef QTMESH_IO_H
#define QTMESH_IO_H

#include "qtmesh.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Reads an input by extension: a Triangle .node (points, with their attributes and
 * markers) or .poly (points, segments, holes, regions). On failure *out is NULL and
 * the message says FILE:LINE: what is wrong. QTM_ERR_INPUT for a bad file,
 * QTM_ERR_IO for one that cannot be opened (missing, a directory, no permission) or
 * read, QTM_ERR_USAGE for an unknown extension or a NULL argument, QTM_ERR_NOMEM. */
QTM_API qtm_status qtm_read_input(qtm_context *ctx, const char *path, qtm_input **out);

/* Reads a mesh by extension: BASE.ele or BASE.node (reads the Triangle pair; vertex
 * attributes and markers, the first element attribute), or .msh (Gmsh 4.1 or 2.2
 * ASCII; the physical tag as element attribute). Errors as qtm_read_input. */
QTM_API qtm_status qtm_read_mesh(qtm_context *ctx, const char *path, qtm_mesh **out);

/* Writes a mesh by extension: .node or .ele (the Triangle pair BASE.node + BASE.ele,
 * and BASE.edge when the mesh has segment edges), .edge (BASE.edge and the BASE.node
 * it names), .neigh (BASE.node, BASE.ele and BASE.neigh), .poly, .msh (Gmsh 4.1),
 * .vtu, .vtk, .mesh (MEDIT), .off, .svg (a picture). Files are written to a temporary
 * name and renamed on success: a failure leaves no partial file. QTM_ERR_IO when
 * a file cannot be created, written or renamed (the message gives the system's
 * reason), QTM_ERR_CANCELLED when the progress callback stopped the writing, QTM_ERR_USAGE for an unknown extension or a mesh the
 * format cannot hold, QTM_ERR_NOMEM. */
QTM_API qtm_status qtm_write_mesh(qtm_context *ctx, const qtm_mesh *m, const char *path);

/* What an .svg picture frames: the whole mesh (what qtm_write_mesh draws), or the
 * input points with a 5% margin (triangles beyond it are cut off). */
typedef enum qtm_svg_view { QTM_SVG_VIEW_MESH = 0, QTM_SVG_VIEW_INPUT = 1 } qtm_svg_view;
QTM_API qtm_status qtm_write_svg(qtm_context *ctx, const qtm_mesh *m, const char *path, qtm_svg_view view);

/* Reads a size field (qtm_size_field_new) from a Triangle mesh: path is BASE.node or
 * BASE.ele (both are read); the FIRST vertex attribute of BASE.node is the wanted edge
 * length h. Errors as qtm_read_input: FILE:LINE of the point or triangle at fault for
 * a bad length or a triangle that is degenerate, inverted or overlaps another. */
QTM_API qtm_status qtm_read_size_field(qtm_context *ctx, const char *path, qtm_size_field **out);

/* 1 when path ends with ext (".node", compared case-insensitively), else 0. */
QTM_API int qtm_path_has_extension(const char *path, const char *ext);

#ifdef __cplusplus
}
#endif
#endif

/* Lines shared by the Triangle-format writers (.node, .edge, .poly). Private to src/io. */
#ifndef QTM_IO_TRIANGLE_LINES_H
#define QTM_IO_TRIANGLE_LINES_H

#include "outbuf.h"

/* "<nv> <dim> <#attributes> 1" */
void qtm_io_put_node_header(qtm_outbuf *ob, const qtm_mesh *m);
/* "<i+1> <coords> <attributes> <marker>" (marker 0 when the mesh has none) */
void qtm_io_put_node_line(qtm_outbuf *ob, const qtm_mesh *m, size_t i);
/* "<#edges> 1" and one line per edge with its marker: the mesh's segment edges, or,
 * when it has none, its boundary edges (edges in one triangle) with marker 1.
 * QTM_ERR_NOMEM on failure. */
qtm_status qtm_io_put_edge_lines(qtm_context *ctx, qtm_outbuf *ob, const qtm_mesh *m);
/* TetGen's .face of a tetrahedral mesh: "<#faces> 1" and one line per boundary face
 * (outward, marker 1). QTM_ERR_NOMEM / QTM_ERR_LIMIT on failure. */
qtm_status qtm_io_put_face_lines(qtm_context *ctx, qtm_outbuf *ob, const qtm_mesh *m);

#endif

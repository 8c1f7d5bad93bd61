/* Theorem 9 (paper Sec. 6) in 3D: a tetrahedral mesh of the root box whose vertices
 * include every input point bit-exact, each tetrahedron within the bound of
 * theorem9_bound.h. Stages: root box, required levels (nearest neighbours), the shared
 * refinement fixpoint (src/tree/point_refine.c, 3^3 - 1 equal neighbours, strong 2:1
 * balance), warping (nearest corner to the point), then every leaf as tetrahedra
 * (theorem9_leaf.c), each checked as it is made. docs/theorem9.md. */
#ifndef QTM_THEOREM9_MESHER_H
#define QTM_THEOREM9_MESHER_H

#include "../core.h"

/* pts: n distinct finite points (x, y, z); opt: max_size, max_vertices, threads
 * ignored. *out: vertices 0..n-1 are the points in their order. */
qtm_status qtm_mesh_theorem9(qtm_context *ctx, size_t n, const double *pts, const qtm_options *opt, qtm_mesh **out);

#endif

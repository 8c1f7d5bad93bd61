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

/* Theorem 10's Steiner set Y (paper Sec. 6): the same tree and warp, and *out holds the
 * corners of every leaf after warping as its vertices (0..n-1 the points), no elements.
 * The Delaunay tetrahedralization of Y is src/mesh3d/theorem10.c's. */
qtm_status qtm_theorem10_points(qtm_context *ctx, size_t n, const double *pts, const qtm_options *opt, qtm_mesh **out);

#endif

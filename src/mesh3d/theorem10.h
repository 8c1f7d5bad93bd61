/* Theorem 10 (paper Sec. 6) in 3D: Steiner points Y (the input and the corners of
 * Theorem 9's octree leaves after warping) whose Delaunay tetrahedralization, computed by
 * libqhull_r, has O(|Y|) tetrahedra. Without the paper's cluster shortcut (Theorem 3's
 * recursion) |Y| is O(n log A), the octree's size; docs/theorem10.md. */
#ifndef QTM_THEOREM10_H
#define QTM_THEOREM10_H

#include "../core.h"

qtm_status qtm_mesh_theorem10(qtm_context *ctx, size_t n, const double *pts, const qtm_options *opt, qtm_mesh **out);

#endif

/* The Delaunay tetrahedralization of a 3D point set, computed by libqhull_r (Debian
 * libqhull-dev; reentrant: one qhT per call, no global state). Cospherical points (the
 * octree corners of Theorem 10 are full of them) are split by a tiny deterministic
 * lifting perturbation (see the .c); the result's empty-sphere property is checked by
 * the tests. scale2[i]: the squared distance from point i to its nearest neighbour. */
#ifndef QTM_DELAUNAY_QHULL_H
#define QTM_DELAUNAY_QHULL_H

#include "../core.h"

/* pts: n points (x, y, z), at least 4 not coplanar. *tets: 4 * *nt vertex indices,
 * every tetrahedron positively oriented (det[b-a; c-a; d-a] > 0) and none flat: flat
 * caps on a side of the bounding box are dropped (the side is covered without them),
 * other flat ones are dropped and counted in *nflat (then the result is not a valid
 * mesh: the caller refuses it).
 * QTM_ERR_INPUT for points qhull cannot triangulate (coplanar), QTM_ERR_NOMEM. */
qtm_status qtm__delaunay3(qtm_context *ctx, size_t n, const double *pts, const double *scale2, uint32_t **tets,
                          size_t *nt, size_t *nflat);

#endif

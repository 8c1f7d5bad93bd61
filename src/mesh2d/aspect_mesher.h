/* Theorem 1: triangulation of a planar point set with aspect ratio <= 4. */
#ifndef QTM_ASPECT_MESHER_H
#define QTM_ASPECT_MESHER_H
#include "../core.h"

/* pts: n >= 2 distinct finite points (2n doubles). On success *out holds a mesh of the
 * whole root box whose first n vertices are pts, bit-exact, in order. */
qtm_status qtm_mesh_aspect(qtm_context *ctx, size_t n, const double *pts, const qtm_options *opt,
                           qtm_mesh **out);

#endif

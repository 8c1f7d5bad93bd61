/* The driver of the point constructions (Theorems 1, 2 and 4): one pipeline, each
 * theorem a construction (src/construct/construction.h) plugged into it. */
#ifndef QTM_MESH_PIPELINE_H
#define QTM_MESH_PIPELINE_H

#include "construct/construction.h"

/* The construction of a point-set guarantee (aspect, nonobtuse, acute), or NULL. */
const qtm_construction *qtm_construction_for(qtm_guarantee g);

/* pts: n >= 2 distinct finite points (2n doubles). On success *out holds a mesh of the
 * whole root box whose first n vertices are pts, bit-exact, in order: the stages root
 * box -> required levels -> refine -> balance -> warp -> emit -> check, then (when
 * opt->coarsen) reduce -> check. */
qtm_status qtm_mesh_points(qtm_context *ctx, const qtm_construction *c, size_t n, const double *pts,
                           const qtm_options *opt, qtm_mesh **out);
/* The same without the reduction (the raw construction, what --raw writes; tests). */
qtm_status qtm_construct_points(qtm_context *ctx, const qtm_construction *c, size_t n, const double *pts,
                                const qtm_options *opt, qtm_mesh **out);

#endif

/* qtm_generate's 3D point sets (Theorems 9 and 10, src/mesh3d): which options have a 3D
 * construction, and the construction for the deduplicated points. The deduplication,
 * the input map and the mesh info are generate.c's, shared with 2D. */
#ifndef QTM_GENERATE3D_H
#define QTM_GENERATE3D_H

#include "../core.h"

/* QTM_OK, or QTM_ERR_UNSUPPORTED for options with no 3D construction yet (other
 * guarantees, a box or hull domain, a size field, segments): refused, never ignored. */
qtm_status qtm__3d_supported(qtm_context *ctx, const qtm_input *in, const qtm_options *opt);
/* Theorem 10 with opt->delaunay, else Theorem 9, on n distinct points. */
qtm_status qtm__mesh_points_3d(qtm_context *ctx, size_t n, const double *pts, const qtm_options *opt, qtm_mesh **out);

#endif

/* qtm_generate for 3D point sets (Theorem 9, src/mesh3d/theorem9_mesher.c): options
 * that have no 3D construction yet are refused, not ignored; exact duplicates merged
 * (or refused with strict); the map from input points to vertices attached. */
#ifndef QTM_GENERATE3D_H
#define QTM_GENERATE3D_H

#include "../core.h"

qtm_status qtm__generate_3d(qtm_context *ctx, const qtm_input *in, const qtm_options *opt, qtm_mesh **out);

#endif

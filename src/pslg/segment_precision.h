/* Whether doubles can hold the new vertices a mesh needs on the input's slanted
 * segments closely enough to be recognised on them. Prefix qtm_pslg_. */
#ifndef QTM_PSLG_SEGMENT_PRECISION_H
#define QTM_PSLG_SEGMENT_PRECISION_H

#include "../core.h"

/* A point placed on a segment that is neither horizontal nor vertical is rounded to
 * doubles, up to sqrt 2 * 2^-53 * M off the segment (M the largest coordinate
 * magnitude). Both checkers (qtmesh check, meshcheck.py) find a segment's chain within
 * 1e-9 of the input's diameter D (QTM_SEGMENT_TOL, src/geom/tolerances.h); when the
 * rounding can exceed that, no mesh of the input can be recognised as one (a 1.2e-4
 * wedge at 1e6: tests/data/thm8/offset_wedge.poly). QTM_ERR_INPUT naming a slanted
 * segment in that case (only when one exists), else QTM_OK. */
qtm_status qtm_pslg_check_precision(qtm_context *ctx, const qtm_input *in);

#endif

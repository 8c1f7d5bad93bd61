/* Tolerances shared by the meshers' input checks and the checker, so that what the
 * meshers accept is what the checker verifies (and neither includes the other). */
#ifndef QTM_GEOM_TOLERANCES_H
#define QTM_GEOM_TOLERANCES_H

/* Segment chains may pass through vertices this far (relative to the diameter of the
 * input points) from the segment: Steiner points splitting a slanted segment are
 * rounded to doubles. Same rule and value as meshcheck.py. */
#define QTM_SEGMENT_TOL 1e-9

#endif

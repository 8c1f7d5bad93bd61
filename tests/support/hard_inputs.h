#ifndef QTM_TEST_HARD_INPUTS_H
#define QTM_TEST_HARD_INPUTS_H
#include "qtmesh.h"
/* Meshes every hard input with opt and checks validity, input points, coverage and
 * aspect ratio <= aspect_bound (plus tma_max_angle/tma_min_angle); with fit_log, also
 * that size on the graded pairs grows like log(alpha). Returns 0 when all hold. */
int hard_inputs_suite(const qtm_options *opt, double aspect_bound, int fit_log);
#endif

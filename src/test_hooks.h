/* TEST HOOKS: library entry points only the tests call (variants of the constructions
 * that the library itself never runs). */
#ifndef QTM_TEST_HOOKS_H
#define QTM_TEST_HOOKS_H
#include "core.h"

/* The raw Theorem 4 mesh with the earlier construction instead of point blocks: every
 * point gets the grid-shifted point tile with shift depth k (h = l / 2^k, 0..4; k = 4
 * always fits, smaller k only at the levels where the point allows it, so an input may
 * be refused with QTM_ERR_INPUT). docs/theorem4.md. */
qtm_status qtm__test_theorem4_grid_shift(qtm_context *ctx, size_t n, const double *pts, const qtm_options *opt, int k,
                                         qtm_mesh **out);

#endif

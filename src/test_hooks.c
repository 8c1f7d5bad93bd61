/* Test hooks (test_hooks.h): the constructions' test variants, run by the same driver. */
#include "test_hooks.h"
#include "mesh_pipeline.h"
#include "construct/theorem4.h"

qtm_status qtm__test_theorem4_grid_shift(qtm_context *ctx, size_t n, const double *pts, const qtm_options *opt, int k,
                                         qtm_mesh **out)
{
    *out = NULL;
    if (k < 0 || k > QTM_THEOREM4_MAX_SHIFT_DEPTH)
        return qtm__fail(ctx, QTM_ERR_USAGE, "shift depth %d out of range", k);
    qtm_construction c = qtm_theorem4;
    c.name = "theorem4-grid-shift-test";
    c.norm = QTM_NN_EUCLIDEAN; /* its separation is Euclidean */
    c.test_variant = k + 1;
    return qtm_construct_points(ctx, &c, n, pts, opt, out);
}

/* See segment_precision.h. */
#include "segment_precision.h"
#include "../geom/tolerances.h"
#include <math.h>

qtm_status qtm_pslg_check_precision(qtm_context *ctx, const qtm_input *in)
{
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY}, M = 0;
    for (size_t i = 0; i < in->n; i++)
        for (int d = 0; d < 2; d++) {
            double v = in->pts[2 * i + (size_t)d];
            lo[d] = fmin(lo[d], v);
            hi[d] = fmax(hi[d], v);
            M = fmax(M, fabs(v));
        }
    double D = hypot(hi[0] - lo[0], hi[1] - lo[1]);
    double err = sqrt(2.0) * 0x1p-53 * M, tol = QTM_SEGMENT_TOL * D;
    if (!(err > tol))
        return QTM_OK;
    for (size_t s = 0; s < in->nseg; s++) {
        const double *a = in->pts + 2 * (size_t)in->seg[2 * s], *b = in->pts + 2 * (size_t)in->seg[2 * s + 1];
        if (a[0] != b[0] && a[1] != b[1])
            return qtm__fail(ctx, QTM_ERR_INPUT,
                             "the coordinates are too coarse for the input's size: vertices on the slanted segment "
                             "%zu are rounded up to %.3g off it (coordinates up to %.6g), more than 1e-9 of the "
                             "input's diameter %.6g within which a segment's chain is checked; translate the input "
                             "nearer the origin",
                             (in->seg_orig ? in->seg_orig[s] : s) + 1, err, M, D);
    }
    return QTM_OK;
}

/* The size field as the constructions and reducers ask it (size_field.h). */
#include "size_field.h"
#include <math.h>

void qtm__size_of(const qtm_options *opt, qtm__size *s)
{
    s->fn = opt ? opt->size_field : NULL;
    s->user = opt ? opt->size_field_user : NULL;
    s->bg = s->fn == qtm_size_field_eval ? (const qtm_size_field *)s->user : NULL;
    s->probe = 0;
}

/* Samples per axis over a width w: odd, 3 to 33, spaced at most probe where it can. */
static int samples(const qtm__size *s, double w)
{
    if (!(s->probe > 0) || !(w > 2 * s->probe))
        return 3;
    double k = ceil(w / s->probe);
    int n = k > 32 ? 33 : (int)k + 1;
    return n | 1;
}

double qtm__size_at(const qtm__size *s, double x, double y)
{
    if (!s->fn)
        return INFINITY;
    double p[2] = {x, y};
    return s->fn(p, 2, s->user);
}

double qtm__size_box_min(const qtm__size *s, double x0, double y0, double x1, double y1, double where[2])
{
    if (!s->fn)
        return INFINITY;
    if (s->bg) {
        double lo[2] = {x0, y0}, hi[2] = {x1, y1};
        return qtm__size_field_box_min(s->bg, lo, hi, where);
    }
    double best = INFINITY;
    int nx = samples(s, x1 - x0), ny = samples(s, y1 - y0);
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
            double p[2] = {i == nx - 1 ? x1 : x0 + i * (x1 - x0) / (nx - 1),
                           j == ny - 1 ? y1 : y0 + j * (y1 - y0) / (ny - 1)};
            double v = s->fn(p, 2, s->user);
            if (!(v > 0) || v < best) {
                best = v;
                where[0] = p[0];
                where[1] = p[1];
                if (!(v > 0))
                    return v;
            }
        }
    return best;
}

qtm_status qtm__size_bad(qtm_context *ctx, double v, const double where[2])
{
    return qtm__fail(ctx, QTM_ERR_INPUT,
                     "the size field is %g at (%.17g, %.17g): it must be a positive length (+infinity: no constraint)",
                     v, where[0], where[1]);
}

int qtm__size_edge_ok(const qtm__size *s, const double *a, const double *b)
{
    if (!s->fn)
        return 1;
    double dx = b[0] - a[0], dy = b[1] - a[1];
    double h = qtm__size_at(s, 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]));
    return dx * dx + dy * dy <= h * h; /* NaN h: rejected */
}

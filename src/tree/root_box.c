/* Root box placement and exact grid coordinates. */
#include "root_box.h"
#include "tree_key.h"
#include <math.h>

int qtm_root_init(qtm_root *r, int d, size_t n, const double *pts, int key_max_level)
{
    double lo[3], hi[3];
    r->d = d;
    for (int a = 0; a < d; a++) {
        lo[a] = INFINITY;
        hi[a] = -INFINITY;
    }
    for (size_t i = 0; i < n; i++)
        for (int a = 0; a < d; a++) {
            double v = pts[i * (size_t)d + (size_t)a];
            if (!isfinite(v))
                return -1;
            lo[a] = v < lo[a] ? v : lo[a];
            hi[a] = v > hi[a] ? v : hi[a];
        }
    double s = 0.0;
    for (int a = 0; a < d; a++)
        s = fmax(s, hi[a] - lo[a]);
    if (!isfinite(s))
        return -2; /* the extent itself overflows */
    if (!(s > 0.0))
        return -1;
    int e;
    frexp(s, &e); /* s in [2^(e-1), 2^e) */
    double h0 = ldexp(1.0, e);
    if (ldexp(1.0, e - 1) >= s)
        h0 = ldexp(1.0, e - 1);
    r->side = 8.0 * h0;
    if (!isfinite(r->side))
        return -2; /* the root box would overflow */
    double q = h0 / 2.0;
    double M = 0.0;
    for (int a = 0; a < d; a++) {
        double c = lo[a] / 2.0 + hi[a] / 2.0;
        r->origin[a] = floor((c - r->side / 2.0) / q) * q;
        M = fmax(M, fmax(fabs(r->origin[a]), fabs(r->origin[a] + r->side)));
    }
    r->max_coord = M;
    qtm_root_set_min_box(r, QTM_ROOT_MIN_BOX_ULPS_LOG2, key_max_level);
    return 0;
}

void qtm_root_set_min_box(qtm_root *r, int ulps_log2, int key_max_level)
{
    /* Deepest level whose boxes are at least 2^ulps_log2 ulps of the largest coordinate
     * wide, and never below 2^-1000, so box sides and their squares stay normal. */
    double ulp = ldexp(1.0, ilogb(r->max_coord) - 52);
    double floor_side = fmax(ldexp(ulp, ulps_log2), ldexp(1.0, -1000));
    int finest = 0;
    while (finest < key_max_level - 1 && ldexp(r->side, -(finest + 1)) >= floor_side)
        finest++;
    r->finest = finest;
}

double qtm_root_box_side(const qtm_root *r, int level)
{
    return ldexp(r->side, -level);
}

double qtm_root_coord(const qtm_root *r, int axis, int level, uint64_t k)
{
    return r->origin[axis] + (double)k * ldexp(r->side, -level);
}

void qtm_root_locate(const qtm_root *r, const double *p, int level, uint64_t out[])
{
    double h = ldexp(r->side, -level);
    uint64_t nmax = (level >= 64 ? ~0ULL : (1ULL << level)) - 1;
    for (int a = 0; a < r->d; a++) {
        double t = floor((p[a] - r->origin[a]) / h);
        uint64_t k = t <= 0.0 ? 0 : (t >= (double)nmax ? nmax : (uint64_t)t);
        while (k > 0 && qtm_root_coord(r, a, level, k) > p[a])
            k--;
        while (k < nmax && qtm_root_coord(r, a, level, k + 1) <= p[a])
            k++;
        out[a] = k;
    }
}

qtm_status qtm_root_init_2d(qtm_context *ctx, qtm_root *r, size_t n, const double *pts)
{
    int rr = qtm_root_init(r, 2, n, pts, qtm_key_max_level(2));
    if (rr == -2)
        return qtm__fail(ctx, QTM_ERR_INPUT,
                         "the coordinates are too large: the root box (8 to 16 times the bounding square) "
                         "would overflow double precision; scale the input down");
    if (rr)
        return qtm__fail(ctx, QTM_ERR_INPUT, "the points have no extent or are not finite");
    return QTM_OK;
}

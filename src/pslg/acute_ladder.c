/* A ladder triangulation of the corner triangle I when one leg's vertices are given
 * (a leg on an interface: the other side's mesh put them there; docs/theorem6-8.md
 * section 6a). Chain A runs from the apex along the given leg and on along the base
 * (its vertices are fixed); chain C is a list of candidate points on the free leg,
 * apex outward, the last being the free leg's end (always used). Every triangle has
 * an edge on one chain and its third vertex on the other; one dynamic programme
 * over the front edge (A_i, C_j) maximises the worst quality min(aspect bound /
 * aspect, angle / angle bound). */
#include "acute_corner.h"
#include "../geom/tri_quality.h"
#include <math.h>
#include <stdlib.h>

static double tri_q(const double *a, const double *b, const double *c, double amax, double amin)
{
    if (qtm_tri_area2(a, b, c) == 0)
        return -1;
    double ang[3];
    qtm_tri_angles(a, b, c, ang);
    double mn = fmin(ang[0], fmin(ang[1], ang[2]));
    return fmin(amax / qtm_tri_aspect(a, b, c), mn / amin);
}

qtm_status qtm_acute_ladder(qtm_context *ctx, const double apex[2], size_t na, const double *A, size_t nc,
                            const double *C, double amax, double amin, uint32_t **tri_out, size_t *ntri_out,
                            double *worst)
{
    /* vertex ids: 0 apex, 1..na chain A, na+1..na+nc chain C */
    size_t ns = na * nc;
    double *best = malloc(ns * sizeof *best);
    uint32_t *from = malloc(ns * sizeof *from); /* previous state + 1, 0 at the start */
    uint32_t *tri = malloc(3 * (na + nc + 1) * sizeof *tri);
    if (!best || !from || !tri) {
        free(best);
        free(from);
        free(tri);
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory in the corner ladder");
    }
    for (size_t s = 0; s < ns; s++) {
        best[s] = -INFINITY;
        from[s] = 0;
    }
    for (size_t j = 0; j < nc; j++)
        best[j] = tri_q(apex, A, C + 2 * j, amax, amin); /* state (0, j): triangle apex, A0, Cj */
    for (size_t i = 0; i < na; i++)
        for (size_t j = 0; j < nc; j++) {
            double q0 = best[i * nc + j];
            if (q0 == -INFINITY)
                continue;
            if (i + 1 < na) {
                double q = fmin(q0, tri_q(A + 2 * i, C + 2 * j, A + 2 * (i + 1), amax, amin));
                if (q > best[(i + 1) * nc + j]) {
                    best[(i + 1) * nc + j] = q;
                    from[(i + 1) * nc + j] = (uint32_t)(i * nc + j + 1);
                }
            }
            for (size_t k = j + 1; k < nc; k++) {
                double q = fmin(q0, tri_q(A + 2 * i, C + 2 * j, C + 2 * k, amax, amin));
                if (q > best[i * nc + k]) {
                    best[i * nc + k] = q;
                    from[i * nc + k] = (uint32_t)(i * nc + j + 1);
                }
            }
        }
    size_t s = ns - 1, nt = 0;
    *worst = best[s];
    for (;;) {
        size_t i = s / nc, j = s % nc;
        if (!from[s]) {
            tri[3 * nt] = 0;
            tri[3 * nt + 1] = 1;
            tri[3 * nt + 2] = (uint32_t)(na + 1 + j);
            nt++;
            break;
        }
        size_t p = from[s] - 1, pi = p / nc, pj = p % nc;
        tri[3 * nt] = (uint32_t)(1 + pi);
        tri[3 * nt + 1] = (uint32_t)(na + 1 + pj);
        tri[3 * nt + 2] = pi == i ? (uint32_t)(na + 1 + j) : (uint32_t)(1 + i);
        nt++;
        s = p;
    }
    free(best);
    free(from);
    *tri_out = tri;
    *ntri_out = nt;
    return QTM_OK;
}

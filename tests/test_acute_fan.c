/* qtm_acute_fan (src/pslg/acute_corner.c): several cut wedges at one apex sharing
 * their legs, on a sweep of the configurations the mesher hands it: 1-3 wedges with
 * angles from 0.5 to 85 degrees (at least one below 18.5, less than 180 in all; the
 * mesher splits a wedge of 90 or more into parts below 80), legs of length 1, each
 * base subdivided into edges of a common spacing l (the quadtree's boxes near the leg
 * points are of one size) with end edges of l/2, l or 3l/2, l from 1/16 of the leg to
 * the whole base.
 *
 * Asserted for every case: a valid triangulation of the union of the isosceles
 * triangles (counterclockwise, areas summing to the union's, every edge in at most two
 * triangles with opposite orientations) and Theorem 8's bound for beta the smallest
 * wedge angle (every angle >= min(arctan(1/3), beta), aspect <= max(5, 1/sin beta),
 * 1e-9 slack). (The sweep of docs/theorem6-8.md section 6c also had 150-degree
 * wedges: 114 of 636 such fans missed, hence the split; the counters for wedges of 90
 * or more stay for such experiments.) */
#include "core.h"
#include "geom/predicates.h"
#include "geom/tri_quality.h"
#include "pslg/acute_corner.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "test_check.h"

static const double PI = 3.14159265358979323846;

typedef struct edge {
    uint32_t a, b;
    int dir;
} edge;

static int cmp_edge(const void *x, const void *y)
{
    const edge *p = x, *q = y;
    if (p->a != q->a)
        return p->a < q->a ? -1 : 1;
    return p->b < q->b ? -1 : (p->b > q->b);
}

static size_t ncases, nmiss, nwide, nmiss_wide;
static double worst = INFINITY, worst_wide = INFINITY;

/* K wedges of angles ang[0..K-1] (degrees) from direction 0, legs of length 1; base
 * spacing l, end edges e0 * l and e1 * l. */
static void run_case(qtm_context *ctx, size_t K, const double *ang, double l, double e0, double e1)
{
    double beta = 180, dir[5] = {0};
    for (size_t j = 0; j < K; j++) {
        beta = fmin(beta, ang[j]);
        dir[j + 1] = dir[j] + ang[j];
    }
    double amin = fmin(atan(1.0 / 3.0) * 180 / PI, beta), amax = fmax(5.0, 1 / sin(beta * PI / 180));
    for (size_t j = 0; j < K; j++)
        if ((180 - ang[j]) / 2 < amin)
            return;
    const double apex[2] = {0, 0};
    double *base = malloc(2 * 64 * K * sizeof *base);
    size_t nb[4], n = 0;
    for (size_t j = 0; j < K; j++) {
        double a0[2] = {cos(dir[j] * PI / 180), sin(dir[j] * PI / 180)};
        double a1[2] = {cos(dir[j + 1] * PI / 180), sin(dir[j + 1] * PI / 180)};
        double w = hypot(a1[0] - a0[0], a1[1] - a0[1]);
        /* edges: e0 l, then equal ones near l, then e1 l, or fewer when the base is short */
        double pos[64];
        size_t m = 0;
        pos[m++] = 0;
        if (w > (e0 + e1 + 0.5) * l) {
            size_t mid = (size_t)fmax(0.0, floor((w - (e0 + e1) * l) / l + 0.5));
            if (mid > 60)
                mid = 60;
            double lm = mid ? (w - (e0 + e1) * l) / (double)mid : 0;
            pos[m++] = e0 * l;
            for (size_t i = 0; i + 1 < mid; i++, m++)
                pos[m] = pos[m - 1] + lm;
            pos[m++] = w - e1 * l;
        } else if (w > 1.5 * l) {
            pos[m++] = 0.5 * w;
        }
        pos[m++] = w;
        for (size_t i = 0; i < m; i++) {
            double t = pos[i] / w;
            base[2 * n] = i + 1 == m ? a1[0] : a0[0] + t * (a1[0] - a0[0]);
            base[2 * n + 1] = i + 1 == m ? a1[1] : a0[1] + t * (a1[1] - a0[1]);
            n++;
        }
        nb[j] = m;
    }
    qtm_acute_out out;
    memset(&out, 0, sizeof out);
    double wq;
    qtm_status st = qtm_acute_fan(ctx, apex, K, 0, nb, base, amax, amin, &out, &wq);
    CHECK(st == QTM_OK, "fan K %zu: %s", K, qtm_context_message(ctx));
    if (st) {
        free(base);
        return;
    }
    ncases++;
    double area = 0, want = 0, q = INFINITY;
    for (size_t j = 0; j < K; j++)
        want += 0.5 * sin(ang[j] * PI / 180);
    edge *E = malloc(3 * out.ntri * sizeof *E);
    for (size_t t = 0; t < out.ntri; t++) {
        const uint32_t *v = out.tri + 3 * t;
        const double *a = out.xy + 2 * v[0], *b = out.xy + 2 * v[1], *c = out.xy + 2 * v[2];
        CHECK(qtm_pred_orient2d(a, b, c) > 0, "fan: triangle %zu not ccw", t);
        area += 0.5 * qtm_tri_area2(a, b, c);
        double an[3];
        qtm_tri_angles(a, b, c, an);
        double mn = fmin(an[0], fmin(an[1], an[2]));
        q = fmin(q, fmin(mn / amin, amax / qtm_tri_aspect(a, b, c)));
        for (int k = 0; k < 3; k++) {
            /* the base points of two wedges at a shared leg are one point: compare by
             * coordinates through the smallest id with the same position */
            uint32_t p = v[k], r = v[(k + 1) % 3];
            for (uint32_t s = 0; s < p; s++)
                if (out.xy[2 * s] == out.xy[2 * p] && out.xy[2 * s + 1] == out.xy[2 * p + 1]) {
                    p = s;
                    break;
                }
            for (uint32_t s = 0; s < r; s++)
                if (out.xy[2 * s] == out.xy[2 * r] && out.xy[2 * s + 1] == out.xy[2 * r + 1]) {
                    r = s;
                    break;
                }
            E[3 * t + (size_t)k] = (edge){p < r ? p : r, p < r ? r : p, p < r ? 1 : -1};
        }
    }
    CHECK(fabs(area - want) <= 1e-9 * want, "fan K %zu beta %g: area %.17g, want %.17g", K, beta, area, want);
    qsort(E, 3 * out.ntri, sizeof *E, cmp_edge);
    for (size_t i = 0; i < 3 * out.ntri;) {
        size_t j = i;
        while (j < 3 * out.ntri && E[j].a == E[i].a && E[j].b == E[i].b)
            j++;
        CHECK(j - i <= 2 && (j - i == 1 || E[i].dir != E[i + 1].dir), "fan K %zu: edge %u-%u used %zu times", K,
              E[i].a, E[i].b, j - i);
        i = j;
    }
    int wide = 0;
    for (size_t j = 0; j < K; j++)
        wide |= ang[j] >= 90;
    nwide += (size_t)wide;
    if (wide)
        worst_wide = fmin(worst_wide, q);
    if (q < 1 - 1e-9) {
        nmiss++;
        nmiss_wide += (size_t)wide;
        if (nmiss - nmiss_wide <= 5 && !wide)
            printf("miss: K %zu angles %g %g %g %g, l %g, ends %g %g: quality %.4f\n", K, ang[0], K > 1 ? ang[1] : 0,
                   K > 2 ? ang[2] : 0, K > 3 ? ang[3] : 0, l, e0, e1, q);
    }
    if (!wide)
        worst = fmin(worst, q);
    free(E);
    free(base);
    qtm_acute_out_free(&out);
}

int main(void)
{
    qtm_context *ctx = qtm_context_new();
    static const double A[] = {0.5, 2, 5, 11.5, 15, 18, 30, 60, 80, 85};
    static const double L[] = {1.0 / 16, 0.25, 1};
    static const double EE[] = {0.5, 1, 1.5};
    const size_t na = sizeof A / sizeof A[0];
    for (size_t K = 1; K <= 3; K++) {
        size_t ncomb = 1;
        for (size_t k = 0; k < K; k++)
            ncomb *= na;
        for (size_t c = 0; c < ncomb; c++) {
            double ang[4], s = 0, mn = 180;
            size_t cc = c;
            for (size_t k = 0; k < K; k++, cc /= na) {
                ang[k] = A[cc % na];
                s += ang[k];
                mn = fmin(mn, ang[k]);
            }
            if (s >= 180 || mn > 18.5)
                continue; /* a fan has an acute wedge and opens less than 180 degrees */
            for (size_t li = 0; li < sizeof L / sizeof L[0]; li++)
                for (size_t e0 = 0; e0 < 3; e0++)
                    for (size_t e1 = 0; e1 < 3; e1++)
                        if (K == 1 || (e0 == e1 && li < 2 && (K == 2 || e0 == 1))) /* fewer end variants */
                            run_case(ctx, K, ang, L[li], EE[e0], EE[e1]);
        }
    }
    printf("%zu fan cases (all wedges < 90 degrees: %zu, %zu below the bound); wider wedges: %zu cases, %zu "
           "below the bound (the mesher refuses those: not supported yet); worst quality %.6f / %.6f (>= 1 meets "
           "the bound)\n",
           ncases, ncases - nwide, nmiss - nmiss_wide, nwide, nmiss_wide, worst, worst_wide);
    CHECK(nmiss == nmiss_wide, "fans of wedges < 90 degrees below the bound: %zu", nmiss - nmiss_wide);
    qtm_context_free(ctx);
    return failures ? 1 : 0;
}

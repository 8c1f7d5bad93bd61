/* Test of the gadget table for non-central points (src/construct/theorem2_table.c,
 * docs/nonobtuse.md sec. 3): for every subcell with a gadget and every quadrant, at
 * the subcell's 4 corners, EXACTLY in 64-bit integers (coordinates in units of 1/256):
 * all 14 triangles counterclockwise, longest side^2 <= 2 * orient (aspect <= 2, hence
 * no angle above 90 degrees), areas summing to G's. With the interior points fixed,
 * the set of good x of each triangle is convex (half-planes and disks), so the
 * corners prove the whole closed subcell. Then seeded random points inside each
 * subcell in floating point (aspect <= 2 + 1e-12, all angles <= 90 + 1e-9).
 * argv[1] (test data dir) is unused. */
#include "construct/theorem2_gadget.h"
#include "construct/theorem2_table.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include "test_check.h"

#define U 256 /* coordinate unit: 1/256 */

static int64_t to_int(double v, int *bad)
{
    double s = v * U;
    if (s != floor(s) || fabs(s) > 4 * U)
        *bad = 1;
    return (int64_t)s;
}

/* The gadget of canonical x (a, b) rotated into quadrant q: exact checks. */
static void check_exact(int q, const double st[3][2], double a, double b, int i, int j)
{
    double rel[2];
    switch (q) { /* rotate (a, b) by q quarter turns */
    case 0: rel[0] = a; rel[1] = b; break;
    case 1: rel[0] = -b; rel[1] = a; break;
    case 2: rel[0] = -a; rel[1] = -b; break;
    default: rel[0] = b; rel[1] = -a; break;
    }
    double gp[QTM_NONOBTUSE_NPTS][2];
    int gt[QTM_NONOBTUSE_NTRIS][3], np, nt;
    CHECK(qtm_nonobtuse_gadget_with(rel, q, st, gp, &np, gt, &nt) == 0, "cell %d %d q %d", i, j, q);
    int bad = 0;
    int64_t P[QTM_NONOBTUSE_NPTS][2];
    for (int k = 0; k < np; k++)
        for (int e = 0; e < 2; e++)
            P[k][e] = to_int(gp[k][e], &bad);
    CHECK(!bad, "cell %d %d: coordinates not multiples of 1/256", i, j);
    int64_t area = 0;
    for (int t = 0; t < nt; t++) {
        const int64_t *p = P[gt[t][0]], *r = P[gt[t][1]], *s = P[gt[t][2]];
        int64_t o = (r[0] - p[0]) * (s[1] - p[1]) - (r[1] - p[1]) * (s[0] - p[0]);
        CHECK(o > 0, "cell %d %d q %d x (%g, %g): triangle %d not counterclockwise", i, j, q, a, b, t);
        area += o;
        const int64_t *v[3] = {p, r, s};
        for (int e = 0; e < 3; e++) {
            const int64_t *m = v[e], *w = v[(e + 1) % 3];
            int64_t l2 = (m[0] - w[0]) * (m[0] - w[0]) + (m[1] - w[1]) * (m[1] - w[1]);
            CHECK(l2 <= 2 * o, "cell %d %d q %d x (%g, %g): triangle %d aspect above 2", i, j, q, a, b, t);
        }
    }
    CHECK(area == 8 * U * U, "cell %d %d q %d: area %lld", i, j, q, (long long)area);
}

static void check_float(int q, const double st[3][2], double a, double b, double *worst_asp, double *worst_cos)
{
    double rel[2] = {q == 0 ? a : q == 1 ? -b : q == 2 ? -a : b, q == 0 ? b : q == 1 ? a : q == 2 ? -b : -a};
    double gp[QTM_NONOBTUSE_NPTS][2];
    int gt[QTM_NONOBTUSE_NTRIS][3], np, nt;
    if (qtm_nonobtuse_gadget_with(rel, q, st, gp, &np, gt, &nt))
        return;
    for (int t = 0; t < nt; t++) {
        const double *p = gp[gt[t][0]], *r = gp[gt[t][1]], *s = gp[gt[t][2]];
        double o = (r[0] - p[0]) * (s[1] - p[1]) - (r[1] - p[1]) * (s[0] - p[0]);
        const double *v[3] = {p, r, s};
        double l2 = 0;
        for (int e = 0; e < 3; e++) {
            const double *m = v[e], *w = v[(e + 1) % 3], *z = v[(e + 2) % 3];
            double d = (m[0] - w[0]) * (m[0] - w[0]) + (m[1] - w[1]) * (m[1] - w[1]);
            l2 = d > l2 ? d : l2;
            /* angle at m: cos >= 0 means <= 90 degrees */
            double ux = w[0] - m[0], uy = w[1] - m[1], vx = z[0] - m[0], vy = z[1] - m[1];
            double c = (ux * vx + uy * vy) / sqrt((ux * ux + uy * uy) * (vx * vx + vy * vy));
            *worst_cos = c < *worst_cos ? c : *worst_cos;
        }
        double asp = o > 0 ? l2 / o : INFINITY;
        *worst_asp = asp > *worst_asp ? asp : *worst_asp;
    }
}

int main(void)
{
    const int n = qtm_nonobtuse_table_n();
    const double w = 0.5 / n;
    int covered = 0;
    double worst_asp = 0, worst_cos = 1;
    uint64_t rng = 20261221;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double st[3][2];
            if (!qtm_nonobtuse_table_get(i, j, st))
                continue;
            covered++;
            /* the table is symmetric about the diagonal (the gadget is) */
            double sm[3][2];
            CHECK(qtm_nonobtuse_table_get(j, i, sm), "cell %d %d has a gadget, %d %d not", i, j, j, i);
            for (int q = 0; q < 4; q++) {
                for (int c = 0; c < 4; c++)
                    check_exact(q, (const double(*)[2])st, (i + (c & 1)) * w, (j + (c >> 1)) * w, i, j);
                for (int k = 0; k < 50; k++)
                    check_float(q, (const double(*)[2])st, (i + test_urand_state(&rng)) * w,
                                (j + test_urand_state(&rng)) * w, &worst_asp, &worst_cos);
            }
        }
    /* the subcells of the Lemma 3 region [1/4, 1/2]^2 and most others are covered */
    CHECK(covered >= 180, "only %d of %d subcells covered", covered, n * n);
    CHECK(!qtm_nonobtuse_table_get(-1, 0, (double(*)[2])0) && !qtm_nonobtuse_table_get(n, 0, (double(*)[2])0),
          "out of range accepted");
    CHECK(worst_asp <= 2.0 * (1 + 1e-12), "worst sampled aspect %.17g", worst_asp);
    CHECK(worst_cos >= -1e-12, "an angle above 90 degrees (cos %.3g)", worst_cos);
    printf("nonobtuse table: %d of %d subcells, sampled worst aspect %.6f, largest angle %.4f deg\n", covered, n * n,
           worst_asp, acos(worst_cos) * 180 / 3.14159265358979323846);
    return failures != 0;
}

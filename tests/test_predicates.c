/* Exact predicates against an independent exact reference: inputs are lattice points
 * k * 2^s with integer k, for which the predicate's sign is the sign of an integer
 * expression in the k's, evaluated here with __int128. Seeded random near-degenerate
 * inputs: nearly collinear / cocircular, huge and tiny scales, offsets near 1e12. */
#include "geom/predicates.h"
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include "test_check.h"

typedef __int128 i128;

static uint64_t rng_state;
static uint64_t rnd(void)
{
    uint64_t z = (rng_state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}
/* uniform integer in [-r, r] */
static int64_t rint_range(int64_t r)
{
    return (int64_t)(rnd() % (uint64_t)(2 * r + 1)) - r;
}

static int sgn128(i128 v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

static i128 orient_ref(const int64_t a[2], const int64_t b[2], const int64_t c[2])
{
    return (i128)(a[0] - c[0]) * (b[1] - c[1]) - (i128)(a[1] - c[1]) * (b[0] - c[0]);
}

static void to_double(const int64_t k[2], int s, double out[2])
{
    out[0] = ldexp((double)k[0], s);
    out[1] = ldexp((double)k[1], s);
}

static const int scales[] = {-1074, -1040, -1000, -700, -300, -60, -12, 0, 40, 300, 600, 900, 960};
#define NSCALES ((int)(sizeof scales / sizeof scales[0]))

/* Scales at which k * 2^s is exact and |k| * 2^s (times 4) cannot overflow. */
static int scale_ok(int s, int64_t kmax)
{
    double top = ldexp((double)kmax, s);
    return isfinite(top * 4.0);
}

static void test_orient(void)
{
    long n = 0;
    for (int iter = 0; iter < 40000; iter++) {
        int64_t a[2], b[2], c[2];
        int kind = iter % 4;
        int64_t range = (iter / 4) % 2 ? ((int64_t)1 << 51) : ((int64_t)1 << 20);
        if (kind == 0) { /* random */
            for (int j = 0; j < 2; j++) {
                a[j] = rint_range(range);
                b[j] = rint_range(range);
                c[j] = rint_range(range);
            }
        } else if (kind == 1 || kind == 2) { /* nearly collinear: on a lattice line, +-1 */
            int64_t base[2] = {rint_range(range / 2), rint_range(range / 2)};
            int64_t dir[2] = {rint_range(1000), rint_range(1000)};
            int64_t t1 = rint_range(range / 4000), t2 = rint_range(range / 4000);
            int64_t t3 = rint_range(range / 4000);
            for (int j = 0; j < 2; j++) {
                a[j] = base[j] + t1 * dir[j];
                b[j] = base[j] + t2 * dir[j];
                c[j] = base[j] + t3 * dir[j] + (kind == 2 ? rint_range(1) : 0);
            }
        } else { /* offset near 1e12 in units 2^-12 (fits 52 bits), tiny structure */
            int64_t off = (int64_t)1000000000000LL * 4096;
            for (int j = 0; j < 2; j++) {
                a[j] = off + rint_range(50);
                b[j] = off + rint_range(50);
                c[j] = off + rint_range(50);
            }
        }
        int expect = sgn128(orient_ref(a, b, c));
        int64_t kmax = (int64_t)1 << 52;
        for (int si = 0; si < NSCALES; si++) {
            int s = scales[si];
            if (kind == 3)
                s -= 12;
            if (s < -1074 || !scale_ok(s, kmax))
                continue;
            double A[2], B[2], C[2];
            to_double(a, s, A);
            to_double(b, s, B);
            to_double(c, s, C);
            int got = qtm_pred_orient2d(A, B, C);
            CHECK(got == expect, "orient2d kind %d scale %d: got %d expected %d", kind, s,
                  got, expect);
            CHECK(qtm_pred_orient2d(B, A, C) == -expect, "orient2d antisymmetry");
            CHECK(qtm_pred_orient2d(B, C, A) == expect, "orient2d cyclic");
            n++;
        }
    }
    /* Arbitrary doubles (not a small lattice): 0, v, 2v is collinear exactly; nudging
     * 2v's y up by one ulp makes the turn counterclockwise for v.x > 0. */
    for (int iter = 0; iter < 20000; iter++) {
        double v[2];
        for (int j = 0; j < 2; j++) {
            double m = (double)(rnd() >> 11) * 0x1p-53 + 0.5;
            int e = (int)(rnd() % 2000) - 1000;
            v[j] = ldexp(m, e) * ((rnd() & 1) ? 1 : -1);
        }
        v[0] = fabs(v[0]);
        double o[2] = {0, 0}, w[2] = {2 * v[0], 2 * v[1]};
        CHECK(qtm_pred_orient2d(o, v, w) == 0, "collinear 0,v,2v: v=(%a,%a)", v[0], v[1]);
        double wu[2] = {w[0], nextafter(w[1], INFINITY)};
        CHECK(qtm_pred_orient2d(o, v, wu) == 1, "nudged up: v=(%a,%a)", v[0], v[1]);
        double wd[2] = {w[0], nextafter(w[1], -INFINITY)};
        CHECK(qtm_pred_orient2d(o, v, wd) == -1, "nudged down: v=(%a,%a)", v[0], v[1]);
        /* translation by a far offset that keeps exactness: powers of two above */
        n += 3;
    }
    /* Mixed extreme magnitudes where the filter underflows: all exact. */
    {
        double a[2] = {0x1p-1074, 0x1p-1074}, b[2] = {0x1p-1073, 0x1p-1073};
        double c[2] = {0x1p-1072, 0x1p-1072 + 0x1p-1074}, d[2] = {1e300, 1e300};
        CHECK(qtm_pred_orient2d(a, b, c) == 1, "subnormal orient");
        CHECK(qtm_pred_orient2d(a, b, d) == 0, "subnormal/huge collinear");
        double e[2] = {1e300, nextafter(1e300, 0)};
        CHECK(qtm_pred_orient2d(a, b, e) == -1, "subnormal/huge below");
        double f[2] = {-1.7e308, -1.7e308}, g[2] = {1.7e308, 1.7e308}, h[2] = {0, 1e-300};
        CHECK(qtm_pred_orient2d(f, g, h) == 1, "overflowing differences");
    }
    printf("orient2d: %ld checks\n", n);
}

/* incircle reference: lattice coordinates below 2^27 so degree 4 fits in 128 bits */
static int incircle_ref(const int64_t a[2], const int64_t b[2], const int64_t c[2],
                        const int64_t d[2])
{
    i128 adx = a[0] - d[0], ady = a[1] - d[1], bdx = b[0] - d[0], bdy = b[1] - d[1];
    i128 cdx = c[0] - d[0], cdy = c[1] - d[1];
    i128 al = adx * adx + ady * ady, bl = bdx * bdx + bdy * bdy, cl = cdx * cdx + cdy * cdy;
    i128 det = al * (bdx * cdy - cdx * bdy) + bl * (cdx * ady - adx * cdy) +
               cl * (adx * bdy - bdx * ady);
    return sgn128(det);
}

static void test_incircle(void)
{
    /* lattice points on x^2 + y^2 = 65^2 */
    int64_t circ[64][2];
    int nc = 0;
    for (int64_t x = -65; x <= 65; x++)
        for (int64_t y = -65; y <= 65; y++)
            if (x * x + y * y == 65 * 65 && nc < 64) {
                circ[nc][0] = x;
                circ[nc][1] = y;
                nc++;
            }
    long n = 0;
    for (int iter = 0; iter < 20000; iter++) {
        int64_t p[4][2];
        if (iter % 2) {
            int64_t m = 1 + rint_range(1 << 10), offx = rint_range(1 << 24),
                    offy = rint_range(1 << 24);
            if (m < 1)
                m = -m + 1;
            for (int i = 0; i < 4; i++) {
                int k = (int)(rnd() % (uint64_t)nc);
                p[i][0] = offx + m * circ[k][0] + (i == 3 ? rint_range(1) : 0);
                p[i][1] = offy + m * circ[k][1];
            }
        } else {
            for (int i = 0; i < 4; i++) {
                p[i][0] = rint_range(1 << 26);
                p[i][1] = rint_range(1 << 26);
            }
        }
        int expect = incircle_ref(p[0], p[1], p[2], p[3]);
        for (int si = 0; si < NSCALES; si++) {
            int s = scales[si];
            if (!scale_ok(s, (int64_t)1 << 27))
                continue;
            double P[4][2];
            for (int i = 0; i < 4; i++)
                to_double(p[i], s, P[i]);
            int got = qtm_pred_incircle(P[0], P[1], P[2], P[3]);
            CHECK(got == expect, "incircle scale %d: got %d expected %d", s, got, expect);
            n++;
        }
    }
    printf("incircle: %ld checks\n", n);
}

/* Segment classification reference: parametric intersection in rationals. */
static int segx_ref(const int64_t a[2], const int64_t b[2], const int64_t c[2],
                    const int64_t d[2])
{
    i128 rx = b[0] - a[0], ry = b[1] - a[1], sx = d[0] - c[0], sy = d[1] - c[1];
    i128 qpx = c[0] - a[0], qpy = c[1] - a[1];
    i128 den = rx * sy - ry * sx;
    if (den != 0) {
        i128 tn = qpx * sy - qpy * sx, un = qpx * ry - qpy * rx;
        if (den < 0) {
            den = -den;
            tn = -tn;
            un = -un;
        }
        if (tn < 0 || tn > den || un < 0 || un > den)
            return QTM_SEGX_DISJOINT;
        if (tn > 0 && tn < den && un > 0 && un < den)
            return QTM_SEGX_PROPER;
        return QTM_SEGX_TOUCH;
    }
    if (qpx * ry - qpy * rx != 0)
        return QTM_SEGX_DISJOINT; /* parallel, distinct lines */
    /* collinear: project on r, parameters of c and d in units of |r|^2 */
    i128 rr = rx * rx + ry * ry;
    i128 tc = qpx * rx + qpy * ry, td = (d[0] - a[0]) * rx + (d[1] - a[1]) * ry;
    i128 lo = tc < td ? tc : td, hi = tc < td ? td : tc;
    if (lo < 0)
        lo = 0;
    if (hi > rr)
        hi = rr;
    if (lo < hi)
        return QTM_SEGX_OVERLAP;
    return lo == hi ? QTM_SEGX_TOUCH : QTM_SEGX_DISJOINT;
}

static void test_segments(void)
{
    long n = 0, counts[4] = {0, 0, 0, 0};
    for (int iter = 0; iter < 60000; iter++) {
        int64_t p[4][2];
        int64_t r = 4 + (iter % 3) * 10;
        for (int i = 0; i < 4; i++) {
            p[i][0] = rint_range(r);
            p[i][1] = rint_range(r);
        }
        if (iter % 5 == 0) { /* make collinear */
            int64_t dx = rint_range(3), dy = rint_range(3);
            for (int i = 0; i < 4; i++) {
                int64_t t = rint_range(4);
                p[i][0] = p[0][0] + t * dx;
                p[i][1] = p[0][1] + t * dy;
            }
        }
        if (iter % 7 == 0) { /* share an endpoint */
            p[2][0] = p[1][0];
            p[2][1] = p[1][1];
        }
        int expect = segx_ref(p[0], p[1], p[2], p[3]);
        if ((p[0][0] == p[1][0] && p[0][1] == p[1][1]) ||
            (p[2][0] == p[3][0] && p[2][1] == p[3][1]))
            continue; /* the reference does not do points */
        for (int si = 0; si < NSCALES; si++) {
            double P[4][2];
            int s = scales[si] + (int)(rnd() % 3);
            if (s < -1074 || !scale_ok(s, 64))
                continue;
            for (int i = 0; i < 4; i++) {
                to_double(p[i], s, P[i]);
                P[i][0] += 0x1p40 * (s == 0); /* an offset that keeps the values exact */
                P[i][1] -= 0x1p40 * (s == 0);
            }
            int got = (int)qtm_pred_segments(P[0], P[1], P[2], P[3]);
            CHECK(got == expect, "segments scale %d: got %d expected %d", s, got, expect);
            CHECK((int)qtm_pred_segments(P[3], P[2], P[1], P[0]) == expect, "segments symmetry");
            n++;
        }
        counts[expect]++;
    }
    for (int k = 0; k < 4; k++)
        CHECK(counts[k] > 100, "class %d rarely generated (%ld)", k, counts[k]);
    /* on-segment tests */
    double a[2] = {0, 0}, b[2] = {3, 3}, m[2] = {1, 1}, e[2] = {3, 3}, o[2] = {4, 4};
    double off[2] = {1, nextafter(1.0, 2.0)};
    CHECK(qtm_pred_on_segment_interior(a, b, m) == 1, "interior");
    CHECK(qtm_pred_on_segment_interior(a, b, e) == 0, "endpoint not interior");
    CHECK(qtm_pred_on_segment(a, b, e) == 1, "endpoint on closed");
    CHECK(qtm_pred_on_segment(a, b, o) == 0, "beyond");
    CHECK(qtm_pred_on_segment_interior(a, b, off) == 0, "off by one ulp");
    double v0[2] = {5, 0}, v1[2] = {5, 9}, vm[2] = {5, 4};
    CHECK(qtm_pred_on_segment_interior(v0, v1, vm) == 1, "vertical interior");
    CHECK(qtm_pred_segments(a, a, m, m) == QTM_SEGX_DISJOINT, "two points");
    CHECK(qtm_pred_segments(a, b, m, m) == QTM_SEGX_TOUCH, "point on segment");
    printf("segments: %ld checks (disjoint %ld proper %ld touch %ld overlap %ld)\n", n,
           counts[0], counts[1], counts[2], counts[3]);
}

/* cmp_xcross reference: x_i(y) = N_i / D_i compared by cross-multiplication. */
static int xcross_ref(const int64_t a1[2], const int64_t b1[2], const int64_t a2[2],
                      const int64_t b2[2], int64_t y)
{
    i128 n1 = (i128)a1[0] * (b1[1] - y) + (i128)b1[0] * (y - a1[1]), d1 = b1[1] - a1[1];
    i128 n2 = (i128)a2[0] * (b2[1] - y) + (i128)b2[0] * (y - a2[1]), d2 = b2[1] - a2[1];
    int s = sgn128(n1 * d2 - n2 * d1);
    if (s)
        return s;
    return sgn128((i128)(b1[0] - a1[0]) * d2 - (i128)(b2[0] - a2[0]) * d1);
}

static void test_xcross(void)
{
    long n = 0;
    for (int iter = 0; iter < 40000; iter++) {
        int64_t r = (iter % 2) ? 8 : (1 << 20);
        int64_t y = rint_range(r);
        int64_t a1[2] = {rint_range(r), y - (int64_t)(rnd() % 4) * (iter % 3 == 0 ? 0 : 1)};
        int64_t b1[2] = {rint_range(r), y + 1 + (int64_t)(rnd() % (uint64_t)r)};
        int64_t a2[2] = {rint_range(r), y - (int64_t)(rnd() % (uint64_t)r)};
        int64_t b2[2] = {rint_range(r), y + 1 + (int64_t)(rnd() % 4)};
        if (iter % 4 == 0) { /* same crossing point at y */
            a2[0] = a1[0];
            a2[1] = a1[1];
        }
        int expect = xcross_ref(a1, b1, a2, b2, y);
        for (int si = 0; si < NSCALES; si++) {
            int s = scales[si];
            if (!scale_ok(s, (int64_t)1 << 22))
                continue;
            double A1[2], B1[2], A2[2], B2[2];
            to_double(a1, s, A1);
            to_double(b1, s, B1);
            to_double(a2, s, A2);
            to_double(b2, s, B2);
            int got = qtm_pred_cmp_xcross(A1, B1, A2, B2, ldexp((double)y, s));
            CHECK(got == expect, "xcross scale %d: got %d expected %d", s, got, expect);
            CHECK(qtm_pred_cmp_xcross(A2, B2, A1, B1, ldexp((double)y, s)) == -expect,
                  "xcross antisymmetry");
            n++;
        }
    }
    printf("xcross: %ld checks\n", n);
}

int main(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    rng_state = 12345;
    test_orient();
    test_incircle();
    test_segments();
    test_xcross();
    if (failures) {
        fprintf(stderr, "%d failures\n", failures);
        return 1;
    }
    printf("all predicate tests passed\n");
    return 0;
}

/* Test of the Lemma 3 gadget (src/construct/theorem2_gadget.c): over a grid and a
 * seeded random sample of the accepted region, in all four quadrants, every triangle
 * is counterclockwise, has aspect ratio <= 2 and no angle above 90 degrees (1e-12
 * slack for rounding), the areas sum to 4 (= (2l)^2 with l = 1), the triangulation is
 * conforming, and the boundary vertices are exactly the 8 documented points.
 * Points outside the region must be rejected.  argv[1] (test data dir) is unused. */
#include "construct/theorem2_gadget.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include "test_check.h"

static double worst_aspect = 0.0, worst_angle = 0.0;

static double orient(const double *a, const double *b, const double *c)
{
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

static double sq(const double *a, const double *b)
{
    return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]);
}

static uint64_t rng_state = 0x9e3779b97f4a7c15ULL;
static double rnd(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (double)(rng_state >> 11) / 9007199254740992.0;
}

static void check_one(double ax, double ay, int q)
{
    static const int sgn[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
    static const double bnd[8][2] = {{-1, -1}, {0, -1}, {1, -1}, {1, 0},
                                     {1, 1},   {0, 1},  {-1, 1}, {-1, 0}};
    double x[2] = {sgn[q][0] * ax, sgn[q][1] * ay};
    double p[QTM_NONOBTUSE_NPTS][2];
    int t[QTM_NONOBTUSE_NTRIS][3];
    int np = 0, nt = 0;
    int rc = qtm_nonobtuse_gadget(x, q, p, &np, t, &nt);
    CHECK(rc == 0 && np == 12 && nt == 14, "x=(%g,%g) q=%d rc=%d", x[0], x[1], q, rc);
    if (rc != 0)
        return;
    CHECK(p[8][0] == x[0] && p[8][1] == x[1], "x not copied exactly");
    for (int i = 0; i < 8; i++)
        CHECK(p[i][0] == bnd[i][0] && p[i][1] == bnd[i][1], "boundary vertex %d moved", i);
    for (int i = 8; i < 12; i++)
        CHECK(fabs(p[i][0]) < 1 && fabs(p[i][1]) < 1, "vertex %d not interior", i);
    double area2 = 0.0;
    for (int k = 0; k < nt; k++) {
        const double *a = p[t[k][0]], *b = p[t[k][1]], *c = p[t[k][2]];
        double ar = orient(a, b, c);
        CHECK(ar > 0, "triangle %d not ccw", k);
        area2 += ar;
        double l2 = fmax(sq(a, b), fmax(sq(b, c), sq(c, a)));
        double asp = l2 / ar;
        if (asp > worst_aspect)
            worst_aspect = asp;
        CHECK(asp <= 2.0 + 1e-12, "x=(%.17g,%.17g) q=%d triangle %d aspect %.17g", x[0], x[1],
              q, k, asp);
        const double *v[3] = {a, b, c};
        for (int i = 0; i < 3; i++) {
            const double *o = v[i], *u = v[(i + 1) % 3], *w = v[(i + 2) % 3];
            double ux = u[0] - o[0], uy = u[1] - o[1], wx = w[0] - o[0], wy = w[1] - o[1];
            double ang = atan2(fabs(ux * wy - uy * wx), ux * wx + uy * wy) * (180.0 / 3.14159265358979323846);
            if (ang > worst_angle)
                worst_angle = ang;
            CHECK(ang <= 90.0 + 1e-12, "triangle %d angle %.17g", k, ang);
        }
    }
    CHECK(fabs(area2 - 8.0) <= 1e-12, "area sum %.17g != 4", area2 / 2);
    /* conforming: no vertex inside a triangle or on the interior of an edge */
    for (int k = 0; k < nt; k++)
        for (int m = 0; m < np; m++) {
            if (m == t[k][0] || m == t[k][1] || m == t[k][2])
                continue;
            double o1 = orient(p[t[k][0]], p[t[k][1]], p[m]);
            double o2 = orient(p[t[k][1]], p[t[k][2]], p[m]);
            double o3 = orient(p[t[k][2]], p[t[k][0]], p[m]);
            CHECK(!(o1 >= 0 && o2 >= 0 && o3 >= 0), "vertex %d in triangle %d", m, k);
        }
    /* each directed edge once; interior edges paired; the 8 boundary edges used */
    int use[12][12] = {{0}};
    for (int k = 0; k < nt; k++)
        for (int i = 0; i < 3; i++)
            use[t[k][i]][t[k][(i + 1) % 3]]++;
    for (int u = 0; u < 12; u++)
        for (int w = 0; w < 12; w++) {
            CHECK(use[u][w] <= 1, "edge %d-%d used twice", u, w);
            int bedge = u < 8 && w == (u + 1) % 8;
            if (bedge)
                CHECK(use[u][w] == 1, "boundary edge %d-%d missing", u, w);
            else if (use[u][w])
                CHECK(use[w][u] == 1, "edge %d-%d has no twin", u, w);
        }
}

int main(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    long n = 0;
    for (int q = 0; q < 4; q++) {
        const int g = 101;
        for (int i = 0; i < g; i++)
            for (int j = 0; j < g; j++, n++)
                check_one(0.25 + 0.25 * i / (g - 1), 0.25 + 0.25 * j / (g - 1), q);
        for (int s = 0; s < 20000; s++, n++)
            check_one(0.25 + 0.25 * rnd(), 0.25 + 0.25 * rnd(), q);
        /* the four corners, exactly */
        check_one(0.25, 0.25, q);
        check_one(0.25, 0.5, q);
        check_one(0.5, 0.25, q);
        check_one(0.5, 0.5, q);
    }
    /* rejections */
    double p[QTM_NONOBTUSE_NPTS][2];
    int t[QTM_NONOBTUSE_NTRIS][3];
    int np = -7, nt = -7;
    const double bad[][2] = {{0.2, 0.3}, {0.3, 0.51}, {0.3, -0.3}, {-0.3, 0.3}, {NAN, 0.3},
                             {0.3, INFINITY}, {0.0, 0.0}, {0.2499999999, 0.3}};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        CHECK(qtm_nonobtuse_gadget(bad[i], 0, p, &np, t, &nt) == -1, "accepted bad x %zu", i);
        CHECK(np == -7 && nt == -7, "wrote output on failure");
    }
    const double good[2] = {0.3, 0.3};
    CHECK(qtm_nonobtuse_gadget(good, 1, p, &np, t, &nt) == -1, "quadrant mismatch accepted");
    CHECK(qtm_nonobtuse_gadget(good, 4, p, &np, t, &nt) == -1, "quadrant 4 accepted");
    CHECK(qtm_nonobtuse_gadget(good, 0, p, &np, t, &nt) == 0, "good x rejected");
    printf("test_nonobtuse_gadget: %ld placements, worst aspect %.15g, worst angle %.12g deg, "
           "%d failures\n", n, worst_aspect, worst_angle, failures);
    return failures ? 1 : 0;
}

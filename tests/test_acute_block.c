/* Test of the point block (src/construct/theorem4_block.c, Theorem 4): for the offsets of the
 * input point on a 121 x 121 grid over the covered square, plus each variant's cell
 * corners under its 8 symmetries, qtm_theorem4_block_get gives a block whose boundary is
 * exactly the 24 multiples of 1/6 (counterclockwise from (0,0)) and whose triangles,
 * with the point vertex moved to the offset, are counterclockwise, have aspect
 * <= 5/3 + 1e-12 and angles in [36.87 - 1e-9, 80 + 1e-9] degrees, sum to the block's
 * area, and pair every interior edge (conforming).  Offsets beyond the covered square
 * are refused.  The exact rational proof is tools/tilegen/point_block.py --check.
 * argv[1] (test data dir) is unused. */
#include "construct/theorem4_block.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include "test_check.h"

static int tested = 0;
static double worst_aspect = 0.0, min_angle = 180.0, max_angle = 0.0;

static const double ANGLE_MIN = 36.869897645844021; /* atan(3/4) in degrees */

static double orient(const double *a, const double *b, const double *c)
{
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

static double angle_at(const double *o, const double *u, const double *v)
{
    double a0 = u[0] - o[0], a1 = u[1] - o[1], b0 = v[0] - o[0], b1 = v[1] - o[1];
    return atan2(fabs(a0 * b1 - a1 * b0), a0 * b0 + a1 * b1) * (45.0 / atan(1.0));
}

/* Checks the block for offset (dx, dy). */
static void check_offset(double dx, double dy)
{
    qtm_theorem4_block_inst t;
    int rc = qtm_theorem4_block_get(dx, dy, &t);
    CHECK(rc == 0, "offset (%.6f, %.6f) refused", dx, dy);
    if (rc)
        return;
    tested++;
    CHECK(t.nt == t.nv + (t.nv - QTM_THEOREM4_BLOCK_NB) - 2, "variant %d: %d triangles for %d vertices", t.variant, t.nt,
          t.nv);
    /* boundary: the multiples of 1/6, counterclockwise from (0,0), exact integers */
    for (int i = 0; i < QTM_THEOREM4_BLOCK_NB; i++) {
        int s = i / 6, k = i % 6;
        int ex = s == 0 ? k : s == 1 ? 6 : s == 2 ? 6 - k : 0;
        int ey = s == 0 ? 0 : s == 1 ? k : s == 2 ? 6 : 6 - k;
        int m = -1;
        for (int j = 0; j < QTM_THEOREM4_BLOCK_NB; j++)
            if (t.six[j][0] == ex && t.six[j][1] == ey)
                m = j;
        CHECK(m >= 0, "variant %d t %d: no boundary vertex at (%d, %d)/6", t.variant, t.transform, ex, ey);
        if (m >= 0)
            CHECK(fabs(t.v[m][0] - ex / 6.0) < 1e-15 && fabs(t.v[m][1] - ey / 6.0) < 1e-15,
                  "variant %d: boundary vertex %d off its place", t.variant, m);
    }
    CHECK(fabs(dx + 0.5 - t.rest[0]) <= t.r + 1e-12 && fabs(dy + 0.5 - t.rest[1]) <= t.r + 1e-12,
          "offset (%.6f, %.6f) outside the cell of variant %d", dx, dy, t.variant);
    double v[QTM_THEOREM4_BLOCK_MAX_VERTS][2];
    memcpy(v, t.v, sizeof v);
    v[t.point_vertex][0] = 0.5 + dx;
    v[t.point_vertex][1] = 0.5 + dy;
    double area = 0.0;
    static int edge[QTM_THEOREM4_BLOCK_MAX_VERTS][QTM_THEOREM4_BLOCK_MAX_VERTS];
    memset(edge, 0, sizeof edge);
    for (int k = 0; k < t.nt; k++) {
        const double *a = v[t.tri[k][0]], *b = v[t.tri[k][1]], *c = v[t.tri[k][2]];
        double o = orient(a, b, c);
        CHECK(o > 0, "variant %d t %d: triangle %d not counterclockwise", t.variant, t.transform, k);
        if (o <= 0)
            continue;
        area += o / 2;
        double l1 = (b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]);
        double l2 = (c[0] - b[0]) * (c[0] - b[0]) + (c[1] - b[1]) * (c[1] - b[1]);
        double l3 = (a[0] - c[0]) * (a[0] - c[0]) + (a[1] - c[1]) * (a[1] - c[1]);
        double asp = fmax(l1, fmax(l2, l3)) / o;
        CHECK(asp <= 5.0 / 3.0 * (1 + 1e-12), "variant %d t %d offset (%.6f, %.6f): aspect %.9f", t.variant,
              t.transform, dx, dy, asp);
        worst_aspect = fmax(worst_aspect, asp);
        double ang[3] = {angle_at(a, b, c), angle_at(b, c, a), angle_at(c, a, b)};
        for (int j = 0; j < 3; j++) {
            CHECK(ang[j] >= ANGLE_MIN - 1e-9 && ang[j] <= 80.0 + 1e-9, "variant %d: angle %.6f", t.variant, ang[j]);
            min_angle = fmin(min_angle, ang[j]);
            max_angle = fmax(max_angle, ang[j]);
        }
        for (int j = 0; j < 3; j++)
            edge[t.tri[k][j]][t.tri[k][(j + 1) % 3]]++;
    }
    CHECK(fabs(area - 1.0) < 1e-12, "variant %d t %d: area %.17g", t.variant, t.transform, area);
    for (int p = 0; p < t.nv; p++)
        for (int q = 0; q < t.nv; q++) {
            if (!edge[p][q])
                continue;
            CHECK(edge[p][q] == 1, "variant %d: edge (%d, %d) used twice", t.variant, p, q);
            int bnd = p < QTM_THEOREM4_BLOCK_NB && q < QTM_THEOREM4_BLOCK_NB;
            if (bnd) { /* consecutive boundary vertices counterclockwise? then no twin */
                int ip = -1, iq = -1;
                for (int i = 0; i < QTM_THEOREM4_BLOCK_NB; i++) {
                    int s = i / 6, k = i % 6;
                    int ex = s == 0 ? k : s == 1 ? 6 : s == 2 ? 6 - k : 0;
                    int ey = s == 0 ? 0 : s == 1 ? k : s == 2 ? 6 : 6 - k;
                    if (t.six[p][0] == ex && t.six[p][1] == ey)
                        ip = i;
                    if (t.six[q][0] == ex && t.six[q][1] == ey)
                        iq = i;
                }
                if ((ip + 1) % QTM_THEOREM4_BLOCK_NB == iq)
                    continue;
            }
            CHECK(edge[q][p] == 1, "variant %d: edge (%d, %d) has no twin", t.variant, p, q);
        }
}

int main(void)
{
    const double C = qtm_theorem4_block_cover;
    CHECK(C >= 0.25 + 1e-3, "the variants cover offsets up to %.6f only (1/4 needed)", C);
    for (int i = 0; i <= 120; i++)
        for (int j = 0; j <= 120; j++)
            check_offset(-C + 2 * C * i / 120.0, -C + 2 * C * j / 120.0);
    /* the corners of every cell, under every symmetry (the worst places) */
    for (int v = 0; v < qtm_theorem4_block_nvariants; v++) {
        const qtm_theorem4_block_variant *c = &qtm_theorem4_block_variants[v];
        for (int sx = -1; sx <= 1; sx += 2)
            for (int sy = -1; sy <= 1; sy += 2)
                for (int t = 0; t < 8; t++) {
                    double x = (double)(c->cx + sx * c->r) / c->cden, y = (double)(c->cy + sy * c->r) / c->cden;
                    if (t >= 4)
                        x = -x;
                    for (int k = 0; k < t % 4; k++) {
                        double tx = -y;
                        y = x;
                        x = tx;
                    }
                    if (fabs(x) <= C && fabs(y) <= C)
                        check_offset(x * (1 - 1e-9), y * (1 - 1e-9));
                }
    }
    qtm_theorem4_block_inst t;
    CHECK(qtm_theorem4_block_get(0.3, 0.0, &t) != 0 && qtm_theorem4_block_get(0.1, -0.4, &t) != 0,
          "offsets far outside the covered square accepted");
    printf("point block: %d variants, %d offsets checked; worst aspect %.6f, angles [%.3f, %.3f]\n",
           qtm_theorem4_block_nvariants, tested, worst_aspect, min_angle, max_angle);
    if (failures)
        fprintf(stderr, "%d failures\n", failures);
    return failures ? 1 : 0;
}

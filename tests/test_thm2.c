/* Theorem 2 on the hard inputs: no angle above 90 degrees (right angles allowed), aspect
 * ratio <= 2, valid, conforming, input points bit-exact, covers the root box; size on
 * the graded pairs grows like log(alpha). Then the same bounds decided exactly (integer
 * arithmetic) on points with few bits, where points sit exactly on the edges of the
 * gadget's accepted region (offsets 0, 1/4, 1/2, 3/4 in their cells) at every level. */
#include "hard_inputs.h"
#include "mesh_asserts.h"
#include "test_check.h"
#include <math.h>
#include <stdlib.h>

typedef __int128 i128;

/* Exact: counterclockwise, no angle above 90 degrees (every dot product of the edge
 * vectors at a corner >= 0), aspect <= 2 (longest side^2 <= 2 |cross|, the paper's
 * longest side / altitude). Coordinates must be integers after scaling by 2^S. */
enum { S = 48 };
static int to_int(double x, int64_t *out)
{
    double v = ldexp(x, S);
    if (!(fabs(v) < 0x1p62) || v != floor(v))
        return 0;
    *out = (int64_t)v;
    return 1;
}

static void exact_suite(const char *name, size_t n, const double *pts, size_t *right)
{
    qtm_options opt;
    qtm_options_init(&opt);
    opt.coarsen = 0; /* the paper's construction, in the root box */
    opt.domain = QTM_DOMAIN_ROOT;
    opt.guarantee = QTM_GUARANTEE_NONOBTUSE;
    tma_mesh_and_check(name, n, pts, &opt, 2.0); /* validity, coverage, input points */
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_mesh *m = NULL;
    CHECK(qtm_input_new(ctx, 2, &in) == QTM_OK && qtm_input_add_points(ctx, in, n, pts) == QTM_OK, "%s", name);
    CHECK(qtm_generate(ctx, in, &opt, &m) == QTM_OK, "%s: %s", name, qtm_context_message(ctx));
    if (m) {
        const double *v = qtm_mesh_vertices(m);
        const uint32_t *e = qtm_mesh_elements(m);
        size_t nt = qtm_mesh_num_elements(m), bad_coord = 0, bad = 0;
        for (size_t t = 0; t < nt; t++) {
            int64_t p[3][2];
            int ok = 1;
            for (int k = 0; k < 3; k++)
                ok &= to_int(v[2 * e[3 * t + k]], &p[k][0]) && to_int(v[2 * e[3 * t + k] + 1], &p[k][1]);
            if (!ok) {
                bad_coord++;
                continue;
            }
            i128 ux = p[1][0] - p[0][0], uy = p[1][1] - p[0][1], wx = p[2][0] - p[0][0], wy = p[2][1] - p[0][1];
            i128 cross = ux * wy - uy * wx, longest = 0;
            int tri_ok = cross > 0;
            for (int k = 0; k < 3; k++) {
                const int64_t *o = p[k], *a = p[(k + 1) % 3], *b = p[(k + 2) % 3];
                i128 ax = a[0] - o[0], ay = a[1] - o[1], bx = b[0] - o[0], by = b[1] - o[1];
                i128 dot = ax * bx + ay * by, len2 = ax * ax + ay * ay;
                tri_ok &= dot >= 0;
                *right += dot == 0;
                longest = len2 > longest ? len2 : longest;
            }
            tri_ok &= longest <= 2 * cross;
            bad += !tri_ok;
        }
        CHECK(bad_coord == 0, "%s: %zu triangles with coordinates not multiples of 2^-%d", name, bad_coord, S);
        CHECK(bad == 0, "%s: %zu triangles obtuse or with aspect > 2 (exact)", name, bad);
        printf("%-28s exact: %zu triangles, 0 obtuse, aspect <= 2\n", name, nt);
    }
    qtm_mesh_free(m);
    qtm_input_free(in);
    qtm_context_free(ctx);
}

/* n distinct points with coordinates multiples of 2^-bits in [0, 1). */
static double *few_bits(size_t n, int bits, uint64_t seed)
{
    double *p = malloc(2 * n * sizeof *p);
    unsigned char *used = calloc((size_t)1 << (2 * bits), 1);
    uint64_t r = seed;
    for (size_t i = 0; p && used && i < n;) {
        uint64_t x = (uint64_t)(test_urand_state(&r) * (double)(1 << bits));
        uint64_t y = (uint64_t)(test_urand_state(&r) * (double)(1 << bits));
        if (used[(x << bits) | y])
            continue;
        used[(x << bits) | y] = 1;
        p[2 * i] = ldexp((double)x, -bits);
        p[2 * i + 1] = ldexp((double)y, -bits);
        i++;
    }
    free(used);
    return p;
}

int main(void)
{
    qtm_options opt;
    qtm_options_init(&opt);
    opt.coarsen = 0; /* the paper's construction, in the root box */
    opt.domain = QTM_DOMAIN_ROOT;
    opt.guarantee = QTM_GUARANTEE_NONOBTUSE;
    tma_max_angle = 90.0;
    int rc = hard_inputs_suite(&opt, 2.0, 1);
    size_t right = 0;
    for (int bits = 8; bits <= 14; bits += 3) {
        char name[64];
        snprintf(name, sizeof name, "2000 points on 2^-%d", bits);
        double *p = few_bits(2000, bits, 100 + (uint64_t)bits);
        CHECK(p != NULL, "out of memory");
        if (p)
            exact_suite(name, 2000, p, &right);
        free(p);
    }
    CHECK(right > 0, "no right angle seen");
    return rc || failures || tma_failures;
}

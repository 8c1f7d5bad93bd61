/* The polygon mesher must mesh every valid input (docs/theorem6-8.md sections 2, 4, 6b):
 *  - near-duplicate vertex pairs (1e-6 and 1e-9 apart) on a polygon's boundary and a
 *    free point 1e-6 from a boundary vertex (poly/near_dup_*.poly: the convex hull and
 *    the bounding box of 200 near-duplicate pairs, from `qtmesh mesh --domain`), which
 *    the warping without rule 3(b) refused;
 *  - a 14-point near-duplicate --domain hull (a midpoint must move across its leaf);
 *  - seeded sweeps of random star-shaped polygons with many acute angles and a hole,
 *    and of star polygons with near-duplicate vertex pairs on the boundary (legs of
 *    ~1e-8 at the acute corners' cuts).
 * Every mesh made is measured (support/pslg_checks.h: validity, conformity, area,
 * angles >= min(18.4, beta), aspect <= max(5, 1/sin beta)). argv[1] = tests/data. */
#include "core.h"
#include "check/mesh_check.h"
#include "geom/tri_quality.h"
#include "io/poly_reader.h"
#include "pslg_checks.h"
#include "test_check.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* measured: see docs/theorem6-8.md section 6b */
#define MIN_PERCENT 100

/* Meshes in and checks the result; returns 1 when meshed, 0 when refused. */
static int mesh_and_check(const char *name, qtm_context *ctx, qtm_input *in, int must_mesh)
{
    qtm_mesh *m = NULL;
    qtm_status st = qtm_generate(ctx, in, NULL, &m);
    int ok = st == QTM_OK;
    if (ok) {
        tpc_stats ts;
        failures += tpc_check_pslg_mesh(name, ctx, in, m, 0, 0, &ts);
        printf("%-32s %8zu vertices %8zu triangles  min angle %.2f  max aspect %.3f  (beta %.2f)\n", name, ts.nv,
               ts.nt, ts.min_angle, ts.max_aspect, ts.beta);
    } else if (must_mesh) {
        CHECK(0, "%s: generate: %s", name, qtm_context_message(ctx));
    } else {
        /* a refusal is allowed only as the documented "not supported yet" */
        CHECK(st == QTM_ERR_UNSUPPORTED && strstr(qtm_context_message(ctx), "not supported yet"), "%s: %d %s", name,
              (int)st, qtm_context_message(ctx));
        printf("%-32s refused: %.140s\n", name, qtm_context_message(ctx));
    }
    qtm_mesh_free(m);
    return ok;
}

static void file_case(const char *dir, const char *file)
{
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_status st = tpc_read_poly(ctx, dir, file, &in);
    CHECK(st == QTM_OK, "%s: read: %s", file, qtm_context_message(ctx));
    if (st == QTM_OK)
        mesh_and_check(file, ctx, in, 1);
    qtm_input_free(in);
    qtm_context_free(ctx);
}

/* --domain hull of 14 points, 5 of them near-duplicate pairs (1e-5..1e-6 apart): a
 * segment crossing the half of a split side next to a corner at 0.1 of the side, so
 * the midpoint must move across its leaf (rule 3(b) inward; refused before). The hull
 * area (0.3380894989990831, exact shoelace of the 6 hull points) and its smallest
 * angle (65.9 degrees: bound 18.43 / 5) were computed independently. */
static void hull_case(void)
{
    static const double pts[] = {
        0.3481175671243135, 0.5687815370911303, 0.3481082321003746, 0.5687851228027836,
        0.7554632927630383, 0.8071865843478453, 0.422782623047414,  0.5904244578334654,
        0.7419243952850244, 0.5256021535273594, 0.896859224958667,  0.18748218144242723,
        0.14055846625402668, 0.3553034358544216, 0.4546268282013409, 0.7532662105893847,
        0.454625622754669,  0.7532562835103419, 0.11425645640721727, 0.43411274794927823,
        0.11425828386351622, 0.434102916346994, 0.7605853991263632, 0.9949437867357607,
        0.7605840879092105, 0.9949338730729876, 0.5873651600585155, 0.8797233448739291};
    const size_t n = sizeof pts / sizeof pts[0] / 2;
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_mesh *m = NULL;
    qtm_options opt;
    qtm_options_init(&opt);
    opt.domain = QTM_DOMAIN_HULL;
    CHECK(qtm_input_new(ctx, 2, &in) == QTM_OK && qtm_input_add_points(ctx, in, n, pts) == QTM_OK, "hull: input");
    qtm_status st = qtm_generate(ctx, in, &opt, &m);
    CHECK(st == QTM_OK, "hull: generate: %s", qtm_context_message(ctx));
    if (st == QTM_OK) {
        qtm_check_report rep;
        CHECK(qtm_check_mesh_points(ctx, m, pts, n, &rep) == QTM_OK && rep.valid && rep.num_missing_input == 0 &&
                  rep.num_unused_vertices == 0,
              "hull: invalid mesh");
        double area = 0, mn = 180, asp = 0;
        for (size_t t = 0; t < m->ne; t++) {
            const double *a = m->coords + 2 * (size_t)m->elems[3 * t], *b = m->coords + 2 * (size_t)m->elems[3 * t + 1],
                         *c = m->coords + 2 * (size_t)m->elems[3 * t + 2];
            double ang[3];
            qtm_tri_angles(a, b, c, ang);
            mn = fmin(mn, fmin(ang[0], fmin(ang[1], ang[2])));
            asp = fmax(asp, qtm_tri_aspect(a, b, c));
            area += 0.5 * qtm_tri_area2(a, b, c);
        }
        CHECK(fabs(area - 0.3380894989990831) <= 1e-12 * 0.3380894989990831, "hull: area %.17g", area);
        CHECK(mn >= atan(1.0 / 3.0) * 180 / 3.14159265358979323846 - 1e-9 && asp <= 5 * (1 + 1e-9),
              "hull: min angle %.4f, max aspect %.4f", mn, asp);
        printf("%-32s %8zu vertices %8zu triangles  min angle %.2f  max aspect %.3f\n", "near-duplicate hull (14)",
               m->nv, m->ne, mn, asp);
    }
    qtm_mesh_free(m);
    qtm_input_free(in);
    qtm_context_free(ctx);
}

/* Random star-shaped polygons (10-40 vertices at radii 0.5-1: many acute angles) with
 * a square hole, as in test_pslg_mesh.c but another seed and more of them. */
static int random_stars(uint64_t seed, int count)
{
    uint64_t rs = seed;
    int ok = 0;
    for (int c = 0; c < count; c++) {
        qtm_context *ctx = qtm_context_new();
        int n = 0;
        qtm_input *in = tpc_random_star(ctx, &rs, 31, 1, &n);
        CHECK(in != NULL, "star %d: input", c);
        char name[64];
        snprintf(name, sizeof name, "star %d (%d vertices)", c, n);
        ok += mesh_and_check(name, ctx, in, 0);
        qtm_input_free(in);
        qtm_context_free(ctx);
    }
    printf("random stars (seed %llu): %d of %d meshed\n", (unsigned long long)seed, ok, count);
    return ok;
}

/* Random star-shaped polygons (8-30 vertices at radii 0.5-1) where 30% of the vertices
 * get a near-duplicate 1e-4..1e-8 further along the boundary (strictly increasing polar
 * angles: a simple polygon). Returns the number meshed. */
static int near_dup_stars(uint64_t seed, int count)
{
    uint64_t rs = seed;
    int ok = 0;
    for (int c = 0; c < count; c++) {
        int n = 8 + (int)(test_urand_state(&rs) * 23);
        double ang[31], pts[4 * 31];
        uint32_t seg[4 * 31];
        tpc_sorted_angles(&rs, n, ang);
        int m = 0;
        for (int i = 0; i < n; i++) {
            double r = 0.5 + 0.5 * test_urand_state(&rs);
            pts[2 * m] = r * cos(ang[i]);
            pts[2 * m + 1] = r * sin(ang[i]);
            m++;
            double next = i + 1 < n ? ang[i + 1] : ang[0] + 2 * 3.14159265358979323846;
            if (test_urand_state(&rs) < 0.3) {
                double eps = pow(10, -4 - 4 * test_urand_state(&rs)), a2 = ang[i] + eps / r;
                double r2 = r * (1 + eps * (2 * test_urand_state(&rs) - 1));
                if (a2 < next - 1e-3) {
                    pts[2 * m] = r2 * cos(a2);
                    pts[2 * m + 1] = r2 * sin(a2);
                    m++;
                }
            }
        }
        for (int i = 0; i < m; i++) {
            seg[2 * i] = (uint32_t)i;
            seg[2 * i + 1] = (uint32_t)((i + 1) % m);
        }
        qtm_context *ctx = qtm_context_new();
        qtm_input *in = NULL;
        CHECK(qtm_input_new(ctx, 2, &in) == QTM_OK, "input");
        CHECK(qtm_input_add_points(ctx, in, (size_t)m, pts) == QTM_OK, "points");
        CHECK(qtm_input_add_segments(ctx, in, (size_t)m, seg, NULL) == QTM_OK, "segments");
        char name[64];
        snprintf(name, sizeof name, "near-dup star %d (%d vertices)", c, m);
        ok += mesh_and_check(name, ctx, in, 0);
        qtm_input_free(in);
        qtm_context_free(ctx);
    }
    printf("near-duplicate stars (seed %llu): %d of %d meshed\n", (unsigned long long)seed, ok, count);
    return ok;
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : "tests/data";
    file_case(dir, "poly/near_dup_r1.poly");
    file_case(dir, "poly/near_dup_box.poly");
    file_case(dir, "poly/near_dup_hull.poly");
    hull_case();
    int count = getenv("QTM_STARS") ? atoi(getenv("QTM_STARS")) : 200;
    int ok = random_stars(20261213, count);
    CHECK(ok * 100 >= count * MIN_PERCENT, "only %d of %d random stars meshed", ok, count);
    int nd_count = getenv("QTM_STARS") ? count / 2 : 100;
    int nd_ok = near_dup_stars(777, nd_count);
    CHECK(nd_ok * 100 >= nd_count * MIN_PERCENT, "only %d of %d near-duplicate stars meshed", nd_ok, nd_count);
    if (failures)
        fprintf(stderr, "%d failures\n", failures);
    return failures ? 1 : 0;
}

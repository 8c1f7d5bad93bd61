/* The polygon mesher must mesh every valid input (docs/theorem6-8.md sections 2, 4, 6b):
 *  - near-duplicate vertex pairs (1e-6 and 1e-9 apart) on a polygon's boundary and a
 *    free point 1e-6 from a boundary vertex (poly/near_dup_*.poly: the convex hull and
 *    the bounding box of 200 near-duplicate pairs, from `qtmesh mesh --domain`), which
 *    the warping without rule 3(b) refused;
 *  - a seeded sweep of random star-shaped polygons with many acute angles and a hole.
 * Every mesh made is measured (support/pslg_checks.h: validity, conformity, area,
 * angles >= min(18.4, beta), aspect <= max(5, 1/sin beta)). argv[1] = tests/data. */
#include "core.h"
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
        CHECK(st == QTM_ERR_INPUT && strstr(qtm_context_message(ctx), "not supported yet"), "%s: %d %s", name,
              (int)st, qtm_context_message(ctx));
        printf("%-32s refused: %.140s\n", name, qtm_context_message(ctx));
    }
    qtm_mesh_free(m);
    return ok;
}

static void file_case(const char *dir, const char *file)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, file);
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_status st = qtm_io_read_poly(ctx, path, &in);
    CHECK(st == QTM_OK, "%s: read: %s", file, qtm_context_message(ctx));
    if (st == QTM_OK)
        mesh_and_check(file, ctx, in, 1);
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
        int n = 10 + (int)(test_urand_state(&rs) * 31);
        double pts[2 * 44], ang[40];
        uint32_t seg[2 * 44];
        for (int i = 0; i < n; i++)
            ang[i] = test_urand_state(&rs) * 2 * 3.14159265358979323846;
        for (int i = 1; i < n; i++) /* insertion sort */
            for (int j = i; j > 0 && ang[j] < ang[j - 1]; j--) {
                double t = ang[j];
                ang[j] = ang[j - 1];
                ang[j - 1] = t;
            }
        for (int i = 0; i < n; i++) {
            double r = 0.5 + 0.5 * test_urand_state(&rs);
            pts[2 * i] = r * cos(ang[i]);
            pts[2 * i + 1] = r * sin(ang[i]);
            seg[2 * i] = (uint32_t)i;
            seg[2 * i + 1] = (uint32_t)((i + 1) % n);
        }
        double h = 0.02 + 0.06 * test_urand_state(&rs);
        double cx = 0.1 * test_urand_state(&rs) - 0.05, cy = 0.1 * test_urand_state(&rs) - 0.05;
        const double sq[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (int k = 0; k < 4; k++) {
            pts[2 * (n + k)] = cx + h * sq[k][0];
            pts[2 * (n + k) + 1] = cy + h * sq[k][1];
            seg[2 * (n + k)] = (uint32_t)(n + k);
            seg[2 * (n + k) + 1] = (uint32_t)(n + (k + 1) % 4);
        }
        double hole[2] = {cx, cy};
        qtm_context *ctx = qtm_context_new();
        qtm_input *in = NULL;
        CHECK(qtm_input_new(ctx, 2, &in) == QTM_OK, "input");
        CHECK(qtm_input_add_points(ctx, in, (size_t)n + 4, pts) == QTM_OK, "points");
        CHECK(qtm_input_add_segments(ctx, in, (size_t)n + 4, seg, NULL) == QTM_OK, "segments");
        CHECK(qtm_input_add_holes(ctx, in, 1, hole) == QTM_OK, "hole");
        char name[64];
        snprintf(name, sizeof name, "star %d (%d vertices)", c, n);
        ok += mesh_and_check(name, ctx, in, 0);
        qtm_input_free(in);
        qtm_context_free(ctx);
    }
    printf("random stars (seed %llu): %d of %d meshed\n", (unsigned long long)seed, ok, count);
    return ok;
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : "tests/data";
    file_case(dir, "poly/near_dup_r1.poly");
    file_case(dir, "poly/near_dup_box.poly");
    file_case(dir, "poly/near_dup_hull.poly");
    int count = getenv("QTM_STARS") ? atoi(getenv("QTM_STARS")) : 200;
    int ok = random_stars(20261213, count);
    CHECK(ok * 100 >= count * MIN_PERCENT, "only %d of %d random stars meshed", ok, count);
    if (failures)
        fprintf(stderr, "%d failures\n", failures);
    return failures ? 1 : 0;
}

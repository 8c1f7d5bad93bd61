/* Theorems 6-8 (polygonal domains): qtm_generate on .poly inputs. For each case the
 * mesh is either produced and checked, or refused with the expected status and
 * message (asserted, so a regression in either direction shows). The checks
 * (support/pslg_checks.h): valid and conforming (independent checker), input vertices
 * bit-exact, segments as marked edge chains, triangles inside the domain, area ==
 * domain area to 1e-12, angles >= min(18.4, beta), aspect <= max(5, 1/sin beta),
 * region attributes and region max_area per triangle.
 * argv[1] = tests/data. */
#include "core.h"
#include "io/poly_reader.h"
#include "pslg_checks.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "test_check.h"

/* expect: QTM_OK, or the refusal status with a substring of its message. */
static void run_input(const char *file, qtm_context *ctx, qtm_input *in, qtm_status expect, const char *msg_part,
                      int covers_box);

static void run_case(const char *dir, const char *file, qtm_status expect, const char *msg_part)
{
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_status st = tpc_read_poly(ctx, dir, file, &in);
    CHECK(st == QTM_OK, "%s: read: %s", file, qtm_context_message(ctx));
    if (st != QTM_OK) {
        qtm_context_free(ctx);
        return;
    }
    run_input(file, ctx, in, expect, msg_part, 0);
}

/* covers_box: Theorem 6 input (segments bounding no face): the mesh covers its root
 * box, so its area is the area of the vertices' bounding box. */
static void run_input(const char *file, qtm_context *ctx, qtm_input *in, qtm_status expect, const char *msg_part,
                      int covers_box)
{
    qtm_status st;
    qtm_mesh *m = NULL;
    st = qtm_generate(ctx, in, NULL, &m);
    if (expect != QTM_OK) {
        CHECK(st == expect, "%s: status %d, expected %d (%s)", file, (int)st, (int)expect, qtm_context_message(ctx));
        CHECK(st == QTM_OK || strstr(qtm_context_message(ctx), msg_part), "%s: message '%s' lacks '%s'", file,
              qtm_context_message(ctx), msg_part);
        printf("%-24s refused as expected: %.160s\n", file, qtm_context_message(ctx));
        qtm_mesh_free(m);
        qtm_input_free(in);
        qtm_context_free(ctx);
        return;
    }
    CHECK(st == QTM_OK, "%s: generate: %s", file, qtm_context_message(ctx));
    if (st != QTM_OK) {
        qtm_input_free(in);
        qtm_context_free(ctx);
        return;
    }
    tpc_stats ts;
    failures += tpc_check_pslg_mesh(file, ctx, in, m, covers_box, 0, &ts);
    printf("%-24s %8zu vertices %8zu triangles (%.2f per input vertex)  min angle %.2f  max aspect %.3f  (beta %.2f)\n",
           file, ts.nv, ts.nt, (double)ts.nt / (double)ts.n_input, ts.min_angle, ts.max_aspect, ts.beta);
    qtm_mesh_free(m);
    qtm_input_free(in);
    qtm_context_free(ctx);
}

/* Theorem 6: disjoint segments, an open polyline (120-degree turn) and free points. */
static void theorem6_case(void)
{
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    const double pts[] = {0, 0, 1, 0.3, 0.2, 0.8, 0.9, 1.1, 1.5, 0.1, 1.7, 0.1, 1.8, 0.27320508075688773, 0.5, 0.5,
                          1.3, 0.9};
    const uint32_t seg[] = {0, 1, 2, 3, 4, 5, 5, 6};
    CHECK(qtm_input_new(ctx, 2, &in) == QTM_OK, "input");
    CHECK(qtm_input_add_points(ctx, in, 9, pts) == QTM_OK, "points");
    CHECK(qtm_input_add_segments(ctx, in, 4, seg, NULL) == QTM_OK, "segments");
    run_input("theorem6 (in memory)", ctx, in, QTM_OK, NULL, 1);
}

/* A quadrilateral with angle deg at the origin (legs 3 and 2). */
static void wedge_case(double deg)
{
    char name[64];
    snprintf(name, sizeof name, "wedge %g deg (in memory)", deg);
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    double r = deg * 3.14159265358979323846 / 180;
    const double pts[] = {0, 0, 3, 0, 3, 0.5, 2 * cos(r), 2 * sin(r)};
    const uint32_t seg[] = {0, 1, 1, 2, 2, 3, 3, 0};
    CHECK(qtm_input_new(ctx, 2, &in) == QTM_OK, "input");
    CHECK(qtm_input_add_points(ctx, in, 4, pts) == QTM_OK, "points");
    CHECK(qtm_input_add_segments(ctx, in, 4, seg, NULL) == QTM_OK, "segments");
    run_input(name, ctx, in, QTM_OK, NULL, 0);
}

static uint64_t rng_state = 12345; /* the random stars' generator */

/* Random star-shaped polygons (10-40 vertices, radii 0.5-1: many acute angles) with a
 * square hole: each is meshed and checked, or refused as "not supported yet"; all
 * must be meshed (docs/theorem6-8.md section 6b gives the measured rates). */
static void random_cases(int count)
{
    int ok = 0;
    for (int c = 0; c < count; c++) {
        qtm_context *ctx = qtm_context_new();
        int n = 0;
        qtm_input *in = tpc_random_star(ctx, &rng_state, 31, 1, &n);
        CHECK(in != NULL, "random star %d: input", c);
        qtm_mesh *m = NULL;
        qtm_status st = qtm_generate(ctx, in, NULL, &m);
        qtm_mesh_free(m);
        char name[64];
        snprintf(name, sizeof name, "random star %d (%d vertices)", c, n);
        if (st == QTM_OK) {
            ok++;
            run_input(name, ctx, in, QTM_OK, NULL, 0);
        } else {
            CHECK(st == QTM_ERR_UNSUPPORTED && strstr(qtm_context_message(ctx), "not supported yet"), "%s: %d %s", name,
                  (int)st, qtm_context_message(ctx));
            printf("%-24s refused: %.120s\n", name, qtm_context_message(ctx));
            qtm_input_free(in);
            qtm_context_free(ctx);
        }
    }
    printf("random stars: %d of %d meshed\n", ok, count);
    CHECK(ok == count, "only %d of %d random stars meshed", ok, count);
}

/* A 5-degree wedge whose one leg is an interface (both sides inside): meshed with the
 * ladder corner (docs/theorem6-8.md section 6a; more cases in test_pslg_acute.c). */
static void interface_wedge_case(void)
{
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    const double pts[] = {0, 0, 1, 0, 1, 1, 0, 1, 1, 0.087488663525924};
    const uint32_t seg[] = {0, 1, 1, 4, 4, 2, 2, 3, 3, 0, 0, 4};
    CHECK(qtm_input_new(ctx, 2, &in) == QTM_OK, "input");
    CHECK(qtm_input_add_points(ctx, in, 5, pts) == QTM_OK, "points");
    CHECK(qtm_input_add_segments(ctx, in, 6, seg, NULL) == QTM_OK, "segments");
    run_input("interface wedge 5 deg", ctx, in, QTM_OK, NULL, 0);
}

/* Options: --max-vertices is honoured, nonobtuse is refused (--max-size:
 * test_pslg_size.c). */
static void options_case(const char *dir)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/square_holes.poly", dir);
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    CHECK(qtm_io_read_poly(ctx, path, &in) == QTM_OK, "read");
    qtm_options opt;
    qtm_mesh *m = NULL;
    qtm_options_init(&opt);
    opt.max_vertices = 100;
    CHECK(qtm_generate(ctx, in, &opt, &m) == QTM_ERR_LIMIT && !m, "max_vertices: %s", qtm_context_message(ctx));
    qtm_options_init(&opt);
    opt.guarantee = QTM_GUARANTEE_NONOBTUSE;
    CHECK(qtm_generate(ctx, in, &opt, &m) == QTM_ERR_USAGE && !m, "nonobtuse: %s", qtm_context_message(ctx));
    qtm_input_free(in);
    qtm_context_free(ctx);
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : "tests/data";
    theorem6_case();
    options_case(dir);
    run_case(dir, "square_holes.poly", QTM_OK, NULL);
    run_case(dir, "poly/square_holes4.poly", QTM_OK, NULL);
    run_case(dir, "poly/comb.poly", QTM_OK, NULL);
    /* 5.9 million triangles (a gap of 1e-6 along 0.2 needs boxes of 2.4e-7): about two
     * minutes with the checks, so only with QTM_SLOW_TESTS=1 */
    if (getenv("QTM_SLOW_TESTS"))
        run_case(dir, "poly/close_holes.poly", QTM_OK, NULL);
    run_case(dir, "poly/degree6_interface.poly", QTM_OK, NULL);
    run_case(dir, "poly/three_airfoils.poly", QTM_OK, NULL);
    run_case(dir, "naca0012_box.poly", QTM_OK, NULL);
    /* acute input angles (Theorem 8's bound; met here without the Fig. 9 cut) */
    run_case(dir, "poly/koch4.poly", QTM_OK, NULL);
    run_case(dir, "poly/star15.poly", QTM_OK, NULL);
    /* the 5-degree corner: the plain mesher misses (the apex triangle must be
     * isosceles), so the Fig. 9 cut is made (pslg_acute.c) */
    run_case(dir, "poly/sharp5.poly", QTM_OK, NULL);
    const double degs[] = {1, 2, 3, 10, 20, 30, 44, 60, 80};
    for (size_t i = 0; i < sizeof degs / sizeof degs[0]; i++)
        wedge_case(degs[i]);
    random_cases(40);
    interface_wedge_case();
    if (failures)
        fprintf(stderr, "%d failures\n", failures);
    return failures ? 1 : 0;
}

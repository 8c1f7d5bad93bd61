/* Theorem 4 on the hard inputs (reduced sizes: the construction costs about 2e3
 * 900 triangles per point on uniform points, docs/theorem4.md): every angle in [36.87, 80] degrees (1e-9 slack), aspect
 * ratio <= 5/3 (+1e-12 relative), valid and conforming (qtm_check_mesh_points), input points
 * the first vertices, bit-exact, the root box covered exactly (compensated area sum);
 * size on the graded pairs grows like log(alpha).  Calls the Theorem 4 construction directly (qtm_construct_points), so it
 * runs whether or not qtm_generate dispatches the acute mode.  The size of the point
 * block construction is checked too: uniform points below 1100 triangles per point
 * (about 900 with the pairwise separation rule; 1.45e3 with the earlier nn > 5 l,
 * 1.3e4 with the grid-shifted point tile).  Default: the hard inputs of
 * tests/support/hard_inputs.c at 1/20 of their sizes; argv[2] = "full": at full size
 * (about 2 minutes, 1.5 GB); argv[2] = "generate": hard_inputs_suite (full size)
 * through qtm_generate. */
#include "check/mesh_check.h"
#include "hard_inputs.h"
#include "mesh_pipeline.h"
#include "test_hooks.h"
#include "mesh_asserts.h"
#include "point_sets.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double ANGLE_MIN = 36.869897645844021; /* atan(3/4) */
static double worst_aspect = 0.0, min_angle = 180.0, max_angle = 0.0;

static size_t run_k(const char *name, size_t n, double *p, int force_k);
static size_t run(const char *name, size_t n, double *p) { return run_k(name, n, p, -1); }

static size_t run_k(const char *name, size_t n, double *p, int force_k)
{
    TMA_CHECK(p != NULL, "%s: out of memory", name);
    if (!p)
        return 0;
    qtm_options opt;
    qtm_options_init(&opt);
    opt.coarsen = 0; /* the paper's construction, in the root box */
    opt.domain = QTM_DOMAIN_ROOT;
    opt.guarantee = QTM_GUARANTEE_ACUTE;
    qtm_context *ctx = qtm_context_new();
    qtm_mesh *m = NULL;
    qtm_status st = force_k < 0 ? qtm_construct_points(ctx, &qtm_theorem4, n, p, &opt, &m) : qtm__test_theorem4_grid_shift(ctx, n, p, &opt, force_k, &m);
    TMA_CHECK(st == QTM_OK, "%s: mesh failed: %s", name, qtm_context_message(ctx));
    size_t nt = 0;
    if (st == QTM_OK) {
        qtm_check_report rep;
        TMA_CHECK(qtm_check_mesh_points(ctx, m, p, n, &rep) == QTM_OK, "%s: check failed", name);
        TMA_CHECK(rep.valid, "%s: invalid (inverted %zu, zero %zu, nonmanifold %zu, hanging %zu, overlap %d, missing %zu)",
                  name, rep.num_inverted, rep.num_zero_area, rep.num_nonmanifold_edges, rep.num_hanging, rep.overlap,
                  rep.num_missing_input);
        TMA_CHECK(rep.quality.max_aspect <= 5.0 / 3.0 * (1 + 1e-12), "%s: aspect %.17g", name, rep.quality.max_aspect);
        TMA_CHECK(rep.quality.min_angle_deg >= ANGLE_MIN - 1e-9, "%s: min angle %.17g", name,
                  rep.quality.min_angle_deg);
        TMA_CHECK(rep.quality.max_angle_deg <= 80.0 + 1e-9, "%s: max angle %.17g", name, rep.quality.max_angle_deg);
        TMA_CHECK(rep.num_unused_vertices == 0, "%s: %zu unused vertices", name, rep.num_unused_vertices);
        const double *v = qtm_mesh_vertices(m);
        size_t nv = qtm_mesh_num_vertices(m);
        nt = qtm_mesh_num_elements(m);
        TMA_CHECK(qtm_mesh_num_input_vertices(m) == n, "%s: n_input", name);
        TMA_CHECK(memcmp(v, p, 2 * n * sizeof(double)) == 0, "%s: input points not bit-exact first vertices", name);
        double box = tma_bbox_area(m), sum = tma_area_sum(m);
        TMA_CHECK(fabs(sum - box) <= 1e-12 * box, "%s: area %.17g vs root box %.17g", name, sum, box);
        worst_aspect = fmax(worst_aspect, rep.quality.max_aspect);
        min_angle = fmin(min_angle, rep.quality.min_angle_deg);
        max_angle = fmax(max_angle, rep.quality.max_angle_deg);
        printf("%-28s n=%-6zu vertices=%-9zu triangles=%-9zu tri/pt=%8.1f aspect=%.4f angles=[%.2f, %.2f]\n", name,
               n, nv, nt, (double)nt / (double)n, rep.quality.max_aspect, rep.quality.min_angle_deg,
               rep.quality.max_angle_deg);
        fflush(stdout);
    }
    qtm_mesh_free(m);
    qtm_context_free(ctx);
    free(p);
    return nt;
}

/* The hard inputs of tests/support/hard_inputs.c, sizes divided by `div` (1 = the full
 * suite, same seeds). */
static void suite(size_t div)
{
    char name[64];
    size_t n = 5000 / div;
    snprintf(name, sizeof name, "uniform %zu", n);
    size_t nt_uniform = run(name, n, tps_make_uniform(n, 1));
    TMA_CHECK((double)nt_uniform < 1100.0 * (double)n, "uniform: %.1f triangles per point (should be ~900)",
              (double)nt_uniform / (double)n);
    snprintf(name, sizeof name, "clusters %zu", n);
    run(name, n, tps_make_clusters(n, div > 1 ? 5 : 20, 2));
    n = 2000 / div;
    snprintf(name, sizeof name, "circle %zu", n);
    run(name, n, tps_make_circle(n));
    size_t side = div > 1 ? 8 : 60, ng;
    snprintf(name, sizeof name, "grid %zux%zu", side, side);
    run(name, side * side, tps_make_grid(side, &ng));
    n = 2000 / div;
    run("near-duplicates 1e-9", n, tps_make_near_duplicates(n, 1e-9, 3));
    n = 3000 / div;
    double *u = tps_make_uniform(n, 4);
    for (size_t i = 0; u && i < 2 * n; i++)
        u[i] = 1e12 + u[i] * 1e6;
    run("uniform offset 1e12", n, u);
    u = tps_make_uniform(n, 5);
    for (size_t i = 0; u && i < 2 * n; i++)
        u[i] *= 1e-12;
    run("uniform scaled 1e-12", n, u);
    u = tps_make_uniform(n, 6);
    for (size_t i = 0; u && i < 2 * n; i++)
        u[i] = -1e12 - 1e5 * u[i];
    run("uniform offset -1e12", n, u);
    double two[4] = {0.0, 0.0, 1.0, 0.5};
    double *t2 = malloc(sizeof two);
    if (t2)
        memcpy(t2, two, sizeof two);
    run("two points", 2, t2);

    /* graded pairs (Corollary 2): triangles per point ~ a + b log(alpha) */
    const size_t ngp = 1000 / div;
    double la[6], tp[6];
    int k = 0;
    for (double alpha = 10; alpha <= 1e6 * 1.01; alpha *= 10, k++) {
        snprintf(name, sizeof name, "graded pairs alpha=%g", alpha);
        size_t nt = run(name, ngp, tps_make_graded_pairs(ngp, alpha));
        la[k] = log(alpha);
        tp[k] = (double)nt / (double)ngp;
    }
    tma_check_log_growth(la, tp, k);
    printf("overall: worst aspect %.6f, angles [%.3f, %.3f]\n", worst_aspect, min_angle, max_angle);
}

static double longest_edge(const qtm_mesh *m)
{
    const double *v = qtm_mesh_vertices(m);
    const uint32_t *e = qtm_mesh_elements(m);
    double longest = 0;
    for (size_t t = 0; t < qtm_mesh_num_elements(m); t++)
        for (int j = 0; j < 3; j++) {
            const double *a = &v[2 * e[3 * t + j]], *b = &v[2 * e[3 * t + (j + 1) % 3]];
            longest = fmax(longest, hypot(a[0] - b[0], a[1] - b[1]));
        }
    return longest;
}

/* opt.max_size: no edge longer; opt.max_vertices: refused with QTM_ERR_LIMIT. */
static void options_test(void)
{
    double *p = tps_make_uniform(10, 7);
    TMA_CHECK(p != NULL, "memory");
    if (!p)
        return;
    qtm_options opt;
    qtm_options_init(&opt);
    opt.coarsen = 0; /* the paper's construction, in the root box */
    opt.domain = QTM_DOMAIN_ROOT;
    opt.guarantee = QTM_GUARANTEE_ACUTE;
    opt.max_size = 0.3;
    qtm_context *ctx = qtm_context_new();
    qtm_mesh *m = NULL;
    qtm_status st = qtm_construct_points(ctx, &qtm_theorem4, 10, p, &opt, &m);
    TMA_CHECK(st == QTM_OK, "max_size: %s", qtm_context_message(ctx));
    if (st == QTM_OK) {
        double longest = longest_edge(m);
        TMA_CHECK(longest <= 0.3, "max_size 0.3: edge %.17g", longest);
        qtm_check_report rep;
        TMA_CHECK(qtm_check_mesh_points(ctx, m, p, 10, &rep) == QTM_OK && rep.valid && rep.meets_acute, "max_size: mesh");
        printf("max_size 0.3: %zu triangles, longest edge %.4f\n", qtm_mesh_num_elements(m), longest);
    }
    qtm_mesh_free(m);
    m = NULL;
    /* a size field finer than the points' own level: their blocks must be made at the
     * size field's level (coarser blocks would be split by its nodes) */
    double two[4] = {0.0, 0.0, 1.0, 0.5};
    opt.max_size = 0.2;
    st = qtm_construct_points(ctx, &qtm_theorem4, 2, two, &opt, &m);
    TMA_CHECK(st == QTM_OK, "max_size 0.2, two points: %s", qtm_context_message(ctx));
    if (st == QTM_OK) {
        qtm_check_report rep;
        TMA_CHECK(qtm_check_mesh_points(ctx, m, two, 2, &rep) == QTM_OK && rep.valid && rep.meets_acute,
                  "max_size 0.2: mesh");
        double longest = longest_edge(m);
        TMA_CHECK(longest <= 0.2, "max_size 0.2: edge %.17g", longest);
        TMA_CHECK(memcmp(qtm_mesh_vertices(m), two, sizeof two) == 0, "max_size 0.2: input points");
        printf("max_size 0.2, two points: %zu triangles, longest edge %.4f\n", qtm_mesh_num_elements(m), longest);
    }
    qtm_mesh_free(m);
    m = NULL;
    opt.max_size = 0;
    opt.max_vertices = 1000;
    st = qtm_construct_points(ctx, &qtm_theorem4, 10, p, &opt, &m);
    TMA_CHECK(st == QTM_ERR_LIMIT && m == NULL, "max_vertices: got %d", (int)st);
    qtm_context_free(ctx);
    free(p);
}

/* The grid-shifting fallback (docs/theorem4.md, Sec. 3; the default uses point blocks),
 * with every shift depth k = 0..4 forced:
 * a lattice of points at (16 i + 8.5) / 128, where every k fits, and uniform points with
 * k = 3 and k = 4 (always fit). */
static void forced_k_test(void)
{
    for (int k = 0; k <= 4; k++) {
        double *p = malloc(2 * 36 * sizeof *p);
        for (int i = 0; p && i < 36; i++) {
            p[2 * i] = (16.0 * (i % 6) + 8.5) / 128.0;
            p[2 * i + 1] = (16.0 * (i / 6) + 8.5) / 128.0;
        }
        char name[64];
        snprintf(name, sizeof name, "lattice 6x6, k=%d", k);
        run_k(name, 36, p, k);
    }
    for (int k = 3; k <= 4; k++) {
        char name[64];
        snprintf(name, sizeof name, "uniform 30, k=%d", k);
        run_k(name, 30, tps_make_uniform(30, 8), k);
    }
}

int main(int argc, char **argv)
{
    const char *mode = argc > 2 ? argv[2] : "";
    if (strcmp(mode, "generate") == 0) { /* the full hard-input suite through qtm_generate */
        qtm_options opt;
        qtm_options_init(&opt);
        opt.coarsen = 0; /* the paper's construction, in the root box */
        opt.domain = QTM_DOMAIN_ROOT;
        opt.guarantee = QTM_GUARANTEE_ACUTE;
        tma_min_angle = 36.87;
        tma_max_angle = 80.0;
        if (hard_inputs_suite(&opt, 5.0 / 3.0, 1))
            tma_failures++;
    } else {
        int full = strcmp(mode, "full") == 0;
        options_test();
        forced_k_test();
        suite(full ? 1 : 20);
    }
    if (tma_failures)
        fprintf(stderr, "%d failure(s)\n", tma_failures);
    return tma_failures ? 1 : 0;
}

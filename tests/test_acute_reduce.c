/* The acute size reduction (src/improve/acute_reduce.c, docs/theorem4.md Sec. 6) on
 * the default path (qtm_generate, coarsen = 1, default domain = root box):
 * - size: at most 120 triangles per input point on 1000 uniform points (seed 1);
 * - bounds on every triangle, by the checker oracle and by this file's own loop:
 *   counterclockwise, aspect ratio <= 5/3, every angle in [atan(3/4), 80] degrees;
 * - validity (conforming, no overlap, no unused vertex), the root box covered, input
 *   points the first vertices and bit-exact; the info says reduced, root box;
 * - the raw construction (coarsen = 0) is untouched and larger; the same input gives
 *   the same bytes; max_size is kept.
 * Also reported (bounds asserted, sizes printed): clustered, grid, graded pairs,
 * near-duplicates, offset 1e12. argv[2] = "full": also 1e4 uniform points (minutes). */
#include "check/mesh_check.h"
#include "mesh_asserts.h"
#include "point_sets.h"
#include "qtmesh.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double ANGLE_MIN = 36.869897645844021; /* atan(3/4) */

/* Every triangle: counterclockwise, aspect <= 5/3, angles in [ANGLE_MIN, 80] (this
 * file's own arithmetic; 1e-9 degrees and 1e-12 relative slack for rounding). */
static void own_bounds(const char *name, const qtm_mesh *m)
{
    const double *v = qtm_mesh_vertices(m);
    const uint32_t *e = qtm_mesh_elements(m);
    size_t bad = 0;
    double worst = 0.0, lo = 180.0, hi = 0.0;
    for (size_t t = 0; t < qtm_mesh_num_elements(m); t++) {
        const double *p[3] = {&v[2 * e[3 * t]], &v[2 * e[3 * t + 1]], &v[2 * e[3 * t + 2]]};
        double l2[3], ang[3];
        for (int i = 0; i < 3; i++) {
            const double *a = p[(i + 1) % 3], *b = p[(i + 2) % 3];
            l2[i] = (b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]); /* opposite corner i */
        }
        double cr = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
        double lmax = fmax(l2[0], fmax(l2[1], l2[2]));
        double asp = cr > 0.0 ? lmax / cr : INFINITY;
        for (int i = 0; i < 3; i++) {
            double c = (l2[(i + 1) % 3] + l2[(i + 2) % 3] - l2[i]) / (2.0 * sqrt(l2[(i + 1) % 3] * l2[(i + 2) % 3]));
            ang[i] = acos(fmax(-1.0, fmin(1.0, c))) * (180.0 / 3.14159265358979323846);
            lo = fmin(lo, ang[i]);
            hi = fmax(hi, ang[i]);
        }
        worst = fmax(worst, asp);
        if (!(cr > 0.0) || !(asp <= 5.0 / 3.0 * (1 + 1e-12)) || fmin(ang[0], fmin(ang[1], ang[2])) < ANGLE_MIN - 1e-9 ||
            fmax(ang[0], fmax(ang[1], ang[2])) > 80.0 + 1e-9)
            bad++;
    }
    TMA_CHECK(bad == 0, "%s: %zu triangles outside the bounds (worst aspect %.17g, angles [%.6f, %.6f])", name, bad,
              worst, lo, hi);
}

static qtm_mesh *generate(const char *name, size_t n, const double *pts, int raw, double max_size)
{
    qtm_options opt;
    qtm_options_init(&opt);
    opt.guarantee = QTM_GUARANTEE_ACUTE;
    opt.max_size = max_size;
    if (raw)
        opt.coarsen = 0;
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_mesh *m = NULL;
    qtm_status st = qtm_input_new(ctx, 2, &in);
    if (st == QTM_OK)
        st = qtm_input_add_points(ctx, in, n, pts);
    if (st == QTM_OK)
        st = qtm_generate(ctx, in, &opt, &m);
    TMA_CHECK(st == QTM_OK, "%s: generate failed: %s", name, qtm_context_message(ctx));
    qtm_input_free(in);
    qtm_context_free(ctx);
    return m;
}

/* Meshes pts with the default options but the acute guarantee (reduced unless raw),
 * checks everything in the header comment, frees pts; returns the triangle count. */
static size_t run(const char *name, size_t n, double *pts, int raw, double max_size)
{
    TMA_CHECK(pts != NULL, "%s: out of memory", name);
    if (!pts)
        return 0;
    qtm_mesh *m = generate(name, n, pts, raw, max_size);
    size_t nt = 0;
    if (m) {
        qtm_context *ctx = qtm_context_new();
        qtm_check_report rep;
        TMA_CHECK(qtm_check_mesh_points(ctx, m, pts, n, &rep) == QTM_OK, "%s: check failed", name);
        TMA_CHECK(rep.valid, "%s: invalid (inverted %zu, zero %zu, nonmanifold %zu, hanging %zu, overlap %d, missing %zu)",
                  name, rep.num_inverted, rep.num_zero_area, rep.num_nonmanifold_edges, rep.num_hanging, rep.overlap,
                  rep.num_missing_input);
        TMA_CHECK(rep.meets_acute, "%s: the checker says not acute", name);
        TMA_CHECK(rep.quality.max_aspect <= 5.0 / 3.0 * (1 + 1e-12), "%s: aspect %.17g", name, rep.quality.max_aspect);
        TMA_CHECK(rep.quality.min_angle_deg >= ANGLE_MIN - 1e-9, "%s: min angle %.17g", name, rep.quality.min_angle_deg);
        TMA_CHECK(rep.quality.max_angle_deg <= 80.0 + 1e-9, "%s: max angle %.17g", name, rep.quality.max_angle_deg);
        TMA_CHECK(rep.num_unused_vertices == 0, "%s: %zu unused vertices", name, rep.num_unused_vertices);
        qtm_context_free(ctx);
        own_bounds(name, m);
        qtm_mesh_info info;
        qtm_mesh_get_info(m, &info);
        TMA_CHECK(info.reduced == !raw, "%s: info.reduced %d", name, info.reduced);
        TMA_CHECK(info.domain == QTM_DOMAIN_ROOT, "%s: domain %d (the root box is the acute default)", name,
                  info.domain);
        TMA_CHECK(qtm_mesh_num_input_vertices(m) == n, "%s: n_input", name);
        TMA_CHECK(memcmp(qtm_mesh_vertices(m), pts, 2 * n * sizeof(double)) == 0,
                  "%s: input points not bit-exact first vertices", name);
        double box = tma_bbox_area(m), sum = tma_area_sum(m);
        TMA_CHECK(fabs(sum - box) <= 1e-12 * box, "%s: area %.17g vs root box %.17g", name, sum, box);
        nt = qtm_mesh_num_elements(m);
        if (max_size > 0.0) {
            const double *v = qtm_mesh_vertices(m);
            const uint32_t *e = qtm_mesh_elements(m);
            size_t longer = 0;
            for (size_t t = 0; t < nt; t++)
                for (int j = 0; j < 3; j++) {
                    const double *a = &v[2 * e[3 * t + j]], *b = &v[2 * e[3 * t + (j + 1) % 3]];
                    longer += hypot(a[0] - b[0], a[1] - b[1]) > max_size;
                }
            TMA_CHECK(longer == 0, "%s: %zu edges longer than %g", name, longer, max_size);
        }
        printf("%-28s n=%-6zu vertices=%-8zu triangles=%-8zu tri/pt=%7.1f aspect=%.4f angles=[%.2f, %.2f]\n", name, n,
               qtm_mesh_num_vertices(m), nt, (double)nt / (double)n, rep.quality.max_aspect,
               rep.quality.min_angle_deg, rep.quality.max_angle_deg);
        fflush(stdout);
    }
    qtm_mesh_free(m);
    free(pts);
    return nt;
}

/* The same input gives the same mesh, to the bit. */
static void determinism(void)
{
    double *p = tps_make_uniform(150, 11);
    TMA_CHECK(p != NULL, "memory");
    if (!p)
        return;
    qtm_mesh *a = generate("determinism 1", 150, p, 0, 0.0), *b = generate("determinism 2", 150, p, 0, 0.0);
    TMA_CHECK(a && b && qtm_mesh_num_vertices(a) == qtm_mesh_num_vertices(b) &&
                  qtm_mesh_num_elements(a) == qtm_mesh_num_elements(b) &&
                  memcmp(qtm_mesh_vertices(a), qtm_mesh_vertices(b), 2 * sizeof(double) * qtm_mesh_num_vertices(a)) == 0 &&
                  memcmp(qtm_mesh_elements(a), qtm_mesh_elements(b), 3 * sizeof(uint32_t) * qtm_mesh_num_elements(a)) == 0,
              "determinism: two runs differ");
    qtm_mesh_free(a);
    qtm_mesh_free(b);
    free(p);
}

int main(int argc, char **argv)
{
    int full = argc > 2 && strcmp(argv[2], "full") == 0;
    size_t n = 1000;
    size_t raw = run("uniform 1000 raw", n, tps_make_uniform(n, 1), 1, 0.0);
    size_t red = run("uniform 1000", n, tps_make_uniform(n, 1), 0, 0.0);
    printf("uniform 1000: raw %.1f, reduced %.1f triangles per point\n", (double)raw / (double)n,
           (double)red / (double)n);
    TMA_CHECK((double)red <= 120.0 * (double)n, "uniform 1000: %.1f triangles per point (at most 120)",
              (double)red / (double)n);
    TMA_CHECK(red < raw, "uniform 1000: reduced %zu, raw %zu", red, raw);

    /* the other kinds of input: bounds asserted, sizes reported */
    run("clusters 300", 300, tps_make_clusters(300, 5, 2), 0, 0.0);
    size_t ng;
    double *g = tps_make_grid(20, &ng);
    run("grid 20x20", ng, g, 0, 0.0);
    run("graded pairs 50 alpha=1e3", 50, tps_make_graded_pairs(50, 1e3), 0, 0.0);
    run("near-duplicates 1e-9 20", 20, tps_make_near_duplicates(20, 1e-9, 3), 0, 0.0);
    double *u = tps_make_uniform(150, 4);
    for (size_t i = 0; u && i < 300; i++)
        u[i] = 1e12 + u[i] * 1e6;
    run("uniform offset 1e12 150", 150, u, 0, 0.0);
    double two[4] = {0.0, 0.0, 1.0, 0.5};
    double *t2 = malloc(sizeof two);
    if (t2)
        memcpy(t2, two, sizeof two);
    run("two points", 2, t2, 0, 0.0);
    run("max_size 0.3, 10 points", 10, tps_make_uniform(10, 7), 0, 0.3);
    determinism();
    if (full) {
        n = 10000;
        red = run("uniform 10000", n, tps_make_uniform(n, 1), 0, 0.0);
        printf("uniform 10000: %.1f triangles per point\n", (double)red / (double)n);
        TMA_CHECK((double)red <= 120.0 * (double)n, "uniform 10000: %.1f triangles per point", (double)red / (double)n);
    }
    if (tma_failures) {
        printf("test_acute_reduce: %d failures\n", tma_failures);
        return 1;
    }
    printf("test_acute_reduce: ok\n");
    return 0;
}

/* qtm_generate's options and bad input at the library level: every case gets the
 * documented status and a message, and limits are measured on the output. */
#include "check/mesh_check.h"
#include "mesh_asserts.h"
#include "point_sets.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

static qtm_status gen(size_t n, const double *p, const qtm_options *opt, qtm_mesh **m, char *msg, size_t len)
{
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_input_new(ctx, 2, &in);
    qtm_input_add_points(ctx, in, n, p);
    qtm_status st = qtm_generate(ctx, in, opt, m);
    snprintf(msg, len, "%s|%s", qtm_context_message(ctx), qtm_context_warnings(ctx));
    qtm_input_free(in);
    qtm_context_free(ctx);
    return st;
}

static double max_edge(const qtm_mesh *m)
{
    const double *v = qtm_mesh_vertices(m);
    const uint32_t *e = qtm_mesh_elements(m);
    double w = 0;
    for (size_t t = 0; t < qtm_mesh_num_elements(m); t++)
        for (int k = 0; k < 3; k++) {
            const double *a = &v[2 * e[3 * t + k]], *b = &v[2 * e[3 * t + (k + 1) % 3]];
            w = fmax(w, hypot(a[0] - b[0], a[1] - b[1]));
        }
    return w;
}

int main(void)
{
    qtm_options opt;
    qtm_options_init(&opt);
    opt.coarsen = 0; /* the paper's construction, in the root box */
    opt.domain = QTM_DOMAIN_ROOT;
    char msg[2048];
    qtm_mesh *m = NULL;

    /* defaults are documented */
    TMA_CHECK(opt.guarantee == QTM_GUARANTEE_ASPECT && opt.max_vertices == 0 && opt.strict == 0 && opt.max_size == 0,
              "defaults");

    /* empty, one point, all duplicates of one point */
    double one[2] = {0.25, 0.5};
    TMA_CHECK(gen(0, one, &opt, &m, msg, sizeof msg) == QTM_ERR_INPUT && strstr(msg, "no points"), "empty: %s", msg);
    TMA_CHECK(gen(1, one, &opt, &m, msg, sizeof msg) == QTM_ERR_INPUT && strstr(msg, "two distinct"), "one: %s", msg);
    double same[6] = {1, 2, 1, 2, 1, 2};
    TMA_CHECK(gen(3, same, &opt, &m, msg, sizeof msg) == QTM_ERR_INPUT && m == NULL, "all equal: %s", msg);

    /* NaN and infinity name the point */
    double bad[6] = {0, 0, 1, NAN, 2, 2};
    TMA_CHECK(gen(3, bad, &opt, &m, msg, sizeof msg) == QTM_ERR_INPUT && strstr(msg, "point 2"), "nan: %s", msg);
    bad[3] = INFINITY;
    TMA_CHECK(gen(3, bad, &opt, &m, msg, sizeof msg) == QTM_ERR_INPUT && strstr(msg, "point 2"), "inf: %s", msg);

    /* duplicates: merged with a warning and a map, or rejected with strict */
    double dup[8] = {0, 0, 1, 1, 0, 0, 0.5, 0.25};
    TMA_CHECK(gen(4, dup, &opt, &m, msg, sizeof msg) == QTM_OK && m, "dup: %s", msg);
    if (m) {
        const uint32_t *map = qtm_mesh_input_map(m);
        TMA_CHECK(qtm_mesh_num_input_vertices(m) == 3 && qtm_mesh_num_duplicates_merged(m) == 1 && map &&
                      map[0] == 0 && map[2] == 0 && map[1] == 1 && map[3] == 2 && strstr(msg, "merged 1 duplicate"),
                  "dup map: %s", msg);
        qtm_mesh_free(m);
        m = NULL;
    }
    qtm_options strict = opt;
    strict.strict = 1;
    TMA_CHECK(gen(4, dup, &strict, &m, msg, sizeof msg) == QTM_ERR_INPUT && strstr(msg, "points 1 and 3"), "strict: %s",
              msg);

    /* collinear points are fine for a quadtree mesher (the root box is 2D) */
    double line[20];
    for (int i = 0; i < 10; i++) {
        line[2 * i] = 0.1 * i;
        line[2 * i + 1] = 0.2 * i;
    }
    tma_mesh_and_check("collinear 10", 10, line, &opt, 4.0);

    /* points too close for double precision at their magnitude */
    double close[4] = {1e15, 1e15, 1e15 + 0.125, 1e15};
    TMA_CHECK(gen(2, close, &opt, &m, msg, sizeof msg) == QTM_ERR_INPUT && strstr(msg, "too close for double"),
              "too close: %s", msg);

    /* max_vertices stops with a message saying so */
    double *u = tps_make_uniform(2000, 9);
    qtm_options lim = opt;
    lim.max_vertices = 1000;
    TMA_CHECK(gen(2000, u, &lim, &m, msg, sizeof msg) == QTM_ERR_LIMIT && strstr(msg, "vertex limit 1000") && m == NULL,
              "limit: %s", msg);

    /* max_size: no edge longer than H, measured; quality still holds */
    qtm_options sz = opt;
    sz.max_size = 0.05;
    TMA_CHECK(gen(50, u, &sz, &m, msg, sizeof msg) == QTM_OK && m, "max_size: %s", msg);
    if (m) {
        double w = max_edge(m);
        printf("max_size 0.05: %zu triangles, longest edge %.4f\n", qtm_mesh_num_elements(m), w);
        TMA_CHECK(w <= 0.05, "longest edge %g > 0.05", w);
        qtm_mesh_free(m);
        m = NULL;
    }
    tma_mesh_and_check("max_size 0.05 (checked)", 50, u, &sz, 4.0);
    sz.guarantee = QTM_GUARANTEE_NONOBTUSE;
    tma_max_angle = 90.0;
    tma_mesh_and_check("max_size 0.05 nonobtuse", 50, u, &sz, 2.0);
    tma_max_angle = 180.0;
    free(u);

    /* unknown guarantee value is a usage error */
    qtm_options g = opt;
    g.guarantee = (qtm_guarantee)7;
    TMA_CHECK(gen(2, dup, &g, &m, msg, sizeof msg) == QTM_ERR_USAGE, "guarantee 7: %s", msg);

    if (tma_failures)
        fprintf(stderr, "%d failure(s)\n", tma_failures);
    return tma_failures ? 1 : 0;
}

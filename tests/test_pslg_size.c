/* Size fields on polygonal domains (docs/theorem6-8.md section 7): opt->max_size (no
 * element edge longer than H) and the regions' max_area (Triangle's -a per region).
 * Each case is meshed without and with the size field; the first mesh must break the
 * bound (so the field forces refinement), the second is checked by
 * support/pslg_checks.h (valid, conforming, input vertices bit-exact, marked segment
 * chains, area, angle and aspect bounds) plus, measured per triangle, longest edge <=
 * H and area <= its region's max_area. argv[1] = tests/data. */
#include "core.h"
#include "io/poly_reader.h"
#include "pslg/pslg.h"
#include "pslg_checks.h"
#include "test_check.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Largest (triangle area / its region's max_area) of m over the regions of in. */
static double area_frac(qtm_context *ctx, const qtm_input *in, const qtm_mesh *m)
{
    qtm_pslg *g = NULL;
    double worst = 0;
    if (qtm_pslg_build(ctx, in, QTM_PSLG_DOMAIN, &g) != QTM_OK)
        return -1;
    for (size_t t = 0; t < m->ne; t++) {
        const double *a = m->coords + 2 * (size_t)m->elems[3 * t], *b = m->coords + 2 * (size_t)m->elems[3 * t + 1],
                     *c = m->coords + 2 * (size_t)m->elems[3 * t + 2];
        double cen[2] = {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3}, marea = 0;
        qtm_pslg_region(g, cen, NULL, &marea);
        if (marea > 0)
            worst = fmax(worst, 0.5 * fabs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / marea);
    }
    qtm_pslg_free(g);
    return worst;
}

/* Meshes in with max_size H (0: none) and its regions' max_area and checks; the
 * baseline is meshed without both. Returns the mesh's stats. */
static tpc_stats run(const char *name, qtm_input *in, double H, int covers_box, int area_matters)
{
    qtm_context *ctx = qtm_context_new();
    tpc_stats s0, s;
    memset(&s0, 0, sizeof s0);
    memset(&s, 0, sizeof s);
    qtm_mesh *m = NULL;
    qtm_options opt;
    qtm_options_init(&opt);
    double saved[8] = {0};
    size_t nr = in->nregion < 8 ? in->nregion : 8;
    for (size_t r = 0; r < nr; r++) {
        saved[r] = in->regions[4 * r + 3];
        in->regions[4 * r + 3] = 0;
    }
    qtm_status st = qtm_generate(ctx, in, &opt, &m);
    CHECK(st == QTM_OK, "%s: without the size field: %s", name, qtm_context_message(ctx));
    if (st == QTM_OK)
        failures += tpc_check_pslg_mesh(name, ctx, in, m, covers_box, 0, NULL);
    for (size_t r = 0; r < nr; r++)
        in->regions[4 * r + 3] = saved[r];
    double frac0 = 0;
    if (st == QTM_OK) {
        s0.nt = m->ne;
        for (size_t t = 0; t < m->ne; t++)
            for (int e = 0; e < 3; e++) {
                const double *a = m->coords + 2 * (size_t)m->elems[3 * t + e],
                             *b = m->coords + 2 * (size_t)m->elems[3 * t + (e + 1) % 3];
                s0.max_edge = fmax(s0.max_edge, hypot(b[0] - a[0], b[1] - a[1]));
            }
        if (nr)
            frac0 = area_frac(ctx, in, m);
    }
    qtm_mesh_free(m);
    m = NULL;
    opt.max_size = H;
    st = qtm_generate(ctx, in, &opt, &m);
    CHECK(st == QTM_OK, "%s: max size %g: %s", name, H, qtm_context_message(ctx));
    if (st == QTM_OK) {
        failures += tpc_check_pslg_mesh(name, ctx, in, m, covers_box, H, &s);
        /* the field must matter: the mesh without it breaks the bound */
        if (H > 0)
            CHECK(s0.max_edge > H, "%s: the mesh without max size already has edges <= %g", name, H);
        if (area_matters)
            CHECK(frac0 > 1, "%s: the mesh without region bounds already meets them (%g)", name, frac0);
        printf("%-28s H %-6g %7zu -> %7zu triangles  longest edge %.4f (%.3f H)  area/max_area <= %.3f (%zu "
               "bounded)  min angle %.2f  max aspect %.3f (beta %.2f)\n",
               name, H, s0.nt, s.nt, s.max_edge, H > 0 ? s.max_edge / H : 0, s.max_area_frac, s.n_area_bounded,
               s.min_angle, s.max_aspect, s.beta);
    }
    qtm_mesh_free(m);
    qtm_context_free(ctx);
    return s;
}

static qtm_input *read_poly(const char *dir, const char *file)
{
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    CHECK(tpc_read_poly(ctx, dir, file, &in) == QTM_OK, "%s: read: %s", file, qtm_context_message(ctx));
    qtm_context_free(ctx);
    return in;
}

static void poly_case(const char *dir, const char *file, double H)
{
    qtm_input *in = read_poly(dir, file);
    if (in)
        run(file, in, H, 0, 0);
    qtm_input_free(in);
}

/* A quadrilateral with a 5-degree angle at the origin (legs 3 and 2): the Fig. 9 cut. */
static void wedge5_case(double H)
{
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    double r = 5 * 3.14159265358979323846 / 180;
    const double pts[] = {0, 0, 3, 0, 3, 0.5, 2 * cos(r), 2 * sin(r)};
    const uint32_t seg[] = {0, 1, 1, 2, 2, 3, 3, 0};
    CHECK(qtm_input_new(ctx, 2, &in) == QTM_OK, "input");
    CHECK(qtm_input_add_points(ctx, in, 4, pts) == QTM_OK, "points");
    CHECK(qtm_input_add_segments(ctx, in, 4, seg, NULL) == QTM_OK, "segments");
    run("wedge 5 deg (in memory)", in, H, 0, 0);
    qtm_input_free(in);
    qtm_context_free(ctx);
}

/* Theorem 6 (segments bounding no face): the mesh covers the root box. */
static void theorem6_case(double H)
{
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    const double pts[] = {0, 0, 1, 0.3, 0.2, 0.8, 0.9, 1.1, 1.5, 0.1, 1.7, 0.1, 1.8, 0.27320508075688773, 0.5, 0.5};
    const uint32_t seg[] = {0, 1, 2, 3, 4, 5, 5, 6};
    CHECK(qtm_input_new(ctx, 2, &in) == QTM_OK, "input");
    CHECK(qtm_input_add_points(ctx, in, 8, pts) == QTM_OK, "points");
    CHECK(qtm_input_add_segments(ctx, in, 4, seg, NULL) == QTM_OK, "segments");
    run("theorem6 (in memory)", in, H, 1, 0);
    qtm_input_free(in);
    qtm_context_free(ctx);
}

/* Two regions (attributes 3 and 7, max areas 0.002 and 0.03) split by an interface:
 * per region, every triangle meets its bound, the attributes' areas are the regions'
 * areas, and (without max size, which binds both at H = 0.05) the region with the
 * smaller bound gets the smaller triangles. */
static void regions_case(const char *dir, double H)
{
    const char *file = "poly/two_regions.poly";
    qtm_input *in = read_poly(dir, file);
    if (!in)
        return;
    char name[64];
    snprintf(name, sizeof name, "%s%s", file, H > 0 ? " + max size" : "");
    run(name, in, H, 0, H == 0);
    qtm_context *ctx = qtm_context_new();
    qtm_options opt;
    qtm_options_init(&opt);
    opt.max_size = H;
    qtm_mesh *m = NULL;
    CHECK(qtm_generate(ctx, in, &opt, &m) == QTM_OK, "%s", qtm_context_message(ctx));
    if (m) {
        double area[2] = {0, 0}, amax[2] = {0, 0}, bound[2] = {0.002, 0.03};
        size_t cnt[2] = {0, 0}, other = 0;
        for (size_t t = 0; t < m->ne; t++) {
            const double *a = m->coords + 2 * (size_t)m->elems[3 * t], *b = m->coords + 2 * (size_t)m->elems[3 * t + 1],
                         *c = m->coords + 2 * (size_t)m->elems[3 * t + 2];
            double ar = 0.5 * fabs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
            int r = m->elem_attr ? (m->elem_attr[t] == 3 ? 0 : m->elem_attr[t] == 7 ? 1 : -1) : -1;
            if (r < 0) {
                other++;
                continue;
            }
            area[r] += ar;
            amax[r] = fmax(amax[r], ar);
            cnt[r]++;
        }
        CHECK(other == 0, "%s: %zu triangles with neither attribute", name, other);
        CHECK(fabs(area[0] - 1) < 1e-12 && fabs(area[1] - 1.84) < 1e-12, "%s: region areas %.17g %.17g", name,
              area[0], area[1]);
        for (int r = 0; r < 2; r++)
            CHECK(amax[r] <= bound[r] * (1 + 1e-12), "%s: region %d: largest triangle %.6g > %g", name, r, amax[r],
                  bound[r]);
        CHECK(cnt[0] && cnt[1] && (H > 0 || area[0] / (double)cnt[0] < area[1] / (double)cnt[1]),
              "%s: mean areas %g %g", name, area[0] / (double)cnt[0], area[1] / (double)cnt[1]);
        printf("%-28s attribute 3: %zu triangles, largest %.3g of 0.002; attribute 7: %zu, largest %.3g of 0.03\n",
               name, cnt[0], amax[0], cnt[1], amax[1]);
    }
    qtm_mesh_free(m);
    qtm_context_free(ctx);
    qtm_input_free(in);
}

/* Seeded random star-shaped polygons (10-30 vertices, radii 0.5-1: acute angles, so
 * the corner cut too) with a square hole and a random max size in [0.04, 0.3]: each is
 * meshed and checked like the fixed cases, or refused as "not supported yet"
 * (Theorem 8's bound, as without a size field); never an internal error. */
static void random_cases(int count)
{
    uint64_t rs = 777;
    int ok = 0;
    for (int c = 0; c < count; c++) {
        qtm_context *ctx = qtm_context_new();
        int n = 0;
        qtm_input *in = tpc_random_star(ctx, &rs, 21, 0, &n);
        CHECK(in != NULL, "random star %d: input", c);
        double H = 0.04 + 0.26 * test_urand_state(&rs);
        qtm_options opt;
        qtm_options_init(&opt);
        opt.max_size = H;
        qtm_mesh *m = NULL;
        qtm_status st = qtm_generate(ctx, in, &opt, &m);
        char name[64];
        snprintf(name, sizeof name, "random star %d (%d vertices)", c, n);
        if (st == QTM_OK) {
            tpc_stats ts;
            failures += tpc_check_pslg_mesh(name, ctx, in, m, 0, H, &ts);
            ok++;
            printf("%-28s H %-6.3g %7zu triangles  longest edge %.3f H  min angle %.2f  max aspect %.3f (beta %.2f)\n",
                   name, H, ts.nt, ts.max_edge / H, ts.min_angle, ts.max_aspect, ts.beta);
        } else {
            CHECK(st == QTM_ERR_UNSUPPORTED && strstr(qtm_context_message(ctx), "not supported yet"), "%s: %d %s", name,
                  (int)st, qtm_context_message(ctx));
        }
        qtm_mesh_free(m);
        qtm_input_free(in);
        qtm_context_free(ctx);
    }
    printf("random stars with a max size: %d of %d meshed\n", ok, count);
    CHECK(ok * 10 >= count * 9, "only %d of %d random stars meshed", ok, count);
}

/* A size field needing too many boxes is refused before any is made. */
static void limit_case(const char *dir)
{
    qtm_input *in = read_poly(dir, "square_holes.poly");
    if (!in)
        return;
    qtm_context *ctx = qtm_context_new();
    qtm_options opt;
    qtm_options_init(&opt);
    qtm_mesh *m = NULL;
    opt.max_size = 1e-5;
    /* refused before building: by the 1e8-box guard, or first by the default vertex
     * limit (max_vertices 0: from the machine's memory), which names itself */
    CHECK(qtm_generate(ctx, in, &opt, &m) == QTM_ERR_LIMIT && !m &&
              (strstr(qtm_context_message(ctx), "too many") || strstr(qtm_context_message(ctx), "default limit")),
          "max size 1e-5: %s", qtm_context_message(ctx));
    opt.max_size = 0.01;
    opt.max_vertices = 1000;
    CHECK(qtm_generate(ctx, in, &opt, &m) == QTM_ERR_LIMIT && !m &&
              strstr(qtm_context_message(ctx), "more than --max-vertices 1000"),
          "max size 0.01, max vertices 1000: %s", qtm_context_message(ctx));
    qtm_mesh_free(m);
    qtm_context_free(ctx);
    qtm_input_free(in);
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : "tests/data";
    poly_case(dir, "square_holes.poly", 0.1);
    poly_case(dir, "square_holes.poly", 0.03);
    poly_case(dir, "naca0012_box.poly", 1.0);
    poly_case(dir, "poly/degree6_interface.poly", 0.05);
    poly_case(dir, "poly/sharp5.poly", 0.1);
    wedge5_case(0.2);
    theorem6_case(1.0);
    regions_case(dir, 0);
    regions_case(dir, 0.05);
    limit_case(dir);
    random_cases(30);
    if (failures)
        fprintf(stderr, "%d failures\n", failures);
    return failures ? 1 : 0;
}

/* Domain classification: areas (polygon minus holes) of every generated input against
 * the exact value the generator wrote ("# area"), and of square_holes.poly and
 * naca0012_box.poly against an independent shoelace over their rings; the smallest
 * domain angle against "# min_angle"; point location against an exact crossing-number
 * oracle on random and degenerate query points; nested islands; regions. */
#include "core.h"
#include "geom/predicates.h"
#include "io/poly_reader.h"
#include "pslg/pslg.h"
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "test_check.h"


static uint64_t rng = 7;
static double urand(void) { return test_urand_state(&rng); }

static void free_input(qtm_input *in)
{
    qtm__input_free_pslg(in);
    qtm_input_free(in);
}

/* Reads "# key value" from the file's leading comments. */
static int header_value(const char *path, const char *key, double *v)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    char buf[512], pat[64];
    snprintf(pat, sizeof pat, "# %s %%lf", key);
    int found = -1;
    while (fgets(buf, sizeof buf, f) && buf[0] == '#')
        if (sscanf(buf, pat, v) == 1)
            found = 0;
    fclose(f);
    return found;
}

/* Crossing number of p against all segments, exact (half-open rule at p.y): the
 * oracle for polygons with holes without dangling segments. 2 = on a segment. */
static int parity(const qtm_input *in, const double p[2])
{
    int inside = 0;
    for (size_t s = 0; s < in->nseg; s++) {
        const double *a = in->pts + 2 * in->seg[2 * s], *b = in->pts + 2 * in->seg[2 * s + 1];
        if (qtm_pred_on_segment(a, b, p))
            return 2;
        if ((a[1] > p[1]) != (b[1] > p[1])) {
            const double *lo = a[1] < b[1] ? a : b, *hi = a[1] < b[1] ? b : a;
            if (qtm_pred_orient2d(lo, hi, p) > 0)
                inside ^= 1;
        }
    }
    return inside;
}

static void check_locate_oracle(const qtm_input *in, const qtm_pslg *g, const char *name)
{
    double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
    for (size_t i = 0; i < in->n; i++) {
        xmin = fmin(xmin, in->pts[2 * i]);
        xmax = fmax(xmax, in->pts[2 * i]);
        ymin = fmin(ymin, in->pts[2 * i + 1]);
        ymax = fmax(ymax, in->pts[2 * i + 1]);
    }
    int bad = 0, counts[3] = {0, 0, 0};
    for (int k = 0; k < 4000; k++) {
        double p[2];
        if (k % 4 == 0) { /* at the height of a vertex: rays through vertices */
            size_t v = (size_t)(urand() * (double)in->n);
            p[0] = xmin - 0.1 * (xmax - xmin) + 1.2 * (xmax - xmin) * urand();
            p[1] = in->pts[2 * v + 1];
        } else if (k % 4 == 1) { /* on a segment (midpoint, rounded) or a vertex */
            size_t s = (size_t)(urand() * (double)in->nseg);
            const double *a = in->pts + 2 * in->seg[2 * s], *b = in->pts + 2 * in->seg[2 * s + 1];
            if (k % 8 == 1) {
                p[0] = a[0];
                p[1] = a[1];
            } else {
                p[0] = 0.5 * (a[0] + b[0]);
                p[1] = 0.5 * (a[1] + b[1]);
            }
        } else {
            p[0] = xmin - 0.1 * (xmax - xmin) + 1.2 * (xmax - xmin) * urand();
            p[1] = ymin - 0.1 * (ymax - ymin) + 1.2 * (ymax - ymin) * urand();
        }
        int want = parity(in, p), got = qtm_pslg_in_domain(g, p);
        counts[want]++;
        if (want != got && bad++ < 5)
            CHECK(0, "%s: point (%.17g, %.17g): in_domain %d, crossing number says %d", name,
                  p[0], p[1], got, want);
    }
    CHECK(bad == 0, "%s: %d located points disagree with the crossing number", name, bad);
    CHECK(counts[0] > 0 && counts[1] > 0 && counts[2] > 0, "%s: query mix %d %d %d", name,
          counts[0], counts[1], counts[2]);
}

/* Area of square_holes.poly / naca0012_box.poly computed independently: their rings
 * are listed one after the other; the largest |ring area| is the outer boundary. */
static double rings_area(const qtm_input *in)
{
    double outer = 0, holes = 0;
    size_t s = 0;
    while (s < in->nseg) {
        uint32_t start = in->seg[2 * s];
        long double a = 0;
        for (;;) {
            const double *p = in->pts + 2 * in->seg[2 * s], *q = in->pts + 2 * in->seg[2 * s + 1];
            a += (long double)p[0] * q[1] - (long double)q[0] * p[1];
            uint32_t end = in->seg[2 * s + 1];
            s++;
            if (end == start || s == in->nseg)
                break;
        }
        double r = fabs((double)(a / 2));
        if (r > outer) {
            holes += outer;
            outer = r;
        } else {
            holes += r;
        }
    }
    return outer - holes;
}

static void test_files(qtm_context *ctx, const char *data)
{
    char path[4400];
    const char *named[] = {"square_holes.poly", "naca0012_box.poly"};
    for (int i = 0; i < 2; i++) {
        snprintf(path, sizeof path, "%s/%s", data, named[i]);
        qtm_input *in = NULL;
        qtm_pslg *g = NULL;
        CHECK(qtm_io_read_poly(ctx, path, &in) == QTM_OK, "%s", qtm_context_message(ctx));
        if (!in)
            continue;
        CHECK(qtm_pslg_build(ctx, in, QTM_PSLG_DOMAIN, &g) == QTM_OK, "%s: %s", named[i],
              qtm_context_message(ctx));
        if (g) {
            double want = rings_area(in);
            CHECK(fabs(g->domain_area - want) <= 1e-12 * want, "%s: area %.17g, rings %.17g",
                  named[i], g->domain_area, want);
            CHECK(g->nfaces == 1 + 1 + in->nhole, "%s: %zu faces", named[i], g->nfaces);
            check_locate_oracle(in, g, named[i]);
            printf("%-22s area %.15g  min domain angle %.4g  faces %zu\n", named[i],
                   g->domain_area, g->min_angle_domain, g->nfaces);
        }
        qtm_pslg_free(g);
        free_input(in);
    }
    snprintf(path, sizeof path, "%s/poly", data);
    DIR *d = opendir(path);
    int n = 0;
    for (struct dirent *e; d && (e = readdir(d));) {
        size_t len = strlen(e->d_name);
        if (len < 5 || strcmp(e->d_name + len - 5, ".poly") != 0)
            continue;
        snprintf(path, sizeof path, "%s/poly/%s", data, e->d_name);
        double area, angle;
        CHECK(header_value(path, "area", &area) == 0, "%s: no '# area'", e->d_name);
        int has_angle = header_value(path, "min_angle", &angle) == 0;
        qtm_input *in = NULL;
        qtm_pslg *g = NULL;
        CHECK(qtm_io_read_poly(ctx, path, &in) == QTM_OK, "%s", qtm_context_message(ctx));
        if (!in)
            continue;
        CHECK(qtm_pslg_build(ctx, in, QTM_PSLG_DOMAIN, &g) == QTM_OK, "%s: %s", e->d_name,
              qtm_context_message(ctx));
        if (g) {
            CHECK(fabs(g->domain_area - area) <= 1e-12 * area, "%s: area %.17g, expected %.17g",
                  e->d_name, g->domain_area, area);
            if (has_angle)
                CHECK(fabs(g->min_angle_domain - angle) <= 1e-9, "%s: min angle %.17g, "
                      "expected %.17g", e->d_name, g->min_angle_domain, angle);
            /* the crossing number counts interface segments: no oracle there */
            if (strcmp(e->d_name, "degree6_interface.poly") != 0 &&
                strcmp(e->d_name, "two_regions.poly") != 0)
                check_locate_oracle(in, g, e->d_name);
            printf("%-22s area %.15g  min domain angle %.4g (all %.4g)  faces %zu\n",
                   e->d_name, g->domain_area, g->min_angle_domain, g->min_angle_all,
                   g->nfaces);
        }
        qtm_pslg_free(g);
        free_input(in);
        n++;
    }
    if (d)
        closedir(d);
    CHECK(n >= 8, "only %d generated inputs", n);
}

static void test_interface(qtm_context *ctx, const char *data)
{
    char path[4400];
    snprintf(path, sizeof path, "%s/poly/degree6_interface.poly", data);
    qtm_input *in = NULL;
    qtm_pslg *g = NULL;
    if (qtm_io_read_poly(ctx, path, &in) || qtm_pslg_build(ctx, in, QTM_PSLG_DOMAIN, &g)) {
        CHECK(0, "degree6_interface: %s", qtm_context_message(ctx));
        free_input(in);
        return;
    }
    CHECK(g->nfaces == 3, "two regions + outside: %zu faces", g->nfaces);
    double attr = -1, area = -1;
    double p1[2] = {0.25, 0.5}, p2[2] = {1.75, 0.9}, p3[2] = {0.99, 0.5};
    int32_t f1 = qtm_pslg_region(g, p1, &attr, &area);
    CHECK(f1 > 0 && attr == 1.0 && area == 0.01, "left region: face %d attr %g area %g",
          (int)f1, attr, area);
    int32_t f2 = qtm_pslg_region(g, p2, &attr, &area);
    CHECK(f2 > 0 && f2 != f1 && attr == 2.0 && area == 0.05, "right region: %d %g %g",
          (int)f2, attr, area);
    CHECK(qtm_pslg_region(g, p3, &attr, NULL) == f1, "next to the interface");
    double on_spoke[2] = {0.75, 0.375}, on_iface[2] = {1.0, 0.25}, tip[2] = {0.5, 0.25};
    double beyond[2] = {0.4, 0.2}, centre[2] = {1.0, 0.5}, out[2] = {2.5, 0.5};
    CHECK(qtm_pslg_in_domain(g, on_spoke) == 2, "on a dangling segment");
    CHECK(qtm_pslg_in_domain(g, on_iface) == 2, "on the interface");
    CHECK(qtm_pslg_in_domain(g, tip) == 2, "at a dangling end");
    CHECK(qtm_pslg_region(g, beyond, &attr, NULL) == f1 && attr == 1.0, "past the spoke tip");
    CHECK(qtm_pslg_in_domain(g, out) == 0, "outside");
    qtm_pslg_loc loc;
    qtm_pslg_locate(g, centre, &loc);
    CHECK(loc.face == -1 && loc.vertex == 6 && g->out_start[7] - g->out_start[6] == 6,
          "centre: vertex %lld of degree 6", (long long)loc.vertex);
    /* both sides of the interface are inside; the interface faces differ */
    for (uint32_t s = 0; s < g->nseg; s++) {
        int32_t l = qtm_pslg_he_face(g, 2 * s), r = qtm_pslg_he_face(g, 2 * s + 1);
        int dangling = s >= 8;
        int iface = s == 6 || s == 7;
        if (dangling)
            CHECK(l == r, "dangling segment %u has one face on both sides", s + 1);
        if (iface)
            CHECK(l != r && l > 0 && r > 0, "interface segment %u separates regions", s + 1);
    }
    printf("degree6_interface: regions and interface ok\n");
    qtm_pslg_free(g);
    free_input(in);
}

static qtm_input *make_input(qtm_context *ctx, size_t nr, const double (*rings)[4])
{
    /* nr axis-parallel squares given as x0 y0 x1 y1 */
    qtm_input *in = NULL;
    qtm_input_new(ctx, 2, &in);
    for (size_t r = 0; r < nr; r++) {
        const double *b = rings[r];
        double p[8] = {b[0], b[1], b[2], b[1], b[2], b[3], b[0], b[3]};
        uint32_t base = (uint32_t)qtm_input_num_points(in);
        uint32_t s[8];
        for (uint32_t k = 0; k < 4; k++) {
            s[2 * k] = base + k;
            s[2 * k + 1] = base + (k + 1) % 4;
        }
        qtm_input_add_points(ctx, in, 4, p);
        qtm_input_add_segments(ctx, in, 4, s, NULL);
    }
    return in;
}

static void test_nested(qtm_context *ctx)
{
    /* outer square, a hole, an island in the hole, a hole in the island; plus a second
     * disjoint polygon and an isolated point */
    const double rings[5][4] = {{0, 0, 10, 10}, {2, 2, 8, 8}, {3, 3, 7, 7}, {4, 4, 6, 6},
                                {20, 0, 21, 1}};
    qtm_input *in = make_input(ctx, 5, rings);
    double holes[4] = {2.5, 5, 5, 5}, iso[4] = {9, 9, 30, 30};
    qtm_input_add_holes(ctx, in, 2, holes);
    qtm_input_add_points(ctx, in, 2, iso);
    qtm_pslg *g = NULL;
    CHECK(qtm_pslg_build(ctx, in, QTM_PSLG_DOMAIN, &g) == QTM_OK, "nested: %s",
          qtm_context_message(ctx));
    if (g) {
        double want = 100 - 36 + 16 - 4 + 1;
        CHECK(fabs(g->domain_area - want) < 1e-12, "nested area %.17g", g->domain_area);
        double q[6][3] = {{1, 1, 1}, {2.5, 2.5, 0}, {3.5, 3.5, 1}, {5, 5, 0}, {20.5, 0.5, 1},
                          {15, 5, 0}};
        for (int k = 0; k < 6; k++)
            CHECK(qtm_pslg_in_domain(g, q[k]) == (int)q[k][2], "nested query %d", k);
        CHECK(g->n_isolated == 2 && g->n_isolated_outside == 1, "isolated %zu %zu",
              g->n_isolated, g->n_isolated_outside);
        CHECK(g->nfaces == 6, "nested faces %zu", g->nfaces);
    }
    qtm_pslg_free(g);
    g = NULL;
    /* the same translated far away (offset 1e12 is exact for these values) */
    for (size_t i = 0; i < in->n; i++) {
        in->pts[2 * i] += 1e12;
        in->pts[2 * i + 1] -= 1e12;
    }
    for (size_t i = 0; i < in->nhole; i++) {
        in->holes[2 * i] += 1e12;
        in->holes[2 * i + 1] -= 1e12;
    }
    CHECK(qtm_pslg_build(ctx, in, QTM_PSLG_DOMAIN, &g) == QTM_OK, "offset: %s",
          qtm_context_message(ctx));
    if (g)
        CHECK(fabs(g->domain_area - 77) < 1e-9, "offset area %.17g", g->domain_area);
    qtm_pslg_free(g);
    free_input(in);

    /* a region point inside a hole and one outside are errors */
    const double one[1][4] = {{0, 0, 1, 1}};
    in = make_input(ctx, 1, one);
    double r_out[2] = {2, 2};
    qtm_input_add_regions(ctx, in, 1, r_out, NULL, NULL);
    g = NULL;
    CHECK(qtm_pslg_build(ctx, in, QTM_PSLG_DOMAIN, &g) == QTM_ERR_INPUT &&
              strstr(qtm_context_message(ctx), "outside"),
          "region outside: %s", qtm_context_message(ctx));
    free_input(in);
    /* without QTM_PSLG_DOMAIN, open segments are fine and everything is inside */
    in = NULL;
    qtm_input_new(ctx, 2, &in);
    double pts[6] = {0, 0, 1, 0, 1, 1};
    uint32_t s[4] = {0, 1, 1, 2};
    qtm_input_add_points(ctx, in, 3, pts);
    qtm_input_add_segments(ctx, in, 2, s, NULL);
    CHECK(qtm_pslg_build(ctx, in, 0, &g) == QTM_OK && g, "open segments: %s",
          qtm_context_message(ctx));
    if (g) {
        double p[2] = {5, 5};
        CHECK(qtm_pslg_in_domain(g, p) == 1 && g->domain_area == 0, "segments only");
        CHECK(fabs(g->min_angle_all - 90) < 1e-12, "right angle %.17g", g->min_angle_all);
    }
    qtm_pslg_free(g);
    free_input(in);
    printf("nested islands, offsets, region errors, open segments: ok\n");
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s DATA_DIR\n", argv[0]);
        return 2;
    }
    qtm_context *ctx = qtm_context_new();
    test_files(ctx, argv[1]);
    test_interface(ctx, argv[1]);
    test_nested(ctx);
    qtm_context_free(ctx);
    if (failures) {
        fprintf(stderr, "%d failures\n", failures);
        return 1;
    }
    return 0;
}

/* The Fig. 9 acute-corner triangulation, on isosceles triangles with apex angle
 * beta from 1 to 89 degrees and bases subdivided as the quadtree leaves them (equal
 * edges, the first two and last two in [l/2, 3l/2]).
 *
 * Asserted for every case: a valid triangulation of the triangle (counterclockwise,
 * areas sum to the triangle's, every interior edge shared by two triangles with
 * opposite orientations, boundary edges on the boundary, the base subdivision kept).
 *
 * Quality, asserted for every case: Theorem 8's bound, every angle >= min(18.4,
 * beta) and aspect ratio <= max(5, 1/sin beta) (1e-9 slack for rounding).
 *
 * Also whole meshes of a wedge whose leg is an interface (2, 5, 10, 11.5, 20 degrees:
 * with the 90 - beta wedge on the other side, one fan, qtm_acute_fan) and of an
 * interface leg shared by two acute wedges, checked by tpc_check_pslg_mesh. */
#include "core.h"
#include "geom/predicates.h"
#include "geom/tri_quality.h"
#include "pslg/acute_corner.h"
#include "io/poly_reader.h"
#include "pslg_checks.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "test_check.h"


static uint64_t rng = 2024;
static double urand(void) { return test_urand_state(&rng); }

typedef struct edge {
    uint32_t a, b; /* a < b */
    int dir;       /* +1 if used a->b, -1 if b->a */
} edge;

static int cmp_edge(const void *x, const void *y)
{
    const edge *p = x, *q = y;
    if (p->a != q->a)
        return p->a < q->a ? -1 : 1;
    return p->b < q->b ? -1 : (p->b > q->b);
}

/* distance from p to the segment ab */
static double seg_dist(const double *p, const double *a, const double *b)
{
    double ux = b[0] - a[0], uy = b[1] - a[1], t = ((p[0] - a[0]) * ux + (p[1] - a[1]) * uy) /
                                                   (ux * ux + uy * uy);
    t = t < 0 ? 0 : (t > 1 ? 1 : t);
    return hypot(p[0] - a[0] - t * ux, p[1] - a[1] - t * uy);
}

static double worst_angle_margin = 1e300, worst_aspect_margin = 1e300;
static double worst_angle_beta, worst_aspect_beta;

/* One case: apex angle beta (degrees), base edges len[0..m-2]. */
static void run_case(qtm_context *ctx, double beta, size_t m, const double *len, int flip)
{
    double b = 0;
    for (size_t i = 0; i + 1 < m; i++)
        b += len[i];
    double half = 0.5 * beta * 3.14159265358979323846 / 180.0;
    double H = 0.5 * b / tan(half);
    double apex[2] = {0, H};
    double *base = malloc(2 * m * sizeof *base);
    double x = -0.5 * b;
    for (size_t i = 0; i < m; i++) {
        size_t k = flip ? m - 1 - i : i;
        base[2 * k] = x;
        base[2 * k + 1] = 0;
        if (i + 1 < m)
            x += len[i];
    }
    base[2 * (flip ? 0 : m - 1)] = 0.5 * b; /* exact end */
    qtm_acute_out out;
    memset(&out, 0, sizeof out);
    qtm_status st = qtm_acute_corner(ctx, apex, m, base, 1.0, &out);
    CHECK(st == QTM_OK, "beta %g m %zu: %s", beta, m, qtm_context_message(ctx));
    if (st) {
        free(base);
        return;
    }
    const double *P = out.xy;
    double area = 0, min_angle = 180, max_aspect = 0;
    edge *E = malloc(3 * out.ntri * sizeof *E);
    for (size_t t = 0; t < out.ntri; t++) {
        const uint32_t *v = out.tri + 3 * t;
        const double *a = P + 2 * v[0], *c = P + 2 * v[1], *d = P + 2 * v[2];
        CHECK(qtm_pred_orient2d(a, c, d) > 0, "beta %g m %zu: triangle %zu not ccw", beta, m, t);
        area += 0.5 * qtm_tri_area2(a, c, d);
        double ang[3];
        qtm_tri_angles(a, c, d, ang);
        for (int k = 0; k < 3; k++)
            min_angle = fmin(min_angle, ang[k]);
        max_aspect = fmax(max_aspect, qtm_tri_aspect(a, c, d));
        for (int k = 0; k < 3; k++) {
            uint32_t p = v[k], q = v[(k + 1) % 3];
            edge *e = &E[3 * t + (size_t)k];
            e->a = p < q ? p : q;
            e->b = p < q ? q : p;
            e->dir = p < q ? 1 : -1;
        }
    }
    double want_area = 0.5 * b * H;
    CHECK(fabs(area - want_area) <= 1e-9 * want_area, "beta %g m %zu: area %.17g, want %.17g",
          beta, m, area, want_area);
    qsort(E, 3 * out.ntri, sizeof *E, cmp_edge);
    const double *B0 = P + 2, *B1 = P + 2 * m;
    double tol = 1e-9 * (b + H);
    int base_edges = 0;
    for (size_t i = 0; i < 3 * out.ntri;) {
        size_t j = i;
        while (j < 3 * out.ntri && E[j].a == E[i].a && E[j].b == E[i].b)
            j++;
        size_t cnt = j - i;
        CHECK(cnt <= 2 && (cnt == 1 || E[i].dir != E[i + 1].dir),
              "beta %g m %zu: edge %u-%u used %zu times", beta, m, E[i].a, E[i].b, cnt);
        if (cnt == 1) {
            const double *p = P + 2 * E[i].a, *q = P + 2 * E[i].b;
            int on = 0;
            const double *sides[3][2] = {{B0, B1}, {B1, apex}, {apex, B0}};
            for (int s = 0; s < 3; s++)
                on |= seg_dist(p, sides[s][0], sides[s][1]) <= tol &&
                      seg_dist(q, sides[s][0], sides[s][1]) <= tol;
            CHECK(on, "beta %g m %zu: boundary edge %u-%u is inside", beta, m, E[i].a, E[i].b);
            if (E[i].a >= 1 && E[i].b <= m && E[i].b == E[i].a + 1)
                base_edges++;
        }
        i = j;
    }
    CHECK(base_edges == (int)m - 1, "beta %g m %zu: %d base edges kept", beta, m, base_edges);
    double sb = sin(beta * 3.14159265358979323846 / 180.0);
    double want_angle = fmin(18.4, beta), want_aspect = fmax(5.0, 1.0 / sb);
    CHECK(min_angle >= want_angle - 1e-9, "beta %g m %zu: min angle %.6f < %.6f", beta, m,
          min_angle, want_angle);
    CHECK(max_aspect <= want_aspect * (1 + 1e-9), "beta %g m %zu: aspect %.6f > %.6f", beta, m,
          max_aspect, want_aspect);
    if (min_angle - want_angle < worst_angle_margin) {
        worst_angle_margin = min_angle - want_angle;
        worst_angle_beta = beta;
    }
    if (want_aspect - max_aspect < worst_aspect_margin) {
        worst_aspect_margin = want_aspect - max_aspect;
        worst_aspect_beta = beta;
    }
    free(E);
    free(base);
    qtm_acute_out_free(&out);
}

/* Acute wedges of the test inputs, and leg lengths. */
static void test_wedges(qtm_context *ctx, const char *data)
{
    const struct {
        const char *file;
        double max_deg;
        size_t count;
        double angle;
    } cases[] = {{"star15.poly", 90, 8, 15}, {"sharp5.poly", 10, 1, 5},
                 {"degree6_interface.poly", 60, 2, 53.130102354155979},
                 {"square_holes4.poly", 90, 0, 0}, {"koch4.poly", 59.9, 0, 0}};
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        char path[4400];
        snprintf(path, sizeof path, "%s/poly/%s", data, cases[c].file);
        qtm_input *in = NULL;
        qtm_pslg *g = NULL;
        if (qtm_io_read_poly(ctx, path, &in) || qtm_pslg_build(ctx, in, QTM_PSLG_DOMAIN, &g)) {
            CHECK(0, "%s: %s", cases[c].file, qtm_context_message(ctx));
        } else {
            qtm_pslg_wedge *w = NULL;
            size_t n = 0;
            CHECK(qtm_pslg_acute_wedges(ctx, g, cases[c].max_deg, &w, &n) == QTM_OK, "wedges");
            CHECK(n == cases[c].count, "%s: %zu wedges below %g, want %zu", cases[c].file, n,
                  cases[c].max_deg, cases[c].count);
            for (size_t i = 0; i < n; i++) {
                CHECK(fabs(w[i].angle - cases[c].angle) < 1e-9, "%s: wedge angle %.17g",
                      cases[c].file, w[i].angle);
                /* the wedge opens into the domain: a point just inside it is inside */
                const double *o = g->pts + 2 * w[i].v;
                const double *a = g->pts + 2 * g->seg[w[i].h1 ^ 1];
                const double *b = g->pts + 2 * g->seg[w[i].h2 ^ 1];
                double la = hypot(a[0] - o[0], a[1] - o[1]), lb = hypot(b[0] - o[0], b[1] - o[1]);
                double q[2] = {o[0] + 1e-3 * ((a[0] - o[0]) / la + (b[0] - o[0]) / lb),
                               o[1] + 1e-3 * ((a[1] - o[1]) / la + (b[1] - o[1]) / lb)};
                CHECK(qtm_pslg_in_domain(g, q) == 1, "%s: wedge %zu does not open inside",
                      cases[c].file, i);
            }
            free(w);
        }
        qtm_pslg_free(g);
        qtm__input_free_pslg(in);
        qtm_input_free(in);
    }
    /* leg lengths: a 5-degree wedge at the centre of the unit box reaches its side */
    double v[2] = {0.5, 0.5}, lo[2] = {0, 0}, hi[2] = {1, 1};
    double a = 2.5 * 3.14159265358979323846 / 180.0;
    double d1[2] = {cos(a), sin(a)}, d2[2] = {cos(a), -sin(a)};
    double t = qtm_acute_leg_length(v, d1, d2, lo, hi, INFINITY);
    CHECK(fabs(t - 0.5 / cos(a)) < 1e-9 && t < 0.5 / cos(a), "leg length %.17g", t);
    CHECK(qtm_acute_leg_length(v, d1, d2, lo, hi, 0.25) == 0.25, "leg length cap");
    double corner[2] = {1, 0.5};
    CHECK(qtm_acute_leg_length(corner, d1, d2, lo, hi, INFINITY) == 0, "apex on the side");
    printf("acute wedges and leg lengths: ok\n");
}

/* A wedge of beta degrees at the origin whose upper leg is an interface: the unit
 * square split by the segment from (0,0) to (1, tan beta); both sides in the domain.
 * Meshed with the Fig. 9 corner and a second run that takes the corner's leg points
 * (docs/theorem6-8.md section 6a); the whole mesh is checked (tpc_check_pslg_mesh:
 * valid, conforming, input vertices, segments and markers, area, regions, bound). */
static void interface_case(double beta)
{
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    double t = tan(beta * 3.14159265358979323846 / 180);
    const double pts[] = {0, 0, 1, 0, 1, 1, 0, 1, 1, t};
    const uint32_t seg[] = {0, 1, 1, 4, 4, 2, 2, 3, 3, 0, 0, 4};
    const int32_t mk[] = {2, 3, 3, 4, 5, 7};
    const double reg[] = {0.9, 0.5 * t, 0.1, 0.5, 0.5, 0.5};
    const double ra[] = {1, 2}, rm[] = {0, 0};
    char name[64];
    snprintf(name, sizeof name, "interface wedge %g deg", beta);
    CHECK(qtm_input_new(ctx, 2, &in) == QTM_OK && qtm_input_add_points(ctx, in, 5, pts) == QTM_OK &&
              qtm_input_add_segments(ctx, in, 6, seg, mk) == QTM_OK &&
              qtm_input_add_regions(ctx, in, 2, reg, ra, rm) == QTM_OK,
          "%s: input", name);
    qtm_mesh *m = NULL;
    qtm_status st = qtm_generate(ctx, in, NULL, &m);
    CHECK(st == QTM_OK, "%s: %d %s", name, (int)st, qtm_context_message(ctx));
    if (st == QTM_OK) {
        tpc_stats S;
        CHECK(tpc_check_pslg_mesh(name, ctx, in, m, 0, 0, &S) == 0, "%s: mesh checks", name);
        printf("%s: %zu vertices, %zu triangles, min angle %.4f (beta %.4f), max aspect %.4f (bound %.4f)\n", name,
               S.nv, S.nt, S.min_angle, S.beta, S.max_aspect, fmax(5, 1 / sin(S.beta * 3.14159265358979323846 / 180)));
    }
    qtm_mesh_free(m);
    qtm_input_free(in);
    qtm_context_free(ctx);
}

/* An interface leg shared by two acute wedges (both sides acute: a thin triangle
 * split along its axis): both wedges are cut as one fan with one point per radius on
 * the shared leg (qtm_acute_fan, docs/theorem6-8.md section 6c); the mesh must pass
 * every check (it was refused before the fan). */
static void shared_interface_case(void)
{
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    double t = tan(5 * 3.14159265358979323846 / 180);
    const double pts[] = {0, 0, 1, -t, 1, 0, 1, t};
    const uint32_t seg[] = {0, 1, 1, 2, 2, 3, 3, 0, 0, 2};
    CHECK(qtm_input_new(ctx, 2, &in) == QTM_OK && qtm_input_add_points(ctx, in, 4, pts) == QTM_OK &&
              qtm_input_add_segments(ctx, in, 5, seg, NULL) == QTM_OK,
          "shared interface: input");
    qtm_mesh *m = NULL;
    qtm_status st = qtm_generate(ctx, in, NULL, &m);
    CHECK(st == QTM_OK && m, "shared interface leg: %d %s", (int)st, qtm_context_message(ctx));
    if (st == QTM_OK) {
        tpc_stats S;
        CHECK(tpc_check_pslg_mesh("shared interface leg", ctx, in, m, 0, 0, &S) == 0, "shared interface: checks");
        printf("shared interface leg (two 5-degree wedges): %zu vertices, %zu triangles, min angle %.4f, max aspect "
               "%.4f\n",
               S.nv, S.nt, S.min_angle, S.max_aspect);
    }
    qtm_mesh_free(m);
    qtm_input_free(in);
    qtm_context_free(ctx);
}

int main(int argc, char **argv)
{
    interface_case(5);
    interface_case(2);
    interface_case(10);
    interface_case(20);
    interface_case(11.5); /* the ladder missed here; now one fan with the 78.5-degree side */
    shared_interface_case();
    qtm_context *ctx = qtm_context_new();
    if (argc > 1)
        test_wedges(ctx, argv[1]);
    static const double betas[] = {1, 2, 5, 10, 15, 18.4, 20, 25, 30, 40, 45, 50, 60, 70, 80, 89};
    static const double ends[] = {0.5, 1.0, 1.5};
    double len[200];
    long ncases = 0;
    /* exhaustive over end lengths for small and medium bases */
    for (size_t bi = 0; bi < sizeof betas / sizeof betas[0]; bi++)
        for (size_t m = 2; m <= 14; m++)
            for (int c = 0; c < 81; c++) {
                int cc = c;
                for (size_t i = 0; i + 1 < m; i++)
                    len[i] = 1.0;
                size_t ne = m - 1;
                double e[4];
                for (int k = 0; k < 4; k++) {
                    e[k] = ends[cc % 3];
                    cc /= 3;
                }
                if (ne >= 1)
                    len[0] = e[0];
                if (ne >= 2)
                    len[1] = e[1];
                if (ne >= 3)
                    len[ne - 1] = e[2];
                if (ne >= 4)
                    len[ne - 2] = e[3];
                if (ne < 4 && c >= 3 * 3)
                    continue; /* fewer distinct cases */
                run_case(ctx, betas[bi], m, len, c & 1);
                ncases++;
            }
    /* random: beta in (1, 89), long bases */
    for (int it = 0; it < 600; it++) {
        double beta = 1 + 88 * urand();
        size_t m = 2 + (size_t)(urand() * 150);
        for (size_t i = 0; i + 1 < m; i++)
            len[i] = 1.0;
        size_t ne = m - 1;
        for (size_t k = 0; k < 4 && k < ne; k++) {
            size_t idx = k < 2 ? k : ne - 1 - (k - 2);
            len[idx] = 0.5 + urand();
        }
        run_case(ctx, beta, m, len, it & 1);
        ncases++;
    }
    printf("%ld cases; smallest margins to the Theorem 8 bound: angle %.4f deg (beta %g), "
           "aspect %.4f (beta %g)\n", ncases, worst_angle_margin, worst_angle_beta,
           worst_aspect_margin, worst_aspect_beta);
    qtm_context_free(ctx);
    if (failures) {
        fprintf(stderr, "%d failures\n", failures);
        return 1;
    }
    return 0;
}

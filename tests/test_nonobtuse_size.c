/* Size of the default nonobtuse mesh (issue 9 item 3, docs/nonobtuse.md): uniform
 * random points (fixed seeds, 1e3 and 1e4) get at most 25 triangles per point with
 * `--guarantee nonobtuse` and otherwise default options, and every triangle, of that
 * mesh and of the raw construction, is checked EXACTLY: counterclockwise, no angle above
 * 90 degrees (the sign of each corner's dot product) and aspect ratio <= 2
 * (longest^2 <= 2 |cross|), from error-free differences and products summed as an
 * expansion; plus the checker (valid, conforming) and every input point a vertex,
 * bit-exact. The lean construction the reduction starts from is checked the same way,
 * unreduced. Clustered points, graded pairs and a grid are reported (and checked) with
 * a loose size bound. argv[1] (test data dir) is unused. */
#include "qtmesh.h"
#include "check/mesh_check.h"
#include "core.h"
#include "mesh_pipeline.h"
#include "point_sets.h"
#include "test_check.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* ---- exact signs of small polynomials in the coordinates (Shewchuk's expansions) ---- */
typedef struct expn {
    double t[64];
    int n;
} expn;

static void two_sum(double a, double b, double *s, double *e)
{
    *s = a + b;
    double bv = *s - a;
    *e = (a - (*s - bv)) + (b - bv);
}

/* adds x to the nonoverlapping expansion (Grow-Expansion, zeros dropped) */
static void grow(expn *E, double x)
{
    int m = 0;
    for (int i = 0; i < E->n; i++) {
        double s, e;
        two_sum(x, E->t[i], &s, &e);
        if (e != 0)
            E->t[m++] = e;
        x = s;
    }
    if (x != 0)
        E->t[m++] = x;
    E->n = m;
}

static int sign_of(const expn *E)
{
    return E->n == 0 ? 0 : E->t[E->n - 1] > 0 ? 1 : -1;
}

/* a - b as hi + lo exactly */
typedef struct dd {
    double hi, lo;
} dd;
static dd diff(double a, double b)
{
    dd d;
    two_sum(a, -b, &d.hi, &d.lo);
    return d;
}

/* adds s * x * y exactly (s = +-1 or +-2: exact scalings) */
static void add_prod(expn *E, double s, dd x, dd y)
{
    const double xs[2] = {x.hi, x.lo}, ys[2] = {y.hi, y.lo};
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) {
            double p = s * xs[i] * ys[j], e = fma(s * xs[i], ys[j], -p);
            grow(E, p);
            grow(E, e);
        }
}

/* 1 when triangle (a, b, c) is exactly counterclockwise, nonobtuse, aspect <= 2 */
static int exact_good(const double *a, const double *b, const double *c)
{
    const double *v[3] = {a, b, c};
    dd ex[3], ey[3]; /* edge e = v[e+1] - v[e] */
    for (int e = 0; e < 3; e++) {
        ex[e] = diff(v[(e + 1) % 3][0], v[e][0]);
        ey[e] = diff(v[(e + 1) % 3][1], v[e][1]);
    }
    expn cr = {.n = 0}; /* cross = e0 x (c - a) = e0 x (-e2) */
    add_prod(&cr, -1, ex[0], ey[2]);
    add_prod(&cr, 1, ey[0], ex[2]);
    if (sign_of(&cr) <= 0)
        return 0;
    for (int k = 0; k < 3; k++) {
        /* corner v[k]: between edge k (outgoing) and -edge k-1 (incoming): dot >= 0 */
        int p = (k + 2) % 3;
        expn d = {.n = 0};
        add_prod(&d, -1, ex[k], ex[p]);
        add_prod(&d, -1, ey[k], ey[p]);
        if (sign_of(&d) < 0)
            return 0;
        /* 2 cross - |edge k|^2 >= 0 (the longest edge decides aspect <= 2) */
        expn q = cr;
        for (int i = 0; i < q.n; i++)
            q.t[i] *= 2;
        add_prod(&q, -1, ex[k], ex[k]);
        add_prod(&q, -1, ey[k], ey[k]);
        if (sign_of(&q) < 0)
            return 0;
    }
    return 1;
}

static double cpu_now(void) { return (double)clock() / CLOCKS_PER_SEC; }

/* Meshes, checks every triangle exactly and the input points; returns triangles per
 * point (0 on failure). */
static double run(const char *name, size_t n, const double *pts, int coarsen)
{
    qtm_options opt;
    qtm_options_init(&opt);
    opt.guarantee = QTM_GUARANTEE_NONOBTUSE;
    opt.coarsen = coarsen;
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_mesh *m = NULL;
    double t0 = cpu_now();
    CHECK(qtm_input_new(ctx, 2, &in) == QTM_OK && qtm_input_add_points(ctx, in, n, pts) == QTM_OK, "%s", name);
    qtm_status st = qtm_generate(ctx, in, &opt, &m);
    double t1 = cpu_now();
    CHECK(st == QTM_OK, "%s: %s", name, qtm_context_message(ctx));
    double tp = 0;
    if (st == QTM_OK) {
        qtm_check_report rep;
        CHECK(qtm_check_mesh_points(ctx, m, pts, n, &rep) == QTM_OK && rep.valid, "%s: invalid mesh", name);
        const double *V = qtm_mesh_vertices(m);
        const uint32_t *T = qtm_mesh_elements(m), *map = qtm_mesh_input_map(m);
        size_t nt = qtm_mesh_num_elements(m), bad = 0;
        for (size_t t = 0; t < nt; t++)
            bad += !exact_good(V + 2 * T[3 * t], V + 2 * T[3 * t + 1], V + 2 * T[3 * t + 2]);
        CHECK(bad == 0, "%s: %zu triangles fail the exact test", name, bad);
        size_t moved = 0;
        for (size_t i = 0; i < n; i++) {
            uint32_t k = map ? map[i] : (uint32_t)i;
            moved += memcmp(V + 2 * k, pts + 2 * i, 2 * sizeof(double)) != 0;
        }
        CHECK(moved == 0, "%s: %zu input points not bit-exact vertices", name, moved);
        tp = (double)nt / (double)n;
        printf("%-30s %s n=%-6zu triangles=%-8zu tri/pt=%6.2f aspect=%.6f max angle=%.4f cpu %.2fs\n", name,
               coarsen ? "reduced" : "raw    ", n, nt, tp, rep.quality.max_aspect, rep.quality.max_angle_deg,
               t1 - t0);
    }
    qtm_mesh_free(m);
    qtm_input_free(in);
    qtm_context_free(ctx);
    return tp;
}

/* The lean construction that the reduction starts from (docs/nonobtuse.md secs. 3-4;
 * --raw gives the older one), unreduced, straight from the mesher: every triangle
 * exactly. Returns triangles per point. */
static double lean(const char *name, size_t n, const double *pts)
{
    qtm_options opt;
    qtm_options_init(&opt);
    opt.guarantee = QTM_GUARANTEE_NONOBTUSE;
    opt.coarsen = 1;
    qtm_context *ctx = qtm_context_new();
    qtm_mesh *m = NULL;
    double tp = 0;
    CHECK(qtm_construct_points(ctx, &qtm_theorem2, n, pts, &opt, &m) == QTM_OK, "%s lean: %s", name, qtm_context_message(ctx));
    if (m) {
        qtm_check_report rep;
        CHECK(qtm_check_mesh_points(ctx, m, pts, n, &rep) == QTM_OK && rep.valid, "%s lean: invalid mesh", name);
        size_t bad = 0;
        for (size_t t = 0; t < m->ne; t++)
            bad += !exact_good(m->coords + 2 * m->elems[3 * t], m->coords + 2 * m->elems[3 * t + 1],
                               m->coords + 2 * m->elems[3 * t + 2]);
        CHECK(bad == 0, "%s lean: %zu triangles fail the exact test", name, bad);
        tp = (double)m->ne / (double)n;
        printf("%-30s lean    n=%-6zu triangles=%-8zu tri/pt=%6.2f\n", name, n, m->ne, tp);
    }
    qtm_mesh_free(m);
    qtm_context_free(ctx);
    return tp;
}

int main(void)
{
    /* the exact test itself: a right isosceles triangle passes (aspect exactly 2), a
     * hair more obtuse or flatter fails */
    {
        const double a[2] = {0, 0}, b[2] = {1, 0}, c[2] = {0.5, 0.5}, d[2] = {0.5, 0.5 - 0x1p-52};
        const double e[2] = {0, 1}, f[2] = {-1e-17, 1};
        CHECK(exact_good(a, b, c) && exact_good(a, b, e), "exact test: right isosceles triangles pass");
        CHECK(!exact_good(a, b, d) && !exact_good(a, c, b), "exact test: a hair obtuse, or clockwise, fails");
        CHECK(!exact_good(b, f, a), "exact test: an angle a hair above 90 fails");
    }
    for (int k = 0; k < 2; k++) {
        size_t n = k ? 10000 : 1000;
        double *p = tps_make_uniform(n, k ? 2 : 1);
        char name[64];
        snprintf(name, sizeof name, "uniform %zu", n);
        double tp = run(name, n, p, 1);
        CHECK(tp > 0 && tp <= 25.0, "%s: %.2f triangles per point > 25", name, tp);
        if (!k) {
            double raw = run(name, n, p, 0), ln = lean(name, n, p);
            CHECK(raw > 0 && ln > 0 && ln < raw, "%s: lean %.2f, raw %.2f", name, ln, raw);
        }
        free(p);
    }
    {
        double *p = tps_make_clusters(2000, 8, 9);
        double raw = run("clusters 2000", 2000, p, 0), red = run("clusters 2000", 2000, p, 1);
        CHECK(lean("clusters 2000", 2000, p) > 0, "clusters lean");
        CHECK(red > 0 && red < raw, "clusters: %.2f reduced vs %.2f raw", red, raw);
        free(p);
    }
    {
        double *p = tps_make_graded_pairs(1000, 1e-3);
        double raw = run("graded pairs 1000, 1e-3", 1000, p, 0), red = run("graded pairs 1000, 1e-3", 1000, p, 1);
        CHECK(lean("graded pairs 1000, 1e-3", 1000, p) > 0, "graded pairs lean");
        CHECK(red > 0 && red < raw, "graded pairs: %.2f reduced vs %.2f raw", red, raw);
        free(p);
    }
    {
        size_t n;
        double *p = tps_make_grid(30, &n);
        double raw = run("grid 30x30", n, p, 0), red = run("grid 30x30", n, p, 1);
        CHECK(lean("grid 30x30", n, p) > 0, "grid lean");
        CHECK(red > 0 && red < raw, "grid: %.2f reduced vs %.2f raw", red, raw);
        free(p);
    }
    return failures != 0;
}

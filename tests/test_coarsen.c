/* Coarsening (src/improve/coarsen.c): with opt.coarsen = 1 every mesh is still valid,
 * conforming, covers the root box exactly, keeps the input points bit-exact as its
 * first vertices, has no unused vertex and meets the mode's bound; and it is much
 * smaller. The reduction floors asserted here are conservative (docs/coarsening.md has
 * the measured figures, which this test prints). argv[1] (tests/data) is unused. */
#include "check/mesh_check.h"
#include "geom/tri_quality.h"
#include "improve/coarsen.h"
#include "mesh_asserts.h"
#include "point_sets.h"
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Meshes pts with and without coarsening (both checked) and asserts the reduction. */
static void pair(const char *name, size_t n, const double *pts, qtm_guarantee g, double bound, double floor_factor)
{
    char label[64];
    qtm_options opt;
    qtm_options_init(&opt);
    opt.coarsen = 0; /* the raw construction in the root box, unless set below */
    opt.domain = QTM_DOMAIN_ROOT;
    opt.guarantee = g;
    snprintf(label, sizeof label, "%s", name);
    tma_result a = tma_mesh_and_check(label, n, pts, &opt, bound);
    opt.coarsen = 1;
    snprintf(label, sizeof label, "%s coarsened", name);
    double t0 = now();
    tma_result b = tma_mesh_and_check(label, n, pts, &opt, bound);
    double t1 = now();
    TMA_CHECK(b.ok && b.n_input == a.n_input, "%s", name);
    double f = b.nt ? (double)a.nt / (double)b.nt : 0.0;
    printf("  %-26s reduction x%.2f (floor %.2f), generate+coarsen+check %.2fs\n", name, f, floor_factor, t1 - t0);
    TMA_CHECK(f >= floor_factor, "%s: reduction x%.3f < %.2f", name, f, floor_factor);
}

static qtm_mesh *gen(size_t n, const double *pts, const qtm_options *opt)
{
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_mesh *m = NULL;
    if (ctx && qtm_input_new(ctx, 2, &in) == QTM_OK && qtm_input_add_points(ctx, in, n, pts) == QTM_OK)
        TMA_CHECK(qtm_generate(ctx, in, opt, &m) == QTM_OK, "generate: %s", qtm_context_message(ctx));
    qtm_input_free(in);
    qtm_context_free(ctx);
    return m;
}

/* Same input, same options: the same bytes. */
static void determinism(void)
{
    size_t n = 3000;
    double *p = tps_make_clusters(n, 5, 7);
    qtm_options opt;
    qtm_options_init(&opt);
    opt.coarsen = 0; /* the raw construction in the root box, unless set below */
    opt.domain = QTM_DOMAIN_ROOT;
    opt.coarsen = 1;
    qtm_mesh *a = gen(n, p, &opt), *b = gen(n, p, &opt);
    TMA_CHECK(a && b, "determinism: generate");
    if (a && b) {
        TMA_CHECK(a->nv == b->nv && a->ne == b->ne, "determinism: sizes");
        if (a->nv == b->nv && a->ne == b->ne) {
            TMA_CHECK(memcmp(a->coords, b->coords, 2 * a->nv * sizeof(double)) == 0, "determinism: coordinates");
            TMA_CHECK(memcmp(a->elems, b->elems, 3 * a->ne * sizeof(uint32_t)) == 0, "determinism: elements");
        }
    }
    qtm_mesh_free(a);
    qtm_mesh_free(b);
    free(p);
}

/* max_size: no edge of the coarsened mesh is longer than it. */
static void max_size(void)
{
    size_t n = 800;
    double *p = tps_make_uniform(n, 11);
    qtm_options opt;
    qtm_options_init(&opt);
    opt.coarsen = 0; /* the raw construction in the root box, unless set below */
    opt.domain = QTM_DOMAIN_ROOT;
    opt.max_size = 0.05;
    opt.coarsen = 1;
    tma_mesh_and_check("uniform max_size 0.05", n, p, &opt, 4.0);
    qtm_mesh *m = gen(n, p, &opt);
    TMA_CHECK(m != NULL, "max_size");
    if (m) {
        double worst = 0.0;
        for (size_t t = 0; t < m->ne; t++)
            for (unsigned e = 0; e < 3; e++) {
                const double *x = &m->coords[2 * m->elems[3 * t + e]];
                const double *y = &m->coords[2 * m->elems[3 * t + (e + 1) % 3]];
                worst = fmax(worst, hypot(y[0] - x[0], y[1] - x[1]));
            }
        printf("  max_size 0.05: longest edge %.6g, %zu triangles\n", worst, m->ne);
        TMA_CHECK(worst <= 0.05, "max_size: edge %.17g > 0.05", worst);
    }
    qtm_mesh_free(m);
    free(p);
}

/* Duplicates: the input map still points at the (unchanged) first vertices. */
static void duplicates(void)
{
    size_t n = 1000;
    double *p = tps_make_uniform(n, 5);
    for (size_t i = 0; i < 100; i++) {
        p[2 * (900 + i)] = p[2 * i];
        p[2 * (900 + i) + 1] = p[2 * i + 1];
    }
    qtm_options opt;
    qtm_options_init(&opt);
    opt.coarsen = 0; /* the raw construction in the root box, unless set below */
    opt.domain = QTM_DOMAIN_ROOT;
    opt.coarsen = 1;
    tma_mesh_and_check("uniform with 100 duplicates", n, p, &opt, 4.0);
    free(p);
}

/* The pass on its own: stats add up, a second pass keeps everything valid, and a
 * tighter bound than the mesh has (nothing may change) is honoured. */
static void direct(void)
{
    size_t n = 2000;
    double *p = tps_make_uniform(n, 3);
    qtm_options opt;
    qtm_options_init(&opt);
    opt.coarsen = 0; /* the raw construction in the root box, unless set below */
    opt.domain = QTM_DOMAIN_ROOT;
    qtm_mesh *m = gen(n, p, &opt);
    TMA_CHECK(m != NULL, "direct");
    if (!m) {
        free(p);
        return;
    }
    qtm_context *ctx = qtm_context_new();
    qtm_coarsen_params cp;
    TMA_CHECK(qtm_coarsen_params_for(&opt, &cp) == 0 && cp.max_aspect <= 4.0 && cp.max_aspect > 3.9999, "params");
    qtm_coarsen_params tight = cp;
    tight.max_aspect = 1.0; /* no triangle can meet it: nothing is removed */
    qtm_coarsen_stats s;
    size_t nv0 = m->nv, ne0 = m->ne;
    TMA_CHECK(qtm_coarsen(ctx, m, &tight, &s) == QTM_OK && s.removed == 0 && m->nv == nv0 && m->ne == ne0,
              "tight bound changed the mesh (%zu removed)", s.removed);
    TMA_CHECK(qtm_coarsen(ctx, m, &cp, &s) == QTM_OK, "coarsen: %s", qtm_context_message(ctx));
    TMA_CHECK(s.nv_before == nv0 && s.ne_before == ne0 && s.nv_after == m->nv && s.ne_after == m->ne, "stats");
    TMA_CHECK(s.nv_before - s.nv_after == s.removed, "removed %zu vs %zu", s.removed, s.nv_before - s.nv_after);
    printf("  direct: %zu -> %zu triangles, %zu removed, %zu flips, %zu moves, %zu attempts, %d rounds\n",
           s.ne_before, s.ne_after, s.removed, s.flips, s.moved, s.attempts, s.rounds);
    TMA_CHECK(qtm_coarsen(ctx, m, &cp, &s) == QTM_OK, "second coarsen");
    qtm_check_report rep;
    TMA_CHECK(qtm_check_mesh_points(ctx, m, p, n, &rep) == QTM_OK && rep.valid && rep.meets_aspect4 &&
                  rep.num_unused_vertices == 0,
              "second pass: invalid mesh");
    printf("  second pass: %zu more removed\n", s.removed);
    qtm_coarsen_params bad = cp;
    bad.max_rounds = 0;
    TMA_CHECK(qtm_coarsen(ctx, m, &bad, &s) == QTM_ERR_USAGE, "bad parameters accepted");
    qtm_context_free(ctx);
    qtm_mesh_free(m);
    free(p);
}

static qtm_mesh *hand_mesh(size_t nv, const double *xy, size_t ne, const uint32_t *tri, size_t n_input)
{
    qtm_mesh *m = qtm__mesh_new(2, 3, nv, ne);
    if (!m)
        return NULL;
    memcpy(m->coords, xy, 2 * nv * sizeof(double));
    memcpy(m->elems, tri, 3 * ne * sizeof(uint32_t));
    m->nv = nv;
    m->ne = ne;
    m->n_input = n_input;
    return m;
}

/* A pinch point: the rectangle [0,2]x[0,1] and a triangle above it touch at (1,1),
 * which is a straight side vertex of the rectangle's fan. Removing it there would cut
 * the triangle above loose: it must stay. The corners stay too. */
static void pinch(void)
{
    static const double xy[] = {0, 0, 1, 0, 2, 0, 2, 1, 1, 1, 0, 1, 1.5, 2, 0.5, 2};
    static const uint32_t tri[] = {0, 1, 4, 1, 2, 3, 1, 3, 4, 0, 4, 5, 4, 6, 7};
    qtm_mesh *m = hand_mesh(8, xy, 5, tri, 0);
    TMA_CHECK(m != NULL, "pinch");
    if (!m)
        return;
    qtm_context *ctx = qtm_context_new();
    qtm_coarsen_params cp = {.max_aspect = 4.0, .nonobtuse = 0, .max_edge = 0.0, .max_rounds = 4, .smooth = 1};
    qtm_coarsen_stats s;
    TMA_CHECK(qtm_coarsen(ctx, m, &cp, &s) == QTM_OK, "pinch: coarsen");
    qtm_check_report rep;
    TMA_CHECK(qtm_check_mesh_points(ctx, m, NULL, 0, &rep) == QTM_OK && rep.valid && rep.num_unused_vertices == 0,
              "pinch: invalid mesh");
    int found = 0;
    for (size_t v = 0; v < m->nv; v++)
        if (m->coords[2 * v] == 1.0 && m->coords[2 * v + 1] == 1.0)
            found = 1;
    TMA_CHECK(found, "pinch: the pinch vertex was removed");
    double area = 0.0;
    for (size_t t = 0; t < m->ne; t++)
        area += 0.5 * qtm_tri_area2(&m->coords[2 * m->elems[3 * t]], &m->coords[2 * m->elems[3 * t + 1]],
                                    &m->coords[2 * m->elems[3 * t + 2]]);
    TMA_CHECK(area == 2.5, "pinch: area %.17g != 2.5", area);
    printf("  pinch: %zu -> %zu triangles, %zu vertices removed, pinch vertex kept\n", s.ne_before, s.ne_after,
           s.removed);
    qtm_context_free(ctx);
    qtm_mesh_free(m);
}

/* A k x k grid of unit squares, each cut by a diagonal, no input points: the result is
 * still valid and covers the square; with a segment chain and two regions, both kept. */
static void grid_no_input(void)
{
    enum { K = 16 };
    double xy[2 * (K + 1) * (K + 1)];
    uint32_t tri[6 * K * K];
    for (int j = 0; j <= K; j++)
        for (int i = 0; i <= K; i++) {
            xy[2 * (j * (K + 1) + i)] = i;
            xy[2 * (j * (K + 1) + i) + 1] = j;
        }
    size_t nt = 0;
    for (int j = 0; j < K; j++)
        for (int i = 0; i < K; i++) {
            uint32_t a = (uint32_t)(j * (K + 1) + i), b = a + 1, c = a + K + 2, d = a + K + 1;
            int alt = (i + j) % 2;
            uint32_t t6[6] = {a, b, alt ? c : d, alt ? a : b, alt ? c : c, alt ? d : d};
            memcpy(&tri[3 * nt], t6, sizeof t6);
            nt += 2;
        }
    qtm_context *ctx = qtm_context_new();
    qtm_coarsen_params cp = {.max_aspect = 4.0, .nonobtuse = 0, .max_edge = 0.0, .max_rounds = 4, .smooth = 1};
    qtm_coarsen_stats s;
    qtm_mesh *m = hand_mesh((K + 1) * (K + 1), xy, nt, tri, 0);
    TMA_CHECK(m && qtm_coarsen(ctx, m, &cp, &s) == QTM_OK, "grid: coarsen");
    if (m) {
        qtm_check_report rep;
        TMA_CHECK(qtm_check_mesh_points(ctx, m, NULL, 0, &rep) == QTM_OK && rep.valid && rep.meets_aspect4 &&
                      rep.num_unused_vertices == 0 && rep.quality.area == (double)(K * K),
                  "grid: invalid mesh (area %.17g)", rep.quality.area);
        printf("  grid %dx%d, no input: %zu -> %zu triangles, max aspect %.4f\n", K, K, s.ne_before, s.ne_after,
               rep.quality.max_aspect);
        TMA_CHECK(s.ne_after < s.ne_before / 4, "grid: only %zu -> %zu", s.ne_before, s.ne_after);
    }
    qtm_mesh_free(m);
    /* A segment chain along the middle row (marker 7) splitting two regions (attributes
     * 1 below, 2 above): after coarsening the records still cover exactly that row,
     * each is a mesh edge with marker 7, no triangle crosses it and every triangle keeps
     * the attribute of its side. */
    m = hand_mesh((K + 1) * (K + 1), xy, nt, tri, 0);
    if (m) {
        m->edges = malloc(2 * K * sizeof(uint32_t));
        m->edge_marker = malloc(K * sizeof(int32_t));
        m->elem_attr = malloc(nt * sizeof(double));
        TMA_CHECK(m->edges && m->edge_marker && m->elem_attr, "grid: out of memory");
        if (m->edges && m->edge_marker && m->elem_attr) {
            m->nedges = K;
            for (int i = 0; i < K; i++) {
                m->edges[2 * i] = (uint32_t)((K / 2) * (K + 1) + i);
                m->edges[2 * i + 1] = m->edges[2 * i] + 1;
                m->edge_marker[i] = 7;
            }
            for (size_t t = 0; t < nt; t++) {
                double cy = (xy[2 * tri[3 * t] + 1] + xy[2 * tri[3 * t + 1] + 1] + xy[2 * tri[3 * t + 2] + 1]) / 3;
                m->elem_attr[t] = cy < K / 2 ? 1 : 2;
            }
            TMA_CHECK(qtm_coarsen(ctx, m, &cp, &s) == QTM_OK, "grid with a segment: coarsen");
            qtm_check_report rep;
            TMA_CHECK(qtm_check_mesh_points(ctx, m, NULL, 0, &rep) == QTM_OK && rep.valid && rep.meets_aspect4 &&
                          rep.quality.area == (double)(K * K),
                      "grid with a segment: invalid mesh");
            TMA_CHECK(m->ne < nt / 2, "grid with a segment: only %zu -> %zu", (size_t)nt, m->ne);
            double len = 0;
            for (size_t e = 0; e < m->nedges; e++) {
                const double *a = &m->coords[2 * m->edges[2 * e]], *b = &m->coords[2 * m->edges[2 * e + 1]];
                TMA_CHECK(a[1] == K / 2 && b[1] == K / 2 && m->edge_marker[e] == 7, "grid: record %zu moved", e);
                len += fabs(b[0] - a[0]);
                int found = 0;
                for (size_t t = 0; t < m->ne && !found; t++)
                    for (int k = 0; k < 3; k++) {
                        uint32_t p = m->elems[3 * t + k], q = m->elems[3 * t + (k + 1) % 3];
                        found |= (p == m->edges[2 * e] && q == m->edges[2 * e + 1]) ||
                                 (q == m->edges[2 * e] && p == m->edges[2 * e + 1]);
                    }
                TMA_CHECK(found, "grid: record %zu is not a mesh edge", e);
            }
            TMA_CHECK(len == K, "grid: the records cover %g of the row, not %d", len, K);
            for (size_t t = 0; t < m->ne; t++) {
                double lo = INFINITY, hi = -INFINITY;
                for (int k = 0; k < 3; k++) {
                    lo = fmin(lo, m->coords[2 * m->elems[3 * t + k] + 1]);
                    hi = fmax(hi, m->coords[2 * m->elems[3 * t + k] + 1]);
                }
                TMA_CHECK(hi <= K / 2 || lo >= K / 2, "grid: triangle %zu crosses the segment", t);
                TMA_CHECK(m->elem_attr[t] == (hi <= K / 2 ? 1 : 2), "grid: triangle %zu has attribute %g", t,
                          m->elem_attr[t]);
            }
            printf("  grid %dx%d with a segment and two regions: %zu -> %zu triangles, %d -> %zu records\n", K, K,
                   (size_t)nt, m->ne, K, m->nedges);
        }
    }
    qtm_mesh_free(m);
    qtm_context_free(ctx);
}

typedef struct job {
    const double *pts;
    size_t n;
    qtm_mesh *m;
} job;

static void *run_job(void *arg)
{
    job *j = arg;
    qtm_options opt;
    qtm_options_init(&opt);
    opt.coarsen = 0; /* the raw construction in the root box, unless set below */
    opt.domain = QTM_DOMAIN_ROOT;
    opt.coarsen = 1;
    j->m = gen(j->n, j->pts, &opt);
    return NULL;
}

/* Two threads coarsen the same input at once (no shared state): same bytes as alone. */
static void threads(void)
{
    size_t n = 2000;
    double *p = tps_make_uniform(n, 23);
    job a = {p, n, NULL}, b = {p, n, NULL}, c = {p, n, NULL};
    pthread_t ta, tb;
    int ok = pthread_create(&ta, NULL, run_job, &a) == 0;
    ok = ok && pthread_create(&tb, NULL, run_job, &b) == 0;
    if (ok) {
        pthread_join(ta, NULL);
        pthread_join(tb, NULL);
    }
    run_job(&c);
    TMA_CHECK(ok && a.m && b.m && c.m, "threads: generate");
    if (ok && a.m && b.m && c.m) {
        int same = a.m->nv == c.m->nv && b.m->nv == c.m->nv && a.m->ne == c.m->ne && b.m->ne == c.m->ne;
        same = same && memcmp(a.m->coords, c.m->coords, 2 * c.m->nv * sizeof(double)) == 0 &&
               memcmp(b.m->coords, c.m->coords, 2 * c.m->nv * sizeof(double)) == 0 &&
               memcmp(a.m->elems, c.m->elems, 3 * c.m->ne * sizeof(uint32_t)) == 0 &&
               memcmp(b.m->elems, c.m->elems, 3 * c.m->ne * sizeof(uint32_t)) == 0;
        TMA_CHECK(same, "threads: results differ");
    }
    qtm_mesh_free(a.m);
    qtm_mesh_free(b.m);
    qtm_mesh_free(c.m);
    free(p);
}

static int cancel_in_coarsen(void *user, const char *stage, double fraction)
{
    (void)fraction;
    if (strcmp(stage, "coarsen") == 0) {
        (*(int *)user)++;
        return 1;
    }
    return 0;
}

/* Cancelling from the progress callback during coarsening: QTM_ERR_LIMIT, no mesh. */
static void cancel(void)
{
    size_t n = 500;
    double *p = tps_make_uniform(n, 17);
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_mesh *m = NULL;
    int calls = 0;
    qtm_options opt;
    qtm_options_init(&opt);
    opt.coarsen = 0; /* the raw construction in the root box, unless set below */
    opt.domain = QTM_DOMAIN_ROOT;
    opt.coarsen = 1;
    qtm_context_set_progress(ctx, cancel_in_coarsen, &calls);
    TMA_CHECK(qtm_input_new(ctx, 2, &in) == QTM_OK && qtm_input_add_points(ctx, in, n, p) == QTM_OK, "cancel");
    qtm_status st = qtm_generate(ctx, in, &opt, &m);
    TMA_CHECK(st == QTM_ERR_CANCELLED && m == NULL && calls == 1, "cancel: status %d, %d calls", (int)st, calls);
    qtm_input_free(in);
    qtm_context_free(ctx);
    free(p);
}

/* The default options (hull domain, reduced): on hard point sets every triangle meets
 * Theorems 6-8's bound checked here directly (aspect <= 5, angles >= atan(1/3); a hull
 * has no angle below that here), the mesh is valid with every input point, covers the
 * hull's area, says what it is (qtm_mesh_get_info), and is at most `per_point`
 * triangles per input point (Triangle -q20 makes 3.17 on uniform 1e4 points in the hull;
 * docs/benchmarks.md has the measured comparison). */
static void default_economy(const char *name, size_t n, const double *pts, double per_point)
{
    qtm_options opt;
    qtm_options_init(&opt);
    TMA_CHECK(opt.coarsen == 1 && opt.domain == QTM_DOMAIN_AUTO, "defaults: coarsen %d domain %d", opt.coarsen,
              opt.domain);
    qtm_mesh *m = gen(n, pts, &opt);
    TMA_CHECK(m != NULL, "%s: default mesh", name);
    if (!m)
        return;
    qtm_mesh_info info;
    qtm_mesh_get_info(m, &info);
    TMA_CHECK(info.domain == QTM_DOMAIN_HULL && info.reduced == 1 && info.max_aspect == 5.0 &&
                  fabs(info.min_angle_deg - 18.434948822922) < 1e-9,
              "%s: info domain %d reduced %d aspect %g angle %g", name, info.domain, info.reduced, info.max_aspect,
              info.min_angle_deg);
    qtm_context *ctx = qtm_context_new();
    qtm_check_report rep;
    TMA_CHECK(qtm_check_mesh_points(ctx, m, pts, n, &rep) == QTM_OK && rep.valid && rep.num_missing_input == 0,
              "%s: default mesh invalid", name);
    double worst_aspect = 0, worst_angle = 180;
    for (size_t t = 0; t < m->ne; t++) {
        const double *a = &m->coords[2 * m->elems[3 * t]], *b = &m->coords[2 * m->elems[3 * t + 1]],
                     *c = &m->coords[2 * m->elems[3 * t + 2]];
        double ang[3];
        qtm_tri_angles(a, b, c, ang);
        worst_angle = fmin(worst_angle, fmin(ang[0], fmin(ang[1], ang[2])));
        worst_aspect = fmax(worst_aspect, qtm_tri_aspect(a, b, c));
    }
    TMA_CHECK(worst_aspect <= 5.0 * (1 + 1e-9) && worst_angle >= 18.434948822922 - 1e-9,
              "%s: aspect %.6g, smallest angle %.6g", name, worst_aspect, worst_angle);
    double tpp = (double)m->ne / (double)n;
    printf("  %-26s default: %zu triangles (%.2f per point, limit %.2f), aspect %.4f, min angle %.3f\n", name, m->ne,
           tpp, per_point, worst_aspect, worst_angle);
    TMA_CHECK(tpp <= per_point, "%s: %.3f triangles per point > %.2f", name, tpp, per_point);
    qtm_context_free(ctx);
    qtm_mesh_free(m);
}

int main(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    size_t n;
    double *p;

    p = tps_make_uniform(5000, 42);
    pair("uniform 5000", 5000, p, QTM_GUARANTEE_ASPECT, 4.0, 16.0);
    default_economy("uniform 5000", 5000, p, 3.15);
    free(p);
    p = tps_make_clusters(5000, 8, 9);
    default_economy("clusters 5000", 5000, p, 3.1);
    free(p);
    p = tps_make_circle(2000);
    default_economy("circle 2000", 2000, p, 2.15);
    free(p);
    p = tps_make_clusters(5000, 8, 9);
    pair("clusters 5000", 5000, p, QTM_GUARANTEE_ASPECT, 4.0, 16.0);
    free(p);
    p = tps_make_graded_pairs(200, 1000.0);
    pair("graded pairs 200 a=1000", 200, p, QTM_GUARANTEE_ASPECT, 4.0, 9.0);
    free(p);
    p = tps_make_circle(2000);
    pair("circle 2000", 2000, p, QTM_GUARANTEE_ASPECT, 4.0, 10.0);
    free(p);
    p = tps_make_grid(60, &n);
    pair("grid 60x60", n, p, QTM_GUARANTEE_ASPECT, 4.0, 10.0);
    free(p);
    p = tps_make_near_duplicates(2000, 1e-9, 13);
    pair("near duplicates 2000", 2000, p, QTM_GUARANTEE_ASPECT, 4.0, 8.0);
    free(p);

    tma_max_angle = 90.0;
    p = tps_make_uniform(2000, 21);
    /* (floors relative to the Theorem 2 mesh, 2.3x smaller since its coarse constructions) */
    pair("nonobtuse uniform 2000", 2000, p, QTM_GUARANTEE_NONOBTUSE, 2.0, 1.5);
    free(p);
    p = tps_make_grid(30, &n);
    pair("nonobtuse grid 30x30", n, p, QTM_GUARANTEE_NONOBTUSE, 2.0, 2.2);
    free(p);
    tma_max_angle = 180.0;

    /* acute mode (Theorem 4): coarsen = 1 runs its own pass (src/improve/acute_reduce.c,
     * tests/test_acute_reduce.c); the reduced mesh keeps the angle window and is smaller */
    tma_max_angle = 80.0;
    tma_min_angle = 36.87;
    p = tps_make_uniform(30, 29);
    {
        qtm_options o1, o2;
        qtm_options_init(&o1);
        o1.coarsen = 0; /* the raw construction in the root box, unless set below */
        o1.domain = QTM_DOMAIN_ROOT;
        o1.guarantee = QTM_GUARANTEE_ACUTE;
        o2 = o1;
        o2.coarsen = 1;
        tma_result r1 = tma_mesh_and_check("acute uniform 30", 30, p, &o1, 5.0 / 3.0);
        tma_result r2 = tma_mesh_and_check("acute uniform 30 coarsen=1", 30, p, &o2, 5.0 / 3.0);
        TMA_CHECK(r2.ok && r2.nt < r1.nt, "acute: coarsen=1 gave %zu triangles, raw %zu", r2.nt, r1.nt);
    }
    free(p);
    tma_max_angle = 180.0;
    tma_min_angle = 0.0;

    determinism();
    max_size();
    duplicates();
    direct();
    pinch();
    grid_no_input();
    cancel();
    threads();
    if (tma_failures)
        fprintf(stderr, "%d failure(s)\n", tma_failures);
    return tma_failures ? 1 : 0;
}

/* Point sets meshed in their bounding box or convex hull (qtm_options.domain). For each
 * point set and domain the mesh is measured against a domain computed here, not by the
 * code under test (gift wrapping with exact orientation tests; the box from min/max):
 *  - qtm_check_mesh_points: valid, conforming, every input point a vertex (bit-exact);
 *  - the distinct input points are vertices 0..n_input-1 in order of first occurrence,
 *    bit-exact; added box corners come right after them;
 *  - meshed area == domain area to 1e-12 relative (compensated sums);
 *  - every triangle centroid strictly inside the domain (exact orientation against
 *    every domain edge);
 *  - the mesh's boundary edges are exactly its edge list, all marker 1, each lies on
 *    one domain edge, their lengths add up to the perimeter (1e-12), and every input
 *    point on the domain boundary is on two of them;
 *  - angles >= min(18.43, beta) and aspect <= max(5, 1/sin beta), beta the smallest
 *    domain angle (as the polygon mesher promises, docs/theorem6-8.md).
 * Degenerate inputs and option conflicts are refused with the documented status. */
#include "core.h"
#include "check/mesh_check.h"
#include "geom/predicates.h"
#include "geom/tri_quality.h"
#include "mesh_asserts.h"
#include "point_sets.h"
#include "test_check.h"
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

/* Strict convex hull corners, counterclockwise, by gift wrapping: O(n h). */
static size_t gift_wrap(size_t n, const double *p, double *corner)
{
    size_t start = 0;
    for (size_t i = 1; i < n; i++)
        if (p[2 * i] < p[2 * start] || (p[2 * i] == p[2 * start] && p[2 * i + 1] < p[2 * start + 1]))
            start = i;
    size_t h = 0, cur = start;
    do {
        corner[2 * h] = p[2 * cur];
        corner[2 * h + 1] = p[2 * cur + 1];
        h++;
        size_t q = cur == 0 ? 1 : 0;
        for (size_t r = 0; r < n; r++) {
            if (p[2 * r] == p[2 * cur] && p[2 * r + 1] == p[2 * cur + 1])
                continue;
            if (p[2 * q] == p[2 * cur] && p[2 * q + 1] == p[2 * cur + 1]) {
                q = r;
                continue;
            }
            int o = qtm_pred_orient2d(p + 2 * cur, p + 2 * q, p + 2 * r);
            /* collinear: r beyond q on the ray from cur (cur is a corner, so nothing
             * collinear lies behind it) */
            int beyond = p[2 * q] != p[2 * cur] ? (p[2 * r] - p[2 * q] > 0) == (p[2 * q] - p[2 * cur] > 0)
                                                 : (p[2 * r + 1] - p[2 * q + 1] > 0) == (p[2 * q + 1] - p[2 * cur + 1] > 0);
            if (o < 0 || (o == 0 && beyond && !(p[2 * r] == p[2 * q] && p[2 * r + 1] == p[2 * q + 1])))
                q = r;
        }
        cur = q;
    } while (!(p[2 * cur] == p[2 * start] && p[2 * cur + 1] == p[2 * start + 1]) && h <= n);
    return h;
}

/* Shoelace area of the polygon, translated to its first corner, error-free products. */
static double poly_area(size_t h, const double *c)
{
    tma_ksum k = {0, 0};
    for (size_t i = 1; i + 1 < h; i++)
        tma_kadd_cross(&k, c[2 * i] - c[0], c[2 * i + 1] - c[1], c[2 * i + 2] - c[0], c[2 * i + 3] - c[1]);
    return 0.5 * tma_ksum_value(&k);
}

static int cmp_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

static int cmp_xy(const void *a, const void *b)
{
    const double *p = a, *q = b;
    if (p[0] != q[0])
        return p[0] < q[0] ? -1 : 1;
    return p[1] < q[1] ? -1 : p[1] > q[1];
}

/* 1 when P lies on domain edge (c[e], c[e+1]): exactly for input points; for Steiner
 * points (rounded to doubles) within 1e-12 of the edge length plus a few units in the
 * last place of the coordinates (short edges far from the origin). */
static int on_edge(size_t h, const double *c, const double *P, size_t e, double *dist)
{
    const double *A = c + 2 * e, *B = c + 2 * ((e + 1) % h);
    *dist = 0;
    if (qtm_pred_on_segment(A, B, P))
        return 1;
    double big = fmax(fmax(fabs(A[0]), fabs(A[1])), fmax(fabs(B[0]), fabs(B[1])));
    double dx = B[0] - A[0], dy = B[1] - A[1], len2 = dx * dx + dy * dy, len = sqrt(len2);
    double tol = 1e-12 * len + 8 * DBL_EPSILON * big;
    double t = ((P[0] - A[0]) * dx + (P[1] - A[1]) * dy) / len;
    double off = fabs((P[0] - A[0]) * dy - (P[1] - A[1]) * dx) / len;
    *dist = off;
    return t >= -tol && t <= len + tol && off <= tol;
}

typedef struct outcome {
    size_t nv, nt;
    double min_angle, max_aspect, beta;
} outcome;

static int run_refusable(const char *name, size_t n, const double *pts, int domain, outcome *res,
                         const char *may_refuse);

/* Meshes pts in the domain and measures everything listed at the top. */
static int run(const char *name, size_t n, const double *pts, int domain, outcome *res)
{
    return run_refusable(name, n, pts, domain, res, NULL) == 1;
}

/* As run(), but a QTM_ERR_INPUT whose message contains may_refuse (if not NULL) is an
 * accepted refusal: printed, not a failure. Returns 1 meshed and measured, 0 failed,
 * -1 refused. */
static int run_refusable(const char *name, size_t n, const double *pts, int domain, outcome *res,
                         const char *may_refuse)
{
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_mesh *m = NULL;
    qtm_options opt;
    qtm_options_init(&opt);
    opt.domain = domain;
    CHECK(qtm_input_new(ctx, 2, &in) == QTM_OK && qtm_input_add_points(ctx, in, n, pts) == QTM_OK, "%s: input", name);
    qtm_status st = qtm_generate(ctx, in, &opt, &m);
    const char *dn = domain == QTM_DOMAIN_BOX ? "box" : "hull";
    int refused = (st == QTM_ERR_INPUT || st == QTM_ERR_UNSUPPORTED) && may_refuse && strstr(qtm_context_message(ctx), may_refuse);
    if (refused)
        printf("%-26s %-4s refused: %.150s\n", name, dn, qtm_context_message(ctx));
    CHECK(st == QTM_OK || refused, "%s %s: generate: %d %s", name, dn, (int)st, qtm_context_message(ctx));
    if (st != QTM_OK) {
        qtm_input_free(in);
        qtm_context_free(ctx);
        return refused ? -1 : 0;
    }
    /* distinct points, independently */
    double *srt = malloc(2 * n * sizeof *srt);
    memcpy(srt, pts, 2 * n * sizeof *srt);
    qsort(srt, n, 2 * sizeof *srt, cmp_xy);
    size_t nd = 0;
    for (size_t i = 0; i < n; i++)
        if (i == 0 || cmp_xy(srt + 2 * i, srt + 2 * (i - 1)) != 0) {
            srt[2 * nd] = srt[2 * i];
            srt[2 * nd + 1] = srt[2 * i + 1];
            nd++;
        }
    CHECK(m->n_input == nd && m->n_input_raw == n && m->n_dup == n - nd, "%s %s: %zu input vertices (%zu distinct)",
          name, dn, m->n_input, nd);
    /* input points first, in order of first occurrence, bit-exact */
    const uint32_t *map = qtm_mesh_input_map(m);
    size_t next = 0, bad_order = 0;
    for (size_t i = 0; i < n; i++) {
        uint32_t v = map ? map[i] : (uint32_t)i;
        if (v == next)
            next++;
        else if (v > next)
            bad_order++;
        if (v >= m->nv || m->coords[2 * (size_t)v] != pts[2 * i] || m->coords[2 * (size_t)v + 1] != pts[2 * i + 1])
            bad_order++;
    }
    CHECK(bad_order == 0 && next == nd, "%s %s: %zu input points not the first vertices in order", name, dn, bad_order);
    qtm_check_report rep;
    CHECK(qtm_check_mesh_points(ctx, m, pts, n, &rep) == QTM_OK, "%s: check", name);
    CHECK(rep.valid && rep.num_missing_input == 0 && rep.num_unused_vertices == 0,
          "%s %s: invalid (inverted %zu, zero %zu, nonmanifold %zu, folded %zu, hanging %zu, overlap %d, missing %zu, "
          "dup %zu, unused %zu)",
          name, dn, rep.num_inverted, rep.num_zero_area, rep.num_nonmanifold_edges, rep.num_folded_edges,
          rep.num_hanging, rep.overlap, rep.num_missing_input, rep.num_duplicate_vertices, rep.num_unused_vertices);
    /* the domain, independently */
    double *c = malloc((2 * nd + 8) * sizeof *c);
    size_t h;
    if (domain == QTM_DOMAIN_HULL) {
        h = gift_wrap(nd, srt, c);
    } else {
        double x0 = srt[0], x1 = srt[2 * nd - 2], y0 = INFINITY, y1 = -INFINITY;
        for (size_t i = 0; i < nd; i++) {
            y0 = fmin(y0, srt[2 * i + 1]);
            y1 = fmax(y1, srt[2 * i + 1]);
        }
        const double b[8] = {x0, y0, x1, y0, x1, y1, x0, y1};
        memcpy(c, b, sizeof b);
        h = 4;
        /* corners that are not input points: vertices n_input.. in SW, SE, NE, NW order */
        size_t k = nd;
        for (int j = 0; j < 4; j++) {
            if (bsearch(b + 2 * j, srt, nd, 2 * sizeof *srt, cmp_xy))
                continue;
            CHECK(k < m->nv && m->coords[2 * k] == b[2 * j] && m->coords[2 * k + 1] == b[2 * j + 1],
                  "%s box: corner %d is not vertex %zu", name, j, k);
            k++;
        }
    }
    double want = poly_area(h, c), got = tma_area_sum(m), beta = 180;
    for (size_t i = 0; i < h; i++) {
        const double *P = c + 2 * ((i + h - 1) % h), *C = c + 2 * i, *N = c + 2 * ((i + 1) % h);
        double ax = P[0] - C[0], ay = P[1] - C[1], bx = N[0] - C[0], by = N[1] - C[1];
        beta = fmin(beta, atan2(fabs(ax * by - ay * bx), ax * bx + ay * by) * 180 / PI);
    }
    /* triangles inside, quality */
    size_t outside = 0;
    double worst_angle = 180, worst_aspect = 0;
    for (size_t t = 0; t < m->ne; t++) {
        const double *a = m->coords + 2 * (size_t)m->elems[3 * t], *b = m->coords + 2 * (size_t)m->elems[3 * t + 1],
                     *d = m->coords + 2 * (size_t)m->elems[3 * t + 2];
        double cen[2] = {(a[0] + b[0] + d[0]) / 3, (a[1] + b[1] + d[1]) / 3};
        for (size_t e = 0; e < h; e++)
            if (qtm_pred_orient2d(c + 2 * e, c + 2 * ((e + 1) % h), cen) <= 0) {
                outside++;
                break;
            }
        double ang[3];
        qtm_tri_angles(a, b, d, ang);
        worst_angle = fmin(worst_angle, fmin(ang[0], fmin(ang[1], ang[2])));
        worst_aspect = fmax(worst_aspect, qtm_tri_aspect(a, b, d));
    }
    double angmin = fmin(atan(1.0 / 3.0) * 180 / PI, beta);
    double amax = fmax(5.0, beta < 90 ? 1 / sin(beta * PI / 180) : 5.0);
    CHECK(outside == 0, "%s %s: %zu triangles outside the domain", name, dn, outside);
    CHECK(worst_angle >= angmin - 1e-9, "%s %s: min angle %.6g < %.6g", name, dn, worst_angle, angmin);
    CHECK(worst_aspect <= amax * (1 + 1e-9), "%s %s: max aspect %.6g > %.6g", name, dn, worst_aspect, amax);
    /* boundary edges == edge list, marker 1, on the domain edges, covering them */
    uint64_t *ek = malloc(3 * m->ne * sizeof *ek), *bk = malloc((m->nedges + 1) * sizeof *bk);
    for (size_t t = 0; t < m->ne; t++)
        for (int e = 0; e < 3; e++) {
            uint64_t a = m->elems[3 * t + e], b = m->elems[3 * t + (e + 1) % 3];
            ek[3 * t + e] = a < b ? a << 32 | b : b << 32 | a;
        }
    qsort(ek, 3 * m->ne, sizeof *ek, cmp_u64);
    size_t nb = 0, nbad = 0, badmark = 0, offedge = 0;
    for (size_t i = 0; i < m->nedges; i++) {
        uint64_t a = m->edges[2 * i], b = m->edges[2 * i + 1];
        bk[i] = a < b ? a << 32 | b : b << 32 | a;
        badmark += m->edge_marker == NULL || m->edge_marker[i] != 1;
    }
    qsort(bk, m->nedges, sizeof *bk, cmp_u64);
    uint32_t *bdeg = calloc(m->nv, sizeof *bdeg);
    tma_ksum perim = {0, 0}, blen = {0, 0}, dev = {0, 0};
    for (size_t i = 0; i < 3 * m->ne;) {
        size_t j = i;
        while (j < 3 * m->ne && ek[j] == ek[i])
            j++;
        if (j - i == 1) {
            uint32_t a = (uint32_t)(ek[i] >> 32), b = (uint32_t)ek[i];
            if (!bsearch(&ek[i], bk, m->nedges, sizeof *bk, cmp_u64))
                nbad++;
            nb++;
            bdeg[a]++;
            bdeg[b]++;
            const double *A = m->coords + 2 * (size_t)a, *B = m->coords + 2 * (size_t)b;
            int found = 0;
            double da = 0, db = 0, len = hypot(B[0] - A[0], B[1] - A[1]);
            for (size_t e = 0; e < h && !found; e++)
                found = on_edge(h, c, A, e, &da) && on_edge(h, c, B, e, &db);
            offedge += !found;
            tma_kadd(&blen, len);
            tma_kadd(&dev, 0.5 * len * (da + db));
        }
        i = j;
    }
    for (size_t e = 0; e < h; e++)
        tma_kadd(&perim, hypot(c[2 * ((e + 1) % h)] - c[2 * e], c[2 * ((e + 1) % h) + 1] - c[2 * e + 1]));
    size_t on_bd = 0, bd_missing = 0;
    for (size_t v = 0; v < nd; v++) {
        int on = 0;
        for (size_t e = 0; e < h && !on; e++)
            on = qtm_pred_on_segment(c + 2 * e, c + 2 * ((e + 1) % h), m->coords + 2 * v);
        on_bd += on;
        bd_missing += on && bdeg[v] != 2;
    }
    double P = tma_ksum_value(&perim), L = tma_ksum_value(&blen);
    /* Steiner vertices on slanted domain edges are rounded to doubles: the boundary
     * chain then bounds a little more or less than the domain, at most the strips
     * between each boundary edge and its domain edge (zero on axis-parallel edges and
     * small coordinates; 3e-11 relative at 1e12 with a spread of 1e5) */
    double strips = tma_ksum_value(&dev);
    CHECK(fabs(got - want) <= 1e-12 * want + strips, "%s %s: area %.17g, domain %.17g (rel %.3g, strips %.3g)", name,
          dn, got, want, fabs(got - want) / want, strips / want);
    CHECK(nb == m->nedges && nbad == 0, "%s %s: %zu boundary edges, %zu listed, %zu unlisted", name, dn, nb,
          m->nedges, nbad);
    CHECK(badmark == 0, "%s %s: %zu edges without marker 1", name, dn, badmark);
    CHECK(offedge == 0, "%s %s: %zu boundary edges off the domain boundary", name, dn, offedge);
    CHECK(fabs(L - P) <= 1e-12 * P, "%s %s: boundary length %.17g, perimeter %.17g", name, dn, L, P);
    CHECK(bd_missing == 0, "%s %s: %zu of the %zu input points on the boundary are not on two boundary edges", name, dn,
          bd_missing, on_bd);
    printf("%-26s %-4s n=%-5zu corners=%-4zu on boundary=%-4zu vertices=%-7zu triangles=%-7zu min angle %6.2f  "
           "max aspect %.3f  (beta %.2f)  area rel err %.1e (strips %.1e)\n",
           name, dn, n, h, on_bd, m->nv, m->ne, worst_angle, worst_aspect, beta, fabs(got - want) / want,
           strips / want);
    if (res)
        *res = (outcome){m->nv, m->ne, worst_angle, worst_aspect, beta};
    free(ek);
    free(bk);
    free(bdeg);
    free(c);
    free(srt);
    qtm_mesh_free(m);
    qtm_input_free(in);
    qtm_context_free(ctx);
    return 1;
}

static void both(const char *name, size_t n, const double *pts)
{
    run(name, n, pts, QTM_DOMAIN_BOX, NULL);
    run(name, n, pts, QTM_DOMAIN_HULL, NULL);
}

/* Expects a refusal with status want and a message containing part. */
static void refuse(const char *name, size_t n, const double *pts, const uint32_t *seg, size_t nseg,
                   const qtm_options *opt, qtm_status want, const char *part)
{
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_mesh *m = NULL;
    CHECK(qtm_input_new(ctx, 2, &in) == QTM_OK && qtm_input_add_points(ctx, in, n, pts) == QTM_OK, "%s: input", name);
    if (nseg)
        CHECK(qtm_input_add_segments(ctx, in, nseg, seg, NULL) == QTM_OK, "%s: segments", name);
    qtm_status st = qtm_generate(ctx, in, opt, &m);
    CHECK(st == want && m == NULL, "%s: status %d, expected %d (%s)", name, (int)st, (int)want,
          qtm_context_message(ctx));
    CHECK(strstr(qtm_context_message(ctx), part), "%s: message '%s' lacks '%s'", name, qtm_context_message(ctx), part);
    printf("%-26s refused: %s\n", name, qtm_context_message(ctx));
    qtm_mesh_free(m);
    qtm_input_free(in);
    qtm_context_free(ctx);
}

static void degenerate_cases(void)
{
    qtm_options box, hull;
    qtm_options_init(&box);
    qtm_options_init(&hull);
    box.domain = QTM_DOMAIN_BOX;
    hull.domain = QTM_DOMAIN_HULL;
    qtm_options def;
    qtm_options_init(&def);
    CHECK(def.domain == QTM_DOMAIN_AUTO && def.coarsen == 1, "default domain %d, coarsen %d", def.domain, def.coarsen);
    const double line[] = {0, 0, 3, 1.5, 1, 0.5, 2, 1, 1, 0.5};     /* collinear, one duplicate */
    const double vert[] = {2, 0, 2, 1, 2, -3};                     /* x = 2 */
    const double one[] = {0.25, 0.5, 0.25, 0.5, 0.25, 0.5};         /* one distinct point */
    refuse("collinear hull", 5, line, NULL, 0, &hull, QTM_ERR_INPUT, "the points are collinear; the hull has no area");
    refuse("vertical line hull", 3, vert, NULL, 0, &hull, QTM_ERR_INPUT, "collinear");
    refuse("vertical line box", 3, vert, NULL, 0, &box, QTM_ERR_INPUT, "the box has no area");
    refuse("one point hull", 3, one, NULL, 0, &hull, QTM_ERR_INPUT, "single distinct point");
    refuse("one point box", 3, one, NULL, 0, &box, QTM_ERR_INPUT, "single distinct point");
    /* the diagonal line has a box of positive area */
    run("collinear (box)", 5, line, QTM_DOMAIN_BOX, NULL);
    qtm_options o = hull;
    o.strict = 1;
    refuse("strict duplicates hull", 5, line, NULL, 0, &o, QTM_ERR_INPUT, "duplicates");
    o = hull;
    o.guarantee = QTM_GUARANTEE_NONOBTUSE;
    const double sq[] = {0, 0, 1, 0, 1, 1, 0, 1, 0.3, 0.6};
    refuse("nonobtuse hull", 5, sq, NULL, 0, &o, QTM_ERR_UNSUPPORTED, "only the aspect-ratio guarantee");
    o = box;
    o.guarantee = QTM_GUARANTEE_ACUTE;
    refuse("acute box", 5, sq, NULL, 0, &o, QTM_ERR_UNSUPPORTED, "only the aspect-ratio guarantee");
    o = hull;
    o.domain = 7;
    refuse("domain 7", 5, sq, NULL, 0, &o, QTM_ERR_USAGE, "is not root");
    const uint32_t seg[] = {0, 1, 1, 2, 2, 3, 3, 0};
    refuse("segments + hull", 5, sq, seg, 4, &hull, QTM_ERR_USAGE, "a .poly defines its own domain");
    /* polygonal domains are reduced too, without a warning */
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_mesh *m = NULL;
    o = hull;
    o.coarsen = 1;
    qtm_input_new(ctx, 2, &in);
    qtm_input_add_points(ctx, in, 5, sq);
    qtm_mesh_info info;
    CHECK(qtm_generate(ctx, in, &o, &m) == QTM_OK, "hull coarsen: %s", qtm_context_message(ctx));
    qtm_mesh_get_info(m, &info);
    CHECK(info.reduced == 1 && info.domain == QTM_DOMAIN_HULL && qtm_context_warnings(ctx)[0] == '\0',
          "hull coarsen: reduced %d domain %d warnings '%s'", info.reduced, info.domain, qtm_context_warnings(ctx));
    qtm_mesh_free(m);
    qtm_input_free(in);
    qtm_context_free(ctx);
}

/* Integer lattice points in the triangle i, j >= 0, i + j <= k: every hull edge carries
 * k + 1 points, the slanted one exactly collinear. */
static double *lattice_triangle(int k, size_t *n)
{
    double *p = malloc((size_t)(k + 1) * (size_t)(k + 2) * sizeof *p);
    *n = 0;
    for (int j = 0; j <= k; j++)
        for (int i = 0; i + j <= k; i++) {
            p[2 * *n] = i;
            p[2 * *n + 1] = j;
            (*n)++;
        }
    return p;
}

/* Random small sets: their hulls have sharp corners (beta down to a few degrees). */
static void random_small(int count)
{
    uint64_t s = 777;
    int ok = 0;
    double lowest = 180;
    for (int c = 0; c < count; c++) {
        size_t n = 3 + (size_t)(test_urand_state(&s) * 20);
        double p[2 * 24];
        for (size_t i = 0; i < 2 * n; i++)
            p[i] = test_urand_state(&s);
        char name[48];
        snprintf(name, sizeof name, "random small %d", c);
        for (int d = QTM_DOMAIN_BOX; d <= QTM_DOMAIN_HULL; d++) {
            /* a hull corner below 90 degrees may be refused by the polygon mesher
             * ("not supported yet"), never mis-meshed */
            outcome r;
            if (run_refusable(name, n, p, d, &r, d == QTM_DOMAIN_HULL ? "not supported yet" : NULL) == 1) {
                ok++;
                if (d == QTM_DOMAIN_HULL)
                    lowest = fmin(lowest, r.beta);
            }
        }
    }
    printf("random small sets: %d of %d meshes made (smallest hull angle meshed %.2f degrees)\n", ok, 2 * count,
           lowest);
    CHECK(ok * 10 >= 2 * count * 9, "only %d of %d random small meshes made", ok, 2 * count);
}

/* Meshed and measured, or refused because the points are too close together for the
 * coordinates' precision (the documented QTM_ERR_INPUT, also of --domain root). */
static int run_or_precision(const char *name, size_t n, const double *pts, int domain)
{
    return run_refusable(name, n, pts, domain, NULL, "too close for double precision") == 1;
}

/* Near-duplicate pairs (tps_make_near_duplicates: pairs eps apart in the unit square)
 * meshed in their hull and box as they are: the extreme points of such a set are often
 * one of a pair, so pairs lie on the hull and on the box sides (the partner just inside
 * or on the boundary too). The polygon mesher used to fail on these (seeds 4, 5, 6, 8
 * of 200 points at 1e-9 in the hull, seed 4 of 100 in the box); each case must now be
 * meshed and pass every measurement of run(), or be refused as too close for double
 * precision (counted). */
static void near_duplicate_boundary(void)
{
    static const struct {
        size_t n;
        double eps;
        uint64_t seed;
        int domain;
    } cs[] = {
        {200, 1e-9, 4, QTM_DOMAIN_HULL}, {200, 1e-9, 5, QTM_DOMAIN_HULL}, {200, 1e-9, 6, QTM_DOMAIN_HULL},
        {200, 1e-9, 8, QTM_DOMAIN_HULL}, {100, 1e-9, 4, QTM_DOMAIN_BOX},
    };
    int meshed = 0, refused = 0, total = 0;
    for (size_t i = 0; i < sizeof cs / sizeof cs[0]; i++) {
        double *p = tps_make_near_duplicates(cs[i].n, cs[i].eps, cs[i].seed);
        char name[48];
        snprintf(name, sizeof name, "near dup %zu %.0e s%u", cs[i].n, cs[i].eps, (unsigned)cs[i].seed);
        int ok = run_or_precision(name, cs[i].n, p, cs[i].domain);
        meshed += ok;
        refused += !ok;
        total++;
        free(p);
    }
    /* spacings 1e-9 .. 1e-6, both domains, more seeds */
    static const double eps[] = {1e-9, 1e-8, 1e-7, 1e-6};
    for (int e = 0; e < 4; e++)
        for (uint64_t seed = 1; seed <= 2; seed++) {
            double *p = tps_make_near_duplicates(120, eps[e], 100 + seed);
            char name[48];
            snprintf(name, sizeof name, "near dup 120 %.0e s%u", eps[e], (unsigned)(100 + seed));
            for (int d = QTM_DOMAIN_BOX; d <= QTM_DOMAIN_HULL; d++) {
                int ok = run_or_precision(name, 120, p, d);
                meshed += ok;
                refused += !ok;
                total++;
            }
            free(p);
        }
    /* pairs placed on the sides themselves: the unit square's corners, then per side
     * 6 pairs eps apart, alternately both on the side (exactly) and one on it with its
     * partner eps inside, then 40 interior pairs; box and hull are the square */
    for (int e = 0; e < 4; e++)
        for (uint64_t seed = 1; seed <= 2; seed++) {
            size_t ns = 4 * 12, ni = 40, n = 4 + ns + ni;
            double *src = tps_make_near_duplicates(ns + ni, eps[e], 200 + seed), *p = malloc(2 * n * sizeof *p);
            const double sq[8] = {0, 0, 1, 0, 1, 1, 0, 1};
            memcpy(p, sq, sizeof sq);
            for (size_t k = 0; k < ns; k += 2) {
                int side = (int)(k / 12), along = (int)(k / 2) % 2;
                double t = 0.05 + 0.9 * src[2 * k], d = eps[e];
                double a = t, b = along ? t + d : t, off = along ? 0 : d; /* partner: along or inside */
                double P[4]; /* (along the side, distance inside) for both points */
                P[0] = a, P[1] = 0, P[2] = b, P[3] = off;
                for (int j = 0; j < 2; j++) {
                    double u = P[2 * j], w = P[2 * j + 1], *q = p + 2 * (4 + k + (size_t)j);
                    if (side == 0)
                        q[0] = u, q[1] = w;
                    else if (side == 1)
                        q[0] = 1 - w, q[1] = u;
                    else if (side == 2)
                        q[0] = u, q[1] = 1 - w;
                    else
                        q[0] = w, q[1] = u;
                }
            }
            for (size_t k = 0; k < 2 * ni; k++)
                p[2 * (4 + ns) + k] = 0.1 + 0.8 * src[2 * ns + k];
            char name[48];
            snprintf(name, sizeof name, "near dup sides %.0e s%u", eps[e], (unsigned)(200 + seed));
            for (int d = QTM_DOMAIN_BOX; d <= QTM_DOMAIN_HULL; d++) {
                int ok = run_or_precision(name, n, p, d);
                meshed += ok;
                refused += !ok;
                total++;
            }
            free(p);
            free(src);
        }
    printf("near duplicates on the boundary: %d of %d meshed, %d refused as too close for double precision\n",
           meshed, total, refused);
}

int main(void)
{
    degenerate_cases();
    size_t n;
    double *p = tps_make_uniform(200, 1);
    both("uniform 200", 200, p);
    free(p);
    p = tps_make_clusters(200, 5, 2);
    both("clusters 200", 200, p);
    free(p);
    p = tps_make_grid(13, &n);
    both("grid 13x13", n, p);
    free(p);
    p = lattice_triangle(14, &n);
    both("lattice triangle 14", n, p);
    free(p);
    p = tps_make_circle(200);
    both("circle 200", 200, p);
    free(p);
    /* far from the origin (x near +1e12, y near -1e12; doubles there are 2^-13 and
     * 2^-12 apart) and tiny */
    p = tps_make_uniform(200, 3);
    for (size_t i = 0; i < 400; i++)
        p[i] = i % 2 ? -1e12 + 1e5 * p[i] : 1e12 + 1e5 * p[i];
    both("uniform offset +-1e12", 200, p);
    for (size_t i = 0; i < 400; i++)
        p[i] = (i % 2 ? p[i] + 1e12 : p[i] - 1e12) * 1e-17;
    both("uniform scale 1e-12", 200, p);
    free(p);
    /* spread 1 at 1e12: the points fall on the 2^-13 lattice (exact collinear runs on
     * the hull, exact duplicates) and are as close as the precision allows */
    p = tps_make_uniform(200, 5);
    for (size_t i = 0; i < 400; i++)
        p[i] = 1e12 + p[i];
    run_or_precision("uniform 1e12 + [0,1)", 200, p, QTM_DOMAIN_BOX);
    run_or_precision("uniform 1e12 + [0,1)", 200, p, QTM_DOMAIN_HULL);
    free(p);
    /* near duplicates (pairs 1e-9 apart) inside the unit square, away from the boundary
     * (pairs on the boundary itself: near_duplicate_boundary) */
    p = tps_make_near_duplicates(100, 1e-9, 4);
    double *q = malloc(2 * 130 * sizeof *q);
    const double sq[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    memcpy(q, sq, sizeof sq);
    for (size_t i = 0; i < 200; i++)
        q[8 + i] = 0.1 + 0.8 * p[i];
    both("near duplicates 1e-9", 104, q);
    /* exact duplicates: merged, first occurrences kept in order */
    for (size_t i = 0; i < 26; i++) {
        q[2 * (104 + i)] = q[2 * ((i * 37) % 104)];
        q[2 * (104 + i) + 1] = q[2 * ((i * 37) % 104) + 1];
    }
    both("26 exact duplicates", 130, q);
    free(q);
    free(p);
    random_small(40);
    near_duplicate_boundary();
    if (failures)
        fprintf(stderr, "%d failures\n", failures);
    return failures != 0;
}

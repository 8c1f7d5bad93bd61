/* Theorems 6-8 (polygonal domains): qtm_generate on .poly inputs. For each case the
 * mesh is either produced and checked, or refused with the expected status and
 * message (asserted, so a regression in either direction shows):
 *  - qtm_check_mesh: valid, conforming, every input vertex a vertex (bit-exact);
 *  - every input segment is a chain of mesh edges from one endpoint to the other
 *    whose vertices lie on the segment (to 1e-12 of its length: vertices placed on a
 *    slanted segment are rounded to doubles, exact collinearity is not representable)
 *    and every chain edge is in the mesh's edge list with the segment's marker;
 *  - every triangle's centroid strictly inside the domain (exact point location);
 *  - meshed area == domain area to 1e-12 relative (compensated sums);
 *  - angles >= min(18.4, beta) and aspect <= max(5, 1/sin beta).
 * argv[1] = tests/data. */
#include "core.h"
#include "check/mesh_check.h"
#include "geom/tri_quality.h"
#include "io/poly_reader.h"
#include "pslg/pslg.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures;
#define CHECK(cond, ...)                                                               \
    do {                                                                               \
        if (!(cond)) {                                                                 \
            failures++;                                                                \
            if (failures < 40) {                                                       \
                fprintf(stderr, "%s:%d: FAILED %s: ", __FILE__, __LINE__, #cond);      \
                fprintf(stderr, __VA_ARGS__);                                          \
                fputc('\n', stderr);                                                   \
            }                                                                          \
        }                                                                              \
    } while (0)

typedef struct ksum {
    double s, c;
} ksum;
static void kadd(ksum *k, double x)
{
    double t = k->s + x;
    if (fabs(k->s) >= fabs(x))
        k->c += (k->s - t) + x;
    else
        k->c += (x - t) + k->s;
    k->s = t;
}

typedef struct adj {
    uint32_t *start, *nb;
} adj;

static int cmp_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

/* Segment chains: walk from a towards b along mesh edges whose far vertex is on ab. */
static void check_chains(const char *name, const qtm_input *in, const qtm_mesh *m)
{
    size_t nv = m->nv, ne = m->ne;
    uint32_t *deg = calloc(nv + 1, sizeof *deg);
    uint32_t *nb = malloc(6 * ne * sizeof *nb);
    uint64_t *ek = malloc((m->nedges ? m->nedges : 1) * sizeof *ek);
    for (size_t t = 0; t < ne; t++)
        for (int e = 0; e < 3; e++)
            deg[m->elems[3 * t + e] + 1] += 2;
    for (size_t v = 0; v < nv; v++)
        deg[v + 1] += deg[v];
    uint32_t *fill = malloc((nv + 1) * sizeof *fill);
    memcpy(fill, deg, (nv + 1) * sizeof *fill);
    for (size_t t = 0; t < ne; t++)
        for (int e = 0; e < 3; e++) {
            uint32_t a = m->elems[3 * t + e], b = m->elems[3 * t + (e + 1) % 3];
            nb[fill[a]++] = b;
            nb[fill[b]++] = a;
        }
    for (size_t i = 0; i < m->nedges; i++) {
        uint32_t a = m->edges[2 * i], b = m->edges[2 * i + 1];
        if (a > b) {
            uint32_t t = a;
            a = b;
            b = t;
        }
        ek[i] = (uint64_t)a << 32 | b;
    }
    qsort(ek, m->nedges, sizeof *ek, cmp_u64);
    size_t bad = 0, missing_edge = 0, bad_marker = 0;
    for (size_t s = 0; s < in->nseg; s++) {
        uint32_t va = m->input_map[in->seg[2 * s]], vb = m->input_map[in->seg[2 * s + 1]];
        const double *A = m->coords + 2 * (size_t)va, *B = m->coords + 2 * (size_t)vb;
        double dx = B[0] - A[0], dy = B[1] - A[1], len2 = dx * dx + dy * dy, len = sqrt(len2);
        uint32_t cur = va;
        double tcur = 0;
        int steps = 0;
        while (cur != vb && steps < 1000000) {
            uint32_t best = UINT32_MAX;
            double bt = INFINITY;
            for (uint32_t k = deg[cur]; k < deg[cur + 1]; k++) {
                uint32_t w = nb[k];
                const double *P = m->coords + 2 * (size_t)w;
                double t = ((P[0] - A[0]) * dx + (P[1] - A[1]) * dy) / len2;
                double off = fabs((P[0] - A[0]) * dy - (P[1] - A[1]) * dx) / len;
                if (t > tcur && t <= 1 + 1e-12 && off <= 1e-12 * len && t < bt) {
                    bt = t;
                    best = w;
                }
            }
            if (best == UINT32_MAX)
                break;
            uint32_t a = cur < best ? cur : best, b = cur < best ? best : cur;
            uint64_t key = (uint64_t)a << 32 | b;
            uint64_t *hit = bsearch(&key, ek, m->nedges, sizeof *ek, cmp_u64);
            if (!hit)
                missing_edge++;
            else if (in->seg_marker && m->edge_marker[hit - ek] != in->seg_marker[s])
                bad_marker++;
            cur = best;
            tcur = bt;
            steps++;
        }
        if (cur != vb)
            bad++;
    }
    CHECK(bad == 0, "%s: %zu of %zu segments are not chains of mesh edges", name, bad, in->nseg);
    CHECK(missing_edge == 0, "%s: %zu chain edges missing from the edge list", name, missing_edge);
    CHECK(bad_marker == 0, "%s: %zu chain edges with the wrong marker", name, bad_marker);
    free(deg);
    free(nb);
    free(ek);
    free(fill);
}

/* expect: QTM_OK, or the refusal status with a substring of its message. */
static void run_input(const char *file, qtm_context *ctx, qtm_input *in, qtm_status expect, const char *msg_part,
                      int covers_box);

static void run_case(const char *dir, const char *file, qtm_status expect, const char *msg_part)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, file);
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_status st = qtm_io_read_poly(ctx, path, &in);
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
    qtm_pslg *g = NULL;
    st = qtm_pslg_build(ctx, in, covers_box ? 0 : QTM_PSLG_DOMAIN, &g);
    CHECK(st == QTM_OK, "%s: pslg", file);
    /* input vertices: unique points in order */
    double *ip = malloc(2 * m->n_input * sizeof *ip);
    for (size_t i = 0; i < in->n; i++) {
        uint32_t v = m->input_map[i];
        ip[2 * v] = in->pts[2 * i];
        ip[2 * v + 1] = in->pts[2 * i + 1];
    }
    for (size_t v = 0; v < m->n_input; v++)
        CHECK(m->coords[2 * v] == ip[2 * v] && m->coords[2 * v + 1] == ip[2 * v + 1], "%s: vertex %zu is not input %zu",
              file, v, v);
    qtm_check_report rep;
    CHECK(qtm_check_mesh(ctx, m, ip, m->n_input, &rep) == QTM_OK, "%s: check", file);
    CHECK(rep.valid, "%s: invalid mesh (inverted %zu, zero %zu, nonmanifold %zu, folded %zu, hanging %zu, overlap %d, "
                     "missing %zu, dup %zu)",
          file, rep.num_inverted, rep.num_zero_area, rep.num_nonmanifold_edges, rep.num_folded_edges, rep.num_hanging,
          rep.overlap, rep.num_missing_input, rep.num_duplicate_vertices);
    CHECK(rep.num_missing_input == 0, "%s: %zu input vertices missing", file, rep.num_missing_input);
    check_chains(file, in, m);
    ksum area = {0, 0};
    size_t outside = 0;
    double beta = g->min_angle_domain;
    const double pi = 3.14159265358979323846;
    double angmin = fmin(atan(1.0 / 3.0) * 180 / pi, beta);
    double amax = fmax(5.0, beta < 90 ? 1 / sin(beta * pi / 180) : 5.0);
    double worst_angle = 180, worst_aspect = 0;
    for (size_t t = 0; t < m->ne; t++) {
        const double *a = m->coords + 2 * (size_t)m->elems[3 * t], *b = m->coords + 2 * (size_t)m->elems[3 * t + 1],
                     *c = m->coords + 2 * (size_t)m->elems[3 * t + 2];
        double cen[2] = {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3};
        if (qtm_pslg_in_domain(g, cen) != 1)
            outside++;
        /* twice the area with error-free products, translated to a */
        double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - a[0], vy = c[1] - a[1];
        double p1 = ux * vy, p2 = uy * vx;
        kadd(&area, p1);
        kadd(&area, fma(ux, vy, -p1));
        kadd(&area, -p2);
        kadd(&area, -fma(uy, vx, -p2));
        double ang[3];
        qtm_tri_angles(a, b, c, ang);
        worst_angle = fmin(worst_angle, fmin(ang[0], fmin(ang[1], ang[2])));
        worst_aspect = fmax(worst_aspect, qtm_tri_aspect(a, b, c));
    }
    double A = 0.5 * (area.s + area.c), want = g->domain_area;
    if (covers_box) {
        double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
        for (size_t v = 0; v < m->nv; v++) {
            x0 = fmin(x0, m->coords[2 * v]);
            x1 = fmax(x1, m->coords[2 * v]);
            y0 = fmin(y0, m->coords[2 * v + 1]);
            y1 = fmax(y1, m->coords[2 * v + 1]);
        }
        want = (x1 - x0) * (y1 - y0);
    }
    CHECK(outside == 0, "%s: %zu triangles outside the domain", file, outside);
    CHECK(fabs(A - want) <= 1e-12 * want, "%s: area %.17g, domain %.17g", file, A, want);
    CHECK(worst_angle >= angmin - 1e-9, "%s: min angle %.6g < %.6g", file, worst_angle, angmin);
    CHECK(worst_aspect <= amax * (1 + 1e-9), "%s: max aspect %.6g > %.6g", file, worst_aspect, amax);
    if (in->nregion)
        CHECK(m->elem_attr != NULL, "%s: no region attributes", file);
    if (m->elem_attr)
        for (size_t t = 0; t < m->ne; t++) {
            const double *a = m->coords + 2 * (size_t)m->elems[3 * t], *b = m->coords + 2 * (size_t)m->elems[3 * t + 1],
                         *c = m->coords + 2 * (size_t)m->elems[3 * t + 2];
            double cen[2] = {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3}, attr = 0;
            qtm_pslg_region(g, cen, &attr, NULL);
            if (m->elem_attr[t] != (int32_t)lround(attr)) {
                CHECK(0, "%s: triangle %zu has attribute %d, its face %g", file, t, m->elem_attr[t], attr);
                break;
            }
        }
    printf("%-24s %8zu vertices %8zu triangles (%.2f per input vertex)  min angle %.2f  max aspect %.3f  (beta %.2f)\n",
           file, m->nv, m->ne, (double)m->ne / (double)m->n_input, worst_angle, worst_aspect, beta);
    free(ip);
    qtm_pslg_free(g);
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

static uint64_t rng_state = 12345;
static double urand(void)
{
    uint64_t z = (rng_state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return (double)((z ^ (z >> 31)) >> 11) * 0x1p-53;
}

/* Random star-shaped polygons (10-40 vertices, radii 0.5-1: many acute angles) with a
 * square hole: each is meshed and checked, or refused as "not supported yet"; at
 * least 80% must be meshed (docs/theorem6-8.md gives the measured rate). */
static void random_cases(int count)
{
    int ok = 0;
    for (int c = 0; c < count; c++) {
        int n = 10 + (int)(urand() * 31);
        double pts[2 * 44], ang[40];
        uint32_t seg[2 * 44];
        for (int i = 0; i < n; i++)
            ang[i] = urand() * 2 * 3.14159265358979323846;
        for (int i = 1; i < n; i++) /* insertion sort */
            for (int j = i; j > 0 && ang[j] < ang[j - 1]; j--) {
                double t = ang[j];
                ang[j] = ang[j - 1];
                ang[j - 1] = t;
            }
        for (int i = 0; i < n; i++) {
            double r = 0.5 + 0.5 * urand();
            pts[2 * i] = r * cos(ang[i]);
            pts[2 * i + 1] = r * sin(ang[i]);
            seg[2 * i] = (uint32_t)i;
            seg[2 * i + 1] = (uint32_t)((i + 1) % n);
        }
        double h = 0.02 + 0.06 * urand(), cx = 0.1 * urand() - 0.05, cy = 0.1 * urand() - 0.05;
        const double sq[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (int k = 0; k < 4; k++) {
            pts[2 * (n + k)] = cx + h * sq[k][0];
            pts[2 * (n + k) + 1] = cy + h * sq[k][1];
            seg[2 * (n + k)] = (uint32_t)(n + k);
            seg[2 * (n + k) + 1] = (uint32_t)(n + (k + 1) % 4);
        }
        double hole[2] = {cx, cy};
        qtm_context *ctx = qtm_context_new();
        qtm_input *in = NULL;
        CHECK(qtm_input_new(ctx, 2, &in) == QTM_OK, "input");
        CHECK(qtm_input_add_points(ctx, in, (size_t)n + 4, pts) == QTM_OK, "points");
        CHECK(qtm_input_add_segments(ctx, in, (size_t)n + 4, seg, NULL) == QTM_OK, "segments");
        CHECK(qtm_input_add_holes(ctx, in, 1, hole) == QTM_OK, "hole");
        qtm_mesh *m = NULL;
        qtm_status st = qtm_generate(ctx, in, NULL, &m);
        qtm_mesh_free(m);
        char name[64];
        snprintf(name, sizeof name, "random star %d (%d vertices)", c, n);
        if (st == QTM_OK) {
            ok++;
            run_input(name, ctx, in, QTM_OK, NULL, 0);
        } else {
            CHECK(st == QTM_ERR_INPUT && strstr(qtm_context_message(ctx), "not supported yet"), "%s: %d %s", name,
                  (int)st, qtm_context_message(ctx));
            printf("%-24s refused: %.120s\n", name, qtm_context_message(ctx));
            qtm_input_free(in);
            qtm_context_free(ctx);
        }
    }
    printf("random stars: %d of %d meshed\n", ok, count);
    CHECK(ok * 10 >= count * 8, "only %d of %d random stars meshed", ok, count);
}

/* A 5-degree wedge whose one leg is an interface (both sides inside): the corner cut
 * is not made there, so it is refused. */
static void interface_wedge_case(void)
{
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    const double pts[] = {0, 0, 1, 0, 1, 1, 0, 1, 1, 0.087488663525924};
    const uint32_t seg[] = {0, 1, 1, 4, 4, 2, 2, 3, 3, 0, 0, 4};
    CHECK(qtm_input_new(ctx, 2, &in) == QTM_OK, "input");
    CHECK(qtm_input_add_points(ctx, in, 5, pts) == QTM_OK, "points");
    CHECK(qtm_input_add_segments(ctx, in, 6, seg, NULL) == QTM_OK, "segments");
    run_input("interface wedge 5 deg", ctx, in, QTM_ERR_INPUT, "a leg on an interface is not supported yet", 0);
}

/* Options: --max-vertices is honoured, --max-size and nonobtuse are refused. */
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
    opt.max_size = 0.1;
    CHECK(qtm_generate(ctx, in, &opt, &m) == QTM_ERR_USAGE && !m, "max_size: %s", qtm_context_message(ctx));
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

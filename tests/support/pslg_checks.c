/* Shared checks for meshes of polygonal domains: see pslg_checks.h. */
#include "pslg_checks.h"
#include "mesh_asserts.h"
#include "core.h"
#include "check/mesh_check.h"
#include "geom/tri_quality.h"
#include "io/poly_reader.h"
#include "pslg/pslg.h"
#include "pslg/split_segments.h"
#include "test_check.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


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
    uint64_t *ek = malloc(2 * (m->nedges ? m->nedges : 1) * sizeof *ek); /* (key, edge index) */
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
        ek[2 * i] = (uint64_t)a << 32 | b;
        ek[2 * i + 1] = i;
    }
    qsort(ek, m->nedges, 2 * sizeof *ek, cmp_u64);
    size_t bad = 0, missing_edge = 0, bad_marker = 0;
    for (size_t s = 0; s < in->nseg; s++) {
        uint32_t va = m->input_map[in->seg[2 * s]], vb = m->input_map[in->seg[2 * s + 1]];
        const double *A = m->coords + 2 * (size_t)va, *B = m->coords + 2 * (size_t)vb;
        double dx = B[0] - A[0], dy = B[1] - A[1], len2 = dx * dx + dy * dy, len = sqrt(len2);
        /* chain vertices are points of the segment rounded to doubles: a few ulps of the
         * coordinates off it, which is more than 1e-12 of a segment shorter than ~1e-4 */
        double mag = fmax(fmax(fabs(A[0]), fabs(A[1])), fmax(fabs(B[0]), fabs(B[1])));
        double tol = 1e-12 * len + 8 * 0x1p-52 * mag;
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
                if (t > tcur && t <= 1 + 1e-12 && off <= tol && t < bt) {
                    bt = t;
                    best = w;
                }
            }
            if (best == UINT32_MAX)
                break;
            uint32_t a = cur < best ? cur : best, b = cur < best ? best : cur;
            uint64_t key = (uint64_t)a << 32 | b;
            uint64_t *hit = bsearch(&key, ek, m->nedges, 2 * sizeof *ek, cmp_u64);
            /* Triangle's convention: marker 0 on the domain boundary (an edge in one
             * triangle) becomes 1 */
            int ntri = 0;
            for (uint32_t k = deg[cur]; k < deg[cur + 1]; k++)
                ntri += nb[k] == best;
            int32_t want = in->seg_marker ? in->seg_marker[s] : 0;
            if (want == 0 && ntri == 1)
                want = 1;
            if (!hit)
                missing_edge++;
            else if (in->seg_marker && m->edge_marker[hit[1]] != want)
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

int tpc_check_pslg_mesh(const char *name, qtm_context *ctx, const qtm_input *in, const qtm_mesh *m,
                        int covers_box, double max_size, tpc_stats *st_out)
{
    /* the domain (faces, area, smallest angle) of the input with its segments split at
     * the vertices on them, as qtm_generate meshes it; the chains below are checked
     * against the user's own segments */
    qtm_split_input sp;
    qtm_pslg *g = NULL;
    qtm_status st = qtm_pslg_split_at_vertices(ctx, in, &sp);
    if (st == QTM_OK)
        st = qtm_pslg_build(ctx, &sp.view, covers_box ? 0 : QTM_PSLG_DOMAIN, &g);
    qtm_pslg_split_free(&sp);
    CHECK(st == QTM_OK, "%s: pslg", name);
    if (st != QTM_OK) {
        int f = failures;
        failures = 0;
        return f;
    }
    /* input vertices: unique points in order */
    double *ip = malloc(2 * m->n_input * sizeof *ip);
    for (size_t i = 0; i < in->n; i++) {
        uint32_t v = m->input_map[i];
        ip[2 * v] = in->pts[2 * i];
        ip[2 * v + 1] = in->pts[2 * i + 1];
    }
    for (size_t v = 0; v < m->n_input; v++)
        CHECK(m->coords[2 * v] == ip[2 * v] && m->coords[2 * v + 1] == ip[2 * v + 1], "%s: vertex %zu is not input %zu",
              name, v, v);
    qtm_check_report rep;
    CHECK(qtm_check_mesh_points(ctx, m, ip, m->n_input, &rep) == QTM_OK, "%s: check", name);
    CHECK(rep.valid, "%s: invalid mesh (inverted %zu, zero %zu, nonmanifold %zu, folded %zu, hanging %zu, overlap %d, "
                     "missing %zu, dup %zu)",
          name, rep.num_inverted, rep.num_zero_area, rep.num_nonmanifold_edges, rep.num_folded_edges, rep.num_hanging,
          rep.overlap, rep.num_missing_input, rep.num_duplicate_vertices);
    CHECK(rep.num_missing_input == 0, "%s: %zu input vertices missing", name, rep.num_missing_input);
    check_chains(name, in, m);
    tma_ksum area = {0, 0};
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
        tma_kadd_cross(&area, b[0] - a[0], b[1] - a[1], c[0] - a[0], c[1] - a[1]);
        double ang[3];
        qtm_tri_angles(a, b, c, ang);
        worst_angle = fmin(worst_angle, fmin(ang[0], fmin(ang[1], ang[2])));
        worst_aspect = fmax(worst_aspect, qtm_tri_aspect(a, b, c));
    }
    double A = 0.5 * tma_ksum_value(&area), want = covers_box ? tma_bbox_area(m) : g->domain_area;
    CHECK(outside == 0, "%s: %zu triangles outside the domain", name, outside);
    CHECK(fabs(A - want) <= 1e-12 * want, "%s: area %.17g, domain %.17g", name, A, want);
    CHECK(worst_angle >= angmin - 1e-9, "%s: min angle %.6g < %.6g", name, worst_angle, angmin);
    CHECK(worst_aspect <= amax * (1 + 1e-9), "%s: max aspect %.6g > %.6g", name, worst_aspect, amax);
    if (in->nregion)
        CHECK(m->elem_attr != NULL, "%s: no region attributes", name);
    if (m->elem_attr)
        for (size_t t = 0; t < m->ne; t++) {
            const double *a = m->coords + 2 * (size_t)m->elems[3 * t], *b = m->coords + 2 * (size_t)m->elems[3 * t + 1],
                         *c = m->coords + 2 * (size_t)m->elems[3 * t + 2];
            double cen[2] = {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3}, attr = 0;
            qtm_pslg_region(g, cen, &attr, NULL);
            if (m->elem_attr[t] != attr) {
                CHECK(0, "%s: triangle %zu has attribute %.17g, its face %.17g", name, t, m->elem_attr[t], attr);
                break;
            }
        }
    /* size field: longest edge, and area against the triangle's region bound */
    double max_edge = 0, max_frac = 0;
    size_t nbounded = 0, too_long = 0, too_big = 0;
    for (size_t t = 0; t < m->ne; t++) {
        const double *a = m->coords + 2 * (size_t)m->elems[3 * t], *b = m->coords + 2 * (size_t)m->elems[3 * t + 1],
                     *c = m->coords + 2 * (size_t)m->elems[3 * t + 2];
        double e = fmax(hypot(b[0] - a[0], b[1] - a[1]), fmax(hypot(c[0] - b[0], c[1] - b[1]), hypot(a[0] - c[0], a[1] - c[1])));
        max_edge = fmax(max_edge, e);
        too_long += max_size > 0 && !(e <= max_size * (1 + 1e-12));
        double cen[2] = {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3}, marea = 0;
        qtm_pslg_region(g, cen, NULL, &marea);
        if (marea > 0) {
            double ar = 0.5 * fabs(qtm_tri_area2(a, b, c));
            nbounded++;
            max_frac = fmax(max_frac, ar / marea);
            too_big += !(ar <= marea * (1 + 1e-12));
        }
    }
    CHECK(too_long == 0, "%s: %zu triangles have an edge longer than %g (longest %.17g)", name, too_long, max_size,
          max_edge);
    CHECK(too_big == 0, "%s: %zu triangles exceed their region's max area (worst %.6g of it)", name, too_big, max_frac);
    if (st_out) {
        st_out->nv = m->nv;
        st_out->nt = m->ne;
        st_out->n_input = m->n_input;
        st_out->beta = beta;
        st_out->min_angle = worst_angle;
        st_out->max_aspect = worst_aspect;
        st_out->max_edge = max_edge;
        st_out->max_area_frac = max_frac;
        st_out->n_area_bounded = nbounded;
    }
    free(ip);
    qtm_pslg_free(g);
    int f = failures;
    failures = 0;
    return f;
}

void tpc_sorted_angles(uint64_t *rs, int n, double *ang)
{
    for (int i = 0; i < n; i++)
        ang[i] = test_urand_state(rs) * 2 * 3.14159265358979323846;
    for (int i = 1; i < n; i++) /* insertion sort */
        for (int j = i; j > 0 && ang[j] < ang[j - 1]; j--) {
            double t = ang[j];
            ang[j] = ang[j - 1];
            ang[j - 1] = t;
        }
}

qtm_status tpc_read_poly(qtm_context *ctx, const char *dir, const char *file, qtm_input **in)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, file);
    return qtm_io_read_poly(ctx, path, in);
}

qtm_input *tpc_random_star(qtm_context *ctx, uint64_t *rs, int nspread, int random_hole, int *nv)
{
    int n = 10 + (int)(test_urand_state(rs) * nspread);
    double *pts = malloc(2 * (size_t)(n + 4) * sizeof *pts), *ang = malloc((size_t)n * sizeof *ang);
    uint32_t *seg = malloc(2 * (size_t)(n + 4) * sizeof *seg);
    qtm_input *in = NULL;
    if (!pts || !ang || !seg)
        goto done;
    tpc_sorted_angles(rs, n, ang);
    for (int i = 0; i < n; i++) {
        double r = 0.5 + 0.5 * test_urand_state(rs);
        pts[2 * i] = r * cos(ang[i]);
        pts[2 * i + 1] = r * sin(ang[i]);
        seg[2 * i] = (uint32_t)i;
        seg[2 * i + 1] = (uint32_t)((i + 1) % n);
    }
    double h = 0.05, hole[2] = {0, 0};
    if (random_hole) {
        h = 0.02 + 0.06 * test_urand_state(rs);
        hole[0] = 0.1 * test_urand_state(rs) - 0.05;
        hole[1] = 0.1 * test_urand_state(rs) - 0.05;
    }
    const double sq[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int k = 0; k < 4; k++) {
        pts[2 * (n + k)] = hole[0] + h * sq[k][0];
        pts[2 * (n + k) + 1] = hole[1] + h * sq[k][1];
        seg[2 * (n + k)] = (uint32_t)(n + k);
        seg[2 * (n + k) + 1] = (uint32_t)(n + (k + 1) % 4);
    }
    if (qtm_input_new(ctx, 2, &in) != QTM_OK || qtm_input_add_points(ctx, in, (size_t)n + 4, pts) != QTM_OK ||
        qtm_input_add_segments(ctx, in, (size_t)n + 4, seg, NULL) != QTM_OK ||
        qtm_input_add_holes(ctx, in, 1, hole) != QTM_OK) {
        qtm_input_free(in);
        in = NULL;
    }
done:
    free(pts);
    free(ang);
    free(seg);
    *nv = n;
    return in;
}

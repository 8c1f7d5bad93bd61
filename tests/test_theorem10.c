/* Theorem 10 in 3D (issue 13 item 3): on inputs whose plain Delaunay tetrahedralization
 * is quadratic (points on two skew lines, points on the moment curve (t, t^2, t^3)),
 *  - the plain Delaunay of X grows like n^2 (tetrahedra per point grow linearly in n,
 *    asserted > 2.5x over a 4x range),
 *  - Theorem 10's Y (X and the warped octree's corners) has O(n) points and its
 *    Delaunay tetrahedralization O(n) tetrahedra (per point flat within 1.5x while n
 *    grows 4x),
 *  - that tetrahedralization is a valid mesh of the root box (the tetrahedral checker),
 *    has every input point bit-exact, and is Delaunay: across every interior face the
 *    opposite vertex is not inside the circumsphere (locally Delaunay, hence Delaunay;
 *    asserted for all but 1 in 10 000 faces, the count printed),
 *    up to the tie-breaking perturbation of src/mesh3d/delaunay_qhull.c (at most 1e-2 of
 *    a point's squared nearest-neighbour distance in the lifting: the tolerance is 0.1
 *    of the largest such square among the five points involved). */
#include "check/tet_check.h"
#include "core.h"
#include "geom/nearest.h"
#include "mesh3d/delaunay_qhull.h"
#include "mesh3d/theorem10.h"
#include "qtmesh_check.h"
#include "test_check.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static double *skew_lines(size_t n)
{
    double *p = malloc(3 * n * sizeof *p);
    for (size_t i = 0; i < n; i++) {
        double t = (double)(i / 2) / (double)(n / 2);
        double q[3] = {t, 0.0, 0.0};
        if (i & 1)
            q[0] = 0.5, q[1] = t, q[2] = 1.0;
        memcpy(p + 3 * i, q, sizeof q);
    }
    return p;
}

static double *moment_curve(size_t n)
{
    double *p = malloc(3 * n * sizeof *p);
    for (size_t i = 0; i < n; i++) {
        double t = (double)(i + 1) / (double)n;
        p[3 * i] = t, p[3 * i + 1] = t * t, p[3 * i + 2] = t * t * t;
    }
    return p;
}

static size_t plain_delaunay(size_t n, const double *p)
{
    qtm_context *ctx = qtm_context_new();
    double *nn2 = malloc(n * sizeof *nn2);
    EXPECT(qtm_nearest_neighbours(3, n, p, nn2, NULL) == 0);
    uint32_t *t = NULL;
    size_t nt = 0, nflat = 0;
    qtm_status st = qtm__delaunay3(ctx, n, p, nn2, &t, &nt, &nflat);
    CHECK(st == QTM_OK, "plain Delaunay: %s", qtm_context_message(ctx));
    free(t);
    free(nn2);
    qtm_context_free(ctx);
    return nt + nflat;
}

typedef struct fkey {
    uint32_t v[3];
    uint32_t tet, opp;
} fkey;

static int cmp_fkey(const void *a, const void *b)
{
    const fkey *x = a, *y = b;
    for (int k = 0; k < 3; k++)
        if (x->v[k] != y->v[k])
            return x->v[k] < y->v[k] ? -1 : 1;
    return 0;
}

/* circumcentre of a tetrahedron (long double) */
static void circumcentre(const double *a, const double *b, const double *c, const double *d, long double o[3])
{
    long double u[3], v[3], w[3];
    for (int k = 0; k < 3; k++)
        u[k] = (long double)b[k] - a[k], v[k] = (long double)c[k] - a[k], w[k] = (long double)d[k] - a[k];
    long double uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2], vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2],
                ww = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
    long double vw[3] = {v[1] * w[2] - v[2] * w[1], v[2] * w[0] - v[0] * w[2], v[0] * w[1] - v[1] * w[0]};
    long double wu[3] = {w[1] * u[2] - w[2] * u[1], w[2] * u[0] - w[0] * u[2], w[0] * u[1] - w[1] * u[0]};
    long double uv[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    long double det = 2 * (u[0] * vw[0] + u[1] * vw[1] + u[2] * vw[2]);
    for (int k = 0; k < 3; k++)
        o[k] = a[k] + (uu * vw[k] + vv * wu[k] + ww * uv[k]) / det;
}

/* interior faces whose opposite vertex is inside the other tet's circumsphere */
static size_t delaunay_violations(const qtm_mesh *m)
{
    double *nn2 = malloc(m->nv * sizeof *nn2);
    EXPECT(qtm_nearest_neighbours(3, m->nv, m->coords, nn2, NULL) == 0);
    static const int opp[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
    fkey *f = malloc(4 * m->ne * sizeof *f);
    for (size_t t = 0; t < m->ne; t++)
        for (int i = 0; i < 4; i++) {
            fkey *g = &f[4 * t + (size_t)i];
            for (int k = 0; k < 3; k++)
                g->v[k] = m->elems[4 * t + (size_t)opp[i][k]];
            for (int a = 0; a < 2; a++)
                for (int b = 0; b < 2 - a; b++)
                    if (g->v[b] > g->v[b + 1]) {
                        uint32_t x = g->v[b];
                        g->v[b] = g->v[b + 1], g->v[b + 1] = x;
                    }
            g->tet = (uint32_t)t;
            g->opp = m->elems[4 * t + (size_t)i];
        }
    qsort(f, 4 * m->ne, sizeof *f, cmp_fkey);
    size_t bad = 0;
    for (size_t i = 0; i + 1 < 4 * m->ne; i++) {
        if (cmp_fkey(&f[i], &f[i + 1]) != 0)
            continue;
        for (int side = 0; side < 2; side++) {
            const fkey *me = &f[i + (size_t)side], *other = &f[i + 1 - (size_t)side];
            const uint32_t *t = m->elems + 4 * (size_t)me->tet;
            const double *p[4];
            for (int k = 0; k < 4; k++)
                p[k] = m->coords + 3 * (size_t)t[k];
            long double o[3];
            circumcentre(p[0], p[1], p[2], p[3], o);
            long double r2 = 0, d2 = 0, smax = nn2[other->opp];
            for (int k = 0; k < 3; k++) {
                long double x = p[0][k] - o[k], y = m->coords[3 * (size_t)other->opp + (size_t)k] - o[k];
                r2 += x * x, d2 += y * y;
            }
            for (int a = 0; a < 4; a++)
                smax = nn2[t[a]] > smax ? nn2[t[a]] : smax;
            if (d2 < r2 - 0.1L * smax)
                bad++;
        }
        i++;
    }
    free(f);
    free(nn2);
    return bad;
}

static double ours(const char *name, size_t n, const double *p)
{
    qtm_context *ctx = qtm_context_new();
    qtm_options opt;
    qtm_options_init(&opt);
    qtm_mesh *m = NULL;
    qtm_status st = qtm_mesh_theorem10(ctx, n, p, &opt, &m);
    if (st != QTM_OK) {
        CHECK(0, "%s n=%zu: %s", name, n, qtm_context_message(ctx));
        qtm_context_free(ctx);
        return 0;
    }
    qtm_check_report rep;
    qtm_check_report_init(&rep);
    EXPECT(qtm_check_tets(ctx, m, p, n, &rep) == QTM_OK);
    CHECK(rep.valid && rep.num_missing_input == 0, "%s n=%zu: not a valid mesh with the input", name, n);
    for (size_t i = 0; i < 3 * n; i++)
        if (memcmp(&m->coords[i], &p[i], sizeof(double))) {
            CHECK(0, "%s: input coordinate %zu changed", name, i);
            break;
        }
    /* near-ties broken by the perturbation may exceed the tolerance on a few faces
     * (measured: 0 on the skew lines, 2 of ~290 000 interior faces on the moment curve) */
    size_t bad = delaunay_violations(m);
    CHECK(bad <= rep.num_faces / 10000, "%s n=%zu: %zu of %zu faces not locally Delaunay", name, n, bad, rep.num_faces);
    printf("%-14s n=%4zu  |Y| = %6zu (%.1f per point)  tetrahedra %7zu (%.1f per point)  boundary faces %zu  %s, "
           "%zu of %zu faces not locally Delaunay beyond the tolerance\n",
           name, n, m->nv, (double)m->nv / (double)n, m->ne, (double)m->ne / (double)n, rep.num_boundary_faces,
           rep.valid ? "valid" : "INVALID", bad, rep.num_faces);
    double per = (double)m->ne / (double)n;
    qtm_mesh_free(m);
    qtm_context_free(ctx);
    return per;
}

int main(void)
{
    /* the moment curve stops at 200: at 400 qhull leaves flat tetrahedra inside, which
     * qtm_mesh_theorem10 refuses (docs/theorem10.md, "Limits") */
    static const size_t size_by_kind[2][3] = {{100, 200, 400}, {50, 100, 200}};
    for (int kind = 0; kind < 2; kind++) {
        const char *name = kind ? "moment curve" : "skew lines";
        const size_t *sizes = size_by_kind[kind];
        double per_ours[3], per_plain[3];
        for (int k = 0; k < 3; k++) {
            double *p = kind ? moment_curve(sizes[k]) : skew_lines(sizes[k]);
            size_t plain = plain_delaunay(sizes[k], p);
            per_plain[k] = (double)plain / (double)sizes[k];
            printf("%-14s n=%4zu  plain Delaunay of X: %7zu tetrahedra (%.1f per point)\n", name, sizes[k], plain,
                   per_plain[k]);
            per_ours[k] = ours(name, sizes[k], p);
            free(p);
        }
        /* quadratic: per point grows ~4x over the 4x range (asserted > 2.5x); ours flat */
        CHECK(per_plain[2] > 2.5 * per_plain[0], "%s: plain Delaunay per point %.1f -> %.1f is not growing", name,
              per_plain[0], per_plain[2]);
        CHECK(per_ours[2] < 1.5 * per_ours[0] && per_ours[2] > per_ours[0] / 1.5,
              "%s: Theorem 10 per point %.1f -> %.1f is not flat", name, per_ours[0], per_ours[2]);
    }
    if (failures) {
        printf("test_theorem10: %d failure(s)\n", failures);
        return 1;
    }
    printf("test_theorem10: ok\n");
    return 0;
}

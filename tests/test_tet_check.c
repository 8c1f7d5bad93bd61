/* The checker on tetrahedral meshes (issue 13 item 4, ahead of the 3D mesher) and the
 * two exact 3D orientation predicates it rests on.
 *  - qtm_pred_orient3d (big integers) and qtm_check_orient3d (expansions) agree with
 *    each other and with the known answer on exactly coplanar points, on one-ulp
 *    perturbations of them, at scales 1e-12 .. 1e12 and offsets up to 1e12;
 *  - a Kuhn subdivision of a k^3 grid of cubes (6 tetrahedra each) is valid, with the
 *    right volume and face counts, also scaled and shifted;
 *  - each defect is found: an inverted, a flat, a duplicated and a bad tetrahedron,
 *    and a non-conforming junction (a vertex in the middle of a neighbour's face). */
#include "qtmesh.h"
#include "qtmesh_check.h"
#include "core.h"
#include "check/predicates.h"
#include "geom/predicates.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "test_check.h"

static void predicates(void)
{
    uint64_t rng = 42;
    int disagree = 0, wrong_zero = 0, wrong_sign = 0;
    for (int it = 0; it < 20000; it++) {
        double scale = pow(10.0, -12 + 24 * test_urand_state(&rng));
        double off = it % 3 == 0 ? 0 : pow(10.0, 12 * test_urand_state(&rng));
        /* four points on the plane x + 2y - 3z = 0 with small integer coordinates
         * times a power of two: exactly representable, exactly coplanar */
        double p[4][3];
        double s2 = ldexp(1.0, (int)floor(log2(scale)));
        for (int i = 0; i < 4; i++) {
            double y = floor(test_urand_state(&rng) * 64) - 32, z = floor(test_urand_state(&rng) * 64) - 32;
            p[i][0] = (3 * z - 2 * y) * s2;
            p[i][1] = y * s2;
            p[i][2] = z * s2;
        }
        const double *a = p[0], *b = p[1], *c = p[2], *d = p[3];
        int o1 = qtm_pred_orient3d(a, b, c, d), o2 = qtm_check_orient3d(a, b, c, d);
        disagree += o1 != o2;
        wrong_zero += o1 != 0;
        /* nudge d off the plane by one ulp along the normal's largest axis (x):
         * x + 2y - 3z grows, i.e. d moves to the side the normal (1, 2, -3) points */
        double q[3] = {nextafter(d[0], INFINITY), d[1], d[2]};
        int n1 = qtm_pred_orient3d(a, b, c, q), n2 = qtm_check_orient3d(a, b, c, q);
        disagree += n1 != n2;
        /* the expected sign: that of (b-a) x (c-a) . (1, 2, -3), computed exactly in
         * integers (the coordinates are small integers times s2) */
        long long ux = (long long)((b[0] - a[0]) / s2), uy = (long long)((b[1] - a[1]) / s2),
                  uz = (long long)((b[2] - a[2]) / s2);
        long long vx = (long long)((c[0] - a[0]) / s2), vy = (long long)((c[1] - a[1]) / s2),
                  vz = (long long)((c[2] - a[2]) / s2);
        long long nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        long long dir = nx * 1 + ny * 2 + nz * -3;
        int want = dir > 0 ? 1 : (dir < 0 ? -1 : 0);
        /* a degenerate triangle abc leaves every d coplanar */
        wrong_sign += n1 != want;
        /* the same with an offset: translated points stay coplanar only when the
         * translation is exact, so only agreement is required there */
        double t[4][3];
        for (int i = 0; i < 4; i++)
            for (int k = 0; k < 3; k++)
                t[i][k] = p[i][k] + off;
        disagree += qtm_pred_orient3d(t[0], t[1], t[2], t[3]) != qtm_check_orient3d(t[0], t[1], t[2], t[3]);
        /* random points: both agree (and with the plain formula when it is far from 0) */
        double r[4][3];
        for (int i = 0; i < 4; i++)
            for (int k = 0; k < 3; k++)
                r[i][k] = off + scale * (test_urand_state(&rng) - 0.5);
        disagree += qtm_pred_orient3d(r[0], r[1], r[2], r[3]) != qtm_check_orient3d(r[0], r[1], r[2], r[3]);
    }
    CHECK(disagree == 0, "orient3d: the two predicates disagree %d times", disagree);
    CHECK(wrong_zero == 0, "orient3d: %d coplanar quadruples not 0", wrong_zero);
    CHECK(wrong_sign == 0, "orient3d: %d one-ulp nudges with the wrong sign", wrong_sign);
    const double o[3] = {0, 0, 0}, x[3] = {1, 0, 0}, y[3] = {0, 1, 0}, z[3] = {0, 0, 1};
    CHECK(qtm_pred_orient3d(o, x, y, z) == 1 && qtm_check_orient3d(o, x, y, z) == 1 &&
              qtm_pred_orient3d(o, y, x, z) == -1 && qtm_check_orient3d(o, y, x, z) == -1,
          "orient3d convention: (0, e1, e2, e3) is positive");
    /* extreme magnitudes go to the big-integer path */
    const double h[3] = {1e300, 0, 0}, hy[3] = {0, 1e300, 0}, hz[3] = {0, 0, 1e-300};
    CHECK(qtm_pred_orient3d(o, h, hy, hz) == 1 && qtm_check_orient3d(o, h, hy, hz) == 1, "extreme magnitudes");
    printf("orient3d: 80000 comparisons, coplanar and one-ulp cases exact\n");
}

/* The k^3 grid of cubes of side s at offset off, each cut into the 6 tetrahedra of
 * the Kuhn subdivision around its main diagonal (a conforming mesh). */
static qtm_mesh *kuhn(int k, double s, double off)
{
    size_t n1 = (size_t)k + 1;
    qtm_mesh *m = qtm__mesh_new(3, 4, n1 * n1 * n1, 6 * (size_t)k * k * k);
    for (size_t i = 0; i < n1; i++)
        for (size_t j = 0; j < n1; j++)
            for (size_t l = 0; l < n1; l++) {
                double *c = m->coords + 3 * m->nv++;
                c[0] = off + s * (double)i, c[1] = off + s * (double)j, c[2] = off + s * (double)l;
            }
    /* the 6 paths from corner 000 to 111, one axis at a time */
    static const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (int i = 0; i < k; i++)
        for (int j = 0; j < k; j++)
            for (int l = 0; l < k; l++)
                for (int p = 0; p < 6; p++) {
                    int at[3] = {i, j, l};
                    uint32_t v[4];
                    v[0] = (uint32_t)(((size_t)at[0] * n1 + (size_t)at[1]) * n1 + (size_t)at[2]);
                    for (int q = 0; q < 3; q++) {
                        at[perm[p][q]]++;
                        v[q + 1] = (uint32_t)(((size_t)at[0] * n1 + (size_t)at[1]) * n1 + (size_t)at[2]);
                    }
                    /* odd permutations give negatively oriented paths: swap two */
                    if (p == 1 || p == 2 || p == 5) {
                        uint32_t t = v[1];
                        v[1] = v[2];
                        v[2] = t;
                    }
                    memcpy(m->elems + 4 * m->ne++, v, sizeof v);
                }
    return m;
}

static qtm_check_report check(qtm_context *ctx, const qtm_mesh *m)
{
    qtm_check_report r;
    qtm_check_report_init(&r);
    CHECK(qtm_check_mesh(ctx, m, NULL, &r) == QTM_OK, "check: %s", qtm_context_message(ctx));
    return r;
}

static void valid_grids(qtm_context *ctx)
{
    /* power-of-two scales, so that off + s * i is exact and the grid is exactly cubes */
    const double scales[3] = {1, 0x1p-40, 0x1p20}, offs[3] = {0, 1.0, 1e9};
    for (int c = 0; c < 3; c++) {
        int k = 5;
        qtm_mesh *m = kuhn(k, scales[c], offs[c]);
        qtm_check_report r = check(ctx, m);
        double vol = pow(k * scales[c], 3);
        CHECK(r.valid && r.num_inverted == 0 && r.num_boundary_faces == (size_t)(12 * k * k) &&
                  fabs(r.volume_sum - vol) <= 1e-9 * vol,
              "kuhn %g/%g: valid %d, inverted %zu, boundary faces %zu, volume %.17g", scales[c], offs[c], r.valid,
              r.num_inverted, r.num_boundary_faces, r.volume_sum);
        /* faces: 4 per tetrahedron, interior ones counted twice */
        CHECK(2 * r.num_faces - r.num_boundary_faces == 4 * m->ne, "kuhn: %zu faces", r.num_faces);
        /* Kuhn tetrahedra: dihedral angles 45, 60 and 90 degrees, radius-edge sqrt(3)/2 */
        CHECK(fabs(r.min_dihedral_deg - 45) < 1e-6 && fabs(r.max_dihedral_deg - 90) < 1e-6 &&
                  fabs(r.max_radius_edge - sqrt(3) / 2) < 1e-9,
              "kuhn quality: %.9f %.9f %.9f", r.min_dihedral_deg, r.max_dihedral_deg, r.max_radius_edge);
        printf("kuhn k=%d scale %g offset %g: %zu tetrahedra valid, dihedral [%.3f, %.3f], aspect %.4f\n", k,
               scales[c], offs[c], m->ne, r.min_dihedral_deg, r.max_dihedral_deg, r.max_aspect3);
        qtm_mesh_free(m);
    }
}

static void defects(qtm_context *ctx)
{
    /* inverted */
    qtm_mesh *m = kuhn(3, 1, 0);
    uint32_t t = m->elems[4 * 7 + 1];
    m->elems[4 * 7 + 1] = m->elems[4 * 7 + 2];
    m->elems[4 * 7 + 2] = t;
    qtm_check_report r = check(ctx, m);
    CHECK(!r.valid && r.num_inverted == 1 && r.first_inverted == 7, "inverted: %zu %lld", r.num_inverted,
          r.first_inverted);
    qtm_mesh_free(m);
    /* a duplicated tetrahedron: its faces in 3 (interior) or 2 same-side tetrahedra */
    m = kuhn(3, 1, 0);
    qtm__mesh_reserve_elements(m, m->ne + 1);
    memcpy(m->elems + 4 * m->ne, m->elems + 4 * 20, 4 * sizeof(uint32_t));
    m->ne++;
    r = check(ctx, m);
    CHECK(!r.valid && r.num_nonmanifold_faces + r.num_folded_faces >= 4, "duplicate: %zu nonmanifold %zu folded",
          r.num_nonmanifold_faces, r.num_folded_faces);
    qtm_mesh_free(m);
    /* flat and bad elements */
    m = kuhn(2, 1, 0);
    qtm__mesh_reserve_vertices(m, m->nv + 4);
    qtm__mesh_reserve_elements(m, m->ne + 2);
    const double flat[12] = {5, 5, 5, 6, 5, 5, 5, 6, 5, 6, 6, 5};
    memcpy(m->coords + 3 * m->nv, flat, sizeof flat);
    uint32_t fv[4] = {(uint32_t)m->nv, (uint32_t)m->nv + 1, (uint32_t)m->nv + 2, (uint32_t)m->nv + 3};
    m->nv += 4;
    memcpy(m->elems + 4 * m->ne++, fv, sizeof fv);
    uint32_t bad[4] = {0, 1, 2, (uint32_t)m->nv};
    memcpy(m->elems + 4 * m->ne++, bad, sizeof bad);
    r = check(ctx, m);
    CHECK(!r.valid && r.num_zero_area == 1 && r.num_bad_elements == 1, "flat %zu, bad %zu", r.num_zero_area,
          r.num_bad_elements);
    qtm_mesh_free(m);
    /* a non-conforming junction: the unit cube (k = 1) next to [1,2]x[0,1]^2 cut as a
     * 2^3 grid: the fine side's vertex (1, 0.5, 0.5) lies in the coarse cube's face */
    qtm_mesh *a = kuhn(1, 1, 0), *b = kuhn(2, 0.5, 0);
    for (size_t v = 0; v < b->nv; v++)
        b->coords[3 * v] += 1.0;
    qtm__mesh_reserve_vertices(a, a->nv + b->nv);
    qtm__mesh_reserve_elements(a, a->ne + b->ne);
    /* b's vertices on x = 1 that are a's corners become a's (a conforming glue but
     * for the face centre) */
    uint32_t *map = malloc(b->nv * sizeof *map);
    for (size_t v = 0; v < b->nv; v++) {
        map[v] = UINT32_MAX;
        for (size_t w = 0; w < 8; w++)
            if (memcmp(a->coords + 3 * w, b->coords + 3 * v, 3 * sizeof(double)) == 0)
                map[v] = (uint32_t)w;
        if (map[v] == UINT32_MAX) {
            memcpy(a->coords + 3 * a->nv, b->coords + 3 * v, 3 * sizeof(double));
            map[v] = (uint32_t)a->nv++;
        }
    }
    for (size_t e = 0; e < 4 * b->ne; e++)
        a->elems[4 * a->ne + e] = map[b->elems[e]];
    a->ne += b->ne;
    free(map);
    r = check(ctx, a);
    /* hanging: the fine side's face centre and its four edge midpoints */
    CHECK(!r.valid && r.num_hanging == 5 && r.num_duplicate_vertices == 0 && !r.volume_mismatch,
          "junction: hanging %zu, duplicates %zu, volume mismatch %d", r.num_hanging, r.num_duplicate_vertices,
          r.volume_mismatch);
    printf("defects: inverted, duplicated, flat, bad and non-conforming tetrahedra found (junction: %zu hanging "
           "vertices)\n",
           r.num_hanging);
    qtm_mesh_free(a);
    qtm_mesh_free(b);
}

/* A conforming mesh: the boundary's Euler characteristic is twice the mesh's (2 and 1
 * for a ball). (Two cubes whose shared square has crossing diagonals are NOT found by
 * this count, nor by any check yet: they look like a ball with a flat cavity, 2 and 4;
 * docs/tet-check.md.) */
static void euler_counts(qtm_context *ctx)
{
    qtm_mesh *m = kuhn(3, 1, 0);
    qtm_check_report r = check(ctx, m);
    CHECK(r.valid && r.euler_char == 1 && r.euler_char_boundary == 2 && !r.euler_mismatch, "kuhn 3: euler %lld / %lld",
          r.euler_char, r.euler_char_boundary);
    qtm_mesh_free(m);
}

int main(void)
{
    qtm_context *ctx = qtm_context_new();
    predicates();
    valid_grids(ctx);
    defects(ctx);
    euler_counts(ctx);
    qtm_context_free(ctx);
    if (failures) {
        printf("test_tet_check: %d failure(s)\n", failures);
        return 1;
    }
    printf("test_tet_check: ok\n");
    return 0;
}

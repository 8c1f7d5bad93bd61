/* The mesh checker on hand-made meshes: each invalid kind must be found and counted,
 * and valid meshes (including a larger structured one) must pass. */
#include "check/mesh_check.h"
#include "check/predicates.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_check.h"

static qtm_mesh *make(size_t nv, const double *xy, size_t ne, const uint32_t *tri)
{
    qtm_mesh *m = qtm__mesh_new(2, 3, nv, ne);
    if (!m)
        exit(3);
    memcpy(m->coords, xy, nv * 2 * sizeof *xy);
    if (ne)
        memcpy(m->elems, tri, ne * 3 * sizeof *tri);
    m->nv = nv;
    m->ne = ne;
    return m;
}

static qtm_check_report run(qtm_context *ctx, qtm_mesh *m, const double *in, size_t nin)
{
    qtm_check_report r;
    qtm_status st = qtm_check_mesh_points(ctx, m, in, nin, &r);
    EXPECT(st == QTM_OK);
    qtm_mesh_free(m);
    return r;
}

static void test_square(qtm_context *ctx)
{
    const double xy[] = {0, 0, 1, 0, 1, 1, 0, 1};
    const uint32_t t[] = {0, 1, 2, 0, 2, 3};
    const double in[] = {0, 0, 1, 1};
    qtm_check_report r = run(ctx, make(4, xy, 2, t), in, 2);
    EXPECT(r.valid);
    EXPECT(r.num_edges == 5 && r.num_boundary_edges == 4);
    EXPECT(r.num_hanging == 0 && !r.overlap && r.num_winding_samples > 0);
    EXPECT(fabs(r.quality.area - 1.0) < 1e-15 && fabs(r.area_boundary - 1.0) < 1e-15);
    EXPECT(fabs(r.quality.max_aspect - 2.0) < 1e-14);
    EXPECT(fabs(r.quality.max_angle_deg - 90.0) < 1e-12);
    EXPECT(fabs(r.quality.min_angle_deg - 45.0) < 1e-12);
    EXPECT(r.quality.num_right == 2 && r.quality.num_obtuse == 0);
    EXPECT(r.quality.angle_hist[4] == 4 && r.quality.angle_hist[8] == 2);
    EXPECT(r.meets_nonobtuse && r.meets_aspect4 && !r.meets_acute);
    EXPECT(r.num_missing_input == 0 && r.num_input == 2);
}

static void test_inverted(qtm_context *ctx)
{
    const double xy[] = {0, 0, 1, 0, 1, 1, 0, 1};
    const uint32_t t[] = {0, 1, 2, 0, 3, 2}; /* second one clockwise */
    qtm_check_report r = run(ctx, make(4, xy, 2, t), NULL, 0);
    EXPECT(!r.valid);
    EXPECT(r.num_inverted == 1 && r.first_inverted == 1);
    EXPECT(r.quality.num_degenerate == 1);
    EXPECT(r.num_folded_edges == 1);
}

static void test_tjunction(qtm_context *ctx)
{
    const double xy[] = {0, 0, 2, 0, 2, 2, 0, 2, 1, 1};
    const uint32_t t[] = {0, 1, 2, 0, 4, 3, 4, 2, 3};
    qtm_check_report r = run(ctx, make(5, xy, 3, t), NULL, 0);
    EXPECT(!r.valid);
    EXPECT(r.num_hanging == 1 && r.first_hanging == 4);
    EXPECT(r.num_inverted == 0 && r.num_nonmanifold_edges == 0 && !r.overlap);
}

static void test_three_triangles_on_edge(qtm_context *ctx)
{
    const double xy[] = {0, 0, 1, 0, 0.5, 1, 0.5, -1, 0.25, 2};
    const uint32_t t[] = {0, 1, 2, 1, 0, 3, 0, 1, 4};
    qtm_check_report r = run(ctx, make(5, xy, 3, t), NULL, 0);
    EXPECT(!r.valid);
    EXPECT(r.num_nonmanifold_edges == 1);
    EXPECT(r.first_nonmanifold[0] == 0 && r.first_nonmanifold[1] == 1);
}

static void test_overlap_crossing(qtm_context *ctx)
{
    const double xy[] = {0, 0, 2, 0, 0, 2, 0.5, 0.5, 3, 0.5, 0.5, 3};
    const uint32_t t[] = {0, 1, 2, 3, 4, 5};
    qtm_check_report r = run(ctx, make(6, xy, 2, t), NULL, 0);
    EXPECT(!r.valid && r.overlap);
    EXPECT(r.num_boundary_crossings == 2);
}

static void test_overlap_nested(qtm_context *ctx)
{
    /* a small triangle inside a big one: no crossing, but covered twice */
    const double xy[] = {0, 0, 10, 0, 0, 10, 1, 1, 2, 1, 1, 2};
    const uint32_t t[] = {0, 1, 2, 3, 4, 5};
    qtm_check_report r = run(ctx, make(6, xy, 2, t), NULL, 0);
    EXPECT(!r.valid && r.overlap);
    EXPECT(r.num_boundary_crossings == 0 && r.num_winding_bad >= 1);
}

static void test_missing_input(qtm_context *ctx)
{
    const double xy[] = {0, 0, 1, 0, 1, 1, 0, 1};
    const uint32_t t[] = {0, 1, 2, 0, 2, 3};
    double in[] = {0.5, 0.5, 1, 1, 0, 1};
    in[5] = nextafter(1.0, 2.0); /* one ulp off a vertex: not bit-exact */
    qtm_check_report r = run(ctx, make(4, xy, 2, t), in, 3);
    EXPECT(!r.valid);
    EXPECT(r.num_missing_input == 2 && r.first_missing_input == 0);
}

static void test_misc(qtm_context *ctx)
{
    /* unused vertex 4: still valid; duplicate vertex 5 (same point as 2) */
    const double xy[] = {0, 0, 1, 0, 1, 1, 0, 1, 7, 7, 1, 1};
    const uint32_t t[] = {0, 1, 2, 0, 2, 3};
    qtm_check_report r = run(ctx, make(5, xy, 2, t), NULL, 0);
    EXPECT(r.valid && r.num_unused_vertices == 1);
    const uint32_t t2[] = {0, 1, 5, 0, 2, 3};
    r = run(ctx, make(6, xy, 2, t2), NULL, 0);
    EXPECT(!r.valid && r.num_duplicate_vertices == 1);
    const uint32_t t3[] = {0, 1, 9, 0, 2, 2};
    r = run(ctx, make(4, xy, 2, t3), NULL, 0);
    EXPECT(!r.valid && r.num_bad_elements == 2);
    /* zero-area triangle */
    const double xz[] = {0, 0, 1, 0, 2, 0};
    const uint32_t t4[] = {0, 1, 2};
    r = run(ctx, make(3, xz, 1, t4), NULL, 0);
    EXPECT(!r.valid && r.num_zero_area == 1);
    /* empty mesh is not valid */
    r = run(ctx, make(3, xz, 0, t4), NULL, 0);
    EXPECT(!r.valid);
}

/* n x n grid of squares, diagonals alternating by a hash; optional defects. */
static qtm_mesh *grid(size_t n, double off)
{
    size_t nv = (n + 1) * (n + 1), ne = 2 * n * n;
    qtm_mesh *m = qtm__mesh_new(2, 3, nv, ne);
    if (!m)
        exit(3);
    for (size_t j = 0; j <= n; j++)
        for (size_t i = 0; i <= n; i++) {
            m->coords[2 * (j * (n + 1) + i)] = off + (double)i;
            m->coords[2 * (j * (n + 1) + i) + 1] = off + (double)j;
        }
    uint32_t *e = m->elems;
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++) {
            uint32_t a = (uint32_t)(j * (n + 1) + i), b = a + 1, c = a + (uint32_t)n + 2,
                     d = a + (uint32_t)n + 1;
            if ((i * 7 + j * 13) % 3) {
                uint32_t x[6] = {a, b, c, a, c, d};
                memcpy(e, x, sizeof x);
            } else {
                uint32_t x[6] = {a, b, d, b, c, d};
                memcpy(e, x, sizeof x);
            }
            e += 6;
        }
    m->nv = nv;
    m->ne = ne;
    return m;
}

static void test_grid(qtm_context *ctx)
{
    size_t n = 300;
    qtm_mesh *m = grid(n, 1e9); /* large offset: exact predicates must still hold */
    qtm_check_report r;
    EXPECT(qtm_check_mesh_points(ctx, m, m->coords, m->nv, &r) == QTM_OK);
    EXPECT(r.valid && r.num_boundary_edges == 4 * n && r.num_hanging == 0);
    EXPECT(r.num_edges == 3 * n * n + 2 * n);
    EXPECT(fabs(r.quality.area - (double)(n * n)) < 1e-6);
    /* move one interior vertex onto a neighbour's edge line: the mesh folds/inverts */
    size_t v = 150 * (n + 1) + 150;
    m->coords[2 * v] += 1.5;
    EXPECT(qtm_check_mesh_points(ctx, m, NULL, 0, &r) == QTM_OK);
    EXPECT(!r.valid && r.num_inverted > 0);
    qtm_mesh_free(m);
    /* extreme scales: exact power-of-two scaling must change nothing but the area */
    const int exps[5] = {-1070, -600, 0, 600, 1015};
    for (int k = 0; k < 5; k++) {
        int ex = exps[k];
        m = grid(60, 0.0);
        for (size_t i = 0; i < 2 * m->nv; i++)
            m->coords[i] = ldexp(m->coords[i] + 0.25, ex);
        EXPECT(qtm_check_mesh_points(ctx, m, m->coords, m->nv, &r) == QTM_OK);
        EXPECT(r.valid && r.num_hanging == 0 && r.num_missing_input == 0);
        EXPECT(fabs(r.quality.max_aspect - 2.0) < 1e-12 && fabs(r.quality.min_angle_deg - 45.0) < 1e-9);
        EXPECT(r.quality.num_right == 2 * 60 * 60);
        qtm_mesh_free(m);
    }
    /* drop one triangle in the middle: a hole is fine (two boundary loops) */
    m = grid(n, 0.0);
    m->elems[3 * 1000] = m->elems[3 * (m->ne - 1)];
    m->elems[3 * 1000 + 1] = m->elems[3 * (m->ne - 1) + 1];
    m->elems[3 * 1000 + 2] = m->elems[3 * (m->ne - 1) + 2];
    m->ne--;
    EXPECT(qtm_check_mesh_points(ctx, m, NULL, 0, &r) == QTM_OK);
    EXPECT(r.valid && r.num_boundary_edges == 4 * n + 3);
    qtm_mesh_free(m);
}

/* A grid of squares where a random subset is refined into 4 sub-squares without
 * refining the neighbours: every midpoint on a side shared with an unrefined square
 * is a hanging vertex. The count must match both the combinatorial answer and a
 * brute-force scan of all (vertex, edge) pairs; nothing else may be reported. */
static void test_random_tjunctions(qtm_context *ctx)
{
    uint64_t seed = 0x1234567;
    for (int round = 0; round < 20; round++) {
        size_t n = 4 + (size_t)round % 9, w = 2 * n + 1;
        unsigned char *ref = calloc(n * n, 1);
        for (size_t k = 0; k < n * n; k++) {
            seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
            ref[k] = (seed >> 60) < 6;
        }
        qtm_mesh *m = qtm__mesh_new(2, 3, w * w, 8 * n * n);
        for (size_t y = 0; y < w; y++)
            for (size_t x = 0; x < w; x++) {
                m->coords[2 * (y * w + x)] = 0.5 * (double)x - 3.25;
                m->coords[2 * (y * w + x) + 1] = 0.5 * (double)y + 1e3;
            }
        m->nv = w * w;
        size_t ne = 0;
#define V(x, y) ((uint32_t)((y) * w + (x)))
#define TRI(p, q, r) do { m->elems[3 * ne] = (p); m->elems[3 * ne + 1] = (q); m->elems[3 * ne + 2] = (r); ne++; } while (0)
        for (size_t j = 0; j < n; j++)
            for (size_t i = 0; i < n; i++) {
                size_t x = 2 * i, y = 2 * j;
                if (!ref[j * n + i]) {
                    TRI(V(x, y), V(x + 2, y), V(x + 2, y + 2));
                    TRI(V(x, y), V(x + 2, y + 2), V(x, y + 2));
                } else {
                    for (size_t dy = 0; dy < 2; dy++)
                        for (size_t dx = 0; dx < 2; dx++) {
                            size_t a = x + dx, b = y + dy;
                            TRI(V(a, b), V(a + 1, b), V(a + 1, b + 1));
                            TRI(V(a, b), V(a + 1, b + 1), V(a, b + 1));
                        }
                }
            }
#undef TRI
        m->ne = ne;
        size_t expect = 0;
        for (size_t j = 0; j < n; j++)
            for (size_t i = 0; i < n; i++) {
                if (i + 1 < n && ref[j * n + i] != ref[j * n + i + 1])
                    expect++;
                if (j + 1 < n && ref[j * n + i] != ref[(j + 1) * n + i])
                    expect++;
            }
        /* brute force: every used vertex against every element side */
        size_t brute = 0;
        for (uint32_t v = 0; v < m->nv; v++) {
            int used = 0, hangs = 0;
            for (size_t t = 0; t < ne && !used; t++)
                used = m->elems[3 * t] == v || m->elems[3 * t + 1] == v || m->elems[3 * t + 2] == v;
            for (size_t t = 0; t < ne && used && !hangs; t++)
                for (int k = 0; k < 3 && !hangs; k++)
                    hangs = qtm_check_on_open_segment(m->coords + 2 * m->elems[3 * t + k],
                                                      m->coords + 2 * m->elems[3 * t + (k + 1) % 3],
                                                      m->coords + 2 * v);
            brute += (size_t)hangs;
        }
        qtm_check_report r;
        EXPECT(qtm_check_mesh_points(ctx, m, NULL, 0, &r) == QTM_OK);
        EXPECT(r.num_hanging == expect && brute == expect);
        EXPECT(r.valid == (expect == 0));
        EXPECT(!r.overlap && r.num_inverted == 0 && r.num_nonmanifold_edges == 0 &&
               r.num_folded_edges == 0 && r.num_duplicate_vertices == 0);
        EXPECT(fabs(r.quality.area - (double)(n * n)) < 1e-9);
        free(ref);
        qtm_mesh_free(m);
    }
#undef V
}

static void test_pslg(qtm_context *ctx)
{
    /* square split by the diagonal 0-2 */
    const double xy[] = {0, 0, 1, 0, 1, 1, 0, 1};
    const uint32_t t[] = {0, 1, 2, 0, 2, 3};
    qtm_mesh *m = make(4, xy, 2, t);
    const uint32_t segs[] = {0, 1, 2, 0, 1, 3};
    const double holes[] = {0.75, 0.25, 2.0, 2.0};
    qtm_check_pslg pg = {segs, 2, holes + 2, 1};
    qtm_check_report r;
    EXPECT(qtm_check_mesh_pslg(ctx, m, xy, 4, &pg, &r) == QTM_OK);
    EXPECT(r.valid && r.num_segments == 2 && r.num_missing_segments == 0 && r.num_holes == 1 &&
           r.num_covered_holes == 0);
    pg.nseg = 3; /* 1-3 is the other diagonal: not an edge */
    pg.holes = holes; /* (0.75, 0.25) is inside triangle 0 */
    EXPECT(qtm_check_mesh_pslg(ctx, m, xy, 4, &pg, &r) == QTM_OK);
    EXPECT(!r.valid && r.num_missing_segments == 1 && r.first_missing_segment == 2);
    EXPECT(r.num_covered_holes == 1 && r.first_covered_hole == 0);
    qtm_mesh_free(m);
    /* a long segment through collinear mesh vertices, in a grid with uniform diagonals */
    size_t n = 20, w = n + 1;
    m = qtm__mesh_new(2, 3, w * w, 2 * n * n);
    for (size_t j = 0; j < w; j++)
        for (size_t i = 0; i < w; i++) {
            m->coords[2 * (j * w + i)] = 0.1 * (double)i;
            m->coords[2 * (j * w + i) + 1] = 0.1 * (double)j;
        }
    m->nv = w * w;
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++) {
            uint32_t a = (uint32_t)(j * w + i), b = a + 1, c = a + (uint32_t)w + 1, d = a + (uint32_t)w;
            uint32_t x[6] = {a, b, c, a, c, d};
            memcpy(m->elems + 6 * (j * n + i), x, sizeof x);
        }
    m->ne = 2 * n * n;
    /* input: the four corners and the centre; segments: bottom side, main diagonal
     * (chains of edges), the other diagonal (crosses every diagonal edge: missing) */
    double in[10];
    const size_t corner[5] = {0, n, n * w + n, n * w, (n / 2) * w + n / 2};
    for (int k = 0; k < 5; k++) {
        in[2 * k] = m->coords[2 * corner[k]];
        in[2 * k + 1] = m->coords[2 * corner[k] + 1];
    }
    const uint32_t s2[] = {0, 1, 0, 2, 4, 2, 1, 3};
    qtm_check_pslg p2 = {s2, 3, NULL, 0};
    EXPECT(qtm_check_mesh_pslg(ctx, m, in, 5, &p2, &r) == QTM_OK);
    EXPECT(r.valid && r.num_missing_segments == 0 && r.num_segments == 3);
    p2.nseg = 4;
    EXPECT(qtm_check_mesh_pslg(ctx, m, in, 5, &p2, &r) == QTM_OK);
    EXPECT(!r.valid && r.num_missing_segments == 1 && r.first_missing_segment == 3);
    /* many holes (hierarchy path): centroids of every 7th triangle are covered, points
     * outside the grid and on edges are not; compare with a direct scan */
    double hxy[2 * 64];
    size_t nh = 0, want = 0;
    for (size_t tt = 0; nh < 60 && tt < m->ne; tt += 7) {
        const uint32_t *e = m->elems + 3 * tt;
        for (int d = 0; d < 2; d++)
            hxy[2 * nh + d] = (m->coords[2 * e[0] + d] + m->coords[2 * e[1] + d] +
                               m->coords[2 * e[2] + d]) / 3.0;
        nh++;
        want++;
    }
    hxy[2 * nh] = -1.0; hxy[2 * nh + 1] = 0.5; nh++;           /* outside */
    hxy[2 * nh] = 0.05; hxy[2 * nh + 1] = 0.0; nh++;           /* on the boundary */
    hxy[2 * nh] = m->coords[2 * 22]; hxy[2 * nh + 1] = m->coords[2 * 22 + 1]; nh++; /* vertex */
    qtm_check_pslg p3 = {NULL, 0, hxy, nh};
    EXPECT(qtm_check_mesh_pslg(ctx, m, in, 5, &p3, &r) == QTM_OK);
    EXPECT(r.num_holes == nh && r.num_covered_holes == want && r.first_covered_hole == 0);
    qtm_mesh_free(m);
    /* a slanted segment split at a rounded Steiner point: still a chain (within the
     * 1e-9 tolerance); split at a point 1e-6 off the line: not a chain */
    for (int off = 0; off < 2; off++) {
        double q[2] = {1.0 / 3.0, 0.3 / 3.0 + (off ? 1e-6 : 0.0)};
        const double xy3[] = {0, 0, 1, 0.3, q[0], q[1], 0.5, -1, 0.5, 1};
        const uint32_t t3[] = {0, 3, 2, 2, 3, 1, 0, 2, 4, 2, 1, 4};
        qtm_mesh *m3 = make(5, xy3, 4, t3);
        const uint32_t s3[] = {0, 1};
        qtm_check_pslg p4 = {s3, 1, NULL, 0};
        EXPECT(qtm_check_mesh_pslg(ctx, m3, xy3, 5, &p4, &r) == QTM_OK);
        EXPECT(r.num_segments == 1 && r.num_missing_segments == (size_t)off);
        EXPECT(r.num_inverted == 0 && r.num_hanging == 0);
        qtm_mesh_free(m3);
    }
}

int main(void)
{
    qtm_context *ctx = qtm_context_new();
    test_square(ctx);
    test_inverted(ctx);
    test_tjunction(ctx);
    test_three_triangles_on_edge(ctx);
    test_overlap_crossing(ctx);
    test_overlap_nested(ctx);
    test_missing_input(ctx);
    test_misc(ctx);
    test_grid(ctx);
    test_random_tjunctions(ctx);
    test_pslg(ctx);
    qtm_context_free(ctx);
    if (failures)
        fprintf(stderr, "%d check(s) failed\n", failures);
    else
        printf("test_check_mesh: all passed\n");
    return failures ? 1 : 0;
}

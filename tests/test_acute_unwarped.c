/* Unwarped acute triangulation (Theorem 4 without input points): for seeded random
 * strongly balanced trees, qtm_theorem4_tile_tree gives a valid, conforming mesh
 * (qtm_check_mesh_points) that covers the root box exactly (compensated area sum), with every
 * angle in [36.87 - 1e-9, 80 + 1e-9] degrees and aspect ratio <= 5/3 (+1e-12).
 * argv[1] (test data dir) is unused. */
#include "check/mesh_check.h"
#include "construct/theorem4.h"
#include "mesh_asserts.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "test_check.h"

static uint64_t rng_next(uint64_t *s)
{
    uint64_t z = (*s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

static double worst_aspect = 0.0, min_angle = 180.0, max_angle = 0.0;
static size_t total_tris = 0, total_leaves = 0;

static void check_tree(const qtm_tree *t, const double origin[2], double side, const char *name)
{
    qtm_context *ctx = qtm_context_new();
    qtm_mesh *m = NULL;
    qtm_status st = qtm_theorem4_tile_tree(ctx, t, origin, side, &m);
    CHECK(st == QTM_OK, "%s: mesh failed: %s", name, qtm_context_message(ctx));
    if (st != QTM_OK) {
        qtm_context_free(ctx);
        return;
    }
    qtm_check_report rep;
    CHECK(qtm_check_mesh_points(ctx, m, NULL, 0, &rep) == QTM_OK, "%s: check", name);
    CHECK(rep.valid, "%s: invalid (inverted %zu, zero %zu, nonmanifold %zu, folded %zu, hanging %zu, overlap %d, dup %zu)",
          name, rep.num_inverted, rep.num_zero_area, rep.num_nonmanifold_edges, rep.num_folded_edges, rep.num_hanging,
          rep.overlap, rep.num_duplicate_vertices);
    CHECK(rep.num_unused_vertices == 0, "%s: %zu unused vertices", name, rep.num_unused_vertices);
    CHECK(rep.quality.max_aspect <= 5.0 / 3.0 + 1e-12, "%s: aspect %.17g", name, rep.quality.max_aspect);
    CHECK(rep.quality.min_angle_deg >= 36.869897645844021 - 1e-9, "%s: min angle %.17g", name,
          rep.quality.min_angle_deg);
    CHECK(rep.quality.max_angle_deg <= 80.0 + 1e-9, "%s: max angle %.17g", name, rep.quality.max_angle_deg);
    CHECK(rep.meets_acute, "%s: meets_acute", name);
    /* compensated area sum == root box */
    const double *v = qtm_mesh_vertices(m);
    size_t nt = qtm_mesh_num_elements(m), nv = qtm_mesh_num_vertices(m);
    double sum = tma_area_sum(m);
    CHECK(fabs(sum - side * side) <= 1e-12 * side * side, "%s: area %.17g vs %.17g", name, sum, side * side);
    /* the mesh stays inside the root box except for nothing: all vertices within it */
    int inside = 1;
    for (size_t i = 0; i < nv; i++)
        for (int a = 0; a < 2; a++)
            if (v[2 * i + a] < origin[a] || v[2 * i + a] > origin[a] + side)
                inside = 0;
    CHECK(inside, "%s: a vertex outside the root box", name);
    worst_aspect = fmax(worst_aspect, rep.quality.max_aspect);
    min_angle = fmin(min_angle, rep.quality.min_angle_deg);
    max_angle = fmax(max_angle, rep.quality.max_angle_deg);
    total_tris += nt;
    total_leaves += qtm_tree_num_leaves(t);
    qtm_mesh_free(m);
    qtm_context_free(ctx);
}

int main(void)
{
    /* the root alone, and a uniform split */
    {
        qtm_tree t;
        qtm_tree_init(&t, 2, 6);
        qtm_tree_close(&t, 2);
        const double o[2] = {0, 0};
        check_tree(&t, o, 1.0, "root");
        uint64_t c[2] = {0, 0};
        qtm_tree_add_split(&t, 0, qtm_key_encode(2, c));
        qtm_tree_close(&t, 2);
        check_tree(&t, o, 1.0, "one split");
        qtm_tree_free(&t);
    }
    uint64_t seed = 12345;
    for (int trial = 0; trial < 300; trial++) {
        int maxlevel = 2 + (int)(rng_next(&seed) % 7); /* 2..8 */
        qtm_tree t;
        CHECK(qtm_tree_init(&t, 2, maxlevel) == 0, "init");
        int nsplit = 1 + (int)(rng_next(&seed) % 12);
        for (int k = 0; k < nsplit; k++) {
            /* a random point, refined to a random level (clusters: graded trees) */
            int L = (int)(rng_next(&seed) % (uint64_t)maxlevel);
            uint64_t x = rng_next(&seed) >> 20, y = rng_next(&seed) >> 20; /* 44 bits */
            for (int j = 0; j <= L; j++) {
                uint64_t c[2] = {x >> (44 - j), y >> (44 - j)};
                qtm_tree_add_split(&t, j, qtm_key_encode(2, c));
            }
        }
        CHECK(qtm_tree_close(&t, 2) == 0, "close");
        CHECK(qtm_tree_is_strongly_balanced(&t), "trial %d: tree not strongly balanced", trial);
        double o[2] = {(double)(trial % 7) - 3.0, 1e3 * (double)(trial % 3)};
        double side = ldexp(1.0, (trial % 5) - 2);
        char name[64];
        snprintf(name, sizeof name, "random tree %d", trial);
        check_tree(&t, o, side, name);
        qtm_tree_free(&t);
    }
    /* a deep corner cluster (many levels) */
    {
        qtm_tree t;
        qtm_tree_init(&t, 2, 20);
        for (int j = 0; j < 20; j++) {
            uint64_t c[2] = {(1ULL << j) / 3, (1ULL << j) / 3};
            qtm_tree_add_split(&t, j, qtm_key_encode(2, c));
        }
        qtm_tree_close(&t, 2);
        const double o[2] = {-1.0, -1.0};
        check_tree(&t, o, 2.0, "deep cluster");
        qtm_tree_free(&t);
    }
    printf("trees: %zu leaves, %zu triangles (%.2f per leaf); worst aspect %.6f, angles [%.3f, %.3f]\n",
           total_leaves, total_tris, (double)total_tris / (double)total_leaves, worst_aspect, min_angle, max_angle);
    if (failures)
        fprintf(stderr, "%d failure(s)\n", failures);
    return failures ? 1 : 0;
}

/* Segments through input vertices (issue 11 item 2): qtm_generate splits each segment
 * at the input vertices lying exactly on it, and the mesh is checked against the
 * user's ORIGINAL input (tpc_check_pslg_mesh: every input segment a chain of mesh
 * edges on it with its marker, every vertex bit-exact, the domain's area, the angle
 * and aspect bounds). Cases: sides given by their corners with points on them, a
 * tilted polygon, a hole whose boundary passes through vertices, a T-junction (an
 * endpoint on another segment), interior constraints through interior points, and
 * seeded random lattice domains like the public challenge PSLGs (integer
 * coordinates, region boundaries through collinear input points). Crossings stay an
 * error naming the user's segments. */
#include "core.h"
#include "pslg_checks.h"
#include "qtmesh.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "test_check.h"

typedef struct builder {
    double xy[2 * 4096];
    uint32_t seg[2 * 4096];
    int32_t mark[4096];
    size_t np, ns;
} builder;

static uint32_t pt(builder *b, double x, double y)
{
    b->xy[2 * b->np] = x;
    b->xy[2 * b->np + 1] = y;
    return (uint32_t)b->np++;
}

static void sg(builder *b, uint32_t a, uint32_t c, int32_t marker)
{
    b->seg[2 * b->ns] = a;
    b->seg[2 * b->ns + 1] = c;
    b->mark[b->ns++] = marker;
}

/* Meshes b (with the holes given) and checks it; expect_split: the number of split
 * segments the warning must report (-1: do not look). Returns the triangle count. */
static size_t mesh_and_check(const char *name, const builder *b, const double *holes, size_t nholes,
                             int expect_split)
{
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_mesh *m = NULL;
    qtm_input_new(ctx, 2, &in);
    qtm_input_add_points(ctx, in, b->np, b->xy);
    qtm_input_add_segments(ctx, in, b->ns, b->seg, b->mark);
    if (nholes)
        qtm_input_add_holes(ctx, in, nholes, holes);
    qtm_options opt;
    qtm_options_init(&opt);
    size_t nt = 0;
    qtm_status st = qtm_generate(ctx, in, &opt, &m);
    CHECK(st == QTM_OK, "%s: %s", name, qtm_context_message(ctx));
    if (st == QTM_OK) {
        failures += tpc_check_pslg_mesh(name, ctx, in, m, 0, 0, NULL);
        nt = qtm_mesh_num_elements(m);
        const char *w = qtm_context_warnings(ctx);
        if (expect_split >= 0) {
            char want[64];
            snprintf(want, sizeof want, "%d segment%s passed through input vertices", expect_split,
                     expect_split == 1 ? "" : "s");
            CHECK(strstr(w, want) != NULL, "%s: warning '%s' should say '%s'", name, w, want);
        }
        printf("  %-28s %5zu points %4zu segments -> %6zu triangles\n", name, b->np, b->ns, nt);
    }
    qtm_mesh_free(m);
    qtm_input_free(in);
    qtm_context_free(ctx);
    return nt;
}

static void square_with_points_on_sides(void)
{
    builder b = {0};
    uint32_t c0 = pt(&b, 0, 0), c1 = pt(&b, 4, 0), c2 = pt(&b, 4, 4), c3 = pt(&b, 0, 4);
    for (int i = 1; i < 8; i++) { /* exactly on the sides: multiples of 1/2 */
        pt(&b, 0.5 * i, 0);
        if (i % 2)
            pt(&b, 4, 0.5 * i);
    }
    pt(&b, 1.25, 2.5); /* one interior point */
    sg(&b, c0, c1, 1);
    sg(&b, c1, c2, 2);
    sg(&b, c2, c3, 3);
    sg(&b, c3, c0, 4);
    mesh_and_check("square, points on 2 sides", &b, NULL, 0, 2);
}

static void tilted_with_hole_and_t_junction(void)
{
    builder b = {0};
    /* a diamond: its sides x + y = 1 etc. hold (t, 1 - t) exactly for dyadic t */
    uint32_t d[4] = {pt(&b, 1, 0), pt(&b, 0, 1), pt(&b, -1, 0), pt(&b, 0, -1)};
    for (int k = 0; k < 4; k++)
        sg(&b, d[k], d[(k + 1) % 4], 10 + k);
    pt(&b, 0.25, 0.75);
    pt(&b, -0.625, 0.375);
    pt(&b, 0.5, -0.5);
    /* a square hole whose sides pass through points */
    uint32_t h[4] = {pt(&b, -0.25, -0.25), pt(&b, 0.25, -0.25), pt(&b, 0.25, 0.25), pt(&b, -0.25, 0.25)};
    for (int k = 0; k < 4; k++)
        sg(&b, h[k], h[(k + 1) % 4], 20);
    pt(&b, 0, -0.25);
    pt(&b, 0.25, 0.125);
    /* T-junction: a constraint from the hole's corner to a point on the diamond's side */
    uint32_t on = pt(&b, 0.5, 0.5);
    sg(&b, h[2], on, 30);
    /* an interior constraint through an interior point */
    uint32_t a = pt(&b, -0.75, 0.125), c = pt(&b, -0.375, 0.125);
    pt(&b, -0.5, 0.125);
    sg(&b, a, c, 31);
    double hole[2] = {0, 0};
    mesh_and_check("diamond, hole, T-junction", &b, hole, 1, 6);
}

static void crossing_still_named(void)
{
    builder b = {0};
    uint32_t c0 = pt(&b, 0, 0), c1 = pt(&b, 2, 0), c2 = pt(&b, 2, 2), c3 = pt(&b, 0, 2);
    pt(&b, 1, 0); /* splits segment 1 */
    uint32_t p = pt(&b, 0.5, -1), q = pt(&b, 0.5, 1);
    sg(&b, c0, c1, 1);
    sg(&b, c1, c2, 1);
    sg(&b, c2, c3, 1);
    sg(&b, c3, c0, 1);
    sg(&b, p, q, 2); /* crosses segment 1 */
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_mesh *m = NULL;
    qtm_input_new(ctx, 2, &in);
    qtm_input_add_points(ctx, in, b.np, b.xy);
    qtm_input_add_segments(ctx, in, b.ns, b.seg, b.mark);
    qtm_options opt;
    qtm_options_init(&opt);
    qtm_status st = qtm_generate(ctx, in, &opt, &m);
    CHECK(st == QTM_ERR_INPUT && !m, "a crossing must be refused (status %d)", (int)st);
    CHECK(strstr(qtm_context_message(ctx), "segments 1 and 5 cross") != NULL, "message '%s'",
          qtm_context_message(ctx));
    printf("  crossing: %s\n", qtm_context_message(ctx));
    qtm_mesh_free(m);
    qtm_input_free(in);
    qtm_context_free(ctx);
}

/* A W x H lattice rectangle given by its 4 corners (some boundary lattice points as
 * extra vertices), a horizontal interface at y = c through lattice points, and random
 * interior lattice points, as in the public challenge instances. */
static void random_lattice_domains(void)
{
    uint64_t rs = 20261221;
    size_t total = 0;
    for (int trial = 0; trial < 12; trial++) {
        builder b = {0};
        int W = 4 + (int)(test_urand_state(&rs) * 20), H = 4 + (int)(test_urand_state(&rs) * 20);
        int c = 1 + (int)(test_urand_state(&rs) * (H - 1));
        uint32_t k0 = pt(&b, 0, 0), k1 = pt(&b, W, 0), k2 = pt(&b, W, H), k3 = pt(&b, 0, H);
        uint32_t l = pt(&b, 0, c), r = pt(&b, W, c);
        int split = 0, side[4] = {0};
        for (int x = 1; x < W; x++) {
            if (test_urand_state(&rs) < 0.4)
                pt(&b, x, 0), side[0] = 1;
            if (test_urand_state(&rs) < 0.4)
                pt(&b, x, H), side[2] = 1;
            if (test_urand_state(&rs) < 0.3)
                pt(&b, x, c), side[3] = 1; /* on the interface */
        }
        for (int y = 1; y < H; y++)
            if (y != c && test_urand_state(&rs) < 0.4)
                pt(&b, W, y), side[1] = 1;
        for (int i = 0; i < 3 * (W + H); i++) {
            int x = 1 + (int)(test_urand_state(&rs) * (W - 1)), y = 1 + (int)(test_urand_state(&rs) * (H - 1));
            if (y == c)
                continue;
            int dup = 0;
            for (size_t j = 0; j < b.np && !dup; j++)
                dup = b.xy[2 * j] == x && b.xy[2 * j + 1] == y;
            if (!dup)
                pt(&b, x, y);
        }
        sg(&b, k0, k1, 1);
        sg(&b, k1, k2, 2); /* the right side passes through r */
        sg(&b, k2, k3, 3);
        sg(&b, k3, k0, 4); /* the left side passes through l */
        sg(&b, l, r, 5);
        split = 2 + side[0] + side[2] + side[3]; /* sides 2 and 4 always hold r and l */
        char name[64];
        snprintf(name, sizeof name, "lattice %dx%d, interface y=%d", W, H, c);
        total += mesh_and_check(name, &b, NULL, 0, split);
    }
    CHECK(total > 0, "the lattice domains must mesh");
}

int main(void)
{
    square_with_points_on_sides();
    tilted_with_hole_and_t_junction();
    crossing_still_named();
    random_lattice_domains();
    if (failures) {
        fprintf(stderr, "test_pslg_split: %d failures\n", failures);
        return 1;
    }
    printf("test_pslg_split: ok\n");
    return 0;
}

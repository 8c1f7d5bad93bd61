/* C1/C3 refinement for segments: on every test input, after qtm_pslg_refine and
 * closing the tree, (1) no leaf is crowded: every segment meeting a leaf stays more
 * than 2*sqrt(2)*l from everything foreign to it, and every vertex's leaf is at least
 * at its required level; (2) the tree is minimal: every split box is crowded by C3
 * (some segment) or contains a vertex whose required level is deeper. Both checked
 * by scanning all segments and vertices (no bucketing). */
#include "core.h"
#include "io/poly_reader.h"
#include "pslg/seg_refine.h"
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures;
#define CHECK(cond, ...)                                                               \
    do {                                                                               \
        if (!(cond)) {                                                                 \
            failures++;                                                                \
            if (failures < 30) {                                                       \
                fprintf(stderr, "%s:%d: ", __FILE__, __LINE__);                        \
                fprintf(stderr, __VA_ARGS__);                                          \
                fputc('\n', stderr);                                                   \
            }                                                                          \
        }                                                                              \
    } while (0)

#define MARGIN (1.0 + 1e-9)

typedef struct check {
    const qtm_pslg *g;
    const qtm_root *root;
    const qtm_tree *t;
    const int *level;
    const char *name;
    size_t leaves;
} check;

static void box_of(const qtm_root *r, int L, qtm_key k, double lo[2], double hi[2])
{
    uint64_t x[2];
    qtm_key_decode(2, k, x);
    for (int a = 0; a < 2; a++) {
        lo[a] = qtm_root_coord(r, a, L, x[a]);
        hi[a] = qtm_root_coord(r, a, L, x[a] + 1);
    }
}

/* 1 when segment s crowds the box: it meets it and some point of it inside comes
 * within 2 sqrt(2) l of a foreign feature. The piece is found by clipping here too,
 * the same computation as the library's (the criterion is the paper's). */
static int crowds(const check *c, uint32_t s, const double lo[2], const double hi[2], double l)
{
    const qtm_pslg *g = c->g;
    const double *a = g->pts + 2 * g->seg[2 * s], *b = g->pts + 2 * g->seg[2 * s + 1];
    if (!qtm_pslg_segment_meets_box(a, b, lo[0], lo[1], hi[0], hi[1]))
        return 0;
    double t0 = 0, t1 = 1;
    for (int k = 0; k < 2; k++) {
        double d = b[k] - a[k];
        if (d == 0)
            continue;
        double ta = (lo[k] - a[k]) / d, tb = (hi[k] - a[k]) / d;
        if (ta > tb) {
            double tmp = ta;
            ta = tb;
            tb = tmp;
        }
        t0 = fmax(t0, ta);
        t1 = fmin(t1, tb);
    }
    if (t1 < t0)
        t1 = t0 = 0.5 * (t0 + t1);
    double p[2], q[2];
    for (int k = 0; k < 2; k++) {
        p[k] = t0 == 0 ? a[k] : a[k] + t0 * (b[k] - a[k]);
        q[k] = t1 == 1 ? b[k] : a[k] + t1 * (b[k] - a[k]);
    }
    return 8.0 * l * l * MARGIN >= qtm_pslg_foreign_dist2_piece(g, s, p, q);
}

static int leaf_fn(void *user, qtm_walk *w, int L, qtm_key k)
{
    (void)w;
    check *c = user;
    double lo[2], hi[2], l = qtm_root_box_side(c->root, L);
    box_of(c->root, L, k, lo, hi);
    for (uint32_t s = 0; s < c->g->nseg; s++)
        if (crowds(c, s, lo, hi, l)) {
            CHECK(0, "%s: leaf (%d) [%g, %g]x[%g, %g] is crowded by segment %u", c->name, L,
                  lo[0], hi[0], lo[1], hi[1], s + 1);
            break;
        }
    c->leaves++;
    return 0;
}

static void run(qtm_context *ctx, const char *path, const char *name)
{
    qtm_input *in = NULL;
    qtm_pslg *g = NULL;
    if (qtm_io_read_poly(ctx, path, &in) || qtm_pslg_build(ctx, in, 0, &g)) {
        CHECK(0, "%s: %s", name, qtm_context_message(ctx));
        qtm__input_free_pslg(in);
        qtm_input_free(in);
        return;
    }
    qtm_root root;
    qtm_tree t;
    CHECK(qtm_root_init(&root, 2, in->n, in->pts, qtm_key_max_level(2)) == 0, "%s: root", name);
    CHECK(qtm_tree_init(&t, 2, root.finest) == 0, "%s: tree", name);
    int *level = malloc(in->n * sizeof *level);
    size_t bad = 0;
    int rc = qtm_pslg_refine(g, &root, &t, level, &bad);
    CHECK(rc == 0, "%s: refine returned %d (bad %zu)", name, rc, bad);
    CHECK(qtm_tree_close(&t, 0) == 0, "%s: close", name);
    check c = {g, &root, &t, level, name, 0};
    qtm_tree_walk_leaves(&t, leaf_fn, &c);
    /* vertices: their leaf is at least at the required level */
    int deepest = 0;
    for (size_t v = 0; v < in->n; v++) {
        if (level[v] < 0)
            continue;
        uint64_t x[2];
        qtm_root_locate(&root, in->pts + 2 * v, root.finest, x);
        int ll;
        qtm_key leaf;
        qtm_tree_leaf_containing(&t, root.finest, qtm_key_encode(2, x), &ll, &leaf);
        CHECK(ll >= level[v], "%s: vertex %zu in a leaf of level %d < %d", name, v + 1, ll,
              level[v]);
        if (level[v] > deepest)
            deepest = level[v];
    }
    /* minimality: every split box is crowded */
    size_t nsplit = 0;
    for (int L = 0; L < t.nlevels; L++)
        for (size_t i = 0; i < t.n[L]; i++) {
            double lo[2], hi[2], l = qtm_root_box_side(&root, L);
            qtm_key k = t.split[L][i];
            box_of(&root, L, k, lo, hi);
            int why = 0;
            for (uint32_t s = 0; s < g->nseg && !why; s++)
                why = crowds(&c, s, lo, hi, l);
            for (size_t v = 0; v < in->n && !why; v++) {
                if (level[v] <= L)
                    continue;
                uint64_t x[2];
                qtm_root_locate(&root, in->pts + 2 * v, L, x);
                why = qtm_key_encode(2, x) == k;
            }
            CHECK(why, "%s: split box (%d) [%g, %g]x[%g, %g] is not crowded", name, L, lo[0],
                  hi[0], lo[1], hi[1]);
            nsplit++;
        }
    printf("%-24s %6zu leaves, %6zu split boxes, deepest vertex level %d\n", name, c.leaves,
           nsplit, deepest);
    free(level);
    qtm_tree_free(&t);
    qtm_pslg_free(g);
    qtm__input_free_pslg(in);
    qtm_input_free(in);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s DATA_DIR\n", argv[0]);
        return 2;
    }
    qtm_context *ctx = qtm_context_new();
    char path[4400];
    snprintf(path, sizeof path, "%s/square_holes.poly", argv[1]);
    run(ctx, path, "square_holes.poly");
    snprintf(path, sizeof path, "%s/naca0012_box.poly", argv[1]);
    run(ctx, path, "naca0012_box.poly");
    snprintf(path, sizeof path, "%s/poly", argv[1]);
    DIR *d = opendir(path);
    for (struct dirent *e; d && (e = readdir(d));) {
        size_t len = strlen(e->d_name);
        if (len < 5 || strcmp(e->d_name + len - 5, ".poly") != 0)
            continue;
        snprintf(path, sizeof path, "%s/poly/%s", argv[1], e->d_name);
        run(ctx, path, e->d_name);
    }
    if (d)
        closedir(d);
    qtm_context_free(ctx);
    if (failures) {
        fprintf(stderr, "%d failures\n", failures);
        return 1;
    }
    return 0;
}

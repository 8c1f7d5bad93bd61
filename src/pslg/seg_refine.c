/* C1 and C3 refinement for segments (see seg_refine.h). */
#include "seg_refine.h"
#include "../geom/predicates.h"
#include <math.h>

#define MARGIN (1.0 + 1e-9)

int qtm_pslg_segment_meets_box(const double a[2], const double b[2], double x0, double y0,
                               double x1, double y1)
{
    if (fmax(a[0], b[0]) < x0 || fmin(a[0], b[0]) > x1 || fmax(a[1], b[1]) < y0 ||
        fmin(a[1], b[1]) > y1)
        return 0;
    const double c[4][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    int pos = 0, neg = 0;
    for (int k = 0; k < 4; k++) {
        int o = qtm_pred_orient2d(a, b, c[k]);
        pos += o >= 0;
        neg += o <= 0;
    }
    return pos && neg;
}

/* The piece of ab inside the box (Liang-Barsky in floating point; only its distance
 * to other features is used, with a margin). */
static void clip(const double a[2], const double b[2], const double lo[2], const double hi[2],
                 double p[2], double q[2])
{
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
    if (t1 < t0) /* touching: rounding made the range empty */
        t1 = t0 = 0.5 * (t0 + t1);
    for (int k = 0; k < 2; k++) {
        p[k] = t0 == 0 ? a[k] : a[k] + t0 * (b[k] - a[k]);
        q[k] = t1 == 1 ? b[k] : a[k] + t1 * (b[k] - a[k]);
    }
}

typedef struct rctx {
    const qtm_pslg *g;
    const qtm_root *root;
    qtm_tree *t;
    int rc;
    size_t bad;
} rctx;

static void refine_segment(rctx *r, uint32_t s, int L, const uint64_t x[2])
{
    const qtm_pslg *g = r->g;
    const double *a = g->pts + 2 * (size_t)g->seg[2 * s], *b = g->pts + 2 * (size_t)g->seg[2 * s + 1];
    double lo[2] = {qtm_root_coord(r->root, 0, L, x[0]), qtm_root_coord(r->root, 1, L, x[1])};
    double hi[2] = {qtm_root_coord(r->root, 0, L, x[0] + 1), qtm_root_coord(r->root, 1, L, x[1] + 1)};
    if (!qtm_pslg_segment_meets_box(a, b, lo[0], lo[1], hi[0], hi[1]))
        return;
    double p[2], q[2], l = qtm_root_box_side(r->root, L);
    clip(a, b, lo, hi, p, q);
    if (!(8.0 * l * l * MARGIN >= qtm_pslg_foreign_dist2_piece(g, s, p, q)))
        return; /* not crowded */
    if (L >= r->root->finest) {
        r->rc = -2;
        r->bad = g->nv + s;
        return;
    }
    if (qtm_tree_add_split(r->t, L, qtm_key_encode(2, x))) {
        r->rc = -1;
        return;
    }
    for (int c = 0; c < 4 && r->rc == 0; c++) {
        uint64_t y[2] = {2 * x[0] + (uint64_t)(c & 1), 2 * x[1] + (uint64_t)(c >> 1)};
        refine_segment(r, s, L + 1, y);
    }
}

int qtm_pslg_refine(const qtm_pslg *g, const qtm_root *root, qtm_tree *t, int *level,
                    size_t *bad)
{
    rctx r = {g, root, t, 0, 0};
    for (size_t v = 0; v < g->nv; v++) {
        level[v] = -1;
        if (g->canon[v] != v)
            continue;
        double d2 = qtm_pslg_foreign_dist2_vertex(g, (uint32_t)v);
        int L = 0;
        while (L <= root->finest) {
            double l = qtm_root_box_side(root, L);
            if (8.0 * l * l * MARGIN < d2)
                break;
            L++;
        }
        if (L > root->finest) {
            *bad = v;
            return -2;
        }
        level[v] = L;
        if (L >= 1) {
            uint64_t x[2];
            qtm_root_locate(root, g->pts + 2 * v, L, x);
            if (qtm_tree_add_node(t, L, qtm_key_encode(2, x)))
                return -1;
        }
    }
    const uint64_t zero[2] = {0, 0};
    for (uint32_t s = 0; s < g->nseg && r.rc == 0; s++)
        refine_segment(&r, s, 0, zero);
    if (r.rc == -2)
        *bad = r.bad;
    return r.rc;
}

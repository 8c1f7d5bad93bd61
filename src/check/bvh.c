/* Static bounding-box hierarchy (see bvh.h). */
#include "bvh.h"
#include <stdlib.h>

#define LEAF_SIZE 8

typedef struct item {
    double c[2];
    uint32_t id;
} item;

typedef struct builder {
    qtm_check_bvh *t;
    item *it;
    qtm_check_box_fn box;
    const void *user;
} builder;

/* Rearranges it[lo..hi) so that it[k] has the k-th smallest c[axis] (Hoare-style
 * quickselect with median-of-three pivots; iterative). */
static void select_k(item *it, size_t lo, size_t hi, size_t k, int axis)
{
    while (hi - lo > 16) {
        size_t mid = lo + (hi - lo) / 2;
        double a = it[lo].c[axis], b = it[mid].c[axis], c = it[hi - 1].c[axis];
        double p = a < b ? (b < c ? b : (a < c ? c : a)) : (a < c ? a : (b < c ? c : b));
        size_t i = lo, j = hi - 1;
        for (;;) {
            while (it[i].c[axis] < p)
                i++;
            while (it[j].c[axis] > p)
                j--;
            if (i >= j)
                break;
            item tmp = it[i];
            it[i] = it[j];
            it[j] = tmp;
            i++;
            j--;
        }
        /* now it[lo..j] <= p <= it[j+1..hi) */
        if (k <= j)
            hi = j + 1;
        else
            lo = j + 1;
    }
    for (size_t i = lo + 1; i < hi; i++) { /* small range: insertion sort */
        item x = it[i];
        size_t j = i;
        while (j > lo && it[j - 1].c[axis] > x.c[axis]) {
            it[j] = it[j - 1];
            j--;
        }
        it[j] = x;
    }
}

static uint32_t build_rec(builder *b, size_t lo, size_t hi)
{
    qtm_check_bvh *t = b->t;
    uint32_t me = (uint32_t)t->nnodes++;
    qtm_check_bvh_node *nd = &t->nodes[me];
    if (hi - lo <= LEAF_SIZE) {
        double bx[4];
        nd->box[0] = nd->box[1] = 1e308 * 10.0;
        nd->box[2] = nd->box[3] = -1e308 * 10.0;
        for (size_t i = lo; i < hi; i++) {
            b->box(b->user, b->it[i].id, bx);
            if (bx[0] < nd->box[0]) nd->box[0] = bx[0];
            if (bx[1] < nd->box[1]) nd->box[1] = bx[1];
            if (bx[2] > nd->box[2]) nd->box[2] = bx[2];
            if (bx[3] > nd->box[3]) nd->box[3] = bx[3];
            t->ids[i] = b->it[i].id;
        }
        nd->start = (uint32_t)lo;
        nd->count = (uint32_t)(hi - lo);
        nd->left = nd->right = 0;
        return me;
    }
    double mn[2] = {b->it[lo].c[0], b->it[lo].c[1]}, mx[2] = {mn[0], mn[1]};
    for (size_t i = lo + 1; i < hi; i++)
        for (int d = 0; d < 2; d++) {
            if (b->it[i].c[d] < mn[d]) mn[d] = b->it[i].c[d];
            if (b->it[i].c[d] > mx[d]) mx[d] = b->it[i].c[d];
        }
    int axis = (mx[0] - mn[0]) >= (mx[1] - mn[1]) ? 0 : 1;
    size_t mid = lo + (hi - lo) / 2;
    select_k(b->it, lo, hi, mid, axis);
    uint32_t l = build_rec(b, lo, mid);
    uint32_t r = build_rec(b, mid, hi);
    nd = &t->nodes[me]; /* nodes does not move (preallocated), but keep it simple */
    const qtm_check_bvh_node *L = &t->nodes[l], *R = &t->nodes[r];
    nd->box[0] = L->box[0] < R->box[0] ? L->box[0] : R->box[0];
    nd->box[1] = L->box[1] < R->box[1] ? L->box[1] : R->box[1];
    nd->box[2] = L->box[2] > R->box[2] ? L->box[2] : R->box[2];
    nd->box[3] = L->box[3] > R->box[3] ? L->box[3] : R->box[3];
    nd->start = 0;
    nd->count = 0;
    nd->left = l;
    nd->right = r;
    return me;
}

int qtm_check_bvh_build(qtm_check_bvh *t, const uint32_t *ids, size_t n, qtm_check_box_fn box,
                        const void *user)
{
    t->nodes = NULL;
    t->ids = NULL;
    t->nnodes = 0;
    t->nitems = 0;
    if (n == 0)
        return 0;
    size_t maxnodes = 2 * (n / (LEAF_SIZE / 2) + 1) + 1;
    item *it = malloc(n * sizeof *it);
    t->nodes = malloc(maxnodes * sizeof *t->nodes);
    t->ids = malloc(n * sizeof *t->ids);
    if (!it || !t->nodes || !t->ids) {
        free(it);
        qtm_check_bvh_free(t);
        return -1;
    }
    for (size_t i = 0; i < n; i++) {
        double bx[4];
        box(user, ids[i], bx);
        it[i].c[0] = 0.5 * bx[0] + 0.5 * bx[2];
        it[i].c[1] = 0.5 * bx[1] + 0.5 * bx[3];
        it[i].id = ids[i];
    }
    builder b = {t, it, box, user};
    build_rec(&b, 0, n);
    t->nitems = n;
    free(it);
    return 0;
}

void qtm_check_bvh_free(qtm_check_bvh *t)
{
    if (!t)
        return;
    free(t->nodes);
    free(t->ids);
    t->nodes = NULL;
    t->ids = NULL;
    t->nnodes = t->nitems = 0;
}

static int overlaps(const double a[4], const double b[4])
{
    return a[0] <= b[2] && b[0] <= a[2] && a[1] <= b[3] && b[1] <= a[3];
}

int qtm_check_bvh_query(const qtm_check_bvh *t, const double qbox[4], qtm_check_node_fn node_ok,
                        qtm_check_item_fn visit, void *user)
{
    if (t->nnodes == 0)
        return 0;
    uint32_t stack[128]; /* depth is <= log2(n) + 2 since splits are at the median */
    int sp = 0;
    stack[sp++] = 0;
    while (sp > 0) {
        const qtm_check_bvh_node *nd = &t->nodes[stack[--sp]];
        if (!overlaps(nd->box, qbox))
            continue;
        if (node_ok && !node_ok(user, nd->box))
            continue;
        if (nd->count) {
            for (uint32_t i = 0; i < nd->count; i++)
                if (visit(user, t->ids[nd->start + i]))
                    return 1;
        } else {
            if (sp + 2 > 128)
                return -1;
            stack[sp++] = nd->right;
            stack[sp++] = nd->left;
        }
    }
    return 0;
}

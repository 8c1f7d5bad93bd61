/* Split sets per level; closure under "parent split" and 2:1 face balance. */
#include "tree.h"
#include "key_sort.h"
#include "../core.h"
#include "../util/huge_pages.h"
#include <stdlib.h>
#include <string.h>

int qtm_tree_init(qtm_tree *t, int d, int maxlevel)
{
    memset(t, 0, sizeof *t);
    if (d < 1 || d > QTM_MAX_DIM || maxlevel < 0 || maxlevel > qtm_key_max_level(d))
        return -1;
    t->d = d;
    t->nlevels = maxlevel;
    size_t nl = (size_t)maxlevel + 1;
    t->split = calloc(nl, sizeof *t->split);
    t->n = calloc(nl, sizeof *t->n);
    t->cap = calloc(nl, sizeof *t->cap);
    t->nsorted = calloc(nl, sizeof *t->nsorted);
    if (!t->split || !t->n || !t->cap || !t->nsorted) {
        qtm_tree_free(t);
        return -1;
    }
    t->closed = 1;
    return 0;
}

void qtm_tree_free(qtm_tree *t)
{
    if (t->split)
        for (int L = 0; L <= t->nlevels; L++)
            free(t->split[L]);
    free(t->split);
    free(t->n);
    free(t->cap);
    free(t->nsorted);
    memset(t, 0, sizeof *t);
}

void qtm_tree_clear(qtm_tree *t)
{
    for (int L = 0; L <= t->nlevels; L++)
        t->n[L] = t->nsorted[L] = 0;
    t->closed = 1;
    t->closed_balance = 0;
}

static int reserve(qtm_tree *t, int L, size_t need)
{
    if (need <= t->cap[L])
        return 0;
    size_t c = t->cap[L] ? t->cap[L] : 16;
    while (c < need)
        c *= 2;
    qtm_key *p = realloc(t->split[L], c * sizeof *p);
    if (!p)
        return -1;
    t->split[L] = p;
    t->cap[L] = c;
    qtm__huge_hint(p, c * sizeof *p);
    return 0;
}

int qtm_tree_add_split(qtm_tree *t, int L, qtm_key k)
{
    if (L < 0 || L >= t->nlevels)
        return -1;
    if (reserve(t, L, t->n[L] + 1))
        return -1;
    t->split[L][t->n[L]++] = k;
    t->closed = 0;
    return 0;
}

/* Appends the boxes that the new split box k (level L) forces at level L-1. */
static void propagate(const qtm_tree *t, int L, qtm_key k, int balance, qtm_key *dst, size_t *m)
{
    const int d = t->d;
    qtm_key p = qtm_key_parent(d, k);
    if (*m == 0 || dst[*m - 1] != p)
        dst[(*m)++] = p;
    if (!balance)
        return;
    int nnb = 1;
    for (int a = 0; a < d; a++)
        nnb *= 3;
    for (int c = 0; c < nnb; c++) {
        int off[QTM_MAX_DIM] = {0, 0, 0}, cc = c, nz = 0;
        for (int a = 0; a < d; a++) {
            off[a] = cc % 3 - 1;
            nz += off[a] != 0;
            cc /= 3;
        }
        if (nz == 0 || (balance == 1 && nz != 1))
            continue; /* face balance: face neighbours only */
        qtm_key q;
        if (qtm_key_offset(d, L, k, off, &q)) {
            q = qtm_key_parent(d, q);
            if (q != p)
                dst[(*m)++] = q;
        }
    }
}

int qtm_tree_close(qtm_tree *t, int balance)
{
    const int d = t->d;
    int nnb = 1;
    for (int a = 0; a < d; a++)
        nnb *= 3;
    const size_t per = balance == 2 ? (size_t)nnb : balance ? 1 + 2 * (size_t)d : 1;
    if (balance > t->closed_balance) /* a stronger rule: everything must be propagated again */
        for (int L = 0; L <= t->nlevels; L++)
            t->nsorted[L] = 0;
    size_t tmp_cap = 0;
    qtm_key *tmp = NULL;
    int rc = 0;
    for (int L = t->nlevels - 1; L >= 0 && rc == 0; L--) {
        size_t old = t->nsorted[L], tail = t->n[L] - old;
        if (tail == 0)
            continue;
        if (2 * tail > tmp_cap) {
            free(tmp);
            tmp_cap = 2 * tail;
            tmp = malloc(tmp_cap * sizeof *tmp);
            if (!tmp) {
                rc = -1;
                break;
            }
        }
        qtm_key *a = t->split[L];
        tail = qtm_key_sort_unique(a + old, tail, d * L, tmp);
        /* keep only the keys not already in the sorted prefix */
        size_t nn = 0, i = 0;
        for (size_t j = 0; j < tail; j++) {
            while (i < old && a[i] < a[old + j])
                i++;
            if (i < old && a[i] == a[old + j])
                continue;
            tmp[nn++] = a[old + j];
        }
        /* propagate the new ones to level L-1 (before merging: tmp holds them) */
        if (L > 0) {
            if (reserve(t, L - 1, t->n[L - 1] + nn * per)) {
                rc = -1;
                break;
            }
            size_t m = t->n[L - 1];
            for (size_t j = 0; j < nn && rc == 0; j++) {
                /* balancing 1e8 boxes takes seconds: a cancellation point */
                if ((j & 4095) == 4095 && t->ctx && qtm__progress(t->ctx, "refine", 0.1))
                    rc = -2;
                propagate(t, L, tmp[j], balance, t->split[L - 1], &m);
            }
            t->n[L - 1] = m;
            if (rc)
                break;
            a = t->split[L]; /* (reserve on L-1 does not move level L) */
        }
        /* merge prefix [0, old) and tmp[0, nn) into a[0, old + nn), from the back */
        size_t x = old, y = nn, w = old + nn;
        while (y > 0) {
            if (x > 0 && a[x - 1] > tmp[y - 1])
                a[--w] = a[--x];
            else
                a[--w] = tmp[--y];
        }
        t->n[L] = t->nsorted[L] = old + nn;
    }
    free(tmp);
    if (rc == 0) {
        t->closed = 1;
        t->closed_balance = balance;
    }
    return rc;
}

void qtm_tree_trim(qtm_tree *t)
{
    for (int L = 0; L <= t->nlevels; L++) {
        if (t->cap[L] == t->n[L])
            continue;
        if (t->n[L] == 0) {
            free(t->split[L]);
            t->split[L] = NULL;
            t->cap[L] = 0;
            continue;
        }
        qtm_key *p = realloc(t->split[L], t->n[L] * sizeof *p);
        if (p) { /* (a failed shrink keeps the old block) */
            t->split[L] = p;
            t->cap[L] = t->n[L];
        }
    }
}

int qtm_tree_is_split(const qtm_tree *t, int L, qtm_key k)
{
    if (L < 0 || L >= t->nlevels)
        return 0;
    return qtm_key_find(t->split[L], t->n[L], k) >= 0;
}

int qtm_tree_is_node(const qtm_tree *t, int L, qtm_key k)
{
    if (L == 0)
        return k == 0;
    return qtm_tree_is_split(t, L - 1, qtm_key_parent(t->d, k));
}

size_t qtm_tree_num_leaves(const qtm_tree *t)
{
    size_t leaves = 1; /* the root */
    size_t fan = (size_t)1 << t->d;
    for (int L = 0; L < t->nlevels; L++)
        leaves += t->n[L] * (fan - 1);
    return leaves;
}

void qtm_tree_leaf_containing(const qtm_tree *t, int L, qtm_key k, int *leaf_level, qtm_key *leaf)
{
    /* The finest node among the ancestors of (L, k), including itself. */
    for (int j = L; j >= 0; j--) {
        qtm_key a = k >> (t->d * (L - j));
        if (qtm_tree_is_node(t, j, a)) {
            if (j == L && qtm_tree_is_split(t, L, k)) {
                *leaf_level = -1;
                return;
            }
            *leaf_level = j;
            *leaf = a;
            return;
        }
    }
    *leaf_level = 0;
    *leaf = 0;
}

int qtm_tree_is_complete(const qtm_tree *t)
{
    const int d = t->d;
    const unsigned fan = 1u << d;
    if (t->nlevels == 0 || t->n[0] == 0) {
        for (int L = 0; L < t->nlevels; L++)
            if (t->n[L])
                return 0;
        return 1; /* the root is the only leaf */
    }
    /* Volume, exactly: leaves of level L plus the carry from finer levels, counted in
     * units of level-L boxes, must come in whole groups of 2^d at every level. */
    size_t carry = 0; /* volume of the finer leaves, in boxes of level L+1 */
    for (int L = t->nlevels; L >= 1; L--) {
        size_t leaves = 0;
        for (size_t i = 0; i < t->n[L - 1]; i++) {
            qtm_key p = t->split[L - 1][i];
            if (i > 0 && !(t->split[L - 1][i - 1] < p))
                return 0; /* not sorted and unique */
            if (!qtm_tree_is_node(t, L - 1, p))
                return 0; /* a split box whose parent is not split */
            if (d * (L - 1) < 128 && (p >> (d * (L - 1))) != 0)
                return 0; /* outside the root */
            for (unsigned c = 0; c < fan; c++)
                if (!qtm_tree_is_split(t, L, qtm_key_child(d, p, c)))
                    leaves++;
        }
        if (carry % fan != 0)
            return 0;
        carry = leaves + carry / fan; /* now in boxes of level L */
    }
    return carry == fan; /* the 2^d children of the root */
}

int qtm_tree_is_balanced(const qtm_tree *t)
{
    const int d = t->d;
    for (int L = 1; L <= t->nlevels; L++) {
        /* Leaves at level L: children of split boxes at L-1 that are not split. */
        for (size_t i = 0; i < t->n[L - 1]; i++)
            for (unsigned c = 0; c < (1u << d); c++) {
                qtm_key b = qtm_key_child(d, t->split[L - 1][i], c);
                if (qtm_tree_is_split(t, L, b))
                    continue;
                for (int a = 0; a < d; a++)
                    for (int s = -1; s <= 1; s += 2) {
                        int off[QTM_MAX_DIM] = {0, 0, 0};
                        off[a] = s;
                        qtm_key q;
                        if (!qtm_key_offset(d, L, b, off, &q) || !qtm_tree_is_split(t, L, q))
                            continue;
                        /* q is split; its children facing b must be leaves. */
                        for (unsigned cc = 0; cc < (1u << d); cc++) {
                            unsigned bit = (cc >> a) & 1u;
                            if (bit != (s < 0 ? 1u : 0u))
                                continue;
                            if (qtm_tree_is_split(t, L + 1, qtm_key_child(d, q, cc)))
                                return 0;
                        }
                    }
            }
    }
    return 1;
}

int qtm_tree_is_split_near(const qtm_tree *t, int L, qtm_key k, size_t *hint)
{
    if (L < 0 || L >= t->nlevels || t->n[L] == 0)
        return 0;
    const qtm_key *a = t->split[L];
    size_t n = t->n[L], h = *hint < n ? *hint : n - 1, lo, hi;
    if (a[h] == k)
        return 1;
    if (a[h] < k) { /* gallop right: a[lo] < k, search (lo, hi] */
        size_t step = 1;
        lo = h;
        while (lo + step < n && a[lo + step] < k) {
            lo += step;
            step *= 2;
        }
        hi = lo + step < n ? lo + step : n - 1;
        lo++;
    } else { /* gallop left: a[hi] > k, search [lo, hi) */
        size_t step = 1;
        hi = h;
        while (hi >= step && a[hi - step] > k) {
            hi -= step;
            step *= 2;
        }
        lo = hi >= step ? hi - step : 0;
    }
    if (lo > hi) {
        *hint = n - 1;
        return 0;
    }
    while (lo < hi) { /* first index with a[i] >= k in [lo, hi] */
        size_t mid = lo + (hi - lo) / 2;
        if (a[mid] < k)
            lo = mid + 1;
        else
            hi = mid;
    }
    *hint = lo;
    return a[lo] == k;
}

int qtm_walk_is_split(const qtm_walk *w, int L, qtm_key k)
{
    size_t h = L >= 0 && L < 128 ? w->cur[L] : 0;
    return qtm_tree_is_split_near(w->t, L, k, &h);
}

static int walk_box(qtm_walk *w, int L, qtm_key k, qtm_leaf_fn fn, void *user)
{
    const qtm_tree *t = w->t;
    int split = 0;
    if (L < t->nlevels) {
        size_t c = w->cur[L], n = t->n[L];
        const qtm_key *a = t->split[L];
        while (c < n && a[c] < k)
            c++;
        w->cur[L] = c;
        split = c < n && a[c] == k;
    }
    if (!split)
        return fn(user, w, L, k);
    for (unsigned c = 0; c < (1u << t->d); c++) {
        int rc = walk_box(w, L + 1, qtm_key_child(t->d, k, c), fn, user);
        if (rc)
            return rc;
    }
    return 0;
}

int qtm_tree_walk_leaves(const qtm_tree *t, qtm_leaf_fn fn, void *user)
{
    qtm_walk w;
    memset(&w, 0, sizeof w);
    w.t = t;
    return walk_box(&w, 0, 0, fn, user);
}

int qtm_tree_is_strongly_balanced(const qtm_tree *t)
{
    const int d = t->d;
    int nnb = 1;
    for (int a = 0; a < d; a++)
        nnb *= 3;
    for (int L = 1; L <= t->nlevels; L++)
        for (size_t i = 0; i < t->n[L - 1]; i++)
            for (unsigned c = 0; c < (1u << d); c++) {
                qtm_key b = qtm_key_child(d, t->split[L - 1][i], c);
                if (qtm_tree_is_split(t, L, b))
                    continue;
                for (int nb = 0; nb < nnb; nb++) {
                    int off[QTM_MAX_DIM] = {0, 0, 0}, cc = nb;
                    for (int a = 0; a < d; a++) {
                        off[a] = cc % 3 - 1;
                        cc /= 3;
                    }
                    qtm_key q;
                    if (!qtm_key_offset(d, L, b, off, &q) || !qtm_tree_is_split(t, L, q))
                        continue;
                    /* q is split: its children touching b must be leaves */
                    for (unsigned ch = 0; ch < (1u << d); ch++) {
                        int touches = 1;
                        for (int a = 0; a < d; a++) {
                            unsigned bit = (ch >> a) & 1u;
                            if ((off[a] > 0 && bit != 0) || (off[a] < 0 && bit != 1))
                                touches = 0;
                        }
                        if (touches && qtm_tree_is_split(t, L + 1, qtm_key_child(d, q, ch)))
                            return 0;
                    }
                }
            }
    return 1;
}

int qtm_walk_split_sides2(const qtm_walk *w, int L, qtm_key b)
{
    int mask = 0;
    qtm_key one = qtm_key2_xunit(0);
    qtm_key kx = b & QTM_KEY2_XMASK, ky = b & QTM_KEY2_YMASK;
    /* the box is in the last column/row when its dilated coordinate has all L bits */
    qtm_key all = ((qtm_key)1 << (2 * L)) - 1;
    if (ky != 0 && qtm_walk_is_split(w, L, qtm_key2_sub_y(b, one << 1)))
        mask |= 1;
    if (kx != (QTM_KEY2_XMASK & all) && qtm_walk_is_split(w, L, qtm_key2_add_x(b, one)))
        mask |= 2;
    if (ky != (QTM_KEY2_YMASK & all) && qtm_walk_is_split(w, L, qtm_key2_add_y(b, one << 1)))
        mask |= 4;
    if (kx != 0 && qtm_walk_is_split(w, L, qtm_key2_sub_x(b, one)))
        mask |= 8;
    return mask;
}

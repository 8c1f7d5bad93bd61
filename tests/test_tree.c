/* The 2^d-tree in 2D and 3D: key encoding round trips, neighbour offsets, and the fast
 * closure (parents + 2:1 face balance) against a brute-force balance that splits
 * violating leaves one at a time, on seeded random seeds. The oracles is_complete and
 * is_balanced are checked on both results, and are shown to reject broken trees. */
#include "tree/tree.h"
#include "point_sets.h"
#include <stdio.h>
#include <stdlib.h>
#include "test_check.h"

static void test_keys(int d)
{
    tps_rng r = {42u + (unsigned)d};
    int L = qtm_key_max_level(d);
    for (int it = 0; it < 20000; it++) {
        uint64_t x[3], y[3];
        for (int a = 0; a < d; a++)
            x[a] = (uint64_t)(tps_uniform(&r) * 0x1p62) & ((L >= 64 ? ~0ULL : (1ULL << L)) - 1);
        qtm_key k = qtm_key_encode(d, x);
        qtm_key_decode(d, k, y);
        for (int a = 0; a < d; a++)
            CHECK(x[a] == y[a], "d=%d decode", d);
        /* bit interleaving: bit i of x[a] at bit d*i+a */
        for (int a = 0; a < d; a++)
            for (int i = 0; i < L; i++)
                if (((x[a] >> i) & 1) != (unsigned)((k >> (d * i + a)) & 1)) {
                    CHECK(0, "d=%d interleave bit %d axis %d", d, i, a);
                    i = L;
                }
        /* parent = coordinates halved */
        qtm_key_decode(d, qtm_key_parent(d, k), y);
        for (int a = 0; a < d; a++)
            CHECK(y[a] == x[a] >> 1, "d=%d parent", d);
        /* offsets */
        int off[3] = {0, 0, 0};
        for (int a = 0; a < d; a++)
            off[a] = (int)(tps_uniform(&r) * 3) - 1;
        qtm_key q;
        if (qtm_key_offset(d, L, k, off, &q)) {
            qtm_key_decode(d, q, y);
            for (int a = 0; a < d; a++)
                CHECK(y[a] == x[a] + (uint64_t)(int64_t)off[a], "d=%d offset", d);
        }
    }
}

/* Brute force: repeatedly find a leaf sharing a face with a box two levels finer (a split
 * face neighbour whose child facing the leaf is split) and split it (with its
 * ancestors), until there is none. */
static void brute_balance(qtm_tree *t, int strong)
{
    const int d = t->d;
    for (;;) {
        qtm_tree_close(t, 0);
        if (strong ? qtm_tree_is_strongly_balanced(t) : 0)
            return;
        if (strong) { /* split every leaf that touches a box two levels finer */
            int nnb = d == 2 ? 9 : 27;
            for (int L = 1; L <= t->nlevels; L++)
                for (size_t i = 0; i < t->n[L - 1]; i++)
                    for (unsigned c = 0; c < (1u << d); c++) {
                        qtm_key b = qtm_key_child(d, t->split[L - 1][i], c);
                        if (qtm_tree_is_split(t, L, b))
                            continue;
                        for (int nb = 0; nb < nnb; nb++) {
                            int off[3] = {0, 0, 0}, cc = nb;
                            for (int a = 0; a < d; a++) {
                                off[a] = cc % 3 - 1;
                                cc /= 3;
                            }
                            qtm_key q;
                            if (!qtm_key_offset(d, L, b, off, &q) || !qtm_tree_is_split(t, L, q))
                                continue;
                            for (unsigned ch = 0; ch < (1u << d); ch++) {
                                int touches = 1;
                                for (int a = 0; a < d; a++) {
                                    unsigned bit = (ch >> a) & 1u;
                                    if ((off[a] > 0 && bit) || (off[a] < 0 && !bit))
                                        touches = 0;
                                }
                                if (touches && qtm_tree_is_split(t, L + 1, qtm_key_child(d, q, ch)))
                                    qtm_tree_add_split(t, L, b);
                            }
                        }
                    }
            continue;
        }
        int found = 0;
        for (int L = 1; L <= t->nlevels && !found; L++)
            for (size_t i = 0; i < t->n[L - 1] && !found; i++)
                for (unsigned c = 0; c < (1u << d) && !found; c++) {
                    qtm_key b = qtm_key_child(d, t->split[L - 1][i], c);
                    if (qtm_tree_is_split(t, L, b))
                        continue;
                    for (int a = 0; a < d && !found; a++)
                        for (int s = -1; s <= 1 && !found; s += 2) {
                            int off[3] = {0, 0, 0};
                            off[a] = s;
                            qtm_key q;
                            if (!qtm_key_offset(d, L, b, off, &q) || !qtm_tree_is_split(t, L, q))
                                continue;
                            for (unsigned cc = 0; cc < (1u << d); cc++)
                                if (((cc >> a) & 1u) == (s < 0 ? 1u : 0u) &&
                                    qtm_tree_is_split(t, L + 1, qtm_key_child(d, q, cc))) {
                                    qtm_tree_add_split(t, L, b);
                                    found = 1;
                                    break;
                                }
                        }
                }
        if (!found)
            return;
    }
}

static int same_tree(const qtm_tree *a, const qtm_tree *b)
{
    for (int L = 0; L < a->nlevels; L++) {
        if (a->n[L] != b->n[L])
            return 0;
        for (size_t i = 0; i < a->n[L]; i++)
            if (a->split[L][i] != b->split[L][i])
                return 0;
    }
    return 1;
}

static void test_balance(int d, int maxlevel, int cases, int strong)
{
    tps_rng r = {1000u + (unsigned)d};
    for (int cs = 0; cs < cases; cs++) {
        qtm_tree fast, slow;
        qtm_tree_init(&fast, d, maxlevel);
        qtm_tree_init(&slow, d, maxlevel);
        int nseeds = 1 + (int)(tps_uniform(&r) * 6);
        for (int s = 0; s < nseeds; s++) {
            int L = 1 + (int)(tps_uniform(&r) * maxlevel);
            uint64_t x[3];
            for (int a = 0; a < d; a++)
                x[a] = (uint64_t)(tps_uniform(&r) * (double)(1ULL << L));
            qtm_key k = qtm_key_encode(d, x);
            qtm_tree_add_node(&fast, L, k);
            qtm_tree_add_node(&slow, L, k);
        }
        qtm_tree_close(&fast, strong ? 2 : 1);
        brute_balance(&slow, strong);
        CHECK(qtm_tree_is_complete(&fast), "d=%d case %d: fast tree incomplete", d, cs);
        CHECK(qtm_tree_is_balanced(&fast), "d=%d case %d: fast tree unbalanced", d, cs);
        CHECK(!strong || qtm_tree_is_strongly_balanced(&fast), "d=%d case %d: not strongly balanced", d, cs);
        CHECK(qtm_tree_is_complete(&slow) && qtm_tree_is_balanced(&slow), "d=%d case %d: brute tree", d, cs);
        CHECK(same_tree(&fast, &slow), "d=%d case %d: fast balance differs from brute force (%zu vs %zu leaves)", d,
              cs, qtm_tree_num_leaves(&fast), qtm_tree_num_leaves(&slow));
        qtm_tree_free(&fast);
        qtm_tree_free(&slow);
    }
}

static void test_oracles_reject(int d)
{
    /* An unbalanced tree: level-3 boxes next to a level-1 leaf. */
    qtm_tree t;
    qtm_tree_init(&t, d, 4);
    qtm_tree_add_split(&t, 0, 0);
    qtm_tree_add_split(&t, 1, 0);
    qtm_tree_add_split(&t, 2, 1); /* x = 1: touches the level-1 leaf at x = 1 */
    qtm_tree_close(&t, 0);
    CHECK(qtm_tree_is_complete(&t), "d=%d: chain tree is complete", d);
    CHECK(!qtm_tree_is_balanced(&t), "d=%d: chain tree must be unbalanced", d);
    qtm_tree_close(&t, 1);
    CHECK(qtm_tree_is_balanced(&t), "d=%d: balanced after close", d);
    /* A split box whose parent is not split is not a tree. */
    qtm_tree u;
    qtm_tree_init(&u, d, 4);
    qtm_tree_add_split(&u, 2, 3);
    qtm_tree_close(&u, 0); /* adds ancestors: complete */
    CHECK(qtm_tree_is_complete(&u), "d=%d: closed tree complete", d);
    u.n[1] = 0; /* drop the ancestor */
    CHECK(!qtm_tree_is_complete(&u), "d=%d: orphan split must be rejected", d);
    qtm_tree_free(&t);
    qtm_tree_free(&u);
}

int main(void)
{
    for (int d = 2; d <= 3; d++) {
        test_keys(d);
        test_oracles_reject(d);
        test_balance(d, d == 2 ? 7 : 5, d == 2 ? 300 : 120, 0);
        test_balance(d, d == 2 ? 7 : 5, d == 2 ? 200 : 60, 1);
        printf("d=%d: keys, oracles, face and strong balance vs brute force done\n", d);
    }
    if (failures)
        fprintf(stderr, "%d failure(s)\n", failures);
    return failures ? 1 : 0;
}

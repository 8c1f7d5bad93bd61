/* Fixpoint: seed the (2r+1)^d block of every point at its current level, close the tree
 * under parent and balance rules, and raise each point whose block got split. Levels
 * only grow and are bounded by `finest`, so the loop ends; in practice it takes a few
 * rounds. */
#include "point_refine.h"
#include "key_sort.h"
#include <stdlib.h>

qtm_key qtm_point_box(int d, const uint64_t *pos_i, int finest, int L)
{
    uint64_t x[QTM_MAX_DIM];
    for (int a = 0; a < d; a++)
        x[a] = pos_i[a] >> (finest - L);
    return qtm_key_encode(d, x);
}

/* Visits the boxes of the (2r+1)^d block around b at level L that lie inside the root:
 * fn returns non-zero to stop (that value is returned). */
typedef int (*block_fn)(qtm_tree *t, int L, qtm_key q, size_t *hints);

static int for_block(qtm_tree *t, int L, qtm_key b, int r, block_fn fn, size_t *hints)
{
    const int d = t->d;
    uint64_t x[QTM_MAX_DIM], y[QTM_MAX_DIM];
    qtm_key_decode(d, b, x);
    const uint64_t side = L >= 64 ? ~0ULL : (1ULL << L);
    int w = 2 * r + 1, nb = 1;
    for (int a = 0; a < d; a++)
        nb *= w;
    for (int c = 0; c < nb; c++) {
        int cc = c, inside = 1;
        for (int a = 0; a < d; a++) {
            int64_t o = cc % w - r;
            cc /= w;
            if ((o < 0 && x[a] < (uint64_t)(-o)) || (o > 0 && x[a] + (uint64_t)o >= side))
                inside = 0;
            y[a] = x[a] + (uint64_t)o;
        }
        if (!inside)
            continue;
        int rc = fn(t, L, qtm_key_encode(d, y), hints);
        if (rc)
            return rc;
    }
    return 0;
}

/* Points are visited in Morton order, so consecutive lookups are near each other in the
 * level arrays: gallop from the previous position (one hint per level). */
static int is_split_fn(qtm_tree *t, int L, qtm_key q, size_t *hints) { return qtm_tree_is_split_near(t, L, q, &hints[L]); }
static int seed_fn(qtm_tree *t, int L, qtm_key q, size_t *hints)
{
    (void)hints;
    return L >= 1 && qtm_tree_add_node(t, L, q) ? -1 : 0;
}

int qtm_refine_points(qtm_tree *t, size_t n, const uint64_t *pos, int finest, int *level, int radius,
                      int balance, int uniform_level, size_t *bad)
{
    const int d = t->d;
    unsigned char *raised = calloc(n ? n : 1, 1);
    uint32_t *order = malloc((n ? n : 1) * sizeof *order);
    qtm_key *mk = malloc((n ? n : 1) * sizeof *mk);
    size_t hints[128] = {0};
    int rc = (!raised || !order || !mk) ? -1 : 0;
    for (size_t i = 0; i < n && rc == 0; i++) {
        order[i] = (uint32_t)i;
        mk[i] = qtm_point_box(d, pos + i * (size_t)d, finest, finest);
    }
    if (rc == 0)
        rc = qtm_key_sort_index(mk, order, n, d * finest);
    free(mk);
    qtm_tree_clear(t);
    if (uniform_level > 0) /* all boxes of level uniform_level - 1 split: keys 0 .. 2^(d L) - 1 */
        for (qtm_key k = 0; k < ((qtm_key)1 << (d * (uniform_level - 1))) && rc == 0; k++)
            rc = qtm_tree_add_split(t, uniform_level - 1, k);
    for (size_t i = 0; i < n && rc == 0; i++)
        rc = for_block(t, level[i], qtm_point_box(d, pos + i * (size_t)d, finest, level[i]), radius, seed_fn, hints);
    /* Rounds: close (incrementally), raise every point whose block is split, seed the
     * blocks of the raised points, until no point moves. Seeds accumulate, so each
     * tree contains the previous one and levels only grow. */
    while (rc == 0) {
        if (qtm_tree_close(t, balance)) {
            rc = -1;
            break;
        }
        int changed = 0;
        for (size_t k = 0; k < n && rc == 0; k++) {
            size_t i = order[k];
            const uint64_t *p = pos + i * (size_t)d;
            if (!for_block(t, level[i], qtm_point_box(d, p, finest, level[i]), radius, is_split_fn, hints))
                continue;
            changed = 1;
            raised[i] = 1;
            /* while the block stays split one level finer in this tree (contained in
             * the final one), go on */
            do {
                if (level[i] + 1 > finest) {
                    *bad = i;
                    rc = -2;
                    break;
                }
                level[i]++;
            } while (for_block(t, level[i], qtm_point_box(d, p, finest, level[i]), radius, is_split_fn, hints));
        }
        if (rc || !changed)
            break;
        for (size_t i = 0; i < n && rc == 0; i++)
            if (raised[i]) {
                raised[i] = 0;
                rc = for_block(t, level[i], qtm_point_box(d, pos + i * (size_t)d, finest, level[i]), radius, seed_fn,
                               hints);
            }
    }
    free(raised);
    free(order);
    return rc;
}

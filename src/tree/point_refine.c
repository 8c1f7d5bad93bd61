/* Fixpoint: seed the 3^d block of every point at its current level, close the tree
 * under parent and balance rules, and raise each point whose block got split. Levels
 * only grow and are bounded by `finest`, so the loop ends; in practice it takes a few
 * rounds. */
#include "point_refine.h"

qtm_key qtm_point_box(int d, const uint64_t *pos_i, int finest, int L)
{
    uint64_t x[QTM_MAX_DIM];
    for (int a = 0; a < d; a++)
        x[a] = pos_i[a] >> (finest - L);
    return qtm_key_encode(d, x);
}

/* Is any box of the 3^d block around b at level L split? */
static int block_split(const qtm_tree *t, int L, qtm_key b)
{
    const int d = t->d;
    int nb = 1;
    for (int a = 0; a < d; a++)
        nb *= 3;
    for (int c = 0; c < nb; c++) {
        int off[QTM_MAX_DIM] = {0, 0, 0}, cc = c;
        for (int a = 0; a < d; a++) {
            off[a] = cc % 3 - 1;
            cc /= 3;
        }
        qtm_key q;
        if (qtm_key_offset(d, L, b, off, &q) && qtm_tree_is_split(t, L, q))
            return 1;
    }
    return 0;
}

/* Makes every box of the 3^d block around b at level L a node of the tree. */
static int seed_block(qtm_tree *t, int L, qtm_key b)
{
    const int d = t->d;
    int nb = 1;
    for (int a = 0; a < d; a++)
        nb *= 3;
    for (int c = 0; c < nb; c++) {
        int off[QTM_MAX_DIM] = {0, 0, 0}, cc = c;
        for (int a = 0; a < d; a++) {
            off[a] = cc % 3 - 1;
            cc /= 3;
        }
        qtm_key q;
        if (qtm_key_offset(d, L, b, off, &q) && L >= 1 && qtm_tree_add_node(t, L, q))
            return -1;
    }
    return 0;
}

int qtm_refine_points(qtm_tree *t, size_t n, const uint64_t *pos, int finest, int *level,
                      size_t *bad)
{
    const int d = t->d;
    for (;;) {
        qtm_tree_clear(t);
        for (size_t i = 0; i < n; i++)
            if (seed_block(t, level[i], qtm_point_box(d, pos + i * (size_t)d, finest, level[i])))
                return -1;
        if (qtm_tree_close(t, 1))
            return -1;
        int changed = 0;
        for (size_t i = 0; i < n; i++) {
            const uint64_t *p = pos + i * (size_t)d;
            if (!block_split(t, level[i], qtm_point_box(d, p, finest, level[i])))
                continue;
            changed = 1;
            /* The current tree is contained in the final one (every seed is a lower
             * bound), so while the block stays split one level finer, go on. */
            do {
                if (level[i] + 1 > finest) {
                    *bad = i;
                    return -2;
                }
                level[i]++;
            } while (block_split(t, level[i], qtm_point_box(d, p, finest, level[i])));
        }
        if (!changed)
            return 0;
    }
}

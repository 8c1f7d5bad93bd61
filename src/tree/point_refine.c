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

/* Visits the boxes of the block [b + lo, b + hi] (per axis, in boxes of level L) that
 * lie inside the root: fn returns non-zero to stop (that value is returned). */
typedef int (*block_fn)(qtm_tree *t, int L, qtm_key q, size_t *hints);

static int for_block(qtm_tree *t, int L, qtm_key b, const int *lo, const int *hi, block_fn fn, size_t *hints)
{
    const int d = t->d;
    uint64_t x[QTM_MAX_DIM], y[QTM_MAX_DIM];
    qtm_key_decode(d, b, x);
    const uint64_t side = L >= 64 ? ~0ULL : (1ULL << L);
    int nb = 1;
    for (int a = 0; a < d; a++)
        nb *= hi[a] - lo[a] + 1;
    for (int c = 0; c < nb; c++) {
        int cc = c, inside = 1;
        for (int a = 0; a < d; a++) {
            int w = hi[a] - lo[a] + 1;
            int64_t o = cc % w + lo[a];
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

typedef struct radius_shape {
    int r;
} radius_shape;

static int radius_block(void *user, size_t i, int L, int *seed_lo, int *seed_hi, int *chk_lo, int *chk_hi)
{
    (void)i;
    (void)L;
    const radius_shape *rs = user;
    for (int a = 0; a < QTM_MAX_DIM; a++) {
        seed_lo[a] = chk_lo[a] = -rs->r;
        seed_hi[a] = chk_hi[a] = rs->r;
    }
    return 0;
}

int qtm_refine_points(qtm_tree *t, size_t n, const uint64_t *pos, int finest, int *level, int radius,
                      int balance, int uniform_level, size_t *bad)
{
    radius_shape rs = {radius};
    return qtm_refine_points_shaped(t, n, pos, finest, level, radius_block, &rs, balance, uniform_level, bad);
}

int qtm_refine_points_radius_sized(qtm_tree *t, size_t n, const uint64_t *pos, int finest, int *level, int radius,
                                   int balance, int uniform_level, qtm_split_rule rule, void *rule_user, size_t *bad)
{
    radius_shape rs = {radius};
    return qtm_refine_points_sized(t, n, pos, finest, level, radius_block, &rs, balance, uniform_level, rule,
                                   rule_user, bad);
}

/* seed: makes the seed boxes of point i's block at level L nodes (-1 out of memory);
 * otherwise returns non-zero when one of its checked boxes is split or the point has
 * no block at level L. */
static int point_block(qtm_tree *t, const uint64_t *p, int finest, size_t i, int L, qtm_block_shape shape, void *user,
                       int seed, size_t *hints)
{
    int slo[QTM_MAX_DIM], shi[QTM_MAX_DIM], clo[QTM_MAX_DIM], chi[QTM_MAX_DIM];
    if (shape(user, i, L, slo, shi, clo, chi))
        return seed ? 0 : 1;
    qtm_key b = qtm_point_box(t->d, p, finest, L);
    return seed ? for_block(t, L, b, slo, shi, seed_fn, hints) : for_block(t, L, b, clo, chi, is_split_fn, hints);
}

/* The size rule's splits, from box (L, k) down (t NULL: only asks the rule). */
static int rule_seed(qtm_tree *t, int d, int L, qtm_key k, qtm_split_rule rule, void *user)
{
    int r = rule(user, L, k);
    if (r <= 0)
        return r < 0 ? -4 : 0;
    if (t && qtm_tree_add_split(t, L, k))
        return -1;
    for (unsigned c = 0; c < (1u << d); c++) {
        r = rule_seed(t, d, L + 1, qtm_key_child(d, k, c), rule, user);
        if (r)
            return r;
    }
    return 0;
}

int qtm_tree_seed_rule(qtm_tree *t, int d, qtm_split_rule rule, void *user)
{
    return rule_seed(t, d, 0, 0, rule, user);
}

int qtm_refine_points_shaped(qtm_tree *t, size_t n, const uint64_t *pos, int finest, int *level, qtm_block_shape shape,
                             void *user, int balance, int uniform_level, size_t *bad)
{
    return qtm_refine_points_sized(t, n, pos, finest, level, shape, user, balance, uniform_level, NULL, NULL, bad);
}

int qtm_refine_points_sized(qtm_tree *t, size_t n, const uint64_t *pos, int finest, int *level, qtm_block_shape shape,
                            void *user, int balance, int uniform_level, qtm_split_rule rule, void *rule_user,
                            size_t *bad)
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
    if (rule && rc == 0)
        rc = rule_seed(t, d, 0, 0, rule, rule_user);
    for (size_t i = 0; i < n && rc == 0; i++)
        rc = point_block(t, pos + i * (size_t)d, finest, i, level[i], shape, user, 1, hints);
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
            if (!point_block(t, p, finest, i, level[i], shape, user, 0, hints))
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
            } while (point_block(t, p, finest, i, level[i], shape, user, 0, hints));
        }
        if (rc || !changed)
            break;
        for (size_t i = 0; i < n && rc == 0; i++)
            if (raised[i]) {
                raised[i] = 0;
                rc = point_block(t, pos + i * (size_t)d, finest, i, level[i], shape, user, 1, hints);
            }
    }
    free(raised);
    free(order);
    return rc;
}

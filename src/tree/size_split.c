/* The size field as a split rule (size_split.h). */
#include "size_split.h"
#include <math.h>

void qtm_size_split_init(qtm_size_split *r, qtm_context *ctx, const qtm_options *opt, const qtm_root *root,
                         double factor, double reach, int max_level)
{
    r->ctx = ctx;
    qtm__size_of(opt, &r->size);
    r->size.probe = qtm_root_box_side(root, 8); /* a callback sampled at least every root side / 256 */
    r->root = root;
    r->factor = factor;
    r->reach = reach;
    r->max_level = max_level;
    r->max_splits = opt && opt->max_vertices && opt->max_vertices != SIZE_MAX ? opt->max_vertices / 3 : 0;
    r->nsplits = 0;
    r->depth = 0;
    r->st = QTM_OK;
}

int qtm_size_split_rule(void *user, int L, qtm_key k)
{
    qtm_size_split *r = user;
    uint64_t x[2];
    qtm_key_decode(2, k, x);
    double l = qtm_root_box_side(r->root, L), e = r->reach * l;
    double x0 = qtm_root_coord(r->root, 0, L, x[0]), y0 = qtm_root_coord(r->root, 1, L, x[1]);
    double w[2], hm = qtm__size_box_min(&r->size, x0 - e, y0 - e, x0 + l + e, y0 + l + e, w);
    if (!(hm > 0)) {
        r->st = qtm__size_bad(r->ctx, hm, w);
        return -1;
    }
    if (!(r->factor * l > hm))
        return 0;
    if (L > r->max_level) {
        r->st = qtm__fail(r->ctx, QTM_ERR_LIMIT,
                          "the size field asks for edges of %g near (%.17g, %.17g): boxes that small are finer "
                          "than double precision allows at this coordinate magnitude",
                          hm, w[0], w[1]);
        return -1;
    }
    if (r->max_splits && ++r->nsplits > r->max_splits) {
        r->st = qtm__fail_vertex_limit(r->ctx, "the size field needs more than %zu boxes: more than the vertex "
                                       "limit %zu allows", r->nsplits, 3 * r->max_splits);
        return -1;
    }
    if (L + 1 > r->depth)
        r->depth = L + 1;
    return 1;
}

int qtm_size_split_depth(const qtm_size_split *r) { return r->depth; }

int qtm_size_split_point_level(qtm_size_split *r, const double *p, int L0, double radius)
{
    for (int L = L0 < 0 ? 0 : L0;; L++) {
        double l = qtm_root_box_side(r->root, L), e = radius * l;
        double w[2], hm = qtm__size_box_min(&r->size, p[0] - e, p[1] - e, p[0] + e, p[1] + e, w);
        if (!(hm > 0)) {
            r->st = qtm__size_bad(r->ctx, hm, w);
            return -1;
        }
        if (r->factor * l <= hm)
            return L;
        if (L >= r->max_level) {
            r->st = qtm__fail(r->ctx, QTM_ERR_LIMIT,
                              "the size field asks for edges of %g near (%.17g, %.17g): boxes that small are finer "
                              "than double precision allows at this coordinate magnitude",
                              hm, w[0], w[1]);
            return -1;
        }
    }
}

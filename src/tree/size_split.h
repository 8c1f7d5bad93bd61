/* The user's size field as a split rule of the tree (qtm_split_rule): a box of side l
 * is split while factor * l exceeds the field's minimum over the box expanded by
 * reach * l on every side (where the midpoints of its elements' edges can be). Each
 * construction passes the factor its warp's edge lengths need (docs/size-field.md). */
#ifndef QTM_TREE_SIZE_SPLIT_H
#define QTM_TREE_SIZE_SPLIT_H

#include "../size/size_field.h"
#include "root_box.h"
#include "tree_key.h"

typedef struct qtm_size_split {
    qtm_context *ctx;
    qtm__size size;
    const qtm_root *root;
    double factor;     /* every element edge of a box of side l is < factor * l */
    double reach;      /* ... and its midpoint within reach * l of the box */
    int max_level;     /* deepest level a box may be split at */
    size_t max_splits; /* 0: none */
    size_t nsplits;
    int depth;         /* deepest split level + 2: the finest leaves' level + 1 */
    qtm_status st;     /* why the rule failed (message in ctx) */
} qtm_size_split;

/* Fills r for opt's field (r->size off when there is none: then no rule is needed).
 * max_splits from opt->max_vertices (a split adds about 3 vertices). */
void qtm_size_split_init(qtm_size_split *r, qtm_context *ctx, const qtm_options *opt, const qtm_root *root,
                         double factor, double reach, int max_level);
/* The rule: 1 split, 0 not, -1 failed (r->st and the message set). */
int qtm_size_split_rule(void *user, int L, qtm_key k);
/* For a construction that owns the boxes around a point (Theorem 4's blocks): the
 * first level L >= L0 at which factor * l <= the field's minimum over p +- radius * l
 * (l the side of level L), so that the rule splits no box of level L there; -1 when
 * it fails (r->st and the message set). */
int qtm_size_split_point_level(qtm_size_split *r, const double *p, int L0, double radius);
/* The level of the finest leaves the rule made (0: it split nothing). */
int qtm_size_split_depth(const qtm_size_split *r);

#endif

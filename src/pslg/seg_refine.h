/* Crowding rules C1 and C3 of paper Sec. 5 for a validated PSLG: the splits they
 * force, as nodes and split boxes of a qtm_tree (the 24-box and stronger balance
 * conditions, C2, are applied afterwards by the tree module). See docs/pslg-plan.md,
 * section 1. Prefix qtm_pslg_. */
#ifndef QTM_PSLG_SEG_REFINE_H
#define QTM_PSLG_SEG_REFINE_H

#include "pslg.h"
#include "../tree/root_box.h"
#include "../tree/tree.h"

/* C1: the level-L box containing vertex v (half-open boxes, qtm_root_locate) is
 * crowded when v's nearest foreign point is within 2*sqrt(2)*l (l = the box side);
 * level[v] (canonical vertices on a segment or isolated; -1 for the others) becomes
 * the first level at which it is not, and that box is made a node of t.
 * C3: a box b is crowded by segment s when s meets b (exact test against the box's
 * exact corner coordinates) and the piece of s inside b comes within 2*sqrt(2)*l of a
 * point foreign to s; every such box is split in t, recursively from the root.
 * Both comparisons carry the relative margin 1e-9 of the Theorem 1 mesher (a box is
 * called crowded unless it is clearly not), so rounding never under-refines.
 * t must be a 2D tree for root with at least root->finest + 1 levels; it is left
 * open (call qtm_tree_close). Returns 0; -1 out of memory; -2 when a box would have
 * to be split below root->finest: *bad is then the vertex (< nv) or nv + the
 * segment whose features are too close for double precision. */
int qtm_pslg_refine(const qtm_pslg *g, const qtm_root *root, qtm_tree *t, int *level,
                    size_t *bad);

/* 1 when segment ab meets the closed box [x0, x1] x [y0, y1], exactly. */
int qtm_pslg_segment_meets_box(const double a[2], const double b[2], double x0, double y0,
                               double x1, double y1);

#endif

/* Gadgets for points that are not central (Theorem 2, coarse kind; docs/nonobtuse.md
 * sec. 3): the Lemma 3 triangulation with its interior points 9, 10, 11 moved, one
 * placement per closed subcell of x - y, from tools/tilegen/nonobtuse_table.py, which
 * checks each exactly (tests/test_nonobtuse_table.c again, in integers). Module prefix
 * qtm_nonobtuse_table_. Constant tables only, thread-safe. */
#ifndef QTM_NONOBTUSE_TABLE_H
#define QTM_NONOBTUSE_TABLE_H

/* Subcells per axis of [0, 1/2] (side 1/(2 N)). */
int qtm_nonobtuse_table_n(void);

/* Subcell (i, j) in the canonical frame (x - y rotated into quadrant 0, surrounding
 * box side 1: a = i-th, b = j-th interval): 1 and steiner[3][2] (canonical
 * coordinates of points 9, 10, 11) when it has a gadget, else 0 (also for i, j out of
 * range). */
int qtm_nonobtuse_table_get(int i, int j, double steiner[3][2]);

/* The canonical subcell of a point in quadrant q (0: ++, 1: -+, 2: --, 3: +-) whose
 * per-axis subcell indices of |x - y| are ix, iy: rotating by -q quarter turns swaps
 * the axes for odd q. */
void qtm_nonobtuse_table_canon(int q, int ix, int iy, int *i, int *j);

#endif

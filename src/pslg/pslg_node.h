/* The bucketing quadtree node of qtm_pslg (private to src/pslg). */
#ifndef QTM_PSLG_NODE_H
#define QTM_PSLG_NODE_H

#include "pslg.h"

struct qtm_pslg_node {
    double x0, y0, x1, y1;  /* box in coordinates translated by (g->cx, g->cy),
                               unexpanded; items meet the box grown by g->tol */
    int32_t child;          /* first of 4 consecutive children (SW, SE, NW, NE), or -1 */
    uint32_t first, count;  /* leaf items: g->items[first .. first+count-1]: segment s
                               (< nseg) or canonical vertex nseg + v */
    uint32_t nseg;          /* segment items in the subtree (rays skip nodes without) */
};

#endif

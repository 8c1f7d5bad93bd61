/* A static bounding-box hierarchy over points or segments, used by the mesh checker to
 * find vertices on edges and crossing boundary edges in O(n log n) (no O(n^2) scans).
 * Built by median splits (quickselect) on item centres along the wider axis, so its
 * depth is O(log n) whatever the grading of the mesh. Private to src/check. */
#ifndef QTM_CHECK_BVH_H
#define QTM_CHECK_BVH_H

#include <stddef.h>
#include <stdint.h>

typedef struct qtm_check_bvh_node {
    double box[4];          /* xmin, ymin, xmax, ymax of everything below */
    uint32_t start, count;  /* leaf: ids[start .. start+count-1]; count 0: inner node */
    uint32_t left, right;   /* children (inner nodes) */
} qtm_check_bvh_node;

typedef struct qtm_check_bvh {
    qtm_check_bvh_node *nodes;
    size_t nnodes;
    uint32_t *ids;          /* item ids in leaf order */
    size_t nitems;
} qtm_check_bvh;

/* Fills box[4] (xmin, ymin, xmax, ymax) of item id. */
typedef void (*qtm_check_box_fn)(const void *user, uint32_t id, double box[4]);

/* Builds the hierarchy over the items ids[0..n-1] (copied). Returns 0, or -1 when out
 * of memory (then *t is left empty and needs no free). */
int qtm_check_bvh_build(qtm_check_bvh *t, const uint32_t *ids, size_t n, qtm_check_box_fn box,
                        const void *user);
void qtm_check_bvh_free(qtm_check_bvh *t);

/* Visits every item whose node boxes all intersect qbox (closed intersection) and pass
 * node_ok (may be NULL: accept all). item() returns non-zero to stop the query early.
 * Returns 0 when done, 1 when stopped, -1 when out of memory for the traversal stack. */
typedef int (*qtm_check_node_fn)(const void *user, const double box[4]);
typedef int (*qtm_check_item_fn)(void *user, uint32_t id);
int qtm_check_bvh_query(const qtm_check_bvh *t, const double qbox[4], qtm_check_node_fn node_ok,
                        qtm_check_item_fn item, void *user);

#endif

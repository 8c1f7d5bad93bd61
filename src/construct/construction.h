/* A point-set construction (Theorems 1, 2 and 4) as the driver, src/mesh_pipeline.c,
 * runs it: the driver owns the stages' order and the state they share
 * (qtm_point_mesh); a construction supplies what differs between the theorems (its
 * separation rule and block shape, its warp, its elements) as the stage functions
 * below. docs/architecture.md explains why the interface has this shape. */
#ifndef QTM_CONSTRUCTION_H
#define QTM_CONSTRUCTION_H

#include "../core.h"
#include "../tree/root_box.h"
#include "../tree/tree.h"
#include <stddef.h>
#include <stdint.h>

/* The state of one run, filled stage by stage. Distances are in units of the root
 * side divided by 2^scale_exp (an exact power-of-two scaling), so squares neither
 * overflow for coordinates near 1e300 nor underflow near 1e-300. */
typedef struct qtm_construction qtm_construction;

typedef struct qtm_point_mesh {
    const qtm_construction *c; /* the construction being run */
    qtm_context *ctx;
    const qtm_options *opt;
    size_t n;              /* distinct points, vertices 0 .. n-1 of the mesh */
    const double *pts;
    qtm_root root;         /* root box stage */
    int scale_exp;
    double *scaled;        /* 2n: pts * 2^-scale_exp */
    double *nn2;           /* n: squared distance to the nearest neighbour (the construction's norm) */
    size_t *nni;           /* n: that neighbour */
    uint64_t *pos;         /* 2n: integer coordinates at level root.finest */
    int *level;            /* n: required level, then the level of the point's box */
    int uniform_level;     /* max_size: every box of this level is a node (0: off) */
    struct qtm_size_split *size_rule; /* the user's size field during refine (NULL: none) */
    int size_depth;        /* the level of the finest leaves the size field made (0: none) */
    qtm_tree tree;         /* refine and balance stages */
    qtm_mesh *m;           /* emit stage */
} qtm_point_mesh;

typedef enum { QTM_NN_EUCLIDEAN, QTM_NN_MAX_NORM } qtm_nn_norm;
typedef enum { QTM_REDUCE_COARSEN, QTM_REDUCE_ACUTE } qtm_reducer;

struct qtm_construction {
    const char *name;      /* "theorem1", "theorem2", "theorem4" */
    int min_box_ulps_log2; /* root box: smallest box 2^this ulps (0: QTM_ROOT_MIN_BOX_ULPS_LOG2) */
    qtm_nn_norm norm;      /* the distance the separation rule is stated in */
    int balance;           /* qtm_tree_close rule: 1 face (Thms 1, 2), 2 strong (Thm 4) */
    qtm_reducer reducer;   /* the size reduction that keeps this construction's bound */
    size_t self_size;      /* the construction's own state, zeroed by the driver */
    /* tables that do not depend on the input (box patterns) */
    qtm_status (*init)(void *self, qtm_point_mesh *pm);
    /* pm->level from pm->nn2 (C1/C2 and the construction's separation), pm->uniform_level
     * from max_size */
    qtm_status (*required_levels)(void *self, qtm_point_mesh *pm);
    /* pm->tree: the refinement fixpoint (src/tree/point_refine.c) with the construction's
     * block shape; the driver closes the tree under `balance` afterwards */
    qtm_status (*refine)(void *self, qtm_point_mesh *pm);
    /* where box corners move to the points (Theorem 1), or the cells each point's
     * construction takes (Theorems 2 and 4) */
    qtm_status (*warp)(void *self, qtm_point_mesh *pm);
    /* the elements into pm->m (created by the driver, no vertices yet); every element is
     * checked against the bound as it is made */
    qtm_status (*emit)(void *self, qtm_point_mesh *pm);
    void (*release)(void *self);
    /* 0 in production; a test hook's variant of the construction otherwise (Theorem 4:
     * grid shifting of depth test_variant - 1, qtm__test_theorem4_grid_shift) */
    int test_variant;
};

extern const qtm_construction qtm_theorem1;  /* aspect ratio <= 4 (src/construct/theorem1.c) */
extern const qtm_construction qtm_theorem2;  /* nonobtuse (src/construct/theorem2.c) */
extern const qtm_construction qtm_theorem4;  /* acute tiles (src/construct/theorem4_tiles.c) */

#endif

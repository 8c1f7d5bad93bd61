/* The root box and exact box-corner coordinates, any dimension 1..3.
 *
 * The paper only needs a root box a constant times the input's diameter with its sides
 * well away from the points (Sec. 2). We take side S = 8 * h0, where h0 is the
 * smallest power of two >= the bounding square's side, and an origin that is a
 * multiple of h0/2 near the concentric position. Then every corner of a box of level
 * L >= 4 is a multiple of S/2^L and is an exactly representable double while
 * |coordinate| / (S/2^L) < 2^53; `finest` is the deepest level whose boxes are at
 * least 2^12 ulps wide, the precise point at which points are "too close for double
 * precision". The margin between the points and the root's sides is >= 3*h0. */
#ifndef QTM_ROOT_BOX_H
#define QTM_ROOT_BOX_H

#include "../core.h"
#include <stddef.h>
#include <stdint.h>

typedef struct qtm_root {
    int d;
    double origin[3];
    double side;        /* a power of two */
    int finest;         /* deepest usable level */
    double max_coord;   /* largest |coordinate| of the root box: the ulp scale */
} qtm_root;

/* The default smallest box: 2^12 ulps of the root box's largest coordinate, a margin
 * for constructions that place points at fractions of a box (acute tiles, segment
 * crossings). A construction whose vertices are all box corners, their midpoints and
 * input points (Theorem 1) may go down to a few ulps (qtm_root_set_min_box). */
#define QTM_ROOT_MIN_BOX_ULPS_LOG2 12

/* Returns 0; -1 if the points have zero extent or are not finite; -2 if the root box
 * (8 to 16 times the bounding square) would overflow. */
int qtm_root_init(qtm_root *r, int d, size_t n, const double *pts, int key_max_level);
/* Sets finest to the deepest level whose boxes are at least 2^ulps_log2 ulps wide
 * (and below key_max_level). */
void qtm_root_set_min_box(qtm_root *r, int ulps_log2, int key_max_level);
/* The 2D meshers' call: qtm_root_init at the 2D key depth, its failures turned into
 * QTM_ERR_INPUT with the message users see. */
qtm_status qtm_root_init_2d(qtm_context *ctx, qtm_root *r, size_t n, const double *pts);
/* Side of a box of the given level. */
double qtm_root_box_side(const qtm_root *r, int level);
/* Coordinate of grid line k of the given level along an axis: origin + k * side/2^level,
 * exact for level <= finest. */
double qtm_root_coord(const qtm_root *r, int axis, int level, uint64_t k);
/* Integer coordinates at the given level of the box containing p (half-open boxes,
 * decided exactly against the corner coordinates). */
void qtm_root_locate(const qtm_root *r, const double *p, int level, uint64_t out[]);

#endif

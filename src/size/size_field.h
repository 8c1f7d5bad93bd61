/* The user's size field inside the library (docs/size-field.md): the background-mesh
 * field object (background_field.c) and one view of "the size field of these options"
 * that every construction and reducer asks (size_rule.c). Prefix qtm__size. */
#ifndef QTM_SIZE_FIELD_H
#define QTM_SIZE_FIELD_H

#include "../core.h"

/* What a failed qtm__size_field_build blames (so a file reader can name the line). */
enum { QTM__SF_BAD_NONE = 0, QTM__SF_BAD_VERTEX = 1, QTM__SF_BAD_TRIANGLE = 2 };

/* qtm_size_field_new with the culprit reported: *bad_kind one of QTM__SF_BAD_*,
 * *bad_index its 0-based index. */
qtm_status qtm__size_field_build(qtm_context *ctx, size_t nv, const double *xy, const double *h, size_t nt,
                                 const uint32_t *tri, qtm_size_field **out, int *bad_kind, size_t *bad_index);
/* The field's exact minimum over the box [lo, hi] (the part inside the background
 * mesh; +INFINITY when the box misses it): a linear function's minimum over a
 * triangle clipped to the box is at a vertex of the clipped polygon. *where: a point
 * where it is attained. */
double qtm__size_field_box_min(const qtm_size_field *f, const double lo[2], const double hi[2], double where[2]);

/* The size field of one generate call: the user's callback, or the background field
 * when the callback is qtm_size_field_eval (then minima are exact), or none. Plain
 * pointers, copied by value into the reducers' parameters. */
typedef struct qtm__size {
    qtm_size_fn fn;            /* NULL: no size field */
    void *user;
    const qtm_size_field *bg;  /* fn == qtm_size_field_eval: its field */
    double probe;              /* a callback's samples in a box are at most this far
                                  apart (up to 33 per axis; 0: 3 per axis) */
} qtm__size;

/* The field of opt (none for NULL opt or no callback). */
void qtm__size_of(const qtm_options *opt, qtm__size *s);
static inline int qtm__size_on(const qtm__size *s) { return s->fn != NULL; }
/* h at (x, y). */
double qtm__size_at(const qtm__size *s, double x, double y);
/* min h over the box [x0, x1] x [y0, y1]: exact for the background field, the
 * smallest of a grid of samples for a callback: 3x3 (corners, side midpoints,
 * centre), finer in boxes wider than 2 probe (at most 33x33).
 * A value that is not > 0 (0, negative, NaN) is returned as soon as it is seen, with
 * *where set to its point (the caller reports it with qtm__size_bad). */
double qtm__size_box_min(const qtm__size *s, double x0, double y0, double x1, double y1, double where[2]);
/* QTM_ERR_INPUT: the field's value v at where is not a positive length. */
qtm_status qtm__size_bad(qtm_context *ctx, double v, const double where[2]);
/* The reducers' acceptance test: 1 when the edge ab is at most h at its midpoint
 * (always 1 without a field), else 0. */
int qtm__size_edge_ok(const qtm__size *s, const double *a, const double *b);
/* The same for the three edges of a triangle. */
static inline int qtm__size_tri_ok(const qtm__size *s, const double *a, const double *b, const double *c)
{
    return !s->fn || (qtm__size_edge_ok(s, a, b) && qtm__size_edge_ok(s, b, c) && qtm__size_edge_ok(s, c, a));
}

#endif

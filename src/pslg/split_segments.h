/* Segments through input vertices: split there, as Triangle does.
 *
 * A boundary given by its corners with other input points on it is unambiguous, so it
 * is valid input: each segment is replaced by its pieces between the vertices lying
 * exactly on it (exact predicate), each piece keeping the segment's marker and source
 * line and remembering the segment it came from (qtm_input.seg_orig), so later
 * messages name the user's segment. Crossing and overlapping segments stay errors.
 * Prefix qtm_pslg_split_. */
#ifndef QTM_PSLG_SPLIT_SEGMENTS_H
#define QTM_PSLG_SPLIT_SEGMENTS_H

#include "../core.h"

typedef struct qtm_split_input {
    qtm_input view;     /* the input with the pieces as its segments; points, holes,
                           regions and the rest are shared with the original (borrowed) */
    size_t nsplit;      /* user segments that were split (0: view is the input itself) */
    size_t nvertices;   /* (segment, vertex) incidences split at */
    uint32_t *seg, *line, *orig; /* owned arrays of the view (NULL when nsplit = 0) */
    int32_t *marker;
} qtm_split_input;

/* Fills *out (the original must outlive it). Validation failures other than vertices
 * on segments (crossings, overlaps, zero length, duplicates) are returned as
 * qtm_pslg_build reports them. Adds a context warning saying how many were split. */
qtm_status qtm_pslg_split_at_vertices(qtm_context *ctx, const qtm_input *in, qtm_split_input *out);
void qtm_pslg_split_free(qtm_split_input *s);

/* A segment s cut at a vertex w, and where along s: qtm_pslg_cut_position, the
 * coordinate of w on the segment's longer axis, negated when the segment runs towards
 * smaller values, so it grows from the first endpoint a to b (exact: points on one
 * line have distinct coordinates on that axis). Sorted by qtm_pslg_cmp_cut: by
 * segment, then along it. Shared with split_crossings.c. */
typedef struct qtm_pslg_cut {
    uint32_t s, w;
    double t;
} qtm_pslg_cut;
double qtm_pslg_cut_position(const double a[2], const double b[2], const double w[2]);
int qtm_pslg_cmp_cut(const void *pa, const void *pb);

#endif

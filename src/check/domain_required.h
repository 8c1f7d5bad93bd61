/* What a mesh of a polygonal domain must contain (Triangle's rule).
 *
 * A hole point eats its region up to the enclosing segments, so input vertices and
 * segments with the domain on neither side are in no triangle: Triangle keeps such
 * vertices in its .node, unused, and drops the segments. The checker asks this module
 * which ones are required: a segment with the domain on at least one side, a vertex
 * on such a segment or strictly inside the domain. It also gives the domain's area.
 * Computed by the PSLG module (exact face classification, docs/pslg-input.md); when
 * the segments define no domain (open polylines, Theorem 6) everything is required. */
#ifndef QTM_CHECK_DOMAIN_REQUIRED_H
#define QTM_CHECK_DOMAIN_REQUIRED_H

#include "mesh_check.h"

typedef struct qtm_check_required {
    int known;             /* 1: the segments bound a domain and the fields below are set */
    unsigned char *seg;    /* nseg: 1 required (every piece of it bounds the domain) */
    unsigned char *pt;     /* n_input: 1 required */
    double domain_area;    /* area of the domain (polygons minus holes) */
} qtm_check_required;

/* 0, or -1 when out of memory. An input that is not a valid PSLG leaves known = 0. */
int qtm_check_required_init(const double *pts, size_t n, const qtm_check_pslg *pslg, qtm_check_required *r);
void qtm_check_required_free(qtm_check_required *r);

#endif

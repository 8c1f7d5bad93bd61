/* Required input vertices and segments of a polygonal domain (domain_required.h). */
#include "domain_required.h"
#include "../pslg/pslg.h"
#include "../pslg/split_segments.h"
#include <stdlib.h>
#include <string.h>

void qtm_check_required_free(qtm_check_required *r)
{
    free(r->seg);
    free(r->pt);
    memset(r, 0, sizeof *r);
}

int qtm_check_required_init(const double *pts, size_t n, const qtm_check_pslg *pslg, qtm_check_required *r)
{
    memset(r, 0, sizeof *r);
    if (!pslg || pslg->nseg == 0 || !pts || n == 0)
        return 0;
    /* a context of its own: a failure here only means "not known", never a message */
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_pslg *g = NULL;
    qtm_split_input sp;
    memset(&sp, 0, sizeof sp);
    int rc = 0;
    if (!ctx || qtm_input_new(ctx, 2, &in) != QTM_OK) {
        rc = -1;
        goto done;
    }
    for (size_t s = 0; s < 2 * pslg->nseg; s++)
        if (pslg->segments[s] >= n)
            goto done; /* not a PSLG of these points: everything stays required */
    qtm_status st = qtm_input_add_points(ctx, in, n, pts);
    if (st == QTM_OK)
        st = qtm_input_add_segments(ctx, in, pslg->nseg, pslg->segments, NULL);
    if (st == QTM_OK && pslg->nholes)
        st = qtm_input_add_holes(ctx, in, pslg->nholes, pslg->holes);
    if (st == QTM_OK)
        st = qtm_pslg_split_at_vertices(ctx, in, &sp);
    if (st == QTM_OK)
        st = qtm_pslg_build(ctx, &sp.view, QTM_PSLG_DOMAIN, &g);
    if (st == QTM_ERR_NOMEM) {
        rc = -1;
        goto done;
    }
    if (st != QTM_OK)
        goto done;
    r->seg = calloc(pslg->nseg, 1);
    r->pt = calloc(n, 1);
    if (!r->seg || !r->pt) {
        rc = -1;
        goto done;
    }
    /* A segment is required as one chain when every piece of it (split at the input
     * vertices on it) has the domain on a side; one only partly in the domain is not
     * checked as a chain (the area check still covers it). Vertices of the pieces in
     * the domain are required: canonical index first, then copied to duplicates. */
    unsigned char *canon_req = r->pt;
    memset(r->seg, 1, pslg->nseg);
    for (size_t p = 0; p < g->nseg; p++) {
        if (!qtm_pslg_segment_bounds_domain(g, (uint32_t)p)) {
            r->seg[sp.view.seg_orig ? sp.view.seg_orig[p] : p] = 0;
            continue;
        }
        canon_req[g->seg[2 * p]] = canon_req[g->seg[2 * p + 1]] = 1;
    }
    /* isolated vertices: required when strictly inside the domain */
    unsigned char *on_seg = calloc(n, 1);
    if (!on_seg) {
        rc = -1;
        goto done;
    }
    for (size_t h = 0; h < 2 * g->nseg; h++)
        on_seg[g->seg[h]] = 1;
    for (size_t v = 0; v < n; v++)
        if (g->canon[v] == v && !on_seg[v])
            canon_req[v] = g->face_in_domain[qtm_pslg_isolated_vertex_face(g, (uint32_t)v)];
    free(on_seg);
    for (size_t v = 0; v < n; v++)
        r->pt[v] = canon_req[g->canon[v]];
    r->domain_area = g->domain_area;
    r->known = 1;
done:
    if (rc || !r->known) {
        free(r->seg);
        free(r->pt);
        r->seg = NULL;
        r->pt = NULL;
        r->known = 0;
    }
    qtm_pslg_free(g);
    qtm_pslg_split_free(&sp);
    qtm_input_free(in);
    qtm_context_free(ctx);
    return rc;
}

/* Splitting segments at the input vertices on them (split_segments.h). */
#include "split_segments.h"
#include "pslg.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

double qtm_pslg_cut_position(const double a[2], const double b[2], const double w[2])
{
    int ax = fabs(b[0] - a[0]) >= fabs(b[1] - a[1]) ? 0 : 1;
    return b[ax] > a[ax] ? w[ax] : -w[ax];
}

int qtm_pslg_cmp_cut(const void *pa, const void *pb)
{
    const qtm_pslg_cut *a = pa, *b = pb;
    if (a->s != b->s)
        return a->s < b->s ? -1 : 1;
    if (a->t != b->t)
        return a->t < b->t ? -1 : 1;
    return (a->w > b->w) - (a->w < b->w);
}

void qtm_pslg_split_free(qtm_split_input *s)
{
    free(s->seg);
    free(s->line);
    free(s->orig);
    free(s->marker);
    memset(s, 0, sizeof *s);
}

qtm_status qtm_pslg_split_at_vertices(qtm_context *ctx, const qtm_input *in, qtm_split_input *out)
{
    memset(out, 0, sizeof *out);
    out->view = *in;
    qtm_pslg *g = NULL;
    qtm_status st = qtm_pslg_build(ctx, in, QTM_PSLG_COLLECT_ON_SEGMENT, &g);
    if (st != QTM_OK)
        return st;
    size_t n = g->n_on_segment;
    if (n == 0) {
        qtm_pslg_free(g);
        return QTM_OK;
    }
    qtm_pslg_cut *k = malloc(n * sizeof *k);
    if (!k) {
        qtm_pslg_free(g);
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory splitting segments at vertices");
    }
    for (size_t i = 0; i < n; i++) {
        uint32_t s = g->on_segment[2 * i], w = g->on_segment[2 * i + 1];
        const double *a = in->pts + 2 * (size_t)g->seg[2 * s], *b = in->pts + 2 * (size_t)g->seg[2 * s + 1];
        k[i].s = s;
        k[i].w = w;
        k[i].t = qtm_pslg_cut_position(a, b, in->pts + 2 * (size_t)w);
    }
    qtm_pslg_free(g);
    qsort(k, n, sizeof *k, qtm_pslg_cmp_cut);
    size_t m = 0; /* distinct incidences (a vertex on a box edge is listed by both boxes) */
    for (size_t i = 0; i < n; i++)
        if (m == 0 || k[i].s != k[m - 1].s || k[i].w != k[m - 1].w)
            k[m++] = k[i];
    size_t total = in->nseg + m;
    out->seg = malloc(2 * total * sizeof *out->seg);
    out->line = malloc(total * sizeof *out->line);
    out->orig = malloc(total * sizeof *out->orig);
    out->marker = malloc(total * sizeof *out->marker);
    if (!out->seg || !out->line || !out->orig || !out->marker) {
        free(k);
        qtm_pslg_split_free(out);
        out->view = *in;
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory splitting segments at vertices");
    }
    size_t p = 0, j = 0;
    for (size_t s = 0; s < in->nseg; s++) {
        uint32_t from = in->seg[2 * s];
        size_t first = j;
        for (; j < m && k[j].s == s; j++) {
            out->seg[2 * p] = from;
            out->seg[2 * p + 1] = k[j].w;
            from = k[j].w;
            out->orig[p++] = (uint32_t)s;
        }
        out->seg[2 * p] = from;
        out->seg[2 * p + 1] = in->seg[2 * s + 1];
        out->orig[p++] = (uint32_t)s;
        out->nsplit += j > first;
        for (size_t q = p - (j - first) - 1; q < p; q++) {
            out->line[q] = in->seg_line ? in->seg_line[s] : 0;
            out->marker[q] = in->seg_marker ? in->seg_marker[s] : 0;
            if (in->seg_orig)
                out->orig[q] = in->seg_orig[s];
        }
    }
    out->nvertices = m;
    out->view.nseg = out->view.seg_cap = total;
    out->view.seg = out->seg;
    out->view.seg_line = out->line;
    out->view.seg_orig = out->orig;
    out->view.seg_marker = out->marker;
    qtm__warn(ctx, "%zu segment%s passed through input vertices and %s split there (%zu vertices; "
              "the first: segment %u at vertex %u)", out->nsplit, out->nsplit == 1 ? "" : "s",
              out->nsplit == 1 ? "was" : "were", m, (unsigned)(in->seg_orig ? in->seg_orig[k[0].s] : k[0].s) + 1,
              (unsigned)k[0].w + 1);
    free(k);
    return QTM_OK;
}

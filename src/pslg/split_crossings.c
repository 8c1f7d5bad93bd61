/* Inserting the crossing points of crossing segments (split_crossings.h). */
#include "split_crossings.h"
#include "input_pslg.h"
#include "pslg.h"
#include "split_segments.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct xy_key {
    double x, y;
    uint32_t i; /* point index (existing) or UINT32_MAX - k (the k-th new point) */
} xy_key;

typedef struct piece {
    uint32_t lo, hi; /* endpoints, smaller first */
    uint32_t at;     /* position in the piece list */
} piece;

static int cmp_piece(const void *pa, const void *pb)
{
    const piece *a = pa, *b = pb;
    if (a->lo != b->lo)
        return a->lo < b->lo ? -1 : 1;
    if (a->hi != b->hi)
        return a->hi < b->hi ? -1 : 1;
    return (a->at > b->at) - (a->at < b->at);
}

static int cmp_u32(const void *pa, const void *pb)
{
    uint32_t a = *(const uint32_t *)pa, b = *(const uint32_t *)pb;
    return (a > b) - (a < b);
}

/* Several segments through (nearly) one point get rounded crossings that two of them
 * share: their pieces between two shared points are the same segment. Keeps the first
 * of each (its marker and user index); returns the new count. */
static size_t drop_duplicate_pieces(uint32_t *seg, int32_t *mark, uint32_t *line, uint32_t *orig, size_t p,
                                    piece *pc, uint32_t *keep)
{
    for (size_t i = 0; i < p; i++) {
        uint32_t a = seg[2 * i], b = seg[2 * i + 1];
        pc[i] = (piece){a < b ? a : b, a < b ? b : a, (uint32_t)i};
    }
    qsort(pc, p, sizeof *pc, cmp_piece);
    size_t nk = 0;
    for (size_t i = 0; i < p; i++)
        if (i == 0 || pc[i].lo != pc[i - 1].lo || pc[i].hi != pc[i - 1].hi)
            keep[nk++] = pc[i].at;
    if (nk == p)
        return p;
    qsort(keep, nk, sizeof *keep, cmp_u32); /* the survivors in their order */
    for (size_t i = 0; i < nk; i++) {
        uint32_t k = keep[i];
        seg[2 * i] = seg[2 * k];
        seg[2 * i + 1] = seg[2 * k + 1];
        mark[i] = mark[k];
        line[i] = line[k];
        orig[i] = orig[k];
    }
    return nk;
}

static int cmp_xy(const void *pa, const void *pb)
{
    const xy_key *a = pa, *b = pb;
    if (a->x != b->x)
        return a->x < b->x ? -1 : 1;
    if (a->y != b->y)
        return a->y < b->y ? -1 : 1;
    return (a->i > b->i) - (a->i < b->i);
}

/* The crossing of ab and cd (which cross properly), rounded, and clamped into both
 * segments' bounding boxes so a rounded point never lands outside them. */
static void crossing_point(const double *a, const double *b, const double *c, const double *d, double *p)
{
    double ux = b[0] - a[0], uy = b[1] - a[1], vx = d[0] - c[0], vy = d[1] - c[1];
    double den = ux * vy - uy * vx;
    double t = ((c[0] - a[0]) * vy - (c[1] - a[1]) * vx) / den;
    if (!(t > 0))
        t = 0;
    if (t > 1)
        t = 1;
    p[0] = a[0] + t * ux;
    p[1] = a[1] + t * uy;
    for (int k = 0; k < 2; k++) {
        double lo = fmax(fmin(a[k], b[k]), fmin(c[k], d[k]));
        double hi = fmin(fmax(a[k], b[k]), fmax(c[k], d[k]));
        p[k] = fmin(fmax(p[k], lo), hi);
    }
}

/* A new input: cur's points followed by nnew new ones, the given segments (with
 * markers, lines and user indices), and cur's holes, regions, point markers and
 * attributes and source. */
static qtm_status rebuild(qtm_context *ctx, const qtm_input *cur, size_t nnew, const double *newpts, size_t nseg,
                          const uint32_t *seg, const int32_t *mark, const uint32_t *line, const uint32_t *orig,
                          qtm_input **out)
{
    qtm_input *o = NULL;
    qtm_status st = qtm_input_new(ctx, 2, &o);
    if (st == QTM_OK)
        st = qtm_input_add_points(ctx, o, cur->n, cur->pts);
    if (st == QTM_OK)
        st = qtm_input_add_points(ctx, o, nnew, newpts);
    if (st == QTM_OK)
        st = qtm_pslg_input_add_segments(ctx, o, nseg, seg, mark, line);
    if (st == QTM_OK && nseg) {
        o->seg_orig = malloc((o->seg_cap ? o->seg_cap : 1) * sizeof *o->seg_orig);
        if (!o->seg_orig)
            st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory splitting crossing segments");
        else
            memcpy(o->seg_orig, orig, nseg * sizeof *orig);
    }
    if (st == QTM_OK)
        st = qtm_pslg_input_add_holes(ctx, o, cur->nhole, cur->holes, cur->hole_line);
    for (size_t r = 0; st == QTM_OK && r < cur->nregion; r++) {
        const double *g = cur->regions + 4 * r;
        st = qtm_pslg_input_add_regions(ctx, o, 1, g, g + 2, g + 3, cur->region_line ? cur->region_line + r : NULL);
    }
    if (st == QTM_OK && cur->npt_info)
        st = qtm_pslg_input_set_point_markers(ctx, o, cur->npt_info, cur->pt_marker);
    if (st == QTM_OK && cur->pt_attr && cur->nattr) {
        size_t k = cur->npt_attr * cur->nattr;
        o->pt_attr = malloc(k * sizeof *o->pt_attr);
        if (!o->pt_attr)
            st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory splitting crossing segments");
        else {
            memcpy(o->pt_attr, cur->pt_attr, k * sizeof *o->pt_attr);
            o->npt_attr = cur->npt_attr;
            o->nattr = cur->nattr;
        }
    }
    if (st == QTM_OK && cur->source)
        st = qtm_pslg_input_set_source(ctx, o, cur->source);
    if (st != QTM_OK) {
        qtm_input_free(o);
        return st;
    }
    *out = o;
    return QTM_OK;
}

/* One round: cur has nx crossing pairs xp; makes *next with a point at each crossing
 * and the crossing segments split there. */
static qtm_status split_round(qtm_context *ctx, const qtm_input *cur, const uint32_t *xp, size_t nx,
                              size_t *ninserted, qtm_input **next)
{
    qtm_status st = QTM_OK;
    size_t n = cur->n;
    double *np = malloc((nx ? 2 * nx : 1) * sizeof *np);
    uint32_t *pid = malloc((nx ? nx : 1) * sizeof *pid);
    xy_key *keys = malloc((n + nx) * sizeof *keys);
    uint32_t *krep = malloc((n + nx) * sizeof *krep);
    qtm_pslg_cut *cuts = malloc((nx ? 2 * nx : 1) * sizeof *cuts);
    size_t ns = cur->nseg, cap = ns + 2 * nx;
    uint32_t *seg = malloc(2 * cap * sizeof *seg), *line = malloc(cap * sizeof *line);
    uint32_t *orig = malloc(cap * sizeof *orig);
    int32_t *mark = malloc(cap * sizeof *mark);
    double *newpts = malloc((nx ? 2 * nx : 1) * sizeof *newpts);
    if (!np || !pid || !keys || !krep || !cuts || !seg || !line || !orig || !mark || !newpts) {
        st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory splitting crossing segments");
        goto done;
    }
    /* the crossing points; equal ones (three segments through one point, or a
     * rounded point on an existing vertex) become one vertex */
    for (size_t i = 0; i < n; i++)
        keys[i] = (xy_key){cur->pts[2 * i], cur->pts[2 * i + 1], (uint32_t)i};
    for (size_t k = 0; k < nx; k++) {
        const uint32_t s = xp[2 * k], t = xp[2 * k + 1];
        const double *P = cur->pts;
        crossing_point(P + 2 * (size_t)cur->seg[2 * s], P + 2 * (size_t)cur->seg[2 * s + 1],
                       P + 2 * (size_t)cur->seg[2 * t], P + 2 * (size_t)cur->seg[2 * t + 1], np + 2 * k);
        keys[n + k] = (xy_key){np[2 * k], np[2 * k + 1], UINT32_MAX - (uint32_t)k};
    }
    qsort(keys, n + nx, sizeof *keys, cmp_xy);
    /* Crossings closer than the rounding error become one vertex (several segments
     * through one point give a cluster of rounded crossings a few ulps apart, whose
     * pieces would overlap), and one that close to an input vertex is that vertex. */
    double ext = 0, mag = 0;
    for (size_t i = 0; i < n; i++) {
        ext = fmax(ext, fmax(fabs(cur->pts[2 * i] - cur->pts[0]), fabs(cur->pts[2 * i + 1] - cur->pts[1])));
        mag = fmax(mag, fmax(fabs(cur->pts[2 * i]), fabs(cur->pts[2 * i + 1])));
    }
    const double tol = fmax(ext * 0x1p-40, mag * 0x1p-48);
    size_t nnew = 0;
    for (size_t i = 0; i < n + nx; i++) {
        if (keys[i].i < n) {
            krep[i] = keys[i].i;
            continue;
        }
        uint32_t rep = UINT32_MAX;
        /* an input vertex within tol (either side in x) wins, else an earlier new one */
        for (size_t j = i, steps = 0; j-- > 0 && keys[i].x - keys[j].x <= tol && steps < 256; steps++)
            if (fabs(keys[i].y - keys[j].y) <= tol && (rep == UINT32_MAX || keys[j].i < n))
                rep = krep[j];
        for (size_t j = i + 1, steps = 0; j < n + nx && keys[j].x - keys[i].x <= tol && steps < 256; j++, steps++)
            if (keys[j].i < n && fabs(keys[i].y - keys[j].y) <= tol)
                rep = keys[j].i;
        if (rep == UINT32_MAX) {
            rep = (uint32_t)(n + nnew);
            newpts[2 * nnew] = keys[i].x;
            newpts[2 * nnew + 1] = keys[i].y;
            nnew++;
        }
        krep[i] = rep;
        pid[UINT32_MAX - keys[i].i] = rep;
    }
    /* the cuts: each segment of a pair at the pair's point, unless it is one of its
     * endpoints (a rounded point on an endpoint: the other segment passes through
     * that endpoint and is split there) */
    size_t nc = 0;
    for (size_t k = 0; k < nx; k++)
        for (int e = 0; e < 2; e++) {
            uint32_t s = xp[2 * k + (size_t)e], w = pid[k];
            uint32_t a = cur->seg[2 * s], b = cur->seg[2 * s + 1];
            if (w == a || w == b)
                continue;
            const double *pw = w < n ? cur->pts + 2 * (size_t)w : newpts + 2 * (size_t)(w - n);
            cuts[nc++] = (qtm_pslg_cut){s, w, qtm_pslg_cut_position(cur->pts + 2 * (size_t)a, cur->pts + 2 * (size_t)b, pw)};
        }
    qsort(cuts, nc, sizeof *cuts, qtm_pslg_cmp_cut);
    size_t p = 0, j = 0;
    for (size_t s = 0; s < ns; s++) {
        uint32_t from = cur->seg[2 * s];
        size_t first = p;
        for (; j < nc && cuts[j].s == s; j++) {
            if (cuts[j].w == from || (j > 0 && cuts[j - 1].s == s && cuts[j - 1].w == cuts[j].w))
                continue;
            seg[2 * p] = from;
            seg[2 * p + 1] = cuts[j].w;
            from = cuts[j].w;
            p++;
        }
        seg[2 * p] = from;
        seg[2 * p + 1] = cur->seg[2 * s + 1];
        p++;
        for (size_t q = first; q < p; q++) {
            line[q] = cur->seg_line ? cur->seg_line[s] : 0;
            mark[q] = cur->seg_marker ? cur->seg_marker[s] : 0;
            orig[q] = cur->seg_orig ? cur->seg_orig[s] : (uint32_t)s;
        }
    }
    piece *pc = malloc((p ? p : 1) * sizeof *pc);
    uint32_t *keep = malloc((p ? p : 1) * sizeof *keep);
    if (!pc || !keep) {
        free(pc);
        free(keep);
        st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory splitting crossing segments");
        goto done;
    }
    p = drop_duplicate_pieces(seg, mark, line, orig, p, pc, keep);
    free(pc);
    free(keep);
    st = rebuild(ctx, cur, nnew, newpts, p, seg, mark, line, orig, next);
    if (st == QTM_OK)
        *ninserted += nnew;
done:
    free(np);
    free(pid);
    free(keys);
    free(krep);
    free(cuts);
    free(seg);
    free(line);
    free(orig);
    free(mark);
    free(newpts);
    return st;
}

qtm_status qtm_input_split_crossings(qtm_context *ctx, const qtm_input *in, qtm_input **out, size_t *ninserted)
{
    if (!out || !in)
        return qtm__fail(ctx, QTM_ERR_USAGE, "split_crossings: %s is NULL", out ? "input" : "out");
    *out = NULL;
    if (ninserted)
        *ninserted = 0;
    if (in->dim != 2)
        return qtm__fail(ctx, QTM_ERR_UNSUPPORTED, "split_crossings: only 2D input is supported");
    size_t added = 0, first_a = 0, first_b = 0;
    qtm_input *cur = NULL;
    /* the user's own segments are themselves (seg_orig: what messages call them) */
    uint32_t *self = in->seg_orig ? NULL : malloc((in->nseg ? in->nseg : 1) * sizeof *self);
    if (!in->seg_orig && !self)
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory splitting crossing segments");
    for (size_t s = 0; self && s < in->nseg; s++)
        self[s] = (uint32_t)s;
    qtm_status st = rebuild(ctx, in, 0, NULL, in->nseg, in->seg, in->seg_marker, in->seg_line,
                            in->seg_orig ? in->seg_orig : self, &cur);
    free(self);
    for (int round = 0; st == QTM_OK; round++) {
        qtm_pslg *g = NULL;
        st = qtm_pslg_build(ctx, cur, QTM_PSLG_COLLECT_CROSSINGS | QTM_PSLG_COLLECT_ON_SEGMENT, &g);
        if (st != QTM_OK)
            break;
        if (g->n_crossings == 0) {
            qtm_pslg_free(g);
            break;
        }
        if (round == 0) {
            first_a = cur->seg_orig[g->crossings[0]];
            first_b = cur->seg_orig[g->crossings[1]];
        }
        if (round == QTM_PSLG_CROSSING_ROUNDS) {
            st = qtm__fail(ctx, QTM_ERR_INPUT,
                           "segments still cross after %d rounds of inserting rounded crossing points (%zu "
                           "inserted; segments %u and %u of the input cross there)",
                           QTM_PSLG_CROSSING_ROUNDS, added, (unsigned)cur->seg_orig[g->crossings[0]] + 1,
                           (unsigned)cur->seg_orig[g->crossings[1]] + 1);
            qtm_pslg_free(g);
            break;
        }
        qtm_input *next = NULL;
        st = split_round(ctx, cur, g->crossings, g->n_crossings, &added, &next);
        qtm_pslg_free(g);
        if (st == QTM_OK) {
            qtm_input_free(cur);
            cur = next;
        }
    }
    if (st != QTM_OK) {
        qtm_input_free(cur);
        return st;
    }
    if (added)
        qtm__warn(ctx, "%zu crossing point%s inserted (the first: segments %zu and %zu), rounded to the nearest "
                  "double, so not exactly on the segments", added, added == 1 ? "" : "s", first_a + 1, first_b + 1);
    if (ninserted)
        *ninserted = added;
    *out = cur;
    return QTM_OK;
}

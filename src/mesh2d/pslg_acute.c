/* Theorem 8 (paper Sec. 5.2, Fig. 9): acute input angles. Used when the plain
 * mesher misses the bound on an input with an angle < 90 degrees, or first when the
 * input has an angle below asin(1/5), where it cannot meet it (qtm__pslg_cut_first).
 *
 * For every vertex v with a domain wedge of angle < ACUTE_CUT degrees whose legs are
 * boundary, and every run of wedges joined by interface legs that holds one below
 * ACUTE_IFACE (docs/theorem6-8.md section 6c), the isosceles triangle I with apex
 * v and legs of length Lg(v) along the wedge's two segments is cut off: the legs get
 * new vertices at distance Lg(v) (one Lg per vertex, so a leg shared by two wedges gets
 * one point), the base becomes a new segment and I a hole. The rest of the domain has
 * angles >= 90 degrees at the new vertices and is meshed by the plain mesher; then
 * each I is triangulated from its apex and the mesh vertices on its base and glued
 * along the base: a lone corner by qtm_acute_corner (Fig. 9), a run by qtm_acute_fan
 * (chords at common radii: one point per radius on a shared leg; a wedge of a run of
 * 90 degrees or more is split by virtual legs into parts below FAN_PART).
 * Lg(v) = 0.4 times the smallest of v's nearest foreign distance and its legs'
 * lengths, so I holds nothing else and two cuts on one segment do not meet; with a
 * size field also Lg <= max_size and I's area <= its face's max_area (I's triangles
 * lie in I, whose longest side is a leg for apex angles < 90). Every triangle of I is
 * checked against Theorem 8's bound and the size field; a miss is
 * QTM_ERR_UNSUPPORTED. */
#include "pslg_mesher.h"
#include "../geom/tri_quality.h"
#include "../pslg/acute_corner.h"
#include "../pslg/pslg.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define ACUTE_CUT 90.0
#define ACUTE_IFACE 18.4349488229220 /* arctan(1/3) in degrees */
#define FAN_MAX 90.0 /* wedges of a fan: base angles > 45 degrees */
#define FAN_PART 80.0 /* a wider wedge of a fan is split into equal parts below this */

typedef struct wedge {
    uint32_t v;        /* canonical vertex */
    uint32_t sa, sb;   /* the two segments, counterclockwise */
    uint32_t pa, pb;   /* indices of the leg points in the new input */
    uint32_t base;     /* the base's segment index in the new input */
    int32_t face;
    double ang;        /* degrees */
    int32_t group;     /* -1, or the fan of wedges it is cut with (shared interface legs) */
    int cyclic;        /* the fan goes all the way round its vertex */
    double th;         /* direction of leg a (radians); leg b is th + ang */
    int va, vb;        /* leg a / b is virtual: a ray splitting a wide wedge of a fan (no
                        * segment; its leg point is a new vertex, sa / sb unused) */
} wedge;

static uint32_t other_end(const qtm_pslg *g, uint32_t h) { return g->seg[h ^ 1]; }

/* How far off the leg P -> Q (relative to its length squared) a point on it may be:
 * leg points are rounded to doubles, a few ulps of the coordinates off the line, more
 * than 1e-12 of a leg shorter than ~1e-4 (near-duplicates). */
static double leg_tol(const double *P, const double *Q)
{
    double dx = Q[0] - P[0], dy = Q[1] - P[1], len2 = dx * dx + dy * dy;
    double mag = fmax(fmax(fabs(P[0]), fabs(P[1])), fmax(fabs(Q[0]), fabs(Q[1])));
    return 1e-12 + 8 * 0x1p-52 * mag / sqrt(len2);
}

/* Whether R lies on the line P -> Q within tol (leg_tol); *tt_out: its parameter. */
static int on_leg(const double *P, const double *Q, const double *R, double tol, double *tt_out)
{
    double dx = Q[0] - P[0], dy = Q[1] - P[1], len2 = dx * dx + dy * dy;
    *tt_out = ((R[0] - P[0]) * dx + (R[1] - P[1]) * dy) / len2;
    return fabs((R[0] - P[0]) * dy - (R[1] - P[1]) * dx) / len2 <= tol;
}

/* Appends the base chain of a cut from mesh vertex ea to eb (the mesh edges with the
 * base's sentinel marker, sent[0 .. 2 nsent - 1]) to *basep / *bidp (*nbp entries,
 * room for *capp). QTM_ERR_INTERNAL when they are not a chain. */
static qtm_status base_chain(qtm_context *ctx, const qtm_mesh *m, const uint32_t *sent, size_t nsent, uint32_t ea,
                             uint32_t eb, uint32_t v, double **basep, uint32_t **bidp, size_t *nbp, size_t *capp)
{
    const double *A = m->coords + 2 * (size_t)ea, *B = m->coords + 2 * (size_t)eb;
    double dx = B[0] - A[0], dy = B[1] - A[1];
    uint32_t cur = ea;
    for (size_t steps = 0;; steps++) {
        if (*nbp == *capp) {
            size_t cap = 2 * *capp;
            double *b2 = realloc(*basep, 2 * cap * sizeof *b2);
            if (b2)
                *basep = b2;
            uint32_t *i2 = realloc(*bidp, cap * sizeof *i2);
            if (i2)
                *bidp = i2;
            if (!b2 || !i2)
                return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory gluing acute corners");
            *capp = cap;
        }
        (*basep)[2 * *nbp] = m->coords[2 * (size_t)cur];
        (*basep)[2 * *nbp + 1] = m->coords[2 * (size_t)cur + 1];
        (*bidp)[(*nbp)++] = cur;
        if (cur == eb)
            return QTM_OK;
        uint32_t next = UINT32_MAX;
        double tn = INFINITY;
        double tc = (m->coords[2 * (size_t)cur] - A[0]) * dx + (m->coords[2 * (size_t)cur + 1] - A[1]) * dy;
        for (size_t i = 0; i < nsent && steps <= nsent; i++) {
            uint32_t x = sent[2 * i], y = sent[2 * i + 1], o;
            if (x == cur)
                o = y;
            else if (y == cur)
                o = x;
            else
                continue;
            double t = (m->coords[2 * (size_t)o] - A[0]) * dx + (m->coords[2 * (size_t)o + 1] - A[1]) * dy;
            if (t > tc && t < tn) {
                tn = t;
                next = o;
            }
        }
        if (next == UINT32_MAX)
            return qtm__fail(ctx, QTM_ERR_INTERNAL, "internal error: the base of the corner cut at vertex %u is not "
                                                    "a chain of mesh edges",
                             v + 1);
        cur = next;
    }
}

static qtm_status acute_inner(qtm_context *ctx, const qtm_input *in, const qtm_options *opt, const qtm_pslg *g,
                              qtm_mesh **out)
{
    const double pi = 3.14159265358979323846;
    size_t nv = in->n, nseg = g->nseg;
    double beta = g->min_angle_domain;
    double angmin = fmin(atan(1.0 / 3.0) * 180 / pi, beta), amax = fmax(5.0, 1 / sin(beta * pi / 180));
    /* a wedge of a fan may be split into up to 5 parts (360 / FAN_PART) */
    wedge *W = malloc(5 * (2 * nseg + 1) * sizeof *W);
    double *Lg = calloc(nv, sizeof *Lg);
    /* cut points per segment end: cut[2s + k] = new point index near endpoint k, or -1 */
    int64_t *cut = malloc(2 * (nseg ? nseg : 1) * sizeof *cut);
    double *pts = malloc((2 * nv + 8 * nseg + 2 * 5 * (2 * nseg + 1)) * sizeof *pts);
    uint32_t *segs = malloc(2 * (3 * nseg + 5 * (2 * nseg + 1)) * sizeof *segs);
    int32_t *mk = malloc((3 * nseg + 5 * (2 * nseg + 1)) * sizeof *mk);
    double *holes = malloc(2 * (in->nhole + 5 * (2 * nseg + 1)) * sizeof *holes);
    qtm_input *in2 = NULL;
    qtm_mesh *m = NULL;
    qtm_acute_out ao;
    memset(&ao, 0, sizeof ao);
    uint32_t *sent = NULL; /* the bases' mesh edges */
    qtm_status st = QTM_OK;
    size_t nw = 0;
    if (!W || !Lg || !cut || !pts || !segs || !mk || !holes) {
        st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory cutting acute corners");
        goto done;
    }
    for (size_t i = 0; i < 2 * nseg; i++)
        cut[i] = -1;
    /* the acute wedges. At a vertex, a run is a maximal sequence of consecutive
     * domain wedges whose common legs are interfaces (the domain on both sides). A run
     * of one wedge < ACUTE_CUT is cut and meshed by Fig. 9. A longer run (or a cyclic
     * one) with a wedge < ACUTE_IFACE is cut whole as one fan (qtm_acute_fan: one
     * point per radius on a shared leg), its wedges of FAN_MAX degrees or more split
     * into parts by virtual legs. */
    int32_t ngroups = 0;
    for (uint32_t v = 0; v < nv && st == QTM_OK; v++) {
        if (g->canon[v] != v)
            continue;
        uint32_t o0 = g->out_start[v], o1 = g->out_start[v + 1], deg = o1 - o0;
        if (deg < 2)
            continue;
        wedge cand[64];
        int dom[64];
        uint32_t dn = deg > 64 ? 64 : deg;
        for (uint32_t i = 0; i < deg; i++) {
            uint32_t h1 = g->out[o0 + i], h2 = g->out[o0 + (i + 1) % deg];
            int32_t f = qtm_pslg_he_face(g, h1);
            int in_dom = f >= 0 && g->face_in_domain[f];
            const double *P = g->pts + 2 * (size_t)v, *A = g->pts + 2 * (size_t)other_end(g, h1),
                         *B = g->pts + 2 * (size_t)other_end(g, h2);
            double a1 = atan2(A[1] - P[1], A[0] - P[0]), a2 = atan2(B[1] - P[1], B[0] - P[0]);
            double ang = (a2 - a1) * 180 / pi;
            while (ang <= 0)
                ang += 360;
            if (deg > 64) { /* no runs: the wedges < ACUTE_CUT with two boundary legs only */
                int32_t fa = qtm_pslg_he_face(g, h1 ^ 1), fb = qtm_pslg_he_face(g, h2);
                int ia = fa >= 0 && g->face_in_domain[fa], ib = fb >= 0 && g->face_in_domain[fb];
                if (!in_dom || !(ang < ACUTE_CUT))
                    continue;
                if ((ia || ib) && ang < ACUTE_IFACE) {
                    st = qtm__fail(ctx, QTM_ERR_UNSUPPORTED,
                                   "not supported yet: a %.6g-degree wedge with an interface leg at vertex %u, "
                                   "which has more than 64 segments",
                                   ang, v + 1);
                    break;
                }
                if (ia || ib)
                    continue;
                W[nw] = (wedge){v, h1 >> 1, h2 >> 1, 0, 0, 0, f, ang, -1, 0, a1, 0, 0};
                nw++;
                continue;
            }
            dom[i] = in_dom;
            cand[i] = (wedge){v, h1 >> 1, h2 >> 1, 0, 0, 0, f, ang, -1, 0, a1, 0, 0};
        }
        if (deg > 64 || st != QTM_OK)
            continue;
        /* runs: start at a domain wedge whose predecessor is not one (or anywhere when
         * every wedge is in the domain: a cyclic run) */
        int all = 1;
        for (uint32_t i = 0; i < dn; i++)
            all &= dom[i];
        for (uint32_t s0 = 0; s0 < dn && st == QTM_OK; s0++) {
            if (!dom[s0] || (!all && dom[(s0 + dn - 1) % dn]) || (all && s0 > 0))
                continue;
            uint32_t rl = 0;
            while (rl < dn && dom[(s0 + rl) % dn])
                rl++;
            int cyc = all;
            double amx = 0, amn = 360;
            for (uint32_t k = 0; k < rl; k++) {
                amx = fmax(amx, cand[(s0 + k) % dn].ang);
                amn = fmin(amn, cand[(s0 + k) % dn].ang);
            }
            if (rl == 1 && !cyc) {
                if (amn < ACUTE_CUT)
                    W[nw++] = cand[s0];
                continue;
            }
            if (!(amn < ACUTE_IFACE))
                continue; /* the plain mesher's bound holds there */
            /* the whole run is cut as one fan; a wedge of FAN_MAX degrees or more is
             * split by virtual legs into parts below FAN_PART (docs section 6c) */
            for (uint32_t k = 0; k < rl; k++) {
                wedge c = cand[(s0 + k) % dn];
                uint32_t parts = c.ang < FAN_MAX ? 1 : (uint32_t)ceil(c.ang / FAN_PART);
                for (uint32_t q = 0; q < parts; q++) {
                    W[nw] = c;
                    W[nw].ang = c.ang / parts;
                    W[nw].th = c.th + q * (c.ang / parts) * pi / 180;
                    W[nw].va = q > 0;
                    W[nw].vb = q + 1 < parts;
                    W[nw].group = ngroups;
                    W[nw].cyclic = cyc;
                    nw++;
                }
            }
            ngroups++;
        }
    }
    if (st != QTM_OK)
        goto done;
    if (nw == 0) {
        st = qtm__fail(ctx, QTM_ERR_UNSUPPORTED,
                       "not supported yet: no corner to cut (the acute angles that miss the bound are at "
                       "interface segments the cuts do not cover)");
        goto done;
    }
    /* leg length per vertex */
    for (size_t w = 0; w < nw; w++) {
        uint32_t v = W[w].v;
        double L = sqrt(qtm_pslg_foreign_dist2_vertex(g, v));
        uint32_t ss[2] = {W[w].sa, W[w].sb};
        int virt[2] = {W[w].va, W[w].vb};
        for (int k = 0; k < 2; k++) {
            if (virt[k])
                continue;
            const double *a = g->pts + 2 * (size_t)g->seg[2 * ss[k]], *b = g->pts + 2 * (size_t)g->seg[2 * ss[k] + 1];
            L = fmin(L, hypot(b[0] - a[0], b[1] - a[1]));
        }
        L *= 0.4;
        /* size field: I's triangles have edges <= its legs (apex angle < 90: the leg is
         * I's longest side) and areas <= I's area, Lg^2 sin(angle) / 2 */
        if (opt && opt->max_size > 0) /* a wider wedge of a fan: its base is I's longest side */
            L = fmin(L, W[w].ang < 90 ? opt->max_size : opt->max_size / (2 * sin(W[w].ang * pi / 360)));
        double A = g->face_max_area[W[w].face];
        if (A > 0)
            L = fmin(L, sqrt(2 * A / sin(W[w].ang * pi / 180)));
        Lg[v] = Lg[v] > 0 ? fmin(Lg[v], L) : L;
    }
    /* new points */
    memcpy(pts, in->pts, 2 * nv * sizeof *pts);
    size_t np = nv;
    for (size_t w = 0; w < nw; w++) {
        uint32_t v = W[w].v;
        uint32_t ss[2] = {W[w].sa, W[w].sb};
        uint32_t *pp[2] = {&W[w].pa, &W[w].pb};
        if (W[w].va) { /* a virtual leg: the previous part made its point */
            W[w].pa = W[w - 1].pb;
        }
        if (W[w].vb) { /* a new vertex on the ray, Lg from the apex */
            double t = W[w].th + W[w].ang * pi / 180;
            pts[2 * np] = g->pts[2 * (size_t)v] + Lg[v] * cos(t);
            pts[2 * np + 1] = g->pts[2 * (size_t)v + 1] + Lg[v] * sin(t);
            W[w].pb = (uint32_t)np++;
        }
        for (int k = 0; k < 2; k++) {
            if (k == 0 ? W[w].va : W[w].vb)
                continue;
            uint32_t e = ss[k];
            int end = g->seg[2 * e] == v ? 0 : 1;
            if (cut[2 * e + end] < 0) {
                const double *a = g->pts + 2 * (size_t)v, *b = g->pts + 2 * (size_t)g->seg[2 * e + 1 - end];
                double len = hypot(b[0] - a[0], b[1] - a[1]), t = Lg[v] / len;
                pts[2 * np] = a[0] + t * (b[0] - a[0]);
                pts[2 * np + 1] = a[1] + t * (b[1] - a[1]);
                cut[2 * e + end] = (int64_t)np++;
            }
            *pp[k] = (uint32_t)cut[2 * e + end];
        }
    }
    /* segments: each original one split at its cuts; then the bases */
    size_t ns = 0;
    for (uint32_t e = 0; e < nseg; e++) {
        uint32_t chain[4], nc = 0;
        chain[nc++] = g->seg[2 * e];
        if (cut[2 * e] >= 0)
            chain[nc++] = (uint32_t)cut[2 * e];
        if (cut[2 * e + 1] >= 0)
            chain[nc++] = (uint32_t)cut[2 * e + 1];
        chain[nc++] = g->seg[2 * e + 1];
        for (uint32_t k = 0; k + 1 < nc; k++) {
            segs[2 * ns] = chain[k];
            segs[2 * ns + 1] = chain[k + 1];
            mk[ns++] = in->seg_marker ? in->seg_marker[e] : 1;
        }
    }
    if (in->nhole)
        memcpy(holes, in->holes, 2 * in->nhole * sizeof *holes);
    size_t nh = in->nhole;
    for (size_t w = 0; w < nw; w++) {
        segs[2 * ns] = W[w].pa;
        segs[2 * ns + 1] = W[w].pb;
        W[w].base = (uint32_t)ns;
        mk[ns++] = INT32_MIN;
        const double *P = pts + 2 * (size_t)W[w].v, *A = pts + 2 * (size_t)W[w].pa, *B = pts + 2 * (size_t)W[w].pb;
        holes[2 * nh] = (P[0] + A[0] + B[0]) / 3;
        holes[2 * nh + 1] = (P[1] + A[1] + B[1]) / 3;
        nh++;
    }
    if ((st = qtm_input_new(ctx, 2, &in2)) != QTM_OK || (st = qtm_input_add_points(ctx, in2, np, pts)) != QTM_OK ||
        (st = qtm_input_add_segments(ctx, in2, ns, segs, mk)) != QTM_OK ||
        (nh && (st = qtm_input_add_holes(ctx, in2, nh, holes)) != QTM_OK))
        goto done;
    if (in->nregion) {
        double *rxy = malloc(2 * in->nregion * sizeof *rxy), *ra = malloc(in->nregion * sizeof *ra),
               *rm = malloc(in->nregion * sizeof *rm);
        if (!rxy || !ra || !rm) {
            free(rxy);
            free(ra);
            free(rm);
            st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory cutting acute corners");
            goto done;
        }
        for (size_t r = 0; r < in->nregion; r++) {
            rxy[2 * r] = in->regions[4 * r];
            rxy[2 * r + 1] = in->regions[4 * r + 1];
            ra[r] = in->regions[4 * r + 2];
            rm[r] = in->regions[4 * r + 3];
        }
        st = qtm_input_add_regions(ctx, in2, in->nregion, rxy, ra, rm);
        free(rxy);
        free(ra);
        free(rm);
        if (st != QTM_OK)
            goto done;
    }
    /* the cut input's warnings would name its own segments (the legs inside the cuts
     * bound no domain): keep the caller's, then say what holds for the input */
    char warn0[QTM_MSG_LEN];
    if (ctx)
        memcpy(warn0, ctx->warn, sizeof warn0);
    st = qtm__mesh_pslg_plain(ctx, in2, opt, &m);
    if (ctx)
        memcpy(ctx->warn, warn0, sizeof warn0);
    if (st == QTM_OK) {
        size_t nout = 0;
        for (uint32_t p = 0; p < nseg; p++)
            nout += !qtm_pslg_segment_bounds_domain(g, p);
        if (g->n_isolated_outside)
            qtm__warn(ctx, "%zu isolated vertices outside the domain are not in any triangle", g->n_isolated_outside);
        if (m->n_dup)
            qtm__warn(ctx, "merged %zu duplicate point%s", m->n_dup, m->n_dup == 1 ? "" : "s");
        if (nout)
            qtm__warn(ctx, "%zu segment%s %s the domain on neither side: in no triangle", nout, nout == 1 ? "" : "s",
                      nout == 1 ? "has" : "have");
    }
    if (st == QTM_ERR_UNSUPPORTED_ACUTE || st == QTM_ERR_INPUT)
        st = QTM_ERR_UNSUPPORTED; /* the input is valid: its cut could not be meshed */
    if (st != QTM_OK)
        goto done;
    /* the bases' edges (sentinel marker), listed once: the chains are walked in them */
    size_t nsent = 0;
    sent = malloc(2 * (m->nedges + 1) * sizeof *sent);
    if (!sent) {
        st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory gluing acute corners");
        goto done;
    }
    for (size_t i = 0; i < m->nedges; i++)
        if (m->edge_marker[i] == INT32_MIN) {
            sent[2 * nsent] = m->edges[2 * i];
            sent[2 * nsent + 1] = m->edges[2 * i + 1];
            nsent++;
        }
    size_t ne_plain = m->ne;
    /* glue the corner triangulations: one wedge, or a whole fan (group) at once */
    for (size_t w = 0, wn; w < nw && st == QTM_OK; w = wn) {
        wn = w + 1;
        while (W[w].group >= 0 && wn < nw && W[wn].group == W[w].group)
            wn++;
        uint32_t apex = m->input_map[W[w].v];
        const double *A = pts + 2 * (size_t)W[w].pa, *B = pts + 2 * (size_t)W[wn - 1].pb;
        size_t cap = 16, nb = 0, nbs[64];
        double *base = malloc(2 * cap * sizeof *base);
        uint32_t *bid = malloc(cap * sizeof *bid);
        if (!base || !bid || wn - w > 64) {
            free(base);
            free(bid);
            st = qtm__fail(ctx, wn - w > 64 ? QTM_ERR_UNSUPPORTED : QTM_ERR_NOMEM,
                           wn - w > 64 ? "not supported yet: more than 64 acute wedges in one fan"
                                       : "out of memory gluing acute corners");
            break;
        }
        for (size_t u = w; u < wn && st == QTM_OK; u++) {
            size_t nb0 = nb;
            st = base_chain(ctx, m, sent, nsent, m->input_map[W[u].pa], m->input_map[W[u].pb], W[u].v, &base, &bid,
                            &nb, &cap);
            nbs[u - w] = nb - nb0;
        }
        if (st == QTM_OK && W[w].group >= 0) {
            double worst;
            st = qtm_acute_fan(ctx, m->coords + 2 * (size_t)apex, wn - w, W[w].cyclic, nbs, base, amax, angmin, &ao,
                               &worst);
        } else if (st == QTM_OK) {
            st = qtm_acute_corner(ctx, m->coords + 2 * (size_t)apex, nb, base, 0, &ao);
        }
        if (st == QTM_OK) {
            /* the corner's new points, then its triangles (checked) */
            size_t nv0 = m->nv, nnew = ao.npts - 1 - nb;
            if (qtm__mesh_reserve_vertices(m, m->nv + nnew) || qtm__mesh_reserve_elements(m, m->ne + ao.ntri)) {
                st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory gluing acute corners");
            } else {
                memcpy(m->coords + 2 * nv0, ao.xy + 2 * (1 + nb), 2 * nnew * sizeof(double));
                m->nv += nnew;
                double attr = 0, marea = 0;
                const double *P = m->coords + 2 * (size_t)apex;
                double cen[2] = {(P[0] + A[0] + B[0]) / 3, (P[1] + A[1] + B[1]) / 3};
                if (W[w].group < 0)
                    qtm_pslg_region(g, cen, &attr, &marea);
                if (m->elem_attr) {
                    double *ea2 = realloc(m->elem_attr, (m->ne + ao.ntri) * sizeof *ea2);
                    if (!ea2)
                        st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory gluing acute corners");
                    else
                        m->elem_attr = ea2;
                }
                for (size_t t = 0; t < ao.ntri && st == QTM_OK; t++) {
                    uint32_t id[3];
                    for (int k = 0; k < 3; k++) {
                        uint32_t q = ao.tri[3 * t + k];
                        id[k] = q == 0 ? apex : q <= nb ? bid[q - 1] : (uint32_t)(nv0 + (q - 1 - nb));
                    }
                    const double *a = m->coords + 2 * (size_t)id[0], *b = m->coords + 2 * (size_t)id[1],
                                 *c = m->coords + 2 * (size_t)id[2];
                    double asp = qtm_tri_aspect(a, b, c), ang[3];
                    qtm_tri_angles(a, b, c, ang);
                    double mn = fmin(ang[0], fmin(ang[1], ang[2]));
                    if (W[w].group >= 0) { /* a fan spans wedges of several faces */
                        double ct[2] = {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3};
                        qtm_pslg_region(g, ct, &attr, &marea);
                    }
                    if (!(qtm_tri_area2(a, b, c) > 0) || !(asp <= amax * (1 + 1e-9)) || !(mn >= angmin - 1e-9)) {
                        st = qtm__fail(ctx, QTM_ERR_UNSUPPORTED,
                                       "not supported yet: the %s triangulation of the corner at vertex %u (%.17g, "
                                       "%.17g; wedge of %.6g degrees) has a triangle with aspect ratio %.4g and "
                                       "smallest angle %.4g degrees (bound: aspect <= %.4g, angles >= %.4g)",
                                       W[w].group >= 0 ? "fan (interface legs)" : "Fig. 9",
                                       W[w].v + 1, g->pts[2 * (size_t)W[w].v], g->pts[2 * (size_t)W[w].v + 1],
                                       W[w].ang, asp, mn, amax, angmin);
                        break;
                    }
                    double H = opt && opt->max_size > 0 ? opt->max_size : 0;
                    double emax = fmax(hypot(b[0] - a[0], b[1] - a[1]),
                                       fmax(hypot(c[0] - b[0], c[1] - b[1]), hypot(a[0] - c[0], a[1] - c[1])));
                    double ar = 0.5 * fabs(qtm_tri_area2(a, b, c));
                    if ((H > 0 && !(emax <= H * (1 + 1e-12))) || (marea > 0 && !(ar <= marea * (1 + 1e-12)))) {
                        st = qtm__fail(ctx, QTM_ERR_INTERNAL,
                                       "internal error: the corner at vertex %u has a triangle with longest edge "
                                       "%.17g (max size %g) and area %.17g (region max area %g)",
                                       W[w].v + 1, emax, H, ar, marea);
                        break;
                    }
                    memcpy(m->elems + 3 * m->ne, id, sizeof id);
                    if (m->elem_attr)
                        m->elem_attr[m->ne] = attr;
                    m->ne++;
                }
            }
        }
        free(base);
        free(bid);
    }
    if (st != QTM_OK)
        goto done;
    /* edges: drop the bases; add the corner edges along the legs */
    {
        size_t k = 0;
        for (size_t i = 0; i < m->nedges; i++)
            if (m->edge_marker[i] != INT32_MIN) {
                m->edges[2 * k] = m->edges[2 * i];
                m->edges[2 * k + 1] = m->edges[2 * i + 1];
                m->edge_marker[k++] = m->edge_marker[i];
            }
        m->nedges = k;
    }
    free(sent);
    sent = NULL;
    size_t nedge_plain = m->nedges;
    /* triangle edges on a leg (apex to leg point, within rounding of the line) */
    for (size_t w = 0; w < nw && st == QTM_OK; w++) {
        uint32_t apex = m->input_map[W[w].v];
        uint32_t legs[2] = {m->input_map[W[w].pa], m->input_map[W[w].pb]};
        uint32_t segi[2] = {W[w].sa, W[w].sb};
        for (int L = 0; L < 2 && st == QTM_OK; L++) {
            if (L == 0 ? W[w].va : W[w].vb)
                continue; /* a virtual leg is inside the fan: no segment */
            const double *P = m->coords + 2 * (size_t)apex, *Q = m->coords + 2 * (size_t)legs[L];
            const double tol = leg_tol(P, Q);
            /* the vertices on this leg: scan the corner's triangles (the last ones) */
            for (size_t t = ne_plain; t < m->ne; t++) {
                for (int e = 0; e < 3; e++) {
                    uint32_t x = m->elems[3 * t + e], y = m->elems[3 * t + (e + 1) % 3];
                    int onl = 1;
                    uint32_t xy[2] = {x, y};
                    for (int k = 0; k < 2; k++) {
                        double tt;
                        if (!on_leg(P, Q, m->coords + 2 * (size_t)xy[k], tol, &tt) ||
                            !(tt >= -1e-12 && tt <= 1 + 1e-12))
                            onl = 0;
                    }
                    if (!onl)
                        continue;
                    if (x > y) {
                        uint32_t tmp = x;
                        x = y;
                        y = tmp;
                    }
                    /* each edge once (the plain mesh has none inside the cuts; the
                     * corners' own are few) */
                    int seen = 0;
                    for (size_t i = nedge_plain; i < m->nedges && !seen; i++)
                        seen = (m->edges[2 * i] == x && m->edges[2 * i + 1] == y) ||
                               (m->edges[2 * i] == y && m->edges[2 * i + 1] == x);
                    if (seen)
                        continue;
                    uint32_t *ne2 = realloc(m->edges, 2 * (m->nedges + 1) * sizeof *ne2);
                    int32_t *nm2 = realloc(m->edge_marker, (m->nedges + 1) * sizeof *nm2);
                    if (ne2)
                        m->edges = ne2;
                    if (nm2)
                        m->edge_marker = nm2;
                    if (!ne2 || !nm2) {
                        st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
                        break;
                    }
                    m->edges[2 * m->nedges] = x;
                    m->edges[2 * m->nedges + 1] = y;
                    m->edge_marker[m->nedges++] = in->seg_marker ? in->seg_marker[segi[L]] : 1;
                }
            }
        }
    }
    if (st != QTM_OK)
        goto done;
    /* the new points are ordinary vertices: the input is the original one */
    {
        size_t nu = 0;
        for (size_t i = 0; i < nv; i++)
            nu += g->canon[i] == i;
        m->n_input = nu;
        m->n_input_raw = nv;
        m->n_dup = nv - nu;
    }
    *out = m;
    m = NULL;
done:
    free(sent);
    qtm_acute_out_free(&ao);
    qtm_mesh_free(m);
    qtm_input_free(in2);
    free(W);
    free(Lg);
    free(cut);
    free(pts);
    free(segs);
    free(mk);
    free(holes);
    return st;
}

qtm_status qtm__mesh_pslg_acute(qtm_context *ctx, const qtm_input *in, const qtm_options *opt, qtm_mesh **out)
{
    qtm_pslg *g = NULL;
    *out = NULL;
    qtm_status st = qtm_pslg_build(ctx, in, QTM_PSLG_DOMAIN, &g);
    if (st == QTM_OK)
        st = acute_inner(ctx, in, opt, g, out);
    if (st == QTM_OK)
        (*out)->input_angle = g->min_angle_domain; /* the bound's b, not the cut input's */
    qtm_pslg_free(g);
    return st;
}

int qtm__pslg_cut_first(const qtm_input *in)
{
    /* below asin(1/5) the bound's aspect 1/sin beta has no slack: the triangle at such
     * an apex must be exactly isosceles, which the plain construction never makes */
    const double lim = asin(0.2) * 180 / 3.14159265358979323846;
    qtm_pslg *g = NULL;
    int first = 0;
    if (qtm_pslg_build(NULL, in, 0, &g) == QTM_OK) {
        if (g->nfaces > 1 || in->nhole || in->nregion) {
            qtm_pslg_free(g);
            g = NULL;
            first = qtm_pslg_build(NULL, in, QTM_PSLG_DOMAIN, &g) == QTM_OK && g->min_angle_domain < lim;
        } else if (g->min_angle_all < lim) {
            first = 2; /* no domain to cut in (Theorem 6): the cut cannot help either */
        }
    }
    qtm_pslg_free(g);
    return first;
}

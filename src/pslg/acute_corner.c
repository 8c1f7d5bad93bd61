/* Fig. 9 triangulation of an acute corner (see acute_corner.h). */
#include "acute_corner.h"
#include "../util/grow.h"
#include "../geom/tri_quality.h"
#include "../geom/predicates.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Below this height / spacing ratio no further strip is laid. */
#define MIN_STRIP_RATIO 1.5

void qtm_acute_out_free(qtm_acute_out *out)
{
    if (!out)
        return;
    free(out->xy);
    free(out->tri);
    memset(out, 0, sizeof *out);
}

static int add_point(qtm_acute_out *o, double x, double y, uint32_t *id)
{
    if (qtm__grow((void **)&o->xy, &o->pcap, o->npts + 1, 2 * sizeof *o->xy, 64))
        return -1;
    o->xy[2 * o->npts] = x;
    o->xy[2 * o->npts + 1] = y;
    *id = (uint32_t)o->npts++;
    return 0;
}

static int add_tri(qtm_acute_out *o, uint32_t a, uint32_t b, uint32_t c)
{
    if (qtm__grow((void **)&o->tri, &o->tcap, o->ntri + 1, 3 * sizeof *o->tri, 64))
        return -1;
    uint32_t *t = o->tri + 3 * o->ntri++;
    t[0] = a;
    t[1] = b;
    t[2] = c;
    return 0;
}

static double dist(const double *a, const double *b)
{
    return hypot(a[0] - b[0], a[1] - b[1]);
}

/* The targets: smallest angle >= ta degrees and aspect ratio <= tA. */
typedef struct qual {
    double ta, tA;
} qual;

/* Quality of a triangle against the targets: >= 1 when it meets both. */
static double quality(const qual *Q, const double *a, const double *b, const double *c)
{
    double deg[3];
    qtm_tri_angles(a, b, c, deg);
    double ang = fmin(deg[0], fmin(deg[1], deg[2])) / Q->ta;
    return fmin(ang, Q->tA / qtm_tri_aspect(a, b, c));
}

/* The strip between the base B[0..p-1] and the segment e (from point e0 in unit
 * direction t, length E, its end points u_start and u_end already made): e's
 * vertices are chosen among candidate positions (e's halves, thirds and quarters,
 * across from every base vertex and every base edge midpoint) together with the
 * triangulation, by dynamic programming over the states (i, k) = current edge from
 * B[i] to candidate k: a triangle either advances along the base (B[i], B[i+1], c_k)
 * or along e to a candidate k' at a gap in [gmin, gmax] (B[i], c_k', c_k). The value
 * is the worst triangle quality (see quality()), maximised; when the next level is
 * the final fan from the apex (final_fan), the fan triangle (c_k, c_k', apex) of each
 * gap counts too. States whose candidate is more than W from the base vertex (along
 * e) are skipped: such triangles are hopeless, and it keeps the cost near linear. */
typedef struct strip {
    const uint32_t *B;
    size_t p;
    double e0[2], t[2], E;
    double *cs;        /* candidate positions along e, sorted, cs[0] = 0, cs[K-1] = E */
    size_t K;
    int final_fan;
    const qual *Q;     /* the targets; quality 1 meets them */
    double *sb;        /* positions of the base vertices projected on e */
    double W;          /* states with |cs[k] - sb[i]| > W are not considered */
} strip;

static void cand_xy(const strip *S, size_t k, double xy[2])
{
    xy[0] = S->e0[0] + S->cs[k] * S->t[0];
    xy[1] = S->e0[1] + S->cs[k] * S->t[1];
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : (x > y);
}

/* One DP pass with gaps in [gmin, gmax]; fills val/step, returns the value at (0,0). */
static double strip_dp(const qtm_acute_out *o, const strip *S, double gmin, double gmax,
                       double *val, int32_t *step)
{
    const size_t p = S->p, K = S->K;
    const double *A = o->xy;
    const qual *Q = S->Q;
    for (size_t i = p; i-- > 0;)
        for (size_t k = K; k-- > 0;) {
            size_t id = i * K + k;
            if (i == p - 1 && k == K - 1) {
                val[id] = INFINITY;
                step[id] = 0;
                continue;
            }
            if (fabs(S->cs[k] - S->sb[i]) > S->W) { /* too skewed to be any good */
                val[id] = -1;
                step[id] = 0;
                continue;
            }
            double best = -1, ck[2];
            int32_t bs = 0;
            cand_xy(S, k, ck);
            const double *bi = o->xy + 2 * S->B[i];
            if (i + 1 < p && val[id + K] > best) {
                double v = fmin(quality(Q, bi, o->xy + 2 * S->B[i + 1], ck), val[id + K]);
                if (v > best) {
                    best = v;
                    bs = -1;
                }
            }
            for (size_t k2 = k + 1; k2 < K; k2++) {
                double g = S->cs[k2] - S->cs[k];
                if (g < gmin)
                    continue;
                if (g > gmax)
                    break;
                if (val[i * K + k2] <= best)
                    continue;
                double c2[2];
                cand_xy(S, k2, c2);
                double v = fmin(quality(Q, bi, c2, ck), val[i * K + k2]);
                if (S->final_fan)
                    v = fmin(v, quality(Q, ck, c2, A));
                if (v > best) {
                    best = v;
                    bs = (int32_t)k2;
                }
            }
            val[id] = best;
            step[id] = bs;
        }
    return val[0];
}

static int lay_strip(qtm_acute_out *o, strip *S, uint32_t u_start, uint32_t u_end, double l,
                     uint32_t *T, size_t *q, int force_range, double *strict_value)
{
    const size_t p = S->p;
    /* candidates: e's ends, even divisions, across from base vertices and base
     * edge midpoints */
    S->cs = malloc((2 * p + 2 + 6) * sizeof *S->cs);
    if (!S->cs)
        return -1;
    size_t K = 0;
    S->cs[K++] = 0;
    S->cs[K++] = S->E;
    /* even divisions of e (halves, thirds, quarters): they fit the gap ranges when
     * the base's own positions do not */
    const double frac[6] = {0.5, 1.0 / 3, 2.0 / 3, 0.25, 0.75, 0.5};
    for (int j = 0; j < 5; j++)
        S->cs[K++] = frac[j] * S->E;
    for (size_t i = 0; i < p; i++) {
        const double *b = o->xy + 2 * S->B[i];
        double sb = (b[0] - S->e0[0]) * S->t[0] + (b[1] - S->e0[1]) * S->t[1];
        if (i + 1 < p) {
            const double *c = o->xy + 2 * S->B[i + 1];
            double sm = sb + 0.5 * ((c[0] - b[0]) * S->t[0] + (c[1] - b[1]) * S->t[1]);
            if (sm > 0.25 * l && sm < S->E - 0.25 * l)
                S->cs[K++] = sm;
        }
        if (sb > 0.25 * l && sb < S->E - 0.25 * l)
            S->cs[K++] = sb;
    }
    qsort(S->cs, K, sizeof *S->cs, cmp_double);
    size_t u = 1;
    for (size_t k = 1; k < K; k++)
        if (S->cs[k] > S->cs[u - 1] + 1e-9 * l)
            S->cs[u++] = S->cs[k];
    S->cs[u - 1] = S->E; /* the last is e's end exactly */
    K = S->K = u;
    double *val = malloc(p * K * sizeof *val);
    int32_t *step = malloc(p * K * sizeof *step);
    S->sb = malloc(p * sizeof *S->sb);
    if (!val || !step || !S->sb) {
        free(val);
        free(step);
        free(S->cs);
        free(S->sb);
        return -1;
    }
    for (size_t i = 0; i < p; i++) {
        const double *b = o->xy + 2 * S->B[i];
        S->sb[i] = (b[0] - S->e0[0]) * S->t[0] + (b[1] - S->e0[1]) * S->t[1];
    }
    S->W = 4 * l;
    /* gaps in [l, 3l] keep the next level regular; wider ranges are used when they
     * are needed for the target angle (or for any triangulation at all) */
    const double ranges[3][2] = {{l, 3 * l}, {0.5 * l, 4 * l}, {0, INFINITY}};
    double best = -2;
    int best_r = 0;
    for (int r = 0; r < 3; r++) {
        double v = strip_dp(o, S, ranges[r][0], ranges[r][1], val, step);
        if (r == 2 && v < 0 && S->W < INFINITY) { /* nothing within the window */
            S->W = INFINITY;
            r = -1;
            continue;
        }
        if (r == 0)
            *strict_value = v;
        if (force_range >= 0) { /* a forced range (found infeasible: take the widest) */
            if (r == force_range && v >= 0) {
                best_r = r;
                break;
            }
            best_r = 2;
            continue;
        }
        if (v > best + 1e-12) {
            best = v;
            best_r = r;
        }
        if (best >= 1.0)
            break;
    }
    strip_dp(o, S, ranges[best_r][0], ranges[best_r][1], val, step);
    /* follow the choices */
    size_t i = 0, k = 0, n = 0;
    uint32_t cur_top = u_start;
    T[n++] = u_start;
    int rc = 0;
    while (rc == 0 && !(i == p - 1 && k == K - 1)) {
        int32_t st = step[i * K + k];
        if (st < 0) {
            rc = add_tri(o, S->B[i], S->B[i + 1], cur_top);
            i++;
        } else {
            uint32_t id = u_end;
            if ((size_t)st != K - 1) {
                double xy[2];
                cand_xy(S, (size_t)st, xy);
                rc = add_point(o, xy[0], xy[1], &id);
            }
            if (rc == 0)
                rc = add_tri(o, S->B[i], id, cur_top);
            cur_top = id;
            T[n++] = id;
            k = (size_t)st;
        }
    }
    *q = n;
    free(val);
    free(step);
    free(S->cs);
    free(S->sb);
    return rc;
}

/* Makes e's end points on the legs, the fraction f of the way from the base ends
 * cur[0], cur[mc-1] to the apex, and sets the strip's e geometry. */
static int set_e(qtm_acute_out *out, strip *S, const uint32_t *cur, size_t mc, double f,
                 uint32_t *u_start, uint32_t *u_end)
{
    double A[2] = {out->xy[0], out->xy[1]};
    double p0[2] = {out->xy[2 * cur[0]], out->xy[2 * cur[0] + 1]};
    double p1[2] = {out->xy[2 * cur[mc - 1]], out->xy[2 * cur[mc - 1] + 1]};
    if (add_point(out, p0[0] + (A[0] - p0[0]) * f, p0[1] + (A[1] - p0[1]) * f, u_start) ||
        add_point(out, p1[0] + (A[0] - p1[0]) * f, p1[1] + (A[1] - p1[1]) * f, u_end))
        return -1;
    S->e0[0] = out->xy[2 * *u_start];
    S->e0[1] = out->xy[2 * *u_start + 1];
    S->E = dist(out->xy + 2 * *u_start, out->xy + 2 * *u_end);
    return 0;
}

/* Worst quality of the triangles from index t0 on. */
static double tris_quality(const qtm_acute_out *o, const qual *Q, size_t t0)
{
    double v = INFINITY;
    for (size_t t = t0; t < o->ntri; t++) {
        const uint32_t *tv = o->tri + 3 * t;
        v = fmin(v, quality(Q, o->xy + 2 * tv[0], o->xy + 2 * tv[1], o->xy + 2 * tv[2]));
    }
    return v;
}

/* Triangulates the triangle between the apex (point 0) and the base cur[0..mc-1] of
 * spacing l, level by level. cur has room for 2*mc + 2 entries. With lookahead, a
 * level whose regular choice (gaps in [l, 3l]) misses the target angle compares
 * the three gap ranges by finishing the whole construction with each (without
 * lookahead) and keeps the best. Returns 0 or -1 out of memory. */
static int finish(qtm_acute_out *out, uint32_t *cur, size_t mc, double l, const qual *Q,
                  int lookahead)
{
    uint32_t *top = malloc((2 * mc + 2) * sizeof *top);
    if (!top)
        return -1;
    int rc = 0;
    for (;;) {
        const double *A = out->xy; /* the apex (index 0); re-read, xy may move */
        double p0[2] = {out->xy[2 * cur[0]], out->xy[2 * cur[0] + 1]};
        double p1[2] = {out->xy[2 * cur[mc - 1]], out->xy[2 * cur[mc - 1] + 1]};
        double tx = p1[0] - p0[0], ty = p1[1] - p0[1], tl = hypot(tx, ty);
        tx /= tl;
        ty /= tl;
        double nx = -ty, ny = tx; /* unit normal towards the apex (it is on the left) */
        double h = (A[0] - p0[0]) * nx + (A[1] - p0[1]) * ny;
        int last = mc == 2 || h < MIN_STRIP_RATIO * l;
        size_t np0 = out->npts, nt0 = out->ntri;
        double fan = INFINITY;
        for (size_t i = 0; last && i + 1 < mc; i++)
            fan = fmin(fan, quality(Q, out->xy + 2 * cur[i], out->xy + 2 * cur[i + 1], A));
        if (last && (mc == 2 || fan >= 1.0)) {
            /* the rest is the triangle over the base: a fan from the apex */
            for (size_t i = 0; i + 1 < mc && rc == 0; i++)
                rc = add_tri(out, cur[i], cur[i + 1], 0);
            break;
        }
        /* e: parallel to the base at distance l (halfway to the apex when the
         * triangle is too short and its fan too poor: then e is the last strip, and
         * the fan over e is kept only if it beats the plain fan), between the legs */
        double d = last ? 0.5 * h : l;
        uint32_t u_start, u_end;
        strip S;
        S.B = cur;
        S.p = mc;
        S.t[0] = tx;
        S.t[1] = ty;
        if ((rc = set_e(out, &S, cur, mc, d / h, &u_start, &u_end)))
            break;
        /* the next level is the final fan when the rest is too short for a strip */
        S.final_fan = last || h - l < MIN_STRIP_RATIO * 2 * l;
        S.Q = Q;
        size_t nt;
        double strict;
        if ((rc = lay_strip(out, &S, u_start, u_end, last ? d : l, top, &nt, -1, &strict)))
            break;
        if (last) {
            double v = tris_quality(out, Q, nt0);
            for (size_t i = 0; i + 1 < nt; i++) /* the fan over e, as it will be made */
                v = fmin(v, quality(Q, out->xy + 2 * top[i], out->xy + 2 * top[i + 1], out->xy));
            if (v <= fan) { /* no better than the plain fan: undo the strip */
                out->npts = np0;
                out->ntri = nt0;
                for (size_t i = 0; i + 1 < mc && rc == 0; i++)
                    rc = add_tri(out, cur[i], cur[i + 1], 0);
                break;
            }
            for (size_t i = 0; i + 1 < nt && rc == 0; i++)
                rc = add_tri(out, top[i], top[i + 1], 0);
            break;
        }
        if (lookahead && strict < 1.0) {
            /* compare strips at distances l/2, l, 3l/2 with the three gap ranges, by
             * finishing the construction with each (without lookahead) */
            double best = -1, best_d = l;
            int best_r = 0;
            uint32_t *sim = malloc((4 * mc + 8) * sizeof *sim);
            if (!sim) {
                rc = -1;
                break;
            }
            for (int k = 0; k < 3 && rc == 0; k++) {
                double dk = l * (k == 0 ? 1.0 : (k == 1 ? 0.5 : 1.5));
                if (dk > 0.75 * h)
                    continue;
                for (int r = 0; r < 3 && rc == 0; r++) {
                    out->npts = np0;
                    out->ntri = nt0;
                    size_t ns;
                    if ((rc = set_e(out, &S, cur, mc, dk / h, &u_start, &u_end)))
                        break;
                    rc = lay_strip(out, &S, u_start, u_end, l, sim, &ns, r, &strict);
                    if (rc == 0)
                        rc = finish(out, sim, ns, 2 * l, Q, 0);
                    double v = tris_quality(out, Q, nt0);
                    if (v > best + 1e-12) {
                        best = v;
                        best_r = r;
                        best_d = dk;
                    }
                }
            }
            free(sim);
            out->npts = np0;
            out->ntri = nt0;
            if (rc || (rc = set_e(out, &S, cur, mc, best_d / h, &u_start, &u_end)) ||
                (rc = lay_strip(out, &S, u_start, u_end, l, top, &nt, best_r, &strict)))
                break;
        }
        memcpy(cur, top, nt * sizeof *top);
        mc = nt;
        l *= 2;
    }
    free(top);
    return rc;
}

qtm_status qtm_acute_corner(qtm_context *ctx, const double apex[2], size_t m,
                            const double *base, double l, qtm_acute_out *out)
{
    free(out->xy);
    free(out->tri);
    memset(out, 0, sizeof *out);
    if (m < 2)
        return qtm__fail(ctx, QTM_ERR_USAGE, "acute corner: the base needs 2 vertices");
    int o = qtm_pred_orient2d(base, base + 2 * (m - 1), apex);
    if (o == 0)
        return qtm__fail(ctx, QTM_ERR_USAGE, "acute corner: the apex lies on the base line");
    /* each level's base has at most one vertex per candidate: 2 per base vertex */
    uint32_t id, *cur = malloc((2 * m + 2) * sizeof *cur);
    if (!cur || add_point(out, apex[0], apex[1], &id))
        goto nomem;
    for (size_t i = 0; i < m; i++)
        if (add_point(out, base[2 * i], base[2 * i + 1], &id))
            goto nomem;
    /* the current base, ordered so that the apex is on its left */
    for (size_t i = 0; i < m; i++)
        cur[i] = (uint32_t)(o > 0 ? 1 + i : m - i);
    if (!(l > 0)) {
        const double *b = base;
        l = m >= 6 ? dist(b + 4, b + 6) : dist(b, b + 2 * (m - 1)) / (double)(m - 1);
    }
    /* the target min(18.4, beta), beta the apex angle */
    const double *b0 = out->xy + 2 * cur[0], *b1 = out->xy + 2 * cur[m - 1];
    double c = ((b0[0] - apex[0]) * (b1[0] - apex[0]) + (b0[1] - apex[1]) * (b1[1] - apex[1])) /
               (dist(b0, apex) * dist(b1, apex));
    double beta = acos(fmax(-1.0, fmin(1.0, c))) * (180.0 / 3.14159265358979323846);
    double sb = sin(beta * (3.14159265358979323846 / 180.0));
    qual Q = {fmin(18.4, beta), fmax(5.0, 1.0 / sb)};
    if (finish(out, cur, m, l, &Q, 1))
        goto nomem;
    free(cur);
    return QTM_OK;
nomem:
    free(cur);
    qtm_acute_out_free(out);
    return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory triangulating an acute corner");
}

/* ---- a fan of cut wedges sharing legs ------------------------------------------ */

/* One attempt of qtm_acute_fan (see acute_corner.h): chords at the radii
 * r_0 = Lg, r_{i+1} = r_i - h_i, h_0 = f1 * l0, h_{i+1} = g * h_i, shared by all the
 * wedges (so a leg between two wedges gets one point per radius); a strip is laid
 * while the radius left after it is at least stop * h_i; then a fan from the apex.
 * Returns the worst quality, or -INFINITY out of memory. */
static double fan_try(qtm_acute_out *out, size_t nw, int cyclic, const size_t *nb, size_t nbase, double Lg,
                      double l0, double f1, double g, double stop, const qual *Q)
{
    size_t nlegs = cyclic ? nw : nw + 1, off = 1;
    out->npts = 1 + nbase;
    out->ntri = 0;
    /* wedge j's current chord: cur[j][0 .. mc[j]-1]; a strip's new chord has at most
     * one point per candidate, 2 mc + 7 (lay_strip) */
    uint32_t **cur = calloc(nw, sizeof *cur), *top = NULL;
    size_t *mc = malloc(nw * sizeof *mc), tcap = 0;
    uint32_t *leg = malloc(2 * nlegs * sizeof *leg); /* leg end ids at the current and next radius */
    double *dir = malloc(2 * nlegs * sizeof *dir);
    double v = -INFINITY;
    if (!cur || !mc || !leg || !dir)
        goto done;
    for (size_t j = 0; j < nw; j++) {
        mc[j] = nb[j];
        if (!(cur[j] = malloc(nb[j] * sizeof *cur[j])))
            goto done;
        for (size_t i = 0; i < nb[j]; i++)
            cur[j][i] = (uint32_t)(off + i);
        leg[j] = (uint32_t)off; /* leg j's point is the first of base j */
        off += nb[j];
    }
    if (!cyclic)
        leg[nw] = (uint32_t)(off - 1);
    for (size_t L = 0; L < nlegs; L++) { /* unit directions: apex to leg point */
        const double *P = out->xy + 2 * leg[L];
        double d = dist(P, out->xy);
        dir[2 * L] = (P[0] - out->xy[0]) / d;
        dir[2 * L + 1] = (P[1] - out->xy[1]) / d;
    }
    double r = Lg, h = f1 * l0;
    for (;;) {
        int single = 1;
        for (size_t j = 0; j < nw; j++)
            single &= mc[j] == 2;
        if (single || r - h < stop * h)
            break;
        double r2 = r - h;
        for (size_t L = 0; L < nlegs; L++) {
            uint32_t id;
            if (add_point(out, out->xy[0] + r2 * dir[2 * L], out->xy[1] + r2 * dir[2 * L + 1], &id))
                goto done;
            leg[nlegs + L] = id;
        }
        int final_fan = r2 - g * h < stop * g * h;
        for (size_t j = 0; j < nw; j++) {
            if (2 * mc[j] + 8 > tcap) {
                uint32_t *t2 = realloc(top, (2 * mc[j] + 8) * sizeof *t2);
                if (!t2)
                    goto done;
                top = t2;
                tcap = 2 * mc[j] + 8;
            }
            uint32_t u0 = leg[nlegs + j], u1 = leg[nlegs + (j + 1) % nlegs];
            strip S;
            S.B = cur[j];
            S.p = mc[j];
            S.e0[0] = out->xy[2 * u0];
            S.e0[1] = out->xy[2 * u0 + 1];
            S.E = dist(out->xy + 2 * u0, out->xy + 2 * u1);
            S.t[0] = (out->xy[2 * u1] - S.e0[0]) / S.E;
            S.t[1] = (out->xy[2 * u1 + 1] - S.e0[1]) / S.E;
            S.final_fan = final_fan;
            S.Q = Q;
            size_t nt;
            double strict;
            if (lay_strip(out, &S, u0, u1, h, top, &nt, -1, &strict))
                goto done;
            uint32_t *c2 = realloc(cur[j], nt * sizeof *c2);
            if (!c2)
                goto done;
            cur[j] = c2;
            memcpy(cur[j], top, nt * sizeof *top);
            mc[j] = nt;
        }
        memcpy(leg, leg + nlegs, nlegs * sizeof *leg);
        r = r2;
        h *= g;
    }
    for (size_t j = 0; j < nw; j++)
        for (size_t i = 0; i + 1 < mc[j]; i++)
            if (add_tri(out, cur[j][i], cur[j][i + 1], 0))
                goto done;
    v = tris_quality(out, Q, 0);
done:
    for (size_t j = 0; cur && j < nw; j++)
        free(cur[j]);
    free(cur);
    free(top);
    free(mc);
    free(leg);
    free(dir);
    return v;
}

qtm_status qtm_acute_fan(qtm_context *ctx, const double apex[2], size_t nw, int cyclic, const size_t *nb,
                         const double *base, double amax, double amin, qtm_acute_out *out, double *worst)
{
    qtm_acute_out_free(out);
    *worst = -1;
    size_t nbase = 0;
    for (size_t j = 0; j < nw; j++) {
        if (nb[j] < 2)
            return qtm__fail(ctx, QTM_ERR_USAGE, "acute fan: a base needs 2 vertices");
        nbase += nb[j];
    }
    uint32_t id;
    if (nw == 0 || add_point(out, apex[0], apex[1], &id))
        goto nomem;
    for (size_t i = 0; i < nbase; i++)
        if (add_point(out, base[2 * i], base[2 * i + 1], &id))
            goto nomem;
    /* Lg: the mean distance of the leg points; l0: the finest mean base spacing */
    double Lg = 0, l0 = INFINITY;
    size_t off = 1;
    for (size_t j = 0; j < nw; j++) {
        const double *b0 = out->xy + 2 * off, *b1 = out->xy + 2 * (off + nb[j] - 1);
        Lg += dist(b0, apex) + dist(b1, apex);
        l0 = fmin(l0, dist(b0, b1) / (double)(nb[j] - 1));
        off += nb[j];
    }
    Lg /= (double)(2 * nw);
    qual Q = {amin, amax};
    /* the strip heights searched (Fig. 9 is f1 = 1, g = 2): the first that meets the
     * bound, else the best */
    static const double F1[] = {1, 0.75, 1.5, 0.5, 2}, G[] = {2, 1.5, 3}, STOP[] = {1.5, 0.75, 3};
    double best = -INFINITY;
    int bi = -1;
    for (int k = 0; k < 45 && best < 1.0; k++) {
        double v = fan_try(out, nw, cyclic, nb, nbase, Lg, l0, F1[k / 9], G[(k / 3) % 3], STOP[k % 3], &Q);
        if (v == -INFINITY)
            goto nomem;
        if (v > best) {
            best = v;
            bi = k;
        }
    }
    if (fan_try(out, nw, cyclic, nb, nbase, Lg, l0, F1[bi / 9], G[(bi / 3) % 3], STOP[bi % 3], &Q) == -INFINITY)
        goto nomem;
    for (size_t t = 0; t < out->ntri; t++) { /* counterclockwise */
        uint32_t *tv = out->tri + 3 * t;
        if (qtm_tri_area2(out->xy + 2 * tv[0], out->xy + 2 * tv[1], out->xy + 2 * tv[2]) < 0) {
            uint32_t x = tv[1];
            tv[1] = tv[2];
            tv[2] = x;
        }
    }
    *worst = best;
    return QTM_OK;
nomem:
    qtm_acute_out_free(out);
    return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory triangulating a fan of acute corners");
}

/* ---- finding and sizing the cuts ----------------------------------------------- */

qtm_status qtm_pslg_acute_wedges(qtm_context *ctx, const qtm_pslg *g, double max_deg,
                                 qtm_pslg_wedge **out, size_t *n)
{
    *out = NULL;
    *n = 0;
    size_t cap = 0;
    for (size_t v = 0; v < g->nv; v++) {
        if (g->canon[v] != v)
            continue;
        uint32_t a = g->out_start[v], deg = g->out_start[v + 1] - a;
        if (deg < 2)
            continue;
        const double *o = g->pts + 2 * v;
        for (uint32_t i = 0; i < deg; i++) {
            uint32_t h1 = g->out[a + i], h2 = g->out[a + (i + 1) % deg];
            if (!g->face_in_domain[qtm_pslg_he_face(g, h1)])
                continue;
            const double *d1 = g->pts + 2 * (size_t)g->seg[h1 ^ 1];
            const double *d2 = g->pts + 2 * (size_t)g->seg[h2 ^ 1];
            double ux = d1[0] - o[0], uy = d1[1] - o[1], wx = d2[0] - o[0], wy = d2[1] - o[1];
            double ang = atan2(ux * wy - uy * wx, ux * wx + uy * wy) * (180.0 / 3.14159265358979323846);
            if (ang < 0)
                ang += 360.0;
            if (!(ang < max_deg))
                continue;
            if (*n == cap) {
                size_t nc = cap ? 2 * cap : 16;
                qtm_pslg_wedge *w = realloc(*out, nc * sizeof *w);
                if (!w) {
                    free(*out);
                    *out = NULL;
                    *n = 0;
                    return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory listing acute wedges");
                }
                *out = w;
                cap = nc;
            }
            qtm_pslg_wedge *w = &(*out)[(*n)++];
            w->v = (uint32_t)v;
            w->h1 = h1;
            w->h2 = h2;
            w->angle = ang;
        }
    }
    return QTM_OK;
}

/* Distance from v along the unit direction d to the boundary of the box. */
static double exit_distance(const double v[2], const double d[2], const double lo[2],
                            const double hi[2])
{
    double t = INFINITY;
    for (int k = 0; k < 2; k++) {
        if (d[k] > 0)
            t = fmin(t, (hi[k] - v[k]) / d[k]);
        else if (d[k] < 0)
            t = fmin(t, (lo[k] - v[k]) / d[k]);
    }
    return t > 0 ? t : 0;
}

double qtm_acute_leg_length(const double v[2], const double d1[2], const double d2[2],
                            const double lo[2], const double hi[2], double cap)
{
    double t = fmin(exit_distance(v, d1, lo, hi), exit_distance(v, d2, lo, hi));
    return fmin(t * (1.0 - 1e-9), cap);
}

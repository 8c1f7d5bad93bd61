/* Fig. 9 triangulation of an acute corner (see acute_corner.h). */
#include "acute_corner.h"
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
    if (o->npts == o->pcap) {
        size_t cap = o->pcap ? 2 * o->pcap : 64;
        double *p = realloc(o->xy, 2 * cap * sizeof *p);
        if (!p)
            return -1;
        o->xy = p;
        o->pcap = cap;
    }
    o->xy[2 * o->npts] = x;
    o->xy[2 * o->npts + 1] = y;
    *id = (uint32_t)o->npts++;
    return 0;
}

static int add_tri(qtm_acute_out *o, uint32_t a, uint32_t b, uint32_t c)
{
    if (o->ntri == o->tcap) {
        size_t cap = o->tcap ? 2 * o->tcap : 64;
        uint32_t *t = realloc(o->tri, 3 * cap * sizeof *t);
        if (!t)
            return -1;
        o->tri = t;
        o->tcap = cap;
    }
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

static double min_angle(const double *a, const double *b, const double *c)
{
    double deg[3];
    qtm_tri_angles(a, b, c, deg);
    return fmin(deg[0], fmin(deg[1], deg[2]));
}

/* Triangulates the strip between the bottom chain B[0..p-1] and the top chain
 * T[0..q-1] (both left to right, the top one towards the apex, B[0]T[0] and
 * B[p-1]T[q-1] the strip's ends) with triangles having two vertices on one chain
 * and one on the other, maximising the smallest angle (dynamic programme over the
 * pairs (i, j) of the current edge B[i]T[j]). The strip is convex, so every such
 * "ladder" triangulation is valid. Stores the smallest angle in *value; adds the
 * triangles only when emit is set. Returns 0 or -1 out of memory. */
static int ladder(qtm_acute_out *o, const uint32_t *B, size_t p, const uint32_t *T, size_t q,
                  int emit, double *value)
{
    double *best = malloc(p * q * sizeof *best);
    unsigned char *step = malloc(p * q);
    if (!best || !step) {
        free(best);
        free(step);
        return -1;
    }
    const double *X = o->xy;
    for (size_t i = p; i-- > 0;)
        for (size_t j = q; j-- > 0;) {
            size_t k = i * q + j;
            if (i == p - 1 && j == q - 1) {
                best[k] = INFINITY;
                step[k] = 0;
                continue;
            }
            double vb = -1, vt = -1;
            if (i + 1 < p)
                vb = fmin(min_angle(X + 2 * B[i], X + 2 * B[i + 1], X + 2 * T[j]), best[k + q]);
            if (j + 1 < q)
                vt = fmin(min_angle(X + 2 * B[i], X + 2 * T[j + 1], X + 2 * T[j]), best[k + 1]);
            best[k] = vb >= vt ? vb : vt;
            step[k] = vb >= vt ? 1 : 2;
        }
    size_t i = 0, j = 0;
    int rc = 0;
    *value = best[0];
    while (emit && rc == 0 && !(i == p - 1 && j == q - 1)) {
        if (step[i * q + j] == 1) {
            rc = add_tri(o, B[i], B[i + 1], T[j]);
            i++;
        } else {
            rc = add_tri(o, B[i], T[j + 1], T[j]);
            j++;
        }
    }
    free(best);
    free(step);
    return rc;
}

/* Smallest angle of the fan from the apex (point 0) over the chain T[0..q-1]. */
static double fan_value(const qtm_acute_out *o, const uint32_t *T, size_t q)
{
    double v = INFINITY;
    for (size_t i = 0; i + 1 < q; i++)
        v = fmin(v, min_angle(o->xy + 2 * T[i], o->xy + 2 * T[i + 1], o->xy));
    return v;
}

/* Quality of a strip choice: the best ladder's smallest angle and, when the next
 * level is the final fan from the apex, that fan's too. */
static int strip_value(qtm_acute_out *o, const uint32_t *B, size_t p, const uint32_t *T,
                       size_t q, int final_fan, double *value)
{
    if (ladder(o, B, p, T, q, 0, value))
        return -1;
    if (final_fan)
        *value = fmin(*value, fan_value(o, T, q));
    return 0;
}

/* Moves the top vertices T[k], k in [k0, k1), along e (direction t) to the positions
 * that maximise strip_value: a few rounds of coordinate search over offsets in
 * [-3l/4, 3l/4], keeping the top vertices in order at least 0.4 l apart. The end
 * vertices T[0] and T[q-1] (on the legs) never move. Stores the value reached. */
static int improve_top(qtm_acute_out *o, const uint32_t *B, size_t p, const uint32_t *T,
                       size_t q, size_t k0, size_t k1, double l, double tx, double ty,
                       int final_fan, double *value)
{
    double cur_val;
    if (strip_value(o, B, p, T, q, final_fan, &cur_val))
        return -1;
    for (int round = 0; round < 3; round++) {
        int moved = 0;
        for (size_t k = k0; k < k1; k++) {
            double *v = o->xy + 2 * T[k];
            const double *a = o->xy + 2 * T[k - 1], *b = o->xy + 2 * T[k + 1];
            double lo = (v[0] - a[0]) * tx + (v[1] - a[1]) * ty; /* distance to the left */
            double hi = (b[0] - v[0]) * tx + (b[1] - v[1]) * ty; /* ... to the right */
            double x0 = v[0], y0 = v[1], best_d = 0, val;
            for (int c = -3; c <= 3; c++) {
                double d = 0.25 * l * c;
                if (c == 0 || lo + d < 0.4 * l || hi - d < 0.4 * l)
                    continue;
                v[0] = x0 + d * tx;
                v[1] = y0 + d * ty;
                if (strip_value(o, B, p, T, q, final_fan, &val))
                    return -1;
                if (val > cur_val + 1e-12) {
                    cur_val = val;
                    best_d = d;
                }
            }
            v[0] = x0 + best_d * tx;
            v[1] = y0 + best_d * ty;
            moved |= best_d != 0;
        }
        if (!moved)
            break;
    }
    *value = cur_val;
    return 0;
}

/* Lays the strip between the base B[0..p-1] and e's vertices T[0..*q-1]. across[k]
 * is the base index T[k] was placed across from (SIZE_MAX for the others). Long
 * strips are cut along the chords B[across[k]]T[k] at the third such vertex from each
 * end: the middle keeps the paper's regular pattern (chosen by the ladder), the two
 * ends, where the base edges are irregular, get their top vertices moved for the
 * best smallest angle. Short strips: see short_strip. */
static int lay_strip(qtm_acute_out *o, const uint32_t *B, size_t p, uint32_t *T, size_t *q,
                     const size_t *across, double l, double tx, double ty, int final_fan)
{
    size_t n = *q, left = SIZE_MAX, right = SIZE_MAX, seen = 0;
    for (size_t k = 0; k < n; k++)
        if (across[k] != SIZE_MAX && ++seen == 3) {
            left = k;
            break;
        }
    seen = 0;
    for (size_t k = n; k-- > 0;)
        if (across[k] != SIZE_MAX && ++seen == 3) {
            right = k;
            break;
        }
    double val;
    if (left == SIZE_MAX || right == SIZE_MAX || left >= right) {
        if (n > 2 && improve_top(o, B, p, T, n, 1, n - 1, l, tx, ty, final_fan, &val))
            return -1;
        if (n == 2 && strip_value(o, B, p, T, n, final_fan, &val))
            return -1;
        if (final_fan) {
            /* alternatives for the last strip: e with its ends only, or with its ends
             * and one vertex at one of 7 positions; T[1..n-2] are the last points
             * added, so dropping them shrinks the point list */
            uint32_t ends[2] = {T[0], T[n - 1]}, id;
            double best, v;
            if (strip_value(o, B, p, ends, 2, 1, &best))
                return -1;
            int choice = -1; /* -1: ends only, 0..6: one vertex */
            size_t first = o->npts - (n - 2), keep = o->npts;
            double x0 = o->xy[2 * T[0]], y0 = o->xy[2 * T[0] + 1];
            double E = hypot(o->xy[2 * T[n - 1]] - x0, o->xy[2 * T[n - 1] + 1] - y0);
            if (add_point(o, 0, 0, &id))
                return -1;
            uint32_t three[3] = {T[0], id, T[n - 1]};
            for (int c = 0; c < 7; c++) {
                double sx = E * (c + 1) / 8.0;
                o->xy[2 * id] = x0 + sx * tx;
                o->xy[2 * id + 1] = y0 + sx * ty;
                if (strip_value(o, B, p, three, 3, 1, &v))
                    return -1;
                if (v > best + 1e-12) {
                    best = v;
                    choice = c;
                }
            }
            if (n > 2 && val >= best - 1e-12) {
                o->npts = keep; /* keep T as improved */
            } else {
                o->npts = first;
                if (choice >= 0) {
                    double sx = E * (choice + 1) / 8.0;
                    if (add_point(o, x0 + sx * tx, y0 + sx * ty, &id))
                        return -1;
                    T[1] = id;
                    T[2] = ends[1];
                    n = 3;
                } else {
                    T[1] = ends[1];
                    n = 2;
                }
                *q = n;
            }
        }
        return ladder(o, B, p, T, n, 1, &val);
    }
    size_t bl = across[left], br = across[right];
    if (improve_top(o, B, bl + 1, T, left + 1, 1, left, l, tx, ty, 0, &val) ||
        improve_top(o, B + br, p - br, T + right, n - right, 1, n - right - 1, l, tx, ty, 0,
                    &val))
        return -1;
    if (ladder(o, B, bl + 1, T, left + 1, 1, &val) ||
        ladder(o, B + bl, br - bl + 1, T + left, right - left + 1, 1, &val) ||
        ladder(o, B + br, p - br, T + right, n - right, 1, &val))
        return -1;
    return 0;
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
    uint32_t id, *cur = malloc((m + 32) * sizeof *cur), *top = malloc((m + 32) * sizeof *top);
    size_t *across = malloc((m + 32) * sizeof *across);
    if (!cur || !top || !across || add_point(out, apex[0], apex[1], &id))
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
    size_t mc = m;
    for (;;) {
        const double *A = out->xy; /* the apex (index 0); re-read, xy may move */
        double p0[2] = {out->xy[2 * cur[0]], out->xy[2 * cur[0] + 1]};
        double p1[2] = {out->xy[2 * cur[mc - 1]], out->xy[2 * cur[mc - 1] + 1]};
        double tx = p1[0] - p0[0], ty = p1[1] - p0[1], tl = hypot(tx, ty);
        tx /= tl;
        ty /= tl;
        double nx = -ty, ny = tx; /* unit normal towards the apex (it is on the left) */
        double h = (A[0] - p0[0]) * nx + (A[1] - p0[1]) * ny;
        if (mc == 2 || h < MIN_STRIP_RATIO * l) {
            /* the rest is the triangle over the base: a fan from the apex */
            for (size_t i = 0; i + 1 < mc; i++)
                if (add_tri(out, cur[i], cur[i + 1], 0))
                    goto nomem;
            break;
        }
        /* e: parallel to the base at distance l, between the legs */
        double f = l / h, ax = A[0], ay = A[1];
        uint32_t u_start, u_end;
        if (add_point(out, p0[0] + (ax - p0[0]) * f, p0[1] + (ay - p0[1]) * f, &u_start) ||
            add_point(out, p1[0] + (ax - p1[0]) * f, p1[1] + (ay - p1[1]) * f, &u_end))
            goto nomem;
        /* positions along e, measured from e's start */
        double e0x = out->xy[2 * u_start], e0y = out->xy[2 * u_start + 1];
        double E = dist(out->xy + 2 * u_start, out->xy + 2 * u_end);
        size_t nt = 0;
        across[nt] = SIZE_MAX;
        top[nt++] = u_start;
        /* the paper's vertices: across from the middle members b3, b5, ... of the
         * groups {b2,b3,b4}, {b4,b5,b6}, ... except the last group; skipped when
         * closer than l to an end of e (short bases, angles near 90 degrees) */
        size_t G = mc / 2; /* groups {0,1,2}, {2,3,4}, ...: ceil((mc - 1) / 2) */
        double prev = 0;
        for (size_t g = 1; g + 1 < G; g++) {
            const double *v = out->xy + 2 * cur[2 * g + 1];
            double x = v[0] + l * nx, y = v[1] + l * ny;
            double sx = (x - e0x) * tx + (y - e0y) * ty;
            if (sx < l || E - sx < l)
                continue;
            if (nt == 1 && sx > 3 * l) {
                /* the first gap would exceed 3l: a vertex 2l before this one */
                if (add_point(out, e0x + (sx - 2 * l) * tx, e0y + (sx - 2 * l) * ty, &id))
                    goto nomem;
                across[nt] = SIZE_MAX;
                top[nt++] = id;
            }
            if (add_point(out, x, y, &id))
                goto nomem;
            across[nt] = 2 * g + 1;
            top[nt++] = id;
            prev = sx;
        }
        if (nt == 1) {
            /* no paper vertex fits: divide e evenly into pieces of at most 2l */
            size_t k = (size_t)ceil(E / (2 * l) - 1e-9);
            for (size_t i = 1; i < k; i++) {
                double sx = E * (double)i / (double)k;
                if (add_point(out, e0x + sx * tx, e0y + sx * ty, &id))
                    goto nomem;
                across[nt] = SIZE_MAX;
                top[nt++] = id;
            }
        } else if (E - prev > 3 * l) {
            if (add_point(out, e0x + (prev + 2 * l) * tx, e0y + (prev + 2 * l) * ty, &id))
                goto nomem;
            across[nt] = SIZE_MAX;
            top[nt++] = id;
        }
        across[nt] = SIZE_MAX;
        top[nt++] = u_end;
        /* the next level is the final fan when the rest is too short for a strip */
        int final_fan = h - l < MIN_STRIP_RATIO * 2 * l;
        if (lay_strip(out, cur, mc, top, &nt, across, l, tx, ty, final_fan))
            goto nomem;
        memcpy(cur, top, nt * sizeof *top);
        mc = nt;
        l *= 2;
    }
    free(cur);
    free(top);
    free(across);
    return QTM_OK;
nomem:
    free(cur);
    free(top);
    free(across);
    qtm_acute_out_free(out);
    return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory triangulating an acute corner");
}

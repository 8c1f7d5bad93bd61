/* Theorem 2 (paper Sec. 3.1, Fig. 3): grid shifting of each point into the Lemma 3
 * gadget and the ring of rectangles around it (docs/theorem2.md). */
#include "theorem2_gadget.h"
#include "theorem2_table.h"
#include "theorem2.h"
#include "point_levels.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

static qtm_key claim_anchor(const claim *c) { return (qtm_key)c->anchor_hi << 64 | c->anchor_lo; }
static void set_anchor(claim *c, qtm_key k)
{
    c->anchor_lo = (uint64_t)k;
    c->anchor_hi = (uint64_t)(k >> 64);
}

/* LSD radix sort of the claims by anchor (keys of `bits` bits), stable; 8-bit digits.
 * (qsort took a tenth of the generation time at 1e6 points.) Returns -1 out of memory. */
static int sort_claims(claim *a, size_t n, int bits)
{
    claim *tmp = malloc((n ? n : 1) * sizeof *tmp), *src = a, *dst = tmp;
    if (!tmp)
        return -1;
    for (int shift = 0; shift < bits; shift += 8) {
        size_t count[256] = {0};
        for (size_t i = 0; i < n; i++)
            count[(unsigned)(claim_anchor(&src[i]) >> shift) & 255]++;
        size_t sum = 0;
        for (int b = 0; b < 256; b++) {
            size_t c = count[b];
            count[b] = sum;
            sum += c;
        }
        for (size_t i = 0; i < n; i++)
            dst[count[(unsigned)(claim_anchor(&src[i]) >> shift) & 255]++] = src[i];
        claim *t = src;
        src = dst;
        dst = t;
    }
    if (src != a)
        memcpy(a, src, n * sizeof *a);
    free(tmp);
    return 0;
}

/* The subcell of the point's offset from its cell's nearest corner, in the canonical
 * frame of nonobtuse_table.h, when the table has a gadget for it at level L (1), else
 * 0. Read from the exact integer position: with U = floor(32 u) per axis, |x - y| / h
 * is in the closed interval [k/32, (k+1)/32] with k = U for u < 1/2 (y = c) and
 * k = 31 - U otherwise (y = c + 1). Needs 5 bits below level L. */
static int table_cell(const theorem2 *s, size_t i, int L, int t[2])
{
    const int fin = s->pm->root.finest, n = qtm_nonobtuse_table_n();
    if (!s->lean || L + 5 > fin || n != 16)
        return 0;
    int k[2], neg[2];
    for (int a = 0; a < 2; a++) {
        int U = (int)((s->pm->pos[2 * i + a] >> (fin - L - 5)) & 31);
        neg[a] = U >= 16;
        k[a] = neg[a] ? 31 - U : U;
    }
    int quadrant = neg[0] ? (neg[1] ? 2 : 1) : (neg[1] ? 3 : 0);
    double st[3][2];
    qtm_nonobtuse_table_canon(quadrant, k[0], k[1], &t[0], &t[1]);
    return qtm_nonobtuse_table_get(t[0], t[1], st);
}

/* Where point i's construction goes at level L (cell side h; docs/theorem2.md). Per
 * axis u = the point's offset in its cell c, in [0, 1).
 * Coarse (u in [1/4, 3/4) in both axes): y is the corner of c nearest the point and G is
 * the 2x2 cells around y, the four surrounding boxes of Lemma 3 with l = h; no ring.
 * Shifted (grid shifting, Fig. 3b): of the two groupings of cells into pairs per axis
 * we take the one in which the point is central to its 2h square; y, the square's
 * corner nearest the point, lies on an edge of c; G is the 4x4 cells around y (l = 2h)
 * and the ring of cells around G is merged in pairs into 2h x h rectangles, so that G's
 * boundary keeps only its corners and side midpoints.
 * u is read from the point's exact integer position (qtm_root_locate), so the point is
 * in the gadget's accepted region exactly; at the two finest levels, where those bits
 * do not exist, the construction is shifted and u >= 1/2 is decided in floating point.
 * The coarse construction is used from level from[2i], the shifted one from
 * from[2i + 1]: the coarsest levels at which the region stays within nn / (2 sqrt 2) of
 * the point (see t2_required_levels in theorem2.c).
 * Returns 1 for coarse, 0 for shifted, -1 for none at this level; y in level-L cell
 * units, c the point's cell. */
int qtm__t2_place(const theorem2 *s, size_t i, int L, int64_t y[2], int64_t c[2])
{
    const int fin = s->pm->root.finest;
    int q[2];
    for (int a = 0; a < 2; a++) {
        uint64_t p = s->pm->pos[2 * i + a];
        c[a] = (int64_t)(p >> (fin - L));
        if (L + 2 <= fin) {
            q[a] = (int)((p >> (fin - L - 2)) & 3); /* floor(4u) */
        } else if (L + 1 <= fin) {
            q[a] = (int)((p >> (fin - L - 1)) & 1) ? 3 : 0; /* only u >= 1/2 is known */
        } else {
            double h = qtm_root_box_side(&s->pm->root, L);
            double u = (s->pm->pts[2 * i + a] - qtm_root_coord(&s->pm->root, a, L, (uint64_t)c[a])) / h;
            q[a] = u >= 0.5 ? 3 : 0;
        }
    }
    int coarse = (q[0] == 1 || q[0] == 2) && (q[1] == 1 || q[1] == 2) && L >= s->from[2 * i];
    int t[2];
    if (!coarse && L >= s->from[2 * i] && table_cell(s, i, L, t)) {
        for (int a = 0; a < 2; a++) /* y is the corner nearest the point, as for the central case */
            q[a] = (int)((s->pm->pos[2 * i + a] >> (fin - L - 1)) & 1) ? 3 : 0;
        coarse = 1;
    }
    if (!coarse && L < s->from[2 * i + 1])
        return -1;
    for (int a = 0; a < 2; a++)
        y[a] = c[a] + (coarse ? (q[a] >= 2) : (q[a] < 2));
    return coarse;
}

/* The refinement block (qtm_block_shape) of point i at level L: the construction's
 * cells are seeded, and they and the cells around them must not be split, so every
 * construction cell is a leaf of level L with no split side. */
int qtm__t2_block_shape(void *user, size_t i, int L, int *seed_lo, int *seed_hi, int *chk_lo, int *chk_hi)
{
    const theorem2 *s = user;
    int64_t y[2], c[2];
    int coarse = qtm__t2_place(s, i, L, y, c);
    if (coarse < 0)
        return 1;
    int r = coarse ? 1 : 3; /* G (and ring): y - r .. y + r - 1 */
    for (int a = 0; a < 2; a++) {
        seed_lo[a] = (int)(y[a] - c[a]) - r;
        seed_hi[a] = (int)(y[a] - c[a]) + r - 1;
        chk_lo[a] = seed_lo[a] - 1;
        chk_hi[a] = seed_hi[a] + 1;
    }
    return 0;
}

static qtm_key cell_anchor(const theorem2 *s, int L, int64_t cx, int64_t cy)
{
    return qtm_grid_cell_key(&s->g, L, cx, cy);
}

static void add_claim(claim *cl, qtm_key anchor, size_t point, int role, int side, int L, int used)
{
    set_anchor(cl, anchor);
    cl->point = (uint32_t)point;
    cl->role = (uint8_t)role;
    cl->side = (uint8_t)side;
    cl->level = (uint8_t)L;
    cl->anchor_used = (uint8_t)used;
}

qtm_status qtm__t2_build_claims(theorem2 *s)
{
    size_t total = 0;
    for (size_t i = 0; i < s->pm->n; i++) {
        int64_t y[2], c[2];
        total += qtm__t2_place(s, i, s->pm->level[i], y, c) == 1 ? 4 : 32;
    }
    s->claims = malloc((total ? total : 1) * sizeof *s->claims);
    if (!s->claims)
        return qtm_pm_nomem(s->pm);
    size_t k = 0;
    for (size_t i = 0; i < s->pm->n; i++) {
        int64_t y[2], c[2];
        int L = s->pm->level[i];
        int coarse = qtm__t2_place(s, i, L, y, c);
        if (coarse < 0)
            return qtm__fail(s->pm->ctx, QTM_ERR_INTERNAL, "internal error: point %zu has no construction", i + 1);
        /* G: cells y-r .. y+r-1 per axis (r = 1 coarse, 2 shifted), the four
         * surrounding boxes of side r cells around y; the anchors used are those boxes'
         * lower-left cells, except the one at y, G's centre */
        const int r = coarse ? 1 : 2;
        for (int j = 0; j < 2 * r; j++)
            for (int a = 0; a < 2 * r; a++)
                add_claim(&s->claims[k++], cell_anchor(s, L, y[0] - r + a, y[1] - r + j), i,
                          (a == 0 && j == 0) ? CLAIM_GADGET : CLAIM_QUIET, 0, L,
                          a % r == 0 && j % r == 0 && !(a == r && j == r));
        if (coarse)
            continue;
        /* The ring: for each side of G four cells, merged in pairs. */
        for (int side = 0; side < 4; side++)
            for (int t = 0; t < 4; t++) {
                int64_t cx, cy;
                int used;
                switch (side) {
                case 0: cx = y[0] - 2 + t; cy = y[1] - 3; used = 1; break;        /* anchors on the outer side */
                case 1: cx = y[0] + 2; cy = y[1] - 2 + t; used = (t % 2) == 0; break; /* on G's right side */
                case 2: cx = y[0] - 2 + t; cy = y[1] + 2; used = (t % 2) == 0; break; /* on G's top side */
                default: cx = y[0] - 3; cy = y[1] - 2 + t; used = 1; break;
                }
                add_claim(&s->claims[k++], cell_anchor(s, L, cx, cy), i, (t % 2) == 0 ? CLAIM_RECT : CLAIM_QUIET,
                          side, L, used);
            }
    }
    s->nclaims = k;
    if (sort_claims(s->claims, k, 2 * s->g.G))
        return qtm_pm_nomem(s->pm);
    for (size_t i = 1; i < k; i++)
        if (claim_anchor(&s->claims[i]) == claim_anchor(&s->claims[i - 1]))
            return qtm__fail(s->pm->ctx, QTM_ERR_INTERNAL, "internal error: two constructions share a cell");
    return QTM_OK;
}

/* The claim of leaf (L, b) if it has one (cursor moves with the walk). */
const claim *qtm__t2_claim_of(theorem2 *s, int L, qtm_key anchor)
{
    while (s->ccur < s->nclaims && claim_anchor(&s->claims[s->ccur]) < anchor)
        s->ccur++;
    if (s->ccur < s->nclaims && claim_anchor(&s->claims[s->ccur]) == anchor && s->claims[s->ccur].level == L)
        return &s->claims[s->ccur];
    return NULL;
}

/* Vertex id of the grid point (cx, cy) at level L (cell corners), >= the cursor. */
static int grid_id(theorem2 *s, int L, int64_t cx, int64_t cy, uint32_t *out)
{
    return qtm_grid_vertex(&s->g, cell_anchor(s, L, cx, cy), out);
}

static int new_vertex(theorem2 *s, double x, double y, uint32_t *out)
{
    qtm_mesh *m = s->pm->m;
    if (qtm__mesh_reserve_vertices(m, m->nv + 1))
        return -1;
    m->coords[2 * m->nv] = x;
    m->coords[2 * m->nv + 1] = y;
    *out = (uint32_t)m->nv++;
    return 0;
}

/* rel in the Lemma 3 gadget's own region, [1/4, 1/2] in both axes. */
static int gadget_central(const double rel[2])
{
    for (int a = 0; a < 2; a++)
        if (!(fabs(rel[a]) >= 0.25 && fabs(rel[a]) <= 0.5))
            return 0;
    return 1;
}

/* rel, rotated into the canonical frame, in the closed subcell t of the table. */
static int table_contains(const double rel[2], int quadrant, const int t[2])
{
    double w = 0.5 / qtm_nonobtuse_table_n();
    double ca = (quadrant & 1) ? fabs(rel[1]) : fabs(rel[0]), cb = (quadrant & 1) ? fabs(rel[0]) : fabs(rel[1]);
    return ca >= t[0] * w && ca <= (t[0] + 1) * w && cb >= t[1] * w && cb <= (t[1] + 1) * w;
}

/* Lemma 3 (Fig. 3a) on G, emitted at G's lower-left cell. */
qtm_status qtm__t2_emit_gadget(theorem2 *s, const claim *cl)
{
    size_t i = cl->point;
    int L = cl->level;
    int64_t y[2], c[2];
    int64_t u = qtm__t2_place(s, i, L, y, c) == 1 ? 1 : 2; /* surrounding box side in cells */
    double h = qtm_root_box_side(&s->pm->root, L), lp = (double)u * h;
    double yc[2] = {qtm_root_coord(&s->pm->root, 0, L, (uint64_t)y[0]), qtm_root_coord(&s->pm->root, 1, L, (uint64_t)y[1])};
    double rel[2];
    for (int a = 0; a < 2; a++) {
        /* |rel| is in [1/4, 1/2] exactly (qtm__t2_place; rounding is monotone and the
         * ends are representable), so the gadget refuses only on a bug. At the finest
         * level the placement was decided in floating point: clamp. */
        rel[a] = (s->pm->pts[2 * i + a] - yc[a]) / lp;
        if (L >= s->pm->root.finest) {
            double m = fabs(rel[a]), sg = rel[a] < 0 ? -1.0 : 1.0;
            m = m < 0.25 ? 0.25 : m > 0.5 ? 0.5 : m;
            rel[a] = sg * m;
        }
    }
    int quadrant = rel[0] > 0 ? (rel[1] > 0 ? 0 : 3) : (rel[1] > 0 ? 1 : 2);
    double gp[QTM_NONOBTUSE_NPTS][2];
    int gt[QTM_NONOBTUSE_NTRIS][3], np, nt, t[2];
    double st[3][2];
    int central = u == 1 && gadget_central(rel);
    if (u == 1 && !central && table_cell(s, i, L, t) && qtm_nonobtuse_table_get(t[0], t[1], st)) {
        /* not central: the table's gadget for the subcell, which must contain rel
         * (exactly it does; rounding is monotone and the ends k/32 are representable) */
        if (!table_contains(rel, quadrant, t))
            return qtm__fail(s->pm->ctx, QTM_ERR_INTERNAL, "internal error: point %zu is not in its gadget's subcell", i + 1);
        if (qtm_nonobtuse_gadget_with(rel, quadrant, (const double(*)[2])st, gp, &np, gt, &nt))
            return qtm__fail(s->pm->ctx, QTM_ERR_INTERNAL, "internal error: bad gadget for point %zu", i + 1);
    } else if (qtm_nonobtuse_gadget(rel, quadrant, gp, &np, gt, &nt))
        return qtm__fail(s->pm->ctx, QTM_ERR_INTERNAL, "internal error: point %zu is not central after grid shifting", i + 1);
    uint32_t id[QTM_NONOBTUSE_NPTS];
    for (int k = 0; k < np; k++) {
        if (k < QTM_NONOBTUSE_NBOUNDARY) { /* G's corners and side midpoints: grid points */
            if (grid_id(s, L, y[0] + u * (int64_t)gp[k][0], y[1] + u * (int64_t)gp[k][1], &id[k]))
                return qtm__fail(s->pm->ctx, QTM_ERR_INTERNAL, "internal error: missing gadget vertex");
        } else if (k == 8) {
            id[k] = (uint32_t)i;
        } else if (new_vertex(s, yc[0] + lp * gp[k][0], yc[1] + lp * gp[k][1], &id[k])) {
            return qtm_pm_nomem(s->pm);
        }
    }
    for (int e = 0; e < nt; e++)
        if (qtm__mesh_add_triangle(s->pm->m, id[gt[e][0]], id[gt[e][1]], id[gt[e][2]]))
            return qtm_pm_nomem(s->pm);
    return QTM_OK;
}

/* A 2h x h rectangle of the ring along side cl->side of G: its inner side (on G) has
 * only its endpoints, its outer side also its midpoint; three isosceles right
 * triangles. Emitted at its first cell (b). */
qtm_status qtm__t2_emit_rect(theorem2 *s, int L, qtm_key b, const claim *cl)
{
    uint64_t x[2];
    qtm_key_decode(2, b, x);
    int64_t cx = (int64_t)x[0], cy = (int64_t)x[1];
    /* corners in cell units relative to (cx, cy), counterclockwise, with the outer
     * midpoint; inner side = the side on G. */
    int64_t p[5][2];
    switch (cl->side) {
    case 0: /* below G: outer side at the bottom */
        p[0][0] = 0; p[0][1] = 0; p[1][0] = 1; p[1][1] = 0; p[2][0] = 2; p[2][1] = 0; p[3][0] = 2; p[3][1] = 1; p[4][0] = 0; p[4][1] = 1;
        break;
    case 2: /* above G: outer side at the top */
        p[0][0] = 0; p[0][1] = 0; p[1][0] = 2; p[1][1] = 0; p[2][0] = 2; p[2][1] = 1; p[3][0] = 1; p[3][1] = 1; p[4][0] = 0; p[4][1] = 1;
        break;
    case 1: /* right of G: outer side at the right */
        p[0][0] = 0; p[0][1] = 0; p[1][0] = 1; p[1][1] = 0; p[2][0] = 1; p[2][1] = 1; p[3][0] = 1; p[3][1] = 2; p[4][0] = 0; p[4][1] = 2;
        break;
    default: /* left of G: outer side at the left */
        p[0][0] = 0; p[0][1] = 0; p[1][0] = 1; p[1][1] = 0; p[2][0] = 1; p[2][1] = 2; p[3][0] = 0; p[3][1] = 2; p[4][0] = 0; p[4][1] = 1;
        break;
    }
    uint32_t id[5];
    for (int k = 0; k < 5; k++)
        if (grid_id(s, L, cx + p[k][0], cy + p[k][1], &id[k]))
            return qtm__fail(s->pm->ctx, QTM_ERR_INTERNAL, "internal error: missing ring vertex");
    /* the outer midpoint is the apex of the middle triangle */
    static const int tri[4][3][3] = {
        {{0, 1, 4}, {1, 2, 3}, {1, 3, 4}}, /* bottom: midpoint 1 */
        {{0, 1, 2}, {2, 3, 4}, {0, 2, 4}}, /* right: midpoint 2 */
        {{0, 1, 3}, {1, 2, 3}, {0, 3, 4}}, /* top: midpoint 3 */
        {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}}, /* left: midpoint 4 */
    };
    for (int t = 0; t < 3; t++)
        if (qtm__mesh_add_triangle(s->pm->m, id[tri[cl->side][t][0]], id[tri[cl->side][t][1]], id[tri[cl->side][t][2]]))
            return qtm_pm_nomem(s->pm);
    return QTM_OK;
}


/* Overlap test for the refinement (qtm__t2_find_overlaps): the cells a construction
 * claims, as at most two half-open rectangles in level-L cell units. The coarse kind
 * is G (2 x 2 cells around y); the shifted kind is G and the ring without its corner
 * cells (those are ordinary leaves, which another construction may take), a cross. */
typedef struct region {
    int64_t lo[2][2], hi[2][2]; /* rectangle r: [lo[r][a], hi[r][a]) per axis a */
    int nr;
} region;

static region region_of(const theorem2 *s, size_t i)
{
    int64_t y[2], c[2];
    region g;
    int coarse = qtm__t2_place(s, i, s->pm->level[i], y, c);
    g.nr = coarse ? 1 : 2;
    for (int r = 0; r < g.nr; r++)
        for (int a = 0; a < 2; a++) {
            int64_t w = coarse ? 1 : (r == a ? 3 : 2);
            g.lo[r][a] = y[a] - w;
            g.hi[r][a] = y[a] + w;
        }
    return g;
}

static int regions_meet(const region *p, const region *q)
{
    for (int r = 0; r < p->nr; r++)
        for (int t = 0; t < q->nr; t++)
            if (p->lo[r][0] < q->hi[t][0] && q->lo[t][0] < p->hi[r][0] && p->lo[r][1] < q->hi[t][1] &&
                q->lo[t][1] < p->hi[r][1])
                return 1;
    return 0;
}

/* Buckets of 8 x 8 cells of one level: a region (at most 6 cells wide) meets at most
 * 2 x 2 of them, and two regions that share a cell share a bucket. */
typedef struct bucket_entry {
    int64_t bx, by;
    uint32_t point;
    int level;
} bucket_entry;

static int cmp_bucket(const void *a, const void *b)
{
    const bucket_entry *x = a, *y = b;
    if (x->level != y->level)
        return x->level < y->level ? -1 : 1;
    if (x->bx != y->bx)
        return x->bx < y->bx ? -1 : 1;
    if (x->by != y->by)
        return x->by < y->by ? -1 : 1;
    return x->point < y->point ? -1 : x->point > y->point;
}

static int64_t floor_div8(int64_t v) { return v >= 0 ? v / 8 : -((-v + 7) / 8); }

long qtm__t2_find_overlaps(const theorem2 *s, uint8_t *hit)
{
    const size_t n = s->pm->n;
    bucket_entry *e = malloc((4 * n + 1) * sizeof *e);
    if (!e)
        return -1;
    size_t k = 0;
    memset(hit, 0, n);
    for (size_t i = 0; i < n; i++) {
        region g = region_of(s, i);
        int64_t lo[2] = {g.lo[0][0], g.lo[0][1]}, hi[2] = {g.hi[0][0], g.hi[0][1]};
        for (int r = 1; r < g.nr; r++)
            for (int a = 0; a < 2; a++) {
                lo[a] = g.lo[r][a] < lo[a] ? g.lo[r][a] : lo[a];
                hi[a] = g.hi[r][a] > hi[a] ? g.hi[r][a] : hi[a];
            }
        for (int64_t bx = floor_div8(lo[0]); bx <= floor_div8(hi[0] - 1); bx++)
            for (int64_t by = floor_div8(lo[1]); by <= floor_div8(hi[1] - 1); by++) {
                e[k].bx = bx;
                e[k].by = by;
                e[k].point = (uint32_t)i;
                e[k].level = s->pm->level[i];
                k++;
            }
    }
    qsort(e, k, sizeof *e, cmp_bucket);
    long marked = 0;
    for (size_t a = 0; a < k;) {
        size_t b = a + 1;
        while (b < k && e[b].level == e[a].level && e[b].bx == e[a].bx && e[b].by == e[a].by)
            b++;
        for (size_t p = a; p + 1 < b; p++) {
            region gp = region_of(s, e[p].point);
            for (size_t q = p + 1; q < b; q++) {
                region gq = region_of(s, e[q].point);
                if (!regions_meet(&gp, &gq))
                    continue;
                marked += !hit[e[p].point] + !hit[e[q].point];
                hit[e[p].point] = hit[e[q].point] = 1;
            }
        }
        a = b;
    }
    free(e);
    return marked;
}

/* Segments, hole points and region points derived from a mesh (poly_domain.h). */
#include "poly_domain.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

void qtm_io_pslg_free(qtm_io_pslg *p)
{
    free(p->seg);
    free(p->mark);
    free(p->holes);
    free(p->regs);
    memset(p, 0, sizeof *p);
}

static double cross(const double *a, const double *b, const double *c)
{
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

/* 1 when P is inside or on a triangle of m, or the segment M-P crosses a segment
 * other than number skip: then P is not known to lie in the face beside it. */
static int blocked(const qtm_mesh *m, const qtm_io_pslg *p, size_t skip, const double *M, const double *P)
{
    for (size_t t = 0; t < m->ne; t++) {
        const double *a = m->coords + 2 * (size_t)m->elems[3 * t], *b = m->coords + 2 * (size_t)m->elems[3 * t + 1],
                     *c = m->coords + 2 * (size_t)m->elems[3 * t + 2];
        if (cross(a, b, P) >= 0 && cross(b, c, P) >= 0 && cross(c, a, P) >= 0)
            return 1;
    }
    for (size_t s = 0; s < p->nseg; s++) {
        if (s == skip)
            continue;
        const double *a = m->coords + 2 * (size_t)p->seg[2 * s], *b = m->coords + 2 * (size_t)p->seg[2 * s + 1];
        double d1 = cross(a, b, M), d2 = cross(a, b, P), d3 = cross(M, P, a), d4 = cross(M, P, b);
        if (((d1 <= 0 && d2 >= 0) || (d1 >= 0 && d2 <= 0)) && ((d3 <= 0 && d4 >= 0) || (d3 >= 0 && d4 <= 0)))
            return 1;
    }
    return 0;
}

/* Hole points: the boundary half-edges (domain on their left) form loops; a clockwise
 * loop bounds a hole, whose point is put just right of the loop's longest edge. */
static int hole_points(const qtm_mesh *m, qtm_io_pslg *p, size_t nbnd)
{
    uint32_t *next = malloc((nbnd ? nbnd : 1) * sizeof *next), *first = malloc((m->nv ? m->nv : 1) * sizeof *first);
    uint8_t *used = calloc(nbnd ? nbnd : 1, 1);
    if (!next || !first || !used)
        goto nomem;
    /* next[e]: a boundary edge starting where e ends (first[v]: one starting at v; a
     * vertex where two loops touch links them into one, which does not change the sign
     * of a hole's area) */
    for (size_t v = 0; v < m->nv; v++)
        first[v] = UINT32_MAX;
    for (size_t e = nbnd; e-- > 0;)
        first[p->seg[2 * e]] = (uint32_t)e;
    for (size_t e = 0; e < nbnd; e++)
        next[e] = first[p->seg[2 * e + 1]];
    for (size_t e0 = 0; e0 < nbnd; e0++) {
        if (used[e0])
            continue;
        double area = 0, best = -1;
        size_t longest = e0;
        for (size_t e = e0; e != UINT32_MAX && !used[e]; e = next[e]) {
            used[e] = 1;
            const double *a = m->coords + 2 * (size_t)p->seg[2 * e], *b = m->coords + 2 * (size_t)p->seg[2 * e + 1];
            area += a[0] * b[1] - a[1] * b[0];
            double len = hypot(b[0] - a[0], b[1] - a[1]);
            if (len > best) {
                best = len;
                longest = e;
            }
        }
        if (!(area < 0))
            continue;
        const double *a = m->coords + 2 * (size_t)p->seg[2 * longest], *b = m->coords + 2 * (size_t)p->seg[2 * longest + 1];
        double M[2] = {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])}, n[2] = {(b[1] - a[1]), -(b[0] - a[0])};
        for (double d = 1e-2; d > 1e-12; d /= 8) {
            double P[2] = {M[0] + d * n[0], M[1] + d * n[1]};
            if (blocked(m, p, longest, M, P))
                continue;
            double *h = realloc(p->holes, 2 * (p->nhole + 1) * sizeof *h);
            if (!h)
                goto nomem;
            p->holes = h;
            h[2 * p->nhole] = P[0];
            h[2 * p->nhole + 1] = P[1];
            p->nhole++;
            break;
        }
    }
    free(next);
    free(first);
    free(used);
    return 0;
nomem:
    free(next);
    free(first);
    free(used);
    return -1;
}

/* Region points: one per connected set of triangles with one attribute (across edges
 * that are not segments), at the centroid of its first triangle. */
static int region_points(const qtm_mesh *m, qtm_io_pslg *p, const int64_t *nb)
{
    uint8_t *seen = calloc(m->ne ? m->ne : 1, 1);
    uint32_t *stack = malloc((m->ne ? m->ne : 1) * sizeof *stack);
    if (!seen || !stack) {
        free(seen);
        free(stack);
        return -1;
    }
    for (size_t t0 = 0; t0 < m->ne; t0++) {
        if (seen[t0])
            continue;
        double *r = realloc(p->regs, 4 * (p->nreg + 1) * sizeof *r);
        if (!r) {
            free(seen);
            free(stack);
            return -1;
        }
        p->regs = r;
        r += 4 * p->nreg++;
        const uint32_t *T = m->elems + 3 * t0;
        for (int d = 0; d < 2; d++)
            r[d] = (m->coords[2 * (size_t)T[0] + (size_t)d] + m->coords[2 * (size_t)T[1] + (size_t)d] +
                    m->coords[2 * (size_t)T[2] + (size_t)d]) / 3;
        r[2] = m->elem_attr[t0];
        r[3] = 0;
        size_t top = 0;
        stack[top++] = (uint32_t)t0;
        seen[t0] = 1;
        while (top) {
            uint32_t t = stack[--top];
            for (int i = 0; i < 3; i++) {
                int64_t u = nb[3 * (size_t)t + (size_t)i];
                if (u >= 0 && !seen[u] && m->elem_attr[u] == m->elem_attr[t]) {
                    seen[u] = 1;
                    stack[top++] = (uint32_t)u;
                }
            }
        }
    }
    free(seen);
    free(stack);
    return 0;
}

int qtm_io_derive_pslg(const qtm_mesh *m, qtm_io_pslg *out)
{
    memset(out, 0, sizeof *out);
    if (m->npe != 3 || m->dim != 2)
        return 0;
    int64_t *nb = malloc((m->ne ? 3 * m->ne : 1) * sizeof *nb);
    if (!nb || qtm__mesh_neighbors(m, nb))
        goto nomem;
    size_t nbnd = 0, nint = 0;
    for (size_t j = 0; j < 3 * m->ne; j++) {
        nbnd += nb[j] < 0;
        nint += nb[j] >= 0 && (size_t)nb[j] > j / 3 && m->elem_attr && m->elem_attr[nb[j]] != m->elem_attr[j / 3];
    }
    out->seg = malloc(((nbnd + nint) ? 2 * (nbnd + nint) : 1) * sizeof *out->seg);
    out->mark = malloc(((nbnd + nint) ? nbnd + nint : 1) * sizeof *out->mark);
    if (!out->seg || !out->mark)
        goto nomem;
    for (int pass = 0; pass < 2; pass++)
        for (size_t t = 0; t < m->ne; t++)
            for (int i = 0; i < 3; i++) {
                int64_t u = nb[3 * t + (size_t)i];
                int take = pass == 0 ? u < 0
                                     : u >= 0 && (size_t)u > t && m->elem_attr && m->elem_attr[u] != m->elem_attr[t];
                if (!take)
                    continue;
                out->seg[2 * out->nseg] = m->elems[3 * t + (size_t)(i + 1) % 3];
                out->seg[2 * out->nseg + 1] = m->elems[3 * t + (size_t)(i + 2) % 3];
                out->mark[out->nseg++] = pass == 0 ? 1 : 0;
            }
    if (hole_points(m, out, nbnd) || (m->elem_attr && region_points(m, out, nb)))
        goto nomem;
    free(nb);
    return 0;
nomem:
    free(nb);
    qtm_io_pslg_free(out);
    return -1;
}

/* Vertex attributes of a generated mesh (docs/triangle-conventions.md):
 *  - an input vertex keeps its attributes (merged duplicates: the first point's);
 *  - a Steiner vertex on a segment subdivided between two input vertices A and B gets
 *    (1 - t) attr(A) + t attr(B), t its position along AB (as Triangle does for
 *    vertices it inserts on segments);
 *  - every other Steiner vertex gets the discrete harmonic interpolation of those
 *    values: each is the mean of its mesh neighbours (each neighbour counted once per
 *    triangle at the edge). It is computed by Gauss-Seidel sweeps started from a
 *    breadth-first guess, so the values stay within the range of the input's; the
 *    sweeps stop when no value moves by more than 1e-12 of that range, or after a
 *    budget of about 2e8 neighbour visits (the result is then close, not exact).
 *    Triangle interpolates in the triangle a vertex is inserted into; a quadtree
 *    mesher inserts no vertex into a triangle of input vertices, hence this rule.
 *  - a vertex with no path to a vertex with values gets 0. */
#include "core.h"
#include "util/grow.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct va_state {
    qtm_mesh *m;
    size_t k;
    double *va;         /* nv*k */
    uint8_t *fixed;     /* 1 input vertex, 2 on a segment, 0 interpolated */
} va_state;

static void input_values(va_state *s, const qtm_input *in)
{
    qtm_mesh *m = s->m;
    size_t nin = m->input_map ? m->n_input_raw : m->n_input;
    if (nin > in->npt_attr)
        nin = in->npt_attr;
    for (size_t i = nin; i-- > 0;) {
        uint32_t v = m->input_map ? m->input_map[i] : (uint32_t)i;
        if (v >= m->nv)
            continue;
        memcpy(s->va + s->k * v, in->pt_attr + s->k * i, s->k * sizeof *s->va);
        s->fixed[v] = 1;
    }
}

/* Segment chains: walks from an input vertex along segment edges through Steiner
 * vertices of segment degree 2 to the next input vertex, and interpolates. */
static int segment_values(va_state *s)
{
    qtm_mesh *m = s->m;
    uint32_t *deg = calloc(m->nv ? m->nv : 1, sizeof *deg), *nb = malloc((m->nv ? m->nv : 1) * 2 * sizeof *nb);
    uint32_t *chain = NULL;
    size_t ccap = 0;
    if (!deg || !nb)
        goto nomem;
    for (size_t i = 0; i < m->nedges; i++)
        for (int e = 0; e < 2; e++) {
            uint32_t v = m->edges[2 * i + (size_t)e], w = m->edges[2 * i + (size_t)(1 - e)];
            if (deg[v] < 2)
                nb[2 * (size_t)v + deg[v]] = w;
            deg[v]++;
        }
    for (size_t i = 0; i < 2 * m->nedges; i++) {
        uint32_t a = m->edges[i], prev = a, cur = m->edges[i ^ 1];
        if (s->fixed[a] != 1)
            continue;
        size_t n = 0;
        /* a chain ends at a vertex with values, a junction or an end, or a vertex of
         * the mesher's own input (a box corner) */
        while (!s->fixed[cur] && deg[cur] == 2 && cur >= m->n_input && n <= m->nv) {
            if (qtm__grow((void **)&chain, &ccap, n + 1, sizeof *chain, 64))
                goto nomem;
            chain[n++] = cur;
            uint32_t next = nb[2 * (size_t)cur] == prev ? nb[2 * (size_t)cur + 1] : nb[2 * (size_t)cur];
            prev = cur;
            cur = next;
        }
        if (n == 0 || s->fixed[cur] != 1 || cur == a)
            continue;
        const double *A = m->coords + 2 * (size_t)a, *B = m->coords + 2 * (size_t)cur;
        double dx = B[0] - A[0], dy = B[1] - A[1], L2 = dx * dx + dy * dy;
        for (size_t j = 0; j < n; j++) {
            const double *P = m->coords + 2 * (size_t)chain[j];
            double t = L2 > 0 ? ((P[0] - A[0]) * dx + (P[1] - A[1]) * dy) / L2 : 0.5;
            t = fmin(1.0, fmax(0.0, t));
            for (size_t c = 0; c < s->k; c++)
                s->va[s->k * chain[j] + c] = (1 - t) * s->va[s->k * a + c] + t * s->va[s->k * cur + c];
            s->fixed[chain[j]] = 2;
        }
    }
    free(deg);
    free(nb);
    free(chain);
    return 0;
nomem:
    free(deg);
    free(nb);
    free(chain);
    return -1;
}

/* The harmonic interpolation of the remaining vertices. */
static int harmonic_values(va_state *s)
{
    qtm_mesh *m = s->m;
    size_t nv = m->nv, k = s->k, na = 6 * m->ne;
    size_t *off = calloc(nv + 1, sizeof *off);
    uint32_t *adj = malloc((na ? na : 1) * sizeof *adj), *order = malloc((nv ? nv : 1) * sizeof *order);
    uint8_t *has = malloc(nv ? nv : 1);
    if (!off || !adj || !order || !has) {
        free(off);
        free(adj);
        free(order);
        free(has);
        return -1;
    }
    for (size_t j = 0; j < 3 * m->ne; j++) {
        off[m->elems[j] + 1] += 2; /* each corner has two neighbours in its triangle */
    }
    for (size_t v = 0; v < nv; v++)
        off[v + 1] += off[v];
    for (size_t t = 0; t < m->ne; t++)
        for (int i = 0; i < 3; i++) {
            uint32_t v = m->elems[3 * t + (size_t)i];
            adj[off[v]++] = m->elems[3 * t + (size_t)(i + 1) % 3];
            adj[off[v]++] = m->elems[3 * t + (size_t)(i + 2) % 3];
        }
    for (size_t v = nv; v > 0; v--)
        off[v] = off[v - 1];
    off[0] = 0;
    /* breadth-first from the vertices with values: each new vertex starts as the mean
     * of its neighbours that have values */
    size_t head = 0, tail = 0;
    double lo = INFINITY, hi = -INFINITY;
    for (size_t v = 0; v < nv; v++) {
        has[v] = s->fixed[v] != 0;
        if (has[v]) {
            order[tail++] = (uint32_t)v;
            for (size_t c = 0; c < k; c++) {
                lo = fmin(lo, s->va[k * v + c]);
                hi = fmax(hi, s->va[k * v + c]);
            }
        }
    }
    size_t nfixed = tail;
    while (head < tail) {
        uint32_t v = order[head++];
        for (size_t j = off[v]; j < off[v + 1]; j++) {
            uint32_t w = adj[j];
            if (has[w])
                continue;
            size_t cnt = 0;
            double *row = s->va + k * w;
            for (size_t q = off[w]; q < off[w + 1]; q++)
                if (has[adj[q]]) {
                    for (size_t c = 0; c < k; c++)
                        row[c] += s->va[k * adj[q] + c];
                    cnt++;
                }
            for (size_t c = 0; c < k; c++)
                row[c] /= (double)cnt;
            has[w] = 1;
            order[tail++] = w;
        }
    }
    /* Gauss-Seidel sweeps over the interpolated vertices, in that order */
    double tol = 1e-12 * (hi > lo ? hi - lo : 1.0);
    size_t work = (na + 1) * k, sweeps = (size_t)2e8 / work;
    if (sweeps > 10000)
        sweeps = 10000;
    if (sweeps < 20)
        sweeps = 20;
    for (size_t it = 0; it < sweeps && tail > nfixed; it++) {
        double moved = 0;
        for (size_t q = nfixed; q < tail; q++) {
            uint32_t w = order[q];
            double *row = s->va + k * w;
            double n = (double)(off[w + 1] - off[w]);
            for (size_t c = 0; c < k; c++) {
                double sum = 0;
                for (size_t j = off[w]; j < off[w + 1]; j++)
                    sum += s->va[k * adj[j] + c];
                double nvl = sum / n;
                moved = fmax(moved, fabs(nvl - row[c]));
                row[c] = nvl;
            }
        }
        if (!(moved > tol))
            break;
    }
    free(off);
    free(adj);
    free(order);
    free(has);
    return 0;
}

qtm_status qtm__mesh_vertex_attributes(qtm_context *ctx, qtm_mesh *m, const qtm_input *in)
{
    free(m->vert_attr);
    m->vert_attr = NULL;
    m->nvattr = 0;
    if (!in->nattr || !in->pt_attr)
        return QTM_OK;
    va_state s = {m, in->nattr, calloc(m->nv ? m->nv * in->nattr : 1, sizeof(double)),
                  calloc(m->nv ? m->nv : 1, 1)};
    if (!s.va || !s.fixed || (input_values(&s, in), segment_values(&s)) || harmonic_values(&s)) {
        free(s.va);
        free(s.fixed);
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory interpolating the vertex attributes");
    }
    free(s.fixed);
    m->vert_attr = s.va;
    m->nvattr = in->nattr;
    return QTM_OK;
}

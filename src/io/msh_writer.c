/* Gmsh MSH 4.1 ASCII writer: triangles (or tetrahedra) in one surface (volume) entity
 * per region, and the segment edges (m->edges) as line elements in one curve entity
 * per edge marker, each entity its own physical group (docs/output-formats.md). */
#include "mesh_writer.h"
#include "outbuf.h"
#include "region_tags.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int cmp_i32(const void *a, const void *b)
{
    int32_t x = *(const int32_t *)a, y = *(const int32_t *)b;
    return (x > y) - (x < y);
}

static void put_u(qtm_outbuf *ob, uint64_t v, char end)
{
    char *p = qtm_io_out_reserve(ob, 24);
    p = qtm_io_fmt_u64(p, v);
    *p++ = end;
    qtm_io_out_advance(ob, p);
}

static void put_i(qtm_outbuf *ob, int64_t v, char end)
{
    char *p = qtm_io_out_reserve(ob, 24);
    p = qtm_io_fmt_i64(p, v);
    *p++ = end;
    qtm_io_out_advance(ob, p);
}

static void put_d(qtm_outbuf *ob, double v, char end)
{
    char *p = qtm_io_out_reserve(ob, 40);
    p = qtm_io_fmt_double(p, v);
    *p++ = end;
    qtm_io_out_advance(ob, p);
}

/* The segment edges grouped by marker: ncurve distinct markers (sorted) in mark[], the
 * edges of curve c are order[start[c] .. start[c + 1]). A missing marker array counts
 * as marker 1 (as in .edge output). Returns 0, or -1 out of memory. */
typedef struct curves {
    size_t n;
    int32_t *mark;
    uint32_t *order;
    size_t *start;
} curves;

static int32_t edge_mark(const qtm_mesh *m, size_t i)
{
    return m->edge_marker ? m->edge_marker[i] : 1;
}

static int group_edges(const qtm_mesh *m, curves *cv)
{
    if (!m->nedges || m->dim != 2)
        return 0;
    cv->mark = malloc(m->nedges * sizeof *cv->mark);
    cv->order = malloc(m->nedges * sizeof *cv->order);
    if (!cv->mark || !cv->order)
        return -1;
    for (size_t i = 0; i < m->nedges; i++)
        cv->mark[i] = edge_mark(m, i);
    qsort(cv->mark, m->nedges, sizeof *cv->mark, cmp_i32);
    for (size_t i = 0; i < m->nedges; i++)
        if (i == 0 || cv->mark[i] != cv->mark[cv->n - 1])
            cv->mark[cv->n++] = cv->mark[i];
    cv->start = calloc(cv->n + 1, sizeof *cv->start);
    if (!cv->start)
        return -1;
    for (size_t i = 0; i < m->nedges; i++) { /* counting sort: edges keep their order */
        int32_t v = edge_mark(m, i);
        int32_t *c = bsearch(&v, cv->mark, cv->n, sizeof v, cmp_i32);
        cv->start[(size_t)(c - cv->mark) + 1]++;
    }
    for (size_t c = 0; c < cv->n; c++)
        cv->start[c + 1] += cv->start[c];
    for (size_t i = 0; i < m->nedges; i++) {
        int32_t v = edge_mark(m, i);
        int32_t *c = bsearch(&v, cv->mark, cv->n, sizeof v, cmp_i32);
        cv->order[cv->start[(size_t)(c - cv->mark)]++] = (uint32_t)i;
    }
    for (size_t c = cv->n; c > 0; c--) /* the fill moved each start to the next one */
        cv->start[c] = cv->start[c - 1];
    cv->start[0] = 0;
    return 0;
}

/* The name the input .msh gave physical group (dim, tag), or NULL. */
static const char *input_name(const qtm_mesh *m, int dim, int32_t tag)
{
    for (size_t i = 0; i < m->nnames; i++)
        if (m->names[i].dim == dim && m->names[i].tag == tag)
            return m->names[i].name;
    return NULL;
}

/* One $PhysicalNames line: the input's name if any, else "WHAT VALUE". */
static void put_name(qtm_outbuf *ob, const qtm_mesh *m, int dim, long long tag, int32_t value,
                     const char *what)
{
    char line[320];
    const char *nm = input_name(m, dim, value);
    if (nm)
        snprintf(line, sizeof line, "%d %lld \"%s\"\n", dim, tag, nm);
    else
        snprintf(line, sizeof line, "%d %lld \"%s %ld\"\n", dim, tag, what, (long)value);
    qtm_io_out_str(ob, line);
}

static void free_curves(curves *cv)
{
    free(cv->mark);
    free(cv->order);
    free(cv->start);
}

qtm_status qtm_io_write_msh(qtm_context *ctx, const qtm_mesh *m, const char *path)
{
    if (!((m->dim == 2 && m->npe == 3) || (m->dim == 3 && m->npe == 4)))
        return qtm__fail(ctx, QTM_ERR_USAGE, "%s: MSH writer needs 2D triangles or 3D "
                                             "tetrahedra", path);
    const int edim = m->dim, type = m->npe == 3 ? 2 : 4, k = m->npe;
    /* one entity per distinct region attribute; its physical tag is the attribute
     * when all are positive integers, else the rank of the value (region_tags.h) */
    qtm_io_regions R;
    size_t nreg = 1;
    uint32_t *order = NULL;
    size_t *start = NULL;
    curves cv = {0, NULL, NULL, NULL};
    if (qtm_io_regions_build(m, 1, &R))
        goto nomem;
    if (R.n) {
        nreg = R.n;
        order = malloc(m->ne * sizeof *order);
        start = calloc(nreg + 1, sizeof *start);
        size_t *fill = malloc(nreg * sizeof *fill);
        if (!order || !start || !fill) {
            free(fill);
            goto nomem;
        }
        for (size_t i = 0; i < m->ne; i++)
            start[R.idx[i] + 1]++;
        for (size_t r = 0; r < nreg; r++)
            start[r + 1] += start[r];
        memcpy(fill, start, nreg * sizeof *fill);
        for (size_t i = 0; i < m->ne; i++)
            order[fill[R.idx[i]]++] = (uint32_t)i;
        free(fill);
    }
    const int regs = R.n > 0;
    if (group_edges(m, &cv))
        goto nomem;
    int curve_is_mark = 1;
    for (size_t c = 0; c < cv.n; c++)
        if (cv.mark[c] <= 0)
            curve_is_mark = 0;
    /* With boundary groups but no regions the triangles still get a physical surface
     * (tag 1 "domain"): Gmsh saves only elements in physical groups once any exist. */
    int domain_phys = !regs && cv.n;

    qtm_outbuf ob;
    qtm_status st = qtm_io_out_open(ctx, path, &ob);
    if (st)
        goto out;
    qtm_io_out_expect(&ob, (unsigned long long)m->nv * 60 + (unsigned long long)m->ne * 40);
    qtm_io_out_str(&ob, "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");
    if (regs || cv.n) {
        qtm_io_out_str(&ob, "$PhysicalNames\n");
        put_u(&ob, cv.n + nreg, '\n'); /* without regions nreg is 1: the "domain" line */
        for (size_t c = 0; c < cv.n; c++)
            put_name(&ob, m, 1, curve_is_mark ? (long long)cv.mark[c] : (long long)c + 1,
                     cv.mark[c], "boundary");
        if (domain_phys)
            qtm_io_out_str(&ob, "2 1 \"domain\"\n");
        for (size_t r = 0; regs && r < nreg; r++) {
            /* the input's name for the group, else one carrying the exact attribute */
            long long tag = qtm_io_region_tag(&R, r);
            const char *nm = R.vals[r] == (double)(int32_t)R.vals[r] ? input_name(m, edim, (int32_t)R.vals[r]) : NULL;
            if (nm) {
                char line[320];
                snprintf(line, sizeof line, "%d %lld \"%s\"\n", edim, tag, nm);
                qtm_io_out_str(&ob, line);
                continue;
            }
            char *p = qtm_io_out_reserve(&ob, 96);
            p = qtm_io_fmt_u64(p, (uint64_t)edim);
            *p++ = ' ';
            p = qtm_io_fmt_i64(p, tag);
            memcpy(p, " \"region ", 9);
            p = qtm_io_fmt_double(p + 9, R.vals[r]);
            memcpy(p, "\"\n", 2);
            qtm_io_out_advance(&ob, p + 2);
        }
        qtm_io_out_str(&ob, "$EndPhysicalNames\n");
    }
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    for (size_t i = 0; i < m->nv; i++)
        for (int d = 0; d < m->dim; d++) {
            double v = m->coords[(size_t)m->dim * i + (size_t)d];
            if (i == 0 || v < lo[d]) lo[d] = v;
            if (i == 0 || v > hi[d]) hi[d] = v;
        }
    qtm_io_out_str(&ob, "$Entities\n0 ");
    put_u(&ob, cv.n, ' ');
    if (edim == 3)
        qtm_io_out_str(&ob, "0 ");
    put_u(&ob, nreg, edim == 2 ? ' ' : '\n');
    if (edim == 2)
        qtm_io_out_str(&ob, "0\n");
    /* curves: the bounding box of the mesh, no bounding points (topology not known) */
    for (size_t c = 0; c < cv.n; c++) {
        put_u(&ob, c + 1, ' ');
        for (int d = 0; d < 3; d++)
            put_d(&ob, lo[d], ' ');
        for (int d = 0; d < 3; d++)
            put_d(&ob, hi[d], ' ');
        qtm_io_out_str(&ob, "1 ");
        put_i(&ob, curve_is_mark ? cv.mark[c] : (int64_t)c + 1, ' ');
        qtm_io_out_str(&ob, "0\n");
    }
    for (size_t r = 0; r < nreg; r++) {
        put_u(&ob, r + 1, ' ');
        for (int d = 0; d < 3; d++)
            put_d(&ob, lo[d], ' ');
        for (int d = 0; d < 3; d++)
            put_d(&ob, hi[d], ' ');
        if (regs) {
            qtm_io_out_str(&ob, "1 ");
            put_i(&ob, qtm_io_region_tag(&R, r), ' ');
        } else {
            qtm_io_out_str(&ob, domain_phys ? "1 1 " : "0 ");
        }
        qtm_io_out_str(&ob, "0\n");
    }
    qtm_io_out_str(&ob, "$EndEntities\n$Nodes\n");
    put_u(&ob, m->nv ? 1 : 0, ' ');
    put_u(&ob, m->nv, ' ');
    put_u(&ob, m->nv ? 1 : 0, ' ');
    put_u(&ob, m->nv, '\n');
    if (m->nv) {
        put_u(&ob, (uint64_t)edim, ' ');
        qtm_io_out_str(&ob, "1 0 ");
        put_u(&ob, m->nv, '\n');
        for (size_t i = 0; i < m->nv; i++)
            put_u(&ob, i + 1, '\n');
        for (size_t i = 0; i < m->nv; i++) {
            char *p = qtm_io_out_reserve(&ob, 120);
            const double *c = m->coords + (size_t)m->dim * i;
            p = qtm_io_fmt_double(p, c[0]);
            *p++ = ' ';
            p = qtm_io_fmt_double(p, c[1]);
            *p++ = ' ';
            if (m->dim == 3) {
                p = qtm_io_fmt_double(p, c[2]);
            } else {
                *p++ = '0';
            }
            *p++ = '\n';
            qtm_io_out_advance(&ob, p);
        }
    }
    qtm_io_out_str(&ob, "$EndNodes\n$Elements\n");
    size_t nblocks = m->ne ? nreg : 0, nel = m->ne + (cv.n ? m->nedges : 0);
    put_u(&ob, nblocks + cv.n, ' ');
    put_u(&ob, nel, ' ');
    put_u(&ob, nel ? 1 : 0, ' ');
    put_u(&ob, nel, '\n');
    uint64_t tag = 1;
    for (size_t r = 0; r < nblocks; r++) {
        size_t b = regs ? start[r] : 0, e = regs ? start[r + 1] : m->ne;
        put_u(&ob, (uint64_t)edim, ' ');
        put_u(&ob, r + 1, ' ');
        put_u(&ob, (uint64_t)type, ' ');
        put_u(&ob, e - b, '\n');
        for (size_t j = b; j < e; j++) {
            size_t t = order ? order[j] : j;
            const uint32_t *v = m->elems + (size_t)k * t;
            char *p = qtm_io_out_reserve(&ob, 24 + 12 * (size_t)k);
            p = qtm_io_fmt_u64(p, tag++);
            for (int c = 0; c < k; c++) {
                *p++ = ' ';
                p = qtm_io_fmt_u64(p, (uint64_t)v[c] + 1);
            }
            *p++ = '\n';
            qtm_io_out_advance(&ob, p);
        }
    }
    /* the segment edges after the triangles, so the triangles keep tags 1..ne */
    for (size_t c = 0; c < cv.n; c++) {
        qtm_io_out_str(&ob, "1 ");
        put_u(&ob, c + 1, ' ');
        qtm_io_out_str(&ob, "1 ");
        put_u(&ob, cv.start[c + 1] - cv.start[c], '\n');
        for (size_t j = cv.start[c]; j < cv.start[c + 1]; j++) {
            const uint32_t *v = m->edges + 2 * (size_t)cv.order[j];
            char *p = qtm_io_out_reserve(&ob, 72);
            p = qtm_io_fmt_u64(p, tag++);
            *p++ = ' ';
            p = qtm_io_fmt_u64(p, (uint64_t)v[0] + 1);
            *p++ = ' ';
            p = qtm_io_fmt_u64(p, (uint64_t)v[1] + 1);
            *p++ = '\n';
            qtm_io_out_advance(&ob, p);
        }
    }
    qtm_io_out_str(&ob, "$EndElements\n");
    st = qtm_io_out_commit(ctx, &ob);
    goto out;
nomem:
    st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory writing %s", path);
out:
    qtm_io_regions_free(&R);
    free_curves(&cv);
    free(order);
    free(start);
    return st;
}

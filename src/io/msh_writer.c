/* Gmsh MSH 4.1 ASCII writer. */
#include "mesh_writer.h"
#include "outbuf.h"
#include "region_tags.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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

    qtm_outbuf ob;
    qtm_status st = qtm_io_out_open(ctx, path, &ob);
    if (st)
        goto out;
    qtm_io_out_expect(&ob, (unsigned long long)m->nv * 60 + (unsigned long long)m->ne * 40);
    qtm_io_out_str(&ob, "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");
    if (regs) {
        qtm_io_out_str(&ob, "$PhysicalNames\n");
        put_u(&ob, nreg, '\n');
        for (size_t r = 0; r < nreg; r++) {
            /* the name carries the exact attribute */
            char *p = qtm_io_out_reserve(&ob, 96);
            p = qtm_io_fmt_u64(p, (uint64_t)edim);
            *p++ = ' ';
            p = qtm_io_fmt_i64(p, qtm_io_region_tag(&R, r));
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
    qtm_io_out_str(&ob, "$Entities\n");
    qtm_io_out_str(&ob, edim == 2 ? "0 0 " : "0 0 0 ");
    put_u(&ob, nreg, edim == 2 ? ' ' : '\n');
    if (edim == 2)
        qtm_io_out_str(&ob, "0\n");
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
            qtm_io_out_str(&ob, "0 ");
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
    size_t nblocks = m->ne ? nreg : 0;
    put_u(&ob, nblocks, ' ');
    put_u(&ob, m->ne, ' ');
    put_u(&ob, m->ne ? 1 : 0, ' ');
    put_u(&ob, m->ne, '\n');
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
    qtm_io_out_str(&ob, "$EndElements\n");
    st = qtm_io_out_commit(ctx, &ob);
    goto out;
nomem:
    st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory writing %s", path);
out:
    qtm_io_regions_free(&R);
    free(order);
    free(start);
    return st;
}

/* Triangle .edge (the mesh's segment edges with their boundary markers) and .poly (the
 * output as a PSLG: every mesh vertex, the segment edges as segments) writers. */
#include "mesh_writer.h"
#include "outbuf.h"
#include <string.h>

static void write_edge_lines(qtm_outbuf *ob, const qtm_mesh *m)
{
    char *p = qtm_io_out_reserve(ob, 64);
    p = qtm_io_fmt_u64(p, m->nedges);
    memcpy(p, " 1\n", 3);
    qtm_io_out_advance(ob, p + 3);
    for (size_t i = 0; i < m->nedges; i++) {
        p = qtm_io_out_reserve(ob, 80);
        p = qtm_io_fmt_u64(p, i + 1);
        *p++ = ' ';
        p = qtm_io_fmt_u64(p, (uint64_t)m->edges[2 * i] + 1);
        *p++ = ' ';
        p = qtm_io_fmt_u64(p, (uint64_t)m->edges[2 * i + 1] + 1);
        *p++ = ' ';
        p = qtm_io_fmt_i64(p, m->edge_marker ? m->edge_marker[i] : 1);
        *p++ = '\n';
        qtm_io_out_advance(ob, p);
    }
}

qtm_status qtm_io_write_edge(qtm_context *ctx, const qtm_mesh *m, const char *path)
{
    qtm_outbuf ob;
    qtm_status st = qtm_io_out_open(ctx, path, &ob);
    if (st)
        return st;
    qtm_io_out_expect(&ob, (unsigned long long)m->nedges * 30);
    write_edge_lines(&ob, m);
    return qtm_io_out_commit(ctx, &ob);
}

qtm_status qtm_io_write_poly(qtm_context *ctx, const qtm_mesh *m, const char *path)
{
    if (m->dim != 2)
        return qtm__fail(ctx, QTM_ERR_USAGE, "%s: .poly output is for 2D meshes", path);
    qtm_outbuf ob;
    qtm_status st = qtm_io_out_open(ctx, path, &ob);
    if (st)
        return st;
    qtm_io_out_expect(&ob, (unsigned long long)m->nv * 45 + (unsigned long long)m->nedges * 30);
    char *p = qtm_io_out_reserve(&ob, 64);
    p = qtm_io_fmt_u64(p, m->nv);
    memcpy(p, " 2 0 0\n", 7);
    qtm_io_out_advance(&ob, p + 7);
    for (size_t i = 0; i < m->nv; i++) {
        p = qtm_io_out_reserve(&ob, 100);
        p = qtm_io_fmt_u64(p, i + 1);
        for (int d = 0; d < 2; d++) {
            *p++ = ' ';
            p = qtm_io_fmt_double(p, m->coords[2 * i + (size_t)d]);
        }
        *p++ = '\n';
        qtm_io_out_advance(&ob, p);
    }
    write_edge_lines(&ob, m);
    p = qtm_io_out_reserve(&ob, 8);
    memcpy(p, "0\n", 2); /* no holes: the segments are the output's own */
    qtm_io_out_advance(&ob, p + 2);
    return qtm_io_out_commit(ctx, &ob);
}

/* VTK XML UnstructuredGrid writer (ASCII). */
#include "mesh_writer.h"
#include "outbuf.h"
#include <stdio.h>
#include <string.h>

qtm_status qtm_io_write_vtu(qtm_context *ctx, const qtm_mesh *m, const char *path)
{
    if (!((m->dim == 2 && m->npe == 3) || (m->dim == 3 && m->npe == 4)))
        return qtm__fail(ctx, QTM_ERR_USAGE, "%s: VTU writer needs 2D triangles or 3D "
                                             "tetrahedra", path);
    qtm_outbuf ob;
    qtm_status st = qtm_io_out_open(ctx, path, &ob);
    if (st)
        return st;
    qtm_io_out_expect(&ob, (unsigned long long)m->nv * 50 + (unsigned long long)m->ne * 40);
    char head[256];
    snprintf(head, sizeof head,
             "<?xml version=\"1.0\"?>\n"
             "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
             "<UnstructuredGrid>\n<Piece NumberOfPoints=\"%zu\" NumberOfCells=\"%zu\">\n",
             m->nv, m->ne);
    qtm_io_out_str(&ob, head);
    qtm_io_out_str(&ob, "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
                        "format=\"ascii\">\n");
    for (size_t i = 0; i < m->nv; i++) {
        char *p = qtm_io_out_reserve(&ob, 120);
        const double *c = m->coords + (size_t)m->dim * i;
        p = qtm_io_fmt_double(p, c[0]);
        *p++ = ' ';
        p = qtm_io_fmt_double(p, c[1]);
        *p++ = ' ';
        if (m->dim == 3)
            p = qtm_io_fmt_double(p, c[2]);
        else
            *p++ = '0';
        *p++ = '\n';
        qtm_io_out_advance(&ob, p);
    }
    qtm_io_out_str(&ob, "</DataArray>\n</Points>\n<Cells>\n"
                        "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
    const int k = m->npe;
    for (size_t t = 0; t < m->ne; t++) {
        char *p = qtm_io_out_reserve(&ob, 16 * (size_t)k);
        const uint32_t *v = m->elems + (size_t)k * t;
        for (int c = 0; c < k; c++) {
            p = qtm_io_fmt_u64(p, v[c]);
            *p++ = c + 1 < k ? ' ' : '\n';
        }
        qtm_io_out_advance(&ob, p);
    }
    qtm_io_out_str(&ob, "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" "
                        "format=\"ascii\">\n");
    for (size_t t = 0; t < m->ne; t++) {
        char *p = qtm_io_out_reserve(&ob, 24);
        p = qtm_io_fmt_u64(p, (uint64_t)(t + 1) * (uint64_t)k);
        *p++ = (t % 16 == 15 || t + 1 == m->ne) ? '\n' : ' ';
        qtm_io_out_advance(&ob, p);
    }
    qtm_io_out_str(&ob, "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" "
                        "format=\"ascii\">\n");
    const char *ty = k == 3 ? "5" : "10";
    for (size_t t = 0; t < m->ne; t++) {
        char *p = qtm_io_out_reserve(&ob, 4);
        size_t n = strlen(ty);
        memcpy(p, ty, n);
        p += n;
        *p++ = (t % 32 == 31 || t + 1 == m->ne) ? '\n' : ' ';
        qtm_io_out_advance(&ob, p);
    }
    qtm_io_out_str(&ob, "</DataArray>\n</Cells>\n");
    if (m->elem_attr) {
        qtm_io_out_str(&ob, "<CellData Scalars=\"region\">\n<DataArray type=\"Float64\" "
                            "Name=\"region\" format=\"ascii\">\n");
        for (size_t t = 0; t < m->ne; t++) {
            char *p = qtm_io_out_reserve(&ob, 40);
            p = qtm_io_fmt_double(p, m->elem_attr[t]);
            *p++ = (t % 16 == 15 || t + 1 == m->ne) ? '\n' : ' ';
            qtm_io_out_advance(&ob, p);
        }
        qtm_io_out_str(&ob, "</DataArray>\n</CellData>\n");
    }
    qtm_io_out_str(&ob, "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
    return qtm_io_out_commit(ctx, &ob);
}

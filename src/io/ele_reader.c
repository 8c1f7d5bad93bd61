/* Triangle .node + .ele mesh reader and the mesh reader dispatch. */
#include "lexer.h"
#include "mesh_reader.h"
#include "node_reader.h"
#include <stdlib.h>
#include <string.h>

int qtm_io_has_ext(const char *path, const char *ext)
{
    size_t n = strlen(path), k = strlen(ext);
    if (n < k)
        return 0;
    for (size_t i = 0; i < k; i++) {
        char a = path[n - k + i], b = ext[i];
        if (a >= 'A' && a <= 'Z')
            a = (char)(a - 'A' + 'a');
        if (a != b)
            return 0;
    }
    return 1;
}

qtm_status qtm_io_read_mesh(qtm_context *ctx, const char *path, qtm_mesh **out)
{
    *out = NULL;
    size_t n = strlen(path);
    if (qtm_io_has_ext(path, ".ele") || qtm_io_has_ext(path, ".node")) {
        size_t k = qtm_io_has_ext(path, ".ele") ? 4 : 5;
        char *base = malloc(n + 1);
        if (!base)
            return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
        memcpy(base, path, n - k);
        base[n - k] = '\0';
        qtm_status st = qtm_io_read_triangle_mesh(ctx, base, out);
        free(base);
        return st;
    }
    if (qtm_io_has_ext(path, ".msh"))
        return qtm_io_read_msh(ctx, path, out);
    if (qtm_io_has_ext(path, ".vtu"))
        return qtm_io_read_vtu(ctx, path, out);
    return qtm__fail(ctx, QTM_ERR_USAGE,
                     "%s: unknown mesh format (expected .ele, .node, .msh or .vtu)", path);
}

static qtm_status read_ele(qtm_lexer *lx, const qtm_io_nodes *nd, qtm_mesh *m)
{
    int r = qtm_io_lex_next_data_line(lx);
    if (r < 0)
        return QTM_ERR_INPUT;
    if (r == 0) {
        lx->line_no++;
        return qtm_io_lex_error(lx, "file is empty (expected the header line "
                                    "'<#triangles> <nodes per triangle> <#attributes>')");
    }
    /* a 3D .node makes this a TetGen .ele of tetrahedra (4 corners, or 10: the
     * corners are used) */
    const int corners = m->npe;
    long long ne, npe = corners, nattr = 0;
    qtm_status st = qtm_io_lex_int(lx, "number of triangles", 0, 9223372036854775807LL, &ne);
    if (st)
        return st;
    if (qtm_io_lex_has_token(lx) &&
        (st = qtm_io_lex_int(lx, "nodes per triangle", -1000000, 1000000, &npe)))
        return st;
    if (corners == 3 && npe != 3 && npe != 6)
        return qtm_io_lex_error(lx, "%lld nodes per triangle: only 3 (or 6, corners used) "
                                    "are supported", npe);
    if (corners == 4 && npe != 4 && npe != 10)
        return qtm_io_lex_error(lx, "%lld nodes per tetrahedron (the .node is 3D): only 4 (or 10, "
                                    "corners used) are supported", npe);
    if (qtm_io_lex_has_token(lx) &&
        (st = qtm_io_lex_int(lx, "number of attributes", 0, 1000, &nattr)))
        return st;
    if ((st = qtm_io_lex_end(lx)))
        return st;
    if (lx->file_size && (unsigned long long)ne > lx->file_size / 8)
        return qtm_io_lex_error(lx, "header claims %lld triangles but the file has only %llu "
                                    "bytes (truncated file or bad count)", ne, lx->file_size);
    if ((unsigned long long)ne > 0x7fffffffULL)
        return qtm__fail(lx->ctx, QTM_ERR_LIMIT, "%s:%llu: %lld triangles is more than "
                         "supported", lx->path, lx->line_no, ne);
    if (qtm__mesh_reserve_elements(m, (size_t)ne))
        return qtm__fail(lx->ctx, QTM_ERR_NOMEM, "out of memory for %lld triangles", ne);
    if (nattr > 0) {
        m->elem_attr = malloc(((size_t)ne ? (size_t)ne : 1) * sizeof *m->elem_attr);
        if (!m->elem_attr)
            return qtm__fail(lx->ctx, QTM_ERR_NOMEM, "out of memory for %lld triangles", ne);
    }
    unsigned char *seen = calloc((size_t)ne ? (size_t)ne : 1, 1);
    if (!seen)
        return qtm__fail(lx->ctx, QTM_ERR_NOMEM, "out of memory for %lld triangles", ne);
    int base = 0;
    unsigned long long header_line = lx->line_no;
    long long lo = nd->base, hi = (long long)nd->n - 1 + nd->base;
    for (size_t i = 0; i < (size_t)ne; i++) {
        if ((st = qtm_io_lex_counted_line(lx, header_line, ne, i, "triangles")))
            goto done;
        long long idx;
        if ((st = qtm_io_lex_int(lx, "triangle index", -9223372036854775807LL,
                                 9223372036854775807LL, &idx)))
            goto done;
        if (i == 0) {
            if (idx != 0 && idx != 1) {
                st = qtm_io_lex_error(lx, "the first triangle index must be 0 or 1, found %lld",
                                      idx);
                goto done;
            }
            base = (int)idx;
        }
        if (idx < base || idx - base >= ne) {
            st = qtm_io_lex_error(lx, "triangle index %lld out of range [%d, %lld]", idx, base,
                                  ne - 1 + base);
            goto done;
        }
        size_t k = (size_t)(idx - base);
        if (seen[k]) {
            st = qtm_io_lex_error(lx, "triangle index %lld appears twice", idx);
            goto done;
        }
        seen[k] = 1;
        for (int c = 0; c < npe; c++) {
            long long v;
            if ((st = qtm_io_lex_int(lx, "vertex number", -9223372036854775807LL,
                                     9223372036854775807LL, &v)))
                goto done;
            if (v < lo || v > hi) {
                st = qtm_io_lex_error(lx, "vertex number %lld is not in the .node file "
                                          "(range [%lld, %lld])", v, lo, hi);
                goto done;
            }
            if (c < corners)
                m->elems[(size_t)corners * k + (size_t)c] = (uint32_t)(v - nd->base);
        }
        for (long long a = 0; a < nattr; a++) {
            double v;
            if ((st = qtm_io_lex_double(lx, "attribute", &v)))
                goto done;
            if (a == 0)
                m->elem_attr[k] = v; /* kept exactly (the first attribute only) */
        }
        if ((st = qtm_io_lex_end(lx)))
            goto done;
    }
    r = qtm_io_lex_next_data_line(lx);
    if (r < 0) {
        st = QTM_ERR_INPUT;
        goto done;
    }
    if (r > 0) {
        st = qtm_io_lex_error(lx, "unexpected data after the last of the %lld triangles "
                                  "(wrong count in the header?)", ne);
        goto done;
    }
    m->ne = (size_t)ne;
    st = QTM_OK;
done:
    free(seen);
    return st;
}

qtm_status qtm_io_read_triangle_mesh(qtm_context *ctx, const char *base, qtm_mesh **out)
{
    *out = NULL;
    size_t n = strlen(base);
    char *path = malloc(n + 6);
    if (!path)
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
    memcpy(path, base, n);
    memcpy(path + n, ".node", 6);
    qtm_lexer lx;
    qtm_io_nodes nd;
    memset(&nd, 0, sizeof nd);
    qtm_mesh *m = NULL;
    qtm_status st = qtm_io_lex_open(ctx, path, 1, &lx);
    if (st)
        goto done;
    st = qtm_io_read_node_section_dim(&lx, 0, 3, &nd);
    if (st == QTM_OK) {
        int r = qtm_io_lex_next_data_line(&lx);
        if (r < 0)
            st = QTM_ERR_INPUT;
        else if (r > 0)
            st = qtm_io_lex_error(&lx, "unexpected data after the last of the %zu points "
                                       "(wrong count in the header?)", nd.n);
    }
    qtm_io_lex_close(&lx);
    if (st)
        goto done;
    m = qtm__mesh_new(nd.dim, nd.dim == 3 ? 4 : 3, 0, 0);
    if (!m) {
        st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
        goto done;
    }
    m->coords = nd.xy; /* hand the arrays over */
    m->nv = m->nv_cap = nd.n;
    m->vert_marker = nd.marker;
    m->vert_attr = nd.attr;
    m->nvattr = nd.attr ? (size_t)nd.nattr : 0;
    nd.xy = NULL;
    nd.marker = NULL;
    nd.attr = NULL;
    memcpy(path + n, ".ele", 5);
    st = qtm_io_lex_open(ctx, path, 1, &lx);
    if (st)
        goto done;
    nd.n = m->nv;
    st = read_ele(&lx, &nd, m);
    qtm_io_lex_close(&lx);
done:
    qtm_io_nodes_free(&nd);
    free(path);
    if (st) {
        qtm_mesh_free(m);
        return st;
    }
    *out = m;
    return QTM_OK;
}

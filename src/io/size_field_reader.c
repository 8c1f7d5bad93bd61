/* qtm_read_size_field: a background mesh BASE.node + BASE.ele whose first vertex
 * attribute is the wanted edge length. Messages name FILE:LINE of the point or
 * triangle at fault (the field's own checks blame an index; its line is kept here). */
#include "lexer.h"
#include "mesh_reader.h"
#include "node_reader.h"
#include "../size/size_field.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct ele_lines {
    size_t nt;
    uint32_t *tri;             /* 3 nt, 0-based */
    unsigned long long *line;  /* nt */
} ele_lines;

static qtm_status read_ele(qtm_lexer *lx, const qtm_io_nodes *nd, ele_lines *e)
{
    int r = qtm_io_lex_next_data_line(lx);
    if (r < 0)
        return QTM_ERR_INPUT;
    if (r == 0) {
        lx->line_no++;
        return qtm_io_lex_error(lx, "file is empty (expected the header line "
                                    "'<#triangles> <nodes per triangle> <#attributes>')");
    }
    long long ne, npe = 3, nattr = 0;
    qtm_status st = qtm_io_lex_int(lx, "number of triangles", 0, 0x7ffffffeLL, &ne);
    if (st == QTM_OK && qtm_io_lex_has_token(lx))
        st = qtm_io_lex_int(lx, "nodes per triangle", -1000000, 1000000, &npe);
    if (st == QTM_OK && npe != 3 && npe != 6)
        st = qtm_io_lex_error(lx, "%lld nodes per triangle: only 3 (or 6, corners used) are supported", npe);
    if (st == QTM_OK && qtm_io_lex_has_token(lx))
        st = qtm_io_lex_int(lx, "number of attributes", 0, 1000, &nattr);
    if (st == QTM_OK)
        st = qtm_io_lex_end(lx);
    if (st == QTM_OK && lx->file_size && (unsigned long long)ne > lx->file_size / 8)
        st = qtm_io_lex_error(lx, "header claims %lld triangles but the file has only %llu bytes", ne,
                              lx->file_size);
    if (st != QTM_OK)
        return st;
    e->nt = (size_t)ne;
    e->tri = malloc(3 * (e->nt ? e->nt : 1) * sizeof *e->tri);
    e->line = malloc((e->nt ? e->nt : 1) * sizeof *e->line);
    unsigned char *seen = calloc(e->nt ? e->nt : 1, 1);
    if (!e->tri || !e->line || !seen) {
        free(seen);
        return qtm__fail(lx->ctx, QTM_ERR_NOMEM, "out of memory for %lld triangles", ne);
    }
    unsigned long long header_line = lx->line_no;
    long long lo = nd->base, hi = (long long)nd->n - 1 + nd->base, base = 0;
    for (size_t i = 0; i < e->nt && st == QTM_OK; i++) {
        long long idx, v;
        if ((st = qtm_io_lex_counted_line(lx, header_line, ne, i, "triangles")) ||
            (st = qtm_io_lex_int(lx, "triangle index", -0x7fffffffLL, 0x7fffffffLL, &idx)))
            break;
        if (i == 0 && idx != 0 && idx != 1) {
            st = qtm_io_lex_error(lx, "the first triangle index must be 0 or 1, found %lld", idx);
            break;
        }
        base = i == 0 ? idx : base;
        if (idx < base || idx - base >= ne || seen[idx - base]) {
            st = qtm_io_lex_error(lx, "triangle index %lld is out of range or repeated", idx);
            break;
        }
        size_t k = (size_t)(idx - base);
        seen[k] = 1;
        e->line[k] = lx->line_no;
        for (long long c = 0; c < npe && st == QTM_OK; c++) {
            if ((st = qtm_io_lex_int(lx, "vertex number", -0x7fffffffffffLL, 0x7fffffffffffLL, &v)))
                break;
            if (v < lo || v > hi)
                st = qtm_io_lex_error(lx, "vertex number %lld is not in the .node file (range [%lld, %lld])", v,
                                      lo, hi);
            else if (c < 3)
                e->tri[3 * k + (size_t)c] = (uint32_t)(v - nd->base);
        }
        for (long long a = 0; a < nattr && st == QTM_OK; a++) {
            double x;
            st = qtm_io_lex_double(lx, "attribute", &x);
        }
        if (st == QTM_OK)
            st = qtm_io_lex_end(lx);
    }
    free(seen);
    if (st == QTM_OK) {
        r = qtm_io_lex_next_data_line(lx);
        if (r < 0)
            st = QTM_ERR_INPUT;
        else if (r > 0)
            st = qtm_io_lex_error(lx, "unexpected data after the last of the %zu triangles", e->nt);
    }
    return st;
}

/* Prefixes the context's message with FILE:LINE (the field's check named an item). */
static void at_line(qtm_context *ctx, const char *path, unsigned long long line)
{
    if (!ctx)
        return;
    char pre[QTM_MSG_LEN];
    int w = snprintf(pre, sizeof pre, "%s:%llu: ", path, line);
    size_t pl = w < 0 ? 0 : (size_t)w < sizeof pre ? (size_t)w : sizeof pre - 1;
    size_t ml = strlen(ctx->msg);
    if (pl + ml >= sizeof ctx->msg)
        ml = sizeof ctx->msg - 1 - pl;
    memmove(ctx->msg + pl, ctx->msg, ml);
    memcpy(ctx->msg, pre, pl);
    ctx->msg[pl + ml] = '\0';
}

qtm_status qtm_read_size_field(qtm_context *ctx, const char *path, qtm_size_field **out)
{
    if (!out || !path)
        return qtm__fail(ctx, QTM_ERR_USAGE, "qtm_read_size_field: %s is NULL", !out ? "out" : "path");
    *out = NULL;
    size_t n = strlen(path), k = qtm_io_has_ext(path, ".node") ? 5 : qtm_io_has_ext(path, ".ele") ? 4 : 0;
    if (!k)
        return qtm__fail(ctx, QTM_ERR_USAGE, "%s: a size field is a Triangle mesh: BASE.node (with BASE.ele)", path);
    char *node = malloc(n + 6), *ele = malloc(n + 6);
    if (!node || !ele) {
        free(node);
        free(ele);
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
    }
    memcpy(node, path, n - k);
    memcpy(ele, path, n - k);
    strcpy(node + n - k, ".node");
    strcpy(ele + n - k, ".ele");
    qtm_io_nodes nd;
    memset(&nd, 0, sizeof nd);
    ele_lines e = {0, NULL, NULL};
    qtm_lexer lx;
    qtm_status st = qtm_io_lex_open(ctx, node, 1, &lx);
    if (st == QTM_OK) {
        st = qtm_io_read_node_section_with_lines(&lx, &nd);
        if (st == QTM_OK && nd.nattr < 1)
            st = qtm__fail(ctx, QTM_ERR_INPUT,
                           "%s:%llu: the points have no attribute: a size field's first point attribute is the "
                           "wanted edge length",
                           node, nd.header_line);
        if (st == QTM_OK) {
            int r = qtm_io_lex_next_data_line(&lx);
            if (r < 0)
                st = QTM_ERR_INPUT;
            else if (r > 0)
                st = qtm_io_lex_error(&lx, "unexpected data after the last of the %zu points", nd.n);
        }
        qtm_io_lex_close(&lx);
    }
    if (st == QTM_OK && (st = qtm_io_lex_open(ctx, ele, 1, &lx)) == QTM_OK) {
        st = read_ele(&lx, &nd, &e);
        qtm_io_lex_close(&lx);
    }
    double *h = st == QTM_OK ? malloc((nd.n ? nd.n : 1) * sizeof *h) : NULL;
    if (st == QTM_OK && !h)
        st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
    if (st == QTM_OK) {
        for (size_t i = 0; i < nd.n; i++)
            h[i] = nd.attr[i * (size_t)nd.nattr];
        int kind;
        size_t bad;
        st = qtm__size_field_build(ctx, nd.n, nd.xy, h, e.nt, e.tri, out, &kind, &bad);
        if (st == QTM_ERR_INPUT && kind == QTM__SF_BAD_VERTEX)
            at_line(ctx, node, nd.line[bad]);
        else if (st == QTM_ERR_INPUT && kind == QTM__SF_BAD_TRIANGLE)
            at_line(ctx, ele, e.line[bad]);
        else if (st == QTM_ERR_INPUT)
            at_line(ctx, ele, 1);
    }
    free(h);
    free(e.tri);
    free(e.line);
    qtm_io_nodes_free(&nd);
    free(node);
    free(ele);
    return st;
}

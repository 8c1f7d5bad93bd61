/* Triangle .poly reader. Sections, in order:
 *   <#vertices> <dim=2> <#attributes> <#markers 0|1>
 *   <index> <x> <y> [attributes...] [marker]            (#vertices lines)
 *   <#segments> [<#markers 0|1>]
 *   <index> <endpoint> <endpoint> [marker]              (#segments lines)
 *   <#holes>
 *   <index> <x> <y>                                     (#holes lines)
 *   [<#regions>                                         (optional section)
 *    <index> <x> <y> <attribute> [<max area>]]          (#regions lines)
 * '#' starts a comment; blank lines are skipped. The vertex section is the .node
 * format and is read by the .node reader (node_reader.h): the first vertex index
 * (0 or 1) decides the numbering, as in Triangle. Segments, holes and regions are
 * numbered the same way among themselves (first index 0 or 1, any order, no index
 * twice); they are stored in index order. */
#include "poly_reader.h"
#include "lexer.h"
#include "node_reader.h"
#include "../pslg/input_pslg.h"
#include <stdlib.h>
#include <string.h>

/* Moves to the next data line; at the end of the file reports a truncated file. */
static qtm_status need_line(qtm_lexer *lx, const char *what)
{
    int r = qtm_io_lex_next_data_line(lx);
    if (r < 0)
        return QTM_ERR_INPUT; /* recorded by the lexer */
    if (r == 0) {
        lx->line_no++;
        return qtm_io_lex_error(lx, "unexpected end of file while reading %s (truncated "
                                    "file?)", what);
    }
    return QTM_OK;
}

/* "<count> [<#markers>]" header line (the next data line, or the current one when
 * have_line); refuses counts that cannot fit in the file (each item line takes at
 * least min_bytes bytes) before anything is allocated. */
static qtm_status read_header(qtm_lexer *lx, const char *what, int with_markers,
                              unsigned long long min_bytes, int have_line, size_t *n,
                              int *markers)
{
    qtm_status st;
    long long cnt, nm = 0;
    char name[64];
    snprintf(name, sizeof name, "number of %s", what);
    if (!have_line && (st = need_line(lx, name)))
        return st;
    if (qtm_io_lex_has_token(lx) && (lx->pos[0] == '-'))
        return qtm_io_lex_error(lx, "negative %s", name);
    if ((st = qtm_io_lex_int(lx, name, 0, 9223372036854775807LL, &cnt)))
        return st;
    if (with_markers && qtm_io_lex_has_token(lx) &&
        (st = qtm_io_lex_int(lx, "number of boundary markers", 0, 1, &nm)))
        return st;
    if (qtm_io_lex_has_token(lx))
        return qtm_io_lex_error(lx, "the %s header has extra values (expected %s)", what,
                                with_markers ? "'<#items> [<#markers>]'" : "'<#items>'");
    if (lx->file_size && (unsigned long long)cnt > lx->file_size / min_bytes)
        return qtm_io_lex_error(lx, "header claims %lld %s but the file has only %llu "
                                    "bytes: the count is impossible", cnt, what, lx->file_size);
    if ((unsigned long long)cnt >= 0xffffffffULL)
        return qtm__fail(lx->ctx, QTM_ERR_LIMIT, "%s:%llu: %lld %s is more than supported",
                         lx->path, lx->line_no, cnt, what);
    *n = (size_t)cnt;
    if (markers)
        *markers = (int)nm;
    return QTM_OK;
}

/* The item index at the start of a line: the first decides the base; in range and
 * not seen before. Returns the 0-based slot in *k. */
static qtm_status read_index(qtm_lexer *lx, const char *what, size_t i, size_t n, int *base,
                             unsigned char *seen, size_t *k)
{
    char name[64];
    long long idx;
    snprintf(name, sizeof name, "%s index", what);
    qtm_status st = qtm_io_lex_int(lx, name, -9223372036854775807LL, 9223372036854775807LL,
                                   &idx);
    if (st)
        return st;
    if (i == 0) {
        if (idx != 0 && idx != 1)
            return qtm_io_lex_error(lx, "the first %s index must be 0 or 1, found %lld", what,
                                    idx);
        *base = (int)idx;
    }
    if (idx < *base || idx - *base >= (long long)n)
        return qtm_io_lex_error(lx, "%s index %lld out of range [%d, %lld]", what, idx, *base,
                                (long long)n - 1 + *base);
    *k = (size_t)(idx - *base);
    if (seen[*k])
        return qtm_io_lex_error(lx, "%s index %lld appears twice", what, idx);
    seen[*k] = 1;
    return QTM_OK;
}

/* BASE.node for BASE.poly (PATH.node when the name does not end in .poly). */
static char *node_path(const char *poly)
{
    size_t len = strlen(poly);
    if (len >= 5 && strcmp(poly + len - 5, ".poly") == 0)
        len -= 5;
    char *p = malloc(len + 6);
    if (!p)
        return NULL;
    memcpy(p, poly, len);
    memcpy(p + len, ".node", 6);
    return p;
}

static qtm_status read_node_file(qtm_lexer *poly, qtm_io_nodes *nd)
{
    char *np = node_path(poly->path);
    if (!np)
        return qtm__fail(poly->ctx, QTM_ERR_NOMEM, "out of memory");
    qtm_lexer lx;
    qtm_status st = qtm_io_lex_open(poly->ctx, np, 1, &lx);
    if (st) {
        char why[QTM_MSG_LEN];
        snprintf(why, sizeof why, "%s", qtm_context_message(poly->ctx));
        st = qtm_io_lex_error(poly, "the vertex count is 0, so the vertices must be in %s, "
                                    "which cannot be opened (%s)", np, why);
        free(np);
        return st;
    }
    st = qtm_io_read_node_section(&lx, 0, nd);
    if (!st) {
        int r = qtm_io_lex_next_data_line(&lx);
        if (r < 0)
            st = QTM_ERR_INPUT;
        else if (r > 0)
            st = qtm_io_lex_error(&lx, "unexpected data after the last of the %zu vertices "
                                       "(wrong count in the header?)", nd->n);
        if (st)
            qtm_io_nodes_free(nd);
    }
    qtm_io_lex_close(&lx);
    free(np);
    return st;
}

typedef struct sections {
    size_t nseg, nhole, nreg;
    uint32_t *seg, *seg_line, *hole_line, *reg_line;
    int32_t *seg_mark;
    double *holes, *reg_xy, *reg_attr, *reg_area;
    unsigned char *seen;
} sections;

static void sections_free(sections *s)
{
    free(s->seg);
    free(s->seg_line);
    free(s->hole_line);
    free(s->reg_line);
    free(s->seg_mark);
    free(s->holes);
    free(s->reg_xy);
    free(s->reg_attr);
    free(s->reg_area);
    free(s->seen);
}

/* A fresh "seen" array for n items. */
static qtm_status new_seen(qtm_lexer *lx, sections *s, size_t n)
{
    free(s->seen);
    s->seen = calloc(n ? n : 1, 1);
    return s->seen ? QTM_OK : qtm__fail(lx->ctx, QTM_ERR_NOMEM, "out of memory");
}

static qtm_status read_segments(qtm_lexer *lx, const qtm_io_nodes *nd, sections *s)
{
    int nmark = 0, base = 0;
    qtm_status st = read_header(lx, "segments", 1, 6, 0, &s->nseg, &nmark);
    if (st)
        return st;
    size_t n = s->nseg ? s->nseg : 1;
    s->seg = malloc(2 * n * sizeof *s->seg);
    s->seg_mark = calloc(n, sizeof *s->seg_mark);
    s->seg_line = malloc(n * sizeof *s->seg_line);
    if (!s->seg || !s->seg_mark || !s->seg_line || new_seen(lx, s, s->nseg))
        return qtm__fail(lx->ctx, QTM_ERR_NOMEM, "out of memory for %zu segments", s->nseg);
    long long lo = nd->base, hi = (long long)nd->n - 1 + nd->base;
    for (size_t i = 0; i < s->nseg; i++) {
        size_t k;
        long long e0, e1, m = 0;
        if ((st = need_line(lx, "the segments")) ||
            (st = read_index(lx, "segment", i, s->nseg, &base, s->seen, &k)) ||
            (st = qtm_io_lex_int(lx, "endpoint", -9223372036854775807LL,
                                 9223372036854775807LL, &e0)) ||
            (st = qtm_io_lex_int(lx, "endpoint", -9223372036854775807LL,
                                 9223372036854775807LL, &e1)))
            return st;
        if (e0 < lo || e0 > hi || e1 < lo || e1 > hi)
            return qtm_io_lex_error(lx, "segment endpoint %lld is not a vertex (vertices are "
                                        "numbered %lld to %lld)",
                                    (e0 < lo || e0 > hi) ? e0 : e1, lo, hi);
        if (nmark && (st = qtm_io_lex_int(lx, "segment boundary marker", INT32_MIN, INT32_MAX,
                                          &m)))
            return st;
        if ((st = qtm_io_lex_end(lx)))
            return st;
        s->seg[2 * k] = (uint32_t)(e0 - lo);
        s->seg[2 * k + 1] = (uint32_t)(e1 - lo);
        s->seg_mark[k] = (int32_t)m;
        s->seg_line[k] = (uint32_t)lx->line_no;
    }
    return QTM_OK;
}

static qtm_status read_holes(qtm_lexer *lx, sections *s)
{
    int base = 0;
    qtm_status st = read_header(lx, "holes", 0, 6, 0, &s->nhole, NULL);
    if (st)
        return st;
    size_t n = s->nhole ? s->nhole : 1;
    s->holes = malloc(2 * n * sizeof *s->holes);
    s->hole_line = malloc(n * sizeof *s->hole_line);
    if (!s->holes || !s->hole_line || new_seen(lx, s, s->nhole))
        return qtm__fail(lx->ctx, QTM_ERR_NOMEM, "out of memory for %zu holes", s->nhole);
    for (size_t i = 0; i < s->nhole; i++) {
        size_t k;
        if ((st = need_line(lx, "the holes")) ||
            (st = read_index(lx, "hole", i, s->nhole, &base, s->seen, &k)) ||
            (st = qtm_io_lex_double(lx, "hole x", &s->holes[2 * k])) ||
            (st = qtm_io_lex_double(lx, "hole y", &s->holes[2 * k + 1])) ||
            (st = qtm_io_lex_end(lx)))
            return st;
        s->hole_line[k] = (uint32_t)lx->line_no;
    }
    return QTM_OK;
}

/* The optional region section; its header is the current line. */
static qtm_status read_regions(qtm_lexer *lx, sections *s)
{
    int base = 0;
    qtm_status st = read_header(lx, "regions", 0, 8, 1, &s->nreg, NULL);
    if (st)
        return st;
    size_t n = s->nreg ? s->nreg : 1;
    s->reg_xy = malloc(2 * n * sizeof *s->reg_xy);
    s->reg_attr = malloc(n * sizeof *s->reg_attr);
    s->reg_area = malloc(n * sizeof *s->reg_area);
    s->reg_line = malloc(n * sizeof *s->reg_line);
    if (!s->reg_xy || !s->reg_attr || !s->reg_area || !s->reg_line ||
        new_seen(lx, s, s->nreg))
        return qtm__fail(lx->ctx, QTM_ERR_NOMEM, "out of memory for %zu regions", s->nreg);
    for (size_t i = 0; i < s->nreg; i++) {
        size_t k;
        if ((st = need_line(lx, "the regions")) ||
            (st = read_index(lx, "region", i, s->nreg, &base, s->seen, &k)) ||
            (st = qtm_io_lex_double(lx, "region x", &s->reg_xy[2 * k])) ||
            (st = qtm_io_lex_double(lx, "region y", &s->reg_xy[2 * k + 1])) ||
            (st = qtm_io_lex_double(lx, "region attribute", &s->reg_attr[k])))
            return st;
        s->reg_area[k] = -1.0;
        if (qtm_io_lex_has_token(lx) &&
            (st = qtm_io_lex_double(lx, "region maximum area", &s->reg_area[k])))
            return st;
        if ((st = qtm_io_lex_end(lx)))
            return st;
        s->reg_line[k] = (uint32_t)lx->line_no;
    }
    return QTM_OK;
}

qtm_status qtm_io_read_poly(qtm_context *ctx, const char *path, qtm_input **out)
{
    *out = NULL;
    qtm_lexer lx;
    qtm_status st = qtm_io_lex_open(ctx, path, 1, &lx);
    if (st)
        return st;
    qtm_io_nodes nd;
    sections s;
    memset(&nd, 0, sizeof nd);
    memset(&s, 0, sizeof s);
    qtm_input *in = NULL;

    if ((st = qtm_io_read_node_section(&lx, 1, &nd)))
        goto done;
    if (nd.n == 0) {
        qtm_io_nodes_free(&nd);
        if ((st = read_node_file(&lx, &nd)))
            goto done;
    }
    if ((st = read_segments(&lx, &nd, &s)) || (st = read_holes(&lx, &s)))
        goto done;
    int r = qtm_io_lex_next_data_line(&lx);
    if (r < 0) {
        st = QTM_ERR_INPUT;
        goto done;
    }
    if (r > 0) { /* the optional region section */
        if ((st = read_regions(&lx, &s)))
            goto done;
        r = qtm_io_lex_next_data_line(&lx);
        if (r < 0) {
            st = QTM_ERR_INPUT;
            goto done;
        }
        if (r > 0) {
            st = qtm_io_lex_error(&lx, "unexpected data after the last section (wrong "
                                       "count in a header?)");
            goto done;
        }
    }
    if ((st = qtm_input_new(ctx, 2, &in)) || (st = qtm_input_add_points(ctx, in, nd.n, nd.xy)) ||
        (st = qtm_pslg_input_set_point_markers(ctx, in, nd.n, nd.marker)) ||
        (nd.nattr && (st = qtm_input_set_point_attributes(ctx, in, (size_t)nd.nattr, nd.attr))) ||
        (st = qtm_pslg_input_add_segments(ctx, in, s.nseg, s.seg, s.seg_mark, s.seg_line)) ||
        (st = qtm_pslg_input_add_holes(ctx, in, s.nhole, s.holes, s.hole_line)) ||
        (st = qtm_pslg_input_add_regions(ctx, in, s.nreg, s.reg_xy, s.reg_attr, s.reg_area,
                                         s.reg_line)) ||
        (st = qtm_pslg_input_set_source(ctx, in, path)))
        goto done;
    *out = in;
    in = NULL;
done:
    if (in) {
        qtm__input_free_pslg(in);
        qtm_input_free(in);
    }
    qtm_io_nodes_free(&nd);
    sections_free(&s);
    qtm_io_lex_close(&lx);
    return st;
}

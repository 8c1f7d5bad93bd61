/* Triangle .poly reader. Sections, in order:
 *   <#vertices> <dim=2> <#attributes> <#markers 0|1>
 *   <index> <x> <y> [attributes...] [marker]            (#vertices lines)
 *   <#segments> <#markers 0|1>
 *   <index> <endpoint> <endpoint> [marker]              (#segments lines)
 *   <#holes>
 *   <index> <x> <y>                                     (#holes lines)
 *   [<#regions>                                         (optional section)
 *    <index> <x> <y> <attribute> [<max area>]]          (#regions lines)
 * '#' starts a comment; blank lines are skipped. Vertex numbering is 0- or 1-based as
 * decided by the first vertex index (as Triangle does); indices must then be
 * consecutive. Segment, hole and region numbers may each start at 0 or 1 and must be
 * consecutive. */
#include "poly_reader.h"
#include "../pslg/input_pslg.h"
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct reader {
    qtm_context *ctx;
    FILE *f;
    const char *path;
    long long size;     /* file size in bytes, for sanity checks on counts */
    unsigned line;      /* line number of the current line */
    char *buf;
    size_t cap;
    char **tok;
    size_t ntok, tokcap;
    int nomem;
} reader;

static qtm_status rfail(reader *r, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static qtm_status rfail(reader *r, const char *fmt, ...)
{
    char msg[QTM_MSG_LEN];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return qtm__fail(r->ctx, QTM_ERR_INPUT, "%s:%u: %s", r->path, r->line, msg);
}

static int reader_open(reader *r, qtm_context *ctx, const char *path)
{
    memset(r, 0, sizeof *r);
    r->ctx = ctx;
    r->path = path;
    r->f = fopen(path, "rb");
    if (!r->f)
        return -1;
    if (fseek(r->f, 0, SEEK_END) == 0) {
        long s = ftell(r->f);
        r->size = s < 0 ? 0 : s;
        rewind(r->f);
    }
    return 0;
}

static void reader_close(reader *r)
{
    if (r->f)
        fclose(r->f);
    free(r->buf);
    free(r->tok);
    r->f = NULL;
    r->buf = NULL;
    r->tok = NULL;
}

/* Reads the next line with at least one token. Returns 1, 0 at end of file, -1 on a
 * read error or out of memory (r->nomem set). */
static int next_line(reader *r)
{
    for (;;) {
        errno = 0;
        ssize_t len = getline(&r->buf, &r->cap, r->f);
        if (len < 0) {
            if (ferror(r->f) || errno == ENOMEM) {
                r->nomem = errno == ENOMEM;
                return -1;
            }
            return 0;
        }
        r->line++;
        char *hash = memchr(r->buf, '#', (size_t)len);
        if (hash)
            *hash = '\0';
        r->ntok = 0;
        char *p = r->buf;
        for (;;) {
            while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n' || *p == '\v' ||
                   *p == '\f')
                p++;
            if (!*p)
                break;
            if (r->ntok == r->tokcap) {
                size_t nc = r->tokcap ? 2 * r->tokcap : 16;
                char **t = realloc(r->tok, nc * sizeof *t);
                if (!t) {
                    r->nomem = 1;
                    return -1;
                }
                r->tok = t;
                r->tokcap = nc;
            }
            r->tok[r->ntok++] = p;
            while (*p && !(*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n' ||
                           *p == '\v' || *p == '\f'))
                p++;
            if (*p)
                *p++ = '\0';
        }
        if (r->ntok > 0)
            return 1;
    }
}

/* Reads the next line or fails with "unexpected end of file while reading WHAT". */
static qtm_status expect_line(reader *r, const char *what)
{
    int rc = next_line(r);
    if (rc > 0)
        return QTM_OK;
    if (rc < 0 && r->nomem)
        return qtm__fail(r->ctx, QTM_ERR_NOMEM, "%s: out of memory reading line %u",
                         r->path, r->line + 1);
    if (rc < 0)
        return rfail(r, "read error while reading %s", what);
    return rfail(r, "unexpected end of file while reading %s (file truncated?)", what);
}

static int parse_int(const char *s, long long *v)
{
    char *end;
    errno = 0;
    long long x = strtoll(s, &end, 10);
    if (end == s || *end != '\0' || errno == ERANGE)
        return -1;
    *v = x;
    return 0;
}

static qtm_status get_int(reader *r, size_t i, const char *what, long long *v)
{
    if (parse_int(r->tok[i], v))
        return rfail(r, "%s: '%s' is not an integer", what, r->tok[i]);
    return QTM_OK;
}

static qtm_status get_real(reader *r, size_t i, const char *what, double *v)
{
    char *end;
    const char *s = r->tok[i];
    double x = strtod(s, &end);
    if (end == s || *end != '\0')
        return rfail(r, "%s: '%s' is not a number", what, s);
    if (!isfinite(x))
        return rfail(r, "%s: '%s' is not a finite number", what, s);
    *v = x;
    return QTM_OK;
}

static qtm_status expect_ntok(reader *r, size_t lo, size_t hi, const char *what)
{
    if (r->ntok < lo || r->ntok > hi) {
        if (lo == hi)
            return rfail(r, "%s: expected %zu values, found %zu", what, lo, r->ntok);
        return rfail(r, "%s: expected %zu to %zu values, found %zu", what, lo, hi, r->ntok);
    }
    return QTM_OK;
}

/* A count read from a header: non-negative, and small enough that the items could
 * fit in the file (each item line takes at least min_bytes bytes). */
static qtm_status check_count(reader *r, long long n, long long min_bytes, const char *what)
{
    if (n < 0)
        return rfail(r, "negative number of %s (%lld)", what, n);
    if (n > (long long)UINT32_MAX || (r->size > 0 && n > r->size / min_bytes + 1))
        return rfail(r, "number of %s (%lld) is impossible for a file of %lld bytes", what,
                     n, r->size);
    return QTM_OK;
}

/* Consecutive numbering: the first item decides the base (0 or 1). */
static qtm_status check_index(reader *r, long long idx, size_t i, long long *base,
                              const char *what)
{
    if (i == 0) {
        if (idx != 0 && idx != 1)
            return rfail(r, "first %s index is %lld: numbering must start at 0 or 1", what,
                         idx);
        *base = idx;
        return QTM_OK;
    }
    long long want = *base + (long long)i;
    if (idx == want)
        return QTM_OK;
    if (idx < want)
        return rfail(r, "%s index %lld repeats an earlier one (expected %lld)", what, idx,
                     want);
    return rfail(r, "%s index %lld out of sequence (expected %lld)", what, idx, want);
}

typedef struct vsec {
    size_t n;
    double *xy;
    int32_t *mark;
    uint32_t *line;
    long long base;
} vsec;

/* Reads the vertex header (already the current line) and the vertex lines. */
static qtm_status read_vertices(reader *r, vsec *v, int allow_zero)
{
    qtm_status st;
    long long n, dim, nattr = 0, nmark = 0;
    if ((st = expect_ntok(r, 1, 4, "vertex header (#vertices dim #attributes #markers)")))
        return st;
    if ((st = get_int(r, 0, "number of vertices", &n)))
        return st;
    if (r->ntok > 1 && (st = get_int(r, 1, "dimension", &dim)))
        return st;
    if (r->ntok > 1 && dim != 2)
        return rfail(r, "dimension %lld is not supported (must be 2)", dim);
    if (r->ntok > 2 && (st = get_int(r, 2, "number of attributes", &nattr)))
        return st;
    if (r->ntok > 3 && (st = get_int(r, 3, "number of boundary markers", &nmark)))
        return st;
    if (nattr < 0 || nattr > 100000)
        return rfail(r, "bad number of vertex attributes (%lld)", nattr);
    if (nmark != 0 && nmark != 1)
        return rfail(r, "number of boundary markers must be 0 or 1 (found %lld)", nmark);
    if ((st = check_count(r, n, 6 + 2 * nattr, "vertices")))
        return st;
    if (n == 0 && !allow_zero)
        return rfail(r, "the file has no vertices");
    v->n = (size_t)n;
    if (n == 0)
        return QTM_OK;
    v->xy = malloc((size_t)n * 2 * sizeof *v->xy);
    v->mark = malloc((size_t)n * sizeof *v->mark);
    v->line = malloc((size_t)n * sizeof *v->line);
    if (!v->xy || !v->mark || !v->line)
        return qtm__fail(r->ctx, QTM_ERR_NOMEM, "%s: out of memory for %lld vertices",
                         r->path, n);
    size_t want = 3 + (size_t)nattr + (size_t)nmark;
    for (size_t i = 0; i < (size_t)n; i++) {
        long long idx, m = 0;
        if ((st = expect_line(r, "vertices")))
            return st;
        if ((st = expect_ntok(r, want, want, "vertex line")))
            return st;
        if ((st = get_int(r, 0, "vertex index", &idx)) ||
            (st = check_index(r, idx, i, &v->base, "vertex")))
            return st;
        if ((st = get_real(r, 1, "vertex x", &v->xy[2 * i])) ||
            (st = get_real(r, 2, "vertex y", &v->xy[2 * i + 1])))
            return st;
        for (size_t a = 0; a < (size_t)nattr; a++) {
            double dummy;
            if ((st = get_real(r, 3 + a, "vertex attribute", &dummy)))
                return st;
        }
        if (nmark && (st = get_int(r, want - 1, "vertex boundary marker", &m)))
            return st;
        if (m < INT32_MIN || m > INT32_MAX)
            return rfail(r, "boundary marker %lld out of range", m);
        v->mark[i] = (int32_t)m;
        v->line[i] = r->line;
    }
    return QTM_OK;
}

/* BASE.node for BASE.poly (or PATH.node when the name does not end in .poly). */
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

static qtm_status read_node_file(qtm_context *ctx, const reader *pr, vsec *v)
{
    char *np = node_path(pr->path);
    if (!np)
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
    reader r;
    qtm_status st;
    if (reader_open(&r, ctx, np)) {
        st = qtm__fail(ctx, QTM_ERR_INPUT,
                       "%s:%u: the vertex count is 0, so the vertices must be in %s, "
                       "which cannot be opened: %s",
                       pr->path, pr->line, np, strerror(errno));
        free(np);
        return st;
    }
    st = expect_line(&r, "the vertex header");
    if (!st)
        st = read_vertices(&r, v, 0);
    if (!st && next_line(&r) != 0)
        st = rfail(&r, "unexpected content after the last vertex");
    reader_close(&r);
    free(np);
    return st;
}

static void vsec_free(vsec *v)
{
    free(v->xy);
    free(v->mark);
    free(v->line);
}

qtm_status qtm_io_read_poly(qtm_context *ctx, const char *path, qtm_input **out)
{
    *out = NULL;
    reader r;
    if (reader_open(&r, ctx, path))
        return qtm__fail(ctx, QTM_ERR_USAGE, "cannot open %s: %s", path, strerror(errno));
    vsec v;
    memset(&v, 0, sizeof v);
    uint32_t *seg = NULL, *segline = NULL, *hline = NULL, *rline = NULL;
    int32_t *segmark = NULL;
    double *holes = NULL, *reg = NULL, *rattr = NULL, *rarea = NULL;
    size_t nseg = 0, nhole = 0, nreg = 0;
    qtm_input *in = NULL;
    int own_points = 1;
    qtm_status st;

    /* vertices */
    if ((st = expect_line(&r, "the vertex header")) || (st = read_vertices(&r, &v, 1)))
        goto done;
    if (v.n == 0) {
        own_points = 0;
        if ((st = read_node_file(ctx, &r, &v)))
            goto done;
    }

    /* segments */
    long long n, nmark = 0, sbase = 0;
    if ((st = expect_line(&r, "the segment header")) ||
        (st = expect_ntok(&r, 1, 2, "segment header (#segments #markers)")) ||
        (st = get_int(&r, 0, "number of segments", &n)))
        goto done;
    if (r.ntok > 1 && (st = get_int(&r, 1, "number of boundary markers", &nmark)))
        goto done;
    if (nmark != 0 && nmark != 1) {
        st = rfail(&r, "number of boundary markers must be 0 or 1 (found %lld)", nmark);
        goto done;
    }
    if ((st = check_count(&r, n, 6, "segments")))
        goto done;
    nseg = (size_t)n;
    if (nseg) {
        seg = malloc(nseg * 2 * sizeof *seg);
        segmark = malloc(nseg * sizeof *segmark);
        segline = malloc(nseg * sizeof *segline);
        if (!seg || !segmark || !segline) {
            st = qtm__fail(ctx, QTM_ERR_NOMEM, "%s: out of memory for %zu segments", path,
                           nseg);
            goto done;
        }
    }
    for (size_t i = 0; i < nseg; i++) {
        long long idx, e[2], m = 0;
        size_t want = 3 + (size_t)nmark;
        if ((st = expect_line(&r, "segments")))
            goto done;
        if (r.ntok < 3) {
            st = rfail(&r, "segment line: missing endpoint index (expected %zu values, "
                           "found %zu)", want, r.ntok);
            goto done;
        }
        if ((st = expect_ntok(&r, want, want, "segment line")) ||
            (st = get_int(&r, 0, "segment index", &idx)) ||
            (st = check_index(&r, idx, i, &sbase, "segment")) ||
            (st = get_int(&r, 1, "segment endpoint", &e[0])) ||
            (st = get_int(&r, 2, "segment endpoint", &e[1])))
            goto done;
        for (int k = 0; k < 2; k++) {
            if (e[k] < v.base || e[k] >= v.base + (long long)v.n) {
                st = rfail(&r, "segment %lld: endpoint %lld is not a vertex (vertices are "
                               "numbered %lld to %lld)",
                           idx, e[k], v.base, v.base + (long long)v.n - 1);
                goto done;
            }
            seg[2 * i + (size_t)k] = (uint32_t)(e[k] - v.base);
        }
        if (nmark && (st = get_int(&r, 3, "segment boundary marker", &m)))
            goto done;
        if (m < INT32_MIN || m > INT32_MAX) {
            st = rfail(&r, "boundary marker %lld out of range", m);
            goto done;
        }
        segmark[i] = (int32_t)m;
        segline[i] = r.line;
    }

    /* holes */
    long long hbase = 0;
    if ((st = expect_line(&r, "the hole header")) ||
        (st = expect_ntok(&r, 1, 1, "hole header (#holes)")) ||
        (st = get_int(&r, 0, "number of holes", &n)) ||
        (st = check_count(&r, n, 6, "holes")))
        goto done;
    nhole = (size_t)n;
    if (nhole) {
        holes = malloc(nhole * 2 * sizeof *holes);
        hline = malloc(nhole * sizeof *hline);
        if (!holes || !hline) {
            st = qtm__fail(ctx, QTM_ERR_NOMEM, "%s: out of memory for holes", path);
            goto done;
        }
    }
    for (size_t i = 0; i < nhole; i++) {
        long long idx;
        if ((st = expect_line(&r, "holes")) || (st = expect_ntok(&r, 3, 3, "hole line")) ||
            (st = get_int(&r, 0, "hole index", &idx)) ||
            (st = check_index(&r, idx, i, &hbase, "hole")) ||
            (st = get_real(&r, 1, "hole x", &holes[2 * i])) ||
            (st = get_real(&r, 2, "hole y", &holes[2 * i + 1])))
            goto done;
        hline[i] = r.line;
    }

    /* optional regions */
    int rc = next_line(&r);
    if (rc < 0) {
        st = expect_line(&r, "the region header"); /* reports the error */
        goto done;
    }
    if (rc > 0) {
        long long rbase = 0;
        if ((st = expect_ntok(&r, 1, 1, "region header (#regions)")) ||
            (st = get_int(&r, 0, "number of regions", &n)) ||
            (st = check_count(&r, n, 8, "regions")))
            goto done;
        nreg = (size_t)n;
        if (nreg) {
            reg = malloc(nreg * 2 * sizeof *reg);
            rattr = malloc(nreg * sizeof *rattr);
            rarea = malloc(nreg * sizeof *rarea);
            rline = malloc(nreg * sizeof *rline);
            if (!reg || !rattr || !rarea || !rline) {
                st = qtm__fail(ctx, QTM_ERR_NOMEM, "%s: out of memory for regions", path);
                goto done;
            }
        }
        for (size_t i = 0; i < nreg; i++) {
            long long idx;
            if ((st = expect_line(&r, "regions")) ||
                (st = expect_ntok(&r, 4, 5, "region line (index x y attribute [max area])")) ||
                (st = get_int(&r, 0, "region index", &idx)) ||
                (st = check_index(&r, idx, i, &rbase, "region")) ||
                (st = get_real(&r, 1, "region x", &reg[2 * i])) ||
                (st = get_real(&r, 2, "region y", &reg[2 * i + 1])) ||
                (st = get_real(&r, 3, "region attribute", &rattr[i])))
                goto done;
            rarea[i] = -1.0;
            if (r.ntok == 5 && (st = get_real(&r, 4, "region maximum area", &rarea[i])))
                goto done;
            rline[i] = r.line;
        }
        rc = next_line(&r);
        if (rc != 0) {
            st = rc > 0 ? rfail(&r, "unexpected content after the last section")
                        : expect_line(&r, "the end of the file");
            goto done;
        }
    }

    /* build the input */
    if ((st = qtm_input_new(ctx, 2, &in)) || (st = qtm_input_add_points(ctx, in, v.n, v.xy)) ||
        (st = qtm_pslg_input_set_point_info(ctx, in, v.n, v.mark, own_points ? v.line : NULL)) ||
        (st = qtm_pslg_input_add_segments(ctx, in, nseg, seg, segmark, segline)) ||
        (st = qtm_pslg_input_add_holes(ctx, in, nhole, holes, hline)) ||
        (st = qtm_pslg_input_add_regions(ctx, in, nreg, reg, rattr, rarea, rline)) ||
        (st = qtm_pslg_input_set_source(ctx, in, path)))
        goto done;
    *out = in;
    in = NULL;

done:
    if (in) {
        qtm__input_free_pslg(in);
        qtm_input_free(in);
    }
    reader_close(&r);
    vsec_free(&v);
    free(seg);
    free(segmark);
    free(segline);
    free(holes);
    free(hline);
    free(reg);
    free(rattr);
    free(rarea);
    free(rline);
    return st;
}

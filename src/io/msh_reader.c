/* Gmsh MSH 4.1 ASCII reader (see mesh_reader.h). Sections other than $MeshFormat,
 * $PhysicalNames, $Entities, $Nodes and $Elements are skipped. */
#include "lexer.h"
#include "mesh_reader.h"
#include <stdlib.h>
#include <string.h>

#define MAXLL 9223372036854775807LL

typedef struct ent {
    long long tag;
    long long phys; /* first physical tag, or 0 */
} ent;

typedef struct msh {
    qtm_lexer *lx;
    ent *ents[4];
    size_t nents[4];
    /* nodes */
    size_t nn;
    double *xyz;           /* nn*3 */
    long long *tags;       /* nn node tags */
    long long min_tag, max_tag;
    uint32_t *dense;       /* tag - min_tag -> index, or NULL (then sorted) */
    long long *sorted_tag; /* sorted tags with... */
    uint32_t *sorted_idx;  /* ... their indices */
    unsigned long long z_line; /* first line with z != 0 */
    int have_nodes;
    int v2;                /* MSH 2.x (no entity blocks, tags on element lines) */
    /* elements by kind: 0 triangles, 1 tetrahedra, 2 lines (segment edges of a 2D mesh) */
    uint32_t *el[3];
    int32_t *el_phys[3];
    size_t nel[3], cap[3];
    qtm_phys_name *names;  /* $PhysicalNames */
    size_t nnames;
} msh;

static int cmp_ent(const void *a, const void *b)
{
    const ent *x = a, *y = b;
    return (x->tag > y->tag) - (x->tag < y->tag);
}

static long long find_phys(const msh *s, int dim, long long tag)
{
    if (dim < 0 || dim > 3 || !s->nents[dim])
        return 0;
    ent key = {tag, 0};
    const ent *e = bsearch(&key, s->ents[dim], s->nents[dim], sizeof key, cmp_ent);
    return e ? e->phys : 0;
}

static qtm_status need_line(qtm_lexer *lx, const char *what)
{
    int r = qtm_io_lex_next_data_line(lx);
    if (r < 0)
        return QTM_ERR_INPUT;
    if (r == 0) {
        lx->line_no++;
        return qtm_io_lex_error(lx, "unexpected end of file (truncated?) while reading %s", what);
    }
    return QTM_OK;
}

/* Checks that a count is plausible for the file size (each item needs min_bytes). */
static qtm_status plausible(qtm_lexer *lx, long long n, unsigned min_bytes, const char *what)
{
    if (lx->file_size && (unsigned long long)n > lx->file_size / min_bytes)
        return qtm_io_lex_error(lx, "header claims %lld %s but the file has only %llu bytes "
                                    "(truncated file or bad count)", n, what, lx->file_size);
    if ((unsigned long long)n >= 0xffffffffULL)
        return qtm__fail(lx->ctx, QTM_ERR_LIMIT, "%s:%llu: %lld %s is more than supported",
                         lx->path, lx->line_no, n, what);
    return QTM_OK;
}

static qtm_status expect_end(qtm_lexer *lx, const char *name)
{
    qtm_status st = need_line(lx, name);
    if (st)
        return st;
    const char *w = qtm_io_lex_word(lx, "section end");
    char want[64];
    snprintf(want, sizeof want, "$End%s", name + 1);
    if (!w || strcmp(w, want) != 0)
        return qtm_io_lex_error(lx, "expected %s, found '%.40s'", want, w ? w : "");
    return qtm_io_lex_end(lx);
}

static qtm_status read_entities(msh *s)
{
    qtm_lexer *lx = s->lx;
    /* a second section would replace (and leak) the first's tables */
    if (s->ents[0] || s->ents[1] || s->ents[2] || s->ents[3])
        return qtm_io_lex_error(lx, "second $Entities section");
    qtm_status st = need_line(lx, "$Entities");
    if (st)
        return st;
    long long cnt[4];
    static const char *const names[4] = {"points", "curves", "surfaces", "volumes"};
    for (int d = 0; d < 4; d++) {
        if ((st = qtm_io_lex_int(lx, "number of entities", 0, MAXLL, &cnt[d])) ||
            (st = plausible(lx, cnt[d], 8, names[d])))
            return st;
    }
    if ((st = qtm_io_lex_end(lx)))
        return st;
    for (int d = 0; d < 4; d++) {
        s->ents[d] = malloc(((size_t)cnt[d] ? (size_t)cnt[d] : 1) * sizeof(ent));
        if (!s->ents[d])
            return qtm__fail(lx->ctx, QTM_ERR_NOMEM, "out of memory");
        s->nents[d] = (size_t)cnt[d];
        for (long long i = 0; i < cnt[d]; i++) {
            if ((st = need_line(lx, "$Entities")))
                return st;
            long long tag, np, x;
            double v;
            if ((st = qtm_io_lex_int(lx, "entity tag", -MAXLL, MAXLL, &tag)))
                return st;
            for (int k = 0; k < (d == 0 ? 3 : 6); k++)
                if ((st = qtm_io_lex_double(lx, "bounding box coordinate", &v)))
                    return st;
            if ((st = qtm_io_lex_int(lx, "number of physical tags", 0, 1000000, &np)))
                return st;
            s->ents[d][i].tag = tag;
            s->ents[d][i].phys = 0;
            for (long long k = 0; k < np; k++) {
                if ((st = qtm_io_lex_int(lx, "physical tag", -MAXLL, MAXLL, &x)))
                    return st;
                if (k == 0)
                    s->ents[d][i].phys = x;
            }
            if (d > 0) {
                if ((st = qtm_io_lex_int(lx, "number of bounding entities", 0, 100000000, &np)))
                    return st;
                for (long long k = 0; k < np; k++)
                    if ((st = qtm_io_lex_int(lx, "bounding entity tag", -MAXLL, MAXLL, &x)))
                        return st;
            }
            if ((st = qtm_io_lex_end(lx)))
                return st;
        }
        qsort(s->ents[d], s->nents[d], sizeof(ent), cmp_ent);
    }
    return expect_end(lx, "$Entities");
}

static int cmp_tagidx(const void *a, const void *b, const long long *tags)
{
    long long x = tags[*(const uint32_t *)a], y = tags[*(const uint32_t *)b];
    return (x > y) - (x < y);
}

/* Index of node tag t, or UINT32_MAX. */
static uint32_t node_index(const msh *s, long long t)
{
    if (t < s->min_tag || t > s->max_tag)
        return UINT32_MAX;
    if (s->dense)
        return s->dense[t - s->min_tag];
    size_t lo = 0, hi = s->nn;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (s->sorted_tag[mid] < t)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo < s->nn && s->sorted_tag[lo] == t ? s->sorted_idx[lo] : UINT32_MAX;
}

/* Sorted tag -> index map (sparse tags); also rejects repeated tags. */
static qtm_status sort_node_tags(msh *s)
{
    qtm_lexer *lx = s->lx;
    s->sorted_idx = malloc(s->nn * sizeof *s->sorted_idx);
    s->sorted_tag = malloc(s->nn * sizeof *s->sorted_tag);
    if (!s->sorted_idx || !s->sorted_tag)
        return qtm__fail(lx->ctx, QTM_ERR_NOMEM, "out of memory");
    for (size_t i = 0; i < s->nn; i++)
        s->sorted_idx[i] = (uint32_t)i;
    /* insertion-merge free: a simple bottom-up merge sort on indices by tag */
    uint32_t *tmp = malloc(s->nn * sizeof *tmp);
    if (!tmp)
        return qtm__fail(lx->ctx, QTM_ERR_NOMEM, "out of memory");
    for (size_t w = 1; w < s->nn; w *= 2) {
        for (size_t lo = 0; lo < s->nn; lo += 2 * w) {
            size_t mid = lo + w < s->nn ? lo + w : s->nn;
            size_t hi = lo + 2 * w < s->nn ? lo + 2 * w : s->nn;
            size_t i = lo, j = mid, k = lo;
            while (i < mid && j < hi)
                tmp[k++] = cmp_tagidx(&s->sorted_idx[j], &s->sorted_idx[i], s->tags) < 0
                               ? s->sorted_idx[j++]
                               : s->sorted_idx[i++];
            while (i < mid)
                tmp[k++] = s->sorted_idx[i++];
            while (j < hi)
                tmp[k++] = s->sorted_idx[j++];
        }
        memcpy(s->sorted_idx, tmp, s->nn * sizeof *tmp);
    }
    free(tmp);
    for (size_t i = 0; i < s->nn; i++) {
        s->sorted_tag[i] = s->tags[s->sorted_idx[i]];
        if (i > 0 && s->sorted_tag[i] == s->sorted_tag[i - 1])
            return qtm_io_lex_error(lx, "node tag %lld appears twice in $Nodes",
                                    s->sorted_tag[i]);
    }
    return QTM_OK;
}

static qtm_status read_nodes(msh *s)
{
    qtm_lexer *lx = s->lx;
    if (s->have_nodes)
        return qtm_io_lex_error(lx, "second $Nodes section");
    s->have_nodes = 1;
    qtm_status st = need_line(lx, "$Nodes");
    if (st)
        return st;
    long long nb, nn, mint, maxt;
    if ((st = qtm_io_lex_int(lx, "number of entity blocks", 0, MAXLL, &nb)) ||
        (st = qtm_io_lex_int(lx, "number of nodes", 0, MAXLL, &nn)) ||
        (st = qtm_io_lex_int(lx, "minimum node tag", 0, MAXLL, &mint)) ||
        (st = qtm_io_lex_int(lx, "maximum node tag", 0, MAXLL, &maxt)) || (st = qtm_io_lex_end(lx)))
        return st;
    if ((st = plausible(lx, nn, 8, "nodes")) || (st = plausible(lx, nb, 8, "node blocks")))
        return st;
    if (nn > 0 && (mint < 1 || maxt < mint || maxt - mint < nn - 1))
        return qtm_io_lex_error(lx, "node tag range [%lld, %lld] cannot hold %lld nodes", mint,
                                maxt, nn);
    s->nn = (size_t)nn;
    s->min_tag = mint;
    s->max_tag = maxt;
    s->xyz = malloc(((size_t)nn ? (size_t)nn : 1) * 3 * sizeof *s->xyz);
    s->tags = malloc(((size_t)nn ? (size_t)nn : 1) * sizeof *s->tags);
    if (!s->xyz || !s->tags)
        return qtm__fail(lx->ctx, QTM_ERR_NOMEM, "out of memory for %lld nodes", nn);
    int dense = nn > 0 && (unsigned long long)(maxt - mint) < 2ULL * (unsigned long long)nn + 1024;
    if (dense) {
        s->dense = malloc((size_t)(maxt - mint + 1) * sizeof *s->dense);
        if (!s->dense)
            return qtm__fail(lx->ctx, QTM_ERR_NOMEM, "out of memory for %lld nodes", nn);
        memset(s->dense, 0xff, (size_t)(maxt - mint + 1) * sizeof *s->dense);
    }
    size_t done = 0;
    unsigned long long header_line = lx->line_no;
    for (long long b = 0; b < nb; b++) {
        long long edim, etag, par, cnt;
        if ((st = need_line(lx, "$Nodes")) ||
            (st = qtm_io_lex_int(lx, "entity dimension", 0, 3, &edim)) ||
            (st = qtm_io_lex_int(lx, "entity tag", -MAXLL, MAXLL, &etag)) ||
            (st = qtm_io_lex_int(lx, "parametric flag", 0, 1, &par)) ||
            (st = qtm_io_lex_int(lx, "number of nodes in block", 0, MAXLL, &cnt)) ||
            (st = qtm_io_lex_end(lx)))
            return st;
        if ((unsigned long long)cnt > s->nn - done)
            return qtm_io_lex_error(lx, "node blocks hold more than the %zu nodes of the header",
                                    s->nn);
        for (long long i = 0; i < cnt; i++) {
            long long t;
            if ((st = need_line(lx, "node tags")) ||
                (st = qtm_io_lex_int(lx, "node tag", -MAXLL, MAXLL, &t)) || (st = qtm_io_lex_end(lx)))
                return st;
            if (t < mint || t > maxt)
                return qtm_io_lex_error(lx, "node tag %lld out of the range [%lld, %lld] of the "
                                            "header", t, mint, maxt);
            if (dense) {
                if (s->dense[t - mint] != UINT32_MAX)
                    return qtm_io_lex_error(lx, "node tag %lld appears twice", t);
                s->dense[t - mint] = (uint32_t)(done + (size_t)i);
            }
            s->tags[done + (size_t)i] = t;
        }
        for (long long i = 0; i < cnt; i++) {
            double *p = s->xyz + 3 * (done + (size_t)i);
            if ((st = need_line(lx, "node coordinates")) ||
                (st = qtm_io_lex_double(lx, "x coordinate", &p[0])) ||
                (st = qtm_io_lex_double(lx, "y coordinate", &p[1])) ||
                (st = qtm_io_lex_double(lx, "z coordinate", &p[2])))
                return st;
            if (par)
                for (long long k = 0; k < edim; k++) {
                    double u;
                    if ((st = qtm_io_lex_double(lx, "parametric coordinate", &u)))
                        return st;
                }
            if ((st = qtm_io_lex_end(lx)))
                return st;
            if (p[2] != 0.0 && !s->z_line)
                s->z_line = lx->line_no;
        }
        done += (size_t)cnt;
    }
    if (done != s->nn)
        return qtm_io_lex_error(lx, "the node blocks hold %zu nodes, the header (line %llu) says "
                                    "%zu", done, header_line, s->nn);
    if (!dense && s->nn && (st = sort_node_tags(s)))
        return st;
    return expect_end(lx, "$Nodes");
}

static int push_elem(msh *s, int kind, const uint32_t *v, int32_t phys)
{
    int k = kind == 0 ? 3 : kind == 1 ? 4 : 2;
    if (s->nel[kind] == s->cap[kind]) {
        size_t cap = s->cap[kind] ? 2 * s->cap[kind] : 1024;
        uint32_t *e = realloc(s->el[kind], cap * (size_t)k * sizeof *e);
        if (!e)
            return -1;
        s->el[kind] = e;
        int32_t *p = realloc(s->el_phys[kind], cap * sizeof *p);
        if (!p)
            return -1;
        s->el_phys[kind] = p;
        s->cap[kind] = cap;
    }
    memcpy(s->el[kind] + s->nel[kind] * (size_t)k, v, (size_t)k * sizeof *v);
    s->el_phys[kind][s->nel[kind]++] = phys;
    return 0;
}

static qtm_status read_elements(msh *s)
{
    qtm_lexer *lx = s->lx;
    if (!s->have_nodes)
        return qtm_io_lex_error(lx, "$Elements before $Nodes");
    qtm_status st = need_line(lx, "$Elements");
    if (st)
        return st;
    long long nb, ne, mint, maxt;
    if ((st = qtm_io_lex_int(lx, "number of entity blocks", 0, MAXLL, &nb)) ||
        (st = qtm_io_lex_int(lx, "number of elements", 0, MAXLL, &ne)) ||
        (st = qtm_io_lex_int(lx, "minimum element tag", 0, MAXLL, &mint)) ||
        (st = qtm_io_lex_int(lx, "maximum element tag", 0, MAXLL, &maxt)) ||
        (st = qtm_io_lex_end(lx)))
        return st;
    if ((st = plausible(lx, ne, 4, "elements")) || (st = plausible(lx, nb, 8, "element blocks")))
        return st;
    long long total = 0;
    unsigned long long header_line = lx->line_no;
    for (long long b = 0; b < nb; b++) {
        long long edim, etag, type, cnt;
        if ((st = need_line(lx, "$Elements")) ||
            (st = qtm_io_lex_int(lx, "entity dimension", 0, 3, &edim)) ||
            (st = qtm_io_lex_int(lx, "entity tag", -MAXLL, MAXLL, &etag)) ||
            (st = qtm_io_lex_int(lx, "element type", -MAXLL, MAXLL, &type)) ||
            (st = qtm_io_lex_int(lx, "number of elements in block", 0, MAXLL, &cnt)) ||
            (st = qtm_io_lex_end(lx)))
            return st;
        int nper, kind;
        switch (type) {
        case 15: nper = 1; kind = -1; break;
        case 1: nper = 2; kind = 2; break;
        case 2: nper = 3; kind = 0; break;
        case 4: nper = 4; kind = 1; break;
        default:
            return qtm_io_lex_error(lx, "element type %lld is not supported (only points 15, "
                                        "lines 1, triangles 2, tetrahedra 4)", type);
        }
        if (cnt > ne - total)
            return qtm_io_lex_error(lx, "element blocks hold more than the %lld elements of the "
                                        "header", ne);
        total += cnt;
        int32_t phys = (int32_t)find_phys(s, (int)edim, etag);
        for (long long i = 0; i < cnt; i++) {
            long long t, v;
            uint32_t vi[4];
            if ((st = need_line(lx, "elements")) ||
                (st = qtm_io_lex_int(lx, "element tag", -MAXLL, MAXLL, &t)))
                return st;
            for (int c = 0; c < nper; c++) {
                if ((st = qtm_io_lex_int(lx, "node tag", -MAXLL, MAXLL, &v)))
                    return st;
                uint32_t idx = node_index(s, v);
                if (idx == UINT32_MAX)
                    return qtm_io_lex_error(lx, "element %lld uses node tag %lld, which is not "
                                                "in $Nodes", t, v);
                vi[c] = idx;
            }
            if ((st = qtm_io_lex_end(lx)))
                return st;
            if (kind >= 0 && push_elem(s, kind, vi, phys))
                return qtm__fail(lx->ctx, QTM_ERR_NOMEM, "out of memory reading elements");
        }
    }
    if (total != ne)
        return qtm_io_lex_error(lx, "the element blocks hold %lld elements, the header (line "
                                    "%llu) says %lld", total, header_line, ne);
    return expect_end(lx, "$Elements");
}

/* $PhysicalNames (the same in 4.1 and 2.2): lines `dim tag "name"`. */
static qtm_status read_names(msh *s)
{
    qtm_lexer *lx = s->lx;
    if (s->names)
        return qtm_io_lex_error(lx, "second $PhysicalNames section");
    long long n;
    qtm_status st;
    if ((st = need_line(lx, "$PhysicalNames")) ||
        (st = qtm_io_lex_int(lx, "number of physical names", 0, MAXLL, &n)) ||
        (st = qtm_io_lex_end(lx)) || (st = plausible(lx, n, 8, "physical names")))
        return st;
    s->names = calloc((size_t)n ? (size_t)n : 1, sizeof *s->names);
    if (!s->names)
        return qtm__fail(lx->ctx, QTM_ERR_NOMEM, "out of memory");
    for (long long i = 0; i < n; i++) {
        long long dim, tag;
        if ((st = need_line(lx, "$PhysicalNames")) ||
            (st = qtm_io_lex_int(lx, "dimension", 0, 3, &dim)) ||
            (st = qtm_io_lex_int(lx, "physical tag", INT32_MIN, INT32_MAX, &tag)))
            return st;
        char *q = qtm_io_lex_has_token(lx) && *lx->pos == '"' ? strrchr(lx->pos, '"') : NULL;
        if (!q || q == lx->pos)
            return qtm_io_lex_error(lx, "expected a name in double quotes");
        size_t len = (size_t)(q - lx->pos - 1);
        if (len > 255)
            return qtm_io_lex_error(lx, "physical name longer than 255 characters");
        char *name = malloc(len + 1);
        if (!name)
            return qtm__fail(lx->ctx, QTM_ERR_NOMEM, "out of memory");
        memcpy(name, lx->pos + 1, len);
        name[len] = '\0';
        s->names[s->nnames++] = (qtm_phys_name){(int)dim, (int32_t)tag, name};
        lx->pos = q + 1;
        if ((st = qtm_io_lex_end(lx)))
            return st;
    }
    return expect_end(lx, "$PhysicalNames");
}

/* ---- MSH 2.2 --------------------------------------------------------------------- */

/* Builds the tag -> index map after all nodes of a 2.2 file are read. */
static qtm_status build_node_map(msh *s)
{
    qtm_lexer *lx = s->lx;
    if (s->nn == 0)
        return QTM_OK;
    long long mint = s->tags[0], maxt = s->tags[0];
    for (size_t i = 1; i < s->nn; i++) {
        if (s->tags[i] < mint) mint = s->tags[i];
        if (s->tags[i] > maxt) maxt = s->tags[i];
    }
    s->min_tag = mint;
    s->max_tag = maxt;
    if ((unsigned long long)(maxt - mint) < 2ULL * (unsigned long long)s->nn + 1024) {
        s->dense = malloc((size_t)(maxt - mint + 1) * sizeof *s->dense);
        if (!s->dense)
            return qtm__fail(lx->ctx, QTM_ERR_NOMEM, "out of memory");
        memset(s->dense, 0xff, (size_t)(maxt - mint + 1) * sizeof *s->dense);
        for (size_t i = 0; i < s->nn; i++) {
            if (s->dense[s->tags[i] - mint] != UINT32_MAX)
                return qtm_io_lex_error(lx, "node tag %lld appears twice in $Nodes", s->tags[i]);
            s->dense[s->tags[i] - mint] = (uint32_t)i;
        }
        return QTM_OK;
    }
    return sort_node_tags(s);
}

static qtm_status read_nodes22(msh *s)
{
    qtm_lexer *lx = s->lx;
    if (s->have_nodes)
        return qtm_io_lex_error(lx, "second $Nodes section");
    s->have_nodes = 1;
    long long nn;
    qtm_status st;
    if ((st = need_line(lx, "$Nodes")) || (st = qtm_io_lex_int(lx, "number of nodes", 0, MAXLL, &nn)) ||
        (st = qtm_io_lex_end(lx)) || (st = plausible(lx, nn, 8, "nodes")))
        return st;
    s->nn = (size_t)nn;
    s->xyz = malloc(((size_t)nn ? (size_t)nn : 1) * 3 * sizeof *s->xyz);
    s->tags = malloc(((size_t)nn ? (size_t)nn : 1) * sizeof *s->tags);
    if (!s->xyz || !s->tags)
        return qtm__fail(lx->ctx, QTM_ERR_NOMEM, "out of memory for %lld nodes", nn);
    for (size_t i = 0; i < s->nn; i++) {
        double *p = s->xyz + 3 * i;
        if ((st = need_line(lx, "$Nodes")) ||
            (st = qtm_io_lex_int(lx, "node tag", 1, MAXLL, &s->tags[i])) ||
            (st = qtm_io_lex_double(lx, "x coordinate", &p[0])) ||
            (st = qtm_io_lex_double(lx, "y coordinate", &p[1])) ||
            (st = qtm_io_lex_double(lx, "z coordinate", &p[2])) || (st = qtm_io_lex_end(lx)))
            return st;
        if (p[2] != 0.0 && !s->z_line)
            s->z_line = lx->line_no;
    }
    if ((st = expect_end(lx, "$Nodes")))
        return st;
    return build_node_map(s);
}

static qtm_status read_elements22(msh *s)
{
    qtm_lexer *lx = s->lx;
    if (!s->have_nodes)
        return qtm_io_lex_error(lx, "$Elements before $Nodes");
    long long ne;
    qtm_status st;
    if ((st = need_line(lx, "$Elements")) ||
        (st = qtm_io_lex_int(lx, "number of elements", 0, MAXLL, &ne)) ||
        (st = qtm_io_lex_end(lx)) || (st = plausible(lx, ne, 8, "elements")))
        return st;
    for (long long i = 0; i < ne; i++) {
        long long t, type, ntags, tag, v, phys = 0;
        if ((st = need_line(lx, "$Elements")) ||
            (st = qtm_io_lex_int(lx, "element tag", -MAXLL, MAXLL, &t)) ||
            (st = qtm_io_lex_int(lx, "element type", -MAXLL, MAXLL, &type)) ||
            (st = qtm_io_lex_int(lx, "number of tags", 0, 1000, &ntags)))
            return st;
        for (long long k = 0; k < ntags; k++) {
            if ((st = qtm_io_lex_int(lx, "element tag value", -MAXLL, MAXLL, &tag)))
                return st;
            if (k == 0)
                phys = tag;
        }
        int nper, kind;
        switch (type) {
        case 15: nper = 1; kind = -1; break;
        case 1: nper = 2; kind = 2; break;
        case 2: nper = 3; kind = 0; break;
        case 4: nper = 4; kind = 1; break;
        default:
            return qtm_io_lex_error(lx, "element type %lld is not supported (only points 15, "
                                        "lines 1, triangles 2, tetrahedra 4)", type);
        }
        uint32_t vi[4];
        for (int c = 0; c < nper; c++) {
            if ((st = qtm_io_lex_int(lx, "node tag", -MAXLL, MAXLL, &v)))
                return st;
            uint32_t idx = node_index(s, v);
            if (idx == UINT32_MAX)
                return qtm_io_lex_error(lx, "element %lld uses node tag %lld, which is not in "
                                            "$Nodes", t, v);
            vi[c] = idx;
        }
        if ((st = qtm_io_lex_end(lx)))
            return st;
        if (kind >= 0 && push_elem(s, kind, vi, (int32_t)phys))
            return qtm__fail(lx->ctx, QTM_ERR_NOMEM, "out of memory reading elements");
    }
    return expect_end(lx, "$Elements");
}

static qtm_status skip_section(qtm_lexer *lx, const char *name)
{
    char want[80];
    snprintf(want, sizeof want, "$End%.70s", name + 1);
    unsigned long long start = lx->line_no;
    for (;;) {
        int r = qtm_io_lex_next_line(lx);
        if (r < 0)
            return QTM_ERR_INPUT;
        if (r == 0) {
            lx->line_no++;
            return qtm_io_lex_error(lx, "unexpected end of file: section %.40s (line %llu) has "
                                        "no %.40s", name, start, want);
        }
        if (qtm_io_lex_has_token(lx) && strncmp(lx->pos, want, strlen(want)) == 0)
            return QTM_OK;
    }
}

/* The attribute of physical tag `tag` of dimension dim: the exact value in its name
 * when the name is "region <number>" (our writer names each region so, since a tag is
 * an integer), else the tag. */
static double phys_attr(const msh *s, int dim, int32_t tag)
{
    for (size_t i = 0; i < s->nnames; i++) /* few regions: a scan */
        if (s->names[i].dim == dim && s->names[i].tag == tag &&
            strncmp(s->names[i].name, "region ", 7) == 0) {
            char *end;
            double v = qtm_io_parse_double(s->names[i].name + 7, &end);
            if (end != s->names[i].name + 7 && *end == '\0')
                return v;
        }
    return tag;
}

/* 1 when every element is in physical group 1 named "domain": what msh_writer.c
 * writes for a mesh without regions (so Gmsh keeps its elements); it reads back as no
 * regions. */
static int is_domain_only(const msh *s, int dim, const int32_t *phys, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (phys[i] != 1)
            return 0;
    for (size_t i = 0; i < s->nnames; i++)
        if (s->names[i].dim == dim && s->names[i].tag == phys[0])
            return strcmp(s->names[i].name, "domain") == 0;
    return 0;
}

qtm_status qtm_io_read_msh(qtm_context *ctx, const char *path, qtm_mesh **out)
{
    *out = NULL;
    qtm_lexer lx;
    qtm_status st = qtm_io_lex_open(ctx, path, 0, &lx);
    if (st)
        return st;
    msh s;
    memset(&s, 0, sizeof s);
    s.lx = &lx;
    qtm_mesh *m = NULL;
    int have_format = 0, have_elems = 0;
    for (;;) {
        int r = qtm_io_lex_next_data_line(&lx);
        if (r < 0) {
            st = QTM_ERR_INPUT;
            goto done;
        }
        if (r == 0)
            break;
        const char *w = qtm_io_lex_word(&lx, "section name");
        if (!w || w[0] != '$') {
            st = qtm_io_lex_error(&lx, "expected a section name like $Nodes, found '%.40s'",
                                  w ? w : "");
            goto done;
        }
        if (!have_format && strcmp(w, "$MeshFormat") != 0) {
            st = qtm_io_lex_error(&lx, "not a Gmsh file: expected $MeshFormat first");
            goto done;
        }
        if ((st = qtm_io_lex_end(&lx)))
            goto done;
        if (strcmp(w, "$MeshFormat") == 0) {
            if (have_format) {
                st = qtm_io_lex_error(&lx, "second $MeshFormat");
                goto done;
            }
            have_format = 1;
            const char *ver;
            long long ft, ds;
            if ((st = need_line(&lx, "$MeshFormat")))
                goto done;
            ver = qtm_io_lex_word(&lx, "version");
            if (!ver) {
                st = QTM_ERR_INPUT;
                goto done;
            }
            if (strcmp(ver, "2.2") == 0 || strcmp(ver, "2.1") == 0 || strcmp(ver, "2") == 0) {
                s.v2 = 1;
            } else if (strcmp(ver, "4.1") != 0) {
                st = qtm_io_lex_error(&lx, "MSH version %.20s is not supported (only 4.1 and 2.2)",
                                      ver);
                goto done;
            }
            if ((st = qtm_io_lex_int(&lx, "file type", 0, 1, &ft)) ||
                (st = qtm_io_lex_int(&lx, "data size", 1, 16, &ds)) || (st = qtm_io_lex_end(&lx)))
                goto done;
            if (ft != 0) {
                st = qtm_io_lex_error(&lx, "binary MSH files are not supported (only ASCII)");
                goto done;
            }
            if ((st = expect_end(&lx, "$MeshFormat")))
                goto done;
        } else if (strcmp(w, "$PhysicalNames") == 0) {
            if ((st = read_names(&s)))
                goto done;
        } else if (strcmp(w, "$Entities") == 0) {
            if ((st = read_entities(&s)))
                goto done;
        } else if (strcmp(w, "$Nodes") == 0) {
            if ((st = s.v2 ? read_nodes22(&s) : read_nodes(&s)))
                goto done;
        } else if (strcmp(w, "$Elements") == 0) {
            if (have_elems) {
                st = qtm_io_lex_error(&lx, "second $Elements section");
                goto done;
            }
            have_elems = 1;
            if ((st = s.v2 ? read_elements22(&s) : read_elements(&s)))
                goto done;
        } else {
            char name[64];
            snprintf(name, sizeof name, "%.60s", w);
            if ((st = skip_section(&lx, name)))
                goto done;
        }
    }
    if (!have_format || !s.have_nodes || !have_elems) {
        lx.line_no++;
        st = qtm_io_lex_error(&lx, "missing section %s", !have_format ? "$MeshFormat"
                                                         : !s.have_nodes ? "$Nodes"
                                                                         : "$Elements");
        goto done;
    }
    int kind = s.nel[1] > 0 ? 1 : 0;
    if (s.nel[kind] == 0) {
        st = qtm_io_lex_error(&lx, "no triangles or tetrahedra in the file");
        goto done;
    }
    if (kind == 0 && s.z_line) {
        lx.line_no = s.z_line;
        st = qtm_io_lex_error(&lx, "node with z != 0: only planar (z = 0) triangle meshes are "
                                   "supported");
        goto done;
    }
    int dim = kind == 0 ? 2 : 3, npe = kind == 0 ? 3 : 4;
    m = qtm__mesh_new(dim, npe, s.nn, 0);
    if (!m) {
        st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
        goto done;
    }
    for (size_t i = 0; i < s.nn; i++)
        for (int d = 0; d < dim; d++)
            m->coords[(size_t)dim * i + (size_t)d] = s.xyz[3 * i + (size_t)d];
    m->nv = s.nn;
    m->elems = s.el[kind];
    m->ne = m->ne_cap = s.nel[kind];
    s.el[kind] = NULL;
    int any_phys = 0;
    for (size_t i = 0; i < m->ne && !any_phys; i++)
        any_phys = s.el_phys[kind][i] != 0;
    if (any_phys && is_domain_only(&s, dim, s.el_phys[kind], m->ne))
        any_phys = 0;
    if (any_phys) {
        m->elem_attr = malloc((m->ne ? m->ne : 1) * sizeof *m->elem_attr);
        if (!m->elem_attr) {
            st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
            goto done;
        }
        for (size_t i = 0; i < m->ne; i++)
            m->elem_attr[i] = phys_attr(&s, dim, s.el_phys[kind][i]);
    }
    if (kind == 0 && s.nel[2]) { /* lines: segment edges, marker = physical tag (0 none) */
        m->edges = s.el[2];
        m->edge_marker = s.el_phys[2];
        m->nedges = s.nel[2];
        s.el[2] = NULL;
        s.el_phys[2] = NULL;
    }
    m->names = s.names; /* kept for writing the mesh again */
    m->nnames = s.nnames;
    s.names = NULL;
    s.nnames = 0;
    st = QTM_OK;
done:
    qtm_io_lex_close(&lx);
    for (int d = 0; d < 4; d++)
        free(s.ents[d]);
    free(s.xyz);
    free(s.tags);
    free(s.dense);
    free(s.sorted_tag);
    free(s.sorted_idx);
    for (size_t i = 0; i < s.nnames; i++)
        free(s.names[i].name);
    free(s.names);
    for (int k = 0; k < 3; k++) {
        free(s.el[k]);
        free(s.el_phys[k]);
    }
    if (st) {
        qtm_mesh_free(m);
        return st;
    }
    *out = m;
    return QTM_OK;
}

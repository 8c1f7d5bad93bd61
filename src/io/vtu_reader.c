/* VTK XML UnstructuredGrid reader (.vtu; see mesh_reader.h). A small scanner for the
 * tags a .vtu has (no general XML): one <Piece>, its <Points>, the connectivity,
 * offsets and types of <Cells>, and the cell data "region" and "marker" (or meshio's
 * "gmsh:physical" when those are absent). The numbers are read by vtu_data.c and
 * vtu_binary.c. */
#include "mesh_reader.h"
#include "vtu_data.h"
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define MAXATTR 16

typedef struct xtag {
    const char *start; /* its '<' */
    const char *name;
    size_t nlen;
    int closing, self_closing;
    int nattr;
    const char *an[MAXATTR], *av[MAXATTR];
    size_t anl[MAXATTR], avl[MAXATTR];
    const char *end; /* after its '>' */
} xtag;

enum { S_NONE, S_POINTS, S_CELLS, S_CELLDATA, S_POINTDATA, S_OTHER };

typedef struct vtu {
    int have_file, npiece, section;
    const char *piece_tag;
    unsigned long long np, nc;
    qtm_vtu_array points, conn, offs, types, region, marker, phys, vmarker;
} vtu;

static int is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

static int is_name(const xtag *t, const char *name)
{
    return t->nlen == strlen(name) && memcmp(t->name, name, t->nlen) == 0;
}

static const char *attr(const xtag *t, const char *name, size_t *len)
{
    for (int i = 0; i < t->nattr; i++)
        if (t->anl[i] == strlen(name) && memcmp(t->an[i], name, t->anl[i]) == 0) {
            *len = t->avl[i];
            return t->av[i];
        }
    return NULL;
}

static int attr_is(const xtag *t, const char *name, const char *value)
{
    size_t n;
    const char *v = attr(t, name, &n);
    return v && n == strlen(value) && memcmp(v, value, n) == 0;
}

/* Parses the tag at p ('<'). */
static qtm_status parse_tag(const qtm_vtu_file *f, const char *p, xtag *t)
{
    const char *end = f->buf + f->size;
    memset(t, 0, sizeof *t);
    t->start = p++;
    if (p < end && *p == '/') {
        t->closing = 1;
        p++;
    }
    t->name = p;
    while (p < end && !is_space(*p) && *p != '>' && *p != '/')
        p++;
    t->nlen = (size_t)(p - t->name);
    if (!t->nlen)
        return qtm_io_vtu_fail(f, t->start, "malformed tag (no name after '<')");
    for (;;) {
        while (p < end && is_space(*p))
            p++;
        if (p == end)
            return qtm_io_vtu_fail(f, t->start, "tag <%.*s has no '>' (truncated file?)",
                                   (int)(t->nlen < 40 ? t->nlen : 40), t->name);
        if (*p == '<')
            return qtm_io_vtu_fail(f, t->start, "tag <%.*s has no '>'",
                                   (int)(t->nlen < 40 ? t->nlen : 40), t->name);
        if (*p == '>' || (*p == '/' && p + 1 < end && p[1] == '>')) {
            t->self_closing = *p == '/';
            t->end = p + (t->self_closing ? 2 : 1);
            return QTM_OK;
        }
        const char *an = p;
        while (p < end && !is_space(*p) && *p != '=' && *p != '>' && *p != '/')
            p++;
        size_t anl = (size_t)(p - an);
        while (p < end && is_space(*p))
            p++;
        if (!anl || p == end || *p != '=')
            return qtm_io_vtu_fail(f, p < end ? p : t->start, "malformed attribute in <%.*s",
                                   (int)(t->nlen < 40 ? t->nlen : 40), t->name);
        p++;
        while (p < end && is_space(*p))
            p++;
        if (p == end || (*p != '"' && *p != '\''))
            return qtm_io_vtu_fail(f, p < end ? p : t->start, "attribute %.*s: expected a "
                                   "quoted value", (int)(anl < 40 ? anl : 40), an);
        char q = *p++;
        const char *av = p;
        while (p < end && *p != q)
            p++;
        if (p == end)
            return qtm_io_vtu_fail(f, av, "attribute %.*s: unterminated value",
                                   (int)(anl < 40 ? anl : 40), an);
        if (t->nattr < MAXATTR) {
            t->an[t->nattr] = an;
            t->anl[t->nattr] = anl;
            t->av[t->nattr] = av;
            t->avl[t->nattr] = (size_t)(p - av);
            t->nattr++;
        }
        p++;
    }
}

/* An attribute holding a non-negative decimal integer. */
static qtm_status attr_count(const qtm_vtu_file *f, const xtag *t, const char *name, int required,
                             unsigned long long dflt, unsigned long long *out)
{
    size_t n;
    const char *v = attr(t, name, &n);
    *out = dflt;
    if (!v) {
        if (required)
            return qtm_io_vtu_fail(f, t->start, "<%.*s> has no %s", (int)t->nlen, t->name, name);
        return QTM_OK;
    }
    unsigned long long x = 0;
    for (size_t i = 0; i < n; i++) {
        if (v[i] < '0' || v[i] > '9' || x > (~0ULL - 9) / 10)
            return qtm_io_vtu_fail(f, v, "%s=\"%.*s\": expected a count", name,
                                   (int)(n < 40 ? n : 40), v);
        x = x * 10 + (unsigned long long)(v[i] - '0');
    }
    if (!n)
        return qtm_io_vtu_fail(f, v, "%s is empty", name);
    *out = x;
    return QTM_OK;
}

static const char *find(const char *p, const char *end, const char *s)
{
    size_t k = strlen(s);
    for (; p + k <= end; p++)
        if (*p == *s && memcmp(p, s, k) == 0)
            return p;
    return NULL;
}

static qtm_status on_vtkfile(qtm_vtu_file *f, vtu *r, const xtag *t)
{
    size_t n;
    r->have_file = 1;
    const char *ty = attr(t, "type", &n);
    if (!ty || !attr_is(t, "type", "UnstructuredGrid"))
        return qtm_io_vtu_fail(f, t->start, "VTK file of type '%.*s': only UnstructuredGrid "
                               "(.vtu) is supported", ty ? (int)(n < 40 ? n : 40) : 0,
                               ty ? ty : "");
    if (attr(t, "byte_order", &n) && !attr_is(t, "byte_order", "LittleEndian")) {
        if (!attr_is(t, "byte_order", "BigEndian"))
            return qtm_io_vtu_fail(f, t->start, "byte_order must be LittleEndian or BigEndian");
        f->big_endian = 1;
    }
    if (attr(t, "header_type", &n) && !attr_is(t, "header_type", "UInt32")) {
        if (!attr_is(t, "header_type", "UInt64"))
            return qtm_io_vtu_fail(f, t->start, "header_type must be UInt32 or UInt64");
        f->header64 = 1;
    }
    const char *c = attr(t, "compressor", &n);
    if (c && n) /* an error only when a binary array is read */
        snprintf(f->compressor, sizeof f->compressor, "%.*s", (int)(n < 60 ? n : 60), c);
    return QTM_OK;
}

static qtm_status on_dataarray(const qtm_vtu_file *f, vtu *r, const xtag *t)
{
    qtm_vtu_array a;
    memset(&a, 0, sizeof a);
    a.tag = t->start;
    size_t n, nn = 0;
    const char *ty = attr(t, "type", &n);
    if (!ty)
        return qtm_io_vtu_fail(f, t->start, "<DataArray> has no type");
    a.type = qtm_io_vtu_type(ty, n);
    if (a.type < 0)
        return qtm_io_vtu_fail(f, ty, "DataArray type '%.*s' is not supported",
                               (int)(n < 40 ? n : 40), ty);
    unsigned long long nc;
    qtm_status st = attr_count(f, t, "NumberOfComponents", 0, 1, &nc);
    if (st)
        return st;
    a.ncomp = nc > 1000 ? 1001 : (long long)nc;
    const char *fmt = attr(t, "format", &n);
    if (!fmt || attr_is(t, "format", "ascii")) {
        a.format = QTM_VTU_ASCII;
    } else if (attr_is(t, "format", "binary")) {
        a.format = QTM_VTU_BINARY;
    } else if (attr_is(t, "format", "appended")) {
        a.format = QTM_VTU_APPENDED;
        if ((st = attr_count(f, t, "offset", 1, 0, &a.offset)))
            return st;
    } else {
        return qtm_io_vtu_fail(f, fmt, "DataArray format '%.*s' is not supported (ascii, "
                               "binary, appended)", (int)(n < 40 ? n : 40), fmt);
    }
    if (a.format != QTM_VTU_APPENDED) {
        if (t->self_closing)
            return qtm_io_vtu_fail(f, t->start, "inline DataArray without data");
        a.text = t->end;
        a.text_end = find(t->end, f->buf + f->size, "<");
        if (!a.text_end)
            return qtm_io_vtu_fail(f, t->start, "DataArray has no </DataArray> (truncated file?)");
    }
    const char *name = attr(t, "Name", &nn);
    qtm_vtu_array *slot = NULL;
    if (r->section == S_POINTS) {
        slot = &r->points;
    } else if (r->section == S_CELLS) {
        slot = attr_is(t, "Name", "connectivity") ? &r->conn
               : attr_is(t, "Name", "offsets")    ? &r->offs
               : attr_is(t, "Name", "types")      ? &r->types
                                                  : NULL;
    } else if (r->section == S_POINTDATA) {
        slot = attr_is(t, "Name", "marker") ? &r->vmarker : NULL;
    } else if (r->section == S_CELLDATA) {
        slot = attr_is(t, "Name", "region")          ? &r->region
               : attr_is(t, "Name", "marker")        ? &r->marker
               : attr_is(t, "Name", "gmsh:physical") ? &r->phys
                                                     : NULL;
    }
    if (!slot)
        return QTM_OK; /* data we do not use */
    if (slot->tag)
        return qtm_io_vtu_fail(f, t->start, "second DataArray '%.*s' (the first is on line %llu)",
                               name ? (int)(nn < 40 ? nn : 40) : 6, name ? name : "points",
                               qtm_io_vtu_line(f, slot->tag));
    *slot = a;
    return QTM_OK;
}

static qtm_status on_appended(qtm_vtu_file *f, const xtag *t)
{
    const char *end = f->buf + f->size;
    if (attr_is(t, "encoding", "raw"))
        f->appended_raw = 1;
    else if (!attr_is(t, "encoding", "base64"))
        return qtm_io_vtu_fail(f, t->start, "AppendedData encoding must be raw or base64");
    const char *p = t->end;
    while (p < end && is_space(*p))
        p++;
    if (p == end || *p != '_')
        return qtm_io_vtu_fail(f, p < end ? p : t->start, "AppendedData must start with '_'");
    f->appended = p + 1;
    f->appended_tag = t->start;
    /* raw bytes may hold anything: its end is the last </AppendedData> */
    const char *e = NULL;
    for (const char *q = f->appended; (q = find(q, end, "</AppendedData")); q++)
        e = q;
    f->appended_end = e ? e : end;
    return QTM_OK;
}

/* Walks the tags up to <AppendedData> (after it only data and closing tags follow). */
static qtm_status scan(qtm_vtu_file *f, vtu *r)
{
    const char *p = f->buf, *end = f->buf + f->size;
    qtm_status st;
    while ((p = find(p, end, "<"))) {
        if (p + 4 <= end && memcmp(p, "<!--", 4) == 0) {
            const char *q = find(p + 4, end, "-->");
            if (!q)
                return qtm_io_vtu_fail(f, p, "unterminated comment");
            p = q + 3;
            continue;
        }
        if (p + 1 < end && (p[1] == '?' || p[1] == '!')) {
            const char *q = find(p, end, ">");
            if (!q)
                return qtm_io_vtu_fail(f, p, "unterminated <%c", p[1]);
            p = q + 1;
            continue;
        }
        xtag t;
        if ((st = parse_tag(f, p, &t)))
            return st;
        p = t.end;
        if (!r->have_file && !is_name(&t, "VTKFile"))
            return qtm_io_vtu_fail(f, t.start, "not a VTK XML file: expected <VTKFile>, found "
                                   "<%.*s>", (int)(t.nlen < 40 ? t.nlen : 40), t.name);
        if (t.closing) {
            if (is_name(&t, "Points") || is_name(&t, "Cells") || is_name(&t, "CellData") ||
                is_name(&t, "PointData") || is_name(&t, "FieldData"))
                r->section = S_NONE;
            continue;
        }
        if (is_name(&t, "VTKFile")) {
            if (r->have_file)
                return qtm_io_vtu_fail(f, t.start, "second <VTKFile>");
            if ((st = on_vtkfile(f, r, &t)))
                return st;
        } else if (is_name(&t, "Piece")) {
            if (r->npiece++)
                return qtm_io_vtu_fail(f, t.start, "more than one <Piece> is not supported");
            r->piece_tag = t.start;
            if ((st = attr_count(f, &t, "NumberOfPoints", 1, 0, &r->np)) ||
                (st = attr_count(f, &t, "NumberOfCells", 1, 0, &r->nc)))
                return st;
        } else if (is_name(&t, "Points") || is_name(&t, "Cells") || is_name(&t, "CellData") ||
                   is_name(&t, "PointData") || is_name(&t, "FieldData")) {
            if (!t.self_closing)
                r->section = is_name(&t, "Points")     ? S_POINTS
                             : is_name(&t, "Cells")    ? S_CELLS
                             : is_name(&t, "CellData") ? S_CELLDATA
                             : is_name(&t, "PointData") ? S_POINTDATA
                                                       : S_OTHER;
        } else if (is_name(&t, "DataArray")) {
            if ((st = on_dataarray(f, r, &t)))
                return st;
        } else if (is_name(&t, "AppendedData")) {
            return on_appended(f, &t);
        }
    }
    if (!r->have_file)
        return qtm_io_vtu_fail(f, end, "not a VTK XML file: no <VTKFile>");
    return QTM_OK;
}

/* Nodes of the VTK cell types we read: vertex 1 (skipped), line 3, triangle 5,
 * tetrahedron 10; 0 for any other. */
static int cell_nodes(int64_t type)
{
    return type == 1 ? 1 : type == 3 ? 2 : type == 5 ? 3 : type == 10 ? 4 : 0;
}

/* Reads the per-cell array a (NULL: absent) as doubles; *out NULL when absent. */
static qtm_status cell_values(const qtm_vtu_file *f, const vtu *r, const qtm_vtu_array *a,
                              const char *what, double **out)
{
    *out = NULL;
    if (!a->tag)
        return QTM_OK;
    if (a->ncomp != 1)
        return qtm_io_vtu_fail(f, a->tag, "%s: NumberOfComponents must be 1", what);
    *out = malloc(((size_t)r->nc ? (size_t)r->nc : 1) * sizeof **out);
    if (!*out)
        return qtm__fail(f->ctx, QTM_ERR_NOMEM, "out of memory reading %s", f->path);
    return qtm_io_vtu_values(f, a, what, (size_t)r->nc, *out, NULL);
}

static int is_int32(double v) { return v >= INT32_MIN && v <= INT32_MAX && v == (int32_t)v; }

/* The mesh from the arrays: triangles (and segment edges from the lines) or, when the
 * file has tetrahedra, those. */
static qtm_status build(const qtm_vtu_file *f, const vtu *r, qtm_mesh **out)
{
    const char *piece = r->piece_tag;
    if (!piece)
        return qtm_io_vtu_fail(f, f->buf + f->size, "no <Piece> in the file");
    /* each point and cell takes at least a byte, even in binary; zlib can pack about
     * 1000 bytes in one */
    unsigned long long most = f->compressor[0] ? 1100ULL * f->size + 65536 : f->size;
    if (r->np > most || r->nc > most)
        return qtm_io_vtu_fail(f, piece, "header claims %llu points and %llu cells but the file "
                               "has only %zu bytes (truncated file or bad count)", r->np, r->nc,
                               f->size);
    if (r->np >= UINT32_MAX || r->nc >= UINT32_MAX)
        return qtm__fail(f->ctx, QTM_ERR_LIMIT, "%s:%llu: %llu points, %llu cells is more than "
                         "supported", f->path, qtm_io_vtu_line(f, piece), r->np, r->nc);
    const qtm_vtu_array *need[4] = {&r->points, &r->conn, &r->offs, &r->types};
    static const char *const names[4] = {"<Points> DataArray", "connectivity", "offsets", "types"};
    for (int i = 0; i < 4; i++)
        if (!need[i]->tag)
            return qtm_io_vtu_fail(f, piece, "the <Piece> has no %s array", names[i]);
    if (r->points.ncomp != 3 && r->points.ncomp != 2)
        return qtm_io_vtu_fail(f, r->points.tag, "points need 3 (or 2) components");
    const size_t np = (size_t)r->np, nc = (size_t)r->nc, pc = (size_t)r->points.ncomp;
    qtm_status st;
    double *xyz = malloc((np ? np : 1) * pc * sizeof *xyz);
    int64_t *types = malloc((nc ? nc : 1) * sizeof *types);
    int64_t *offs = malloc((nc ? nc : 1) * sizeof *offs);
    int64_t *conn = NULL;
    double *region = NULL, *marker = NULL, *vmark = NULL;
    qtm_mesh *m = NULL;
    if (!xyz || !types || !offs)
        goto nomem;
    if ((st = qtm_io_vtu_values(f, &r->points, "points", np * pc, xyz, NULL)) ||
        (st = qtm_io_vtu_values(f, &r->types, "types", nc, NULL, types)) ||
        (st = qtm_io_vtu_values(f, &r->offs, "offsets", nc, NULL, offs)))
        goto done;
    size_t count[11] = {0};
    for (size_t i = 0; i < nc; i++) {
        int k = cell_nodes(types[i]);
        if (!k) {
            st = qtm_io_vtu_fail(f, r->types.tag, "cell %zu has VTK type %lld, which is not "
                                 "supported (only vertices 1, lines 3, triangles 5, tetrahedra "
                                 "10)", i, (long long)types[i]);
            goto done;
        }
        int64_t prev = i ? offs[i - 1] : 0;
        if (offs[i] != prev + k) {
            st = qtm_io_vtu_fail(f, r->offs.tag, "offset of cell %zu is %lld, expected %lld "
                                 "(the cell before ends at %lld and has type %lld)", i,
                                 (long long)offs[i], (long long)(prev + k), (long long)prev,
                                 (long long)types[i]);
            goto done;
        }
        count[types[i]]++;
    }
    size_t nconn = nc ? (size_t)offs[nc - 1] : 0;
    conn = malloc((nconn ? nconn : 1) * sizeof *conn);
    if (!conn)
        goto nomem;
    if ((st = qtm_io_vtu_values(f, &r->conn, "connectivity", nconn, NULL, conn)))
        goto done;
    for (size_t j = 0; j < nconn; j++)
        if (conn[j] < 0 || (uint64_t)conn[j] >= np) {
            st = qtm_io_vtu_fail(f, r->conn.tag, "connectivity: point index %lld is not among "
                                 "the %zu points", (long long)conn[j], np);
            goto done;
        }
    for (size_t i = 0; i < np * pc; i++)
        if (!isfinite(xyz[i])) {
            st = qtm_io_vtu_fail(f, r->points.tag, "point %zu has a non-finite coordinate",
                                 i / pc);
            goto done;
        }
    const int tets = count[10] > 0, dim = tets ? 3 : 2, npe = tets ? 4 : 3, ctype = tets ? 10 : 5;
    if (!count[ctype]) {
        st = qtm_io_vtu_fail(f, piece, "no triangles or tetrahedra in the file");
        goto done;
    }
    for (size_t i = 0; dim == 2 && pc == 3 && i < np; i++)
        if (xyz[3 * i + 2] != 0.0) {
            st = qtm_io_vtu_fail(f, r->points.tag, "point %zu has z != 0: only planar (z = 0) "
                                 "triangle meshes are supported", i);
            goto done;
        }
    if ((st = cell_values(f, r, r->region.tag ? &r->region : &r->phys, "region", &region)) ||
        (st = cell_values(f, r, r->marker.tag ? &r->marker : &r->phys, "marker", &marker)))
        goto done;
    m = qtm__mesh_new(dim, npe, np, count[ctype]);
    if (!m)
        goto nomem;
    for (size_t i = 0; i < np; i++)
        for (int d = 0; d < dim; d++)
            m->coords[(size_t)dim * i + (size_t)d] = d < (int)pc ? xyz[pc * i + (size_t)d] : 0.0;
    m->nv = np;
    size_t nl = dim == 2 ? count[3] : 0;
    if (region)
        m->elem_attr = malloc(count[ctype] * sizeof *m->elem_attr);
    if (nl) {
        m->edges = malloc(2 * nl * sizeof *m->edges);
        m->edge_marker = malloc(nl * sizeof *m->edge_marker);
    }
    if ((region && !m->elem_attr) || (nl && (!m->edges || !m->edge_marker)))
        goto nomem;
    for (size_t i = 0; i < nc; i++) {
        const int64_t *v = conn + (i ? offs[i - 1] : 0);
        if (types[i] == ctype) {
            for (int c = 0; c < npe; c++)
                m->elems[(size_t)npe * m->ne + (size_t)c] = (uint32_t)v[c];
            if (region)
                m->elem_attr[m->ne] = region[i]; /* exact: attributes are doubles */
            m->ne++;
        } else if (types[i] == 3 && nl) {
            m->edges[2 * m->nedges] = (uint32_t)v[0];
            m->edges[2 * m->nedges + 1] = (uint32_t)v[1];
            if (marker && !is_int32(marker[i])) {
                st = qtm_io_vtu_fail(f, r->marker.tag ? r->marker.tag : r->phys.tag,
                                     "marker of cell %zu is %.17g, not an integer", i, marker[i]);
                goto done;
            }
            m->edge_marker[m->nedges++] = marker ? (int32_t)marker[i] : 1; /* Triangle's default */
        }
    }
    if (r->vmarker.tag) { /* point data "marker": Triangle's vertex markers */
        if (r->vmarker.ncomp != 1) {
            st = qtm_io_vtu_fail(f, r->vmarker.tag, "point marker: NumberOfComponents must be 1");
            goto done;
        }
        vmark = malloc((np ? np : 1) * sizeof *vmark);
        m->vert_marker = malloc((np ? np : 1) * sizeof *m->vert_marker);
        if (!vmark || !m->vert_marker)
            goto nomem;
        if ((st = qtm_io_vtu_values(f, &r->vmarker, "point marker", np, vmark, NULL)))
            goto done;
        for (size_t i = 0; i < np; i++) {
            if (!is_int32(vmark[i])) {
                st = qtm_io_vtu_fail(f, r->vmarker.tag, "marker of point %zu is %.17g, not an integer", i,
                                     vmark[i]);
                goto done;
            }
            m->vert_marker[i] = (int32_t)vmark[i];
        }
    }
    st = QTM_OK;
    goto done;
nomem:
    st = qtm__fail(f->ctx, QTM_ERR_NOMEM, "out of memory reading %s", f->path);
done:
    free(xyz);
    free(types);
    free(offs);
    free(conn);
    free(region);
    free(marker);
    free(vmark);
    if (st) {
        qtm_mesh_free(m);
        m = NULL;
    }
    *out = m;
    return st;
}

/* The whole file, NUL-terminated. */
static qtm_status slurp(qtm_context *ctx, const char *path, char **buf, size_t *size)
{
    *buf = NULL;
    *size = 0;
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return qtm__fail(ctx, errno == ENOMEM ? QTM_ERR_NOMEM : QTM_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
    struct stat sb;
    if (fstat(fileno(fp), &sb) == 0 && S_ISDIR(sb.st_mode)) {
        fclose(fp);
        return qtm__fail(ctx, QTM_ERR_IO, "%s: cannot open: is a directory", path);
    }
    size_t cap = 1 << 16, n = 0;
    char *b = malloc(cap + 1);
    for (;;) {
        if (!b) {
            fclose(fp);
            return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory reading %s", path);
        }
        n += fread(b + n, 1, cap - n, fp);
        if (n < cap)
            break;
        char *nb = cap < SIZE_MAX / 4 ? realloc(b, 2 * cap + 1) : NULL;
        if (!nb)
            free(b);
        b = nb;
        cap *= 2;
    }
    int err = ferror(fp) ? errno : 0;
    fclose(fp);
    if (err) {
        free(b);
        return qtm__fail(ctx, QTM_ERR_IO, "%s: cannot read: %s", path, strerror(err));
    }
    b[n] = '\0';
    *buf = b;
    *size = n;
    return QTM_OK;
}

qtm_status qtm_io_vtu_parse(qtm_context *ctx, const char *path, const char *buf, size_t size,
                            qtm_mesh **out)
{
    *out = NULL;
    qtm_vtu_file f;
    memset(&f, 0, sizeof f);
    f.ctx = ctx;
    f.path = path;
    f.buf = buf;
    f.size = size;
    vtu r;
    memset(&r, 0, sizeof r);
    qtm_status st = scan(&f, &r);
    if (st == QTM_OK)
        st = build(&f, &r, out);
    return st;
}

qtm_status qtm_io_read_vtu(qtm_context *ctx, const char *path, qtm_mesh **out)
{
    *out = NULL;
    char *buf;
    size_t size;
    qtm_status st = slurp(ctx, path, &buf, &size);
    if (st)
        return st;
    st = qtm_io_vtu_parse(ctx, path, buf, size, out);
    free(buf);
    return st;
}

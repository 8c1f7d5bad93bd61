/* The .vtu reader: our writer's output reads back bit-exact (points, triangles,
 * regions, segment edges and markers); the binary variants VTK and meshio write
 * (inline base64 with the header in one or two streams, appended raw and base64, big
 * endian, UInt64 headers, Float32 points, uncompressed and zlib in blocks) read the same
 * mesh; malformed files fail
 * with "FILE:LINE: what" at the right line; mutated and truncated files read or fail
 * cleanly (run under ASan/UBSan for memory errors). */
#include "check/mesh_check.h"
#include "io/mesh_reader.h"
#include "io/mesh_writer.h"
#include "test_check.h"
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char dir[] = "/tmp/qtm_vtu_XXXXXX";

static void put_file(const char *path, const char *buf, size_t n)
{
    FILE *f = fopen(path, "wb");
    if (f) {
        fwrite(buf, 1, n, f);
        fclose(f);
    }
}

static char *get_file(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    char *b = malloc(1 << 20);
    *n = b ? fread(b, 1, (1 << 20) - 1, f) : 0;
    fclose(f);
    if (b)
        b[*n] = '\0';
    return b;
}

/* The test mesh: a unit square of two triangles plus a third on ugly coordinates. */
static const double XY[10] = {0.1, -3.3000000000000003, 1e-7, 2.5, 123456.78901234567,
                              0.30000000000000004, -0.0, 1, 7, 1.7976931348623157e300};
static const uint32_t TRI[9] = {0, 2, 1, 1, 2, 3, 2, 4, 3};
static const uint32_t EDG[6] = {0, 2, 2, 4, 1, 0};
static const int32_t MARK[3] = {1, 7, -2};
static const double REG[3] = {4, 4, 9};

static qtm_mesh *test_mesh(void)
{
    qtm_mesh *m = qtm__mesh_new(2, 3, 5, 3);
    m->nv = 5;
    m->ne = 3;
    memcpy(m->coords, XY, sizeof XY);
    memcpy(m->elems, TRI, sizeof TRI);
    m->elem_attr = malloc(sizeof REG);
    memcpy(m->elem_attr, REG, sizeof REG);
    m->nedges = 3;
    m->edges = malloc(sizeof EDG);
    m->edge_marker = malloc(sizeof MARK);
    memcpy(m->edges, EDG, sizeof EDG);
    memcpy(m->edge_marker, MARK, sizeof MARK);
    return m;
}

/* Same points (bit-exact), triangles, regions, edges and markers as test_mesh(). */
static void expect_test_mesh(const char *what, const qtm_mesh *m, int with_regions)
{
    CHECK(m != NULL, "%s: not read", what);
    if (!m)
        return;
    CHECK(m->dim == 2 && m->nv == 5 && m->ne == 3, "%s: %zu vertices %zu triangles", what, m->nv,
          m->ne);
    CHECK(m->nv == 5 && memcmp(m->coords, XY, sizeof XY) == 0, "%s: points differ", what);
    CHECK(m->ne == 3 && memcmp(m->elems, TRI, sizeof TRI) == 0, "%s: triangles differ", what);
    if (with_regions)
        CHECK(m->elem_attr && memcmp(m->elem_attr, REG, sizeof REG) == 0, "%s: regions", what);
    CHECK(m->nedges == 3 && m->edges && memcmp(m->edges, EDG, sizeof EDG) == 0, "%s: edges", what);
    CHECK(m->nedges == 3 && m->edge_marker && memcmp(m->edge_marker, MARK, sizeof MARK) == 0,
          "%s: markers", what);
}

static const char b64chars[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

static char *b64(char *o, const unsigned char *b, size_t n)
{
    for (size_t i = 0; i < n; i += 3) {
        unsigned long v = (unsigned long)b[i] << 16;
        if (i + 1 < n) v |= (unsigned long)b[i + 1] << 8;
        if (i + 2 < n) v |= b[i + 2];
        *o++ = b64chars[(v >> 18) & 63];
        *o++ = b64chars[(v >> 12) & 63];
        *o++ = i + 1 < n ? b64chars[(v >> 6) & 63] : '=';
        *o++ = i + 2 < n ? b64chars[v & 63] : '=';
    }
    return o;
}

/* Little or big endian bytes of v (size bytes). */
static void store(unsigned char *o, uint64_t v, int size, int big)
{
    for (int i = 0; i < size; i++)
        o[big ? size - 1 - i : i] = (unsigned char)(v >> (8 * i));
}

typedef struct blob {
    unsigned char b[4096];
    size_t n, hlen; /* bytes; of them the header */
} blob;

/* One binary array: header (4 or 8 bytes) then the values. */
static void blob_array(blob *a, int kind, int big, int h64, int f32)
{
    a->n = (size_t)(h64 ? 8 : 4);
    unsigned char *p = a->b + a->n;
    if (kind == 0) { /* points, 3 components */
        for (int i = 0; i < 5; i++)
            for (int d = 0; d < 3; d++) {
                double x = d < 2 ? XY[2 * i + d] : 0.0;
                uint64_t u;
                if (f32) {
                    float fx = x > 1e30 ? 1.0f : (float)x; /* 1e300 is no float */
                    uint32_t w;
                    memcpy(&w, &fx, 4);
                    u = w;
                } else {
                    memcpy(&u, &x, 8);
                }
                store(p, u, f32 ? 4 : 8, big);
                p += f32 ? 4 : 8;
            }
    } else if (kind == 1) { /* connectivity Int32: triangles then lines */
        for (int i = 0; i < 9; i++, p += 4) store(p, TRI[i], 4, big);
        for (int i = 0; i < 6; i++, p += 4) store(p, EDG[i], 4, big);
    } else if (kind == 2) { /* offsets Int64 */
        static const int off[6] = {3, 6, 9, 11, 13, 15};
        for (int i = 0; i < 6; i++, p += 8) store(p, (uint64_t)off[i], 8, big);
    } else if (kind == 3) { /* types UInt8 */
        static const unsigned char ty[6] = {5, 5, 5, 3, 3, 3};
        memcpy(p, ty, 6);
        p += 6;
    } else { /* marker Int16: 0 on triangles */
        static const int mk[6] = {0, 0, 0, 1, 7, -2};
        for (int i = 0; i < 6; i++, p += 2) store(p, (uint64_t)(int64_t)mk[i], 2, big);
    }
    store(a->b, (uint64_t)(p - a->b) - a->n, (int)a->n, big);
    a->hlen = a->n;
    a->n = (size_t)(p - a->b);
}

/* The blob zlib-compressed as VTK does, in blocks of 16 bytes (the last one shorter),
 * each a zlib stream of one stored block: [nblocks, 16, last size, compressed sizes]
 * then the streams. */
static void blob_zip(blob *a, int big, int h64)
{
    const size_t hb = h64 ? 8 : 4, raw = a->n - hb, bs = 16, nb = (raw + bs - 1) / bs;
    unsigned char data[4096];
    memcpy(data, a->b + hb, raw);
    store(a->b, nb, (int)hb, big);
    store(a->b + hb, bs, (int)hb, big);
    store(a->b + 2 * hb, raw % bs, (int)hb, big);
    unsigned char *p = a->b + (3 + nb) * hb;
    for (size_t i = 0; i < nb; i++) {
        size_t len = i + 1 < nb || raw % bs == 0 ? bs : raw % bs;
        const unsigned char *d = data + i * bs;
        store(a->b + (3 + i) * hb, len + 11, (int)hb, big);
        *p++ = 0x78; /* deflate, 32K window; 0x7801 is a multiple of 31 */
        *p++ = 0x01;
        *p++ = 0x01; /* the final block, stored */
        store(p, len, 2, 0);
        store(p + 2, ~len & 0xffff, 2, 0);
        memcpy(p + 4, d, len);
        p += 4 + len;
        uint32_t s1 = 1, s2 = 0;
        for (size_t k = 0; k < len; k++) {
            s1 = (s1 + d[k]) % 65521;
            s2 = (s2 + s1) % 65521;
        }
        store(p, (uint64_t)s2 << 16 | s1, 4, 1);
        p += 4;
    }
    a->hlen = (3 + nb) * hb;
    a->n = (size_t)(p - a->b);
}

/* A binary .vtu of the test mesh. layout: 0 inline base64 in one stream, 1 inline with
 * the header as its own stream, 2 appended raw, 3 appended base64; zip: compressed. */
static size_t binary_vtu(char *out, int layout, int big, int h64, int f32, int zip)
{
    static const char *const names[5] = {"Points", "connectivity", "offsets", "types", "marker"};
    static const char *const tys[5] = {"Float64", "Int32", "Int64", "UInt8", "Int16"};
    char *o = out;
    o += sprintf(o, "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
                    "byte_order=\"%s\" header_type=\"%s\"%s>\n<UnstructuredGrid>\n"
                    "<Piece NumberOfPoints=\"5\" NumberOfCells=\"6\">\n",
                 big ? "BigEndian" : "LittleEndian", h64 ? "UInt64" : "UInt32",
                 zip ? " compressor=\"vtkZLibDataCompressor\"" : "");
    blob a[5];
    size_t off[5], pos = 0;
    for (int k = 0; k < 5; k++) {
        blob_array(&a[k], k, big, h64, f32);
        if (zip)
            blob_zip(&a[k], big, h64);
        off[k] = pos;
        pos += layout == 2 ? a[k].n : 4 * ((a[k].n + 2) / 3);
    }
    for (int k = 0; k < 5; k++) {
        if (k == 0) o += sprintf(o, "<Points>\n");
        if (k == 1) o += sprintf(o, "</Points>\n<Cells>\n");
        if (k == 4) o += sprintf(o, "</Cells>\n<CellData>\n");
        const char *ty = k == 0 && f32 ? "Float32" : tys[k];
        if (layout >= 2) {
            o += sprintf(o, "<DataArray type=\"%s\" Name=\"%s\" NumberOfComponents=\"%d\" "
                            "format=\"appended\" offset=\"%zu\"/>\n", ty, names[k], k ? 1 : 3,
                         off[k]);
            continue;
        }
        o += sprintf(o, "<DataArray type=\"%s\" Name=\"%s\" NumberOfComponents=\"%d\" "
                        "format=\"binary\">\n  ", ty, names[k], k ? 1 : 3);
        if (layout == 0) {
            o = b64(o, a[k].b, a[k].n);
        } else {
            o = b64(o, a[k].b, a[k].hlen);
            o = b64(o, a[k].b + a[k].hlen, a[k].n - a[k].hlen);
        }
        o += sprintf(o, "\n</DataArray>\n");
    }
    o += sprintf(o, "</CellData>\n</Piece>\n</UnstructuredGrid>\n");
    if (layout >= 2) {
        o += sprintf(o, "<AppendedData encoding=\"%s\">\n   _", layout == 2 ? "raw" : "base64");
        for (int k = 0; k < 5; k++) {
            if (layout == 2) {
                memcpy(o, a[k].b, a[k].n);
                o += a[k].n;
            } else {
                o = b64(o, a[k].b, a[k].n);
            }
        }
        o += sprintf(o, "\n</AppendedData>\n");
    }
    o += sprintf(o, "</VTKFile>\n");
    return (size_t)(o - out);
}

static qtm_mesh *read_text(qtm_context *ctx, const char *path, const char *text, size_t n,
                           qtm_status *st)
{
    put_file(path, text, n);
    qtm_mesh *m = NULL;
    *st = qtm_io_read_mesh(ctx, path, &m);
    return m;
}

/* "PATH:LINE: " with a line number. */
static int msg_has_line(const char *msg, const char *path, unsigned long long *line)
{
    size_t l = strlen(path);
    if (strncmp(msg, path, l) != 0 || msg[l] != ':')
        return 0;
    char *e;
    *line = strtoull(msg + l + 1, &e, 10);
    return e != msg + l + 1 && e[0] == ':' && e[1] == ' ';
}

static void test_roundtrip(qtm_context *ctx)
{
    char path[256], path2[256];
    snprintf(path, sizeof path, "%s/r.vtu", dir);
    qtm_mesh *m = test_mesh(), *r = NULL;
    CHECK(qtm_io_write_mesh(ctx, m, path) == QTM_OK, "write: %s", qtm_context_message(ctx));
    CHECK(qtm_io_read_mesh(ctx, path, &r) == QTM_OK, "read: %s", qtm_context_message(ctx));
    expect_test_mesh("our .vtu", r, 1);
    /* written again: the same bytes */
    snprintf(path2, sizeof path2, "%s/r2.vtu", dir);
    CHECK(r && qtm_io_write_mesh(ctx, r, path2) == QTM_OK, "write again");
    size_t n1, n2;
    char *a = get_file(path, &n1), *b = get_file(path2, &n2);
    CHECK(a && b && n1 == n2 && memcmp(a, b, n1) == 0, "the second .vtu differs");
    free(a);
    free(b);
    qtm_mesh_free(r);
    /* without regions and edges: none read back */
    free(m->elem_attr);
    m->elem_attr = NULL;
    m->nedges = 0;
    r = NULL;
    CHECK(qtm_io_write_mesh(ctx, m, path) == QTM_OK && qtm_io_read_mesh(ctx, path, &r) == QTM_OK,
          "plain mesh");
    CHECK(r && !r->elem_attr && r->nedges == 0 && memcmp(r->coords, XY, sizeof XY) == 0,
          "plain mesh read back");
    qtm_mesh_free(r);
    qtm_mesh_free(m);
}

static void test_binary(qtm_context *ctx)
{
    static char buf[65536];
    char path[256];
    snprintf(path, sizeof path, "%s/b.vtu", dir);
    for (int layout = 0; layout < 8; layout++) /* 4..7: the same, compressed */
        for (int big = 0; big < 2; big++)
            for (int h64 = 0; h64 < 2; h64++) {
                size_t n = binary_vtu(buf, layout % 4, big, h64, 0, layout >= 4);
                qtm_status st;
                qtm_mesh *m = read_text(ctx, path, buf, n, &st);
                char what[64];
                snprintf(what, sizeof what, "layout %d big %d h64 %d zip %d", layout % 4, big, h64,
                         layout >= 4);
                CHECK(st == QTM_OK, "%s: %s", what, qtm_context_message(ctx));
                expect_test_mesh(what, m, 0);
                CHECK(!m || !m->elem_attr, "%s: regions from nowhere", what);
                qtm_mesh_free(m);
            }
    /* Float32 points: the values as floats */
    size_t n = binary_vtu(buf, 1, 0, 0, 1, 0);
    qtm_status st;
    qtm_mesh *m = read_text(ctx, path, buf, n, &st);
    CHECK(st == QTM_OK && m && m->coords[0] == (double)0.1f &&
          m->coords[4] == (double)123456.78901234567f && m->coords[9] == 1.0,
          "Float32 points: %s", qtm_context_message(ctx));
    qtm_mesh_free(m);
    /* every truncation of the raw appended files (plain, compressed) fails cleanly (or
     * reads, when only the closing tags are cut) */
    for (int zip = 0; zip < 2; zip++) {
        n = binary_vtu(buf, 2, 0, 0, 0, zip);
        int bad = 0, ok = 0;
        for (size_t k = 0; k < n; k++) {
            m = read_text(ctx, path, buf, k, &st);
            unsigned long long line;
            if (st == QTM_OK)
                ok++;
            else if (st != QTM_ERR_INPUT || !msg_has_line(qtm_context_message(ctx), path, &line))
                bad++;
            qtm_mesh_free(m);
        }
        CHECK(bad == 0, "zip %d: %d truncations gave a bad outcome", zip, bad);
        CHECK(ok < 40, "zip %d: %d truncations read as a mesh", zip, ok);
    }
    /* a compressor other than zlib is refused for binary data, with a clear message;
     * uncompressed data under the zlib compressor fails as a bad compression header */
    const char *comp[2] = {"compressor=\"vtkLZMADataCompressor\"     ",
                           "compressor=\"vtkZLibDataCompressor\"     "};
    for (int c = 0; c < 2; c++) {
        n = binary_vtu(buf, 0, 0, 0, 0, 0);
        char *t = strstr(buf, "header_type");
        memmove(t + 39, t, n - (size_t)(t - buf) + 1);
        memcpy(t, comp[c], 39);
        m = read_text(ctx, path, buf, n + 39, &st);
        const char *msg = qtm_context_message(ctx);
        unsigned long long line;
        CHECK(st == QTM_ERR_INPUT && msg_has_line(msg, path, &line) &&
              strstr(msg, c ? "compress" : "vtkLZMADataCompressor) is not supported"),
              "compressor %d: %s", c, msg);
        qtm_mesh_free(m);
    }
}

/* An ASCII file with one part replaced. */
static const char ascii_vtu[] =
    "<?xml version=\"1.0\"?>\n"                                                      /* 1 */
    "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n" /* 2 */
    "<UnstructuredGrid>\n"                                                           /* 3 */
    "<Piece NumberOfPoints=\"4\" NumberOfCells=\"3\">\n"                             /* 4 */
    "<Points>\n"                                                                     /* 5 */
    "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n"       /* 6 */
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n"                                                   /* 7-10 */
    "</DataArray>\n</Points>\n<Cells>\n"                                             /* 11-13 */
    "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n"            /* 14 */
    "0 1 2\n0 2 3\n0 1\n"                                                            /* 15-17 */
    "</DataArray>\n"                                                                 /* 18 */
    "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n3 6 8\n</DataArray>\n"
    "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n5 5 3\n</DataArray>\n"
    "</Cells>\n<CellData>\n"                                                          /* 25-26 */
    "<DataArray type=\"Int32\" Name=\"region\" format=\"ascii\">\n2 3 0\n</DataArray>\n"
    "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";

static void test_errors(qtm_context *ctx)
{
    char path[256];
    snprintf(path, sizeof path, "%s/e.vtu", dir);
    qtm_status st;
    qtm_mesh *m = read_text(ctx, path, ascii_vtu, strlen(ascii_vtu), &st);
    CHECK(st == QTM_OK && m && m->ne == 2 && m->nedges == 1 && m->edge_marker[0] == 1 &&
          m->elem_attr && m->elem_attr[1] == 3, "the ASCII file: %s", qtm_context_message(ctx));
    qtm_check_report rep;
    CHECK(m && qtm_check_mesh_points(ctx, m, NULL, 0, &rep) == QTM_OK && rep.valid, "checks valid");
    qtm_mesh_free(m);
    static const struct {
        const char *from, *to, *msg;
        unsigned long long line;
    } cases[] = {
        {"1 1 0\n0 1", "1 1x 0\n0 1", "expected a number, found '1x'", 9},
        {"1 1 0\n0 1", "1 1 0\n0", "values expected", 11},
        {"0 2 3\n", "0 2 9\n", "point index 9", 14},
        {"5 5 3", "5 9 3", "VTK type 9", 22},
        {"3 6 8", "3 5 8", "offset of cell 1 is 5", 19},
        {"1 1 0\n0 1 0", "1 1 0\n0 1 2.5", "z != 0", 6},
        {"\"UnstructuredGrid\" version", "\"PolyData\" version", "only UnstructuredGrid", 2},
        {"NumberOfCells=\"3\"", "NumberOfCells=\"3x\"", "expected a count", 4},
        {"NumberOfPoints=\"4\"", "NumberOfPoints=\"4000000\"", "truncated file or bad count", 4},
        {"Name=\"offsets\"", "Name=\"offset\"", "no offsets array", 4},
        {"type=\"Int64\" Name=\"connectivity\"", "type=\"Float64\" Name=\"connectivity\"",
         "expected an integer type", 14},
        {"format=\"ascii\">\n0 0 0", "format=\"zip\">\n0 0 0", "format 'zip' is not supported", 6},
        {"<VTKFile", "<VTK", "not a VTK XML file", 2},
        {"</Points>", "</Points>\n<Piece NumberOfPoints=\"1\" NumberOfCells=\"1\">",
         "more than one <Piece>", 13},
        {"2 3 0\n</DataArray>\n</CellData>",
         "2 3 0\n</DataArray>\n<DataArray type=\"Int32\" Name=\"region\" format=\"ascii\">\n"
         "1 1 1\n</DataArray>\n</CellData>",
         "second DataArray 'region'", 30},
        {"<DataArray type=\"Int64\" Name=\"offsets\"", "<DataArray type=\"Int64\" Name=\"offsets",
         "malformed attribute", 19},
        {"0 1\n</DataArray>", "0 1\n</DataArray", "has no '>'", 18},
    };
    char buf[4096];
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        const char *at = strstr(ascii_vtu, cases[c].from);
        if (!at) {
            CHECK(0, "case %zu: '%s' not in the file", c, cases[c].from);
            continue;
        }
        size_t pre = (size_t)(at - ascii_vtu), fl = strlen(cases[c].from), tl = strlen(cases[c].to);
        memcpy(buf, ascii_vtu, pre);
        memcpy(buf + pre, cases[c].to, tl);
        strcpy(buf + pre + tl, at + fl);
        m = read_text(ctx, path, buf, strlen(buf), &st);
        const char *msg = qtm_context_message(ctx);
        unsigned long long line = 0;
        CHECK(st == QTM_ERR_INPUT && msg_has_line(msg, path, &line) && line == cases[c].line &&
              strstr(msg, cases[c].msg), "case %zu: status %d, message '%s' (want line %llu: %s)",
              c, (int)st, msg, cases[c].line, cases[c].msg);
        qtm_mesh_free(m);
    }
    /* a missing file, a directory */
    snprintf(buf, sizeof buf, "%s/none.vtu", dir);
    CHECK(qtm_io_read_mesh(ctx, buf, &m) == QTM_ERR_IO && !m &&
          strstr(qtm_context_message(ctx), "cannot open"), "missing file");
    snprintf(buf, sizeof buf, "%s/d.vtu", dir);
    mkdir(buf, 0755);
    CHECK(qtm_io_read_mesh(ctx, buf, &m) == QTM_ERR_IO && !m &&
          strstr(qtm_context_message(ctx), "is a directory"), "directory");
    rmdir(buf);
}

static uint64_t rs = 99;
static uint64_t rnd(void)
{
    rs ^= rs << 13;
    rs ^= rs >> 7;
    rs ^= rs << 17;
    return rs;
}

/* Random byte edits of an ASCII, a base64 and a compressed raw appended file: each reads
 * (and checks without crashing) or fails with a FILE:LINE message. */
static void test_mutations(qtm_context *ctx)
{
    char path[256];
    snprintf(path, sizeof path, "%s/m.vtu", dir);
    static char base[3][65536], buf[70000];
    size_t bn[3];
    strcpy(base[0], ascii_vtu);
    bn[0] = strlen(ascii_vtu);
    bn[1] = binary_vtu(base[1], 0, 0, 0, 0, 0);
    bn[2] = binary_vtu(base[2], 2, 1, 1, 0, 1);
    static const char alphabet[] = "0123456789 -<>/\"=_ABz\n";
    int bad = 0, ok = 0;
    for (int it = 0; it < 4500; it++) {
        int w = it % 3;
        size_t n = bn[w];
        memcpy(buf, base[w], n);
        for (int e = 1 + (int)(rnd() % 3); e > 0; e--) {
            size_t pos = (size_t)(rnd() % n);
            switch (rnd() % 3) {
            case 0: buf[pos] = alphabet[rnd() % (sizeof alphabet - 1)]; break;
            case 1: memmove(buf + pos, buf + pos + 1, n - pos - 1); n--; break;
            default:
                memmove(buf + pos + 1, buf + pos, n - pos);
                buf[pos] = alphabet[rnd() % (sizeof alphabet - 1)];
                n++;
            }
        }
        qtm_status st;
        qtm_mesh *m = read_text(ctx, path, buf, n, &st);
        unsigned long long line;
        if (st == QTM_OK) {
            ok++;
            qtm_check_report rep;
            if (m->dim == 2 && qtm_check_mesh_points(ctx, m, NULL, 0, &rep) != QTM_OK)
                bad++;
        } else if ((st != QTM_ERR_INPUT && st != QTM_ERR_LIMIT) ||
                   !msg_has_line(qtm_context_message(ctx), path, &line)) {
            if (bad++ < 5)
                fprintf(stderr, "iteration %d: status %d '%s'\n", it, (int)st,
                        qtm_context_message(ctx));
        }
        qtm_mesh_free(m);
    }
    CHECK(bad == 0 && ok > 100, "mutations: %d bad outcomes, %d read", bad, ok);
}

int main(void)
{
    if (!mkdtemp(dir))
        return 3;
    qtm_context *ctx = qtm_context_new();
    test_roundtrip(ctx);
    test_binary(ctx);
    test_errors(ctx);
    test_mutations(ctx);
    qtm_context_free(ctx);
    const char *names[] = {"r.vtu", "r2.vtu", "b.vtu", "e.vtu", "m.vtu"};
    char path[256];
    for (int i = 0; i < 5; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        unlink(path);
    }
    rmdir(dir);
    if (failures)
        fprintf(stderr, "test_io_vtu: %d failures\n", failures);
    else
        printf("test_io_vtu: round trip bit-exact, 32 binary layouts, errors at their lines, "
               "truncations and mutations clean\n");
    return failures != 0;
}

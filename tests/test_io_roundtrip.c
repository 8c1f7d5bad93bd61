/* Readers and writers: number formatting round-trips bit-exact; meshes written as
 * .node/.ele and .msh read back identical; failed writes leave no file behind. */
#include "check/mesh_check.h"
#include "io/mesh_reader.h"
#include "io/mesh_writer.h"
#include "io/lexer.h"
#include "io/node_reader.h"
#include "io/outbuf.h"
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "test_check.h"

static uint64_t rng_state = 0x9e3779b97f4a7c15ULL;
static uint64_t rnd(void)
{
    uint64_t z = (rng_state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}
static double urand(void) { return (double)(rnd() >> 11) * 0x1p-53; }

/* The reader's fast decimal parser must agree with strtod bit for bit. */
static void test_parse(void)
{
    char s[64];
    long bad = 0;
    for (int i = 0; i < 300000; i++) {
        char *p = s;
        if (rnd() % 3 == 0)
            *p++ = rnd() % 2 ? '-' : '+';
        int nint = (int)(rnd() % 12), nfrac = (int)(rnd() % 14);
        if (rnd() % 8 == 0)
            nint = (int)(rnd() % 25);
        for (int k = 0; k < nint; k++)
            *p++ = (char)('0' + (k == 0 && rnd() % 4 ? 0 : rnd() % 10));
        if (nfrac || rnd() % 2) {
            *p++ = '.';
            for (int k = 0; k < nfrac; k++)
                *p++ = (char)('0' + rnd() % 10);
        }
        if (rnd() % 3 == 0)
            p += sprintf(p, "e%d", (int)(rnd() % 70) - 35);
        *p = '\0';
        char *e1, *e2;
        double a = qtm_io_parse_double(s, &e1), b = strtod(s, &e2);
        if (memcmp(&a, &b, 8) != 0 || e1 != e2) {
            if (bad++ < 5)
                fprintf(stderr, "parse '%s': %.17g vs strtod %.17g\n", s, a, b);
        }
    }
    EXPECT(bad == 0);
}

static void test_format(void)
{
    char buf[64];
    long bad = 0, n = 0, longer = 0;
    for (int i = 0; i < 200000; i++) {
        double d;
        switch (i % 4) {
        case 0: { uint64_t b = rnd(); memcpy(&d, &b, 8); break; }  /* any bit pattern */
        case 1: d = urand(); break;
        case 2: d = (urand() - 0.5) * 1e6; break;
        default: d = ldexp(floor(urand() * 4096), -(int)(rnd() % 40)); break; /* dyadic */
        }
        if (!isfinite(d))
            continue;
        char *e = qtm_io_fmt_double(buf, d);
        *e = '\0';
        double back = strtod(buf, NULL);
        n++;
        /* shortest: never more significant digits than the shortest %.Ng that reads back */
        char dg[40];
        int nd = 0;
        for (const char *c = buf; *c && *c != 'e'; c++)
            if (*c >= '0' && *c <= '9' && (nd > 0 || *c != '0'))
                dg[nd++] = *c;
        while (nd > 0 && dg[nd - 1] == '0')
            nd--;
        int sig = nd;
        for (int prec = 1; prec <= 17; prec++) {
            char ref[40];
            snprintf(ref, sizeof ref, "%.*g", prec, d);
            if (strtod(ref, NULL) == d) {
                if (sig > prec && !strchr(buf, 'e') && fabs(d) >= 1e-3 && fabs(d) < 9e15) {
                    if (longer++ < 5)
                        fprintf(stderr, "not shortest: %s vs %s\n", buf, ref);
                }
                break;
            }
        }
        if (memcmp(&back, &d, 8) != 0) {
            if (bad++ < 5)
                fprintf(stderr, "format %.17g -> '%s' -> %.17g\n", d, buf, back);
        }
    }
    EXPECT(bad == 0 && n > 150000);
    EXPECT(longer == 0);
    char *e = qtm_io_fmt_double(buf, -0.0);
    *e = '\0';
    EXPECT(strcmp(buf, "-0") == 0);
    e = qtm_io_fmt_double(buf, 0.375);
    *e = '\0';
    EXPECT(strcmp(buf, "0.375") == 0);
    e = qtm_io_fmt_u64(buf, 18446744073709551615ULL);
    *e = '\0';
    EXPECT(strcmp(buf, "18446744073709551615") == 0);
    e = qtm_io_fmt_i64(buf, INT64_MIN);
    *e = '\0';
    EXPECT(strcmp(buf, "-9223372036854775808") == 0);
}

/* A valid n x n grid mesh with jittered interior vertices (ugly doubles). */
static qtm_mesh *grid(size_t n, int attrs)
{
    size_t nv = (n + 1) * (n + 1), ne = 2 * n * n;
    qtm_mesh *m = qtm__mesh_new(2, 3, nv, ne);
    for (size_t j = 0; j <= n; j++)
        for (size_t i = 0; i <= n; i++) {
            double jx = (i > 0 && i < n) ? 0.3 * (urand() - 0.5) : 0.0;
            double jy = (j > 0 && j < n) ? 0.3 * (urand() - 0.5) : 0.0;
            m->coords[2 * (j * (n + 1) + i)] = 1e3 + ((double)i + jx) / 7.0;
            m->coords[2 * (j * (n + 1) + i) + 1] = -5e-3 + ((double)j + jy) / 3.0;
        }
    if (attrs)
        m->elem_attr = malloc(ne * sizeof *m->elem_attr);
    uint32_t *e = m->elems;
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++) {
            uint32_t a = (uint32_t)(j * (n + 1) + i), b = a + 1, c = a + (uint32_t)n + 2,
                     d = a + (uint32_t)n + 1;
            uint32_t x[6] = {a, b, c, a, c, d};
            memcpy(e, x, sizeof x);
            if (attrs) {
                size_t t = (size_t)(e - m->elems) / 3;
                m->elem_attr[t] = m->elem_attr[t + 1] = i < n / 2 ? 7 : -2;
            }
            e += 6;
        }
    m->nv = nv;
    m->ne = ne;
    m->n_input = 5;
    return m;
}

static int same_mesh(const qtm_mesh *a, const qtm_mesh *b, int attrs)
{
    if (a->nv != b->nv || a->ne != b->ne || a->dim != b->dim || a->npe != b->npe)
        return 0;
    if (memcmp(a->coords, b->coords, a->nv * 2 * sizeof(double)) != 0)
        return 0;
    if (memcmp(a->elems, b->elems, a->ne * 3 * sizeof(uint32_t)) != 0)
        return 0;
    if (attrs && (!b->elem_attr || memcmp(a->elem_attr, b->elem_attr, a->ne * sizeof *a->elem_attr) != 0))
        return 0;
    return 1;
}

static int count_entries(const char *dir)
{
    DIR *d = opendir(dir);
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)))
        if (e->d_name[0] != '.')
            n++;
    closedir(d);
    return n;
}

static int cancel_at(void *user, const char *stage, double f)
{
    (void)f;
    int *calls = user;
    (*calls)++;
    return strcmp(stage, "write") == 0;
}

static void test_meshes(qtm_context *ctx, const char *tmp)
{
    char path[512];
    qtm_mesh *m = grid(40, 1), *r = NULL;
    /* .node/.ele */
    snprintf(path, sizeof path, "%s/g.ele", tmp);
    EXPECT(qtm_io_write_mesh(ctx, m, path) == QTM_OK);
    EXPECT(qtm_io_read_mesh(ctx, path, &r) == QTM_OK);
    EXPECT(r && same_mesh(m, r, 1));
    qtm_mesh_free(r);
    snprintf(path, sizeof path, "%s/g.node", tmp);
    EXPECT(qtm_io_read_mesh(ctx, path, &r) == QTM_OK); /* either name of the pair */
    EXPECT(r && same_mesh(m, r, 1));
    qtm_check_report rep;
    EXPECT(r && qtm_check_mesh_points(ctx, r, m->coords, m->nv, &rep) == QTM_OK && rep.valid);
    qtm_mesh_free(r);
    /* the .node file reads as a point set, bit-exact */
    qtm_input *in = NULL;
    EXPECT(qtm_io_read_node(ctx, path, &in) == QTM_OK);
    EXPECT(in && qtm_input_num_points(in) == m->nv &&
           memcmp(qtm_input_points(in), m->coords, m->nv * 16) == 0);
    qtm_input_free(in);
    /* .msh with regions (negative attribute: physical tags renumbered, order kept) */
    snprintf(path, sizeof path, "%s/g.msh", tmp);
    EXPECT(qtm_io_write_mesh(ctx, m, path) == QTM_OK);
    r = NULL;
    EXPECT(qtm_io_read_mesh(ctx, path, &r) == QTM_OK);
    if (r) {
        EXPECT(r->nv == m->nv && r->ne == m->ne && r->elem_attr);
        EXPECT(memcmp(r->coords, m->coords, m->nv * 16) == 0);
        EXPECT(qtm_check_mesh_points(ctx, r, m->coords, m->nv, &rep) == QTM_OK && rep.valid);
    }
    qtm_mesh_free(r);
    /* .msh with positive regions: exact round trip; elements grouped by region */
    for (size_t t = 0; t < m->ne; t++)
        m->elem_attr[t] = m->elem_attr[t] < 0 ? 3 : 9;
    EXPECT(qtm_io_write_mesh(ctx, m, path) == QTM_OK);
    r = NULL;
    EXPECT(qtm_io_read_mesh(ctx, path, &r) == QTM_OK);
    if (r) {
        size_t n3 = 0;
        for (size_t t = 0; t < r->ne; t++)
            n3 += r->elem_attr[t] == 3;
        EXPECT(n3 == m->ne / 2 && r->elem_attr[0] == 3 && r->elem_attr[r->ne - 1] == 9);
    }
    qtm_mesh_free(r);
    /* .msh without regions: identical */
    free(m->elem_attr);
    m->elem_attr = NULL;
    EXPECT(qtm_io_write_mesh(ctx, m, path) == QTM_OK);
    r = NULL;
    EXPECT(qtm_io_read_mesh(ctx, path, &r) == QTM_OK);
    EXPECT(r && same_mesh(m, r, 0) && !r->elem_attr);
    qtm_mesh_free(r);
    /* .vtu and .svg are written */
    struct stat sb;
    snprintf(path, sizeof path, "%s/g.vtu", tmp);
    EXPECT(qtm_io_write_mesh(ctx, m, path) == QTM_OK && stat(path, &sb) == 0 && sb.st_size > 1000);
    snprintf(path, sizeof path, "%s/g.svg", tmp);
    m->n_input = 0; /* no input points: the whole mesh, one "Z" per triangle */
    EXPECT(qtm_io_write_mesh(ctx, m, path) == QTM_OK && stat(path, &sb) == 0);
    {
        FILE *f = fopen(path, "rb");
        size_t nz = 0;
        int ch;
        while (f && (ch = getc(f)) != EOF)
            nz += ch == 'Z';
        if (f)
            fclose(f);
        EXPECT(nz == m->ne);
    }
    m->n_input = 5; /* the whole mesh by default; the input view frames the first 5
                       vertices (bottom row): fewer triangles */
    off_t whole = sb.st_size;
    EXPECT(qtm_io_write_mesh(ctx, m, path) == QTM_OK && stat(path, &sb) == 0);
    EXPECT(sb.st_size > whole); /* the same triangles plus the input dots */
    EXPECT(qtm_io_write_svg_view(ctx, m, path, QTM_SVG_VIEW_INPUT) == QTM_OK && stat(path, &sb) == 0);
    EXPECT(sb.st_size > 200 && sb.st_size < whole);
    /* unknown extension */
    snprintf(path, sizeof path, "%s/g.xyz", tmp);
    EXPECT(qtm_io_write_mesh(ctx, m, path) == QTM_ERR_USAGE && stat(path, &sb) != 0);
    /* failures leave nothing: missing directory; target is a directory */
    int before = count_entries(tmp);
    snprintf(path, sizeof path, "%s/nodir/g.msh", tmp);
    EXPECT(qtm_io_write_mesh(ctx, m, path) == QTM_ERR_IO);
    EXPECT(strstr(qtm_context_message(ctx), "nodir/g.msh") != NULL);
    snprintf(path, sizeof path, "%s/adir.msh", tmp);
    mkdir(path, 0755);
    before = count_entries(tmp);
    EXPECT(qtm_io_write_mesh(ctx, m, path) == QTM_ERR_IO);
    EXPECT(count_entries(tmp) == before); /* temporary file removed */
    rmdir(path);
    snprintf(path, sizeof path, "%s/adir", tmp);
    mkdir(path, 0755);
    snprintf(path, sizeof path, "%s/adir.ele", tmp);
    mkdir(path, 0755); /* the .ele half cannot be written: neither half may appear */
    before = count_entries(tmp);
    snprintf(path, sizeof path, "%s/adir.node", tmp);
    EXPECT(qtm_io_write_mesh(ctx, m, path) == QTM_ERR_IO);
    EXPECT(count_entries(tmp) == before && stat(path, &sb) != 0);
    /* a progress callback that cancels: every writer fails cleanly, nothing is left */
    int calls = 0;
    qtm_context_set_progress(ctx, cancel_at, &calls);
    before = count_entries(tmp);
    const char *exts[] = {"c.msh", "c.ele", "c.vtu", "c.svg", "c.vtk", "c.mesh", "c.off"};
    for (int i = 0; i < 7; i++) {
        snprintf(path, sizeof path, "%s/%s", tmp, exts[i]);
        EXPECT(qtm_io_write_mesh(ctx, m, path) == QTM_ERR_CANCELLED);
        EXPECT(strstr(qtm_context_message(ctx), "cancelled") != NULL);
    }
    EXPECT(calls >= 7 && count_entries(tmp) == before);
    qtm_context_set_progress(ctx, NULL, NULL);
    qtm_mesh_free(m);
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

/* Triangle's conventions: comments anywhere, blank lines, CRLF, 0-based numbering,
 * indices in any order, attributes and markers; exact strtod values. */
static void test_node_syntax(qtm_context *ctx, const char *tmp)
{
    char path[512];
    snprintf(path, sizeof path, "%s/syntax.node", tmp);
    write_text(path, "# header follows\n\n  4 2 1 1 # four points\r\n"
                     "\t0 1e-300 -0.0 0 0 # first: 0-based\n"
                     "2 0.1 0.2 9.5 1\n"
                     "\n# a comment line\n"
                     "3 0x1p-3 123456789012345678901234567890 1 -7\n"
                     "1 +5 -.5e1 2 3");
    qtm_input *in = NULL;
    EXPECT(qtm_io_read_node(ctx, path, &in) == QTM_OK);
    if (!in) {
        fprintf(stderr, "%s\n", qtm_context_message(ctx));
        return;
    }
    const double want[8] = {1e-300, -0.0, 5, -5, 0.1, 0.2, 0.125, 123456789012345678901234567890.0};
    EXPECT(qtm_input_num_points(in) == 4 && memcmp(qtm_input_points(in), want, sizeof want) == 0);
    qtm_input_free(in);
}

/* Gmsh: tetrahedra are read as a 3D mesh (triangles, lines and points skipped) and can
 * be written again; the checker refuses them cleanly. */
static void test_msh_tets(qtm_context *ctx, const char *tmp)
{
    char path[512];
    snprintf(path, sizeof path, "%s/tet.msh", tmp);
    write_text(path, "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
                     "$Comments\nanything $Nodes here\n$EndComments\n"
                     "$Entities\n0 0 1 1\n1 0 0 0 1 1 0 0 0\n7 0 0 0 1 1 1 1 42 0\n$EndEntities\n"
                     "$Nodes\n1 4 10 40\n3 7 0 4\n10\n20\n30\n40\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n$EndNodes\n"
                     "$Elements\n3 3 1 3\n2 1 2 1\n1 10 20 30\n3 7 4 1\n2 10 20 30 40\n"
                     "1 1 1 1\n3 10 20\n$EndElements\n");
    qtm_mesh *m = NULL;
    EXPECT(qtm_io_read_mesh(ctx, path, &m) == QTM_OK);
    if (!m) {
        fprintf(stderr, "%s\n", qtm_context_message(ctx));
        return;
    }
    EXPECT(m->dim == 3 && m->npe == 4 && m->nv == 4 && m->ne == 1);
    EXPECT(m->elems[0] == 0 && m->elems[3] == 3 && m->coords[11] == 1.0);
    EXPECT(m->elem_attr && m->elem_attr[0] == 42);
    qtm_check_report rep;
    EXPECT(qtm_check_mesh_points(ctx, m, NULL, 0, &rep) == QTM_ERR_USAGE && !rep.valid);
    snprintf(path, sizeof path, "%s/tet2.msh", tmp);
    EXPECT(qtm_io_write_mesh(ctx, m, path) == QTM_OK);
    qtm_mesh *r = NULL;
    EXPECT(qtm_io_read_mesh(ctx, path, &r) == QTM_OK);
    EXPECT(r && r->ne == 1 && r->npe == 4 && memcmp(r->coords, m->coords, 12 * sizeof(double)) == 0);
    qtm_mesh_free(r);
    snprintf(path, sizeof path, "%s/tet.vtu", tmp);
    EXPECT(qtm_io_write_mesh(ctx, m, path) == QTM_OK);
    /* sparse node tags (sorted map), MSH 4.1 and 2.2 */
    snprintf(path, sizeof path, "%s/sparse41.msh", tmp);
    write_text(path, "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 3 5 9000000\n2 1 0 3\n"
                     "9000000\n5\n77\n0 0 0\n1 0 0\n0 1 0\n$EndNodes\n$Elements\n1 1 1 1\n"
                     "2 1 2 1\n1 5 77 9000000\n$EndElements\n");
    qtm_mesh *s41 = NULL, *s22 = NULL;
    EXPECT(qtm_io_read_mesh(ctx, path, &s41) == QTM_OK);
    snprintf(path, sizeof path, "%s/sparse22.msh", tmp);
    write_text(path, "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n9000000 0 0 0\n5 1 0 0\n"
                     "77 0 1 0\n$EndNodes\n$Elements\n2\n1 15 2 0 1 5\n2 2 2 6 1 5 77 9000000\n"
                     "$EndElements\n");
    EXPECT(qtm_io_read_mesh(ctx, path, &s22) == QTM_OK);
    if (s41 && s22) {
        EXPECT(s41->ne == 1 && s22->ne == 1 && s41->elems[0] == 1 && s41->elems[1] == 2 &&
               s41->elems[2] == 0 && memcmp(s41->elems, s22->elems, 12) == 0);
        EXPECT(memcmp(s41->coords, s22->coords, 6 * sizeof(double)) == 0);
        EXPECT(!s41->elem_attr && s22->elem_attr && s22->elem_attr[0] == 6);
        EXPECT(qtm_check_mesh_points(ctx, s22, NULL, 0, &rep) == QTM_OK && rep.valid);
    } else {
        fprintf(stderr, "%s\n", qtm_context_message(ctx));
    }
    qtm_mesh_free(s41);
    qtm_mesh_free(s22);
    snprintf(path, sizeof path, "%s/tet.svg", tmp);
    EXPECT(qtm_io_write_mesh(ctx, m, path) == QTM_ERR_USAGE);
    qtm_mesh_free(m);
}

static void test_data(qtm_context *ctx, const char *data)
{
    char path[512];
    snprintf(path, sizeof path, "%s/uniform_1e3.node", data);
    qtm_input *in = NULL;
    EXPECT(qtm_io_read_node(ctx, path, &in) == QTM_OK);
    EXPECT(in && qtm_input_num_points(in) == 1000);
    if (in) {
        const double *p = qtm_input_points(in);
        EXPECT(p[0] == 0.4372008806278209 && p[1] == 0.8767156344180049);
    }
    qtm_input_free(in);
}

int main(int argc, char **argv)
{
    const char *data = argc > 1 ? argv[1] : "tests/data";
    char tmp[] = "/tmp/qtm_io_XXXXXX";
    if (!mkdtemp(tmp))
        return 3;
    qtm_context *ctx = qtm_context_new();
    test_format();
    test_parse();
    test_meshes(ctx, tmp);
    test_data(ctx, data);
    test_node_syntax(ctx, tmp);
    test_msh_tets(ctx, tmp);
    qtm_context_free(ctx);
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
    if (system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", tmp);
    if (failures)
        fprintf(stderr, "%d check(s) failed\n", failures);
    else
        printf("test_io_roundtrip: all passed\n");
    return failures ? 1 : 0;
}

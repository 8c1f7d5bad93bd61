/* Allocation failure, every one of them (issue 11 item 4): for each scenario the
 * allocations of one call are counted, then the call is repeated with the Nth
 * allocation failing, for every N. Each run must return QTM_ERR_NOMEM with a message
 * saying so (or QTM_OK with the same mesh, when the failed allocation was one the
 * code can do without: qsort's buffer in the C library, the mesher's template-quality
 * cache), never crash, and leave no
 * allocation behind (a live count kept by the wrappers below; no valgrind needed).
 * The same for every writer (no file left, not even a temporary) and reader.
 *
 * The wrappers replace malloc/calloc/realloc/free for this program (glibc lets a
 * program interpose them and exports the real ones as __libc_*). That is global state
 * of this test program only; the library has none. Not built under ASan, which owns
 * the allocator itself (tests/CMakeLists.txt). */
#include "qtmesh.h"
#include "core.h"
#include "io/mesh_reader.h"
#include "io/mesh_writer.h"
#include "io/poly_reader.h"
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "test_check.h"

extern void *__libc_malloc(size_t);
extern void *__libc_calloc(size_t, size_t);
extern void *__libc_realloc(void *, size_t);
extern void __libc_free(void *);

static int armed;
static long long n_alloc, fail_at, live;

/* a failed allocation sets errno as the C library's does, so a failed fopen says
 * "out of memory" rather than a stale reason */
static int should_fail(void)
{
    if (armed && ++n_alloc == fail_at) {
        errno = ENOMEM;
        return 1;
    }
    return 0;
}

void *malloc(size_t n)
{
    if (should_fail())
        return NULL;
    void *p = __libc_malloc(n);
    live += p != NULL;
    return p;
}

void *calloc(size_t k, size_t n)
{
    if (should_fail())
        return NULL;
    void *p = __libc_calloc(k, n);
    live += p != NULL;
    return p;
}

void *realloc(void *q, size_t n)
{
    if (should_fail())
        return NULL;
    void *p = __libc_realloc(q, n);
    if (!q)
        live += p != NULL;
    else if (n == 0 && !p)
        live--; /* realloc(q, 0) freed q */
    return p;
}

void free(void *p)
{
    live -= p != NULL;
    __libc_free(p);
}

/* ---- scenarios ------------------------------------------------------------------- */

typedef struct scenario {
    const char *name;
    const double *xy;
    size_t n;
    const uint32_t *seg;
    size_t nseg;
    const double *holes;
    size_t nholes;
    const double *regions; /* x, y, attr, max_area */
    size_t nregions;
    int guarantee, domain, coarsen;
} scenario;

/* One generate with allocation number `at` failing (0: none). Returns the status;
 * *nv, *ne the mesh size on success. */
static qtm_status run(const scenario *sc, long long at, size_t *nv, size_t *ne, char *msg, size_t len)
{
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_input_new(ctx, 2, &in);
    qtm_input_add_points(ctx, in, sc->n, sc->xy);
    if (sc->nseg)
        qtm_input_add_segments(ctx, in, sc->nseg, sc->seg, NULL);
    if (sc->nholes)
        qtm_input_add_holes(ctx, in, sc->nholes, sc->holes);
    for (size_t r = 0; r < sc->nregions; r++) {
        const double *q = sc->regions + 4 * r;
        qtm_input_add_regions(ctx, in, 1, q, q + 2, q + 3);
    }
    qtm_options opt;
    qtm_options_init(&opt);
    opt.guarantee = (qtm_guarantee)sc->guarantee;
    opt.domain = sc->domain;
    opt.coarsen = sc->coarsen;
    qtm_mesh *m = NULL;
    long long before = live;
    n_alloc = 0;
    fail_at = at;
    armed = 1;
    qtm_status st = qtm_generate(ctx, in, &opt, &m);
    armed = 0;
    if (st == QTM_OK) {
        *nv = qtm_mesh_num_vertices(m);
        *ne = qtm_mesh_num_elements(m);
    } else {
        CHECK(m == NULL, "%s, allocation %lld: a failed generate returned a mesh", sc->name, at);
    }
    snprintf(msg, len, "%s", qtm_context_message(ctx));
    qtm_mesh_free(m);
    CHECK(live == before, "%s, allocation %lld of %lld: %lld allocations left behind", sc->name, at,
          n_alloc, live - before);
    qtm_input_free(in);
    qtm_context_free(ctx);
    return st;
}

static void exhaust(const scenario *sc)
{
    size_t nv0 = 0, ne0 = 0, nv, ne;
    char msg[512];
    qtm_status st = run(sc, 0, &nv0, &ne0, msg, sizeof msg);
    CHECK(st == QTM_OK, "%s: %s", sc->name, msg);
    long long total = n_alloc;
    long long nomem = 0, recovered = 0;
    for (long long at = 1; at <= total; at++) {
        nv = ne = 0;
        st = run(sc, at, &nv, &ne, msg, sizeof msg);
        if (st == QTM_ERR_NOMEM) {
            nomem++;
            CHECK(strstr(msg, "memory") != NULL, "%s, allocation %lld: message '%s' does not say memory",
                  sc->name, at, msg);
        } else if (st == QTM_OK) {
            recovered++;
            CHECK(nv == nv0 && ne == ne0, "%s, allocation %lld: recovered with a different mesh (%zu/%zu vs %zu/%zu)",
                  sc->name, at, nv, ne, nv0, ne0);
        } else {
            CHECK(0, "%s, allocation %lld of %lld: status %d (%s), expected QTM_ERR_NOMEM", sc->name, at, total,
                  (int)st, msg);
        }
    }
    printf("  %-26s %6lld allocations: %lld -> out of memory, %lld done without (same mesh)\n", sc->name,
           total, nomem, recovered);
}

/* ---- files: every writer and reader ------------------------------------------------ */

static size_t dir_entries(const char *dir)
{
    size_t n = 0;
    DIR *d = opendir(dir);
    for (struct dirent *e; d && (e = readdir(d));)
        n += e->d_name[0] != '.';
    if (d)
        closedir(d);
    return n;
}

/* Writing m to DIR/out.EXT with each allocation failing in turn: out of memory (or the
 * I/O error of a failed fopen) and no file left behind, not even a temporary. */
static void exhaust_write(const qtm_mesh *m, const char *dir, const char *ext)
{
    char path[512];
    snprintf(path, sizeof path, "%s/out.%s", dir, ext);
    qtm_context *ctx = qtm_context_new();
    n_alloc = 0;
    fail_at = 0;
    armed = 1;
    qtm_status st = qtm_io_write_mesh(ctx, m, path);
    armed = 0;
    CHECK(st == QTM_OK, "write .%s: %s", ext, qtm_context_message(ctx));
    long long total = n_alloc;
    for (long long at = 1; at <= total; at++) {
        remove(path);
        if (strcmp(ext, "ele") == 0) {
            snprintf(path, sizeof path, "%s/out.node", dir);
            remove(path);
            snprintf(path, sizeof path, "%s/out.%s", dir, ext);
        }
        size_t before_files = dir_entries(dir);
        long long before = live;
        n_alloc = 0;
        fail_at = at;
        armed = 1;
        st = qtm_io_write_mesh(ctx, m, path);
        armed = 0;
        if (st == QTM_OK)
            continue; /* a buffer the C library did without */
        CHECK(st == QTM_ERR_NOMEM || st == QTM_ERR_INPUT, "write .%s, allocation %lld: status %d", ext, at, (int)st);
        CHECK(dir_entries(dir) == before_files, "write .%s, allocation %lld: a file was left behind", ext, at);
        CHECK(live == before, "write .%s, allocation %lld: %lld allocations left behind", ext, at, live - before);
    }
    printf("  write .%-19s %6lld allocations, each failed: no file, no leak\n", ext, total);
    qtm_context_free(ctx);
}

typedef qtm_status (*reader_fn)(qtm_context *, const char *, void **);
static qtm_status read_poly(qtm_context *c, const char *p, void **o) { return qtm_io_read_poly(c, p, (qtm_input **)o); }
static qtm_status read_mesh(qtm_context *c, const char *p, void **o) { return qtm_io_read_mesh(c, p, (qtm_mesh **)o); }

static void exhaust_read(const char *path, reader_fn rd, int is_mesh)
{
    qtm_context *ctx = qtm_context_new();
    void *obj = NULL;
    n_alloc = 0;
    fail_at = 0;
    armed = 1;
    qtm_status st = rd(ctx, path, &obj);
    armed = 0;
    CHECK(st == QTM_OK, "read %s: %s", path, qtm_context_message(ctx));
    if (is_mesh)
        qtm_mesh_free(obj);
    else
        qtm_input_free(obj);
    long long total = n_alloc;
    for (long long at = 1; at <= total; at++) {
        long long before = live;
        obj = NULL;
        n_alloc = 0;
        fail_at = at;
        armed = 1;
        st = rd(ctx, path, &obj);
        armed = 0;
        if (st == QTM_OK) {
            if (is_mesh)
                qtm_mesh_free(obj);
            else
                qtm_input_free(obj);
        } else {
            CHECK(obj == NULL, "read %s, allocation %lld: failed but returned an object", path, at);
            CHECK(st == QTM_ERR_NOMEM || st == QTM_ERR_INPUT, "read %s, allocation %lld: status %d", path, at,
                  (int)st);
        }
        CHECK(live == before, "read %s, allocation %lld: %lld allocations left behind", path, at, live - before);
    }
    const char *base = strrchr(path, '/');
    printf("  read %-21s %6lld allocations, each failed: clean\n", base ? base + 1 : path, total);
    qtm_context_free(ctx);
}

static void files(const scenario *sc)
{
    char dir[] = "/tmp/qtm_alloc_XXXXXX";
    if (!mkdtemp(dir)) {
        CHECK(0, "mkdtemp failed");
        return;
    }
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_input_new(ctx, 2, &in);
    qtm_input_add_points(ctx, in, sc->n, sc->xy);
    qtm_input_add_segments(ctx, in, sc->nseg, sc->seg, NULL);
    qtm_input_add_holes(ctx, in, sc->nholes, sc->holes);
    qtm_options opt;
    qtm_options_init(&opt);
    qtm_mesh *m = NULL;
    CHECK(qtm_generate(ctx, in, &opt, &m) == QTM_OK, "files: %s", qtm_context_message(ctx));
    static const char *ext[] = {"ele", "msh", "vtu", "vtk", "mesh", "off", "svg", "poly", "edge"};
    for (size_t i = 0; m && i < sizeof ext / sizeof ext[0]; i++)
        exhaust_write(m, dir, ext[i]);
    char path[512];
    snprintf(path, sizeof path, "%s/in.poly", dir);
    FILE *f = fopen(path, "w");
    if (f) {
        fprintf(f, "%zu 2 0 0\n", sc->n);
        for (size_t i = 0; i < sc->n; i++)
            fprintf(f, "%zu %.17g %.17g\n", i + 1, sc->xy[2 * i], sc->xy[2 * i + 1]);
        fprintf(f, "%zu 0\n", sc->nseg);
        for (size_t s = 0; s < sc->nseg; s++)
            fprintf(f, "%zu %u %u\n", s + 1, sc->seg[2 * s] + 1, sc->seg[2 * s + 1] + 1);
        fprintf(f, "%zu\n", sc->nholes);
        for (size_t h = 0; h < sc->nholes; h++)
            fprintf(f, "%zu %.17g %.17g\n", h + 1, sc->holes[2 * h], sc->holes[2 * h + 1]);
        fclose(f);
        exhaust_read(path, read_poly, 0);
    }
    if (m) {
        static const char *mesh_ext[] = {"ele", "msh"};
        for (size_t i = 0; i < 2; i++) {
            snprintf(path, sizeof path, "%s/back.%s", dir, mesh_ext[i]);
            if (qtm_io_write_mesh(ctx, m, path) == QTM_OK)
                exhaust_read(path, read_mesh, 1);
        }
    }
    qtm_mesh_free(m);
    qtm_input_free(in);
    qtm_context_free(ctx);
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", dir);
}

int main(void)
{
    double pts[2 * 12];
    uint64_t rs = 42;
    for (int i = 0; i < 24; i++)
        pts[i] = test_urand_state(&rs);
    static const double sq[] = {0, 0, 1, 0, 1, 1, 0, 1, .4, .4, .6, .4, .6, .6, .4, .6, .2, .8};
    static const uint32_t sqs[] = {0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4};
    static const double hole[] = {.5, .5};
    static const double region[] = {.2, .2, 1.5, 0.05};
    static const double wedge[] = {0, 0, 1, 0.05, 1, 0, 0.3, 0.005}; /* a 2.9 degree corner */
    static const uint32_t wedges[] = {0, 2, 2, 1, 1, 0};
    const scenario sc[] = {
        {"points, default (hull)", pts, 12, NULL, 0, NULL, 0, NULL, 0, QTM_GUARANTEE_ASPECT, QTM_DOMAIN_AUTO, 1},
        {"points, root box raw", pts, 12, NULL, 0, NULL, 0, NULL, 0, QTM_GUARANTEE_ASPECT, QTM_DOMAIN_ROOT, 0},
        {"points, box", pts, 6, NULL, 0, NULL, 0, NULL, 0, QTM_GUARANTEE_ASPECT, QTM_DOMAIN_BOX, 1},
        {"points, nonobtuse", pts, 5, NULL, 0, NULL, 0, NULL, 0, QTM_GUARANTEE_NONOBTUSE, QTM_DOMAIN_AUTO, 1},
        {"points, acute", pts, 3, NULL, 0, NULL, 0, NULL, 0, QTM_GUARANTEE_ACUTE, QTM_DOMAIN_AUTO, 1},
        {"square, hole, region", sq, 9, sqs, 8, hole, 1, region, 1, QTM_GUARANTEE_ASPECT, QTM_DOMAIN_AUTO, 1},
        {"small-angle wedge", wedge, 4, wedges, 3, NULL, 0, NULL, 0, QTM_GUARANTEE_ASPECT, QTM_DOMAIN_AUTO, 1},
    };
    for (size_t i = 0; i < sizeof sc / sizeof sc[0]; i++)
        exhaust(&sc[i]);
    files(&sc[5]);
    if (failures) {
        fprintf(stderr, "test_alloc_fail: %d failures\n", failures);
        return 1;
    }
    printf("test_alloc_fail: ok\n");
    return 0;
}

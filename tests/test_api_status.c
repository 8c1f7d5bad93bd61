/* The public statuses and the versioned options struct (issue 10 item 4):
 *  - every status has its own name, and each kind of failure gets its own status:
 *    cancelled, unsupported (valid input this version cannot mesh), I/O error;
 *  - qtm_options.struct_size: a caller built against an older header (a smaller
 *    struct) gets the library's defaults for the fields it does not have; a caller
 *    with fields this library does not know is refused unless they are zero; options
 *    never initialised are refused;
 *  - the library's messages name qtm_options fields, never the CLI's flags. */
#include "qtmesh.h"
#include "qtmesh_io.h"
#include "qtmesh_check.h"
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "test_check.h"

static qtm_input *square(qtm_context *ctx, int with_segments)
{
    const double xy[10] = {0, 0, 1, 0, 1, 1, 0, 1, 0.3, 0.6};
    const uint32_t seg[8] = {0, 1, 1, 2, 2, 3, 3, 0};
    qtm_input *in = NULL;
    CHECK(qtm_input_new(ctx, 2, &in) == QTM_OK && qtm_input_add_points(ctx, in, 5, xy) == QTM_OK, "input");
    if (with_segments)
        CHECK(qtm_input_add_segments(ctx, in, 4, seg, NULL) == QTM_OK, "segments");
    return in;
}

static int stop_now(void *user, const char *stage, double fraction)
{
    (void)user, (void)stage, (void)fraction;
    return 1;
}

static void names(void)
{
    const qtm_status all[] = {QTM_OK,       QTM_ERR_INPUT,     QTM_ERR_USAGE,       QTM_ERR_NOMEM, QTM_ERR_LIMIT,
                              QTM_ERR_INTERNAL, QTM_ERR_CANCELLED, QTM_ERR_UNSUPPORTED, QTM_ERR_IO};
    const char *want[] = {"ok", "input", "usage", "nomem", "limit", "internal", "cancelled", "unsupported", "io"};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        CHECK(strcmp(qtm_status_name(all[i]), want[i]) == 0, "status %d is '%s', want '%s'", (int)all[i],
              qtm_status_name(all[i]), want[i]);
    CHECK(strcmp(qtm_status_name((qtm_status)99), "unknown") == 0, "status 99");
}

static void distinct_statuses(void)
{
    qtm_context *ctx = qtm_context_new();
    qtm_mesh *m = NULL;
    /* cancelled by the progress callback */
    qtm_input *pts = square(ctx, 0);
    qtm_context_set_progress(ctx, stop_now, NULL);
    qtm_status st = qtm_generate(ctx, pts, NULL, &m);
    CHECK(st == QTM_ERR_CANCELLED && !m, "cancel: %d %s", (int)st, qtm_context_message(ctx));
    qtm_context_set_progress(ctx, NULL, NULL);
    /* unsupported: a guarantee this version has no construction for */
    qtm_input *poly = square(ctx, 1);
    qtm_options o;
    qtm_options_init(&o);
    o.guarantee = QTM_GUARANTEE_NONOBTUSE;
    st = qtm_generate(ctx, poly, &o, &m);
    CHECK(st == QTM_ERR_UNSUPPORTED && !m && strstr(qtm_context_message(ctx), "only the aspect-ratio"),
          "nonobtuse with segments: %d %s", (int)st, qtm_context_message(ctx));
    qtm_options_init(&o);
    o.guarantee = QTM_GUARANTEE_ACUTE;
    o.domain = QTM_DOMAIN_HULL;
    st = qtm_generate(ctx, pts, &o, &m);
    CHECK(st == QTM_ERR_UNSUPPORTED && !m, "acute hull: %d %s", (int)st, qtm_context_message(ctx));
    /* I/O: a missing input file, an output in a missing directory */
    qtm_input *rd = NULL;
    st = qtm_read_input(ctx, "/nonexistent-dir/in.node", &rd);
    CHECK(st == QTM_ERR_IO && !rd && strstr(qtm_context_message(ctx), "/nonexistent-dir/in.node"),
          "missing input: %d %s", (int)st, qtm_context_message(ctx));
    CHECK(qtm_generate(ctx, pts, NULL, &m) == QTM_OK && m, "mesh: %s", qtm_context_message(ctx));
    st = qtm_write_mesh(ctx, m, "/nonexistent-dir/out.msh");
    CHECK(st == QTM_ERR_IO && strstr(qtm_context_message(ctx), "nonexistent-dir/out.msh"), "write: %d %s",
          (int)st, qtm_context_message(ctx));
    qtm_mesh_free(m);
    m = NULL;
    /* the vertex limit: the library's words, not a flag */
    qtm_options_init(&o);
    o.max_vertices = 10;
    o.domain = QTM_DOMAIN_ROOT;
    st = qtm_generate(ctx, pts, &o, &m);
    const char *msg = qtm_context_message(ctx);
    CHECK(st == QTM_ERR_LIMIT && !m && strstr(msg, "vertex limit 10") && !strstr(msg, "--"),
          "limit: %d %s", (int)st, msg);
    qtm_input_free(pts);
    qtm_input_free(poly);
    qtm_context_free(ctx);
}

/* What an older caller's qtm_options looked like: the same fields up to `domain`
 * but nothing after (the library appends new fields at the end). */
typedef struct {
    size_t struct_size;
    qtm_guarantee guarantee;
    size_t max_vertices;
    int strict;
} older_options;

static void versioned_options(void)
{
    qtm_context *ctx = qtm_context_new();
    qtm_input *pts = square(ctx, 0);
    qtm_mesh *m = NULL;
    qtm_mesh_info info;
    /* never initialised */
    qtm_options z;
    memset(&z, 0, sizeof z);
    qtm_status st = qtm_generate(ctx, pts, &z, &m);
    CHECK(st == QTM_ERR_USAGE && !m && strstr(qtm_context_message(ctx), "qtm_options_init"),
          "zeroed options: %d %s", (int)st, qtm_context_message(ctx));
    z.struct_size = (size_t)1 << 40; /* garbage: refused without reading past z */
    st = qtm_generate(ctx, pts, &z, &m);
    CHECK(st == QTM_ERR_USAGE && !m, "garbage struct_size: %d %s", (int)st, qtm_context_message(ctx));
    /* an older caller: init writes only its bytes, generate uses defaults for the
     * rest (coarsen 1, domain auto: the reduced hull mesh) */
    unsigned char buf[sizeof(qtm_options) + 64];
    memset(buf, 0xAB, sizeof buf);
    qtm_options_init_size((qtm_options *)buf, sizeof(older_options));
    for (size_t i = sizeof(older_options); i < sizeof buf; i++)
        CHECK(buf[i] == 0xAB, "init wrote byte %zu past the caller's struct", i);
    older_options old;
    memcpy(&old, buf, sizeof old);
    CHECK(old.struct_size == sizeof old && old.guarantee == QTM_GUARANTEE_ASPECT && old.max_vertices == 0 &&
              old.strict == 0,
          "older defaults");
    old.strict = 1;
    st = qtm_generate(ctx, pts, (const qtm_options *)&old, &m);
    CHECK(st == QTM_OK && m, "older caller: %d %s", (int)st, qtm_context_message(ctx));
    qtm_mesh_get_info(m, &info);
    CHECK(info.domain == QTM_DOMAIN_HULL && info.reduced == 1, "older caller got defaults: domain %d reduced %d",
          info.domain, info.reduced);
    qtm_mesh_free(m);
    m = NULL;
    /* a newer caller: unknown fields that are zero are fine, set ones are refused */
    memset(buf, 0xCD, sizeof buf);
    qtm_options_init_size((qtm_options *)buf, sizeof buf);
    qtm_options now;
    memcpy(&now, buf, sizeof now);
    CHECK(now.struct_size == sizeof buf && now.coarsen == 1 && now.domain == QTM_DOMAIN_AUTO, "newer init");
    for (size_t i = sizeof(qtm_options); i < sizeof buf; i++)
        CHECK(buf[i] == 0, "init left byte %zu of the newer caller's fields unset", i);
    st = qtm_generate(ctx, pts, (const qtm_options *)buf, &m);
    CHECK(st == QTM_OK && m, "newer caller, unknown fields zero: %d %s", (int)st, qtm_context_message(ctx));
    qtm_mesh_free(m);
    m = NULL;
    buf[sizeof(qtm_options) + 3] = 1;
    st = qtm_generate(ctx, pts, (const qtm_options *)buf, &m);
    CHECK(st == QTM_ERR_UNSUPPORTED && !m && strstr(qtm_context_message(ctx), "does not know"),
          "newer caller with a field set: %d %s", (int)st, qtm_context_message(ctx));
    qtm_input_free(pts);
    qtm_context_free(ctx);
}

/* A program built against 0.1's qtmesh_check.h passes the smaller report: accepted,
 * and nothing written past it. */
static void old_report(void)
{
    qtm_context *ctx = qtm_context_new();
    qtm_input *pts = square(ctx, 0);
    qtm_mesh *m = NULL;
    CHECK(qtm_generate(ctx, pts, NULL, &m) == QTM_OK, "mesh");
    unsigned char buf[sizeof(qtm_check_report) + 16];
    memset(buf, 0xEE, sizeof buf);
    qtm_check_report *r = (qtm_check_report *)buf;
    size_t old = offsetof(qtm_check_report, num_faces);
    memset(buf, 0, old);
    r->size = old;
    CHECK(qtm_check_mesh(ctx, m, pts, r) == QTM_OK && r->valid, "0.1-sized report: %s", qtm_context_message(ctx));
    for (size_t i = old; i < sizeof buf; i++)
        CHECK(buf[i] == 0xEE, "byte %zu past the 0.1 report was written", i);
    r->size = old + 8;
    CHECK(qtm_check_mesh(ctx, m, pts, r) == QTM_ERR_USAGE, "an unknown report size is refused");
    qtm_mesh_free(m);
    qtm_input_free(pts);
    qtm_context_free(ctx);
}

int main(void)
{
    names();
    old_report();
    distinct_statuses();
    versioned_options();
    if (failures) {
        printf("test_api_status: %d failure(s)\n", failures);
        return 1;
    }
    printf("test_api_status: ok (statuses, versioned options, library messages)\n");
    return 0;
}

/* Fuzz target: the bytes decode to a small PSLG (points, segments, holes, regions)
 * meshed by qtm_generate. Either generation fails with a status and a message and no
 * mesh, or the mesh passes the checker against the input (valid, every input point a
 * vertex, every segment a chain of edges, no hole covered) and meets the bounds it
 * claims in qtm_mesh_info and the max size. QTM_ERR_INTERNAL (the mesher's own check
 * refusing its mesh: issue 11 item 2) is printed but not a crash, unless the target is
 * built with -DQTM_FUZZ_STRICT.
 * Bytes: [flags] [points] [segments] [holes|regions<<2] then the points' coordinates,
 * the segments (two index bytes each, taken modulo the point count), the holes and the
 * regions (coordinates, one attribute byte); bytes past the end read as 0.
 * flags: bits 0-1 guarantee (3: aspect), bits 2-3 coordinates (0 int8, 1 int16 / 256,
 * 2 raw doubles, 3 1e3 + int8 * 1e-3: an offset of 1e6 spacings), bit 4 max size, bit 5 raw (no coarsening),
 * bit 6 strict (duplicates are an error). */
#include "check/mesh_check.h"
#include "fuzz_util.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct cursor {
    const uint8_t *d;
    size_t n, at;
} cursor;

static uint8_t byte(cursor *c)
{
    return c->at < c->n ? c->d[c->at++] : 0;
}

static double coord(cursor *c, int coding)
{
    switch (coding) {
    case 0:
        return (double)(int8_t)byte(c);
    case 1: {
        int v = (int16_t)(uint16_t)(byte(c) | byte(c) << 8);
        return v / 256.0;
    }
    case 2: {
        uint8_t b[8];
        for (int i = 0; i < 8; i++)
            b[i] = byte(c);
        double v;
        memcpy(&v, b, sizeof v);
        return v;
    }
    default: /* an offset of 1e6 spacings (1e6 + int8 * 1e-3 fails the check today:
                fuzz/known/README.md) */
        return 1e3 + (double)(int8_t)byte(c) * 1e-3;
    }
}

static void broken(const char *what, const qtm_context *ctx)
{
    fprintf(stderr, "generate_pslg: %s (%s)\n", what, qtm_context_message(ctx));
    abort();
}

/* A mesh that fails the checker or its bounds (the marker line: fuzz/run_ci.sh). */
static void mesh_wrong(const char *what, const qtm_context *ctx)
{
    fprintf(stderr, "qtm-fuzz: mesh check failed: %s (%s)\n", what, qtm_context_message(ctx));
    abort();
}

static void check_mesh(qtm_context *ctx, const qtm_mesh *m, const double *p, size_t n, const uint32_t *seg,
                       size_t nseg, const double *holes, size_t nholes, double max_size)
{
    qtm_check_report rep;
    qtm_check_pslg pslg = {seg, nseg, holes, nholes};
    qtm_status st = qtm_check_mesh_pslg(ctx, m, p, n, nseg || nholes ? &pslg : NULL, &rep);
    if (st == QTM_ERR_NOMEM)
        return;
    if (st != QTM_OK)
        broken("the checker failed", ctx);
    if (!rep.valid) {
        fprintf(stderr, "invalid: bad %zu inverted %zu zero %zu nonmanifold %zu hanging %zu overlap %d missing input "
                        "%zu missing segments %zu covered holes %zu area mismatch %d\n",
                rep.num_bad_elements, rep.num_inverted, rep.num_zero_area, rep.num_nonmanifold_edges,
                rep.num_hanging, rep.overlap, rep.num_missing_input, rep.num_missing_segments,
                rep.num_covered_holes, rep.area_mismatch);
        mesh_wrong("the mesh fails the check", ctx);
    }
    qtm_mesh_info info; /* the bounds the construction claims */
    qtm_mesh_get_info(m, &info);
    const qtm_quality *q = &rep.quality;
    if (q->max_aspect > info.max_aspect * (1 + 1e-9) || q->min_angle_deg < info.min_angle_deg - 1e-9 ||
        q->max_angle_deg > info.max_angle_deg + 1e-9) {
        fprintf(stderr, "aspect %.17g (<= %g), angles %.17g .. %.17g (claimed %g .. %g)\n", q->max_aspect,
                info.max_aspect, q->min_angle_deg, q->max_angle_deg, info.min_angle_deg, info.max_angle_deg);
        mesh_wrong("the mesh misses its claimed bounds", ctx);
    }
    if (max_size > 0) {
        const double *v = qtm_mesh_vertices(m);
        const uint32_t *e = qtm_mesh_elements(m);
        for (size_t t = 0; t < qtm_mesh_num_elements(m); t++)
            for (int k = 0; k < 3; k++) {
                const double *a = v + 2 * (size_t)e[3 * t + k], *b = v + 2 * (size_t)e[3 * t + (k + 1) % 3];
                if (hypot(b[0] - a[0], b[1] - a[1]) > max_size * (1 + 1e-9))
                    mesh_wrong("an edge is longer than the max size", ctx);
            }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 4)
        return 0;
    cursor c = {data, size, 4};
    uint8_t flags = data[0];
    int coding = (flags >> 2) & 3;
    size_t n = 3 + data[1] % 30, nseg = data[2] % 40, nholes = data[3] % 4, nreg = (data[3] >> 2) % 4;
    double p[2 * 32], holes[2 * 4], reg[2 * 4], attr[4];
    uint32_t seg[2 * 40];
    for (size_t i = 0; i < 2 * n; i++)
        p[i] = coord(&c, coding);
    for (size_t i = 0; i < 2 * nseg; i++)
        seg[i] = byte(&c) % n;
    for (size_t i = 0; i < 2 * nholes; i++)
        holes[i] = coord(&c, coding);
    for (size_t i = 0; i < nreg; i++) {
        reg[2 * i] = coord(&c, coding);
        reg[2 * i + 1] = coord(&c, coding);
        attr[i] = byte(&c);
    }
    qtm_options opt;
    qtm_options_init(&opt);
    opt.guarantee = (flags & 3) == 3 ? QTM_GUARANTEE_ASPECT : (qtm_guarantee)(flags & 3);
    opt.max_vertices = 50000; /* keep each run short: a bigger mesh is a LIMIT refusal */
    opt.coarsen = !(flags & 32);
    opt.strict = (flags & 64) != 0;
    if (flags & 16) {
        double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
        for (size_t i = 0; i < 2 * n; i++)
            if (isfinite(p[i])) {
                lo[i % 2] = fmin(lo[i % 2], p[i]);
                hi[i % 2] = fmax(hi[i % 2], p[i]);
            }
        double spread = fmax(hi[0] - lo[0], hi[1] - lo[1]);
        if (isfinite(spread) && spread > 0)
            opt.max_size = spread / (2 + byte(&c) % 6);
    }
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_mesh *m = NULL;
    if (ctx && qtm_input_new(ctx, 2, &in) == QTM_OK && qtm_input_add_points(ctx, in, n, p) == QTM_OK &&
        qtm_input_add_segments(ctx, in, nseg, seg, NULL) == QTM_OK &&
        qtm_input_add_holes(ctx, in, nholes, holes) == QTM_OK &&
        qtm_input_add_regions(ctx, in, nreg, reg, attr, NULL) == QTM_OK) {
        qtm_status st = qtm_generate(ctx, in, &opt, &m);
        if (getenv("QTM_FUZZ_VERBOSE"))
            fprintf(stderr, "%zu points, %zu segments, %zu holes, %zu regions, guarantee %d: status %d, %zu triangles %s\n",
                    n, nseg, nholes, nreg, (int)opt.guarantee, (int)st, m ? qtm_mesh_num_elements(m) : 0,
                    qtm_context_message(ctx));
        if (st == QTM_OK) {
            check_mesh(ctx, m, p, n, seg, nseg, holes, nholes, opt.max_size);
        } else if (!qtm_context_message(ctx)[0] || m) {
            broken("a failure must say why and return no mesh", ctx);
        } else if (st == QTM_ERR_INTERNAL) {
#ifdef QTM_FUZZ_STRICT
            broken("internal error", ctx);
#else
            static int told;
            if (!told++)
                fprintf(stderr, "generate_pslg: internal error (not a crash; -DQTM_FUZZ_STRICT aborts): %s\n",
                        qtm_context_message(ctx));
#endif
        }
    }
    qtm_mesh_free(m);
    qtm_input_free(in);
    qtm_context_free(ctx);
    return 0;
}

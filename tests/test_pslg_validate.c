/* PSLG validation: the files in poly/invalid/ (crossing, overlap, T through a vertex,
 * zero length, coincident endpoints, duplicates, hole outside, open boundary) must fail
 * with the expected text and FILE:LINE; and the quadtree-bucketed checks must agree
 * with a brute-force all-pairs oracle on seeded random segment sets full of
 * degeneracies (shared endpoints, collinear pieces, vertices on segments). */
#include "core.h"
#include "geom/predicates.h"
#include "io/poly_reader.h"
#include "pslg/pslg.h"
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "test_check.h"


static void free_input(qtm_input *in)
{
    qtm__input_free_pslg(in);
    qtm_input_free(in);
}

static void test_invalid_files(qtm_context *ctx, const char *data)
{
    char dir[4096], path[4400];
    snprintf(dir, sizeof dir, "%s/poly/invalid", data);
    DIR *d = opendir(dir);
    CHECK(d != NULL, "cannot list %s", dir);
    int n = 0;
    for (struct dirent *e; d && (e = readdir(d));) {
        size_t len = strlen(e->d_name);
        if (len < 5 || strcmp(e->d_name + len - 5, ".poly") != 0)
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        char expect[256] = "";
        FILE *f = fopen(path, "r");
        if (f) {
            char buf[300];
            if (fgets(buf, sizeof buf, f) && strncmp(buf, "# expect: ", 10) == 0)
                snprintf(expect, sizeof expect, "%.200s", buf + 10);
            expect[strcspn(expect, "\r\n")] = '\0';
            fclose(f);
        }
        CHECK(expect[0], "%s: no expectation", path);
        qtm_input *in = NULL;
        qtm_status st = qtm_io_read_poly(ctx, path, &in);
        CHECK(st == QTM_OK, "%s must be readable: %s", path, qtm_context_message(ctx));
        if (st)
            continue;
        qtm_pslg *g = NULL;
        st = qtm_pslg_build(ctx, in, QTM_PSLG_DOMAIN, &g);
        const char *msg = qtm_context_message(ctx);
        CHECK(st == QTM_ERR_INPUT && !g, "%s: status %d", e->d_name, (int)st);
        CHECK(strstr(msg, expect) != NULL, "%s: '%s' should contain '%s'", e->d_name, msg,
              expect);
        char where[4500];
        snprintf(where, sizeof where, "%s:", path);
        CHECK(strncmp(msg, where, strlen(where)) == 0, "%s: '%s' should name the file",
              e->d_name, msg);
        printf("  %-26s %s\n", e->d_name, msg + strlen(dir) + 1);
        qtm_pslg_free(g);
        free_input(in);
        n++;
    }
    if (d)
        closedir(d);
    CHECK(n >= 8, "only %d invalid files", n);
}

/* ---- random sets vs brute force -------------------------------------------------- */

static uint64_t rng = 99;
static uint32_t rnd(uint32_t n)
{
    uint64_t z = (rng += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return (uint32_t)((z ^ (z >> 31)) % n);
}

/* The message qtm_pslg_build must give, by brute force over all pairs. */
static void oracle(size_t nv, const double *pts, size_t ns, const uint32_t *seg, char *msg,
                   size_t len)
{
    msg[0] = '\0';
    uint32_t *canon = malloc(nv * sizeof *canon);
    for (size_t i = 0; i < nv; i++) {
        canon[i] = (uint32_t)i;
        for (size_t j = 0; j < i; j++)
            if (pts[2 * j] == pts[2 * i] && pts[2 * j + 1] == pts[2 * i + 1]) {
                canon[i] = (uint32_t)j;
                break;
            }
    }
    uint32_t *c = malloc(2 * ns * sizeof *c);
    for (size_t k = 0; k < 2 * ns; k++)
        c[k] = canon[seg[k]];
    for (size_t s = 0; s < ns && !msg[0]; s++)
        if (c[2 * s] == c[2 * s + 1])
            snprintf(msg, len, "segment %zu has zero length", s + 1);
    for (size_t b = 0; b < ns && !msg[0]; b++)
        for (size_t a = 0; a < b && !msg[0]; a++)
            if ((c[2 * a] == c[2 * b] && c[2 * a + 1] == c[2 * b + 1]) ||
                (c[2 * a] == c[2 * b + 1] && c[2 * a + 1] == c[2 * b]))
                snprintf(msg, len, "segment %zu duplicates segment %zu", b + 1, a + 1);
    for (int rank = 1; rank <= 2 && !msg[0]; rank++)
        for (size_t a = 0; a < ns && !msg[0]; a++)
            for (size_t b = a + 1; b < ns && !msg[0]; b++) {
                qtm_segx r = qtm_pred_segments(pts + 2 * c[2 * a], pts + 2 * c[2 * a + 1],
                                               pts + 2 * c[2 * b], pts + 2 * c[2 * b + 1]);
                if (rank == 1 && r == QTM_SEGX_PROPER)
                    snprintf(msg, len, "segments %zu and %zu cross", a + 1, b + 1);
                if (rank == 2 && r == QTM_SEGX_OVERLAP)
                    snprintf(msg, len, "segments %zu and %zu overlap", a + 1, b + 1);
            }
    for (size_t s = 0; s < ns && !msg[0]; s++)
        for (size_t w = 0; w < nv && !msg[0]; w++) {
            if (canon[w] != w || w == c[2 * s] || w == c[2 * s + 1])
                continue;
            if (qtm_pred_on_segment_interior(pts + 2 * c[2 * s], pts + 2 * c[2 * s + 1],
                                             pts + 2 * w))
                snprintf(msg, len, "segment %zu passes through vertex %zu", s + 1, w + 1);
        }
    free(canon);
    free(c);
}

static void test_random(qtm_context *ctx)
{
    int nvalid = 0, ninvalid = 0;
    for (int iter = 0; iter < 3000; iter++) {
        size_t nv = 4 + rnd(60), ns = 1 + rnd(iter % 3 ? 4 + (uint32_t)nv / 6 : 12 + (uint32_t)nv / 2);
        int grid = 3 + (int)rnd(30);
        double scale = (iter % 3 == 0) ? 1e-7 : (iter % 3 == 1 ? 1.0 : 3e5);
        double off = (iter % 4 == 0) ? 1e12 : 0.0;
        if (iter % 5 == 0) { /* a rounded bounding-box centre (a past bug: points at the
                              * extremes fell outside the bucketing root) */
            off = 1e9 + 0.123;
            scale = 0.0371;
        }
        double *pts = malloc(2 * nv * sizeof *pts);
        uint32_t *seg = malloc(2 * ns * sizeof *seg);
        for (size_t i = 0; i < 2 * nv; i++)
            pts[i] = off + scale * (double)rnd((uint32_t)grid);
        /* sparse segments make valid sets likely: short ones between near points */
        for (size_t s = 0; s < ns; s++) {
            uint32_t a = rnd((uint32_t)nv), b = rnd((uint32_t)nv);
            if (iter % 2) {
                for (int tries = 0; tries < 20; tries++) {
                    uint32_t t = rnd((uint32_t)nv);
                    double dx = pts[2 * t] - pts[2 * a], dy = pts[2 * t + 1] - pts[2 * a + 1];
                    double lim = scale * 2.5;
                    if (t != a && dx * dx + dy * dy <= lim * lim) {
                        b = t;
                        break;
                    }
                }
            }
            seg[2 * s] = a;
            seg[2 * s + 1] = b;
        }
        char expect[256];
        oracle(nv, pts, ns, seg, expect, sizeof expect);
        qtm_input *in = NULL;
        qtm_input_new(ctx, 2, &in);
        qtm_input_add_points(ctx, in, nv, pts);
        qtm_input_add_segments(ctx, in, ns, seg, NULL);
        qtm_pslg *g = NULL;
        qtm_status st = qtm_pslg_build(ctx, in, 0, &g);
        if (expect[0]) {
            ninvalid++;
            CHECK(st == QTM_ERR_INPUT, "iter %d: accepted, oracle says '%s'", iter, expect);
            CHECK(st != QTM_ERR_INPUT || strncmp(qtm_context_message(ctx), expect,
                                                 strlen(expect)) == 0,
                  "iter %d: message '%s', oracle '%s'", iter, qtm_context_message(ctx),
                  expect);
        } else {
            nvalid++;
            CHECK(st == QTM_OK, "iter %d: rejected valid set: %s", iter,
                  qtm_context_message(ctx));
        }
        qtm_pslg_free(g);
        free_input(in);
        free(pts);
        free(seg);
    }
    printf("random sets: %d valid, %d invalid, all agree with the brute-force oracle\n",
           nvalid, ninvalid);
    CHECK(nvalid > 300 && ninvalid > 300, "unbalanced random sets");
}

/* A larger valid set (a fine grid of disjoint short segments) and a single crossing
 * added to it: exercises deeper bucketing. */
static void test_large(qtm_context *ctx)
{
    const int k = 60;
    size_t nv = (size_t)k * k * 2 + 4, ns = (size_t)k * k + 2;
    double *pts = malloc(2 * nv * sizeof *pts);
    uint32_t *seg = malloc(2 * ns * sizeof *seg);
    size_t p = 0, s = 0;
    for (int i = 0; i < k; i++)
        for (int j = 0; j < k; j++) {
            pts[2 * p] = i;
            pts[2 * p + 1] = j;
            pts[2 * p + 2] = i + 0.5;
            pts[2 * p + 3] = j + 0.25 * (j % 3);
            seg[2 * s] = (uint32_t)p;
            seg[2 * s + 1] = (uint32_t)p + 1;
            p += 2;
            s++;
        }
    /* a long segment through an empty corridor (valid), then one crossing a grid
     * segment */
    double extra[8] = {0.75, -0.25, 0.75, k, 0.25, -0.2, 0.25, 0.1};
    memcpy(pts + 2 * p, extra, sizeof extra);
    seg[2 * s] = (uint32_t)p;
    seg[2 * s + 1] = (uint32_t)p + 1;
    seg[2 * s + 2] = (uint32_t)p + 2;
    seg[2 * s + 3] = (uint32_t)p + 3;
    qtm_input *in = NULL;
    qtm_input_new(ctx, 2, &in);
    qtm_input_add_points(ctx, in, nv, pts);
    qtm_input_add_segments(ctx, in, ns - 1, seg, NULL);
    qtm_pslg *g = NULL;
    char expect[256];
    oracle(nv, pts, ns - 1, seg, expect, sizeof expect);
    qtm_status st = qtm_pslg_build(ctx, in, 0, &g);
    CHECK(expect[0] == 0 && st == QTM_OK, "grid: oracle '%s', got %d %s", expect, (int)st,
          qtm_context_message(ctx));
    qtm_pslg_free(g);
    g = NULL;
    qtm_input_add_segments(ctx, in, 1, seg + 2 * (ns - 1), NULL);
    oracle(nv, pts, ns, seg, expect, sizeof expect);
    st = qtm_pslg_build(ctx, in, 0, &g);
    CHECK(expect[0] && st == QTM_ERR_INPUT &&
              strncmp(qtm_context_message(ctx), expect, strlen(expect)) == 0,
          "grid + crossing: oracle '%s', got '%s'", expect, qtm_context_message(ctx));
    printf("grid of %zu segments: ok (%s)\n", ns, expect);
    qtm_pslg_free(g);
    free_input(in);
    free(pts);
    free(seg);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s DATA_DIR\n", argv[0]);
        return 2;
    }
    qtm_context *ctx = qtm_context_new();
    test_invalid_files(ctx, argv[1]);
    test_random(ctx);
    test_large(ctx);
    qtm_context_free(ctx);
    if (failures) {
        fprintf(stderr, "%d failures\n", failures);
        return 1;
    }
    return 0;
}

/* Nearest foreign neighbours (crowding rules C1, C3 of Sec. 5): the branch-and-bound
 * queries against a brute-force scan over all vertices and segments, on every test
 * input and on seeded random valid PSLGs; pieces are whole segments and random
 * sub-pieces. */
#include "core.h"
#include "io/poly_reader.h"
#include "pslg/pslg.h"
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "test_check.h"


static uint64_t rng = 5;
static double urand(void) { return test_urand_state(&rng); }

static double d2_pt_seg(const double *x, const double *a, const double *b)
{
    double ux = b[0] - a[0], uy = b[1] - a[1], wx = x[0] - a[0], wy = x[1] - a[1];
    double uu = ux * ux + uy * uy, t = uu > 0 ? (wx * ux + wy * uy) / uu : 0;
    t = t < 0 ? 0 : (t > 1 ? 1 : t);
    return (wx - t * ux) * (wx - t * ux) + (wy - t * uy) * (wy - t * uy);
}

static double brute(const qtm_pslg *g, int is_vertex, uint32_t v, uint32_t s, const double *p,
                    const double *q)
{
    double best = INFINITY;
    uint32_t s0 = is_vertex ? v : g->seg[2 * s], s1 = is_vertex ? v : g->seg[2 * s + 1];
    for (uint32_t w = 0; w < g->nv; w++) {
        if (g->canon[w] != w || w == s0 || w == s1)
            continue;
        const double *x = g->pts + 2 * w;
        best = fmin(best, d2_pt_seg(x, p, q));
    }
    for (uint32_t t = 0; t < g->nseg; t++) {
        uint32_t t0 = g->seg[2 * t], t1 = g->seg[2 * t + 1];
        if (t0 == s0 || t0 == s1 || t1 == s0 || t1 == s1)
            continue;
        const double *a = g->pts + 2 * t0, *b = g->pts + 2 * t1;
        double d = fmin(fmin(d2_pt_seg(p, a, b), d2_pt_seg(q, a, b)),
                        fmin(d2_pt_seg(a, p, q), d2_pt_seg(b, p, q)));
        best = fmin(best, d);
    }
    return best;
}

static int close_enough(double a, double b)
{
    if (a == b)
        return 1;
    return fabs(a - b) <= 1e-12 * fmax(fabs(a), fabs(b));
}

static long check_all(const qtm_pslg *g, const char *name)
{
    long n = 0;
    for (uint32_t v = 0; v < g->nv; v++) {
        if (g->canon[v] != v)
            continue;
        const double *p = g->pts + 2 * v;
        double got = qtm_pslg_foreign_dist2_vertex(g, v), want = brute(g, 1, v, 0, p, p);
        CHECK(close_enough(got, want), "%s: vertex %u: %.17g, brute force %.17g", name, v + 1,
              got, want);
        n++;
    }
    for (uint32_t s = 0; s < g->nseg; s++) {
        const double *a = g->pts + 2 * g->seg[2 * s], *b = g->pts + 2 * g->seg[2 * s + 1];
        double got = qtm_pslg_foreign_dist2_piece(g, s, a, b), want = brute(g, 0, 0, s, a, b);
        CHECK(close_enough(got, want), "%s: segment %u: %.17g, brute force %.17g", name, s + 1,
              got, want);
        double t0 = urand(), t1 = urand();
        double p[2] = {a[0] + t0 * (b[0] - a[0]), a[1] + t0 * (b[1] - a[1])};
        double q[2] = {a[0] + t1 * (b[0] - a[0]), a[1] + t1 * (b[1] - a[1])};
        got = qtm_pslg_foreign_dist2_piece(g, s, p, q);
        want = brute(g, 0, 0, s, p, q);
        CHECK(close_enough(got, want), "%s: piece of segment %u: %.17g, brute force %.17g",
              name, s + 1, got, want);
        n += 2;
    }
    return n;
}

static void free_input(qtm_input *in)
{
    qtm__input_free_pslg(in);
    qtm_input_free(in);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s DATA_DIR\n", argv[0]);
        return 2;
    }
    qtm_context *ctx = qtm_context_new();
    char path[4400];
    long n = 0;
    /* every test input */
    const char *dirs[2] = {"", "/poly"};
    for (int d = 0; d < 2; d++) {
        snprintf(path, sizeof path, "%s%s", argv[1], dirs[d]);
        DIR *dir = opendir(path);
        for (struct dirent *e; dir && (e = readdir(dir));) {
            size_t len = strlen(e->d_name);
            if (len < 5 || strcmp(e->d_name + len - 5, ".poly") != 0)
                continue;
            snprintf(path, sizeof path, "%s%s/%s", argv[1], dirs[d], e->d_name);
            qtm_input *in = NULL;
            qtm_pslg *g = NULL;
            if (qtm_io_read_poly(ctx, path, &in) || qtm_pslg_build(ctx, in, 0, &g)) {
                CHECK(0, "%s: %s", path, qtm_context_message(ctx));
            } else {
                n += check_all(g, e->d_name);
            }
            qtm_pslg_free(g);
            free_input(in);
        }
        if (dir)
            closedir(dir);
    }
    /* random valid PSLGs: short segments between nearby random points */
    int built = 0;
    for (int it = 0; it < 300; it++) {
        size_t nv = 10 + (size_t)(urand() * 300), ns = nv / 3;
        double *pts = malloc(2 * nv * sizeof *pts);
        uint32_t *seg = malloc(2 * ns * sizeof *seg);
        double scale = it % 3 == 0 ? 1e-6 : 1.0, off = it % 4 == 0 ? 1e9 : 0.0;
        for (size_t i = 0; i < 2 * nv; i++)
            pts[i] = off + scale * urand();
        for (size_t s = 0; s < ns; s++) {
            uint32_t a = (uint32_t)(urand() * (double)nv), b = (a + 1) % (uint32_t)nv;
            /* (when a repeat is dropped below, s and ns both step back) */
            double bestd = INFINITY;
            for (uint32_t t = 0; t < nv; t++) {
                double dx = pts[2 * t] - pts[2 * a], dy = pts[2 * t + 1] - pts[2 * a + 1];
                if (t != a && dx * dx + dy * dy < bestd) {
                    bestd = dx * dx + dy * dy;
                    b = t;
                }
            }
            seg[2 * s] = a;
            seg[2 * s + 1] = b;
            for (size_t r = 0; r < s; r++) /* mutual nearest neighbours: drop the repeat */
                if ((seg[2 * r] == a && seg[2 * r + 1] == b) ||
                    (seg[2 * r] == b && seg[2 * r + 1] == a)) {
                    s--;
                    ns--;
                    break;
                }
        }
        qtm_input *in = NULL;
        qtm_pslg *g = NULL;
        qtm_input_new(ctx, 2, &in);
        qtm_input_add_points(ctx, in, nv, pts);
        qtm_input_add_segments(ctx, in, ns, seg, NULL);
        if (qtm_pslg_build(ctx, in, 0, &g) == QTM_OK) {
            n += check_all(g, "random");
            built++;
        }
        qtm_pslg_free(g);
        free_input(in);
        free(pts);
        free(seg);
    }
    CHECK(built > 50, "only %d random sets were valid", built);
    printf("%ld foreign-distance queries agree with brute force (%d random sets)\n", n, built);
    qtm_context_free(ctx);
    if (failures) {
        fprintf(stderr, "%d failures\n", failures);
        return 1;
    }
    return 0;
}

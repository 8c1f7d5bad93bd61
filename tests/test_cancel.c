/* Cancellation (issue 11 class 4): the progress callback is asked often during a long
 * generate, not only between stages, so a signal stops a run promptly; and a cancel
 * at any point of it (here: half-way through the calls) fails cleanly with
 * QTM_ERR_LIMIT, no mesh and nothing leaked (ASan). Every construction: the point
 * meshers (reduced and raw, nonobtuse, acute) and the polygon mesher on a star with
 * thin spikes (the corner cut, refinement, balance, emission and reduction). */
#include "qtmesh.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct counter {
    long calls, stop_at; /* stop_at 0: never stop */
} counter;

static int on_progress(void *user, const char *stage, double fraction)
{
    counter *c = user;
    (void)stage;
    (void)fraction;
    c->calls++;
    return c->stop_at && c->calls >= c->stop_at;
}

static qtm_input *points(qtm_context *ctx, size_t n)
{
    double *p = malloc(2 * n * sizeof *p);
    unsigned long long x = 12345;
    for (size_t i = 0; i < 2 * n; i++) {
        x = x * 6364136223846793005ULL + 1442695040888963407ULL;
        p[i] = (double)(x >> 11) / 9007199254740992.0;
    }
    qtm_input *in = NULL;
    qtm_input_new(ctx, 2, &in);
    qtm_input_add_points(ctx, in, n, p);
    free(p);
    return in;
}

/* A star polygon of k/2 spikes with inner radius 3e-2 (spike angles of ~0.5 degrees,
 * Theorem 8's corner cut: ~26 000 raw vertices for k = 40). A fan of segments at one
 * vertex used to be this case; below 11.5 degrees it is now refused before meshing. */
static qtm_input *star(qtm_context *ctx, size_t k)
{
    double *p = malloc(2 * k * sizeof *p);
    uint32_t *s = malloc(2 * k * sizeof *s);
    for (size_t i = 0; i < k; i++) {
        double r = i % 2 ? 3e-2 : 1.0, a = 6.283185307179586 * (double)i / (double)k;
        p[2 * i] = r * cos(a);
        p[2 * i + 1] = r * sin(a);
        s[2 * i] = (uint32_t)i;
        s[2 * i + 1] = (uint32_t)((i + 1) % k);
    }
    qtm_input *in = NULL;
    qtm_input_new(ctx, 2, &in);
    qtm_input_add_points(ctx, in, k, p);
    qtm_input_add_segments(ctx, in, k, s, NULL);
    free(p);
    free(s);
    return in;
}

/* Runs the case twice: counting the calls, then cancelling half-way. min_calls: what
 * the stage boundaries alone never reach. Returns the number of failures. */
static int run_case(const char *name, qtm_input *(*make)(qtm_context *, size_t), size_t n, int guarantee,
                    int domain, int coarsen, long min_calls)
{
    int fail = 0;
    counter c = {0, 0};
    for (int pass = 0; pass < 2; pass++) {
        qtm_context *ctx = qtm_context_new();
        qtm_input *in = make(ctx, n);
        qtm_options opt;
        qtm_options_init(&opt);
        opt.guarantee = guarantee;
        opt.domain = domain;
        opt.coarsen = coarsen;
        long total = c.calls;
        c.calls = 0;
        c.stop_at = pass ? total / 2 : 0;
        qtm_context_set_progress(ctx, on_progress, &c);
        qtm_mesh *m = NULL;
        qtm_status st = qtm_generate(ctx, in, &opt, &m);
        if (pass == 0) {
            if (st != QTM_OK && st != QTM_ERR_LIMIT && st != QTM_ERR_INPUT && st != QTM_ERR_UNSUPPORTED) {
                printf("FAIL %s: status %d: %s\n", name, (int)st, qtm_context_message(ctx));
                fail++;
            }
            if (c.calls < min_calls) {
                printf("FAIL %s: the progress callback was called %ld times, want >= %ld\n", name, c.calls,
                       min_calls);
                fail++;
            }
        } else {
            if (st != QTM_ERR_CANCELLED || m || !strstr(qtm_context_message(ctx), "cancel")) {
                printf("FAIL %s: cancelled at call %ld of %ld: status %d, mesh %p, '%s'\n", name, c.stop_at, total,
                       (int)st, (void *)m, qtm_context_message(ctx));
                fail++;
            }
            if (c.calls != c.stop_at) {
                printf("FAIL %s: %ld calls after the cancel at call %ld\n", name, c.calls - c.stop_at, c.stop_at);
                fail++;
            }
            printf("%s: %ld progress calls, cancelled at %ld: ok\n", name, total, c.stop_at);
        }
        qtm_mesh_free(m);
        qtm_input_free(in);
        qtm_context_free(ctx);
    }
    return fail;
}

int main(void)
{
    int fail = 0;
    fail += run_case("aspect hull reduced", points, 10000, QTM_GUARANTEE_ASPECT, QTM_DOMAIN_AUTO, 1, 100);
    fail += run_case("aspect root raw", points, 20000, QTM_GUARANTEE_ASPECT, QTM_DOMAIN_ROOT, 0, 40);
    fail += run_case("nonobtuse", points, 5000, QTM_GUARANTEE_NONOBTUSE, QTM_DOMAIN_AUTO, 1, 100);
    /* 500 points: the acute default now includes its reduction (~25 us per raw triangle) */
    fail += run_case("acute", points, 500, QTM_GUARANTEE_ACUTE, QTM_DOMAIN_AUTO, 1, 10);
    fail += run_case("star of 20 spikes", star, 40, QTM_GUARANTEE_ASPECT, QTM_DOMAIN_AUTO, 1, 200);
    if (fail == 0)
        printf("test_cancel: ok\n");
    return fail != 0;
}

/* The hard point sets every mode is tested on: uniform, clustered, circle, grid,
 * near-duplicates 1e-9 apart, offsets of +-1e12, scale 1e-12, and the graded pairs of
 * Corollary 2 with alpha = 10 ... 1e6 (size fitted against log(alpha)). */
#include "hard_inputs.h"
#include "mesh_asserts.h"
#include "point_sets.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static double bound = 4.0;

static void run(const char *name, size_t n, double *p, const qtm_options *opt)
{
    TMA_CHECK(p != NULL, "%s: out of memory", name);
    if (p)
        tma_mesh_and_check(name, n, p, opt, bound);
    free(p);
}

int hard_inputs_suite(const qtm_options *optp, double aspect_bound, int fit_log)
{
    qtm_options opt = *optp;
    bound = aspect_bound;
    run("uniform 5000", 5000, tps_make_uniform(5000, 1), &opt);
    run("clusters 5000", 5000, tps_make_clusters(5000, 20, 2), &opt);
    run("circle 2000", 2000, tps_make_circle(2000), &opt);
    size_t ng;
    double *g = tps_make_grid(60, &ng);
    run("grid 60x60", ng, g, &opt);
    run("near-duplicates 1e-9", 2000, tps_make_near_duplicates(2000, 1e-9, 3), &opt);
    /* huge offsets and tiny scales */
    double *u = tps_make_uniform(3000, 4);
    for (size_t i = 0; i < 6000; i++)
        u[i] = 1e12 + u[i] * 1e6;
    run("uniform offset 1e12", 3000, u, &opt);
    u = tps_make_uniform(3000, 5);
    for (size_t i = 0; i < 6000; i++)
        u[i] *= 1e-12;
    run("uniform scaled 1e-12", 3000, u, &opt);
    u = tps_make_uniform(3000, 6);
    for (size_t i = 0; i < 6000; i++)
        u[i] = -1e12 - 1e5 * u[i];
    run("uniform offset -1e12", 3000, u, &opt);

    /* Graded pairs (Corollary 2): triangles per point ~ a + b log(alpha). */
    double la[6], tp[6];
    int k = 0;
    for (double alpha = 10; alpha <= 1e6 * 1.01; alpha *= 10, k++) {
        char name[64];
        snprintf(name, sizeof name, "graded pairs alpha=%g", alpha);
        double *gp = tps_make_graded_pairs(1000, alpha);
        tma_result r = tma_mesh_and_check(name, 1000, gp, &opt, bound);
        free(gp);
        la[k] = log(alpha);
        tp[k] = (double)r.nt / 1000.0;
    }
    if (!fit_log)
        goto done;
    tma_check_log_growth(la, tp, k);
    /* also: the ratio of successive increments stays bounded (no super-log growth) */
    for (int i = 2; i < k; i++)
        TMA_CHECK(tp[i] - tp[i - 1] < 2.0 * (tp[1] - tp[0]) + 5.0, "increment %d grows: %g", i, tp[i] - tp[i - 1]);
done:
    if (tma_failures)
        fprintf(stderr, "%d failure(s)\n", tma_failures);
    return tma_failures ? 1 : 0;
}

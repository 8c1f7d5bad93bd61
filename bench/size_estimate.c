/* The polygon mesher's early size estimate (src/mesh2d/refine_estimate.h) next to the
 * raw mesh it estimates, for docs/size-estimate.md's table.
 * Usage: size_estimate [--estimate-only] INPUT... ; one line per input: name,
 * estimate, raw vertices, raw triangles, vertices / estimate, seconds.
 * --estimate-only: no limit, and the run is cancelled once the estimate is made (for
 * the inputs whose mesh is too big to make). Reads the estimate from the context
 * (an internal field), so it links the static library. */
#include "../src/core.h"
#include "qtmesh_io.h"
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

/* --estimate-only: stop as soon as the estimate is there. */
static int stop_after_estimate(void *user, const char *stage, double fraction)
{
    (void)stage;
    (void)fraction;
    return ((qtm_context *)user)->size_estimate > 0;
}

int main(int argc, char **argv)
{
    qtm_context *ctx = qtm_context_new();
    int only = argc > 1 && strcmp(argv[1], "--estimate-only") == 0;
    if (only)
        qtm_context_set_progress(ctx, stop_after_estimate, ctx);
    printf("%-40s %12s %12s %12s %8s %8s\n", "input", "estimate", "vertices", "triangles", "ratio", "s");
    for (int i = 1 + only; i < argc; i++) {
        qtm_input *in = NULL;
        if (qtm_read_input(ctx, argv[i], &in) != QTM_OK) {
            printf("%-40s read failed: %s\n", argv[i], qtm_context_message(ctx));
            continue;
        }
        qtm_options opt;
        qtm_options_init(&opt);
        opt.coarsen = 0;
        opt.max_vertices = SIZE_MAX;
        qtm_mesh *m = NULL;
        struct timespec a, b;
        clock_gettime(CLOCK_MONOTONIC, &a);
        qtm_status st = qtm_generate(ctx, in, &opt, &m);
        clock_gettime(CLOCK_MONOTONIC, &b);
        double sec = (double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec);
        double est = ctx->size_estimate;
        if (st != QTM_OK)
            printf("%-40s %12.4g %12s (%s) %8.2f\n", argv[i], est, "-", qtm_context_message(ctx), sec);
        else
            printf("%-40s %12.4g %12zu %12zu %8.2f %8.2f\n", argv[i], est, qtm_mesh_num_vertices(m),
                   qtm_mesh_num_elements(m), est > 0 ? (double)qtm_mesh_num_vertices(m) / est : 0.0, sec);
        fflush(stdout);
        qtm_mesh_free(m);
        qtm_input_free(in);
    }
    qtm_context_free(ctx);
    return 0;
}

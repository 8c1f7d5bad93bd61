/* The polygon mesher's early size estimate (src/mesh2d/refine_estimate.h, issue 11
 * item 6) against the raw mesh it estimates, on ordinary inputs of tests/data: the
 * estimate must never be above the raw vertex count (it would refuse inputs that mesh
 * fine) and stays within a factor of 150 below it on .poly inputs (measured 1.1-131 on
 * every tests/data and shared input: docs/size-estimate.md). */
#include "core.h"
#include "qtmesh_io.h"
#include <stdint.h>
#include <stdio.h>

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : "tests/data";
    static const char *const names[] = {
        "poly/comb.poly", "poly/koch4.poly", "poly/star15.poly", "poly/square_holes4.poly",
        "poly/three_airfoils.poly", "naca0012_box.poly", "poly/near_dup_box.poly", "thm8/notch_1.15.poly",
        "thm8/wedge_0.1_0.001_pt.poly", "thm8/fan_3_5.poly", "thm8/iface_2.poly", "thm8/lake.poly",
        "thm8/touch_hole.poly", "square_holes.poly"};
    int fail = 0;
    qtm_context *ctx = qtm_context_new();
    for (size_t i = 0; i < sizeof names / sizeof *names; i++) {
        char path[4096];
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        qtm_input *in = NULL;
        qtm_mesh *m = NULL;
        qtm_options opt;
        qtm_options_init(&opt);
        opt.coarsen = 0;
        opt.max_vertices = SIZE_MAX;
        if (qtm_read_input(ctx, path, &in) != QTM_OK || qtm_generate(ctx, in, &opt, &m) != QTM_OK) {
            printf("FAIL %s: %s\n", names[i], qtm_context_message(ctx));
            fail = 1;
        } else {
            double est = ctx->size_estimate, nv = (double)qtm_mesh_num_vertices(m);
            int ok = est >= 1 && est <= nv && nv <= 150 * est;
            printf("%s %s: estimate %.4g, raw vertices %.0f (ratio %.2f)\n", ok ? "ok  " : "FAIL", names[i], est, nv,
                   est > 0 ? nv / est : 0.0);
            fail |= !ok;
        }
        qtm_mesh_free(m);
        qtm_input_free(in);
    }
    qtm_context_free(ctx);
    if (!fail)
        printf("test_size_estimate: ok\n");
    return fail;
}

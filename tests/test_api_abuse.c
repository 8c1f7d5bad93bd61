/* The public API misused (issue 11 failure class 7): NULL arguments and options out of
 * range get QTM_ERR_USAGE and a message, never a crash or a silently clamped value;
 * getters and _free accept NULL. */
#include "qtmesh.h"
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "test_check.h"

static qtm_status gen_with(qtm_context *ctx, const qtm_input *in, void (*set)(qtm_options *), qtm_mesh **m)
{
    qtm_options o;
    qtm_options_init(&o);
    set(&o);
    return qtm_generate(ctx, in, &o, m);
}

static void size_nan(qtm_options *o) { o->max_size = NAN; }
static void size_neg(qtm_options *o) { o->max_size = -1; }
static void size_inf(qtm_options *o) { o->max_size = INFINITY; }
static void coarsen7(qtm_options *o) { o->coarsen = 7; }
static void strict2(qtm_options *o) { o->strict = 2; }
static void threads_neg(qtm_options *o) { o->threads = -1; }
static void domain9(qtm_options *o) { o->domain = 9; }
static void guarantee9(qtm_options *o) { o->guarantee = (qtm_guarantee)9; }

int main(void)
{
    qtm_context *ctx = qtm_context_new();
    const double xy[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    CHECK(qtm_input_new(ctx, 2, NULL) == QTM_ERR_USAGE, "input_new(out = NULL)");
    CHECK(strstr(qtm_context_message(ctx), "NULL") != NULL, "message: %s", qtm_context_message(ctx));
    CHECK(qtm_input_add_points(ctx, NULL, 4, xy) == QTM_ERR_USAGE, "add_points(NULL input)");
    qtm_input *in = NULL;
    CHECK(qtm_input_new(ctx, 2, &in) == QTM_OK && in, "input_new");
    CHECK(qtm_input_add_points(ctx, in, 4, NULL) == QTM_ERR_USAGE, "add_points(coords = NULL)");
    CHECK(qtm_input_add_points(ctx, in, 0, NULL) == QTM_OK, "adding no points is fine");
    CHECK(qtm_input_add_segments(ctx, NULL, 1, (const uint32_t[]){0, 1}, NULL) == QTM_ERR_USAGE, "segments");
    CHECK(qtm_input_add_holes(ctx, in, 1, NULL) == QTM_ERR_USAGE, "holes(xy = NULL)");
    CHECK(qtm_input_add_regions(ctx, NULL, 1, xy, NULL, NULL) == QTM_ERR_USAGE, "regions(NULL input)");
    CHECK(qtm_input_num_points(NULL) == 0 && qtm_input_points(NULL) == NULL && qtm_input_dim(NULL) == 0 &&
              qtm_input_num_segments(NULL) == 0 && qtm_input_segments(NULL) == NULL &&
              qtm_input_num_holes(NULL) == 0 && qtm_input_num_regions(NULL) == 0,
          "input getters accept NULL");
    CHECK(qtm_input_add_points(ctx, in, 4, xy) == QTM_OK, "add_points");
    qtm_options opt;
    qtm_options_init(&opt);
    qtm_mesh *m = (qtm_mesh *)&opt; /* must be reset to NULL on failure */
    CHECK(qtm_generate(ctx, in, &opt, NULL) == QTM_ERR_USAGE, "generate(out = NULL)");
    CHECK(qtm_generate(ctx, NULL, &opt, &m) == QTM_ERR_USAGE && m == NULL, "generate(in = NULL)");
    struct { const char *name; void (*set)(qtm_options *); } bad[] = {
        {"max_size NaN", size_nan}, {"max_size -1", size_neg}, {"max_size inf", size_inf},
        {"coarsen 7", coarsen7},    {"strict 2", strict2},     {"domain 9", domain9},
        {"guarantee 9", guarantee9}, {"threads -1", threads_neg},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        m = (qtm_mesh *)&opt;
        qtm_status st = gen_with(ctx, in, bad[i].set, &m);
        CHECK(st == QTM_ERR_USAGE && m == NULL, "%s: status %d", bad[i].name, (int)st);
        CHECK(qtm_context_message(ctx)[0] != '\0', "%s: no message", bad[i].name);
        printf("  %-14s -> %s\n", bad[i].name, qtm_context_message(ctx));
    }
    CHECK(qtm_generate(ctx, in, NULL, &m) == QTM_OK && m, "NULL options mean the defaults: %s",
          qtm_context_message(ctx));
    CHECK(qtm_mesh_quality(ctx, m, NULL) == QTM_ERR_USAGE, "mesh_quality(q = NULL)");
    qtm_quality q;
    CHECK(qtm_mesh_quality(ctx, NULL, &q) == QTM_ERR_USAGE, "mesh_quality(m = NULL)");
    CHECK(qtm_mesh_quality(ctx, m, &q) == QTM_OK && q.num_elements == 2, "the square: 2 triangles");
    qtm_mesh_free(m);
    qtm_mesh_free(NULL);
    qtm_input_free(in);
    qtm_input_free(NULL);
    /* a NULL context: failures still return their status */
    CHECK(qtm_input_new(NULL, 4, &in) == QTM_ERR_USAGE && in == NULL, "NULL context");
    CHECK(strcmp(qtm_context_message(NULL), "") == 0, "message of a NULL context");
    qtm_context_free(ctx);
    qtm_context_free(NULL);
    if (failures) {
        fprintf(stderr, "test_api_abuse: %d failures\n", failures);
        return 1;
    }
    printf("test_api_abuse: ok\n");
    return 0;
}

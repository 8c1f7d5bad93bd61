/* Two meshes generated in two threads at once (one context each) must equal the same
 * meshes generated one after the other: no hidden shared state. Also: the output is
 * deterministic, and errors stay in their own context. */
#include "point_sets.h"
#include "qtmesh.h"
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct job {
    size_t n;
    double *pts;
    qtm_mesh *mesh;
    qtm_status st;
    char msg[256];
} job;

static void *run(void *arg)
{
    job *j = arg;
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_options opt;
    qtm_options_init(&opt);
    opt.coarsen = 0; /* the paper's construction, in the root box */
    opt.domain = QTM_DOMAIN_ROOT;
    qtm_input_new(ctx, 2, &in);
    qtm_input_add_points(ctx, in, j->n, j->pts);
    j->st = qtm_generate(ctx, in, &opt, &j->mesh);
    snprintf(j->msg, sizeof j->msg, "%s", qtm_context_message(ctx));
    qtm_input_free(in);
    qtm_context_free(ctx);
    return NULL;
}

static int same(const qtm_mesh *a, const qtm_mesh *b)
{
    if (!a || !b)
        return 0;
    size_t nv = qtm_mesh_num_vertices(a), ne = qtm_mesh_num_elements(a);
    return nv == qtm_mesh_num_vertices(b) && ne == qtm_mesh_num_elements(b) &&
           memcmp(qtm_mesh_vertices(a), qtm_mesh_vertices(b), 2 * nv * sizeof(double)) == 0 &&
           memcmp(qtm_mesh_elements(a), qtm_mesh_elements(b), 3 * ne * sizeof(uint32_t)) == 0;
}

int main(void)
{
    job a = {20000, tps_make_uniform(20000, 11), NULL, QTM_OK, ""};
    job b = {20000, tps_make_clusters(20000, 20, 12), NULL, QTM_OK, ""};
    double bad_pts[2] = {0.5, 0.5};
    job c = {1, bad_pts, NULL, QTM_OK, ""}; /* fails: one point */
    pthread_t ta, tb, tc;
    pthread_create(&ta, NULL, run, &a);
    pthread_create(&tb, NULL, run, &b);
    pthread_create(&tc, NULL, run, &c);
    pthread_join(ta, NULL);
    pthread_join(tb, NULL);
    pthread_join(tc, NULL);
    job a2 = a, b2 = b;
    a2.mesh = b2.mesh = NULL;
    run(&a2);
    run(&b2);
    int fail = 0;
    if (a.st != QTM_OK || b.st != QTM_OK || !same(a.mesh, a2.mesh) || !same(b.mesh, b2.mesh)) {
        fprintf(stderr, "FAILED: threaded meshes differ from sequential ones (%s / %s)\n", a.msg, b.msg);
        fail = 1;
    }
    if (c.st != QTM_ERR_INPUT || strstr(c.msg, "two distinct points") == NULL || a.msg[0] || b.msg[0]) {
        fprintf(stderr, "FAILED: error message must stay in its own context ('%s')\n", c.msg);
        fail = 1;
    }
    printf("threads: %zu and %zu triangles, identical to sequential runs: %s\n",
           a.mesh ? qtm_mesh_num_elements(a.mesh) : 0, b.mesh ? qtm_mesh_num_elements(b.mesh) : 0, fail ? "no" : "yes");
    qtm_mesh_free(a.mesh);
    qtm_mesh_free(b.mesh);
    qtm_mesh_free(a2.mesh);
    qtm_mesh_free(b2.mesh);
    free(a.pts);
    free(b.pts);
    return fail;
}

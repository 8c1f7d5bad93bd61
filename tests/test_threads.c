/* Two meshes generated in two threads at once (one context each) must equal the same
 * meshes generated one after the other: no hidden shared state. Also: the output is
 * deterministic, and errors stay in their own context; and the default (reduced, hull)
 * mesh, whose windows are reduced in a second thread, is the same for any thread
 * count, also while other threads mesh. */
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
    int economical; /* the default invocation (hull, reduced) with `threads` threads */
    int threads;
} job;

static void *run(void *arg)
{
    job *j = arg;
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_options opt;
    qtm_options_init(&opt);
    if (j->economical) {
        opt.threads = j->threads;
    } else {
        opt.coarsen = 0; /* the paper's construction, in the root box */
        opt.domain = QTM_DOMAIN_ROOT;
    }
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
    job a = {20000, tps_make_uniform(20000, 11), NULL, QTM_OK, "", 0, 0};
    job b = {20000, tps_make_clusters(20000, 20, 12), NULL, QTM_OK, "", 0, 0};
    double bad_pts[2] = {0.5, 0.5};
    job c = {1, bad_pts, NULL, QTM_OK, "", 0, 0}; /* fails: one point */
    /* 30000 points: ~1 M leaves, 16 windows of the reduction */
    job d = {30000, tps_make_uniform(30000, 13), NULL, QTM_OK, "", 1, 2};
    pthread_t ta, tb, tc, td;
    pthread_create(&ta, NULL, run, &a);
    pthread_create(&tb, NULL, run, &b);
    pthread_create(&tc, NULL, run, &c);
    pthread_create(&td, NULL, run, &d);
    pthread_join(ta, NULL);
    pthread_join(tb, NULL);
    pthread_join(tc, NULL);
    pthread_join(td, NULL);
    job a2 = a, b2 = b, d1 = d;
    a2.mesh = b2.mesh = d1.mesh = NULL;
    d1.threads = 1;
    run(&a2);
    run(&b2);
    run(&d1);
    int fail = 0;
    if (d.st != QTM_OK || d1.st != QTM_OK || !same(d.mesh, d1.mesh)) {
        fprintf(stderr, "FAILED: the default mesh differs between 2 threads and 1 (%s / %s)\n", d.msg, d1.msg);
        fail = 1;
    }
    if (a.st != QTM_OK || b.st != QTM_OK || !same(a.mesh, a2.mesh) || !same(b.mesh, b2.mesh)) {
        fprintf(stderr, "FAILED: threaded meshes differ from sequential ones (%s / %s)\n", a.msg, b.msg);
        fail = 1;
    }
    if (c.st != QTM_ERR_INPUT || strstr(c.msg, "two distinct points") == NULL || a.msg[0] || b.msg[0]) {
        fprintf(stderr, "FAILED: error message must stay in its own context ('%s')\n", c.msg);
        fail = 1;
    }
    printf("threads: %zu, %zu and %zu triangles, identical to sequential runs: %s\n",
           a.mesh ? qtm_mesh_num_elements(a.mesh) : 0, b.mesh ? qtm_mesh_num_elements(b.mesh) : 0,
           d.mesh ? qtm_mesh_num_elements(d.mesh) : 0, fail ? "no" : "yes");
    qtm_mesh_free(d.mesh);
    qtm_mesh_free(d1.mesh);
    free(d.pts);
    qtm_mesh_free(a.mesh);
    qtm_mesh_free(b.mesh);
    qtm_mesh_free(a2.mesh);
    qtm_mesh_free(b2.mesh);
    free(a.pts);
    free(b.pts);
    return fail;
}

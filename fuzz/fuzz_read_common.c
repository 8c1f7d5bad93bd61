/* Checks on what the readers accept (see fuzz_read_common.h). */
#include "fuzz_read_common.h"
#include "fuzz_util.h"
#include "qtmesh_io.h"
#include "check/mesh_check.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static void fail(const char *what)
{
    fprintf(stderr, "read result broken: %s\n", what);
    abort();
}

void qtmf_check_read_mesh(qtm_context *ctx, const qtm_mesh *m)
{
    int dim = qtm_mesh_dim(m), k = qtm_mesh_nodes_per_element(m);
    size_t nv = qtm_mesh_num_vertices(m), ne = qtm_mesh_num_elements(m);
    const double *v = qtm_mesh_vertices(m);
    const uint32_t *e = qtm_mesh_elements(m);
    if ((dim != 2 && dim != 3) || k < 3 || k > 4)
        fail("dimension or nodes per element");
    for (size_t i = 0; i < (size_t)dim * nv; i++)
        if (!isfinite(v[i]))
            fail("a coordinate is not finite");
    for (size_t i = 0; i < (size_t)k * ne; i++)
        if (e[i] >= nv)
            fail("a corner index is out of range");
    if (dim != 2)
        return;
    qtm_check_report rep;
    qtm_status st = qtm_check_mesh_points(ctx, m, NULL, 0, &rep);
    if (st != QTM_OK && st != QTM_ERR_NOMEM)
        fail("the checker failed");
    if (st == QTM_OK && (rep.num_vertices != nv || rep.num_elements != ne))
        fail("the checker's counts");
}

void qtmf_check_read_input(const qtm_input *in)
{
    size_t n = qtm_input_num_points(in), ns = qtm_input_num_segments(in);
    const double *p = qtm_input_points(in);
    for (size_t i = 0; i < 2 * n; i++)
        if (!isfinite(p[i]))
            fail("a point is not finite");
    const uint32_t *s = qtm_input_segments(in);
    for (size_t i = 0; i < 2 * ns; i++)
        if (s[i] >= n)
            fail("a segment endpoint is out of range");
    const double *h = qtm_input_holes(in);
    for (size_t i = 0; i < 2 * qtm_input_num_holes(in); i++)
        if (!isfinite(h[i]))
            fail("a hole is not finite");
}

void qtmf_read_mesh_checked(const char *path)
{
    qtm_context *ctx = qtm_context_new();
    if (!ctx)
        return;
    qtm_mesh *m = NULL;
    qtm_status st = qtm_read_mesh(ctx, path, &m);
    if (st == QTM_OK)
        qtmf_check_read_mesh(ctx, m);
    else
        qtmf_expect_clean_failure(ctx, st, m == NULL);
    qtm_mesh_free(m);
    qtm_context_free(ctx);
}

void qtmf_read_input_checked(const char *path)
{
    qtm_context *ctx = qtm_context_new();
    if (!ctx)
        return;
    qtm_input *in = NULL;
    qtm_status st = qtm_read_input(ctx, path, &in);
    if (st == QTM_OK)
        qtmf_check_read_input(in);
    else
        qtmf_expect_clean_failure(ctx, st, in == NULL);
    qtm_input_free(in);
    qtm_context_free(ctx);
}

void qtmf_write_companion(const char *name, const uint8_t *data, size_t size, size_t k)
{
    if (k < size)
        qtmf_write(name, data + k + 1, size - k - 1);
    else
        qtmf_remove(name);
}

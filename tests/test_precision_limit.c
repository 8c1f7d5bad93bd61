/* The documented precision limit of the point mesher (issue 11 item 3, docs/theorem1.md
 * "Precision"): Theorem 1 meshes points that are more than 8 sqrt 2 = 11.3 ulps apart
 * (ulps of the root box's largest coordinate), at huge offsets and at tiny scales, with
 * every triangle within the bound and every input point bit-exact; points 11 ulps
 * apart are refused with "too close for double precision". The default (hull) mode
 * then falls back to the root box with a warning, as documented. */
#include "qtmesh.h"
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "test_check.h"

/* The ulp of |x|. */
static double ulp_of(double x)
{
    x = fabs(x);
    return nextafter(x, INFINITY) - x;
}

/* A cluster around base: base + k units along x for each k in ks, and far corners so
 * the data span is `span`. The limit is in ulps of the root box's largest coordinate
 * M, which lies between |base| + 2 span and |base| + 16 span (the root box is 8 to 16
 * times the data's square around it), so a unit of ulp(|base| + 16 span) is at least
 * an ulp of M (for "meshes"), one of ulp(|base| + 2 span) at most (for "refused"). */
static size_t make(double base, double span, double ulp, const int *ks, int nk, double *xy)
{
    size_t n = 0;
    xy[n++] = base;
    xy[n++] = base;
    double x = base;
    for (int i = 0; i < nk; i++) {
        x += ks[i] * ulp;
        xy[n++] = x;
        xy[n++] = base;
    }
    xy[n++] = base + span;
    xy[n++] = base + span;
    xy[n++] = base;
    xy[n++] = base + span;
    return n / 2;
}

static qtm_status mesh(const double *xy, size_t n, int domain, qtm_mesh **m, char *msg, char *warn)
{
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_input_new(ctx, 2, &in);
    qtm_input_add_points(ctx, in, n, xy);
    qtm_options o;
    qtm_options_init(&o);
    o.domain = domain;
    qtm_status st = qtm_generate(ctx, in, &o, m);
    snprintf(msg, 512, "%s", qtm_context_message(ctx));
    snprintf(warn, 512, "%s", qtm_context_warnings(ctx));
    qtm_input_free(in);
    qtm_context_free(ctx);
    return st;
}

static void check_mesh(const char *name, const qtm_mesh *m, const double *xy, size_t n)
{
    const double *v = qtm_mesh_vertices(m);
    CHECK(qtm_mesh_num_input_vertices(m) == n, "%s: %zu input vertices", name, qtm_mesh_num_input_vertices(m));
    CHECK(memcmp(v, xy, 2 * n * sizeof *xy) == 0, "%s: input points not bit-exact", name);
    qtm_quality q;
    qtm_context *ctx = qtm_context_new();
    CHECK(qtm_mesh_quality(ctx, m, &q) == QTM_OK, "%s: quality", name);
    qtm_mesh_info info;
    qtm_mesh_get_info(m, &info);
    CHECK(q.max_aspect <= info.max_aspect * (1 + 1e-12), "%s: aspect %.17g above the claimed %g", name,
          q.max_aspect, info.max_aspect);
    CHECK(q.num_degenerate == 0, "%s: %zu degenerate triangles", name, q.num_degenerate);
    printf("  %-34s %zu triangles, max aspect %.4f (bound %g)\n", name, q.num_elements, q.max_aspect,
           info.max_aspect);
    qtm_context_free(ctx);
}

int main(void)
{
    const double bases[][2] = {{1e12, 1.0}, {-3.5e15, 64.0}, {1e-12, 1e-12}, {0x1p-900, 0x1p-900}};
    for (size_t b = 0; b < sizeof bases / sizeof bases[0]; b++) {
        double base = bases[b][0], span = bases[b][1];
        double xy[64];
        char msg[512], warn[512], name[96];
        static const int ok_ks[] = {12, 13, 40, 12};
        size_t n = make(base, span, ulp_of(fabs(base) + 16 * span), ok_ks, 4, xy);
        qtm_mesh *m = NULL;
        snprintf(name, sizeof name, "base %g: 12 ulps, root box", base);
        qtm_status st = mesh(xy, n, QTM_DOMAIN_ROOT, &m, msg, warn);
        CHECK(st == QTM_OK, "%s: %s", name, msg);
        if (m)
            check_mesh(name, m, xy, n);
        qtm_mesh_free(m);
        m = NULL;
        snprintf(name, sizeof name, "base %g: 12 ulps, default", base);
        st = mesh(xy, n, QTM_DOMAIN_AUTO, &m, msg, warn);
        CHECK(st == QTM_OK, "%s: %s", name, msg);
        if (m) {
            qtm_mesh_info info;
            qtm_mesh_get_info(m, &info);
            CHECK(info.domain == QTM_DOMAIN_HULL || strstr(warn, "meshed in the root box") != NULL,
                  "%s: a root-box fallback must be announced (warnings: %s)", name, warn);
            check_mesh(name, m, xy, n);
        }
        qtm_mesh_free(m);
        m = NULL;
        static const int bad_ks[] = {40, 11};
        n = make(base, span, ulp_of(fabs(base) + 2 * span), bad_ks, 2, xy);
        st = mesh(xy, n, QTM_DOMAIN_ROOT, &m, msg, warn);
        CHECK(st == QTM_ERR_INPUT && !m && strstr(msg, "too close for double precision"),
              "base %g: 11 ulps must be refused as too close (status %d: %s)", base, (int)st, msg);
        qtm_mesh_free(m);
    }
    if (failures) {
        fprintf(stderr, "test_precision_limit: %d failures\n", failures);
        return 1;
    }
    printf("test_precision_limit: ok\n");
    return 0;
}

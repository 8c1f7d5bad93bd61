#include "mesh_asserts.h"
#include "check/mesh_check.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

int tma_failures = 0;
double tma_max_angle = 180.0, tma_min_angle = 0.0;

tma_result tma_mesh_and_check(const char *name, size_t n, const double *pts, const qtm_options *opt,
                              double aspect_bound)
{
    tma_result r;
    memset(&r, 0, sizeof r);
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_mesh *m = NULL;
    TMA_CHECK(qtm_input_new(ctx, 2, &in) == QTM_OK, "%s", name);
    TMA_CHECK(qtm_input_add_points(ctx, in, n, pts) == QTM_OK, "%s", name);
    qtm_status st = qtm_generate(ctx, in, opt, &m);
    TMA_CHECK(st == QTM_OK, "%s: generate failed: %s", name, qtm_context_message(ctx));
    if (st != QTM_OK) {
        qtm_input_free(in);
        qtm_context_free(ctx);
        return r;
    }
    qtm_check_report rep;
    TMA_CHECK(qtm_check_mesh_points(ctx, m, pts, n, &rep) == QTM_OK, "%s: check failed", name);
    TMA_CHECK(rep.valid, "%s: invalid mesh (inverted %zu, zero %zu, nonmanifold %zu, hanging %zu, overlap %d, missing %zu)",
              name, rep.num_inverted, rep.num_zero_area, rep.num_nonmanifold_edges, rep.num_hanging, rep.overlap,
              rep.num_missing_input);
    TMA_CHECK(rep.quality.max_aspect <= aspect_bound * (1 + 1e-12), "%s: aspect %.17g > %g", name,
              rep.quality.max_aspect, aspect_bound);
    TMA_CHECK(rep.quality.max_angle_deg <= tma_max_angle + 1e-9, "%s: max angle %.17g > %g", name,
              rep.quality.max_angle_deg, tma_max_angle);
    TMA_CHECK(rep.quality.min_angle_deg >= tma_min_angle - 1e-9, "%s: min angle %.17g < %g", name,
              rep.quality.min_angle_deg, tma_min_angle);
    /* input points are the first vertices, bit-exact (after merging duplicates) */
    const double *v = qtm_mesh_vertices(m);
    const uint32_t *map = qtm_mesh_input_map(m);
    int exact = 1;
    for (size_t i = 0; i < n; i++) {
        uint32_t k = map ? map[i] : (uint32_t)i;
        if (memcmp(&v[2 * k], &pts[2 * i], 2 * sizeof(double)) != 0)
            exact = 0;
    }
    TMA_CHECK(exact, "%s: input points not bit-exact first vertices", name);
    /* covers the root box: area sum equals the bounding box of the vertices */
    size_t nv = qtm_mesh_num_vertices(m), nt = qtm_mesh_num_elements(m);
    double box = tma_bbox_area(m), sum = tma_area_sum(m);
    TMA_CHECK(fabs(sum - box) <= 1e-12 * box, "%s: area %.17g vs root box %.17g", name, sum, box);
    TMA_CHECK(rep.num_boundary_edges > 0 && rep.num_unused_vertices == 0, "%s: unused vertices %zu", name,
              rep.num_unused_vertices);
    r.nv = nv;
    r.nt = nt;
    r.n_input = qtm_mesh_num_input_vertices(m);
    r.max_aspect = rep.quality.max_aspect;
    r.min_angle = rep.quality.min_angle_deg;
    r.max_angle = rep.quality.max_angle_deg;
    r.ok = rep.valid;
    printf("%-28s n=%-7zu vertices=%-9zu triangles=%-9zu tri/pt=%7.2f aspect=%.4f angles=[%.2f, %.2f]\n", name, n,
           nv, nt, (double)nt / (double)n, rep.quality.max_aspect, rep.quality.min_angle_deg,
           rep.quality.max_angle_deg);
    qtm_mesh_free(m);
    qtm_input_free(in);
    qtm_context_free(ctx);
    return r;
}

void tma_kadd(tma_ksum *k, double x)
{
    double t = k->s + x;
    k->c += fabs(k->s) >= fabs(x) ? (k->s - t) + x : (x - t) + k->s;
    k->s = t;
}

void tma_kadd_cross(tma_ksum *k, double ux, double uy, double vx, double vy)
{
    double p1 = ux * vy, p2 = uy * vx;
    tma_kadd(k, p1);
    tma_kadd(k, fma(ux, vy, -p1));
    tma_kadd(k, -p2);
    tma_kadd(k, -fma(uy, vx, -p2));
}

double tma_area_sum(const qtm_mesh *m)
{
    const double *v = qtm_mesh_vertices(m);
    const uint32_t *e = qtm_mesh_elements(m);
    size_t nt = qtm_mesh_num_elements(m);
    tma_ksum k = {0, 0};
    for (size_t t = 0; t < nt; t++) {
        const double *a = &v[2 * e[3 * t]], *b = &v[2 * e[3 * t + 1]], *c = &v[2 * e[3 * t + 2]];
        tma_kadd_cross(&k, b[0] - a[0], b[1] - a[1], c[0] - a[0], c[1] - a[1]);
    }
    return 0.5 * tma_ksum_value(&k);
}

double tma_bbox_area(const qtm_mesh *m)
{
    const double *v = qtm_mesh_vertices(m);
    size_t nv = qtm_mesh_num_vertices(m);
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (size_t i = 0; i < nv; i++)
        for (int a = 0; a < 2; a++) {
            lo[a] = fmin(lo[a], v[2 * i + a]);
            hi[a] = fmax(hi[a], v[2 * i + a]);
        }
    return (hi[0] - lo[0]) * (hi[1] - lo[1]);
}

void tma_check_log_growth(const double *la, const double *tp, int k)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int i = 0; i < k; i++) {
        sx += la[i];
        sy += tp[i];
        sxx += la[i] * la[i];
        sxy += la[i] * tp[i];
    }
    double b = (k * sxy - sx * sy) / (k * sxx - sx * sx), a = (sy - b * sx) / k, maxres = 0;
    for (int i = 0; i < k; i++)
        maxres = fmax(maxres, fabs(tp[i] - (a + b * la[i])));
    printf("graded pairs fit: triangles/point = %.2f + %.2f ln(alpha), max residual %.2f\n", a, b, maxres);
    TMA_CHECK(b > 0, "slope %g", b);
    TMA_CHECK(maxres < 0.15 * (tp[k - 1] - tp[0]), "size does not grow like log(alpha): residual %g", maxres);
}

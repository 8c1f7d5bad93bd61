/* Theorem 9 in 3D (issue 13 items 1-2): on seeded point sets (uniform, clustered,
 * graded pairs, a lattice, near-coplanar and one huge offset), the mesh of the root box
 *  - is a valid conforming tetrahedral mesh (the independent checker: positive volumes,
 *    each interior face in two tetrahedra, no hanging vertex, volumes add up to the
 *    volume the boundary encloses, which is the root box's),
 *  - has every input point as a vertex, bit-exact,
 *  - has every tetrahedron within Theorem 9's bound (aspect <= 14.1, dihedral angles in
 *    [8.9, 164.6]: docs/theorem9.md);
 * and its size grows like log(alpha) on the graded pairs (fitted) and is flat per point
 * on uniform points of growing size. Also the errors: duplicates, NaN. */
#include "check/tet_check.h"
#include "core.h"
#include "mesh3d/theorem9_bound.h"
#include "mesh3d/theorem9_mesher.h"
#include "qtmesh_check.h"
#include "test_check.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static uint64_t rng = 12345;

static double *uniform(size_t n, double off, double scale)
{
    double *p = malloc(3 * n * sizeof *p);
    for (size_t i = 0; i < 3 * n; i++)
        p[i] = off + scale * test_urand_state(&rng);
    return p;
}

/* Gaussian-ish clusters (sums of uniforms) of widths 1e-1 .. 1e-5 */
static double *clustered(size_t n)
{
    double *p = malloc(3 * n * sizeof *p);
    for (size_t i = 0; i < n; i++) {
        size_t c = i % 5;
        double w = pow(10.0, -1.0 - (double)c);
        for (int a = 0; a < 3; a++) {
            double g = test_urand_state(&rng) + test_urand_state(&rng) + test_urand_state(&rng) - 1.5;
            p[3 * i + a] = 0.2 + 0.15 * (double)c + w * g;
        }
    }
    return p;
}

/* Corollary 2's pairs lifted to 3D: (0, k alpha, 0) and (1, k alpha, 0) */
static double *graded(size_t pairs, double alpha)
{
    double *p = malloc(6 * pairs * sizeof *p);
    for (size_t k = 0; k < pairs; k++) {
        double y = (double)(k + 1) * alpha;
        double q[6] = {0, y, 0, 1, y, 0};
        memcpy(p + 6 * k, q, sizeof q);
    }
    return p;
}

typedef struct result {
    size_t tets, verts;
} result;

static result mesh_and_check(const char *name, size_t n, const double *pts, int verbose)
{
    result r = {0, 0};
    qtm_context *ctx = qtm_context_new();
    qtm_options opt;
    qtm_options_init(&opt);
    qtm_mesh *m = NULL;
    qtm_status st = qtm_mesh_theorem9(ctx, n, pts, &opt, &m);
    if (st != QTM_OK) {
        CHECK(0, "%s: qtm_mesh_theorem9 failed: %s", name, qtm_context_message(ctx));
        qtm_context_free(ctx);
        return r;
    }
    qtm_check_report rep;
    qtm_check_report_init(&rep);
    st = qtm_check_tets(ctx, m, pts, n, &rep);
    EXPECT(st == QTM_OK);
    EXPECT(rep.valid);
    EXPECT(rep.num_missing_input == 0);
    EXPECT(rep.num_inverted == 0 && rep.num_zero_area == 0 && rep.num_hanging == 0);
    EXPECT(rep.num_nonmanifold_faces == 0 && rep.num_folded_faces == 0 && !rep.volume_mismatch);
    EXPECT(rep.max_aspect3 <= QTM_T9_ASPECT_BOUND);
    EXPECT(rep.min_dihedral_deg >= QTM_T9_MIN_DIHEDRAL && rep.max_dihedral_deg <= QTM_T9_MAX_DIHEDRAL);
    for (size_t i = 0; i < 3 * n; i++)
        if (memcmp(&m->coords[i], &pts[i], sizeof(double)) != 0) {
            CHECK(0, "%s: input coordinate %zu changed", name, i);
            break;
        }
    if (verbose || !rep.valid)
        printf("%-28s n=%6zu  tets %8zu (%.1f per point)  vertices %7zu  aspect %.3f  dihedral [%.2f, %.2f]  "
               "radius-edge %.3f  %s\n",
               name, n, m->ne, (double)m->ne / (double)n, m->nv, rep.max_aspect3, rep.min_dihedral_deg,
               rep.max_dihedral_deg, rep.max_radius_edge, rep.valid ? "valid" : "INVALID");
    r.tets = m->ne;
    r.verts = m->nv;
    qtm_mesh_free(m);
    qtm_context_free(ctx);
    return r;
}

static void errors(void)
{
    qtm_context *ctx = qtm_context_new();
    qtm_options opt;
    qtm_options_init(&opt);
    qtm_mesh *m = NULL;
    double dup[6] = {0, 0, 0, 0, 0, 0};
    EXPECT(qtm_mesh_theorem9(ctx, 2, dup, &opt, &m) == QTM_ERR_INPUT && !m);
    double nan_pt[6] = {0, 0, 0, NAN, 1, 1};
    EXPECT(qtm_mesh_theorem9(ctx, 2, nan_pt, &opt, &m) == QTM_ERR_INPUT && !m);
    double close[6] = {1e12, 1e12, 1e12, 1e12, 1e12, 1e12 + 1.0 / 8192};
    EXPECT(qtm_mesh_theorem9(ctx, 2, close, &opt, &m) == QTM_ERR_INPUT && !m);
    EXPECT(strstr(qtm_context_message(ctx), "too close") != NULL);
    double *u = uniform(50, 0, 1);
    opt.max_vertices = 100;
    EXPECT(qtm_mesh_theorem9(ctx, 50, u, &opt, &m) == QTM_ERR_LIMIT && !m);
    free(u);
    qtm_context_free(ctx);
}

int main(void)
{
    double *p;
    /* uniform: flat per point */
    size_t sizes[3] = {100, 400, 1600};
    double per[3];
    for (int k = 0; k < 3; k++) {
        p = uniform(sizes[k], 0, 1);
        char name[32];
        snprintf(name, sizeof name, "uniform");
        result r = mesh_and_check(name, sizes[k], p, 1);
        per[k] = (double)r.tets / (double)sizes[k];
        free(p);
    }
    EXPECT(per[2] < 1.5 * per[0] && per[2] > per[0] / 1.5);

    p = clustered(500);
    mesh_and_check("clustered 1e-1..1e-5", 500, p, 1);
    free(p);
    p = uniform(300, 1e12, 1.0);
    mesh_and_check("uniform at offset 1e12", 300, p, 1);
    free(p);
    p = uniform(300, 0, 1e-12);
    mesh_and_check("uniform of side 1e-12", 300, p, 1);
    free(p);
    /* a 6^3 lattice: every point warps exactly */
    p = malloc(3 * 216 * sizeof *p);
    for (int i = 0; i < 216; i++)
        p[3 * i] = i % 6, p[3 * i + 1] = (i / 6) % 6, p[3 * i + 2] = i / 36;
    mesh_and_check("lattice 6^3", 216, p, 1);
    free(p);
    /* near-coplanar points: z within 1e-6 */
    p = uniform(300, 0, 1);
    for (int i = 0; i < 300; i++)
        p[3 * i + 2] *= 1e-6;
    mesh_and_check("near-coplanar (z < 1e-6)", 300, p, 1);
    free(p);

    /* graded pairs: tetrahedra per point grow like log(alpha) */
    double la[4], tp[4];
    for (int k = 0; k < 4; k++) {
        double alpha = pow(10.0, 1 + k);
        p = graded(50, alpha);
        char name[32];
        snprintf(name, sizeof name, "graded pairs alpha=1e%d", 1 + k);
        result r = mesh_and_check(name, 100, p, 1);
        la[k] = log(alpha);
        tp[k] = (double)r.tets / 100.0;
        free(p);
    }
    /* least squares tp = a + b log(alpha): the fit is close (R^2 > 0.95) and b > 0 */
    double mx = 0, my = 0;
    for (int k = 0; k < 4; k++)
        mx += la[k] / 4, my += tp[k] / 4;
    double sxy = 0, sxx = 0, syy = 0;
    for (int k = 0; k < 4; k++)
        sxy += (la[k] - mx) * (tp[k] - my), sxx += (la[k] - mx) * (la[k] - mx), syy += (tp[k] - my) * (tp[k] - my);
    double b = sxy / sxx, r2 = sxy * sxy / (sxx * syy);
    printf("graded pairs: tetrahedra per point = %.1f + %.1f ln(alpha), R^2 = %.4f\n", my - b * mx, b, r2);
    EXPECT(b > 0 && r2 > 0.95);

    errors();
    if (failures) {
        printf("test_theorem9: %d failure(s)\n", failures);
        return 1;
    }
    printf("test_theorem9: ok\n");
    return 0;
}

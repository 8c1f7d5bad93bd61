/* The user size field (docs/size-field.md), in every mode: a graded field h = 0.001 +
 * |x - 0.5| (1000x from the line x = 0.5 to the square's sides), as a callback and as
 * a background mesh (qtm_size_field). For each mesh, measured on the output: every
 * edge is <= h at its midpoint, the mode's guarantee holds (the library checker), and
 * the triangle count is within a constant of the integral of 1/h^2 over the domain
 * (computed numerically here; the measured constants are in docs/size-field.md).
 * Then every error path of a bad field. Fixed seeds. argv[1] = tests/data (unused). */
#include "qtmesh.h"
#include "qtmesh_check.h"
#include "test_check.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The field on the unit square, no constraint outside it (so the root-box modes count
 * the square, as the background mesh does). */
static double graded(const double *x, int dim, void *user)
{
    (void)dim;
    (void)user;
    return x[0] >= 0 && x[0] <= 1 && x[1] >= 0 && x[1] <= 1 ? 0.001 + fabs(x[0] - 0.5) : INFINITY;
}

/* The same field inside the square, for the integral. */
static double graded_x(double x) { return 0.001 + fabs(x - 0.5); }

/* The integral of 1/h^2 over [x0, x1] x [y0, y1] (h depends on x only): midpoint rule
 * with steps of 1/200 of the smallest h. */
static double integral_rect(double x0, double x1, double y0, double y1)
{
    double step = 0.001 / 200, s = 0;
    size_t n = (size_t)ceil((x1 - x0) / step);
    double dx = (x1 - x0) / (double)n;
    for (size_t i = 0; i < n; i++) {
        double h = graded_x(x0 + ((double)i + 0.5) * dx);
        s += dx / (h * h);
    }
    return s * (y1 - y0);
}

/* Largest edge / h(midpoint) of m under field fn. */
static double worst_ratio(const qtm_mesh *m, qtm_size_fn fn, void *user)
{
    const double *X = qtm_mesh_vertices(m);
    const uint32_t *T = qtm_mesh_elements(m);
    double w = 0;
    for (size_t t = 0; t < qtm_mesh_num_elements(m); t++)
        for (int e = 0; e < 3; e++) {
            const double *a = X + 2 * (size_t)T[3 * t + e], *b = X + 2 * (size_t)T[3 * t + (e + 1) % 3];
            double mid[2] = {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])};
            w = fmax(w, hypot(b[0] - a[0], b[1] - a[1]) / fn(mid, 2, user));
        }
    return w;
}

/* The unit square's corners and 20 seeded points inside. */
static qtm_input *square_points(qtm_context *ctx)
{
    double p[2 * 24] = {0, 0, 1, 0, 1, 1, 0, 1};
    uint64_t rng = 12345;
    for (int i = 4; i < 24; i++) {
        p[2 * i] = 0.05 + 0.9 * test_urand_state(&rng);
        p[2 * i + 1] = 0.05 + 0.9 * test_urand_state(&rng);
    }
    qtm_input *in = NULL;
    EXPECT(qtm_input_new(ctx, 2, &in) == QTM_OK);
    EXPECT(qtm_input_add_points(ctx, in, 24, p) == QTM_OK);
    return in;
}

/* The unit square with a square hole [0.6, 0.8]^2. */
static qtm_input *square_with_hole(qtm_context *ctx)
{
    double p[16] = {0, 0, 1, 0, 1, 1, 0, 1, 0.6, 0.6, 0.8, 0.6, 0.8, 0.8, 0.6, 0.8};
    uint32_t s[16] = {0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4};
    double hole[2] = {0.7, 0.7};
    qtm_input *in = NULL;
    EXPECT(qtm_input_new(ctx, 2, &in) == QTM_OK);
    EXPECT(qtm_input_add_points(ctx, in, 8, p) == QTM_OK);
    EXPECT(qtm_input_add_segments(ctx, in, 8, s, NULL) == QTM_OK);
    EXPECT(qtm_input_add_holes(ctx, in, 1, hole) == QTM_OK);
    return in;
}

typedef struct mode {
    const char *name;
    qtm_guarantee g;
    int domain;
    qtm_requirement req;
    int poly;       /* the square with a hole, else the point set */
    int background; /* the field as a qtm_size_field, else the callback */
    double cmax;    /* triangles <= cmax * integral (measured, with a margin) */
} mode;

static void run(const mode *md, qtm_size_field *bg)
{
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = md->poly ? square_with_hole(ctx) : square_points(ctx);
    qtm_options opt;
    qtm_options_init(&opt);
    opt.guarantee = md->g;
    opt.domain = md->domain;
    opt.size_field = md->background ? qtm_size_field_eval : graded;
    opt.size_field_user = md->background ? (void *)bg : NULL;
    qtm_mesh *m = NULL;
    qtm_status st = qtm_generate(ctx, in, &opt, &m);
    CHECK(st == QTM_OK, "%s: %s", md->name, qtm_context_message(ctx));
    if (st == QTM_OK) {
        double w = worst_ratio(m, opt.size_field, opt.size_field_user);
        CHECK(w <= 1 + 1e-9, "%s: an edge is %.6g times h at its midpoint", md->name, w);
        qtm_check_report rep;
        qtm_check_report_init(&rep);
        EXPECT(qtm_check_mesh(ctx, m, in, &rep) == QTM_OK);
        CHECK(qtm_check_meets(&rep, md->req), "%s: the guarantee (%s) does not hold", md->name,
              qtm_requirement_name(md->req));
        /* the field is on the square only: the square, less the hole for the .poly */
        double I = integral_rect(0, 1, 0, 1);
        if (md->poly)
            I -= integral_rect(0.6, 0.8, 0.6, 0.8);
        double c = (double)qtm_mesh_num_elements(m) / I;
        printf("%-28s %7zu triangles, integral of 1/h^2 %8.1f, constant %.3f, worst edge/h %.4f\n", md->name,
               qtm_mesh_num_elements(m), I, c, w);
        CHECK(c <= md->cmax && c >= 0.5, "%s: triangles / integral = %.3f, outside [0.5, %g]", md->name, c,
              md->cmax);
    }
    qtm_mesh_free(m);
    qtm_input_free(in);
    qtm_context_free(ctx);
}

/* The background mesh of the same field on the unit square: h linear in x on each
 * half, so interpolation is exact. */
static qtm_size_field *square_field(qtm_context *ctx)
{
    double xy[12] = {0, 0, 0.5, 0, 1, 0, 0, 1, 0.5, 1, 1, 1};
    double h[6] = {0.501, 0.001, 0.501, 0.501, 0.001, 0.501};
    uint32_t tri[12] = {0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4};
    qtm_size_field *f = NULL;
    EXPECT(qtm_size_field_new(ctx, 6, xy, h, 4, tri, &f) == QTM_OK);
    return f;
}

static void field_values(qtm_size_field *f)
{
    double p[2] = {0.25, 0.3}, q[2] = {1.5, 0.5}, r[2] = {0.5, 1.0};
    EXPECT(fabs(qtm_size_field_eval(p, 2, f) - 0.251) < 1e-12);
    EXPECT(isinf(qtm_size_field_eval(q, 2, f)));
    EXPECT(fabs(qtm_size_field_eval(r, 2, f) - 0.001) < 1e-15);
    EXPECT(isnan(qtm_size_field_eval(p, 3, f)));
}

/* A field built from these arrays must fail with QTM_ERR_INPUT and a message naming
 * `word`. */
static void bad_field(const char *what, size_t nv, const double *xy, const double *h, size_t nt, const uint32_t *tri,
                      const char *word)
{
    qtm_context *ctx = qtm_context_new();
    qtm_size_field *f = (qtm_size_field *)&f; /* must become NULL */
    qtm_status st = qtm_size_field_new(ctx, nv, xy, h, nt, tri, &f);
    CHECK(st == QTM_ERR_INPUT && f == NULL, "%s: status %d", what, (int)st);
    CHECK(strstr(qtm_context_message(ctx), word) != NULL, "%s: message '%s' lacks '%s'", what,
          qtm_context_message(ctx), word);
    qtm_context_free(ctx);
}

static double bad_value;
static double bad_callback(const double *x, int dim, void *user)
{
    (void)dim;
    (void)user;
    return x[0] > 0.4 && x[0] < 0.6 ? bad_value : 0.1;
}

static void bad_fields(void)
{
    double xy[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    double h[4] = {0.1, 0.1, 0.1, 0.1};
    uint32_t tri[6] = {0, 1, 2, 0, 2, 3};
    double h0[4] = {0.1, 0, 0.1, 0.1}, hn[4] = {0.1, 0.1, NAN, 0.1}, hi[4] = {INFINITY, 0.1, 0.1, 0.1},
           hm[4] = {0.1, 0.1, 0.1, -1};
    bad_field("h = 0", 4, xy, h0, 2, tri, "vertex 2 has length 0");
    bad_field("h = NaN", 4, xy, hn, 2, tri, "vertex 3");
    bad_field("h = inf", 4, xy, hi, 2, tri, "vertex 1");
    bad_field("h < 0", 4, xy, hm, 2, tri, "vertex 4");
    double xn[8] = {0, 0, 1, NAN, 1, 1, 0, 1};
    bad_field("NaN coordinate", 4, xn, h, 2, tri, "vertex 2");
    uint32_t out[6] = {0, 1, 2, 0, 2, 4};
    bad_field("index out of range", 4, xy, h, 2, out, "triangle 2");
    uint32_t cw[6] = {0, 1, 2, 0, 3, 2};
    bad_field("clockwise", 4, xy, h, 2, cw, "clockwise");
    double xl[8] = {0, 0, 1, 0, 2, 0, 0, 1};
    uint32_t flat[6] = {0, 1, 2, 0, 2, 3};
    bad_field("degenerate", 4, xl, h, 2, flat, "degenerate");
    uint32_t rep[6] = {0, 1, 1, 0, 2, 3};
    bad_field("repeated vertex", 4, xy, h, 2, rep, "repeats");
    uint32_t twice[6] = {0, 1, 2, 0, 1, 2};
    bad_field("the same triangle twice", 4, xy, h, 2, twice, "overlap");
    /* a vertex strictly inside another triangle */
    double xv[10] = {0, 0, 1, 0, 1, 1, 0, 1, 0.7, 0.2};
    double hv[5] = {0.1, 0.1, 0.1, 0.1, 0.1};
    uint32_t inside[9] = {0, 1, 2, 0, 2, 3, 1, 2, 4};
    bad_field("vertex inside a triangle", 5, xv, hv, 3, inside, "overlap");
    /* two triangles crossing without sharing an edge or a vertex inside: centroids */
    double xc[12] = {0, 0, 1, 0, 0.5, 1, 0, 0.5, 1, 0.5, 0.5, -0.5};
    double hc[6] = {0.1, 0.1, 0.1, 0.1, 0.1, 0.1};
    uint32_t star[6] = {0, 1, 2, 3, 5, 4};
    bad_field("crossing triangles", 6, xc, hc, 2, star, "overlap");
    bad_field("no triangles", 4, xy, h, 0, tri, "no triangles");

    /* a callback that is 0, negative or NaN somewhere: QTM_ERR_INPUT, no mesh */
    const double vals[3] = {0, -1, NAN};
    const qtm_guarantee gs[3] = {QTM_GUARANTEE_ASPECT, QTM_GUARANTEE_NONOBTUSE, QTM_GUARANTEE_ACUTE};
    for (int v = 0; v < 3; v++)
        for (int g = 0; g < 3; g++) {
            qtm_context *ctx = qtm_context_new();
            qtm_input *in = square_points(ctx);
            qtm_options opt;
            qtm_options_init(&opt);
            opt.guarantee = gs[g];
            opt.size_field = bad_callback;
            bad_value = vals[v];
            qtm_mesh *m = (qtm_mesh *)&m;
            qtm_status st = qtm_generate(ctx, in, &opt, &m);
            CHECK(st == QTM_ERR_INPUT && m == NULL, "callback %g, guarantee %d: status %d (%s)", vals[v], g,
                  (int)st, qtm_context_message(ctx));
            CHECK(strstr(qtm_context_message(ctx), "size field") != NULL, "callback %g: message '%s'", vals[v],
                  qtm_context_message(ctx));
            qtm_input_free(in);
            qtm_context_free(ctx);
        }
}

int main(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    qtm_context *ctx = qtm_context_new();
    qtm_size_field *bg = square_field(ctx);
    field_values(bg);
    const mode modes[] = {
        {"aspect, hull", QTM_GUARANTEE_ASPECT, QTM_DOMAIN_HULL, QTM_REQUIRE_POLYGON, 0, 0, 6},
        {"aspect, box", QTM_GUARANTEE_ASPECT, QTM_DOMAIN_BOX, QTM_REQUIRE_POLYGON, 0, 0, 6},
        {"aspect, root", QTM_GUARANTEE_ASPECT, QTM_DOMAIN_ROOT, QTM_REQUIRE_ASPECT4, 0, 0, 6},
        {"nonobtuse, root", QTM_GUARANTEE_NONOBTUSE, QTM_DOMAIN_ROOT, QTM_REQUIRE_NONOBTUSE, 0, 0, 16},
        {"acute, root", QTM_GUARANTEE_ACUTE, QTM_DOMAIN_ROOT, QTM_REQUIRE_ACUTE, 0, 0, 12},
        {".poly (square, hole)", QTM_GUARANTEE_ASPECT, QTM_DOMAIN_AUTO, QTM_REQUIRE_POLYGON, 1, 0, 6},
        {"aspect, hull, background", QTM_GUARANTEE_ASPECT, QTM_DOMAIN_HULL, QTM_REQUIRE_POLYGON, 0, 1, 6},
        {"nonobtuse, root, background", QTM_GUARANTEE_NONOBTUSE, QTM_DOMAIN_ROOT, QTM_REQUIRE_NONOBTUSE, 0, 1, 16},
        {"acute, root, background", QTM_GUARANTEE_ACUTE, QTM_DOMAIN_ROOT, QTM_REQUIRE_ACUTE, 0, 1, 12},
    };
    for (size_t i = 0; i < sizeof modes / sizeof *modes; i++)
        run(&modes[i], bg);
    qtm_size_field_free(bg);
    qtm_size_field_free(NULL);
    qtm_context_free(ctx);
    bad_fields();
    if (failures)
        fprintf(stderr, "%d failures\n", failures);
    return failures ? 1 : 0;
}

/* qtm_mesh_quality: angle and aspect-ratio report of a 2D triangle mesh.
 * Angles are classified without trigonometry: with X = |cross| and D = dot of the two
 * sides at a corner, the angle is atan2(X, D), and "angle >= T" is D <= X cot T. The
 * extreme angles are converted with atan2 once, at the end, from the (X, D) pair of
 * the winning corner, so the values equal qtm_tri_angles'. */
#include "../core.h"
#include "../geom/tri_quality.h"
#include "mesh_check.h"
#include "predicates.h"
#include <math.h>
#include <string.h>

/* cot(10 k degrees), k = 1..8, and tan(1e-9 degrees) */
static const double cot10[9] = {0.0,
                                5.671281819617709,
                                2.7474774194546225,
                                1.7320508075688774,
                                1.19175359259421,
                                0.83909963117728,
                                0.577350269189626,
                                0.36397023426620245,
                                0.17632698070846506};
#define TAN_TOL 1.7453292519943298e-11

typedef struct acc {
    qtm_quality *q;
    double min_x, min_d, min_cot; /* corner with the largest cot (smallest angle) */
    double max_x, max_d, max_cot; /* corner with the smallest cot (largest angle) */
    int have;
} acc;

/* Triangle's bins: [0,10) ... [70,80), [80,90] (right angles there), (90,100] ...
 * (170,180]. */
static int bin_of_degrees(double d)
{
    int bin;
    if (d <= 90.0 + QTM_CHECK_ANGLE_TOL) {
        bin = (int)(d / 10.0);
        return bin < 0 ? 0 : bin > 8 ? 8 : bin;
    }
    bin = 17 - (int)((180.0 - d) / 10.0);
    return bin < 9 ? 9 : bin > 17 ? 17 : bin;
}

static void corner(acc *s, double x, double d)
{
    qtm_quality *q = s->q;
    if (!(x > 0.0) || !isfinite(d) || !isfinite(x)) {
        /* a flat corner (0 or 180 degrees) or nonfinite data: the plain formula */
        double deg = atan2(x, d) * (180.0 / 3.14159265358979323846);
        if (isnan(deg))
            return;
        if (deg > 90.0 + QTM_CHECK_ANGLE_TOL)
            q->num_obtuse++;
        else if (fabs(deg - 90.0) <= QTM_CHECK_ANGLE_TOL)
            q->num_right++;
        q->angle_hist[bin_of_degrees(deg)]++;
        double c = deg < 90.0 ? INFINITY : -INFINITY;
        if (!s->have || c > s->min_cot) {
            s->min_cot = c;
            s->min_x = x;
            s->min_d = d;
        }
        if (!s->have || c < s->max_cot) {
            s->max_cot = c;
            s->max_x = x;
            s->max_d = d;
        }
        s->have = 1;
        return;
    }
    int bin = 0;
    if (d < -x * TAN_TOL) {
        q->num_obtuse++;
        int k = 0;
        while (k < 8 && d >= -x * cot10[k + 1])
            k++;
        bin = 17 - k;
        bin = bin < 9 ? 9 : bin;
    } else {
        if (fabs(d) <= x * TAN_TOL)
            q->num_right++;
        while (bin < 8 && d <= x * cot10[bin + 1])
            bin++;
    }
    q->angle_hist[bin]++;
    double c = d / x;
    if (!s->have || c > s->min_cot) {
        s->min_cot = c;
        s->min_x = x;
        s->min_d = d;
    }
    if (!s->have || c < s->max_cot) {
        s->max_cot = c;
        s->max_x = x;
        s->max_d = d;
    }
    s->have = 1;
}

qtm_status qtm_mesh_quality(qtm_context *ctx, const qtm_mesh *m, qtm_quality *q)
{
    if (!q)
        return qtm__fail(ctx, QTM_ERR_USAGE, "mesh_quality: q is NULL");
    memset(q, 0, sizeof *q);
    if (!m)
        return qtm__fail(ctx, QTM_ERR_USAGE, "no mesh given");
    q->num_vertices = m->nv;
    q->num_elements = m->ne;
    if (m->dim != 2 || m->npe != 3)
        return qtm__fail(ctx, QTM_ERR_USAGE,
                         "quality report needs a 2D triangle mesh (this one has dimension %d, "
                         "%d nodes per element)", m->dim, m->npe);
    acc s;
    memset(&s, 0, sizeof s);
    s.q = q;
    double area_sum = 0.0, area_c = 0.0; /* Kahan-compensated sum */
    double asp_sum = 0.0;
    size_t n_asp = 0;
    for (size_t t = 0; t < m->ne; t++) {
        const uint32_t *e = m->elems + 3 * t;
        if (e[0] >= m->nv || e[1] >= m->nv || e[2] >= m->nv) {
            q->num_degenerate++;
            continue;
        }
        const double *a = m->coords + 2 * (size_t)e[0];
        const double *b = m->coords + 2 * (size_t)e[1];
        const double *c = m->coords + 2 * (size_t)e[2];
        int o = qtm_check_orient2d(a, b, c);
        /* Angles and aspect ratio do not change with scale: bring huge or tiny triangles
         * into the normal range by an exact power of two so squares do not overflow. */
        double sc[6];
        double big = 0.0;
        for (int k = 0; k < 2; k++) {
            big = fmax(big, fmax(fabs(a[k]), fmax(fabs(b[k]), fabs(c[k]))));
        }
        if ((big > 1e150 || (big < 1e-140 && big > 0.0)) && isfinite(big)) {
            int ex;
            frexp(big, &ex);
            for (int k = 0; k < 2; k++) {
                sc[k] = ldexp(a[k], -ex);
                sc[2 + k] = ldexp(b[k], -ex);
                sc[4 + k] = ldexp(c[k], -ex);
            }
            a = sc;
            b = sc + 2;
            c = sc + 4;
        }
        if (o <= 0)
            q->num_degenerate++;
        double ar2 = qtm_tri_area2(a, b, c);
        if (a == sc) /* the area is not scale-free: undo the scaling (may overflow) */
            ar2 = qtm_tri_area2(m->coords + 2 * (size_t)e[0], m->coords + 2 * (size_t)e[1],
                                m->coords + 2 * (size_t)e[2]);
        double y = 0.5 * ar2 - area_c, sum = area_sum + y;
        area_c = (sum - area_sum) - y;
        area_sum = sum;
        double asp = o != 0 ? qtm_tri_aspect(a, b, c) : INFINITY;
        if (asp > q->max_aspect || isnan(asp))
            q->max_aspect = isnan(asp) ? INFINITY : asp;
        if (isfinite(asp)) {
            asp_sum += asp;
            n_asp++;
        }
        /* corners, as in qtm_tri_angles: at o with sides to u and v */
        const double *p[3] = {a, b, c};
        for (int i = 0; i < 3; i++) {
            const double *po = p[i], *u = p[(i + 1) % 3], *v = p[(i + 2) % 3];
            double ux = u[0] - po[0], uy = u[1] - po[1], vx = v[0] - po[0], vy = v[1] - po[1];
            corner(&s, fabs(ux * vy - uy * vx), ux * vx + uy * vy);
        }
    }
    if (s.have) {
        q->min_angle_deg = atan2(s.min_x, s.min_d) * (180.0 / 3.14159265358979323846);
        q->max_angle_deg = atan2(s.max_x, s.max_d) * (180.0 / 3.14159265358979323846);
    }
    q->mean_aspect = n_asp ? asp_sum / (double)n_asp : 0.0;
    q->area = area_sum;
    return QTM_OK;
}

void qtm_check_requirements(qtm_check_report *rep)
{
    const qtm_quality *q = &rep->quality;
    int any = q->num_elements > 0;
    rep->meets_nonobtuse = any && q->max_angle_deg <= 90.0 + QTM_CHECK_ANGLE_TOL;
    rep->meets_acute = any && q->min_angle_deg >= 36.87 - QTM_CHECK_ANGLE_TOL &&
                       q->max_angle_deg <= 80.0 + QTM_CHECK_ANGLE_TOL &&
                       q->max_aspect <= 5.0 / 3.0 + 1e-12;
    rep->meets_aspect4 = any && q->max_aspect <= 4.0 * (1.0 + 1e-12);
    /* Theorems 6-8 when every input angle is >= atan(1/3): the default hull/.poly mesh */
    rep->meets_polygon = any && q->max_aspect <= 5.0 * (1.0 + 1e-12) &&
                         q->min_angle_deg >= 18.434948822922010 - QTM_CHECK_ANGLE_TOL;
}

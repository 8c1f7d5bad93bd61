/* qtm_mesh_quality: angle and aspect-ratio report of a 2D triangle mesh. */
#include "../core.h"
#include "../geom/tri_quality.h"
#include "mesh_check.h"
#include "predicates.h"
#include <math.h>
#include <string.h>

qtm_status qtm_mesh_quality(qtm_context *ctx, const qtm_mesh *m, qtm_quality *q)
{
    memset(q, 0, sizeof *q);
    if (!m)
        return qtm__fail(ctx, QTM_ERR_USAGE, "no mesh given");
    q->num_vertices = m->nv;
    q->num_elements = m->ne;
    q->min_angle_deg = 180.0;
    q->max_angle_deg = 0.0;
    if (m->dim != 2 || m->npe != 3)
        return qtm__fail(ctx, QTM_ERR_USAGE,
                         "quality report needs a 2D triangle mesh (this one has dimension %d, "
                         "%d nodes per element)", m->dim, m->npe);
    double area_sum = 0.0, area_c = 0.0; /* Kahan-compensated sum */
    double asp_sum = 0.0;
    size_t n_asp = 0, n_ok = 0;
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
        if (o <= 0)
            q->num_degenerate++;
        double ar = 0.5 * qtm_tri_area2(a, b, c);
        double y = ar - area_c, s = area_sum + y;
        area_c = (s - area_sum) - y;
        area_sum = s;
        double asp = o != 0 ? qtm_tri_aspect(a, b, c) : INFINITY;
        if (asp > q->max_aspect || isnan(asp))
            q->max_aspect = isnan(asp) ? INFINITY : asp;
        if (isfinite(asp)) {
            asp_sum += asp;
            n_asp++;
        }
        double deg[3];
        qtm_tri_angles(a, b, c, deg);
        for (int i = 0; i < 3; i++) {
            double d = deg[i];
            if (isnan(d))
                continue;
            if (d < q->min_angle_deg)
                q->min_angle_deg = d;
            if (d > q->max_angle_deg)
                q->max_angle_deg = d;
            if (d > 90.0 + QTM_CHECK_ANGLE_TOL)
                q->num_obtuse++;
            else if (fabs(d - 90.0) <= QTM_CHECK_ANGLE_TOL)
                q->num_right++;
            /* Triangle's (and meshcheck.py's) bins: [0,10) ... [80,90] with right
             * angles in [80,90], then (90,100] ... (170,180]. */
            int bin;
            if (d <= 90.0 + QTM_CHECK_ANGLE_TOL) {
                bin = (int)(d / 10.0);
                bin = bin < 0 ? 0 : bin > 8 ? 8 : bin;
            } else {
                bin = 17 - (int)((180.0 - d) / 10.0);
                bin = bin < 9 ? 9 : bin > 17 ? 17 : bin;
            }
            q->angle_hist[bin]++;
        }
        n_ok++;
    }
    if (n_ok == 0)
        q->min_angle_deg = q->max_angle_deg = 0.0;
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
}

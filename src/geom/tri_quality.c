/* Quality measures of one triangle. Lengths are computed from coordinate
 * differences, so the results do not depend on translation (large offsets). */
#include "tri_quality.h"
#include <math.h>

double qtm_tri_area2(const double a[2], const double b[2], const double c[2])
{
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

double qtm_tri_aspect(const double a[2], const double b[2], const double c[2])
{
    double ab = (b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]);
    double bc = (c[0] - b[0]) * (c[0] - b[0]) + (c[1] - b[1]) * (c[1] - b[1]);
    double ca = (a[0] - c[0]) * (a[0] - c[0]) + (a[1] - c[1]) * (a[1] - c[1]);
    double l2 = ab > bc ? ab : bc;
    if (ca > l2)
        l2 = ca;
    double ar2 = fabs(qtm_tri_area2(a, b, c));
    if (!(ar2 > 0.0))
        return INFINITY;
    return l2 / ar2; /* longest^2 / (2*area) */
}

void qtm_tri_angles(const double a[2], const double b[2], const double c[2], double deg[3])
{
    const double *p[3] = {a, b, c};
    for (int i = 0; i < 3; i++) {
        const double *o = p[i], *u = p[(i + 1) % 3], *v = p[(i + 2) % 3];
        double ux = u[0] - o[0], uy = u[1] - o[1], vx = v[0] - o[0], vy = v[1] - o[1];
        /* atan2(|cross|, dot) is accurate for small and near-180 angles alike. */
        deg[i] = atan2(fabs(ux * vy - uy * vx), ux * vx + uy * vy) * (180.0 / 3.14159265358979323846);
    }
}

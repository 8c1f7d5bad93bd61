/* Tetrahedron quality: aspect ratio (longest edge over smallest height, the paper's
 * measure in 3D) and dihedral angles. */
#include "tet_quality.h"
#include <math.h>

static void sub(const double *p, const double *q, double *r)
{
    r[0] = p[0] - q[0], r[1] = p[1] - q[1], r[2] = p[2] - q[2];
}
static void cross(const double *u, const double *v, double *w)
{
    w[0] = u[1] * v[2] - u[2] * v[1];
    w[1] = u[2] * v[0] - u[0] * v[2];
    w[2] = u[0] * v[1] - u[1] * v[0];
}
static double dot(const double *u, const double *v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; }

void qtm_tet_quality_of(const double a[3], const double b[3], const double c[3], const double d[3],
                        qtm_tet_quality *q)
{
    const double *p[4] = {a, b, c, d};
    double e1[3], e2[3], e3[3], n[3];
    sub(b, a, e1), sub(c, a, e2), sub(d, a, e3);
    cross(e1, e2, n);
    q->vol6 = dot(n, e3);
    double lmax2 = 0;
    for (int i = 0; i < 4; i++)
        for (int j = i + 1; j < 4; j++) {
            double e[3];
            sub(p[i], p[j], e);
            lmax2 = fmax(lmax2, dot(e, e));
        }
    /* face i is opposite vertex i; its outward normal (length = 2 * area) */
    static const int fv[4][3] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};
    double nrm[4][3], amax = 0;
    for (int i = 0; i < 4; i++) {
        double u[3], v[3];
        sub(p[fv[i][1]], p[fv[i][0]], u);
        sub(p[fv[i][2]], p[fv[i][0]], v);
        cross(u, v, nrm[i]);
        amax = fmax(amax, sqrt(dot(nrm[i], nrm[i])));
    }
    /* height onto the largest face = vol6 / (2 * area) = vol6 / |normal| */
    q->aspect = q->vol6 > 0 ? sqrt(lmax2) * amax / q->vol6 : INFINITY;
    q->min_dih = 180, q->max_dih = 0;
    for (int i = 0; i < 4; i++)
        for (int j = i + 1; j < 4; j++) {
            double ni = sqrt(dot(nrm[i], nrm[i])), nj = sqrt(dot(nrm[j], nrm[j]));
            double cs = ni > 0 && nj > 0 ? -dot(nrm[i], nrm[j]) / (ni * nj) : 1;
            cs = fmax(-1.0, fmin(1.0, cs));
            double ang = acos(cs) * (180.0 / 3.14159265358979323846);
            q->min_dih = fmin(q->min_dih, ang);
            q->max_dih = fmax(q->max_dih, ang);
        }
}

int qtm_tets_fill_bbox(const double *coords, size_t nv, const uint32_t *tets, size_t nt, double lo[3], double hi[3],
                       double *vol, double *box)
{
    for (int a = 0; a < 3; a++)
        lo[a] = INFINITY, hi[a] = -INFINITY;
    for (size_t i = 0; i < nv; i++)
        for (int a = 0; a < 3; a++)
            lo[a] = fmin(lo[a], coords[3 * i + (size_t)a]), hi[a] = fmax(hi[a], coords[3 * i + (size_t)a]);
    double vol6 = 0;
    for (size_t t = 0; t < nt; t++) {
        const double *p[4];
        for (int k = 0; k < 4; k++)
            p[k] = coords + 3 * (size_t)tets[4 * t + (size_t)k];
        double u[3], v[3], w[3], n[3];
        sub(p[1], p[0], u), sub(p[2], p[0], v), sub(p[3], p[0], w);
        cross(u, v, n);
        vol6 += fabs(dot(n, w));
    }
    const double box6 = 6 * (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
    if (vol)
        *vol = vol6 / 6;
    if (box)
        *box = box6 / 6;
    return nt && box6 > 0 && fabs(vol6 - box6) <= 1e-9 * box6;
}

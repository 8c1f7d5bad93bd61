/* Lemma 3 construction (Bern-Eppstein-Gilbert 1994, Sec. 3.1, Fig. 3a).
 * See nonobtuse_gadget.h for the contract and docs/nonobtuse.md for the proof. */
#include "theorem2_gadget.h"

/* Canonical gadget for x in quadrant 0, indices as documented in the header. */
static const double canon_fixed[QTM_NONOBTUSE_NPTS][2] = {
    {-1.0, -1.0}, {0.0, -1.0}, {1.0, -1.0}, {1.0, 0.0},
    {1.0, 1.0},   {0.0, 1.0},  {-1.0, 1.0}, {-1.0, 0.0},
    {0.0, 0.0} /* x, filled in */, {-0.5, 0.5}, {-0.25, -0.25}, {0.5, -0.5},
};

static const int canon_tris[QTM_NONOBTUSE_NTRIS][3] = {
    /* the six triangles that move with x */
    {8, 3, 4},   /* x and the outer side (1,0)-(1,1) of its box */
    {8, 4, 5},   /* x and the outer side (1,1)-(0,1) */
    {8, 5, 9},   /* x, the shared outer corner (0,1), the adjacent centre */
    {8, 11, 3},  /* x, the adjacent centre (1/2,-1/2), the shared outer corner (1,0) */
    {8, 9, 10},  /* x, adjacent centre, diagonal point */
    {8, 10, 11}, /* x, diagonal point, other adjacent centre */
    /* the eight fixed triangles */
    {9, 5, 6},   {9, 6, 7},   {9, 7, 10}, {10, 7, 0},
    {10, 0, 1},  {10, 1, 11}, {11, 1, 2}, {11, 2, 3},
};

static int in_range(double v)
{
    /* closed interval [1/4, 1/2]; NaN fails both comparisons */
    return v >= 0.25 && v <= 0.5;
}

int qtm_nonobtuse_gadget(const double x[2], int quadrant, double pts_out[][2], int *npts,
                         int tris_out[][3], int *ntris)
{
    static const int sgn[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
    if (!x || !pts_out || !npts || !tris_out || !ntris || quadrant < 0 || quadrant > 3)
        return -1;
    double ax = sgn[quadrant][0] > 0 ? x[0] : -x[0];
    double ay = sgn[quadrant][1] > 0 ? x[1] : -x[1];
    if (!in_range(ax) || !in_range(ay))
        return -1;
    return qtm_nonobtuse_gadget_with(x, quadrant, canon_fixed + 9, pts_out, npts, tris_out, ntris);
}

int qtm_nonobtuse_gadget_with(const double x[2], int quadrant, const double steiner[3][2], double pts_out[][2],
                              int *npts, int tris_out[][3], int *ntris)
{
    if (!x || !steiner || !pts_out || !npts || !tris_out || !ntris || quadrant < 0 || quadrant > 3)
        return -1;
    /* Output = rotation by quadrant*90 degrees (counterclockwise) of the canonical
     * gadget.  The rotation (u,v) -> (-v,u) is exact in floating point.  It maps
     * boundary index i to (i + 2) mod 8 and keeps the meaning of 8..11. */
    int map[QTM_NONOBTUSE_NPTS];
    for (int i = 0; i < QTM_NONOBTUSE_NPTS; i++) {
        map[i] = i < QTM_NONOBTUSE_NBOUNDARY ? (i + 2 * quadrant) % QTM_NONOBTUSE_NBOUNDARY
                                             : i;
        if (i == 8)
            continue;
        double u = i > 8 ? steiner[i - 9][0] : canon_fixed[i][0], v = i > 8 ? steiner[i - 9][1] : canon_fixed[i][1];
        for (int r = 0; r < quadrant; r++) {
            double t = u;
            u = -v;
            v = t;
        }
        pts_out[map[i]][0] = u;
        pts_out[map[i]][1] = v;
    }
    pts_out[8][0] = x[0];
    pts_out[8][1] = x[1];
    for (int t = 0; t < QTM_NONOBTUSE_NTRIS; t++)
        for (int k = 0; k < 3; k++)
            tris_out[t][k] = map[canon_tris[t][k]];
    *npts = QTM_NONOBTUSE_NPTS;
    *ntris = QTM_NONOBTUSE_NTRIS;
    return 0;
}

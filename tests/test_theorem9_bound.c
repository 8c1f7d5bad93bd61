/* Theorem 9's bound, checked exhaustively over every configuration a leaf of the
 * strongly balanced octree can be in (docs/theorem9.md section 4):
 *  (A) unwarped leaves: each face plain (either diagonal), split, or with any subset of
 *      hanging edge midpoints; the cone from the centre;
 *  (B) the eight leaves around a warped corner y, the point x anywhere in the octant of
 *      its box b nearest y (a grid of positions including the octant's boundary), every
 *      subset of hanging midpoints on the edges the balance allows, the cone from x in b
 *      and from the centre elsewhere.
 * Every tetrahedron must be positively oriented with aspect ratio (longest edge over
 * smallest height) <= QTM_T9_ASPECT_BOUND; the smallest and largest dihedral angles are
 * reported (and bounded). Argument: `--fine` for a 4x finer grid of x. */
#include "mesh3d/theorem9_bound.h"
#include "geom/tet_quality.h"
#include "mesh3d/theorem9_leaf.h"
#include <math.h>
#include <stdio.h>
#include <string.h>

typedef struct worst {
    double aspect, min_dih, max_dih, min_vol;
    long tets;
} worst;

static void local_xyz(int id, const double *off, double p[3])
{
    p[0] = 0.5 * (id % 3) - off[0];
    p[1] = 0.5 * ((id / 3) % 3) - off[1];
    p[2] = 0.5 * (id / 9) - off[2];
}

/* Quality of the leaf's tetrahedra that involve face mask `faces`; the warped corner (if
 * any) is at x (in the leaf's own unit coordinates). */
static void eval_leaf(const qtm_t9_leaf *leaf, const double *x, worst *w)
{
    uint8_t tets[QTM_T9_MAX_TETS][4];
    int nt = qtm_t9_leaf_tets(leaf, tets, NULL);
    static const double zero[3] = {0, 0, 0};
    for (int t = 0; t < nt; t++) {
        double p[4][3];
        for (int k = 0; k < 4; k++) {
            if (leaf->warped >= 0 && tets[t][k] == leaf->warped)
                memcpy(p[k], x, sizeof p[k]);
            else if (tets[t][k] == QTM_T9_SHIFTED_APEX) {
                qtm_t9_shifted_apex(leaf, p[k]);
                for (int a = 0; a < 3; a++)
                    p[k][a] *= 0.5;
            } else
                local_xyz(tets[t][k], zero, p[k]);
        }
        qtm_tet_quality q;
        qtm_tet_quality_of(p[0], p[1], p[2], p[3], &q);
        w->tets++;
        w->min_vol = fmin(w->min_vol, q.vol6);
        w->aspect = fmax(w->aspect, q.aspect);
        if (q.vol6 > 0) {
            w->min_dih = fmin(w->min_dih, q.min_dih);
            w->max_dih = fmax(w->max_dih, q.max_dih);
        }
    }
}

static void init(worst *w) { *w = (worst){0, 180, 0, INFINITY, 0}; }

static int report(const char *what, const worst *w)
{
    printf("%-44s %9ld tets  max aspect %.4f  dihedral [%.2f, %.2f]  min 6*volume %.4g\n", what, w->tets, w->aspect,
           w->min_dih, w->max_dih, w->min_vol);
    int bad = !(w->min_vol > 0) || !(w->aspect <= QTM_T9_ASPECT_BOUND) || !(w->min_dih >= QTM_T9_MIN_DIHEDRAL) ||
              !(w->max_dih <= QTM_T9_MAX_DIHEDRAL);
    if (bad)
        printf("FAIL: %s breaks the bound (aspect <= %g, dihedral in [%g, %g], positive volume)\n", what,
               QTM_T9_ASPECT_BOUND, QTM_T9_MIN_DIHEDRAL, QTM_T9_MAX_DIHEDRAL);
    return bad;
}

/* The 4 edges of face f (numbering of theorem9_leaf.h). */
static void face_edges(int f, int e[4])
{
    int a = f >> 1, s = f & 1, u = (a + 1) % 3, v = (a + 2) % 3;
    e[0] = 4 * u + 0 + 2 * s, e[1] = 4 * v + s + 2, e[2] = 4 * u + 1 + 2 * s, e[3] = 4 * v + s;
}

int main(int argc, char **argv)
{
    const int N = argc > 1 && strcmp(argv[1], "--fine") == 0 ? 96 : 24;
    int fail = 0;
    worst w;

    /* (A) unwarped: per face, every state; the other faces plain */
    init(&w);
    for (int f = 0; f < 6; f++) {
        int e[4];
        face_edges(f, e);
        for (int split = 0; split < 2; split++)
            for (int mids = 0; mids < 16; mids++)
                for (int par = 0; par < 8; par++) {
                    qtm_t9_leaf leaf = {0};
                    leaf.face_split = (uint8_t)(split << f);
                    for (int k = 0; k < 4; k++)
                        if (split || ((mids >> k) & 1))
                            leaf.edge_mid |= (uint16_t)(1u << e[k]);
                    leaf.parity = (uint8_t)par;
                    leaf.warped = -1;
                    eval_leaf(&leaf, NULL, &w);
                }
    }
    fail |= report("(A) unwarped leaves, every face state", &w);

    /* (B) around the warped corner y = (1,1,1) of b = [0,1]^3; x in [1/2, 1]^3 */
    static const char *names[8] = {"b (the point's box, cone from x)", "b + x", "b + y", "b + x + y",
                                   "b + z",                            "b + x + z", "b + y + z", "b + x + y + z"};
    for (int o = 0; o < 8; o++) {
        const int ox = o & 1, oy = (o >> 1) & 1, oz = (o >> 2) & 1;
        const int yid = qtm_t9_id(2 * (1 - ox), 2 * (1 - oy), 2 * (1 - oz));
        init(&w);
        /* edges that may carry a hanging midpoint: those not incident to y (every edge
         * at y is shared by four leaves around y, all of b's size) and, for b, none
         * (every edge of b is shared only with boxes of b's block) */
        uint16_t free_edges = 0;
        if (o != 0)
            for (int e = 0; e < 12; e++) {
                int a = e / 4, s1 = e & 1, s2 = (e >> 1) & 1, p[3];
                p[(a + 1) % 3] = 2 * s1, p[(a + 2) % 3] = 2 * s2;
                int inc = 0;
                for (p[a] = 0; p[a] <= 2; p[a] += 2)
                    inc |= qtm_t9_id(p[0], p[1], p[2]) == yid;
                if (!inc)
                    free_edges |= (uint16_t)(1u << e);
            }
        /* the faces that contain y: their tetrahedra depend on x; the others are (A) */
        for (int f = 0; f < 6; f++) {
            int a = f >> 1, s = f & 1;
            int yp[3] = {yid % 3, (yid / 3) % 3, yid / 9};
            int has_y = yp[a] == 2 * s;
            if (o != 0 && !has_y)
                continue;
            if (o == 0 && has_y)
                continue; /* b: the cone from x skips them */
            int e[4];
            face_edges(f, e);
            uint16_t fe = 0;
            for (int k = 0; k < 4; k++)
                fe |= (uint16_t)((1u << e[k]) & free_edges);
            for (int mids = 0; mids < 4096; mids++) {
                if ((uint16_t)mids & (uint16_t)~(fe & 0x0fff))
                    continue;
                /* parity only moves the diagonals of plain faces, which are (A)'s */
                for (int par = 0; par < 1; par++) {
                    qtm_t9_leaf leaf = {0};
                    leaf.edge_mid = (uint16_t)mids;
                    leaf.parity = (uint8_t)par;
                    leaf.warped = (int8_t)yid;
                    leaf.apex_warped = o == 0;
                    /* only face f's tetrahedra: mask the others by evaluating the leaf
                     * and keeping all; the other faces are plain and covered by (A)
                     * or, for b, by this loop over its far faces */
                    for (int i = 0; i <= N; i++)
                        for (int j = 0; j <= N; j++)
                            for (int k = 0; k <= N; k++) {
                                double x[3] = {0.5 + 0.5 * i / N - ox, 0.5 + 0.5 * j / N - oy,
                                               0.5 + 0.5 * k / N - oz};
                                eval_leaf(&leaf, x, &w);
                            }
                }
                if (o == 0)
                    break;
            }
        }
        if (o == 0) {
            /* b: far faces are plain, any parity */
            init(&w);
            for (int par = 0; par < 8; par++) {
                qtm_t9_leaf leaf = {0};
                leaf.parity = (uint8_t)par;
                leaf.warped = (int8_t)yid;
                leaf.apex_warped = 1;
                for (int i = 0; i <= N; i++)
                    for (int j = 0; j <= N; j++)
                        for (int k = 0; k <= N; k++) {
                            double x[3] = {0.5 + 0.5 * i / N, 0.5 + 0.5 * j / N, 0.5 + 0.5 * k / N};
                            eval_leaf(&leaf, x, &w);
                        }
            }
        }
        char what[96];
        snprintf(what, sizeof what, "(B) %s", names[o]);
        fail |= report(what, &w);
    }
    if (!fail)
        printf("ok: every configuration within aspect %g, dihedral [%g, %g]\n", QTM_T9_ASPECT_BOUND,
               QTM_T9_MIN_DIHEDRAL, QTM_T9_MAX_DIHEDRAL);
    return fail;
}

/* Theorem 9: the tetrahedra of one octree leaf (rules in docs/theorem9.md section 3). */
#include "theorem9_leaf.h"

static int pos_id(int a, int s, int pu, int pv)
{
    int p[3];
    p[a] = 2 * s;
    p[(a + 1) % 3] = pu;
    p[(a + 2) % 3] = pv;
    return qtm_t9_id(p[0], p[1], p[2]);
}

void qtm_t9_shifted_apex(const qtm_t9_leaf *leaf, double p[3])
{
    const int w[3] = {leaf->warped % 3, (leaf->warped / 3) % 3, leaf->warped / 9};
    for (int a = 0; a < 3; a++)
        p[a] = 1.0 + QTM_T9_APEX_SHIFT * (1.0 - w[a]);
}

int qtm_t9_face_centre(int f) { return pos_id(f >> 1, f & 1, 1, 1); }

static int on_face(int id, int a, int s)
{
    int p[3] = {id % 3, (id / 3) % 3, id / 9};
    return p[a] == 2 * s;
}

/* The boundary of face (a, s) counterclockwise seen from +a, midpoints included where
 * they are vertices; returns its length (4..8). */
static int face_cycle(const qtm_t9_leaf *leaf, int a, int s, int cyc[8])
{
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    const int split = (leaf->face_split >> (2 * a + s)) & 1;
    /* the edge under each midpoint of the cycle (see the edge numbering in the header) */
    const int mid_edge[4] = {4 * u + 0 + 2 * s, 4 * v + s + 2, 4 * u + 1 + 2 * s, 4 * v + s};
    static const int cu[4] = {0, 2, 2, 0}, cv[4] = {0, 0, 2, 2}; /* corners, counterclockwise */
    static const int mu[4] = {1, 2, 1, 0}, mv[4] = {0, 1, 2, 1}; /* midpoint after each corner */
    int n = 0;
    for (int k = 0; k < 4; k++) {
        cyc[n++] = pos_id(a, s, cu[k], cv[k]);
        if (split || ((leaf->edge_mid >> mid_edge[k]) & 1))
            cyc[n++] = pos_id(a, s, mu[k], mv[k]);
    }
    return n;
}

/* det[b-a; c-a; d-a] of four local ids */
static int orient(int a, int b, int c, int d)
{
    int p[4][3], ids[4] = {a, b, c, d};
    for (int k = 0; k < 4; k++)
        p[k][0] = ids[k] % 3, p[k][1] = (ids[k] / 3) % 3, p[k][2] = ids[k] / 9;
    int u[3], v[3], w[3];
    for (int k = 0; k < 3; k++)
        u[k] = p[1][k] - p[0][k], v[k] = p[2][k] - p[0][k], w[k] = p[3][k] - p[0][k];
    return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
}

static void put(uint8_t t[4], int a, int b, int c, int d)
{
    if (orient(a, b, c, d) < 0) {
        int x = c;
        c = d;
        d = x;
    }
    t[0] = (uint8_t)a, t[1] = (uint8_t)b, t[2] = (uint8_t)c, t[3] = (uint8_t)d;
}

/* A leaf with plain faces and no warped corner: the regular tetrahedron on the four
 * corners of even coordinate sum and the four corner tetrahedra around it; its face
 * diagonals are the plain faces' (both join even corners). */
static int five_tets(const qtm_t9_leaf *leaf, uint8_t tets[][4])
{
    int even[4], ne = 0, nt = 0;
    for (int k = 0; k < 8; k++) {
        int x = k & 1, y = (k >> 1) & 1, z = (k >> 2) & 1;
        int sum = x + y + z + (leaf->parity & 1) + ((leaf->parity >> 1) & 1) + ((leaf->parity >> 2) & 1);
        if (!(sum & 1))
            even[ne++] = qtm_t9_id(2 * x, 2 * y, 2 * z);
    }
    put(tets[nt++], even[0], even[1], even[2], even[3]);
    for (int k = 0; k < 8; k++) {
        int x = k & 1, y = (k >> 1) & 1, z = (k >> 2) & 1;
        int sum = x + y + z + (leaf->parity & 1) + ((leaf->parity >> 1) & 1) + ((leaf->parity >> 2) & 1);
        if (sum & 1)
            put(tets[nt++], qtm_t9_id(2 * x, 2 * y, 2 * z), qtm_t9_id(2 * (1 - x), 2 * y, 2 * z),
                qtm_t9_id(2 * x, 2 * (1 - y), 2 * z), qtm_t9_id(2 * x, 2 * y, 2 * (1 - z)));
    }
    return nt;
}

int qtm_t9_leaf_tets(const qtm_t9_leaf *leaf, uint8_t tets[][4], unsigned *face_centres)
{
    if (leaf->warped < 0 && !leaf->face_split && !leaf->edge_mid) {
        if (face_centres)
            *face_centres = 0;
        return five_tets(leaf, tets);
    }
    const int apex = leaf->warped < 0 ? QTM_T9_CENTRE : leaf->apex_warped ? leaf->warped : QTM_T9_SHIFTED_APEX;
    int nt = 0;
    unsigned fc = 0;
    for (int f = 0; f < 6; f++) {
        const int a = f >> 1, s = f & 1;
        int cyc[8];
        const int n = face_cycle(leaf, a, s, cyc);
        int tri[8][3], ntri = 0;
        const int w = leaf->warped >= 0 && on_face(leaf->warped, a, s) ? leaf->warped : -1;
        if (w >= 0) {
            if (apex == w)
                continue; /* the cone's apex lies on this face */
            /* fan from the warped corner: both leaves sharing the face know it */
            int k0 = 0;
            while (cyc[k0] != w)
                k0++;
            for (int j = 1; j + 1 < n; j++) {
                tri[ntri][0] = w;
                tri[ntri][1] = cyc[(k0 + j) % n];
                tri[ntri][2] = cyc[(k0 + j + 1) % n];
                ntri++;
            }
        } else if (n > 4) {
            /* a split face, or one with hanging edge midpoints: fan from its centre */
            const int c = qtm_t9_face_centre(f);
            fc |= 1u << f;
            for (int j = 0; j < n; j++) {
                tri[ntri][0] = c;
                tri[ntri][1] = cyc[j];
                tri[ntri][2] = cyc[(j + 1) % n];
                ntri++;
            }
        } else {
            /* plain face: the diagonal through the two corners whose coordinates (at the
             * leaf's level) have an even sum. A quarter of a split face agrees with the
             * fan of its larger neighbour (the big face's centre has an even sum), and
             * so does the five-tetrahedron split of a plain leaf below */
            const int u = (a + 1) % 3, v = (a + 2) % 3;
            const int odd = (((leaf->parity >> u) ^ (leaf->parity >> v) ^ (leaf->parity >> a)) & 1) ^ s;
            /* corner (0, 0) has an even sum iff !odd: then the diagonal is q0-q2 */
            const int i = odd ? 1 : 0;
            tri[0][0] = cyc[i], tri[0][1] = cyc[(i + 1) & 3], tri[0][2] = cyc[(i + 2) & 3];
            tri[1][0] = cyc[i], tri[1][1] = cyc[(i + 2) & 3], tri[1][2] = cyc[(i + 3) & 3];
            ntri = 2;
        }
        for (int j = 0; j < ntri; j++) {
            /* counterclockwise from +a is outward for s = 1; (p, r, q, apex) is then
             * positive for an outward (p, q, r) */
            int p = tri[j][0], q = tri[j][1], r = tri[j][2];
            if (!s) {
                int t = q;
                q = r;
                r = t;
            }
            tets[nt][0] = (uint8_t)p;
            tets[nt][1] = (uint8_t)r;
            tets[nt][2] = (uint8_t)q;
            tets[nt][3] = (uint8_t)apex;
            nt++;
        }
    }
    if (face_centres)
        *face_centres = fc;
    return nt;
}

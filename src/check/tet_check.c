/* qtm_check_tets: validity and quality of a tetrahedral mesh (tet_check.h).
 *
 * Faces: the four outward faces of every tetrahedron, as sorted vertex triples with the
 * parity of their orientation, are sorted; equal triples must come in pairs of
 * opposite parity. The faces left alone are the boundary, which drives the volume
 * check (divergence theorem) and the hanging-vertex check (a multi-level grid over the
 * boundary faces' boxes: each face goes to the level whose cells are at least its size,
 * so graded meshes cost O(1) cells per face). Orientation and coplanarity are exact. */
#include "tet_check.h"
#include "predicates.h"
#include "../geom/predicates.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

typedef struct face {
    uint32_t v[3]; /* sorted */
    uint32_t tet;
    uint8_t parity; /* of the outward orientation against the sorted order */
    uint8_t side;   /* which face of the tetrahedron (0..3) */
} face;

static int cmp_face(const void *pa, const void *pb)
{
    const face *a = pa, *b = pb;
    for (int i = 0; i < 3; i++)
        if (a->v[i] != b->v[i])
            return a->v[i] < b->v[i] ? -1 : 1;
    return (a->tet > b->tet) - (a->tet < b->tet);
}

/* The outward faces of a positive tetrahedron (a, b, c, d). */
static const int FACE[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

static face make_face(const uint32_t *t, uint32_t tet, int side)
{
    uint32_t x = t[FACE[side][0]], y = t[FACE[side][1]], z = t[FACE[side][2]];
    int par = 0;
    /* bubble sort of three, counting swaps */
    if (x > y) { uint32_t s = x; x = y; y = s; par ^= 1; }
    if (y > z) { uint32_t s = y; y = z; z = s; par ^= 1; }
    if (x > y) { uint32_t s = x; x = y; y = s; par ^= 1; }
    face f = {{x, y, z}, tet, (uint8_t)par, (uint8_t)side};
    return f;
}

static const double *V(const qtm_mesh *m, uint32_t i) { return m->coords + 3 * (size_t)i; }

/* A used vertex by its coordinates (for duplicates and the input points). */
typedef struct vkey {
    double p[3];
    uint32_t v;
} vkey;

static int cmp_p3(const double *a, const double *b)
{
    for (int k = 0; k < 3; k++)
        if (a[k] != b[k])
            return a[k] < b[k] ? -1 : 1;
    return 0;
}

static int cmp_vkey(const void *pa, const void *pb)
{
    const vkey *a = pa, *b = pb;
    int c = cmp_p3(a->p, b->p);
    return c ? c : (a->v > b->v) - (a->v < b->v);
}

/* ---- quality of one tetrahedron ------------------------------------------------- */

static void sub3(const double *a, const double *b, double *r)
{
    r[0] = a[0] - b[0], r[1] = a[1] - b[1], r[2] = a[2] - b[2];
}
static void cross3(const double *a, const double *b, double *r)
{
    r[0] = a[1] * b[2] - a[2] * b[1];
    r[1] = a[2] * b[0] - a[0] * b[2];
    r[2] = a[0] * b[1] - a[1] * b[0];
}
static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static double len3(const double *a) { return sqrt(dot3(a, a)); }

typedef struct tet_q {
    double vol6; /* six times the volume */
    double min_dih, max_dih, aspect, radius_edge;
} tet_q;

static tet_q tet_quality(const double *p[4])
{
    tet_q q = {0, 180, 0, 0, 0};
    double e[3][3];
    for (int i = 0; i < 3; i++)
        sub3(p[i + 1], p[0], e[i]);
    double cr[3];
    cross3(e[0], e[1], cr);
    double vol6 = q.vol6 = dot3(cr, e[2]);
    /* outward face normals n_i (opposite vertex i) and their lengths (2 x area) */
    double n[4][3], area2[4];
    for (int s = 0; s < 4; s++) {
        double u[3], w[3];
        sub3(p[FACE[s][1]], p[FACE[s][0]], u);
        sub3(p[FACE[s][2]], p[FACE[s][0]], w);
        cross3(u, w, n[s]);
        area2[s] = len3(n[s]);
    }
    /* dihedral angle at the edge shared by faces s and t: pi - angle(n_s, n_t) */
    for (int s = 0; s < 4; s++)
        for (int t = s + 1; t < 4; t++) {
            double c = -dot3(n[s], n[t]) / (area2[s] * area2[t]);
            c = c > 1 ? 1 : (c < -1 ? -1 : c);
            double a = acos(c) * 180 / PI;
            q.min_dih = fmin(q.min_dih, a);
            q.max_dih = fmax(q.max_dih, a);
        }
    double lmax = 0, lmin = INFINITY;
    for (int i = 0; i < 4; i++)
        for (int j = i + 1; j < 4; j++) {
            double d[3];
            sub3(p[i], p[j], d);
            double l = len3(d);
            lmax = fmax(lmax, l);
            lmin = fmin(lmin, l);
        }
    double amax = fmax(fmax(area2[0], area2[1]), fmax(area2[2], area2[3]));
    /* smallest height = 3V / largest area = vol6 / area2max */
    q.aspect = lmax * amax / vol6;
    /* circumcentre c - p0 = (|e0|^2 (e1 x e2) + |e1|^2 (e2 x e0) + |e2|^2 (e0 x e1)) / vol6 / 2 */
    double c12[3], c20[3], c01[3], cc[3];
    cross3(e[1], e[2], c12);
    cross3(e[2], e[0], c20);
    cross3(e[0], e[1], c01);
    double l0 = dot3(e[0], e[0]), l1 = dot3(e[1], e[1]), l2 = dot3(e[2], e[2]);
    for (int k = 0; k < 3; k++)
        cc[k] = (l0 * c12[k] + l1 * c20[k] + l2 * c01[k]) / (2 * vol6);
    q.radius_edge = len3(cc) / lmin;
    return q;
}

/* ---- hanging vertices on boundary faces ----------------------------------------- */

#define LEVELS 20

typedef struct cell_entry {
    uint64_t key;
    uint32_t face;
} cell_entry;

static int cmp_entry(const void *pa, const void *pb)
{
    const cell_entry *a = pa, *b = pb;
    if (a->key != b->key)
        return a->key < b->key ? -1 : 1;
    return (a->face > b->face) - (a->face < b->face);
}

static uint64_t cell_key(int L, uint64_t x, uint64_t y, uint64_t z)
{
    return ((uint64_t)L << 60) | (x << 40) | (y << 20) | z;
}

typedef struct grid {
    double lo[3], scale; /* normalised coordinate = (x - lo) * scale, in [0, 1] */
} grid;

static uint64_t cell_of(const grid *g, double x, int k, int L)
{
    double t = (x - g->lo[k]) * g->scale;
    t = t < 0 ? 0 : (t > 1 ? 1 : t);
    uint64_t c = (uint64_t)(t * (double)(1u << L));
    uint64_t max = ((uint64_t)1 << L) - 1;
    return c > max ? max : c;
}

/* 1 when p (coplanar with triangle abc, not one of its corners) lies in the closed
 * triangle: the three 2D orientations in the projection that drops the normal's
 * largest axis never disagree in sign. */
static int in_triangle(const double *a, const double *b, const double *c, const double *p)
{
    double u[3], w[3], nrm[3];
    sub3(b, a, u);
    sub3(c, a, w);
    cross3(u, w, nrm);
    int drop = fabs(nrm[0]) >= fabs(nrm[1]) ? (fabs(nrm[0]) >= fabs(nrm[2]) ? 0 : 2) : (fabs(nrm[1]) >= fabs(nrm[2]) ? 1 : 2);
    int i0 = drop == 0 ? 1 : 0, i1 = drop == 2 ? 1 : 2;
    double A[2] = {a[i0], a[i1]}, B[2] = {b[i0], b[i1]}, C[2] = {c[i0], c[i1]}, P[2] = {p[i0], p[i1]};
    int s1 = qtm_check_orient2d(A, B, P), s2 = qtm_check_orient2d(B, C, P), s3 = qtm_check_orient2d(C, A, P);
    if (s1 == 0 && s2 == 0 && s3 == 0)
        return 0; /* degenerate projection (the face itself is degenerate) */
    int pos = s1 > 0 || s2 > 0 || s3 > 0, neg = s1 < 0 || s2 < 0 || s3 < 0;
    return !(pos && neg);
}

static qtm_status hanging_vertices(qtm_context *ctx, const qtm_mesh *m, const face *bf, size_t nb,
                                   qtm_check_report *rep)
{
    if (nb == 0)
        return QTM_OK;
    grid g;
    double hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    g.lo[0] = g.lo[1] = g.lo[2] = INFINITY;
    for (size_t f = 0; f < nb; f++)
        for (int i = 0; i < 3; i++)
            for (int k = 0; k < 3; k++) {
                g.lo[k] = fmin(g.lo[k], V(m, bf[f].v[i])[k]);
                hi[k] = fmax(hi[k], V(m, bf[f].v[i])[k]);
            }
    double ext = fmax(fmax(hi[0] - g.lo[0], hi[1] - g.lo[1]), hi[2] - g.lo[2]);
    g.scale = ext > 0 ? 1.0 / ext : 1.0;
    cell_entry *ent = malloc(8 * nb * sizeof *ent);
    if (!ent)
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory checking boundary faces");
    size_t ne = 0;
    unsigned used_levels = 0;
    for (size_t f = 0; f < nb; f++) {
        double flo[3], fhi[3];
        for (int k = 0; k < 3; k++) {
            flo[k] = fmin(fmin(V(m, bf[f].v[0])[k], V(m, bf[f].v[1])[k]), V(m, bf[f].v[2])[k]);
            fhi[k] = fmax(fmax(V(m, bf[f].v[0])[k], V(m, bf[f].v[1])[k]), V(m, bf[f].v[2])[k]);
        }
        double e = fmax(fmax(fhi[0] - flo[0], fhi[1] - flo[1]), fhi[2] - flo[2]) * g.scale;
        int L = 0;
        while (L + 1 < LEVELS && ldexp(1.0, -(L + 1)) >= e)
            L++;
        used_levels |= 1u << L;
        uint64_t c0[3], c1[3];
        for (int k = 0; k < 3; k++) {
            c0[k] = cell_of(&g, flo[k], k, L);
            c1[k] = cell_of(&g, fhi[k], k, L);
        }
        for (uint64_t x = c0[0]; x <= c1[0]; x++)
            for (uint64_t y = c0[1]; y <= c1[1]; y++)
                for (uint64_t z = c0[2]; z <= c1[2]; z++)
                    ent[ne++] = (cell_entry){cell_key(L, x, y, z), (uint32_t)f};
    }
    qsort(ent, ne, sizeof *ent, cmp_entry);
    /* every boundary vertex, once, against the faces of its cells at every level */
    unsigned char *tested = calloc(m->nv ? m->nv : 1, 1);
    if (!tested) {
        free(ent);
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory checking boundary faces");
    }
    for (size_t f0 = 0; f0 < nb; f0++)
        for (int i = 0; i < 3; i++) {
            uint32_t v = bf[f0].v[i];
            if (tested[v])
                continue;
            tested[v] = 1;
            const double *p = V(m, v);
            for (int L = 0; L < LEVELS; L++) {
                if (!(used_levels & (1u << L)))
                    continue;
                uint64_t key = cell_key(L, cell_of(&g, p[0], 0, L), cell_of(&g, p[1], 1, L), cell_of(&g, p[2], 2, L));
                size_t lo = 0, hi2 = ne;
                while (lo < hi2) {
                    size_t mid = lo + (hi2 - lo) / 2;
                    if (ent[mid].key < key)
                        lo = mid + 1;
                    else
                        hi2 = mid;
                }
                for (size_t k = lo; k < ne && ent[k].key == key; k++) {
                    const face *f = &bf[ent[k].face];
                    if (f->v[0] == v || f->v[1] == v || f->v[2] == v)
                        continue;
                    const double *a = V(m, f->v[0]), *b = V(m, f->v[1]), *c = V(m, f->v[2]);
                    if (qtm_check_orient3d(a, b, c, p) != 0 || !in_triangle(a, b, c, p))
                        continue;
                    if (rep->num_hanging++ == 0)
                        rep->first_hanging = v;
                    goto next_vertex;
                }
            }
        next_vertex:;
        }
    free(tested);
    free(ent);
    return QTM_OK;
}

/* ---- the check ------------------------------------------------------------------- */

static int cmp_u64(const void *pa, const void *pb)
{
    uint64_t a = *(const uint64_t *)pa, b = *(const uint64_t *)pb;
    return a < b ? -1 : a > b;
}

static size_t distinct(uint64_t *k, size_t n)
{
    qsort(k, n, sizeof *k, cmp_u64);
    size_t d = 0;
    for (size_t i = 0; i < n; i++)
        d += i == 0 || k[i] != k[i - 1];
    return d;
}

/* The Euler characteristics of the mesh and of its boundary (the report's fields):
 * used vertices, distinct edges, rep->num_faces faces and the tetrahedra; boundary
 * vertices, edges and faces. */
static qtm_status euler(qtm_context *ctx, const qtm_mesh *m, const face *bf, size_t nb, qtm_check_report *rep)
{
    static const int E[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    const size_t nt = m->ne;
    size_t cap = 6 * nt > 3 * nb ? 6 * nt : 3 * nb;
    uint64_t *k = malloc((cap ? cap : 1) * sizeof *k);
    if (!k)
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory checking the mesh");
    for (size_t t = 0; t < nt; t++)
        for (int e = 0; e < 6; e++) {
            uint64_t a = m->elems[4 * t + (size_t)E[e][0]], b = m->elems[4 * t + (size_t)E[e][1]];
            k[6 * t + (size_t)e] = a < b ? a << 32 | b : b << 32 | a;
        }
    const size_t ne = distinct(k, 6 * nt);
    for (size_t t = 0; t < 4 * nt; t++)
        k[t] = m->elems[t];
    const size_t nv = distinct(k, 4 * nt);
    rep->euler_char = (long long)nv - (long long)ne + (long long)rep->num_faces - (long long)nt;
    for (size_t f = 0; f < nb; f++)
        for (int e = 0; e < 3; e++) {
            uint64_t a = bf[f].v[e], b = bf[f].v[(e + 1) % 3];
            k[3 * f + (size_t)e] = a < b ? a << 32 | b : b << 32 | a;
        }
    const size_t nbe = distinct(k, 3 * nb);
    for (size_t f = 0; f < nb; f++)
        for (int e = 0; e < 3; e++)
            k[3 * f + (size_t)e] = bf[f].v[e];
    const size_t nbv = distinct(k, 3 * nb);
    free(k);
    rep->euler_char_boundary = (long long)nbv - (long long)nbe + (long long)nb;
    rep->euler_mismatch = nt > 0 && rep->euler_char_boundary != 2 * rep->euler_char;
    return QTM_OK;
}

qtm_status qtm_check_tets(qtm_context *ctx, const qtm_mesh *m, const double *input_xyz, size_t n_input,
                          qtm_check_report *rep)
{
    memset(rep, 0, sizeof *rep);
    rep->size = sizeof *rep;
    rep->first_bad_element = rep->first_inverted = rep->first_zero_area = -1;
    rep->first_hanging = rep->first_duplicate_vertex = rep->first_missing_input = -1;
    rep->first_nonmanifold[0] = rep->first_nonmanifold[1] = rep->first_folded[0] = rep->first_folded[1] = -1;
    rep->first_hanging_edge[0] = rep->first_hanging_edge[1] = -1;
    rep->first_missing_segment = rep->first_covered_hole = -1;
    for (int i = 0; i < 3; i++)
        rep->first_nonmanifold_face[i] = rep->first_folded_face[i] = -1;
    if (!m || m->dim != 3 || m->npe != 4)
        return qtm__fail(ctx, QTM_ERR_USAGE, "check: not a tetrahedral mesh");
    const size_t nv = m->nv, nt = m->ne;
    rep->num_vertices = nv;
    rep->num_elements = nt;
    if (nt > (size_t)UINT32_MAX / 4 || nv > (size_t)UINT32_MAX)
        return qtm__fail(ctx, QTM_ERR_LIMIT, "mesh too large to check (%zu tetrahedra)", nt);
    unsigned char *used = calloc(nv ? nv : 1, 1);
    face *fc = malloc((nt ? 4 * nt : 1) * sizeof *fc);
    vkey *order = NULL;
    qtm_status st = QTM_OK;
    if (!used || !fc) {
        st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory checking the mesh");
        goto done;
    }
    rep->min_dihedral_deg = nt ? 180 : 0;
    size_t nf = 0;
    double ref[3] = {0, 0, 0}; /* a vertex: volumes are summed relative to it */
    if (nv)
        memcpy(ref, V(m, 0), sizeof ref);
    for (size_t t = 0; t < nt; t++) {
        const uint32_t *e = m->elems + 4 * t;
        int bad = 0;
        for (int i = 0; i < 4; i++) {
            bad |= e[i] >= nv;
            for (int j = 0; j < i; j++)
                bad |= e[i] == e[j];
        }
        if (bad) {
            if (rep->num_bad_elements++ == 0)
                rep->first_bad_element = (long long)t;
            continue;
        }
        const double *p[4] = {V(m, e[0]), V(m, e[1]), V(m, e[2]), V(m, e[3])};
        int finite = 1;
        for (int i = 0; i < 4; i++) {
            used[e[i]] = 1;
            for (int k = 0; k < 3; k++)
                finite &= isfinite(p[i][k]) != 0;
        }
        if (!finite)
            continue; /* counted per vertex below */
        int o = qtm_check_orient3d(p[0], p[1], p[2], p[3]);
        if (o == 0) {
            if (rep->num_zero_area++ == 0)
                rep->first_zero_area = (long long)t;
            continue;
        }
        if (o < 0) {
            if (rep->num_inverted++ == 0)
                rep->first_inverted = (long long)t;
            continue;
        }
        tet_q q = tet_quality(p);
        rep->volume_sum += q.vol6 / 6;
        rep->min_dihedral_deg = fmin(rep->min_dihedral_deg, q.min_dih);
        rep->max_dihedral_deg = fmax(rep->max_dihedral_deg, q.max_dih);
        rep->max_aspect3 = fmax(rep->max_aspect3, q.aspect);
        rep->max_radius_edge = fmax(rep->max_radius_edge, q.radius_edge);
        for (int s = 0; s < 4; s++)
            fc[nf++] = make_face(e, (uint32_t)t, s);
    }
    for (size_t v = 0; v < nv; v++) {
        if (!used[v]) {
            rep->num_unused_vertices++;
            continue;
        }
        const double *p = V(m, v);
        if (!isfinite(p[0]) || !isfinite(p[1]) || !isfinite(p[2]))
            rep->num_nonfinite++;
    }
    /* duplicate vertices: sort the used ones by coordinates */
    size_t nu = nv - rep->num_unused_vertices;
    order = malloc((nu ? nu : 1) * sizeof *order);
    if (!order) {
        st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory checking the mesh");
        goto done;
    }
    for (size_t v = 0, k = 0; v < nv; v++)
        if (used[v]) {
            memcpy(order[k].p, V(m, (uint32_t)v), sizeof order[k].p);
            order[k++].v = (uint32_t)v;
        }
    qsort(order, nu, sizeof *order, cmp_vkey);
    for (size_t k = 1; k < nu; k++)
        if (cmp_p3(order[k - 1].p, order[k].p) == 0 && rep->num_duplicate_vertices++ == 0)
            rep->first_duplicate_vertex = order[k].v;
    /* faces */
    qsort(fc, nf, sizeof *fc, cmp_face);
    size_t nb = 0;
    for (size_t i = 0; i < nf;) {
        size_t j = i + 1;
        while (j < nf && memcmp(fc[j].v, fc[i].v, sizeof fc[i].v) == 0)
            j++;
        rep->num_faces++;
        if (j - i >= 3) {
            if (rep->num_nonmanifold_faces++ == 0)
                for (int k = 0; k < 3; k++)
                    rep->first_nonmanifold_face[k] = fc[i].v[k];
        } else if (j - i == 2 && fc[i].parity == fc[i + 1].parity) {
            if (rep->num_folded_faces++ == 0)
                for (int k = 0; k < 3; k++)
                    rep->first_folded_face[k] = fc[i].v[k];
        } else if (j - i == 1) {
            fc[nb++] = fc[i]; /* compacted in place: nb <= i */
            /* outward orientation: the tetrahedron's own order */
            const uint32_t *e = m->elems + 4 * (size_t)fc[i].tet;
            const double *a = V(m, e[FACE[fc[i].side][0]]), *b = V(m, e[FACE[fc[i].side][1]]),
                         *c = V(m, e[FACE[fc[i].side][2]]);
            double u[3], w[3], r[3], cr[3];
            sub3(a, ref, r);
            sub3(b, ref, u);
            sub3(c, ref, w);
            cross3(u, w, cr);
            rep->volume_boundary += dot3(r, cr) / 6;
        }
        i = j;
    }
    rep->num_boundary_faces = nb;
    st = hanging_vertices(ctx, m, fc, nb, rep);
    if (st != QTM_OK)
        goto done;
    st = euler(ctx, m, fc, nb, rep);
    if (st != QTM_OK)
        goto done;
    rep->volume_mismatch = !(fabs(rep->volume_sum - rep->volume_boundary) <= 1e-9 * fabs(rep->volume_sum));
    if (nt == 0)
        rep->volume_mismatch = 0;
    /* input points, bit-exact */
    rep->num_input = n_input;
    for (size_t i = 0; i < n_input; i++) {
        const double *q = input_xyz + 3 * i;
        size_t lo = 0, hi = nu;
        while (lo < hi) { /* first used vertex >= q */
            size_t mid = lo + (hi - lo) / 2;
            if (cmp_p3(order[mid].p, q) < 0)
                lo = mid + 1;
            else
                hi = mid;
        }
        int found = lo < nu && cmp_p3(order[lo].p, q) == 0;
        if (!found && rep->num_missing_input++ == 0)
            rep->first_missing_input = (long long)i;
    }
    rep->valid = rep->num_bad_elements == 0 && rep->num_nonfinite == 0 && rep->num_duplicate_vertices == 0 &&
                 rep->num_inverted == 0 && rep->num_zero_area == 0 && rep->num_nonmanifold_faces == 0 &&
                 rep->num_folded_faces == 0 && rep->num_hanging == 0 && !rep->volume_mismatch && !rep->euler_mismatch &&
                 rep->num_missing_input == 0 && nt > 0;
done:
    free(used);
    free(fc);
    free(order);
    return st;
}

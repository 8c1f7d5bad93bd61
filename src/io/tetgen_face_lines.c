/* TetGen's .face for a tetrahedral mesh: its boundary faces (faces of exactly one
 * tetrahedron), outward (counterclockwise seen from outside), marker 1. A mesh that
 * fills its bounding box (Theorem 9's root box) has its boundary on the box's sides,
 * so only the faces lying in one of them are sorted: 4 faces per tetrahedron sorted
 * took 30 s and 1 GB for 1e7 tetrahedra. */
#include "triangle_lines.h"
#include "../geom/tet_quality.h"
#include <stdlib.h>
#include <string.h>

typedef struct face {
    uint32_t key[3]; /* sorted corners */
    uint32_t v[3];   /* outward order */
} face;

static int cmp_face(const void *pa, const void *pb)
{
    const face *a = pa, *b = pb;
    for (int k = 0; k < 3; k++)
        if (a->key[k] != b->key[k])
            return a->key[k] < b->key[k] ? -1 : 1;
    return 0;
}

qtm_status qtm_io_put_face_lines(qtm_context *ctx, qtm_outbuf *ob, const qtm_mesh *m)
{
    /* the face opposite corner i of a positive tetrahedron (a, b, c, d), outward */
    static const int opp[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
    if (m->ne > SIZE_MAX / (4 * sizeof(face)))
        return qtm__fail(ctx, QTM_ERR_LIMIT, "too many tetrahedra for the .face list");
    double lo[3], hi[3];
    const int fills_box = qtm_tets_fill_bbox(m->coords, m->nv, m->elems, m->ne, lo, hi, NULL, NULL);
    size_t cap = 0;
    face *f = NULL;
    size_t nf = 0;
    for (size_t t = 0; t < m->ne; t++)
        for (int i = 0; i < 4; i++) {
            const uint32_t *e = m->elems + 4 * t;
            if (fills_box) {
                /* keep the face only if its corners share a side of the box */
                int on = 0;
                for (int a = 0; a < 3 && !on; a++)
                    for (int side = 0; side < 2 && !on; side++) {
                        const double c = side ? hi[a] : lo[a];
                        on = 1;
                        for (int k = 0; k < 3; k++)
                            on &= m->coords[3 * (size_t)e[opp[i][k]] + (size_t)a] == c;
                    }
                if (!on)
                    continue;
            }
            if (nf == cap) {
                size_t nc = cap ? 2 * cap : (fills_box ? 1024 : 4 * m->ne);
                face *g = realloc(f, nc * sizeof *f);
                if (!g) {
                    free(f);
                    return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory listing the boundary faces");
                }
                f = g, cap = nc;
            }
            face *g = &f[nf++];
            for (int k = 0; k < 3; k++)
                g->v[k] = g->key[k] = e[opp[i][k]];
            for (int a = 0; a < 2; a++) /* sort the three keys */
                for (int b = 0; b < 2 - a; b++)
                    if (g->key[b] > g->key[b + 1]) {
                        uint32_t x = g->key[b];
                        g->key[b] = g->key[b + 1];
                        g->key[b + 1] = x;
                    }
        }
    if (nf)
        qsort(f, nf, sizeof *f, cmp_face);
    size_t nb = 0;
    for (size_t i = 0; i < nf;) {
        size_t j = i + 1;
        while (j < nf && cmp_face(&f[i], &f[j]) == 0)
            j++;
        if (j == i + 1)
            f[nb++] = f[i];
        i = j;
    }
    char *p = qtm_io_out_reserve(ob, 64);
    p = qtm_io_fmt_u64(p, nb);
    memcpy(p, " 1\n", 3);
    qtm_io_out_advance(ob, p + 3);
    for (size_t i = 0; i < nb; i++) {
        p = qtm_io_out_reserve(ob, 96);
        p = qtm_io_fmt_u64(p, i + 1);
        for (int k = 0; k < 3; k++) {
            *p++ = ' ';
            p = qtm_io_fmt_u64(p, (uint64_t)f[i].v[k] + 1);
        }
        memcpy(p, " 1\n", 3);
        qtm_io_out_advance(ob, p + 3);
    }
    free(f);
    return QTM_OK;
}

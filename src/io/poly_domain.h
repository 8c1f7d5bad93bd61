/* The PSLG of a mesh that carries none (one read from a file: no segment edges, holes
 * or regions recorded), so that a .poly written from it meshes the same domain with
 * the same region attributes. Private to src/io. */
#ifndef QTM_IO_POLY_DOMAIN_H
#define QTM_IO_POLY_DOMAIN_H

#include "../core.h"

typedef struct qtm_io_pslg {
    size_t nseg;
    uint32_t *seg;      /* 2*nseg: the boundary edges (marker 1), then the edges between
                           triangles of different region attributes (marker 0) */
    int32_t *mark;      /* nseg */
    size_t nhole;
    double *holes;      /* 2*nhole: a point beside each clockwise boundary loop */
    size_t nreg;
    double *regs;       /* 4*nreg: a point in each connected set of triangles with one
                           attribute: x, y, attribute, 0 (no area limit) */
} qtm_io_pslg;

/* Fills *out for triangle mesh m. Returns 0, or -1 out of memory (out then empty). */
int qtm_io_derive_pslg(const qtm_mesh *m, qtm_io_pslg *out);
void qtm_io_pslg_free(qtm_io_pslg *p);

#endif

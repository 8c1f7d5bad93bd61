/* Quality measures of one tetrahedron, for the 3D constructions' own checks (the
 * independent checker, src/check/tet_check.c, has its own). */
#ifndef QTM_TET_QUALITY_H
#define QTM_TET_QUALITY_H

#include <stddef.h>
#include <stdint.h>

typedef struct qtm_tet_quality {
    double vol6;      /* det[b-a; c-a; d-a]: 6 times the signed volume (floating point) */
    double aspect;    /* longest edge / smallest height (+inf when vol6 <= 0) */
    double min_dih;   /* smallest and largest dihedral angle, degrees */
    double max_dih;
} qtm_tet_quality;

void qtm_tet_quality_of(const double a[3], const double b[3], const double c[3], const double d[3],
                        qtm_tet_quality *q);

/* Whether nt tetrahedra (4 indices each into coords, nv points) fill the bounding box
 * of the points: the sum of their |volumes| equals the box's (1e-9 relative). lo, hi
 * get the box, *vol and *box (may be NULL) the two volumes. */
int qtm_tets_fill_bbox(const double *coords, size_t nv, const uint32_t *tets, size_t nt, double lo[3], double hi[3],
                       double *vol, double *box);

#endif

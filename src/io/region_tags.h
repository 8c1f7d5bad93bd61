/* Integer tags for region attributes, for formats that need an integer per element
 * (Gmsh physical tags, MEDIT references). The attributes themselves are doubles
 * (written exactly where a format has a real-valued field); the tags are derived from
 * them: the value itself when every distinct value is an integer in the allowed range,
 * else the 1-based rank of the value among the sorted distinct values.
 * Private to src/io. */
#ifndef QTM_IO_REGION_TAGS_H
#define QTM_IO_REGION_TAGS_H

#include "../core.h"

typedef struct qtm_io_regions {
    size_t n;           /* distinct attribute values */
    double *vals;       /* n, ascending (NaNs last) */
    uint32_t *idx;      /* ne: index in vals of each element's attribute */
    int as_is;          /* 1: the tag of value k is vals[k] itself; 0: k + 1 */
} qtm_io_regions;

/* Builds the table for m->elem_attr (n = 0 and NULL arrays when m has none).
 * positive: the values may be used as tags only when all are >= 1 (Gmsh), else any
 * int32 value (MEDIT). Returns 0, or -1 out of memory (r then needs no freeing). */
int qtm_io_regions_build(const qtm_mesh *m, int positive, qtm_io_regions *r);
/* The integer tag of distinct value k. */
int64_t qtm_io_region_tag(const qtm_io_regions *r, size_t k);
void qtm_io_regions_free(qtm_io_regions *r);

#endif

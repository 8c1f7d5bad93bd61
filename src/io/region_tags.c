/* Region attribute -> integer tag mapping (see region_tags.h). */
#include "region_tags.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Total order on doubles with every NaN equal and last, so qsort is well defined. */
static int cmp_attr(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    int nx = isnan(x), ny = isnan(y);
    if (nx || ny)
        return nx - ny;
    return (x > y) - (x < y);
}

int qtm_io_regions_build(const qtm_mesh *m, int positive, qtm_io_regions *r)
{
    memset(r, 0, sizeof *r);
    if (!m->elem_attr || m->ne == 0)
        return 0;
    r->vals = malloc(m->ne * sizeof *r->vals);
    r->idx = malloc(m->ne * sizeof *r->idx);
    if (!r->vals || !r->idx) {
        qtm_io_regions_free(r);
        return -1;
    }
    memcpy(r->vals, m->elem_attr, m->ne * sizeof *r->vals);
    qsort(r->vals, m->ne, sizeof *r->vals, cmp_attr);
    size_t n = 0;
    for (size_t i = 0; i < m->ne; i++)
        if (n == 0 || cmp_attr(&r->vals[i], &r->vals[n - 1]) != 0)
            r->vals[n++] = r->vals[i];
    r->n = n;
    for (size_t t = 0; t < m->ne; t++) {
        const double *v = bsearch(&m->elem_attr[t], r->vals, n, sizeof *r->vals, cmp_attr);
        r->idx[t] = (uint32_t)(v - r->vals);
    }
    r->as_is = 1;
    double lo = positive ? 1.0 : (double)INT32_MIN;
    for (size_t k = 0; k < n && r->as_is; k++)
        r->as_is = r->vals[k] >= lo && r->vals[k] <= (double)INT32_MAX && r->vals[k] == floor(r->vals[k]);
    return 0;
}

int64_t qtm_io_region_tag(const qtm_io_regions *r, size_t k)
{
    return r->as_is ? (int64_t)r->vals[k] : (int64_t)k + 1;
}

void qtm_io_regions_free(qtm_io_regions *r)
{
    free(r->vals);
    free(r->idx);
    r->vals = NULL;
    r->idx = NULL;
    r->n = 0;
}

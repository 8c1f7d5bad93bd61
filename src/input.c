/* The qtm_input object: a growable copy of the user's points. */
#include "core.h"
#include "pslg/input_pslg.h"
#include <stdlib.h>
#include <string.h>

qtm_status qtm_input_new(qtm_context *ctx, int dim, qtm_input **out)
{
    if (!out)
        return qtm__fail(ctx, QTM_ERR_USAGE, "input_new: out is NULL");
    *out = NULL;
    if (dim != 2 && dim != 3)
        return qtm__fail(ctx, QTM_ERR_USAGE, "dimension %d is not supported (only 2, or 3 for point sets)", dim);
    qtm_input *in = calloc(1, sizeof *in);
    if (!in)
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory creating the input");
    in->dim = dim;
    *out = in;
    return QTM_OK;
}

void qtm_input_free(qtm_input *in)
{
    if (!in)
        return;
    qtm__input_free_pslg(in);
    free(in->pts);
    free(in);
}

qtm_status qtm_input_add_points(qtm_context *ctx, qtm_input *in, size_t n, const double *coords)
{
    if (!in)
        return qtm__fail(ctx, QTM_ERR_USAGE, "add_points: input is NULL");
    if (n == 0)
        return QTM_OK;
    if (!coords)
        return qtm__fail(ctx, QTM_ERR_USAGE, "add_points: coords is NULL for %zu points", n);
    if (n > (SIZE_MAX / sizeof(double)) / (size_t)in->dim - in->n)
        return qtm__fail(ctx, QTM_ERR_LIMIT, "too many points (%zu)", n);
    size_t need = in->n + n;
    if (need > in->cap) {
        size_t cap = in->cap ? in->cap : 64;
        while (cap < need)
            cap = cap * 2;
        double *p = realloc(in->pts, cap * (size_t)in->dim * sizeof *p);
        if (!p)
            return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory storing %zu points", need);
        in->pts = p;
        in->cap = cap;
    }
    memcpy(in->pts + in->n * (size_t)in->dim, coords, n * (size_t)in->dim * sizeof *coords);
    in->n = need;
    return QTM_OK;
}

/* Getters accept NULL (0 / NULL), like every _free. */
size_t qtm_input_num_points(const qtm_input *in) { return in ? in->n : 0; }
int qtm_input_dim(const qtm_input *in) { return in ? in->dim : 0; }
const double *qtm_input_points(const qtm_input *in) { return in ? in->pts : NULL; }

qtm_status qtm_input_set_point_attributes(qtm_context *ctx, qtm_input *in, size_t k, const double *attr)
{
    if (!in || (k > 0 && in->n > 0 && !attr))
        return qtm__fail(ctx, QTM_ERR_USAGE, "qtm_input_set_point_attributes: %s is NULL", !in ? "the input" : "attr");
    if (k > 1000)
        return qtm__fail(ctx, QTM_ERR_USAGE, "qtm_input_set_point_attributes: %zu attributes per point (at most 1000)",
                         k);
    double *a = NULL;
    if (k > 0 && in->n > 0) {
        if (in->n > SIZE_MAX / sizeof(double) / k)
            return qtm__fail(ctx, QTM_ERR_LIMIT, "too many point attributes");
        a = malloc(in->n * k * sizeof *a);
        if (!a)
            return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory storing point attributes");
        memcpy(a, attr, in->n * k * sizeof *a);
    }
    free(in->pt_attr);
    in->pt_attr = a;
    in->nattr = a ? k : 0;
    in->npt_attr = a ? in->n : 0;
    return QTM_OK;
}

qtm_status qtm_input_set_point_markers(qtm_context *ctx, qtm_input *in, const int32_t *markers)
{
    if (!in || (!markers && in->n > 0))
        return qtm__fail(ctx, QTM_ERR_USAGE, "qtm_input_set_point_markers: %s is NULL", !in ? "the input" : "markers");
    return qtm_pslg_input_set_point_markers(ctx, in, in->n, markers);
}

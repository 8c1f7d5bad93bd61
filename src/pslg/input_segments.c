/* The PSLG part of qtm_input: segments, holes, regions, with their source lines. */
#include "input_pslg.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void qtm__input_free_pslg(qtm_input *in)
{
    if (!in)
        return;
    free(in->seg);
    free(in->seg_marker);
    free(in->seg_line);
    free(in->seg_orig);
    free(in->holes);
    free(in->hole_line);
    free(in->regions);
    free(in->region_line);
    free(in->pt_marker);
    free(in->pt_attr);
    free(in->source);
    in->seg = NULL;
    in->seg_marker = NULL;
    in->seg_line = NULL;
    in->seg_orig = NULL;
    in->holes = NULL;
    in->hole_line = NULL;
    in->regions = NULL;
    in->region_line = NULL;
    in->pt_marker = NULL;
    in->pt_attr = NULL;
    in->npt_attr = in->nattr = 0;
    in->source = NULL;
    in->nseg = in->seg_cap = in->nhole = in->hole_cap = 0;
    in->nregion = in->region_cap = in->npt_info = 0;
}

/* Grows *arr (elements of size esz, per items per item) to hold cap items. */
static int grow(void **arr, size_t cap, size_t per, size_t esz)
{
    if (cap > SIZE_MAX / per / esz)
        return -1;
    void *p = realloc(*arr, cap * per * esz);
    if (!p)
        return -1;
    *arr = p;
    return 0;
}

/* New capacity for need items, or 0 when it would overflow. */
static size_t new_cap(size_t cap, size_t need)
{
    if (need <= cap)
        return cap;
    size_t c = cap ? cap : 16;
    while (c < need) {
        if (c > SIZE_MAX / 2)
            return need;
        c *= 2;
    }
    return c;
}

qtm_status qtm_pslg_input_add_segments(qtm_context *ctx, qtm_input *in, size_t n,
                                       const uint32_t *endpoints, const int32_t *markers,
                                       const uint32_t *lines)
{
    if (n == 0)
        return QTM_OK;
    if (!endpoints)
        return qtm__fail(ctx, QTM_ERR_USAGE, "add_segments: endpoints is NULL");
    if (n > UINT32_MAX - in->nseg)
        return qtm__fail(ctx, QTM_ERR_LIMIT, "too many segments (%zu)", n);
    size_t need = in->nseg + n;
    if (need > in->seg_cap) {
        size_t cap = new_cap(in->seg_cap, need);
        /* grow all three arrays; a failure leaves the old contents valid */
        if (grow((void **)&in->seg, cap, 2, sizeof(uint32_t)) ||
            grow((void **)&in->seg_marker, cap, 1, sizeof(int32_t)) ||
            grow((void **)&in->seg_line, cap, 1, sizeof(uint32_t)) ||
            (in->seg_orig && grow((void **)&in->seg_orig, cap, 1, sizeof(uint32_t))))
            return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory storing %zu segments", need);
        in->seg_cap = cap;
    }
    memcpy(in->seg + 2 * in->nseg, endpoints, 2 * n * sizeof *endpoints);
    for (size_t i = 0; i < n; i++) {
        in->seg_marker[in->nseg + i] = markers ? markers[i] : 0;
        in->seg_line[in->nseg + i] = lines ? lines[i] : 0;
        if (in->seg_orig) /* an input made by qtm_input_split_crossings: new ones are their own */
            in->seg_orig[in->nseg + i] = (uint32_t)(in->nseg + i);
    }
    in->nseg = need;
    return QTM_OK;
}

qtm_status qtm_pslg_input_add_holes(qtm_context *ctx, qtm_input *in, size_t n,
                                    const double *xy, const uint32_t *lines)
{
    if (n == 0)
        return QTM_OK;
    if (!xy)
        return qtm__fail(ctx, QTM_ERR_USAGE, "add_holes: xy is NULL");
    if (n > UINT32_MAX - in->nhole)
        return qtm__fail(ctx, QTM_ERR_LIMIT, "too many holes (%zu)", n);
    size_t need = in->nhole + n;
    if (need > in->hole_cap) {
        size_t cap = new_cap(in->hole_cap, need);
        if (grow((void **)&in->holes, cap, 2, sizeof(double)) ||
            grow((void **)&in->hole_line, cap, 1, sizeof(uint32_t)))
            return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory storing %zu holes", need);
        in->hole_cap = cap;
    }
    memcpy(in->holes + 2 * in->nhole, xy, 2 * n * sizeof *xy);
    for (size_t i = 0; i < n; i++)
        in->hole_line[in->nhole + i] = lines ? lines[i] : 0;
    in->nhole = need;
    return QTM_OK;
}

qtm_status qtm_pslg_input_add_regions(qtm_context *ctx, qtm_input *in, size_t n,
                                      const double *xy, const double *attr,
                                      const double *max_area, const uint32_t *lines)
{
    if (n == 0)
        return QTM_OK;
    if (!xy)
        return qtm__fail(ctx, QTM_ERR_USAGE, "add_regions: xy is NULL");
    if (n > UINT32_MAX - in->nregion)
        return qtm__fail(ctx, QTM_ERR_LIMIT, "too many regions (%zu)", n);
    size_t need = in->nregion + n;
    if (need > in->region_cap) {
        size_t cap = new_cap(in->region_cap, need);
        if (grow((void **)&in->regions, cap, 4, sizeof(double)) ||
            grow((void **)&in->region_line, cap, 1, sizeof(uint32_t)))
            return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory storing %zu regions", need);
        in->region_cap = cap;
    }
    for (size_t i = 0; i < n; i++) {
        double *r = in->regions + 4 * (in->nregion + i);
        r[0] = xy[2 * i];
        r[1] = xy[2 * i + 1];
        r[2] = attr ? attr[i] : 0.0;
        r[3] = max_area ? max_area[i] : 0.0;
        in->region_line[in->nregion + i] = lines ? lines[i] : 0;
    }
    in->nregion = need;
    return QTM_OK;
}

qtm_status qtm_pslg_input_set_point_markers(qtm_context *ctx, qtm_input *in, size_t n,
                                            const int32_t *markers)
{
    int32_t *m = NULL;
    if (n > 0) {
        m = malloc(n * sizeof *m);
        if (!m)
            return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory storing point markers");
        for (size_t i = 0; i < n; i++)
            m[i] = markers ? markers[i] : 0;
    }
    free(in->pt_marker);
    in->pt_marker = m;
    in->npt_info = n;
    return QTM_OK;
}

qtm_status qtm_pslg_input_set_source(qtm_context *ctx, qtm_input *in, const char *path)
{
    char *s = NULL;
    if (path) {
        size_t len = strlen(path);
        s = malloc(len + 1);
        if (!s)
            return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
        memcpy(s, path, len + 1);
    }
    free(in->source);
    in->source = s;
    return QTM_OK;
}

const char *qtm_pslg_input_where(const qtm_input *in, uint32_t line, char *buf, size_t len)
{
    if (len == 0)
        return buf;
    buf[0] = '\0';
    if (line > 0 && in->source)
        snprintf(buf, len, "%s:%u: ", in->source, (unsigned)line);
    else if (line > 0)
        snprintf(buf, len, "line %u: ", (unsigned)line);
    return buf;
}

/* ---- public API ---------------------------------------------------------------- */

qtm_status qtm_input_add_segments(qtm_context *ctx, qtm_input *in, size_t nseg,
                                  const uint32_t *endpoints, const int32_t *markers)
{
    if (!in)
        return qtm__fail(ctx, QTM_ERR_USAGE, "add_segments: input is NULL");
    return qtm_pslg_input_add_segments(ctx, in, nseg, endpoints, markers, NULL);
}

qtm_status qtm_input_add_holes(qtm_context *ctx, qtm_input *in, size_t n, const double *xy)
{
    if (!in || (n && !xy))
        return qtm__fail(ctx, QTM_ERR_USAGE, "add_holes: %s is NULL", in ? "xy" : "input");
    return qtm_pslg_input_add_holes(ctx, in, n, xy, NULL);
}

qtm_status qtm_input_add_regions(qtm_context *ctx, qtm_input *in, size_t n,
                                 const double *xy, const double *attr,
                                 const double *max_area)
{
    if (!in || (n && !xy))
        return qtm__fail(ctx, QTM_ERR_USAGE, "add_regions: %s is NULL", in ? "xy" : "input");
    return qtm_pslg_input_add_regions(ctx, in, n, xy, attr, max_area, NULL);
}

size_t qtm_input_num_segments(const qtm_input *in) { return !in ? 0 : in->nseg; }
const uint32_t *qtm_input_segments(const qtm_input *in) { return !in ? NULL : in->seg; }
const int32_t *qtm_input_segment_markers(const qtm_input *in) { return !in ? NULL : in->seg_marker; }
size_t qtm_input_num_holes(const qtm_input *in) { return !in ? 0 : in->nhole; }
const double *qtm_input_holes(const qtm_input *in) { return !in ? NULL : in->holes; }
size_t qtm_input_num_regions(const qtm_input *in) { return !in ? 0 : in->nregion; }
const double *qtm_input_regions(const qtm_input *in) { return !in ? NULL : in->regions; }

/* SVG picture of a 2D triangle mesh. Triangles are grouped into 12 colour classes by
 * their smallest angle (5-degree steps from 0 to 60) and each class is one <path>, so
 * the file stays compact (about 30 bytes per triangle) and loads with 1e5+ triangles.
 * Coordinates are integers in units of 1/100 px (viewBox), y flipped upward. The picture
 * frames the whole mesh, or (QTM_SVG_VIEW_INPUT) the input points: the root box of a
 * quadtree mesh can be much larger than they are. */
#include "../geom/tri_quality.h"
#include "mesh_writer.h"
#include "outbuf.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SVG_PX 1000.0
#define SVG_UNIT 100.0 /* viewBox units per px */
#define NCLASS 12
#define SVG_MAX_UNITS 1e15 /* clamp for points far outside the frame (fits long long) */

/* px = (x * 2^-e - x0) * s, py = (y1 - y * 2^-e) * s. Scaling every coordinate by
 * 2^-e first (exact for all but the tiniest) puts the framed points in [-1, 1], so
 * extents neither overflow (+-1e308) nor vanish (5e-324). */
typedef struct frame {
    int e;
    double x0, y1, s;
} frame;

static double scaled(const frame *f, double v) { return ldexp(v, -f->e); }

static long long to_units(double v)
{
    if (!(v == v))
        return 0;
    v = v > SVG_MAX_UNITS ? SVG_MAX_UNITS : v < -SVG_MAX_UNITS ? -SVG_MAX_UNITS : v;
    return llround(v);
}

static char *put_xy(char *p, const frame *f, const double *c)
{
    long long x = to_units((scaled(f, c[0]) - f->x0) * f->s * SVG_UNIT);
    long long y = to_units((f->y1 - scaled(f, c[1])) * f->s * SVG_UNIT);
    p = qtm_io_fmt_i64(p, x);
    *p++ = ' ';
    return qtm_io_fmt_i64(p, y);
}

/* Bounds of the finite points among coords[0..n) in the frame's scaled coordinates;
 * 0 when there are none. */
static int bounds(const frame *f, const double *coords, size_t n, double lo[2], double hi[2])
{
    int any = 0;
    for (size_t i = 0; i < n; i++) {
        const double *c = coords + 2 * i;
        if (!isfinite(c[0]) || !isfinite(c[1]))
            continue;
        for (int d = 0; d < 2; d++) {
            double v = scaled(f, c[d]);
            if (!any || v < lo[d]) lo[d] = v;
            if (!any || v > hi[d]) hi[d] = v;
        }
        any = 1;
    }
    return any;
}

/* The frame around coords[0..n) (margin: a fraction of the extent, pad: px). Returns
 * 0 when the points have no extent (none, or all at one point). */
static int make_frame(const double *coords, size_t n, double margin, double pad, frame *f,
                      double lo[2], double hi[2], long long *W, long long *H)
{
    double mx = 0;
    for (size_t i = 0; i < 2 * n; i++)
        if (isfinite(coords[i]) && fabs(coords[i]) > mx)
            mx = fabs(coords[i]);
    f->e = 0;
    if (mx > 0)
        frexp(mx, &f->e);
    lo[0] = lo[1] = 0;
    hi[0] = hi[1] = 1;
    if (!bounds(f, coords, n, lo, hi))
        return 0;
    double w = hi[0] - lo[0], h = hi[1] - lo[1], ext = w > h ? w : h;
    int extent = ext > 0;
    /* nearly coincident points: at most 2^60 px per unit, so nothing overflows */
    ext = ext > 0x1p-60 ? ext : 0x1p-60;
    for (int d = 0; d < 2; d++) {
        lo[d] -= margin * ext;
        hi[d] += margin * ext;
    }
    w = hi[0] - lo[0];
    h = hi[1] - lo[1];
    ext *= 1 + 2 * margin;
    f->s = SVG_PX / ext;
    f->x0 = lo[0] - pad / f->s;
    f->y1 = hi[1] + pad / f->s;
    *W = llround(w * f->s + 2 * pad);
    *H = llround(h * f->s + 2 * pad);
    *W = *W > 0 ? *W : 1;
    *H = *H > 0 ? *H : 1;
    return extent;
}

/* Colour of class i: hue from red (0 deg smallest angle) to blue (60 deg). */
static void class_colour(int i, char out[8])
{
    double h = ((double)i + 0.5) / NCLASS * 240.0 / 60.0; /* hue sextant, 0..4 */
    double x = 1.0 - fabs(fmod(h, 2.0) - 1.0);
    double r = 0, g = 0, b = 0;
    if (h < 1) { r = 1; g = x; }
    else if (h < 2) { r = x; g = 1; }
    else if (h < 3) { g = 1; b = x; }
    else { g = x; b = 1; }
    /* pastel: mix with white so edges stay visible */
    snprintf(out, 8, "#%02x%02x%02x", (int)(255 * (0.35 + 0.65 * r)),
             (int)(255 * (0.35 + 0.65 * g)), (int)(255 * (0.35 + 0.65 * b)));
}

qtm_status qtm_io_write_svg(qtm_context *ctx, const qtm_mesh *m, const char *path)
{
    return qtm_io_write_svg_view(ctx, m, path, QTM_SVG_VIEW_MESH);
}

qtm_status qtm_io_write_svg_view(qtm_context *ctx, const qtm_mesh *m, const char *path, int view)
{
    if (m->dim != 2 || m->npe != 3)
        return qtm__fail(ctx, QTM_ERR_USAGE, "%s: SVG pictures need a 2D triangle mesh", path);
    /* The input view frames the input points (the first n_input vertices) with a 5%
     * margin and leaves out the triangles entirely outside; when there are fewer than
     * two input points or they coincide, the whole mesh is shown. */
    frame f;
    double lo[2], hi[2];
    long long W, H;
    int crop = view == QTM_SVG_VIEW_INPUT && m->n_input >= 2 && m->n_input <= m->nv &&
               make_frame(m->coords, m->n_input, 0.05, 0.0, &f, lo, hi, &W, &H);
    if (!crop)
        make_frame(m->coords, m->nv, 0.0, 10.0, &f, lo, hi, &W, &H);

    unsigned char *cls = malloc(m->ne ? m->ne : 1);
    if (!cls)
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory writing %s", path);
    size_t count[NCLASS] = {0};
    for (size_t t = 0; t < m->ne; t++) {
        const uint32_t *e = m->elems + 3 * t;
        cls[t] = 255;
        if (e[0] >= m->nv || e[1] >= m->nv || e[2] >= m->nv)
            continue;
        int out = 0; /* bit per side of the frame all three corners are beyond */
        for (int d = 0; crop && d < 2; d++) {
            int below = 1, above = 1;
            for (int k = 0; k < 3; k++) {
                double v = scaled(&f, m->coords[2 * (size_t)e[k] + d]);
                below = below && v < lo[d];
                above = above && v > hi[d];
            }
            out |= below | above;
        }
        if (out)
            continue; /* outside the frame */
        double deg[3];
        qtm_tri_angles(m->coords + 2 * (size_t)e[0], m->coords + 2 * (size_t)e[1],
                       m->coords + 2 * (size_t)e[2], deg);
        double mn = deg[0] < deg[1] ? deg[0] : deg[1];
        mn = mn < deg[2] ? mn : deg[2];
        int c = isfinite(mn) ? (int)(mn / (60.0 / NCLASS)) : 0;
        c = c < 0 ? 0 : c >= NCLASS ? NCLASS - 1 : c;
        cls[t] = (unsigned char)c;
        count[c]++;
    }

    qtm_outbuf ob;
    qtm_status st = qtm_io_out_open(ctx, path, &ob);
    if (st) {
        free(cls);
        return st;
    }
    qtm_io_out_expect(&ob, (unsigned long long)m->ne * 36);
    char buf[512];
    snprintf(buf, sizeof buf,
             "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
             "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%lld\" height=\"%lld\" "
             "viewBox=\"0 0 %lld %lld\">\n"
             "<title>qtmesh: %zu vertices, %zu triangles; fill = smallest angle "
             "(red 0, blue 60 degrees)</title>\n"
             "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n"
             "<g stroke=\"#303030\" stroke-width=\"%d\" stroke-linejoin=\"round\">\n",
             W, H, W * (long long)SVG_UNIT, H * (long long)SVG_UNIT, m->nv, m->ne,
             (int)(0.3 * SVG_UNIT));
    qtm_io_out_str(&ob, buf);
    for (int c = 0; c < NCLASS; c++) {
        if (!count[c])
            continue;
        char col[8];
        class_colour(c, col);
        snprintf(buf, sizeof buf, "<path fill=\"%s\" d=\"", col);
        qtm_io_out_str(&ob, buf);
        for (size_t t = 0; t < m->ne; t++) {
            if (cls[t] != c)
                continue;
            const uint32_t *e = m->elems + 3 * t;
            char *p = qtm_io_out_reserve(&ob, 160);
            *p++ = 'M';
            p = put_xy(p, &f, m->coords + 2 * (size_t)e[0]);
            *p++ = 'L';
            p = put_xy(p, &f, m->coords + 2 * (size_t)e[1]);
            *p++ = 'L';
            p = put_xy(p, &f, m->coords + 2 * (size_t)e[2]);
            *p++ = 'Z';
            qtm_io_out_advance(&ob, p);
        }
        qtm_io_out_str(&ob, "\"/>\n");
    }
    qtm_io_out_str(&ob, "</g>\n");
    size_t nin = m->n_input < m->nv ? m->n_input : m->nv;
    if (nin) {
        snprintf(buf, sizeof buf, "<path fill=\"none\" stroke=\"#000000\" stroke-width=\"%d\" "
                 "stroke-linecap=\"round\" d=\"", (int)(4.0 * SVG_UNIT));
        qtm_io_out_str(&ob, buf);
        for (size_t i = 0; i < nin; i++) {
            const double *c = m->coords + 2 * i;
            if (!isfinite(c[0]) || !isfinite(c[1]))
                continue;
            char *p = qtm_io_out_reserve(&ob, 64);
            *p++ = 'M';
            p = put_xy(p, &f, c);
            memcpy(p, "h0", 2);
            qtm_io_out_advance(&ob, p + 2);
        }
        qtm_io_out_str(&ob, "\"/>\n");
    }
    qtm_io_out_str(&ob, "</svg>\n");
    free(cls);
    return qtm_io_out_commit(ctx, &ob);
}

/* qtmesh check --svg: the quality of a mesh as a self-contained SVG picture of two bar
 * charts, the angle histogram of the check report and the triangles' aspect ratios,
 * every bar labelled with its count. */
#include "cli.h"
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define NASPECT 10
/* Upper ends of the aspect bins (bins are (lo, hi]); the marks are the bounds the
 * guarantees give: 5/3 acute, 2 nonobtuse, 4 root box, 5 polygon domains. */
static const double aspect_edge[NASPECT - 1] = {1.25, 1.5, 5.0 / 3.0, 2, 2.5, 3, 4, 5, 10};
static const char *const aspect_label[NASPECT] = {"1.15-1.25", "1.25-1.5", "1.5-1.67", "1.67-2",
                                                  "2-2.5", "2.5-3", "3-4", "4-5", "5-10", "&gt;10"};

/* Aspect ratio as the checker measures it: longest side^2 / (2 area); inf when flat. */
static double aspect(const double *a, const double *b, const double *c)
{
    double l[3] = {(b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]),
                   (c[0] - b[0]) * (c[0] - b[0]) + (c[1] - b[1]) * (c[1] - b[1]),
                   (a[0] - c[0]) * (a[0] - c[0]) + (a[1] - c[1]) * (a[1] - c[1])};
    double longest = fmax(l[0], fmax(l[1], l[2]));
    double area2 = fabs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    return area2 > 0 ? longest / area2 : INFINITY;
}

static void aspect_hist(const qtm_mesh *m, size_t hist[NASPECT])
{
    memset(hist, 0, NASPECT * sizeof hist[0]);
    size_t nv = qtm_mesh_num_vertices(m), ne = qtm_mesh_num_elements(m);
    const double *xy = qtm_mesh_vertices(m);
    const uint32_t *e = qtm_mesh_elements(m);
    for (size_t t = 0; t < ne; t++, e += 3) {
        if (e[0] >= nv || e[1] >= nv || e[2] >= nv)
            continue; /* counted by the checker as a bad element */
        double r = aspect(xy + 2 * (size_t)e[0], xy + 2 * (size_t)e[1], xy + 2 * (size_t)e[2]);
        int b = 0;
        /* the same 1e-12 slack as the checker's bounds, so that a right isosceles
         * triangle counts as aspect 2 */
        while (b < NASPECT - 1 && !(r <= aspect_edge[b] * (1 + 1e-12)))
            b++;
        hist[b]++;
    }
}

/* One bar chart at height y0 (px): title, bars scaled to the largest count, the count
 * above each bar and the bin's name below it. */
static void chart(FILE *f, const char *id, double y0, const char *title, const size_t *count,
                  const char *const *label, int n, const char *colour, int from_warn,
                  const char *warn_colour)
{
    const double left = 40, width = 880, bar_h = 180;
    double slot = width / n;
    size_t mx = 1;
    for (int i = 0; i < n; i++)
        mx = count[i] > mx ? count[i] : mx;
    fprintf(f, "<g id=\"%s\">\n<text x=\"%g\" y=\"%g\" font-size=\"16\" font-weight=\"bold\">%s</text>\n",
            id, left, y0 + 20, title);
    double base = y0 + 50 + bar_h;
    fprintf(f, "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"#000000\"/>\n", left, base,
            left + width, base);
    for (int i = 0; i < n; i++) {
        double h = bar_h * (double)count[i] / (double)mx, x = left + slot * i;
        fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\">"
                   "<title>%s: %zu</title></rect>\n",
                x + 0.1 * slot, base - h, 0.8 * slot, h, i >= from_warn ? warn_colour : colour,
                label[i], count[i]);
        fprintf(f, "<text class=\"count\" x=\"%.1f\" y=\"%.1f\" font-size=\"11\" "
                   "text-anchor=\"middle\">%zu</text>\n", x + 0.5 * slot, base - h - 4, count[i]);
        fprintf(f, "<text class=\"bin\" x=\"%.1f\" y=\"%.1f\" font-size=\"11\" "
                   "text-anchor=\"middle\">%s</text>\n", x + 0.5 * slot, base + 16, label[i]);
    }
    fputs("</g>\n", f);
}

/* s as XML character data (file names may hold <, > or &). */
static void xml_text(FILE *f, const char *s)
{
    for (; *s; s++) {
        if (*s == '<')
            fputs("&lt;", f);
        else if (*s == '>')
            fputs("&gt;", f);
        else if (*s == '&')
            fputs("&amp;", f);
        else
            fputc(*s, f);
    }
}

static void picture(FILE *f, const qtm_mesh *m, const qtm_check_report *r, const char *name)
{
    static const char *const angle_label[18] = {
        "0-10", "10-20", "20-30", "30-40", "40-50", "50-60", "60-70", "70-80", "80-90",
        "90-100", "100-110", "110-120", "120-130", "130-140", "140-150", "150-160", "160-170",
        "170-180"};
    const qtm_quality *q = &r->quality;
    size_t ah[NASPECT];
    aspect_hist(m, ah);
    size_t nangles = 0;
    for (int i = 0; i < 18; i++)
        nangles += q->angle_hist[i];
    fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
          "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"960\" height=\"640\" "
          "viewBox=\"0 0 960 640\" font-family=\"sans-serif\">\n"
          "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"40\" y=\"28\" "
          "font-size=\"18\">", f);
    fputs("qtmesh check ", f);
    xml_text(f, name);
    fprintf(f, ": %zu vertices, %zu triangles, %s</text>\n", r->num_vertices, r->num_elements,
            r->valid ? "valid" : "INVALID");
    char title[256];
    snprintf(title, sizeof title, "Angles (degrees; %zu angles, min %.2f, max %.2f; "
             "a right angle counts in 80-90)", nangles, q->min_angle_deg, q->max_angle_deg);
    chart(f, "angles", 40, title, q->angle_hist, angle_label, 18, "#4878b0", 9, "#d06040");
    snprintf(title, sizeof title, "Aspect ratio (longest side / its altitude; %zu triangles, "
             "max %.4g, mean %.4g)", r->num_elements, q->max_aspect, q->mean_aspect);
    chart(f, "aspect", 330, title, ah, aspect_label, NASPECT, "#4878b0", 8, "#d06040");
    fputs("</svg>\n", f);
}

int cli_write_histogram(const cli_cmd *c, const char *path, const qtm_mesh *m,
                        const qtm_check_report *r, const char *mesh_name)
{
    /* written next to the target and renamed, so a failure leaves no partial file */
    size_t n = strlen(path);
    char *tmp = malloc(n + 48);
    if (!tmp)
        return cli_fail(c, EXIT_LIMIT, "out of memory");
    int fd = -1, err = 0;
    for (int k = 0; k < 100 && fd < 0; k++) {
        snprintf(tmp, n + 48, "%s.tmp%ld.%d", path, (long)getpid(), k);
        fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        err = errno;
        if (fd < 0 && err != EEXIST)
            break;
    }
    FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (!f) {
        err = fd >= 0 ? errno : err;
        if (fd >= 0) {
            close(fd);
            unlink(tmp);
        }
        free(tmp);
        return cli_fail(c, EXIT_BAD, "%s: cannot create: %s", path, strerror(err));
    }
    picture(f, m, r, mesh_name);
    int bad = ferror(f);
    bad = fclose(f) != 0 || bad;
    if (bad || rename(tmp, path) != 0) {
        err = errno;
        unlink(tmp);
        free(tmp);
        return cli_fail(c, EXIT_BAD, "%s: cannot write: %s", path, strerror(err));
    }
    free(tmp);
    return EXIT_OK;
}

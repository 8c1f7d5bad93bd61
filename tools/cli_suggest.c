/* Help for mistyped options: did-you-mean suggestions by edit distance, and what
 * Triangle's one-letter switches (-pq30a0.1 ...) correspond to in qtmesh. */
#include "cli.h"
#include <stdio.h>
#include <string.h>

/* Optimal string alignment distance (Levenshtein plus adjacent transpositions) of
 * a[0..n) and b, capped: returns cap + 1 as soon as the distance must exceed cap. */
static size_t edit_distance(const char *a, size_t n, const char *b, size_t cap)
{
    enum { MAXLEN = 64 };
    size_t m = strlen(b);
    if (n > MAXLEN || m > MAXLEN)
        return cap + 1;
    if ((n > m ? n - m : m - n) > cap)
        return cap + 1;
    /* three rows: i-2, i-1, i */
    size_t rows[3][MAXLEN + 1];
    for (size_t j = 0; j <= m; j++)
        rows[0][j] = j;
    size_t *pp = rows[2], *prev = rows[0], *cur = rows[1];
    for (size_t i = 1; i <= n; i++) {
        cur[0] = i;
        size_t best = cur[0];
        for (size_t j = 1; j <= m; j++) {
            size_t cost = a[i - 1] != b[j - 1];
            size_t d = prev[j - 1] + cost;
            if (prev[j] + 1 < d)
                d = prev[j] + 1;
            if (cur[j - 1] + 1 < d)
                d = cur[j - 1] + 1;
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] && pp[j - 2] + 1 < d)
                d = pp[j - 2] + 1;
            cur[j] = d;
            if (d < best)
                best = d;
        }
        if (best > cap)
            return cap + 1;
        size_t *t = pp;
        pp = prev;
        prev = cur;
        cur = t;
    }
    return prev[m];
}

size_t cli_suggest(const char *word, size_t n, const char *const *names, const char *dash,
                   char *buf, size_t bufn)
{
    enum { MAXHIT = 3 };
    const char *hit[MAXHIT];
    size_t nhit = 0;
    buf[0] = '\0';
    /* a unique abbreviation, or all names it abbreviates (up to three) */
    for (size_t i = 0; names[i] && n >= 2; i++)
        if (strlen(names[i]) > n && strncmp(names[i], word, n) == 0 && nhit < MAXHIT)
            hit[nhit++] = names[i];
    if (!nhit) {
        /* typos: one edit in short words, two in longer ones, never most of the word */
        size_t cap = n <= 4 ? 1 : 2, best = cap + 1;
        for (size_t i = 0; names[i]; i++) {
            size_t d = edit_distance(word, n, names[i], cap);
            if (d > cap || d >= n)
                continue;
            if (d < best) {
                best = d;
                nhit = 0;
            }
            if (d == best && nhit < MAXHIT)
                hit[nhit++] = names[i];
        }
    }
    size_t k = 0;
    for (size_t i = 0; i < nhit && k < bufn; i++) {
        int w = snprintf(buf + k, bufn - k, "%s%s%s%s", i == 0 ? "; did you mean " : i + 1 == nhit ? " or " : ", ",
                         dash, hit[i], i + 1 == nhit ? "?" : "");
        if (w < 0)
            break;
        k += (size_t)w;
    }
    return nhit;
}

/* Triangle's switches and what to use instead. num: the switch may be followed by a
 * number (-q30, -a0.1, -S100). */
typedef struct tswitch {
    char letter;
    int num;
    const char *what;
} tswitch;

static const tswitch triangle_switches[] = {
    {'p', 0, "a .poly INPUT is always meshed as a planar straight-line graph (segments, "
             "holes, regions)"},
    {'r', 0, "no refinement of an earlier mesh: mesh the .node or .poly again"},
    {'q', 1, "quality is always guaranteed, there is no angle to choose: --guarantee aspect "
             "(the default; angles >= 18.43 degrees in a hull, box or .poly domain unless an "
             "input angle is smaller), nonobtuse (no angle above 90) or acute (angles in "
             "[36.87, 80])"},
    {'a', 1, "no area bound for the whole mesh: --max-size H (no edge longer than H), or a "
             "maximum area for a region in the .poly's region section (always applied)"},
    {'u', 0, "no user size function: --max-size H, or region maximum areas in the .poly"},
    {'A', 0, "region attributes of a .poly are always given to their triangles"},
    {'c', 0, "a .node is meshed in its convex hull by default (--domain hull)"},
    {'D', 0, "no Delaunay option: the meshes are quadtree meshes with proven bounds "
             "(--guarantee nonobtuse: no obtuse angles)"},
    {'j', 0, "no unused vertices are written (duplicate input points are merged; --strict "
             "refuses them)"},
    {'e', 0, "edges: write -o OUT.edge (see the formats in 'qtmesh mesh --help')"},
    {'v', 0, "no Voronoi diagram output"},
    {'n', 0, "triangle neighbours: see the output formats in 'qtmesh mesh --help'"},
    {'g', 0, "OFF output: -o OUT.off"},
    {'B', 0, "boundary markers are always written by the formats that hold them"},
    {'P', 0, "only the file -o names is written (.node/.ele as a pair)"},
    {'N', 0, "only the file -o names is written (.node/.ele as a pair)"},
    {'E', 0, "only the file -o names is written (.node/.ele as a pair)"},
    {'I', 0, "no iteration numbers: the output name is the one -o gives"},
    {'O', 0, "the holes of a .poly are always used (delete them from the file instead)"},
    {'X', 0, "no switch for the arithmetic"},
    {'z', 0, ".node/.ele output is numbered from 1; input numbered from 0 or 1 is read"},
    {'Y', 0, "segments are split where the quadtree construction needs it; there is no -Y"},
    {'S', 1, "no Steiner point count: --max-vertices N fails (exit 3) rather than make "
             "more than N vertices"},
    {'i', 0, "no choice of algorithm: the quadtree construction of Bern, Eppstein and Gilbert"},
    {'F', 0, "no choice of algorithm: the quadtree construction of Bern, Eppstein and Gilbert"},
    {'l', 0, "no choice of algorithm: the quadtree construction of Bern, Eppstein and Gilbert"},
    {'s', 0, "no choice of algorithm: the quadtree construction of Bern, Eppstein and Gilbert"},
    {'C', 0, "check a mesh with 'qtmesh check MESH', or add --stats to 'qtmesh mesh'"},
    {'Q', 0, "--quiet"},
    {'V', 0, "no verbose mode; --stats prints the quality report"},
    {'h', 0, "--help"},
    {0, 0, NULL}};

static const tswitch *find_switch(char c)
{
    for (const tswitch *t = triangle_switches; t->letter; t++)
        if (t->letter == c)
            return t;
    return NULL;
}

/* Length of the number after a switch letter at s ("30", "0.1", "1e-3"; 0: none). */
static size_t number_len(const char *s)
{
    size_t k = 0;
    while ((s[k] >= '0' && s[k] <= '9') || s[k] == '.')
        k++;
    if (k && s[k] == 'e') {
        size_t j = k + 1 + (s[k + 1] == '-' || s[k + 1] == '+');
        if (s[j] >= '0' && s[j] <= '9') {
            while (s[j] >= '0' && s[j] <= '9')
                j++;
            k = j;
        }
    }
    return k;
}

int cli_triangle_switches(const char *tok, char *buf, size_t bufn)
{
    if (tok[0] != '-' || tok[1] == '\0' || tok[1] == '-')
        return 0;
    /* first pass: is every character a switch (or its number)? */
    for (const char *s = tok + 1; *s;) {
        if (s[0] == 'o' && s[1] == '2') {
            s += 2;
            continue;
        }
        const tswitch *t = find_switch(*s);
        if (!t)
            return 0;
        s++;
        if (t->num)
            s += number_len(s);
    }
    int k = snprintf(buf, bufn, "'%s' looks like Triangle's switches; qtmesh takes long options:", tok);
    unsigned long long seen = 0; /* letters already explained */
    for (const char *s = tok + 1; *s && k >= 0 && (size_t)k < bufn;) {
        const char *what = "no second-order (6-node) triangles";
        size_t len = 2;
        if (!(s[0] == 'o' && s[1] == '2')) {
            const tswitch *t = find_switch(*s);
            what = t->what;
            len = 1 + (t->num ? number_len(s + 1) : 0);
        }
        unsigned bit = (unsigned)(s[0] >= 'a' ? s[0] - 'a' : 26 + s[0] - 'A');
        if (!(seen >> bit & 1))
            k += snprintf(buf + k, bufn - (size_t)k, "\n  -%.*s: %s", (int)len, s, what);
        seen |= 1ull << bit;
        s += len;
    }
    return 1;
}

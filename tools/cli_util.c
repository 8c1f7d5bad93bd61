/* Option parsing, number parsing and input dispatch for the qtmesh tool. */
#include "cli.h"
#include "qtmesh_io.h"
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int cli_exit_code(qtm_status st)
{
    switch (st) {
    case QTM_OK: return EXIT_OK;
    case QTM_ERR_INPUT: return EXIT_BAD;
    case QTM_ERR_USAGE: return EXIT_USAGE;
    case QTM_ERR_UNSUPPORTED: return EXIT_UNSUPPORTED; /* valid input, not meshed yet */
    default: return EXIT_LIMIT; /* NOMEM, LIMIT, INTERNAL */
    }
}

static void vfail(const cli_cmd *c, int code, int hint, const char *fmt, va_list ap)
{
    char msg[4096];
    vsnprintf(msg, sizeof msg, fmt, ap);
    fprintf(stderr, "qtmesh %s: %s\n", c->name, msg);
    if (hint)
        fprintf(stderr, "Try 'qtmesh %s --help'.\n", c->name);
    if (c->json) {
        fputs("{\"ok\": false, \"command\": ", stdout);
        cli_json_string(stdout, c->name);
        fputs(", \"error\": ", stdout);
        cli_json_string(stdout, msg);
        printf(", \"exit\": %d}\n", code);
        fflush(stdout);
    }
}

int cli_fail(const cli_cmd *c, int code, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vfail(c, code, 0, fmt, ap);
    va_end(ap);
    return code;
}

int cli_usage(const cli_cmd *c, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vfail(c, EXIT_USAGE, 1, fmt, ap);
    va_end(ap);
    return EXIT_USAGE;
}

/* The option a long name (name[0..n)) or a short letter names, or NULL. */
static const cli_opt *find_long(const cli_opt *opts, const char *name, size_t n)
{
    for (const cli_opt *p = opts; p->name; p++)
        if (strlen(p->name) == n && strncmp(p->name, name, n) == 0)
            return p;
    return NULL;
}

static const cli_opt *find_short(const cli_opt *opts, char c)
{
    for (const cli_opt *p = opts; p->name; p++)
        if (p->short_name && p->short_name == c)
            return p;
    return NULL;
}

/* "unknown option 'TOK'" with a did-you-mean for word[0..n) (a long name typed with
 * one or two dashes), or what Triangle's switches are in qtmesh. */
static int unknown_option(const cli_cmd *c, const char *tok, const char *word, size_t n,
                          const cli_opt *opts)
{
    const char *names[40];
    size_t k = 0;
    for (const cli_opt *p = opts; p->name && k + 1 < sizeof names / sizeof names[0]; p++)
        names[k++] = p->name;
    names[k] = NULL;
    char hint[256], tri[4096];
    int one_dash = tok[1] != '-';
    /* "-quiet": a long option with one dash (checked before Triangle's letters,
     * which would otherwise claim it) */
    if (one_dash && n >= 3 && find_long(opts, word, n))
        return cli_usage(c, "unknown option '%s'; did you mean --%.*s?", tok, (int)n, word);
    if (one_dash && cli_triangle_switches(tok, tri, sizeof tri))
        return cli_usage(c, "%s", tri);
    if (one_dash && n < 3)
        return cli_usage(c, "unknown option '%s' (options are long, like --help)", tok);
    cli_suggest(word, n, names, "--", hint, sizeof hint);
    return cli_usage(c, "unknown option '%s'%s", tok, hint);
}

/* Sets c->json when "--json" is one of the options (values of other options and
 * everything after "--" do not count). */
static void scan_json(cli_cmd *c, int argc, char **argv, const cli_opt *opts)
{
    const cli_opt *json = find_long(opts, "json", 4);
    for (int i = 0; json && i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--") == 0)
            return;
        if (strcmp(a, "--json") == 0) {
            c->json = 1;
            return;
        }
        const cli_opt *o = NULL;
        if (a[0] == '-' && a[1] == '-' && !strchr(a, '='))
            o = find_long(opts, a + 2, strlen(a + 2));
        else if (a[0] == '-' && a[1] && a[2] == '\0')
            o = find_short(opts, a[1]);
        if (o && o->has_arg)
            i++;
    }
}

int cli_parse(cli_cmd *c, int argc, char **argv, const cli_opt *opts, cli_args *out)
{
    memset(out, 0, sizeof *out);
    scan_json(c, argc, argv, opts);
    const char *spelled[64]; /* how each parsed option was written, for "given twice" */
    size_t spelled_len[64];
    int only_pos = 0;
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        if (only_pos || a[0] != '-' || a[1] == '\0') {
            if (out->npos == (int)(sizeof out->pos / sizeof out->pos[0])) {
                cli_usage(c, "too many arguments, starting at '%s'", a);
                return -1;
            }
            out->pos[out->npos++] = a;
            continue;
        }
        if (strcmp(a, "--") == 0) {
            only_pos = 1;
            continue;
        }
        const cli_opt *o = NULL;
        const char *val = NULL;
        size_t len; /* of the option itself in a, without "=value" / the glued value */
        if (a[1] == '-') {
            const char *name = a + 2, *eq = strchr(name, '=');
            size_t n = eq ? (size_t)(eq - name) : strlen(name);
            o = find_long(opts, name, n);
            if (!o) {
                unknown_option(c, a, name, n, opts);
                return -1;
            }
            if (eq) {
                if (!o->has_arg) {
                    cli_usage(c, "this option takes no value: '%s'", a);
                    return -1;
                }
                val = eq + 1;
            }
            len = n + 2;
        } else {
            o = find_short(opts, a[1]);
            if (!o || (a[2] != '\0' && !o->has_arg)) {
                unknown_option(c, a, a + 1, strlen(a + 1), opts);
                return -1;
            }
            if (a[2] != '\0')
                val = a + 2;
            len = 2;
        }
        if (o->has_arg && !val) {
            if (i + 1 >= argc) {
                cli_usage(c, "missing value for option '%s'", a);
                return -1;
            }
            val = argv[++i];
        }
        /* the same option twice: which one was meant is a guess, so refuse it */
        for (int j = 0; j < out->nopt; j++) {
            if (out->ids[j] != o->id)
                continue;
            if (spelled_len[j] == len && strncmp(spelled[j], a, len) == 0)
                cli_usage(c, "option %.*s given twice", (int)len, a);
            else
                cli_usage(c, "option %.*s given twice (first as %.*s)", (int)len, a,
                          (int)spelled_len[j], spelled[j]);
            return -1;
        }
        if (out->nopt == (int)(sizeof out->ids / sizeof out->ids[0])) {
            cli_usage(c, "too many options");
            return -1;
        }
        spelled[out->nopt] = a;
        spelled_len[out->nopt] = len;
        out->ids[out->nopt] = o->id;
        out->vals[out->nopt] = val;
        out->nopt++;
    }
    return 0;
}

int cli_number(const cli_cmd *c, const char *opt, const char *s, double lo, double hi, double *out)
{
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (end == s || *end != '\0' || !isfinite(v)) {
        cli_fail(c, EXIT_USAGE, "%s needs a finite number, got '%s'", opt, s);
        return -1;
    }
    if (v < lo || v > hi) {
        cli_fail(c, EXIT_USAGE, "%s must be in [%g, %g], got '%s'", opt, lo, hi, s);
        return -1;
    }
    *out = v;
    return 0;
}

int cli_count(const cli_cmd *c, const char *opt, const char *s, size_t *out)
{
    double v;
    if (cli_number(c, opt, s, 0, 9007199254740992.0, &v))
        return -1;
    if (v != floor(v)) {
        cli_fail(c, EXIT_USAGE, "%s needs a whole number, got '%s'", opt, s);
        return -1;
    }
    *out = (size_t)v;
    return 0;
}

int cli_svg_view(const cli_cmd *c, const char *s, int *view)
{
    if (strcmp(s, "mesh") == 0)
        *view = QTM_SVG_VIEW_MESH;
    else if (strcmp(s, "input") == 0)
        *view = QTM_SVG_VIEW_INPUT;
    else {
        cli_fail(c, EXIT_USAGE, "--svg-view must be mesh or input, got '%s'", s);
        return -1;
    }
    return 0;
}

int cli_is_input_ext(const char *path)
{
    return qtm_path_has_extension(path, ".node") || qtm_path_has_extension(path, ".poly");
}

int cli_is_output_ext(const char *path)
{
    return qtm_path_has_extension(path, ".node") || qtm_path_has_extension(path, ".ele") ||
           qtm_path_has_extension(path, ".msh") || qtm_path_has_extension(path, ".vtu") ||
           qtm_path_has_extension(path, ".svg") || qtm_path_has_extension(path, ".vtk") ||
           qtm_path_has_extension(path, ".mesh") || qtm_path_has_extension(path, ".off") ||
           qtm_path_has_extension(path, ".edge") || qtm_path_has_extension(path, ".poly") ||
           qtm_path_has_extension(path, ".neigh");
}

/* 1 when path names the same existing file as other. */
static int same_file(const char *path, const char *other)
{
    struct stat a, b;
    return stat(path, &a) == 0 && stat(other, &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

static const char *const tri_set[] = {".node", ".ele", ".edge", ".neigh"};

/* The Triangle-set extension path ends with (index into tri_set), or -1. */
static int tri_ext(const char *path)
{
    for (int i = 0; i < 4; i++)
        if (qtm_path_has_extension(path, tri_set[i]))
            return i;
    return -1;
}

/* 1 when the .poly at path gives no vertices of its own (its first number is 0), so
 * its reader reads them from BASE.node. */
static int poly_reads_node(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return 0;
    char line[256];
    int zero = 0;
    while (fgets(line, sizeof line, f)) {
        const char *p = line + strspn(line, " \t\r");
        if (*p == '#' || *p == '\n' || *p == '\0')
            continue;
        char *end;
        zero = strtol(p, &end, 10) == 0 && end != p;
        break;
    }
    fclose(f);
    return zero;
}

int cli_output_hits_input(const char *out, const char *in)
{
    size_t no = strlen(out), ni = strlen(in);
    int ko = tri_ext(out), ki = tri_ext(in);
    int poly = qtm_path_has_extension(in, ".poly") && poly_reads_node(in);
    char *o = malloc(no + 8), *i = malloc(ni + 8);
    if (!o || !i) {
        free(o);
        free(i);
        return same_file(out, in);
    }
    size_t bo = ko >= 0 ? no - strlen(tri_set[ko]) : no, bi = ki >= 0 ? ni - strlen(tri_set[ki]) : ni - (poly ? 5 : 0);
    memcpy(o, out, no + 1);
    memcpy(i, in, ni + 1);
    int hit = 0;
    for (int a = 0; a < (ko >= 0 ? 4 : 1) && !hit; a++) {
        if (ko >= 0)
            memcpy(o + bo, tri_set[a], strlen(tri_set[a]) + 1);
        hit = same_file(o, in);
        if (ki >= 0) /* a Triangle mesh reads BASE.node and BASE.ele */
            for (int b = 0; b < 2 && !hit; b++) {
                memcpy(i + bi, tri_set[b], strlen(tri_set[b]) + 1);
                hit = same_file(o, i);
            }
        if (poly) {
            memcpy(i + bi, ".node", 6);
            hit = hit || same_file(o, i);
        }
    }
    free(o);
    free(i);
    return hit;
}

qtm_status cli_read_input(qtm_context *ctx, const char *path, qtm_input **out)
{
    return qtm_read_input(ctx, path, out);
}

/* Set by SIGINT/SIGTERM; the progress callback turns it into a clean cancel (the
 * library then removes its temporary files). The tool's only mutable global. */
static volatile sig_atomic_t interrupted;

static void on_signal(int sig) { interrupted = sig; }

static int show_progress(void *user, const char *stage, double fraction)
{
    cli_progress *ps = user;
    if (interrupted)
        return 1;
    if (!ps->display)
        return 0;
    int same = stage && strncmp(stage, ps->stage, sizeof ps->stage - 1) == 0;
    if (same && fraction < 1.0 && fraction - ps->last < 0.01 && ps->shown)
        return 0;
    if (stage && !same)
        snprintf(ps->stage, sizeof ps->stage, "%s", stage);
    ps->last = fraction;
    ps->shown = 1;
    fprintf(stderr, "\r\033[K%s: %3.0f%%", stage ? stage : "", 100.0 * fraction);
    fflush(stderr);
    return 0;
}

int cli_interrupted(void) { return (int)interrupted; }

void cli_progress_install(qtm_context *ctx, cli_progress *ps, int display)
{
    memset(ps, 0, sizeof *ps);
    ps->display = display;
    qtm_context_set_progress(ctx, show_progress, ps);
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

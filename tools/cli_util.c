/* Option parsing, number parsing and input dispatch for the qtmesh tool. */
#include "cli.h"
#include "qtmesh_io.h"
#include <errno.h>
#include <signal.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

int cli_exit_code(qtm_status st)
{
    switch (st) {
    case QTM_OK: return EXIT_OK;
    case QTM_ERR_INPUT: return EXIT_BAD;
    case QTM_ERR_USAGE: return EXIT_USAGE;
    default: return EXIT_LIMIT; /* NOMEM, LIMIT, INTERNAL */
    }
}

static int usage_error(const char *cmd, const char *what, const char *arg)
{
    fprintf(stderr, "qtmesh %s: %s%s%s%s\nTry 'qtmesh %s --help'.\n", cmd, what, arg ? " '" : "",
            arg ? arg : "", arg ? "'" : "", cmd);
    return -1;
}

int cli_parse(const char *cmd, int argc, char **argv, const cli_opt *opts, cli_args *out)
{
    memset(out, 0, sizeof *out);
    int only_pos = 0;
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        if (only_pos || a[0] != '-' || a[1] == '\0') {
            if (out->npos == (int)(sizeof out->pos / sizeof out->pos[0]))
                return usage_error(cmd, "too many arguments, starting at", a);
            out->pos[out->npos++] = a;
            continue;
        }
        if (strcmp(a, "--") == 0) {
            only_pos = 1;
            continue;
        }
        const cli_opt *o = NULL;
        const char *val = NULL;
        if (a[1] == '-') {
            const char *name = a + 2, *eq = strchr(name, '=');
            size_t n = eq ? (size_t)(eq - name) : strlen(name);
            for (const cli_opt *p = opts; p->name; p++)
                if (strlen(p->name) == n && strncmp(p->name, name, n) == 0)
                    o = p;
            if (!o)
                return usage_error(cmd, "unknown option", a);
            if (eq) {
                if (!o->has_arg)
                    return usage_error(cmd, "this option takes no value:", a);
                val = eq + 1;
            }
        } else {
            for (const cli_opt *p = opts; p->name; p++)
                if (p->short_name && p->short_name == a[1])
                    o = p;
            if (!o)
                return usage_error(cmd, "unknown option (options are long, like --help)", a);
            if (a[2] != '\0') {
                if (!o->has_arg)
                    return usage_error(cmd, "unknown option", a);
                val = a + 2;
            }
        }
        if (o->has_arg && !val) {
            if (i + 1 >= argc)
                return usage_error(cmd, "missing value for option", a);
            val = argv[++i];
        }
        if (out->nopt == (int)(sizeof out->ids / sizeof out->ids[0]))
            return usage_error(cmd, "too many options", NULL);
        out->ids[out->nopt] = o->id;
        out->vals[out->nopt] = val;
        out->nopt++;
    }
    return 0;
}

int cli_number(const char *cmd, const char *opt, const char *s, double lo, double hi, double *out)
{
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (end == s || *end != '\0' || !isfinite(v)) {
        fprintf(stderr, "qtmesh %s: %s needs a finite number, got '%s'\n", cmd, opt, s);
        return -1;
    }
    if (v < lo || v > hi) {
        fprintf(stderr, "qtmesh %s: %s must be in [%g, %g], got '%s'\n", cmd, opt, lo, hi, s);
        return -1;
    }
    *out = v;
    return 0;
}

int cli_count(const char *cmd, const char *opt, const char *s, size_t *out)
{
    double v;
    if (cli_number(cmd, opt, s, 0, 9007199254740992.0, &v))
        return -1;
    if (v != floor(v)) {
        fprintf(stderr, "qtmesh %s: %s needs a whole number, got '%s'\n", cmd, opt, s);
        return -1;
    }
    *out = (size_t)v;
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

qtm_status cli_check_against(qtm_context *ctx, const qtm_mesh *m, const qtm_input *in,
                             qtm_check_report *rep)
{
    if (!in)
        return qtm_check_mesh(ctx, m, NULL, 0, rep);
    qtm_check_pslg pg = {qtm_input_segments(in), qtm_input_num_segments(in), qtm_input_holes(in),
                         qtm_input_num_holes(in)};
    return qtm_check_mesh_pslg(ctx, m, qtm_input_points(in), qtm_input_num_points(in),
                               pg.nseg || pg.nholes ? &pg : NULL, rep);
}

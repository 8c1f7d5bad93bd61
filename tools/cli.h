/* Shared pieces of the qtmesh command-line tool: option parsing, exit codes, report
 * printing. The tool uses only the public API (the three headers below). */
#ifndef QTM_CLI_H
#define QTM_CLI_H

#include "qtmesh.h"
#include "qtmesh_check.h"
#include <stddef.h>
#include <stdio.h>

enum { EXIT_OK = 0, EXIT_BAD = 1, EXIT_USAGE = 2, EXIT_LIMIT = 3, EXIT_UNSUPPORTED = 4 };

/* Exit code for a library status: input 1, usage 2, memory/limit/internal 3. */
int cli_exit_code(qtm_status st);
/* The context's message with the library's option names replaced by this tool's
 * flags (max_size -> --max-size, ...); written to buf (n bytes), returned. */
const char *cli_library_message(const qtm_context *ctx, char *buf, size_t n);

/* One long option. has_arg: 0 flag, 1 needs a value. */
typedef struct cli_opt {
    const char *name;   /* without the leading "--" */
    char short_name;    /* 0 or a single letter ("-o") */
    int has_arg;
    int id;
} cli_opt;

typedef struct cli_args {
    int npos;
    const char *pos[8];
    /* parsed options, in order; each at most once */
    int nopt;
    int ids[64];
    const char *vals[64];
} cli_args;

/* The running command, for its messages: "qtmesh NAME: ..." on stderr and, when json
 * (--json was given), the error also as {"ok": false, ...} on stdout. */
typedef struct cli_cmd {
    const char *name;
    int json;
} cli_cmd;

/* Prints "qtmesh CMD: message" (printf format) to stderr and, with c->json,
 * {"ok": false, "command": CMD, "error": message, "exit": code} to stdout; returns
 * code. */
int cli_fail(const cli_cmd *c, int code, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* cli_fail(c, EXIT_USAGE, ...) followed by "Try 'qtmesh CMD --help'." on stderr. */
int cli_usage(const cli_cmd *c, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Parses argv[0..argc) against opts (NULL-terminated by name). "--opt=value" and
 * "--opt value" both work; "--" ends options. Sets c->json when opts has "json" and
 * it is given (before parsing, so that parse errors are JSON too). An option given
 * twice is an error. On error prints the message (with a did-you-mean suggestion for
 * an unknown option, or what Triangle's switches correspond to) and returns -1. */
int cli_parse(cli_cmd *c, int argc, char **argv, const cli_opt *opts, cli_args *out);

/* Suggestions for the unknown word[0..n): the names (NULL-terminated) it abbreviates,
 * else the closest ones by edit distance (at most 1 for short words, 2 otherwise).
 * Writes "; did you mean DASHname?" (or "... a or b?") to buf, "" when none is
 * close; returns the number of names suggested. */
size_t cli_suggest(const char *word, size_t n, const char *const *names, const char *dash,
                   char *buf, size_t bufn);
/* When tok reads as Triangle's switches ("-pq30a0.1", "-Y"), writes what each one
 * corresponds to in qtmesh to buf (several lines, no trailing newline) and returns
 * 1; else returns 0. */
int cli_triangle_switches(const char *tok, char *buf, size_t bufn);

/* Whole-token numbers (any strtod syntax). Print a usage error and return -1 on
 * failure. */
int cli_number(const cli_cmd *c, const char *opt, const char *s, double lo, double hi, double *out);
int cli_count(const cli_cmd *c, const char *opt, const char *s, size_t *out);

/* Parses a --svg-view value ("mesh" or "input") into *view (QTM_SVG_VIEW_*). */
int cli_svg_view(const cli_cmd *c, const char *s, int *view);

/* Reads an input file (.node or .poly). Returns a library status. */
qtm_status cli_read_input(qtm_context *ctx, const char *path, qtm_input **out);
/* 1 when the extension is one the tool can write / read as input. */
int cli_is_output_ext(const char *path);
int cli_is_input_ext(const char *path);

/* 1 when writing out would replace a file that reading in reads: out may name a set
 * of Triangle files (.node/.ele/.edge/.neigh write BASE.node, .ele, ...), in may be
 * a .node/.ele mesh (both read) or a .poly whose vertices are in BASE.node. Compares
 * the files themselves (device and inode), so links and other spellings count. */
int cli_output_hits_input(const char *out, const char *in);

/* Writes s as a JSON string literal (quoted, escaped). */
void cli_json_string(FILE *f, const char *s);

/* Prints the check report as text or JSON (stdout); require: QTM_REQUIRE_NONE or what
 * --require asked for. */
/* The report of a tetrahedral mesh (faces, volumes, dihedral angles). */
void cli_print_tet_report(FILE *f, const qtm_check_report *r, int json, const char *mesh_name);
void cli_print_report(FILE *f, const qtm_check_report *r, qtm_requirement require, int json,
                      const char *mesh_name, const qtm_mesh_info *info);
/* "hull domain, reduced, aspect <= 5, angles >= 18.43" for a generated mesh. */
void cli_info_text(char *buf, size_t n, const qtm_mesh_info *info);
/* The same for a tetrahedral mesh (Theorem 9): the angles are dihedral. */
void cli_info_text_tets(char *buf, size_t n, const qtm_mesh_info *info);
/* 1 when a tetrahedral mesh's report meets the bounds info claims (1e-9 tolerance). */
int cli_info_holds_tets(const qtm_mesh_info *info, const qtm_check_report *r);
/* 1 when the measured quality q meets the bounds info claims (1e-9 tolerance). */
int cli_info_holds(const qtm_mesh_info *info, const qtm_quality *q);
/* The construction as a JSON object (no trailing newline). */
void cli_info_json(FILE *f, const qtm_mesh_info *info);

/* Progress display (when display) and SIGINT/SIGTERM handling: after a signal the
 * progress callback cancels the running library call, which then removes its
 * temporary files; cli_interrupted() returns the signal number (0: none). */
typedef struct cli_progress {
    double last;
    int shown;   /* something is on the terminal line (clear it with "\r\033[K") */
    int display;
    char stage[32];
} cli_progress;
void cli_progress_install(qtm_context *ctx, cli_progress *ps, int display);
int cli_interrupted(void);

/* qtmesh check --svg: writes the angle and aspect-ratio histograms of r (a report on
 * m) as an SVG picture to path (atomically). Returns an exit code (errors printed). */
int cli_write_histogram(const cli_cmd *c, const char *path, const qtm_mesh *m,
                        const qtm_check_report *r, const char *mesh_name);

int cli_mesh(int argc, char **argv);
int cli_check(int argc, char **argv);
int cli_stats(int argc, char **argv);
int cli_convert(int argc, char **argv);

#endif

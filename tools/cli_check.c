/* qtmesh check MESH [--input IN] [--json] [--require aspect4|polygon|nonobtuse|acute]
 *              [--svg HISTOGRAM.svg]
 * qtmesh convert MESH OUTPUT */
#include "cli.h"
#include "qtmesh_io.h"

enum { C_INPUT = 1, C_JSON, C_REQ, C_HELP, C_SVG };

static const cli_opt check_opts[] = {{"input", 0, 1, C_INPUT},
                                     {"json", 0, 0, C_JSON},
                                     {"require", 0, 1, C_REQ},
                                     {"svg", 0, 1, C_SVG},
                                     {"help", 'h', 0, C_HELP},
                                     {NULL, 0, 0, 0}};

static void check_help(FILE *f)
{
    fputs("Usage: qtmesh check MESH [--input INPUT] [--json] [--require KIND] [--svg FILE]\n"
          "Checks a triangle mesh (.ele/.node pair, .msh or .vtu): orientation, degenerate\n"
          "and inverted triangles, edges in more than two triangles, hanging vertices,\n"
          "overlaps, duplicate and unused vertices, and prints its quality (angles,\n"
          "aspect ratio = longest side / altitude onto it, angle histogram).\n"
          "\n"
          "Options:\n"
          "  --input FILE    the .node or .poly the mesh was made from: every input point\n"
          "                  must be a mesh vertex, bit-exact\n"
          "  --require KIND  aspect4 (aspect ratio <= 4: the root box), polygon (aspect\n"
          "                  <= 5 and angles >= 18.43: a hull, box or .poly domain whose\n"
          "                  input angles are all >= 18.43), nonobtuse (angles <= 90),\n"
          "                  acute (angles in [36.87, 80] and aspect <= 5/3)\n"
          "  --json          print the report as JSON (an error as {\"ok\": false, ...})\n"
          "  --svg FILE      also draw the quality as bar charts (.svg): the angle\n"
          "                  histogram and the aspect ratios, every bar labelled\n"
          "  -h, --help      this help\n"
          "Exit status: 0 valid (and meets --require), 1 invalid or unreadable, 2 usage\n"
          "error, 3 out of memory.\n",
          f);
}

/* check (stats_only = 0) and stats (1: report only, exit 0 whenever readable) */
static int check_or_stats(int argc, char **argv, int stats_only)
{
    const char *cmd = stats_only ? "stats" : "check";
    cli_cmd c = {cmd, 0};
    cli_args a;
    if (cli_parse(&c, argc, argv, check_opts, &a))
        return EXIT_USAGE;
    const char *input = NULL, *svg = NULL;
    qtm_requirement require = QTM_REQUIRE_NONE;
    int json = 0;
    for (int i = 0; i < a.nopt; i++) {
        switch (a.ids[i]) {
        case C_HELP:
            check_help(stdout);
            if (stats_only)
                fputs("\n'qtmesh stats' prints the same report but exits 0 whenever the mesh "
                      "could be read.\n", stdout);
            return EXIT_OK;
        case C_INPUT: input = a.vals[i]; break;
        case C_JSON: json = 1; break;
        case C_SVG: svg = a.vals[i]; break;
        case C_REQ:
            /* no context yet: the CLI's own message names the option */
            if (qtm_requirement_from_name(NULL, a.vals[i], &require) != QTM_OK)
                return cli_fail(&c, EXIT_USAGE, "--require must be aspect4, polygon, nonobtuse or "
                                "acute, got '%s'", a.vals[i]);
            break;
        }
    }
    if (a.npos != 1)
        return cli_usage(&c, "%s", a.npos == 0 ? "missing MESH file" : "more than one MESH file given");
    const char *path = a.pos[0];
    if (!(qtm_path_has_extension(path, ".ele") || qtm_path_has_extension(path, ".node") ||
          qtm_path_has_extension(path, ".msh") || qtm_path_has_extension(path, ".vtu")))
        return cli_fail(&c, EXIT_USAGE, "%s: unknown mesh format (expected .ele, .node, .msh or .vtu)",
                        path);
    if (input && !cli_is_input_ext(input))
        return cli_fail(&c, EXIT_USAGE, "%s: unknown input format (expected .node or .poly)", input);
    if (svg && !qtm_path_has_extension(svg, ".svg"))
        return cli_fail(&c, EXIT_USAGE, "--svg %s: the picture is an .svg file", svg);
    qtm_context *ctx = qtm_context_new();
    if (!ctx)
        return cli_fail(&c, EXIT_LIMIT, "out of memory");
    qtm_mesh *m = NULL;
    qtm_input *in = NULL;
    int rc;
    qtm_status st = qtm_read_mesh(ctx, path, &m);
    if (st == QTM_OK && input)
        st = cli_read_input(ctx, input, &in);
    if (st) {
        rc = cli_fail(&c, st == QTM_ERR_NOMEM || st == QTM_ERR_LIMIT ? EXIT_LIMIT : EXIT_BAD, "%s",
                      qtm_context_message(ctx));
        goto done;
    }
    qtm_check_report rep;
    qtm_check_report_init(&rep);
    st = qtm_check_mesh(ctx, m, in, &rep);
    if (st) {
        rc = cli_fail(&c, cli_exit_code(st), "%s: %s", path, qtm_context_message(ctx));
        goto done;
    }
    if (qtm_mesh_dim(m) == 3) {
        if (require != QTM_REQUIRE_NONE || svg) {
            rc = cli_fail(&c, EXIT_UNSUPPORTED, "%s: --require and --svg are for triangle meshes", path);
            goto done;
        }
        cli_print_tet_report(stdout, &rep, json, path);
        rc = stats_only || rep.valid ? EXIT_OK : EXIT_BAD;
        goto done;
    }
    /* the picture first: when it cannot be written, the error is the only output */
    if (svg && (rc = cli_write_histogram(&c, svg, m, &rep, path)) != EXIT_OK)
        goto done;
    cli_print_report(stdout, &rep, require, json, path, NULL);
    rc = stats_only || qtm_check_meets(&rep, require) ? EXIT_OK : EXIT_BAD;
done:
    qtm_mesh_free(m);
    qtm_input_free(in);
    qtm_context_free(ctx);
    return rc;
}

int cli_check(int argc, char **argv) { return check_or_stats(argc, argv, 0); }
int cli_stats(int argc, char **argv) { return check_or_stats(argc, argv, 1); }

/* No --svg-view: a mesh read from a file has no input points to frame. */
static const cli_opt convert_opts[] = {{"help", 'h', 0, C_HELP}, {NULL, 0, 0, 0}};

int cli_convert(int argc, char **argv)
{
    cli_cmd c = {"convert", 0};
    cli_args a;
    if (cli_parse(&c, argc, argv, convert_opts, &a))
        return EXIT_USAGE;
    if (a.nopt) {
        fputs("Usage: qtmesh convert MESH OUTPUT\n"
              "Reads a mesh (.ele/.node pair, .msh or .vtu) and writes it in the format of\n"
              "OUTPUT's extension (.node/.ele, .edge, .neigh, .poly, .msh, .vtu, .vtk, .mesh,\n"
              ".off, .svg: the whole mesh).\n"
              "\n"
              "Options:\n"
              "  -h, --help  this help\n",
              stdout);
        return EXIT_OK;
    }
    if (a.npos != 2)
        return cli_usage(&c, "expected MESH and OUTPUT");
    if (!cli_is_output_ext(a.pos[1]))
        return cli_fail(&c, EXIT_USAGE, "%s: unknown output format (use .node, .ele, .msh, "
                        ".vtu, .vtk, .mesh, .off or .svg)", a.pos[1]);
    if (cli_output_hits_input(a.pos[1], a.pos[0]))
        return cli_fail(&c, EXIT_USAGE, "writing %s would replace the input %s; choose another output name",
                        a.pos[1], a.pos[0]);
    qtm_context *ctx = qtm_context_new();
    if (!ctx)
        return cli_fail(&c, EXIT_LIMIT, "out of memory");
    qtm_mesh *m = NULL;
    cli_progress ps;
    cli_progress_install(ctx, &ps, 0);
    qtm_status st = qtm_read_mesh(ctx, a.pos[0], &m);
    if (st == QTM_OK)
        st = qtm_write_mesh(ctx, m, a.pos[1]);
    int rc = cli_exit_code(st);
    if (cli_interrupted())
        rc = cli_fail(&c, 128 + cli_interrupted(), "interrupted (no output written)");
    else if (st)
        cli_fail(&c, rc, "%s", qtm_context_message(ctx));
    qtm_mesh_free(m);
    qtm_context_free(ctx);
    return rc;
}

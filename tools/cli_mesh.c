/* qtmesh mesh INPUT -o OUTPUT [options] */
#include "cli.h"
#include "qtmesh_io.h"
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

enum { O_OUT = 1, O_GUAR, O_STATS, O_JSON, O_STRICT, O_MAXV, O_MAXS, O_QUIET, O_HELP, O_COARSEN, O_DOMAIN, O_RAW, O_SVGVIEW, O_SPLITX, O_THREADS, O_DELAUNAY, O_SIZEF };

static const cli_opt mesh_opts[] = {
    {"output", 'o', 1, O_OUT},      {"guarantee", 0, 1, O_GUAR}, {"stats", 0, 0, O_STATS},
    {"json", 0, 0, O_JSON},         {"strict", 0, 0, O_STRICT},  {"max-vertices", 0, 1, O_MAXV},
    {"max-size", 0, 1, O_MAXS},     {"quiet", 0, 0, O_QUIET},    {"help", 'h', 0, O_HELP},
    {"coarsen", 0, 0, O_COARSEN},   {"domain", 0, 1, O_DOMAIN},  {"raw", 0, 0, O_RAW},
    {"svg-view", 0, 1, O_SVGVIEW},  {"split-crossings", 0, 0, O_SPLITX}, {"threads", 0, 1, O_THREADS},
    {"delaunay", 0, 0, O_DELAUNAY}, {"size-field", 0, 1, O_SIZEF},
    {NULL, 0, 0, 0}};

static void mesh_help(FILE *f)
{
    fputs("Usage: qtmesh mesh INPUT -o OUTPUT [options]\n"
          "Meshes the points (.node) or planar straight-line graph (.poly) in INPUT with a\n"
          "quadtree mesh of guaranteed quality and writes it to OUTPUT; the format follows\n"
          "the extension: .node/.ele (Triangle pair; with segments also BASE.edge), .edge\n"
          "(segment and boundary edges with markers, and BASE.node), .neigh (neighbours,\n"
          "with the pair), .poly (the output as a PSLG, with the input's holes and\n"
          "regions), .msh (Gmsh 4.1), .vtu (VTK XML), .vtk (legacy VTK), .mesh (MEDIT),\n"
          ".off, .svg (picture). Markers and attributes follow Triangle's conventions.\n"
          "A TetGen .node with 3 coordinates is meshed with tetrahedra (Theorem 9: aspect\n"
          "ratio <= 14.1, dihedral angles in [8.9, 164.6], the root box, no reduction yet;\n"
          "output .node/.ele, .msh, .vtu, .vtk or .mesh).\n"
          "\n"
          "Options:\n"
          "  -o, --output FILE      where to write the mesh (required)\n"
          "  --guarantee KIND       aspect (default: aspect ratio <= 4 in the root box,\n"
          "                         <= max(5, 1/sin b) and angles >= min(18.43, b) in a hull,\n"
          "                         box or .poly domain, b its smallest input angle),\n"
          "                         nonobtuse (no angle above 90 degrees, aspect <= 2),\n"
          "                         acute (angles in [36.87, 80], aspect <= 5/3)\n"
          "  --stats                check the mesh and print the quality report (stdout)\n"
          "  --json                 print the report (or summary) as JSON; an error as\n"
          "                         {\"ok\": false, \"error\": MESSAGE, \"exit\": STATUS}\n"
          "  --strict               duplicate input points are an error (default: merged)\n"
          "  --max-vertices N       fail (exit 3) rather than make more than N vertices\n"
          "                         (default: what this machine's memory holds; a .poly\n"
          "                         whose mesh would not fit is refused within seconds\n"
          "                         with an estimate of its size)\n"
          "  --max-size H           no element edge longer than H\n"
          "  --size-field BG.node   a wanted edge length per place: BG.node + BG.ele is a\n"
          "                         triangle mesh whose FIRST point attribute is the length\n"
          "                         h, interpolated linearly (outside it: no constraint);\n"
          "                         every edge is at most h at its midpoint, in every mode\n"
          "                         (docs/size-field.md); with --max-size the smaller holds\n"
          "  --split-crossings      segments that cross get a vertex at the crossing (rounded\n"
          "                         to doubles, so not exact; a warning says how many) and\n"
          "                         are split there, as Triangle does; without it crossing\n"
          "                         segments are an error naming both\n"
          "  --domain KIND          what a point set (.node) is meshed in: hull (default for\n"
          "                         --guarantee aspect: the convex hull, as Triangle does;\n"
          "                         collinear points, or an input the hull mesher refuses:\n"
          "                         the root box, with a warning), box (the bounding box)\n"
          "                         or root (the quadtree root box, the paper's; the default\n"
          "                         for nonobtuse and acute, which have no hull mesher yet);\n"
          "                         box and hull write BASE.edge (boundary, marker 1) with\n"
          "                         .node/.ele and support only --guarantee aspect\n"
          "  --raw                  the paper's construction untouched: no size reduction\n"
          "                         (about 25x more triangles)\n"
          "  --coarsen              the size reduction (the default; accepted for old scripts):\n"
          "                         Steiner vertices removed while every bound still holds\n"
          "                         (acute: edges collapsed to new positions, the bounds\n"
          "                         re-checked on every new triangle)\n"
          "  --svg-view VIEW        what an .svg output shows: mesh (the default: the whole\n"
          "                         mesh) or input (the input points with a 5% margin; the\n"
          "                         triangles around them are cut off at the edge)\n"
          "  --delaunay             3D points: Theorem 10, the Delaunay tetrahedralization of\n"
          "                         Steiner points (the input and the warped octree's\n"
          "                         corners) with O(n) tetrahedra where the plain Delaunay\n"
          "                         of the input can have O(n^2); no shape bound\n"
          "  --threads N            threads one mesh may use: 0 (default) 2 if the machine\n"
          "                         has 2 or more cores, else 1; N >= 1: at most N (today\n"
          "                         at most 2 are used); the mesh is the same for any N\n"
          "  --quiet                no progress, summary or warnings on stderr\n"
          "  -h, --help             this help\n"
          "Exit status: 0 ok, 1 bad input or a file error, 2 usage error, 3 out of memory or\n"
          "a limit hit, 4 valid input this version cannot mesh yet, 128+N killed by signal N\n"
          "(SIGINT/SIGTERM: no output file is left behind).\n",
          f);
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int cli_mesh(int argc, char **argv)
{
    cli_cmd c = {"mesh", 0};
    cli_args a;
    if (cli_parse(&c, argc, argv, mesh_opts, &a))
        return EXIT_USAGE;
    const char *out = NULL, *size_path = NULL;
    int stats = 0, json = 0, quiet = 0, coarsen_flag = 0, raw_flag = 0, split_crossings = 0, svg_view = QTM_SVG_VIEW_MESH;
    qtm_options opt;
    qtm_options_init(&opt);
    for (int i = 0; i < a.nopt; i++) {
        const char *v = a.vals[i];
        switch (a.ids[i]) {
        case O_HELP: mesh_help(stdout); return EXIT_OK;
        case O_OUT: out = v; break;
        case O_STATS: stats = 1; break;
        case O_JSON: json = 1; break;
        case O_QUIET: quiet = 1; break;
        case O_COARSEN: coarsen_flag = 1; break;
        case O_RAW: raw_flag = 1; break;
        case O_STRICT: opt.strict = 1; break;
        case O_SPLITX: split_crossings = 1; break;
        case O_DELAUNAY: opt.delaunay = 1; break;
        case O_SIZEF: size_path = v; break;
        case O_GUAR:
            if (strcmp(v, "aspect") == 0)
                opt.guarantee = QTM_GUARANTEE_ASPECT;
            else if (strcmp(v, "nonobtuse") == 0)
                opt.guarantee = QTM_GUARANTEE_NONOBTUSE;
            else if (strcmp(v, "acute") == 0)
                opt.guarantee = QTM_GUARANTEE_ACUTE;
            else
                return cli_fail(&c, EXIT_USAGE, "--guarantee must be aspect, nonobtuse or acute, "
                                "got '%s'", v);
            break;
        case O_DOMAIN:
            if (strcmp(v, "root") == 0)
                opt.domain = QTM_DOMAIN_ROOT;
            else if (strcmp(v, "box") == 0)
                opt.domain = QTM_DOMAIN_BOX;
            else if (strcmp(v, "hull") == 0)
                opt.domain = QTM_DOMAIN_HULL;
            else if (strcmp(v, "auto") == 0)
                opt.domain = QTM_DOMAIN_AUTO;
            else
                return cli_fail(&c, EXIT_USAGE, "--domain must be hull, box, root or auto, got '%s'", v);
            break;
        case O_SVGVIEW:
            if (cli_svg_view(&c, v, &svg_view))
                return EXIT_USAGE;
            break;
        case O_MAXV:
            if (cli_count(&c, "--max-vertices", v, &opt.max_vertices))
                return EXIT_USAGE;
            break;
        case O_THREADS: {
            size_t n;
            if (cli_count(&c, "--threads", v, &n))
                return EXIT_USAGE;
            if (n > 1024)
                return cli_fail(&c, EXIT_USAGE, "--threads must be at most 1024, got '%s'", v);
            opt.threads = (int)n;
            break;
        }
        case O_MAXS: {
            double h;
            if (cli_number(&c, "--max-size", v, 0.0, 1.7976931348623157e308, &h))
                return EXIT_USAGE;
            opt.max_size = h;
            break;
        }
        }
    }
    if (coarsen_flag && raw_flag)
        return cli_fail(&c, EXIT_USAGE, "--raw and --coarsen contradict each other (the reduction "
                        "is the default; --raw turns it off)");
    if (raw_flag)
        opt.coarsen = 0;
    if (a.npos != 1)
        return cli_usage(&c, "%s", a.npos == 0 ? "missing INPUT file" : "more than one INPUT file given");
    const char *in_path = a.pos[0];
    if (!out)
        return cli_usage(&c, "missing -o OUTPUT");
    if (!cli_is_input_ext(in_path))
        return cli_fail(&c, EXIT_USAGE, "%s: unknown input format (expected .node or .poly)",
                        in_path);
    if (!cli_is_output_ext(out))
        return cli_fail(&c, EXIT_USAGE, "%s: unknown output format (use .node, .ele, .edge, .neigh, .poly, "
                        ".msh, .vtu, .vtk, .mesh, .off or .svg)", out);

    if (cli_output_hits_input(out, in_path))
        return cli_fail(&c, EXIT_USAGE, "writing %s would replace the input %s; choose another "
                        "output name", out, in_path);
    qtm_context *ctx = qtm_context_new();
    if (!ctx)
        return cli_fail(&c, EXIT_LIMIT, "out of memory");
    int rc = EXIT_OK;
    qtm_status st = QTM_OK;
    qtm_input *in = NULL;
    qtm_mesh *m = NULL;
    qtm_size_field *field = NULL;
    double t0 = now();
    if (size_path) {
        st = qtm_read_size_field(ctx, size_path, &field);
        if (st) {
            rc = cli_fail(&c, cli_exit_code(st), "%s", qtm_context_message(ctx));
            goto done;
        }
        opt.size_field = qtm_size_field_eval;
        opt.size_field_user = field;
    }
    st = cli_read_input(ctx, in_path, &in);
    if (st) {
        rc = cli_fail(&c, cli_exit_code(st), "%s", qtm_context_message(ctx));
        goto done;
    }
    if (split_crossings && qtm_input_num_segments(in) > 0) {
        /* the mesh, its check (--stats) and a .poly output all use the split input */
        qtm_input *split = NULL;
        st = qtm_input_split_crossings(ctx, in, &split, NULL);
        if (st) {
            rc = cli_fail(&c, cli_exit_code(st), "%s", qtm_context_message(ctx));
            goto done;
        }
        const char *w = qtm_context_warnings(ctx);
        if (!quiet && w[0])
            fprintf(stderr, "qtmesh mesh: warning: %s: %.*s\n", in_path, (int)strcspn(w, "\n"), w);
        qtm_input_free(in);
        in = split;
    }
    cli_progress ps;
    cli_progress_install(ctx, &ps, !quiet && isatty(2));
    double t1 = now();
    st = qtm_generate(ctx, in, &opt, &m);
    if (ps.shown)
        fputs("\r\033[K", stderr);
    double t2 = now();
    if (cli_interrupted()) {
        rc = cli_fail(&c, 128 + cli_interrupted(), "interrupted");
        goto done;
    }
    if (st) {
        char msg[2048];
        rc = cli_fail(&c, cli_exit_code(st), "%s: %s", in_path, cli_library_message(ctx, msg, sizeof msg));
        goto done;
    }
    const char *warn = qtm_context_warnings(ctx);
    if (!quiet && warn[0]) {
        for (const char *s = warn; *s;) {
            const char *e = strchr(s, '\n');
            size_t n = e ? (size_t)(e - s) : strlen(s);
            fprintf(stderr, "qtmesh mesh: warning: %.*s\n", (int)n, s);
            s += n + (e ? 1 : 0);
        }
    }
    qtm_mesh_info info; /* what was made and the bounds it claims */
    qtm_mesh_get_info(m, &info);
    if (stats) {
        qtm_check_report rep;
        qtm_check_report_init(&rep);
        st = qtm_check_mesh(ctx, m, in, &rep);
        if (st) {
            rc = cli_fail(&c, cli_exit_code(st), "checking the mesh: %s", qtm_context_message(ctx));
            goto done;
        }
        const int tets = qtm_mesh_dim(m) == 3;
        if (tets) {
            cli_print_tet_report(stdout, &rep, json, out);
            if (!json) {
                char buf[256];
                cli_info_text_tets(buf, sizeof buf, &info);
                printf("construction: %s: %s\n", buf, cli_info_holds_tets(&info, &rep) ? "hold" : "NOT MET");
            }
        } else {
            cli_print_report(stdout, &rep, QTM_REQUIRE_NONE, json, out, &info);
        }
        if (!rep.valid || rep.num_missing_input ||
            !(tets ? cli_info_holds_tets(&info, &rep) : cli_info_holds(&info, &rep.quality))) {
            fprintf(stderr, "qtmesh mesh: internal error: the generated mesh fails the check "
                            "(not written); please report this with the input\n");
            rc = EXIT_LIMIT;
            goto done;
        }
    }
    double t3 = now();
    st = qtm_path_has_extension(out, ".svg") ? qtm_write_svg(ctx, m, out, (qtm_svg_view)svg_view)
                                     : qtm_write_mesh(ctx, m, out);
    if (ps.shown)
        fputs("\r\033[K", stderr);
    if (cli_interrupted()) {
        rc = cli_fail(&c, 128 + cli_interrupted(), "interrupted (no output written)");
        goto done;
    }
    if (st) {
        rc = cli_fail(&c, cli_exit_code(st), "%s", qtm_context_message(ctx));
        goto done;
    }
    double t4 = now();
    if (json && !stats) {
        fputs("{\"input\": ", stdout);
        cli_json_string(stdout, in_path);
        fputs(", \"output\": ", stdout);
        cli_json_string(stdout, out);
        printf(", \"input_points\": %zu, \"vertices\": %zu, \"%s\": %zu, "
               "\"duplicates_merged\": %zu, \"seconds_read\": %.3f, \"seconds_mesh\": %.3f, "
               "\"seconds_write\": %.3f, \"construction\": ",
               qtm_input_num_points(in), qtm_mesh_num_vertices(m),
               qtm_mesh_dim(m) == 3 ? "tetrahedra" : "triangles", qtm_mesh_num_elements(m),
               qtm_mesh_num_duplicates_merged(m), t1 - t0, t2 - t1, t4 - t3);
        cli_info_json(stdout, &info);
        fputs(", \"size_field\": ", stdout);
        if (size_path)
            cli_json_string(stdout, size_path);
        else
            fputs("null", stdout);
        fputs("}\n", stdout);
    }
    else if (!quiet) {
        char buf[256];
        const int tets = qtm_mesh_dim(m) == 3;
        if (tets)
            cli_info_text_tets(buf, sizeof buf, &info);
        else
            cli_info_text(buf, sizeof buf, &info);
        fprintf(stderr, "qtmesh mesh: %s: %zu points -> %zu vertices, %zu %s; %s%s%s "
                        "(read %.2fs, mesh %.2fs, write %.2fs)\n", out, qtm_input_num_points(in),
                qtm_mesh_num_vertices(m), qtm_mesh_num_elements(m), tets ? "tetrahedra" : "triangles", buf,
                size_path ? "; size field " : "", size_path ? size_path : "", t1 - t0, t2 - t1, t4 - t3);
    }
done:
    qtm_mesh_free(m);
    qtm_input_free(in);
    qtm_size_field_free(field);
    qtm_context_free(ctx);
    return rc;
}

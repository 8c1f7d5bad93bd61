/* qtmesh: command-line front end of libqtmesh. Subcommands live in cli_*.c. */
#include "cli.h"
#include <signal.h>
#include <string.h>

static void main_help(FILE *f)
{
    fputs("Usage: qtmesh COMMAND [options]\n"
          "Quadtree meshes with proven quality (Bern, Eppstein, Gilbert 1994).\n"
          "\n"
          "Commands:\n"
          "  mesh INPUT -o OUTPUT   mesh a .node point set or .poly graph\n"
          "  check MESH             check validity and quality of a mesh (exit 1 if invalid)\n"
          "  stats MESH             the same report, exit 0 whenever the mesh is readable\n"
          "  convert MESH OUTPUT    convert between mesh formats\n"
          "\n"
          "  qtmesh COMMAND --help  options of a command\n"
          "  qtmesh --version       print the version\n"
          "Formats: .node/.ele (Triangle), .poly (input), .msh (Gmsh 4.1 ASCII), .vtu (VTK\n"
          "XML); output only: .vtk (legacy VTK), .mesh (MEDIT), .off, .svg (picture).\n",
          f);
}

int main(int argc, char **argv)
{
    /* A file-size limit (ulimit -f) or a closed pipe must not kill the tool between a
     * temporary's creation and its removal: ignored, they make write() fail (EFBIG,
     * EPIPE), reported as an error with no temporary left. */
    signal(SIGXFSZ, SIG_IGN);
    signal(SIGPIPE, SIG_IGN);
    if (argc < 2) {
        main_help(stderr);
        return EXIT_USAGE;
    }
    const char *cmd = argv[1];
    if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0 || strcmp(cmd, "help") == 0) {
        main_help(stdout);
        return EXIT_OK;
    }
    if (strcmp(cmd, "--version") == 0) {
        printf("qtmesh %s\n", qtm_version());
        return EXIT_OK;
    }
    if (strcmp(cmd, "mesh") == 0)
        return cli_mesh(argc - 2, argv + 2);
    if (strcmp(cmd, "check") == 0)
        return cli_check(argc - 2, argv + 2);
    if (strcmp(cmd, "stats") == 0)
        return cli_stats(argc - 2, argv + 2);
    if (strcmp(cmd, "convert") == 0)
        return cli_convert(argc - 2, argv + 2);
    static const char *const commands[] = {"mesh", "check", "stats", "convert", "help", NULL};
    char hint[128];
    cli_suggest(cmd, strlen(cmd), commands, "", hint, sizeof hint);
    if (cmd[0] == '-') /* options before the command, e.g. Triangle's "-pq in.poly" */
        fprintf(stderr, "qtmesh: '%s': the command comes first: qtmesh mesh INPUT -o OUTPUT "
                        "[options]\n", cmd);
    else
        fprintf(stderr, "qtmesh: unknown command '%s'%s\n", cmd, hint);
    fputs("Try 'qtmesh --help'.\n", stderr);
    return EXIT_USAGE;
}

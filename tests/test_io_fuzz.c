/* Seeded mutation fuzzing of the readers: random byte edits of valid .node, .ele and
 * .msh files must either read successfully (and then check without crashing) or fail
 * with QTM_ERR_INPUT / QTM_ERR_LIMIT and a "FILE:LINE: " message. Run it under
 * ASan/UBSan (cmake -DQTM_SANITIZE=ON) to catch memory errors. */
#include "check/mesh_check.h"
#include "io/mesh_reader.h"
#include "io/mesh_writer.h"
#include "io/node_reader.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static uint64_t state = 12345;
static uint64_t rnd(void)
{
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
}

static const char node_txt[] = "# square\n5 2 1 1\n1 0 0 0.5 1\n2 1 0 0.5 1\n3 1 1 0.5 1\n"
                               "4 0 1 0.5 1\n5 0.5 0.5 2 0\n";
static const char ele_txt[] = "4 3 1\n1 1 2 5 1\n2 2 3 5 1\n3 3 4 5 2\n4 4 1 5 2\n";
static const char msh_txt[] =
    "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n2 1 \"a\"\n$EndPhysicalNames\n"
    "$Entities\n1 0 1 0\n1 0 0 0 0 0 0\n1 0 0 0 1 1 0 1 1 0\n$EndEntities\n"
    "$Nodes\n2 5 1 5\n0 1 0 1\n1\n0 0 0\n2 1 0 4\n2\n3\n4\n5\n1 0 0\n1 1 0\n0 1 0\n"
    "0.5 0.5 0\n$EndNodes\n$Elements\n2 5 1 5\n0 1 15 1\n1 1\n2 1 2 4\n2 1 2 5\n3 2 3 5\n"
    "4 3 4 5\n5 4 1 5\n$EndElements\n";

static const char msh22_txt[] =
    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n5\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n"
    "9 0.5 0.5 0\n$EndNodes\n$Elements\n5\n1 15 2 0 1 1\n2 2 2 3 1 1 2 9\n3 2 2 3 1 2 3 9\n"
    "4 2 2 4 1 3 4 9\n5 2 0 4 1 9\n$EndElements\n";

static size_t mutate(char *buf, size_t n, size_t cap)
{
    static const char alphabet[] = "0123456789 .-+eE#\n\tx$9";
    int edits = 1 + (int)(rnd() % 4);
    for (int k = 0; k < edits; k++) {
        size_t pos = n ? (size_t)(rnd() % n) : 0;
        switch (rnd() % 6) {
        case 0: /* replace */
            if (n) buf[pos] = alphabet[rnd() % (sizeof alphabet - 1)];
            break;
        case 1: /* delete */
            if (n) { memmove(buf + pos, buf + pos + 1, n - pos - 1); n--; }
            break;
        case 2: /* insert */
            if (n + 1 < cap) {
                memmove(buf + pos + 1, buf + pos, n - pos);
                buf[pos] = alphabet[rnd() % (sizeof alphabet - 1)];
                n++;
            }
            break;
        case 3: /* truncate */
            n = pos;
            break;
        case 4: /* big number */
            if (n + 24 < cap) {
                const char *big = rnd() % 2 ? "99999999999999999999" : "4294967295";
                size_t l = strlen(big);
                memmove(buf + pos + l, buf + pos, n - pos);
                memcpy(buf + pos, big, l);
                n += l;
            }
            break;
        default: /* duplicate a line */
            {
                size_t s = pos;
                while (s > 0 && buf[s - 1] != '\n') s--;
                size_t e = pos;
                while (e < n && buf[e] != '\n') e++;
                size_t l = e - s + (e < n);
                if (n + l < cap) {
                    memmove(buf + s + l, buf + s, n - s);
                    n += l;
                }
            }
        }
    }
    return n;
}

static int write_file(const char *path, const char *buf, size_t n)
{
    FILE *f = fopen(path, "wb");
    if (!f) return -1;
    fwrite(buf, 1, n, f);
    return fclose(f);
}

static int msg_ok(const char *msg, const char *path)
{
    size_t l = strlen(path);
    if (strncmp(msg, path, l) != 0 || msg[l] != ':')
        return 0;
    const char *p = msg + l + 1;
    if (*p < '0' || *p > '9')
        return 0;
    while (*p >= '0' && *p <= '9') p++;
    return p[0] == ':' && p[1] == ' ';
}

int main(void)
{
    char dir[] = "/tmp/qtm_fuzz_XXXXXX";
    if (!mkdtemp(dir))
        return 3;
    char node[256], ele[256], msh[256];
    snprintf(node, sizeof node, "%s/f.node", dir);
    snprintf(ele, sizeof ele, "%s/f.ele", dir);
    snprintf(msh, sizeof msh, "%s/f.msh", dir);
    qtm_context *ctx = qtm_context_new();
    int failures = 0, ok_reads = 0, rejects = 0;
    char buf[4096];
    for (int it = 0; it < 8000; it++) {
        int which = it % 4;
        const char *src = which == 0   ? node_txt
                          : which == 1 ? ele_txt
                          : which == 2 ? msh_txt
                                       : msh22_txt;
        size_t n = strlen(src);
        memcpy(buf, src, n);
        n = mutate(buf, n, sizeof buf);
        qtm_status st;
        const char *path;
        qtm_mesh *m = NULL;
        if (which == 0) {
            write_file(node, buf, n);
            qtm_input *in = NULL;
            st = qtm_io_read_node(ctx, node, &in);
            qtm_input_free(in);
            path = node;
        } else if (which == 1) {
            write_file(node, node_txt, strlen(node_txt));
            write_file(ele, buf, n);
            st = qtm_io_read_mesh(ctx, ele, &m);
            path = ele;
        } else {
            write_file(msh, buf, n);
            st = qtm_io_read_mesh(ctx, msh, &m);
            path = msh;
        }
        if (st == QTM_OK) {
            ok_reads++;
            if (m && m->dim == 2) {
                qtm_check_report rep;
                if (qtm_check_mesh_points(ctx, m, NULL, 0, &rep) != QTM_OK) {
                    fprintf(stderr, "iteration %d: check failed: %s\n", it, qtm_context_message(ctx));
                    failures++;
                }
            }
        } else {
            rejects++;
            const char *msg = qtm_context_message(ctx);
            if ((st != QTM_ERR_INPUT && st != QTM_ERR_LIMIT) ||
                (!msg_ok(msg, path) && !(which == 1 && msg_ok(msg, node)))) {
                fprintf(stderr, "iteration %d: status %d, message '%s'\n---\n%.*s---\n", it,
                        (int)st, msg, (int)n, buf);
                failures++;
            }
        }
        qtm_mesh_free(m);
    }
    qtm_context_free(ctx);
    unlink(node);
    unlink(ele);
    unlink(msh);
    rmdir(dir);
    printf("test_io_fuzz: %d reads ok, %d rejected, %d bad outcomes\n", ok_reads, rejects, failures);
    return failures || ok_reads < 100 || rejects < 1000 ? 1 : 0;
}

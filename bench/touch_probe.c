/* touch_probe: what the kernel charges for fresh memory on this machine.
 *
 *   touch_probe GIB
 *
 * Allocates GIB blocks of 1 GiB one after the other, writes every byte of each, and
 * prints the system CPU time each block cost (the page faults and the zeroing of the
 * new pages) and the user time of the writes.  On bare metal every block costs about
 * the same; on a virtual machine whose host backs guest memory lazily, blocks beyond
 * the memory the guest has touched recently can cost several times more, which shows
 * up as system time in any program that makes a mesh that large
 * (bench/guarantee_speed.sh runs this after the meshes, docs/benchmarks-guarantees.md).
 * MIT licence, see LICENSE. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

static void times(double *user, double *sys)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    *user = (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec;
    *sys = (double)ru.ru_stime.tv_sec + 1e-6 * (double)ru.ru_stime.tv_usec;
}

int main(int argc, char **argv)
{
    long gib = argc == 2 ? atol(argv[1]) : 0;
    if (gib < 1 || gib > 1024) {
        fprintf(stderr, "usage: touch_probe GIB (1..1024)\n");
        return 2;
    }
    const size_t chunk = (size_t)1 << 30;
    char **blocks = calloc((size_t)gib, sizeof *blocks);
    if (!blocks)
        return 1;
    printf("{\"blocks\": [");
    for (long i = 0; i < gib; i++) {
        double u0, s0, u1, s1;
        times(&u0, &s0);
        if (!(blocks[i] = malloc(chunk))) {
            fprintf(stderr, "touch_probe: out of memory at block %ld\n", i);
            break;
        }
        memset(blocks[i], (int)(i & 0x7f) + 1, chunk);
        times(&u1, &s1);
        printf("%s{\"gib\": %ld, \"sys_s\": %.3f, \"user_s\": %.3f}", i ? ", " : "", i + 1, s1 - s0, u1 - u0);
        fflush(stdout);
    }
    printf("]}\n");
    for (long i = 0; i < gib; i++)
        free(blocks[i]);
    free(blocks);
    return 0;
}

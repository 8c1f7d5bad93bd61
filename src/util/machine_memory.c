/* The memory the default limits are derived from (machine_memory.h). */
#include "machine_memory.h"
#include <sys/resource.h>
#include <unistd.h>

static double rlimit_bytes(int which, double mem)
{
    struct rlimit r;
    if (getrlimit(which, &r) == 0 && r.rlim_cur != RLIM_INFINITY && (double)r.rlim_cur < mem)
        return (double)r.rlim_cur;
    return mem;
}

double qtm__machine_memory(void)
{
    long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    double mem = pages > 0 && page > 0 ? (double)pages * (double)page : 0x1p34;
    mem = rlimit_bytes(RLIMIT_AS, mem);
    return rlimit_bytes(RLIMIT_DATA, mem);
}

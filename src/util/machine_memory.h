/* How much memory this process may use: the smaller of the machine's physical memory
 * and the address-space / data-segment limits (ulimit -v, -d), for the default size
 * limits (src/generate.c, src/mesh2d/refine_estimate.c). */
#ifndef QTM_MACHINE_MEMORY_H
#define QTM_MACHINE_MEMORY_H

/* In bytes; 16 GiB when the system does not say. */
double qtm__machine_memory(void);

#endif

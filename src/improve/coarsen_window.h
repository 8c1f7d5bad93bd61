/* Reduction of the newest part of a mesh that is still being made (docs/pslg-speed.md,
 * "Reducing while emitting"). A mesher that emits its triangles block by block hands
 * each block (a window: the triangles t0..ne-1 and the vertices nv0..nv-1 made for
 * them) to qtm_coarsen on its own, so the raw mesh is never held whole and each
 * reduction runs on arrays that fit in cache. What stays fixed, so that the triangles
 * made before and after the window still fit:
 *  - every vertex made before the window (index < nv0: shared with older triangles),
 *  - every vertex on the window's boundary (shared with later triangles, or on the
 *    domain boundary),
 *  - every end of a segment edge of the window.
 * A vertex not fixed has a closed fan of window triangles around it, so no triangle
 * of a valid mesh made later can have it as a corner: it may be removed or moved.
 * Removed vertices keep their coordinates in m (no triangle uses them; the caller's
 * final qtm_coarsen squeezes them out). Module prefix qtm__cw_. No global state. */
#ifndef QTM_IMPROVE_COARSEN_WINDOW_H
#define QTM_IMPROVE_COARSEN_WINDOW_H
#include "coarsen.h"
#include <pthread.h>

/* One window in flight: its copy as a mesh of its own, local numbering (zero-initialise;
 * qtm__cw_free). The reduction of a copy touches nothing else, so it may run in a
 * second thread while the mesher emits the next window: the result is the same
 * whichever finishes first, since m changes only in qtm__cw_put, called by the owner
 * of m at a fixed point of its own work. */
typedef struct qtm__cw {
    uint32_t *fixed;    /* fixed global vertices of the window, sorted */
    size_t nfixed, fcap;
    uint32_t *loc;      /* window vertex g - nv0 -> local index */
    size_t lcap;
    double *X;          /* local coordinates */
    size_t xcap;
    uint32_t *T;        /* local triangles */
    size_t tcap;
    double *attr;       /* their region attributes (when m has them) */
    size_t acap;
    int32_t *gid;       /* local -> global vertex (as vert_marker: follows compaction) */
    size_t gcap;
    uint32_t *E;        /* local segment edges */
    size_t ecap;
    int32_t *em;
    size_t emcap;
    qtm_mesh sub;       /* the copy (its arrays are the ones above) */
    qtm_coarsen_params p;
    qtm_status st;      /* of the reduction */
    int state;          /* 0 empty, 1 taken, 3 reduced */
    size_t windows, removed; /* statistics over all windows */
    double cpu;         /* their CPU time (development builds, QTM_PSLG_TIMING) */
} qtm__cw;

/* Moves triangles t0..m->ne-1 of m into w (m->ne becomes t0); nv0: the first vertex
 * made for them; seg: their segment edges, 3 entries each (a, b, any), nseg of them.
 * w must be empty. Returns QTM_OK, or QTM_ERR_NOMEM with m unchanged. */
qtm_status qtm__cw_take(qtm__cw *w, qtm_mesh *m, size_t t0, size_t nv0, const uint32_t *seg, size_t nseg);

/* Appends the reduced triangles to m (elements and, when m has them, attributes:
 * the caller reserves room for w->sub.ne more of each) and gives the window's moved
 * vertices their new coordinates; w is empty again. */
void qtm__cw_put(qtm__cw *w, qtm_mesh *m);

/* Drops a window not put, frees the arrays (not while it is being reduced). */
void qtm__cw_free(qtm__cw *w);

/* The windows in flight, oldest first, and the threads that reduce them. The mesher
 * (the owner of m) takes window k, then puts the oldest ones until at most `keep` are
 * out; meanwhile worker threads reduce queued windows, oldest first, and the owner,
 * when the window it must put next is not reduced yet, reduces a queued one itself
 * instead of waiting. Which thread reduces a window never changes its result (a
 * window's reduction reads and writes only its own copy), and the windows are put in
 * order at points fixed by the owner's work, so the mesh is the same for any thread
 * count and any timing. Zero-initialise, then qtm__cwp_init; qtm__cwp_free. */
#define QTM__CWP_SLOTS 4
typedef struct qtm__cwp {
    qtm__cw w[QTM__CWP_SLOTS]; /* window of sequence number q in w[q % QTM__CWP_SLOTS] */
    int st[QTM__CWP_SLOTS];    /* 1 queued, 2 being reduced, 3 reduced (under mu) */
    size_t head, n;            /* oldest window in flight, windows in flight */
    qtm_coarsen_params p;      /* fix_boundary forced on */
    int nworkers;              /* threads wanted besides the owner's */
    int nstarted;              /* started (at the first window) */
    int quit;                  /* the threads stop (under mu) */
    int sync_ok;               /* mu and the conditions are initialised */
    pthread_t *workers;
    pthread_mutex_t mu;
    pthread_cond_t cv_work, cv_done;
    size_t owner_windows;      /* windows the owner reduced itself (statistics) */
    double owner_cpu;          /* their CPU time (QTM_PSLG_TIMING) */
} qtm__cwp;

/* workers: threads besides the caller's (0: the caller reduces every window itself).
 * Returns QTM_OK or QTM_ERR_NOMEM. */
qtm_status qtm__cwp_init(qtm__cwp *q, const qtm_coarsen_params *p, int workers);

/* Takes triangles t0.. of m as the newest window (qtm__cw_take) and queues its
 * reduction; at most QTM__CWP_SLOTS - 1 windows may be in flight before the call. A
 * window with no triangle is not queued. QTM_OK or QTM_ERR_NOMEM (m unchanged). */
qtm_status qtm__cwp_take(qtm__cwp *q, qtm_mesh *m, size_t t0, size_t nv0, const uint32_t *seg, size_t nseg);

/* When more than keep windows are in flight: the oldest, reduced (by the caller if no
 * worker has started it; its status in ->st); else NULL. The caller reserves room,
 * calls qtm__cw_put(w, m) (or drops it) and then qtm__cwp_pop. */
qtm__cw *qtm__cwp_oldest(qtm__cwp *q, size_t keep);
void qtm__cwp_pop(qtm__cwp *q);

/* Drops every window in flight (waits for those being reduced); the threads stay. */
void qtm__cwp_drop(qtm__cwp *q);

/* Drops the windows, stops the threads, frees everything. */
void qtm__cwp_free(qtm__cwp *q);

#endif

/* Window reduction: see coarsen_window.h. */
#include "coarsen_window.h"
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#ifdef QTM_PSLG_TIMING
#include <time.h>
#endif

#define NONE UINT32_MAX

/* Grows *p to at least n elements of size sz (1.5x steps); -1 out of memory. */
static int grow(void **p, size_t *cap, size_t n, size_t sz)
{
    if (n <= *cap)
        return 0;
    size_t c = *cap + *cap / 2;
    if (c < n)
        c = n;
    if (c < 1024)
        c = 1024;
    void *q = realloc(*p, c * sz);
    if (!q)
        return -1;
    *p = q;
    *cap = c;
    return 0;
}

static int cmp_u32(const void *a, const void *b)
{
    uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
    return x < y ? -1 : x > y;
}

static uint32_t find_fixed(const qtm__cw *w, uint32_t g)
{
    size_t lo = 0, hi = w->nfixed;
    while (lo < hi) {
        size_t mid = (lo + hi) / 2;
        if (w->fixed[mid] < g)
            lo = mid + 1;
        else
            hi = mid;
    }
    return (uint32_t)lo; /* g is in the list by construction */
}

static int add_fixed(qtm__cw *w, uint32_t g)
{
    if (grow((void **)&w->fixed, &w->fcap, w->nfixed + 1, sizeof *w->fixed))
        return -1;
    w->fixed[w->nfixed++] = g;
    return 0;
}

qtm_status qtm__cw_take(qtm__cw *w, qtm_mesh *m, size_t t0, size_t nv0, const uint32_t *seg, size_t nseg)
{
    size_t nt = m->ne - t0, nnew = m->nv - nv0;
    memset(&w->sub, 0, sizeof w->sub);
    w->state = 0;
    if (nt == 0 || m->nv >= (size_t)INT32_MAX)
        return QTM_OK; /* nothing taken: m keeps the triangles as they are */
    /* the fixed vertices: older ones the window uses and its segment ends */
    w->nfixed = 0;
    const uint32_t *Tg = m->elems + 3 * t0;
    for (size_t k = 0; k < 3 * nt; k++)
        if (Tg[k] < nv0 && add_fixed(w, Tg[k]))
            return QTM_ERR_NOMEM;
    for (size_t k = 0; k < nseg; k++)
        for (int e = 0; e < 2; e++)
            if (add_fixed(w, seg[3 * k + e]))
                return QTM_ERR_NOMEM;
    qsort(w->fixed, w->nfixed, sizeof *w->fixed, cmp_u32);
    size_t nf = 0;
    for (size_t k = 0; k < w->nfixed; k++)
        if (nf == 0 || w->fixed[nf - 1] != w->fixed[k])
            w->fixed[nf++] = w->fixed[k];
    w->nfixed = nf;
    /* local numbering: the fixed vertices first (qtm_coarsen keeps 0..n_input-1), then
     * the window's own in their order */
    if (grow((void **)&w->loc, &w->lcap, nnew + 1, sizeof *w->loc))
        return QTM_ERR_NOMEM;
    for (size_t g = 0; g < nnew; g++)
        w->loc[g] = NONE;
    for (size_t k = 0; k < nf; k++)
        if (w->fixed[k] >= nv0)
            w->loc[w->fixed[k] - nv0] = (uint32_t)k;
    size_t nl = nf;
    for (size_t g = 0; g < nnew; g++)
        if (w->loc[g] == NONE)
            w->loc[g] = (uint32_t)nl++;
    if (grow((void **)&w->X, &w->xcap, 2 * nl, sizeof *w->X) ||
        grow((void **)&w->gid, &w->gcap, nl, sizeof *w->gid) ||
        grow((void **)&w->T, &w->tcap, 3 * nt, sizeof *w->T) ||
        (m->elem_attr && grow((void **)&w->attr, &w->acap, nt, sizeof *w->attr)) ||
        grow((void **)&w->E, &w->ecap, 2 * nseg + 2, sizeof *w->E) ||
        grow((void **)&w->em, &w->emcap, nseg + 1, sizeof *w->em))
        return QTM_ERR_NOMEM;
    for (size_t k = 0; k < nf; k++)
        w->gid[k] = (int32_t)w->fixed[k];
    for (size_t g = 0; g < nnew; g++)
        w->gid[w->loc[g]] = (int32_t)(nv0 + g);
    for (size_t l = 0; l < nl; l++) {
        w->X[2 * l] = m->coords[2 * (size_t)w->gid[l]];
        w->X[2 * l + 1] = m->coords[2 * (size_t)w->gid[l] + 1];
    }
    for (size_t k = 0; k < 3 * nt; k++)
        w->T[k] = Tg[k] < nv0 ? find_fixed(w, Tg[k]) : w->loc[Tg[k] - nv0];
    if (m->elem_attr)
        memcpy(w->attr, m->elem_attr + t0, nt * sizeof *w->attr);
    for (size_t k = 0; k < nseg; k++) {
        w->E[2 * k] = find_fixed(w, seg[3 * k]);
        w->E[2 * k + 1] = find_fixed(w, seg[3 * k + 1]);
        w->em[k] = 1; /* its ends are fixed: the record is never merged, markers unused */
    }
    qtm_mesh *sub = &w->sub;
    sub->dim = 2;
    sub->npe = 3;
    sub->nv = sub->nv_cap = nl;
    sub->coords = w->X;
    sub->ne = sub->ne_cap = nt;
    sub->elems = w->T;
    sub->elem_attr = m->elem_attr ? w->attr : NULL;
    sub->vert_marker = w->gid;
    sub->nedges = nseg;
    sub->edges = nseg ? w->E : NULL;
    sub->edge_marker = nseg ? w->em : NULL;
    sub->n_input = nf;
    m->ne = t0;
    w->state = 1;
    return QTM_OK;
}

static void run(qtm__cw *w)
{
    /* no context: the window's progress and messages are the mesher's */
#ifdef QTM_PSLG_TIMING
    struct timespec a, b;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &a);
#endif
    qtm_status st = qtm_coarsen(NULL, &w->sub, &w->p, NULL);
#ifdef QTM_PSLG_TIMING
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &b);
    w->cpu += (double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec);
#endif
    w->st = st == QTM_OK || st == QTM_ERR_NOMEM ? st : QTM_ERR_INTERNAL;
    w->state = 3;
}

void qtm__cw_put(qtm__cw *w, qtm_mesh *m)
{
    if (w->st != QTM_OK || w->state != 3) {
        w->state = 0;
        return;
    }
    const qtm_mesh *sub = &w->sub;
    for (size_t k = 0; k < 3 * sub->ne; k++)
        m->elems[3 * m->ne + k] = (uint32_t)w->gid[w->T[k]];
    if (m->elem_attr)
        memcpy(m->elem_attr + m->ne, w->attr, sub->ne * sizeof *w->attr);
    for (size_t l = sub->n_input; l < sub->nv; l++) {
        size_t g = (size_t)w->gid[l];
        m->coords[2 * g] = w->X[2 * l];
        m->coords[2 * g + 1] = w->X[2 * l + 1];
    }
    m->ne += sub->ne;
    w->windows++;
    w->removed += sub->nv_cap - sub->nv;
    w->state = 0;
}

void qtm__cw_free(qtm__cw *w)
{
    if (!w)
        return;
    free(w->fixed);
    free(w->loc);
    free(w->X);
    free(w->T);
    free(w->attr);
    free(w->gid);
    free(w->E);
    free(w->em);
    memset(w, 0, sizeof *w);
}

/* ---- the windows in flight and their threads ------------------------------------ */

/* The oldest queued window in flight (slot index), or -1; under mu. */
static int oldest_queued(const qtm__cwp *q)
{
    for (size_t k = 0; k < q->n; k++) {
        int i = (int)((q->head + k) % QTM__CWP_SLOTS);
        if (q->st[i] == 1)
            return i;
    }
    return -1;
}

/* Reduces slot i, claimed (st 2) under mu by the caller, who holds mu on entry and
 * on return. */
static void reduce_claimed(qtm__cwp *q, int i)
{
    pthread_mutex_unlock(&q->mu);
    run(&q->w[i]);
    pthread_mutex_lock(&q->mu);
    q->st[i] = 3;
    pthread_cond_broadcast(&q->cv_done);
}

static void *worker(void *arg)
{
    qtm__cwp *q = arg;
    pthread_mutex_lock(&q->mu);
    while (!q->quit) {
        int i = oldest_queued(q);
        if (i < 0) {
            pthread_cond_wait(&q->cv_work, &q->mu);
            continue;
        }
        q->st[i] = 2;
        reduce_claimed(q, i);
    }
    pthread_mutex_unlock(&q->mu);
    return NULL;
}

qtm_status qtm__cwp_init(qtm__cwp *q, const qtm_coarsen_params *p, int workers)
{
    q->p = *p;
    q->p.fix_boundary = 1;
    q->nworkers = workers > 0 ? workers : 0;
    if (pthread_mutex_init(&q->mu, NULL))
        return QTM_ERR_NOMEM;
    if (pthread_cond_init(&q->cv_work, NULL)) {
        pthread_mutex_destroy(&q->mu);
        return QTM_ERR_NOMEM;
    }
    if (pthread_cond_init(&q->cv_done, NULL)) {
        pthread_cond_destroy(&q->cv_work);
        pthread_mutex_destroy(&q->mu);
        return QTM_ERR_NOMEM;
    }
    q->sync_ok = 1;
    return QTM_OK;
}

/* The threads, at the first window (a mesh with no window starts none); fewer when
 * they cannot be made: the owner then does their share. */
static void start_workers(qtm__cwp *q)
{
    if (q->workers || q->nworkers == 0)
        return;
    q->workers = malloc((size_t)q->nworkers * sizeof *q->workers);
    if (!q->workers) {
        q->nworkers = 0;
        return;
    }
    while (q->nstarted < q->nworkers && pthread_create(&q->workers[q->nstarted], NULL, worker, q) == 0)
        q->nstarted++;
}

qtm_status qtm__cwp_take(qtm__cwp *q, qtm_mesh *m, size_t t0, size_t nv0, const uint32_t *seg, size_t nseg)
{
    if (q->n >= QTM__CWP_SLOTS)
        return QTM_ERR_INTERNAL; /* the caller puts before it takes more */
    int i = (int)((q->head + q->n) % QTM__CWP_SLOTS);
    /* slot i is out of every thread's sight (not in flight): no lock needed to fill it */
    qtm_status st = qtm__cw_take(&q->w[i], m, t0, nv0, seg, nseg);
    if (st != QTM_OK || q->w[i].state != 1)
        return st;
    q->w[i].p = q->p;
    q->w[i].st = QTM_OK;
    start_workers(q);
    pthread_mutex_lock(&q->mu);
    q->st[i] = 1;
    q->n++;
    pthread_cond_signal(&q->cv_work);
    pthread_mutex_unlock(&q->mu);
    return QTM_OK;
}

qtm__cw *qtm__cwp_oldest(qtm__cwp *q, size_t keep)
{
    if (q->n <= keep)
        return NULL;
    int h = (int)(q->head % QTM__CWP_SLOTS);
    pthread_mutex_lock(&q->mu);
    while (q->st[h] != 3) {
        /* the oldest if queued, else (a worker has it) the next queued one */
        int i = q->st[h] == 1 ? h : oldest_queued(q);
        if (i >= 0) {
            q->st[i] = 2;
            double c0 = q->w[i].cpu;
            reduce_claimed(q, i);
            q->owner_windows++;
            q->owner_cpu += q->w[i].cpu - c0;
        } else {
            pthread_cond_wait(&q->cv_done, &q->mu);
        }
    }
    pthread_mutex_unlock(&q->mu);
    return &q->w[h];
}

void qtm__cwp_pop(qtm__cwp *q)
{
    int h = (int)(q->head % QTM__CWP_SLOTS);
    q->w[h].state = 0;
    pthread_mutex_lock(&q->mu);
    q->st[h] = 0;
    q->head++;
    q->n--;
    pthread_mutex_unlock(&q->mu);
}

void qtm__cwp_drop(qtm__cwp *q)
{
    if (!q->sync_ok)
        return;
    pthread_mutex_lock(&q->mu);
    /* queued ones are taken back from the threads' sight; running ones are waited for */
    for (size_t k = 0; k < q->n; k++) {
        int i = (int)((q->head + k) % QTM__CWP_SLOTS);
        if (q->st[i] == 1)
            q->st[i] = 3;
    }
    for (size_t k = 0; k < q->n; k++) {
        int i = (int)((q->head + k) % QTM__CWP_SLOTS);
        while (q->st[i] == 2)
            pthread_cond_wait(&q->cv_done, &q->mu);
        q->st[i] = 0;
        q->w[i].state = 0;
    }
    q->head = q->n = 0;
    pthread_mutex_unlock(&q->mu);
}

void qtm__cwp_free(qtm__cwp *q)
{
    if (!q)
        return;
    if (q->sync_ok) {
        qtm__cwp_drop(q);
        pthread_mutex_lock(&q->mu);
        q->quit = 1;
        pthread_cond_broadcast(&q->cv_work);
        pthread_mutex_unlock(&q->mu);
        for (int k = 0; k < q->nstarted; k++)
            pthread_join(q->workers[k], NULL);
        pthread_cond_destroy(&q->cv_done);
        pthread_cond_destroy(&q->cv_work);
        pthread_mutex_destroy(&q->mu);
    }
    free(q->workers);
    for (int i = 0; i < QTM__CWP_SLOTS; i++)
        qtm__cw_free(&q->w[i]);
    memset(q, 0, sizeof *q);
}

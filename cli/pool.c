/* The thread pool of the CLI: jobs handed out by index under one lock (cli/pool.h). */
#include "pool.h"

#include <pthread.h>
#include <stdlib.h>

typedef struct pool {
    size_t n, next, done;
    cli_pool_job job;
    cli_pool_tick tick;
    void *ctx;
    int rc;           /* the status of the failed job of lowest index, 0 if none */
    size_t failed;    /* that index */
    pthread_mutex_t mu;
} pool;

typedef struct pool_thread {
    pool *p;
    size_t worker;
} pool_thread;

static void run_jobs(pool *p, size_t worker)
{
    for (;;) {
        pthread_mutex_lock(&p->mu);
        size_t i = p->next < p->n && !p->rc ? p->next++ : p->n;
        pthread_mutex_unlock(&p->mu);
        if (i >= p->n) return;
        int rc = p->job(i, worker, p->ctx);
        pthread_mutex_lock(&p->mu);
        if (rc && (!p->rc || i < p->failed)) { /* the lowest failing index: what one thread would report */
            p->rc = rc;
            p->failed = i;
        }
        p->done++;
        if (p->tick) p->tick(p->done, p->ctx);
        pthread_mutex_unlock(&p->mu);
    }
}

static void *thread_main(void *arg)
{
    pool_thread *t = arg;
    run_jobs(t->p, t->worker);
    return NULL;
}

size_t cli_pool_threads(size_t n, size_t threads)
{
    if (threads < 1) threads = 1;
    if (n > 0 && threads > n) threads = n;
    if (n == 0) threads = 1;
    return threads;
}

int cli_pool_run(size_t n, size_t threads, cli_pool_job job, cli_pool_tick tick, void *ctx, size_t *failed)
{
    pool p = {n, 0, 0, job, tick, ctx, 0, 0, PTHREAD_MUTEX_INITIALIZER};
    size_t nt = cli_pool_threads(n, threads), started = 0;
    pthread_t *th = NULL;
    pool_thread *arg = NULL;
    if (nt > 1) {
        th = malloc((nt - 1) * sizeof *th);
        arg = malloc((nt - 1) * sizeof *arg);
        if (!th || !arg) { /* no room for threads: the calling thread runs every job */
            free(th);
            free(arg);
            th = NULL;
            arg = NULL;
            nt = 1;
        }
    }
    for (size_t i = 0; i + 1 < nt; i++) {
        arg[started].p = &p;
        arg[started].worker = started + 1;
        if (pthread_create(&th[started], NULL, thread_main, &arg[started]) == 0) started++;
    }
    run_jobs(&p, 0);
    for (size_t i = 0; i < started; i++) pthread_join(th[i], NULL);
    pthread_mutex_destroy(&p.mu);
    free(th);
    free(arg);
    if (p.rc && failed) *failed = p.failed;
    return p.rc;
}

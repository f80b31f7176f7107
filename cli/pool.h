/* The thread pool of the CLI (docs/architecture.md, threads): run n jobs on T threads. A job is an index
 * 0..n-1 and a context pointer; it writes its result by index, so the output is the same whatever T. */
#ifndef FAIRWAY_CLI_POOL_H
#define FAIRWAY_CLI_POOL_H

#include <stddef.h>

/* One job: index 0..n-1; worker 0..T-1 names the thread that runs it (for per-thread state such as a
 * cache, indexed by worker). Returns 0, or a nonzero status that stops the pool. */
typedef int (*cli_pool_job)(size_t index, size_t worker, void *ctx);
/* Called after each finished job with the number finished so far, one call at a time (optional). */
typedef void (*cli_pool_tick)(size_t done, void *ctx);

/* The number of threads cli_pool_run uses for n jobs: threads clamped to 1..n (1 when n is 0). */
size_t cli_pool_threads(size_t n, size_t threads);

/* Run jobs 0..n-1 on cli_pool_threads(n, threads) threads, the calling thread being worker 0 (a thread
 * that cannot be started leaves its share to the others). Jobs are handed out in index order; after a
 * failure no job is started. Returns 0 when every job returned 0; else the status of the failed job of
 * lowest index (*failed, if not NULL, is that index): every job below it had been started and ran to its
 * end, so this is the failure one thread would report, whatever the thread count. */
int cli_pool_run(size_t n, size_t threads, cli_pool_job job, cli_pool_tick tick, void *ctx, size_t *failed);

#endif

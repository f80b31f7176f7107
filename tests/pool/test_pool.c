/*
 * Tests of the CLI's thread pool (cli/pool.h), with Check. The expected values are what one
 * thread does, written out by hand: every job runs exactly once, results land at their
 * index, and after failures the pool reports the failed job of lowest index, whatever the
 * thread count and however the jobs' durations interleave (the first failing job is made slow, so that
 * a pool that reported the first failure in time would name a later job).
 */
#include <check.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <time.h>

#include "pool.h"

enum { NJOB = 200 };

typedef struct ctx {
    atomic_int runs[NJOB];   /* how often each job ran */
    double out[NJOB];        /* its result, by index */
    size_t fail_from;        /* jobs >= fail_from fail with status 7 + index % 3 ... */
    size_t fail_every;       /* ... when index % fail_every == 0 (0: no job fails) */
    atomic_size_t ticks, last_tick;
    size_t max_worker;
    atomic_size_t worker_seen[64];
} ctx;

/* A job that takes a little time that varies with the index, so that threads interleave. */
static int job(size_t i, size_t worker, void *arg)
{
    ctx *c = arg;
    atomic_fetch_add(&c->runs[i], 1);
    if (worker < 64) atomic_store(&c->worker_seen[worker], 1);
    /* the first failing job is slow, so that with several threads a later failure comes first in time */
    struct timespec ts = {0, c->fail_every && i == c->fail_from ? 5000000L : (long)((NJOB - i) % 7) * 20000L};
    nanosleep(&ts, NULL);
    c->out[i] = 0.5 * (double)i * (double)i;
    if (c->fail_every && i >= c->fail_from && i % c->fail_every == 0) return 7 + (int)(i % 3);
    return 0;
}

static void tick(size_t done, void *arg)
{
    ctx *c = arg;
    atomic_fetch_add(&c->ticks, 1);
    atomic_store(&c->last_tick, done);
}

static ctx *ctx_new(size_t fail_from, size_t fail_every)
{
    ctx *c = calloc(1, sizeof *c);
    ck_assert_ptr_nonnull(c);
    c->fail_from = fail_from;
    c->fail_every = fail_every;
    return c;
}

START_TEST(test_threads_clamped)
{
    ck_assert_uint_eq(cli_pool_threads(10, 0), 1);
    ck_assert_uint_eq(cli_pool_threads(10, 4), 4);
    ck_assert_uint_eq(cli_pool_threads(3, 64), 3);
    ck_assert_uint_eq(cli_pool_threads(0, 8), 1);
}
END_TEST

/* Every job once, results by index, one tick per job ending at NJOB, no worker index beyond T - 1. */
START_TEST(test_every_job_once)
{
    static const size_t threads[] = {1, 2, 3, 8, 300};
    for (size_t t = 0; t < sizeof threads / sizeof threads[0]; t++) {
        ctx *c = ctx_new(0, 0);
        size_t failed = 12345;
        ck_assert_int_eq(cli_pool_run(NJOB, threads[t], job, tick, c, &failed), 0);
        ck_assert_uint_eq(failed, 12345); /* untouched on success */
        for (size_t i = 0; i < NJOB; i++) {
            ck_assert_int_eq(atomic_load(&c->runs[i]), 1);
            ck_assert(c->out[i] == 0.5 * (double)i * (double)i);
        }
        ck_assert_uint_eq(atomic_load(&c->ticks), NJOB);
        ck_assert_uint_eq(atomic_load(&c->last_tick), NJOB);
        size_t nt = cli_pool_threads(NJOB, threads[t]);
        for (size_t w = nt; w < 64; w++) ck_assert_int_eq(atomic_load(&c->worker_seen[w]), 0);
        free(c);
    }
}
END_TEST

/* Several jobs fail: the report is the lowest failing index and its status, as with one thread; no job
 * runs twice; every job below the reported one ran. */
START_TEST(test_lowest_failure_reported)
{
    static const size_t threads[] = {1, 2, 4, 8};
    for (int rep = 0; rep < 20; rep++)
        for (size_t t = 0; t < sizeof threads / sizeof threads[0]; t++) {
            ctx *c = ctx_new(60, 5); /* jobs 60, 65, 70, ... fail; the first is 60, status 7 + 0 */
            size_t failed = 0;
            int rc = cli_pool_run(NJOB, threads[t], job, NULL, c, &failed);
            ck_assert_int_eq(rc, 7);
            ck_assert_uint_eq(failed, 60);
            for (size_t i = 0; i < NJOB; i++) ck_assert_int_le(atomic_load(&c->runs[i]), 1);
            for (size_t i = 0; i <= 60; i++) ck_assert_int_eq(atomic_load(&c->runs[i]), 1);
            free(c);
        }
}
END_TEST

START_TEST(test_no_jobs)
{
    ctx *c = ctx_new(0, 0);
    ck_assert_int_eq(cli_pool_run(0, 4, job, tick, c, NULL), 0);
    ck_assert_uint_eq(atomic_load(&c->ticks), 0);
    free(c);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("pool");
    TCase *tc = tcase_create("pool");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_threads_clamped);
    tcase_add_test(tc, test_every_job_once);
    tcase_add_test(tc, test_lowest_failure_reported);
    tcase_add_test(tc, test_no_jobs);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int nf = srunner_ntests_failed(sr);
    srunner_free(sr);
    return nf ? EXIT_FAILURE : EXIT_SUCCESS;
}

/* Benchmark: single-transit risk evaluations per second (thesis Ch. 5; docs/method.md).
 *   (a) closed-form RAO built on 200 frequencies each time:
 *       fw_rao_closed_form_new + fw_transit_new + fw_transit_assess;
 *   (b) one prepared transit reused across sea states: fw_transit_assess only,
 *       Hs and Tz varying (goal: >= 200,000 per second on one core);
 *   (c) one entrance-policy table, 6 Hs x 8 Tz x 1 heading, with the
 *       required-depth and the max-draft searches; (d) the same without
 *       the searches (one prepared transit for the 48 sea states).
 * The 65,000 DWT bulk carrier of thesis Table 5.1 at 10 kn in head seas, one
 * 12 km segment (docs/policy.md). Median of 9 samples of >= 50 ms; prints
 * figures, asserts nothing. Run with `make bench`. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "fairway.h"

#include "bench_util.h"
#include "fairway/policy.h"

#define NW 200
#define SAMPLES 9

static volatile double sink;

static const fw_channel_segment dong_trang = {12000.0, 14.5, 200.0, 5.0, 4.5, FW_CHANNEL_AUTO, "outer channel"};

static fw_transit_case the_case(void)
{
    fw_transit_case c = {0};
    fw_ship_init(&c.ship);
    c.ship.lpp_m = 274.0;
    c.ship.beam_m = 32.0;
    c.ship.draft_m = 13.0;
    c.ship.block_coefficient = 0.8142;
    c.channel.segments = &dong_trang;
    c.channel.count = 1;
    c.water_level_m = 2.3;
    c.speed_m_s = 10.0 * FW_KNOT_M_S;
    c.heading_rad = FW_PI;
    return c;
}

/* 16 sea states cycled through by (a) and (b). */
static fw_spectrum seas[16];

static void make_seas(void)
{
    for (int i = 0; i < 16; i++) {
        fw_sea_params p = {FW_SPECTRUM_PM_MODIFIED, 0.5 + 0.25 * (i % 8), 6.0 + 0.5 * i, 0.0, 0.0};
        if (fw_spectrum_init(&seas[i], &p, NULL)) {
            fprintf(stderr, "bench_transit: bad sea state %d\n", i);
            exit(1);
        }
    }
}

/* Median seconds per call of one of the three jobs. */
enum { JOB_BUILD, JOB_REUSE, JOB_REUSE_NOEXT, JOB_POLICY, JOB_TABLE };

static double bench(int job, const fw_transit_case *c, const double *w, fw_transit *prepared)
{
    static const double hs[] = {0.5, 1.0, 1.5, 2.0, 2.5, 3.0};
    static const double tz[] = {6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0};
    fw_policy_grid g = {0};
    g.hs_m = hs;
    g.n_hs = 6;
    g.tz_s = tz;
    g.n_tz = 8;
    g.draft_min_m = 8.0;
    g.draft_max_m = 18.0;
    if (job == JOB_TABLE) g.what = FW_POLICY_NO_SEARCH;
    fw_policy_cell cells[48];
    fw_closed_form_ship cs = {c->ship.lpp_m, c->ship.beam_m, c->ship.draft_m, c->ship.block_coefficient, 0.0};
    double t[SAMPLES];
    unsigned k = 0;
    for (int s = 0; s < SAMPLES; s++) {
        long reps = 0;
        double t0 = bench_now(), t1;
        int batch = (job == JOB_REUSE || job == JOB_REUSE_NOEXT) ? 1000 : job == JOB_BUILD ? 20 : job == JOB_TABLE ? 10 : 1;
        do {
            for (int r = 0; r < batch; r++, k++) {
                fw_transit_result res;
                fw_error e = {0};
                int rc = 0;
                if (job == JOB_REUSE) {
                    rc = fw_transit_assess(prepared, &seas[k % 16], 3e-5, &res, NULL, &e);
                    sink += res.p_touch;
                } else if (job == JOB_REUSE_NOEXT) {
                    rc = fw_transit_assess_ex(prepared, &seas[k % 16], 3e-5, FW_TRANSIT_NO_EXTREME, &res, NULL, &e);
                    sink += res.p_touch;
                } else if (job == JOB_BUILD) {
                    fw_rao_source *src = fw_rao_closed_form_new(&cs, &e);
                    fw_transit *tr = src ? fw_transit_new(c, src, w, NW, &e) : NULL;
                    rc = tr ? fw_transit_assess(tr, &seas[k % 16], 3e-5, &res, NULL, &e) : 1;
                    if (!rc) sink += res.p_touch;
                    fw_transit_free(tr);
                    fw_rao_source_free(src);
                } else {
                    rc = fw_policy_compute(c, fw_rao_factory_closed_form, NULL, &g, 3e-5, w, NW, cells, &e);
                    sink += cells[47].beta_m;
                }
                if (rc) {
                    fprintf(stderr, "bench_transit: %s: %s\n", e.field, e.message);
                    exit(1);
                }
            }
            reps += batch;
            t1 = bench_now();
        } while (t1 - t0 < 0.05);
        t[s] = (t1 - t0) / reps;
    }
    qsort(t, SAMPLES, sizeof t[0], bench_cmp_double);
    return t[SAMPLES / 2];
}

int main(void)
{
    double w[NW];
    fw_grid_uniform(0.05, 2.5, NW, w, NULL);
    make_seas();
    fw_transit_case c = the_case();
    fw_error e = {0};
    fw_rao_source *src = fw_rao_factory_closed_form(&c.ship, NULL, &e);
    fw_transit *prepared = src ? fw_transit_new(&c, src, w, NW, &e) : NULL;
    if (!prepared) {
        fprintf(stderr, "bench_transit: %s: %s\n", e.field, e.message);
        return 1;
    }
    printf("single-transit risk, 65,000 DWT bulk carrier, 10 kn, head seas, 1 segment, %d frequencies\n", NW);
    printf("(median of %d samples of >= 50 ms, one core)\n", SAMPLES);
    printf("%-58s %12s %14s\n", "case", "time [us]", "per second");
    double ta = bench(JOB_BUILD, &c, w, NULL);
    printf("%-58s %12.2f %14.0f\n", "(a) closed-form RAO + fw_transit_new + fw_transit_assess", 1e6 * ta, 1.0 / ta);
    double tb = bench(JOB_REUSE, &c, w, prepared);
    printf("%-58s %12.2f %14.0f\n", "(b) fw_transit_assess on a prepared transit (goal 200000)", 1e6 * tb, 1.0 / tb);
    double tb2 = bench(JOB_REUSE_NOEXT, &c, w, prepared);
    printf("%-58s %12.2f %14.0f\n", "(b') the same without the extreme value (policy, simulation)", 1e6 * tb2, 1.0 / tb2);
    double tc = bench(JOB_POLICY, &c, w, NULL);
    printf("%-58s %12.2f %14.1f\n", "(c) policy table 6 Hs x 8 Tz x 1 heading, depth + draft", 1e6 * tc, 1.0 / tc);
    printf("    per cell %.1f us\n", 1e6 * tc / 48.0);
    double td = bench(JOB_TABLE, &c, w, NULL);
    printf("%-58s %12.2f %14.1f\n", "(d) the same table without the searches", 1e6 * td, 1.0 / td);
    fw_transit_free(prepared);
    fw_rao_source_free(src);
    return 0;
}

/* Benchmark: one full set of strip-theory transfer functions (docs/strip_theory.md).
 * The S175 (fixtures/hull/s175_offsets.csv resampled to 31 stations, VERES
 * mass properties), 40 frequencies 0.2-1.6 rad/s, 3 headings (180, 150,
 * 120 deg), one speed (10 kn), one depth (h/T = 1.3): 3,720 section solves
 * per set, on one core (the library is single-threaded). Median of 3 sets
 * with the default 24 panels per half section (goal < 2 s), and one set with
 * 12 panels; then the strip factory's cache (a second call at the same
 * draft, as a policy search or a simulation makes it). Run from the repo
 * root with `make bench`; prints figures, asserts nothing. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "fairway.h"
#include "fairway/hull.h"
#include "fairway/strip.h"

#include "bench_util.h"

#define NW 40
#define SAMPLES 3

static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap);
    for (;;) {
        if (!buf) { fclose(f); return NULL; }
        n += fread(buf + n, 1, cap - n, f);
        if (n < cap) break;
        cap *= 2;
        char *b2 = realloc(buf, cap);
        if (!b2) { free(buf); fclose(f); return NULL; }
        buf = b2;
    }
    fclose(f);
    *len = n;
    return buf;
}

static double one_set(const fw_strip_ship *s, const fw_strip_grid *g)
{
    fw_rao_table *t = NULL;
    fw_error e = {0};
    double t0 = bench_now();
    if (fw_strip_compute(s, g, &t, NULL, NULL, &e)) {
        fprintf(stderr, "bench_strip: %s: %s\n", e.field, e.message);
        exit(1);
    }
    double dt = bench_now() - t0;
    fw_rao_table_free(t);
    return dt;
}

int main(void)
{
    size_t len = 0;
    char *text = slurp("fixtures/hull/s175_offsets.csv", &len);
    if (!text) { fprintf(stderr, "bench_strip: cannot read fixtures/hull/s175_offsets.csv (run from the repo root)\n"); return 1; }
    fw_error e = {0};
    fw_hull *h0 = fw_hull_from_csv(text, len, 175.0, &e);
    free(text);
    fw_hull *h = h0 ? fw_hull_resample(h0, 31, &e) : NULL;
    if (!h) { fprintf(stderr, "bench_strip: hull: %s\n", e.message); return 1; }
    fw_strip_ship s;
    fw_strip_ship_init(&s, h, 9.5);
    s.lcg_m = 84.95 - 87.5;
    s.vcg_m = 9.55;
    s.kyy_m = 42.0;
    double w[NW], sp = 10.0 * FW_KNOT_M_S, hd[3] = {120.0 * FW_PI / 180.0, 150.0 * FW_PI / 180.0, FW_PI}, dp = 1.3 * 9.5;
    for (int i = 0; i < NW; i++) w[i] = 0.2 + 1.4 * i / (NW - 1.0);
    fw_strip_grid g = {&sp, 1, hd, 3, w, NW, &dp, 1};
    const double solves = 31.0 * NW * 3.0;
    double t[SAMPLES];
    for (int i = 0; i < SAMPLES; i++) t[i] = one_set(&s, &g);
    qsort(t, SAMPLES, sizeof t[0], bench_cmp_double);
    printf("strip: S175, 31 stations x %d frequencies x 3 headings, 1 speed, h/T = 1.3, 24 panels: median %.3f s per set "
           "(%.2f ms per section solve; goal < 2 s)\n", NW, t[SAMPLES / 2], 1e3 * t[SAMPLES / 2] / solves);
    s.n_panels = 12;
    double t12 = one_set(&s, &g);
    printf("strip: the same with 12 panels per half section: %.3f s per set (%.2f ms per solve)\n", t12, 1e3 * t12 / solves);
    s.n_panels = 0;
    fw_strip_factory *f = fw_strip_factory_new(&s, &g, 0, &e);
    fw_ship ship;
    fw_ship_init(&ship);
    ship.lpp_m = 175.0;
    ship.beam_m = 25.4;
    ship.draft_m = 9.5;
    ship.block_coefficient = 0.57;
    double t0 = bench_now();
    fw_rao_source *a = f ? fw_rao_factory_strip(&ship, f, &e) : NULL;
    double t1 = bench_now();
    fw_rao_source *b = a ? fw_rao_factory_strip(&ship, f, &e) : NULL;
    double t2 = bench_now();
    if (!b) { fprintf(stderr, "bench_strip: factory: %s\n", e.message); return 1; }
    printf("strip factory: first call %.3f s (computes), second call at the same draft %.1f us (cached; %zu table computed)\n",
           t1 - t0, 1e6 * (t2 - t1), fw_strip_factory_computed(f));
    fw_rao_source_free(a);
    fw_rao_source_free(b);
    fw_strip_factory_free(f);
    fw_hull_free(h);
    fw_hull_free(h0);
    return 0;
}

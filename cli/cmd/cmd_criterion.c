/* fairway criterion — Poisson safety criteria: lifetime probability <-> per-transit probability (Eq. 2.6, Table 2.7). */
#include <math.h>
#include <string.h>

#include "fairway/criteria.h"
#include "cli.h"

static const char criterion_help[] =
    "usage: fairway criterion --probability P --years N --transits-per-year n [--events K]\n"
    "       fairway criterion --per-transit p --years N --transits-per-year n [--events K]\n"
    "       fairway criterion --intensity L --years N --transits-per-year n [--events K]\n"
    "                         [--exactly] [--format json|table] [-o FILE]\n"
    "\n"
    "Convert a safety criterion (thesis Eq. 2.6, Table 2.7). The number of events\n"
    "(bottom touches) in N years is Poisson with intensity L, the expected number of\n"
    "events in the N years. \"Probability P of at least K events in N years\" gives L\n"
    "(K = 1: L = -ln(1 - P); otherwise the Poisson tail is solved for L), the\n"
    "per-transit probability L / (N n), the annual rate L / N and the return period\n"
    "N / L years. --per-transit and --intensity go the other way.\n"
    "Example (Table 2.7 case 4): --probability 0.1 --years 25 --transits-per-year 250\n"
    "gives L = 0.1054 and 1.686e-05 per transit.\n"
    "\n"
    "options:\n"
    "  --probability P        lifetime probability, 0 < P < 1\n"
    "  --per-transit p        per-transit probability, 0 < p < 1\n"
    "  --intensity L          expected number of events in the N years, L > 0\n"
    "  --years N              period in years, N > 0 (required)\n"
    "  --transits-per-year n  transits a year, n > 0 (required)\n"
    "  --events K             at least K events (default 1)\n"
    "  --exactly              exactly K events instead of at least K\n"
    "  --format F             json (default) or table (aligned text)\n"
    "  -o FILE                write to FILE (atomically) instead of stdout\n"
    "  -h, --help             this help\n";

static const char *option_of(const char *field)
{
    if (strcmp(field, "probability") == 0) return "--probability";
    if (strcmp(field, "per_transit") == 0) return "--per-transit";
    if (strcmp(field, "intensity") == 0) return "--intensity";
    if (strcmp(field, "years") == 0) return "--years";
    if (strcmp(field, "transits_per_year") == 0) return "--transits-per-year";
    if (strcmp(field, "events") == 0) return "--events";
    return "criterion";
}

int cmd_criterion(int argc, char **argv)
{
    const char *out = NULL;
    int json = 1, exactly = 0, given = -1; /* 0 probability, 1 per-transit, 2 intensity */
    double value = 0.0, years = 0.0, n = 0.0;
    size_t k = 1;
    int have_years = 0, have_n = 0;
    static const char *const given_opt[3] = {"--probability", "--per-transit", "--intensity"};
    static const char *const given_name[3] = {"probability", "per_transit", "intensity"};
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = (i + 1 < argc) ? argv[i + 1] : NULL;
        int which = -1;
        if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
            fputs(criterion_help, stdout);
            return EXIT_OK;
        } else if (strcmp(a, "-o") == 0) {
            if (!v) { cli_error("-o: missing file name"); return EXIT_USAGE; }
            out = v; i++;
        } else if (strcmp(a, "--format") == 0) {
            if (!v) { cli_error("--format: missing value (json or table)"); return EXIT_USAGE; }
            if (strcmp(v, "json") == 0) json = 1;
            else if (strcmp(v, "table") == 0) json = 0;
            else { cli_error("--format: unknown format '%s' (expected json or table)", v); return EXIT_USAGE; }
            i++;
        } else if (strcmp(a, "--probability") == 0) which = 0;
        else if (strcmp(a, "--per-transit") == 0) which = 1;
        else if (strcmp(a, "--intensity") == 0) which = 2;
        else if (strcmp(a, "--years") == 0) {
            if (cli_parse_double(a, v, &years)) return EXIT_USAGE;
            have_years = 1; i++;
        } else if (strcmp(a, "--transits-per-year") == 0) {
            if (cli_parse_double(a, v, &n)) return EXIT_USAGE;
            have_n = 1; i++;
        } else if (strcmp(a, "--events") == 0) {
            if (cli_parse_size(a, v, &k)) return EXIT_USAGE;
            if (k < 1 || k > FW_CRIT_MAX_EVENTS) {
                cli_error("--events: must be a whole number in 1..%d, got %zu", FW_CRIT_MAX_EVENTS, k);
                return EXIT_USAGE;
            }
            i++;
        } else if (strcmp(a, "--exactly") == 0) {
            exactly = 1;
        } else {
            cli_error("criterion: unknown %s '%s' (see fairway criterion --help)",
                      a[0] == '-' ? "option" : "argument", a);
            return EXIT_USAGE;
        }
        if (which >= 0) {
            if (given >= 0) {
                cli_error("%s: give only one of --probability, --per-transit and --intensity (%s was given)", a,
                          given_opt[given]);
                return EXIT_USAGE;
            }
            if (cli_parse_double(a, v, &value)) return EXIT_USAGE;
            given = which;
            i++;
        }
    }
    if (given < 0) {
        cli_error("criterion: give --probability, --per-transit or --intensity (see fairway criterion --help)");
        return EXIT_USAGE;
    }
    if (!have_years) { cli_error("criterion: --years is required"); return EXIT_USAGE; }
    if (!have_n) { cli_error("criterion: --transits-per-year is required"); return EXIT_USAGE; }
    if (cli_check_output("-o", out, NULL)) return EXIT_USAGE;

    fw_criterion c;
    fw_error err = {0};
    fw_crit_mode mode = exactly ? FW_CRIT_EXACTLY : FW_CRIT_AT_LEAST;
    int st;
    if (given == 0) st = fw_criterion_from_probability(value, (unsigned)k, mode, years, n, &c, &err);
    else if (given == 1) st = fw_criterion_from_per_transit(value, (unsigned)k, mode, years, n, &c, &err);
    else st = fw_criterion_from_intensity(value, (unsigned)k, mode, years, n, &c, &err);
    if (st != FW_OK) {
        cli_error("%s: %s", err.field[0] ? option_of(err.field) : "criterion", err.message);
        return (st == FW_EINVAL || st == FW_EDOMAIN) ? EXIT_USAGE : EXIT_COMPUTE;
    }
    if (!json) {
        cli_text t = {0};
        const char *cnt = exactly ? "exactly" : "at least";
        cli_text_printf(&t, "Poisson safety criterion (Eq. 2.6), given the %s\n", given_name[given]);
        cli_text_printf(&t, "%-46s %g\n", "period N [years]", c.years);
        cli_text_printf(&t, "%-46s %g\n", "transits a year n", c.transits_per_year);
        cli_text_printf(&t, "%-46s %g\n", "transits in the period N n", c.years * c.transits_per_year);
        char lbl[80];
        snprintf(lbl, sizeof lbl, "P(%s %u event%s in %g years)", cnt, c.events, c.events == 1 ? "" : "s", c.years);
        cli_text_printf(&t, "%-46s %.6g\n", lbl, c.probability);
        cli_text_printf(&t, "%-46s %.6g\n", "intensity L [events in N years]", c.intensity);
        cli_text_printf(&t, "%-46s %.6g\n", "annual rate L/N [events a year]", c.annual_rate);
        cli_text_printf(&t, "%-46s %.6g\n", "per-transit probability L/(N n)", c.per_transit);
        cli_text_printf(&t, "%-46s %.6g\n", "return period N/L [years]", c.return_period_years);
        cli_text_printf(&t, "%-46s %.6g\n", "transits between events N n/L", c.transits_between_events);
        int rc;
        if (t.oom) { cli_error("out of memory"); rc = EXIT_COMPUTE; }
        else rc = cli_write_output(out, t.s);
        cli_text_free(&t);
        return rc;
    }
    cJSON *o = cJSON_CreateObject();
    int bad = !o;
    if (o) {
        cJSON_AddStringToObject(o, "given", given_name[given]);
        cJSON_AddStringToObject(o, "mode", exactly ? "exactly" : "at_least");
        bad |= cli_add_number(o, "events", (double)c.events);
        bad |= cli_add_number(o, "years", c.years);
        bad |= cli_add_number(o, "transits_per_year", c.transits_per_year);
        bad |= cli_add_number(o, "transits", c.years * c.transits_per_year);
        bad |= cli_add_number(o, "probability", c.probability);
        bad |= cli_add_number(o, "intensity", c.intensity);
        bad |= cli_add_number(o, "annual_rate_per_year", c.annual_rate);
        bad |= cli_add_number(o, "per_transit", c.per_transit);
        bad |= cli_add_number(o, "return_period_years", c.return_period_years);
        bad |= cli_add_number(o, "transits_between_events", c.transits_between_events);
    }
    int rc = bad ? EXIT_COMPUTE : cli_write_json(out, o);
    cJSON_Delete(o);
    return rc;
}

/* The hull of a case: offsets CSV or main particulars (docs/strip_hull.md). */
#include "case/hull_case.h"
#include "case/env_json.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* a core error of fw_hull_from_particulars, its field mapped to where the value came from */
static int particulars_error(const char *file, const char *pwhere, const fw_error *err, const int *from_ship)
{
    static const struct {
        const char *core, *json, *ship;
    } map[] = {{"lpp_m", "lpp_m", "lpp_m"},     {"beam_m", "beam_m", "beam_m"},
               {"draft_m", "draft_m", "draft_m"}, {"cb", "cb", "block_coefficient"},
               {"cm", "cm", "midship_coefficient"}, {"cwp", "cwp", "waterplane_coefficient"},
               {"lcb_m", "lcb_m", NULL},         {"n_station", "n_stations", NULL}};
    for (size_t i = 0; i < sizeof map / sizeof map[0]; i++) {
        if (strcmp(err->field, map[i].core) != 0) continue;
        if (from_ship[i] && map[i].ship)
            cli_error("%s: ship.%s: %s (generating the hull from the particulars, %s)", file, map[i].ship, err->message, pwhere);
        else
            cli_error("%s: %s.%s: %s", file, pwhere, map[i].json, err->message);
        return err->code == FW_ENOMEM ? EXIT_COMPUTE : EXIT_USAGE;
    }
    return cli_core_error(file, pwhere, err);
}

static int from_ship_block(const char *file, const char *where, const fw_ship *ship, fw_hull **out)
{
    if (!ship) {
        cli_error("%s: %s: \"particulars\" needs the case's ship block", file, where);
        return EXIT_USAGE;
    }
    fw_hull_particulars p = {ship->lpp_m, ship->beam_m, ship->draft_m, ship->block_coefficient,
                             ship->midship_coefficient > 0.0 ? ship->midship_coefficient : NAN,
                             ship->waterplane_coefficient > 0.0 ? ship->waterplane_coefficient : NAN, NAN, 0};
    fw_error err = {0};
    *out = fw_hull_from_particulars(&p, &err);
    if (*out) return 0;
    static const int all[8] = {1, 1, 1, 1, 1, 1, 0, 0};
    return particulars_error(file, where, &err, all);
}

static int from_particulars(const char *file, const char *where, const cJSON *o, const fw_ship *ship, fw_hull **out)
{
    char pw[256];
    snprintf(pw, sizeof pw, "%s.from_particulars", where);
    static const char *const keys[] = {"lpp_m", "beam_m", "draft_m", "cb", "cm", "cwp", "lcb_m", "n_stations", NULL};
    int rc = cli_check_keys(file, o, pw, keys);
    if (rc) return rc;
    fw_hull_particulars p = {NAN, NAN, NAN, NAN, NAN, NAN, NAN, 0};
    int from_ship[8] = {0};
    double *req[4] = {&p.lpp_m, &p.beam_m, &p.draft_m, &p.cb};
    static const char *const rk[4] = {"lpp_m", "beam_m", "draft_m", "cb"};
    for (int i = 0; i < 4; i++) {
        int got = 0;
        if ((rc = cli_get_positive(file, o, pw, rk[i], 0, req[i], &got))) return rc;
        if (got) continue;
        if (!ship) {
            cli_error("%s: %s.%s: missing (expected a number; there is no ship block to take it from)", file, pw, rk[i]);
            return EXIT_USAGE;
        }
        *req[i] = i == 0 ? ship->lpp_m : i == 1 ? ship->beam_m : i == 2 ? ship->draft_m : ship->block_coefficient;
        from_ship[i] = 1;
    }
    int got = 0;
    if ((rc = cli_get_positive(file, o, pw, "cm", 0, &p.cm, &got))) return rc;
    if (!got && ship && ship->midship_coefficient > 0.0) p.cm = ship->midship_coefficient, from_ship[4] = 1;
    if ((rc = cli_get_positive(file, o, pw, "cwp", 0, &p.cwp, &got))) return rc;
    if (!got && ship && ship->waterplane_coefficient > 0.0) p.cwp = ship->waterplane_coefficient, from_ship[5] = 1;
    if ((rc = cli_get_number(file, o, pw, "lcb_m", 0, &p.lcb_m, NULL))) return rc;
    if ((rc = cli_get_count(file, o, pw, "n_stations", 0, 5, 10000, &p.n_station, NULL))) return rc;
    fw_error err = {0};
    *out = fw_hull_from_particulars(&p, &err);
    if (*out) return 0;
    return particulars_error(file, pw, &err, from_ship);
}

static int from_offsets(const char *file, const char *where, const cJSON *o, const fw_ship *ship, fw_hull **out)
{
    static const char *const keys[] = {"offsets_csv", "lpp_m", NULL};
    int rc = cli_check_keys(file, o, where, keys);
    if (rc) return rc;
    const char *rel = NULL;
    if ((rc = cli_get_string(file, o, where, "offsets_csv", 1, &rel))) return rc;
    if (!rel[0]) {
        cli_error("%s: %s.offsets_csv: empty file name", file, where);
        return EXIT_USAGE;
    }
    double lpp = NAN;
    int got = 0;
    if ((rc = cli_get_positive(file, o, where, "lpp_m", 0, &lpp, &got))) return rc;
    if (!got) {
        if (!ship) {
            cli_error("%s: %s.lpp_m: missing (expected a number; there is no ship block to take it from)", file, where);
            return EXIT_USAGE;
        }
        lpp = ship->lpp_m;
    }
    char *path = env_path_join(file, rel);
    if (!path) {
        cli_error("out of memory");
        return EXIT_COMPUTE;
    }
    size_t len = 0;
    char *text = cli_read_file(path, &len); /* prints "fairway: PATH: cannot open: ..." */
    if (!text) {
        free(path);
        return EXIT_USAGE;
    }
    fw_error err = {0};
    *out = fw_hull_from_csv(text, len, lpp, &err);
    free(text);
    if (!*out) {
        if (err.field[0] && strcmp(err.field, "file") != 0)
            cli_error("%s: %s.offsets_csv: %s: %s: %s", file, where, path, err.field, err.message);
        else
            cli_error("%s: %s.offsets_csv: %s: %s", file, where, path, err.message);
        free(path);
        return err.code == FW_ENOMEM ? EXIT_COMPUTE : EXIT_USAGE;
    }
    if (ship && ship->draft_m > fw_hull_max_draft(*out)) {
        cli_error("%s: ship.draft_m: %g m is above the highest offset of the hull (%g m, the lowest deck point over the stations of %s)",
                  file, ship->draft_m, fw_hull_max_draft(*out), path);
        fw_hull_free(*out);
        *out = NULL;
        free(path);
        return EXIT_USAGE;
    }
    free(path);
    return 0;
}

int hull_case_load(const char *case_file, const char *where, const cJSON *hull_obj, const fw_ship *ship,
                   fw_hull **out)
{
    *out = NULL;
    if (!where || !where[0]) where = "hull";
    if (!hull_obj) {
        cli_error("%s: %s: missing (expected \"particulars\", {\"offsets_csv\": FILE} or {\"from_particulars\": {...}})",
                  case_file, where);
        return EXIT_USAGE;
    }
    if (cJSON_IsString(hull_obj)) {
        if (strcmp(hull_obj->valuestring, "particulars") == 0) return from_ship_block(case_file, where, ship, out);
        cli_error("%s: %s: unknown hull '%s' (expected \"particulars\", {\"offsets_csv\": FILE} or {\"from_particulars\": {...}})",
                  case_file, where, hull_obj->valuestring);
        return EXIT_USAGE;
    }
    if (!cJSON_IsObject(hull_obj)) {
        cli_error("%s: %s: expected \"particulars\" or an object with offsets_csv or from_particulars", case_file, where);
        return EXIT_USAGE;
    }
    const cJSON *csv = cJSON_GetObjectItemCaseSensitive(hull_obj, "offsets_csv");
    const cJSON *fp = cJSON_GetObjectItemCaseSensitive(hull_obj, "from_particulars");
    if (csv && fp) {
        cli_error("%s: %s: give offsets_csv or from_particulars, not both", case_file, where);
        return EXIT_USAGE;
    }
    if (fp) {
        static const char *const keys[] = {"from_particulars", NULL};
        int rc = cli_check_keys(case_file, hull_obj, where, keys);
        if (rc) return rc;
        if (!cJSON_IsObject(fp)) {
            cli_error("%s: %s.from_particulars: expected an object", case_file, where);
            return EXIT_USAGE;
        }
        return from_particulars(case_file, where, fp, ship, out);
    }
    if (!csv) {
        static const char *const keys[] = {"offsets_csv", "lpp_m", "from_particulars", NULL};
        int rc = cli_check_keys(case_file, hull_obj, where, keys);
        if (rc) return rc;
        cli_error("%s: %s: expected offsets_csv (an offsets CSV file) or from_particulars", case_file, where);
        return EXIT_USAGE;
    }
    return from_offsets(case_file, where, hull_obj, ship, out);
}

/* Tide and wave-climate JSON (fixtures/campha/tide.json, waves.json; docs/environment.md). */
#include "case/env_json.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

char *env_path_join(const char *casefile, const char *rel)
{
    size_t n = strlen(casefile) + strlen(rel) + 2;
    char *p = malloc(n);
    if (!p) return NULL;
    const char *slash = strrchr(casefile, '/');
    if (rel[0] == '/' || !slash) snprintf(p, n, "%s", rel);
    else snprintf(p, n, "%.*s/%s", (int)(slash - casefile), casefile, rel);
    return p;
}

/* The object of `node`: inline, or loaded from a file (then *owned is set and *name is the path). */
static int resolve(const char *file, const cJSON *node, const char *where, cJSON **owned, const cJSON **obj,
                   char **name)
{
    *owned = NULL;
    *name = NULL;
    if (cJSON_IsString(node)) {
        *name = env_path_join(file, node->valuestring);
        if (!*name) { cli_error("out of memory"); return EXIT_COMPUTE; }
        *owned = cli_load_json(*name);
        if (!*owned) return EXIT_USAGE;
        if (!cJSON_IsObject(*owned)) { cli_error("%s: expected a JSON object", *name); return EXIT_USAGE; }
        *obj = *owned;
        return 0;
    }
    if (!cJSON_IsObject(node)) {
        cli_error("%s: %s: expected a file name or an object", file, where);
        return EXIT_USAGE;
    }
    *obj = node;
    return 0;
}

int env_load_tide(const char *file, const cJSON *node, const char *where, fw_tide *out)
{
    cJSON *owned = NULL;
    const cJSON *o = NULL;
    char *name = NULL;
    int rc = resolve(file, node, where, &owned, &o, &name);
    const char *f = name ? name : file;
    const char *w = name ? "" : where;
    if (rc) goto done;
    double z0 = 0.0;
    if ((rc = cli_get_number(f, o, w, "z0_m", 1, &z0, NULL))) goto done;
    fw_tide_init(out, z0);
    const cJSON *arr = cJSON_GetObjectItemCaseSensitive(o, "constituents");
    char p[128];
    snprintf(p, sizeof p, "%s%sconstituents", w, *w ? "." : "");
    if (!cJSON_IsArray(arr)) { cli_error("%s: %s: expected an array of constituents", f, p); rc = EXIT_USAGE; goto done; }
    size_t i = 0;
    for (const cJSON *c = arr->child; c; c = c->next, i++) {
        char cw[160];
        snprintf(cw, sizeof cw, "%s[%zu]", p, i);
        const char *nm = NULL;
        double a = 0.0, g = 0.0, sp = NAN;
        if (!cJSON_IsObject(c)) { cli_error("%s: %s: expected an object", f, cw); rc = EXIT_USAGE; goto done; }
        if ((rc = cli_get_string(f, c, cw, "name", 0, &nm))) goto done;
        if ((rc = cli_get_number(f, c, cw, "amplitude_m", 1, &a, NULL))) goto done;
        if ((rc = cli_get_number(f, c, cw, "phase_deg", 0, &g, NULL))) goto done;
        if ((rc = cli_get_number(f, c, cw, "speed_deg_h", 0, &sp, NULL))) goto done;
        fw_error err = {0};
        if (fw_tide_add(out, nm ? nm : "", a, g, sp, &err) != FW_OK) { rc = cli_core_error(f, cw, &err); goto done; }
    }
    const cJSON *r = NULL;
    if ((rc = cli_get_object(f, o, w, "residual", 0, &r))) goto done;
    if (r) {
        char rw[128];
        snprintf(rw, sizeof rw, "%s%sresidual", w, *w ? "." : "");
        if ((rc = cli_get_number(f, r, rw, "mean_m", 0, &out->residual.mean_m, NULL))) goto done;
        if ((rc = cli_get_number(f, r, rw, "sd_m", 0, &out->residual.sd_m, NULL))) goto done;
        if ((rc = cli_get_number(f, r, rw, "corr_time_h", 0, &out->residual.corr_time_h, NULL))) goto done;
    }
    fw_error err = {0};
    if (fw_tide_validate(out, &err) != FW_OK) {
        if (!strcmp(err.field, "constituents")) cli_error("%s: %s: %s", f, p, err.message);
        else rc = cli_core_error(f, w, &err);
        rc = EXIT_USAGE;
    }
done:
    cJSON_Delete(owned);
    free(name);
    return rc;
}

static int numbers(const char *f, const cJSON *a, const char *path, double *v, size_t n)
{
    if (!cJSON_IsArray(a) || (size_t)cJSON_GetArraySize(a) != n) {
        cli_error("%s: %s: expected an array of %zu numbers", f, path, n);
        return EXIT_USAGE;
    }
    size_t i = 0;
    for (const cJSON *e = a->child; e; e = e->next, i++) {
        if (!cJSON_IsNumber(e) || !isfinite(e->valuedouble)) {
            cli_error("%s: %s[%zu]: expected a number", f, path, i);
            return EXIT_USAGE;
        }
        v[i] = e->valuedouble;
    }
    return 0;
}

static int matrix(const char *f, const cJSON *o, const char *key, size_t rows, size_t cols, double *v)
{
    const cJSON *a = cJSON_GetObjectItemCaseSensitive(o, key);
    if (!cJSON_IsArray(a) || (size_t)cJSON_GetArraySize(a) != rows) {
        cli_error("%s: %s: expected %zu rows (one per Hs class)", f, key, rows);
        return EXIT_USAGE;
    }
    size_t i = 0;
    for (const cJSON *r = a->child; r; r = r->next, i++) {
        char p[64];
        snprintf(p, sizeof p, "%s[%zu]", key, i);
        int rc = numbers(f, r, p, v + i * cols, cols);
        if (rc) return rc;
    }
    return 0;
}

static int edges(const char *f, const cJSON *o, const char *key, double **v, size_t *n)
{
    const cJSON *a = cJSON_GetObjectItemCaseSensitive(o, key);
    if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) < 2 || cJSON_GetArraySize(a) > 1000) {
        cli_error("%s: %s: expected an array of 2..1000 class edges", f, key);
        return EXIT_USAGE;
    }
    *n = (size_t)cJSON_GetArraySize(a) - 1;
    *v = malloc((*n + 1) * sizeof **v);
    if (!*v) { cli_error("out of memory"); return EXIT_COMPUTE; }
    return numbers(f, a, key, *v, *n + 1);
}

int env_load_climate(const char *file, const cJSON *node, const char *where, fw_climate **out,
                     fw_climate_info *info)
{
    cJSON *owned = NULL;
    const cJSON *o = NULL;
    char *name = NULL;
    double *he = NULL, *te = NULL, *ptz = NULL, *pdir = NULL, *ang = NULL;
    *out = NULL;
    int rc = resolve(file, node, where, &owned, &o, &name);
    const char *f = name ? name : file;
    if (rc) goto done;
    size_t nh = 0, nt = 0, nd = 0;
    if ((rc = edges(f, o, "hs_edges_m", &he, &nh))) goto done;
    if ((rc = edges(f, o, "tz_edges_s", &te, &nt))) goto done;
    ptz = malloc(nh * nt * sizeof *ptz);
    if (!ptz) { cli_error("out of memory"); rc = EXIT_COMPUTE; goto done; }
    if ((rc = matrix(f, o, "hs_tz_percent", nh, nt, ptz))) goto done;
    const cJSON *dirs = cJSON_GetObjectItemCaseSensitive(o, "directions");
    if (dirs) {
        if (!cJSON_IsArray(dirs) || cJSON_GetArraySize(dirs) < 1 || cJSON_GetArraySize(dirs) > 64) {
            cli_error("%s: directions: expected an array of 1..64 direction classes", f);
            rc = EXIT_USAGE;
            goto done;
        }
        nd = (size_t)cJSON_GetArraySize(dirs);
        ang = malloc(nd * sizeof *ang);
        pdir = malloc(nh * nd * sizeof *pdir);
        if (!ang || !pdir) { cli_error("out of memory"); rc = EXIT_COMPUTE; goto done; }
        size_t k = 0;
        for (const cJSON *d = dirs->child; d; d = d->next, k++) {
            const cJSON *a = cJSON_IsObject(d) ? cJSON_GetObjectItemCaseSensitive(d, "incident_deg") : NULL;
            if (a && cJSON_IsNull(a)) ang[k] = NAN;
            else if (a && cJSON_IsNumber(a) && isfinite(a->valuedouble)) ang[k] = a->valuedouble;
            else {
                cli_error("%s: directions[%zu].incident_deg: expected a number or null", f, k);
                rc = EXIT_USAGE;
                goto done;
            }
        }
        if ((rc = matrix(f, o, "hs_dir_percent", nh, nd, pdir))) goto done;
    }
    fw_climate_spec sp;
    memset(&sp, 0, sizeof sp);
    sp.n_hs = nh;
    sp.n_tz = nt;
    sp.n_dir = nd;
    sp.hs_edges_m = he;
    sp.tz_edges_s = te;
    sp.p_hs_tz = ptz;
    sp.p_hs_dir = pdir;
    sp.dir_angle_deg = ang;
    if ((rc = cli_get_number(f, o, "", "total", 0, &sp.total, NULL))) goto done;
    if ((rc = cli_get_number(f, o, "", "tolerance", 0, &sp.tol, NULL))) goto done;
    const char *gf = NULL;
    if ((rc = cli_get_string(f, o, "", "gamma_fit", 0, &gf))) goto done;
    sp.gamma_fit = (gf && !strcmp(gf, "grouped_ml")) ? FW_GAMMA_FIT_GROUPED_ML : FW_GAMMA_FIT_MOMENTS;
    fw_error err = {0};
    if (!(*out = fw_climate_new(&sp, info, &err))) {
        if (err.field[0]) cli_error("%s: %s: %s", f, err.field, err.message);
        else cli_error("%s: %s", f, err.message);
        rc = EXIT_USAGE;
    }
done:
    cJSON_Delete(owned);
    free(name);
    free(he);
    free(te);
    free(ptz);
    free(pdir);
    free(ang);
    return rc;
}

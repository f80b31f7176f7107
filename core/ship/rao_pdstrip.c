/* The PDStrip result CSVs (fixtures/rao/s175_pdstrip_*.csv) and the merge of
 * single-depth tables into one with a depth axis. */
#include "rao_table_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const fw_rt_csv_spec pdstrip_spec = {
    {"speed_kn", "heading_deg", "omega_rad_s", "depth_m", "heave_amp", "heave_phase_deg", "pitch_amp_rad_per_m",
     "pitch_phase_deg"},
    0, 1, 1e6, 0};

/* Number just before `at` (skipping blanks), e.g. "84.9525" in "84.9525 m fwd of AP". */
static int number_before(const char *line, const char *at, double *v)
{
    const char *e = at;
    while (e > line && e[-1] == ' ') e--;
    const char *b = e;
    while (b > line && ((b[-1] >= '0' && b[-1] <= '9') || b[-1] == '.' || b[-1] == '+' || b[-1] == '-')) b--;
    return b < e && fw_rt_parse_number(b, (size_t)(e - b), v) == 0;
}

/* Reference point and particulars from the '#' header comments. */
static int pdstrip_meta(const char *text, size_t len, fw_rao_table *t, fw_error *err)
{
    fw_rt_lines lines;
    fw_rt_lines_init(&lines, text, len);
    const char *s;
    size_t n;
    double xref = NAN, lcg_ap = NAN, lpp = NAN, v;
    while (fw_rt_next_line(&lines, &s, &n)) {
        if (n == 0 || s[0] != '#') continue;
        if (fw_rt_comment_number(s, n, "x_ref_m", &v)) xref = v;
        /* the particulars line: "# Lpp=175 m, B=25.4 m, T=9.5 m (even keel), ... g=9.81)" */
        if (isnan(lpp) && fw_rt_comment_number(s, n, "Lpp", &v)) {
            lpp = v;
            if (fw_rt_comment_number(s, n, "B", &v)) t->beam_m = v;
            if (fw_rt_comment_number(s, n, "T", &v)) t->draft_m = v;
            if (fw_rt_comment_number(s, n, "g", &v)) t->g = v;
        }
        const char *f = fw_rt_find(s, n, " m fwd of AP");
        if (isnan(lcg_ap) && f && fw_rt_find(s, (size_t)(f - s), "LCG") && number_before(s, f, &v)) lcg_ap = v;
        if (!t->ship[0] && fw_rt_find(s, n, "S175")) strcpy(t->ship, "S175");
    }
    t->lpp_m = lpp;
    if (isfinite(xref)) t->x_ref_m = xref;
    else if (isfinite(lcg_ap) && lpp > 0) t->x_ref_m = lcg_ap - 0.5 * lpp;
    else
        return fw_error_set(err, FW_EINVAL, "x_ref_m",
                            "PDStrip CSV: the header comments give neither '# x_ref_m = ...' nor 'Lpp=...' and "
                            "'LCG ... <m> m fwd of AP'");
    return FW_OK;
}

int fw_rao_table_parse_pdstrip(const char *text, size_t len, fw_rao_table **out, fw_error *err)
{
    if (!out || (!text && len)) return fw_error_set(err, FW_EINVAL, NULL, "pdstrip: NULL argument");
    fw_rt_row *rows = NULL;
    size_t n = 0;
    int has_depth = 0;
    int rc = fw_rt_csv_rows(text, len, &pdstrip_spec, &rows, &n, &has_depth, err);
    if (rc) return rc;
    fw_rao_table *t = NULL;
    rc = fw_rt_table_from_rows(rows, n, 1, &t, err);
    free(rows);
    if (rc) return rc;
    strcpy(t->source, "pdstrip");
    rc = pdstrip_meta(text, len, t, err);
    if (rc) {
        fw_rao_table_free(t);
        return rc;
    }
    *out = t;
    return FW_OK;
}

static int same_grid(const double *a, const double *b, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (fabs(a[i] - b[i]) > 1e-9 * fmax(1.0, fmax(fabs(a[i]), fabs(b[i])))) return 0;
    return 1;
}

static int cmp_depth(const void *a, const void *b)
{
    double x = ((const double *)a)[0], y = ((const double *)b)[0];
    return (x > y) - (x < y);
}

int fw_rao_table_merge_depths(const fw_rao_table *const *tables, size_t n, fw_rao_table **out, fw_error *err)
{
    if (!tables || !out || n == 0) return fw_error_set(err, FW_EINVAL, NULL, "merge: no tables");
    size_t total = 0;
    for (size_t i = 0; i < n; i++) {
        const fw_rao_table *t = tables[i];
        int rc = fw_rao_table_validate(t, err);
        if (rc) return rc;
        if (t->n_depth == 0)
            return fw_error_set(err, FW_EINVAL, "depth_m", "merge: table %zu has no depth axis", i + 1);
        const fw_rao_table *t0 = tables[0];
        const char *what = NULL;
        if (t->n_speed != t0->n_speed || !same_grid(t->speed_m_s, t0->speed_m_s, t->n_speed)) what = "speed_kn";
        else if (t->n_heading != t0->n_heading || !same_grid(t->heading_rad, t0->heading_rad, t->n_heading))
            what = "heading_deg";
        else if (t->n_omega != t0->n_omega || !same_grid(t->omega_rad_s, t0->omega_rad_s, t->n_omega))
            what = "omega_rad_s";
        else if (fabs(t->x_ref_m - t0->x_ref_m) > 1e-9 * fmax(1.0, fabs(t0->x_ref_m))) what = "x_ref_m";
        if (what)
            return fw_error_set(err, FW_EINVAL, what, "merge: table %zu differs from table 1 in %s", i + 1, what);
        total += t->n_depth;
    }
    /* (depth, table, index) sorted by depth */
    double *key = malloc(total * 3 * sizeof(double));
    if (!key) return fw_error_set(err, FW_ENOMEM, NULL, "merge: out of memory");
    size_t k = 0;
    for (size_t i = 0; i < n; i++)
        for (size_t d = 0; d < tables[i]->n_depth; d++, k++) {
            key[3 * k] = tables[i]->depth_m[d];
            key[3 * k + 1] = (double)i;
            key[3 * k + 2] = (double)d;
        }
    qsort(key, total, 3 * sizeof(double), cmp_depth);
    for (k = 1; k < total; k++)
        if (key[3 * k] == key[3 * (k - 1)]) {
            double d = key[3 * k];
            free(key);
            if (isinf(d)) return fw_error_set(err, FW_EINVAL, "depth_m", "merge: deep water given twice");
            return fw_error_set(err, FW_EINVAL, "depth_m", "merge: depth %g m given twice", d);
        }
    const fw_rao_table *t0 = tables[0];
    fw_error e2 = {0};
    fw_rao_table *m = fw_rao_table_new(t0->n_speed, t0->n_heading, t0->n_omega, total, &e2);
    if (!m) {
        free(key);
        if (err) *err = e2;
        return e2.code;
    }
    memcpy(m->speed_m_s, t0->speed_m_s, t0->n_speed * sizeof(double));
    memcpy(m->heading_rad, t0->heading_rad, t0->n_heading * sizeof(double));
    memcpy(m->omega_rad_s, t0->omega_rad_s, t0->n_omega * sizeof(double));
    size_t per = t0->n_speed * t0->n_heading * t0->n_omega;
    for (k = 0; k < total; k++) {
        const fw_rao_table *t = tables[(size_t)key[3 * k + 1]];
        size_t d = (size_t)key[3 * k + 2];
        m->depth_m[k] = key[3 * k];
        memcpy(m->heave + k * per, t->heave + d * per, per * sizeof(fw_complex));
        memcpy(m->pitch + k * per, t->pitch + d * per, per * sizeof(fw_complex));
    }
    free(key);
    m->x_ref_m = t0->x_ref_m;
    memcpy(m->source, t0->source, sizeof m->source);
    memcpy(m->ship, t0->ship, sizeof m->ship);
    m->lpp_m = t0->lpp_m;
    m->beam_m = t0->beam_m;
    m->draft_m = t0->draft_m;
    m->g = t0->g;
    int rc = fw_rao_table_validate(m, err);
    if (rc) {
        fw_rao_table_free(m);
        return rc;
    }
    *out = m;
    return FW_OK;
}

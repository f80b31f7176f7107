/* Row-per-node CSV tables: the reader shared with the PDStrip CSVs, and
 * fairway's own table format (reader and writer; docs/rao_tables.md). */
#include "rao_table_internal.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


/* ------------------------------------------------------------------ */
/* the shared reader                                                   */

#define MAX_CELLS 256

typedef struct cell {
    const char *s;
    size_t n;
} cell;

static int is_blank(char ch) { return ch == ' ' || ch == '\t'; }

static cell trim(const char *s, size_t n)
{
    while (n && is_blank(*s)) s++, n--;
    while (n && is_blank(s[n - 1])) n--;
    if (n >= 2 && s[0] == '"' && s[n - 1] == '"') s++, n -= 2;
    return (cell){s, n};
}

/* Split a line at commas; returns the number of cells, or -1 if too many. */
static long split(const char *s, size_t n, cell *c)
{
    long k = 0;
    size_t b = 0;
    for (size_t i = 0; i <= n; i++) {
        if (i == n || s[i] == ',') {
            if (k >= MAX_CELLS) return -1;
            c[k++] = trim(s + b, i - b);
            b = i + 1;
        }
    }
    return k;
}

static int cell_is(cell c, const char *name) { return strlen(name) == c.n && memcmp(c.s, name, c.n) == 0; }

static int word_ci(cell c, const char *w)
{
    size_t m = strlen(w);
    if (m != c.n) return 0;
    for (size_t i = 0; i < m; i++) {
        char ch = c.s[i];
        if (ch >= 'A' && ch <= 'Z') ch = (char)(ch - 'A' + 'a');
        if (ch != w[i]) return 0;
    }
    return 1;
}

int fw_rt_csv_rows(const char *text, size_t len, const fw_rt_csv_spec *spec, fw_rt_row **rows_out, size_t *n_out,
                   int *has_depth_out, fw_error *err)
{
    fw_rt_lines lines;
    fw_rt_lines_init(&lines, text, len);
    cell cells[MAX_CELLS];
    long colpos[FW_RT_NCOL];
    for (int j = 0; j < FW_RT_NCOL; j++) colpos[j] = -1;
    long ncells = 0;
    const char *s;
    size_t n;
    int header = 0;
    fw_rt_row *rows = NULL;
    size_t nrows = 0, cap = 0;
    int rc = FW_OK;
    while (fw_rt_next_line(&lines, &s, &n)) {
        if (n == 0 || s[0] == '#') continue;
        long k = split(s, n, cells);
        if (k < 0) {
            rc = fw_error_set(err, FW_EINVAL, "file", "line %zu: more than %d cells", lines.lineno, MAX_CELLS);
            goto fail;
        }
        if (!header) {
            ncells = k;
            for (long i = 0; i < k; i++) {
                int known = 0;
                for (int j = 0; j < FW_RT_NCOL; j++)
                    if (spec->col[j] && cell_is(cells[i], spec->col[j])) {
                        if (colpos[j] >= 0) {
                            rc = fw_error_set(err, FW_EINVAL, "file", "line %zu: column '%s' given twice",
                                              lines.lineno, spec->col[j]);
                            goto fail;
                        }
                        colpos[j] = i;
                        known = 1;
                    }
                if (!known && !spec->ignore_unknown) {
                    rc = fw_error_set(err, FW_EINVAL, "file", "line %zu: unknown column '%.*s'", lines.lineno,
                                      (int)(cells[i].n > 40 ? 40 : cells[i].n), cells[i].s);
                    goto fail;
                }
            }
            for (int j = 0; j < FW_RT_NCOL; j++)
                if (colpos[j] < 0 && !(j == FW_RT_C_DEPTH && spec->depth_optional)) {
                    rc = fw_error_set(err, FW_EINVAL, "file", "line %zu: header lacks the column '%s'", lines.lineno,
                                      spec->col[j]);
                    goto fail;
                }
            header = 1;
            continue;
        }
        if (k != ncells) {
            rc = fw_error_set(err, FW_EINVAL, "file", "line %zu: expected %ld cells as in the header, found %ld",
                              lines.lineno, ncells, k);
            goto fail;
        }
        double v[FW_RT_NCOL] = {0};
        for (int j = 0; j < FW_RT_NCOL; j++) {
            if (colpos[j] < 0) continue;
            cell c = cells[colpos[j]];
            if (j == FW_RT_C_DEPTH && spec->depth_words &&
                (word_ci(c, "inf") || word_ci(c, "infinity") || word_ci(c, "deep"))) {
                v[j] = INFINITY;
                continue;
            }
            int pr = fw_rt_parse_number(c.s, c.n, &v[j]);
            if (pr) {
                rc = fw_error_set(err, FW_EINVAL, spec->col[j], "line %zu: %s: '%.*s' is not a %snumber",
                                  lines.lineno, spec->col[j], (int)(c.n > 40 ? 40 : c.n), c.s,
                                  pr == -2 ? "finite " : "");
                goto fail;
            }
        }
        const char *badcol = NULL, *why = "";
        if (v[FW_RT_C_SPEED] < 0) badcol = spec->col[FW_RT_C_SPEED], why = "negative";
        else if (v[FW_RT_C_HEADING] < 0 || v[FW_RT_C_HEADING] > 180)
            badcol = spec->col[FW_RT_C_HEADING], why = "outside 0..180 (the other side follows by symmetry)";
        else if (!(v[FW_RT_C_OMEGA] > 0)) badcol = spec->col[FW_RT_C_OMEGA], why = "not positive";
        else if (colpos[FW_RT_C_DEPTH] >= 0 && !(v[FW_RT_C_DEPTH] > 0))
            badcol = spec->col[FW_RT_C_DEPTH], why = "not positive";
        else if (v[FW_RT_C_HAMP] < 0) badcol = spec->col[FW_RT_C_HAMP], why = "negative";
        else if (v[FW_RT_C_PAMP] < 0) badcol = spec->col[FW_RT_C_PAMP], why = "negative";
        if (badcol) {
            rc = fw_error_set(err, FW_EINVAL, badcol, "line %zu: %s %s", lines.lineno, badcol, why);
            goto fail;
        }
        if (nrows == cap) {
            size_t nc = cap ? 2 * cap : 256;
            fw_rt_row *nr = realloc(rows, nc * sizeof *nr);
            if (!nr) {
                rc = fw_error_set(err, FW_ENOMEM, NULL, "rao table: out of memory");
                goto fail;
            }
            rows = nr;
            cap = nc;
        }
        fw_rt_row *r = &rows[nrows++];
        r->speed_m_s = v[FW_RT_C_SPEED] * FW_KNOT_M_S;
        r->heading_rad = v[FW_RT_C_HEADING] / 180.0 * FW_PI;
        r->omega = v[FW_RT_C_OMEGA];
        double d = colpos[FW_RT_C_DEPTH] >= 0 ? v[FW_RT_C_DEPTH] : INFINITY;
        if (spec->deep_from_m > 0 && d >= spec->deep_from_m) d = INFINITY;
        r->depth_m = d;
        double ph = v[FW_RT_C_HPH] / 180.0 * FW_PI, pp = v[FW_RT_C_PPH] / 180.0 * FW_PI;
        r->heave = (fw_complex){v[FW_RT_C_HAMP] * cos(ph), v[FW_RT_C_HAMP] * sin(ph)};
        r->pitch = (fw_complex){v[FW_RT_C_PAMP] * cos(pp), v[FW_RT_C_PAMP] * sin(pp)};
        r->line = lines.lineno;
    }
    if (!header) {
        rc = fw_error_set(err, FW_EINVAL, "file", "line %zu: no header row", lines.lineno + 1);
        goto fail;
    }
    if (nrows == 0) {
        rc = fw_error_set(err, FW_EINVAL, "file", "line %zu: no data rows after the header", lines.lineno + 1);
        goto fail;
    }
    *rows_out = rows;
    *n_out = nrows;
    *has_depth_out = colpos[FW_RT_C_DEPTH] >= 0;
    return FW_OK;
fail:
    free(rows);
    return rc;
}

/* ------------------------------------------------------------------ */
/* fairway's table                                                     */

static const fw_rt_csv_spec fairway_spec = {
    {"speed_kn", "heading_deg", "omega_rad_s", "depth_m", "heave_amp_m_per_m", "heave_phase_deg",
     "pitch_amp_rad_per_m", "pitch_phase_deg"},
    1, 0, 0.0, 1};

/* "# key = value" comment lines. */
static int read_meta(const char *text, size_t len, fw_rao_table *t, int *have_xref, fw_error *err)
{
    fw_rt_lines lines;
    fw_rt_lines_init(&lines, text, len);
    const char *s;
    size_t n;
    static const char *const numkeys[] = {"x_ref_m", "lpp_m", "beam_m", "draft_m", "gravity_m_s2"};
    double *numdst[] = {&t->x_ref_m, &t->lpp_m, &t->beam_m, &t->draft_m, &t->g};
    *have_xref = 0;
    size_t seen[8] = {0}; /* line of the 5 number keys, ship, source */
    while (fw_rt_next_line(&lines, &s, &n)) {
        if (n == 0 || s[0] != '#') continue;
        const char *eq = memchr(s, '=', n);
        if (!eq) continue;
        cell key = trim(s + 1, (size_t)(eq - s - 1));
        cell val = trim(eq + 1, (size_t)(s + n - eq - 1));
        static const char *const allkeys[] = {"x_ref_m", "lpp_m", "beam_m", "draft_m", "gravity_m_s2", "ship", "source"};
        for (size_t i = 0; i < sizeof allkeys / sizeof allkeys[0]; i++)
            if (cell_is(key, allkeys[i])) {
                if (seen[i])
                    return fw_error_set(err, FW_EINVAL, "file", "line %zu: '%s' given twice (first at line %zu)",
                                        lines.lineno, allkeys[i], seen[i]);
                seen[i] = lines.lineno;
            }
        for (size_t i = 0; i < sizeof numkeys / sizeof numkeys[0]; i++)
            if (cell_is(key, numkeys[i])) {
                double v;
                if (fw_rt_parse_number(val.s, val.n, &v))
                    return fw_error_set(err, FW_EINVAL, numkeys[i], "line %zu: %s: '%.*s' is not a finite number",
                                        lines.lineno, numkeys[i], (int)(val.n > 40 ? 40 : val.n), val.s);
                *numdst[i] = v;
                if (i == 0) *have_xref = 1;
            }
        if (cell_is(key, "ship")) fw_rt_set_name(t->ship, sizeof t->ship, val.s, val.n);
        if (cell_is(key, "source") && val.n) fw_rt_set_name(t->source, sizeof t->source, val.s, val.n);
    }
    return FW_OK;
}

int fw_rao_table_parse_csv(const char *text, size_t len, fw_rao_table **out, fw_error *err)
{
    if (!out || (!text && len)) return fw_error_set(err, FW_EINVAL, NULL, "csv: NULL argument");
    fw_rt_row *rows = NULL;
    size_t n = 0;
    int has_depth = 0;
    int rc = fw_rt_csv_rows(text, len, &fairway_spec, &rows, &n, &has_depth, err);
    if (rc) return rc;
    fw_rao_table *t = NULL;
    rc = fw_rt_table_from_rows(rows, n, has_depth, &t, err);
    free(rows);
    if (rc) return rc;
    int have_xref = 0;
    rc = read_meta(text, len, t, &have_xref, err);
    if (!rc && !have_xref)
        rc = fw_error_set(err, FW_EINVAL, "x_ref_m",
                          "table lacks the comment line '# x_ref_m = <m>' (reference point from midships, + forward)");
    if (rc) {
        fw_rao_table_free(t);
        return rc;
    }
    *out = t;
    return FW_OK;
}

/* ------------------------------------------------------------------ */
/* writer                                                              */

typedef struct sbuf {
    char *p;
    size_t n, cap;
    int failed;
} sbuf;

#if defined(__GNUC__) || defined(__clang__)
__attribute__((format(printf, 2, 3)))
#endif
static void put(sbuf *b, const char *fmt, ...)
{
    if (b->failed) return;
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        int k = vsnprintf(b->p + b->n, b->cap - b->n, fmt, ap);
        va_end(ap);
        if (k < 0) {
            b->failed = 1;
            return;
        }
        if ((size_t)k < b->cap - b->n) {
            b->n += (size_t)k;
            return;
        }
        size_t nc = 2 * b->cap + (size_t)k + 1;
        char *np = realloc(b->p, nc);
        if (!np) {
            b->failed = 1;
            return;
        }
        b->p = np;
        b->cap = nc;
    }
}

static size_t bounded_len(const char *s, size_t max)
{
    size_t k = 0;
    while (k < max && s[k]) k++;
    return k;
}

static double amp(fw_complex c) { return hypot(c.re, c.im); }
static double phase_deg(fw_complex c) { return (c.re == 0.0 && c.im == 0.0) ? 0.0 : atan2(c.im, c.re) * (180.0 / FW_PI); }

int fw_rao_table_write_csv(const fw_rao_table *t, char **text_out, size_t *len, fw_error *err)
{
    if (!text_out) return fw_error_set(err, FW_EINVAL, NULL, "csv: NULL argument");
    int rc = fw_rao_table_validate(t, err);
    if (rc) return rc;
    sbuf b = {malloc(4096), 0, 4096, 0};
    if (!b.p) return fw_error_set(err, FW_ENOMEM, NULL, "csv: out of memory");
    put(&b, "# fairway RAO table (docs/rao_tables.md)\n");
    put(&b, "# conventions: heading 180 = head seas, 0 = following; x forward from midships; heave up [m/m];\n");
    put(&b, "#   pitch bow down [rad/m]; response = amp cos(omega_e t + phase) when the wave at x_ref is cos(omega_e t)\n");
    char name[FW_RAO_TABLE_NAME_MAX];
    fw_rt_set_name(name, sizeof name, t->source, bounded_len(t->source, sizeof t->source));
    if (name[0]) put(&b, "# source = %s\n", name);
    fw_rt_set_name(name, sizeof name, t->ship, bounded_len(t->ship, sizeof t->ship));
    if (name[0]) put(&b, "# ship = %s\n", name);
    if (isfinite(t->lpp_m)) put(&b, "# lpp_m = %.17g\n", t->lpp_m);
    if (isfinite(t->beam_m)) put(&b, "# beam_m = %.17g\n", t->beam_m);
    if (isfinite(t->draft_m)) put(&b, "# draft_m = %.17g\n", t->draft_m);
    if (isfinite(t->g)) put(&b, "# gravity_m_s2 = %.17g\n", t->g);
    put(&b, "# x_ref_m = %.17g\n", t->x_ref_m);
    put(&b, "speed_kn,heading_deg,omega_rad_s,%sheave_amp_m_per_m,heave_phase_deg,pitch_amp_rad_per_m,pitch_phase_deg\n",
        t->n_depth ? "depth_m," : "");
    size_t nd = t->n_depth ? t->n_depth : 1;
    for (size_t id = 0; id < nd; id++)
        for (size_t is = 0; is < t->n_speed; is++)
            for (size_t ih = 0; ih < t->n_heading; ih++)
                for (size_t iw = 0; iw < t->n_omega; iw++) {
                    size_t k = fw_rao_table_index(t, id, is, ih, iw);
                    put(&b, "%.17g,%.17g,%.17g,", t->speed_m_s[is] / FW_KNOT_M_S, t->heading_rad[ih] / FW_PI * 180.0,
                        t->omega_rad_s[iw]);
                    if (t->n_depth) {
                        if (isinf(t->depth_m[id])) put(&b, "inf,");
                        else put(&b, "%.17g,", t->depth_m[id]);
                    }
                    put(&b, "%.17g,%.17g,%.17g,%.17g\n", amp(t->heave[k]), phase_deg(t->heave[k]), amp(t->pitch[k]),
                        phase_deg(t->pitch[k]));
                }
    if (b.failed) {
        free(b.p);
        return fw_error_set(err, FW_ENOMEM, NULL, "csv: out of memory");
    }
    *text_out = b.p;
    if (len) *len = b.n;
    return FW_OK;
}

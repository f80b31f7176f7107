/* VERES/ShipX motion transfer functions (.re1) -> fw_rao_table.
 *
 * VERES axes, found from the file itself (docs/rao_tables.md): x aft from
 * midships, y starboard, z up; heading 0 = head seas; pitch positive bow up
 * (right-handed about the starboard axis); phases relative to the wave at
 * the motion reference point, time factor e^{+i omega t}. fairway wants x
 * forward, heading pi = head seas, pitch bow down, so
 *     mu = pi - heading,  heave = heave_V,  pitch = -pitch_V,  x_ref = -x_V.
 */
#include "rao_table_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define DOF_HEAVE 3
#define DOF_PITCH 5

typedef struct re1_reader {
    fw_rt_lines lines;
    fw_error *err;
} re1_reader;

/* Next non-blank line with exactly k numbers into v. */
static int expect_numbers(re1_reader *r, double *v, size_t k, const char *what)
{
    const char *s;
    size_t n;
    do {
        if (!fw_rt_next_line(&r->lines, &s, &n))
            return fw_error_set(r->err, FW_EINVAL, "file", "line %zu: unexpected end of file, expected %s",
                                r->lines.lineno + 1, what);
    } while (n == 0);
    const char *bad = NULL;
    size_t badn = 0;
    long got = fw_rt_parse_numbers(s, n, v, k, &bad, &badn);
    if (got < 0)
        return fw_error_set(r->err, FW_EINVAL, "file", "line %zu: expected %s, found '%.*s' (not a finite number)",
                            r->lines.lineno, what, (int)(badn > 40 ? 40 : badn), bad);
    if ((size_t)got != k)
        return fw_error_set(r->err, FW_EINVAL, "file", "line %zu: expected %zu number%s (%s), found %ld",
                            r->lines.lineno, k, k == 1 ? "" : "s", what, got);
    return FW_OK;
}

static int is_count(double v, double max) { return v >= 1.0 && v <= max && v == floor(v); }

static int near(double a, double b, double scale) { return fabs(a - b) <= 1e-9 * fmax(scale, fmax(fabs(a), fabs(b))); }

/* +1 strictly increasing, -1 strictly decreasing, 0 otherwise (n >= 2). */
static int direction(const double *x, size_t n, size_t stride, size_t *first_bad)
{
    if (n < 2) return 1;
    int dir = x[stride] > x[0] ? 1 : x[stride] < x[0] ? -1 : 0;
    for (size_t i = 1; i < n; i++) {
        double d = x[i * stride] - x[(i - 1) * stride];
        if (!(dir > 0 ? d > 0 : dir < 0 ? d < 0 : 0)) {
            *first_bad = i;
            return 0;
        }
    }
    return dir;
}

static double snap_speed(double u)
{
    double kn = u / FW_KNOT_M_S, r = round(kn * 1000.0) / 1000.0;
    if (fabs(kn - r) <= 1e-6 * fmax(fabs(kn), 1.0)) return r * FW_KNOT_M_S;
    return u;
}

/* The grids and values read from the blocks, in file order. */
typedef struct re1_data {
    size_t nv, nh, nf, ndof;
    double *spd;              /* nv x 5: U sinkage trim x z */
    double *hd, *fr;          /* headings [deg], frequencies [rad/s] of the first block */
    fw_complex *hv, *pv;      /* heave, pitch (VERES axes) per (speed, heading, frequency) */
    double *dof;              /* ndof x 3: one frequency's dof Re Im */
    size_t *line_s, *line_h;  /* line numbers of the speeds and headings, for messages */
    int fdir;                 /* +1 or -1: the frequencies increase or decrease */
} re1_data;

/* The 6 header lines (the ship name), rho g, Lpp B T, LCG VCG and the counts nvel nhead nfreq
 * ndof (ndof >= 5), checked against the length of the text. */
static int read_header(re1_reader *r, size_t len, char *ship, size_t ship_size, double rg[2], double dims[3],
                       re1_data *D)
{
    fw_error *err = r->err;
    for (int i = 0; i < 6; i++) {
        const char *s;
        size_t n;
        if (!fw_rt_next_line(&r->lines, &s, &n))
            return fw_error_set(err, FW_EINVAL, "file", "line %zu: unexpected end of file in the 6 header lines",
                                r->lines.lineno + 1);
        const char *k = fw_rt_find(s, n, "Ship name:");
        if (k) {
            const char *v = k + strlen("Ship name:");
            while (v < s + n && *v == ' ') v++;
            fw_rt_set_name(ship, ship_size, v, (size_t)(s + n - v));
        }
    }
    double cg[2], cnt[4];
    int rc;
    if ((rc = expect_numbers(r, rg, 2, "rho g"))) return rc;
    if (!(rg[0] > 0 && rg[1] > 0))
        return fw_error_set(err, FW_EINVAL, "file", "line %zu: rho and g must be positive", r->lines.lineno);
    if ((rc = expect_numbers(r, dims, 3, "Lpp B T"))) return rc;
    if (!(dims[0] > 0 && dims[1] > 0 && dims[2] > 0))
        return fw_error_set(err, FW_EINVAL, "file", "line %zu: Lpp, B and T must be positive", r->lines.lineno);
    if ((rc = expect_numbers(r, cg, 2, "LCG VCG"))) return rc;
    if ((rc = expect_numbers(r, cnt, 4, "nvel nhead nfreq ndof"))) return rc;
    if (!is_count(cnt[0], 1e4) || !is_count(cnt[1], 1e4) || !is_count(cnt[2], 1e6) || !is_count(cnt[3], 100) ||
        cnt[3] < DOF_PITCH)
        return fw_error_set(err, FW_EINVAL, "file",
                            "line %zu: nvel nhead nfreq ndof must be positive integers with ndof >= %d, found %g %g %g %g",
                            r->lines.lineno, DOF_PITCH, cnt[0], cnt[1], cnt[2], cnt[3]);
    size_t nv = (size_t)cnt[0], nh = (size_t)cnt[1], nf = (size_t)cnt[2], ndof = (size_t)cnt[3];
    /* every frequency block takes ndof + 1 lines of at least 2 bytes */
    if ((double)nv * (double)nh * (double)nf * (double)(ndof + 1) * 2.0 > (double)len)
        return fw_error_set(err, FW_EINVAL, "file",
                            "line %zu: %zu x %zu x %zu frequency blocks need more text than the file has (truncated?)",
                            r->lines.lineno, nv, nh, nf);
    D->nv = nv;
    D->nh = nh;
    D->nf = nf;
    D->ndof = ndof;
    return FW_OK;
}

/* One frequency block: the frequency (positive; the first block's strictly monotonic, the others
 * equal to it) and the ndof lines "dof Re Im" in order; keeps heave (dof 3) and pitch (dof 5). */
static int read_frequency(re1_reader *r, re1_data *D, size_t iv, size_t ih, size_t iw)
{
    fw_error *err = r->err;
    double *fr = D->fr, *dof = D->dof;
    double w;
    int rc;
    if ((rc = expect_numbers(r, &w, 1, "a wave frequency [rad/s]"))) return rc;
    if (!(w > 0))
        return fw_error_set(err, FW_EINVAL, "omega_rad_s", "line %zu: frequency %g rad/s is not positive",
                            r->lines.lineno, w);
    if (iv == 0 && ih == 0) {
        fr[iw] = w;
        if (iw == 1) D->fdir = w > fr[0] ? 1 : -1;
        if (iw >= 1 && !(D->fdir > 0 ? w > fr[iw - 1] : w < fr[iw - 1])) {
            if (w == fr[iw - 1])
                return fw_error_set(err, FW_EINVAL, "omega_rad_s", "line %zu: frequency %g rad/s repeated",
                                    r->lines.lineno, w);
            return fw_error_set(err, FW_EINVAL, "omega_rad_s",
                                "line %zu: frequencies not monotonic (%g rad/s after %g, %g)",
                                r->lines.lineno, w, fr[iw - 1], iw >= 2 ? fr[iw - 2] : fr[iw - 1]);
        }
    } else if (!near(w, fr[iw], 1e-3)) {
        return fw_error_set(err, FW_EINVAL, "omega_rad_s",
                            "line %zu: frequency %g rad/s differs from frequency %zu of the first block (%g)",
                            r->lines.lineno, w, iw + 1, fr[iw]);
    }
    for (size_t d = 0; d < D->ndof; d++) {
        if ((rc = expect_numbers(r, dof + 3 * d, 3, "dof Re Im"))) return rc;
        if (dof[3 * d] != (double)(d + 1))
            return fw_error_set(err, FW_EINVAL, "file", "line %zu: expected dof %zu, found %g",
                                r->lines.lineno, d + 1, dof[3 * d]);
    }
    size_t k = (iv * D->nh + ih) * D->nf + iw;
    D->hv[k] = (fw_complex){dof[3 * (DOF_HEAVE - 1) + 1], dof[3 * (DOF_HEAVE - 1) + 2]};
    D->pv[k] = (fw_complex){dof[3 * (DOF_PITCH - 1) + 1], dof[3 * (DOF_PITCH - 1) + 2]};
    return FW_OK;
}

/* Every speed block (U >= 0, the same reference point x), its headings (0..180 deg; the same in
 * every speed block) and their frequency blocks; then nothing but blank lines. */
static int read_blocks(re1_reader *r, re1_data *D)
{
    fw_error *err = r->err;
    double *spd = D->spd, *hd = D->hd;
    int rc;
    for (size_t iv = 0; iv < D->nv; iv++) {
        double *sp = spd + 5 * iv;
        if ((rc = expect_numbers(r, sp, 5, "speed line: U sinkage trim x z"))) return rc;
        D->line_s[iv] = r->lines.lineno;
        if (sp[0] < 0)
            return fw_error_set(err, FW_EINVAL, "speed_kn", "line %zu: negative speed %g m/s", r->lines.lineno, sp[0]);
        if (iv > 0 && !near(sp[3], spd[3], 1.0))
            return fw_error_set(err, FW_EINVAL, "file",
                                "line %zu: motion reference point x = %g m differs from the first speed's %g m "
                                "(not supported)",
                                r->lines.lineno, sp[3], spd[3]);
        for (size_t ih = 0; ih < D->nh; ih++) {
            double h;
            if ((rc = expect_numbers(r, &h, 1, "a heading [deg]"))) return rc;
            if (iv == 0) {
                if (h < -1e-9 || h > 180.0 + 1e-7)
                    return fw_error_set(err, FW_EINVAL, "heading_deg",
                                        "line %zu: heading %g deg outside 0..180 (the other side follows by symmetry; "
                                        "asymmetric heading sets are not supported)",
                                        r->lines.lineno, h);
                hd[ih] = h;
                D->line_h[ih] = r->lines.lineno;
            } else if (!near(h, hd[ih], 1.0)) {
                return fw_error_set(err, FW_EINVAL, "heading_deg",
                                    "line %zu: heading %g deg differs from the first speed's heading %zu (%g deg)",
                                    r->lines.lineno, h, ih + 1, hd[ih]);
            }
            for (size_t iw = 0; iw < D->nf; iw++)
                if ((rc = read_frequency(r, D, iv, ih, iw))) return rc;
        }
    }
    const char *s;
    size_t n;
    while (fw_rt_next_line(&r->lines, &s, &n))
        if (n)
            return fw_error_set(err, FW_EINVAL, "file",
                                "line %zu: unexpected content after the last block (nvel nhead nfreq ndof = %zu %zu "
                                "%zu %zu)",
                                r->lines.lineno, D->nv, D->nh, D->nf, D->ndof);
    return FW_OK;
}

/* The table in fairway's axes (mu = pi - heading, pitch = -pitch_V), every axis increasing. */
static void fill_table(fw_rao_table *t, const re1_data *D, int dir_s, int dir_h, int dir_w)
{
    size_t nv = D->nv, nh = D->nh, nf = D->nf;
    /* fairway heading pi - h increases where h decreases */
    for (size_t iv = 0; iv < nv; iv++) {
        size_t js = dir_s > 0 ? iv : nv - 1 - iv;
        t->speed_m_s[iv] = snap_speed(D->spd[5 * js]);
        for (size_t ih = 0; ih < nh; ih++) {
            size_t jh = dir_h < 0 ? ih : nh - 1 - ih;
            if (iv == 0) {
                double mu = FW_PI - D->hd[jh] * (FW_PI / 180.0);
                t->heading_rad[ih] = fmin(fmax(mu, 0.0), FW_PI);
            }
            for (size_t iw = 0; iw < nf; iw++) {
                size_t jw = dir_w > 0 ? iw : nf - 1 - iw;
                if (iv == 0 && ih == 0) t->omega_rad_s[iw] = D->fr[jw];
                size_t k = (js * nh + jh) * nf + jw, m = fw_rao_table_index(t, 0, iv, ih, iw);
                t->heave[m] = D->hv[k];
                t->pitch[m] = (fw_complex){-D->pv[k].re, -D->pv[k].im};
            }
        }
    }
}

int fw_rao_table_parse_re1(const char *text, size_t len, fw_rao_table **out, fw_error *err)
{
    if (!out || (!text && len)) return fw_error_set(err, FW_EINVAL, NULL, "re1: NULL argument");
    re1_reader r;
    fw_rt_lines_init(&r.lines, text, len);
    r.err = err;

    char ship[FW_RAO_TABLE_NAME_MAX] = "";
    double rg[2], dims[3];
    re1_data D = {0};
    D.fdir = 1;
    int rc;
    if ((rc = read_header(&r, len, ship, sizeof ship, rg, dims, &D))) return rc;
    size_t nv = D.nv, nh = D.nh, nf = D.nf, ndof = D.ndof;

    size_t nodes = nv * nh * nf;
    D.spd = malloc(nv * 5 * sizeof(double));
    D.hd = malloc(nh * sizeof(double));
    D.fr = malloc(nf * sizeof(double));
    D.hv = malloc(nodes * sizeof(fw_complex));
    D.pv = malloc(nodes * sizeof(fw_complex));
    D.dof = malloc(ndof * 3 * sizeof(double));
    D.line_s = malloc(nv * sizeof(size_t));
    D.line_h = malloc(nh * sizeof(size_t));
    fw_rao_table *t = NULL;
    if (!D.line_s || !D.line_h || !D.spd || !D.hd || !D.fr || !D.hv || !D.pv || !D.dof) {
        rc = fw_error_set(err, FW_ENOMEM, NULL, "re1: out of memory");
        goto done;
    }
    if ((rc = read_blocks(&r, &D))) goto done;
    /* order of the axes: each list strictly monotonic */
    size_t bad = 0;
    int dir_s = direction(D.spd, nv, 5, &bad);
    if (!dir_s) {
        rc = fw_error_set(err, FW_EINVAL, "speed_kn", "line %zu: speeds not monotonic or repeated (%g m/s after %g m/s)",
                          D.line_s[bad], D.spd[5 * bad], D.spd[5 * (bad - 1)]);
        goto done;
    }
    int dir_h = direction(D.hd, nh, 1, &bad);
    if (!dir_h) {
        rc = fw_error_set(err, FW_EINVAL, "heading_deg",
                          "line %zu: headings not monotonic or repeated (%g deg after %g deg)", D.line_h[bad], D.hd[bad],
                          D.hd[bad - 1]);
        goto done;
    }
    int dir_w = D.fdir; /* monotonic: checked while reading */

    fw_error e2 = {0};
    t = fw_rao_table_new(nv, nh, nf, 0, &e2);
    if (!t) {
        if (err) *err = e2;
        rc = e2.code;
        goto done;
    }
    fill_table(t, &D, dir_s, dir_h, dir_w);
    t->x_ref_m = -D.spd[3];
    strcpy(t->source, "veres");
    memcpy(t->ship, ship, sizeof t->ship);
    t->lpp_m = dims[0];
    t->beam_m = dims[1];
    t->draft_m = dims[2];
    t->g = rg[1];
    rc = fw_rao_table_validate(t, err);
done:
    free(D.spd);
    free(D.hd);
    free(D.fr);
    free(D.hv);
    free(D.pv);
    free(D.dof);
    free(D.line_s);
    free(D.line_h);
    if (rc) {
        fw_rao_table_free(t);
        return rc;
    }
    *out = t;
    return FW_OK;
}

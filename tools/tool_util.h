/* Shared helpers of the developer tools in tools/ (compare_rao, compare_strip): report a core error and
 * exit, read a whole file, parse a transfer-function table from a file. Tools only: they exit on error. */
#ifndef FW_TOOL_UTIL_H
#define FW_TOOL_UTIL_H

#include <stdio.h>
#include <stdlib.h>

#include "fairway.h"

static inline void tool_die(const char *prog, const char *what, const fw_error *e)
{
    fprintf(stderr, "%s: %s: %s%s%s\n", prog, what, e->field[0] ? e->field : "", e->field[0] ? ": " : "", e->message);
    exit(1);
}

static inline char *tool_slurp(const char *prog, const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) { fprintf(stderr, "%s: cannot open %s\n", prog, path); exit(1); }
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap);
    for (;;) {
        if (!buf) { fprintf(stderr, "%s: out of memory\n", prog); exit(1); }
        n += fread(buf + n, 1, cap - n, f);
        if (n < cap) break;
        cap *= 2;
        buf = realloc(buf, cap);
    }
    fclose(f);
    *len = n;
    return buf;
}

typedef int (*tool_parse_fn)(const char *, size_t, fw_rao_table **, fw_error *);

static inline fw_rao_table *tool_load_table(const char *prog, const char *path, tool_parse_fn parse)
{
    size_t len;
    char *text = tool_slurp(prog, path, &len);
    fw_rao_table *t = NULL;
    fw_error e = {0};
    if (parse(text, len, &t, &e)) tool_die(prog, path, &e);
    free(text);
    return t;
}

/* The response of tf to a modified Pierson-Moskowitz sea of Hs = 1 m and zero-crossing period tz (Eq. 5.38). */
static inline fw_response tool_response_pm(const char *prog, const fw_transit_tf *tf, double tz)
{
    fw_sea_params p = {FW_SPECTRUM_PM_MODIFIED, 1.0, tz, 0.0, 0.0};
    fw_spectrum s;
    fw_response r;
    fw_error e = {0};
    if (fw_spectrum_init(&s, &p, &e)) tool_die(prog, "spectrum", &e);
    if (fw_response_compute(tf, &s, &r, NULL, &e)) tool_die(prog, "response", &e);
    return r;
}

#endif

/* Private to core/ship/rao_table.c, rao_veres.c, rao_pdstrip.c and rao_csv.c:
 * text scanning and the grid builder shared by the table parsers. */
#ifndef FAIRWAY_RAO_TABLE_INTERNAL_H
#define FAIRWAY_RAO_TABLE_INTERNAL_H

#include <stddef.h>

#include "fairway/rao_table.h"

/* Line cursor over a text buffer (not necessarily NUL-terminated). */
typedef struct fw_rt_lines {
    const char *p, *end;
    size_t lineno; /* 1-based number of the line last returned */
} fw_rt_lines;

void fw_rt_lines_init(fw_rt_lines *c, const char *text, size_t len);

/* Next line without its line end ("\n", "\r\n" or a lone "\r") and with
 * surrounding blanks trimmed. Returns 1 and sets *s, *n, or 0 at the end. */
int fw_rt_next_line(fw_rt_lines *c, const char **s, size_t *n);

/* Parse one number token s[0..n) completely (blanks around allowed;
 * Fortran 'D' exponents accepted). 0 on success with a finite *v, -1 if the
 * token is not a number, -2 if it is not finite. */
int fw_rt_parse_number(const char *s, size_t n, double *v);

/* Split s[0..n) at blanks and parse up to max numbers into v. Returns the
 * count of tokens (which may exceed max; only max are stored), or -1 if a
 * token is not a finite number (its start in *bad, its length in *badn). */
long fw_rt_parse_numbers(const char *s, size_t n, double *v, size_t max, const char **bad, size_t *badn);

/* The case-sensitive substring needle within s[0..n), or NULL. */
const char *fw_rt_find(const char *s, size_t n, const char *needle);

/* One node read from a row-per-node table. */
typedef struct fw_rt_row {
    double speed_m_s, heading_rad, omega, depth_m;
    fw_complex heave, pitch;
    size_t line;
} fw_rt_row;

/* Build a full-grid table from rows (any order): axis values within 1e-9
 * relative are one node; a repeated node or a missing node is FW_EINVAL
 * naming the line(s) or the node. has_depth 0 gives a table without a depth
 * axis (depth_m of the rows ignored). *out is set on success only. */
int fw_rt_table_from_rows(const fw_rt_row *rows, size_t n, int has_depth, fw_rao_table **out,
                          fw_error *err);

/* Copy src into dst[FW_RAO_TABLE_NAME_MAX or size], keeping printable ASCII. */
void fw_rt_set_name(char *dst, size_t size, const char *src, size_t n);

/* Value of "<key> = <number>" (blanks optional) in a comment line, searched
 * after the first occurrence of key; 1 if found with a finite number. */
int fw_rt_comment_number(const char *s, size_t n, const char *key, double *v);

/* A row-per-node CSV table (fairway's and the PDStrip CSVs). Columns:
 * FW_RT_C_SPEED speed_kn, _HEADING heading_deg (0..180, 180 head seas),
 * _OMEGA rad/s, _DEPTH m, then heave amplitude and phase [deg], pitch
 * amplitude [rad/m] and phase [deg] (fairway conventions). */
enum { FW_RT_C_SPEED, FW_RT_C_HEADING, FW_RT_C_OMEGA, FW_RT_C_DEPTH, FW_RT_C_HAMP, FW_RT_C_HPH, FW_RT_C_PAMP,
       FW_RT_C_PPH, FW_RT_NCOL };

typedef struct fw_rt_csv_spec {
    const char *col[FW_RT_NCOL]; /* header names */
    int depth_optional;          /* the depth column may be absent (no depth axis) */
    int ignore_unknown;          /* other columns are ignored (else an error) */
    double deep_from_m;          /* depth >= this is deep water; 0: none */
    int depth_words;             /* depth "inf", "infinity", "deep" accepted */
} fw_rt_csv_spec;

/* Rows of a CSV table ('#' comments and blank lines skipped; the first other
 * line is the header). *rows is malloc'ed (caller frees), *has_depth tells
 * whether the depth column is present. */
int fw_rt_csv_rows(const char *text, size_t len, const fw_rt_csv_spec *spec, fw_rt_row **rows, size_t *n,
                   int *has_depth, fw_error *err);

#endif

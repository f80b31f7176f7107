/* Numeric CSV tables: one header row of names, then rows of numbers. */
#ifndef FAIRWAY_CLI_CSV_H
#define FAIRWAY_CLI_CSV_H

#include <stddef.h>

typedef struct csv_table {
    size_t ncols, nrows;
    char **names;     /* ncols header names */
    double **cols;    /* ncols columns of nrows values */
} csv_table;

/* Read PATH. On error prints "fairway: PATH:LINE[:COL]: ..." and returns
 * non-zero (EXIT_USAGE). Accepts LF or CRLF, a trailing newline, blank lines
 * at the end; comma separated; cells may be surrounded by spaces. */
int csv_read(const char *path, csv_table *t);
void csv_free(csv_table *t);

#endif

/* The output directory of `fairway report` (docs/report.md): built in a work directory beside DIR (with a
 * marker, so that an interrupted run's leftovers are recognised), then renamed over DIR; an existing DIR is
 * replaced only if it is empty or an earlier report. Also the report's progress lines. */
#ifndef FAIRWAY_CLI_REPORT_FILES_H
#define FAIRWAY_CLI_REPORT_FILES_H

#include <stddef.h>

#include "case/project.h"

/* The work directory and its folders: charts, inputs (the embedded cases). */
typedef struct report_dir {
    char *work, *charts, *inputs;
} report_dir;

/* An existing DIR must be a directory that is empty or holds an earlier report: 0 or EXIT_USAGE. */
int report_dir_check(const char *out);
/* Create the work directory of DIR `out` and its folders (removing a leftover of an interrupted run).
 * 0 or an exit status (message printed; nothing left on disk); free d with report_dir_free in any case. */
int report_dir_open(const char *out, report_dir *d);
/* Write the embedded case of source k to inputs/KEY.json and make it the source's path. */
int report_dir_write_input(const report_dir *d, project *p, int k);
/* Write n bytes of text to dir/name. 0 or EXIT_COMPUTE (message printed). */
int report_dir_write(const char *dir, const char *name, const char *text, size_t n);
/* Drop the marker (and inputs if nothing was embedded), then put the work directory in place of DIR. 0 or EXIT_COMPUTE (message printed). */
int report_dir_finish(const report_dir *d, const project *p, const char *out);
/* Remove the work directory (after an error). */
void report_dir_abort(const report_dir *d);
void report_dir_free(report_dir *d);

/* "report: MESSAGE" on stderr unless quiet. */
void report_progress(int quiet, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

#endif

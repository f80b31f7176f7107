/* Output files of the CLI (docs/architecture.md, Errors; docs/formats.md, Output files): written so that a
 * failed run leaves nothing behind and nothing but the user's output is ever replaced. Wing cli-util;
 * needs libc only (the chart renderers and their tests use it without cJSON). */
#ifndef FAIRWAY_CLI_OUTFILE_H
#define FAIRWAY_CLI_OUTFILE_H

#include <stdio.h>

typedef struct cli_outfile {
    FILE *f;
    char *tmp;    /* the temporary file beside the target, renamed over it at the end; NULL when direct */
    char *target; /* the regular file that tmp replaces (a symlink's target, resolved) */
} cli_outfile;

/* Open the output `path`:
 *  - a regular file, or a name that does not exist yet: a temporary file beside it, renamed over it by
 *    cli_outfile_close (atomic; an existing file keeps its permission bits, a new one gets 0666 & ~umask);
 *  - a symbolic link: followed (to the end of a chain), and its target treated as above, so the link stays;
 *  - an existing file that is not regular (a device such as /dev/null, a FIFO, a socket) and anything under
 *    /dev/ or /proc/ (/dev/stdout): opened and written directly, never replaced;
 *  - a directory: refused (errno EISDIR).
 * Returns o->f, or NULL with errno set (o is then empty). */
FILE *cli_outfile_open(cli_outfile *o, const char *path);

/* Finish the output: ok nonzero, flush, close and put it in place; ok zero, close and remove what was
 * written (the temporary file; a direct target cannot be taken back). Returns 0, or -1 with errno set
 * (then nothing was put in place). o is emptied in every case. */
int cli_outfile_close(cli_outfile *o, int ok);

/* What cli_outfile_check found wrong with an output path (0: nothing). */
enum cli_outfile_problem {
    CLI_OUTFILE_OK = 0,
    CLI_OUTFILE_IS_DIRECTORY, /* the path (or its link's target) is a directory */
    CLI_OUTFILE_IS_INPUT,     /* it is the same file as inputs[*which] */
    CLI_OUTFILE_NO_FOLDER,    /* its folder does not exist */
    CLI_OUTFILE_NOT_WRITABLE, /* its folder (or the device) is not writable */
    CLI_OUTFILE_BAD_LINK      /* a link that cannot be followed (a loop); errno says why */
};

/* Check, before any work, that cli_outfile_open(path) can succeed and would not overwrite one of the
 * n input files (compared as files: the same device and inode, whatever the names). NULL or "-"
 * (standard output) is fine. Returns a cli_outfile_problem; *which (if not NULL) is the index of the
 * input for CLI_OUTFILE_IS_INPUT. */
int cli_outfile_check(const char *path, const char *const *inputs, size_t n, size_t *which);

#endif

/* Output files: atomic replacement of regular files, symlinks followed, devices written directly
 * (cli/outfile.h). */
#include "outfile.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define LINK_MAX_DEPTH 40 /* as the kernel's limit on a chain of symbolic links */

/* The name a (possibly dangling) symbolic link `path` points to, relative names taken from path's folder;
 * malloc'ed, or NULL with errno set. */
static char *link_target(const char *path)
{
    char buf[PATH_MAX];
    ssize_t n = readlink(path, buf, sizeof buf - 1);
    if (n < 0) return NULL;
    buf[n] = '\0';
    const char *slash = strrchr(path, '/');
    size_t d = buf[0] == '/' || !slash ? 0 : (size_t)(slash - path) + 1;
    char *t = malloc(d + (size_t)n + 1);
    if (!t) return NULL;
    memcpy(t, path, d);
    memcpy(t + d, buf, (size_t)n + 1);
    return t;
}

/* Follow path through symbolic links to a name that is not a link (it may not exist); malloc'ed, *st its
 * lstat (st->st_mode 0 when it does not exist), or NULL with errno set. */
static char *resolve(const char *path, struct stat *st)
{
    char *p = strdup(path);
    for (int depth = 0; p; depth++) {
        if (lstat(p, st) != 0) {
            if (errno != ENOENT) { free(p); return NULL; }
            memset(st, 0, sizeof *st);
            return p;
        }
        if (!S_ISLNK(st->st_mode)) return p;
        if (depth == LINK_MAX_DEPTH) { free(p); errno = ELOOP; return NULL; }
        char *next = link_target(p);
        free(p);
        p = next;
    }
    return NULL;
}

static int is_device_path(const char *path)
{
    return strncmp(path, "/dev/", 5) == 0 || strncmp(path, "/proc/", 6) == 0;
}

/* A temporary file beside target with the permission bits `mode`. */
static FILE *open_beside(cli_outfile *o, char *target, mode_t mode)
{
    size_t n = strlen(target);
    o->tmp = malloc(n + 16);
    if (!o->tmp) { free(target); errno = ENOMEM; return NULL; }
    snprintf(o->tmp, n + 16, "%s.tmpXXXXXX", target);
    int fd = mkstemp(o->tmp);
    if (fd < 0) goto fail;
    (void)fchmod(fd, mode); /* mkstemp makes 0600 */
    o->f = fdopen(fd, "wb");
    if (!o->f) {
        int e = errno;
        close(fd);
        unlink(o->tmp);
        errno = e;
        goto fail;
    }
    o->target = target;
    return o->f;
fail:;
    int e = errno;
    free(o->tmp);
    free(target);
    o->tmp = NULL;
    errno = e;
    return NULL;
}

FILE *cli_outfile_open(cli_outfile *o, const char *path)
{
    memset(o, 0, sizeof *o);
    if (!path || !path[0]) { errno = ENOENT; return NULL; }
    if (is_device_path(path)) return o->f = fopen(path, "wb");
    struct stat st;
    char *target = resolve(path, &st);
    if (!target) return NULL;
    if (S_ISDIR(st.st_mode)) { free(target); errno = EISDIR; return NULL; }
    if (st.st_mode && !S_ISREG(st.st_mode)) { /* a device, FIFO or socket: written, never replaced */
        o->f = fopen(target, "wb");
        free(target);
        return o->f;
    }
    mode_t mode;
    if (st.st_mode) {
        mode = st.st_mode & 07777;
    } else {
        mode_t um = umask(0);
        umask(um);
        mode = 0666 & ~um;
    }
    return open_beside(o, target, mode);
}

int cli_outfile_close(cli_outfile *o, int ok)
{
    int e = 0;
    if (o->f) {
        if (fflush(o->f) != 0 && ok) { ok = 0; e = errno; }
        if (fclose(o->f) != 0 && ok) { ok = 0; e = errno; }
    }
    if (o->tmp) {
        if (ok && rename(o->tmp, o->target) != 0) { ok = 0; e = errno; }
        if (!ok) unlink(o->tmp);
    }
    free(o->tmp);
    free(o->target);
    memset(o, 0, sizeof *o);
    if (!ok) { errno = e ? e : EIO; return -1; }
    return 0;
}

/* The folder of path ("." for a bare name); malloc'ed or NULL. */
static char *folder_of(const char *path)
{
    const char *slash = strrchr(path, '/');
    if (!slash) return strdup(".");
    size_t n = slash == path ? 1 : (size_t)(slash - path);
    char *d = malloc(n + 1);
    if (!d) return NULL;
    memcpy(d, path, n);
    d[n] = '\0';
    return d;
}

int cli_outfile_check(const char *path, const char *const *inputs, size_t n, size_t *which)
{
    if (!path || !strcmp(path, "-")) return CLI_OUTFILE_OK;
    struct stat st, si;
    char *target = is_device_path(path) ? strdup(path) : resolve(path, &st);
    if (!target) return errno == ENOMEM ? CLI_OUTFILE_OK : CLI_OUTFILE_BAD_LINK;
    if (is_device_path(path) && stat(path, &st) != 0) memset(&st, 0, sizeof st);
    int rc = CLI_OUTFILE_OK;
    if (S_ISDIR(st.st_mode)) rc = CLI_OUTFILE_IS_DIRECTORY;
    for (size_t i = 0; !rc && st.st_mode && i < n; i++)
        if (inputs[i] && stat(inputs[i], &si) == 0 && si.st_dev == st.st_dev && si.st_ino == st.st_ino) {
            if (which) *which = i;
            rc = CLI_OUTFILE_IS_INPUT;
        }
    if (!rc && st.st_mode && !S_ISREG(st.st_mode)) { /* written directly */
        if (access(target, W_OK) != 0) rc = CLI_OUTFILE_NOT_WRITABLE;
    } else if (!rc) { /* a temporary file beside the target */
        char *dir = folder_of(target);
        struct stat sd;
        if (dir && (stat(dir, &sd) != 0 || !S_ISDIR(sd.st_mode))) rc = CLI_OUTFILE_NO_FOLDER;
        else if (dir && access(dir, W_OK | X_OK) != 0) rc = CLI_OUTFILE_NOT_WRITABLE;
        free(dir);
    }
    free(target);
    return rc;
}

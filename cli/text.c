/* The one growable text buffer of the CLI (cli/util.h): aligned tables, the report page. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util.h"

/* Room for n more bytes and a terminating NUL; 0, or sets t->oom and returns 1. */
static int text_reserve(cli_text *t, size_t n)
{
    if (t->oom) return 1;
    if (t->n + n + 1 <= t->cap) return 0;
    size_t cap = t->cap ? t->cap : 4096;
    while (cap < t->n + n + 1) cap *= 2;
    char *s = realloc(t->s, cap);
    if (!s) {
        t->oom = 1;
        return 1;
    }
    t->s = s;
    t->cap = cap;
    return 0;
}

void cli_text_put(cli_text *t, const char *s, size_t n)
{
    if (text_reserve(t, n)) return;
    memcpy(t->s + t->n, s, n);
    t->n += n;
    t->s[t->n] = '\0';
}

void cli_text_str(cli_text *t, const char *s)
{
    cli_text_put(t, s, strlen(s));
}

void cli_text_printf(cli_text *t, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int k = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (k < 0) {
        t->oom = 1;
        return;
    }
    if (text_reserve(t, (size_t)k)) return;
    va_start(ap, fmt);
    vsnprintf(t->s + t->n, (size_t)k + 1, fmt, ap);
    va_end(ap);
    t->n += (size_t)k;
}

void cli_text_free(cli_text *t)
{
    free(t->s);
    t->s = NULL;
    t->n = t->cap = 0;
    t->oom = 0;
}

#include "fairway/common.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

const char *fw_strerror(int code)
{
    switch (code) {
    case FW_OK: return "success";
    case FW_EINVAL: return "invalid argument";
    case FW_ENOMEM: return "out of memory";
    case FW_EDOMAIN: return "argument outside the domain";
    case FW_ENOCONV: return "iteration did not converge";
    case FW_ENOROOT: return "no sign change in bracket";
    case FW_ERANGE: return "result out of range";
    default: return "unknown error";
    }
}

int fw_error_set(fw_error *err, int code, const char *field, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        err->code = code;
        if (field) {
            size_t n = strlen(field);
            if (n >= sizeof err->field) n = sizeof err->field - 1;
            memcpy(err->field, field, n);
            err->field[n] = '\0';
        } else {
            err->field[0] = '\0';
        }
        va_start(ap, fmt);
        vsnprintf(err->message, sizeof err->message, fmt, ap);
        va_end(ap);
    }
    return code;
}

void fw_error_clear(fw_error *err)
{
    if (err) {
        err->code = FW_OK;
        err->field[0] = '\0';
        err->message[0] = '\0';
    }
}

#define FW_STR2(x) #x
#define FW_STR(x) FW_STR2(x)
const char *fw_version(void)
{
    return FW_STR(FW_VERSION_MAJOR) "." FW_STR(FW_VERSION_MINOR) "." FW_STR(FW_VERSION_PATCH);
}

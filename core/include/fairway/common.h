/*
 * fairway/common.h — status codes and the caller-owned error record.
 *
 * Every fallible core function returns an int status: FW_OK (0) on success,
 * one of the positive FW_E* codes otherwise. Functions that take a
 * `fw_error *err` fill it on failure with the code, the name of the input
 * field at fault (may be empty) and a one-line message; `err` may be NULL.
 * The core never prints, exits or aborts, and holds no mutable global state.
 */
#ifndef FAIRWAY_COMMON_H
#define FAIRWAY_COMMON_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

enum fw_status {
    FW_OK = 0,
    FW_EINVAL = 1,   /* an argument or input field is invalid */
    FW_ENOMEM = 2,   /* an allocation failed */
    FW_EDOMAIN = 3,  /* a value lies outside the domain of the function */
    FW_ENOCONV = 4,  /* an iteration did not converge */
    FW_ENOROOT = 5,  /* the bracket does not contain a sign change */
    FW_ERANGE = 6    /* a result is not representable (overflow, NaN) */
};

#define FW_ERROR_FIELD_MAX 64
#define FW_ERROR_MESSAGE_MAX 256

/* Caller-owned error record. Zero-initialise it (fw_error e = {0}). */
typedef struct fw_error {
    int code;                               /* an fw_status, FW_OK if none */
    char field[FW_ERROR_FIELD_MAX];         /* offending input field, or "" */
    char message[FW_ERROR_MESSAGE_MAX];     /* one line, no trailing newline */
} fw_error;

/* Short static description of a status code ("invalid argument", ...). */
const char *fw_strerror(int code);

/* Fill `err` (if non-NULL) and return `code`. `field` may be NULL.
 * The message is printf-formatted and truncated to fit. */
int fw_error_set(fw_error *err, int code, const char *field, const char *fmt, ...)
#if defined(__GNUC__) || defined(__clang__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* Reset `err` to the no-error state. NULL is a no-op. */
void fw_error_clear(fw_error *err);

/* Library version, "MAJOR.MINOR.PATCH". */
const char *fw_version(void);

/* pi, the one constant of the code base (degrees: x * FW_PI / 180.0). */
#ifndef FW_PI
#define FW_PI 3.14159265358979323846
#endif

#define FW_VERSION_MAJOR 0
#define FW_VERSION_MINOR 1
#define FW_VERSION_PATCH 0

/* One international knot in m/s (the JSON boundary converts speed_kn with it). */
#define FW_KNOT_M_S (1852.0 / 3600.0)

/* Standard gravity [m/s^2] used throughout unless a caller passes its own. */
#define FW_GRAVITY 9.80665

#ifdef __cplusplus
}
#endif
#endif

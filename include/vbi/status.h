/* vbi/status.h: status codes shared by every module.
 *
 * Library functions return one of these and, on failure, write a one-line
 * message into a caller-supplied buffer. Only the command line prints and
 * exits; the library never does. */
#ifndef VBI_STATUS_H
#define VBI_STATUS_H

#include <stdbool.h>
#include <stddef.h>

/* The one list of status codes: X(enumerator, value, name, exit status of
 * the command line, meaning). The command line exits with the fourth column
 * (src/cli/cli_common.c; README "Exit status"); 1 for bad input is part of
 * the command-line contract. */
#define VBI_STATUS_LIST(X)                                                              \
    X(VBI_OK, 0, "ok", 0, "success")                                                    \
    X(VBI_ERR_INPUT, 1, "input", 1, "bad case file, key, value or argument")            \
    X(VBI_ERR_SOLVER, 2, "solver", 2, "integration failed (too much work, NaN, ...)")   \
    X(VBI_ERR_IO, 3, "io", 3, "a file could not be read or written")                    \
    X(VBI_ERR_RENDER, 4, "render", 4, "no GL context, shader failure, ...")             \
    X(VBI_ERR_MEMORY, 5, "memory", 5, "out of memory")

typedef enum vbi_status {
#define VBI_STATUS_ENUM(id, value, name, exit_code, meaning) id = value,
    VBI_STATUS_LIST(VBI_STATUS_ENUM)
#undef VBI_STATUS_ENUM
} vbi_status;

/* The status's short name ("ok", "input", "solver", "io", "render",
 * "memory"; "unknown" for a value outside the list). */
const char *vbi_status_name(vbi_status st);

/* The command line's exit status for st (the list's fourth column; 3 for a
 * value outside the list). */
int vbi_status_exit_code(vbi_status st);

/* Size callers should give the message buffer. */
#define VBI_ERRMSG_SIZE 1024

/* Writes a formatted message into err (if err is not NULL) and returns status. */
vbi_status vbi_fail(char *err, size_t errsz, vbi_status status, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* Size of an excerpt buffer: at most about 40 characters of the file's text. */
#define VBI_EXCERPT_SIZE 48

/* Quotes text[0, n) (or to its first NUL) for a message: printable ASCII as
 * it is, every other byte (and \\, ') as \\xNN, cut with "..." to fit outsz.
 * Returns out. Messages quote a file's text only through this, and only
 * once vbi has recognised the file as its own format. */
const char *vbi_excerpt(const char *text, size_t n, char *out, size_t outsz);

#endif

/* vbi/status.h: status codes shared by every module.
 *
 * Library functions return one of these and, on failure, write a one-line
 * message into a caller-supplied buffer. Only the command line prints and
 * exits; the library never does. */
#ifndef VBI_STATUS_H
#define VBI_STATUS_H

#include <stdbool.h>
#include <stddef.h>

typedef enum vbi_status {
    VBI_OK = 0,
    VBI_ERR_INPUT = 1,  /* bad case file, key, value or argument */
    VBI_ERR_SOLVER = 2, /* integration failed (too much work, NaN, ...) */
    VBI_ERR_IO = 3,     /* a file could not be read or written */
    VBI_ERR_RENDER = 4, /* no GL context, shader failure, ... */
    VBI_ERR_MEMORY = 5
} vbi_status;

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

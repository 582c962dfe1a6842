/* The one helper every module uses to report a failure. */
#include <stdarg.h>
#include <stdio.h>

#include "vbi/status.h"

vbi_status vbi_fail(char *err, size_t errsz, vbi_status status, const char *fmt, ...)
{
    if (err && errsz > 0) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err, errsz, fmt, ap);
        va_end(ap);
    }
    return status;
}

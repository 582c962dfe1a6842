/* The one helper every module uses to report a failure, and the status list's names. */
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

const char *vbi_status_name(vbi_status st)
{
    switch (st) {
#define NAME_CASE(id, value, name, exit_code, meaning) case id: return name;
        VBI_STATUS_LIST(NAME_CASE)
#undef NAME_CASE
    }
    return "unknown";
}

int vbi_status_exit_code(vbi_status st)
{
    switch (st) {
#define EXIT_CASE(id, value, name, exit_code, meaning) case id: return exit_code;
        VBI_STATUS_LIST(EXIT_CASE)
#undef EXIT_CASE
    }
    return 3;
}

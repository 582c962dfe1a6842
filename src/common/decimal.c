/* Decimal numbers only: strtod reads hexadecimal floats, inf and nan too,
 * which no case file or profile means. The C locale is never changed, so
 * the decimal point is '.'. */
#include <stdlib.h>
#include <string.h>

#include "common/decimal.h"

double strtod_decimal(const char *s, char **end)
{
    double v = strtod(s, end);
    for (const char *p = s; p < *end; p++)
        if (!strchr(" \t\n\r\f\v0123456789+-.eE", *p)) {
            *end = (char *)s;
            return 0.0;
        }
    return v;
}

/* The one rule for negative numbers in text: the typographic minus sign, and
 * no sign on a zero (a tick at "-0.0" or a value rounded to "-0" is zero). */
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "common/number_text.h"

void number_text_minus(const char *text, char *out, size_t outsz)
{
    if (outsz == 0) return;
    bool negative = text[0] == '-';
    const char *digits = text + negative;
    bool zero = digits[0] && strspn(digits, "0.") == strlen(digits);
    if (negative && !zero) snprintf(out, outsz, "\xe2\x88\x92%s", digits);
    else snprintf(out, outsz, "%s", digits);
}

void number_text_format(char *out, size_t outsz, const char *fmt, ...)
{
    char buf[128];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    number_text_minus(buf, out, outsz);
}

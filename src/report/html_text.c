/* How the report writes text and numbers: case text escaped, a true minus
 * sign, exponents as 1.72e11, units as N·m² and m/s². One
 * copy of these rules for every part of report.html. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "common/decimal.h"
#include "common/number_text.h"
#include "report/html_text.h"

void html_esc(FILE *f, const char *s)
{
    for (; s && *s; s++) {
        switch (*s) {
        case '&': fputs("&amp;", f); break;
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '"': fputs("&quot;", f); break;
        case '\'': fputs("&#39;", f); break;
        default: fputc(*s, f);
        }
    }
}

/* buf as printf wrote it, with a true minus and "e+11" / "e-08" as e11 / e−8. */
static void put_number_text(FILE *f, const char *buf)
{
    for (const char *p = buf; *p; p++) {
        if (*p == '-') { fputs("\xe2\x88\x92", f); continue; }
        if (*p == 'e' || *p == 'E') {
            fputc('e', f);
            if (p[1] == '+') p++;
            else if (p[1] == '-') { fputs("\xe2\x88\x92", f); p++; }
            while (p[1] == '0' && p[2] >= '0' && p[2] <= '9') p++;
            continue;
        }
        fputc(*p, f);
    }
}

void html_num(FILE *f, const char *fmt, double v)
{
    char buf[64];
    if (isnan(v)) { fputs("&mdash;", f); return; }
    number_text_format(buf, sizeof buf, fmt, v); /* the true minus, no "-0" */
    put_number_text(f, buf);
}

void html_value(FILE *f, const char *text)
{
    char *end;
    double v = strtod_decimal(text, &end);
    if (end == text || *end != '\0' || !isfinite(v)) { html_esc(f, text); return; }
    /* large and small magnitudes in exponent form (EI 1.72e11), the rest as written */
    double a = fabs(v);
    if (a != 0 && (a >= 1e6 || a < 1e-3)) {
        char buf[64];
        snprintf(buf, sizeof buf, "%.6g", v);
        put_number_text(f, buf);
        return;
    }
    put_number_text(f, text);
}

void html_unit(FILE *f, const char *unit)
{
    for (const char *p = unit; p && *p; p++) {
        if (p[0] == '^' && p[1] == '2') { fputs("\xc2\xb2", f); p++; }
        else if (p[0] == '^' && p[1] == '3') { fputs("\xc2\xb3", f); p++; }
        else if (p[0] == ' ' && p[1] && p[1] != '(') fputs("\xc2\xb7", f); /* N m^2: N·m² */
        else if (*p == '&' || *p == '<' || *p == '>' || *p == '"') { char c[2] = {*p, 0}; html_esc(f, c); }
        else fputc(*p, f);
    }
}

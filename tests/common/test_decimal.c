/* strtod_decimal: decimal notation only, strtod's end pointer otherwise. */
#include <math.h>
#include <string.h>

#include "common/decimal.h"
#include "test_util.h"

/* s reads as want, with the number's text the first `used` characters. */
static void reads(const char *s, double want, size_t used)
{
    char *end;
    double v = strtod_decimal(s, &end);
    CHECK(v == want && (size_t)(end - s) == used, "'%s': %.17g after %d characters, want %.17g after %zu",
          s, v, (int)(end - s), want, used);
}

/* s is no decimal number: end is left at s. */
static void refuses(const char *s)
{
    char *end;
    double v = strtod_decimal(s, &end);
    CHECK(end == s && v == 0.0, "'%s' is no decimal number, read %g after %d characters", s, v, (int)(end - s));
}

int main(void)
{
    reads("1.5", 1.5, 3);
    reads("-2.25e3", -2250.0, 7);
    reads("+.5", 0.5, 3);
    reads("7.", 7.0, 2);
    reads("1E-3", 1e-3, 4);
    reads("  42", 42.0, 4);      /* leading blanks belong to the number */
    reads("\t-3 m", -3.0, 3);
    reads("12abc", 12.0, 2);     /* strtod's end: the caller decides about the rest */
    reads("1e", 1.0, 1);         /* an exponent without digits is not read */
    reads("1,5", 1.0, 1);        /* the C locale: '.' is the decimal point */
    reads("0.1", 0.1, 3);

    refuses("0x10");
    refuses("0x1p3");
    refuses("inf");
    refuses("-inf");
    refuses("infinity");
    refuses("nan");
    refuses("NAN(123)");
    refuses("");
    refuses("abc");
    refuses("- 1");
    return test_report("test_decimal");
}

/* The true-minus rule of src/common/number_text.c on known texts. */
#include <math.h>
#include <string.h>

#include "common/number_text.h"
#include "test_util.h"

#define MINUS "\xe2\x88\x92"

static void minus_is(const char *in, const char *want)
{
    char out[64];
    number_text_minus(in, out, sizeof out);
    CHECK(strcmp(out, want) == 0, "'%s' -> '%s', want '%s'", in, out, want);
}

static void format_is(const char *fmt, double v, const char *want)
{
    char out[64];
    number_text_format(out, sizeof out, fmt, v);
    CHECK(strcmp(out, want) == 0, "%s of %g -> '%s', want '%s'", fmt, v, out, want);
}

int main(void)
{
    minus_is("-1.5", MINUS "1.5");
    minus_is("-0.25", MINUS "0.25");
    minus_is("-6", MINUS "6");
    minus_is("-1e-05", MINUS "1e-05"); /* only the leading sign is the number's */
    minus_is("2.5", "2.5");
    minus_is("0", "0");
    minus_is("", "");
    minus_is("-0", "0"); /* a negative zero is zero */
    minus_is("-0.000", "0.000");
    minus_is("-0.001", MINUS "0.001");
    minus_is("auto", "auto");

    format_is("%.2f", -3.14159, MINUS "3.14");
    format_is("%.2f", -0.001, "0.00"); /* rounds to zero: no sign */
    format_is("%.6g", -1234567.0, MINUS "1.23457e+06");
    format_is("%g", 42.0, "42");
    format_is("%g", -0.0, "0");

    /* a short buffer is cut but terminated; the minus sign is 3 bytes */
    char tiny[5];
    memset(tiny, 'x', sizeof tiny);
    number_text_minus("-12345", tiny, sizeof tiny);
    CHECK(strlen(tiny) == 4 && memcmp(tiny, MINUS "1", 4) == 0, "cut to 4 bytes: '%s'", tiny);
    char none[1] = {'x'};
    number_text_minus("-1", none, 0); /* outsz 0: nothing written */
    CHECK(none[0] == 'x', "outsz 0 wrote into the buffer");
    return test_report("test_number_text");
}

/* Internal: numbers as figures, frames and reports print them. */
#ifndef VBI_COMMON_NUMBER_TEXT_H
#define VBI_COMMON_NUMBER_TEXT_H

#include <stddef.h>

/* The text of a number with the true minus sign: a leading '-' becomes
 * U+2212 (three bytes of UTF-8), and a negative zero ("-0", "-0.00") loses
 * its sign. Other text is copied as it is; out is always terminated (when
 * outsz > 0) and must not overlap text. */
void number_text_minus(const char *text, char *out, size_t outsz);

/* snprintf(fmt, ...) of one number, then number_text_minus. */
void number_text_format(char *out, size_t outsz, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

#endif

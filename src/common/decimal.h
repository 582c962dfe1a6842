/* Internal: numbers as case files and data files write them. */
#ifndef VBI_COMMON_DECIMAL_H
#define VBI_COMMON_DECIMAL_H

/* strtod restricted to decimal notation ([+-]digits[.digits][e[+-]digits],
 * after blanks): hexadecimal, "inf" and "nan" are not numbers here, so
 * *end is left at s for them as for any text that is no number. end must
 * not be NULL. */
double strtod_decimal(const char *s, char **end);

#endif

/* A tiny test harness: CHECK records a failure and goes on; main returns
 * test_report() so CTest sees a non-zero exit when anything failed. */
#ifndef VBI_TEST_UTIL_H
#define VBI_TEST_UTIL_H

#include <stdbool.h>

#include "vbi/case.h"
#include "vbi/model.h"
#include "vbi/solver.h"

void test_check(bool ok, const char *file, int line, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
int test_report(const char *name);

#define CHECK(cond, ...) test_check((cond), __FILE__, __LINE__, __VA_ARGS__)
#define CHECK_CLOSE(a, b, rel, what)                                                       \
    test_check(fabs((a) - (b)) <= (rel) * fabs(b), __FILE__, __LINE__,                     \
               "%s: %.12g vs %.12g (relative error %.3g > %.3g)", (what), (double)(a),     \
               (double)(b), fabs((a) - (b)) / fabs(b), (double)(rel))

/* The paper case with "section.key=value" overrides applied and validated;
 * aborts the test program on a bad override (a bug in the test). */
void test_case(vbi_case *c, const char *const *sets);

/* Model of a case; aborts on failure. */
void test_model(vbi_model *m, const vbi_case *c);

#endif

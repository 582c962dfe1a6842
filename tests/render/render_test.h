/* A tiny harness for the render tests: CHECK counts failures and goes on. */
#ifndef VBI_TESTS_RENDER_TEST_H
#define VBI_TESTS_RENDER_TEST_H

#include <stdio.h>

static int render_test_failures;

#define CHECK(cond, ...)                                                      \
    do {                                                                      \
        if (!(cond)) {                                                        \
            render_test_failures++;                                           \
            fprintf(stderr, "%s:%d: check failed: %s: ", __FILE__, __LINE__, #cond); \
            fprintf(stderr, __VA_ARGS__);                                     \
            fputc('\n', stderr);                                              \
        }                                                                     \
    } while (0)

#define TEST_RESULT() (render_test_failures ? (fprintf(stderr, "%d failure(s)\n", render_test_failures), 1) : 0)

#endif

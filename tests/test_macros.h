/* Tiny test macros: ENSURE(cond), ENSURE_SMALL(value, tol), ENSURE_CLOSE(a, b, tol). */
#ifndef ANCF_TEST_MACROS_H
#define ANCF_TEST_MACROS_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static int test_failures;

#define ENSURE(c)                                                                  \
    do {                                                                           \
        if (!(c)) {                                                                \
            fprintf(stderr, "%s:%d: ENSURE(%s) failed\n", __FILE__, __LINE__, #c); \
            test_failures++;                                                       \
        }                                                                          \
    } while (0)

#define ENSURE_SMALL(v, tol)                                                        \
    do {                                                                            \
        double ensure_v_ = (double)(v), ensure_t_ = (double)(tol);                  \
        if (!(fabs(ensure_v_) <= ensure_t_)) {                                      \
            fprintf(stderr, "%s:%d: |%s| = %.17g exceeds %.3g\n", __FILE__, __LINE__, \
                    #v, ensure_v_, ensure_t_);                                      \
            test_failures++;                                                        \
        }                                                                           \
    } while (0)

#define ENSURE_CLOSE(a, b, tol)                                                        \
    do {                                                                               \
        double ensure_a_ = (double)(a), ensure_b_ = (double)(b), ensure_t_ = (double)(tol); \
        if (!(fabs(ensure_a_ - ensure_b_) <= ensure_t_)) {                             \
            fprintf(stderr, "%s:%d: %s = %.17g, expected %.17g (|diff| %.3g > %.3g)\n", \
                    __FILE__, __LINE__, #a, ensure_a_, ensure_b_,                      \
                    fabs(ensure_a_ - ensure_b_), ensure_t_);                           \
            test_failures++;                                                           \
        }                                                                              \
    } while (0)

#define TEST_EXIT()                                                        \
    do {                                                                   \
        if (test_failures) fprintf(stderr, "%d check(s) failed\n", test_failures); \
        return test_failures ? 1 : 0;                                      \
    } while (0)

#endif

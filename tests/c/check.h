/* A few checks for C tests: each failure prints where and what, and the test exits 1. */
#ifndef SOMOD_TESTS_C_CHECK_H
#define SOMOD_TESTS_C_CHECK_H

#include <math.h>
#include <stdio.h>
#include <string.h>

/** Number of failed checks so far. */
static int check_failures = 0;

/** Checks a condition; on failure prints it with somod's last error. */
#define CHECK(cond)                                                                            \
  do {                                                                                         \
    if (!(cond)) {                                                                             \
      fprintf(stderr, "%s:%d: CHECK failed: %s (last error: %s)\n", __FILE__, __LINE__, #cond, \
              somod_last_error());                                                             \
      ++check_failures;                                                                        \
    }                                                                                          \
  } while (0)

/** Checks that a call returned the expected status. */
#define CHECK_STATUS(call, expected)                                                            \
  do {                                                                                          \
    somod_status got_ = (call);                                                                 \
    if (got_ != (expected)) {                                                                   \
      fprintf(stderr, "%s:%d: %s gave %s, expected %s (last error: %s)\n", __FILE__, __LINE__,  \
              #call, somod_status_name(got_), somod_status_name(expected), somod_last_error()); \
      ++check_failures;                                                                         \
    }                                                                                           \
  } while (0)

/** Checks two C strings for equality (NULL is never equal). */
#define CHECK_STR(a, b) CHECK((a) != NULL && (b) != NULL && strcmp((a), (b)) == 0)

/** Checks that a string contains a part. */
#define CHECK_CONTAINS(text, part) CHECK((text) != NULL && strstr((text), (part)) != NULL)

/** Checks two doubles within a tolerance. */
#define CHECK_NEAR(a, b, tol) CHECK(fabs((double)(a) - (double)(b)) <= (tol))

#endif

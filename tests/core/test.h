/*
** test.h -- the core's unit tests (cmocka).  Each test file exports its
** list; main.c runs them all as one group so the TAP output has one plan.
*/
#ifndef RV_TEST_H
#define RV_TEST_H

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>
#include <math.h>
#include <string.h>
#include "railvib.h"

#define PI 3.14159265358979323846
#define W(f) (2 * PI * (f))

typedef struct test_list {
  const struct CMUnitTest *tests;
  size_t n;
} test_list;

extern const test_list params_tests, model_tests, modes_tests, frf_tests,
  grid_tests, spectrum_tests, ranges_tests, tracks_tests, sim_tests, standards_tests,
  sigcomfort_tests, pool_tests, bending_tests, cinput_tests, general_tests, recording_tests,
  poles_tests;

/* |a/b - 1| <= rel, with a message naming both values */
#define assert_rel(a, b, rel) assert_rel_((a), (b), (rel), #a, __FILE__, __LINE__)
void assert_rel_(double a, double b, double rel, const char *what, const char *file, int line);
#define assert_near(a, b, tol) assert_near_((a), (b), (tol), #a, __FILE__, __LINE__)
void assert_near_(double a, double b, double tol, const char *what, const char *file, int line);

/* The reference vehicle built for a case (asserts success); _n with nb
** bending modes. */
void ref_model(rv_model *m, rv_case c, double ktr);
void ref_model_n(rv_model *m, rv_case c, double ktr, int nb);
/* An error whose message contains each of the given words (NULL-ended). */
void assert_error(rv_status st, rv_status want, const rv_error *e, ...);

#define LIST(name, arr) const test_list name = {arr, sizeof arr / sizeof arr[0]}

#endif

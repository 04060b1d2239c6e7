/*
** main.c -- runs every core test as one cmocka group.
*/
#include <stdio.h>
#include <stdlib.h>
#include "test.h"

void assert_rel_(double a, double b, double rel, const char *what, const char *file, int line) {
  double d = b != 0 ? fabs(a / b - 1) : fabs(a);
  if (!(d <= rel)) {
    print_error("%s = %.10g, expected %.10g (relative difference %.3g > %.3g)\n",
                what, a, b, d, rel);
    _fail(file, line);
  }
}

void assert_near_(double a, double b, double tol, const char *what, const char *file, int line) {
  if (!(fabs(a - b) <= tol)) {
    print_error("%s = %.10g, expected %.10g +- %.3g\n", what, a, b, tol);
    _fail(file, line);
  }
}

void ref_model_n(rv_model *m, rv_case c, double ktr, int nb) {
  rv_params p;
  rv_error e;
  rv_params_default(&p);
  p.rodcase = c;
  p.ktr = ktr;
  p.bending = nb;
  assert_int_equal(rv_model_build(m, &p, &e), RV_OK);
}

void ref_model(rv_model *m, rv_case c, double ktr) {
  ref_model_n(m, c, ktr, 1);
}

void assert_error(rv_status st, rv_status want, const rv_error *e, ...) {
  va_list ap;
  const char *w;
  assert_int_equal(st, want);
  assert_int_equal(e->code, want);
  va_start(ap, e);
  while ((w = va_arg(ap, const char *)) != NULL) {
    if (strstr(e->msg, w) == NULL) {
      print_error("error message \"%s\" lacks \"%s\"\n", e->msg, w);
      va_end(ap);
      fail();
    }
  }
  va_end(ap);
}

int main(void) {
  const test_list *lists[] = {&params_tests, &model_tests, &modes_tests, &frf_tests,
                              &grid_tests, &spectrum_tests, &ranges_tests,
                              &tracks_tests, &sim_tests, &standards_tests,
                              &sigcomfort_tests, &pool_tests, &bending_tests,
                              &cinput_tests, &general_tests, &recording_tests, &poles_tests};
  size_t n = 0, k = 0;
  struct CMUnitTest *all;
  int failed;
  for (size_t i = 0; i < sizeof lists / sizeof lists[0]; i++) n += lists[i]->n;
  all = malloc(n * sizeof *all);
  if (all == NULL) return 1;
  for (size_t i = 0; i < sizeof lists / sizeof lists[0]; i++)
    for (size_t j = 0; j < lists[i]->n; j++) all[k++] = lists[i]->tests[j];
  failed = _cmocka_run_group_tests("railvib core", all, n, NULL, NULL);
  free(all);
  return failed ? 1 : 0;
}

/*
** rv_poles.c -- the carbody's poles, for placing a grid's panels.
**
** rv_modes_compute gives every mode with its shape, energy shares and
** name: an eigenproblem with vectors beside an undamped one, most of the
** cost of a grid built for one vehicle (a Monte Carlo builds one a
** sample; make bench says how much).  The panels need only where the
** poles are, so this solves for the eigenvalues alone, of the part of the
** vehicle that reaches the carbody: the coordinates coupled to it, found
** from the matrices' pattern.  A coordinate not coupled (a bogie's pitch
** without a rod) is exactly still in every carbody response, where the
** full modes would give it a kinetic energy share of 0 up to rounding.
*/
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_matrix.h>
#include "rv_poles.h"
#include "rv_bush.h"
#include "rv_math.h"

/* As in rv_modes.c: a root whose imaginary part is below 1e-9 of its
** modulus is real (overdamped), and no pole of an oscillation. */
#define REAL_TOL 1e-9

/* in[i]: coordinate i is coupled to the carbody's, directly or through
** others (a bushed rod couples every coordinate it stretches). */
static void coupled(const rv_model *m, int in[RV_NDOF_MAX]) {
  int grew = 1;
  for (int i = 0; i < m->n; i++) in[i] = i < RV_NCB(m);
  while (grew) {
    grew = 0;
    for (int i = 0; i < m->n; i++) {
      if (in[i]) continue;
      for (int j = 0; j < m->n && !in[i]; j++) {
        int link = m->K[i][j] != 0 || m->C[i][j] != 0;
        for (int k = 0; k < m->nbush; k++) link |= m->rod[k][i] != 0 && m->rod[k][j] != 0;
        if (in[j] && link) in[i] = grew = 1;
      }
    }
  }
}

static int by_abs(const void *a, const void *b) {
  double x = cabs(*(const double complex *)a), y = cabs(*(const double complex *)b);
  return (x > y) - (x < y);
}

rv_status rv_poles_body(const rv_model *m, double complex *s, int *n, rv_error *e) {
  const int n1 = m->n, dim = 2 * n1 + m->nbush;
  int in[RV_NDOF_MAX], keep[2 * RV_NDOF_MAX + 2], nk = 0, st;
  double *A = calloc((size_t)(dim * dim), sizeof *A);
  gsl_matrix *B = NULL;
  gsl_vector_complex *ev = NULL;
  gsl_eigen_nonsymm_workspace *ws = NULL;
  *n = 0;
  coupled(m, in);
  for (int i = 0; i < n1; i++) if (in[i]) keep[nk++] = i;
  for (int i = 0; i < n1; i++) if (in[i]) keep[nk++] = n1 + i;
  for (int k = 0; k < m->nbush; k++) {       /* a bush node: if its rod is coupled */
    int c = 0;
    for (int i = 0; i < n1; i++) c |= in[i] && m->rod[k][i] != 0;
    if (c) keep[nk++] = 2 * n1 + k;
  }
  if (A) {
    B = gsl_matrix_alloc((size_t)nk, (size_t)nk);
    ev = gsl_vector_complex_alloc((size_t)nk);
    ws = gsl_eigen_nonsymm_alloc((size_t)nk);
  }
  if (!A || !B || !ev || !ws) {
    st = rv_seterr(e, RV_ENOMEM, "grid: out of memory");
    goto done;
  }
  rv_bush_firstorder(m, A, dim);
  for (int i = 0; i < nk; i++)
    for (int j = 0; j < nk; j++) gsl_matrix_set(B, i, j, A[keep[i] * dim + keep[j]]);
  rv_gsl_quiet();
  if (gsl_eigen_nonsymm(B, ev, ws) != GSL_SUCCESS) {
    st = rv_seterr(e, RV_ENUMERIC, "grid: the damped eigenproblem did not converge");
    goto done;
  }
  for (int k = 0; k < nk; k++) {
    gsl_complex z = gsl_vector_complex_get(ev, (size_t)k);
    double complex p = GSL_REAL(z) + I * GSL_IMAG(z);
    if (cimag(p) > REAL_TOL * cabs(p) && *n < RV_POLES_MAX) s[(*n)++] = p;
  }
  qsort(s, (size_t)*n, sizeof *s, by_abs);
  st = RV_OK;
done:
  gsl_eigen_nonsymm_free(ws);
  gsl_vector_complex_free(ev);
  gsl_matrix_free(B);
  free(A);
  return st;
}

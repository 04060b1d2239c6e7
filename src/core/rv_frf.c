/*
** rv_frf.c -- solving (-w^2 M + i w C + K) Q = B.
*/
#include <math.h>
#include <string.h>
#include <gsl/gsl_complex.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_permutation.h>
#include "rv_frf.h"
#include "rv_math.h"

static double complex D(const rv_model *m, double omega, int i, int j) {
  double complex d = m->K[i][j] + I * omega * m->C[i][j];
  if (i == j) d -= omega * omega * m->M[i];
  return d;
}

rv_status rv_frf_solve(const rv_model *m, double omega, double V,
                       double complex Q[RV_NDOF], rv_error *e) {
  double a[2 * RV_NDOF * RV_NDOF], b[2 * RV_NDOF], x[2 * RV_NDOF];
  size_t perm_data[RV_NDOF];
  double complex B[RV_NDOF];
  gsl_matrix_complex_view A = gsl_matrix_complex_view_array(a, RV_NDOF, RV_NDOF);
  gsl_vector_complex_view bv = gsl_vector_complex_view_array(b, RV_NDOF);
  gsl_vector_complex_view xv = gsl_vector_complex_view_array(x, RV_NDOF);
  gsl_permutation perm = {RV_NDOF, perm_data};
  int signum, st;
  rv_gsl_quiet();
  for (int i = 0; i < RV_NDOF; i++)
    for (int j = 0; j < RV_NDOF; j++) {
      double complex d = D(m, omega, i, j);
      a[2 * (i * RV_NDOF + j)] = creal(d);
      a[2 * (i * RV_NDOF + j) + 1] = cimag(d);
    }
  rv_model_input(m, omega, V, B);
  for (int i = 0; i < RV_NDOF; i++) { b[2 * i] = creal(B[i]); b[2 * i + 1] = cimag(B[i]); }
  st = gsl_linalg_complex_LU_decomp(&A.matrix, &perm, &signum);
  if (st == GSL_SUCCESS) st = gsl_linalg_complex_LU_solve(&A.matrix, &perm, &bv.vector, &xv.vector);
  if (st != GSL_SUCCESS)
    return rv_seterr(e, RV_ENUMERIC, "frf: the dynamic stiffness is singular at %g rad/s (%s)",
                     omega, gsl_strerror(st));
  for (int i = 0; i < RV_NDOF; i++) {
    Q[i] = x[2 * i] + I * x[2 * i + 1];
    if (!rv_finite(creal(Q[i])) || !rv_finite(cimag(Q[i])))
      return rv_seterr(e, RV_ENUMERIC, "frf: the response at %g rad/s is not finite", omega);
  }
  return RV_OK;
}

/* The bogie coordinates couple to each other only through the carbody and
** each bogie block of D is diagonal (K45 = C45 = K67 = C67 = 0), so D
** reduces exactly to a 3x3 Schur complement on the carbody coordinates.
** That makes the per-frequency work of a grid a few dozen operations
** instead of a 7x7 LU (see tests/bench: the ratio is measured there).
** This file is compiled with -fcx-limited-range (Makefile): the textbook
** complex product and quotient, without C's inf/NaN recovery.  Entries of D
** are finite for a built model, and the determinant and every result are
** checked for finiteness, so nothing can slip through. */
static rv_status singular(double omega, rv_error *e) {
  return rv_seterr(e, RV_ENUMERIC, "frf: the dynamic stiffness is singular at %g Hz",
                   omega / (2 * RV_PI));
}

rv_status rv_frf_wheels(const rv_model *m, double omega, double complex Qc[4][3],
                        rv_error *e) {
  double complex S[3][3], db[4], inv_db[4], Dcb[3][4], r[3][4], alpha;
  static const int bog[4] = {RV_ZB1, RV_THB1, RV_ZB2, RV_THB2};
  double ab = m->p.ab;
  /* unit displacement of wheelset j acts on bogie rows with a_j */
  const double aj[4][4] = {{1, ab, 0, 0}, {1, -ab, 0, 0}, {0, 0, 1, ab}, {0, 0, 1, -ab}};
  for (int b = 0; b < 4; b++) {
    db[b] = D(m, omega, bog[b], bog[b]);
    if (db[b] == 0) return singular(omega, e);
    inv_db[b] = 1 / db[b];          /* complex division is costly: once each */
    for (int i = 0; i < 3; i++) Dcb[i][b] = D(m, omega, i, bog[b]);
  }
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double complex s = D(m, omega, i, j);
      for (int b = 0; b < 4; b++) s -= Dcb[i][b] * Dcb[j][b] * inv_db[b];
      S[i][j] = s;
    }
  alpha = 2 * (m->p.kps + I * omega * m->p.cps);
  for (int i = 0; i < 3; i++)
    for (int w = 0; w < 4; w++) {
      double complex s = 0;
      for (int b = 0; b < 4; b++) s -= Dcb[i][b] * alpha * aj[w][b] * inv_db[b];
      r[i][w] = s;
    }
  /* 3x3 solve by the adjugate: no pivoting to decide for so small a system;
  ** tests/core/test_frf.c checks it against GSL's LU over the whole band. */
  {
    double complex c00 = S[1][1] * S[2][2] - S[1][2] * S[2][1];
    double complex c01 = S[1][2] * S[2][0] - S[1][0] * S[2][2];
    double complex c02 = S[1][0] * S[2][1] - S[1][1] * S[2][0];
    double complex det = S[0][0] * c00 + S[0][1] * c01 + S[0][2] * c02, inv;
    double complex A[3][3];
    if (det == 0 || !rv_finite(creal(det)) || !rv_finite(cimag(det))) return singular(omega, e);
    inv = 1 / det;
    A[0][0] = c00;
    A[0][1] = S[0][2] * S[2][1] - S[0][1] * S[2][2];
    A[0][2] = S[0][1] * S[1][2] - S[0][2] * S[1][1];
    A[1][0] = c01;
    A[1][1] = S[0][0] * S[2][2] - S[0][2] * S[2][0];
    A[1][2] = S[0][2] * S[1][0] - S[0][0] * S[1][2];
    A[2][0] = c02;
    A[2][1] = S[0][1] * S[2][0] - S[0][0] * S[2][1];
    A[2][2] = S[0][0] * S[1][1] - S[0][1] * S[1][0];
    for (int w = 0; w < 4; w++)
      for (int i = 0; i < 3; i++) {
        Qc[w][i] = (A[i][0] * r[0][w] + A[i][1] * r[1][w] + A[i][2] * r[2][w]) * inv;
        if (!rv_finite(creal(Qc[w][i])) || !rv_finite(cimag(Qc[w][i]))) return singular(omega, e);
      }
  }
  return RV_OK;
}

rv_status rv_frf_carbody(const rv_model *m, double omega, double V,
                         double complex H[3], rv_error *e) {
  double complex Q[RV_NDOF];
  rv_status st;
  if ((st = rv_frf_solve(m, omega, V, Q, e)) != RV_OK) return st;
  for (int i = 0; i < 3; i++) H[i] = -omega * omega * Q[i];
  return RV_OK;
}

rv_status rv_frf_point(const rv_model *m, double omega, double V, double x,
                       double complex *H, rv_error *e) {
  double complex Hc[3];
  rv_status st;
  if ((st = rv_model_check_x(m, x, e)) != RV_OK) return st;
  if ((st = rv_frf_carbody(m, omega, V, Hc, e)) != RV_OK) return st;
  *H = Hc[0] + (m->p.lc / 2 - x) * Hc[1] + rv_model_X(m, x) * Hc[2];
  return RV_OK;
}

rv_status rv_point_named(const rv_model *m, const char *name, double *x, rv_error *e) {
  if (name && strcmp(name, "middle") == 0) *x = m->p.lc / 2;
  else if (name && strcmp(name, "bogie1") == 0) *x = m->lc1;
  else if (name && strcmp(name, "bogie2") == 0) *x = m->lc2;
  else
    return rv_seterr(e, RV_ENAME,
                     "point: expected \"middle\", \"bogie1\", \"bogie2\" or a number in [0, %g], got \"%s\"",
                     m->p.lc, name ? name : "(null)");
  return RV_OK;
}

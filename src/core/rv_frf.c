/*
** rv_frf.c -- solving (-w^2 M + i w C + K) Q = B.
*/
#include <float.h>
#include <math.h>
#include <string.h>
#include <gsl/gsl_complex.h>
#include <gsl/gsl_blas.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_permutation.h>
#include "rv_frf.h"
#include "rv_math.h"
#include "rv_bush.h"

/* kr: the bushed rods' dynamic stiffness at omega (rv_bush.h), or NULL for
** a model with none.  A rod's a a^T is mostly zeros (a rod acts on its
** bogie's pitch and the carbody's pitch and modes): those terms are
** skipped, and a_i a_j first keeps D exactly symmetric. */
static inline double complex D(const rv_model *m, double omega, const double complex *kr, int i,
                               int j) {
  double complex d = CMPLX(m->K[i][j], omega * m->C[i][j]);
  if (i == j) d -= omega * omega * m->M[i];
  for (int k = 0; kr && k < m->nbush; k++) {
    double aa = m->rod[k][i] * m->rod[k][j];
    if (aa != 0) d += kr[k] * aa;
  }
  return d;
}

/* D(omega) into a, in GSL's complex layout, and its LU factors in place. */
static int lu_decomp(const rv_model *m, double omega, double *a, gsl_permutation *perm) {
  int n = m->n, signum;
  gsl_matrix_complex_view A = gsl_matrix_complex_view_array(a, (size_t)n, (size_t)n);
  double complex krv[2], *kr = m->nbush ? krv : NULL;
  rv_gsl_quiet();
  if (kr) rv_bush_dyn(m, omega, kr);
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      double complex d = D(m, omega, kr, i, j);
      a[2 * (i * n + j)] = creal(d);
      a[2 * (i * n + j) + 1] = cimag(d);
    }
  return gsl_linalg_complex_LU_decomp(&A.matrix, perm, &signum);
}

rv_status rv_frf_solve(const rv_model *m, double omega, double V,
                       double complex Q[RV_NDOF_MAX], rv_error *e) {
  double a[2 * RV_NDOF_MAX * RV_NDOF_MAX], b[2 * RV_NDOF_MAX], x[2 * RV_NDOF_MAX];
  size_t n = (size_t)m->n, perm_data[RV_NDOF_MAX];
  double complex B[RV_NDOF_MAX];
  gsl_matrix_complex_view A = gsl_matrix_complex_view_array(a, n, n);
  gsl_vector_complex_view bv = gsl_vector_complex_view_array(b, n);
  gsl_vector_complex_view xv = gsl_vector_complex_view_array(x, n);
  gsl_permutation perm = {n, perm_data};
  int st;
  rv_model_input(m, omega, V, B);
  for (int i = 0; i < m->n; i++) { b[2 * i] = creal(B[i]); b[2 * i + 1] = cimag(B[i]); }
  st = lu_decomp(m, omega, a, &perm);
  if (st == GSL_SUCCESS) st = gsl_linalg_complex_LU_solve(&A.matrix, &perm, &bv.vector, &xv.vector);
  if (st != GSL_SUCCESS)
    return rv_seterr(e, RV_ENUMERIC, "frf: the dynamic stiffness is singular at %g rad/s (%s)",
                     omega, gsl_strerror(st));
  for (int i = 0; i < m->n; i++) {
    Q[i] = x[2 * i] + I * x[2 * i + 1];
    if (!rv_finite(creal(Q[i])) || !rv_finite(cimag(Q[i])))
      return rv_seterr(e, RV_ENUMERIC, "frf: the response at %g rad/s is not finite", omega);
  }
  return RV_OK;
}

/* The bogie coordinates couple to each other only through the carbody and
** each bogie block of D is diagonal (K45 = C45 = K67 = C67 = 0), so D
** reduces exactly to a Schur complement on the carbody coordinates (3x3
** for one bending mode, 2 + N square for N).  That makes the per-frequency
** work of a grid a few dozen operations instead of a 7x7 LU (see
** tests/bench: the ratio is measured there).
** This file is compiled with -fcx-limited-range (Makefile): the textbook
** complex product and quotient, without C's inf/NaN recovery.  Entries of D
** are finite for a built model, and the determinant and every result are
** checked for finiteness, so nothing can slip through. */
static rv_status singular(double omega, rv_error *e) {
  return rv_seterr(e, RV_ENUMERIC, "frf: the dynamic stiffness is singular at %g Hz",
                   omega / (2 * RV_PI));
}

/* |re| + |im|: a magnitude within a factor sqrt 2 of |z|, without a root. */
static double mag1(double complex z) { return fabs(creal(z)) + fabs(cimag(z)); }

/* The structured solve's precision is estimated as it goes: eliminating a
** stiff spring beside a soft one cancels (S = Dcc - Dcb Dbb^-1 Dbc loses
** the ratio of the terms to the result), and so may the determinant.  Past
** this estimated relative error it is not trusted and the frequency is
** solved by GSL's LU, whose pivoting spreads no cancellation further.  At
** the reference vehicle the estimate is near 1e-14; at the parameters'
** range limits (rv_params.c) it stays below 1e-9. */
#define LOSS_MAX 1e-8

/* The whole system by GSL's LU for the four wheelset inputs (the fallback). */
static rv_status wheels_lu(const rv_model *m, double omega, double complex *Qc,
                           rv_error *e) {
  double a[2 * RV_NDOF_MAX * RV_NDOF_MAX], b[2 * RV_NDOF_MAX], x[2 * RV_NDOF_MAX];
  size_t n = (size_t)m->n, perm_data[RV_NDOF_MAX];
  gsl_matrix_complex_view A = gsl_matrix_complex_view_array(a, n, n);
  gsl_vector_complex_view bv = gsl_vector_complex_view_array(b, n);
  gsl_vector_complex_view xv = gsl_vector_complex_view_array(x, n);
  gsl_permutation perm = {n, perm_data};
  const int row[4] = {RV_ZB1(m), RV_ZB1(m), RV_ZB2(m), RV_ZB2(m)}, nc = RV_NCB(m);
  if (lu_decomp(m, omega, a, &perm) != GSL_SUCCESS) return singular(omega, e);
  for (int w = 0; w < 4; w++) {
    /* wheelset w displaces its bogie's bounce row by alpha, pitch by +-ab alpha */
    double complex alpha = rv_model_alpha(m, w / 2, omega);
    double complex bz = alpha, bt = (w % 2 == 0 ? 1 : -1) * m->bg[w / 2].ab * alpha;
    memset(b, 0, 2 * n * sizeof b[0]);
    b[2 * row[w]] = creal(bz); b[2 * row[w] + 1] = cimag(bz);
    b[2 * (row[w] + 1)] = creal(bt); b[2 * (row[w] + 1) + 1] = cimag(bt);
    if (gsl_linalg_complex_LU_solve(&A.matrix, &perm, &bv.vector, &xv.vector) != GSL_SUCCESS)
      return singular(omega, e);
    for (int i = 0; i < nc; i++) {
      double complex q = Qc[w * nc + i] = x[2 * i] + I * x[2 * i + 1];
      if (!rv_finite(creal(q)) || !rv_finite(cimag(q))) return singular(omega, e);
    }
  }
  return RV_OK;
}

/* The Schur complement S on the carbody coordinates and the right-hand
** sides r (one column per wheelset), with the cancellation measure: the
** largest sum of the terms of an S[i][i] (terms) beside the largest
** S[i][i] (smax).  Returns 1 to fall back to the LU, -1 if singular. */
typedef struct schur {
  int nc;
  double complex S[RV_NCB_MAX][RV_NCB_MAX], r[RV_NCB_MAX][4];
  double terms, smax;
} schur;

#define NSAT (4 + RV_NEQ_MAX)     /* the bogies' coordinates, then the items' */

/* D is symmetric (K and C are, M is diagonal, a bushed rod adds kr a a^T),
** so S is: its upper triangle, mirrored.  G = Dcb Dbb^-1 is formed once for
** S and for r.  The cancellation measure reads Dcb and Dbb^-1 themselves,
** so that its bound does not depend on how the products are grouped. */
static int reduce(const rv_model *m, double omega, schur *z) {
  double complex inv_db[NSAT], Dcb[RV_NCB_MAX][NSAT], G[RV_NCB_MAX][NSAT];
  int bog[NSAT] = {RV_ZB1(m), RV_THB1(m), RV_ZB2(m), RV_THB2(m)}, nc = z->nc;
  const int ns = 4 + m->neq;
  double complex krv[2], *kr = m->nbush ? krv : NULL;
  z->terms = z->smax = 0;
  for (int j = 0; j < m->neq; j++) bog[4 + j] = RV_ZE(m, j);
  if (kr) rv_bush_dyn(m, omega, kr);
  for (int b = 0; b < ns; b++) {
    double complex db = D(m, omega, kr, bog[b], bog[b]);
    if (db == 0) return -1;
    inv_db[b] = 1 / db;             /* complex division is costly: once each */
    /* |db|^2 past the range of double makes the limited-range quotient 0 */
    if (inv_db[b] == 0) return 1;
    for (int i = 0; i < nc; i++) {
      Dcb[i][b] = D(m, omega, kr, i, bog[b]);
      G[i][b] = Dcb[i][b] * inv_db[b];
    }
  }
  for (int i = 0; i < nc; i++)
    for (int j = i; j < nc; j++) {
      double complex s = D(m, omega, kr, i, j);
      for (int b = 0; b < ns; b++) s -= G[i][b] * Dcb[j][b];
      z->S[i][j] = z->S[j][i] = s;
    }
  /* The cancellation is measured on the diagonal (D is symmetric with a
  ** semi-definite stiffness and damping and a diagonal mass, so its
  ** off-diagonal terms are bounded by the diagonal ones), with magnitudes
  ** bounded in real arithmetic. */
  {
    double mi[NSAT];
    for (int b = 0; b < ns; b++) mi[b] = mag1(inv_db[b]);
    for (int i = 0; i < nc; i++) {
      /* |D[i][i]| <= |S[i][i]| + the rest: within a factor 2, for free */
      double si = mag1(z->S[i][i]), sum = 2 * si;
      for (int b = 0; b < ns; b++) sum += 2 * mag1(Dcb[i][b]) * mag1(Dcb[i][b]) * mi[b];
      if (sum > z->terms) z->terms = sum;
      if (si > z->smax) z->smax = si;
    }
  }
  /* wheelset 2g (2g + 1) of bogie g displaces that bogie's bounce row by
  ** alpha and its pitch row by +ab alpha (-ab alpha), and no other row */
  for (int g = 0; g < 2; g++) {
    double complex alpha = rv_model_alpha(m, g, omega);
    double ab = m->bg[g].ab;
    for (int i = 0; i < nc; i++) {
      double complex u = G[i][2 * g], v = ab * G[i][2 * g + 1];
      z->r[i][2 * g] = -alpha * (u + v);
      z->r[i][2 * g + 1] = -alpha * (u - v);
    }
  }
  return 0;
}

/* 3x3 (one bending mode) by the adjugate: no pivoting to decide for so
** small a system; tests/core/test_frf.c checks it against GSL's LU over
** the whole band.  Returns 1 to fall back to the LU, -1 if singular. */
static int solve3(const schur *z, double complex *Qc) {
  const double complex (*S)[RV_NCB_MAX] = z->S;
  /* S is symmetric (reduce), and so is its adjugate A: six cofactors */
  double complex c00 = S[1][1] * S[2][2] - S[1][2] * S[1][2];
  double complex c01 = S[1][2] * S[0][2] - S[0][1] * S[2][2];
  double complex c02 = S[0][1] * S[1][2] - S[1][1] * S[0][2];
  double complex p0 = S[0][0] * c00, p1 = S[0][1] * c01, p2 = S[0][2] * c02;
  double complex det = p0 + p1 + p2, inv;
  double complex A[3][3];
  double dsum = mag1(p0) + mag1(p1) + mag1(p2);
  if (det == 0 || !rv_finite(creal(det)) || !rv_finite(cimag(det))) return -1;
  /* relative error of S (cancellation) times the determinant's amplification,
  ** without a quotient, and so that an overflow or a NaN falls back */
  if (!(DBL_EPSILON * (z->terms + z->smax) * dsum <= LOSS_MAX * z->smax * mag1(det)))
    return 1;
  inv = 1 / det;
  if (inv == 0) return 1;
  A[0][0] = c00;
  A[0][1] = A[1][0] = c01;
  A[0][2] = A[2][0] = c02;
  A[1][1] = S[0][0] * S[2][2] - S[0][2] * S[0][2];
  A[1][2] = A[2][1] = S[0][2] * S[0][1] - S[0][0] * S[1][2];
  A[2][2] = S[0][0] * S[1][1] - S[0][1] * S[0][1];
  for (int w = 0; w < 4; w++)
    for (int i = 0; i < 3; i++) {
      double complex q = Qc[w * 3 + i] =
        (A[i][0] * z->r[0][w] + A[i][1] * z->r[1][w] + A[i][2] * z->r[2][w]) * inv;
      if (!rv_finite(creal(q)) || !rv_finite(cimag(q))) return -1;
    }
  return 0;
}

/* Any other size (no bending mode, or several) by GSL's LU of S, after
** the same check of S's cancellation (the pivoting spreads none further).
** The four right-hand sides go through the triangular factors together (a
** vector at a time, those solves were two thirds of the time); a zero
** pivot makes a result not finite, and that falls back. */
static int solve_lu(const schur *z, double complex *Qc) {
  double a[2 * RV_NCB_MAX * RV_NCB_MAX], b[2 * RV_NCB_MAX * 4];
  size_t nc = (size_t)z->nc, perm_data[RV_NCB_MAX];
  gsl_matrix_complex_view A = gsl_matrix_complex_view_array(a, nc, nc);
  gsl_matrix_complex_view B = gsl_matrix_complex_view_array(b, nc, 4);
  gsl_permutation perm = {nc, perm_data};
  int signum;
  if (!(DBL_EPSILON * (z->terms + z->smax) <= LOSS_MAX * z->smax)) return 1;
  for (int i = 0; i < z->nc; i++)
    for (int j = 0; j < z->nc; j++) {
      a[2 * (i * z->nc + j)] = creal(z->S[i][j]);
      a[2 * (i * z->nc + j) + 1] = cimag(z->S[i][j]);
    }
  rv_gsl_quiet();
  if (gsl_linalg_complex_LU_decomp(&A.matrix, &perm, &signum) != GSL_SUCCESS) return 1;
  for (int i = 0; i < z->nc; i++)          /* row i of P r, as LU_solve permutes */
    for (int w = 0; w < 4; w++) {
      double complex y = z->r[perm_data[i]][w];
      b[2 * (4 * i + w)] = creal(y);
      b[2 * (4 * i + w) + 1] = cimag(y);
    }
  if (gsl_blas_ztrsm(CblasLeft, CblasLower, CblasNoTrans, CblasUnit, GSL_COMPLEX_ONE,
                     &A.matrix, &B.matrix) != GSL_SUCCESS ||
      gsl_blas_ztrsm(CblasLeft, CblasUpper, CblasNoTrans, CblasNonUnit, GSL_COMPLEX_ONE,
                     &A.matrix, &B.matrix) != GSL_SUCCESS)
    return 1;
  for (int w = 0; w < 4; w++)
    for (int i = 0; i < z->nc; i++) {
      double complex q = Qc[w * z->nc + i] = b[2 * (4 * i + w)] + I * b[2 * (4 * i + w) + 1];
      if (!rv_finite(creal(q)) || !rv_finite(cimag(q))) return 1;
    }
  return 0;
}

rv_status rv_frf_wheels(const rv_model *m, double omega, double complex *Qc,
                        rv_error *e) {
  schur z;
  int rc;
  z.nc = RV_NCB(m);
  rc = reduce(m, omega, &z);
  if (rc == 0) rc = z.nc == 3 ? solve3(&z, Qc) : solve_lu(&z, Qc);
  if (rc < 0) return singular(omega, e);
  if (rc > 0) return wheels_lu(m, omega, Qc, e);
  return RV_OK;
}

rv_status rv_frf_carbody(const rv_model *m, double omega, double V,
                         double complex H[RV_NCB_MAX], rv_error *e) {
  double complex Q[RV_NDOF_MAX];
  rv_status st;
  if ((st = rv_frf_solve(m, omega, V, Q, e)) != RV_OK) return st;
  for (int i = 0; i < RV_NCB(m); i++) H[i] = -omega * omega * Q[i];
  return RV_OK;
}

rv_status rv_frf_point(const rv_model *m, double omega, double V, double x,
                       double complex *H, rv_error *e) {
  double complex Hc[RV_NCB_MAX];
  double c[RV_NCB_MAX];
  rv_status st;
  int j = rv_model_equip_of(m, x);
  if ((st = rv_model_check_x(m, x, e)) != RV_OK) return st;
  if (j >= 0) {                          /* an item's own bounce */
    double complex Q[RV_NDOF_MAX];
    if ((st = rv_frf_solve(m, omega, V, Q, e)) != RV_OK) return st;
    *H = -omega * omega * Q[RV_ZE(m, j)];
    return RV_OK;
  }
  if ((st = rv_frf_carbody(m, omega, V, Hc, e)) != RV_OK) return st;
  rv_model_point(m, x, c);
  *H = rv_point_w(RV_NCB(m), c, Hc);
  return RV_OK;
}

const char *const rv_point_names[] = {"middle", "bogie1", "bogie2", "equipment1", "equipment2",
                                      "equipment3", "equipment4", NULL};
_Static_assert(RV_NEQ_MAX == 4, "a point name per equipment item");

rv_status rv_point_named(const rv_model *m, const char *name, double *x, rv_error *e) {
  const double at[] = {m->p.lc / 2, m->lc1, m->lc2};     /* in rv_point_names' order */
  for (int i = 0; name != NULL && rv_point_names[i] != NULL; i++)
    if (strcmp(name, rv_point_names[i]) == 0) {
      if (i >= 3) {                      /* an item's own: if the vehicle has it */
        *x = RV_POINT_EQUIP(i - 2);
        if (rv_model_equip_of(m, *x) >= 0) return RV_OK;
        return rv_seterr(e, RV_ENAME, "point \"%s\": the vehicle has no equipment item %d "
                         "(vehicle{equipment = {...}} hangs them)", name, i - 2);
      }
      *x = at[i];
      return RV_OK;
    }
  return rv_seterr(e, RV_ENAME,
                   "point: expected \"%s\", \"%s\", \"%s\" or a number in [0, %g], got \"%s\"",
                   rv_point_names[0], rv_point_names[1], rv_point_names[2], m->p.lc,
                   name ? name : "(null)");
}

/*
** rv_poles.c -- the carbody's poles, for placing a grid's panels.
**
** rv_modes_compute gives every mode with its normalised shape, energy
** shares, name and matching undamped mode: two eigenproblems and the
** naming, most of the cost of a grid built for one vehicle (a Monte Carlo
** builds one a sample; make bench says how much).  The panels need only
** the poles that reach the carbody: this solves the damped eigenproblem of
** the part of the vehicle coupled to the carbody (the coordinates found
** from the matrices' pattern; a bogie's pitch without a rod is not), and
** keeps the modes whose carbody share of kinetic energy is not 0 up to
** rounding, as rv_modes_compute's shares would say.  Eigenvalues alone
** tell that for most vehicles (may_miss_body); the shapes are solved only
** for a pole near a satellite's own root.
*/
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_matrix.h>
#include "rv_poles.h"
#include "rv_bush.h"
#include "rv_math.h"

/* A pole whose satellite equation d_i(s) is below 1e-6 of its terms is
** near that satellite's own root (may_miss_body).  For a satellite coupled
** to the carbody by kappa, d_i(s) = kappa^2 / D_cc(s), and the carbody's
** share of the mode's energy is about that residual over the carbody's
** detuning |D_cc| / (M_c |s|^2) (the reference vehicle's in-phase bogie
** pitch: share 8.8e-4, residual 3.2e-4; a bogie pitch without a rod:
** share 2e-23, residual 7e-15): a share below RV_POLES_BODY_SHARE leaves a
** residual six orders below this unless the carbody is detuned a million
** times.  Anything nearer is decided by the shapes. */
#define NEAR_ROOT 1e-6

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

/* Whether a mode at s might leave the carbody still.  One that does moves
** the satellites alone (the bogies' coordinates, the items), and they
** couple to each other only through the carbody (rv_frf.c: their block of
** the dynamic stiffness is diagonal, a bushed rod's a a^T too, a rod
** acting on one bogie's pitch), so s is then a root of one of their own
** d_i(s) = k_ii + s c_ii + s^2 m_i (+ the bushed rod's kr(s) a_i^2).
** Anywhere else the carbody moves; near a root it may move too little,
** and the shapes must say. */
static int may_miss_body(const rv_model *m, const int *keep, int nq, double complex s) {
  double complex kr[2];
  rv_bush_dyn_s(m, s, kr);
  for (int k = 0; k < nq; k++) {
    int i = keep[k];
    double complex d;
    double scale;
    if (i < RV_NCB(m)) continue;
    d = m->K[i][i] + s * m->C[i][i] + s * s * m->M[i];
    scale = fabs(m->K[i][i]) + cabs(s) * fabs(m->C[i][i]) + cabs(s) * cabs(s) * m->M[i];
    for (int b = 0; b < m->nbush; b++) {
      double aa = m->rod[b][i] * m->rod[b][i];
      d += kr[b] * aa;
      scale += cabs(kr[b]) * aa;
    }
    if (cabs(d) <= NEAR_ROOT * scale) return 1;
  }
  return 0;
}

/* The carbody's share of the kinetic energy of eigenvector k, whose first
** entries are the displacements of the kept coordinates keep[0 .. nq). */
static double body_share(const rv_model *m, const gsl_matrix_complex *V, size_t k,
                         const int *keep, int nq) {
  double body = 0, all = 0;
  for (int i = 0; i < nq; i++) {
    double e = m->M[keep[i]] * gsl_complex_abs2(gsl_matrix_complex_get(V, (size_t)i, k));
    all += e;
    if (keep[i] < RV_NCB(m)) body += e;
  }
  return all > 0 ? body / all : 0;
}

/* The first-order form's rows and columns to keep: the coupled
** coordinates' displacements (*nq of them), their velocities, and the
** nodes of the bushed rods among them; how many. */
static int kept(const rv_model *m, int keep[2 * RV_NDOF_MAX + 2], int *nq) {
  int in[RV_NDOF_MAX], nk = 0;
  coupled(m, in);
  for (int i = 0; i < m->n; i++) if (in[i]) keep[nk++] = i;
  *nq = nk;
  for (int i = 0; i < m->n; i++) if (in[i]) keep[nk++] = m->n + i;
  for (int k = 0; k < m->nbush; k++) {
    int c = 0;
    for (int i = 0; i < m->n; i++) c |= in[i] && m->rod[k][i] != 0;
    if (c) keep[nk++] = 2 * m->n + k;
  }
  return nk;
}

/* The poles of the kept part, with their shapes' carbody shares (vectors)
** or without; *missed: some pole may leave the carbody still. */
static rv_status solve(const rv_model *m, const int *keep, int nk, int nq, int vectors,
                       double complex *s, int *n, int *missed, rv_error *e) {
  const int dim = 2 * m->n + m->nbush;
  double *A = calloc((size_t)(dim * dim), sizeof *A);
  gsl_matrix *B = A ? gsl_matrix_alloc((size_t)nk, (size_t)nk) : NULL;
  gsl_vector_complex *ev = B ? gsl_vector_complex_alloc((size_t)nk) : NULL;
  gsl_matrix_complex *V = ev && vectors ? gsl_matrix_complex_alloc((size_t)nk, (size_t)nk) : NULL;
  gsl_eigen_nonsymm_workspace *w = ev && !vectors ? gsl_eigen_nonsymm_alloc((size_t)nk) : NULL;
  gsl_eigen_nonsymmv_workspace *wv = V ? gsl_eigen_nonsymmv_alloc((size_t)nk) : NULL;
  rv_status st = RV_OK;
  *n = *missed = 0;
  if (!(vectors ? wv != NULL : w != NULL)) {
    st = rv_seterr(e, RV_ENOMEM, "grid: out of memory");
    goto done;
  }
  rv_bush_firstorder(m, A, dim);
  for (int i = 0; i < nk; i++)
    for (int j = 0; j < nk; j++) gsl_matrix_set(B, i, j, A[keep[i] * dim + keep[j]]);
  rv_gsl_quiet();
  if ((vectors ? gsl_eigen_nonsymmv(B, ev, V, wv) : gsl_eigen_nonsymm(B, ev, w)) != GSL_SUCCESS) {
    st = rv_seterr(e, RV_ENUMERIC, "grid: the damped eigenproblem did not converge");
    goto done;
  }
  for (int k = 0; k < nk; k++) {
    gsl_complex z = gsl_vector_complex_get(ev, (size_t)k);
    double complex p = GSL_REAL(z) + I * GSL_IMAG(z);
    if (!(cimag(p) > RV_REAL_TOL * cabs(p)) || *n == RV_POLES_MAX) continue;
    if (vectors && body_share(m, V, (size_t)k, keep, nq) < RV_POLES_BODY_SHARE) continue;
    if (!vectors && may_miss_body(m, keep, nq, p)) *missed = 1;
    s[(*n)++] = p;
  }
done:
  gsl_eigen_nonsymmv_free(wv);
  gsl_eigen_nonsymm_free(w);
  gsl_matrix_complex_free(V);
  gsl_vector_complex_free(ev);
  gsl_matrix_free(B);
  free(A);
  return st;
}

rv_status rv_poles_body(const rv_model *m, double complex *s, int *n, rv_error *e) {
  int keep[2 * RV_NDOF_MAX + 2], nq, nk = kept(m, keep, &nq), missed = 1;
  rv_status st = RV_OK;
  st = solve(m, keep, nk, nq, 0, s, n, &missed, e);
  if (st == RV_OK && missed) st = solve(m, keep, nk, nq, 1, s, n, &missed, e);
  if (st == RV_OK) qsort(s, (size_t)*n, sizeof *s, by_abs);
  return st;
}

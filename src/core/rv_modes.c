/*
** rv_modes.c -- damped and undamped modes, and their names.
*/
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_matrix.h>
#include "rv_modes.h"
#include "rv_bush.h"
#include "rv_math.h"

#define N (m->n)
#define N2 (2 * m->n)

/* Two eigenvalues within 1e-8 of each other (relative) are one, repeated:
** the bogies' pitch without a rod, equal in exact arithmetic, come out
** 1e-15 apart; the reference vehicle's nearest distinct pair (the bogies'
** pitch, in and out of phase, with the rod) is 4e-3 apart. */
#define SAME_TOL 1e-8
/* A bogie whose share of a bogie mode's energy is below 10 % does not
** take part in it ("bogie 1 pitch" rather than "bogie pitch, in phase"). */
#define BOGIE_SHARE 0.1
/* A localised basis vector smaller than this (its shape entries are of
** order 1) means the pair's two shapes were parallel, not separable. */
#define SEP_TOL 1e-9

/* An eigenproblem that does not converge: the usual cause is coordinates
** whose stiffness per mass differ by hundreds of orders of magnitude (a
** mass of 1e-200 kg on the reference springs); say which two. */
static rv_status no_convergence(const rv_model *m, const char *which, rv_error *e) {
  int lo = -1, hi = -1;
  for (int i = 0; i < N; i++) {
    double r = m->K[i][i] / m->M[i];
    if (!(r > 0)) continue;
    if (lo < 0 || r < m->K[lo][lo] / m->M[lo]) lo = i;
    if (hi < 0 || r > m->K[hi][hi] / m->M[hi]) hi = i;
  }
  if (lo < 0)
    return rv_seterr(e, RV_ENUMERIC, "modes: the %s eigenproblem did not converge", which);
  return rv_seterr(e, RV_ENUMERIC,
                   "modes: the %s eigenproblem did not converge: stiffness per mass spans "
                   "%.3g (%s) to %.3g (%s) 1/s^2, masses or inertias far too small beside "
                   "their springs", which, m->K[lo][lo] / m->M[lo], rv_coord_name(m, lo),
                   m->K[hi][hi] / m->M[hi], rv_coord_name(m, hi));
}

/* Undamped: K phi = w^2 M phi, a symmetric-definite problem. */
static rv_status undamped(const rv_model *m, rv_modes *out, rv_error *e) {
  size_t n = (size_t)m->n;
  gsl_matrix *K = gsl_matrix_alloc(n, n), *M = gsl_matrix_calloc(n, n);
  gsl_matrix *V = gsl_matrix_alloc(n, n);
  gsl_vector *w2 = gsl_vector_alloc(n);
  gsl_eigen_gensymmv_workspace *ws = gsl_eigen_gensymmv_alloc(n);
  rv_status st = RV_OK;
  if (!K || !M || !V || !w2 || !ws) {
    st = rv_seterr(e, RV_ENOMEM, "modes: out of memory");
    goto done;
  }
  for (int i = 0; i < N; i++) {
    gsl_matrix_set(M, i, i, m->M[i]);
    for (int j = 0; j < N; j++) gsl_matrix_set(K, i, j, m->Ks[i][j]);   /* bushed rods: series springs */
  }
  if (gsl_eigen_gensymmv(K, M, w2, V, ws) != GSL_SUCCESS) {
    st = no_convergence(m, "undamped", e);
    goto done;
  }
  gsl_eigen_gensymmv_sort(w2, V, GSL_EIGEN_SORT_VAL_ASC);
  for (int k = 0; k < N; k++) {
    double l = gsl_vector_get(w2, k), big = 0;
    out->f_undamped[k] = l > 0 ? sqrt(l) / (2 * RV_PI) : 0;
    for (int i = 0; i < N; i++)
      if (fabs(gsl_matrix_get(V, i, k)) > fabs(big)) big = gsl_matrix_get(V, i, k);
    for (int i = 0; i < N; i++)
      out->shape_undamped[k][i] = big != 0 ? gsl_matrix_get(V, i, k) / big : 0;
  }
done:
  gsl_eigen_gensymmv_free(ws);
  gsl_vector_free(w2);
  gsl_matrix_free(V);
  gsl_matrix_free(M);
  gsl_matrix_free(K);
  return st;
}

/* Name a mode after the coordinate group holding most kinetic energy: the
** carbody's bounce, pitch, each bending mode, the bogies' bounce, pitch. */
static void name_mode(const rv_model *m, rv_mode *md) {
  const double *E = md->energy;
  const int zb1 = RV_ZB1(m), tb1 = RV_THB1(m), zb2 = RV_ZB2(m), tb2 = RV_THB2(m);
  const int nb = m->nb, ng = 4 + nb + m->neq;
  double g[4 + RV_NBEND_MAX + RV_NEQ_MAX];
  int k = 0;
  for (int i = 0; i < 2 + nb; i++) g[i] = E[i];
  g[2 + nb] = E[zb1] + E[zb2];
  g[3 + nb] = E[tb1] + E[tb2];
  for (int j = 0; j < m->neq; j++) g[4 + nb + j] = E[RV_ZE(m, j)];
  for (int i = 1; i < ng; i++)
    if (g[i] > g[k]) k = i;
  if (k >= 4 + nb) {                    /* an equipment item, by its number */
    snprintf(md->name, sizeof md->name, "equipment %d bounce", m->eqslot[k - 4 - nb] + 1);
  } else if (k >= 2 + nb) {
    int bounce = k == 2 + nb, a = bounce ? zb1 : tb1, b = bounce ? zb2 : tb2;
    const char *bog = bounce ? "bounce" : "pitch";
    if (E[a] < BOGIE_SHARE * g[k])
      snprintf(md->name, sizeof md->name, "bogie 2 %s", bog);
    else if (E[b] < BOGIE_SHARE * g[k])
      snprintf(md->name, sizeof md->name, "bogie 1 %s", bog);
    else {
      double c = creal(md->shape[a] * conj(md->shape[b]));
      snprintf(md->name, sizeof md->name, "bogie %s, %s", bog,
               c >= 0 ? "in phase" : "out of phase");
    }
  } else if (k >= RV_TC) {
    rv_mode_bending_name(k - RV_TC + 1, md->name, sizeof md->name);
  } else {
    snprintf(md->name, sizeof md->name, "%s", k == RV_ZC ? "carbody bounce" : "carbody pitch");
  }
}

void rv_mode_bending_name(int n, char *buf, size_t size) {
  if (n == 1) snprintf(buf, size, "carbody bending");
  else snprintf(buf, size, "carbody bending %d%s", n, n % 2 == 0 ? ", antisymmetric" : "");
}

/* Mass-weighted modal assurance between an undamped and a damped shape. */
static double mac(const rv_model *m, const double *u, const double complex *d) {
  double complex c = 0;
  double nu = 0, nd = 0;
  for (int i = 0; i < N; i++) {
    c += m->M[i] * u[i] * d[i];
    nu += m->M[i] * u[i] * u[i];
    nd += m->M[i] * creal(d[i] * conj(d[i]));
  }
  return nu > 0 && nd > 0 ? creal(c * conj(c)) / (nu * nd) : 0;
}

/* The shape's reference displacement: the vertical displacement of largest
** modulus among the carbody's ends and middle (x = 0, lc/2, lc) and the
** bogies' ends (above each wheelset, zb +- ab thb), so that a normalised
** shape reads in metres per metre there whatever mixes metres and radians;
** the largest entry if all of those are still (no such mode is known). */
static double complex reference(const rv_model *m, const double complex *q) {
  const double x[3] = {0, m->p.lc / 2, m->p.lc};
  double c[RV_NCB_MAX];
  double complex big = 0, w;
  for (int k = 0; k < 3; k++) {
    rv_model_point(m, x[k], c);
    w = rv_point_w(RV_NCB(m), c, q);
    if (cabs(w) > cabs(big)) big = w;
  }
  for (int b = 0; b < 2; b++)
    for (int s = -1; s <= 1; s += 2) {
      int zb = b == 0 ? RV_ZB1(m) : RV_ZB2(m);
      w = q[zb] + s * m->bg[b].ab * q[zb + 1];
      if (cabs(w) > cabs(big)) big = w;
    }
  if (!(cabs(big) > 0))
    for (int i = 0; i < m->n; i++)
      if (cabs(q[i]) > cabs(big)) big = q[i];
  return big;
}

/* Normalise a shape (its reference displacement 1, real), share out its
** kinetic energy, match the undamped mode it resembles most, and name it. */
static void finish_mode(const rv_model *m, const rv_modes *ms, rv_mode *md) {
  double complex big = reference(m, md->shape);
  double tot = 0, best = -1;
  for (int i = 0; i < N; i++) {
    if (big != 0) md->shape[i] /= big;
    md->energy[i] = m->M[i] * creal(md->shape[i] * conj(md->shape[i]));
    tot += md->energy[i];
  }
  for (int i = 0; i < N; i++) md->energy[i] = tot > 0 ? md->energy[i] / tot : 0;
  for (int k = 0; k < N; k++) {
    double c = mac(m, ms->shape_undamped[k], md->shape);
    if (c > best) { best = c; md->f_undamped = ms->f_undamped[k]; }
  }
  name_mode(m, md);
}

static void fill_mode(const rv_model *m, const rv_modes *ms, rv_mode *md,
                      double complex s, const gsl_vector_complex_view col) {
  md->s = s;
  md->f = cabs(s) / (2 * RV_PI);
  md->zeta = cabs(s) > 0 ? -creal(s) / cabs(s) : 0;
  for (int i = 0; i < N; i++) {
    gsl_complex z = gsl_vector_complex_get(&col.vector, i);
    md->shape[i] = GSL_REAL(z) + I * GSL_IMAG(z);
  }
  finish_mode(m, ms, md);
}

/* Two modes with one eigenvalue span a plane in which any basis is a pair
** of modes; the solver returns an arbitrary one (in the case "none" the two
** bogies pitch at one frequency, and mixtures of them come out).  Choose
** the basis localised on the two coordinates the pair moves most: each new
** shape is the combination that leaves one of them still. */
static void localise_pair(const rv_model *m, const rv_modes *ms, rv_mode *a, rv_mode *b) {
  double complex pa[RV_NDOF_MAX], pb[RV_NDOF_MAX];
  double e[RV_NDOF_MAX];
  int i1 = -1, i2 = -1;
  for (int i = 0; i < N; i++) {
    pa[i] = a->shape[i];
    pb[i] = b->shape[i];
    e[i] = a->energy[i] + b->energy[i];
    if (i1 < 0 || e[i] > e[i1]) { i2 = i1; i1 = i; }
    else if (i2 < 0 || e[i] > e[i2]) i2 = i;
  }
  if (i2 < i1) { int t = i1; i1 = i2; i2 = t; }      /* a moves the first coordinate */
  for (int i = 0; i < N; i++) {
    a->shape[i] = pa[i] * pb[i2] - pb[i] * pa[i2];     /* still at i2 */
    b->shape[i] = pa[i] * pb[i1] - pb[i] * pa[i1];     /* still at i1 */
  }
  {
    double na = 0, nb = 0;
    for (int i = 0; i < N; i++) { na += cabs(a->shape[i]); nb += cabs(b->shape[i]); }
    if (!(na > SEP_TOL) || !(nb > SEP_TOL)) {      /* not separable that way */
      for (int i = 0; i < N; i++) { a->shape[i] = pa[i]; b->shape[i] = pb[i]; }
    }
  }
  finish_mode(m, ms, a);
  finish_mode(m, ms, b);
}

/* Whether eigenvector k is a bush node's relaxation: its nodes' stretch
** far beyond the displacements it gives the rods (a mode of the masses
** stretches its rods as much as its nodes move). */
static int node_root(const rv_model *m, const gsl_matrix_complex *evec, int k) {
  double node = 0, rods = 0;
  for (int b = 0; b < m->nbush; b++) {
    double complex d = 0;
    gsl_complex u = gsl_matrix_complex_get(evec, (size_t)(N2 + b), (size_t)k);
    for (int i = 0; i < N; i++) {
      gsl_complex q = gsl_matrix_complex_get(evec, (size_t)i, (size_t)k);
      d += m->rod[b][i] * (GSL_REAL(q) + I * GSL_IMAG(q));
    }
    node += cabs(GSL_REAL(u) + I * GSL_IMAG(u));
    rods += cabs(d);
  }
  return node > 10 * rods;
}

static int by_f(const void *a, const void *b) {
  double fa = ((const rv_mode *)a)->f, fb = ((const rv_mode *)b)->f;
  return (fa > fb) - (fa < fb);
}

rv_status rv_modes_compute(const rv_model *m, rv_modes *out, rv_error *e) {
  gsl_matrix *A;
  gsl_vector_complex *ev;
  gsl_matrix_complex *evec;
  gsl_eigen_nonsymmv_workspace *ws;
  rv_status st;
  const int dim = N2 + m->nbush;          /* bushed rods' nodes: first order */
  rv_gsl_quiet();
  memset(out, 0, sizeof *out);
  if ((st = undamped(m, out, e)) != RV_OK) return st;
  A = gsl_matrix_calloc((size_t)dim, (size_t)dim);
  ev = gsl_vector_complex_alloc((size_t)dim);
  evec = gsl_matrix_complex_alloc((size_t)dim, (size_t)dim);
  ws = gsl_eigen_nonsymmv_alloc((size_t)dim);
  if (!A || !ev || !evec || !ws) {
    st = rv_seterr(e, RV_ENOMEM, "modes: out of memory");
    goto done;
  }
  /* first-order form: d/dt [q; v] = [0 I; -M^-1 K  -M^-1 C] [q; v] */
  rv_bush_firstorder(m, A->data, dim);
  if (gsl_eigen_nonsymmv(A, ev, evec, ws) != GSL_SUCCESS) {
    st = no_convergence(m, "damped", e);
    goto done;
  }
  for (int k = 0; k < dim; k++) {
    gsl_complex z = gsl_vector_complex_get(ev, k);
    double complex s = GSL_REAL(z) + I * GSL_IMAG(z);
    /* one of each complex pair; real (overdamped) roots one each, but a
    ** bush node's own relaxation, which moves no mass */
    if (cimag(s) < -RV_REAL_TOL * cabs(s)) continue;
    if (fabs(cimag(s)) <= RV_REAL_TOL * cabs(s)) s = creal(s);
    if (cimag(s) == 0 && node_root(m, evec, k)) continue;
    if (out->n >= N2) break;
    fill_mode(m, out, &out->mode[out->n++], s,
              gsl_matrix_complex_subcolumn(evec, (size_t)k, 0, (size_t)N));
  }
  qsort(out->mode, (size_t)out->n, sizeof out->mode[0], by_f);
  for (int k = 0; k + 1 < out->n; k++)
    if (cabs(out->mode[k].s - out->mode[k + 1].s) <= SAME_TOL * cabs(out->mode[k].s)) {
      localise_pair(m, out, &out->mode[k], &out->mode[k + 1]);
      k++;
    }
  st = RV_OK;
done:
  gsl_eigen_nonsymmv_free(ws);
  gsl_matrix_complex_free(evec);
  gsl_vector_complex_free(ev);
  gsl_matrix_free(A);
  return st;
}

int rv_modes_nearest(const rv_modes *ms, double f) {
  int best = -1;
  for (int k = 0; k < ms->n; k++)
    if (best < 0 || fabs(ms->mode[k].f - f) < fabs(ms->mode[best].f - f)) best = k;
  return best;
}

/*
** rv_bush.c -- the bushed rod: its dynamic stiffness, its node's rows of
** the first-order form, its static stretch.
*/
#include "rv_bush.h"

void rv_bush_dyn_s(const rv_model *m, double complex s, double complex kr[2]) {
  for (int k = 0; k < m->nbush; k++) {
    const rv_bogie *b = &m->bg[m->bushb[k]];
    double complex kc = b->ktr + s * b->ctr;
    kr[k] = 2 * b->kb * kc / (b->kb + kc);
  }
}

void rv_bush_dyn(const rv_model *m, double omega, double complex kr[2]) {
  rv_bush_dyn_s(m, I * omega, kr);
}

/* The rod's stretch d = a.q, for node k. */
static double stretch(const rv_model *m, int k, const double *q) {
  double d = 0;
  for (int i = 0; i < m->n; i++) d += m->rod[k][i] * q[i];
  return d;
}

void rv_bush_static(const rv_model *m, const double *q, double u[2]) {
  for (int k = 0; k < m->nbush; k++) {
    const rv_bogie *b = &m->bg[m->bushb[k]];
    u[k] = b->kb * stretch(m, k, q) / (b->kb + b->ktr);
  }
}

void rv_bush_firstorder(const rv_model *m, double *A, int dim) {
  const int n = m->n;
#define AT(i, j) A[(size_t)(i) * (size_t)dim + (size_t)(j)]
  for (int i = 0; i < n; i++) {
    AT(i, n + i) = 1.0;
    for (int j = 0; j < n; j++) {
      AT(n + i, j) = -m->K[i][j] / m->M[i];
      AT(n + i, n + j) = -m->C[i][j] / m->M[i];
    }
  }
  /* the bush's force 2 kb (d - u) on the structure; the node's rate
  ** u' = (kb d - (kb + ktr) u) / ctr, the same on both sides */
  for (int k = 0; k < m->nbush; k++) {
    const rv_bogie *b = &m->bg[m->bushb[k]];
    const double *a = m->rod[k];
    int ui = 2 * n + k;
    for (int i = 0; i < n; i++) {
      for (int j = 0; j < n; j++) AT(n + i, j) -= 2 * b->kb * a[i] * a[j] / m->M[i];
      AT(n + i, ui) = 2 * b->kb * a[i] / m->M[i];
      AT(ui, i) = b->kb * a[i] / b->ctr;
    }
    AT(ui, ui) = -(b->kb + b->ktr) / b->ctr;
  }
#undef AT
}

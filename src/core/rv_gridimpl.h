/*
** rv_gridimpl.h -- the prepared grid's layout, shared by rv_grid.c (the
** panels, the nodes' solves, the points) and rv_gridsum.c (one speed's
** sums).  Not public: callers see rv_grid.h.
*/
#ifndef RV_GRIDIMPL_H
#define RV_GRIDIMPL_H

#include <complex.h>
#include <stddef.h>
#include "rv_grid.h"
#include "rv_filon.h"
#include "rv_modes.h"

#define NGL RV_FILON_N    /* Gauss-Legendre nodes per panel */
#define NLAG 6            /* lags at most: 2ab/V, 2ac/V, 2(ac+ab)/V, 2(ac-ab)/V
                          ** (pp->nlag = 4), or six for bogies of different
                          ** wheelbases (rv_gridsum.c) */
#define NCOEF(pp) (1 + 2 * (pp)->nlag)   /* per point and node: c0, A_L as (re, im) */
#define NQC(m) (4 * RV_NCB(m))   /* per node: 4 wheelsets x (zc, thc, Tc ...) */
#define NPTCACHE RV_PREP_READY_MAX   /* points cached: a sweep's points stay */
#define MAXDEPTH 40       /* halvings of a base panel near a sharp resonance */
#define MAXREFINE 8       /* extra halvings for convergence checks */
#define MAXCLASS (MAXDEPTH + MAXREFINE + 1)
/* Panels between exact phases: a rotation by a unit complex number drifts
** by about an ulp, so 32 of them stay far below the quadrature's 1e-7. */
#define RESYNC 32

typedef struct ptcache {
  double x;
  double *c;              /* [NCOEF][node]: each coefficient contiguous */
} ptcache;

/* One speed's weights for the panels of one half-width (or one edge
** panel): w0 for c0 (Gauss-Legendre, or the band's part), and for each lag
** the Filon weights of exp(i omega T) about the panel's centre, all over pi. */
typedef struct rv_panelw {
  double w0[NGL], wr[NLAG][NGL], wi[NLAG][NGL];
} rv_panelw;

/* The caller's scratch for one evaluation: nothing in rv_prep changes. */
struct rv_prep_ws {
  rv_panelw cls[MAXCLASS];
  rv_panelw edge[2];
  size_t edgep[2];        /* the edge panels, or SIZE_MAX */
  size_t p0, p1;          /* the panels [p0, p1) the spectrum's support meets */
  double complex step[NLAG][MAXCLASS];   /* exp(i r_k T) for the lags made (two
                                      ** of four; each of six) */
  double complex off[NLAG][MAXCLASS][NGL];   /* exp(i r_k T x_i), where Gauss-Legendre's */
  double *G;              /* the spectrum at the nodes */
  size_t Gcap;
};

struct rv_prep {
  rv_model m;
  int nlag;               /* 4, or 6 when the bogies' wheelbases differ */
  double wa, wb;          /* band, rad/s */
  double complex sharp_s;   /* the sharpest resonance (0: none), for messages */
  double sharp_f, sharp_zeta;
  int refine;
  rv_filon fl;
  /* panels: centre and class k (half-width r0 / 2^k), ascending */
  size_t npan, need;      /* need > npan: the tree outgrew MAXNODES */
  double r0, rk[MAXCLASS], *pc;   /* rk[k] = r0 / 2^k */
  unsigned char *pk;
  unsigned long long classes;   /* bit k: a panel of class k exists */
  /* nodes (built on first use): frequency, its log, weight / pi, |Hab|^2 */
  size_t nnode;
  double *om, *lnw, *wq, *hab2;
  double complex *qc;     /* [node][wheelset][carbody coordinate] */
  ptcache pt[NPTCACHE];
  int npt, next;
  rv_prep_ws *ws;         /* rv_prep_eval's own */
};

/* Sums of G |H|^2 and G |Hab H|^2 / pi over the panels w->p0..p1 for npts
** points, their coefficients in coef[]; G = NULL: the track's closed form
** (ORE or FRA) inline, unbanded, its band being the panels and the edge
** panels' weights. */
void rv_grid_sum(const rv_prep *pp, rv_prep_ws *w, double V, const rv_track *t,
                 const double *G, size_t npts, const double *const *coef,
                 double *srms, double *snmv);
/* The acceleration at node k of the point of carbody coefficients cx per
** unit displacement of each wheelset, P[4]; eq >= 0: equipment item eq's
** own (hung at that point: railvib-model(7), GENERAL VEHICLE). */
static inline void rv_grid_point_P(const rv_prep *pp, size_t k, const double *cx, int eq,
                                   double complex P[4]) {
  int nc = RV_NCB(&pp->m);
  const double complex *q = pp->qc + (size_t)(4 * nc) * k;
  double w2 = pp->om[k] * pp->om[k];
  double complex f = eq >= 0 ? -w2 * rv_model_equip_T(&pp->m, eq, pp->om[k]) : -w2;
  for (int j = 0; j < 4; j++) P[j] = f * rv_point_w(nc, cx, q + nc * j);
}

/* The six-lag coefficients of a point (cx, eq as rv_grid_point_P) into c
** (bogies of different wheelbases). */
void rv_grid_coef6(const rv_prep *pp, const double *cx, int eq, double *c);
/* The lags at speed V, pp->nlag of them (rv_gridsum.c). */
void rv_grid_lags(const rv_prep *pp, double V, double T[NLAG]);
/* A closed form's constants at V: f = (A Oc^2 V^3, s1, s2), G = f0 /
** ((w^2 + s1)(w^2 + s2)); and a panel's spectrum from the nodes' G or
** the form. */
void rv_grid_form(const rv_track *t, double V, double f[3]);
static inline void rv_grid_spectrum(const rv_prep *pp, const double *G, size_t k0,
                                    const double f[3],
                      double g[NGL]) {
  if (G)
    for (int i = 0; i < NGL; i++) g[i] = G[k0 + i];
  else
    for (int i = 0; i < NGL; i++) {
      double w2 = pp->om[k0 + i] * pp->om[k0 + i];
      g[i] = f[0] / ((w2 + f[1]) * (w2 + f[2]));
    }
}
/* A panel's per-node factors for nlag lags: a0 = w0 G for c0, and for each
** lag q = 2 G W exp(i c T) (z the panel's phases), so that a point adds
** a0 c0 + Re sum_L A_L q_L. */
static inline void rv_grid_factors(const rv_panelw *pw, int nlag, const double complex z[NLAG],
                                   const double *g,
                     double a0[NGL], double qr[NLAG][NGL], double qi[NLAG][NGL]) {
  for (int i = 0; i < NGL; i++) a0[i] = pw->w0[i] * g[i];
  for (int L = 0; L < nlag; L++) {
    double zr = creal(z[L]), zi = cimag(z[L]);
    for (int i = 0; i < NGL; i++) {
      qr[L][i] = 2 * g[i] * (zr * pw->wr[L][i] - zi * pw->wi[L][i]);
      qi[L][i] = 2 * g[i] * (zr * pw->wi[L][i] + zi * pw->wr[L][i]);
    }
  }
}
/* The lanes' partial sums into each point's totals. */
static inline void rv_grid_total(size_t npts, double accr[][NGL],
                                 double accn[][NGL], double *srms, double *snmv) {
  for (size_t j = 0; j < npts; j++) {
    srms[j] = snmv[j] = 0;
    for (int i = 0; i < NGL; i++) {
      srms[j] += accr[j][i];
      snmv[j] += accn[j][i];
    }
  }
}

/* The six-lag sums (rv_gridsum6.c), as rv_grid_sum. */
void rv_grid_sum6(const rv_prep *pp, rv_prep_ws *w, double V, const rv_track *t,
                  const double *G, size_t npts, const double *const *coef,
                  double *srms, double *snmv);
/* One speed's weights and panels into w (a closed form's band edges
** inside panels integrated exactly there). */
void rv_grid_weights(const rv_prep *pp, rv_prep_ws *w, double V, const rv_track *t);

#endif

/*
** rv_grid.c -- prepared quadrature grids for RMS and NMV.
**
** |H(x, w)|^2 = c0 + 2 Re sum_L A_L exp(i w T_L), where the four lags T_L
** are 2ab/V, 2ac/V, 2(ac+ab)/V and 2(ac-ab)/V, and c0, A_L depend only on
** the model and the point (bogies of different wheelbases have six: the
** differences of the four wheelsets' delays, rv_gridsum.c).  A grid keeps, per node, the carbody response to
** each wheelset; per point it keeps c0 and A_L.  The nodes are composite
** Gauss-Legendre panels, graded: a base panel is halved until every pole of
** the response (the modes that reach the carbody) lies outside the ellipse
** in which its rule converges fast, and the weighting |Hab|^2 is resolved.
** The oscillating factors are integrated by Filon weights (rv_gridsum.c),
** so one grid serves every speed.
*/
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "rv_gridimpl.h"
#include "rv_frf.h"
#include "rv_modes.h"
#include "rv_poles.h"
#include "rv_habtree.h"
#include "rv_comfort.h"
#include "rv_math.h"

/* Nodes at most: 2^18 nodes keep 12 complex numbers each, 50 MB, a bound
** on the memory a single grid may take. */
#define MAXNODES (1u << 18)
/* The widest panel is the band / NBASE: the smooth filters and spectra
** need no more nodes than that. */
#define NBASE 8
/* A pole p of the integrand (a resonance at w + i |Re s|) must lie outside
** the Bernstein ellipse of sum of half-axes RHO_MIN about each panel: the
** 16-node interpolant's error is then below RHO_MIN^-16 = 1e-7 of the
** panel's integrand (tests/core/test_grid.c checks 1e-6 against a grid
** refined three times and against adaptive quadrature). */
#define RHO_MIN 2.75
/* A mode whose damping ratio is below 1e-12 is undamped for the grid: its
** half-power width is below the panels' rounding. */
#define UNDAMPED_ZETA 1e-12
/* A too-narrow resonance is "lightly damped" below this damping ratio;
** above it, it is narrow because its frequency is very low. */
#define LIGHT_ZETA 0.1
#define MAXPOLES 64

rv_status rv_band_check(double fmin, double fmax, rv_error *e) {
  if (!(fmin >= 0 && rv_finite(fmin)))
    return rv_seterr(e, RV_EINVAL, "band: fmin: expected a number >= 0 Hz, got %g", fmin);
  if (!(fmax > fmin && fmax <= RV_FMAX_LIMIT))
    return rv_seterr(e, RV_EINVAL, "band: fmax: expected fmin < fmax <= %g Hz (fmin = %g), got %g",
                     RV_FMAX_LIMIT, fmin, fmax);
  return RV_OK;
}

static void nodes_free(rv_prep *pp) {
  for (int i = 0; i < pp->npt; i++) free(pp->pt[i].c);
  free(pp->om); free(pp->lnw); free(pp->wq); free(pp->hab2); free(pp->qc);
}

void rv_prep_free(rv_prep *pp) {
  if (pp == NULL) return;
  nodes_free(pp);
  free(pp->pc);
  free(pp->pk);
  rv_prep_ws_free(pp->ws);
  free(pp);
}

const rv_model *rv_prep_model(const rv_prep *pp) { return &pp->m; }

size_t rv_prep_bytes(const rv_prep *pp) {
  size_t b;
  if (pp == NULL) return 0;
  b = sizeof *pp + sizeof *pp->ws + pp->npan * (sizeof *pp->pc + sizeof *pp->pk);
  if (pp->ws) b += pp->ws->Gcap * sizeof *pp->ws->G;
  if (pp->om) b += pp->nnode * (4 * sizeof(double) + (size_t)NQC(&pp->m) * sizeof(double complex));
  for (int k = 0; k < pp->npt; k++)
    if (pp->pt[k].c) b += pp->nnode * NCOEF(pp) * sizeof(double);
  return b;
}

rv_prep_ws *rv_prep_ws_new(void) { return calloc(1, sizeof(rv_prep_ws)); }

void rv_prep_ws_free(rv_prep_ws *w) {
  if (w == NULL) return;
  free(w->G);
  free(w);
}

/* A mode in the band with (next to) no damping: its peak is infinite.  Say
** which dampings are zero, or, when none is, that they are negligible
** beside the masses and stiffnesses (mc = 1e6 with the reference cmc). */
static rv_status undamped_mode(const rv_model *m, const rv_mode *md, rv_error *e) {
  const rv_params *p = &m->p;
  char zero[64] = "";
  if (p->cmc == 0) strcat(zero, " cmc");
  if (p->css == 0) strcat(zero, " css");
  else if (m->bg[1].css == 0) strcat(zero, " css2");
  if (p->cps == 0) strcat(zero, " cps");
  else if (m->bg[1].cps == 0) strcat(zero, " cps2");
  for (int j = 0; j < m->neq; j++)
    if (m->eq[j].c == 0) snprintf(zero + strlen(zero), sizeof zero - strlen(zero), " eq%d_c",
                                  m->eqslot[j] + 1);
  if (zero[0])
    return rv_seterr(e, RV_EINVAL,
                     "mode '%s' at %.4g Hz has no damping (zeta = %.3g), so RMS and NMV "
                     "diverge; give it damping (zero now:%s)", md->name, md->f, md->zeta, zero);
  return rv_seterr(e, RV_EINVAL,
                   "mode '%s' at %.4g Hz has a damping ratio of only %.3g, so RMS and NMV "
                   "diverge: the dampings (cmc = %g, css = %g, cps = %g N s/m) are negligible "
                   "beside the masses and stiffnesses", md->name, md->f, md->zeta,
                   p->cmc, p->css, p->cps);
}

/* The poles that shape the panels: each oscillating mode that reaches the
** carbody, at +-w + i |Re s|; the sharpest is kept for messages. */
typedef struct poles { int n; double re[MAXPOLES], im[MAXPOLES]; } poles;

/* Pole s (Im s > 0) into pl; the sharpest seen from the band so far is
** *sharpest wide (a peak outside the band is as wide as its distance). */
static void add_pole(rv_prep *pp, poles *pl, double complex s, double *sharpest) {
  double w = cimag(s), re = fabs(creal(s));
  double dist = w < pp->wa ? pp->wa - w : w > pp->wb ? w - pp->wb : 0;
  double width = re > dist ? re : dist;
  pl->re[pl->n] = w; pl->im[pl->n++] = re;
  pl->re[pl->n] = -w; pl->im[pl->n++] = re;
  if (width < *sharpest) {
    *sharpest = width;
    pp->sharp_s = s;
    pp->sharp_f = cabs(s) / (2 * RV_PI);
    pp->sharp_zeta = -creal(s) / cabs(s);
  }
}

/* Whether pole s is an undamped resonance inside the band. */
static int undamped_in_band(const rv_prep *pp, double complex s) {
  double w = cimag(s);
  return fabs(creal(s)) <= UNDAMPED_ZETA * w && w >= pp->wa && w <= pp->wb;
}

/* The poles from the full modes, which name them: for an undamped pole in
** the band (the error names its mode and the dampings that are 0), and
** for an eigenproblem rv_poles_body could not solve (whose message they
** give, naming the coordinates). */
static rv_status poles_from_modes(rv_prep *pp, poles *pl, double *sharpest, rv_error *e) {
  rv_modes ms;
  rv_status st;
  if ((st = rv_modes_compute(&pp->m, &ms, e)) != RV_OK) return st;
  pl->n = 0;
  for (int k = 0; k < ms.n && pl->n + 3 <= MAXPOLES; k++) {
    const rv_mode *md = &ms.mode[k];
    double w = cimag(md->s), body = 0;
    for (int i = 0; i < RV_NCB(&pp->m); i++) body += md->energy[i];
    if (!(w > 0) || body < RV_POLES_BODY_SHARE) continue;
    if (undamped_in_band(pp, md->s)) return undamped_mode(&pp->m, md, e);
    add_pole(pp, pl, md->s, sharpest);
  }
  return RV_OK;
}

static rv_status find_poles(rv_prep *pp, poles *pl, rv_error *e) {
  double complex s[RV_POLES_MAX];
  double sharpest = INFINITY;
  int n;
  rv_status st = rv_poles_body(&pp->m, s, &n, NULL);
  pp->sharp_s = 0;
  pl->n = 0;
  for (int k = 0; st == RV_OK && k < n && pl->n + 3 <= MAXPOLES; k++) {
    if (undamped_in_band(pp, s[k])) st = RV_ENUMERIC;
    else add_pole(pp, pl, s[k], &sharpest);
  }
  if (st != RV_OK) {
    sharpest = INFINITY;
    pp->sharp_s = 0;
    if ((st = poles_from_modes(pp, pl, &sharpest, e)) != RV_OK) return st;
  }
  /* the built-in spectra's corner Omega_c at the slowest speed: G's pole
  ** at i V Omega_c, where the response is not small */
  pl->re[pl->n] = 0;
  pl->im[pl->n++] = RV_TRACK_OC * RV_KMH(RV_SPEED_MIN);
  return RV_OK;
}

/* Whether the pole z (in the panel's units: the panel is [-1, 1]) lies
** inside the Bernstein ellipse of sum of half-axes RHO_MIN, whose half-axes
** are (rho + 1/rho)/2 and (rho - 1/rho)/2: no root to take. */
static int in_ellipse(double complex z) {
  static const double a = 0.5 * (RHO_MIN + 1 / RHO_MIN), b = 0.5 * (RHO_MIN - 1 / RHO_MIN);
  double x = creal(z) / a, y = cimag(z) / b;
  return x * x + y * y < 1;
}

static int panel_ok(const rv_prep *pp, const poles *pl, const rv_habtree *ht, double a,
                    double h, int d) {
  double c = a + 0.5 * h, r = 0.5 * h;
  for (int k = 0; k < pl->n; k++)
    if (in_ellipse((pl->re[k] + I * pl->im[k] - c) / r)) return 0;
  return rv_habtree_ok(ht, &pp->fl, a, h, d);
}

/* Append panel [a, a + h] of depth d, halved while it fails; past
** MAXNODES (or MAXDEPTH halvings) pp->need says so and nothing more is
** stored. */
static rv_status split(rv_prep *pp, const poles *pl, const rv_habtree *ht, double a, double h,
                       int d, size_t *cap) {
  if (pp->need * NGL > MAXNODES) return RV_OK;        /* refused already: stop */
  if (!panel_ok(pp, pl, ht, a, h, d)) {
    rv_status st;
    if (d == MAXDEPTH) {              /* a resonance narrower than 2^-40 of the band */
      pp->need = MAXNODES;
      return RV_OK;
    }
    st = split(pp, pl, ht, a, 0.5 * h, d + 1, cap);
    return st != RV_OK ? st : split(pp, pl, ht, a + 0.5 * h, 0.5 * h, d + 1, cap);
  }
  for (int s = 0, n = 1 << pp->refine; s < n; s++) {
    int k = d + pp->refine;
    double hk = h / n;
    if (++pp->need * NGL > MAXNODES) continue;
    if (pp->npan == *cap) {
      size_t nc = *cap ? 2 * *cap : 64;
      double *pc = realloc(pp->pc, nc * sizeof *pc);
      unsigned char *pk = pc ? realloc(pp->pk, nc * sizeof *pk) : NULL;
      if (pc) pp->pc = pc;
      if (pk == NULL) return RV_ENOMEM;
      pp->pk = pk;
      *cap = nc;
    }
    pp->pc[pp->npan] = a + (s + 0.5) * hk;
    pp->pk[pp->npan++] = (unsigned char)k;
    pp->classes |= 1ull << k;
  }
  return RV_OK;
}

static rv_status build_panels(rv_prep *pp, rv_error *e) {
  poles pl;
  rv_status st;
  size_t cap = 0;
  double h = (pp->wb - pp->wa) / NBASE;
  const rv_habtree *ht;
  if ((st = find_poles(pp, &pl, e)) != RV_OK) return st;
  ht = rv_habtree_get(pp->wa, pp->wb, NBASE, MAXDEPTH, &pp->fl);
  pp->r0 = 0.5 * h;
  for (int k = 0; k < MAXCLASS; k++) pp->rk[k] = ldexp(pp->r0, -k);
  for (int b = 0; b < NBASE; b++)
    if (split(pp, &pl, ht, pp->wa + b * h, h, 0, &cap) != RV_OK)
      return rv_seterr(e, RV_ENOMEM, "grid: out of memory");
  return RV_OK;
}

rv_status rv_prep_new(rv_prep **out, const rv_model *m, double fmin, double fmax,
                      int refine, rv_error *e) {
  rv_prep *pp;
  rv_status st;
  *out = NULL;
  rv_gsl_quiet();
  if ((st = rv_band_check(fmin, fmax, e)) != RV_OK) return st;
  if (refine < 0 || refine > MAXREFINE)
    return rv_seterr(e, RV_EINVAL, "refine: expected 0..%d, got %d", MAXREFINE, refine);
  if ((st = rv_params_check(&m->p, e)) != RV_OK) return st;
  pp = calloc(1, sizeof *pp);
  if (pp == NULL) return rv_seterr(e, RV_ENOMEM, "grid: out of memory");
  pp->m = *m;
  pp->nlag = m->bg[0].ab == m->bg[1].ab ? 4 : 6;
  pp->wa = 2 * RV_PI * fmin;
  pp->wb = 2 * RV_PI * fmax;
  pp->refine = refine;
  if ((pp->ws = rv_prep_ws_new()) == NULL || rv_filon_init(&pp->fl) != RV_OK) {
    rv_prep_free(pp);
    return rv_seterr(e, RV_ENOMEM, "grid: out of memory");
  }
  if ((st = build_panels(pp, e)) != RV_OK) { rv_prep_free(pp); return st; }
  *out = pp;
  return RV_OK;
}

size_t rv_prep_nodes(const rv_prep *pp, double kmh) {
  if (rv_speed_check(kmh, NULL) != RV_OK) return 0;
  return pp->need * NGL <= MAXNODES ? pp->npan * NGL : 0;
}

/* The name of the sharpest resonance: its mode's, the full modes solved
** for it (an error's path only), into buf. */
static void sharp_name(const rv_prep *pp, char *buf, size_t size) {
  rv_modes *ms = pp->sharp_s != 0 ? malloc(sizeof *ms) : NULL;
  int best = -1;
  snprintf(buf, size, pp->sharp_s != 0 ? "a mode" : "the band itself");
  if (ms && rv_modes_compute(&pp->m, ms, NULL) == RV_OK)
    for (int k = 0; k < ms->n; k++)
      if (best < 0 || cabs(ms->mode[k].s - pp->sharp_s) < cabs(ms->mode[best].s - pp->sharp_s))
        best = k;
  if (best >= 0) snprintf(buf, size, "'%s'", ms->mode[best].name);
  free(ms);
}

/* The sharpest resonance is too narrow for the band.  Its width is zeta
** times its frequency: say which of the two makes it narrow. */
static rv_status too_sharp(const rv_prep *pp, rv_error *e) {
  char name[RV_NAME_MAX + 2];
  sharp_name(pp, name, sizeof name);
  if (pp->sharp_zeta < LIGHT_ZETA)
    return rv_seterr(e, RV_EINVAL,
                     "grid: the sharpest resonance, %s at %.4g Hz (zeta = %.3g), needs more "
                     "than %u frequency nodes over this band: it is too lightly damped "
                     "for the band; narrow the band or add damping",
                     name, pp->sharp_f, pp->sharp_zeta, MAXNODES);
  return rv_seterr(e, RV_EINVAL,
                   "grid: the sharpest resonance, %s at %.4g Hz (zeta = %.3g), is only %.3g Hz "
                   "wide for its low frequency, needing more than %u nodes over this band: "
                   "narrow the band or check the stiffnesses (a nearly free body)",
                   name, pp->sharp_f, pp->sharp_zeta, pp->sharp_zeta * pp->sharp_f,
                   MAXNODES);
}

static rv_status build_nodes(rv_prep *pp, rv_error *e) {
  size_t n = pp->npan * NGL;
  if (pp->need * NGL > MAXNODES) return too_sharp(pp, e);
  pp->om = malloc(n * sizeof *pp->om);
  pp->lnw = malloc(n * sizeof *pp->lnw);
  pp->wq = malloc(n * sizeof *pp->wq);
  pp->hab2 = malloc(n * sizeof *pp->hab2);
  pp->qc = malloc(n * (size_t)NQC(&pp->m) * sizeof *pp->qc);
  if (!pp->om || !pp->lnw || !pp->wq || !pp->hab2 || !pp->qc) {
    nodes_free(pp);
    pp->om = pp->lnw = pp->wq = pp->hab2 = NULL;
    pp->qc = NULL;
    return rv_seterr(e, RV_ENOMEM, "grid: out of memory for %zu nodes", n);
  }
  for (size_t p = 0; p < pp->npan; p++) {
    double r = pp->rk[pp->pk[p]];
    for (int i = 0; i < NGL; i++) {
      size_t k = p * NGL + (size_t)i;
      double w = pp->pc[p] + r * pp->fl.x[i];
      pp->om[k] = w;
      pp->lnw[k] = log(w);
      pp->wq[k] = r * pp->fl.w[i] / RV_PI;
      pp->hab2[k] = rv_filter_hab2(w);
      if (rv_frf_wheels(&pp->m, w, pp->qc + (size_t)NQC(&pp->m) * k, e) != RV_OK) {
        nodes_free(pp);
        pp->om = pp->lnw = pp->wq = pp->hab2 = NULL;
        pp->qc = NULL;
        return RV_ENUMERIC;
      }
    }
  }
  pp->nnode = n;
  return RV_OK;
}

/* The coefficients of point x, from the cache or computed into a slot.
** Slots in *pinned are in use by the caller and are never evicted. */
static const double *point_coef(rv_prep *pp, double x, unsigned *pinned, rv_error *e) {
  ptcache *pc;
  int slot = -1;
  double cx[RV_NCB_MAX];
  int eq = rv_model_equip_of(&pp->m, x);
  rv_model_point_at(&pp->m, x, cx);
  for (int i = 0; i < pp->npt; i++)
    if (pp->pt[i].x == x) { *pinned |= 1u << i; return pp->pt[i].c; }
  if (pp->npt < NPTCACHE) {
    slot = pp->npt++;
    pp->pt[slot].c = NULL;
  } else {
    for (int k = 0; k < NPTCACHE && slot < 0; k++) {
      int i = (pp->next + k) % NPTCACHE;
      if (!(*pinned & (1u << i))) slot = i;
    }
    pp->next = (slot + 1) % NPTCACHE;
  }
  pc = &pp->pt[slot];
  if (pc->c == NULL && (pc->c = malloc(pp->nnode * NCOEF(pp) * sizeof *pc->c)) == NULL) {
    pp->npt--;          /* only a fresh slot has no buffer, and it is the last */
    rv_seterr(e, RV_ENOMEM, "grid: out of memory");
    return NULL;
  }
  *pinned |= 1u << slot;
  pc->x = x;
  if (pp->nlag == 6) {
    rv_grid_coef6(pp, cx, eq, pc->c);
    return pc->c;
  }
  for (size_t k = 0, n = pp->nnode; k < n; k++) {
    double *c = pc->c + k;
    double complex P[4], a1, a2, a3, a4;
    rv_grid_point_P(pp, k, cx, eq, P);
    a1 = P[0] * conj(P[1]) + P[2] * conj(P[3]);
    a2 = P[0] * conj(P[2]) + P[1] * conj(P[3]);
    a3 = P[0] * conj(P[3]);
    a4 = P[1] * conj(P[2]);
    c[0] = 0;
    for (int j = 0; j < 4; j++) c[0] += creal(P[j] * conj(P[j]));
    c[1 * n] = creal(a1); c[2 * n] = cimag(a1);
    c[3 * n] = creal(a2); c[4 * n] = cimag(a2);
    c[5 * n] = creal(a3); c[6 * n] = cimag(a3);
    c[7 * n] = creal(a4); c[8 * n] = cimag(a4);
  }
  return pc->c;
}

static int all_zero(const double *G, size_t n) {
  for (size_t k = 0; k < n; k++)
    if (G[k] != 0) return 0;
  return 1;
}

/* RMS and NMV of npts points from their sums, or the error they show. */
static rv_status finish(const rv_prep *pp, double kmh, const double *G, size_t npts,
                        const double *x, const double *srms, const double *snmv, double *rms,
                        double *nmv, rv_error *e) {
  for (size_t j = 0; j < npts; j++) {
    if (!rv_finite(srms[j]) || !rv_finite(snmv[j]) || srms[j] < 0 || snmv[j] < 0)
      return rv_seterr(e, RV_ENUMERIC,
                       "rms/nmv: the integral is not finite at %g km/h, x = %g m", kmh, x[j]);
    /* a track moves every point of the carbody at some frequency of a band,
    ** unless its spectrum is 0 on every node (a user's smooth track); a sum
    ** below the normal doubles has lost its digits to underflow */
    if ((srms[j] < DBL_MIN || snmv[j] < DBL_MIN) && !(G != NULL && all_zero(G, pp->nnode)))
      return rv_seterr(e, RV_ENUMERIC,
                       "rms/nmv: the integral is exactly 0 at %g km/h, x = %g m, which the "
                       "model cannot give: the numbers underflowed (check the track and "
                       "parameter magnitudes)", kmh, x[j]);
    if (rms) rms[j] = sqrt(srms[j]);
    if (nmv) nmv[j] = 6 * RV_Z95 * sqrt(snmv[j]);
  }
  return RV_OK;
}

/* The speed's spectrum at the nodes (a table or a function: a user's
** function is called once a node, whatever the number of points; a closed
** form's *G stays NULL, the sums evaluate it) and its weights, into w. */
static rv_status speed_setup(const rv_prep *pp, rv_prep_ws *w, double V, const rv_track *t,
                             double **G, rv_error *e) {
  rv_status st;
  *G = NULL;
  if (t->form == RV_TRACK_TABLE || t->form == RV_TRACK_FUNC) {
    if (w->Gcap < pp->nnode) {
      double *g = realloc(w->G, pp->nnode * sizeof *g);
      if (g == NULL) return rv_seterr(e, RV_ENOMEM, "grid: out of memory");
      w->G = g;
      w->Gcap = pp->nnode;
    }
    if ((st = rv_track_G_nodes(t, pp->nnode, pp->om, pp->lnw, V, w->G, e)) != RV_OK) return st;
    *G = w->G;
  }
  rv_grid_weights(pp, w, V, t);
  return RV_OK;
}

/* The checks of an evaluation (the track's unless a sweep checked it:
** a table's are a walk over its samples); *none: nothing of the spectrum
** is in the band at this speed, and exactly 0 is then the answer (not an
** underflow). */
static rv_status eval_check(const rv_prep *pp, double kmh, const rv_track *t, int track_ok,
                            size_t npts, const double *x, double *rms, double *nmv, int *none,
                            rv_error *e) {
  rv_status st;
  double lo, hi, V = RV_KMH(kmh);
  if ((st = rv_speed_check(kmh, e)) != RV_OK) return st;
  if (!track_ok && (st = rv_track_check(t, e)) != RV_OK) return st;
  for (size_t j = 0; j < npts; j++)
    if ((st = rv_model_check_x(&pp->m, x[j], e)) != RV_OK) return st;
  rv_track_support(t, &lo, &hi);
  *none = V * hi <= pp->wa || V * lo >= pp->wb;
  for (size_t j = 0; *none && j < npts; j++) {
    if (rms) rms[j] = 0;
    if (nmv) nmv[j] = 0;
  }
  return RV_OK;
}

static rv_status eval(rv_prep *pp, double kmh, const rv_track *t, int track_ok, size_t npts,
                      const double *x, double *rms, double *nmv, rv_error *e) {
  rv_status st;
  double *G, V = RV_KMH(kmh);
  int none;
  if ((st = eval_check(pp, kmh, t, track_ok, npts, x, rms, nmv, &none, e)) != RV_OK || none)
    return st;
  if (pp->om == NULL && (st = build_nodes(pp, e)) != RV_OK) return st;
  if ((st = speed_setup(pp, pp->ws, V, t, &G, e)) != RV_OK) return st;
  /* distinct points beyond the cache size go in chunks; a chunk is at most
  ** half the cache, so a free slot remains */
  for (size_t j = 0; j < npts; j += NPTCACHE / 2) {
    size_t n = npts - j < NPTCACHE / 2 ? npts - j : NPTCACHE / 2;
    const double *coef[NPTCACHE];
    double srms[NPTCACHE], snmv[NPTCACHE];
    unsigned pinned = 0;
    for (size_t i = 0; i < n; i++)
      if ((coef[i] = point_coef(pp, x[j + i], &pinned, e)) == NULL) return RV_ENOMEM;
    rv_grid_sum(pp, pp->ws, V, t, G, n, coef, srms, snmv);
    if ((st = finish(pp, kmh, G, n, x + j, srms, snmv, rms ? rms + j : NULL,
                     nmv ? nmv + j : NULL, e)) != RV_OK)
      return st;
  }
  return RV_OK;
}

rv_status rv_prep_eval(rv_prep *pp, double kmh, const rv_track *t, size_t npts,
                       const double *x, double *rms, double *nmv, rv_error *e) {
  return eval(pp, kmh, t, 0, npts, x, rms, nmv, e);
}

rv_status rv_prep_ready(rv_prep *pp, size_t npts, const double *x, rv_error *e) {
  rv_status st;
  unsigned pinned = 0;
  if (npts > NPTCACHE)
    return rv_seterr(e, RV_EINVAL, "grid: at most %d points can be made ready, got %zu",
                     NPTCACHE, npts);
  for (size_t j = 0; j < npts; j++)
    if ((st = rv_model_check_x(&pp->m, x[j], e)) != RV_OK) return st;
  if (pp->om == NULL && (st = build_nodes(pp, e)) != RV_OK) return st;
  for (size_t j = 0; j < npts; j++)
    if (point_coef(pp, x[j], &pinned, e) == NULL) return RV_ENOMEM;
  return RV_OK;
}

rv_status rv_prep_eval_ws(const rv_prep *pp, rv_prep_ws *w, double kmh, const rv_track *t,
                          size_t npts, const double *x, double *rms, double *nmv,
                          rv_error *e) {
  rv_status st;
  const double *coef[NPTCACHE];
  double *G, srms[NPTCACHE], snmv[NPTCACHE];
  int none;
  if ((st = eval_check(pp, kmh, t, 0, npts, x, rms, nmv, &none, e)) != RV_OK || none) return st;
  if (npts > NPTCACHE)
    return rv_seterr(e, RV_EINVAL, "grid: at most %d points an evaluation, got %zu",
                     NPTCACHE, npts);
  for (size_t j = 0; j < npts; j++) {
    int i = 0;
    while (i < pp->npt && pp->pt[i].x != x[j]) i++;
    if (pp->om == NULL || i == pp->npt)
      return rv_seterr(e, RV_EINVAL, "grid: the point x = %g m is not ready (rv_prep_ready)",
                       x[j]);
    coef[j] = pp->pt[i].c;
  }
  if ((st = speed_setup(pp, w, RV_KMH(kmh), t, &G, e)) != RV_OK) return st;
  rv_grid_sum(pp, w, RV_KMH(kmh), t, G, npts, coef, srms, snmv);
  return finish(pp, kmh, G, npts, x, srms, snmv, rms, nmv, e);
}

rv_status rv_prep_sweep(rv_prep *pp, const double *kmh, size_t ns, const rv_track *t,
                        size_t npts, const double *x, double *rms, double *nmv,
                        rv_progress cb, void *ud, rv_error *e) {
  rv_status st;
  for (size_t i = 0; i < ns; i++) {   /* the track checked at the first speed */
    if (cb && cb(ud, (double)i / (double)ns))
      return rv_seterr(e, RV_ECANCEL, "interrupted");
    if ((st = eval(pp, kmh[i], t, i > 0, npts, x, rms ? rms + i * npts : NULL,
                   nmv ? nmv + i * npts : NULL, e)) != RV_OK)
      return st;
  }
  if (cb) cb(ud, 1.0);
  return RV_OK;
}

/*
** rv_params.c -- the parameter table, defaults, access by name, validation.
*/
#include <math.h>
#include <stddef.h>
#include <string.h>
#include "rv_params.h"
#include "rv_beam.h"
#include "rv_math.h"

/* Allowed-range rules for the stored parameters. */
enum { R_POS, R_NONNEG, R_AC, R_AB, R_NONE };

/* One row per parameter: name, symbol, unit, meaning, kind, default (Table 1;
** 0 for derived ones), allowed range in words, range rule.  Stored rows
** name a field of rv_params; the table and the offsets come from this list. */
#define PARAMS(X) \
  X(mc, "m_c", "kg", "carbody mass", STORED, 34000, "> 0", R_POS) \
  X(Jc, "J_c", "kg m^2", "carbody pitch moment of inertia", STORED, 1963840, "> 0", R_POS) \
  X(lc, "l_c", "m", "carbody length", STORED, 26.4, "> 0", R_POS) \
  X(ac, "a_c", "m", "half the distance between the bogie pivots (2ac = 19 m)", STORED, 9.5, "0 < ac < lc/2", R_AC) \
  X(mb, "m_b", "kg", "bogie mass", STORED, 3200, "> 0", R_POS) \
  X(Jb, "J_b", "kg m^2", "bogie pitch moment of inertia", STORED, 2048, "> 0", R_POS) \
  X(ab, "a_b", "m", "half the bogie wheelbase (2ab = 2.56 m)", STORED, 1.28, "0 < ab < ac", R_AB) \
  X(fc, "f_c", "Hz", "first vertical bending frequency of the carbody", STORED, 8, "> 0", R_POS) \
  X(cmc, "c_mc", "N s/m", "modal damping of the carbody bending mode", STORED, 53117, ">= 0", R_NONNEG) \
  X(kps, "k_ps", "N/m", "primary suspension stiffness, per axle box", STORED, 1.1e6, "> 0", R_POS) \
  X(cps, "c_ps", "N s/m", "primary suspension damping, per axle box", STORED, 13050, ">= 0", R_NONNEG) \
  X(kss, "k_ss", "N/m", "secondary suspension stiffness, per side", STORED, 0.6e6, "> 0", R_POS) \
  X(css, "c_ss", "N s/m", "secondary suspension damping, per side", STORED, 17220, ">= 0", R_NONNEG) \
  X(ktr, "k_tr", "N/m", "traction rod stiffness, per side", STORED, 10e6, ">= 0", R_NONNEG) \
  X(ctr, "c_tr", "N s/m", "traction rod damping, per side (case damped)", STORED, 25e3, ">= 0", R_NONNEG) \
  X(hc, "h_c", "m", "traction rod below the carbody's neutral axis", STORED, 1.3, ">= 0", R_NONNEG) \
  X(hb, "h_b", "m", "traction rod above the bogie's centre of gravity", STORED, 0.2, ">= 0", R_NONNEG) \
  X(EI, "E_c I_c", "N m^2", "carbody flexural rigidity (setting it sets fc)", SETTABLE, 0, "> 0", R_POS) \
  X(zeta_c, "zeta_c", "1", "damping ratio of the bending mode (setting it sets cmc)", SETTABLE, 0, ">= 0", R_NONNEG) \
  X(mmc, "m_mc", "kg", "modal mass of the bending mode", DERIVED, 0, "-", R_NONE) \
  X(kmc, "k_mc", "N/m", "modal stiffness of the bending mode", DERIVED, 0, "-", R_NONE) \
  X(eps, "epsilon", "1", "bending shape at the bogie pivots, X(lc1) = X(lc2)", DERIVED, 0, "-", R_NONE) \
  X(lambda, "lambda", "1/m", "bending slope at the pivots, X'(lc1) = -X'(lc2)", DERIVED, 0, "-", R_NONE) \
  X(beta, "beta", "1/m", "bending wavenumber, beta lc = 4.73004", DERIVED, 0, "-", R_NONE) \
  X(gamma, "gamma", "1", "bending shape coefficient", DERIVED, 0, "-", R_NONE)

typedef struct rule {
  ptrdiff_t off;            /* offset in rv_params, or -1 */
  int rule;
} rule;

#define OFF_STORED(f) offsetof(rv_params, f)
#define OFF_SETTABLE(f) -1
#define OFF_DERIVED(f) -1
#define INFO(n, sym, unit, mean, kind, d, rng, r) {#n, sym, unit, mean, RV_PK_##kind, d, rng},
#define RULE(n, sym, unit, mean, kind, d, rng, r) {OFF_##kind(n), r},
static const rv_param_info infos[] = {PARAMS(INFO)};
static const rule rules[] = {PARAMS(RULE)};
#undef INFO
#undef RULE
#define NTABLE (sizeof infos / sizeof infos[0])

const rv_param_info *rv_param_table(size_t *n) {
  if (n) *n = NTABLE;
  return infos;
}

/* The row index of a name, or -1. */
static int find(const char *name) {
  if (name == NULL) return -1;
  for (size_t i = 0; i < NTABLE; i++)
    if (strcmp(infos[i].name, name) == 0) return (int)i;
  return -1;
}

const rv_param_info *rv_param_find(const char *name) {
  int i = find(name);
  return i < 0 ? NULL : &infos[i];
}

void rv_params_default(rv_params *p) {
  memset(p, 0, sizeof *p);
  for (size_t i = 0; i < NTABLE; i++)
    if (rules[i].off >= 0) *(double *)((char *)p + rules[i].off) = infos[i].deflt;
  p->rodcase = RV_CASE_DAMPED;
}

static double field(const rv_params *p, int i) {
  return *(const double *)((const char *)p + rules[i].off);
}

static rv_status check_one(const rv_params *p, int i, rv_error *e) {
  const rv_param_info *in = &infos[i];
  const char *nm = in->name;
  double v = field(p, i);
  if (!rv_finite(v))
    return rv_seterr(e, RV_EINVAL, "parameter '%s': expected a finite number %s, got %g",
                     nm, in->range, v);
  switch (rules[i].rule) {
    case R_POS:
      if (!(v > 0))
        return rv_seterr(e, RV_EINVAL, "parameter '%s': expected a number > 0 (%s), got %g",
                         nm, in->unit, v);
      break;
    case R_NONNEG:
      if (!(v >= 0))
        return rv_seterr(e, RV_EINVAL, "parameter '%s': expected a number >= 0 (%s), got %g",
                         nm, in->unit, v);
      break;
    case R_AC:
      if (!(v > 0 && v < p->lc / 2))
        return rv_seterr(e, RV_EINVAL,
                         "parameter 'ac': expected 0 < ac < lc/2 = %g m, got %g", p->lc / 2, v);
      break;
    case R_AB:
      if (!(v > 0 && v < p->ac))
        return rv_seterr(e, RV_EINVAL,
                         "parameter 'ab': expected 0 < ab < ac = %g m, got %g", p->ac, v);
      break;
  }
  return RV_OK;
}

rv_status rv_params_check(const rv_params *p, rv_error *e) {
  rv_status st;
  /* lc first: the rule for ac refers to it, and ab's to ac */
  for (size_t i = 0; i < NTABLE; i++) {
    if (rules[i].off < 0) continue;
    if ((st = check_one(p, (int)i, e)) != RV_OK) return st;
  }
  if (p->rodcase != RV_CASE_NONE && p->rodcase != RV_CASE_DAMPED &&
      p->rodcase != RV_CASE_UNDAMPED)
    return rv_seterr(e, RV_EINVAL, "case: expected \"none\", \"damped\" or \"undamped\"");
  return RV_OK;
}

static rv_status unknown(const char *name, rv_error *e) {
  return rv_seterr(e, RV_ENAME,
                   "unknown parameter '%s' (allowed: mc Jc lc ac mb Jb ab fc cmc kps cps "
                   "kss css ktr ctr hc hb EI zeta_c; read-only: mmc kmc eps lambda beta gamma)",
                   name ? name : "(null)");
}

/* Derived values need the beam; an invalid set has none. */
static rv_status derived(const rv_params *p, const char *name, double *v, rv_error *e) {
  rv_beam b;
  rv_status st;
  double mmc, kmc, w;
  if ((st = rv_params_check(p, e)) != RV_OK) return st;
  if ((st = rv_beam_init(&b, p->lc, e)) != RV_OK) return st;
  w = 2 * RV_PI * p->fc;
  mmc = p->mc / p->lc * b.xint;
  kmc = w * w * mmc;
  if (strcmp(name, "EI") == 0) *v = rv_beam_EI(p->fc, p->mc, p->lc);
  else if (strcmp(name, "zeta_c") == 0) *v = p->cmc / (2 * sqrt(kmc * mmc));
  else if (strcmp(name, "mmc") == 0) *v = mmc;
  else if (strcmp(name, "kmc") == 0) *v = kmc;
  else if (strcmp(name, "eps") == 0) *v = rv_beam_X(&b, p->lc / 2 - p->ac);
  else if (strcmp(name, "lambda") == 0) *v = rv_beam_dX(&b, p->lc / 2 - p->ac);
  else if (strcmp(name, "beta") == 0) *v = b.beta;
  else if (strcmp(name, "gamma") == 0) *v = b.gamma;
  else return unknown(name, e);
  return RV_OK;
}

rv_status rv_param_get(const rv_params *p, const char *name, double *v, rv_error *e) {
  int i = find(name);
  if (i < 0) return unknown(name, e);
  if (rules[i].off >= 0) { *v = field(p, i); return RV_OK; }
  return derived(p, name, v, e);
}

rv_status rv_param_set(rv_params *p, const char *name, double v, rv_error *e) {
  int i = find(name);
  rv_params q = *p;
  rv_status st;
  if (i < 0) return unknown(name, e);
  if (infos[i].kind == RV_PK_DERIVED)
    return rv_seterr(e, RV_EINVAL, "parameter '%s' is derived and read-only (%s)",
                     name, infos[i].meaning);
  if (!rv_finite(v) || (rules[i].rule == R_POS && !(v > 0)) ||
      (rules[i].rule == R_NONNEG && !(v >= 0)))
    return rv_seterr(e, RV_EINVAL, "parameter '%s': expected a finite number %s (%s), got %g",
                     name, infos[i].range, infos[i].unit, v);
  if (rules[i].off >= 0) {
    *(double *)((char *)&q + rules[i].off) = v;
  } else if (strcmp(name, "EI") == 0) {
    q.fc = rv_beam_fc(v, q.mc, q.lc);
  } else {                                   /* zeta_c */
    double mmc, kmc;
    if ((st = derived(&q, "mmc", &mmc, e)) != RV_OK) return st;
    if ((st = derived(&q, "kmc", &kmc, e)) != RV_OK) return st;
    q.cmc = 2 * v * sqrt(kmc * mmc);
  }
  if ((st = rv_params_check(&q, e)) != RV_OK) return st;
  *p = q;
  return RV_OK;
}

static const char *const case_names[RV_NCASES] = {"none", "damped", "undamped"};

const char *rv_case_name(rv_case c) {
  return (unsigned)c < RV_NCASES ? case_names[c] : "?";
}

rv_status rv_case_parse(const char *s, rv_case *c, rv_error *e) {
  for (int i = 0; s && i < RV_NCASES; i++)
    if (strcmp(s, case_names[i]) == 0) { *c = (rv_case)i; return RV_OK; }
  return rv_seterr(e, RV_ENAME,
                   "case: expected \"none\", \"damped\" or \"undamped\", got \"%s\"",
                   s ? s : "(null)");
}

double rv_ktr_eff(const rv_params *p) {
  return p->rodcase == RV_CASE_NONE ? 0.0 : p->ktr;
}

double rv_ctr_eff(const rv_params *p) {
  return p->rodcase == RV_CASE_DAMPED ? p->ctr : 0.0;
}

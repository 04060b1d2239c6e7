/*
** rv_fe.c -- finite-element carbody modes: their checks and their spline.
*/
#include <math.h>
#include <stdio.h>
#include <gsl/gsl_interp.h>
#include "rv_fe.h"
#include "rv_math.h"

/* The ends of the samples may miss 0 and lc by this share of lc. */
#define END_TOL 1e-9

/* Numbers in the messages: 12 digits, so that one past a limit by more
** than END_TOL does not print as the limit itself. */
#define G "%.12g"

static rv_status at(rv_fe_where *w, rv_fe_field field, int k, int i) {
  w->field = field, w->mode = k, w->sample = i;
  return RV_EINVAL;
}

/* Field of mode k (1-based in the message) wrong: expected this, got x. */
static rv_status bad(rv_error *e, int k, const char *field, const char *expect, double got) {
  return rv_seterr(e, RV_EINVAL, "carbody: modes[%d].%s: expected %s, got " G, k + 1, field,
                   expect, got);
}

/* The same for sample i of a list of the shape ("x" or "X"). */
static rv_status bad_sample(rv_error *e, int k, const char *list, int i, const char *expect,
                            double got) {
  char field[32];
  snprintf(field, sizeof field, "shape.%s[%d]", list, i + 1);
  return bad(e, k, field, expect, got);
}

static rv_status check_shape(double lc, const rv_femode *md, int k, rv_fe_where *w,
                             rv_error *e) {
  double big = 0;
  char rear[48];
  int last = md->ns - 1;
  if (md->ns < 4 || md->ns > RV_FE_MAXS) {
    at(w, RV_FE_SHAPE, k, 0);
    return rv_seterr(e, RV_EINVAL, "carbody: modes[%d].shape: expected 4 to %d samples, got %d",
                     k + 1, RV_FE_MAXS, md->ns);
  }
  snprintf(rear, sizeof rear, "lc = " G " m (the rear end)", lc);
  if (!(fabs(md->x[0]) <= END_TOL * lc))
    return at(w, RV_FE_POS, k, 0), bad_sample(e, k, "x", 0, "0 (the front end)", md->x[0]);
  if (!(fabs(md->x[last] - lc) <= END_TOL * lc))
    return at(w, RV_FE_POS, k, last), bad_sample(e, k, "x", last, rear, md->x[last]);
  for (int i = 0; i < md->ns; i++) {
    if (!rv_finite(md->x[i]) || (i > 0 && !(md->x[i] > md->x[i - 1])))
      return at(w, RV_FE_POS, k, i),
             bad_sample(e, k, "x", i, "finite positions strictly ascending", md->x[i]);
    if (!rv_finite(md->X[i]))
      return at(w, RV_FE_VAL, k, i), bad_sample(e, k, "X", i, "a finite number", md->X[i]);
    if (fabs(md->X[i]) > big) big = fabs(md->X[i]);
  }
  if (!(big > 0))
    return at(w, RV_FE_SHAPE, k, 0), bad(e, k, "shape.X", "a shape that is not 0 everywhere", 0);
  return RV_OK;
}

rv_status rv_fe_check_at(const rv_fe *fe, double lc, rv_fe_where *where, rv_error *e) {
  rv_fe_where none;
  rv_fe_where *w = where ? where : &none;
  at(w, RV_FE_NONE, 0, 0);
  if (fe->n < 0 || fe->n > RV_NBEND_MAX) {
    at(w, RV_FE_COUNT, 0, 0);
    return rv_seterr(e, RV_EINVAL, "carbody: modes: expected 1 to %d modes, got %d",
                     RV_NBEND_MAX, fe->n);
  }
  for (int k = 0; k < fe->n; k++) {
    const rv_femode *md = &fe->mode[k];
    if (!(md->f > 0 && md->f <= 1000))
      return at(w, RV_FE_F, k, 0), bad(e, k, "f", "0 < f <= 1000 Hz", md->f);
    if (!(md->zeta >= 0 && md->zeta <= 10))
      return at(w, RV_FE_ZETA, k, 0), bad(e, k, "zeta", "0 <= zeta <= 10", md->zeta);
    if (!(md->mass > 0 && md->mass <= 1e7))
      return at(w, RV_FE_MASS, k, 0), bad(e, k, "mass", "a modal mass 0 < mass <= 1e7 kg", md->mass);
    if (check_shape(lc, md, k, w, e) != RV_OK) return RV_EINVAL;
  }
  return RV_OK;
}

rv_status rv_fe_check(const rv_fe *fe, double lc, rv_error *e) {
  return rv_fe_check_at(fe, lc, NULL, e);
}

double rv_fe_X(const rv_femode *md, double x, int deriv) {
  gsl_interp *sp;
  gsl_interp_accel acc = {0, 0, 0};
  double v = NAN;
  rv_gsl_quiet();
  sp = gsl_interp_alloc(gsl_interp_cspline, (size_t)md->ns);
  if (sp == NULL) return NAN;
  if (x < md->x[0]) x = md->x[0];                   /* within END_TOL of an end */
  if (x > md->x[md->ns - 1]) x = md->x[md->ns - 1];
  if (gsl_interp_init(sp, md->x, md->X, (size_t)md->ns) == GSL_SUCCESS)
    v = deriv ? gsl_interp_eval_deriv(sp, md->x, md->X, x, &acc)
              : gsl_interp_eval(sp, md->x, md->X, x, &acc);
  gsl_interp_free(sp);
  return v;
}

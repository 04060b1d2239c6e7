/*
** rv_fe.c -- finite-element carbody modes: their checks and their spline.
*/
#include <math.h>
#include <gsl/gsl_interp.h>
#include "rv_fe.h"
#include "rv_math.h"

/* The ends of the samples may miss 0 and lc by this share of lc. */
#define END_TOL 1e-9

static rv_status at(rv_fe_where *w, rv_fe_field field, int k, int i) {
  w->field = field, w->mode = k, w->sample = i;
  return RV_EINVAL;
}

static rv_status bad(rv_error *e, int k, const char *field, const char *expect, double got) {
  return rv_seterr(e, RV_EINVAL, "carbody: modes[%d].%s: expected %s, got %g", k + 1, field,
                   expect, got);
}

static rv_status check_shape(double lc, const rv_femode *md, int k, rv_fe_where *w,
                             rv_error *e) {
  double big = 0;
  if (md->ns < 4 || md->ns > RV_FE_MAXS)
    return at(w, RV_FE_SHAPE, k, 0), rv_seterr(e, RV_EINVAL, "carbody: modes[%d].shape: expected 4 to %d samples, got %d",
                     k + 1, RV_FE_MAXS, md->ns);
  if (!(fabs(md->x[0]) <= END_TOL * lc))
    return at(w, RV_FE_POS, k, 0), bad(e, k, "shape.x[1]", "0 (the front end)", md->x[0]);
  if (!(fabs(md->x[md->ns - 1] - lc) <= END_TOL * lc))
    return at(w, RV_FE_POS, k, md->ns - 1), rv_seterr(e, RV_EINVAL, "carbody: modes[%d].shape.x[%d]: expected lc = %g m (the "
                     "rear end), got %g", k + 1, md->ns, lc, md->x[md->ns - 1]);
  for (int i = 0; i < md->ns; i++) {
    if (!rv_finite(md->x[i]) || (i > 0 && !(md->x[i] > md->x[i - 1])))
      return at(w, RV_FE_POS, k, i), rv_seterr(e, RV_EINVAL, "carbody: modes[%d].shape.x[%d]: expected finite positions "
                       "strictly ascending, got %g", k + 1, i + 1, md->x[i]);
    if (!rv_finite(md->X[i]))
      return at(w, RV_FE_VAL, k, i), rv_seterr(e, RV_EINVAL, "carbody: modes[%d].shape.X[%d]: expected a finite "
                       "number, got %g", k + 1, i + 1, md->X[i]);
    if (fabs(md->X[i]) > big) big = fabs(md->X[i]);
  }
  if (!(big > 0)) return at(w, RV_FE_SHAPE, k, 0), bad(e, k, "shape.X", "a shape that is not 0 everywhere", 0);
  return RV_OK;
}

rv_status rv_fe_check_at(const rv_fe *fe, double lc, rv_fe_where *where, rv_error *e) {
  rv_fe_where none;
  rv_fe_where *w = where ? where : &none;
  at(w, RV_FE_NONE, 0, 0);
  if (fe->n < 0 || fe->n > RV_NBEND_MAX)
    return at(w, RV_FE_COUNT, 0, 0), rv_seterr(e, RV_EINVAL, "carbody: modes: expected 1 to %d modes, got %d",
                     RV_NBEND_MAX, fe->n);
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

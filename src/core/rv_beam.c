/*
** rv_beam.c -- the free-free Euler-Bernoulli bending mode.
*/
#include <math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include "rv_beam.h"
#include "rv_math.h"

double rv_beam_X(const rv_beam *b, double x) {
  double bx = b->beta * x;
  return sin(bx) + sinh(bx) - b->gamma * (cos(bx) + cosh(bx));
}

double rv_beam_dX(const rv_beam *b, double x) {
  double bx = b->beta * x;
  return b->beta * (cos(bx) + cosh(bx) - b->gamma * (sinh(bx) - sin(bx)));
}

static double X2(double x, void *ud) {
  double X = rv_beam_X(ud, x);
  return X * X;
}

rv_status rv_beam_init(rv_beam *b, double lc, rv_error *e) {
  double bl = RV_BETA_L, result, abserr;
  size_t neval;
  gsl_function F;
  int st;
  rv_gsl_quiet();
  b->lc = lc;
  b->beta = bl / lc;
  b->gamma = (sin(bl) - sinh(bl)) / (cos(bl) - cosh(bl));
  F.function = X2;
  F.params = b;
  /* X^2 is entire and mildly varying: non-adaptive Gauss-Kronrod-Patterson
  ** needs no workspace and reaches machine precision here. */
  st = gsl_integration_qng(&F, 0.0, lc, 0.0, 1e-13, &result, &abserr, &neval);
  if (st != GSL_SUCCESS || !(result > 0))
    return rv_seterr(e, RV_ENUMERIC, "beam: integral of X^2 failed (%s)",
                     gsl_strerror(st));
  b->xint = result;
  return RV_OK;
}

/* omega_c = beta^2 sqrt(EI / rho), beta = betal / lc, rho = mc / lc */
double rv_beam_EI(double fc, double mc, double lc) {
  double w = 2 * RV_PI * fc, beta = RV_BETA_L / lc;
  return w * w * (mc / lc) / pow(beta, 4);
}

double rv_beam_fc(double EI, double mc, double lc) {
  double beta = RV_BETA_L / lc;
  return beta * beta * sqrt(EI / (mc / lc)) / (2 * RV_PI);
}

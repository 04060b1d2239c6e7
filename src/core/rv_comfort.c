/*
** rv_comfort.c -- EN 12299 weighting filters Wa (band limiting) and Wb.
*/
#include "rv_comfort.h"
#include "rv_math.h"

/* s^2 + (w0/Q) s + w0^2 */
static double complex quad(double complex s, double f, double Q) {
  double w = 2 * RV_PI * f;
  return s * s + w / Q * s + w * w;
}

double complex rv_filter_ha(double omega) {
  const double f1 = 0.4, f2 = 100, Q1 = 0.71;
  double complex s = I * omega;
  double w2 = 2 * RV_PI * f2;
  return s * s * w2 * w2 / (quad(s, f1, Q1) * quad(s, f2, Q1));
}

double complex rv_filter_hb(double omega) {
  const double f3 = 16, f4 = 16, f5 = 2.5, f6 = 4;
  const double Q2 = 0.63, Q3 = 0.8, Q4 = 0.8, K = 0.4;
  double complex s = I * omega;
  double complex num = (s + 2 * RV_PI * f3) * quad(s, f5, Q3) * 2 * RV_PI * K * f4 * f4 * f6 * f6;
  double complex den = quad(s, f4, Q2) * quad(s, f6, Q4) * f3 * f5 * f5;
  return num / den;
}

double complex rv_filter_hab(double omega) {
  return rv_filter_ha(omega) * rv_filter_hb(omega);
}

static double abs2(double complex z) { return creal(z) * creal(z) + cimag(z) * cimag(z); }

/* The quadrature grid needs only the squared magnitude: a ratio of squared
** magnitudes of the factors, so no complex division at each node. */
double rv_filter_hab2(double omega) {
  const double f2 = 100, f3 = 16, f4 = 16, f5 = 2.5, f6 = 4;
  double complex s = I * omega;
  double w2 = 2 * RV_PI * f2, g = 2 * RV_PI * 0.4 * f4 * f4 * f6 * f6 / (f3 * f5 * f5);
  double num = abs2(s * s) * w2 * w2 * w2 * w2 * abs2(s + 2 * RV_PI * f3) *
               abs2(quad(s, f5, 0.8)) * g * g;
  double den = abs2(quad(s, 0.4, 0.71)) * abs2(quad(s, f2, 0.71)) * abs2(quad(s, f4, 0.63)) *
               abs2(quad(s, f6, 0.8));
  return num / den;
}

const char *rv_comfort_scale(double nmv) {
  if (!(nmv >= 0)) return "invalid";
  if (nmv < 1) return "very comfortable";
  if (nmv < 2) return "comfortable";
  if (nmv < 4) return "medium";
  if (nmv < 5) return "uncomfortable";
  return "very uncomfortable";
}

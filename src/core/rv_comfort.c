/*
** rv_comfort.c -- the paper's weighting filters Ha (band limiting) and Hb,
** an older form of EN 12299's Wb, in the paper's own arrangement; their
** constants are rv_weighting.c's table's (RV_W_WBPAPER).
*/
#include "rv_comfort.h"
#include "rv_weighting.h"
#include "rv_math.h"

#define P (rv_weighting_params(RV_W_WBPAPER))

/* s^2 + (w0/Q) s + w0^2 */
static double complex quad(double complex s, double f, double Q) {
  double w = 2 * RV_PI * f;
  return s * s + w / Q * s + w * w;
}

/* The paper's K, the low-frequency gain of Hb: K (f5/f6)^2 in the table's
** terms (0.4 exactly). */
static double klow(const rv_wparams *p) { return p->K * ((p->f5 / p->f6) * (p->f5 / p->f6)); }

double complex rv_filter_ha(double omega) {
  const rv_wparams *p = P;
  double complex s = I * omega;
  double w2 = 2 * RV_PI * p->f2;
  return s * s * w2 * w2 / (quad(s, p->f1, p->Q1) * quad(s, p->f2, p->Q1));
}

double complex rv_filter_hb(double omega) {
  const rv_wparams *p = P;
  double complex s = I * omega;
  double complex num = (s + 2 * RV_PI * p->f3) * quad(s, p->f5, p->Q5) * 2 * RV_PI * klow(p) *
                       p->f4 * p->f4 * p->f6 * p->f6;
  double complex den = quad(s, p->f4, p->Q4) * quad(s, p->f6, p->Q6) * p->f3 * p->f5 * p->f5;
  return num / den;
}

double complex rv_filter_hab(double omega) {
  return rv_filter_ha(omega) * rv_filter_hb(omega);
}

/* |quad(i omega)|^2 in real arithmetic: (w0^2 - omega^2)^2 + (w0/Q omega)^2,
** each term rounded as the complex form rounds it. */
static double quad2(double omega, double f, double Q) {
  double w = 2 * RV_PI * f, re = -(omega * omega) + w * w, im = w / Q * omega;
  return re * re + im * im;
}

/* The quadrature grid needs only the squared magnitude: a ratio of squared
** magnitudes of the factors, each in real arithmetic at s = i omega, so no
** complex product or division at each node (the grid's building calls this
** a few thousand times). */
double rv_filter_hab2(double omega) {
  const rv_wparams *p = P;
  double w2 = 2 * RV_PI * p->f2, a3 = 2 * RV_PI * p->f3, o2 = omega * omega,
         g = 2 * RV_PI * klow(p) * p->f4 * p->f4 * p->f6 * p->f6 / (p->f3 * p->f5 * p->f5);
  double num = o2 * o2 * w2 * w2 * w2 * w2 * (a3 * a3 + o2) * quad2(omega, p->f5, p->Q5) * g * g;
  double den = quad2(omega, p->f1, p->Q1) * quad2(omega, p->f2, p->Q1) *
               quad2(omega, p->f4, p->Q4) * quad2(omega, p->f6, p->Q6);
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

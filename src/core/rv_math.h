/*
** rv_math.h -- small shared definitions of the core (not public).
*/
#ifndef RV_MATH_H
#define RV_MATH_H

#include <gsl/gsl_errno.h>
#include "rv_error.h"           /* rv_gsl_quiet: before every entry into GSL */

#define RV_PI 3.14159265358979323846

/* An eigenvalue whose imaginary part is below 1e-9 of its modulus is real
** (an overdamped root, no oscillation): rounding leaves a real root's
** imaginary part near 1e-16 of |s| (times the eigenproblem's
** conditioning), far below this.  rv_modes.c and rv_poles.c. */
#define RV_REAL_TOL 1e-9

static inline int rv_finite(double x) { return x - x == 0; }

#endif

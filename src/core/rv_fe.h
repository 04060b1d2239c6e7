/*
** rv_fe.h -- a carbody's flexible modes from a finite-element model
** (railvib-model(7), GENERAL VEHICLE): each mode's shape X(x) and slope
** X'(x) from its samples by a natural cubic spline (GSL), whose zero
** curvature at the ends is the free-free carbody's.
*/
#ifndef RV_FE_H
#define RV_FE_H

#include "rv_error.h"
#include "rv_beam.h"

/* A carbody from a finite-element model (railvib-model(7), GENERAL
** VEHICLE): its flexible modes in place of the beam's, each a frequency,
** damping ratio, modal mass and shape sampled from x = 0 to lc. */
#define RV_FE_MAXS 64
typedef struct rv_femode {
  double f, zeta, mass;
  int ns;                   /* samples, 4 ... RV_FE_MAXS */
  double x[RV_FE_MAXS], X[RV_FE_MAXS];
} rv_femode;
typedef struct rv_fe {
  int n;                    /* modes, 0 (the beam's) ... RV_NBEND_MAX */
  rv_femode mode[RV_NBEND_MAX];
} rv_fe;

/* Check fe, the modes of a carbody of length lc: each mode's f (0 < f <=
** 1000 Hz), zeta (0 <= zeta <= 10), mass (0 < mass <= 1e7 kg), samples (4 ... RV_FE_MAXS, x strictly
** ascending from 0 to lc, X finite and not all 0) [EINVAL, naming the
** mode and field]. */
RV_API rv_status rv_fe_check(const rv_fe *fe, double lc, rv_error *e);

/* What rv_fe_check_at found wrong: the mode (0-based) and its field, and
** for RV_FE_POS and RV_FE_VAL the sample (0-based): so that a reader of a
** file can name the line and cell the value came from. */
typedef enum rv_fe_field {
  RV_FE_NONE, RV_FE_COUNT, RV_FE_F, RV_FE_ZETA, RV_FE_MASS,
  RV_FE_SHAPE,              /* the samples as a whole: their number, all 0 */
  RV_FE_POS, RV_FE_VAL      /* x[sample], X[sample] */
} rv_fe_field;
typedef struct rv_fe_where {
  rv_fe_field field;
  int mode, sample;
} rv_fe_where;

/* rv_fe_check, and where (may be NULL) what it found wrong (RV_FE_NONE:
** nothing; RV_FE_COUNT: the number of modes). */
RV_API rv_status rv_fe_check_at(const rv_fe *fe, double lc, rv_fe_where *where, rv_error *e);

/* Mode md's shape (deriv 0) or slope (1) at x in [0, lc]; NaN if the
** spline cannot be made (out of memory). */
RV_API double rv_fe_X(const rv_femode *md, double x, int deriv);

#endif

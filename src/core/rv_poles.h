/*
** rv_poles.h -- the damped eigenvalues a grid's panels are placed by
** (rv_grid.c): those of the modes that reach the carbody, without their
** shapes' normalisation, names or undamped matches.  Not public.
*/
#ifndef RV_POLES_H
#define RV_POLES_H

#include <complex.h>
#include "rv_model.h"

#define RV_POLES_MAX (2 * RV_NDOF_MAX + 2)

/* A mode with less than this share of its kinetic energy in the carbody
** does not reach it: a mode that leaves the carbody still by symmetry
** (two like items at one place moving against each other) has 0 up to
** rounding. */
#define RV_POLES_BODY_SHARE 1e-12

/* The eigenvalues s (Im s > 0: one of each oscillating pair, ascending
** |s|) of the modes that reach the carbody: of the first-order form
** restricted to the coordinates connected to the carbody's through the
** stiffness, damping and bushed rods (a coordinate outside that set, a
** bogie's pitch without a rod, moves no carbody coordinate), those with
** at least RV_POLES_BODY_SHARE of their kinetic energy in the carbody.
** *n of them into s[RV_POLES_MAX] [ENOMEM, ENUMERIC]. */
rv_status rv_poles_body(const rv_model *m, double complex *s, int *n, rv_error *e);

#endif

/*
** rv_poles.h -- the damped eigenvalues a grid's panels are placed by
** (rv_grid.c): those of the coordinates the carbody is coupled to, without
** shapes or names.  Not public.
*/
#ifndef RV_POLES_H
#define RV_POLES_H

#include <complex.h>
#include "rv_model.h"

#define RV_POLES_MAX (2 * RV_NDOF_MAX + 2)

/* The eigenvalues s (Im s > 0: one of each oscillating pair, ascending
** |s|) of the first-order form restricted to the coordinates connected to
** the carbody's through the stiffness, damping and bushed rods: a
** coordinate outside that set (a bogie's pitch without a rod) moves no
** carbody coordinate, so its modes are no poles of the carbody's response.
** *n of them into s[RV_POLES_MAX] [ENOMEM, ENUMERIC]. */
rv_status rv_poles_body(const rv_model *m, double complex *s, int *n, rv_error *e);

#endif

/*
** rv_bush.h -- the traction rod in a bush (railvib-model(7), GENERAL
** VEHICLE): a bush of stiffness kb in series with the rod's spring ktr and
** damper ctr.  Between them is a massless node, the rod's own stretch u:
**   kb (d - u) = ktr u + ctr u'        (per side; d the rod's stretch)
** In the frequency domain the rod is the dynamic stiffness
**   kb (ktr + i w ctr) / (kb + ktr + i w ctr);
** in time and for modes u is a first-order state.  A bushed rod without
** damping (case undamped, or ctr = 0) is the series spring kb ktr /
** (kb + ktr), in K as any spring; only a damped one is first order.
*/
#ifndef RV_BUSH_H
#define RV_BUSH_H

#include <complex.h>
#include "rv_model.h"

/* Each first-order rod's dynamic stiffness at omega, both sides (2x the
** above), into kr[0 .. m->nbush - 1]. */
void rv_bush_dyn(const rv_model *m, double omega, double complex kr[2]);
/* The same at a complex frequency s (a pole: rv_poles.c); s = i omega above. */
void rv_bush_dyn_s(const rv_model *m, double complex s, double complex kr[2]);

/* The first-order form d/dt [q; v; u] = A [q; v; u] of a model with
** m->nbush nodes, into A (row-major, dim = 2 m->n + m->nbush square, zeroed
** by the caller): the rows of q and v as for any model, then the nodes'. */
void rv_bush_firstorder(const rv_model *m, double *A, int dim);

/* The nodes' static stretch for coordinates q: u = kb d / (kb + ktr). */
void rv_bush_static(const rv_model *m, const double *q, double u[2]);

#endif

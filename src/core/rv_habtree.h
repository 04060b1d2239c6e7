/*
** rv_habtree.h -- where a grid's panels resolve the comfort weighting
** |Hab|^2 (rv_grid.c).  The halvings it needs depend on the band alone,
** not on the vehicle, so they are found once a band and thread and kept:
** a Monte Carlo builds a grid a sample over one band.  Not public.
*/
#ifndef RV_HABTREE_H
#define RV_HABTREE_H

#include "rv_filon.h"

typedef struct rv_habtree rv_habtree;

/* A panel resolves |Hab|^2 when halving it changes the weighting's
** integral over it by at most this share. */
#define RV_HAB_TOL 1e-10

/* The weighting's panels over [wa, wb] rad/s cut into nbase base panels,
** at most maxdepth halvings deep, this thread's (kept until it asks for
** another band); NULL if they could not be kept (then rv_habtree_ok
** judges each panel itself). */
const rv_habtree *rv_habtree_get(double wa, double wb, int nbase, int maxdepth,
                                 const rv_filon *fl);

/* Whether the panel [a, a + h], d halvings below its base panel, resolves
** |Hab|^2: at or below a panel where halving changes the weighting's
** integral by at most RV_HAB_TOL of it (the weighting is smooth, no pole
** of the model: this is all it asks).  a must come from the base
** panels' bounds by halving, as rv_grid.c makes them. */
int rv_habtree_ok(const rv_habtree *t, const rv_filon *fl, double a, double h, int d);

#endif

/*
** rv_habtree.c -- the weighting's own panels over a band, kept per thread.
**
** A panel resolves |Hab|^2 when its 16-node rule and that of its two
** halves agree to RV_HAB_TOL.  The halvings this alone asks for make a
** tree whose leaves, ascending, are kept with their depths; a grid's panel
** at or below a leaf resolves the weighting (a leaf's halves integrate the
** smooth filter more closely still), one above a leaf does not.  The test
** costs 48 evaluations of the filter a panel, the most of placing the
** panels once the poles are known; the kept leaves cost a binary search.
*/
#include <math.h>
#include <stddef.h>
#include "rv_habtree.h"
#include "rv_comfort.h"

#define MAXLEAVES 512     /* 0-500 Hz needs 15 */

struct rv_habtree {
  double wa, wb;
  int nbase, maxdepth, n;   /* n = 0: not kept */
  double a[MAXLEAVES];    /* the leaves' lower bounds, ascending */
  unsigned char d[MAXLEAVES];
};

static _Thread_local rv_habtree kept;

static double hab_gl(const rv_filon *fl, double a, double h) {
  double s = 0;
  for (int i = 0; i < RV_FILON_N; i++) s += fl->w[i] * rv_filter_hab2(a + 0.5 * h * (1 + fl->x[i]));
  return 0.5 * h * s;
}

static int resolved(const rv_filon *fl, double a, double h) {
  double q = hab_gl(fl, a, h), q2 = hab_gl(fl, a, 0.5 * h) + hab_gl(fl, a + 0.5 * h, 0.5 * h);
  return fabs(q - q2) <= RV_HAB_TOL * fabs(q2);
}

/* The leaves below panel [a, a + h] at depth d into t; 0 if too many. */
static int leaves(rv_habtree *t, const rv_filon *fl, double a, double h, int d) {
  if (!resolved(fl, a, h))
    return d < t->maxdepth && leaves(t, fl, a, 0.5 * h, d + 1) &&
           leaves(t, fl, a + 0.5 * h, 0.5 * h, d + 1);
  if (t->n == MAXLEAVES) return 0;
  t->a[t->n] = a;
  t->d[t->n++] = (unsigned char)d;
  return 1;
}

const rv_habtree *rv_habtree_get(double wa, double wb, int nbase, int maxdepth,
                                 const rv_filon *fl) {
  rv_habtree *t = &kept;
  double h = (wb - wa) / nbase;
  if (t->n > 0 && t->wa == wa && t->wb == wb && t->nbase == nbase && t->maxdepth == maxdepth)
    return t;
  t->wa = wa; t->wb = wb; t->nbase = nbase; t->maxdepth = maxdepth; t->n = 0;
  for (int b = 0; b < nbase; b++)
    if (!leaves(t, fl, wa + b * h, h, 0)) {
      t->n = 0;
      return NULL;
    }
  return t;
}

int rv_habtree_ok(const rv_habtree *t, const rv_filon *fl, double a, double h, int d) {
  int lo = 0, hi;
  if (t == NULL) return resolved(fl, a, h);
  hi = t->n - 1;                   /* the last leaf starting at or before a */
  while (lo < hi) {
    int mid = (lo + hi + 1) / 2;
    if (t->a[mid] <= a) lo = mid;
    else hi = mid - 1;
  }
  return t->d[lo] <= d;
}

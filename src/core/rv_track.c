/*
** rv_track.c -- the track irregularity spectrum.
*/
#include <string.h>
#include "rv_track.h"
#include "rv_math.h"

rv_track rv_track_good(void) {
  rv_track t = {RV_TRACK_A_GOOD, RV_TRACK_OC, RV_TRACK_OR};
  return t;
}

rv_track rv_track_poor(void) {
  rv_track t = {RV_TRACK_A_POOR, RV_TRACK_OC, RV_TRACK_OR};
  return t;
}

rv_status rv_track_named(const char *name, rv_track *t, rv_error *e) {
  if (name && strcmp(name, "good") == 0) { *t = rv_track_good(); return RV_OK; }
  if (name && strcmp(name, "poor") == 0) { *t = rv_track_poor(); return RV_OK; }
  return rv_seterr(e, RV_ENAME, "track: expected \"good\", \"poor\" or a number A > 0 (rad m), got \"%s\"",
                   name ? name : "(null)");
}

rv_status rv_track_check(const rv_track *t, rv_error *e) {
  if (!(rv_finite(t->A) && t->A > 0))
    return rv_seterr(e, RV_EINVAL, "track: A: expected a finite number > 0 (rad m), got %g", t->A);
  if (!(rv_finite(t->Oc) && t->Oc > 0))
    return rv_seterr(e, RV_EINVAL, "track: Oc: expected a finite number > 0 (rad/m), got %g", t->Oc);
  if (!(rv_finite(t->Or) && t->Or > 0))
    return rv_seterr(e, RV_EINVAL, "track: Or: expected a finite number > 0 (rad/m), got %g", t->Or);
  return RV_OK;
}

double rv_track_psd(const rv_track *t, double omega, double V) {
  double w2 = omega * omega, vc = V * t->Oc, vr = V * t->Or;
  return t->A * t->Oc * t->Oc * V * V * V / ((w2 + vc * vc) * (w2 + vr * vr));
}

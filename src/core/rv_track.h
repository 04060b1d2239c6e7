/*
** rv_track.h -- the vertical track irregularity spectrum (ORE B176 form,
** MODEL.md section 7), as a PSD in angular frequency omega = V * Omega.
*/
#ifndef RV_TRACK_H
#define RV_TRACK_H

#include "rv_error.h"

typedef struct rv_track {
  double A;         /* roughness coefficient, rad m */
  double Oc;        /* cut-off wavenumber Omega_c, rad/m */
  double Or;        /* cut-off wavenumber Omega_r, rad/m */
} rv_track;

#define RV_TRACK_A_GOOD 2.119e-7
#define RV_TRACK_A_POOR 6.124e-7
#define RV_TRACK_OC 0.8246
#define RV_TRACK_OR 0.0206

/* Good track (the default) or poor track. */
rv_track rv_track_good(void);
rv_track rv_track_poor(void);
/* "good" or "poor" */
rv_status rv_track_named(const char *name, rv_track *t, rv_error *e);
/* A, Oc, Or must be finite and > 0. */
rv_status rv_track_check(const rv_track *t, rv_error *e);

/* G(omega) at speed V (m/s), m^2 s / rad. */
double rv_track_psd(const rv_track *t, double omega, double V);

#endif

/*
** rvl_band.h -- a recording's statistics in Lua (lua/railvib/recording.lua
** makes p:band, p:sd and p:psd of them; railvib-model(7), TRACK
** RECORDINGS):
**   p:_band(lmin, lmax) -> the recording band-passed (rv_rec_bandpass)
**   p:_sections(len) -> a list of {from, to, sd, peak, at, gaps}
**   p:_recwelch(nseg, window) -> Omega, S, segments, share of the samples
**                              used (window: 0 Hann, 1 Hamming, 2 none)
**   core._welchdof(window, nseg, k) -> degrees of freedom of k segments
**   core._chi2band(dof, p) -> lo, hi factors of the confidence band
**   core._lnbias(dof) -> ln(dof/2) - psi(dof/2), the mean shortfall of ln S
**   p:_chord(a, b, hmin) -> the heights of a versine recording (rv_rec_chord)
**   core._bandgain(dx, lmin, lmax, lambda) -> the band's gain
**   core._chordgain(a, b, lambda) -> the chord's |H|
*/
#ifndef RVL_BAND_H
#define RVL_BAND_H

#include <lua.h>

/* Add the methods to core._profile_methods (registered before) and
** core._bandgain to the module table on top of the stack. */
void rvl_band_register(lua_State *L);

/* The factors lo, hi within which the true PSD lies with probability p
** about a Welch estimate of nu degrees of freedom (it is S chi2(nu)/nu:
** GSL's chi-square quantiles); s:confidence and p:psd both use it. */
void rvl_chi2band(double nu, double p, double *lo, double *hi);

#endif

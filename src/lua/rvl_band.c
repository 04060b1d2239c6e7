/*
** rvl_band.c -- a recording's statistics (rvl_band.h): band-passes,
** sections and Welch's PSD over its gap-free runs, by rv_recording.h.
*/
#include <math.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_sf_psi.h>
#include <lua.h>
#include <lauxlib.h>
#include "rvl_util.h"
#include "rvl_signal.h"
#include "rvl_profile.h"
#include "rvl_band.h"
#include "rv_recording.h"

#define PI 3.14159265358979323846

static void checkrec(lua_State *L, const char *fn, rvl_recording *r) {
  if (!rvl_torecording(L, 1, r))
    luaL_error(L, "%s: expected a recording as self: a profile of evenly spaced samples "
               "without events (railvib.profile.load(path, {x =, z =}) resamples one), got %s",
               fn, rvl_describe(L, 1));
}

/* p:_band(lmin, lmax) -> the band-passed recording */
static int p_band(lua_State *L) {
  rvl_recording r;
  double lmin = luaL_checknumber(L, 2), lmax = luaL_checknumber(L, 3), *y;
  rv_error e = {RV_OK, ""};
  checkrec(L, "band", &r);
  if (!(lmin > 2 * r.dx))
    return luaL_error(L, "band: the shortest wavelength %s m is not above twice the step "
                      "(%s m): the recording cannot resolve it", rvl_pushnum(L, lmin),
                      rvl_pushnum(L, r.dx));
  y = rvl_pushrecording(L, "band", r.n, r.x0, r.dx);
  if (rv_rec_bandpass(r.z, r.n, r.dx, lmin, lmax, y, &e) != RV_OK)
    return rvl_coreerror(L, "band", &e);
  rvl_recording_done(L, -1);
  return 1;
}

/* p:_chord(a, b, hmin) -> the heights of a versine recording */
static int p_chord(lua_State *L) {
  rvl_recording r;
  double a = luaL_checknumber(L, 2), b = luaL_checknumber(L, 3), hmin = luaL_checknumber(L, 4);
  double *z;
  rv_error e = {RV_OK, ""};
  checkrec(L, "chord", &r);
  z = rvl_pushrecording(L, "chord", r.n, r.x0, r.dx);
  if (rv_rec_chord(r.z, r.n, r.dx, a, b, hmin, z, &e) != RV_OK)
    return rvl_coreerror(L, "chord", &e);
  rvl_recording_done(L, -1);
  return 1;
}

/* core._chordgain(a, b, lambda) -> |H| */
static int l_chordgain(lua_State *L) {
  lua_pushnumber(L, rv_rec_chordgain(luaL_checknumber(L, 1), luaL_checknumber(L, 2),
                                     luaL_checknumber(L, 3)));
  return 1;
}

/* core._welchdof(window, nseg, k) -> the degrees of freedom of k segments */
static int l_welchdof(lua_State *L) {
  lua_Integer w = luaL_checkinteger(L, 1), nseg = luaL_checkinteger(L, 2);
  double k = luaL_checknumber(L, 3), rho;
  luaL_argcheck(L, w >= RV_WIN_HANN && w <= RV_WIN_RECT && nseg >= 8 && k >= 1, 1, "bad window");
  rho = rv_window_rho((rv_window)w, (size_t)nseg);
  lua_pushnumber(L, 2 * k / (1 + 2 * rho * (k - 1) / k));
  return 1;
}

void rvl_chi2band(double nu, double p, double *lo, double *hi) {
  rv_gsl_quiet();
  *lo = nu / gsl_cdf_chisq_Pinv((1 + p) / 2, nu);
  *hi = nu / gsl_cdf_chisq_Pinv((1 - p) / 2, nu);
}

/* core._chi2band(dof, p) -> lo, hi (rvl_chi2band) */
static int l_chi2band(lua_State *L) {
  double nu = luaL_checknumber(L, 1), p = luaL_checknumber(L, 2), lo, hi;
  luaL_argcheck(L, nu > 0 && p > 0 && p < 1, 2, "expected dof > 0 and 0 < p < 1");
  rvl_chi2band(nu, p, &lo, &hi);
  lua_pushnumber(L, lo);
  lua_pushnumber(L, hi);
  return 2;
}

/* core._lnbias(dof) -> ln(dof/2) - psi(dof/2): what ln of an estimate
** S chi2(dof)/dof falls short of ln S on average (GSL's digamma) */
static int l_lnbias(lua_State *L) {
  double nu = luaL_checknumber(L, 1);
  luaL_argcheck(L, nu > 0, 1, "expected dof > 0");
  rv_gsl_quiet();
  lua_pushnumber(L, log(nu / 2) - gsl_sf_psi(nu / 2));
  return 1;
}

static void setnum(lua_State *L, const char *k, double v) {
  lua_pushnumber(L, v);
  lua_setfield(L, -2, k);
}

/* p:_sections(len) -> {{from =, to =, sd =, peak =, at =, gaps =}, ...}
** (NaN sd or peak: a section without samples) */
static int p_sections(lua_State *L) {
  rvl_recording r;
  double len = luaL_checknumber(L, 2);
  rv_rec_section *sec;
  size_t ns;
  rv_error e = {RV_OK, ""};
  checkrec(L, "sd", &r);
  if (!(isfinite(len) && len >= r.dx))
    return luaL_error(L, "sd: option 'length': expected a section length >= the step %s m, "
                      "got %s", rvl_pushnum(L, r.dx), rvl_pushnum(L, len));
  ns = rv_rec_nsections(r.n, r.dx, len);
  sec = lua_newuserdatauv(L, ns * sizeof *sec, 0);
  if (rv_rec_sections(r.z, r.n, r.x0, r.dx, len, sec, &e) != RV_OK)
    return rvl_coreerror(L, "sd", &e);
  lua_createtable(L, (int)ns, 0);
  for (size_t k = 0; k < ns; k++) {
    lua_createtable(L, 0, 6);
    setnum(L, "from", sec[k].from);
    setnum(L, "to", sec[k].to);
    setnum(L, "sd", sec[k].sd);
    setnum(L, "peak", sec[k].peak);
    setnum(L, "at", sec[k].peak_at);
    setnum(L, "gaps", sec[k].gaps);
    lua_rawseti(L, -2, (lua_Integer)k + 1);
  }
  return 1;
}

/* p:_recwelch(nseg, window) -> Omega, S (bins 1..nseg/2), segments, share
** used; window an rv_window */
static int p_recwelch(lua_State *L) {
  rvl_recording r;
  lua_Integer nseg = luaL_checkinteger(L, 2);
  double *S, used;
  size_t k;
  rv_error e = {RV_OK, ""};
  checkrec(L, "psd", &r);
  if (nseg < 8 || (size_t)nseg > r.n || (nseg & (nseg - 1)) != 0)
    return luaL_error(L, "psd: option 'segment': expected a power of two in [8, %d] (samples "
                      "of the recording), got %d", (int)r.n, (int)nseg);
  S = lua_newuserdatauv(L, ((size_t)nseg / 2 + 1) * sizeof *S, 0);
  if (rv_rec_welch(r.z, r.n, r.dx, (size_t)nseg, (rv_window)luaL_checkinteger(L, 3), S, &k,
                   &used, &e) != RV_OK)
    return rvl_coreerror(L, "psd", &e);
  lua_createtable(L, (int)nseg / 2, 0);
  lua_createtable(L, (int)nseg / 2, 0);
  for (lua_Integer b = 1; b <= nseg / 2; b++) {
    lua_pushnumber(L, 2 * PI * (double)b / ((double)nseg * r.dx));
    lua_rawseti(L, -3, b);
    lua_pushnumber(L, S[b]);
    lua_rawseti(L, -2, b);
  }
  lua_pushinteger(L, (lua_Integer)k);
  lua_pushnumber(L, used);
  return 4;
}

/* core._bandgain(dx, lmin, lmax, lambda) -> what the band keeps of a sinusoid */
static int l_bandgain(lua_State *L) {
  lua_pushnumber(L, rv_rec_bandgain(luaL_checknumber(L, 1), luaL_checknumber(L, 2),
                                    luaL_checknumber(L, 3), luaL_checknumber(L, 4)));
  return 1;
}

void rvl_band_register(lua_State *L) {
  static const luaL_Reg methods[] = {{"_band", p_band}, {"_sections", p_sections},
                                     {"_recwelch", p_recwelch}, {"_chord", p_chord},
                                     {NULL, NULL}};
  static const luaL_Reg fns[] = {{"_bandgain", l_bandgain}, {"_chordgain", l_chordgain},
                                 {"_welchdof", l_welchdof}, {"_chi2band", l_chi2band},
                                 {"_lnbias", l_lnbias}, {NULL, NULL}};
  lua_getfield(L, -1, "_profile_methods");
  luaL_setfuncs(L, methods, 0);
  lua_pop(L, 1);
  luaL_setfuncs(L, fns, 0);
}

/*
** rvl_welch.c -- a spectrum of samples alone: a Welch estimate of a signal
** (see rvl_welch.h).
*/
#include <math.h>
#include <string.h>
#include <lua.h>
#include <lauxlib.h>
#include "rvl_util.h"
#include "rvl_signal.h"
#include "rvl_sampled.h"
#include "rvl_welch.h"
#include "rvl_band.h"

#define TWO_PI 6.283185307179586

double rvl_welch_at(lua_State *L, const rvl_sampled *s, double f) {
  const double *fr = s->data, *p = s->data + s->n;
  size_t lo = 0, hi = s->n - 1;
  if (!(f >= fr[0] && f <= fr[hi]))
    luaL_error(L, "at: expected a frequency in [%s, %s] Hz (the estimate's band), got %s",
               rvl_pushnum(L, fr[0]), rvl_pushnum(L, fr[hi]), rvl_pushnum(L, f));
  while (hi - lo > 1) {                /* fr[lo] <= f <= fr[hi] */
    size_t mid = lo + (hi - lo) / 2;
    if (fr[mid] <= f) lo = mid;
    else hi = mid;
  }
  return p[lo] + (f - fr[lo]) / (fr[hi] - fr[lo]) * (p[hi] - p[lo]);
}

/* The local maxima of a Welch estimate, each refined by the parabola
** through ln psd at it and its neighbours (a Hann window's main lobe is
** near Gaussian, so its log near a parabola); at most n / 2 of them. */
static size_t welchpeaks(const rvl_sampled *s, rv_peak *pk) {
  const double *f = s->data, *p = s->data + s->n;
  size_t np = 0;
  for (size_t i = 1; i + 1 < s->n; i++) {
    if (!(p[i] > p[i - 1] && p[i] >= p[i + 1])) continue;
    pk[np].omega = TWO_PI * f[i];
    pk[np].psd = p[i];
    pk[np].mode = -1;
    if (p[i - 1] > 0 && p[i + 1] > 0) {
      double a = log(p[i - 1]), b = log(p[i]), c = log(p[i + 1]), den = a - 2 * b + c;
      if (den < 0) {                   /* so |d| <= 1/2: within the bins around */
        double d = 0.5 * (a - c) / den;
        pk[np].omega = TWO_PI * (f[i] + d * 0.5 * (f[i + 1] - f[i - 1]));
        pk[np].psd = exp(b - 0.25 * (a - c) * d);
      }
    }
    np++;
  }
  return np;
}

/* The modes of the vehicle a Welch estimate's signal came from, each peak
** given the one it belongs to as v:psd's peaks are (rv_response_peak_mode);
** NULL (no names) for a signal of no vehicle or when the modes fail. */
static const rv_modes *welchmodes(lua_State *L, const rvl_sampled *s, rv_peak *pk, size_t np) {
  rv_modes *ms;
  rv_error e = {RV_OK, ""};
  if (!s->named) return NULL;
  ms = lua_newuserdatauv(L, sizeof *ms, 0);                /* 4 kB: not on the C stack */
  if (rv_modes_compute(&s->r.m, ms, &e) != RV_OK) return NULL;
  for (size_t i = 0; i < np; i++) pk[i].mode = rv_response_peak_mode(&s->r, ms, pk[i].omega);
  return ms;
}

size_t rvl_welch_peaks(lua_State *L, const rvl_sampled *s, rv_peak *pk, const rv_modes **msp) {
  size_t np = welchpeaks(s, pk);
  *msp = welchmodes(L, s, pk, np);
  return np;
}

/* Chi-square with the estimate's degrees of freedom. */
int rvl_welch_confidence(lua_State *L, const rvl_sampled *s, int pidx) {
  double p = 0.95, lo, hi;
  if (!lua_isnoneornil(L, pidx) &&
      (lua_type(L, pidx) != LUA_TNUMBER || !((p = lua_tonumber(L, pidx)) > 0 && p < 1))) {
    const char *got = rvl_describe(L, pidx);
    return luaL_error(L, "confidence: expected a probability in (0, 1), got %s", got);
  }
  rvl_chi2band(s->dof, p, &lo, &hi);
  lua_pushnumber(L, lo);
  lua_pushnumber(L, hi);
  return 2;
}

/* A number field of the table at idx, finite and > 0 (a Welch estimate's
** header, from lua/railvib/timedomain.lua). */
static double posfield(lua_State *L, int idx, const char *key) {
  double x = 0;
  lua_getfield(L, idx, key);
  if (lua_type(L, -1) != LUA_TNUMBER || !(isfinite(x = lua_tonumber(L, -1)) && x > 0)) {
    const char *got = rvl_describe(L, -1);
    luaL_error(L, "spectrum: field '%s': expected a finite number > 0, got %s", key, got);
  }
  lua_pop(L, 1);
  return x;
}

int rvl_welch_new(lua_State *L) {
  size_t n;
  rvl_sampled *s;
  luaL_checktype(L, 1, LUA_TTABLE);
  luaL_checktype(L, 2, LUA_TTABLE);
  luaL_checktype(L, 3, LUA_TTABLE);
  lua_settop(L, 3);
  n = (size_t)lua_rawlen(L, 1);
  if (n < 3 || n != (size_t)lua_rawlen(L, 2) || n > (size_t)1 << 40)
    return luaL_error(L, "spectrum: expected two lists of the same length, at least 3, got %d "
                      "and %d", (int)lua_rawlen(L, 1), (int)lua_rawlen(L, 2));
  s = lua_newuserdatauv(L, sizeof *s + 2 * n * sizeof(double), RVL_NUV);    /* at 4 */
  memset(s, 0, sizeof *s);
  s->kind = RVL_K_PSD;
  s->welch = 1;
  s->n = n;
  for (size_t i = 0; i < n; i++) {
    double *f = s->data + i, *p = s->data + n + i;
    lua_rawgeti(L, 1, (lua_Integer)i + 1);
    lua_rawgeti(L, 2, (lua_Integer)i + 1);
    *f = lua_tonumber(L, -2);
    *p = lua_tonumber(L, -1);
    if (lua_type(L, -2) != LUA_TNUMBER || lua_type(L, -1) != LUA_TNUMBER || !isfinite(*f) ||
        !isfinite(*p) || *p < 0 || *f < 0 || (i > 0 && !(*f > f[-1])))
      return luaL_error(L, "spectrum: sample %d: expected f rising from >= 0 and psd finite "
                        "and >= 0", (int)i + 1);
    lua_pop(L, 2);
  }
  s->fmin = s->data[0];
  s->fmax = s->data[n - 1];
  s->df = posfield(L, 3, "df");
  s->fs = posfield(L, 3, "fs");
  s->dof = posfield(L, 3, "dof");
  s->segments = (lua_Integer)posfield(L, 3, "segments");
  lua_getfield(L, 3, "signal");                 /* v:simulate's: its peaks name modes */
  {
    const rv_response *r = rvl_signal_origin(L, -1);
    if (r) {
      s->r = *r;
      s->named = 1;
    }
  }
  lua_pop(L, 1);
  lua_getfield(L, 3, "label");
  lua_getfield(L, 3, "what");
  if (lua_type(L, -2) != LUA_TSTRING || lua_type(L, -1) != LUA_TSTRING)
    return luaL_error(L, "spectrum: fields 'label' and 'what': expected strings");
  lua_setiuservalue(L, 4, RVL_UV_WHAT);
  lua_setiuservalue(L, 4, RVL_UV_LABEL);
  lua_getfield(L, 3, "unit");            /* optional: the CSV's unit line */
  lua_setiuservalue(L, 4, RVL_UV_UNIT);
  luaL_setmetatable(L, RVL_SPECTRUM);
  return 1;
}

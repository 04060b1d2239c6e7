/*
** rvl_profile.c -- the profile object.  One userdata holds the header, the
** samples and the events, so the collector owns all of it; the tables
** p.x and p.z are made on first use and kept as user values.
**
** What a profile shows (p.x, p.z, #p, csv, plot, psd) is its samples when
** it has no events, else the whole of it on a uniform grid fine enough for
** its shortest feature: the smallest sample spacing or 1/VIEW_PER_EVENT of
** the shortest event, at most VIEW_MAX points.
*/
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <lua.h>
#include <lauxlib.h>
#include "rvl_util.h"
#include "rvl_opts.h"
#include "rvl_file.h"
#include "rvl_csv.h"
#include "rvl_track.h"
#include "rvl_profile.h"
#include "rvl_signal.h"
#include "rvl_progress.h"
#include "rv_signal.h"

#define VIEW_PER_EVENT 64        /* grid points along the shortest event */
#define VIEW_MAX 1000001         /* points in a view of events (8 MB a column) */
#define MAXEVENTS 10000          /* events on one profile */
#define UV_X 1
#define UV_Z 2
#define UV_RAILS 3               /* a recording's {left =, right =}, or nil */
#define EVEN_TOL 1e-9            /* the relative spread of steps an even grid has */

typedef struct profobj {
  rv_profile p;             /* points into data */
  size_t n, nev;
  size_t ngap;              /* heights that are NaN (a recording's gaps) */
  double step;              /* the even grid's step: 0 not known yet, < 0 uneven */
  const char *cls;          /* a realisation's built-in spectrum (its speed limit), or NULL */
  double data[];            /* x[n], z[n], then the events */
} profobj;

static rv_event *events(profobj *o) { return (rv_event *)(void *)(o->data + 2 * o->n); }

static profobj *newprofile(lua_State *L, const char *fn, size_t n, size_t nev) {
  profobj *o;
  if (n > RV_SAMPLES_MAX / 2 || nev > MAXEVENTS)
    rvl_errorf(L, "%s: a profile of %zu samples and %zu events is past the limit of %zu "
               "samples (%.0f GiB) and %d events", fn, n, nev, RV_SAMPLES_MAX / 2,
               RV_SAMPLES_MAXBYTES / 1073741824.0, MAXEVENTS);
  o = lua_newuserdatauv(L, sizeof *o + 2 * n * sizeof(double) + nev * sizeof(rv_event), 3);
  o->n = n;
  o->nev = nev;
  o->ngap = 0;
  o->step = 0;
  o->cls = NULL;
  o->p.n = n;
  o->p.x = o->data;
  o->p.z = o->data + n;
  o->p.nev = nev;
  o->p.ev = events(o);
  luaL_setmetatable(L, RVL_PROFILE);
  return o;
}

static profobj *checkprofile(lua_State *L, int idx, const char *fn) {
  return rvl_checkself(L, idx, RVL_PROFILE, fn, "a profile");
}

/* The first gap's start, m. */
static double firstgap(const profobj *o) {
  for (size_t i = 0; i < o->n; i++)
    if (isnan(o->data[o->n + i])) return o->data[i];
  return NAN;
}

const rv_profile *rvl_toprofile(lua_State *L, int idx, const char *fn, const char *opt) {
  profobj *o = luaL_testudata(L, idx, RVL_PROFILE);
  if (o == NULL) {
    if (opt == NULL) rvl_selferror(L, idx, fn, "a profile");
    rvl_opterror(L, fn, opt, "a profile (railvib.profile{...}, railvib.profile.load, "
                 "railvib.profile.event{...}, t:realise{...}) or a track spectrum", idx);
  }
  if (o->ngap > 0)
    rvl_errorf(L, "%s: the profile has gaps (%zu samples missing, the first at %s m), which "
               "a run never bridges: take a stretch without them, p:window{from =, to =}",
               fn, o->ngap, rvl_pushnum(L, firstgap(o)));
  return &o->p;
}

int rvl_torecording(lua_State *L, int idx, rvl_recording *r) {
  profobj *o = luaL_testudata(L, idx, RVL_PROFILE);
  if (o == NULL || o->nev > 0 || o->n < 2) return 0;
  if (o->step == 0) {
    double d = (o->data[o->n - 1] - o->data[0]) / (double)(o->n - 1);
    o->step = d;
    for (size_t i = 1; i < o->n && o->step > 0; i++)
      if (fabs(o->data[i] - o->data[0] - (double)i * d) > EVEN_TOL * (double)o->n * d)
        o->step = -1;
  }
  if (o->step < 0) return 0;
  r->n = o->n;
  r->x0 = o->data[0];
  r->dx = o->step;
  r->z = o->data + o->n;
  r->ngap = o->ngap;
  return 1;
}

double *rvl_pushrecording(lua_State *L, const char *fn, size_t n, double x0, double dx) {
  double *z = rvl_pushuniform(L, fn, n, x0, dx);
  ((profobj *)lua_touserdata(L, -1))->step = dx;
  return z;
}

void rvl_recording_done(lua_State *L, int idx) {
  profobj *o = lua_touserdata(L, idx);
  o->ngap = 0;
  for (size_t i = 0; i < o->n; i++) o->ngap += isnan(o->data[o->n + i]) != 0;
}

double *rvl_pushuniform(lua_State *L, const char *fn, size_t n, double x0, double dx) {
  profobj *o = newprofile(L, fn, n, 0);
  for (size_t i = 0; i < n; i++) o->data[i] = x0 + (double)i * dx;
  return o->data + n;
}

double *rvl_pushprofile(lua_State *L, const char *fn, size_t n) {
  return newprofile(L, fn, n, 0)->data;
}

const char *rvl_profile_class(lua_State *L, int idx) {
  profobj *o = luaL_testudata(L, idx, RVL_PROFILE);
  return o ? o->cls : NULL;
}

/* ---- the view ---- */

static size_t view(const profobj *o, double *from, double *dx) {
  double a, b, step = INFINITY;
  size_t n;
  if (o->nev == 0) return o->n;
  rv_profile_extent(&o->p, &a, &b);
  for (size_t i = 1; i < o->n; i++)
    if (o->data[i] - o->data[i - 1] < step) step = o->data[i] - o->data[i - 1];
  for (size_t k = 0; k < o->nev; k++)
    if (o->p.ev[k].length / VIEW_PER_EVENT < step) step = o->p.ev[k].length / VIEW_PER_EVENT;
  if ((b - a) / step + 1 > VIEW_MAX) step = (b - a) / (VIEW_MAX - 1);
  n = (size_t)floor((b - a) / step + 0.5) + 1;
  *from = a;
  *dx = n > 1 ? (b - a) / (double)(n - 1) : 0;
  return n;
}

/* The i-th point of the view. */
static void viewpoint(const profobj *o, size_t i, double from, double dx, size_t *hint,
                      double *x, double *z) {
  if (o->nev == 0) {
    *x = o->data[i];
    *z = o->data[o->n + i];
    return;
  }
  *x = from + (double)i * dx;
  *z = rv_profile_z(&o->p, *x, hint);
}

static void pushcolumn(lua_State *L, profobj *o, int uv) {
  double from = 0, dx = 0, x, z;
  size_t n, hint = 0;
  if (lua_getiuservalue(L, 1, uv) == LUA_TTABLE) return;
  lua_pop(L, 1);
  n = view(o, &from, &dx);
  lua_createtable(L, (int)n, 0);
  for (size_t i = 0; i < n; i++) {
    if (i % 65536 == 0) rvl_checkinterrupt(L);
    viewpoint(o, i, from, dx, &hint, &x, &z);
    lua_pushnumber(L, uv == UV_X ? x : z);
    lua_rawseti(L, -2, (lua_Integer)i + 1);
  }
  lua_pushvalue(L, -1);
  lua_setiuservalue(L, 1, uv);
}

/* ---- constructors ---- */

static size_t listlen(lua_State *L, int idx, const char *fn, const char *key) {
  lua_Unsigned n;
  if (!lua_istable(L, idx)) {
    const char *got = rvl_describe(L, idx);
    luaL_error(L, "%s: '%s': expected a list of at least %d numbers, got %s", fn, key,
               RV_PROFILE_MINROWS, got);
  }
  n = lua_rawlen(L, idx);
  if (n < RV_PROFILE_MINROWS)
    luaL_error(L, "%s: '%s': expected a list of at least %d numbers, got %d", fn, key,
               RV_PROFILE_MINROWS, (int)n);
  return (size_t)n;
}

/* core._profile(x, z) -> a profile of the samples (checked by the core) */
static int l_profile(lua_State *L) {
  size_t n = listlen(L, 1, "profile", "x"), nz = listlen(L, 2, "profile", "z");
  profobj *o;
  rv_error e = {RV_OK, ""};
  if (nz != n)
    return luaL_error(L, "profile: expected as many z as x, got %d and %d", (int)nz, (int)n);
  o = newprofile(L, "profile", n, 0);
  rvl_readnumbers(L, 1, "profile", "x", n, o->data, " (m)");
  rvl_readnumbers(L, 2, "profile", "z", n, o->data + n, " (m)");
  if (rv_profile_check(&o->p, &e) != RV_OK) return rvl_coreerror(L, "profile", &e);
  return 1;
}

static double numopt(lua_State *L, const char *key, double deflt, int required) {
  if (required && lua_getfield(L, 1, key) == LUA_TNIL)
    luaL_error(L, "event: option '%s' is required, e.g. railvib.profile.event{shape = "
               "\"cosine\", length = 2, depth = 0.01, at = 50}", key);
  if (required) lua_pop(L, 1);
  return rvl_opt_number(L, 1, "event", key, deflt, "a finite number (m)");
}

/* core._event{shape =, length =, depth =, at =} -> a profile of one event */
static int l_event(lua_State *L) {
  static const char *const allowed[] = {"shape", "length", "depth", "at", NULL};
  static const char *const shapes[] = {"cosine", "step", NULL};
  rv_event ev;
  profobj *o;
  rv_error e = {RV_OK, ""};
  if (!rvl_checkopts(L, 1, "event", "railvib.profile.event{shape = \"cosine\", length = 2, "
                     "depth = 0.01, at = 50}", allowed, NULL))
    return luaL_error(L, "event: expected options {shape =, length =, depth =, at =}");
  ev.shape = rvl_opt_name(L, 1, "event", "shape", shapes, 0) ? RV_EVENT_STEP : RV_EVENT_COSINE;
  ev.length = numopt(L, "length", 0, 1);
  ev.depth = numopt(L, "depth", 0, 1);
  ev.at = numopt(L, "at", 0, 0);
  if (rv_event_check(&ev, &e) != RV_OK) return rvl_coreerror(L, "event", &e);
  o = newprofile(L, "event", 0, 1);
  events(o)[0] = ev;
  return 1;
}

/* p + q: the events of both on the samples of the one that has them */
static int p_add(lua_State *L) {
  profobj *a = luaL_testudata(L, 1, RVL_PROFILE), *b = luaL_testudata(L, 2, RVL_PROFILE), *o;
  const profobj *s;
  if (a == NULL && b == NULL) return rvl_selferror(L, 1, "__add", "a profile");
  if (a == NULL || b == NULL)
    return luaL_error(L, "profile: + adds a profile and an event (railvib.profile.event{...}), "
                      "got %s + %s", rvl_describe(L, 1), rvl_describe(L, 2));
  if (a->n && b->n)
    return luaL_error(L, "profile: + adds events to a profile, and both have samples "
                      "(%d and %d); add their heights into one railvib.profile{x =, z =}",
                      (int)a->n, (int)b->n);
  s = a->n ? a : b;
  o = newprofile(L, "+", s->n, a->nev + b->nev);
  memcpy(o->data, s->data, 2 * s->n * sizeof(double));
  memcpy(events(o), events(a), a->nev * sizeof(rv_event));
  memcpy(events(o) + a->nev, events(b), b->nev * sizeof(rv_event));
  o->cls = s->cls;                      /* a realisation with events: still the class's */
  return 1;
}

const char *const rvl_realisations[] = {"gaussian", "fixed", NULL};

rv_realisation rvl_opt_realisation(lua_State *L, int tidx, const char *fn, int *given) {
  if (given) {
    *given = lua_getfield(L, tidx, "realisation") != LUA_TNIL;
    lua_pop(L, 1);
  }
  return rvl_opt_name(L, tidx, fn, "realisation", rvl_realisations, RV_REALISE_GAUSSIAN)
      ? RV_REALISE_FIXED : RV_REALISE_GAUSSIAN;
}

/* core._realise(track, length, dx, seed, opts) -> a profile from 0 to length,
** opts.realisation its kind */
static int l_realise(lua_State *L) {
  rv_track t;
  double length = luaL_checknumber(L, 2), dx = luaL_checknumber(L, 3), *z;
  lua_Integer seed = luaL_checkinteger(L, 4);
  rv_realisation kind;
  size_t n;
  rvl_progress pr;
  rv_error e = {RV_OK, ""};
  rvl_track_get(L, 1, "realise", &t);
  if (!(isfinite(dx) && dx > 0 && dx <= 1e3))
    return luaL_error(L, "realise: option 'dx': expected a spacing in (0, 1000] m, got %s",
                      rvl_pushnum(L, dx));
  if (!(isfinite(length) && length >= 2 * dx && length / dx < (double)RV_REALISE_MAX))
    return rvl_errorf(L, "realise: option 'length': expected a length in [2 dx, %.4g] m "
                      "(at most %zu samples at dx = %s m: %.0f GiB with the FFT's), got %s",
                      dx * (double)RV_REALISE_MAX, RV_REALISE_MAX, rvl_pushnum(L, dx),
                      RV_SAMPLES_MAXBYTES / 1073741824.0, rvl_pushnum(L, length));
  if (seed < 1 || (lua_Unsigned)seed > RVL_SEED_MAX)
    return luaL_error(L, "realise: option 'seed': expected " RVL_SEED_TEXT ", got %I",
                      (LUAI_UACINT)seed);
  luaL_checktype(L, 5, LUA_TTABLE);
  kind = rvl_opt_realisation(L, 5, "realise", NULL);
  n = (size_t)floor(length / dx) + 1;
  z = rvl_pushuniform(L, "realise", n, 0, dx);
  ((profobj *)lua_touserdata(L, -1))->cls = t.name;    /* the built-ins' static names */
  rvl_track_use(L, &t);
  rvl_progress_start(L, &pr, "realise", 1);
  rvl_progress_check(&pr, rv_profile_realise_cb(&t, dx, n, (unsigned long)seed, kind, z,
                                                rvl_progress_step, &pr, &e), &e, "realise");
  rvl_progress_end(&pr);
  lua_pop(L, 1);                          /* the bar */
  return 1;
}

/* ---- methods ---- */

static int p_len(lua_State *L) {
  double a, d;
  lua_pushinteger(L, (lua_Integer)view(checkprofile(L, 1, "__len"), &a, &d));
  return 1;
}

static int p_index(lua_State *L) {
  profobj *o = checkprofile(L, 1, "__index");
  const char *key;
  double a, b;
  if (lua_type(L, 2) != LUA_TSTRING) return 0;
  key = lua_tostring(L, 2);
  lua_pushvalue(L, 2);
  if (lua_rawget(L, lua_upvalueindex(1)) != LUA_TNIL) return 1;
  lua_pop(L, 1);
  rv_profile_extent(&o->p, &a, &b);
  if (strcmp(key, "x") == 0) pushcolumn(L, o, UV_X);
  else if (strcmp(key, "z") == 0) pushcolumn(L, o, UV_Z);
  else if (strcmp(key, "from") == 0) lua_pushnumber(L, a);
  else if (strcmp(key, "to") == 0) lua_pushnumber(L, b);
  else if (strcmp(key, "events") == 0) lua_pushinteger(L, (lua_Integer)o->nev);
  else if (strcmp(key, "gaps") == 0) lua_pushnumber(L, o->n ? (double)o->ngap / (double)o->n : 0);
  else if (strcmp(key, "left") == 0 || strcmp(key, "right") == 0) {
    if (lua_getiuservalue(L, 1, UV_RAILS) != LUA_TTABLE) return 1;
    lua_getfield(L, -1, key);
  } else if (strcmp(key, "step") == 0) {
    rvl_recording r;
    if (rvl_torecording(L, 1, &r)) lua_pushnumber(L, r.dx);
    else lua_pushnil(L);
  } else lua_pushnil(L);
  return 1;
}

static int p_newindex(lua_State *L) {
  checkprofile(L, 1, "__newindex");
  return luaL_error(L, "profile: a profile is read-only (make another with railvib.profile)");
}

static int p_tostring(lua_State *L) {
  profobj *o = checkprofile(L, 1, "__tostring");
  double a, b;
  const char *gaps = "", *sa, *sb;
  rv_profile_extent(&o->p, &a, &b);
  if (o->ngap > 0) {
    char pct[32];
    snprintf(pct, sizeof pct, "%.3g", 100.0 * (double)o->ngap / (double)o->n);
    gaps = lua_pushfstring(L, ", %d missing (%s %%)", (int)o->ngap, pct);
  }
  sa = rvl_pushnum(L, a);
  sb = rvl_pushnum(L, b);
  lua_pushfstring(L, "profile: %s to %s m, %d samples, %d events%s", sa, sb, (int)o->n,
                  (int)o->nev, gaps);
  return 1;
}

void rvl_setrails(lua_State *L, int p, int left, int right) {
  p = lua_absindex(L, p);
  left = lua_absindex(L, left);
  right = lua_absindex(L, right);
  lua_createtable(L, 0, 2);
  lua_pushvalue(L, left);
  lua_setfield(L, -2, "left");
  lua_pushvalue(L, right);
  lua_setfield(L, -2, "right");
  lua_setiuservalue(L, p, UV_RAILS);
}

typedef struct viewer {
  const profobj *o;
  double from, dx;
  size_t hint;
} viewer;

static void profrow(void *ud, size_t i, double *x, double *z) {
  viewer *w = ud;
  viewpoint(w->o, i, w->from, w->dx, &w->hint, x, z);
}

static void profhead(rvl_csv *c, void *ud) {
  const viewer *w = ud;
  double a, b;
  rv_profile_extent(&w->o->p, &a, &b);
  rvl_csv_meta(c, "profile", "%.15g to %.15g m, %zu samples, %zu events, written every %.15g m",
               a, b, w->o->n, w->o->nev, w->dx);
  rvl_csv_meta(c, "unit x_m, z_m", "m");
}

/* p:csv(path): the view, x_m and z_m */
static int p_csv(lua_State *L) {
  viewer w = {checkprofile(L, 1, "csv"), 0, 0, 0};
  size_t n = view(w.o, &w.from, &w.dx);
  rvl_csv2(L, "p:csv(\"profile.csv\")", "profile (railvib.profile)", profhead, "x_m", "z_m", n,
           profrow, &w);
  return 1;
}

/* p:at(s) -> z at s m; p:at{s...} -> a list */
static int p_at(lua_State *L) {
  profobj *o = checkprofile(L, 1, "at");
  size_t hint = 0;
  if (lua_type(L, 2) == LUA_TTABLE) {
    lua_Unsigned n = lua_rawlen(L, 2);
    lua_createtable(L, (int)(n < 0x7fffffff ? n : 0x7fffffff), 0);
    for (lua_Unsigned i = 1; i <= n; i++) {
      double x;
      if (i % 65536 == 0) rvl_checkinterrupt(L);
      lua_rawgeti(L, 2, (lua_Integer)i);
      x = lua_tonumber(L, -1);
      if (lua_type(L, -1) != LUA_TNUMBER || !isfinite(x))
        return luaL_error(L, "at: [%d]: expected a distance in m, got %s", (int)i,
                          rvl_describe(L, -1));
      lua_pop(L, 1);
      lua_pushnumber(L, rv_profile_z(&o->p, x, &hint));
      lua_rawseti(L, -2, (lua_Integer)i);
    }
    return 1;
  }
  if (lua_type(L, 2) != LUA_TNUMBER || !isfinite(lua_tonumber(L, 2)))
    return luaL_error(L, "at: expected a distance in m (or a list of them), got %s",
                      rvl_describe(L, 2));
  lua_pushnumber(L, rv_profile_z(&o->p, lua_tonumber(L, 2), &hint));
  return 1;
}

/* p:window{from =, to =}: the samples in [from, to] (a recording keeps its
** step, gaps and rails); a profile with events is refused. */
static int p_window(lua_State *L) {
  profobj *o = checkprofile(L, 1, "window"), *w;
  double from, to;
  size_t i0 = 0, i1;
  if (!rvl_checkopts(L, 2, "window", "p:window{from = 1000, to = 2000}",
                     (const char *const[]){"from", "to", NULL}, NULL) || o->nev > 0 || o->n < 2)
    return luaL_error(L, "window: expected a profile of samples (no events) and options "
                      "{from = m, to = m}");
  from = rvl_opt_number(L, 2, "window", "from", o->data[0], "a chainage in m");
  to = rvl_opt_number(L, 2, "window", "to", o->data[o->n - 1], "a chainage in m");
  while (i0 < o->n && o->data[i0] < from) i0++;
  for (i1 = i0; i1 < o->n && o->data[i1] <= to; i1++) {}
  if (i1 < i0 + RV_PROFILE_MINROWS)
    return luaL_error(L, "window: {from = %s, to = %s} holds %d of the samples (%s to %s m); "
                      "expected %d at least", rvl_pushnum(L, from), rvl_pushnum(L, to),
                      (int)(i1 - i0), rvl_pushnum(L, o->data[0]),
                      rvl_pushnum(L, o->data[o->n - 1]), RV_PROFILE_MINROWS);
  w = newprofile(L, "window", i1 - i0, 0);            /* at 3 */
  memcpy(w->data, o->data + i0, (i1 - i0) * sizeof(double));
  memcpy(w->data + w->n, o->data + o->n + i0, (i1 - i0) * sizeof(double));
  w->step = o->step;
  w->cls = o->cls;
  rvl_recording_done(L, -1);
  if (lua_getiuservalue(L, 1, UV_RAILS) == LUA_TTABLE) {   /* at 4 */
    lua_pushcfunction(L, p_window);
    lua_getfield(L, 4, "left");
    lua_pushvalue(L, 2);
    lua_call(L, 2, 1);                                  /* at 5 */
    lua_pushcfunction(L, p_window);
    lua_getfield(L, 4, "right");
    lua_pushvalue(L, 2);
    lua_call(L, 2, 1);                                  /* at 6 */
    rvl_setrails(L, 3, 5, 6);
  }
  lua_settop(L, 3);
  return 1;
}

/* p:_welch(dx, nseg) -> Omega, S (lists, bins 1..nseg/2): the view read
** at spacing dx (straight between its points), Welch in space */
static int p_welch(lua_State *L) {
  profobj *o = checkprofile(L, 1, "psd");
  double dx = luaL_checknumber(L, 2), from, to, *z, *S;
  lua_Integer nseg = luaL_checkinteger(L, 3);
  size_t n, hint = 0, nsegs;
  rv_error e = {RV_OK, ""};
  rv_profile_extent(&o->p, &from, &to);
  if (o->ngap > 0)
    return luaL_error(L, "psd: option 'dx': a recording with gaps is read at its own step "
                      "(leave dx out: its gaps are skipped)");
  if (!(isfinite(dx) && dx > 0) || (to - from) / dx > (double)(RV_SAMPLES_MAX / 2))
    return rvl_errorf(L, "psd: option 'dx': expected a spacing > 0 m giving at most %zu "
                      "samples, got %s", RV_SAMPLES_MAX / 2, rvl_pushnum(L, dx));
  n = (size_t)floor((to - from) / dx) + 1;
  if (nseg < 8 || (size_t)nseg > n)
    return luaL_error(L, "psd: the profile has %d samples at dx = %s m, too few for a "
                      "segment of %d (give a smaller 'segment' or 'dx')", (int)n,
                      rvl_pushnum(L, dx), (int)nseg);
  z = lua_newuserdatauv(L, n * sizeof *z, 0);
  S = lua_newuserdatauv(L, ((size_t)nseg / 2 + 1) * sizeof *S, 0);
  for (size_t i = 0; i < n; i++) z[i] = rv_profile_z(&o->p, from + (double)i * dx, &hint);
  if (rv_signal_welch(z, n, 1 / dx, (size_t)nseg, S, &nsegs, &e) != RV_OK)
    return rvl_coreerror(L, "psd", &e);
  lua_createtable(L, (int)nseg / 2, 0);
  lua_createtable(L, (int)nseg / 2, 0);
  for (lua_Integer k = 1; k <= nseg / 2; k++) {
    lua_pushnumber(L, 2 * 3.14159265358979323846 * (double)k / ((double)nseg * dx));
    lua_rawseti(L, -3, k);
    lua_pushnumber(L, S[k]);
    lua_rawseti(L, -2, k);
  }
  lua_pushinteger(L, (lua_Integer)nsegs);
  return 3;
}

void rvl_profile_register(lua_State *L) {
  static const luaL_Reg meta[] = {{"__len", p_len}, {"__newindex", p_newindex},
                                  {"__tostring", p_tostring}, {"__add", p_add}, {NULL, NULL}};
  static const luaL_Reg methods[] = {{"csv", p_csv}, {"at", p_at}, {"_welch", p_welch},
                                     {"window", p_window},
                                     {NULL, NULL}};
  static const luaL_Reg fns[] = {{"_profile", l_profile}, {"_event", l_event},
                                 {"_realise", l_realise}, {NULL, NULL}};
  luaL_newmetatable(L, RVL_PROFILE);
  luaL_setfuncs(L, meta, 0);
  luaL_newlib(L, methods);
  lua_pushvalue(L, -1);
  lua_setfield(L, -4, "_profile_methods");
  lua_pushcclosure(L, p_index, 1);
  lua_setfield(L, -2, "__index");
  lua_pushliteral(L, RVL_PROFILE);
  lua_setfield(L, -2, "__metatable");
  lua_pop(L, 1);
  luaL_setfuncs(L, fns, 0);
}

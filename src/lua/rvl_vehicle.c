/*
** rvl_vehicle.c -- the vehicle object: parameters by name, validation,
** copies, the parameter table, and the cache of what is built from them.
*/
#include <limits.h>
#include <math.h>
#include <string.h>
#include <lua.h>
#include <lauxlib.h>
#include "rvl_util.h"
#include "rvl_vehicle.h"
#include "rvl_track.h"
#include "rvl_pair.h"
#include "rvl_equip.h"
#include "rvl_fe.h"

#define METHODS "railvib.vehicle_methods"
#define MAXSET 64
#define CACHEBYTES "railvib.cachebytes"   /* the state's count of cached grid bytes */

/* Pairs that set the same stored field (the derived name first): giving
** both at once is ambiguous. */
static const char *const conflicts[][2] = {{"EI", "fc"}, {"zeta_c", "cmc"}};

/* A pair row and one of its bogies' (mb, mb2): the first sets the second. */
static int pairof(const char *a, const char *b) {
  const rv_param_info *ia = rv_param_find(a), *ib = rv_param_find(b);
  size_t n = strlen(a);
  return ia && ib && ia->pair && ib->bogie && strncmp(a, b, n) == 0 && b[n] && !b[n + 1];
}

int rvl_conflict(const char *a, const char *b, const char *out[2]) {
  for (size_t c = 0; c < sizeof conflicts / sizeof conflicts[0]; c++)
    if ((strcmp(a, conflicts[c][0]) == 0 && strcmp(b, conflicts[c][1]) == 0) ||
        (strcmp(a, conflicts[c][1]) == 0 && strcmp(b, conflicts[c][0]) == 0)) {
      out[0] = conflicts[c][0];
      out[1] = conflicts[c][1];
      return 1;
    }
  if (pairof(a, b) || pairof(b, a)) {
    out[0] = pairof(a, b) ? a : b;
    out[1] = pairof(a, b) ? b : a;
    return 1;
  }
  return 0;
}

/* ---- the cache ---- */

/* The bytes of every vehicle's cached grid in this state (C memory the
** collector does not see), kept in a registry userdata. */
static size_t *cachecount(lua_State *L) {
  size_t *c;
  lua_getfield(L, LUA_REGISTRYINDEX, CACHEBYTES);
  c = lua_touserdata(L, -1);
  lua_pop(L, 1);
  return c;
}

size_t rvl_cachebytes(lua_State *L) {
  size_t *c = cachecount(L);
  return c ? *c : 0;
}

/* Record that v's grid now holds bytes. */
static void account(lua_State *L, rvl_vehicle *v, size_t bytes) {
  size_t *c = cachecount(L);
  if (c) *c = *c - v->cachebytes + bytes;
  v->cachebytes = bytes;
}

static void dropgrid(lua_State *L, rvl_vehicle *v) {
  if (v->prep) rv_prep_free(v->prep);
  v->prep = NULL;
  account(L, v, 0);
}

static void invalidate(lua_State *L, rvl_vehicle *v) {
  v->have_model = v->have_modes = 0;
  dropgrid(L, v);
}

void rvl_vehicle_settle(lua_State *L, rvl_vehicle *v) {
  size_t now = rv_prep_bytes(v->prep), grew = now > v->cachebytes ? now - v->cachebytes : 0;
  account(L, v, now);
  if (now > RVL_CACHE_MAX) dropgrid(L, v);
  /* what the collector would have counted had Lua allocated it: a step that
  ** size finishes the cycle, and the dead vehicles' grids go with it */
  if (grew >= 1024) lua_gc(L, LUA_GCSTEP, grew / 1024 > INT_MAX ? INT_MAX : (int)(grew / 1024));
}

const rv_model *rvl_vehicle_model(lua_State *L, rvl_vehicle *v, const char *fn) {
  if (!v->have_model) {
    rv_error e = {RV_OK, ""};
    if (rv_model_build(&v->m, &v->p, &e) != RV_OK) rvl_coreerror(L, fn, &e);
    v->have_model = 1;
  }
  return &v->m;
}

rv_prep *rvl_vehicle_prep(lua_State *L, rvl_vehicle *v, double fmin,
                          double fmax, const char *fn) {
  const rv_model *m = rvl_vehicle_model(L, v, fn);
  if (v->prep && v->pfmin == fmin && v->pfmax == fmax) return v->prep;
  dropgrid(L, v);
  {
    rv_error e = {RV_OK, ""};
    /* on failure rv_prep_new leaves v->prep NULL */
    if (rv_prep_new(&v->prep, m, fmin, fmax, 0, &e) != RV_OK) rvl_coreerror(L, fn, &e);
    v->pfmin = fmin;
    v->pfmax = fmax;
  }
  return v->prep;
}

const rv_modes *rvl_vehicle_modes(lua_State *L, rvl_vehicle *v, const char *fn) {
  const rv_model *m = rvl_vehicle_model(L, v, fn);
  if (!v->have_modes) {
    rv_error e = {RV_OK, ""};
    if (rv_modes_compute(m, &v->modes, &e) != RV_OK) rvl_coreerror(L, fn, &e);
    v->have_modes = 1;
  }
  return &v->modes;
}

/* ---- checking and applying settings ---- */

rvl_vehicle *rvl_checkvehicle(lua_State *L, int idx, const char *fn) {
  rvl_vehicle *v = luaL_testudata(L, idx, RVL_VEHICLE);
  if (v == NULL) {
    /* show the call as it is written: params and modes take no table */
    int noargs = strcmp(fn, "params") == 0 || strcmp(fn, "modes") == 0;
    const char *got = rvl_describe(L, idx);
    luaL_error(L, "%s: expected a vehicle as self (call it as v:%s%s, with a colon), got %s",
               fn, fn, noargs ? "()" : "{...}", got);
  }
  /* a computation that calls a track function holds this vehicle's model
  ** and grid: the function may not change or rebuild them under it */
  if (rvl_track_busy)
    luaL_error(L, "%s: a track function cannot use a vehicle while railvib evaluates it "
               "(compute the spectrum from Omega alone)", fn);
  return v;
}

void rvl_pushparam(lua_State *L, const rv_param_info *info, double x) {
  if (info->whole) lua_pushinteger(L, (lua_Integer)x);     /* a count: 2, not 2.0 */
  else lua_pushnumber(L, x);
}

rvl_vehicle *rvl_pushvehicle(lua_State *L, const rv_params *p) {
  rvl_vehicle *v = lua_newuserdatauv(L, sizeof *v, 0);
  memset(v, 0, sizeof *v);
  v->p = *p;
  luaL_setmetatable(L, RVL_VEHICLE);
  return v;
}

/* The names a vehicle answers to, NULL-terminated: the parameters (all, or
** the settable ones only; bogies: the one-bogie names too) and case.
** Returns how many. */
static size_t vehiclenames(const char **out, int settable_only, int bogies) {
  size_t n, k = 0;
  const rv_param_info *t = bogies ? rv_param_table_all(&n) : rv_param_table(&n);
  for (size_t i = 0; i < n && k < MAXSET; i++)
    if (!settable_only || t[i].kind != RV_PK_DERIVED) out[k++] = t[i].name;
  out[k++] = "equipment";
  out[k++] = "carbody";
  out[k++] = "case";
  out[k] = NULL;
  return k;
}

void rvl_checksettable(lua_State *L, const char *fn, const char *name) {
  const rv_param_info *info = rv_param_find(name);
  const char *all[MAXSET + 4], *settable[MAXSET + 4];
  size_t nall;
  if (info && info->kind != RV_PK_DERIVED) return;
  vehiclenames(settable, 1, 0);
  nall = vehiclenames(all, 0, 0);
  rvl_pushjoined(L, "settable: ", settable, (size_t)-1, " ", "");
  if (info)
    luaL_error(L, "%s: parameter '%s' (%s) is derived and read-only; %s", fn, name,
               info->meaning, lua_tostring(L, -1));
  rvl_badname(L, fn, "unknown parameter", name, all, nall);
}

static int names_self(const char *msg, const char *name) {
  char head[64];
  snprintf(head, sizeof head, "parameter '%s'", name);
  return strncmp(msg, head, strlen(head)) == 0;
}

rv_status rvl_params_apply(rv_params *p, size_t n, const char *const *names,
                           const double *vals, rv_error *e) {
  rv_params q = *p;
  int done[MAXSET] = {0};
  size_t left = 0;
  rv_status st;
  if (n > MAXSET) return rv_seterr(e, RV_EINVAL, "too many settings (%zu)", n);
  for (size_t i = 0; i < n; i++)
    for (size_t j = i + 1; j < n; j++) {
      const char *c[2];
      if (rvl_conflict(names[i], names[j], c))
        return rv_seterr(e, RV_EINVAL, "give '%s' or '%s', not both (%s sets %s)", c[0], c[1],
                         c[0], c[1]);
    }
  /* Stored ones: each step must leave a valid set, so repeat until no
  ** setting goes in (lc = 10 needs ac = 4 first, not after). */
  for (size_t i = 0; i < n; i++) {
    const rv_param_info *info = rv_param_find(names[i]);
    if (info == NULL) return rv_param_set(&q, names[i], vals[i], e);
    if (info->kind == RV_PK_STORED) left++;
    else done[i] = 2;                       /* after the stored ones */
  }
  while (left > 0) {
    size_t before = left;
    for (size_t i = 0; i < n; i++)
      if (!done[i] && rv_param_set(&q, names[i], vals[i], NULL) == RV_OK) {
        done[i] = 1;
        left--;
      }
    if (left == before) {
      /* report a value wrong in itself before a combination that is */
      size_t first = n, own = n;
      rv_error tmp;
      for (size_t i = 0; i < n; i++) {
        if (done[i]) continue;
        if (first == n) first = i;
        rv_param_set(&q, names[i], vals[i], &tmp);
        if (own == n && names_self(tmp.msg, names[i])) own = i;
      }
      return rv_param_set(&q, names[own < n ? own : first],
                          vals[own < n ? own : first], e);
    }
  }
  /* EI and zeta_c, in table order (EI changes fc, on which zeta_c's cmc depends) */
  {
    size_t nt;
    const rv_param_info *t = rv_param_table(&nt);
    for (size_t k = 0; k < nt; k++) {
      if (t[k].kind != RV_PK_SETTABLE) continue;
      for (size_t i = 0; i < n; i++)
        if (done[i] == 2 && strcmp(names[i], t[k].name) == 0)
          if ((st = rv_param_set(&q, names[i], vals[i], e)) != RV_OK) return st;
    }
  }
  *p = q;
  return RV_OK;
}

static void numerror(lua_State *L, const char *fn, const char *name, int vidx) {
  const rv_param_info *info = rv_param_find(name);
  const char *got = rvl_describe(L, vidx);
  luaL_error(L, "%s: parameter '%s': expected a finite number %s (%s)%s, got %s", fn,
             name, info->range, info->unit, info->pair ? " or a pair {front, rear}" : "", got);
}

void rvl_casenames(const char **out) {
  for (int i = 0; i < RV_NCASES; i++) out[i] = rv_case_name((rv_case)i);
  out[RV_NCASES] = NULL;
}

static void casename(lua_State *L, const char *fn, int vidx, rv_case *c) {
  rv_error e;
  if (lua_type(L, vidx) != LUA_TSTRING ||
      rv_case_parse(lua_tostring(L, vidx), c, &e) != RV_OK) {
    const char *cases[RV_NCASES + 1], *got = rvl_describe(L, vidx);
    rvl_casenames(cases);
    luaL_error(L, "%s: parameter 'case': expected %s, got %s", fn,
               rvl_pushquoted(L, cases, " or "), got);
  }
}

/* Apply the settings of the table at idx to *p (all or nothing). */
static void fromtable(lua_State *L, int idx, rv_params *p, const char *fn) {
  const char *names[MAXSET];
  double vals[MAXSET];
  size_t n = 0;
  rv_params q = *p;
  rv_case c = p->rodcase;
  rv_error e;
  int carbody = 0;
  idx = lua_absindex(L, idx);
  lua_pushnil(L);
  while (lua_next(L, idx) != 0) {
    const char *name;
    if (lua_type(L, -2) != LUA_TSTRING) {
      const char *got = rvl_describe(L, -2);
      luaL_error(L, "%s: parameters are named, e.g. %s{ktr = 15e6}, got the key %s", fn,
                 fn, got);
    }
    name = lua_tostring(L, -2);
    if (strcmp(name, "case") == 0) {
      casename(L, fn, -1, &c);
    } else if (strcmp(name, "carbody") == 0) {
      carbody = 1;                          /* read once lc is the set's, below */
    } else if (strcmp(name, "equipment") == 0) {
      if (n + 4 * RV_NEQ_MAX > MAXSET) luaL_error(L, "%s: too many parameters", fn);
      n += rvl_equip_check(L, fn, -1, p->lc, names + n, vals + n);
    } else {
      rvl_checksettable(L, fn, name);
      if (n + 2 > MAXSET) luaL_error(L, "%s: too many parameters", fn);
      if (rvl_pair_check(L, fn, name, -1, names + n, vals + n)) n += 2;
      else {
        if (lua_type(L, -1) != LUA_TNUMBER || !isfinite(lua_tonumber(L, -1)))
          numerror(L, fn, name, -1);
        names[n] = name;            /* the key stays in the table meanwhile */
        vals[n++] = lua_tonumber(L, -1);
      }
    }
    lua_pop(L, 1);
  }
  if (carbody) q.fe.n = 0;   /* the new modes replace the old: lc is checked against them */
  if (rvl_params_apply(&q, n, names, vals, &e) != RV_OK) rvl_coreerror(L, fn, &e);
  if (carbody) {                            /* a file's checked against lc at once */
    lua_getfield(L, idx, "carbody");
    rvl_fe_read(L, fn, -1, q.lc, &q.fe);
    lua_pop(L, 1);
  }
  if (rv_params_check(&q, &e) != RV_OK) rvl_coreerror(L, fn, &e);
  q.rodcase = c;
  *p = q;
}

/* ---- the object ---- */

int rvl_vehicle_new(lua_State *L) {
  rv_params p;
  rv_params_default(&p);
  if (!lua_isnoneornil(L, 1)) {
    if (!lua_istable(L, 1)) {
      const char *got = rvl_describe(L, 1);
      return luaL_error(L, "vehicle: expected a table of parameters, e.g. vehicle{ktr = 15e6}, got %s",
                        got);
    }
    fromtable(L, 1, &p, "vehicle");
  }
  rvl_pushvehicle(L, &p);
  return 1;
}

static int v_copy(lua_State *L) {
  rvl_vehicle *v = rvl_checkvehicle(L, 1, "copy");
  rv_params p = v->p;
  if (!lua_isnoneornil(L, 2)) {
    if (!lua_istable(L, 2)) {
      const char *got = rvl_describe(L, 2);
      return luaL_error(L, "copy: expected a table of changes, e.g. v:copy{ctr = 0}, got %s", got);
    }
    fromtable(L, 2, &p, "copy");
  }
  rvl_pushvehicle(L, &p);
  return 1;
}

static int v_set(lua_State *L) {
  rvl_vehicle *v = rvl_checkvehicle(L, 1, "set");
  rv_params p = v->p;
  if (!lua_istable(L, 2)) {
    const char *got = rvl_describe(L, 2);
    return luaL_error(L, "set: expected a table of changes, e.g. v:set{ktr = 20e6, ctr = 0}, got %s",
                      got);
  }
  fromtable(L, 2, &p, "set");
  v->p = p;
  invalidate(L, v);
  lua_settop(L, 1);
  return 1;
}

static int v_get(lua_State *L, rvl_vehicle *v, const char *key) {
  double x;
  rv_error e = {RV_OK, ""};
  if (strcmp(key, "case") == 0) {
    lua_pushstring(L, rv_case_name(v->p.rodcase));
    return 1;
  }
  if (strcmp(key, "equipment") == 0) {
    rvl_equip_push(L, &v->p);
    return 1;
  }
  if (strcmp(key, "carbody") == 0) {
    rvl_fe_push(L, &v->p);
    return 1;
  }
  if (rv_param_find(key) == NULL) return 0;
  if (rvl_pair_push(L, &v->p, key)) return 1;
  if (rv_param_get(&v->p, key, &x, &e) != RV_OK) rvl_coreerror(L, "vehicle", &e);
  rvl_pushparam(L, rv_param_find(key), x);
  return 1;
}

static int v_index(lua_State *L) {
  rvl_vehicle *v = rvl_checkself(L, 1, RVL_VEHICLE, "__index", "a vehicle");
  const char *key;
  if (lua_type(L, 2) != LUA_TSTRING) {
    const char *got = rvl_describe(L, 2);
    return luaL_error(L, "vehicle: fields are named by strings (v.ktr, v:rms{...}), got %s", got);
  }
  key = lua_tostring(L, 2);
  lua_pushvalue(L, 2);
  if (lua_rawget(L, lua_upvalueindex(1)) != LUA_TNIL) return 1;
  lua_pop(L, 1);
  if (v_get(L, v, key)) return 1;
  {
    const char *all[MAXSET + 4];
    size_t nall = vehiclenames(all, 0, 0);
    rvl_pushjoined(L, "parameters: ", all, nall, " ", " (help \"vehicle\" lists the methods)");
    return rvl_badname(L, "vehicle", "no parameter or method", key, all, nall);
  }
}

static int v_newindex(lua_State *L) {
  rvl_vehicle *v = rvl_checkself(L, 1, RVL_VEHICLE, "__newindex", "a vehicle");
  if (rvl_track_busy) rvl_checkvehicle(L, 1, "__newindex");   /* refuses, as above */
  const char *key;
  rv_error e = {RV_OK, ""};
  if (lua_type(L, 2) != LUA_TSTRING) {
    const char *got = rvl_describe(L, 2);
    return luaL_error(L, "vehicle: parameters are named by strings (v.ktr = 20e6), got %s", got);
  }
  key = lua_tostring(L, 2);
  if (strcmp(key, "case") == 0) {
    rv_case c;
    casename(L, "vehicle", 3, &c);
    if (c != v->p.rodcase) {
      v->p.rodcase = c;
      invalidate(L, v);
    }
    return 0;
  }
  if (strcmp(key, "carbody") == 0) {
    rv_params q = v->p;
    rvl_fe_read(L, "vehicle", 3, q.lc, &q.fe);
    if (rv_params_check(&q, &e) != RV_OK) return rvl_coreerror(L, "vehicle", &e);
    v->p = q;
    invalidate(L, v);
    return 0;
  }
  if (strcmp(key, "equipment") != 0) rvl_checksettable(L, "vehicle", key);
  {
    const char *names[4 * RV_NEQ_MAX];
    double vals[4 * RV_NEQ_MAX];
    size_t n = strcmp(key, "equipment") == 0
      ? rvl_equip_check(L, "vehicle", 3, v->p.lc, names, vals)
      : (size_t)rvl_pair_check(L, "vehicle", key, 3, names, vals);
    if (n > 0) {
      rv_params q = v->p;
      if (rvl_params_apply(&q, n, names, vals, &e) != RV_OK) return rvl_coreerror(L, "vehicle", &e);
      v->p = q;
      invalidate(L, v);
      return 0;
    }
  }
  if (lua_type(L, 3) != LUA_TNUMBER || !isfinite(lua_tonumber(L, 3)))
    numerror(L, "vehicle", key, 3);
  if (rv_param_set(&v->p, key, lua_tonumber(L, 3), &e) != RV_OK) {
    if (e.code == RV_EINVAL && !names_self(e.msg, key)) {
      char num[40];
      rvl_fmtnum(num, sizeof num, lua_tonumber(L, 3));
      /* a stored parameter bounded by another (lc by ac) fits once both
      ** change; a derived one (EI, zeta_c) only sets its stored one (fc,
      ** cmc), and the value it would give is what is wrong */
      if (rv_param_find(key)->kind != RV_PK_STORED)
        return luaL_error(L, "vehicle: %s = %s would make %s", key, num, e.msg);
      return luaL_error(L, "vehicle: %s = %s would make %s (change them together: v:set{%s = %s, ...})",
                        key, num, e.msg, key, num);
    }
    return rvl_coreerror(L, "vehicle", &e);
  }
  invalidate(L, v);
  return 0;
}

static int v_gc(lua_State *L) {
  rvl_vehicle *v = rvl_checkself(L, 1, RVL_VEHICLE, "__gc", "a vehicle");
  invalidate(L, v);
  return 0;
}

/* Names for the REPL's completion: after ':' the methods; after '.' the
** parameters and case too. */
static int v_complete(lua_State *L) {
  size_t n;
  const rv_param_info *t = rv_param_table(&n);
  lua_Integer k = 0;
  int methods_only = lua_type(L, 2) == LUA_TSTRING && strcmp(lua_tostring(L, 2), ":") == 0;
  rvl_checkself(L, 1, RVL_VEHICLE, "__complete", "a vehicle");
  lua_newtable(L);
  lua_getfield(L, LUA_REGISTRYINDEX, METHODS);
  lua_pushnil(L);
  while (lua_next(L, -2) != 0) {
    lua_pop(L, 1);
    if (lua_type(L, -1) == LUA_TSTRING) {
      lua_pushvalue(L, -1);
      lua_rawseti(L, -4, ++k);
    }
  }
  lua_pop(L, 1);
  if (methods_only) return 1;
  t = rv_param_table_all(&n);         /* the one-bogie names too: mb1, mb2 */
  for (size_t i = 0; i < n; i++) {
    lua_pushstring(L, t[i].name);
    lua_rawseti(L, -2, ++k);
  }
  lua_pushliteral(L, "case");
  lua_rawseti(L, -2, ++k);
  lua_pushliteral(L, "equipment");
  lua_rawseti(L, -2, ++k);
  lua_pushliteral(L, "carbody");
  lua_rawseti(L, -2, ++k);
  return 1;
}

void rvl_vehicle_addmethods(lua_State *L, const luaL_Reg *l) {
  lua_getfield(L, LUA_REGISTRYINDEX, METHODS);
  luaL_setfuncs(L, l, 0);
  lua_pop(L, 1);
}

void rvl_vehicle_register(lua_State *L) {
  size_t *count = lua_newuserdatauv(L, sizeof *count, 0);
  static const luaL_Reg methods[] = {
    {"copy", v_copy}, {"set", v_set}, {NULL, NULL}
  };
  static const luaL_Reg meta[] = {
    {"__newindex", v_newindex}, {"__gc", v_gc},
    {"__complete", v_complete}, {NULL, NULL}
  };
  const char *names[MAXSET + 4], *cases[RV_NCASES + 1];
  *count = 0;
  lua_setfield(L, LUA_REGISTRYINDEX, CACHEBYTES);
  /* what vehicle{}, copy{} and set{} take, for completion: the one-bogie
  ** names (mb1, mb2) are taken too, but completing vehicle{mb should
  ** stop at the name that means both */
  vehiclenames(names, 1, 0);
  rvl_publish(L, -1, "options", "vehicle", names);
  rvl_publish(L, -1, "options", "copy", names);
  rvl_publish(L, -1, "options", "set", names);
  rvl_casenames(cases);
  rvl_publish(L, -1, "enums", "case", cases);
  lua_newtable(L);
  lua_pushvalue(L, -1);
  lua_setfield(L, LUA_REGISTRYINDEX, METHODS);
  luaL_setfuncs(L, methods, 0);
  luaL_newmetatable(L, RVL_VEHICLE);
  luaL_setfuncs(L, meta, 0);
  lua_pushvalue(L, -2);
  lua_pushcclosure(L, v_index, 1);
  lua_setfield(L, -2, "__index");
  lua_pushliteral(L, RVL_VEHICLE);
  lua_setfield(L, -2, "__metatable");
  lua_pop(L, 1);                      /* leaves the method table */
}

/*
** rvl_fe.c -- the finite-element carbody's modes: read, pushed, printed,
** compared.
*/
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include "rvl_fe.h"
#include "rvl_fefile.h"
#include "rvl_util.h"

static int ferr(lua_State *L, const char *fn, int k, const char *field, const char *expect,
                int vidx) {
  const char *got = rvl_describe(L, vidx);
  return luaL_error(L, "%s: carbody.modes[%d].%s: expected %s, got %s", fn, k, field, expect, got);
}

static double num(lua_State *L, const char *fn, int idx, int k, const char *field,
                  const char *expect) {
  double v;
  lua_getfield(L, idx, field);
  if (lua_type(L, -1) != LUA_TNUMBER || !isfinite(lua_tonumber(L, -1)))
    ferr(L, fn, k, field, expect, -1);
  v = lua_tonumber(L, -1);
  lua_pop(L, 1);
  return v;
}

/* The table at idx has no key but the names in keys (NULL-terminated) or,
** keys NULL, but 1 ... n: else raise "fn: carbody<where>: ..." (a typo
** such as Zeta is an error, not a default). */
static void onlykeys(lua_State *L, const char *fn, int idx, const char *where,
                     const char *const *keys, size_t n) {
  idx = lua_absindex(L, idx);
  lua_pushnil(L);
  while (lua_next(L, idx)) {
    int known = 0;
    lua_pop(L, 1);
    if (keys == NULL)
      known = lua_isinteger(L, -1) && lua_tointeger(L, -1) >= 1 &&
              (size_t)lua_tointeger(L, -1) <= n;
    else if (lua_type(L, -1) == LUA_TSTRING)
      for (const char *const *k = keys; *k && !known; k++) known = strcmp(lua_tostring(L, -1), *k) == 0;
    if (!known) {
      const char *got = rvl_describe(L, -1);
      if (keys == NULL)
        luaL_error(L, "%s: carbody%s: expected a list (keys 1 to %d), got the key %s", fn, where,
                   (int)n, got);
      rvl_pushjoined(L, "", keys, (size_t)-1, ", ", "");
      luaL_error(L, "%s: carbody%s: unknown field %s; allowed: %s", fn, where, got,
                 lua_tostring(L, -1));
    }
  }
}

/* shape = {x = {...}, X = {...}} of mode k at idx into md. */
static void samples(lua_State *L, const char *fn, int idx, int k, rv_femode *md) {
  char exp[80];
  size_t n[2];
  const char *const key[3] = {"x", "X", NULL};
  char where[48];
  snprintf(exp, sizeof exp, "lists x and X of 4 to %d finite numbers each, as long", RV_FE_MAXS);
  if (lua_getfield(L, idx, "shape") != LUA_TTABLE) ferr(L, fn, k, "shape", exp, -1);
  snprintf(where, sizeof where, ".modes[%d].shape", k);
  onlykeys(L, fn, -1, where, key, 0);
  for (int c = 0; c < 2; c++) {
    if (lua_getfield(L, -1, key[c]) != LUA_TTABLE) ferr(L, fn, k, "shape", exp, -2);
    n[c] = lua_rawlen(L, -1);
    if (n[c] < 4 || n[c] > RV_FE_MAXS || (c == 1 && n[1] != n[0])) ferr(L, fn, k, "shape", exp, -2);
    snprintf(where, sizeof where, ".modes[%d].shape.%s", k, key[c]);
    onlykeys(L, fn, -1, where, NULL, n[c]);
    for (size_t i = 1; i <= n[c]; i++) {
      lua_rawgeti(L, -1, (lua_Integer)i);
      if (lua_type(L, -1) != LUA_TNUMBER || !isfinite(lua_tonumber(L, -1))) {
        char f[40];
        snprintf(f, sizeof f, "shape.%s[%d]", key[c], (int)i);
        ferr(L, fn, k, f, "a finite number", -1);
      }
      (c == 0 ? md->x : md->X)[i - 1] = lua_tonumber(L, -1);
      lua_pop(L, 1);
    }
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  md->ns = (int)n[0];
}

void rvl_fe_read(lua_State *L, const char *fn, int idx, double lc, rv_fe *fe) {
  static const char *const top[] = {"modes", NULL}, *const mode[] = {"f", "zeta", "mass", "shape", NULL};
  size_t n;
  idx = lua_absindex(L, idx);
  memset(fe, 0, sizeof *fe);
  if (lua_type(L, idx) == LUA_TSTRING) {
    rvl_fefile_read(L, fn, idx, lc, fe);
    return;
  }
  if (!lua_istable(L, idx) || (lua_getfield(L, idx, "modes") != LUA_TTABLE &&
                               !lua_isnil(L, -1))) {
    const char *got = rvl_describe(L, idx);
    luaL_error(L, "%s: parameter 'carbody': expected {modes = {{f =, zeta =, mass =, shape = "
               "{x = {...}, X = {...}}}, ...}} (or {} for the beam's), or a carbody file's "
               "name (help \"carbody\"), got %s", fn, got);
  }
  onlykeys(L, fn, idx, "", top, 0);
  if (lua_isnil(L, -1)) { lua_pop(L, 1); return; }      /* {}: the beam */
  n = lua_rawlen(L, -1);
  if (n < 1 || n > RV_NBEND_MAX)
    luaL_error(L, "%s: carbody.modes: expected 1 to %d modes, got %d", fn, RV_NBEND_MAX, (int)n);
  onlykeys(L, fn, -1, ".modes", NULL, n);
  for (size_t k = 1; k <= n; k++) {
    rv_femode *md = &fe->mode[k - 1];
    char where[32];
    if (lua_rawgeti(L, -1, (lua_Integer)k) != LUA_TTABLE)
      ferr(L, fn, (int)k, "", "a mode {f =, zeta =, mass =, shape =}", -1);
    snprintf(where, sizeof where, ".modes[%d]", (int)k);
    onlykeys(L, fn, -1, where, mode, 0);
    md->f = num(L, fn, lua_gettop(L), (int)k, "f", "a frequency in Hz");
    md->zeta = num(L, fn, lua_gettop(L), (int)k, "zeta", "a damping ratio");
    md->mass = num(L, fn, lua_gettop(L), (int)k, "mass", "a modal mass in kg");
    samples(L, fn, lua_gettop(L), (int)k, md);
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  fe->n = (int)n;
}

static void pushlist(lua_State *L, const double *v, int n) {
  lua_createtable(L, n, 0);
  for (int i = 0; i < n; i++) {
    lua_pushnumber(L, v[i]);
    lua_rawseti(L, -2, i + 1);
  }
}

void rvl_fe_push(lua_State *L, const rv_params *p) {
  if (p->fe.n == 0) { lua_pushnil(L); return; }
  lua_createtable(L, 0, 1);
  lua_createtable(L, p->fe.n, 0);
  for (int k = 0; k < p->fe.n; k++) {
    const rv_femode *md = &p->fe.mode[k];
    lua_createtable(L, 0, 4);
    lua_pushnumber(L, md->f); lua_setfield(L, -2, "f");
    lua_pushnumber(L, md->zeta); lua_setfield(L, -2, "zeta");
    lua_pushnumber(L, md->mass); lua_setfield(L, -2, "mass");
    lua_createtable(L, 0, 2);
    pushlist(L, md->x, md->ns); lua_setfield(L, -2, "x");
    pushlist(L, md->X, md->ns); lua_setfield(L, -2, "X");
    lua_setfield(L, -2, "shape");
    lua_rawseti(L, -2, k + 1);
  }
  lua_setfield(L, -2, "modes");
}

static void addnum(lua_State *L, luaL_Buffer *b, const char *before, double v) {
  char num[40];
  rvl_fmtexact(num, sizeof num, v);
  lua_pushfstring(L, "%s%s", before, num);
  luaL_addvalue(b);
}

void rvl_fe_addtext(lua_State *L, luaL_Buffer *b, const rv_params *p) {
  if (p->fe.n == 0) return;
  luaL_addstring(b, ", carbody = {modes = {");
  for (int k = 0; k < p->fe.n; k++) {
    const rv_femode *md = &p->fe.mode[k];
    addnum(L, b, k ? ", {f = " : "{f = ", md->f);
    addnum(L, b, ", zeta = ", md->zeta);
    addnum(L, b, ", mass = ", md->mass);
    for (int c = 0; c < 2; c++) {
      luaL_addstring(b, c == 0 ? ", shape = {x = {" : "}, X = {");
      for (int i = 0; i < md->ns; i++) addnum(L, b, i ? ", " : "", (c == 0 ? md->x : md->X)[i]);
    }
    luaL_addstring(b, "}}}");
  }
  luaL_addstring(b, "}}");
}

int rvl_fe_same(const rv_fe *a, const rv_fe *b) {
  if (a->n != b->n) return 0;
  for (int k = 0; k < a->n; k++) {
    const rv_femode *x = &a->mode[k], *y = &b->mode[k];
    if (x->f != y->f || x->zeta != y->zeta || x->mass != y->mass || x->ns != y->ns) return 0;
    for (int i = 0; i < x->ns; i++)
      if (x->x[i] != y->x[i] || x->X[i] != y->X[i]) return 0;
  }
  return 1;
}

/*
** rvl_util.c -- helpers shared by the binding's modules.
*/
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <ctype.h>
#include <locale.h>
#include <lua.h>
#include <lauxlib.h>
#include "rvl.h"
#include "rvl_util.h"

#define PREPBOX "railvib.prepbox"
#define TYPES   "railvib.types"

void rvl_fmtnum(char *buf, size_t size, double v) {
  if (isnan(v)) snprintf(buf, size, "nan");
  else if (isinf(v)) snprintf(buf, size, v > 0 ? "inf" : "-inf");
  else snprintf(buf, size, "%.14g", v);
}

void rvl_fmtexact(char *buf, size_t size, double v) {
  char *point;
  if (!isfinite(v)) { rvl_fmtnum(buf, size, v); return; }
  if (v == 0 && signbit(v)) { snprintf(buf, size, "-0.0"); return; }   /* Lua reads -0 as 0 */
  if (v == floor(v) && fabs(v) < 1e15) { snprintf(buf, size, "%.0f", v); return; }
  for (int prec = 6; prec <= 17; prec++) {
    snprintf(buf, size, "%.*g", prec, v);
    if (strtod(buf, NULL) == v) break;       /* both in the locale's decimal point */
  }
  /* Lua text and CSVs take a '.', whatever the numeric locale (os.setlocale) */
  point = strchr(buf, localeconv()->decimal_point[0]);
  if (point) *point = '.';
}

const char *rvl_pushnum(lua_State *L, double v) {
  char num[64];
  if (v == floor(v) && fabs(v) < 1e15) snprintf(num, sizeof num, "%.0f", v);
  else rvl_fmtnum(num, sizeof num, v);
  return lua_pushstring(L, num);
}

const char *rvl_pushlimit(lua_State *L, double v) {
  char num[64], out[64], *e;
  size_t k;
  snprintf(num, sizeof num, "%g", v);
  if ((e = strchr(num, 'e')) == NULL) return lua_pushstring(L, num);
  k = (size_t)(e - num) + 1;
  memcpy(out, num, k);
  e++;
  if (*e == '+') e++;
  else if (*e == '-') out[k++] = *e++;
  while (*e == '0' && e[1] != '\0') e++;
  snprintf(out + k, sizeof out - k, "%s", e);
  return lua_pushstring(L, out);
}

const char *rvl_pushprintable(lua_State *L, const char *s, size_t len, size_t max) {
  luaL_Buffer b;
  size_t i;
  luaL_buffinit(L, &b);
  for (i = 0; i < len && i < max; i++)
    luaL_addchar(&b, isprint((unsigned char)s[i]) ? s[i] : '?');
  if (i < len) luaL_addstring(&b, "...");
  luaL_pushresult(&b);
  return lua_tostring(L, -1);
}

const char *rvl_describe(lua_State *L, int idx) {
  char num[64];
  idx = lua_absindex(L, idx);
  switch (lua_type(L, idx)) {
    case LUA_TNONE: return lua_pushliteral(L, "nothing");
    case LUA_TNIL: return lua_pushliteral(L, "nil");
    case LUA_TBOOLEAN:
      return lua_pushstring(L, lua_toboolean(L, idx) ? "true" : "false");
    case LUA_TNUMBER:
      if (lua_isinteger(L, idx))
        return lua_pushfstring(L, "%I", (LUAI_UACINT)lua_tointeger(L, idx));
      rvl_fmtnum(num, sizeof num, lua_tonumber(L, idx));
      return lua_pushstring(L, num);
    case LUA_TSTRING: {
      size_t len;
      const char *s = lua_tolstring(L, idx, &len);
      rvl_pushprintable(L, s, len, 40);
      lua_pushfstring(L, "\"%s\"", lua_tostring(L, -1));
      lua_remove(L, -2);
      return lua_tostring(L, -1);
    }
    default: {
      const char *tn = luaL_typename(L, idx);
      if (luaL_getmetafield(L, idx, "__name") == LUA_TSTRING) {
        const char *name = lua_pushfstring(L, "a %s", lua_tostring(L, -1));
        lua_remove(L, -2);
        return name;
      }
      return lua_pushfstring(L, "a %s", tn);
    }
  }
}

static int samechar(char x, char y) {
  return tolower((unsigned char)x) == tolower((unsigned char)y);
}

/* Edit distance ignoring case, a swap of two neighbours counting as one
** edit ("nvm" is one from "nmv"), bounded (names are short). */
static size_t distance(const char *a, const char *b) {
  size_t la = strlen(a), lb = strlen(b), pp[33], prev[33], cur[33];
  if (la > 32 || lb > 32) return 99;
  for (size_t j = 0; j <= lb; j++) prev[j] = j;
  for (size_t i = 1; i <= la; i++) {
    cur[0] = i;
    for (size_t j = 1; j <= lb; j++) {
      size_t sub = prev[j - 1] + !samechar(a[i - 1], b[j - 1]);
      size_t del = prev[j] + 1, ins = cur[j - 1] + 1;
      cur[j] = sub < del ? (sub < ins ? sub : ins) : (del < ins ? del : ins);
      if (i > 1 && j > 1 && samechar(a[i - 1], b[j - 2]) && samechar(a[i - 2], b[j - 1]) &&
          pp[j - 2] + 1 < cur[j])
        cur[j] = pp[j - 2] + 1;
    }
    memcpy(pp, prev, (lb + 1) * sizeof prev[0]);
    memcpy(prev, cur, (lb + 1) * sizeof prev[0]);
  }
  return prev[lb];
}

const char *rvl_nearmiss(const char *name, const char *const *cands, size_t n) {
  const char *best = NULL;
  size_t bestd = 99, len = strlen(name);
  size_t limit = len <= 3 ? 1 : 2;
  for (size_t i = 0; i < n; i++) {
    size_t d = distance(name, cands[i]);
    if (d < bestd) { bestd = d; best = cands[i]; }
  }
  return bestd <= limit ? best : NULL;
}

const char *rvl_pushjoined(lua_State *L, const char *head, const char *const *names,
                           size_t n, const char *sep, const char *tail) {
  luaL_Buffer b;
  luaL_buffinit(L, &b);
  luaL_addstring(&b, head);
  for (size_t i = 0; i < n && names[i]; i++) {
    if (i) luaL_addstring(&b, sep);
    luaL_addstring(&b, names[i]);
  }
  luaL_addstring(&b, tail);
  luaL_pushresult(&b);
  return lua_tostring(L, -1);
}

const char *rvl_pushquoted(lua_State *L, const char *const *names, const char *last) {
  luaL_Buffer b;
  size_t n = 0;
  while (names[n]) n++;
  luaL_buffinit(L, &b);
  for (size_t i = 0; i < n; i++) {
    if (i) luaL_addstring(&b, i == n - 1 ? last : ", ");
    luaL_addchar(&b, '"');
    luaL_addstring(&b, names[i]);
    luaL_addchar(&b, '"');
  }
  luaL_pushresult(&b);
  return lua_tostring(L, -1);
}

void rvl_publish(lua_State *L, int mod, const char *group, const char *key,
                 const char *const *names) {
  mod = lua_absindex(L, mod);
  if (lua_getfield(L, mod, group) != LUA_TTABLE) {
    lua_pop(L, 1);
    lua_newtable(L);
    lua_pushvalue(L, -1);
    lua_setfield(L, mod, group);
  }
  lua_newtable(L);
  for (int i = 0; names[i]; i++) {
    lua_pushstring(L, names[i]);
    lua_rawseti(L, -2, i + 1);
  }
  lua_setfield(L, -2, key);
  lua_pop(L, 1);
}

int rvl_badname(lua_State *L, const char *fn, const char *what, const char *name,
                const char *const *cands, size_t n) {
  const char *near = rvl_nearmiss(name, cands, n);
  const char *listing = lua_tostring(L, -1);
  if (near) return luaL_error(L, "%s: %s '%s' (did you mean '%s'?); %s", fn, what, name, near,
                              listing);
  return luaL_error(L, "%s: %s '%s'; %s", fn, what, name, listing);
}

int rvl_checkopts(lua_State *L, int idx, const char *fn, const char *example,
                  const char *const *allowed, int (*extra)(const char *)) {
  idx = lua_absindex(L, idx);
  if (lua_isnoneornil(L, idx)) return 0;
  if (!lua_istable(L, idx)) {
    rvl_describe(L, idx);
    return luaL_error(L, "%s: expected a table of options, e.g. %s, got %s", fn,
                      example, lua_tostring(L, -1));
  }
  lua_pushnil(L);
  while (lua_next(L, idx) != 0) {
    const char *key;
    size_t n = 0;
    int ok = 0;
    if (lua_type(L, -2) != LUA_TSTRING) {
      rvl_describe(L, -2);
      return luaL_error(L, "%s: options are named, e.g. %s; got the key %s", fn,
                        example, lua_tostring(L, -1));
    }
    key = lua_tostring(L, -2);
    for (n = 0; allowed[n]; n++)
      if (strcmp(key, allowed[n]) == 0) ok = 1;
    if (!ok && extra && extra(key)) ok = 1;
    if (!ok) {
      rvl_pushjoined(L, "allowed: ", allowed, n, ", ", "");
      return rvl_badname(L, fn, "unknown option", key, allowed, n);
    }
    lua_pop(L, 1);
  }
  return 1;
}

void *rvl_checkself(lua_State *L, int idx, const char *tname, const char *fn,
                    const char *what) {
  void *p = luaL_testudata(L, idx, tname);
  if (p == NULL) rvl_selferror(L, idx, fn, what);
  return p;
}

int rvl_selferror(lua_State *L, int idx, const char *fn, const char *what) {
  const char *got = rvl_describe(L, idx);
  return luaL_error(L, "%s: expected %s as self, got %s", fn, what, got);
}

int rvl_opterror(lua_State *L, const char *fn, const char *opt,
                 const char *expected, int vidx) {
  const char *got = rvl_describe(L, vidx);
  return luaL_error(L, "%s: option '%s': expected %s, got %s", fn, opt, expected, got);
}

/* The level of the first Lua frame outside the library (whose sources
** package.loaded["railvib.errors"].source names), or 1: a Ctrl-C that
** lands deep in the library (a study's pause, a plot) names the line of
** the script or prompt that was running, as errors.raise does. */
static int userlevel(lua_State *L) {
  lua_Debug ar;
  const char *lib = NULL;
  size_t n = 0;
  int top = lua_gettop(L), level = 1, found = 0;
  if (!lua_checkstack(L, 3)) return 1;
  if (lua_getfield(L, LUA_REGISTRYINDEX, LUA_LOADED_TABLE) == LUA_TTABLE &&
      lua_getfield(L, -1, "railvib.errors") == LUA_TTABLE &&
      lua_getfield(L, -1, "source") == LUA_TSTRING)
    lib = lua_tolstring(L, -1, &n);
  for (int k = 1; lib != NULL && !found && lua_getstack(L, k, &ar); k++)
    if (lua_getinfo(L, "S", &ar) && ar.what[0] != 'C' && strncmp(ar.source, lib, n) != 0) {
      level = k;
      found = 1;
    }
  lua_settop(L, top);
  return level;
}

/* The error of a Ctrl-C, wherever the binding sees it: the flag is
** consumed, and the message is lua.c's (the host and the Lua side match it). */
static int interrupted(lua_State *L) {
  rvl_interrupted = 0;
  luaL_where(L, userlevel(L));
  lua_pushliteral(L, RVL_INTERRUPTED);
  lua_concat(L, 2);
  return lua_error(L);
}

#define PARTIAL_KEY "railvib.partial"

void rvl_setpartial(lua_State *L, const char *fmt, ...) {
  va_list ap;
  if (!rvl_keep_partial) return;         /* a script raised instead; no prompt to tell */
  luaL_checkstack(L, 4, "partial");
  lua_pushliteral(L, "interrupted: ");
  va_start(ap, fmt);
  lua_pushvfstring(L, fmt, ap);
  va_end(ap);
  lua_pushliteral(L, " kept (partial)");
  lua_concat(L, 3);
  lua_setfield(L, LUA_REGISTRYINDEX, PARTIAL_KEY);
}

int rvl_pushpartial(lua_State *L) {
  if (lua_getfield(L, LUA_REGISTRYINDEX, PARTIAL_KEY) != LUA_TSTRING) {
    lua_pop(L, 1);
    return 0;
  }
  lua_pushnil(L);
  lua_setfield(L, LUA_REGISTRYINDEX, PARTIAL_KEY);
  return 1;
}

int rvl_coreerror(lua_State *L, const char *fn, const rv_error *e) {
  if (e->code == RV_ECANCEL) return interrupted(L);
  if (e->code == RV_ENOMEM) return luaL_error(L, "%s: not enough memory", fn);
  {
    /* core messages often name their part ("modes: ..."): not twice */
    const char *msg = e->msg[0] ? e->msg : rv_strstatus(e->code);
    size_t n = strlen(fn);
    if (strncmp(msg, fn, n) == 0 && msg[n] == ':') return luaL_error(L, "%s", msg);
    return luaL_error(L, "%s: %s", fn, msg);
  }
}

double rvl_checkfreq(lua_State *L, int idx, const char *fn) {
  double f = 0;
  if (lua_type(L, idx) != LUA_TNUMBER ||
      !(isfinite(f = lua_tonumber(L, idx)) && f >= 0 && f <= RVL_FEVAL_MAX)) {
    const char *got = rvl_describe(L, idx);
    luaL_error(L, "%s: expected a frequency in Hz, a finite number >= 0 and <= %s, got %s", fn,
               rvl_pushnum(L, RVL_FEVAL_MAX), got);
  }
  return f;
}

void rvl_checkresult(lua_State *L, const char *fn, double f, double x) {
  if (!isfinite(x)) {
    char num[64];
    rvl_fmtnum(num, sizeof num, f);
    luaL_error(L, "%s: the result at %s Hz is not finite", fn, num);
  }
}

void rvl_checkinterrupt(lua_State *L) {
  if (rvl_interrupted) interrupted(L);
}

void rvl_pushparaminfo(lua_State *L, const rv_param_info *info, int extra) {
  rv_param_kind k = info->kind;
  lua_createtable(L, 0, 7 + extra);
  lua_pushstring(L, info->name);    lua_setfield(L, -2, "name");
  lua_pushstring(L, info->symbol);  lua_setfield(L, -2, "symbol");
  lua_pushstring(L, info->unit);    lua_setfield(L, -2, "unit");
  lua_pushstring(L, info->meaning); lua_setfield(L, -2, "meaning");
  lua_pushstring(L, k == RV_PK_STORED ? "stored" : k == RV_PK_SETTABLE ? "settable" : "derived");
  lua_setfield(L, -2, "kind");
  lua_pushstring(L, info->range);   lua_setfield(L, -2, "range");
  if (k == RV_PK_STORED) {
    lua_pushnumber(L, info->deflt);
    lua_setfield(L, -2, "default");
  }
}

void rvl_settype(lua_State *L, int idx, const char *kind) {
  idx = lua_absindex(L, idx);
  if (lua_getfield(L, LUA_REGISTRYINDEX, TYPES) != LUA_TTABLE) {
    lua_pop(L, 1);                      /* no registry of types yet */
    return;
  }
  if (lua_getfield(L, -1, kind) == LUA_TTABLE) lua_setmetatable(L, idx);
  else lua_pop(L, 1);                   /* no metatable for this kind */
  lua_pop(L, 1);                        /* the types table */
}

static int prepbox_gc(lua_State *L) {
  rvl_freeprepbox(rvl_checkself(L, 1, PREPBOX, "__gc", "a prepared grid"));
  return 0;
}

rv_prep **rvl_newprepbox(lua_State *L) {
  rv_prep **box = lua_newuserdatauv(L, sizeof *box, 0);
  *box = NULL;
  luaL_setmetatable(L, PREPBOX);
  return box;
}

void rvl_freeprepbox(rv_prep **box) {
  if (*box) rv_prep_free(*box);
  *box = NULL;
}

void rvl_util_register(lua_State *L) {
  if (luaL_newmetatable(L, PREPBOX)) {
    lua_pushcfunction(L, prepbox_gc);
    lua_setfield(L, -2, "__gc");
    lua_pushliteral(L, "railvib: internal");
    lua_setfield(L, -2, "__metatable");
  }
  lua_pop(L, 1);
}

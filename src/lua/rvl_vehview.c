/*
** rvl_vehview.c -- a vehicle's values as others read them: its text (what
** differs from the paper's vehicle, as Lua that builds it again) and
** v:params() (every parameter's record).
*/
#include <string.h>
#include <lua.h>
#include <lauxlib.h>
#include "rvl_util.h"
#include "rvl_vehicle.h"
#include "rvl_pair.h"
#include "rvl_equip.h"
#include "rvl_fe.h"
#include "rvl_vehview.h"

/* vehicle{case = "damped", ktr = 20000000}: what differs from the paper */
static int v_tostring(lua_State *L) {
  rvl_vehicle *v = rvl_checkself(L, 1, RVL_VEHICLE, "__tostring", "a vehicle");
  size_t n;
  const rv_param_info *t = rv_param_table(&n);
  luaL_Buffer b;
  luaL_buffinit(L, &b);
  lua_pushfstring(L, "vehicle{case = \"%s\"", rv_case_name(v->p.rodcase));
  luaL_addvalue(&b);
  for (size_t i = 0; i < n; i++) {
    double x;
    char num[40];
    if (t[i].kind != RV_PK_STORED) continue;
    if (rvl_pair_fmt(num, sizeof num, &v->p, t[i].name)) {
      lua_pushfstring(L, ", %s = %s", t[i].name, num);
      luaL_addvalue(&b);
      continue;
    }
    if (rv_param_get(&v->p, t[i].name, &x, NULL) != RV_OK || x == t[i].deflt) continue;
    rvl_fmtexact(num, sizeof num, x);
    lua_pushfstring(L, ", %s = %s", t[i].name, num);
    luaL_addvalue(&b);
  }
  rvl_equip_addtext(L, &b, &v->p);
  rvl_fe_addtext(L, &b, &v->p);
  luaL_addchar(&b, '}');
  luaL_pushresult(&b);
  return 1;
}

/* v:params(): a list of records, and each value by name too (a pair
** {front, rear} where the bogies differ); the rows of bending modes past
** v.bending are left out (v.f3 still answers). */
static int v_params(lua_State *L) {
  rvl_vehicle *v = rvl_checkvehicle(L, 1, "params");
  size_t n;
  const rv_param_info *t = rv_param_table(&n);
  lua_Integer k = 0;
  lua_createtable(L, (int)n, (int)n + 1);
  for (size_t i = 0; i < n; i++) {
    double x;
    rv_error e = {RV_OK, ""};
    if (rv_param_mode(t[i].name) > v->p.bending) continue;    /* a mode it does not carry */
    if (rv_param_get(&v->p, t[i].name, &x, &e) != RV_OK) rvl_coreerror(L, "params", &e);
    rvl_pushparaminfo(L, &t[i], 2);
    if (!rvl_pair_push(L, &v->p, t[i].name)) rvl_pushparam(L, &t[i], x);
    lua_setfield(L, -2, "value");
    lua_pushboolean(L, t[i].kind != RV_PK_STORED); lua_setfield(L, -2, "derived");
    lua_rawseti(L, -2, ++k);
    if (!rvl_pair_push(L, &v->p, t[i].name)) rvl_pushparam(L, &t[i], x);
    lua_setfield(L, -2, t[i].name);
  }
  lua_pushstring(L, rv_case_name(v->p.rodcase));
  lua_setfield(L, -2, "case");
  rvl_equip_push(L, &v->p);
  lua_setfield(L, -2, "equipment");
  rvl_fe_push(L, &v->p);
  lua_setfield(L, -2, "carbody");
  rvl_settype(L, -1, "params");
  return 1;
}

void rvl_vehview_register(lua_State *L) {
  static const luaL_Reg methods[] = {{"params", v_params}, {NULL, NULL}};
  rvl_vehicle_addmethods(L, methods);
  luaL_getmetatable(L, RVL_VEHICLE);
  lua_pushcfunction(L, v_tostring);
  lua_setfield(L, -2, "__tostring");
  lua_pop(L, 1);
}

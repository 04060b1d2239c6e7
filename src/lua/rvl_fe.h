/*
** rvl_fe.h -- a finite-element carbody at the Lua surface:
** vehicle{carbody = {modes = {{f =, zeta =, mass =, shape = {x = {...},
** X = {...}}}, ...}}} replaces the beam's flexible modes (railvib-model(7),
** GENERAL VEHICLE); carbody = {} is the beam again; carbody = "body.csv"
** reads them from a carbody file (rvl_fefile.h).
*/
#ifndef RVL_FE_H
#define RVL_FE_H

#include <lua.h>
#include <lauxlib.h>
#include "railvib.h"

/* Read the table at idx into *fe, raising "fn: carbody.modes[2].f: ..."
** on a bad one (a key it does not know included; the core checks the
** samples against lc with the rest of the set); or, a string, the carbody
** file it names, checked against lc at once. */
void rvl_fe_read(lua_State *L, const char *fn, int idx, double lc, rv_fe *fe);

/* Push v.carbody: {modes = {...}} as given, or nil for the beam's. */
void rvl_fe_push(lua_State *L, const rv_params *p);

/* Add ", carbody = {modes = {...}}" (exact numbers) to the buffer if p has
** finite-element modes. */
void rvl_fe_addtext(lua_State *L, luaL_Buffer *b, const rv_params *p);

/* Whether two sets' finite-element modes are the same. */
int rvl_fe_same(const rv_fe *a, const rv_fe *b);

#endif

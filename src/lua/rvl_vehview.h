/*
** rvl_vehview.h -- a vehicle's values as text and as a table (the vehicle
** object's __tostring and v:params).
*/
#ifndef RVL_VEHVIEW_H
#define RVL_VEHVIEW_H

#include <lua.h>

/* Add v:params() (a list of records {name, symbol, unit, meaning, value,
** derived}, each value by name too; case, equipment and carbody) to the
** vehicle's methods, and __tostring (vehicle{case = "damped", ktr =
** 20000000}: what differs from the paper's vehicle) to its metatable;
** after rvl_vehicle_register. */
void rvl_vehview_register(lua_State *L);

#endif

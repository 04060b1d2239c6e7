/*
** rvl_sweep.h -- v:sweep{}: RMS and NMV over a speed axis (inner, by the
** core's reuse of one prepared grid over speeds) and any parameters or the
** case (outer, one prepared grid per combination).
*/
#ifndef RVL_SWEEP_H
#define RVL_SWEEP_H

#include <lua.h>

/* Add sweep to the vehicle methods. */
void rvl_sweep_register(lua_State *L);

#endif

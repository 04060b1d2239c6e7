/*
** rvl_spectrum.h -- sampled responses as objects: the acceleration PSD at
** a point (v:psd{}, type railvib.spectrum) and the acceleration FRF
** (v:frf{}, type railvib.frf).
*/
#ifndef RVL_SPECTRUM_H
#define RVL_SPECTRUM_H

#include <lua.h>

/* Register both types and add psd and frf to the vehicle methods; the
** method tables go in the module table at the top of the stack as
** _spectrum_methods and _frf_methods. */
void rvl_spectrum_register(lua_State *L);

#endif

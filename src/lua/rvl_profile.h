/*
** rvl_profile.h -- track profiles in Lua (type railvib.profile): samples
** from tables (core._profile), events (core._event), realisations of a
** spectrum (core._realise), and what a profile shows: p.x, p.z, #p,
** p:csv(path), p:_welch{} (lua/railvib/timedomain.lua makes p:psd() of it).
*/
#ifndef RVL_PROFILE_H
#define RVL_PROFILE_H

#include <lua.h>
#include "railvib.h"
#include "rv_profile.h"

#define RVL_PROFILE "railvib.profile"

/* The profile at idx, or raise "fn: option 'opt': expected a profile ..."
** (opt NULL: the self of a method).  Its arrays live in the userdata. */
const rv_profile *rvl_toprofile(lua_State *L, int idx, const char *fn, const char *opt);

/* Push a new profile of n samples at x = x0 + i dx (heights to fill):
** returns the heights, or raises fn's message when n is past the limit. */
double *rvl_pushuniform(lua_State *L, const char *fn, size_t n, double x0, double dx);

/* The built-in spectrum a realisation at idx was made of (its name, for
** the class's speed limit: rvl_trackwarn.h), or NULL. */
const char *rvl_profile_class(lua_State *L, int idx);

/* The names of rv_realisation, in its order: "gaussian", "fixed". */
extern const char *const rvl_realisations[];
/* Field "realisation" of the option table at tidx (absent: gaussian), or
** raise "fn: option 'realisation': ..."; *given (may be NULL) says whether
** it was there. */
rv_realisation rvl_opt_realisation(lua_State *L, int tidx, const char *fn, int *given);
/* Push a new profile of n samples (no events) and return its x[n] and
** z[n] (at x + n) to fill, then to check (rvl_toprofile, rv_profile_check);
** raises fn's message when n is past the limit. */
double *rvl_pushprofile(lua_State *L, const char *fn, size_t n);

/* A recording: a profile of samples on an even grid x0 + i dx (no events),
** whose heights may be NaN (gaps).  rvl_toprofile refuses one with gaps
** (a run never bridges them); the statistics read it by rvl_torecording. */
typedef struct rvl_recording {
  size_t n, ngap;
  double x0, dx;
  const double *z;
} rvl_recording;

/* The profile at idx as a recording: 1 when it is one (a profile without
** events whose samples are evenly spaced, to 1e-9 of the step), else 0. */
int rvl_torecording(lua_State *L, int idx, rvl_recording *r);
/* Push a recording of n samples at x0 + i dx; returns its heights to fill
** (NaN: missing), then rvl_recording_done(L, idx) counts its gaps. */
double *rvl_pushrecording(lua_State *L, const char *fn, size_t n, double x0, double dx);
void rvl_recording_done(lua_State *L, int idx);
/* Keep the recordings at left and right as the rails (p.left, p.right) of
** the recording at p. */
void rvl_setrails(lua_State *L, int p, int left, int right);

/* Register the type; core._profile, core._event, core._realise into the
** module table on top of the stack, and its method table as
** _profile_methods. */
void rvl_profile_register(lua_State *L);

#endif

/*
** rvl_util.h -- helpers shared by the binding's modules: describing values
** in error messages, checking option tables, raising core errors, result
** tables typed by the Lua side, interrupts (files: rvl_file.h).
*/
#ifndef RVL_UTIL_H
#define RVL_UTIL_H

#include <stddef.h>
#include <lua.h>
#include "railvib.h"
#include "rvl.h"          /* rvl_checkinterrupt */

#define RVL_VEHICLE  "railvib.vehicle"
#define RVL_SPECTRUM "railvib.spectrum"
#define RVL_FRF      "railvib.frf"

/* Format a number the way Lua prints it (nan, inf, -inf included). */
void rvl_fmtnum(char *buf, size_t size, double v);
/* Format a number so that it reads back exactly, as short as possible, as
** Lua text and CSV cells read it: a '.' in any numeric locale, -0 as -0.0
** (core._exact: vehicle files too). */
void rvl_fmtexact(char *buf, size_t size, double v);

/* Push v formatted as Lua prints numbers; returns the string. */
const char *rvl_pushnum(lua_State *L, double v);
/* Push a limit as a message writes it: %g with a bare exponent (64, 0.2,
** 100000, 1e6, 1e-12, 1e12), so that a message prints the constant its
** check uses instead of retyping it. */
const char *rvl_pushlimit(lua_State *L, double v);

/* Push s[0..len) fit for a terminal: each byte that is not printable (a
** control byte, an escape sequence's start) as '?', and cut at max bytes
** with "..." after: the one escaping of a file's text in a message
** (core._printable gives it to the Lua side). */
const char *rvl_pushprintable(lua_State *L, const char *s, size_t len, size_t max);

/* Push a short description of the value at idx for "got ..." in messages:
** -5, "centre", nil, true, a table, a function, a railvib.vehicle. */
const char *rvl_describe(lua_State *L, int idx);

/* The candidate nearest to name (a likely typo), or NULL: the one measure
** of "did you mean" (core._nearmiss gives it to the Lua side). */
const char *rvl_nearmiss(const char *name, const char *const *cands, size_t n);

/* Push names[0..n-1] (n = (size_t)-1: up to a NULL) joined by sep, between
** head and tail: "allowed: speed, at, track". */
const char *rvl_pushjoined(lua_State *L, const char *head, const char *const *names,
                           size_t n, const char *sep, const char *tail);

/* Push the NULL-terminated names quoted and listed, the last after last:
** "\"none\", \"damped\" or \"undamped\"" (last " or "), for messages. */
const char *rvl_pushquoted(lua_State *L, const char *const *names, const char *last);

/* mod[group][key] = {names...} (NULL-terminated): a list the Lua side reads
** (core.options.rms, core.enums.at) from where the C side checks it. */
void rvl_publish(lua_State *L, int mod, const char *group, const char *key,
                 const char *const *names);

/* Raise, with file:line as luaL_error gives, "fn: <what> '<name>' (did you
** mean '<near>'?); <listing>": near the candidate nearest to name, the
** parenthesis only when one is near enough; listing the string at the top
** of the stack (what is allowed: rvl_pushjoined). */
int rvl_badname(lua_State *L, const char *fn, const char *what, const char *name,
                const char *const *cands, size_t n);

/* Check that the value at idx is a table of options (or absent, then 0 is
** returned) whose keys are all strings in the NULL-terminated allowed list
** or accepted by extra (may be NULL); raise a message naming them otherwise. */
int rvl_checkopts(lua_State *L, int idx, const char *fn, const char *example,
                  const char *const *allowed, int (*extra)(const char *));

/* The userdata at idx if its metatable is tname's, the self of a method or
** metamethod; else raise "fn: expected <what> as self, got <value>" (a
** foreign self must never reach the C code that reads the object). */
void *rvl_checkself(lua_State *L, int idx, const char *tname, const char *fn,
                    const char *what);
/* Raise "fn: expected <what> as self, got <value at idx>". */
int rvl_selferror(lua_State *L, int idx, const char *fn, const char *what);

/* Raise "fn: option 'opt': expected <expected>, got <value at vidx>". */
int rvl_opterror(lua_State *L, const char *fn, const char *opt,
                 const char *expected, int vidx);

/* The message of an interrupt (core._interrupted_message for the Lua side). */
#define RVL_INTERRUPTED "interrupted!"

/* A call stopped by Ctrl-C at the prompt returns what it did: it says so
** here, "interrupted: <fmt's text> kept (partial)" (lua_pushfstring's
** formats), for the prompt to print (rvl_pushpartial). */
void rvl_setpartial(lua_State *L, const char *fmt, ...);

/* Raise "fn: <core message>", or RVL_INTERRUPTED for RV_ECANCEL. */
int rvl_coreerror(lua_State *L, const char *fn, const rv_error *e);

/* Frequencies a single evaluation accepts (s:at, h:at, the filters,
** track_psd): beyond 1 MHz the results underflow or turn into nan. */
#define RVL_FEVAL_MAX 1e6

/* The number at idx as a frequency in [0, RVL_FEVAL_MAX] Hz, or raise
** "fn: expected a frequency in Hz ...". */
double rvl_checkfreq(lua_State *L, int idx, const char *fn);

/* Raise "fn: the result at f Hz is not finite" unless x is finite. */
void rvl_checkresult(lua_State *L, const char *fn, double f, double x);


/* Push a parameter's record {name, symbol, unit, meaning, kind, range,
** default (stored ones only)}, with room for extra more fields. */
void rvl_pushparaminfo(lua_State *L, const rv_param_info *info, int extra);

/* Give the table at idx the Lua side's metatable for kind ("modes",
** "params", "peaks", "sweep"), if init.lua registered one. */
void rvl_settype(lua_State *L, int idx, const char *kind);

/* A userdata owning an rv_prep, freed by the GC even if an error unwinds
** the C code that made it.  Pushes the box; *slot is where to store. */
rv_prep **rvl_newprepbox(lua_State *L);
void rvl_freeprepbox(rv_prep **box);

/* Register what the helpers need (the prep box's metatable). */
void rvl_util_register(lua_State *L);

/* A generator's seed (realisations, simulations, Monte Carlo): GSL's mt19937
** takes 0 as its default seed 4357, so 0 would be 4357's numbers by another
** name (gsl_rng_set). */
#define RVL_SEED_MAX 4294967295u
#define RVL_SEED_TEXT "an integer in [1, 4294967295] (0 is GSL's default seed, 4357)"

#endif

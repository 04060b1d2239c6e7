/*
** rvl_lib.c -- rvl_open and the core module "railvib.core": the
** constructor, the filters, the parameter table, the hooks init.lua uses.
*/
#include <limits.h>
#include <math.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <sys/ioctl.h>
#include <lua.h>
#include <lauxlib.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_fft_complex.h>
#include "rvl.h"
#include "rvl_util.h"
#include "rvl_file.h"
#include "rvl_csv.h"
#include "rvl_opts.h"
#include "rvl_vehicle.h"
#include "rvl_vehview.h"
#include "rvl_response.h"
#include "rvl_spectrum.h"
#include "rvl_sweep.h"
#include "rvl_progress.h"
#include "rvl_pool.h"
#include "rvl_track.h"
#include "rvl_profile.h"
#include "rvl_signal.h"
#include "rvl_records.h"
#include "rvl_recording.h"
#include "rvl_band.h"
#include "rvl_trackfit.h"
#include "rvl_sim.h"
#include "rvl_comfort.h"
#include "rvl_optimize.h"
#include "rvl_sensitivity.h"
#include "rvl_montecarlo.h"
#include "rvl_shard.h"
#include "rvl_vehfile.h"
#include "rvl_fefile.h"

volatile sig_atomic_t rvl_interrupted = 0;
volatile sig_atomic_t rvl_keep_partial = 0;

/* core.paraminfo() -> list of {name, symbol, unit, meaning, kind, default,
** range}; paraminfo_all: with the one-bogie and equipment rows */
static int paraminfo(lua_State *L, int all) {
  size_t n;
  const rv_param_info *t = all ? rv_param_table_all(&n) : rv_param_table(&n);
  lua_createtable(L, (int)n, 0);
  for (size_t i = 0; i < n; i++) {
    rvl_pushparaminfo(L, &t[i], 0);
    lua_rawseti(L, -2, (lua_Integer)i + 1);
  }
  return 1;
}

static int l_paraminfo(lua_State *L) { return paraminfo(L, 0); }
static int l_paraminfo_all(lua_State *L) { return paraminfo(L, 1); }

/* core._settypes{modes = mt, ...}: the metatables of result tables */
static int l_settypes(lua_State *L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  lua_settop(L, 1);
  lua_setfield(L, LUA_REGISTRYINDEX, "railvib.types");
  return 0;
}

/* core._describe(v): v as error messages describe it (-5, "x", a table) */
static int l_describe(lua_State *L) {
  luaL_checkany(L, 1);
  rvl_describe(L, 1);
  return 1;
}

/* core._printable(s [, max]) -> s with its unprintable bytes as '?', cut
** at max bytes (default 200): a hostile file's text fit for a message */
static int l_printable(lua_State *L) {
  size_t len;
  const char *s = luaL_checklstring(L, 1, &len);
  lua_Integer max = luaL_optinteger(L, 2, 200);
  luaL_argcheck(L, max >= 0, 2, "expected a length >= 0");
  rvl_pushprintable(L, s, len, (size_t)max);
  return 1;
}

/* core._exact(x) -> the shortest text that reads back as x (rvl_fmtexact) */
static int l_exact(lua_State *L) {
  char num[40];
  rvl_fmtexact(num, sizeof num, luaL_checknumber(L, 1));
  lua_pushstring(L, num);
  return 1;
}

/* core._nearmiss(name, list) -> the string of list nearest to name (a
** likely typo), or nil: the binding's one measure of a near miss, for the
** Lua side's suggestions */
static int l_nearmiss(lua_State *L) {
  const char *name = luaL_checkstring(L, 1);
  const char **cands;
  size_t n, k = 0;
  luaL_checktype(L, 2, LUA_TTABLE);
  n = lua_rawlen(L, 2);
  cands = lua_newuserdatauv(L, (n ? n : 1) * sizeof *cands, 0);
  for (size_t i = 1; i <= n; i++)
    if (lua_rawgeti(L, 2, (lua_Integer)i) == LUA_TSTRING) {
      cands[k++] = lua_tostring(L, -1);     /* anchored in the list */
      lua_pop(L, 1);
    } else lua_pop(L, 1);
  name = rvl_nearmiss(name, cands, k);
  if (name) lua_pushstring(L, name);
  else lua_pushnil(L);
  return 1;
}

/* core._vehicle_call(constructor, ...): vehicle(...) when vehicle is the
** callable table of railvib.vehfile: the constructor without its self, in
** C, so that its errors name the caller's line */
static int l_vehicle_call(lua_State *L) {
  lua_remove(L, 1);
  return rvl_vehicle_new(L);
}

/* core._checkopts(fn, opts, allowed [, example]) -> whether opts is a table
** (nil: false): rvl_checkopts for the Lua side, the one "unknown option"
** message with its near miss; allowed is a list of names */
static int l_checkopts(lua_State *L) {
  const char *fn = luaL_checkstring(L, 1), *example = luaL_optstring(L, 4, "{...}");
  const char **names;
  size_t n, k = 0;
  luaL_checktype(L, 3, LUA_TTABLE);
  n = lua_rawlen(L, 3);
  names = lua_newuserdatauv(L, (n + 1) * sizeof *names, 0);
  for (size_t i = 1; i <= n; i++) {
    if (lua_rawgeti(L, 3, (lua_Integer)i) == LUA_TSTRING) names[k++] = lua_tostring(L, -1);
    lua_pop(L, 1);                          /* anchored in the list */
  }
  names[k] = NULL;
  lua_pushboolean(L, rvl_checkopts(L, 2, fn, example, names, NULL));
  return 1;
}

/* core._cachebytes(): the bytes the live vehicles' cached grids hold */
static int l_cachebytes(lua_State *L) {
  lua_pushinteger(L, (lua_Integer)rvl_cachebytes(L));
  return 1;
}

/* core._grid(from, to, step) -> {from, from + step, ..., to}: the sampling
** grid of sweeps and spectra (rvl_nsamples, rvl_fillgrid), for the Lua side */
static int l_grid(lua_State *L) {
  double r[3], *x;
  size_t n;
  for (int i = 0; i < 3; i++)
    if (lua_type(L, i + 1) != LUA_TNUMBER || !isfinite(r[i] = lua_tonumber(L, i + 1))) {
      const char *got = rvl_describe(L, i + 1);
      return luaL_error(L, "grid: expected from, to, step (finite numbers), got %s as %s", got,
                        i == 0 ? "from" : i == 1 ? "to" : "step");
    }
  if (!(r[2] > 0 && r[0] <= r[1]) || (n = rvl_nsamples(r[0], r[1], r[2])) > RVL_MAXSAMPLES)
    return luaL_error(L, "grid: expected from <= to, step > 0 and at most %d values, got "
                      "{%s, %s, %s}", RVL_MAXSAMPLES, rvl_pushnum(L, r[0]), rvl_pushnum(L, r[1]),
                      rvl_pushnum(L, r[2]));
  if (rvl_range_collapses(n, r[0], r[1]))
    return luaL_error(L, "grid: {%s, %s, %s} is %s alone (the step is wider than %s to %s)",
                      rvl_pushnum(L, r[0]), rvl_pushnum(L, r[1]), rvl_pushnum(L, r[2]),
                      rvl_pushnum(L, r[0]), rvl_pushnum(L, r[0]), rvl_pushnum(L, r[1]));
  x = lua_newuserdatauv(L, n * sizeof *x, 0);
  rvl_fillgrid(x, n, r[0], r[1], r[2]);
  lua_createtable(L, (int)n, 0);
  for (size_t i = 0; i < n; i++) {
    lua_pushnumber(L, x[i]);
    lua_rawseti(L, -2, (lua_Integer)i + 1);
  }
  return 1;
}

/* core._keeppartial(on): as the REPL sets rvl_keep_partial (for tests) */
static int l_keeppartial(lua_State *L) {
  rvl_keep_partial = lua_toboolean(L, 1);
  return 0;
}

/* core._partial() -> the prompt's line about what a Ctrl-C kept, or nil
** (taken: as the REPL takes it, for tests) */
static int l_partial(lua_State *L) {
  if (!rvl_pushpartial(L)) lua_pushnil(L);
  return 1;
}

/* core._interrupted(): consume a pending interrupt (for Lua-side loops) */
static int l_interrupted(lua_State *L) {
  rvl_checkinterrupt(L);
  return 0;
}

/* core._fft(re, im, sign): the discrete Fourier transform of n = 2^k
** complex samples in place (GSL's radix 2): sign -1 is X_k = sum x_m
** e^(-2 pi i k m / n), sign +1 the same with +, not divided by n.  For the
** time domain's check against the frequency domain (v:fdsimulate). */
#define FFT_MAX (1L << 26)      /* 1 GiB of packed samples */
static int l_fft(lua_State *L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  luaL_checktype(L, 2, LUA_TTABLE);
  lua_Integer sign = luaL_checkinteger(L, 3);
  lua_Integer n = luaL_len(L, 1);
  if (sign != -1 && sign != 1)
    return luaL_error(L, "fft: sign: expected -1 or 1, got %d", (int)sign);
  if (n < 1 || n > FFT_MAX || (n & (n - 1)) != 0 || luaL_len(L, 2) != n)
    return luaL_error(L, "fft: expected two lists of one length, a power of two up to %d",
                      (int)FFT_MAX);
  double *z = lua_newuserdatauv(L, (size_t)n * 2 * sizeof *z, 0);  /* freed by the GC */
  for (lua_Integer k = 0; k < n; k++) {
    lua_rawgeti(L, 1, k + 1);
    lua_rawgeti(L, 2, k + 1);
    int okr, oki;
    z[2 * k] = lua_tonumberx(L, -2, &okr);
    z[2 * k + 1] = lua_tonumberx(L, -1, &oki);
    if (!okr || !oki)
      return luaL_error(L, "fft: sample %d: expected numbers", (int)(k + 1));
    lua_pop(L, 2);
  }
  rv_gsl_quiet();                 /* GSL's handler off, as the core sets it */
  int st = sign < 0 ? gsl_fft_complex_radix2_forward(z, 1, (size_t)n)
                    : gsl_fft_complex_radix2_backward(z, 1, (size_t)n);
  if (st != GSL_SUCCESS) return luaL_error(L, "fft: %s", gsl_strerror(st));
  for (lua_Integer k = 0; k < n; k++) {
    lua_pushnumber(L, z[2 * k]);
    lua_rawseti(L, 1, k + 1);
    lua_pushnumber(L, z[2 * k + 1]);
    lua_rawseti(L, 2, k + 1);
  }
  return 0;
}

/* railvib.sleep(s): wait, in slices short enough that Ctrl-C is prompt;
** for animations, which would otherwise start a process per frame. */
static int l_sleep(lua_State *L) {
  double s = luaL_checknumber(L, 1), left;
  if (!(s >= 0 && s <= 3600))
    return luaL_error(L, "sleep: expected seconds in [0, 3600], got %s", rvl_describe(L, 1));
  for (left = s; left > 0; left -= 0.02) {
    double d = left < 0.02 ? left : 0.02;
    struct timespec ts;
    ts.tv_sec = 0;
    ts.tv_nsec = (long)(d * 1e9);
    rvl_checkinterrupt(L);
    nanosleep(&ts, NULL);         /* a signal only ends the slice early */
  }
  rvl_checkinterrupt(L);
  return 0;
}

/* core.termsize() -> cols, rows of the terminal on stderr, else stdout; nil
** when neither is one (the window size, not the COLUMNS variable, which a
** resize does not update).  rows is nil when the terminal does not say
** (a pseudo-terminal may report 0). */
static int l_termsize(lua_State *L) {
  static const int fds[] = {STDERR_FILENO, STDOUT_FILENO};
  for (size_t i = 0; i < sizeof fds / sizeof fds[0]; i++) {
    struct winsize ws;
    if (ioctl(fds[i], TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) {
      lua_pushinteger(L, ws.ws_col);
      if (ws.ws_row > 0) lua_pushinteger(L, ws.ws_row);
      else lua_pushnil(L);
      return 2;
    }
  }
  lua_pushnil(L);
  return 1;
}

/* core.isatty(fd) -> whether the file descriptor is a terminal */
static int l_isatty(lua_State *L) {
  lua_Integer fd = luaL_checkinteger(L, 1);
  lua_pushboolean(L, fd >= 0 && fd <= INT_MAX && isatty((int)fd));
  return 1;
}

/* core._cframe(f) -> a C function that calls f with its arguments and
** returns what f returns.  A Lua function tail-called from the user's line
** (the prompt's "return v:nmv{...}") takes that line's frame away, and its
** errors lose their position; a C function's call keeps the frame, so a
** Lua method behind one names the user's line (lua/railvib/speeds.lua). */
static int cframe_call(lua_State *L) {
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

static int l_cframe(lua_State *L) {
  luaL_checktype(L, 1, LUA_TFUNCTION);
  lua_settop(L, 1);
  lua_pushcclosure(L, cframe_call, 1);
  return 1;
}

static void setlist(lua_State *L, const char *field, const char *const *s) {
  lua_newtable(L);
  for (int i = 0; s[i]; i++) {
    lua_pushstring(L, s[i]);
    lua_rawseti(L, -2, i + 1);
  }
  lua_setfield(L, -2, field);
}

/* The core module (rvl.h): every form loads it by this one function. */
int luaopen_railvib_core(lua_State *L) {
  static const luaL_Reg fns[] = {
    {"vehicle", rvl_vehicle_new}, {"ha", rvl_filter_ha}, {"hb", rvl_filter_hb},
    {"hab", rvl_filter_hab}, {"track_psd", rvl_track_psd}, {"comfort", rvl_comfort}, {"shape", rvl_shape},
    {"paraminfo", l_paraminfo}, {"paraminfo_all", l_paraminfo_all}, {"_settypes", l_settypes},
    {"_interrupted", l_interrupted}, {"_describe", l_describe}, {"_printable", l_printable}, {"sleep", l_sleep}, {"_fft", l_fft},
    {"_nearmiss", l_nearmiss}, {"_exact", l_exact}, {"_vehicle_call", l_vehicle_call}, {"_cachebytes", l_cachebytes}, {"_grid", l_grid}, {"termsize", l_termsize}, {"isatty", l_isatty}, {"_setprogress", rvl_setprogress}, {"_clock", rvl_clock}, {"_keeppartial", l_keeppartial}, {"_partial", l_partial},
    {"_checkopts", l_checkopts}, {"_cframe", l_cframe},
    {NULL, NULL}
  };
  size_t n;
  const rv_param_info *t = rv_param_table(&n);
  rvl_util_register(L);
  luaL_newlib(L, fns);
  rvl_file_register(L);                 /* _writefile */
  rvl_csv_register(L);                  /* _csvfile, _csvname: the CSV form */
  rvl_vehicle_register(L);              /* pushes the method table */
  lua_setfield(L, -2, "vehicle_methods");
  rvl_vehview_register(L);              /* v:params, __tostring */
  rvl_response_register(L);
  rvl_spectrum_register(L);
  rvl_sweep_register(L);
  rvl_track_register(L);                /* track, tracks */
  rvl_profile_register(L);              /* profile, event, realise */
  rvl_signal_register(L);               /* signal */
  rvl_records_register(L);              /* _records: signal.load, profile.load */
  rvl_recording_register(L);            /* _recording: profile.load's columns */
  rvl_band_register(L);                 /* p:_band, p:_sections, p:_recwelch */
  rvl_trackfit_register(L);             /* _trackfit: railvib.track.fit */
  rvl_sim_register(L);                  /* v:simulate */
  rvl_comfort_register(L);              /* v:aw, v:wz, sperling */
  rvl_optimize_register(L);             /* v:optimize */
  rvl_sensitivity_register(L);          /* v:sensitivity */
  rvl_montecarlo_register(L);           /* v:montecarlo */
  lua_pushliteral(L, RAILVIB_VERSION);
  lua_setfield(L, -2, "version");
  lua_pushliteral(L, RVL_INTERRUPTED);
  lua_setfield(L, -2, "_interrupted_message");
  lua_createtable(L, (int)n, 0);
  for (size_t i = 0; i < n; i++) {
    lua_pushstring(L, t[i].name);
    lua_rawseti(L, -2, (lua_Integer)i + 1);
  }
  lua_setfield(L, -2, "paramnames");
  /* what vehicle{}, v:copy{}, v:set{} and v.name = accept (with "case"):
  ** the one-bogie names too (mb1, mb2 ...) */
  t = rv_param_table_all(&n);
  lua_createtable(L, (int)n, 0);
  {
    lua_Integer k = 0;
    for (size_t i = 0; i < n; i++)
      if (t[i].kind != RV_PK_DERIVED) {
        lua_pushstring(L, t[i].name);
        lua_rawseti(L, -2, ++k);
      }
  }
  lua_setfield(L, -2, "settable");
  /* the registers put case and what in core.enums, where they check them */
  lua_getfield(L, -1, "enums");
  setlist(L, "at", rvl_pointnames);
  rvl_track_pushnames(L);               /* the core's table of spectra */
  lua_setfield(L, -2, "track");
  lua_pop(L, 1);                        /* core.enums */
  lua_createtable(L, 0, 8);
  lua_pushnumber(L, RV_SPEED_MIN);      lua_setfield(L, -2, "speed_min");
  lua_pushnumber(L, RV_SPEED_MAX);      lua_setfield(L, -2, "speed_max");
  lua_pushnumber(L, RV_FMAX_LIMIT);     lua_setfield(L, -2, "fmax_limit");
  lua_pushnumber(L, RVL_FMAX_DEFAULT);  lua_setfield(L, -2, "fmax");
  lua_pushnumber(L, RVL_FMIN_DEFAULT);  lua_setfield(L, -2, "fmin");
  lua_pushnumber(L, RVL_DF_DEFAULT);    lua_setfield(L, -2, "df");
  lua_pushinteger(L, RVL_MAXSAMPLES);   lua_setfield(L, -2, "max_samples");
  lua_pushnumber(L, RV_TRACK_A_GOOD);   lua_setfield(L, -2, "A_good");
  lua_pushnumber(L, RV_TRACK_A_POOR);   lua_setfield(L, -2, "A_poor");
  lua_pushinteger(L, (lua_Integer)RVL_CACHE_MAX); lua_setfield(L, -2, "cache_max");
  lua_pushnumber(L, RVL_SWEEP_BUDGET);  lua_setfield(L, -2, "sweep_budget");
  lua_pushinteger(L, RVL_SWEEP_MAXCOMBOS);  lua_setfield(L, -2, "sweep_combos");
  lua_pushnumber(L, RVL_SWEEP_MAXJOBCOMBOS); lua_setfield(L, -2, "sweep_job_combos");
  lua_pushinteger(L, RV_POOL_MAXTHREADS);   lua_setfield(L, -2, "max_threads");
  lua_pushinteger(L, RVL_RECORDS_MAXBYTES); lua_setfield(L, -2, "record_bytes");
  lua_pushinteger(L, RVL_RECORDS_MAXLINE);  lua_setfield(L, -2, "record_line");
  lua_pushinteger(L, RVL_RECORDS_MAXCELLS); lua_setfield(L, -2, "record_cells");
  lua_pushinteger(L, RVL_SHARD_MAX);    lua_setfield(L, -2, "shards");
  rvl_vehfile_register(L, -2, -1);      /* _vehfile_run, its limits */
  rvl_fefile_register(L, -2, -1);       /* a carbody file's, _notregular */
  lua_setfield(L, -2, "limits");
  return 1;
}

static int open_all(lua_State *L) {
  luaL_requiref(L, "railvib.core", luaopen_railvib_core, 0);
  lua_pop(L, 1);
  lua_getglobal(L, "require");
  if (!lua_isfunction(L, -1))
    return luaL_error(L, "railvib: the package library is not open (call luaL_openlibs first)");
  lua_pushliteral(L, "railvib");
  lua_call(L, 1, 1);
  /* the program's prompt and scripts have the convenience names */
  if (lua_getfield(L, -1, "globals") != LUA_TFUNCTION)
    return luaL_error(L, "railvib: the Lua library has no railvib.globals");
  lua_call(L, 0, 0);
  /* the program catches a script's errors.QUIT (rvr_run.c): study.finish
  ** raises it instead of ending the process */
  lua_getglobal(L, "require");
  lua_pushliteral(L, "railvib.errors");
  lua_call(L, 1, 1);
  lua_pushinteger(L, 1);
  lua_setfield(L, -2, "quit_catchers");
  return 0;
}

const char *rvl_version(void) {
  return RAILVIB_VERSION;
}

int rvl_open(lua_State *L) {
  lua_pushcfunction(L, open_all);
  return lua_pcall(L, 0, 0, 0);
}

/*
** rvl_simruns.c -- the runs of v:simulate{} (rvl_simruns.h).
**
** This thread plans every run (its samples, its realisation's, the limits,
** with the messages one run gives) and makes its signals; then the pool's
** threads run them.  A run is C alone: its realisation and its output in
** buffers of its own (the job's workspace), reading the discretisation and
** the profile, which nothing writes while the pool runs.  A spectrum given
** as a Lua function calls Lua: its runs take the calling thread alone
** (rv_pool.h's k = 1), the only one that touches the Lua state.  A run
** computes what one run of its speed and seed computes, in the same order,
** so the results are the same bit for bit whatever the threads.
**
** On a profile the run starts at rest with the leading wheelset at the
** profile's first sample (the others on the flat before it) and ends a
** run-out after the last wheelset leaves its end.  On a spectrum the track
** is a realisation (seed) at spacing V/fs; the run starts at rest at its
** beginning and the run-in (rv_sim_runin) is dropped: the signal's t0
** says where it starts.
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <lua.h>
#include <lauxlib.h>
#include "rvl_util.h"
#include "rvl_track.h"
#include "rvl_trackwarn.h"
#include "rvl_profile.h"
#include "rvl_signal.h"
#include "rvl_pool.h"
#include "rvl_simruns.h"

#define GIB 1073741824.0
#define REALISE_SHARE 0.5          /* of a run's progress: its realisation */

typedef struct simrun {
  double kmh, V, smid0, dx, t0;
  unsigned long seed;
  size_t n, skip;                  /* samples run, and dropped (the run-in) */
  size_t nz;                       /* the realisation's samples; 0 on a profile */
  double *sig[RVL_MAXPOINTS];      /* its signals' samples, n - skip each */
} simrun;

typedef struct plan {
  const rv_sim *s;
  const rvl_simopts *o;
  const rv_profile *prof;          /* the track as a profile, or NULL: */
  rv_track t;                      /* a spectrum */
  double runin, d[4];
  simrun *runs;
  unsigned char *done;
  size_t nrun;
  int trackname;                   /* its index: the track's name (sig.track) */
} plan;

/* ---- planning, in the calling thread ---- */

/* The samples a run of T s takes, or raise past the memory limit. */
static size_t samples(lua_State *L, const rvl_simopts *o, double T) {
  double n = floor(T * o->fs + 1e-9) + 1;
  if (!(n * (double)o->np <= (double)RV_SAMPLES_MAX))
    rvl_errorf(L, "simulate: %.4g s at %g Hz at %d point%s is %.4g samples (%.3g GiB), past the "
               "limit of %zu (%.0f GiB): ask for a shorter run, fewer points or a lower fs",
               T, o->fs, (int)o->np, o->np > 1 ? "s" : "", n * (double)o->np,
               n * (double)o->np * 8 / GIB, RV_SAMPLES_MAX, RV_SAMPLES_MAXBYTES / GIB);
  return (size_t)n;
}

/* Plan run r at kmh (and seed, on a spectrum); returns the bytes its job
** allocates, or raises past the limit for one run. */
static double planrun(lua_State *L, const plan *P, simrun *r, double kmh, unsigned long seed) {
  const rvl_simopts *o = P->o;
  const double *d = P->d;
  double T, len, nz;
  size_t n0;
  r->kmh = kmh;
  r->V = RV_KMH(kmh);
  r->seed = seed;
  r->skip = r->nz = 0;
  r->t0 = r->dx = 0;
  if (P->prof) {
    double from, to;
    rv_profile_extent(P->prof, &from, &to);
    r->smid0 = from - d[0];
    T = o->duration > 0 ? o->duration : o->length > 0 ? o->length / r->V
      : (to - from + d[0] - d[3]) / r->V + o->runout;
    r->n = samples(L, o, T);
    return 8.0 * (double)o->np * (double)r->n;
  }
  T = o->duration > 0 ? o->duration : o->length / r->V;
  n0 = samples(L, o, T);
  r->dx = r->V / o->fs;
  r->skip = (size_t)ceil(P->runin * o->fs);
  r->t0 = (double)r->skip / o->fs;
  r->smid0 = -d[3];                /* the rear wheelset at the realisation's start */
  len = r->V * (r->t0 + T) + (d[0] - d[3]) + 2 * r->dx;
  nz = floor(len / r->dx) + 1;
  /* its 32 bytes a sample (RV_REALISE_MAX) and the run's output, together */
  if (!(32.0 * nz + 8.0 * (double)o->np * (double)n0 <= RV_SAMPLES_MAXBYTES))
    rvl_errorf(L, "simulate: the realisation of %.4g m at dx = %.4g m (V/fs) and the run's "
               "%.4g samples need %.3g GiB, past the limit of %.0f GiB: ask for a shorter "
               "run, fewer points or a lower fs", len, r->dx, (double)o->np * (double)n0,
               (32.0 * nz + 8.0 * (double)o->np * (double)n0) / GIB, RV_SAMPLES_MAXBYTES / GIB);
  r->nz = (size_t)nz;
  r->n = n0 + r->skip;
  return 32.0 * nz + 8.0 * (double)o->np * (double)r->n;
}

/* The track at index 3: a profile, or a spectrum (its run-in then). */
static void readtrack(lua_State *L, plan *P) {
  const rvl_simopts *o = P->o;
  rv_error e = {RV_OK, ""};
  rv_sim_offsets(&P->s->m, P->d);
  P->prof = NULL;
  if (luaL_testudata(L, 3, RVL_PROFILE)) {
    P->prof = rvl_toprofile(L, 3, "simulate", "track");
    if (o->nseed > 1)
      luaL_error(L, "simulate: option 'seed': a profile is not random (%I seeds give the same "
                 "run %I times): a list of seeds needs a track spectrum",
                 (LUAI_UACINT)o->nseed, (LUAI_UACINT)o->nseed);
    if (o->realisation_given)
      luaL_error(L, "simulate: option 'realisation': a profile is not random: the option "
                 "needs a track spectrum");
    if (rvl_profile_class(L, 3)) {             /* a class's realisation keeps its limit */
      rv_track cls = {0};
      cls.name = rvl_profile_class(L, 3);
      rvl_track_speedcheck(L, &cls, o->kmh, o->nspeed);
    }
    return;
  }
  if (!(o->duration > 0 || o->length > 0))
    luaL_error(L, "simulate: on a track spectrum give duration = s or length = m "
               "(a profile sets its own)");
  rvl_track_get(L, 3, "simulate", &P->t);
  rvl_track_speedcheck(L, &P->t, o->kmh, o->nspeed);
  rvl_track_use(L, &P->t);
  if (rv_sim_runin(&P->s->m, &P->runin, &e) != RV_OK) rvl_coreerror(L, "simulate", &e);
}

/* Plan every run, speed outer and seed inner; the threads the memory
** allows: the signals kept (at most the limit) and, at once, each
** thread's run (each at most the limit too). */
static unsigned planall(lua_State *L, plan *P) {
  const rvl_simopts *o = P->o;
  double kept = 0, most = 0;
  unsigned k = o->threads;
  P->nrun = o->nspeed * o->nseed;
  P->runs = lua_newuserdatauv(L, P->nrun * sizeof *P->runs, 0);
  P->done = lua_newuserdatauv(L, P->nrun, 0);
  memset(P->done, 0, P->nrun);
  for (size_t i = 0; i < o->nspeed; i++)
    for (size_t j = 0; j < o->nseed; j++) {
      simrun *r = &P->runs[i * o->nseed + j];
      double w = planrun(L, P, r, o->kmh[i], (unsigned long)o->seeds[j]);
      if (w > most) most = w;
      kept += 8.0 * (double)o->np * (double)(r->n - r->skip);
    }
  if (!(kept <= RV_SAMPLES_MAXBYTES))
    rvl_errorf(L, "simulate: the %zu runs' signals need %.3g GiB (%.4g samples), past the limit "
               "of %.0f GiB for all the runs of a call: ask for fewer runs, shorter runs, fewer "
               "points or a lower fs", P->nrun, kept / GIB, kept / 8, RV_SAMPLES_MAXBYTES / GIB);
  if (!P->prof && P->t.form == RV_TRACK_FUNC) k = 1;     /* it calls Lua */
  while (k > 1 && (double)k * most > RV_SAMPLES_MAXBYTES) k--;
  return k;
}

/* Push the name of the track at index 3 (what legends call the runs by):
** a built-in's or a track object's, "profile" on a profile, else
** "custom" (a function, a table of numbers). */
static void pushtrackname(lua_State *L, const plan *P) {
  if (P->prof) lua_pushliteral(L, "profile");
  else if (lua_type(L, 3) == LUA_TSTRING) lua_pushvalue(L, 3);
  else if (luaL_testudata(L, 3, RVL_TRACK)) lua_getfield(L, 3, "name");
  else if (P->t.name) lua_pushstring(L, P->t.name);
  else lua_pushliteral(L, "custom");
}

/* Push run r's value: a signal, or a table of them keyed by point; its
** signals' samples are the job's to fill.  Each signal knows its run:
** point, speed, track and (on a spectrum) seed. */
static void pushrun(lua_State *L, const plan *P, simrun *r) {
  const rvl_simopts *o = P->o;
  const char *what = o->what == RV_SIM_ACC ? "acceleration" : "displacement";
  const char *unit = o->what == RV_SIM_ACC ? "m/s^2" : "m";
  if (o->list) lua_createtable(L, 0, (int)o->np);
  for (size_t i = 0; i < o->np; i++) {
    r->sig[i] = rvl_pushsignal(L, "simulate", r->n - r->skip, o->fs, r->t0, what, unit);
    rvl_signal_setorigin(L, -1, &P->s->m, r->kmh, o->xs[i]);
    lua_createtable(L, 0, 4);
    rvl_pushpoint(L, &o->pts[i]);
    lua_setfield(L, -2, "point");
    lua_pushnumber(L, r->kmh);
    lua_setfield(L, -2, "speed");
    lua_pushvalue(L, P->trackname);
    lua_setfield(L, -2, "track");
    if (P->prof == NULL) {
      lua_pushinteger(L, (lua_Integer)r->seed);
      lua_setfield(L, -2, "seed");
    }
    rvl_signal_setrun(L, -2);
    if (!o->list) return;
    rvl_pushpoint(L, &o->pts[i]);
    lua_insert(L, -2);
    lua_settable(L, -3);
  }
}

/* ---- a run, in a pool thread ---- */

/* A share of a job's progress: [from, from + width) of it. */
typedef struct share {
  rv_progress cb;
  void *ud;
  double from, width;
} share;

static int sharecb(void *ud, double f) {
  const share *s = ud;
  return s->cb ? s->cb(s->ud, s->from + s->width * f) : 0;
}

static rv_status runjob(void *ud, const rv_pool_job *job, rv_error *e) {
  const plan *P = ud;
  const rvl_simopts *o = P->o;
  simrun *r = &P->runs[job->index];
  const rv_profile *p = P->prof;
  rv_profile real = {0, NULL, NULL, 0, NULL};
  share sh = {job->cancel, job->cancel_ud, 0, 1};
  rv_status st = RV_OK;
  double *buf = malloc((o->np * r->n + 2 * r->nz) * sizeof *buf), *out;
  if (buf == NULL) return rv_seterr(e, RV_ENOMEM, "simulate: out of memory");
  out = buf + 2 * r->nz;
  if (r->nz > 0) {                 /* the profile t:realise{} would give */
    real.n = r->nz;
    real.x = buf;
    real.z = buf + r->nz;
    for (size_t i = 0; i < r->nz; i++) buf[i] = (double)i * r->dx;
    sh.width = REALISE_SHARE;
    st = rv_profile_realise_cb(&P->t, r->dx, r->nz, r->seed, o->realisation, buf + r->nz,
                              sharecb, &sh, e);
    sh.from = REALISE_SHARE;
    sh.width = 1 - REALISE_SHARE;
    p = &real;
  }
  if (st == RV_OK)
    st = rv_sim_run(P->s, p, r->V, r->smid0, r->n, o->xs, o->np, o->what, out, sharecb, &sh, e);
  if (st == RV_OK)
    for (size_t i = 0; i < o->np; i++)
      memcpy(r->sig[i], out + i * r->n + r->skip, (r->n - r->skip) * sizeof *out);
  free(buf);
  P->done[job->index] = st == RV_OK;
  return st;
}

/* ---- the result ---- */

static void pushlist(lua_State *L, const plan *P, size_t n, int speed) {
  lua_createtable(L, (int)n, 0);
  for (size_t i = 0; i < n; i++) {
    if (speed) lua_pushnumber(L, P->runs[i].kmh);
    else lua_pushinteger(L, (lua_Integer)P->runs[i].seed);
    lua_rawseti(L, -2, (lua_Integer)i + 1);
  }
}

/* The list on top holds every run: keep the first n, and say what they are. */
static void finishlist(lua_State *L, const plan *P, size_t n) {
  const rvl_simopts *o = P->o;
  for (size_t i = n; i < P->nrun; i++) {
    lua_pushnil(L);
    lua_rawseti(L, -2, (lua_Integer)i + 1);
  }
  pushlist(L, P, n, 1);
  lua_setfield(L, -2, "speed");
  if (P->prof == NULL) {            /* a profile is not random */
    pushlist(L, P, n, 0);
    lua_setfield(L, -2, "seed");
  }
  lua_pushinteger(L, (lua_Integer)P->nrun);
  lua_setfield(L, -2, "total");
  if (n < P->nrun) {
    lua_pushboolean(L, 1);
    lua_setfield(L, -2, "partial");
    rvl_setpartial(L, "%I of %I runs", (LUAI_UACINT)n, (LUAI_UACINT)P->nrun);
  }
  if (o->list) {
    lua_createtable(L, (int)o->np, 0);
    for (size_t i = 0; i < o->np; i++) {
      rvl_pushpoint(L, &o->pts[i]);
      lua_rawseti(L, -2, (lua_Integer)i + 1);
    }
    lua_setfield(L, -2, "at");
  }
  rvl_settype(L, -1, "simruns");
}

void rvl_simruns(lua_State *L, const rv_sim *s, const rvl_simopts *o) {
  plan P;
  unsigned k;
  int kept = 0;
  size_t n = 0;
  rv_status st;
  rv_error e = {RV_OK, ""};
  memset(&P, 0, sizeof P);
  P.s = s;
  P.o = o;
  readtrack(L, &P);
  pushtrackname(L, &P);
  P.trackname = lua_gettop(L);
  k = planall(L, &P);                                /* the plan's two userdata */
  if (o->several) lua_createtable(L, (int)P.nrun, 5);
  luaL_checkstack(L, 6, "simulate");
  for (size_t i = 0; i < P.nrun; i++) {
    pushrun(L, &P, &P.runs[i]);
    if (o->several) lua_rawseti(L, -2, (lua_Integer)i + 1);
  }
  st = rvl_pool_run(L, "simulate", k, P.nrun, runjob, &P, &kept, &e);
  if (st != RV_OK && !(kept && o->several)) rvl_coreerror(L, "simulate", &e);
  if (!o->several) return;
  while (n < P.nrun && P.done[n]) n++;
  finishlist(L, &P, n);
}

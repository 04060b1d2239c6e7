/*
** bench.c -- per-operation costs of the core (make bench).
** Prints the machine, then the median of several timed repetitions of each
** operation, in processor time of one thread.  Speed claims in the docs
** come from here, never from tests.
*/
#include <malloc.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <gsl/gsl_linalg.h>
#include "railvib.h"
#include "rv_pool.h"

#define REPS 7

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* The processor time of this thread: one core's work, the same on a
** machine others share (wall time there counts their work too). */
static double cpu(void) {
  struct timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static void machine(void) {
  char line[256], model[256] = "unknown";
  FILE *f = fopen("/proc/cpuinfo", "r");
  int ncpu = 0;
  if (f) {
    while (fgets(line, sizeof line, f)) {
      if (strncmp(line, "model name", 10) == 0) {
        char *c = strchr(line, ':');
        if (c) { snprintf(model, sizeof model, "%s", c + 2); model[strcspn(model, "\n")] = 0; }
      }
      if (strncmp(line, "processor", 9) == 0) ncpu++;
    }
    fclose(f);
  }
  printf("machine: %s, %d logical CPUs (%u online); one core used but where threads are "
         "said\n", model, ncpu, rv_pool_cores());
#ifdef __VERSION__
  printf("compiler: %s\n", __VERSION__);
#endif
  printf("railvib core %s\n\n", RAILVIB_VERSION);
}

typedef void (*op_fn)(void *ud);

/* median over REPS of (time on clock for n calls) / n, in seconds */
static double timeon(double (*clock)(void), op_fn fn, void *ud, int n) {
  double t[REPS];
  for (int r = 0; r < REPS; r++) {
    double t0 = clock();
    for (int i = 0; i < n; i++) fn(ud);
    t[r] = (clock() - t0) / n;
  }
  qsort(t, REPS, sizeof t[0], cmp);
  return t[REPS / 2];
}

/* one core's work: this thread's processor time */
static double timeit(op_fn fn, void *ud, int n) { return timeon(cpu, fn, ud, n); }

typedef struct ctx {
  rv_params p;
  rv_model m;
  rv_prep *pp;
  rv_track t;
  double x[2], sink;
  int count;
} ctx;

static void eval_prepared(void *ud) {
  ctx *c = ud;
  double r[2], n[2];
  rv_prep_eval(c->pp, 200, &c->t, 2, c->x, r, n, NULL);
  c->sink += r[0] + n[1];
}

static void eval_one(void *ud) {
  ctx *c = ud;
  double n;
  rv_prep_eval(c->pp, 200, &c->t, 1, c->x, NULL, &n, NULL);
  c->sink += n;
}

static void eval_fresh(void *ud) {
  ctx *c = ud;
  rv_model m;
  rv_prep *pp;
  double r[2], n[2];
  c->p.ktr = 10e6 + (c->count++ % 100) * 1e3;   /* a changed parameter each time */
  rv_model_build(&m, &c->p, NULL);
  rv_prep_new(&pp, &m, 0, 50, 0, NULL);
  rv_prep_eval(pp, 200, &c->t, 2, c->x, r, n, NULL);
  rv_prep_free(pp);
  c->sink += r[0];
}

/* A general vehicle (railvib-model(7), GENERAL VEHICLE): bogies that
** differ, wheelbases too (six lags), two equipment items, bushed rods
** (their dynamic stiffness at every node); what a response
** costs beside the paper's vehicle, on a prepared grid and from a changed
** parameter (a new grid each time). */
static void general_params(rv_params *p) {
  rv_params_default(p);
  p->mb2 = 3650; p->ac2 = 8.7; p->ab2 = 1.4; p->kps2 = 1.3e6; p->ktr2 = 15e6;
  p->eq[0] = (rv_equip){13.2, 2500, 2500 * 39.4784176 * 64, 2.5e4};
  p->eq[1] = (rv_equip){5, 800, 2e6, 1e4};
  p->kbush = 2e7; p->kbush2 = 5e7;
}

static void bench_general(ctx *paper, double tprep, double tfresh) {
  ctx c = *paper;
  double t;
  general_params(&c.p);
  rv_model_build(&c.m, &c.p, NULL);
  c.x[1] = c.m.lc2;
  if (rv_prep_new(&c.pp, &c.m, 0, 50, 0, NULL) != RV_OK) return;
  eval_prepared(&c);
  t = timeit(eval_prepared, &c, 2000);
  printf("  general vehicle (bogies, 2 items, bushes), prepared: %6.1f us  (%.2fx the paper's; %zu nodes)\n",
         t * 1e6, t / tprep, rv_prep_nodes(c.pp, 200));
  t = timeit(eval_fresh, &c, 100);
  printf("  general vehicle, from a changed parameter:         %8.1f us  (%.2fx the paper's)\n",
         t * 1e6, t / tfresh);
  rv_prep_free(c.pp);
  paper->sink += c.sink;
}

/* What bounds a Monte Carlo (a new vehicle each sample, a few speeds):
** each sample builds its model and grid afresh, so its cost is the
** model, the panels (the carbody's poles place them), the nodes' solves
** with the point's coefficients, then the speeds.  The parts of one
** sample at 5 speeds, summed over many, by this thread's clock. */
static void bench_montecarlo(ctx *paper) {
  rv_params p = paper->p;
  double part[4] = {0}, x = p.lc / 2, n, sp[5] = {80, 110, 140, 170, 200};
  const int N = 300;
  for (int k = 0; k < N; k++) {
    rv_model m;
    rv_prep *pp;
    double t0 = cpu(), t1, t2, t3, t4;
    p.kss = 0.6e6 * (1 + 1e-4 * k);          /* a changed parameter each sample */
    rv_model_build(&m, &p, NULL);
    t1 = cpu();
    if (rv_prep_new(&pp, &m, 0, 50, 0, NULL) != RV_OK) return;
    t2 = cpu();
    rv_prep_eval(pp, sp[0], &paper->t, 1, &x, NULL, &n, NULL);
    t3 = cpu();
    for (int s = 1; s < 5; s++) rv_prep_eval(pp, sp[s], &paper->t, 1, &x, NULL, &n, NULL);
    t4 = cpu();
    rv_prep_free(pp);
    paper->sink += n;
    part[0] += t1 - t0; part[1] += t2 - t1; part[2] += t3 - t2; part[3] += t4 - t3;
  }
  printf("Monte Carlo, one sample at 5 speeds (a new grid each): %5.0f us (1e4 samples: %.2f s)\n",
         (part[0] + part[1] + part[2] + part[3]) / N * 1e6,
         (part[0] + part[1] + part[2] + part[3]) / N * 1e4);
  printf("  model %.0f, panels (the carbody's poles place them) %.0f, node solves and the\n"
         "  point with the first speed %.0f, 4 more speeds %.0f us\n", part[0] / N * 1e6,
         part[1] / N * 1e6, part[2] / N * 1e6, part[3] / N * 1e6);
}

/* Figure 15 of the paper: NMV and RMS at the middle and above bogie 1,
** 10..200 km/h step 1, ktr 10..20 MN/m step 1, case damped, 0-50 Hz. */
static void fig15(void *ud) {
  ctx *c = ud;
  double kmh[191], rms[382], nmv[382];
  for (int i = 0; i < 191; i++) kmh[i] = 10 + i;
  for (int k = 10; k <= 20; k++) {
    rv_model m;
    rv_prep *pp;
    c->p.ktr = k * 1e6;
    rv_model_build(&m, &c->p, NULL);
    rv_prep_new(&pp, &m, 0, 50, 0, NULL);
    rv_prep_sweep(pp, kmh, 191, &c->t, 2, c->x, rms, nmv, NULL, NULL, NULL);
    rv_prep_free(pp);
    c->sink += rms[0] + nmv[381];
  }
}

/* The same surface over threads (rv_pool): one job a stiffness, each with
** its own model and grid: the pool's own cost and scaling.  v:sweep splits
** finer (blocks of speeds sharing a grid): tests/bench/sweep_threads.lua. */
static rv_status fig15_job(void *ud, const rv_pool_job *j, rv_error *e) {
  ctx *c = ud;
  rv_params p = c->p;
  rv_model m;
  rv_prep *pp;
  rv_status st;
  double kmh[191], rms[382], nmv[382];
  for (int i = 0; i < 191; i++) kmh[i] = 10 + i;
  p.ktr = (double)(10 + j->index) * 1e6;
  if ((st = rv_model_build(&m, &p, e)) != RV_OK) return st;
  if ((st = rv_prep_new(&pp, &m, 0, 50, 0, e)) != RV_OK) return st;
  st = rv_prep_sweep(pp, kmh, 191, &c->t, 2, c->x, rms, nmv, j->cancel, j->cancel_ud, e);
  rv_prep_free(pp);
  return st;
}

static unsigned fig15_threads;
static void fig15_pool(void *ud) {
  rv_pool_run(fig15_threads, 11, fig15_job, ud, NULL, NULL, NULL);
}

static void fig15_speedup(ctx *c) {
  double t1, t2;
  /* wall time: the work is on the pool's threads, not this one, so this
  ** thread's processor time would read as nothing (and others' load on a
  ** shared machine shows here) */
  fig15_threads = 1;
  t1 = timeon(now, fig15_pool, c, 1);
  fig15_threads = 2;
  t2 = timeon(now, fig15_pool, c, 1);
  printf("  the same over rv_pool, 1 thread (wall time):      %8.1f ms\n", t1 * 1e3);
  printf("  the same over rv_pool, 2 threads (wall time):     %8.1f ms  (%.2fx faster; "
         "%u online cores)\n", t2 * 1e3, t1 / t2, rv_pool_cores());
}

static void solve_lu(void *ud) {
  ctx *c = ud;
  double complex Q[RV_NDOF_MAX];
  double w = 1.0 + (c->count++ % 300);
  rv_frf_solve(&c->m, w, 55.5, Q, NULL);
  c->sink += creal(Q[0]);
}

static void solve_structured(void *ud) {
  ctx *c = ud;
  double complex Qc[4 * RV_NCB_MAX];
  double w = 1.0 + (c->count++ % 300);
  rv_frf_wheels(&c->m, w, Qc, NULL);
  c->sink += creal(Qc[0]);
}

/* The structured solve on the general vehicle (its items are eliminated
** beside the bogies, its bushes' dynamic stiffness enters D) and with
** three bending modes (S is 5x5: GSL's LU of it), beside the paper's. */
static void bench_solve_general(ctx *paper, double tpaper) {
  ctx c = *paper;
  double t;
  general_params(&c.p);
  rv_model_build(&c.m, &c.p, NULL);
  t = timeit(solve_structured, &c, 20000);
  printf("  the same, general vehicle (bogies, 2 items, bushes): %6.3f us  (%.2fx the paper's)\n",
         t * 1e6, t / tpaper);
  c.p.bending = 3;
  rv_model_build(&c.m, &c.p, NULL);
  t = timeit(solve_structured, &c, 20000);
  printf("  the same, general vehicle, 3 bending modes:        %8.3f us  (%.2fx the paper's)\n",
         t * 1e6, t / tpaper);
  paper->sink += c.sink;
}

static void modes(void *ud) {
  ctx *c = ud;
  rv_modes ms;
  rv_modes_compute(&c->m, &ms, NULL);
  c->sink += ms.mode[0].f;
}

static void spectrum(void *ud) {
  ctx *c = ud;
  static double om[5001], ps[5001];
  rv_response r;
  for (int i = 0; i < 5001; i++) om[i] = 2 * 3.141592653589793 * 0.01 * i;
  rv_response_init(&r, &c->m, 200, &c->t, c->x[0], NULL);
  rv_response_psd_grid(&r, om, 5001, ps, NULL);
  c->sink += ps[800];
}

/* The time domain: an hour of travel at 200 km/h, 200 Hz, one point, on a
** realised good track; the discretisation (made once per vehicle and fs)
** and the realisation timed apart. */
typedef struct simctx {
  rv_model m;
  rv_sim *s;
  rv_profile p;
  double *x, *z, *out, V, sink;
  size_t n, np;
} simctx;

static void sim_init(void *ud) {
  simctx *c = ud;
  rv_sim_init(c->s, &c->m, 200, NULL);
}

static void sim_realise(void *ud) {
  simctx *c = ud;
  rv_track t = rv_track_good();
  rv_profile_realise(&t, c->V / 200, c->np, 1, RV_REALISE_GAUSSIAN, c->z, NULL);
}

static void sim_hour(void *ud) {
  simctx *c = ud;
  double x = 13.2;
  rv_sim_run(c->s, &c->p, c->V, 11.0, c->n, &x, 1, RV_SIM_ACC, c->out, NULL, NULL, NULL);
  c->sink += c->out[c->n - 1];
}

static void bench_sim(const rv_model *m) {
  simctx c;
  double t;
  c.m = *m;
  c.V = 200 / 3.6;
  c.n = 3600 * 200 + 1;
  c.np = c.n + 200;                          /* the vehicle's length beyond the hour */
  c.s = malloc(sizeof *c.s);
  c.x = malloc(c.np * sizeof *c.x);
  c.z = malloc(c.np * sizeof *c.z);
  c.out = malloc(c.n * sizeof *c.out);
  if (!c.s || !c.x || !c.z || !c.out) exit(1);
  for (size_t i = 0; i < c.np; i++) c.x[i] = (double)i * c.V / 200;
  c.p = (rv_profile){c.np, c.x, c.z, 0, NULL};
  t = timeit(sim_init, &c, 20);
  printf("time domain: discretisation (matrix exponential):    %8.1f us\n", t * 1e6);
  t = timeit(sim_realise, &c, 1);
  printf("time domain: realise 200 km of good track (2^20 FFT): %7.1f ms\n", t * 1e3);
  {
    double w0 = now();                       /* wall time too: the goal is < 1 s of one core */
    clock_t c0 = clock();
    sim_hour(&c);
    printf("time domain: 1 h at 200 km/h, 200 Hz, one point:     %8.1f ms (%.1f ms of CPU)\n",
           1e3 * (now() - w0), 1e3 * (double)(clock() - c0) / CLOCKS_PER_SEC);
  }
  free(c.s);
  free(c.x);
  free(c.z);
  free(c.out);
}

/* "good" sampled on 400 log-spaced points, 1e-4..1e2 rad/m, into *t. */
#define NSAMPLE 400
static rv_status good_table(rv_track *t) {
  static double lo[NSAMPLE], ls[NSAMPLE];
  rv_track good = rv_track_good();
  for (int i = 0; i < NSAMPLE; i++) {
    double S = 0;
    lo[i] = log(1e-4) + i * (log(1e2) - log(1e-4)) / (NSAMPLE - 1);
    rv_track_S(&good, exp(lo[i]), &S, NULL);
    ls[i] = log(S);
  }
  return rv_track_table_init(t, NSAMPLE, lo, ls, NULL);
}

/* The Figure 15 surface on other spectra than the paper's, against its
** time on "good" (tgood): a named one of another form and a sampled table. */
static void fig15_tracks(ctx *c, double tgood) {
  rv_track good = c->t, t;
  double dt;
  if (rv_track_named("fra4", &c->t, NULL) == RV_OK) {
    dt = timeit(fig15, c, 1);
    printf("  the same on \"fra4\" (FRA form, band edges):        %8.1f ms  (%.2fx good)\n",
           dt * 1e3, dt / tgood);
  }
  if (good_table(&t) == RV_OK) {
    c->t = t;
    dt = timeit(fig15, c, 1);
    printf("  the same on a 400-sample table of \"good\":         %8.1f ms  (%.2fx good)\n",
           dt * 1e3, dt / tgood);
  }
  c->t = good;
}

/* The Figure 15 surface on a named track or "table", n times, for a
** profiler (valgrind --tool=callgrind build/bench --fig15 fra4): prints
** the fastest, in ms of this thread. */
static int fig15_alone(ctx *c, const char *track, int n) {
  double best = INFINITY;
  rv_status st = strcmp(track, "table") == 0 ? good_table(&c->t)
                                             : rv_track_named(track, &c->t, NULL);
  for (int i = 0; st == RV_OK && i < n; i++) {
    double t0 = cpu(), dt;
    fig15(c);
    if ((dt = cpu() - t0) < best) best = dt;
  }
  if (st == RV_OK) printf("%.2f\n", best * 1e3);
  return st != RV_OK;
}

int main(int argc, char **argv) {
  ctx c;
  double t, tl, ts;
  /* A grid built and freed in a loop in this small process leaves the
  ** heap's top free, and glibc hands pages past 128 kB back to the kernel
  ** at each free (the general vehicle's grid crosses that; the paper's
  ** just stays under it): the next build then pays page faults, 3.6x the
  ** time in all on this virtual machine.  The program's heap holds Lua's
  ** objects above, so it keeps them (tests/bench/design.lua measures the
  ** same from Lua); the bench keeps them too, to time railvib's work. */
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  memset(&c, 0, sizeof c);
  rv_params_default(&c.p);
  rv_model_build(&c.m, &c.p, NULL);
  c.t = rv_track_good();
  c.x[0] = c.p.lc / 2;
  c.x[1] = c.m.lc1;
  if (rv_prep_new(&c.pp, &c.m, 0, 50, 0, NULL) != RV_OK) return 1;
  eval_prepared(&c);                         /* build the grid once */
  if (argc > 2 && strcmp(argv[1], "--fig15") == 0) {
    int rc = fig15_alone(&c, argv[2], argc > 3 ? atoi(argv[3]) : 1);
    rv_prep_free(c.pp);
    return rc;
  }
  if (argc > 1 && strcmp(argv[1], "--one") == 0) {
    /* the core's part of one v:nmv{speed = 200, at = "middle"}, in us, for
    ** tests/bench/lua_overhead.lua */
    printf("%.3f\n", timeit(eval_one, &c, 20000) * 1e6);
    rv_prep_free(c.pp);
    return 0;
  }
  machine();

  tl = timeit(eval_prepared, &c, 2000);
  printf("RMS+NMV, 2 points, 200 km/h, prepared grid (%zu nodes):  %7.1f us\n",
         rv_prep_nodes(c.pp, 200), tl * 1e6);
  ts = timeit(eval_fresh, &c, 100);
  printf("RMS+NMV, 2 points, from a changed parameter:        %8.1f us\n", ts * 1e6);
  bench_general(&c, tl, ts);
  bench_montecarlo(&c);
  t = timeit(fig15, &c, 1);
  printf("Figure 15 surface (11 ktr x 191 speeds x 2 points):  %8.1f ms  (%.0f ns a node and speed)\n",
         t * 1e3, t / (11.0 * 191 * (double)rv_prep_nodes(c.pp, 200)) * 1e9);
  fig15_tracks(&c, t);
  fig15_speedup(&c);
  tl = timeit(solve_lu, &c, 20000);
  ts = timeit(solve_structured, &c, 20000);
  printf("one frequency, 7x7 complex LU (GSL), 1 input:       %8.3f us\n", tl * 1e6);
  printf("one frequency, structured solve, all 4 wheelsets:   %8.3f us  (%.1fx faster, 4x the work)\n",
         ts * 1e6, tl / ts);
  bench_solve_general(&c, ts);
  t = timeit(modes, &c, 200);
  printf("modes (14x14 eigenproblem + undamped):              %8.1f us\n", t * 1e6);
  t = timeit(spectrum, &c, 20);
  printf("PSD on 5001 frequencies:                            %8.1f us\n", t * 1e6);
  bench_sim(&c.m);
  rv_prep_free(c.pp);
  return c.sink == 12345.678;   /* keep the work observable */
}

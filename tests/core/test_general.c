/*
** test_general.c -- the general vehicle (railvib-model(7), GENERAL
** VEHICLE): bogies that differ, through every path.
*/
#include "test.h"

/* An asymmetric vehicle: every per-bogie value of the rear differs. */
static void asymmetric(rv_params *p) {
  rv_params_default(p);
  p->mb2 = 3650; p->Jb2 = 2300; p->ac2 = 8.7; p->ab2 = 1.4;
  p->kps2 = 1.3e6; p->cps2 = 15e3; p->kss2 = 0.7e6; p->css2 = 19e3;
  p->ktr2 = 15e6; p->ctr2 = 30e3; p->hb2 = 0.3;
}

static void grid_at(const rv_params *p, double kmh, size_t n, const double *x, double *rms,
                    double *nmv) {
  rv_model m;
  rv_prep *pp;
  rv_error e;
  rv_track t = rv_track_good();
  assert_int_equal(rv_model_build(&m, p, &e), RV_OK);
  assert_int_equal(rv_prep_new(&pp, &m, 0, 50, 0, &e), RV_OK);
  assert_int_equal(rv_prep_eval(pp, kmh, &t, n, x, rms, nmv, &e), RV_OK);
  rv_prep_free(pp);
}

/* Equal values given per bogie are the paper's vehicle, bit for bit: by
** name (mb2 = mb) as by the fields; a program setting only the front
** fields sets both. */
static void equal_bogies_are_the_paper(void **st) {
  rv_params p, q;
  rv_model a, b;
  rv_error e;
  const char *names[] = {"ac2", "mb2", "Jb2", "ab2", "kps2", "cps2", "kss2", "css2", "ktr2",
                         "ctr2", "hb2"};
  double x[3] = {13.2, 3.7, 22.7}, r1[3], n1[3], r2[3], n2[3];
  (void)st;
  rv_params_default(&p);
  q = p;
  for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
    double v;
    assert_int_equal(rv_param_get(&p, names[i] , &v, &e), RV_OK);
    assert_int_equal(rv_param_set(&q, names[i], v, &e), RV_OK);
  }
  assert_true(rv_params_symmetric(&q));
  assert_int_equal(rv_model_build(&a, &p, &e), RV_OK);
  assert_int_equal(rv_model_build(&b, &q, &e), RV_OK);
  assert_false(b.general);
  assert_memory_equal(a.K, b.K, sizeof a.K);
  assert_memory_equal(a.C, b.C, sizeof a.C);
  assert_memory_equal(a.M, b.M, sizeof a.M);
  grid_at(&p, 200, 3, x, r1, n1);
  grid_at(&q, 200, 3, x, r2, n2);
  assert_memory_equal(r1, r2, sizeof r1);
  assert_memory_equal(n1, n2, sizeof n1);
  /* the fields alone: ktr sets both bogies' rods while ktr2 is unset */
  p.ktr = 20e6;
  assert_int_equal(rv_model_build(&a, &p, &e), RV_OK);
  assert_true(a.bg[1].ktr == 20e6 && !a.general);
}

/* By name: mb sets both, mb1 the front alone (the rear keeps its value),
** mb2 the rear; ab2 is bounded by ac2. */
static void names_per_bogie(void **st) {
  rv_params p;
  rv_error e;
  double v[2];
  (void)st;
  rv_params_default(&p);
  assert_int_equal(rv_param_set(&p, "mb1", 3000, &e), RV_OK);
  assert_true(rv_param_pair(&p, "mb", v) && v[0] == 3000 && v[1] == 3200);
  assert_int_equal(rv_param_set(&p, "mb", 3500, &e), RV_OK);
  assert_true(rv_param_pair(&p, "mb", v) && v[0] == 3500 && v[1] == 3500);
  assert_int_equal(rv_param_set(&p, "ac2", 8, &e), RV_OK);
  assert_error(rv_param_set(&p, "ab2", 8.5, &e), RV_EINVAL, &e, "'ab2'", "0 < ab2 < ac2 = 8", NULL);
  assert_error(rv_param_set(&p, "ac2", 14, &e), RV_EINVAL, &e, "'ac2'", "lc/2", NULL);
  assert_error(rv_param_set(&p, "kss2", -1, &e), RV_EINVAL, &e, "'kss2'", NULL);
  assert_false(rv_param_pair(&p, "mc", v));
  {
    rv_model m;
    double x;
    assert_int_equal(rv_model_build(&m, &p, &e), RV_OK);
    assert_int_equal(rv_point_named(&m, "bogie2", &x, &e), RV_OK);
    assert_near(x, 13.2 + 8, 1e-12);
  }
}

/* The grid (panels, Filon weights, six lags when the wheelbases differ,
** an item's own point) against the direct LU solve at every frequency,
** summed finely. */
static void against_direct(const rv_params *pp, size_t np, const double *x) {
  rv_params p = *pp;
  rv_model m;
  rv_error e;
  rv_track t = rv_track_good();
  double rms[4], nmv[4], V = 200 / 3.6;
  const size_t N = 200000;
  double h = 2 * PI * 50 / (double)N;
  assert_int_equal(rv_model_build(&m, &p, &e), RV_OK);
  assert_true(m.general);
  grid_at(&p, 200, np, x, rms, nmv);
  for (size_t j = 0; j < np; j++) {
    double sr = 0, sn = 0;
    for (size_t k = 1; k <= N; k++) {     /* trapezoid; the integrand is 0 at 0 */
      double w = h * (double)k, G, a2, wt = k == N ? 0.5 : 1;
      double complex H;
      assert_int_equal(rv_frf_point(&m, w, V, x[j], &H, &e), RV_OK);
      assert_int_equal(rv_track_G(&t, w, V, &G, &e), RV_OK);
      a2 = G * creal(H * conj(H));
      sr += wt * a2;
      sn += wt * a2 * rv_filter_hab2(w);
    }
    assert_rel(rms[j], sqrt(sr * h / PI), 1e-6);
    assert_rel(nmv[j], 6 * RV_Z95 * sqrt(sn * h / PI), 1e-6);
  }
}

static void grid_against_direct(void **st) {
  rv_params p;
  double x[2] = {13.2, 22.7};
  (void)st;
  asymmetric(&p);
  against_direct(&p, 2, x);
}

/* Two items on an asymmetric vehicle: the carbody and an item's own. */
static void equipment(rv_params *p) {
  asymmetric(p);
  p->eq[0] = (rv_equip){13.2, 2500, 2500 * pow(2 * PI * 8, 2), 2 * 0.1 * 2500 * 2 * PI * 8};
  p->eq[1] = (rv_equip){5, 800, 2e6, 1e4};
}

static void equipment_against_direct(void **st) {
  rv_params p;
  double x[3] = {13.2, RV_POINT_EQUIP(1), RV_POINT_EQUIP(2)};
  (void)st;
  equipment(&p);
  against_direct(&p, 3, x);
}

/* An item on an ever stiffer spring is its mass added to the carbody: on
** the rigid carbody at the middle, mc + m exactly in the limit; the
** difference falls as 1/k. */
static void stiff_item_is_carbody_mass(void **st) {
  rv_params p, q;
  double x = 13.2, r0, n0, r[2], n[2];
  const double k[2] = {1e10, 1e12};
  (void)st;
  rv_params_default(&q);
  q.bending = 0;
  q.mc += 2500;
  grid_at(&q, 200, 1, &x, &r0, &n0);
  for (int i = 0; i < 2; i++) {
    rv_params_default(&p);
    p.bending = 0;
    p.eq[0] = (rv_equip){13.2, 2500, k[i], 1e4};
    grid_at(&p, 200, 1, &x, &r[i], &n[i]);
  }
  assert_rel(r[1], r0, 1e-7);
  assert_rel(n[1], n0, 2e-7);
  assert_rel((r[0] - r0) / (r[1] - r0), 100, 0.05);
  assert_rel((n[0] - n0) / (n[1] - n0), 100, 0.05);
}

/* An item's own mode is named for it; its point is "equipment1"; an item
** with no spring or outside the carbody is refused naming it. */
static void equipment_modes_and_names(void **st) {
  rv_params p;
  rv_model m;
  rv_modes ms;
  rv_error e;
  double x;
  int named = 0;
  (void)st;
  equipment(&p);
  assert_int_equal(rv_model_build(&m, &p, &e), RV_OK);
  assert_int_equal(m.n, 7 + 2);
  assert_string_equal(rv_coord_name(&m, RV_ZE(&m, 1)), "ze2");
  assert_int_equal(rv_modes_compute(&m, &ms, &e), RV_OK);
  for (int k = 0; k < ms.n; k++) named += strcmp(ms.mode[k].name, "equipment 2 bounce") == 0;
  assert_int_equal(named, 1);
  assert_int_equal(rv_point_named(&m, "equipment2", &x, &e), RV_OK);
  assert_true(x == RV_POINT_EQUIP(2));
  assert_error(rv_point_named(&m, "equipment3", &x, &e), RV_ENAME, &e, "no equipment item 3", NULL);
  assert_error(rv_param_set(&p, "eq2_x", 30, &e), RV_EINVAL, &e, "'eq2_x'", "26.4", NULL);
  assert_error(rv_param_set(&p, "eq2_k", 0, &e), RV_EINVAL, &e, "'eq2_k'", "equipment 2", NULL);
  assert_error(rv_param_set(&p, "eq2_m", -1, &e), RV_EINVAL, &e, "'eq2_m'", NULL);
}

/* The six-lag sums meet the four-lag ones as the wheelbases meet. */
static void six_lags_meet_four(void **st) {
  rv_params p, q;
  double x[2] = {13.2, 3.7}, r1[2], n1[2], r2[2], n2[2];
  (void)st;
  rv_params_default(&p);
  p.mb2 = 3650;
  q = p;
  q.ab2 = q.ab * (1 + 1e-11);
  grid_at(&p, 120, 2, x, r1, n1);
  grid_at(&q, 120, 2, x, r2, n2);
  for (int j = 0; j < 2; j++) {
    assert_rel(r2[j], r1[j], 1e-9);
    assert_rel(n2[j], n1[j], 1e-9);
    assert_true(r2[j] != r1[j]);          /* the other path, not the same numbers */
  }
}

/* Modes: the rear bogie's bounce moves with its own mass alone. */
static void modes_per_bogie(void **st) {
  rv_params p;
  rv_model m;
  rv_modes ms;
  rv_error e;
  double f1 = 0, f2 = 0;
  (void)st;
  rv_params_default(&p);
  p.rodcase = RV_CASE_NONE;
  p.mb2 = 4000;
  assert_int_equal(rv_model_build(&m, &p, &e), RV_OK);
  assert_int_equal(rv_modes_compute(&m, &ms, &e), RV_OK);
  for (int k = 0; k < ms.n; k++) {
    if (ms.mode[k].energy[RV_ZB1(&m)] > 0.9) f1 = ms.mode[k].f;
    if (ms.mode[k].energy[RV_ZB2(&m)] > 0.9) f2 = ms.mode[k].f;
  }
  /* nearly uncoupled bounces: sqrt of the mass ratio, within the coupling */
  assert_true(f1 > 0 && f2 > 0);
  assert_rel(f1 / f2, sqrt(4000.0 / 3200.0), 0.01);
}

/* A bushed rod: the grid against the direct solve (the bush's dynamic
** stiffness in both), the undamped case its series spring exactly, and a
** stiffer and stiffer bush the rigid rod, the difference falling as 1/kb. */
static void bushed_rods(void **st) {
  rv_params p, q;
  double x[2] = {13.2, 3.7}, r0[2], n0[2], r[2][2], n[2][2];
  const double kb[2] = {1e10, 1e12};
  (void)st;
  asymmetric(&p);
  p.kbush = 2e7;
  p.kbush2 = 5e7;
  against_direct(&p, 2, x);
  rv_params_default(&p);
  p.rodcase = RV_CASE_UNDAMPED;
  p.kbush = 2e7;
  q = p;
  q.kbush = 0;
  q.ktr = 2e7 * 1e7 / 3e7;
  grid_at(&p, 200, 2, x, r[0], n[0]);
  grid_at(&q, 200, 2, x, r0, n0);
  assert_rel(r[0][0], r0[0], 1e-13);
  assert_rel(n[0][1], n0[1], 1e-13);
  rv_params_default(&q);
  grid_at(&q, 200, 2, x, r0, n0);
  for (int i = 0; i < 2; i++) {
    rv_params_default(&p);
    p.kbush = kb[i];
    grid_at(&p, 200, 2, x, r[i], n[i]);
  }
  for (int j = 0; j < 2; j++) {
    assert_rel(r[1][j], r0[j], 1e-5);
    assert_rel(n[1][j], n0[j], 1e-5);
    assert_rel((r[0][j] - r0[j]) / (r[1][j] - r0[j]), 100, 0.01);
    assert_rel((n[0][j] - n0[j]) / (n[1][j] - n0[j]), 100, 0.01);
  }
}

/* The bushed rods' modes: the first-order system's, one per mass mode (the
** nodes' own relaxations are not modes of the masses), each pair of
** eigenvalues a root of det D(s) = 0 with the bush's dynamic stiffness. */
static void bushed_modes(void **st) {
  rv_params p;
  rv_model m;
  rv_modes ms;
  rv_error e;
  (void)st;
  rv_params_default(&p);
  p.kbush = 2e7;
  p.kbush2 = 4e7;
  assert_int_equal(rv_model_build(&m, &p, &e), RV_OK);
  assert_int_equal(m.nbush, 2);
  assert_int_equal(rv_modes_compute(&m, &ms, &e), RV_OK);
  assert_int_equal(ms.n, 7);
  for (int k = 0; k < ms.n; k++) {
    /* the shape solves D(s) phi = 0: the residual against D's scale */
    double complex s = ms.mode[k].s, kr[2], r[RV_NDOF_MAX] = {0};
    double big = 0, res = 0;
    for (int b = 0; b < 2; b++) {
      const rv_bogie *g = &m.bg[m.bushb[b]];
      kr[b] = 2 * g->kb * (g->ktr + s * g->ctr) / (g->kb + g->ktr + s * g->ctr);
    }
    for (int i = 0; i < m.n; i++)
      for (int j = 0; j < m.n; j++) {
        double complex d = m.K[i][j] + s * m.C[i][j] + (i == j ? s * s * m.M[i] : 0);
        for (int b = 0; b < 2; b++) d += kr[b] * m.rod[b][i] * m.rod[b][j];
        r[i] += d * ms.mode[k].shape[j];
        if (cabs(d) > big) big = cabs(d);
      }
    for (int i = 0; i < m.n; i++) res = fmax(res, cabs(r[i]));
    assert_true(res <= 1e-9 * big);
  }
}

/* The beam's own first mode given as a finite-element mode (its samples,
** frequency, modal mass and damping ratio): the paper's vehicle again, to
** 1e-6, through the spline's shape and slope. */
static void fe_beam_mode_is_the_beam(void **st) {
  rv_params p, q;
  rv_model m;
  rv_modes a, b;
  rv_error e;
  double x[3] = {13.2, 3.7, 25.0}, r0[3], n0[3], r1[3], n1[3], mmc, zc;
  (void)st;
  rv_params_default(&p);
  assert_int_equal(rv_model_build(&m, &p, &e), RV_OK);
  assert_int_equal(rv_param_get(&p, "mmc", &mmc, &e), RV_OK);
  assert_int_equal(rv_param_get(&p, "zeta_c", &zc, &e), RV_OK);
  q = p;
  q.fe.n = 1;
  q.fe.mode[0] = (rv_femode){.f = p.fc, .zeta = zc, .mass = mmc, .ns = RV_FE_MAXS};
  for (int i = 0; i < RV_FE_MAXS; i++) {
    double xi = p.lc * i / (RV_FE_MAXS - 1);
    q.fe.mode[0].x[i] = xi;
    q.fe.mode[0].X[i] = rv_model_X(&m, 1, xi);
  }
  grid_at(&p, 200, 3, x, r0, n0);
  grid_at(&q, 200, 3, x, r1, n1);
  for (int j = 0; j < 3; j++) {
    assert_rel(r1[j], r0[j], 1e-6);
    assert_rel(n1[j], n0[j], 1e-6);
  }
  assert_int_equal(rv_modes_compute(&m, &a, &e), RV_OK);
  assert_int_equal(rv_model_build(&m, &q, &e), RV_OK);
  assert_true(m.general);
  assert_int_equal(rv_modes_compute(&m, &b, &e), RV_OK);
  assert_int_equal(a.n, b.n);
  for (int k = 0; k < a.n; k++) {
    assert_rel(b.mode[k].f, a.mode[k].f, 1e-6);
    assert_string_equal(b.mode[k].name, a.mode[k].name);
  }
  /* bad modes are refused naming the mode and the field */
  q.fe.mode[0].x[5] = q.fe.mode[0].x[4];
  assert_error(rv_params_check(&q, &e), RV_EINVAL, &e, "modes[1].shape.x[6]", "ascending", NULL);
  q.fe.mode[0].x[5] = q.fe.mode[0].x[6] - 0.1;
  q.fe.mode[0].mass = 0;
  assert_error(rv_params_check(&q, &e), RV_EINVAL, &e, "modes[1].mass", NULL);
  q.fe.mode[0].mass = mmc;
  q.fe.mode[0].x[RV_FE_MAXS - 1] = 26;
  assert_error(rv_params_check(&q, &e), RV_EINVAL, &e, "modes[1].shape.x[64]", "lc = 26.4", NULL);
}

/* rv_fe_check_at says where it found a fault, for a file's reader to name
** the line: the mode, the field, the sample. */
static void fe_check_says_where(void **st) {
  rv_fe fe = {.n = 2};
  rv_fe_where w;
  rv_error e;
  (void)st;
  for (int k = 0; k < 2; k++) {
    fe.mode[k] = (rv_femode){.f = 8 + k, .zeta = 0.02, .mass = 1e4, .ns = 4,
                             .x = {0, 5, 10, 20}, .X = {1, 0, -1, 1}};
  }
  assert_int_equal(rv_fe_check_at(&fe, 20, &w, &e), RV_OK);
  assert_int_equal(w.field, RV_FE_NONE);
  fe.mode[1].zeta = 11;
  assert_error(rv_fe_check_at(&fe, 20, &w, &e), RV_EINVAL, &e, "modes[2].zeta", NULL);
  assert_true(w.field == RV_FE_ZETA && w.mode == 1);
  fe.mode[1].zeta = 0.02;
  fe.mode[1].x[2] = 4;
  assert_error(rv_fe_check_at(&fe, 20, &w, &e), RV_EINVAL, &e, "modes[2].shape.x[3]", NULL);
  assert_true(w.field == RV_FE_POS && w.mode == 1 && w.sample == 2);
  fe.mode[1].x[2] = 10;
  assert_error(rv_fe_check_at(&fe, 21, &w, &e), RV_EINVAL, &e, "modes[1].shape.x[4]", "lc = 21", NULL);
  assert_true(w.field == RV_FE_POS && w.mode == 0 && w.sample == 3);
  fe.mode[0].ns = 3;
  assert_error(rv_fe_check_at(&fe, 20, &w, &e), RV_EINVAL, &e, "modes[1].shape", "4 to", NULL);
  assert_true(w.field == RV_FE_SHAPE && w.mode == 0);
  fe.n = RV_NBEND_MAX + 1;
  assert_int_equal(rv_fe_check_at(&fe, 20, NULL, &e), RV_EINVAL);     /* where may be NULL */
  assert_int_equal(rv_fe_check_at(&fe, 20, &w, &e), RV_EINVAL);
  assert_int_equal(w.field, RV_FE_COUNT);
}

static const struct CMUnitTest tests[] = {
  cmocka_unit_test(equal_bogies_are_the_paper), cmocka_unit_test(names_per_bogie),
  cmocka_unit_test(grid_against_direct), cmocka_unit_test(six_lags_meet_four),
  cmocka_unit_test(modes_per_bogie), cmocka_unit_test(equipment_against_direct),
  cmocka_unit_test(stiff_item_is_carbody_mass), cmocka_unit_test(equipment_modes_and_names),
  cmocka_unit_test(bushed_rods), cmocka_unit_test(bushed_modes),
  cmocka_unit_test(fe_beam_mode_is_the_beam), cmocka_unit_test(fe_check_says_where),
};
const test_list general_tests = {tests, sizeof tests / sizeof tests[0]};

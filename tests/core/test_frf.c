/*
** test_frf.c -- the solves, limits, point FRFs and comfort filters.
*/
#include "test.h"

/* The structured solve of all four wheelsets, delayed and summed, against
** the whole system's LU over the band. */
static void agrees_with_lu(const rv_model *m) {
  rv_error e;
  for (double f = 0.05; f < 60; f *= 1.07) {
    double w = W(f), V = 160 / 3.6, tau[4];
    double complex Q[RV_NDOF_MAX], Qc[4 * RV_NCB_MAX];
    int nc = RV_NCB(m);
    assert_int_equal(rv_frf_solve(m, w, V, Q, &e), RV_OK);
    assert_int_equal(rv_frf_wheels(m, w, Qc, &e), RV_OK);
    rv_model_delays(m, V, tau);
    for (int i = 0; i < nc; i++) {
      double complex s = 0;
      double scale = 0;
      for (int j = 0; j < 4; j++) {
        s += Qc[j * nc + i] * cexp(I * w * tau[j]);
        scale += cabs(Qc[j * nc + i]);
      }
      assert_near(cabs(s - Q[i]), 0, 1e-10 * scale + 1e-300);
    }
  }
}

/* for every number of bending modes: the adjugate (one) and the small LU
** (none, several) against the whole system's LU */
static void structured_solve_agrees_with_lu(void **state) {
  rv_model m;
  (void)state;
  for (int nb = 0; nb <= RV_NBEND_MAX; nb++)
    for (int c = 0; c < RV_NCASES; c++) {
      ref_model_n(&m, (rv_case)c, 15e6, nb);
      agrees_with_lu(&m);
    }
}

/* The same for the general vehicle (railvib-model(7), GENERAL VEHICLE):
** bogies that differ (wheelbase too), items beside the bogies in the
** eliminated coordinates, bushed rods in D (damped: first order; undamped:
** their series spring in K; none: no rod). */
static void general_structured_solve_agrees_with_lu(void **state) {
  rv_model m;
  rv_params p;
  rv_error e;
  (void)state;
  for (int nb = 0; nb <= RV_NBEND_MAX; nb++)
    for (int c = 0; c < RV_NCASES; c++) {
      rv_params_default(&p);
      p.rodcase = (rv_case)c;
      p.bending = nb;
      p.mb2 = 3650; p.ac2 = 8.7; p.ab2 = 1.4; p.kps2 = 1.3e6; p.cps2 = 15e3;
      p.ktr2 = 15e6; p.ctr2 = 30e3; p.hb2 = 0.3;
      p.eq[0] = (rv_equip){13.2, 2500, 2500 * pow(W(8), 2), 2.5e4};
      p.eq[1] = (rv_equip){5, 800, 2e6, 1e4};
      p.kbush = 2e7;
      p.kbush2 = 5e7;
      assert_int_equal(rv_model_build(&m, &p, &e), RV_OK);
      assert_true(m.general && m.neq == 2);
      assert_int_equal(m.nbush, c == RV_CASE_DAMPED ? 2 : 0);
      agrees_with_lu(&m);
    }
}

static void static_limit_is_the_track(void **state) {
  rv_model m;
  rv_error e;
  double complex Q[RV_NDOF_MAX];
  (void)state;
  for (int nb = 0; nb <= RV_NBEND_MAX; nb++)
    for (int c = 0; c < RV_NCASES; c++) {
      ref_model_n(&m, (rv_case)c, 10e6, nb);
      assert_int_equal(rv_frf_solve(&m, 1e-6, 200 / 3.6, Q, &e), RV_OK);
      /* the whole vehicle lifted: zc = zb1 = zb2 = 1, the rest still */
      for (int i = 0; i < m.n; i++) {
        double want = i == RV_ZC || i == RV_ZB1(&m) || i == RV_ZB2(&m) ? 1 : 0;
        assert_near(cabs(Q[i] - want), 0, 1e-6);
      }
    }
}

static void acceleration_vanishes_at_zero_frequency(void **state) {
  rv_model m;
  rv_error e;
  double complex H;
  double prev = INFINITY;
  (void)state;
  ref_model(&m, RV_CASE_DAMPED, 10e6);
  for (double w = 1e-1; w > 1e-5; w /= 10) {
    assert_int_equal(rv_frf_point(&m, w, 200 / 3.6, 13.2, &H, &e), RV_OK);
    assert_true(cabs(H) < prev);
    assert_near(cabs(H), w * w, 1e-3 * w * w + 1e-12);  /* -w^2 * 1 */
    prev = cabs(H);
  }
}

static void point_frf_combines_the_carbody_coordinates(void **state) {
  rv_model m;
  rv_error e;
  double complex Hc[RV_NCB_MAX], H;
  double w = W(8), V = 200 / 3.6;
  (void)state;
  ref_model(&m, RV_CASE_DAMPED, 10e6);
  assert_int_equal(rv_frf_carbody(&m, w, V, Hc, &e), RV_OK);
  assert_int_equal(rv_frf_point(&m, w, V, m.lc1, &H, &e), RV_OK);
  assert_near(cabs(H - (Hc[0] + m.p.ac * Hc[1] + m.Xp[0][0] * Hc[2])), 0, 1e-12 * cabs(H));
  assert_int_equal(rv_frf_point(&m, w, V, m.p.lc / 2, &H, &e), RV_OK);
  assert_near(cabs(H - (Hc[0] + rv_model_X(&m, 1, m.p.lc / 2) * Hc[2])), 0, 1e-12 * cabs(H));
  assert_error(rv_frf_point(&m, w, V, 30, &H, &e), RV_EINVAL, &e, "30", NULL);
  /* three modes: the point sums them, w = zc + (lc/2 - x) thc + sum X_n Tn */
  ref_model_n(&m, RV_CASE_DAMPED, 10e6, 3);
  assert_int_equal(rv_frf_carbody(&m, w, V, Hc, &e), RV_OK);
  assert_int_equal(rv_frf_point(&m, w, V, 2.0, &H, &e), RV_OK);
  assert_near(cabs(H - (Hc[0] + (m.p.lc / 2 - 2.0) * Hc[1] + rv_model_X(&m, 1, 2.0) * Hc[2] +
                        rv_model_X(&m, 2, 2.0) * Hc[3] + rv_model_X(&m, 3, 2.0) * Hc[4])),
              0, 1e-12 * cabs(H));
}

static void comfort_filters(void **state) {
  (void)state;
  /* Wb tends to K = 0.4 at low frequency, Wa to 0; Wa ~ 1 in mid band */
  assert_near(cabs(rv_filter_hb(1e-6)), 0.4, 1e-6);
  assert_near(cabs(rv_filter_ha(1e-6)), 0, 1e-9);
  assert_near(cabs(rv_filter_ha(W(10))), 1, 0.01);
  /* Ha at its corners: |Ha| = Q1 at f1 and f2 for a second-order stage */
  assert_near(cabs(rv_filter_ha(W(0.4))), 0.71, 0.02);
  assert_near(cabs(rv_filter_hab(W(5)) - rv_filter_ha(W(5)) * rv_filter_hb(W(5))), 0, 1e-15);
  for (double f = 0.01; f < 400; f *= 1.37)
    assert_rel(rv_filter_hab2(W(f)), pow(cabs(rv_filter_hab(W(f))), 2), 1e-12);
  /* Wb's emphasis of 4-8 Hz over 1 Hz and its roll-off above 16 Hz */
  assert_true(cabs(rv_filter_hb(W(6))) > cabs(rv_filter_hb(W(1))));
  assert_true(cabs(rv_filter_hb(W(80))) < cabs(rv_filter_hb(W(16))));
  assert_string_equal(rv_comfort_scale(0.5), "very comfortable");
  assert_string_equal(rv_comfort_scale(1.5), "comfortable");
  assert_string_equal(rv_comfort_scale(3), "medium");
  assert_string_equal(rv_comfort_scale(4.5), "uncomfortable");
  assert_string_equal(rv_comfort_scale(7), "very uncomfortable");
  assert_string_equal(rv_comfort_scale(NAN), "invalid");
}

static void track_spectrum(void **state) {
  rv_track t = rv_track_good(), p;
  rv_error e;
  double V = 50;
  (void)state;
  assert_rel(rv_track_psd(&t, 0, V), 2.119e-7 / (V * 0.0206 * 0.0206), 1e-12);
  assert_int_equal(rv_track_named("poor", &p, &e), RV_OK);
  assert_rel(rv_track_psd(&p, 3, V) / rv_track_psd(&t, 3, V), 6.124 / 2.119, 1e-12);
  assert_error(rv_track_named("bumpy", &p, &e), RV_ENAME, &e, "\"good\", \"poor\"", "bumpy", NULL);
  p.A = -1;
  assert_error(rv_track_check(&p, &e), RV_EINVAL, &e, "A", "-1", NULL);
  p = t;
  p.Oc = NAN;
  assert_error(rv_track_check(&p, &e), RV_EINVAL, &e, "Oc", NULL);
}

static const struct CMUnitTest tests[] = {
  cmocka_unit_test(structured_solve_agrees_with_lu),
  cmocka_unit_test(general_structured_solve_agrees_with_lu),
  cmocka_unit_test(static_limit_is_the_track),
  cmocka_unit_test(acceleration_vanishes_at_zero_frequency),
  cmocka_unit_test(point_frf_combines_the_carbody_coordinates),
  cmocka_unit_test(comfort_filters),
  cmocka_unit_test(track_spectrum),
};
LIST(frf_tests, tests);

/*
** test_poles.c -- the poles that place a grid's panels (rv_poles.h) and
** the weighting's kept panels (rv_habtree.h), against what they stand in
** for: the full modes, and the weighting's test on each panel.
*/
#include <stdlib.h>
#include <stdio.h>
#include "test.h"
#include "rv_poles.h"
#include "rv_habtree.h"
#include "rv_comfort.h"

/* Every oscillating mode with a share of the carbody's energy is a pole,
** and every pole is such a mode: the same eigenvalues, to rounding. */
static void same_as_modes(const rv_params *p, const char *what) {
  rv_model m;
  rv_modes ms;
  rv_error e;
  double complex s[RV_POLES_MAX];
  int n, want = 0;
  assert_int_equal(rv_model_build(&m, p, &e), RV_OK);
  assert_int_equal(rv_modes_compute(&m, &ms, &e), RV_OK);
  assert_int_equal(rv_poles_body(&m, s, &n, &e), RV_OK);
  for (int k = 0; k < ms.n; k++) {
    double body = 0, best = INFINITY;
    for (int i = 0; i < RV_NCB(&m); i++) body += ms.mode[k].energy[i];
    if (!(cimag(ms.mode[k].s) > 0) || body < 1e-12) continue;
    want++;
    for (int j = 0; j < n; j++)
      if (cabs(s[j] - ms.mode[k].s) < best) best = cabs(s[j] - ms.mode[k].s);
    if (!(best <= 1e-9 * cabs(ms.mode[k].s)))
      fail_msg("%s: mode '%s' (%g Hz) is no pole (nearest %g away)", what, ms.mode[k].name,
               ms.mode[k].f, best);
  }
  if (n != want) fail_msg("%s: %d poles for %d modes that reach the carbody", what, n, want);
  for (int j = 1; j < n; j++) assert_true(cabs(s[j]) >= cabs(s[j - 1]));
}

static void poles_are_the_body_modes(void **state) {
  rv_params p;
  (void)state;
  for (int c = 0; c < 3; c++) {
    rv_params_default(&p);
    p.rodcase = (rv_case)c;
    same_as_modes(&p, rv_case_name((rv_case)c));
    p.bending = 3;
    same_as_modes(&p, "three bending modes");
  }
  /* bogies that differ, two items, bushed rods (first-order nodes) */
  rv_params_default(&p);
  p.mb2 = 3650; p.ac2 = 8.7; p.ab2 = 1.4; p.kps2 = 1.3e6; p.ktr2 = 15e6;
  p.eq[0] = (rv_equip){13.2, 2500, 2500 * 39.4784176 * 64, 2.5e4};
  p.eq[1] = (rv_equip){5, 800, 2e6, 1e4};
  p.kbush = 2e7; p.kbush2 = 5e7;
  same_as_modes(&p, "general vehicle");
  p.rodcase = RV_CASE_NONE;
  same_as_modes(&p, "general vehicle, no rod");
  /* a rigid carbody with a rod: the bogies' out-of-phase pitch leaves it
  ** still (share 3e-25), coupled as it is */
  rv_params_default(&p);
  p.bending = 0;
  same_as_modes(&p, "rigid carbody, damped rod");
  p.rodcase = RV_CASE_UNDAMPED;
  same_as_modes(&p, "rigid carbody, undamped rod");
  p.rodcase = RV_CASE_DAMPED;
  p.kbush = p.kbush2 = 2e7;
  same_as_modes(&p, "rigid carbody, bushed damped rods (first order)");
  /* two like items at one place: moving against each other, they leave
  ** the carbody still */
  rv_params_default(&p);
  p.eq[0] = p.eq[1] = (rv_equip){10, 500, 4935, 1e-8};
  same_as_modes(&p, "two like items at one place");
}

/* Two like items at one place are one item of both masses, springs and
** dampers to the carbody: their mode against each other (undamped here,
** and narrow as the band's rounding) shapes no panel. */
static void like_items_are_one(void **state) {
  rv_params p;
  rv_model m;
  rv_prep *pp;
  rv_error e;
  rv_track t = rv_track_good();
  double x = 13.2, r2, n2, r1, n1;
  size_t nodes2;
  (void)state;
  rv_params_default(&p);
  p.eq[0] = p.eq[1] = (rv_equip){10, 500, 4935, 1e-8};
  assert_int_equal(rv_model_build(&m, &p, &e), RV_OK);
  assert_int_equal(rv_prep_new(&pp, &m, 0, 500, 0, &e), RV_OK);
  assert_int_equal(rv_prep_eval(pp, 200, &t, 1, &x, &r2, &n2, &e), RV_OK);
  nodes2 = rv_prep_nodes(pp, 200);
  rv_prep_free(pp);
  rv_params_default(&p);
  p.eq[0] = (rv_equip){10, 1000, 9870, 2e-8};
  assert_int_equal(rv_model_build(&m, &p, &e), RV_OK);
  assert_int_equal(rv_prep_new(&pp, &m, 0, 500, 0, &e), RV_OK);
  assert_int_equal(rv_prep_eval(pp, 200, &t, 1, &x, &r1, &n1, &e), RV_OK);
  assert_rel(r2, r1, 1e-9);
  assert_rel(n2, n1, 1e-9);
  assert_int_equal(nodes2, rv_prep_nodes(pp, 200));
  rv_prep_free(pp);
}

/* Without a rod the bogies' pitch is no pole, with one it is. */
static void uncoupled_pitch_is_left_out(void **state) {
  rv_model a, b;
  rv_error e;
  double complex s[RV_POLES_MAX];
  int na, nb;
  (void)state;
  ref_model(&a, RV_CASE_NONE, 10e6);
  ref_model(&b, RV_CASE_DAMPED, 10e6);
  assert_int_equal(rv_poles_body(&a, s, &na, &e), RV_OK);
  assert_int_equal(rv_poles_body(&b, s, &nb, &e), RV_OK);
  assert_int_equal(na, 5);        /* carbody bounce, pitch, bending, two bogie bounces */
  assert_int_equal(nb, 7);
}

/* The kept leaves decide every panel as the weighting's own test does,
** down to 8 halvings of each base panel of two bands (0-50 Hz: 4 panels
** above the leaves, 0.5-80 Hz: 2). */
static void kept_panels_decide_as_the_test(void **state) {
  rv_filon fl;
  const double band[2][2] = {{0, 2 * PI * 50}, {2 * PI * 0.5, 2 * PI * 80}};
  (void)state;
  assert_int_equal(rv_filon_init(&fl), RV_OK);
  for (int k = 0; k < 2; k++) {
    double wa = band[k][0], wb = band[k][1], h0 = (wb - wa) / 8;
    const rv_habtree *t = rv_habtree_get(wa, wb, 8, 40, &fl);
    int above = 0;
    assert_non_null(t);
    assert_ptr_equal(rv_habtree_get(wa, wb, 8, 40, &fl), t);     /* kept */
    for (int b = 0; b < 8; b++)
      for (int d = 0; d <= 8; d++)
        for (int i = 0; i < 1 << d; i++) {
          double h = ldexp(h0, -d), a = wa + b * h0;
          int kept, direct;
          /* a as split() makes it: halving from the base panel's bound */
          for (int j = d - 1; j >= 0; j--)
            if (i >> j & 1) a += ldexp(h0, -(d - j));
          kept = rv_habtree_ok(t, &fl, a, h, d);
          direct = rv_habtree_ok(NULL, &fl, a, h, d);
          if (!kept) above++;
          /* at or below a leaf: resolved (the test cannot fail there on
          ** a smooth filter); above one: the test failed, or it would be
          ** a leaf */
          if (kept != direct)
            fail_msg("band %d: panel [%g, %g] depth %d: kept %d, its own test %d", k, a, a + h,
                     d, kept, direct);
        }
    assert_true(above >= 2);        /* the weighting asks for halvings of its own */
  }
}

/* A resonance too sharp for the node budget is named in the error, from
** the full modes the panels were not placed by. */
static void too_sharp_names_the_mode(void **state) {
  rv_params p;
  rv_model m;
  rv_prep *pp;
  rv_error e;
  rv_track t = rv_track_good();
  double x = 13.2, r, n;
  (void)state;
  rv_params_default(&p);
  p.cmc = 1e-3; p.css = 1e-3; p.cps = 1e-3; p.ctr = 1e-3;
  assert_int_equal(rv_model_build(&m, &p, &e), RV_OK);
  assert_int_equal(rv_prep_new(&pp, &m, 0, 50, 8, &e), RV_OK);
  assert_error(rv_prep_eval(pp, 200, &t, 1, &x, &r, &n, &e), RV_EINVAL, &e,
               "sharpest resonance, 'carbody bounce'", "too lightly damped", NULL);
  rv_prep_free(pp);
}

static const struct CMUnitTest tests[] = {
  cmocka_unit_test(poles_are_the_body_modes),
  cmocka_unit_test(uncoupled_pitch_is_left_out),
  cmocka_unit_test(like_items_are_one),
  cmocka_unit_test(kept_panels_decide_as_the_test),
  cmocka_unit_test(too_sharp_names_the_mode),
};
LIST(poles_tests, tests);

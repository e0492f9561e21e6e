// The built-in manoeuvres' steer for an articulated vehicle (src/sim/art_steer.c): the angle of
// the whole train's steady turn, so that a step steer reaches the lateral acceleration it asks.
// Closed form: in a small turn without losses the train's steady turn is 25.17's,
// a_y = V r_1 delta (ch_articulated_steady_state), so the angle is tau a_y / (V r_1).
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ch_test.h"
#include "chassis/articulated.h"
#include "chassis/simulate.h"
#include "chassis/tire.h"
#include "sim/art_model.h"
#include "sim/art_steer.h"
#include "sim/manoeuvre_internal.h"
#include "test_sim_articulated.h"

CH_TEST_SUITE(sim_articulated_steer);

static ch_sim_simulation* simulate(const ch_vehicle* v, const char* man, double speed,
                                   double duration) {
    ch_sim_simulate_opts o;
    ch_sim_simulate_opts_init(&o);
    o.manoeuvre = man;
    o.model = CH_SIM_ARTICULATED;
    o.speed = speed;
    o.duration = duration;
    ch_sim_simulation* s = NULL;
    ch_error err;
    CH_ASSERT_OK(ch_sim_simulate(v, &o, &s, &err), &err);
    return s;
}

static int has_event(const ch_sim_result* r, const char* kind) {
    for (int i = 0; i < r->n_events; i++)
        if (strcmp(r->events[i].kind, kind) == 0) return 1;
    return 0;
}

// ISO 7401's 4 m/s^2 on the truck at 100 km/h (the tractor's angle gave 6.5 m/s^2 and a
// jackknife) and on the caravan at 80 km/h (at 100 km/h it sways in the turn: below its
// straight-running snaking speed of 35 m/s, above the turn's)
Test(sim_articulated_steer, the_step_steer_reaches_its_lateral_acceleration, .timeout = 120) {
    static const struct {
        const char* name;
        double speed, duration;
    } cases[] = {{"truck", 100 / 3.6, NAN}, {"saloon-caravan", 80 / 3.6, 20.0}};
    for (int i = 0; i < 2; i++) {
        ch_vehicle* v = ch_test_vehicle(cases[i].name, NULL, 0);
        ch_sim_simulation* s = simulate(v, "step-steer", cases[i].speed, cases[i].duration);
        cr_assert(s->has_metrics, "%s: metrics", cases[i].name);
        double ay = s->metrics.m.step.steady_lateral_acc_mps2;
        cr_log_info("%s: steady a_y %.4f m/s^2", cases[i].name, ay);
        cr_expect_lt(fabs(ay - 4.0), 0.04, "%s: a_y %g m/s^2", cases[i].name, ay);
        cr_expect(!has_event(&s->run, "jackknife"), "%s", cases[i].name);
        ch_sim_simulation_free(s);
        ch_vehicle_free(v);
    }
}

// the motor unit's angle (ch. 25) for the other models: the 14-DOF run of the truck's tractor
// alone keeps its step's angle; the train's differs
Test(sim_articulated_steer, the_train_flag_only_changes_an_articulated_vehicle) {
    ch_vehicle* v = ch_test_vehicle("truck", NULL, 0);
    ch_sim_manoeuvre_params p;
    ch_sim_manoeuvre_params_init(&p);
    ch_sim_manoeuvre *motor = NULL, *train = NULL, *car = NULL, *car_train = NULL;
    ch_error err;
    CH_ASSERT_OK(ch_sim_manoeuvre_builtin("step-steer", v, &p, &motor, &err), &err);
    p.train = 1;
    CH_ASSERT_OK(ch_sim_manoeuvre_builtin("step-steer", v, &p, &train, &err), &err);
    double sw;
    CH_ASSERT_OK(sim_vehicle_steady_steer(v, motor->speed, 4.0, &sw, NULL, &err), &err);
    cr_expect_float_eq(motor->amplitude, sw, 1e-12);
    CH_ASSERT_OK(sim_train_steady_steer(v, train->speed, 4.0, &sw, NULL, &err), &err);
    cr_expect_float_eq(train->amplitude, sw, 1e-12);
    cr_expect_gt(fabs(train->amplitude / motor->amplitude - 1.0), 0.05, "the train's: %g, %g",
                 train->amplitude, motor->amplitude);
    ch_vehicle* c = ch_test_vehicle("saloon-a", NULL, 0);
    CH_ASSERT_OK(ch_sim_manoeuvre_builtin("step-steer", c, &p, &car_train, &err), &err);
    p.train = NAN;
    CH_ASSERT_OK(ch_sim_manoeuvre_builtin("step-steer", c, &p, &car, &err), &err);
    cr_expect_eq(car->amplitude, car_train->amplitude, "one unit: the flag changes nothing");
    ch_sim_manoeuvre_free(motor);
    ch_sim_manoeuvre_free(train);
    ch_sim_manoeuvre_free(car);
    ch_sim_manoeuvre_free(car_train);
    ch_vehicle_free(c);
    ch_vehicle_free(v);
}

// the aligning moment of a linear tire, M_z = t_p C alpha = -t_p F_y, is its lateral force
// acting t_p (the pneumatic trail) behind the contact: 25.17 with each axle moved back by its
// tire's trail at its load has them
static void with_aligning_moments(const ch_vehicle* v, ch_articulated* am) {
    ch_sim_model* m = sim_art_build(v, 0, 0);
    const art_model* a = m->impl;
    ch_error err;
    for (int w = 0; w < a->n_wheels; w += 2) {
        ch_tire_linear_props lp;
        CH_ASSERT_OK(ch_tire_linear_props_at(a->wh[w].tire, a->wh[w].load / a->wh[w].n_tires,
                                             0.0, &lp, &err), &err);
        am->units[a->wh[w].unit].axles[a->wh[w].axle].x -= lp.pneumatic_trail;
    }
    ch_sim_model_free(m);
}

// a vehicle without losses (as sim_art_lossless) nor the motor unit's elastic steer (25.13),
// which the non-linear tires do not have
static ch_vehicle* rigid_steer(const char* name) {
    ch_vehicle* v0 = ch_test_vehicle(name, NULL, 0);
    static char buf[96][64];
    const char* sets[96];
    int n = 0;
    snprintf(buf[n], 64, "environment.air_density=0");
    sets[n] = buf[n], n++;
    static const char* const zero[] = {"tire.f0", "tire.K", "steering_compliance",
                                       "compliance_steer", "roll_steer"};
    for (int k = 0; k < v0->n_units; k++)
        for (int j = 0; j < v0->units[k].n_axles; j++)
            for (int f = 0; f < (k == 0 ? 5 : 2); f++) {
                if (k == 0) snprintf(buf[n], 64, "axles[%d].%s=0", j, zero[f]);
                else snprintf(buf[n], 64, "trailers[%d].axles[%d].%s=0", k - 1, j, zero[f]);
                sets[n] = buf[n], n++;
            }
    ch_vehicle_free(v0);
    return ch_test_vehicle(name, sets, n);
}

// the angle and the path follower's gradient against 25.17 without losses (a_y = V r_1 delta;
// K = delta / a_y - l / V^2): exactly at a vanishing a_y (25.17 as it is), near it at a small
// one (25.17 with the aligning moments); the mirror
Test(sim_articulated_steer, a_small_turn_is_that_of_25_17) {
    static const char* const names[] = {"truck", "saloon-caravan"};
    for (int i = 0; i < 2; i++) {
        ch_vehicle* v = rigid_steer(names[i]);
        ch_error err;
        double speed = 20.0, ay = 0.5, sw, k, sw_r;
        ch_articulated am;
        CH_ASSERT_OK(ch_articulated_from_vehicle(v, 0, &am, &err), &err);
        with_aligning_moments(v, &am);
        ch_articulated_steady st;
        CH_ASSERT_OK(ch_articulated_steady_state(&am, speed, &st, &err), &err);
        double tau = sim_vehicle_steering_ratio(v, NULL), l = v->units[0].wheelbase;
        double want = tau * ay / (speed * st.r1);
        // below LINEAR_AY the linear train's own angle and gradient, exactly
        ch_articulated_steady st0;
        CH_ASSERT_OK(ch_articulated_from_vehicle(v, 0, &am, &err), &err);
        CH_ASSERT_OK(ch_articulated_steady_state(&am, speed, &st0, &err), &err);
        CH_ASSERT_OK(sim_train_steady_steer(v, speed, 0.01, &sw, &k, &err), &err);
        cr_expect_float_eq(sw, tau * 0.01 / (speed * st0.r1), 1e-12 * fabs(sw), "%s", names[i]);
        cr_expect_float_eq(k, 1.0 / (speed * st0.r1) - l / (speed * speed), 1e-15, "%s", names[i]);
        // above it the non-linear model's: near the linear one at a small a_y (the tires'
        // curvature, the roll and the load transfers make the rest)
        CH_ASSERT_OK(sim_train_steady_steer(v, speed, ay, &sw, &k, &err), &err);
        CH_ASSERT_OK(sim_train_steady_steer(v, speed, -ay, &sw_r, NULL, &err), &err);
        cr_log_info("%s: %.6g rad, 25.17 %.6g rad", names[i], sw, want);
        cr_expect_lt(fabs(sw / want - 1.0), 0.015, "%s: %g against %g", names[i], sw, want);
        cr_expect_lt(fabs(sw + sw_r), 1e-6 * fabs(sw), "%s: mirror %g, %g", names[i], sw, sw_r);
        cr_expect_float_eq(k, sw / tau / ay - l / (speed * speed), 1e-12, "%s", names[i]);
        ch_vehicle_free(v);
    }
}

// a turn the train cannot hold steadily is refused naming the key, as the motor unit's
Test(sim_articulated_steer, beyond_the_limit_is_refused) {
    ch_vehicle* v = ch_test_vehicle("truck", NULL, 0);
    ch_error err;
    double sw;
    cr_expect_eq(sim_train_steady_steer(v, 25.0, 12.0, &sw, NULL, &err), CH_E_INVALID_INPUT);
    cr_expect_str_eq(err.key, "target_lateral_acc");
    cr_expect_eq(sim_train_steady_steer(v, 0.0, 1.0, &sw, NULL, &err), CH_E_INVALID_ARG);
    ch_vehicle_free(v);
}

// with the motor unit's elastic steer (25.12-25.13: roll steer, compliance steer, the
// steering's compliance to the kingpins' moment) a small turn of the non-linear model is
// 25.17's with the elastic steer in the axles' stiffness (ch_articulated_from_vehicle) and the
// aligning moments as above
Test(sim_articulated_steer, the_elastic_steer_is_that_of_25_13) {
    static const char* const names[] = {"truck", "saloon-caravan"};
    for (int i = 0; i < 2; i++) {
        ch_vehicle* v = sim_art_lossless(names[i]);
        ch_error err;
        double speed = 20.0, ay = 0.5, sw;
        ch_articulated am;
        CH_ASSERT_OK(ch_articulated_from_vehicle(v, 0, &am, &err), &err);
        with_aligning_moments(v, &am);
        ch_articulated_steady st;
        CH_ASSERT_OK(ch_articulated_steady_state(&am, speed, &st, &err), &err);
        double want = sim_vehicle_steering_ratio(v, NULL) * ay / (speed * st.r1);
        CH_ASSERT_OK(sim_train_steady_steer(v, speed, ay, &sw, NULL, &err), &err);
        cr_expect_lt(fabs(sw / want - 1.0), 0.015, "%s: %g against %g", names[i], sw, want);
        ch_vehicle_free(v);
    }
}

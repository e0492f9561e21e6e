// The aerodynamic forces on the articulated model (G&M 21.1; src/sim/art_aero.c): the motor
// unit's side force in a crosswind against 1/2 rho V_r^2 S (Cy),beta beta through the train's
// momentum, its mirror, and the crosswind manoeuvre acting on the train.
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ch_test.h"
#include "chassis/simulate.h"
#include "sim/art_model.h"
#include "test_sim_articulated.h"

CH_TEST_SUITE(sim_articulated_aero);

// the lateral momentum's rate of the train sum_k m_k a_G,k . e_Y, at a straight state (no
// yaw rate, no roll: the bias terms vanish): sum_k m_k (sum_s P_ks,Y w_s' - h_r,k phi_k'')
static double lateral_momentum_rate(const ch_sim_model* m, const art_eval* e) {
    const art_model* a = m->impl;
    double sum = 0.0;
    for (int j = 0; j < a->n_units; j++) {
        double acc = -a->un[j].h_roll * e->wdot[art_q_phi(a, j)];
        for (int s = 0; s < a->nw; s++) acc += e->kin.pv[j][s][1] * e->wdot[s];
        sum += a->un[j].mass * acc;
    }
    return sum;
}

// straight running at 25 m/s into a 15 m/s wind from the left (pi/2) or the right: the tires
// give no lateral force at zero slip (linear), so the train's lateral momentum changes by the
// aerodynamic side force alone, F_y = 1/2 rho V_r^2 S (Cy),beta beta, tan beta = 15 / 25
Test(sim_articulated_aero, the_side_force_of_a_crosswind) {
    static const char* const names[] = {"truck", "saloon-caravan"};
    for (int i = 0; i < 2; i++) {
        ch_vehicle* v = ch_test_vehicle(names[i], NULL, 0);
        ch_sim_model* m = sim_art_build(v, 1, 1);
        const art_model* a = m->impl;
        const ch_aero* ae = &v->units[0].aero;
        double speed = 25.0, ws = 15.0, y[CH_SIM_MAX_STATES], rate[2];
        ch_error err;
        for (int side = 0; side < 2; side++) {
            ch_sim_controls u;
            ch_sim_controls_init(&u);
            u.wind_speed = ws;
            u.wind_angle = side ? -CH_PI / 2 : CH_PI / 2;
            CH_ASSERT_OK(ch_sim_model_initial(m, speed, &u, y, &err), &err);
            art_eval e;
            art_eval_at(m, y, &u, &e);
            for (int w = 0; w < a->n_wheels; w++)
                cr_assert_eq(e.fy[w], 0.0, "%s: no slip, no lateral force", names[i]);
            rate[side] = lateral_momentum_rate(m, &e);
        }
        double beta = atan2(ws, speed), v2 = speed * speed + ws * ws;
        double want = 0.5 * v->environment.air_density * v2 * ae->frontal_area * ae->cy_beta * beta;
        cr_log_info("%s: %.6g N, 21.1 %.6g N", names[i], rate[0], want);
        cr_expect(want < -100.0, "%s: pushed away from the wind (%g N)", names[i], want);
        cr_expect_lt(fabs(rate[0] / want - 1.0), 1e-9, "%s: %g against %g N", names[i],
                     rate[0], want);
        cr_expect_lt(fabs(rate[1] + rate[0]), 1e-9 * fabs(want), "%s: mirror %g, %g", names[i],
                     rate[0], rate[1]);
        ch_sim_model_free(m);
        ch_vehicle_free(v);
    }
}

// ISO 12021's gust from the left pushes the whole train to the right and yaws it (the motor
// unit's side force ahead of its centre of mass on these data), where it went straight before
Test(sim_articulated_aero, the_crosswind_manoeuvre_acts_on_the_train, .timeout = 60) {
    ch_vehicle* v = ch_test_vehicle("truck", NULL, 0);
    ch_sim_simulate_opts o;
    ch_sim_simulate_opts_init(&o);
    o.manoeuvre = "crosswind";
    o.model = CH_SIM_ARTICULATED;
    ch_sim_simulation* s = NULL;
    ch_error err;
    CH_ASSERT_OK(ch_sim_simulate(v, &o, &s, &err), &err);
    cr_assert(s->has_metrics);
    const ch_sim_crosswind_metrics* c = &s->metrics.m.crosswind;
    cr_expect_lt(c->lateral_deviation_m, -0.5, "%g m", c->lateral_deviation_m);
    cr_expect_lt(c->max_lateral_acc_mps2, -0.5, "%g m/s^2", c->max_lateral_acc_mps2);
    ch_sim_simulation_free(s);
    ch_vehicle_free(v);
}

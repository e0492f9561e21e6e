// The wheel spins of the articulated model (G&M 23.4, 24.1-24.2; src/sim/art_wheels.c):
// closed forms of a free-rolling and a braked wheel, the train's deceleration against its
// brake forces, the installed brake distribution against the brake analysis's (src/brake,
// ch_brake_articulated) and the stop it gives, wheel lock on the whole train.
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ch_test.h"
#include "chassis/brake.h"
#include "chassis/sim_manoeuvre.h"
#include "chassis/simulate.h"
#include "sim/art_model.h"
#include "test_sim_articulated.h"

CH_TEST_SUITE(sim_articulated_spin);

// without losses a coasting train's wheels roll at V / R_e: no slip, no force
Test(sim_articulated_spin, a_free_rolling_wheel_spins_at_v_over_r) {
    static const char* const names[] = {"truck", "saloon-caravan"};
    for (int i = 0; i < 2; i++) {
        ch_vehicle* v = sim_art_lossless(names[i]);
        ch_sim_model* m = sim_art_build(v, 0, 1);
        const art_model* a = m->impl;
        ch_sim_controls u;
        ch_sim_controls_init(&u);
        u.longitudinal_force = 0.0;
        ch_sim_result res;
        sim_art_run(m, 25.0, &u, 2.0, &res);
        const ch_sim_signals* s = &res.rec[res.n - 1];
        for (int w = 0; w < a->n_wheels; w++) {
            double want = s->u / a->wh[w].radius;
            cr_expect_lt(fabs(s->omega[w] / want - 1.0), 1e-9, "%s %s: %.12g against %.12g",
                         names[i], a->wheel_names[w], s->omega[w], want);
            cr_expect_lt(fabs(s->fx[w]), 1e-6, "%s %s: %g N", names[i], a->wheel_names[w],
                         s->fx[w]);
        }
        ch_sim_result_free(&res);
        ch_sim_model_free(m);
        ch_vehicle_free(v);
    }
}

// with rolling resistance an undriven, unbraked wheel is pushed by the road: J omega' =
// -F_x R_e - f F_z R_e, so F_x = -f F_z - J omega' / R_e at every instant (23.4), and its
// spin stays a little below V / R_e (kappa < 0)
Test(sim_articulated_spin, an_undriven_wheel_balances_its_rolling_resistance) {
    ch_vehicle* v = ch_test_vehicle("truck", NULL, 0);
    ch_sim_model* m = sim_art_build(v, 0, 1);
    const art_model* a = m->impl;
    ch_sim_controls u;
    ch_sim_controls_init(&u);
    u.longitudinal_force = 0.0;
    ch_sim_result res;
    sim_art_run(m, 25.0, &u, 3.0, &res);
    double y[CH_SIM_MAX_STATES];
    memcpy(y, res.final_state, sizeof y);
    art_eval e;
    art_eval_at(m, y, &u, &e);
    for (int w = 0; w < a->n_wheels; w++) {
        const art_wheel* wh = &a->wh[w];
        if (wh->unit == 0 && wh->axle == 1) continue; // the driven axle: its engine
        double f = wh->f0 + wh->k_roll * e.vxw[w] * e.vxw[w];
        double want = -f * e.fz[w] - wh->jw * e.f[a->i_om + w] / wh->radius;
        cr_expect_lt(fabs(e.fx[w] - want), 1e-9 * fabs(want), "%s: %.10g against %.10g N",
                     a->wheel_names[w], e.fx[w], want);
        cr_expect_lt(e.kappa[w], 0.0, "%s", a->wheel_names[w]);
        cr_expect_lt(y[a->i_om + w] * wh->radius, e.vxw[w], "%s", a->wheel_names[w]);
    }
    ch_sim_result_free(&res);
    ch_sim_model_free(m);
    ch_vehicle_free(v);
}

// the whole train decelerates by its brake forces over its mass and the wheels' rotating
// masses: (M + sum J / R_e^2) a_x = -sum T_b / R_e (23.4 summed, no losses; a light pedal,
// no wheel near its limit; the commanded force's brake shares, without the engine)
Test(sim_articulated_spin, a_braked_train_decelerates_by_its_brake_forces) {
    static const char* const names[] = {"truck", "saloon-caravan"};
    for (int i = 0; i < 2; i++) {
        ch_vehicle* v = sim_art_lossless(names[i]);
        ch_sim_model* m = sim_art_build(v, 0, 1);
        const art_model* a = m->impl;
        ch_sim_controls u;
        ch_sim_controls_init(&u);
        u.longitudinal_force = -0.15 * a->mass * a->gravity;
        u.gear = sim_driveline_gear_for_speed(&a->dl, 25.0); // the engine's inertia in gear
        ch_sim_result res;
        sim_art_run(m, 25.0, &u, 2.0, &res);
        double y[CH_SIM_MAX_STATES];
        memcpy(y, res.final_state, sizeof y);
        art_eval e;
        art_eval_at(m, y, &u, &e);
        double force = 0.0, m_eff = a->mass;
        for (int w = 0; w < a->n_wheels; w++) {
            force -= e.brake_torque[w] / a->wh[w].radius;
            m_eff += (a->wh[w].jw + e.j_drive[w]) / (a->wh[w].radius * a->wh[w].radius);
        }
        cr_expect_lt(fabs(force - u.longitudinal_force), 1e-9 * fabs(force), "%s", names[i]);
        double ax = e.wdot[0] - y[a->nw + 1] * y[a->nw + 2];
        cr_log_info("%s: a_x %.6g, closed form %.6g m/s^2", names[i], ax, force / m_eff);
        cr_expect_lt(fabs(ax / (force / m_eff) - 1.0), 2e-3, "%s: %g against %g", names[i], ax,
                     force / m_eff);
        ch_sim_result_free(&res);
        ch_sim_model_free(m);
        ch_vehicle_free(v);
    }
}

// brake-straight at pedal `pedal` through the manoeuvre's driver, from 100 km/h, for duration
static void brake_run(const ch_sim_model* m, const ch_vehicle* v, double pedal, double duration,
                      ch_sim_manoeuvre** man, ch_sim_result* res) {
    ch_sim_manoeuvre_params p;
    ch_sim_manoeuvre_params_init(&p);
    p.brake_pedal = pedal;
    p.duration = duration;
    ch_error err;
    CH_ASSERT_OK(ch_sim_manoeuvre_builtin("brake-straight", v, &p, man, &err), &err);
    ch_sim_driver drv;
    CH_ASSERT_OK(ch_sim_driver_init(&drv, *man, m, &err), &err);
    ch_sim_controls u;
    ch_sim_controls_init(&u);
    ch_sim_motion m0 = {.speed = (*man)->speed, .u = (*man)->speed};
    ch_sim_driver_step(&drv, &m0, &u);
    double y0[CH_SIM_MAX_STATES];
    CH_ASSERT_OK(ch_sim_model_initial(m, (*man)->speed, &u, y0, &err), &err);
    CH_ASSERT_OK(ch_sim_driver_init(&drv, *man, m, &err), &err);
    ch_sim_run_opts ro;
    ch_sim_run_opts_init(&ro);
    ro.duration = (*man)->duration;
    ro.driver = ch_sim_driver_step;
    ro.driver_user = &drv;
    ro.stop_at_rest = 1;
    CH_ASSERT_OK(ch_sim_run(m, y0, &u, &ro, res, &err), &err);
}

static int count_events(const ch_sim_result* r, const char* kind) {
    int n = 0;
    for (int i = 0; i < r->n_events; i++) n += strcmp(r->events[i].kind, kind) == 0;
    return n;
}

// the installed distribution of the whole train against the brake analysis's (24.2 for each
// unit joined at the hitch, ch_brake_articulated): at the line pressure of a light pedal the
// truck's axles brake with the analysis's forces at the z they sum to; the stop from 100 km/h
// without lock is the analysis's V^2 / (2 z g) after the pedal's application within 1 %
// without rolling resistance and drag (the model has besides the rotating masses and the
// engine's drag; with the resistances the truck stops 5.5 % shorter)
// the brake forces of the model's stations summed per axle at pedal p (a straight run at 20 m/s)
static double axle_forces(const ch_sim_model* m, double pedal, double* axle_force) {
    const art_model* a = m->impl;
    ch_sim_controls u;
    ch_sim_controls_init(&u);
    u.brake_pedal = pedal;
    double y[CH_SIM_MAX_STATES] = {0}, total = 0.0;
    ch_error err;
    CH_ASSERT_OK(ch_sim_model_initial(m, 20.0, &u, y, &err), &err);
    art_eval e;
    art_eval_at(m, y, &u, &e);
    for (int k = 0; k < a->n_wheels / 2; k++) axle_force[k] = 0.0;
    for (int w = 0; w < a->n_wheels; w++) {
        axle_force[w / 2] += e.brake_torque[w] / a->wh[w].radius;
        total += e.brake_torque[w] / a->wh[w].radius;
    }
    return total / (a->mass * a->gravity);
}

Test(sim_articulated_spin, the_train_brakes_as_the_brake_analysis, .timeout = 60) {
    ch_vehicle* v = sim_art_lossless("truck");
    ch_sim_model* m = sim_art_build(v, 0, 1);
    const art_model* a = m->impl;
    ch_error err;
    // the unladen truck's installed brakes at 8.5 bar give 4.6 g: the pedal of z = 0.25, the
    // line pressure linear in the pedal (no valve)
    double axle_force[CH_BRAKE_ART_AXLES], axle_full[CH_BRAKE_ART_AXLES];
    double z_full = axle_forces(m, 1.0, axle_full), pedal = 0.25 / z_full;
    double z = axle_forces(m, pedal, axle_force);
    cr_expect_lt(fabs(z - 0.25), 1e-12, "z %g", z);
    ch_brake_art_point bp;
    CH_ASSERT_OK(ch_brake_articulated(v, 0, z, &bp, &err), &err);
    cr_assert_eq(bp.n_axles, a->n_wheels / 2);
    for (int k = 0; k < bp.n_axles; k++)
        cr_expect_lt(fabs(axle_force[k] / bp.fx[k] - 1.0), 1e-6, "axle %d: %g N against %g N",
                     k + 1, axle_force[k], bp.fx[k]);
    ch_sim_manoeuvre* man = NULL;
    ch_sim_result res;
    brake_run(m, v, pedal, 30.0, &man, &res); // past the stop at 0.25 g
    cr_expect_eq(count_events(&res, "wheel-lock"), 0, "a light pedal locks no wheel");
    cr_expect_eq(count_events(&res, "stop"), 1, "it stops");
    double t0 = 0.505, x0 = NAN, v0 = NAN; // the pedal's middle
    for (int i = 0; i < res.n && isnan(x0); i++)
        if (res.rec[i].t >= t0) x0 = res.rec[i].X, v0 = res.rec[i].u;
    double d = res.rec[res.n - 1].X - x0, want = v0 * v0 / (2.0 * z * a->gravity);
    cr_log_info("z %.4f: stop %.3f m after the pedal, analysis %.3f m", z, d, want);
    cr_expect_lt(fabs(d / want - 1.0), 0.01, "%g m against %g m", d, want);
    ch_sim_result_free(&res);
    ch_sim_manoeuvre_free(man);
    ch_sim_model_free(m);
    ch_vehicle_free(v);
}

// a full pedal on the unladen truck locks its wheels within a second: the events as the 14-DOF
// model raises them, each wheel named
Test(sim_articulated_spin, a_full_pedal_locks_the_unladen_truck, .timeout = 60) {
    ch_vehicle* v = ch_test_vehicle("truck", NULL, 0);
    ch_sim_model* m = sim_art_build(v, 0, 1);
    ch_sim_manoeuvre* man = NULL;
    ch_sim_result res;
    brake_run(m, v, 1.0, 1.5, &man, &res); // the pedal at 0.5 s
    int trailer = 0, tractor = 0;
    for (int i = 0; i < res.n_events; i++)
        if (strcmp(res.events[i].kind, "wheel-lock") == 0) {
            trailer |= res.events[i].detail[0] >= '3' && res.events[i].detail[0] <= '5';
            tractor |= res.events[i].detail[0] == 'F' || res.events[i].detail[0] == 'R';
        }
    cr_expect(trailer && tractor, "both units lock (%d events)", res.n_events);
    ch_sim_result_free(&res);
    ch_sim_manoeuvre_free(man);
    ch_sim_model_free(m);
    ch_vehicle_free(v);
}

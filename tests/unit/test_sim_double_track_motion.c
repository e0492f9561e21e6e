// The double-track models in motion: energy conservation of the undamped vertical motion,
// left/right mirror symmetry, straight running, every built-in vehicle, no allocation.
#include <math.h>
#include <string.h>

#include "ch_test.h"
#include "sim_dt_test.h"
#include "chassis/chassis.h"
#include "chassis/sim.h"
#include "sim/dt_internal.h"
#include "sim_dt_energy.h"

CH_TEST_SUITE(sim_double_track_motion);

// without damping, tire damping and tire horizontal forces a bounce-pitch-roll motion keeps
// its energy: drift below 1e-6 of the motion's energy over 10 s (rk4, 0.2 ms)
Test(sim_double_track_motion, energy_is_conserved) {
    ch_vehicle* v = dt_test_vehicle("saloon-a");
    ch_sim_model* m = dt_test_model(v, CH_SIM_10DOF, 1);
    dt_model* d = (dt_model*)m->impl;
    d->no_damping = d->no_horizontal = 1;
    double y[CH_SIM_MAX_STATES];
    cr_assert_eq(ch_sim_model_initial(m, 0.0, NULL, y, NULL), CH_OK);
    double e_static = dt_test_energy(m, y);
    y[DT_Z] += 0.02, y[DT_PHI] += 0.01, y[DT_THETA] -= 0.008, y[DT_P] = 0.05;
    y[d->izd] = 0.1;
    ch_sim_result res;
    double motion, drift = dt_test_energy_drift(m, y, e_static, dt_test_energy, &res, &motion);
    cr_expect(fabs(drift) < 1e-6 * motion, "drift %g J of %g J", drift, motion);
    // and it moved: the final state is not the initial one
    cr_expect(fabs(res.final_state[DT_Z] - y[DT_Z]) + fabs(res.final_state[DT_PHI] - y[DT_PHI]) > 1e-4);
    ch_sim_result_free(&res);
    ch_sim_model_free(m);
    ch_vehicle_free(v);
}

static void run(const ch_sim_model* m, double speed, const ch_sim_controls* u, double dt,
                double duration, ch_sim_result* res) {
    double y[CH_SIM_MAX_STATES];
    cr_assert_eq(ch_sim_model_initial(m, speed, u, y, NULL), CH_OK);
    ch_sim_run_opts o;
    ch_sim_run_opts_init(&o);
    o.dt = dt;
    o.duration = duration;
    o.record_every = 10;
    ch_error e;
    char buf[512];
    ch_status st = ch_sim_run(m, y, u, &o, res, &e);
    cr_assert_eq(st, CH_OK, "%s", ch_error_format(&e, buf, sizeof buf));
}

// a left and a right steer give mirrored motions (the vehicle is symmetric)
Test(sim_double_track_motion, left_and_right_steer_mirror) {
    ch_vehicle* v = dt_test_vehicle("small-car-a");
    for (int kind = CH_SIM_10DOF; kind <= CH_SIM_14DOF; kind++) {
        ch_sim_model* m = dt_test_model(v, (ch_sim_model_kind)kind, 1);
        ch_sim_controls u;
        ch_sim_controls_init(&u);
        u.gear = 3;
        ch_sim_result l, r;
        u.steering_wheel_angle = 0.5;
        run(m, 20, &u, 1e-3, 3, &l);
        u.steering_wheel_angle = -0.5;
        run(m, 20, &u, 1e-3, 3, &r);
        const ch_sim_signals *a = &l.rec[l.n - 1], *b = &r.rec[r.n - 1];
        cr_expect(a->r > 0.1, "yaw rate %g", a->r);
        CH_EXPECT_ABS(a->Y, -b->Y, 1e-9 * fabs(a->Y) + 1e-9, "Y");
        CH_EXPECT_ABS(a->r, -b->r, 1e-9 * fabs(a->r), "r");
        CH_EXPECT_ABS(a->phi, -b->phi, 1e-9 * fabs(a->phi), "phi");
        CH_EXPECT_ABS(a->X, b->X, 1e-9 * a->X, "X");
        CH_EXPECT_ABS(a->fz[0], b->fz[1], 1e-7 * a->fz[0], "Fz FL/FR");
        ch_sim_result_free(&l);
        ch_sim_result_free(&r);
        ch_sim_model_free(m);
    }
    ch_vehicle_free(v);
}

// straight running holds the speed when the longitudinal force is the resistance: rolling
// resistance f Fz (23.2) and the drag 1/2 rho V^2 S Cx (21.1)
Test(sim_double_track_motion, straight_running_holds_the_speed) {
    ch_vehicle* v = dt_test_vehicle("saloon-a");
    ch_sim_model* m = dt_test_model(v, CH_SIM_10DOF, 1);
    const dt_model* d = (const dt_model*)m->impl;
    double V = 25;
    // the drag, and the rolling resistance at the loads less the aerodynamic lift of each axle
    double q = d->q_s * V * V, res_force = q * d->cx;
    for (int i = 0; i < d->n; i++) {
        double lift = 0.5 * q * (d->axle_of[i] == 0 ? d->cz_f : d->cz_r);
        res_force += ch_tire_rolling_coefficient(d->f0[i], d->fk[i], V) * (d->fz0[i] - lift);
    }
    ch_sim_controls u;
    ch_sim_controls_init(&u);
    u.longitudinal_force = res_force;
    // the lift unloads the tires a little: the force that holds the speed includes it
    ch_sim_result r;
    run(m, V, &u, 1e-3, 5, &r);
    double dv = r.rec[r.n - 1].u - V;
    cr_expect(fabs(dv) < 2e-3, "speed change %g m/s in 5 s", dv);
    ch_sim_result_free(&r);
    u.longitudinal_force = 0; // coasting: it slows by the resistance / m
    run(m, V, &u, 1e-3, 1, &r);
    CH_EXPECT_REL(V - r.rec[r.n - 1].u, res_force / d->m, 0.02, "coasting deceleration");
    ch_sim_result_free(&r);
    ch_sim_model_free(m);
    ch_vehicle_free(v);
}

// every built-in vehicle builds (or is refused with a clear message) and runs 2 s of straight
// driving without a non-finite state
Test(sim_double_track_motion, every_builtin_vehicle_runs) {
    char names[64][CH_NAME_LEN];
    int n = ch_vehicle_builtin_names(names, 64);
    cr_assert(n > 5);
    for (int k = 0; k < n; k++) {
        ch_vehicle* v = dt_test_vehicle(names[k]);
        for (int kind = CH_SIM_10DOF; kind <= CH_SIM_14DOF; kind++) {
            ch_sim_model_opts o;
            ch_sim_model_opts_init(&o);
            o.kind = (ch_sim_model_kind)kind;
            ch_sim_model* m = NULL;
            ch_error e;
            memset(&e, 0, sizeof e);
            ch_status st = ch_sim_model_build(v, &o, &m, &e);
            if (st != CH_OK) {
                cr_expect(strlen(e.msg) > 20, "%s: %s", names[k], e.msg);
                // a motorcycle, or data the model needs (named by its key)
                cr_expect(v->motorcycle.present || strstr(e.msg, "needed by") != NULL,
                          "%s refused: %s: %s", names[k], e.key, e.msg);
                continue;
            }
            if (v->n_units > 1) cr_expect(strstr(e.msg, "motor unit") != NULL, "%s: %s", names[k], e.msg);
            ch_sim_controls u;
            ch_sim_controls_init(&u);
            u.gear = 3;
            u.throttle = 0.2;
            double y[CH_SIM_MAX_STATES];
            cr_assert_eq(ch_sim_model_initial(m, 15, &u, y, NULL), CH_OK);
            ch_sim_run_opts ro;
            ch_sim_run_opts_init(&ro);
            ro.duration = 2;
            ro.record_every = 100;
            ch_sim_result res;
            char buf[512];
            st = ch_sim_run(m, y, &u, &ro, &res, &e);
            cr_expect_eq(st, CH_OK, "%s %s: %s", names[k], ch_sim_model_kind_name(o.kind),
                         ch_error_format(&e, buf, sizeof buf));
            cr_expect(res.rec[res.n - 1].u > 5, "%s: speed %g", names[k], res.rec[res.n - 1].u);
            ch_sim_result_free(&res);
            ch_sim_model_free(m);
        }
        ch_vehicle_free(v);
    }
}

// the right-hand side does not allocate
Test(sim_double_track_motion, rhs_makes_no_allocation) {
    ch_vehicle* v = dt_test_vehicle("saloon-a");
    ch_sim_model* m = dt_test_model(v, CH_SIM_14DOF, 1);
    double y[CH_SIM_MAX_STATES], f[CH_SIM_MAX_STATES];
    ch_sim_controls u;
    ch_sim_controls_init(&u);
    u.steering_wheel_angle = 0.3;
    ch_sim_model_initial(m, 20, &u, y, NULL);
    ch_test_alloc_install(-1);
    double s = 0;
    for (int i = 0; i < 10000; i++) {
        y[DT_V] = 1e-4 * i;
        ch_sim_model_rhs(m, 0, y, &u, f);
        s += f[DT_R];
    }
    long count = ch_test_alloc_count();
    ch_test_alloc_uninstall();
    cr_expect_eq(count, 0, "allocations: %ld", count);
    cr_expect(isfinite(s));
    ch_sim_model_free(m);
    ch_vehicle_free(v);
}

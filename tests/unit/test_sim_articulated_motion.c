// The articulated model in motion: the low-speed circle against the kinematic off-tracking of
// G&M 25.1, mirror symmetry of a steer step, straight running that keeps the articulation at
// zero, the hitch force that balances the towed unit's yaw (Newton-Euler against the
// Lagrange equations), the caravan's snaking above its critical speed (25.17) and decay below
// it, and every built-in articulated vehicle through step-steer, brake-straight and
// lane-change.
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ch_test.h"
#include "chassis/articulated.h"
#include "chassis/sim_linear.h"
#include "chassis/simulate.h"
#include "sim/art_model.h"
#include "test_sim_articulated.h"

CH_TEST_SUITE(sim_articulated_motion);

// the centre of a wheel pair (an axle) in the signals
static void axle_centre(const ch_sim_model* m, const ch_sim_signals* s, const char* l,
                        const char* r, double* x, double* y) {
    int il = -1, ir = -1;
    for (int i = 0; i < ch_sim_model_wheels(m); i++) {
        if (strcmp(ch_sim_model_wheel_name(m, i), l) == 0) il = i;
        if (strcmp(ch_sim_model_wheel_name(m, i), r) == 0) ir = i;
    }
    cr_assert(il >= 0 && ir >= 0);
    *x = 0.5 * (s->wheel_x[il] + s->wheel_x[ir]);
    *y = 0.5 * (s->wheel_y[il] + s->wheel_y[ir]);
}

// G&M 25.1 at low speed: every axle that does not steer rolls without slip, so the turn's
// centre lies on its line. The car's rear axle at R_r, the ball c behind it at R_h = sqrt(R_r^2
// + c^2), the caravan's axle l_t behind the ball at R_t = sqrt(R_h^2 - l_t^2); the articulation
// theta = atan(c / R_r) + asin(l_t / R_h); the off-tracking of the caravan's axle inside the
// car's front axle R_f - R_t, R_f = sqrt(R_r^2 + l^2)
Test(sim_articulated_motion, low_speed_circle_is_the_kinematic_off_tracking) {
    ch_vehicle* v = sim_art_lossless("saloon-caravan");
    ch_sim_model* m = sim_art_build(v, 0, 1);
    const art_model* a = m->impl;
    ch_error err;
    double speed = 0.5, radius = 15.0;
    ch_sim_equilibrium eq;
    CH_ASSERT_OK(ch_sim_equilibrium_turn(m, speed, radius, NAN, NULL, &eq, &err), &err);
    double x_f = a->wh[0].x, x_r = a->wh[2].x, x_a = a->wh[4].x;
    double r_cg = speed / eq.y[a->nw + 2];
    double r_r = sqrt(r_cg * r_cg - x_r * x_r);
    double c = x_r + a->un[0].h, l_t = a->un[1].d - x_a, l = x_f - x_r;
    double r_h = sqrt(r_r * r_r + c * c), r_t = sqrt(r_h * r_h - l_t * l_t);
    double theta_kin = atan(c / r_r) + asin(l_t / r_h);
    double off_kin = sqrt(r_r * r_r + l * l) - r_t;
    double theta = eq.y[ch_sim_model_slot_index(m, "art2_rad")];
    // the measured off-tracking: the axles' distances to the turn's centre, which lies
    // r_cg to the left of the car's centre of mass, square to its velocity
    ch_sim_signals s;
    ch_sim_model_signals(m, 0.0, eq.y, &eq.u, &s);
    double course = s.psi + s.beta, cx = s.X - r_cg * sin(course), cy = s.Y + r_cg * cos(course);
    double fx, fy, tx, ty;
    axle_centre(m, &s, "FL", "FR", &fx, &fy);
    axle_centre(m, &s, "3L", "3R", &tx, &ty);
    double off = hypot(fx - cx, fy - cy) - hypot(tx - cx, ty - cy);
    cr_log_info("theta %.6g (kinematic %.6g), off-tracking %.5g m (kinematic %.5g m)", theta,
                theta_kin, off, off_kin);
    cr_expect(theta > 0.3, "a tight circle: %g rad", theta);
    cr_expect_lt(fabs(theta / theta_kin - 1.0), 0.005, "%g against %g", theta, theta_kin);
    cr_expect_lt(fabs(off / off_kin - 1.0), 0.005, "%g against %g", off, off_kin);
    ch_sim_model_free(m);
    ch_vehicle_free(v);
}

static void run_const(const ch_sim_model* m, double speed, double swa, double duration,
                      ch_sim_result* res) {
    ch_sim_controls u;
    ch_sim_controls_init(&u);
    u.steering_wheel_angle = swa;
    u.gear = 0;
    sim_art_run(m, speed, &u, duration, res);
}

Test(sim_articulated_motion, a_steer_step_is_mirror_symmetric) {
    static const char* const names[] = {"truck", "saloon-caravan"};
    for (int i = 0; i < 2; i++) {
        ch_vehicle* v = ch_test_vehicle(names[i], NULL, 0);
        ch_sim_model* m = sim_art_build(v, 0, 1);
        ch_sim_result left, right;
        double swa = names[i][0] == 't' ? 0.5 : 0.05;
        run_const(m, 20.0, swa, 3.0, &left);
        run_const(m, 20.0, -swa, 3.0, &right);
        double theta = left.final_state[ch_sim_model_slot_index(m, "art2_rad")];
        cr_expect(fabs(theta) > 1e-3, "%s: it turns (%g)", names[i], theta);
        for (int k = 0; k < ch_sim_model_states(m); k++) {
            const char* nm = ch_sim_model_slot(m, k)->name;
            double sg = (strcmp(nm, "X_m") == 0 || strcmp(nm, "u_mps") == 0) ? 1.0 : -1.0;
            // a wheel's lagged slip against its mirror wheel's ("..L_rad" and "..R_rad")
            int km = k;
            size_t len = strlen(nm);
            // and a wheel's spin and longitudinal slip against its mirror's, of the same sign
            char side = strncmp(nm, "alpha_", 6) == 0   ? nm[len - 5]
                        : strncmp(nm, "omega_", 6) == 0 ? nm[len - 7]
                        : strncmp(nm, "kappa_", 6) == 0 ? nm[len - 1]
                                                         : 0;
            if (side) km = k + (side == 'L' ? 1 : -1);
            if (side && nm[0] != 'a') sg = 1.0;
            double l = left.final_state[k], r = right.final_state[km];
            cr_expect_leq(fabs(l - sg * r), 1e-9 * fmax(1.0, fabs(l)), "%s %s: %.17g %.17g",
                          names[i], nm, l, r);
        }
        ch_sim_result_free(&left);
        ch_sim_result_free(&right);
        ch_sim_model_free(m);
        ch_vehicle_free(v);
    }
}

Test(sim_articulated_motion, straight_running_keeps_the_articulation_at_zero) {
    static const char* const names[] = {"truck", "saloon-caravan"};
    for (int i = 0; i < 2; i++) {
        ch_vehicle* v = ch_test_vehicle(names[i], NULL, 0);
        ch_sim_model* m = sim_art_build(v, 0, 1);
        ch_sim_result res;
        run_const(m, 25.0, 0.0, 5.0, &res);
        for (int k = 0; k < ch_sim_model_states(m); k++) {
            const char* nm = ch_sim_model_slot(m, k)->name;
            if (strcmp(nm, "X_m") == 0 || strcmp(nm, "u_mps") == 0) continue;
            if (strncmp(nm, "omega_", 6) == 0 || strncmp(nm, "kappa_", 6) == 0) {
                // the longitudinal states: each side's as the other's (left first)
                if (k % 2) continue;
                double l = res.final_state[k], r = res.final_state[k + 1];
                cr_expect_leq(fabs(l - r), 1e-12 * fabs(l), "%s %s: %g %g", names[i], nm, l, r);
                continue;
            }
            cr_expect_leq(fabs(res.final_state[k]), 1e-12, "%s %s: %g", names[i], nm,
                          res.final_state[k]);
        }
        // coasting: the losses slow it, the train stays one
        double u = res.final_state[ch_sim_model_slot_index(m, "u_mps")];
        cr_expect(u < 25.0 && u > 20.0, "%s: %g m/s", names[i], u);
        ch_sim_result_free(&res);
        ch_sim_model_free(m);
        ch_vehicle_free(v);
    }
}

// Newton-Euler on the towed unit with the hitch force the model derives (from its
// translation): its yaw about its centre of mass J r' = sum (p_w - p_c) x F_w + (p_H - p_c) x
// H, which the Lagrange equations satisfy only when the mass matrix and forces are right
Test(sim_articulated_motion, the_hitch_force_balances_the_towed_unit) {
    static const char* const names[] = {"truck", "saloon-caravan"};
    for (int i = 0; i < 2; i++) {
        ch_vehicle* v = ch_test_vehicle(names[i], NULL, 0);
        ch_sim_model* m = sim_art_build(v, 0, 0);
        sim_articulated_rigid_roll(m, 1); // the moment balance without the roll's offset
        const art_model* a = m->impl;
        double y[CH_SIM_MAX_STATES] = {0};
        y[2] = 0.3;                                   // psi
        y[3] = 0.2;                                   // theta
        y[a->nw + 0] = 18.0, y[a->nw + 1] = 0.7;      // u, v
        y[a->nw + 2] = 0.25, y[a->nw + 3] = -0.15;    // r, theta'
        ch_sim_controls u;
        ch_sim_controls_init(&u);
        u.steering_wheel_angle = 0.8;
        u.brake_pedal = 0.2;
        art_eval e;
        art_eval_at(m, y, &u, &e);
        const art_kin* k = &e.kin;
        int j = 1;
        double rdot = e.wdot[2] - e.wdot[3];
        double moment = 0.0, scale = 0.0;
        for (int w = 0; w < a->n_wheels; w++) {
            if (a->wh[w].unit != j) continue;
            double c = cos(e.delta[w]), s = sin(e.delta[w]), f[2], arm[2];
            for (int d = 0; d < 2; d++) {
                f[d] = e.fx[w] * (c * k->ex[j][d] + s * k->ey[j][d]) +
                       e.fy[w] * (-s * k->ex[j][d] + c * k->ey[j][d]);
                arm[d] = a->wh[w].x * k->ex[j][d] + a->wh[w].y * k->ey[j][d];
            }
            moment += arm[0] * f[1] - arm[1] * f[0] + e.mz[w]; // and the aligning moment
            scale += fabs(arm[0] * f[1] - arm[1] * f[0]) + fabs(e.mz[w]);
        }
        double arm_h[2] = {a->un[j].d * k->ex[j][0], a->un[j].d * k->ex[j][1]};
        const double* h = e.hitch_force[j];
        moment += arm_h[0] * h[1] - arm_h[1] * h[0];
        cr_expect(scale > 1e3, "%s: forces act", names[i]);
        cr_expect_leq(fabs(a->un[j].jz * rdot - moment), 1e-9 * scale, "%s: %g against %g",
                      names[i], a->un[j].jz * rdot, moment);
        ch_sim_model_free(m);
        ch_vehicle_free(v);
    }
}

// the largest |theta| over [t0, t1] of a run's record: the caravan's heading from its axle's
// wheels (3L, 3R: left minus right points to its left), the car's psi less it
static double amplitude(const ch_sim_result* res, double t0, double t1) {
    double best = 0.0;
    for (int i = 0; i < res->n; i++) {
        const ch_sim_signals* s = &res->rec[i];
        if (s->t < t0 || s->t > t1) continue;
        double psi2 = atan2(s->wheel_y[4] - s->wheel_y[5], s->wheel_x[4] - s->wheel_x[5]) - M_PI / 2;
        best = fmax(best, fabs(remainder(s->psi - psi2, 2 * M_PI)));
    }
    return best;
}

Test(sim_articulated_motion, the_caravan_snakes_above_its_critical_speed) {
    ch_vehicle* v = sim_art_lossless("saloon-caravan");
    ch_articulated am;
    ch_error err;
    CH_ASSERT_OK(ch_articulated_from_vehicle(v, 0, &am, &err), &err);
    ch_articulated_stability st;
    CH_ASSERT_OK(ch_articulated_stability_scan(&am, 80.0, &st, &err), &err);
    cr_assert(isfinite(st.snaking_speed), "a critical speed below 80 m/s");
    cr_log_info("snaking speed %.4g m/s", st.snaking_speed);
    ch_sim_model* m = sim_art_build(v, 1, 0);
    double growth[2];
    for (int c = 0; c < 2; c++) {
        double speed = st.snaking_speed * (c ? 1.1 : 0.9);
        ch_sim_controls u;
        ch_sim_controls_init(&u);
        u.longitudinal_force = 0.0; // no losses: the speed holds
        double y0[CH_SIM_MAX_STATES];
        CH_ASSERT_OK(ch_sim_model_initial(m, speed, &u, y0, &err), &err);
        y0[ch_sim_model_slot_index(m, "art2_radps")] = 0.02; // a small push
        ch_sim_run_opts ro;
        ch_sim_run_opts_init(&ro);
        ro.duration = 20.0;
        ro.record_every = 10;
        ch_sim_result res;
        CH_ASSERT_OK(ch_sim_run(m, y0, &u, &ro, &res, &err), &err);
        growth[c] = amplitude(&res, 15.0, 20.0) / amplitude(&res, 0.0, 5.0);
        cr_log_info("at %.4g m/s the sway grows %.4g times in 15 s", speed, growth[c]);
        ch_sim_result_free(&res);
    }
    cr_expect_lt(growth[0], 0.5, "below: decays (%g)", growth[0]);
    cr_expect_gt(growth[1], 2.0, "above: grows (%g)", growth[1]);
    ch_sim_model_free(m);
    ch_vehicle_free(v);
}

static int all_finite(const ch_sim_result* r) {
    for (int i = 0; i < r->n; i++) {
        const ch_sim_signals* s = &r->rec[i];
        if (!isfinite(s->X) || !isfinite(s->Y) || !isfinite(s->psi) || !isfinite(s->r) ||
            !isfinite(s->phi) || !isfinite(s->ay))
            return 0;
        for (int w = 0; w < s->n_wheels; w++)
            if (!isfinite(s->fz[w]) || !isfinite(s->fy[w]) || !isfinite(s->fx[w])) return 0;
    }
    for (int k = 0; k < r->n_states; k++)
        if (!isfinite(r->final_state[k])) return 0;
    return 1;
}

Test(sim_articulated_motion, every_articulated_built_in_through_three_manoeuvres) {
    char names[64][CH_NAME_LEN];
    int n = ch_vehicle_builtin_names(names, 64), count = 0;
    static const char* const mans[] = {"step-steer", "brake-straight", "lane-change"};
    for (int i = 0; i < n; i++) {
        ch_vehicle* v = ch_test_vehicle(names[i], NULL, 0);
        if (v->n_units < 2) {
            ch_vehicle_free(v);
            continue;
        }
        count++;
        for (int k = 0; k < 3; k++) {
            ch_sim_simulate_opts o;
            ch_sim_simulate_opts_init(&o);
            o.manoeuvre = mans[k];
            o.model = CH_SIM_ARTICULATED;
            ch_sim_simulation* s = NULL;
            ch_error err;
            ch_status st = ch_sim_simulate(v, &o, &s, &err);
            cr_expect_eq(st, CH_OK, "%s %s: %s", names[i], mans[k], err.msg);
            if (st == CH_OK) {
                cr_expect(all_finite(&s->run), "%s %s: a NaN", names[i], mans[k]);
                cr_expect_gt(s->run.t_end, 1.0, "%s %s", names[i], mans[k]);
            }
            ch_sim_simulation_free(s);
        }
        ch_vehicle_free(v);
    }
    cr_expect_geq(count, 2, "truck and saloon-caravan at least");
}

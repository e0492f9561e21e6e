// The articulated model (G&M 29.5) against the linear articulated model of 25.17-25.18
// (ch_articulated_*): which vehicles it takes, the roots of the lateral / yaw / articulation
// modes about straight running at three speeds and the articulation angle of a small steady
// turn, on truck and saloon-caravan, within 0.5 %.
//
// What makes the comparison fair: the linear model has no roll, no longitudinal forces and no
// aerodynamics, so the roll is made rigid (sim_articulated_rigid_roll: every unit's roll and
// its rate held at 0), drag and rolling resistance are switched off (air density 0, f0 = K =
// 0 on every tire: straight running needs no force), the tires are linear
// (linear_tires: each station the half of its axle's stiffness in ch_articulated_from_vehicle,
// the motor unit's elastic steer of 25.13 in) and steady-state (no transient slip, which the
// linear model does not have either).
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ch_test.h"
#include "chassis/articulated.h"
#include "chassis/sim_linear.h"
#include "chassis/simulate.h"
#include "sim/art_model.h"
#include "test_sim_articulated.h"

CH_TEST_SUITE(sim_articulated);

ch_vehicle* sim_art_lossless(const char* name) {
    ch_vehicle* v0 = ch_test_vehicle(name, NULL, 0);
    static char buf[64][64];
    const char* sets[64];
    int n = 0;
    snprintf(buf[n], 64, "environment.air_density=0");
    sets[n] = buf[n], n++;
    for (int k = 0; k < v0->n_units; k++)
        for (int j = 0; j < v0->units[k].n_axles; j++)
            for (int f = 0; f < 2; f++) {
                if (k == 0) snprintf(buf[n], 64, "axles[%d].tire.%s=0", j, f ? "K" : "f0");
                else snprintf(buf[n], 64, "trailers[%d].axles[%d].tire.%s=0", k - 1, j, f ? "K" : "f0");
                sets[n] = buf[n], n++;
            }
    ch_vehicle_free(v0);
    return ch_test_vehicle(name, sets, n);
}

ch_sim_model* sim_art_build(const ch_vehicle* v, int linear, int lag) {
    ch_sim_model_opts o;
    ch_sim_model_opts_init(&o);
    o.kind = CH_SIM_ARTICULATED;
    o.linear_tires = linear;
    o.transient_slip = lag;
    ch_sim_model* m = NULL;
    ch_error err;
    CH_ASSERT_OK(ch_sim_model_build(v, &o, &m, &err), &err);
    return m;
}

void sim_art_run(const ch_sim_model* m, double speed, const ch_sim_controls* u0, double duration,
                 ch_sim_result* res) {
    ch_sim_controls u = *u0;
    double y0[CH_SIM_MAX_STATES];
    ch_error err;
    CH_ASSERT_OK(ch_sim_model_initial(m, speed, &u, y0, &err), &err);
    ch_sim_run_opts ro;
    ch_sim_run_opts_init(&ro);
    ro.duration = duration;
    ro.record_every = 0;
    CH_ASSERT_OK(ch_sim_run(m, y0, &u, &ro, res, &err), &err);
}

Test(sim_articulated, refuses_one_unit_naming_units) {
    ch_vehicle* v = ch_test_vehicle("saloon-a", NULL, 0);
    ch_sim_model_opts o;
    ch_sim_model_opts_init(&o);
    o.kind = CH_SIM_ARTICULATED;
    ch_sim_model* m = NULL;
    ch_error err;
    cr_expect_eq(ch_sim_model_build(v, &o, &m, &err), CH_E_INVALID_INPUT);
    cr_expect_str_eq(err.key, "units");
    cr_expect(strstr(err.msg, "towed unit") != NULL, "%s", err.msg);
    cr_expect_null(m);
    ch_vehicle_free(v);
}

Test(sim_articulated, names_and_slots) {
    cr_expect_str_eq(ch_sim_model_kind_name(CH_SIM_ARTICULATED), "articulated");
    cr_expect_eq(ch_sim_model_kind_from_name("articulated"), CH_SIM_ARTICULATED);
    ch_vehicle* v = ch_test_vehicle("truck", NULL, 0);
    ch_sim_model* m = sim_art_build(v, 0, 1);
    // 6 positions, 6 speeds, 10 wheel spins, 10 wheel stations' lagged slip angles and
    // longitudinal slips
    cr_expect_eq(ch_sim_model_states(m), 42);
    cr_expect_eq(ch_sim_model_dof(m), 6);
    cr_expect_eq(ch_sim_model_wheels(m), 10);
    cr_expect_str_eq(ch_sim_model_wheel_name(m, 4), "3L");
    cr_expect_eq(ch_sim_model_slot_index(m, "art2_rad"), 3);
    cr_expect_eq(ch_sim_model_slot_index(m, "art2_radps"), 9);
    cr_expect_eq(ch_sim_model_slot(m, 9)->kind, CH_SIM_SLOT_VELOCITY);
    cr_expect_eq(ch_sim_model_slot(m, 12)->kind, CH_SIM_SLOT_VELOCITY);
    cr_expect_str_eq(ch_sim_model_slot(m, 12)->name, "omega_FL_radps");
    cr_expect_eq(ch_sim_model_slot(m, 22)->kind, CH_SIM_SLOT_LAG);
    cr_expect_str_eq(ch_sim_model_slot(m, 22)->name, "alpha_FL_rad");
    cr_expect_str_eq(ch_sim_model_slot(m, 41)->name, "kappa_5R");
    cr_expect_str_eq(ch_sim_model_slot(m, 41)->unit, "-");
    cr_expect_str_eq(ch_sim_model_slot(m, 5)->name, "phi2_rad");
    cr_expect_float_eq(ch_sim_model_mass(m), 7150.0 + 7000.0, 1e-9);
    ch_sim_model_free(m);
    // the 14-DOF's warning names the articulated model
    ch_sim_model_opts o;
    ch_sim_model_opts_init(&o);
    ch_error err;
    CH_ASSERT_OK(ch_sim_model_build(v, &o, &m, &err), &err);
    cr_expect(strstr(err.msg, "--model articulated") != NULL, "%s", err.msg);
    ch_sim_model_free(m);
    ch_vehicle_free(v);
}

// the roots of the linear articulated model at speed, each matched by the nearest root of
// the linearised simulation model; returns the largest relative distance
static double root_error(const char* name, double speed) {
    ch_vehicle* v = sim_art_lossless(name);
    ch_sim_model* m = sim_art_build(v, 1, 0);
    ch_error err;
    // without losses straight running is the initial state (the wheels rolling at V / R_e, no
    // force), which the equilibrium search needs not find
    ch_sim_equilibrium eq;
    memset(&eq, 0, sizeof eq);
    eq.n_states = ch_sim_model_states(m);
    eq.speed = speed;
    ch_sim_controls_init(&eq.u);
    eq.u.steering_wheel_angle = eq.u.longitudinal_force = 0.0;
    CH_ASSERT_OK(ch_sim_model_initial(m, speed, &eq.u, eq.y, &err), &err);
    sim_articulated_rigid_roll(m, 1); // straight: no roll either way
    ch_sim_linear lin;
    CH_ASSERT_OK(ch_sim_linearize(m, &eq, &lin, &err), &err);
    ch_linsys_modes* md;
    CH_ASSERT_OK(ch_sim_linear_modes(&lin, &md, &err), &err);
    ch_articulated am;
    CH_ASSERT_OK(ch_articulated_from_vehicle(v, 0, &am, &err), &err);
    ch_linsys_ss* ss;
    CH_ASSERT_OK(ch_articulated_state_space(&am, speed, &ss, &err), &err);
    ch_linsys_modes* ref;
    CH_ASSERT_OK(ch_linsys_modes_alloc(ss->n_states, ss->n_states, &ref, &err), &err);
    ch_linsys_modes_opts mo = ch_linsys_modes_opts_default();
    CH_ASSERT_OK(ch_linsys_ss_modes(ss, &mo, ref, &err), &err);
    double worst = 0.0;
    for (int i = 0; i < ref->count; i++) {
        double re = ref->mode[i].re, im = fabs(ref->mode[i].im), best = INFINITY;
        for (int j = 0; j < md->count; j++)
            best = fmin(best, hypot(md->mode[j].re - re, fabs(md->mode[j].im) - im));
        double rel = best / hypot(re, im);
        cr_log_info("%s at %g m/s: root %g%+gi, nearest %.3g %%", name, speed, re, im, 100 * rel);
        worst = fmax(worst, rel);
    }
    ch_linsys_modes_free(ref);
    ch_linsys_ss_free(ss);
    ch_linsys_modes_free(md);
    ch_sim_linear_free(&lin);
    ch_sim_model_free(m);
    ch_vehicle_free(v);
    return worst;
}

Test(sim_articulated, roots_match_the_linear_model_of_25_17) {
    static const char* const names[] = {"truck", "saloon-caravan"};
    static const double speeds[] = {10.0, 20.0, 30.0};
    for (int i = 0; i < 2; i++)
        for (int k = 0; k < 3; k++) {
            double e = root_error(names[i], speeds[k]);
            cr_expect_lt(e, 0.005, "%s at %g m/s: %.3g %%", names[i], speeds[k], 100 * e);
        }
}

Test(sim_articulated, steady_articulation_matches_the_linear_model) {
    static const char* const names[] = {"truck", "saloon-caravan"};
    for (int i = 0; i < 2; i++) {
        ch_vehicle* v = sim_art_lossless(names[i]);
        ch_sim_model* m = sim_art_build(v, 1, 0);
        const art_model* a = m->impl;
        ch_error err;
        double speed = 20.0;
        ch_sim_equilibrium eq;
        CH_ASSERT_OK(ch_sim_equilibrium_turn(m, speed, NAN, 0.5, NULL, &eq, &err), &err);
        ch_articulated am;
        CH_ASSERT_OK(ch_articulated_from_vehicle(v, 0, &am, &err), &err);
        ch_articulated_steady st;
        CH_ASSERT_OK(ch_articulated_steady_state(&am, speed, &st, &err), &err);
        double delta = eq.u.steering_wheel_angle / a->steering_ratio;
        double theta = eq.y[ch_sim_model_slot_index(m, "art2_rad")];
        double want = st.theta[1] * delta;
        cr_log_info("%s: theta %.6g rad, 25.17 %.6g rad", names[i], theta, want);
        cr_expect(fabs(theta) > 1e-3, "%s: a turn", names[i]);
        cr_expect_lt(fabs(theta / want - 1.0), 0.005, "%s: %g against %g", names[i], theta, want);
        // the yaw rate per steer too (the turn is the one asked: r = a_y / V)
        cr_expect_lt(fabs(eq.y[a->nw + 2] / (st.r1 * delta) - 1.0), 0.005, "%s", names[i]);
        ch_sim_model_free(m);
        ch_vehicle_free(v);
    }
}

Test(sim_articulated, rhs_makes_no_allocation) {
    ch_vehicle* v = ch_test_vehicle("truck", NULL, 0);
    ch_sim_model* m = sim_art_build(v, 0, 1);
    const art_model* a = m->impl;
    ch_sim_controls u;
    ch_sim_controls_init(&u);
    u.gear = 8;
    double y[CH_SIM_MAX_STATES] = {0}, f[CH_SIM_MAX_STATES], sum = 0;
    y[a->nw] = 20.0, y[a->nw + 2] = 0.1, y[3] = 0.05;
    ch_sim_signals s;
    ch_test_alloc_install(-1);
    for (int n = 0; n < 20000; n++) {
        u.throttle = (n % 10) / 10.0;
        u.brake_pedal = (n % 7 == 0) ? 0.3 : 0.0;
        u.longitudinal_force = (n % 3 == 0) ? 500.0 * (n % 5 - 2) : NAN;
        u.steering_wheel_angle = 1e-3 * (n % 100);
        ch_sim_model_rhs(m, 0.0, y, &u, f);
        sum += f[a->nw + 3];
    }
    ch_sim_model_signals(m, 0.0, y, &u, &s);
    long count = ch_test_alloc_count();
    ch_test_alloc_uninstall();
    cr_expect_eq(count, 0, "allocations in 2 10^4 evaluations: %ld", count);
    cr_expect(isfinite(sum) && isfinite(s.ay));
    ch_sim_model_free(m);
    ch_vehicle_free(v);
}

// the articulation reaches the signals, the CSV (art2_rad, art2_radps) and `final`
Test(sim_articulated, the_articulation_reaches_the_csv_and_final) {
    ch_vehicle* v = ch_test_vehicle("saloon-caravan", NULL, 0);
    ch_sim_simulate_opts o;
    ch_sim_simulate_opts_init(&o);
    o.manoeuvre = "lane-change";
    o.model = CH_SIM_ARTICULATED;
    ch_sim_simulation* s = NULL;
    ch_error err;
    CH_ASSERT_OK(ch_sim_simulate(v, &o, &s, &err), &err);
    cr_expect_eq(s->n_hinges, 1);
    const ch_sim_signals* last = &s->run.rec[s->run.n - 1];
    int it = -1, ir = -1;
    for (int i = 0; i < s->n_states; i++) {
        if (strcmp(s->state_names[i], "art2_rad") == 0) it = i;
        if (strcmp(s->state_names[i], "art2_radps") == 0) ir = i;
    }
    cr_assert(it >= 0 && ir >= 0);
    cr_expect_eq(last->articulation[0], s->run.final_state[it]);
    cr_expect_eq(last->articulation_rate[0], s->run.final_state[ir]);
    double most = 0.0;
    for (int i = 0; i < s->run.n; i++) most = fmax(most, fabs(s->run.rec[i].articulation[0]));
    cr_expect_gt(most, 0.05, "the caravan swings in the lane change (%g rad)", most);
    FILE* f = tmpfile();
    cr_assert_not_null(f);
    CH_ASSERT_OK(ch_sim_simulation_write_csv(s, f), NULL);
    rewind(f);
    char header[8192] = "";
    cr_assert_not_null(fgets(header, sizeof header, f));
    cr_expect(strstr(header, ",art2_rad,art2_radps") != NULL, "%s", header);
    fclose(f);
    ch_sim_simulation_free(s);
    ch_vehicle_free(v);
}

// the fifth wheel couples the units' roll by its hitch.roll_stiffness (1.0e7 N m/rad assumed
// where absent), a ball hitch not at all; a stiffer fifth wheel brings the units' roll closer
Test(sim_articulated, the_fifth_wheel_couples_the_roll) {
    const char* soft[] = {"trailers[0].hitch.roll_stiffness=2e5"};
    ch_vehicle* v = ch_test_vehicle("truck", soft, 1);
    ch_sim_model* m = sim_art_build(v, 0, 1);
    cr_expect_float_eq(((const art_model*)m->impl)->un[1].k_hitch, 2e5, 1e-9);
    ch_vehicle* c = ch_test_vehicle("saloon-caravan", NULL, 0);
    ch_sim_model* mc = sim_art_build(c, 0, 1);
    cr_expect_eq(((const art_model*)mc->impl)->un[1].k_hitch, 0.0);
    ch_vehicle* vs = ch_test_vehicle("truck", NULL, 0);
    ch_sim_model* ms = sim_art_build(vs, 0, 1);
    cr_expect_float_eq(((const art_model*)ms->impl)->un[1].k_hitch, 1e7, 1e-9);
    // the roll difference of the units in a steady turn: smaller on the stiff fifth wheel
    double diff[2];
    ch_sim_model* both[2] = {m, ms};
    for (int i = 0; i < 2; i++) {
        ch_sim_equilibrium eq;
        ch_error err;
        CH_ASSERT_OK(ch_sim_equilibrium_turn(both[i], 20.0, NAN, 2.0, NULL, &eq, &err), &err);
        int i1 = ch_sim_model_slot_index(both[i], "phi_rad"), i2 = ch_sim_model_slot_index(both[i], "phi2_rad");
        diff[i] = fabs(eq.y[i1] - eq.y[i2]);
        cr_expect(eq.y[i1] > 0 && eq.y[i2] > 0, "both roll out of the left turn");
    }
    cr_expect_lt(diff[1], 0.5 * diff[0], "stiff %g, soft %g", diff[1], diff[0]);
    ch_sim_model_free(ms);
    ch_sim_model_free(mc);
    ch_sim_model_free(m);
    ch_vehicle_free(vs);
    ch_vehicle_free(c);
    ch_vehicle_free(v);
}

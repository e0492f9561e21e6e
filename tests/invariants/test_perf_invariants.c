// Physical invariants of the performance and cycle analyses: the energy at the wheels over a
// cycle that starts and ends at rest is the road-load integral; a lossless electric drive
// takes from its battery exactly the energy at the wheels; phases add up; adhesion grades do
// not depend on gravity; no torque split beats the ideal distribution; more grade, less speed;
// low gravity and no air work everywhere.
#include "ch_test.h"

#include <math.h>
#include <string.h>

CH_TEST_SUITE(perf_invariants);

static ch_vehicle* load(const char* name, const char* const* sets, int n) {
    ch_vehicle* v = NULL;
    ch_error err;
    CH_ASSERT_OK(ch_vehicle_load(name, sets, n, &v, &err), &err);
    return v;
}

static ch_cycle_result* run(const ch_vehicle* v, const char* cycle) {
    ch_cycle* c;
    ch_cycle_result* r;
    ch_error err;
    CH_ASSERT_OK(ch_cycle_load(cycle, &c, &err), &err);
    CH_ASSERT_OK(ch_cycle_run(v, c, NULL, &r, &err), &err);
    ch_cycle_free(c);
    return r;
}

static const char* const cycles[] = {"nedc", "wltc3b", "udds", "ftp75", "hwfet"};

Test(perf_invariants, energy_at_the_wheels_is_the_road_load_integral) {
    // sum F V dt = sum R V dt + (m + J/Re^2) (v_end^2 - v_0^2) / 2 = sum R V dt (from rest to rest)
    const char* names[] = {"van", "small-car-ev", "saloon-hybrid"};
    for (int i = 0; i < 3; i++) {
        ch_vehicle* v = load(names[i], NULL, 0);
        for (int k = 0; k < 5; k++) {
            ch_cycle_result* r = run(v, cycles[k]);
            CH_EXPECT_REL(r->energy_wheels, r->energy_road_load, 1e-9, cycles[k]);
            CH_EXPECT_REL(r->energy_traction + r->energy_braking, r->energy_wheels, 1e-12,
                          "traction + braking");
            ch_cycle_result_free(r);
        }
        ch_vehicle_free(v);
    }
    // also over a hill that climbs and comes back down: the grade work cancels out
    ch_vehicle* v = load("van", NULL, 0);
    ch_cycle_result* r = run(v, ch_test_data("perf/hill.csv"));
    CH_EXPECT_REL(r->energy_wheels, r->energy_road_load, 1e-9, "hill");
    ch_cycle_result_free(r);
    ch_vehicle_free(v);
}

Test(perf_invariants, road_load_integral_by_the_trapezoid_rule) {
    // an independent integral of R(v) v over the samples (trapezoid) agrees with the run's
    // midpoint sum to 0.05 % on the WLTC (the two rules differ at second order in dt)
    ch_vehicle* v = load("van", NULL, 0);
    ch_powertrain* pt;
    ch_perf_model m;
    ch_error err;
    CH_ASSERT_OK(ch_powertrain_create(v, &pt, &err), &err);
    CH_ASSERT_OK(ch_perf_model_build(v, pt, NULL, &m, &err), &err);
    ch_cycle* c;
    CH_ASSERT_OK(ch_cycle_load("wltc3b", &c, &err), &err);
    double g = 9.80665, e = 0;
    for (int k = 0; k + 1 < c->n; k++) {
        double v0 = c->v[k], v1 = c->v[k + 1];
        double p0 = (m.mass * g * (m.f0 + m.K * v0 * v0) + 0.5 * m.rho * m.S * m.Cx * v0 * v0) * v0;
        double p1 = (m.mass * g * (m.f0 + m.K * v1 * v1) + 0.5 * m.rho * m.S * m.Cx * v1 * v1) * v1;
        e += 0.5 * (p0 + p1) * (c->t[k + 1] - c->t[k]);
    }
    ch_cycle_result* r = run(v, "wltc3b");
    CH_EXPECT_REL(r->energy_wheels, e, 5e-4, "trapezoid road-load integral");
    ch_cycle_result_free(r);
    ch_cycle_free(c);
    ch_powertrain_free(pt);
    ch_vehicle_free(v);
}

Test(perf_invariants, lossless_electric_drive_takes_the_wheel_energy) {
    // efficiency 1 everywhere, no resistance in the battery, no auxiliaries, all braking
    // regenerated down to rest: the battery gives exactly the net energy at the wheels
    ch_vehicle* v = load(ch_test_data("perf/const-power-ev.yaml"), NULL, 0);
    ch_cycle* c;
    ch_error err;
    CH_ASSERT_OK(ch_cycle_load("wltc3b", &c, &err), &err);
    ch_cycle_opts o = ch_cycle_opts_default();
    o.regen_share = 1.0;
    o.regen_min_speed = 0;
    ch_cycle_result* r;
    CH_ASSERT_OK(ch_cycle_run(v, c, &o, &r, &err), &err);
    CH_EXPECT_ABS(r->max_shortfall, 0, 0, "followed");
    CH_EXPECT_REL(r->battery_energy, r->energy_wheels, 1e-9, "battery = wheels");
    CH_EXPECT_REL(r->energy_regen, -r->energy_braking, 1e-9, "all braking regenerated");
    CH_EXPECT_REL(r->energy_per_km * r->distance, r->battery_energy, 1e-12, "per km");
    CH_EXPECT_REL(r->range, (0.95 - 0.05) * 30 * 3.6e6 / r->energy_per_km, 1e-12,
                  "range on the window");
    ch_cycle_result_free(r);
    ch_cycle_free(c);
    ch_vehicle_free(v);
}

Test(perf_invariants, phases_add_up) {
    const char* names[] = {"van", "saloon-hybrid"};
    for (int i = 0; i < 2; i++) {
        ch_vehicle* v = load(names[i], NULL, 0);
        for (int k = 0; k < 5; k++) {
            ch_cycle_result* r = run(v, cycles[k]);
            double d = 0, f = 0, t = 0, e = 0;
            for (int p = 0; p < r->n_phases; p++) {
                d += r->phases[p].distance;
                f += r->phases[p].fuel_mass;
                t += r->phases[p].duration;
                e += r->phases[p].energy_wheels;
            }
            CH_EXPECT_REL(d, r->distance, 1e-12, "distance");
            CH_EXPECT_REL(f, r->fuel_mass, 1e-12, "fuel");
            CH_EXPECT_REL(t, r->duration, 1e-12, "duration");
            CH_EXPECT_REL(e, r->energy_wheels, 1e-9, "energy");
            ch_cycle_result_free(r);
        }
        ch_vehicle_free(v);
    }
}

Test(perf_invariants, charge_sustaining_correction_has_the_sign_of_the_charge) {
    ch_vehicle* v = load("saloon-hybrid", NULL, 0);
    for (int k = 0; k < 5; k++) {
        ch_cycle_result* r = run(v, cycles[k]);
        double dsoc = r->soc_end - r->soc_start;
        if (dsoc > 0)
            cr_expect(r->fuel_mass < r->fuel_mass_uncorrected, "%s: charged, less fuel", cycles[k]);
        else if (dsoc < 0)
            cr_expect(r->fuel_mass > r->fuel_mass_uncorrected, "%s: discharged, more fuel",
                      cycles[k]);
        cr_expect(r->soc_end > 0.30 && r->soc_end < 0.80, "%s: within the window (%g)", cycles[k],
                  r->soc_end);
        cr_expect(fabs(dsoc) < 0.2, "%s: charge sustained (%g)", cycles[k], dsoc);
        ch_cycle_result_free(r);
    }
    ch_vehicle_free(v);
}

// no fixed torque split beats the ideal distribution: at every speed, grade and share the
// traction limit and the adhesion grade of a split are at most the ideal ones, and the best
// split of a scan comes within its step of them (the two all-wheel-drive built-in vehicles)
Test(perf_invariants, no_torque_split_beats_the_ideal_distribution) {
    const char* names[] = {"sports-car-b", "lunar-rover"};
    for (int i = 0; i < 2; i++) {
        ch_vehicle* v = load(names[i], NULL, 0);
        ch_powertrain* pt;
        ch_error err;
        CH_ASSERT_OK(ch_powertrain_create(v, &pt, &err), &err);
        ch_perf_opts o = ch_perf_opts_default();
        ch_perf_model ideal, split;
        CH_ASSERT_OK(ch_perf_model_build(v, pt, &o, &ideal, &err), &err);
        cr_assert_eq(ideal.drive, CH_PERF_ALL, "%s drives all wheels", names[i]);
        double g_ideal = ch_perf_grade_adhesion_limited(&ideal), g_best = 0.0;
        double speeds[] = {0.0, 10.0, 30.0}, grades[] = {0.0, 0.2};
        double f_best[3][2] = {{0}}, f_ideal[3][2];
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 2; b++)
                f_ideal[a][b] = ch_perf_traction_limit(&ideal, speeds[a], grades[b], ideal.mass);
        for (int k = 0; k <= 200; k++) {
            split = ideal;
            split.front_share = k / 200.0;
            double g = ch_perf_grade_adhesion_limited(&split);
            cr_expect(g <= g_ideal * (1 + 1e-12), "%s, share %g: grade %g above the ideal %g",
                      names[i], split.front_share, g, g_ideal);
            g_best = fmax(g_best, g);
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < 2; b++) {
                    double f = ch_perf_traction_limit(&split, speeds[a], grades[b], ideal.mass);
                    cr_expect(f <= f_ideal[a][b] * (1 + 1e-12), "%s, share %g: force %g > %g",
                              names[i], split.front_share, f, f_ideal[a][b]);
                    f_best[a][b] = fmax(f_best[a][b], f);
                }
        }
        // the limit is the smaller of mu Fz1 / k and mu Fz2 / (1 - k): within half a step (0.0025)
        // of the matching share it is below the ideal by at most 0.0025 / k, under 1 %
        CH_EXPECT_REL(g_best, g_ideal, 0.01, names[i]);
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 2; b++)
                CH_EXPECT_REL(f_best[a][b], f_ideal[a][b], 0.01, names[i]);
        ch_powertrain_free(pt);
        ch_vehicle_free(v);
    }
}

Test(perf_invariants, adhesion_grade_does_not_depend_on_gravity) {
    // tan a = (mu c - m g f0) / (m g - mu s): c and s scale with g
    const char* moon[] = {"environment.gravity=1.62 m/s^2", "environment.air_density=0"};
    ch_vehicle* e = load("van", NULL, 0);
    ch_vehicle* m = load("van", moon, 2);
    ch_perf_opts o = ch_perf_opts_default();
    o.mu = 0.9;
    ch_perf_result *re, *rm;
    ch_error err;
    CH_ASSERT_OK(ch_perf_analyze(e, &o, &re, &err), &err);
    CH_ASSERT_OK(ch_perf_analyze(m, &o, &rm, &err), &err);
    CH_EXPECT_REL(rm->grade_adhesion, re->grade_adhesion, 1e-12, "adhesion grade");
    CH_EXPECT_REL(rm->model.gravity, 1.62, 1e-15, "gravity");
    CH_EXPECT_ABS(rm->model.rho, 0, 0, "no air");
    // no air, little rolling resistance: the top speed is the engine's limit in top gear
    CH_EXPECT_REL(rm->max_speed, rm->gears[4].speed_hi, 1e-12, "engine-limited");
    cr_expect(rm->gears[4].rev_limited);
    // every section still gives numbers
    cr_expect(isfinite(rm->t_0_100) && isfinite(rm->t_0_400), "acceleration on the Moon");
    cr_expect(rm->fuel[1].best_gear >= 0, "fuel at 90 km/h");
    ch_perf_result_free(re);
    ch_perf_result_free(rm);
    ch_cycle_result* r = run(m, "nedc");
    CH_EXPECT_REL(r->energy_wheels, r->energy_road_load, 1e-9, "moon energy");
    ch_cycle_result_free(r);
    ch_vehicle_free(e);
    ch_vehicle_free(m);
}

Test(perf_invariants, steeper_slower_heavier_slower) {
    ch_vehicle* v = load("van", NULL, 0);
    ch_perf_result* r;
    ch_error err;
    CH_ASSERT_OK(ch_perf_analyze(v, NULL, &r, &err), &err);
    for (int g = 1; g < r->opts.n_grades; g++)
        cr_expect(r->max_speed_grade[g] < r->max_speed_grade[g - 1], "v_max falls with the grade");
    for (int k = 1; k < r->n_steps; k++)
        cr_expect(r->power_needed[0][k] > r->power_needed[0][k - 1],
                  "power needed grows with speed");
    for (int i = 1; i < r->model.n_gears; i++) {
        cr_expect(r->gears[i].grade_power < r->gears[i - 1].grade_power,
                  "longer gear, smaller grade");
        cr_expect(r->gears[i].mass_equiv < r->gears[i - 1].mass_equiv, "longer gear, smaller m_e");
    }
    cr_expect(r->t_0_100 < r->t_0_400 && r->t_0_400 < r->t_0_1000, "in order");
    ch_perf_opts o = ch_perf_opts_default();
    o.laden = 1;
    ch_perf_result* rl;
    CH_ASSERT_OK(ch_perf_analyze(v, &o, &rl, &err), &err);
    cr_expect(rl->t_0_100 > r->t_0_100, "laden is slower");
    cr_expect(rl->gears[0].grade_power < r->gears[0].grade_power, "laden climbs less");
    cr_expect(rl->fuel[1].gears[4].l_per_100km > r->fuel[1].gears[4].l_per_100km,
              "laden burns more");
    ch_perf_result_free(rl);
    ch_perf_result_free(r);
    ch_vehicle_free(v);
}

Test(perf_invariants, takeoff_energy_grows_with_the_grade) {
    ch_vehicle* v = load("van", NULL, 0);
    ch_perf_result* r;
    ch_error err;
    CH_ASSERT_OK(ch_perf_analyze(v, NULL, &r, &err), &err);
    cr_assert(r->takeoff[0].ok && r->takeoff[1].ok);
    cr_expect(r->takeoff[1].time > r->takeoff[0].time, "longer slip uphill");
    cr_expect(r->takeoff[1].clutch_energy > r->takeoff[0].clutch_energy, "more heat uphill");
    // the heat exceeds the kinetic energy at lock-up over eta (some work goes into resistance)
    double ke = 0.5 * r->model.mass_wheels * r->takeoff[0].speed * r->takeoff[0].speed;
    cr_expect(r->takeoff[0].clutch_energy > ke / 0.93 * 0.999, "clutch energy %g vs %g",
              r->takeoff[0].clutch_energy, ke / 0.93);
    CH_EXPECT_REL(r->takeoff[0].speed * r->model.ratio[0] * r->model.final_drive /
                      r->model.wheel_radius,
                  r->takeoff[0].launch_speed, 1e-9, "lock-up when both sides turn together");
    ch_perf_result_free(r);
    ch_vehicle_free(v);
}

Test(perf_invariants, every_builtin_vehicle_with_a_drive_runs) {
    char names[32][CH_NAME_LEN];
    int n = ch_vehicle_builtin_names(names, 32);
    cr_assert(n >= 4);
    for (int i = 0; i < n; i++) {
        ch_vehicle* v = load(names[i], NULL, 0);
        if (!v->engine.present && !v->motor.present) {
            ch_vehicle_free(v);
            continue;
        }
        ch_perf_result* r;
        ch_error err;
        CH_ASSERT_OK(ch_perf_analyze(v, NULL, &r, &err), &err);
        cr_expect(isfinite(r->max_speed) && r->max_speed > 0, "%s: v_max", names[i]);
        ch_perf_result_free(r);
        ch_cycle_result* c = run(v, "wltc3b");
        CH_EXPECT_REL(c->energy_wheels, c->energy_road_load, 1e-9, names[i]);
        ch_cycle_result_free(c);
        ch_vehicle_free(v);
    }
}

Test(perf_invariants, series_hybrid_balances_too) {
    const char* series[] = {"hybrid.kind=series"};
    ch_vehicle* v = load("saloon-hybrid", series, 1);
    for (int k = 0; k < 5; k++) {
        ch_cycle_result* r = run(v, cycles[k]);
        cr_expect_eq(r->drive, CH_DRIVE_SERIES);
        CH_EXPECT_REL(r->energy_wheels, r->energy_road_load, 1e-9, cycles[k]);
        double dsoc = r->soc_end - r->soc_start;
        if (dsoc != 0)
            cr_expect((dsoc > 0) == (r->fuel_mass < r->fuel_mass_uncorrected),
                      "%s: correction sign", cycles[k]);
        cr_expect(r->soc_end > 0.30 && r->soc_end < 0.80, "%s: window (%g)", cycles[k], r->soc_end);
        ch_cycle_result_free(r);
    }
    ch_vehicle_free(v);
}

// A vehicle through a manoeuvre (docs/sim.md "Command, JSON and outputs"): build the model, run
// the manoeuvre once, or as the standard's series for the sine-dwell (UN R140 Annex 3: A from
// the slowly increasing steer, then 1.5 A in steps of 0.5 A to the final amplitude, in both
// directions), and compute the metrics.
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "chassis/simulate.h"
#include "chassis/units.h"
#include "sim/simulate_signals.h"

void ch_sim_simulate_opts_init(ch_sim_simulate_opts* o) {
    memset(o, 0, sizeof *o);
    o->model = CH_SIM_14DOF;
    o->integrator = CH_SIM_SEMI_IMPLICIT;
    o->dt = 1e-3;
    o->duration = NAN;
    o->speed = NAN;
    o->transient_slip = 1;
    o->record_every = 1;
}

void ch_sim_simulation_free(ch_sim_simulation* s) {
    if (!s) return;
    ch_sim_result_free(&s->run);
    ch_free(s);
}

// a built-in manoeuvre's name (only built-ins have a description)
static int is_builtin(const char* name) {
    return ch_sim_manoeuvre_description(name) != NULL;
}

// the manoeuvre asked, with the options' speed and duration on top
static ch_status make_manoeuvre(const ch_vehicle* v, const ch_sim_simulate_opts* o,
                                const ch_sim_manoeuvre_params* p, ch_sim_manoeuvre** out,
                                ch_error* err) {
    ch_status st = is_builtin(o->manoeuvre) ? ch_sim_manoeuvre_builtin(o->manoeuvre, v, p, out, err)
                                            : ch_sim_manoeuvre_load(o->manoeuvre, v, out, err);
    if (st != CH_OK) return st;
    if (isfinite(o->duration)) (*out)->duration = o->duration;
    return CH_OK;
}

// one run of man on model from straight running at the manoeuvre's speed; res is the caller's
static ch_status run_once(ch_sim_model* model, const ch_sim_manoeuvre* man,
                          const ch_sim_simulate_opts* o, ch_sim_simulation* s,
                          ch_sim_result* res, ch_error* err) {
    ch_sim_driver drv;
    ch_status st = ch_sim_driver_init(&drv, man, model, err);
    if (st != CH_OK) return st;
    ch_sim_controls u;
    ch_sim_controls_init(&u);
    ch_sim_motion m0 = {.speed = man->speed, .u = man->speed};
    ch_sim_driver_step(&drv, &m0, &u); // the commands at t = 0 (gear, the speed's force)
    double y0[CH_SIM_MAX_STATES];
    ch_sim_model_set_road(model, man->road);
    st = ch_sim_model_initial(model, man->speed, &u, y0, err);
    if (st != CH_OK) return st;
    st = ch_sim_driver_init(&drv, man, model, err);
    if (st != CH_OK) return st;
    ch_sim_run_opts ro;
    ch_sim_run_opts_init(&ro);
    ro.integrator = o->integrator;
    ro.dt = o->dt;
    ro.duration = man->duration;
    ro.record_every = o->record_every > 0 ? o->record_every : 1;
    ro.driver = ch_sim_driver_step;
    ro.driver_user = &drv;
    ro.stop_at_rest = man->stop_at_rest;
    ro.progress = o->progress;
    ro.progress_user = o->progress_user;
    st = ch_sim_run(model, y0, &u, &ro, res, err);
    ch_sim_model_set_road(model, NULL); // the manoeuvre's road goes with the manoeuvre
    s->steps += res->steps;
    s->duration += res->t_end;
    s->n_runs++;
    for (int i = 0; i < res->warnings.count; i++)
        ch_warnings_add(&s->warnings, "%s", res->warnings.text[i]);
    return st;
}

// what the metrics need of the vehicle: the steered axle's ratio, the wheelbase, and the width
// over the tires (the widest track plus one tire's width, 0.2 m for a car's tire: the vehicle
// file has no overall width; docs/sim.md)
static void metrics_opts_of(const ch_vehicle* v, double mass, ch_sim_metrics_opts* mo) {
    ch_sim_metrics_opts_init(mo, mass);
    const ch_unit* u = &v->units[0];
    double track = 0.0;
    for (int k = 0; k < u->n_axles; k++) {
        if (u->axles[k].steered && !isfinite(mo->steering_ratio))
            mo->steering_ratio = u->axles[k].steering_ratio;
        track = fmax(track, u->axles[k].track);
    }
    mo->wheelbase = u->wheelbase;
    if (track > 0) mo->width = track + 0.2;
}

// keep res as the simulation's shown run (the previous one is released)
static void keep_run(ch_sim_simulation* s, ch_sim_result* res) {
    ch_sim_result_free(&s->run);
    s->run = *res;
    memset(res, 0, sizeof *res);
}

static ch_status single(const ch_vehicle* v, ch_sim_model* model,
                        const ch_sim_simulate_opts* o, ch_sim_simulation* s, ch_error* err) {
    ch_sim_manoeuvre_params p;
    ch_sim_manoeuvre_params_init(&p);
    p.speed = o->speed;
    p.train = o->model == CH_SIM_ARTICULATED;
    ch_sim_manoeuvre* man = NULL;
    ch_status st = make_manoeuvre(v, o, &p, &man, err);
    if (st != CH_OK) return st;
    snprintf(s->manoeuvre, sizeof s->manoeuvre, "%s", man->name);
    s->speed = man->speed;
    s->mu = man->road ? ch_sim_road_mu_max(man->road) : 1.0;
    ch_sim_result res;
    st = run_once(model, man, o, s, &res, err);
    if (st == CH_OK && man->metrics != CH_SIM_METRICS_NONE) {
        // a run cut short (--duration) keeps its history; its metrics are then absent
        ch_error e;
        ch_error_clear(&e);
        ch_sim_metrics_opts mo;
        metrics_opts_of(v, s->mass, &mo);
        ch_status ms = ch_sim_metrics_compute_opts(&res, man, &mo, &s->metrics, &e);
        s->has_metrics = ms == CH_OK;
        if (ms == CH_E_NO_SOLUTION) ch_warnings_add(&s->warnings, "no metrics: %s", e.msg);
        else if (ms != CH_OK) st = ch_error_set(err, ms, e.file, e.line, e.key, "%s", e.msg);
    }
    keep_run(s, &res);
    ch_sim_manoeuvre_free(man);
    return st;
}

// UN R140 Annex 3: the final amplitude is the greater of 6.5 A and 270 deg, and at most 300 deg
static int sine_dwell_series(double a, double* amps, int max) {
    double last = fmax(6.5 * a, 270.0 * CH_RAD_PER_DEG);
    if (last > 300.0 * CH_RAD_PER_DEG) last = 300.0 * CH_RAD_PER_DEG;
    int n = 0;
    for (int k = 3; n < max; k++) { // 1.5 A, 2.0 A, ...
        double amp = 0.5 * k * a;
        if (amp >= last - 1e-9) {
            amps[n++] = last;
            break;
        }
        amps[n++] = amp;
    }
    return n;
}

static ch_status sine_dwell(const ch_vehicle* v, ch_sim_model* model,
                            const ch_sim_simulate_opts* o, ch_sim_simulation* s, ch_error* err) {
    // A from the slowly increasing steer at the sine-dwell's speed
    ch_sim_manoeuvre_params p;
    ch_sim_manoeuvre_params_init(&p);
    p.speed = isfinite(o->speed) ? o->speed : 80.0 / CH_KMH_PER_MPS;
    p.steer_rate = 13.5 * CH_RAD_PER_DEG; // UN R140 Annex 3: the slowly increasing steer
    p.train = o->model == CH_SIM_ARTICULATED;
    ch_sim_manoeuvre* sis = NULL;
    ch_status st = ch_sim_manoeuvre_builtin("ramp-steer", v, &p, &sis, err);
    if (st != CH_OK) return st;
    ch_sim_result res;
    double a = NAN;
    st = run_once(model, sis, o, s, &res, err);
    if (st == CH_OK) st = ch_sim_sine_dwell_amplitude_a(&res, sis, &a, err);
    ch_sim_result_free(&res);
    ch_sim_manoeuvre_free(sis);
    if (st != CH_OK) return st;

    ch_sim_sine_dwell_metrics* m = &s->metrics.m.sine_dwell;
    s->metrics.kind = CH_SIM_METRICS_SINE_DWELL;
    m->amplitude_a_deg = ch_deg(a);
    m->pass = 1;
    double amps[CH_SIM_MAX_AMPLITUDES / 2];
    int n = sine_dwell_series(a, amps, CH_SIM_MAX_AMPLITUDES / 2);
    p.steer_rate = NAN;
    for (int dir = 0; dir < 2 && st == CH_OK; dir++)
        for (int k = 0; k < n && st == CH_OK; k++) {
            p.amplitude = dir == 0 ? amps[k] : -amps[k]; // the second series steers right first
            p.direction = dir == 0 ? 1.0 : -1.0;
            ch_sim_manoeuvre* man = NULL;
            st = make_manoeuvre(v, o, &p, &man, err);
            if (st != CH_OK) break;
            if (dir == 0 && k == 0) {
                snprintf(s->manoeuvre, sizeof s->manoeuvre, "%s", man->name);
                s->speed = man->speed;
                s->mu = man->road ? ch_sim_road_mu_max(man->road) : 1.0;
            }
            st = run_once(model, man, o, s, &res, err);
            ch_sim_sine_dwell_amplitude* out = &m->amplitudes[m->n];
            if (st == CH_OK)
                st = ch_sim_sine_dwell_amplitude_metrics(&res, man, s->mass,
                                                         amps[k] >= 5.0 * a - 1e-9, out, err);
            if (st == CH_OK) {
                m->pass = m->pass && out->pass;
                m->n++;
            }
            keep_run(s, &res);
            ch_sim_manoeuvre_free(man);
        }
    s->has_metrics = st == CH_OK;
    return st;
}

static ch_status check_opts(const ch_sim_simulate_opts* o, ch_error* err) {
    if (!o->manoeuvre || !o->manoeuvre[0])
        return ch_error_set(err, CH_E_INVALID_ARG, "", 0, "", "--manoeuvre is required");
    if (!ch_sim_model_kind_name(o->model))
        return ch_error_set(err, CH_E_INVALID_ARG, "", 0, "", "unknown model");
    if (!ch_sim_integrator_name(o->integrator))
        return ch_error_set(err, CH_E_INVALID_ARG, "", 0, "", "unknown integrator");
    return CH_OK;
}

static void describe_model(const ch_sim_model* model, ch_sim_simulation* s) {
    s->dof = ch_sim_model_dof(model);
    s->n_states = ch_sim_model_states(model);
    for (int i = 0; i < s->n_states; i++) {
        const ch_sim_slot* sl = ch_sim_model_slot(model, i);
        snprintf(s->state_names[i], sizeof s->state_names[i], "%s", sl->name);
        snprintf(s->state_units[i], sizeof s->state_units[i], "%s", sl->unit);
    }
    s->n_wheels = ch_sim_model_wheels(model);
    s->n_hinges = ch_sim_model_kind_of(model) == CH_SIM_ARTICULATED
                      ? ch_sim_model_vehicle(model)->n_units - 1 : 0;
    for (int i = 0; i < s->n_wheels; i++)
        snprintf(s->wheel_names[i], sizeof s->wheel_names[i], "%s", ch_sim_model_wheel_name(model, i));
    s->mass = ch_sim_model_mass(model);
}

ch_status ch_sim_simulate(const ch_vehicle* v, const ch_sim_simulate_opts* o,
                          ch_sim_simulation** out, ch_error* err) {
    if (!v || !o || !out) return ch_error_set(err, CH_E_INVALID_ARG, "", 0, "", "no vehicle");
    *out = NULL;
    ch_status st = check_opts(o, err);
    if (st != CH_OK) return st;
    ch_sim_simulation* s = ch_calloc(1, sizeof *s);
    if (!s) return ch_error_set(err, CH_E_NOMEM, "", 0, "", "out of memory for a simulation");
    snprintf(s->vehicle, sizeof s->vehicle, "%s", v->name);
    snprintf(s->model, sizeof s->model, "%s", ch_sim_model_kind_name(o->model));
    snprintf(s->integrator, sizeof s->integrator, "%s", ch_sim_integrator_name(o->integrator));
    snprintf(s->signals, sizeof s->signals, "%s", o->signals ? o->signals : "");
    if (!is_builtin(o->manoeuvre)) snprintf(s->manoeuvre_file, sizeof s->manoeuvre_file, "%s", o->manoeuvre);
    s->dt = o->dt;
    s->laden = o->laden;
    s->csv_rate = o->csv_rate;

    ch_sim_model_opts mo;
    ch_sim_model_opts_init(&mo);
    mo.kind = o->model;
    mo.laden = o->laden;
    mo.transient_slip = o->transient_slip;
    ch_sim_model* model = NULL;
    ch_error build_err;
    ch_error_clear(&build_err);
    st = ch_sim_model_build(v, &mo, &model, &build_err);
    if (st != CH_OK && err) *err = build_err;
    // a model built with a reservation (an articulated vehicle's motor unit alone) says so
    if (st == CH_OK && build_err.msg[0])
        ch_warnings_add(&s->warnings, "%s", strncmp(build_err.msg, "warning: ", 9) == 0 ? build_err.msg + 9 : build_err.msg);
    if (st == CH_OK) {
        describe_model(model, s);
        sim_column cols[SIM_MAX_COLUMNS];
        if (sim_columns_select(o->signals, (const char(*)[8])s->wheel_names, s->n_wheels, s->n_hinges, cols, SIM_MAX_COLUMNS, err) < 0)
            st = CH_E_INVALID_ARG;
    }
    if (st == CH_OK) {
        st = strcmp(o->manoeuvre, "sine-dwell") == 0 ? sine_dwell(v, model, o, s, err)
                                                     : single(v, model, o, s, err);
    }
    ch_sim_model_free(model);
    if (st != CH_OK) {
        ch_sim_simulation_free(s);
        return st;
    }
    *out = s;
    return CH_OK;
}

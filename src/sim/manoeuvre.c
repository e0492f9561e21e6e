// The manoeuvres' common part: time tables, the names and descriptions of the built-ins, the
// parameters' defaults, a new manoeuvre and its release (docs/sim.md, "Manoeuvre file").
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "chassis/chassis.h"
#include "sim/manoeuvre_internal.h"

double ch_sim_table_at(const ch_sim_table* tab, double t) {
    if (!tab || tab->n <= 0)
        return 0.0;
    int n = tab->n < CH_SIM_TABLE_MAX ? tab->n : CH_SIM_TABLE_MAX;
    if (!(t > tab->t[0])) // also NaN: the first value
        return tab->v[0];
    if (t >= tab->t[n - 1])
        return tab->v[n - 1];
    int lo = 0, hi = n - 1; // t[lo] < t < t[hi]: bisection, no allocation
    while (hi - lo > 1) {
        int mid = lo + (hi - lo) / 2;
        if (tab->t[mid] <= t)
            lo = mid;
        else
            hi = mid;
    }
    double w = (t - tab->t[lo]) / (tab->t[hi] - tab->t[lo]);
    return tab->v[lo] + w * (tab->v[hi] - tab->v[lo]);
}

int sim_table_add(ch_sim_table* tab, double t, double v) {
    if (tab->n >= CH_SIM_TABLE_MAX || (tab->n > 0 && !(t > tab->t[tab->n - 1])))
        return -1;
    tab->t[tab->n] = t;
    tab->v[tab->n] = v;
    tab->n++;
    return 0;
}

//---------------------------------- names --------------------------------------------------------

static const struct {
    const char* name;
    const char* description;
} kinds[CH_SIM_METRICS_COUNT] = {
    {"none", "no standard's metrics"},
    {"step-steer", "ISO 7401 step input: a steering-wheel step in 0.15 s to the angle of 4 m/s^2 "
                   "steady lateral acceleration, 100 km/h"},
    {"sine-dwell", "UN R140 / FMVSS 126 sine with dwell: 0.7 Hz, 500 ms dwell at the second peak, "
                   "80 km/h, coasting; one amplitude a run"},
    {"constant-radius", "ISO 4138 constant radius: a 100 m circle followed by the driver, the speed "
                        "raised slowly"},
    {"ramp-steer", "ISO 4138 constant speed, slowly increasing steer (UN R140's at 80 km/h, "
                   "13.5 deg/s finds A)"},
    {"frequency-response", "ISO 7401 continuous sinusoidal input: a 0.1-4 Hz chirp of small "
                           "amplitude, 100 km/h"},
    {"j-turn", "NHTSA NCAP J-turn (68 FR 59250): a steer of 8 A at 1000 deg/s, held"},
    {"fishhook", "NHTSA NCAP fishhook 1a (68 FR 59250): 6.5 A at 720 deg/s, reversed at the roll "
                 "rate's zero, 3 s dwell"},
    {"brake-straight", "straight-line stop from 100 km/h, full pedal after 0.5 s, uniform or split "
                       "friction"},
    {"brake-in-turn", "ISO 7975 braking in a turn: 100 m radius at 4 m/s^2, then a brake step with "
                      "the steering held"},
    {"lift-off-in-turn", "ISO 9816 power-off in a turn: 100 m radius at 4 m/s^2, then the throttle "
                         "released with the steering held"},
    {"acceleration", "full throttle from rest, upshifts at the maximum-power speed"},
    {"crosswind", "ISO 12021 crosswind sensitivity: a gust zone crossed at 100 km/h, steering held"},
    {"road", "straight running at 100 km/h on an ISO 8608 class C road (seeded), for ISO 2631"},
    {"lane-change", "ISO 3888-1 double lane change at 80 km/h as an open-loop steering table"},
};

const char* ch_sim_metrics_kind_name(ch_sim_metrics_kind k) {
    return (k >= 0 && k < CH_SIM_METRICS_COUNT) ? kinds[k].name : NULL;
}

ch_sim_metrics_kind ch_sim_metrics_kind_from_name(const char* name) {
    for (int k = 0; name && k < CH_SIM_METRICS_COUNT; k++)
        if (strcmp(name, kinds[k].name) == 0)
            return (ch_sim_metrics_kind)k;
    return CH_SIM_METRICS_COUNT;
}

int ch_sim_manoeuvre_names(const char** names, int max) {
    int n = 0; // every kind but "none", in the order of the enumeration
    for (int k = 1; k < CH_SIM_METRICS_COUNT; k++, n++)
        if (names && n < max)
            names[n] = kinds[k].name;
    return n;
}

const char* ch_sim_manoeuvre_description(const char* name) {
    ch_sim_metrics_kind k = ch_sim_metrics_kind_from_name(name);
    return (k > CH_SIM_METRICS_NONE && k < CH_SIM_METRICS_COUNT) ? kinds[k].description : NULL;
}

//---------------------------------- parameters and lifetime --------------------------------------

void ch_sim_manoeuvre_params_init(ch_sim_manoeuvre_params* p) {
    p->speed = p->duration = p->amplitude = p->target_lateral_acc = NAN;
    p->path_radius = p->mu = p->split_mu_left = p->split_mu_right = NAN;
    p->steer_rate = p->brake_pedal = p->direction = p->train = NAN;
}

ch_status sim_manoeuvre_new(const char* name, ch_sim_metrics_kind kind, ch_sim_manoeuvre** out,
                            ch_error* err) {
    ch_sim_manoeuvre* m = ch_calloc(1, sizeof *m);
    *out = m;
    if (!m)
        return ch_error_set(err, CH_E_NOMEM, "", 0, "", "out of memory for a manoeuvre");
    snprintf(m->name, sizeof m->name, "%s", name ? name : "");
    m->metrics = kind;
    m->duration = 10.0;
    m->path_until = INFINITY;
    m->hold_speed_until = INFINITY;
    return CH_OK;
}

void ch_sim_manoeuvre_free(ch_sim_manoeuvre* m) {
    if (!m)
        return;
    ch_sim_road_free(m->road);
    ch_free(m);
}

//---------------------------------- what the manoeuvres read of a vehicle ------------------------

double sim_vehicle_steering_ratio(const ch_vehicle* v, int* steered) {
    double tau = NAN;
    int any = 0;
    for (int i = 0; v && v->n_units > 0 && i < v->units[0].n_axles; i++) {
        const ch_axle* a = &v->units[0].axles[i];
        if (a->steered) {
            any = 1;
            if (isnan(tau) && a->steering_ratio > 0 && isfinite(a->steering_ratio))
                tau = a->steering_ratio;
        }
    }
    if (steered)
        *steered = any;
    return isnan(tau) ? 1.0 : tau; // as ch. 25's analysis: 1 when the file gives none
}

// the rolling radius of the first driven axle's tire (of the first axle without one)
static double driven_radius(const ch_vehicle* v) {
    const ch_unit* u = &v->units[0];
    for (int i = 0; i < u->n_axles; i++)
        if (u->axles[i].driven && u->axles[i].tire.rolling_radius > 0)
            return u->axles[i].tire.rolling_radius;
    return u->n_axles > 0 ? u->axles[0].tire.rolling_radius : NAN;
}

int sim_vehicle_gear_for_speed(const ch_vehicle* v, double speed) {
    if (!v || v->n_units < 1 || v->transmission.n_gears < 1)
        return 1;
    const ch_transmission* tr = &v->transmission;
    double re = driven_radius(v), idle = v->engine.present ? v->engine.idle_speed : NAN;
    double low = 1.5 * (idle > 0 ? idle : 83.8); // 1.5 x idle; 800 rpm when not given
    int gear = 1;
    for (int g = 1; g <= tr->n_gears && g <= CH_MAX_GEARS && re > 0; g++)
        if (speed / re * tr->ratios[g - 1] * tr->final_drive >= low) // 23.3: omega_e = V tau / Re
            gear = g;
    return gear;
}

// The non-linear articulated model (docs/sim.md, "articulated"; G&M 29.5, 25.17-25.18): what
// it reads from the vehicle, once. The kinematics and the equations are in art_rhs.c, the
// outputs in art_outputs.c.
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "chassis/articulated.h"
#include "chassis/handling.h"
#include "chassis/tire.h"
#include "handling/handling_internal.h"
#include "sim/art_model.h"

static double or_default(double x, double d) { return isfinite(x) ? x : d; }

static void art_free(void* impl) {
    art_model* a = impl;
    if (!a) return;
    sim_driveline_free(&a->dl);
    ch_free(a);
}

static ch_status refuse(const ch_vehicle* v, ch_error* err, const char* key, const char* why) {
    return ch_error_set(err, CH_E_INVALID_INPUT, ch_vehicle_file(v), ch_vehicle_line_of(v, key),
                        key, "the articulated model cannot take this vehicle: %s", why);
}

static void axle_key(char* key, size_t size, int unit, int axle, const char* field) {
    if (unit == 0) snprintf(key, size, "axles[%d].%s", axle, field);
    else snprintf(key, size, "trailers[%d].axles[%d].%s", unit - 1, axle, field);
}

// the supports of a unit: the motor unit stands on its first axle and its rear group, a towed
// unit on its hitch and its axle group (as ch. 20 shares the static loads)
static double group_x(const art_model* a, int k, int first) {
    double s = 0.0;
    int n = 0;
    for (int i = 0; i < a->n_wheels; i += 2)
        if (a->wh[i].unit == k && (k > 0 || (first ? a->wh[i].axle == 0 : a->wh[i].axle > 0))) {
            s += a->wh[i].x;
            n++;
        }
    return n ? s / n : 0.0;
}

// a vertical load change df [N] at x ahead of unit k's centre of mass onto the wheel stations
// (the lever rule between the unit's two supports; a towed unit's hitch share onto the unit
// before it), added to each station's `transfer` times scale
static void distribute(art_model* a, int k, double x, double df) {
    double xf = k == 0 ? group_x(a, 0, 1) : a->un[k].d, xr = group_x(a, k, 0);
    double front = (x - xr) / (xf - xr) * df, rear = df - front;
    int n_rear = 0;
    for (int i = 0; i < a->n_wheels; i += 2)
        n_rear += a->wh[i].unit == k && (k > 0 || a->wh[i].axle > 0);
    for (int i = 0; i < a->n_wheels; i++) {
        art_wheel* w = &a->wh[i];
        if (w->unit != k) continue;
        if (k == 0 && w->axle == 0) w->transfer += 0.5 * front;
        else w->transfer += 0.5 * rear / n_rear;
    }
    if (k > 0) distribute(a, k - 1, -a->un[k - 1].h, front);
}

// the longitudinal load transfer (23.1): each unit's inertia moment m_k a_x h_k taken by its
// two supports, per unit of a_x
static void longitudinal_transfer(art_model* a) {
    for (int k = 0; k < a->n_units; k++) {
        double xf = k == 0 ? group_x(a, 0, 1) : a->un[k].d, xr = group_x(a, k, 0);
        double m = a->un[k].mass * a->un[k].height / (xf - xr);
        distribute(a, k, xf, -m);
        distribute(a, k, xr, m);
    }
}

// the shares of a commanded longitudinal force (as the single-track model): drive on the
// driven axles of the motor unit (the transmission's front share when two are), else by the
// static loads; braking by the installed brake torques of every station
static void force_shares(const ch_vehicle* v, art_model* a) {
    int n_driven = 0;
    for (int k = 0; k < v->units[0].n_axles; k++) n_driven += v->units[0].axles[k].driven;
    double load0 = 0.0, brake = 0.0;
    for (int i = 0; i < a->n_motor_wheels; i++) load0 += a->wh[i].load;
    for (int i = 0; i < a->n_wheels; i++) brake += a->wh[i].brake_full / a->wh[i].radius;
    for (int i = 0; i < a->n_wheels; i++) {
        art_wheel* w = &a->wh[i];
        if (w->unit == 0) {
            double share = n_driven ? (v->units[0].axles[w->axle].driven ? 0.5 / n_driven : 0.0)
                                    : w->load / load0;
            if (n_driven == 2 && v->units[0].axles[w->axle].driven &&
                isfinite(v->transmission.front_torque_share))
                share = 0.5 * (w->axle == 0 ? v->transmission.front_torque_share
                                            : 1.0 - v->transmission.front_torque_share);
            w->drive_share = share;
        }
        w->brake_share = brake > 0 ? w->brake_full / w->radius / brake : 1.0 / a->n_wheels;
    }
}

// the brake torque at full pedal of each station: the motor unit's from sim_brakes (ch. 24),
// a towed unit's from its brake geometry at the line pressure, else (an overrun brake, no
// geometry) 1 g on the station's static load; without brake data 1 g on every station
static void brake_torques(const ch_vehicle* v, int laden, art_model* a) {
    ch_error ignored;
    a->has_brakes = sim_brakes_build(v, laden, a->n_motor_wheels, &a->br, &ignored) == CH_OK;
    for (int i = 0; i < a->n_wheels; i++) {
        art_wheel* w = &a->wh[i];
        const ch_axle* ax = &v->units[w->unit].axles[w->axle];
        double one_g = w->load * w->radius;
        if (w->unit == 0) {
            w->brake_full = a->has_brakes ? a->br.torque_at_full[i] : one_g;
            continue;
        }
        double kt = ax->brake_piston_area * ax->brake_factor * ax->brake_effective_radius;
        if (ax->brake == CH_BRAKE_NONE) w->brake_full = 0.0;
        else if (a->has_brakes && isfinite(kt) && kt > 0 && isfinite(a->br.max_pressure))
            w->brake_full = kt * a->br.max_pressure;
        else w->brake_full = one_g;
    }
}

static ch_status read_unit(const ch_vehicle* v, const ch_sim_model_opts* o,
                           const ch_articulated* lin, int k, art_model* a, int* first_axle,
                           ch_error* err) {
    const ch_unit* un = &v->units[k];
    ch_mass_state ms = ch_vehicle_mass(v, k, o->laden);
    char key[80];
    if (!(ms.Jx > 0) || !isfinite(ms.Jx)) {
        snprintf(key, sizeof key, k == 0 ? "body.Jx" : "trailers[%d].body.Jx", k - 1);
        return refuse(v, err, key, "each unit needs its roll moment of inertia");
    }
    art_unit* u = &a->un[k];
    u->mass = lin->units[k].mass;
    u->jz = lin->units[k].yaw_inertia;
    u->jx = ms.Jx;
    u->d = lin->units[k].cg_behind_hitch;
    u->h = lin->units[k].hitch_behind_cg;
    u->height = ms.height;
    u->k_hitch = k > 0 && un->hitch.kind == CH_HITCH_FIFTH_WHEEL
                     ? or_default(un->hitch.roll_stiffness, ART_FIFTH_WHEEL_ROLL)
                     : 0.0;
    double area = un->has_aero ? or_default(un->aero.frontal_area, 0.0) : 0.0;
    u->area_cx = area * (un->has_aero ? or_default(un->aero.cx, 0.0) : 0.0);
    if (k == 0 && un->has_aero) { // the reference length: the wheelbase where none is given
        u->area_cy_b = area * or_default(un->aero.cy_beta, 0.0);
        u->area_cmz_b = area * or_default(un->aero.reference_length, un->wheelbase) *
                        or_default(un->aero.cmz_beta, 0.0);
    }
    double loads[CH_MAX_AXLES];
    ch_handling_static_loads(v, k, o->laden, 1, loads);
    ch_handling_axle hx[CH_MAX_AXLES];
    int na;
    ch_status st = ch_handling_axles_at(v, k, o->laden, loads, 0.0, hx, &na, err);
    if (st != CH_OK) return st;
    if (a->n_wheels + 2 * na > CH_SIM_MAX_WHEELS)
        return ch_error_set(err, CH_E_UNSUPPORTED, ch_vehicle_file(v), 0, "units",
                            "the articulated model takes at most %d wheel stations",
                            CH_SIM_MAX_WHEELS);
    // the roll axis under the centre of mass: the supports' roll-centre heights weighted by
    // their static loads (the hitch of a towed unit at its height)
    double hw = 0.0, w_sum = 0.0;
    if (k > 0) {
        hw = ms.hitch_load * un->hitch.height;
        w_sum = ms.hitch_load;
    }
    for (int j = 0; j < na; j++) {
        const ch_axle* ax = &un->axles[j];
        double t = ax->track;
        if (!(ax->tire.rolling_radius > 0)) {
            axle_key(key, sizeof key, k, j, "tire.rolling_radius");
            return refuse(v, err, key, "a tire needs its rolling radius");
        }
        if (!(t > 0)) {
            axle_key(key, sizeof key, k, j, "track");
            return refuse(v, err, key, "each axle needs its track");
        }
        double h_rc = or_default(ax->roll_centre_height, 0.0);
        hw += loads[j] * h_rc;
        w_sum += loads[j];
        ch_tire_linear_props lp;
        double tire_load = hx[j].tire_load;
        if (ch_tire_linear_props_at(&ax->tire.model, tire_load, 0.0, &lp, err) != CH_OK) {
            axle_key(key, sizeof key, k, j, "tire");
            return refuse(v, err, key, "its tire has no linear properties at the static load");
        }
        double roll_k = or_default(ax->roll_stiffness,
                                   ax->suspension_stiffness * t * t / 2 +
                                       or_default(ax->anti_roll_stiffness, 0.0));
        double ratio = or_default(ax->steering_ratio, a->steering_ratio);
        // the spins need the wheels' inertia: the motor unit's own; a towed unit's, where its
        // file gives none, assumed as the motor unit's front wheel (with its tire, hub and
        // brake, of the same class of vehicle; docs/sim.md)
        double jw = k > 0 && !(ax->wheel_inertia > 0) ? v->units[0].axles[0].wheel_inertia
                                                       : ax->wheel_inertia;
        if (!(jw > 0)) {
            axle_key(key, sizeof key, k > 0 ? 0 : k, k > 0 ? 0 : j, "wheel_inertia");
            return refuse(v, err, key, "the wheels' spins need their inertia");
        }
        for (int s = 0; s < 2; s++) {
            art_wheel* w = &a->wh[a->n_wheels];
            char* name = a->wheel_names[a->n_wheels];
            a->n_wheels++;
            char lr = s == 0 ? 'L' : 'R';
            if (k == 0 && j < 2) snprintf(name, 8, "%c%c", j == 0 ? 'F' : 'R', lr);
            else snprintf(name, 8, "%d%c", (*first_axle + j + 1) % 100, lr);
            w->unit = k;
            w->axle = j;
            w->tire = &ax->tire.model;
            w->x = hx[j].x;
            w->y = (s == 0 ? 0.5 : -0.5) * t;
            w->load = 0.5 * loads[j];
            w->n_tires = ax->twin ? 2.0 : 1.0;
            w->c_kappa = w->n_tires * lp.longitudinal_stiffness;
            w->c_lin = 0.5 * lin->units[k].axles[j].cornering_stiffness;
            w->mu_x = hx[j].mu_x > 0 ? hx[j].mu_x : 1.0;
            // assumed where the tire gives none: sigma_alpha ~ R_e (as the 14-DOF model)
            w->sigma = lp.relaxation_length > 0 ? lp.relaxation_length : ax->tire.rolling_radius;
            w->radius = ax->tire.rolling_radius;
            // assumed where the tire gives none: sigma_kappa ~ R_e / 2 (as the 14-DOF model)
            w->sigma_k = lp.relaxation_length_x > 0 ? lp.relaxation_length_x : 0.5 * w->radius;
            w->jw = w->n_tires * jw;
            w->steer = k == 0 && ax->steered ? 1.0 / ratio : 0.0;
            // the elasto-kinematic steer (25.12-25.13) of the vehicle's tires; the linear
            // tires have it in their stiffness (ch_articulated_from_vehicle's 25.13)
            if (!o->linear_tires) {
                w->roll_steer = or_default(ax->roll_steer, 0.0);
                w->compl_steer = or_default(ax->compliance_steer, 0.0);
                w->steer_compl = ax->steered ? or_default(ax->steering_compliance, 0.0) : 0.0;
                w->trail = or_default(ax->caster_trail, 0.0);
                a->compliant |= w->compl_steer != 0 || w->steer_compl != 0;
            }
            w->f0 = or_default(ax->tire.f0, 0.0);
            w->k_roll = or_default(ax->tire.K, 0.0);
            w->roll_k = or_default(roll_k, 0.0);
            w->roll_c = or_default(ax->suspension_damping, 0.0) * t * t / 2;
            w->track = t;
            w->h_rc = h_rc;
        }
    }
    u->h_roll = ms.height - (w_sum > 0 ? hw / w_sum : 0.0);
    *first_axle += na;
    return CH_OK;
}

static void name_slots(art_model* a) {
    int n = a->n_units, i = 0;
    static const char* const first[3] = {"X_m", "Y_m", "psi_rad"};
    static const char* const rates[3] = {"u_mps", "v_mps", "r_radps"};
    for (int j = 0; j < 3; j++) snprintf(a->names[i++], CH_SIM_NAME_LEN, "%s", first[j]);
    for (int k = 1; k < n; k++) snprintf(a->names[i++], CH_SIM_NAME_LEN, "art%d_rad", k + 1);
    for (int k = 0; k < n; k++)
        snprintf(a->names[i++], CH_SIM_NAME_LEN, k ? "phi%d_rad" : "phi_rad", k + 1);
    for (int j = 0; j < 3; j++) snprintf(a->names[i++], CH_SIM_NAME_LEN, "%s", rates[j]);
    for (int k = 1; k < n; k++) snprintf(a->names[i++], CH_SIM_NAME_LEN, "art%d_radps", k + 1);
    for (int k = 0; k < n; k++)
        snprintf(a->names[i++], CH_SIM_NAME_LEN, k ? "p%d_radps" : "p_radps", k + 1);
    a->i_om = i;
    for (int w = 0; w < a->n_wheels; w++)
        snprintf(a->names[i++], CH_SIM_NAME_LEN, "omega_%s_radps", a->wheel_names[w]);
    a->i_lag = i;
    a->i_kap = i + a->n_wheels;
    if (a->lag) {
        for (int w = 0; w < a->n_wheels; w++)
            snprintf(a->names[i++], CH_SIM_NAME_LEN, "alpha_%s_rad", a->wheel_names[w]);
        for (int w = 0; w < a->n_wheels; w++)
            snprintf(a->names[i++], CH_SIM_NAME_LEN, "kappa_%s", a->wheel_names[w]);
    }
    for (int j = 0; j < i; j++) {
        ch_sim_slot* s = &a->slots[j];
        s->name = a->names[j];
        int q = j < a->nw, lag = j >= a->i_lag, spin = j >= a->i_om && !lag;
        s->kind = lag ? CH_SIM_SLOT_LAG : q ? CH_SIM_SLOT_POSITION : CH_SIM_SLOT_VELOCITY;
        int base = lag || spin ? -1 : q ? j : j - a->nw;
        int metres = base == 0 || base == 1;
        s->unit = lag ? (j >= a->i_kap ? "-" : "rad")
                      : q ? (metres ? "m" : "rad") : (metres ? "m/s" : "rad/s");
    }
}

ch_status sim_articulated_build(const ch_vehicle* v, const ch_sim_model_opts* o, ch_sim_model* m,
                                ch_error* err) {
    if (v->n_units < 2)
        return refuse(v, err, "units",
                      "it needs a towed unit and this vehicle has one unit (`units`: use the "
                      "14dof or single-track model)");
    if (v->skid_steer)
        return refuse(v, err, "skid_steer", "a skid-steered vehicle turns by its sides' speeds");
    if (v->units[0].n_axles < 2) return refuse(v, err, "axles", "the motor unit needs two axles");
    ch_articulated lin;
    ch_status st = ch_articulated_from_vehicle(v, o->laden, &lin, err);
    if (st != CH_OK) return st;
    art_model* a = ch_calloc(1, sizeof *a);
    if (!a) return ch_error_set(err, CH_E_NOMEM, "", 0, "", "out of memory for a model");
    m->impl = a;
    m->ops = &articulated_ops; // from here the model frees a
    a->n_units = v->n_units;
    a->nw = 3 + 2 * v->n_units - 1;
    a->linear = o->linear_tires;
    a->lag = o->transient_slip;
    a->gravity = v->environment.gravity;
    a->steering_ratio = 1.0;
    for (int j = v->units[0].n_axles - 1; j >= 0; j--)
        if (v->units[0].axles[j].steered && v->units[0].axles[j].steering_ratio > 0)
            a->steering_ratio = v->units[0].axles[j].steering_ratio;
    int first_axle = 0;
    for (int k = 0; k < v->n_units && st == CH_OK; k++) {
        st = read_unit(v, o, &lin, k, a, &first_axle, err);
        if (k == 0) a->n_motor_wheels = a->n_wheels;
        a->mass += a->un[k].mass;
    }
    if (st != CH_OK) return st;
    a->rho = or_default(v->environment.air_density, 0.0);
    a->wind_speed = or_default(v->environment.wind_speed, 0.0);
    a->wind_angle = or_default(v->environment.wind_angle, 0.0);
    longitudinal_transfer(a);
    brake_torques(v, o->laden, a);
    force_shares(v, a);
    st = sim_driveline_build(v, a->n_motor_wheels, &a->dl, err);
    if (st != CH_OK) return st;
    name_slots(a);
    m->dof = a->nw;
    m->n_states = a->i_lag + (a->lag ? 2 * a->n_wheels : 0);
    m->slots = a->slots;
    m->n_wheels = a->n_wheels;
    for (int i = 0; i < a->n_wheels; i++) m->wheel_names[i] = a->wheel_names[i];
    m->mass = a->mass;
    m->gravity = a->gravity;
    return CH_OK;
}

void sim_articulated_rigid_roll(ch_sim_model* m, int rigid) {
    if (m && m->kind == CH_SIM_ARTICULATED) ((art_model*)m->impl)->rigid_roll = rigid;
}

const sim_model_ops articulated_ops = {
    .rhs = art_rhs,
    .signals = art_signals,
    .motion = art_motion,
    .initial = art_initial,
    .position_rates = art_position_rates,
    .lag_rates = art_lag_rates,
    .lag_coupling = art_lag_coupling,
    .sensors = sim_sensors_planar,
    .free_impl = art_free,
};

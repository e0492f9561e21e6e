// The steering-wheel angle of a steady turn of the whole train (docs/sim.md, "articulated"):
// what the built-in manoeuvres steer an articulated vehicle to. The linear train of 25.17
// (ch_articulated_steady_state) gives the first guess; the articulated model's own steady
// turn, with its non-linear tires, load transfers and roll, the angle: the speeds' derivatives
// zero with the train turning as one body (theta' = phi' = 0) at a_y = u r.
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multiroots.h>
#include <math.h>
#include <string.h>

#include "chassis/articulated.h"
#include "sim/art_model.h"
#include "sim/art_steer.h"
#include "sim/manoeuvre_internal.h"

#define LINEAR_AY 0.05 // [m/s^2] below it the linear train's angle (no non-linearity to find)
#define TURN_TOL 1e-9  // [m/s^2, rad/s^2] the steady turn's residual derivatives
#define TURN_ITER 400

// The steady turn at speed V and a_y = V r: unknowns v, theta_k, phi_k (their rates 0), the
// wheel spins, the steering-wheel angle and the longitudinal force F / (m g); residuals the
// derivatives of the speeds and spins (the positions' rates are the speeds, zero by
// construction). Started from 25.17's turn with the wheels rolling, so that a turn far from
// straight running converges (the general search of ch_sim_equilibrium_turn starts straight).
typedef struct turn_ctx {
    const ch_sim_model* m;
    const art_model* a;
    double speed, r;
    int n;                      // unknowns
    int slot[CH_SIM_MAX_STATES]; // the state of each unknown but the last two
} turn_ctx;

static void turn_state(const turn_ctx* c, const gsl_vector* x, double* y, ch_sim_controls* u) {
    const art_model* a = c->a;
    memset(y, 0, sizeof(double) * CH_SIM_MAX_STATES);
    y[a->nw] = c->speed;
    y[a->nw + 2] = c->r;
    for (int i = 0; i < c->n - 2; i++) y[c->slot[i]] = gsl_vector_get(x, (size_t)i);
    ch_sim_controls_init(u);
    u->steering_wheel_angle = gsl_vector_get(x, (size_t)(c->n - 2));
    u->longitudinal_force = gsl_vector_get(x, (size_t)(c->n - 1)) * c->m->mass * c->m->gravity;
}

static int turn_residual(const gsl_vector* x, void* p, gsl_vector* f) {
    const turn_ctx* c = p;
    const art_model* a = c->a;
    double y[CH_SIM_MAX_STATES];
    ch_sim_controls u;
    turn_state(c, x, y, &u);
    art_eval e;
    art_eval_at(c->m, y, &u, &e);
    int k = 0;
    for (int i = a->nw; i < a->i_lag; i++) gsl_vector_set(f, (size_t)k++, e.f[i]);
    for (int i = 0; i < k; i++)
        if (!isfinite(gsl_vector_get(f, (size_t)i))) return GSL_EBADFUNC;
    return GSL_SUCCESS;
}

// the articulated model m (no transient slip) in the steady turn; sw0, v0, theta0 the guess
static ch_status art_steady_turn(const ch_sim_model* m, double speed, double ay, double sw0,
                                 double v0, const double* theta0, double* sw, ch_error* err) {
    const art_model* a = m->impl;
    turn_ctx c = {.m = m, .a = a, .speed = speed, .r = ay / speed};
    int n = 0;
    c.slot[n++] = a->nw + 1; // v
    for (int k = 1; k < a->n_units; k++) c.slot[n++] = art_q_theta(k);
    for (int k = 0; k < a->n_units; k++) c.slot[n++] = art_q_phi(a, k);
    for (int i = 0; i < a->n_wheels; i++) c.slot[n++] = a->i_om + i;
    c.n = n + 2;
    gsl_vector* x = gsl_vector_calloc((size_t)c.n);
    gsl_multiroot_fsolver* s = gsl_multiroot_fsolver_alloc(gsl_multiroot_fsolver_hybrids,
                                                           (size_t)c.n);
    if (!x || !s) {
        gsl_vector_free(x);
        gsl_multiroot_fsolver_free(s);
        return ch_error_set(err, CH_E_NOMEM, "", 0, "", "out of memory for a steady turn");
    }
    // the guess: 25.17's sideslip and articulations, the wheels rolling at their contacts'
    // speeds, no roll, no force
    double y[CH_SIM_MAX_STATES] = {0};
    y[a->nw] = speed, y[a->nw + 1] = v0, y[a->nw + 2] = c.r;
    for (int k = 1; k < a->n_units; k++) y[art_q_theta(k)] = theta0[k];
    art_kin kin;
    art_kinematics(a, y, &kin);
    gsl_vector_set(x, 0, v0);
    for (int k = 1; k < a->n_units; k++) gsl_vector_set(x, (size_t)k, theta0[k]);
    for (int i = 0; i < a->n_wheels; i++)
        gsl_vector_set(x, (size_t)(n - a->n_wheels + i), kin.vx[i] / a->wh[i].radius);
    gsl_vector_set(x, (size_t)(c.n - 2), sw0);
    gsl_multiroot_function fn = {turn_residual, (size_t)c.n, &c};
    gsl_error_handler_t* old = gsl_set_error_handler_off();
    int gs = gsl_multiroot_fsolver_set(s, &fn, x);
    for (int it = 0; gs == GSL_SUCCESS && it < TURN_ITER; it++) {
        if (gsl_multiroot_test_residual(s->f, TURN_TOL) == GSL_SUCCESS) break;
        gs = gsl_multiroot_fsolver_iterate(s);
    }
    if (gs == GSL_SUCCESS) gs = gsl_multiroot_test_residual(s->f, TURN_TOL);
    gsl_set_error_handler(old);
    if (gs == GSL_SUCCESS) *sw = gsl_vector_get(s->x, (size_t)(c.n - 2));
    gsl_multiroot_fsolver_free(s);
    gsl_vector_free(x);
    if (gs != GSL_SUCCESS)
        return ch_error_set(err, CH_E_INVALID_INPUT, "", 0, "target_lateral_acc",
                            "%s has no steady turn at %g m/s^2 and %g m/s (the articulated "
                            "model's, 29.5)", m->vehicle->name, fabs(ay), speed);
    return CH_OK;
}

ch_status sim_train_steady_steer(const ch_vehicle* v, double speed, double ay, double* sw,
                                 double* k, ch_error* err) {
    if (!(speed > 0) || !isfinite(speed) || !isfinite(ay))
        return ch_error_set(err, CH_E_INVALID_ARG, "", 0, "speed",
                            "a steady turn needs a positive speed (got %g m/s)", speed);
    ch_articulated lin;
    ch_status st = ch_articulated_from_vehicle(v, 0, &lin, err);
    ch_articulated_steady sd;
    if (st == CH_OK) st = ch_articulated_steady_state(&lin, speed, &sd, err);
    if (st != CH_OK) return st;
    double tau = sim_vehicle_steering_ratio(v, NULL), l = v->units[0].wheelbase;
    // 25.17: a_y = V r_1 per unit road-wheel steer; with the steered axle's gain 1
    double per_ay = 1.0 / (speed * sd.r1); // [rad per m/s^2]
    double delta = per_ay * ay;
    if (fabs(ay) >= LINEAR_AY) {
        ch_sim_model_opts mo;
        ch_sim_model_opts_init(&mo);
        mo.kind = CH_SIM_ARTICULATED;
        mo.transient_slip = 0;
        ch_sim_model* m = NULL;
        st = ch_sim_model_build(v, &mo, &m, err);
        double sw_nl = NAN, theta[CH_MAX_UNITS];
        for (int j = 0; j < v->n_units; j++) theta[j] = sd.theta[j] * delta;
        if (st == CH_OK)
            st = art_steady_turn(m, speed, ay, tau * delta, sd.v1 * delta, theta, &sw_nl, err);
        ch_sim_model_free(m);
        if (st != CH_OK) return st;
        delta = sw_nl / tau;
    }
    if (sw) *sw = tau * delta;
    // the understeer gradient the path follower's 25.6 needs to give this angle:
    // delta = l / R + K a_y with R = V^2 / a_y
    if (k) *k = (fabs(ay) >= LINEAR_AY ? delta / ay : per_ay) - l / (speed * speed);
    return CH_OK;
}

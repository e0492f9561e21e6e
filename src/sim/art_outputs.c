// The outputs of the articulated model (docs/sim.md, "articulated"): the motor unit's signals
// with every wheel station of the train, the driver's motion, the sensors, the initial state
// and the rates the semi-implicit scheme needs.
#include <math.h>
#include <string.h>

#include "sim/art_model.h"

// acceleration of the motor unit's centre of mass in its axes: a_x = u' - v r, a_y = v' + u r
static void accelerations(const art_model* a, const double* y, const double* f, double* ax,
                          double* ay) {
    const double* w = y + a->nw;
    const double* wd = f + a->nw;
    *ax = wd[0] - w[1] * w[2];
    *ay = wd[1] + w[0] * w[2];
}

void art_signals(const ch_sim_model* m, double t, const double* y, const ch_sim_controls* u,
                 const double* dydt, ch_sim_signals* s) {
    const art_model* a = m->impl;
    art_eval e;
    art_eval_at(m, y, u, &e);
    (void)dydt; // e.f is the same derivative
    const double* w = y + a->nw;
    memset(s, 0, sizeof *s);
    s->t = t;
    s->X = y[0];
    s->Y = y[1];
    s->Z = a->un[0].height;
    s->psi = y[2];
    s->phi = y[art_q_phi(a, 0)];
    s->u = w[0];
    s->v = w[1];
    s->r = w[2];
    s->p = w[art_q_phi(a, 0)];
    s->speed = hypot(w[0], w[1]);
    s->beta = atan2(w[1], w[0]);
    accelerations(a, y, e.f, &s->ax, &s->ay);
    s->ax_seat = s->ax;
    s->ay_seat = s->ay;
    s->steering_wheel_angle = u->steering_wheel_angle;
    s->throttle = u->throttle;
    s->brake_pedal = u->brake_pedal;
    s->gear = u->gear;
    s->engine_speed = e.engine_speed;
    s->master_pressure = e.master_pressure;
    s->n_wheels = a->n_wheels;
    s->n_hinges = a->n_units - 1;
    for (int j = 1; j < a->n_units; j++) {
        s->articulation[j - 1] = y[art_q_theta(j)];
        s->articulation_rate[j - 1] = w[art_q_theta(j)];
    }
    double pos[CH_MAX_UNITS][2];
    pos[0][0] = y[0], pos[0][1] = y[1];
    const art_kin* k = &e.kin;
    for (int j = 1; j < a->n_units; j++)
        for (int c = 0; c < 2; c++)
            pos[j][c] = pos[j - 1][c] - a->un[j - 1].h * k->ex[j - 1][c] - a->un[j].d * k->ex[j][c];
    for (int i = 0; i < a->n_wheels; i++) {
        const art_wheel* wh = &a->wh[i];
        int j = wh->unit;
        s->wheel_x[i] = pos[j][0] + wh->x * k->ex[j][0] + wh->y * k->ey[j][0];
        s->wheel_y[i] = pos[j][1] + wh->x * k->ex[j][1] + wh->y * k->ey[j][1];
        s->delta[i] = e.delta[i];
        s->fz[i] = e.fz[i] > 0 ? e.fz[i] : 0.0;
        s->fx[i] = e.fx[i];
        s->fy[i] = e.fy[i];
        s->alpha[i] = e.alpha[i];
        s->mu[i] = e.mu[i];
        s->omega[i] = e.omega[i];
        s->kappa[i] = e.kappa[i];
        double cap = e.mu[i] * s->fz[i];
        s->mu_used[i] = cap > 0 ? hypot(e.fx[i], e.fy[i]) / cap : 0.0;
        s->drive_torque[i] = e.drive_torque[i];
        s->brake_torque[i] = e.brake_torque[i];
    }
}

void art_motion(const ch_sim_model* m, double t, const double* y, const double* dydt,
                ch_sim_motion* out) {
    const art_model* a = m->impl;
    const double* w = y + a->nw;
    memset(out, 0, sizeof *out);
    out->t = t;
    out->X = y[0];
    out->Y = y[1];
    out->psi = y[2];
    out->u = w[0];
    out->v = w[1];
    out->speed = hypot(w[0], w[1]);
    out->r = w[2];
    out->p = w[art_q_phi(a, 0)];
    out->phi = y[art_q_phi(a, 0)];
    if (dydt) accelerations(a, y, dydt, &out->ax, &out->ay);
}

ch_status art_initial(const ch_sim_model* m, double speed, const ch_sim_controls* u, double* y,
                      ch_error* err) {
    (void)u;
    (void)err;
    const art_model* a = m->impl;
    for (int i = 0; i < m->n_states; i++) y[i] = 0.0;
    y[a->nw] = speed; // straight running: every unit at speed, no slip, no roll, the wheels
    for (int i = 0; i < a->n_wheels; i++) y[a->i_om + i] = speed / a->wh[i].radius; // rolling
    return CH_OK;
}

void art_position_rates(const ch_sim_model* m, const double* y, double* dqdt) {
    const art_model* a = m->impl;
    const double* w = y + a->nw;
    double c = cos(y[2]), s = sin(y[2]);
    dqdt[0] = w[0] * c - w[1] * s;
    dqdt[1] = w[0] * s + w[1] * c;
    for (int i = 2; i < a->nw; i++) dqdt[i] = w[i];
}

void art_lag_rates(const ch_sim_model* m, const double* y, double* lambda) {
    const art_model* a = m->impl;
    if (!a->lag) return;
    art_kin k;
    art_kinematics(a, y, &k);
    for (int i = 0; i < a->n_wheels; i++) {
        // the wheel's forward speed; the steer angle is left out (cos delta ~ 1)
        lambda[a->i_lag + i] = fmax(fabs(k.vx[i]), ART_LOW_SPEED) / a->wh[i].sigma;
        lambda[a->i_kap + i] = fabs(k.vx[i]) / a->wh[i].sigma_k;
    }
}

// the lagged longitudinal slip follows its wheel's spin: d(kappa')/d(omega) = R_e / sigma_k
void art_lag_coupling(const ch_sim_model* m, const double* y, int* slot, double* gain) {
    const art_model* a = m->impl;
    (void)y;
    if (!a->lag) return;
    for (int i = 0; i < a->n_wheels; i++) {
        slot[a->i_kap + i] = a->i_om + i;
        gain[a->i_kap + i] = a->wh[i].radius / a->wh[i].sigma_k;
    }
}


// The wheels of the articulated model (docs/sim.md, "articulated"): the drive and brake
// torques of every station, the tires' combined-slip forces and aligning moments, and the
// wheel spins (G&M 23.4) with their lagged longitudinal slip, as the 14-DOF model has them.
#include <math.h>
#include <string.h>

#include "chassis/tire.h"
#include "sim/art_model.h"

double art_hold(double omega) {
    double s = omega / ART_OMEGA_HOLD;
    return s > 1 ? 1 : s < -1 ? -1 : s;
}

// G&M 23.1-23.4, 24.1: a commanded longitudinal force as wheel torques by the drive shares (on
// the motor unit's driven wheels) or the brake shares (every braked wheel of the train, by its
// installed brake torque); else the driveline's torques at the throttle (with the shift and
// the clutch, src/sim/clutch.c) and the brakes at the pedal: the motor unit's by sim_brakes
// (ch. 24), a towed unit's by its brake geometry at the line pressure
void art_wheel_torques(const art_model* a, const ch_sim_controls* u, const double* omega,
                       art_eval* e) {
    int n = a->n_wheels;
    e->engine_speed = e->master_pressure = 0.0;
    e->braking = 0;
    memset(e->drive_torque, 0, sizeof e->drive_torque);
    memset(e->brake_torque, 0, sizeof e->brake_torque);
    memset(e->j_drive, 0, sizeof e->j_drive);
    if (isfinite(u->longitudinal_force)) {
        double f = u->longitudinal_force;
        for (int i = 0; i < n; i++) {
            if (f >= 0) e->drive_torque[i] = f * a->wh[i].drive_share * a->wh[i].radius;
            else e->brake_torque[i] = -f * a->wh[i].brake_share * a->wh[i].radius;
        }
        e->braking = f < 0;
        sim_driveline_inertia(&a->dl, u->gear, e->j_drive);
        return;
    }
    sim_drive_state ds;
    sim_driveline_torques_shift(&a->dl, u->throttle, u->gear, u->since_shift, omega,
                                e->drive_torque, &ds);
    e->engine_speed = ds.engine_speed;
    int engaged = !(ds.clutch_slipping && ds.clutch_torque > 0) && !ds.shifting;
    sim_driveline_inertia_clutch(&a->dl, u->gear, engaged, e->j_drive);
    double p = u->brake_pedal < 0 ? 0 : u->brake_pedal > 1 ? 1 : u->brake_pedal;
    double tb[CH_SIM_MAX_WHEELS], pressure[CH_SIM_MAX_WHEELS];
    if (a->has_brakes) sim_brakes_torques(&a->br, p, tb, pressure, &e->master_pressure);
    for (int i = 0; i < n; i++) {
        if (i >= a->n_motor_wheels || !a->has_brakes) tb[i] = p * a->wh[i].brake_full;
        // the engine's drag opposes the spin and is held at rest (the clutch slips at idle)
        if (e->drive_torque[i] < 0) e->drive_torque[i] *= art_hold(omega[i]);
        e->drive_torque[i] += u->drive_torque[i];
        e->brake_torque[i] = tb[i] + (u->brake_torque[i] > 0 ? u->brake_torque[i] : 0.0);
        e->braking |= e->brake_torque[i] > 0;
    }
}

// the tire's combined-slip forces (src/tire) at the station's load: a right wheel mirrored
// (Fy_R(alpha) = -Fy(-alpha), Mz likewise, as src/handling does), twin tires two at half the
// load, the road's friction by Pacejka's similarity method (F(kappa, tan alpha; mu) =
// mu F(kappa / mu, tan alpha / mu), Pacejka 2012, 4.3.2); linear tires F_x = C_kappa kappa,
// F_y = -C alpha (the station's share of the axle's stiffness of 25.17), no aligning moment
void art_tire_forces(const art_model* a, int i, double fz, double alpha, double kappa, double mu,
                     double vx, double* fx, double* fy, double* mz) {
    const art_wheel* w = &a->wh[i];
    *fx = *fy = *mz = 0.0;
    if (!(fz > 0)) return;
    if (a->linear) {
        *fx = w->c_kappa * kappa;
        *fy = -w->c_lin * alpha;
        return;
    }
    double sg = w->y < 0 ? -1.0 : 1.0;
    ch_tire_input in = {fz / w->n_tires, kappa / mu, atan(tan(sg * alpha) / mu), 0.0,
                        fmax(fabs(vx), ART_LOW_SPEED), 0.0, 0};
    ch_tire_forces out;
    ch_tire_eval_forces(w->tire, &in, &out);
    double scale = w->n_tires * mu;
    *fx = scale * out.fx;
    *fy = sg * scale * out.fy;
    *mz = sg * scale * out.mz;
}

// 23.4: J omega' = T_d - T_b - F_x R_e - f F_z R_e (the rolling radius for the lever too: the
// model has no loaded radius). The driveline's reflected inertia J_r of an axle turns with the
// mean spin of its two sides (a differential: the engine's speed is tau times the mean), so
// the pair's inertia matrix is J_w I + J_r / 4 [1 1; 1 1] (kinetic energy J_r ((omega_L +
// omega_R) / 2)^2 / 2): the sides' difference has the wheels' inertia alone. The lagged
// longitudinal slip sigma_k kappa' + |V_x| kappa = omega R_e - V_x (Pacejka 2012, 7.2)
void art_spin_rates(const art_model* a, const double* y, art_eval* e) {
    double tq[CH_SIM_MAX_WHEELS];
    for (int i = 0; i < a->n_wheels; i++) {
        const art_wheel* w = &a->wh[i];
        double om = e->omega[i], hold = art_hold(om), vx = e->vxw[i];
        double fz = e->fz[i] > 0 ? e->fz[i] : 0.0;
        double f = w->f0 + w->k_roll * vx * vx;
        tq[i] = e->drive_torque[i] - e->brake_torque[i] * hold - e->fx[i] * w->radius -
                f * fz * w->radius * hold;
        if (a->lag)
            e->f[a->i_kap + i] = (om * w->radius - vx - fabs(vx) * y[a->i_kap + i]) / w->sigma_k;
    }
    for (int l = 0; l < a->n_wheels; l += 2) {
        int r = l + 1;
        double jl = a->wh[l].jw, jr = a->wh[r].jw, c = 0.25 * (e->j_drive[l] + e->j_drive[r]);
        double det = jl * jr + c * (jl + jr);
        e->f[a->i_om + l] = ((jr + c) * tq[l] - c * tq[r]) / det;
        e->f[a->i_om + r] = ((jl + c) * tq[r] - c * tq[l]) / det;
    }
}

// The right-hand side of the articulated model (docs/sim.md, "articulated"; G&M 29.5,
// 25.17-25.18, A.7): Lagrange's equations in the pseudo-coordinates w (the motor unit's
// velocity in its own axes), written through the partial velocities of each unit (Kane's
// form, equivalent, G&M A.7): sum_k [m_k p_ki . a_k + J_z,k rho_ki r_k' + J_x,k phi_k''] = Q_i,
// with a_k = sum_j p_kj w_j' + b_k. The hitches are in the minimal coordinates (the
// articulation angles), so their forces do no virtual work and do not appear; they follow
// from each unit's balance afterwards. No allocation.
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <math.h>
#include <string.h>

#include "chassis/sim_road.h"
#include "chassis/tire.h"
#include "sim/art_model.h"

static double dot2(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1]; }

void art_kinematics(const art_model* a, const double* y, art_kin* k) {
    int n = a->n_units, nw = a->nw;
    const double* w = y + nw;
    memset(k->pv, 0, sizeof k->pv);
    memset(k->pr, 0, sizeof k->pr);
    double psi = y[2];
    for (int j = 0; j < n; j++) {
        if (j > 0) psi -= y[art_q_theta(j)];
        k->psi[j] = psi;
        k->ex[j][0] = cos(psi), k->ex[j][1] = sin(psi);
        k->ey[j][0] = -k->ex[j][1], k->ey[j][1] = k->ex[j][0];
    }
    // the motor unit: v = u e_x + v e_y, a = u' e_x + v' e_y + r (u e_y - v e_x)
    k->pv[0][0][0] = k->ex[0][0], k->pv[0][0][1] = k->ex[0][1];
    k->pv[0][1][0] = k->ey[0][0], k->pv[0][1][1] = k->ey[0][1];
    k->pr[0][2] = 1.0;
    k->r[0] = w[2];
    for (int c = 0; c < 2; c++) k->bias[0][c] = w[2] * (w[0] * k->ey[0][c] - w[1] * k->ex[0][c]);
    // unit j through the hitch h_{j-1} behind the centre of mass before it: psi_j = psi_{j-1}
    // - theta_j, v_j = v_{j-1} - h r_{j-1} e_y,{j-1} - d r_j e_y,j (25.17)
    for (int j = 1; j < n; j++) {
        double h = a->un[j - 1].h, d = a->un[j].d;
        for (int i = 0; i < nw; i++) k->pr[j][i] = k->pr[j - 1][i];
        k->pr[j][art_q_theta(j)] -= 1.0;
        k->r[j] = k->r[j - 1] - w[art_q_theta(j)];
        for (int i = 0; i < nw; i++)
            for (int c = 0; c < 2; c++)
                k->pv[j][i][c] = k->pv[j - 1][i][c] - h * k->pr[j - 1][i] * k->ey[j - 1][c] -
                                 d * k->pr[j][i] * k->ey[j][c];
        for (int c = 0; c < 2; c++)
            k->bias[j][c] = k->bias[j - 1][c] + h * k->r[j - 1] * k->r[j - 1] * k->ex[j - 1][c] +
                            d * k->r[j] * k->r[j] * k->ex[j][c];
    }
    // each contact point: v_p = v_ref + r (x e_y - y e_x), in the unit's axes
    for (int i = 0; i < a->n_wheels; i++) {
        const art_wheel* wh = &a->wh[i];
        int j = wh->unit;
        double vel[2] = {0.0, 0.0};
        for (int s = 0; s < nw; s++)
            for (int c = 0; c < 2; c++) {
                k->pw[i][s][c] = k->pv[j][s][c] +
                                 k->pr[j][s] * (wh->x * k->ey[j][c] - wh->y * k->ex[j][c]);
                vel[c] += k->pw[i][s][c] * w[s];
            }
        k->vx[i] = dot2(vel, k->ex[j]);
        k->vy[i] = dot2(vel, k->ey[j]);
    }
}

// the forces of station i at load fz and steer delta (its contact's velocity in the wheel's
// axes, the slip angle and longitudinal slip, kinematic or lagged; the lag's rate)
static void wheel_at(const art_model* a, const double* y, int i, double fz, double delta,
                     art_eval* e) {
    const art_wheel* wh = &a->wh[i];
    const art_kin* k = &e->kin;
    double c = cos(delta), s = sin(delta);
    double vxw = k->vx[i] * c + k->vy[i] * s, vyw = -k->vx[i] * s + k->vy[i] * c;
    double v_div = fmax(fabs(vxw), ART_LOW_SPEED);
    double alpha = a->lag ? y[a->i_lag + i] : atan(vyw / v_div);
    double kappa = a->lag ? y[a->i_kap + i]
                          : (e->omega[i] * wh->radius - vxw) / fmax(fabs(vxw), ART_KAPPA_SPEED);
    e->delta[i] = delta;
    e->fz[i] = fz;
    e->alpha[i] = alpha;
    e->kappa[i] = kappa;
    e->vxw[i] = vxw;
    art_tire_forces(a, i, fz, alpha, kappa, e->mu[i], vxw, &e->fx[i], &e->fy[i], &e->mz[i]);
    if (a->lag) e->f[a->i_lag + i] = v_div / wh->sigma * (atan(vyw / v_div) - alpha);
}

// the compliance steer of each axle from its tires' forces (G&M 25.13, as dt_tires.c): the
// compliance steer times the axle's lateral force and, steered, the steering's compliance
// times the kingpins' moment M_z - trail F_y
static void compliance(const art_model* a, const art_eval* e, double* ds) {
    for (int l = 0; l < a->n_wheels; l += 2) {
        const art_wheel* w = &a->wh[l];
        double f = e->fy[l] + e->fy[l + 1];
        ds[l / 2] = w->compl_steer * f + w->steer_compl * (e->mz[l] + e->mz[l + 1] - w->trail * f);
    }
}

static void wheels_at(const art_model* a, const double* y, const double* fz, const double* ds,
                      art_eval* e) {
    for (int i = 0; i < a->n_wheels; i++) wheel_at(a, y, i, fz[i], e->delta0[i] + ds[i / 2], e);
}

// the wheel forces at the loads from the roll of each unit (the roll stiffness and damping of
// each axle and the roll centre's share of its lateral force, G&M 25.8) and the longitudinal
// transfer; fy_axle carries the axle lateral forces from the pass before (0 at the first).
// The compliance steer: with the lagged slips (states) the forces first, then the steer they
// cause, which the lags' rates and the forces' directions take, as the 14-DOF model
// (dt_tires.c); with kinematic slips its fixed point by the secant method (the loop gain
// c (M_z,alpha + trail C) is well below 1: two or three steps)
static void wheel_forces(const ch_sim_model* m, const double* y, double ax,
                         const double* fy_axle, art_eval* e) {
    const art_model* a = m->impl;
    const double* w = y + a->nw;
    double fz[CH_SIM_MAX_WHEELS], ds[CH_SIM_MAX_WHEELS / 2] = {0};
    for (int i = 0; i < a->n_wheels; i++) {
        const art_wheel* wh = &a->wh[i];
        int j = wh->unit;
        double phi = y[art_q_phi(a, j)], p = w[art_q_phi(a, j)];
        double dfz = (wh->roll_k * phi + wh->roll_c * p + fy_axle[i / 2] * wh->h_rc) / wh->track;
        fz[i] = wh->load + wh->transfer * ax + (wh->y < 0 ? dfz : -dfz);
    }
    wheels_at(a, y, fz, ds, e);
    if (!a->compliant) return;
    if (a->lag) {
        compliance(a, e, ds);
        double fx[CH_SIM_MAX_WHEELS], fy[CH_SIM_MAX_WHEELS], mz[CH_SIM_MAX_WHEELS];
        memcpy(fx, e->fx, sizeof fx), memcpy(fy, e->fy, sizeof fy), memcpy(mz, e->mz, sizeof mz);
        wheels_at(a, y, fz, ds, e); // the forces stay those of the lagged slips
        memcpy(e->fx, fx, sizeof fx), memcpy(e->fy, fy, sizeof fy), memcpy(e->mz, mz, sizeof mz);
        return;
    }
    // the secant on g(ds) = C(F(ds)) - ds of each axle from ds = 0, to the fixed point
    int na = a->n_wheels / 2;
    double d0[CH_SIM_MAX_WHEELS / 2] = {0}, g0[CH_SIM_MAX_WHEELS / 2], c1[CH_SIM_MAX_WHEELS / 2];
    compliance(a, e, g0);
    for (int k = 0; k < na; k++) ds[k] = g0[k];
    for (int it = 0; it < ART_SECANT_ITER; it++) {
        wheels_at(a, y, fz, ds, e);
        compliance(a, e, c1);
        double change = 0.0;
        for (int k = 0; k < na; k++) {
            double g1 = c1[k] - ds[k], dg = g1 - g0[k];
            double next = dg != 0 ? ds[k] - g1 * (ds[k] - d0[k]) / dg : ds[k];
            d0[k] = ds[k], g0[k] = g1, ds[k] = next;
            change = fmax(change, fabs(ds[k] - d0[k]));
        }
        if (change < ART_SECANT_TOL) break;
    }
    wheels_at(a, y, fz, ds, e);
}

// the earth position of the reference point of each unit (through the hitches)
static void unit_positions(const art_model* a, const double* y, const art_kin* k,
                           double pos[][2]) {
    pos[0][0] = y[0], pos[0][1] = y[1];
    for (int j = 1; j < a->n_units; j++)
        for (int c = 0; c < 2; c++)
            pos[j][c] = pos[j - 1][c] - a->un[j - 1].h * k->ex[j - 1][c] - a->un[j].d * k->ex[j][c];
}

// the mass matrix, the generalised forces less the inertia bias, and the solution
static void equations(const ch_sim_model* m, const double* y, const ch_sim_controls* u,
                      art_eval* e, double fext[][2]) {
    const art_model* a = m->impl;
    const art_kin* k = &e->kin;
    int nw = a->nw, n = a->n_units;
    const double* w = y + nw;
    double mm[ART_MAX_W * ART_MAX_W], q[ART_MAX_W];
    memset(mm, 0, sizeof mm);
    memset(q, 0, sizeof q);
    memset(fext, 0, sizeof(double) * 2 * CH_MAX_UNITS);
    // the wheels' forces on their units (earth axes) through the contact points' partials
    for (int i = 0; i < a->n_wheels; i++) {
        int j = a->wh[i].unit;
        double c = cos(e->delta[i]), s = sin(e->delta[i]), f[2];
        for (int d = 0; d < 2; d++)
            f[d] = e->fx[i] * (c * k->ex[j][d] + s * k->ey[j][d]) +
                   e->fy[i] * (-s * k->ex[j][d] + c * k->ey[j][d]);
        // the force through the contact's partial velocities, the aligning moment through
        // the unit's yaw
        for (int s2 = 0; s2 < nw; s2++) q[s2] += dot2(f, k->pw[i][s2]) + e->mz[i] * k->pr[j][s2];
        fext[j][0] += f[0], fext[j][1] += f[1];
    }
    // the aerodynamic forces of each unit at its centre of mass, its yaw moment (21.1)
    double f_aero[CH_MAX_UNITS][2], mz_aero[CH_MAX_UNITS];
    art_aero(a, y, u, k, f_aero, mz_aero);
    // inertia of each unit: its centre of mass h_roll above the roll axis, displaced by the
    // roll by -h sin(phi) e_y + h (cos(phi) - 1) e_z (ISO: positive roll lowers the right side)
    for (int j = 0; j < n; j++) {
        const art_unit* un = &a->un[j];
        int ip = art_q_phi(a, j);
        double phi = y[ip], p = w[ip], hr = un->h_roll, sp = sin(phi), cp = cos(phi);
        double pc[ART_MAX_W][3], bc[3];
        for (int s = 0; s < nw; s++) {
            for (int c = 0; c < 2; c++)
                pc[s][c] = k->pv[j][s][c] + hr * sp * k->ex[j][c] * k->pr[j][s];
            pc[s][2] = 0.0;
        }
        for (int c = 0; c < 2; c++) {
            pc[ip][c] += -hr * cp * k->ey[j][c];
            bc[c] = k->bias[j][c] + hr * (2.0 * cp * p * k->r[j] * k->ex[j][c] +
                                          sp * (k->r[j] * k->r[j] + p * p) * k->ey[j][c]);
        }
        pc[ip][2] = -hr * sp;
        bc[2] = -hr * cp * p * p;
        for (int s = 0; s < nw; s++) {
            for (int t = 0; t < nw; t++)
                mm[s * nw + t] += un->mass * (pc[s][0] * pc[t][0] + pc[s][1] * pc[t][1] +
                                              pc[s][2] * pc[t][2]) +
                                  un->jz * k->pr[j][s] * k->pr[j][t];
            q[s] -= un->mass * (pc[s][0] * bc[0] + pc[s][1] * bc[1] + pc[s][2] * bc[2]);
            q[s] -= un->mass * a->gravity * pc[s][2]; // gravity, -m g e_z
            q[s] += f_aero[j][0] * pc[s][0] + f_aero[j][1] * pc[s][1] + mz_aero[j] * k->pr[j][s];
        }
        mm[ip * nw + ip] += un->jx;
        fext[j][0] += f_aero[j][0], fext[j][1] += f_aero[j][1];
        // the suspensions' roll stiffness and damping; the fifth wheel's roll coupling to the
        // unit before (a ball hitch: none)
        for (int i = 0; i < a->n_wheels; i += 2)
            if (a->wh[i].unit == j) q[ip] -= a->wh[i].roll_k * phi + a->wh[i].roll_c * p;
        if (j > 0) {
            int ip0 = art_q_phi(a, j - 1);
            double mk = un->k_hitch * (phi - y[ip0]);
            q[ip] -= mk;
            q[ip0] += mk;
        }
    }
    if (a->rigid_roll)
        for (int j = 0; j < n; j++) {
            int ip = art_q_phi(a, j);
            for (int s = 0; s < nw; s++) mm[ip * nw + s] = mm[s * nw + ip] = 0.0;
            mm[ip * nw + ip] = 1.0;
            q[ip] = 0.0;
        }
    gsl_matrix_view M = gsl_matrix_view_array(mm, (size_t)nw, (size_t)nw);
    size_t pdata[ART_MAX_W];
    gsl_permutation perm = {(size_t)nw, pdata};
    int sign;
    // M is positive definite (kinetic energy); a zero pivot would only come of a degenerate
    // model, and gives NaN (the run stops on it) rather than GSL's singular-matrix error
    int gs = gsl_linalg_LU_decomp(&M.matrix, &perm, &sign);
    for (int s = 0; s < nw; s++)
        if (gsl_matrix_get(&M.matrix, (size_t)s, (size_t)s) == 0.0) gs = GSL_ESING;
    gsl_vector_view Q = gsl_vector_view_array(q, (size_t)nw);
    if (gs == GSL_SUCCESS) gs = gsl_linalg_LU_svx(&M.matrix, &perm, &Q.vector);
    for (int s = 0; s < nw; s++) e->wdot[s] = gs == GSL_SUCCESS ? q[s] : NAN;
}

// the hitch forces from each unit's balance, last unit first: m_k a_k = F_ext,k + H_k -
// H_{k+1} in the plane (a_k of the centre of mass with its roll offset)
static void hitch_forces(const art_model* a, const double* y, art_eval* e, double fext[][2]) {
    const art_kin* k = &e->kin;
    const double* w = y + a->nw;
    double next[2] = {0.0, 0.0};
    memset(e->hitch_force, 0, sizeof e->hitch_force);
    for (int j = a->n_units - 1; j >= 1; j--) {
        const art_unit* un = &a->un[j];
        int ip = art_q_phi(a, j);
        double phi = y[ip], p = w[ip], hr = un->h_roll, sp = sin(phi), cp = cos(phi), acc[2];
        for (int c = 0; c < 2; c++) {
            acc[c] = k->bias[j][c] + hr * (2.0 * cp * p * k->r[j] * k->ex[j][c] +
                                           sp * (k->r[j] * k->r[j] + p * p) * k->ey[j][c]);
            for (int s = 0; s < a->nw; s++)
                acc[c] += (k->pv[j][s][c] + hr * sp * k->ex[j][c] * k->pr[j][s]) * e->wdot[s];
            acc[c] += -hr * cp * k->ey[j][c] * e->wdot[ip];
            e->hitch_force[j][c] = un->mass * acc[c] - fext[j][c] + next[c];
            next[c] = e->hitch_force[j][c];
        }
    }
}

void art_eval_at(const ch_sim_model* m, const double* y, const ch_sim_controls* u, art_eval* e) {
    const art_model* a = m->impl;
    int nw = a->nw, n = a->n_units;
    const double* w = y + nw;
    e->braking = 0;
    art_kinematics(a, y, &e->kin);
    const art_kin* k = &e->kin;
    double pos[CH_MAX_UNITS][2];
    unit_positions(a, y, k, pos);
    for (int i = 0; i < a->n_wheels; i++) {
        const art_wheel* wh = &a->wh[i];
        int j = wh->unit;
        // the steer, and the roll steer of 25.12 with the unit's roll
        e->delta0[i] = wh->steer * u->steering_wheel_angle + wh->roll_steer * y[art_q_phi(a, j)];
        double px = pos[j][0] + wh->x * k->ex[j][0] + wh->y * k->ey[j][0];
        double py = pos[j][1] + wh->x * k->ex[j][1] + wh->y * k->ey[j][1];
        e->mu[i] = ch_sim_road_at(m->road, px, py).mu;
    }
    double fy_axle[CH_SIM_MAX_WHEELS / 2] = {0};
    for (int i = 0; i < a->n_wheels; i++) e->omega[i] = y[a->i_om + i];
    art_wheel_torques(a, u, e->omega, e);
    // two passes: the load transfers need the wheels' forces, the longitudinal one the
    // deceleration the tires give (not the commanded force, which a locking wheel exceeds),
    // the roll centres' share the axles' lateral forces; the first pass at the static loads
    wheel_forces(m, y, 0.0, fy_axle, e);
    double sum = 0.0;
    for (int i = 0; i < a->n_wheels; i++) sum += e->fx[i];
    for (int i = 0; i < a->n_wheels; i += 2) fy_axle[i / 2] = e->fy[i] + e->fy[i + 1];
    wheel_forces(m, y, sum / a->mass, fy_axle, e);
    double fext[CH_MAX_UNITS][2];
    equations(m, y, u, e, fext);
    hitch_forces(a, y, e, fext);
    // the positions' rates and the speeds' derivatives
    double c = cos(y[2]), s = sin(y[2]);
    e->f[0] = w[0] * c - w[1] * s;
    e->f[1] = w[0] * s + w[1] * c;
    for (int i = 2; i < nw; i++) e->f[i] = w[i];
    for (int i = 0; i < nw; i++) e->f[nw + i] = e->wdot[i];
    art_spin_rates(a, y, e);
    (void)n;
}

void art_rhs(const ch_sim_model* m, double t, const double* y, const ch_sim_controls* u,
             double* dydt, sim_aux* aux) {
    (void)t;
    art_eval e;
    art_eval_at(m, y, u, &e);
    for (int i = 0; i < m->n_states; i++) dydt[i] = e.f[i];
    if (!aux) return;
    const art_model* a = m->impl;
    aux->n_wheels = a->n_wheels;
    for (int i = 0; i < a->n_wheels; i++) {
        aux->fz[i] = e.fz[i];
        aux->omega[i] = e.omega[i];
    }
    aux->braking = e.braking;
    aux->speed = hypot(y[a->nw], y[a->nw + 1]);
    aux->phi = 0.0;
    for (int j = 0; j < a->n_units; j++) {
        double phi = y[art_q_phi(a, j)];
        if (fabs(phi) > fabs(aux->phi)) aux->phi = phi;
    }
    aux->n_hinges = a->n_units - 1;
    for (int j = 1; j < a->n_units; j++) {
        aux->hinge_angle[j - 1] = y[art_q_theta(j)];
        aux->hinge_rate[j - 1] = y[a->nw + art_q_theta(j)];
    }
}

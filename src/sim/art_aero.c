// The aerodynamic forces on the units of the articulated model (G&M 21.1; docs/sim.md,
// "articulated"), as the double-track model takes them (dt_aero.c): F = 1/2 rho V_r^2 S C at
// the air's speed relative to each unit, the wind (controls.wind_speed / wind_angle, else the
// environment's) blowing from its angle over the ground (0 a head wind along -X, pi/2 from
// the left). Every unit's drag along its axis from its own S C_x; the motor unit's side force
// (Cy),beta beta and yaw moment (CMz),beta beta l_ref at the aerodynamic sideslip beta.
#include <math.h>

#include "sim/art_model.h"

void art_aero(const art_model* a, const double* y, const ch_sim_controls* u, const art_kin* k,
              double f[][2], double* mz) {
    const double* w = y + a->nw;
    double ws = isfinite(u->wind_speed) ? u->wind_speed : a->wind_speed;
    double wa = isfinite(u->wind_angle) ? u->wind_angle : a->wind_angle;
    double wind[2] = {-ws * cos(wa), -ws * sin(wa)}; // the wind's velocity over the ground
    for (int j = 0; j < a->n_units; j++) {
        f[j][0] = f[j][1] = mz[j] = 0.0;
        if (!(a->rho > 0)) continue;
        double rel[2] = {-wind[0], -wind[1]};
        for (int s = 0; s < a->nw; s++)
            for (int c = 0; c < 2; c++) rel[c] += k->pv[j][s][c] * w[s];
        double ur = rel[0] * k->ex[j][0] + rel[1] * k->ex[j][1];
        double vr = rel[0] * k->ey[j][0] + rel[1] * k->ey[j][1];
        double v2 = ur * ur + vr * vr;
        if (!(v2 > 0)) continue;
        const art_unit* un = &a->un[j];
        double half_rho = 0.5 * a->rho, beta = atan2(vr, fabs(ur));
        double fx = -half_rho * un->area_cx * sqrt(v2) * ur;
        double fy = half_rho * v2 * un->area_cy_b * beta;
        mz[j] = half_rho * v2 * un->area_cmz_b * beta;
        for (int c = 0; c < 2; c++) f[j][c] = fx * k->ex[j][c] + fy * k->ey[j][c];
    }
}

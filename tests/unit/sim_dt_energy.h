// The double-track models' mechanical energy for the tests: kinetic + potential energy of
// the body, the unsprung masses, linear springs, bars, tires and the body's roll about the
// roll axis (conserved without damping and tire horizontal forces).
#ifndef CHASSIS_SIM_DT_ENERGY_H
#define CHASSIS_SIM_DT_ENERGY_H

#include <math.h>

#include "chassis/sim.h"
#include "ch_test.h"
#include "sim/dt_internal.h"

// the unsprung masses' kinetic energy and the potential energy of the wheels, springs, tires
// and bars, from the deflections in e (the rigid and the deformable body share it)
static inline double dt_test_energy_wheels(const dt_model* d, const double* y, const dt_eval* e) {
    double u = y[DT_U], v = y[DT_V], r = y[DT_R], E = 0;
    for (int i = 0; i < d->n; i++) {
        double ux = u - d->y[i] * r, uy = v + d->x[i] * r, zd = y[d->izd + i];
        double x = e->defl[i], z = y[d->iz + i], pen = d->r0[i] - z;
        E += 0.5 * d->mu_[i] * (ux * ux + uy * uy + zd * zd) + d->mu_[i] * d->g * z +
             d->fs0[i] * x + 0.5 * d->k[i] * x * x + 0.5 * d->kt[i] * pen * pen;
    }
    for (int k = 0; k < d->n_axles; k++) {
        double rel = (e->defl[2 * k] - e->defl[2 * k + 1]) / d->track[k];
        E += 0.5 * d->kbar[k] * rel * rel + d->pend[k] * (cos(rel) - 1);
    }
    return E;
}

// kinetic + potential energy of the body, the unsprung masses, springs, bars, tires and the
// body's roll about the roll axis
static inline double dt_test_energy(const ch_sim_model* m, const double* y) {
    const dt_model* d = (const dt_model*)m->impl;
    double u = y[DT_U], v = y[DT_V], w = y[DT_W_], p = y[DT_P], q = y[DT_Q], r = y[DT_R];
    double T = 0.5 * d->ms * (u * u + v * v + w * w) +
               0.5 * (d->jx * p * p + d->jy * q * q + d->jz * r * r - 2 * d->jxz * p * r);
    dt_eval e;
    dt_kinematics(y, &e);
    dt_suspension(d, y, &e);
    return T + d->ms * d->g * y[DT_Z] + dt_test_energy_wheels(d, y, &e);
}

typedef double (*dt_test_energy_fn)(const ch_sim_model* m, const double* y);

// an energy test's run: from y (a disturbed state whose motion holds more than 10 J above
// e_static), 10 s of rk4 at 0.2 ms into res; gives the energy's drift over the run and sets
// *motion to the motion's energy
static inline double dt_test_energy_drift(const ch_sim_model* m, const double* y, double e_static,
                                          dt_test_energy_fn energy, ch_sim_result* res,
                                          double* motion) {
    double e0 = energy(m, y);
    *motion = e0 - e_static;
    cr_assert(*motion > 10, "energy of the motion %g J", *motion);
    ch_sim_run_opts o;
    ch_sim_run_opts_init(&o);
    o.integrator = CH_SIM_RK4;
    o.dt = 2e-4;
    o.duration = 10;
    o.record_every = 0;
    cr_assert_eq(ch_sim_run(m, y, NULL, &o, res, NULL), CH_OK);
    return energy(m, res->final_state) - e0;
}

#endif

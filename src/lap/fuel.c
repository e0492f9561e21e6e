// Fuel or battery energy along the lap (G&M 23.8 for the engine's operating point, 22.3 for
// the motor and battery): on each step the force at the wheels m ax + (m_e - m) ax + drag +
// rolling resistance in the profile's gear gives the torque and speed of the prime mover;
// its fuel map (or the motor's efficiency and the battery) gives the flow. Braking and
// coasting: the engine's overrun fuel cut-off (no fuel), no regeneration (the lap brakes on the
// friction limit), the auxiliaries of an electric vehicle still draw.
#include <math.h>

#include "chassis/powertrain.h"
#include "lap/lap_internal.h"
#include "perf/perf_internal.h"

ch_status ch_lap_fuel(const ch_vehicle* v, ch_lap_result* r, ch_error* err) {
    ch_powertrain* pt = NULL;
    ch_status s = ch_powertrain_create(v, &pt, err);
    if (s != CH_OK)
        return s;
    ch_perf_opts po = ch_perf_opts_default();
    po.laden = r->model.laden;
    ch_perf_model pm;
    s = ch_perf_model_build(v, pt, &po, &pm, err);
    if (s != CH_OK) {
        ch_powertrain_free(pt);
        return s;
    }
    ch_drive_kind kind = ch_powertrain_kind(pt);
    r->electric = kind == CH_DRIVE_ELECTRIC;
    int fuel_map = ch_powertrain_has_fuel_map(pt);
    double density = NAN;
    if (!r->electric && fuel_map)
        ch_engine_fuel_properties(pt, &density, NULL, NULL);
    const ch_lap_model* m = &r->model;
    double fuel = 0, energy = 0;
    int steps = r->closed ? r->n : r->n - 1;
    for (int i = 0; i < steps; i++) {
        const ch_lap_point* a = &r->points[i];
        const ch_lap_point* b = &r->points[(i + 1) % r->n];
        double vm = 0.5 * (a->speed + b->speed), ds = b->s - a->s;
        if (ds <= 0)
            ds = r->length - a->s + b->s;
        double dt = 2 * ds / (a->speed + b->speed);
        double q = m->half_rho * vm * vm;
        double load = m->mass * m->gravity - q * (m->lift_area[0] + m->lift_area[1]);
        double force = m->mass * a->ax + (a->ax > 0 ? a->ax * ch_lap_drive_mass(m, vm) : 0.0) +
                       q * m->drag_area + (m->f0 + m->K * vm * vm) * load;
        int gear;
        ch_lap_drive_force(m, vm, &gear);
        double w = ch_perf_engine_speed(&pm, gear, vm);
        if (w < pm.drive_lo)
            w = pm.drive_lo;
        double torque = force > 0 ? force * pm.wheel_radius /
                                        (pm.eta[gear] * pm.ratio[gear] * pm.final_drive)
                                  : 0.0;
        if (r->electric) {
            double p_el = (torque > 0 ? ch_motor_electric_power(pt, w, torque) : 0.0) + pt->b_aux;
            energy += ch_battery_internal_power(pt, p_el, NULL) * dt;
        } else if (!fuel_map) {
            fuel = NAN;
        } else if (kind == CH_DRIVE_SERIES) {
            double p_el = (torque > 0 ? ch_motor_electric_power(pt, w, torque) : 0.0) + pt->b_aux;
            double rate = 0;
            if (p_el > 0 &&
                ch_engine_best_point(pt, p_el / v->hybrid.generator_efficiency, NULL, NULL,
                                     &rate) != 0)
                rate = NAN;
            fuel += rate * dt;
        } else if (torque > 0) {
            // the engine alone (a parallel hybrid's motor is not counted)
            torque = fmin(torque, ch_engine_full_load_torque(pt, fmax(w, pt->w_lo)));
            fuel += ch_engine_fuel_rate(pt, fmax(w, pt->w_lo), torque) * dt;
        }
    }
    r->fuel = r->electric ? NAN : fuel / density;
    r->energy = r->electric ? energy : NAN;
    ch_powertrain_free(pt);
    return CH_OK;
}

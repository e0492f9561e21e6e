// Sensitivities of the lap time (forward differences of the quasi-steady lap): each a copy of
// the vehicle with one value changed (mass, centre-of-mass height, drag, downforce) or the
// model with one of its own figures changed (the force at the wheels, scaling the full-load
// curve; the tires' friction, scaling their peaks as the Magic Formula's LMUX and LMUY do;
// the installed brake balance), and a re-run of the lap.
#include <math.h>
#include <string.h>

#include "lap/lap_internal.h"

typedef enum { BY_VEHICLE, BY_MODEL } change_kind;

// the vehicle's value changed by one unit
static void change_vehicle(ch_vehicle* c, int which) {
    ch_unit* u = &c->units[0];
    switch (which) {
    case 0:
        u->body.mass += 10.0;
        break;
    case 3: // drag: Cx S up by 0.01 m^2
        u->aero.cx += 0.01 / u->aero.frontal_area;
        break;
    case 2: { // downforce: -Cz S up by 0.01 m^2, shared as the downforce is now (half each without)
        // the axles' coefficients where the file gives them (they then take precedence),
        // else Cz (and the split follows from it and CMy)
        double dz = 0.01 / u->aero.frontal_area;
        if (isfinite(u->aero.cz_front) && isfinite(u->aero.cz_rear)) {
            double total = u->aero.cz_front + u->aero.cz_rear;
            double front = total < 0 ? u->aero.cz_front / total : 0.5;
            u->aero.cz_front -= front * dz;
            u->aero.cz_rear -= (1 - front) * dz;
        }
        if (isfinite(u->aero.cz))
            u->aero.cz -= dz;
        break;
    }
    case 4:
        u->body.height += 0.01;
        break;
    default:
        break;
    }
}

static const struct {
    const char* key;
    const char* per_unit;
    change_kind kind;
} changes[CH_LAP_SENSITIVITIES] = {
    {"mass", "10 kg", BY_VEHICLE},
    {"power", "10 kW", BY_MODEL},
    {"downforce", "0.01 m^2 of -Cz S", BY_VEHICLE},
    {"drag", "0.01 m^2 of Cx S", BY_VEHICLE},
    {"cg_height", "10 mm", BY_VEHICLE},
    {"tire_friction", "1 % of the peaks", BY_MODEL},
    {"brake_balance", "1 % more on the front", BY_MODEL},
};

ch_status ch_lap_sensitivities(const ch_vehicle* v, int laden, const ch_lap_track* t,
                               ch_lap_result* r, ch_error* err) {
    ch_vehicle* c = ch_malloc(sizeof *c);
    if (!c)
        return ch_error_set(err, CH_E_NOMEM, NULL, 0, NULL, "out of memory");
    ch_status s = CH_OK;
    r->n_sens = 0;
    for (int k = 0; k < CH_LAP_SENSITIVITIES && s == CH_OK; k++) {
        ch_lap_model m = r->model;
        int aero = v->units[0].has_aero && v->units[0].aero.frontal_area > 0;
        if (changes[k].kind == BY_VEHICLE) {
            if ((k == 2 || k == 3) && !aero)
                continue; // nothing to change without aerodynamic data
            *c = *v;
            change_vehicle(c, k);
            s = ch_vehicle_resolve(c, err);
            if (s == CH_OK)
                s = ch_lap_model_build(c, laden, &m, err);
        } else if (k == 1) {
            m.power_scale = 1 + 10e3 / m.max_power;
        } else if (k == 5) {
            m.mu_scale = 1.01;
        } else {
            m.brake.front_fraction += 0.01;
        }
        double time = NAN;
        if (s == CH_OK)
            s = ch_lap_time_of_model(&m, t, &time, err);
        if (s == CH_OK) {
            ch_lap_sensitivity* o = &r->sens[r->n_sens++];
            o->key = changes[k].key;
            o->per_unit = changes[k].per_unit;
            o->change = time - r->lap_time;
        }
    }
    ch_free(c);
    return s;
}

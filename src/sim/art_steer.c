// The steering-wheel angle of a steady turn of the whole train (docs/sim.md, "articulated"):
// what the built-in manoeuvres steer an articulated vehicle to. The linear train of 25.17
// (ch_articulated_steady_state) gives the first guess; the articulated model's own steady
// turn, with its non-linear tires, load transfers and roll, the angle: the speeds' derivatives
// zero with the train turning as one body (theta' = phi' = 0) at a_y = u r
// (ch_sim_equilibrium_turn).
#include <math.h>

#include "chassis/articulated.h"
#include "chassis/sim_linear.h"
#include "sim/art_steer.h"
#include "sim/manoeuvre_internal.h"

#define LINEAR_AY 0.05 // [m/s^2] below it the linear train's angle (no non-linearity to find)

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
        ch_sim_equilibrium eq;
        if (st == CH_OK) st = ch_sim_equilibrium_turn(m, speed, NAN, ay, NULL, &eq, err);
        ch_sim_model_free(m);
        if (st == CH_E_NOT_CONVERGED)
            return ch_error_set(err, CH_E_INVALID_INPUT, "", 0, "target_lateral_acc",
                                "%s has no steady turn at %g m/s^2 and %g m/s (the articulated "
                                "model's, 29.5)", v->name, fabs(ay), speed);
        if (st != CH_OK) return st;
        delta = eq.u.steering_wheel_angle / tau;
    }
    if (sw) *sw = tau * delta;
    // the understeer gradient the path follower's 25.6 needs to give this angle:
    // delta = l / R + K a_y with R = V^2 / a_y
    if (k) *k = (fabs(ay) >= LINEAR_AY ? delta / ay : per_ay) - l / (speed * speed);
    return CH_OK;
}

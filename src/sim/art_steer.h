// Internal: the steady turn of the articulated model (art_steer.c), what the built-in
// manoeuvres steer an articulated vehicle to.
#ifndef CHASSIS_SIM_ART_STEER_H
#define CHASSIS_SIM_ART_STEER_H

#include "chassis/sim.h"

/// As sim_vehicle_steady_steer, for the whole train of an articulated vehicle: the
/// steering-wheel angle of the articulated model's steady turn (unladen) and the understeer
/// gradient K with which 25.6 (delta = l/R + K a_y, l the motor unit's wheelbase) gives it;
/// the linear train's (25.17) at ay = 0. Returns what ch_articulated_from_vehicle,
/// ch_articulated_steady_state and ch_sim_model_build return, and CH_E_INVALID_INPUT where
/// the search finds no steady turn. Nullable: sw, k, err.
ch_status sim_train_steady_steer(const ch_vehicle* v, double speed, double ay, double* sw,
                                 double* k, ch_error* err);

#endif

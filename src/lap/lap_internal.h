// Pieces of the lap module shared by its files.
#ifndef CHASSIS_LAP_INTERNAL_H
#define CHASSIS_LAP_INTERNAL_H

#include "chassis/lap.h"
#include "chassis/perf.h"

/// The force at the wheels [N] the model can give at speed V (full load, best gear, times
/// power_scale), and that gear (nullable).
double ch_lap_drive_force(const ch_lap_model* m, double speed, int* gear);
/// The rotating parts' equivalent mass less the vehicle's [kg] in the best gear at V (23.10).
double ch_lap_drive_mass(const ch_lap_model* m, double speed);
/// The speeds of the lap's own envelope: n evenly spaced up to the top speed.
int ch_lap_envelope_speeds(const ch_lap_model* m, double* speeds, int max);
/// The envelope of m for a lap (its own speeds, level road): a new block (ch_free).
ch_status ch_lap_envelope_for_lap(const ch_lap_model* m, const char* name, ch_lap_envelope** out,
                                  ch_error* err);
/// The lap time [s] of model m on track t (a new envelope, the profile, then both freed).
ch_status ch_lap_time_of_model(const ch_lap_model* m, const ch_lap_track* t, double* time,
                               ch_error* err);
/// The sensitivities of the lap time into r (the vehicle's copies and model changes).
ch_status ch_lap_sensitivities(const ch_vehicle* v, int laden, const ch_lap_track* t,
                               ch_lap_result* r, ch_error* err);
/// The fuel [m^3] or battery energy [J] along the profile (r->points filled).
ch_status ch_lap_fuel(const ch_vehicle* v, ch_lap_result* r, ch_error* err);

#endif

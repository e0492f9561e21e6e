// Shared by the articulated model's tests (test_sim_articulated*.c).
#ifndef TEST_SIM_ARTICULATED_H
#define TEST_SIM_ARTICULATED_H

#include "chassis/sim.h"

/// A built-in vehicle without losses: air density 0, no rolling resistance on any tire of any
/// unit (straight running needs no force). Free with ch_vehicle_free.
ch_vehicle* sim_art_lossless(const char* name);
/// The articulated model of v (the test stops when it does not build).
ch_sim_model* sim_art_build(const ch_vehicle* v, int linear_tires, int transient_slip);

/// Run m from straight running at speed [m/s] for duration [s] under the constant controls u,
/// recording the last instant (the test stops when it does not run).
void sim_art_run(const ch_sim_model* m, double speed, const ch_sim_controls* u, double duration,
                 ch_sim_result* res);

#endif

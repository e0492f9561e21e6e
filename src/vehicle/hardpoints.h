// The checks of the suspension hardpoints of a bound vehicle (axles[].hardpoints).
#ifndef CHASSIS_VEHICLE_HARDPOINTS_H
#define CHASSIS_VEHICLE_HARDPOINTS_H

#include "chassis/vehicle.h"

/// Each axle's hardpoints: the joints its layout needs are there as [x, y, z], no joint of
/// another layout, no two joints at one place, no arm of zero length, the wheel on the left.
/// The error is at the key concerned.
ch_status ch_vehicle_check_hardpoints(ch_vehicle* v, ch_error* err);

#endif

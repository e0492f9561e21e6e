// Pieces of the handling analysis shared between its files.
#ifndef CHASSIS_HANDLING_INTERNAL_H
#define CHASSIS_HANDLING_INTERNAL_H

#include "chassis/articulated.h"
#include "chassis/handling.h"
#include "chassis/steering.h"

#define CH_KMH (1.0 / 3.6)
#define CH_DEG (CH_PI / 180.0)

/// Static axle loads [N] of a unit: unit 0 on its own mass (front axle and rear group), a
/// towed unit as v->derived gives them (with the hitch loads).
void ch_handling_static_loads(const ch_vehicle* v, int unit, int laden, int with_hitch,
                              double* loads);

/// The axle properties at the given loads (loads[i] for axle i). Nullable: err.
ch_status ch_handling_axles_at(const ch_vehicle* v, int unit, int laden, const double* loads,
                               double vx, ch_handling_axle* axles, int* n, ch_error* err);

/// Lateral force [N] of one side of an axle (one tire, or two twin tires sharing the load
/// fz_side) in ISO-W-like vehicle axes: the left side as the tire model gives it, the right
/// side mirrored (Fy(alpha, gamma) -> -Fy(-alpha, -gamma)), as MF-Tyre does for TYRESIDE.
/// alpha and gamma are the ISO-W slip and inclination angles of that side's wheels.
double ch_handling_side_fy(const ch_tire* t, int twin, int right, double fz_side, double alpha,
                           double gamma, double vx);
/// One side of an axle at a fixed load and camber, prepared for many slip angles (the peak
/// search and the slip-angle root of the non-linear steady state): ch_handling_side_fy_at gives
/// the same bits as ch_handling_side_fy with the prepared arguments.
typedef struct ch_handling_side {
    ch_tire_fy_load load; // the tire at this side's load per tire and mirrored camber
    double sign, n;       // -1 for the right side; tires on the side
    int lifted;           // no load: no force
} ch_handling_side;
void ch_handling_side_prepare(ch_handling_side* s, const ch_tire* t, int twin, int right,
                              double fz_side, double gamma);
double ch_handling_side_fy_at(const ch_handling_side* s, double alpha, double vx);
/// As ch_handling_side_fy with the aligning moment [N m] too (full evaluation).
double ch_handling_side_fy_mz(const ch_tire* t, int twin, int right, double fz_side, double alpha,
                              double gamma, double vx, double* mz);

// the parts of the analysis, each filling its members of the result
ch_status ch_handling_do_transients(ch_handling_result* r, ch_error* err);
ch_status ch_handling_do_external(const ch_vehicle* v, ch_handling_result* r, ch_error* err);
ch_status ch_handling_do_low_speed(const ch_vehicle* v, ch_handling_result* r, ch_error* err);
ch_status ch_handling_do_limits(const ch_vehicle* v, ch_handling_result* r, ch_error* err);
ch_status ch_handling_do_longitudinal(const ch_vehicle* v, ch_handling_result* r, ch_error* err);
ch_status ch_handling_do_nonlinear(const ch_vehicle* v, ch_handling_result* r, ch_error* err);
ch_status ch_handling_do_slip_steer(const ch_vehicle* v, ch_handling_result* r, ch_error* err);
ch_status ch_handling_do_articulated(const ch_vehicle* v, ch_handling_result* r, ch_error* err);

/// The GSL status as a chassis error ("what: GSL reason").
ch_status ch_handling_gsl_error(ch_error* err, int gsl_status, const char* what);

#endif

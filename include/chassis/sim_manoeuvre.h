// chassis: the manoeuvres of the vehicle simulation (docs/sim.md, "Manoeuvre file",
// "Manoeuvres and their metrics").
//
// A manoeuvre is what the driver does (time tables of steering-wheel angle, pedals, gear and
// wind; closed-loop parts: holding the speed, following a circle, the fishhook's reversal at
// the roll rate's zero), the road it is done on, its initial speed and duration, and which
// standard's metrics are computed from the run. The built-in manoeuvres are made in code for
// a vehicle (its steering ratio, the standard's speed and amplitudes); a manoeuvre YAML file
// gives the same fields.
#ifndef CHASSIS_SIM_MANOEUVRE_H
#define CHASSIS_SIM_MANOEUVRE_H

#include <stdio.h>

#include "chassis/sim.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CH_SIM_TABLE_MAX 4096 // points of one time table
#define CH_SIM_MAX_SHIFTS 15  // upshifts of a manoeuvre (16 gears)

/// A time table: value against t [s], t strictly increasing, linear between the points and
/// held beyond them. n = 0: absent (the manoeuvre's default for that command).
typedef struct ch_sim_table {
    int n;
    double t[CH_SIM_TABLE_MAX];
    double v[CH_SIM_TABLE_MAX];
} ch_sim_table;

/// The table's value at t (0 for an absent table). No allocation.
CH_API double ch_sim_table_at(const ch_sim_table* tab, double t);

/// Which standard's metrics a run gives (include/chassis/sim_metrics.h).
typedef enum ch_sim_metrics_kind {
    CH_SIM_METRICS_NONE = 0,
    CH_SIM_METRICS_STEP_STEER,         // ISO 7401 step input
    CH_SIM_METRICS_SINE_DWELL,         // UN R140 / GTR 8
    CH_SIM_METRICS_CONSTANT_RADIUS,    // ISO 4138, slowly increasing speed
    CH_SIM_METRICS_RAMP_STEER,         // ISO 4138, constant speed, slowly increasing steer
    CH_SIM_METRICS_FREQUENCY_RESPONSE, // ISO 7401 random / sinusoidal input
    CH_SIM_METRICS_J_TURN,             // NHTSA rollover resistance
    CH_SIM_METRICS_FISHHOOK,           // NHTSA rollover resistance
    CH_SIM_METRICS_BRAKE_STRAIGHT,     // stopping distance, uniform or split friction
    CH_SIM_METRICS_BRAKE_IN_TURN,      // ISO 7975
    CH_SIM_METRICS_LIFT_OFF_IN_TURN,   // ISO 9816
    CH_SIM_METRICS_ACCELERATION,       // from rest, with gear changes
    CH_SIM_METRICS_CROSSWIND,          // ISO 12021
    CH_SIM_METRICS_ROAD,               // ISO 2631 in the time domain
    CH_SIM_METRICS_LANE_CHANGE,        // ISO 3888-1 / -2, open loop
    CH_SIM_METRICS_COUNT
} ch_sim_metrics_kind;

/// The manoeuvre names as `--manoeuvre` takes them ("step-steer", "sine-dwell",
/// "constant-radius", "ramp-steer", "frequency-response", "j-turn", "fishhook",
/// "brake-straight", "brake-in-turn", "lift-off-in-turn", "acceleration", "crosswind", "road",
/// "lane-change"; "none" for CH_SIM_METRICS_NONE). NULL when unknown.
CH_API const char* ch_sim_metrics_kind_name(ch_sim_metrics_kind k);
/// The kind of a name as above; CH_SIM_METRICS_COUNT when unknown. Nullable: name.
CH_API ch_sim_metrics_kind ch_sim_metrics_kind_from_name(const char* name);

/// A manoeuvre. Large (its tables): allocate it (ch_sim_manoeuvre_builtin, _load) and release
/// it with ch_sim_manoeuvre_free.
typedef struct ch_sim_manoeuvre {
    char name[64];
    ch_sim_metrics_kind metrics;
    double speed;             // [m/s] initial speed
    double duration;          // [s]
    int hold_speed;           // 1: a speed controller holds `speed` (or speed_table) through the
                              // longitudinal force / throttle; 0: the pedal tables act
    ch_sim_table speed_table; // [m/s] the held speed against time (constant-radius raises it);
                              // absent: `speed`
    ch_sim_table steering_wheel; // [rad] against t (absent: 0, or the path follower's)
    ch_sim_table throttle;    // [0, 1]
    ch_sim_table brake_pedal; // [0, 1]
    ch_sim_table gear;        // gear number against t (held, not interpolated); absent: the
                              // gear for the initial speed
    ch_sim_table wind_speed;  // [m/s] over the ground; absent: the vehicle's environment
    ch_sim_table wind_angle;  // [rad] direction it comes from (0 head, pi/2 from the left)
    double path_radius;       // [m] > 0: a driver model follows a circle of this radius
                              // (left turn), steering instead of the steering table
    int fishhook;             // 1: the steering reverses when the roll rate first falls to zero
                              // after the first steer (NHTSA fishhook 1a roll-rate feedback)
    double fishhook_angle;    // [rad] the steering-wheel angle magnitude of the fishhook
    double steer_rate;        // [rad/s] of the fishhook's steering (NHTSA: 720 deg/s)
    double dwell;             // [s] of the fishhook at the reversed angle before returning
    int stop_at_rest;         // 1: the run ends at rest (braking)
    double steer_onset;       // [s] when the manoeuvre's steering input (or brake, lift-off,
                              // gust) begins: the reference instant of its metrics
    double steer_complete;    // [s] when the steering input is complete (sine-dwell's
                              // "completion of steer"; the step's end)
    double amplitude;         // [rad] steering-wheel amplitude of a sine-dwell, a step, a J
    double target_lateral_acc; // [m/s^2] the step's wanted steady lateral acceleration
    double frequency;         // [Hz] sine-dwell's frequency; chirp's lowest
    double frequency_max;     // [Hz] chirp's highest
    char road_file[512];      // the road file the manoeuvre names ("" when inline or none)
    ch_sim_road* road;        // owned; NULL: level, smooth, mu 1
    // added with the built-ins and the driver:
    int turn_right;           // 1: the path_radius circle turns right (the mirrored manoeuvre)
    double path_until;        // [s] the path follower steers until then and holds its last
                              // angle after (brake-in-turn, lift-off: INFINITY when it never
                              // lets go)
    double hold_speed_until;  // [s] the speed controller acts until then, the pedal tables
                              // after (lift-off, brake-in-turn: INFINITY when always)
    double understeer_gradient; // K [rad/(m/s^2)] of ch. 25 (25.6, road-wheel angle), the
                              // path follower's feed-forward term K V^2 / R
    double fishhook_reversal_rate; // [rad/s] the fishhook reverses when the roll rate in the
                              // turn's sense falls to this (0: its zero)
    int n_shifts;             // upshifts: the driver changes from gear i + 1 to i + 2 when the
    double shift_speed[CH_SIM_MAX_SHIFTS]; // speed [m/s] passes shift_speed[i] (absent: none)
} ch_sim_manoeuvre;

/// What a built-in manoeuvre is made from beyond the vehicle: NAN (or 0) fields take the
/// standard's value.
typedef struct ch_sim_manoeuvre_params {
    double speed;              // [m/s]
    double duration;           // [s]
    double amplitude;          // [rad] steering-wheel angle (step, sine-dwell, J-turn)
    double target_lateral_acc; // [m/s^2] (step: 4 m/s^2)
    double path_radius;        // [m] (constant-radius, brake-in-turn, lift-off: 100 m)
    double mu;                 // road friction (1.0)
    double split_mu_left, split_mu_right; // brake-straight on split friction (NAN: uniform)
    // added with the built-ins:
    double steer_rate;         // [rad/s] ramp-steer's (UN R140's slowly increasing steer:
                               // 13.5 deg/s at 80 km/h), the J-turn's and fishhook's
    double brake_pedal;        // [0, 1] the brake step of brake-straight, brake-in-turn
    double direction;          // +1 (default) a first steer or turn to the left, -1 right
    double train;              // > 0: the steer of the whole train's steady turn (the
                               // articulated model's, for --model articulated); NAN or 0
                               // (default): the motor unit's of ch. 25
} ch_sim_manoeuvre_params;

/// Every field NAN (the standard's value).
CH_API void ch_sim_manoeuvre_params_init(ch_sim_manoeuvre_params* p);

/// The built-in manoeuvre `name` for vehicle v (its steering ratio, mass, the steering angle of
/// a lateral acceleration from ch. 25's steady state). Returns CH_E_INVALID_ARG (unknown name:
/// the message lists the names), CH_E_INVALID_INPUT (the vehicle cannot do it: why),
/// CH_E_NOMEM. Ownership: *out belongs to the caller. Nullable: p (defaults), err.
CH_API ch_status ch_sim_manoeuvre_builtin(const char* name, const ch_vehicle* v,
                                          const ch_sim_manoeuvre_params* p,
                                          ch_sim_manoeuvre** out, ch_error* err);
/// Read a manoeuvre file (docs/sim.md "Manoeuvre file"): errors name the file, line and key.
/// Returns CH_E_IO, CH_E_INVALID_INPUT, CH_E_NOMEM. Nullable: v (then the gear for the
/// initial speed is 1 and `metrics` needing the vehicle are refused), err.
CH_API ch_status ch_sim_manoeuvre_load(const char* path, const ch_vehicle* v,
                                       ch_sim_manoeuvre** out, ch_error* err);
/// The same from YAML text; name is the file name in messages (NULL "(string)").
CH_API ch_status ch_sim_manoeuvre_parse(const char* yaml, size_t len, const char* name,
                                        const ch_vehicle* v, ch_sim_manoeuvre** out,
                                        ch_error* err);
/// Write m as a manoeuvre file (docs/sim.md "Manoeuvre file") that ch_sim_manoeuvre_parse
/// reads back to the same fields (numbers to 17 digits in the keys' units). A road is written
/// as its road_file; a road built in code (m->road without road_file) is not written.
/// Returns CH_E_IO (a write failed), CH_E_INVALID_ARG.
CH_API ch_status ch_sim_manoeuvre_write(const ch_sim_manoeuvre* m, FILE* out, ch_error* err);
/// Release a manoeuvre and its road. Nullable: m.
CH_API void ch_sim_manoeuvre_free(ch_sim_manoeuvre* m);

/// The names of the built-in manoeuvres, in the order `chassis simulate --list` prints them;
/// returns their count. Nullable: names (then only the count).
CH_API int ch_sim_manoeuvre_names(const char** names, int max);
/// One line on what a built-in does and its standard; NULL when unknown.
CH_API const char* ch_sim_manoeuvre_description(const char* name);

/// The driver of a manoeuvre: the state its closed-loop parts keep (speed controller's
/// integral, the path follower's, the fishhook's phase). Plain data, no allocation.
typedef struct ch_sim_driver {
    const ch_sim_manoeuvre* man; // borrowed
    const ch_sim_model* model;   // borrowed (mass, steering ratio, wheelbase for the gains)
    double steering_ratio;       // tau_s [-] of the steered axle
    double wheelbase;            // l [m]
    double mass;                 // [kg]
    double speed_integral;       // the speed controller's integral [m]
    int phase;                   // fishhook: 0 first steer, 1 reversed, 2 returned
    double phase_t;              // [s] when the phase began
    double last_t;               // [s] of the previous call
    double last_p;               // [rad/s] roll rate at the previous call
    // added with the driver:
    double understeer_gradient;  // K [rad/(m/s^2)] (the manoeuvre's)
    double speed_gain_p;         // k_p [1/s] of the speed controller: a_x = k_p e + k_i int e
    double speed_gain_i;         // k_i [1/s^2]
    double held_steer;           // [rad] the steering-wheel angle the path follower held last
    int gear;                    // the gear engaged (gear changes by shift_speed)
    int started;                 // 0 before the first call
    double shift_t;              // [s] of the last gear change (-INFINITY: none yet)
} ch_sim_driver;

/// Set the driver up for man on model. Returns CH_E_INVALID_ARG.
CH_API ch_status ch_sim_driver_init(ch_sim_driver* d, const ch_sim_manoeuvre* man,
                                    const ch_sim_model* model, ch_error* err);
/// The ch_sim_driver_fn of a manoeuvre: user is a ch_sim_driver. Sets the steering-wheel
/// angle, throttle, brake pedal, gear, wind and (when holding the speed on a model without
/// wheel spins) the longitudinal force; returns 1 after the duration (never before).
CH_API int ch_sim_driver_step(void* user, const ch_sim_motion* m, ch_sim_controls* u);

#ifdef __cplusplus
}
#endif

#endif

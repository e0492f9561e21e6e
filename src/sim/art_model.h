// Internal: the data of the non-linear articulated model (docs/sim.md, "articulated"), read
// once from the vehicle by sim_articulated_build (model_articulated.c); the kinematics and the
// right-hand side (art_rhs.c) and the outputs (art_outputs.c) only read it.
//
// State: the positions q = [X, Y, psi, theta_2..theta_n, phi_1..phi_n], the generalised
// speeds w = [u, v, r, theta_2'..theta_n', phi_1'..phi_n'] in the same order (w_i is the rate
// of q_i but for u, v, the motor unit's velocity in its own axes), the spin omega of each
// wheel station, then, with transient slip, the lagged slip angle and the lagged longitudinal
// slip of each wheel station.
#ifndef CHASSIS_SIM_ART_MODEL_H
#define CHASSIS_SIM_ART_MODEL_H

#include "sim/sim_driveline.h"
#include "sim/sim_model.h"

#define ART_MAX_W (3 + 2 * CH_MAX_UNITS) // generalised speeds
#define ART_LOW_SPEED 0.1                // [m/s] the least speed a slip angle divides by
#define ART_KAPPA_SPEED 1.0 // [m/s] the least speed a kinematic longitudinal slip divides by
                            // (as the 14-DOF model's V_LOW)
#define ART_SECANT_ITER 6   // the compliance steer's secant steps at the most, to
#define ART_SECANT_TOL 1e-12 // [rad] this change
#define ART_OMEGA_HOLD 1.0  // [rad/s] a brake's or the rolling resistance's torque falls
                            // linearly to 0 below this spin (as the 14-DOF model's)
#define ART_FIFTH_WHEEL_ROLL 1.0e7 // [N m/rad] assumed where hitch.roll_stiffness is not
                                   // given: a fifth wheel with the frames at it (docs/sim.md)

/// One wheel station: one side of an axle (twin tires: two tires at half its load).
typedef struct art_wheel {
    int unit, axle;     // unit 0.., axle of the unit
    const ch_tire* tire;
    double x, y;        // [m] ahead of the unit's centre of mass, to the left
    double load;        // [N] static load of the station (with the hitch loads)
    double n_tires;     // 1, or 2 twin
    double c_lin;       // [N/rad] linear cornering stiffness of the station (linear_tires)
    double mu_x;        // [-] peak longitudinal friction at the static load
    double sigma;       // [m] lateral relaxation length
    double sigma_k;     // [m] longitudinal relaxation length
    double c_kappa;     // [N] longitudinal slip stiffness of the station (linear_tires)
    double jw;          // [kg m^2] spin inertia of the station's wheels (twin: both)
    double radius;      // [m] rolling radius
    double steer;       // [-] road-wheel angle per steering-wheel angle (0: unsteered)
    double roll_steer;  // [rad/rad] steer per the unit's roll (25.12)
    double compl_steer; // [rad/N] steer per the axle's lateral force (25.13)
    double steer_compl; // [rad/(N m)] the steering's compliance to the kingpins' moment
    double trail;       // [m] caster trail
    double f0, k_roll;  // rolling resistance f0 + K V^2
    double roll_k, roll_c; // [N m/rad], [N m s/rad] the axle's roll stiffness and damping
    double track;       // [m]
    double h_rc;        // [m] roll-centre height of the axle
    double transfer;    // [N per N] load change per unit of the longitudinal inertia moment
                        // sum m_k a_x h_k (23.1; docs/sim.md)
    double brake_full;  // [N m] brake torque at full pedal (towed units; the motor unit's from
                        // sim_brakes)
    double drive_share; // [-] of a positive commanded longitudinal force
    double brake_share; // [-] of a negative one
} art_wheel;

typedef struct art_unit {
    double mass, jz;    // [kg], [kg m^2]
    double jx;          // [kg m^2] roll inertia about the centre of mass
    double d;           // [m] centre of mass behind the hitch in front (towed units)
    double h;           // [m] the next unit's hitch behind this centre of mass
    double h_roll;      // [m] centre of mass above the roll axis
    double height;      // [m] of the centre of mass
    double area_cx;     // S Cx [m^2]
    double area_cy_b;   // S (Cy),beta [m^2/rad] (the motor unit's; 0 for a towed unit)
    double area_cmz_b;  // S l_ref (CMz),beta [m^3/rad] (the motor unit's; 0 towed)
    double k_hitch;     // [N m/rad] roll stiffness of the hitch in front (0: a ball, free)
} art_unit;

typedef struct art_model {
    int n_units, n_wheels;
    int nw;             // generalised speeds 3 + (n - 1) + n
    int i_om;           // the first wheel spin's slot (2 nw)
    int i_lag;          // first lag slot (n_states when none): the slip angles, then from
    int i_kap;          // i_kap the longitudinal slips
    art_unit un[CH_MAX_UNITS];
    art_wheel wh[CH_SIM_MAX_WHEELS];
    int n_motor_wheels; // stations of the motor unit (2 per axle, first)
    double mass, gravity, steering_ratio;
    int linear, lag, rigid_roll;
    int compliant;      // an axle has compliance steer (with the vehicle's tires only)
    double rho, wind_speed, wind_angle;
    sim_driveline dl;
    sim_brakes br;
    int has_brakes;
    ch_sim_slot slots[CH_SIM_MAX_STATES];
    char names[CH_SIM_MAX_STATES][CH_SIM_NAME_LEN];
    char wheel_names[CH_SIM_MAX_WHEELS][8];
} art_model;

/// The velocity kinematics at (q, w): per unit its heading, yaw rate, the partial velocities
/// (earth axes) of its reference point (the centre of mass without the roll offset) and of
/// its yaw, and the bias acceleration of that point (the terms in w w).
typedef struct art_kin {
    double psi[CH_MAX_UNITS], r[CH_MAX_UNITS];
    double ex[CH_MAX_UNITS][2], ey[CH_MAX_UNITS][2];
    double pv[CH_MAX_UNITS][ART_MAX_W][2]; // d v_ref / d w_i
    double pr[CH_MAX_UNITS][ART_MAX_W];    // d r_k / d w_i
    double bias[CH_MAX_UNITS][2];
    double vx[CH_SIM_MAX_WHEELS], vy[CH_SIM_MAX_WHEELS]; // contact point, unit axes
    double pw[CH_SIM_MAX_WHEELS][ART_MAX_W][2];          // d v_contact / d w_i, earth
} art_kin;

/// What one evaluation computes.
typedef struct art_eval {
    double f[CH_SIM_MAX_STATES];
    double wdot[ART_MAX_W];
    double fz[CH_SIM_MAX_WHEELS], fx[CH_SIM_MAX_WHEELS], fy[CH_SIM_MAX_WHEELS];
    double alpha[CH_SIM_MAX_WHEELS], mu[CH_SIM_MAX_WHEELS], delta[CH_SIM_MAX_WHEELS];
    double kappa[CH_SIM_MAX_WHEELS], omega[CH_SIM_MAX_WHEELS], mz[CH_SIM_MAX_WHEELS];
    double vxw[CH_SIM_MAX_WHEELS]; // [m/s] the contact's speed along the wheel's heading
    double delta0[CH_SIM_MAX_WHEELS]; // [rad] the steer without the compliances
    double j_drive[CH_SIM_MAX_WHEELS]; // [kg m^2] the driveline's inertia at each station
    double drive_torque[CH_SIM_MAX_WHEELS], brake_torque[CH_SIM_MAX_WHEELS];
    double hitch_force[CH_MAX_UNITS][2]; // [N] on unit k from the unit before it, earth axes
    double engine_speed, master_pressure;
    int braking;
    art_kin kin;
} art_eval;

/// Index helpers of the state layout.
static inline int art_q_theta(int k) { return 3 + (k - 1); }           // k = 1..n-1
static inline int art_q_phi(const art_model* a, int k) { return 3 + (a->n_units - 1) + k; }
static inline int art_w(const art_model* a, int i) { return a->nw + i; } // slot of w_i

void art_kinematics(const art_model* a, const double* y, art_kin* k);
/// The drive and brake torques of every station at the spins omega (art_wheels.c): the
/// commanded longitudinal force by the drive or brake shares, or the driveline at the throttle
/// and the brakes at the pedal; e->drive_torque, brake_torque, j_drive, engine_speed,
/// master_pressure, braking.
void art_wheel_torques(const art_model* a, const ch_sim_controls* u, const double* omega,
                       art_eval* e);
/// The tire forces of station i in its wheel's axes at load fz, slip angle alpha, longitudinal
/// slip kappa, road friction mu and forward speed vx (art_wheels.c): fx, fy [N], mz [N m].
void art_tire_forces(const art_model* a, int i, double fz, double alpha, double kappa, double mu,
                     double vx, double* fx, double* fy, double* mz);
/// The wheel spins' (23.4) and the lagged longitudinal slips' rates into e->f (art_wheels.c).
void art_spin_rates(const art_model* a, const double* y, art_eval* e);
/// The aerodynamic force on each unit at its centre of mass (earth axes) f[k] and its yaw
/// moment mz[k] (art_aero.c).
void art_aero(const art_model* a, const double* y, const ch_sim_controls* u, const art_kin* k,
              double f[][2], double* mz);
/// The sign a brake or the rolling resistance takes against the spin omega, held at rest.
double art_hold(double omega);
/// The whole evaluation at (y, u). No allocation.
void art_eval_at(const ch_sim_model* m, const double* y, const ch_sim_controls* u, art_eval* e);

void art_rhs(const ch_sim_model* m, double t, const double* y, const ch_sim_controls* u,
             double* dydt, sim_aux* aux);
void art_signals(const ch_sim_model* m, double t, const double* y, const ch_sim_controls* u,
                 const double* dydt, ch_sim_signals* s);
void art_motion(const ch_sim_model* m, double t, const double* y, const double* dydt,
                ch_sim_motion* out);
ch_status art_initial(const ch_sim_model* m, double speed, const ch_sim_controls* u, double* y,
                      ch_error* err);
void art_position_rates(const ch_sim_model* m, const double* y, double* dqdt);
void art_lag_rates(const ch_sim_model* m, const double* y, double* lambda);
void art_lag_coupling(const ch_sim_model* m, const double* y, int* slot, double* gain);

/// Hold every unit's roll at zero (the roll made rigid: its rates stay 0), for the comparison
/// with the linear model of 25.17-25.18, which has no roll. m must be an articulated model.
void sim_articulated_rigid_roll(ch_sim_model* m, int rigid);

extern const sim_model_ops articulated_ops;

#endif

// The deformable body of the double-track models (G&M 29.4, 25.13): the steady load transfer
// of a two-part body against its closed form (series and parallel roll springs), the rigid
// limit, the twist mode against the roll-plane oscillator, energy, mirror symmetry, straight
// running.
#include <gsl/gsl_eigen.h>
#include <math.h>
#include <string.h>

#include "ch_test.h"
#include "sim_dt_energy.h"
#include "sim_dt_test.h"
#include "chassis/chassis.h"
#include "chassis/sim.h"
#include "chassis/sim_linear.h"
#include "sim/dt_internal.h"

CH_TEST_SUITE(sim_deformable);

#define CAR "sim/deformable-car.yaml"

// the test car, with another torsional stiffness (NULL: the file's; "rigid": none)
static ch_vehicle* car_with(const char* stiffness) {
    if (!stiffness) return ch_test_vehicle(CAR, NULL, 0);
    char set[96];
    snprintf(set, sizeof set, "body.torsional_stiffness=%s", stiffness);
    const char* sets[] = {set};
    int rigid = strcmp(stiffness, "rigid") == 0;
    ch_vehicle* v = ch_test_vehicle(CAR, sets, !rigid);
    if (rigid) v->units[0].body.torsional_stiffness = NAN;
    return v;
}

// a steady turn of the 10-DOF at lateral acceleration ay: the state and its evaluation
static void steady_turn(const ch_sim_model* m, double ay, ch_sim_equilibrium* eq, dt_eval* e) {
    ch_error err;
    CH_ASSERT_OK(ch_sim_equilibrium_turn(m, 20.0, NAN, ay, NULL, eq, &err), &err);
    double f[CH_SIM_MAX_STATES];
    dt_evaluate(m, eq->y, &eq->u, e, f, NULL);
}

// the lateral load transfer of each axle, (F_z,right - F_z,left) / 2
static void transfer(const dt_eval* e, double out[2]) {
    for (int k = 0; k < 2; k++) out[k] = 0.5 * (e->fz[2 * k + 1] - e->fz[2 * k]);
}

// The closed form of a two-part body in a steady turn (G&M 25.11, 25.13), linear: on axle k
// the suspension's roll stiffness S_k = K_k - W_s,k d_k (the springs and bar less the
// gravity moment of its sprung load on the arm d_k = h_s - h_rc,k above the roll centre) in
// series with the tires' K_t,k = k_t t^2 / 2; the body part k driven by d_k Y_k (Y_k the
// axle's link force, its tire force less the unsprung mass's share) and, through the
// suspension, the roll centre's and the unsprung mass's moments h_rc Y_k + m_u h_u a_y; the
// parts joined by the torsion spring K_w (parallel to each other through it):
//   (K_e,f + K_w) phi_f - K_w phi_r = M_f,   -K_w phi_f + (K_e,r + K_w) phi_r = M_r
// with K_e = S K_t / (S + K_t), M_k = d_k Y_k + r J_w sum omega + S_k (h_rc,k Y_k + m_u,k h_u,k
// a_y) / (S_k + K_t,k);
// the axle's roll phi_u = (S phi + h_rc Y + m_u h_u a_y) / (S + K_t), its transfer
// K_t phi_u / t. kw = INFINITY: the rigid body.
static void closed_form(const ch_vehicle* v, const double* y, const dt_eval* e, double kw,
                        double out[2]) {
    const ch_unit* un = &v->units[0];
    ch_mass_state ms = ch_vehicle_mass(v, 0, 0);
    double g = v->environment.gravity, fy[2] = {0, 0}, mtot = ms.mass;
    for (int k = 0; k < 2; k++) fy[k] = e->fyv[2 * k] + e->fyv[2 * k + 1];
    double ay = (fy[0] + fy[1]) / mtot;
    double ke[2], mk[2], s[2], kt[2], h[2];
    for (int k = 0; k < 2; k++) {
        const ch_axle* ax = &un->axles[k];
        double t = ax->track, mu = ax->unsprung_mass;
        double ly = fy[k] - mu * ay;
        double d = ms.sprung_height - ax->roll_centre_height;
        double ws = ms.axle_load[k] - mu * g;
        s[k] = ax->roll_stiffness - ws * d;
        kt[k] = ax->tire.vertical_stiffness * t * t / 2;
        ke[k] = s[k] * kt[k] / (s[k] + kt[k]);
        h[k] = ax->roll_centre_height * ly + mu * ax->tire.rolling_radius * ay;
        double gyro = y[DT_R] * ax->wheel_inertia * (e->omega[2 * k] + e->omega[2 * k + 1]);
        mk[k] = d * ly + gyro + s[k] * h[k] / (s[k] + kt[k]);
    }
    double phi[2];
    if (isinf(kw)) {
        phi[0] = phi[1] = (mk[0] + mk[1]) / (ke[0] + ke[1]);
    } else {
        double a = ke[0] + kw, b = -kw, c = ke[1] + kw, det = a * c - b * b;
        phi[0] = (c * mk[0] - b * mk[1]) / det;
        phi[1] = (a * mk[1] - b * mk[0]) / det;
    }
    for (int k = 0; k < 2; k++) {
        double phu = (s[k] * phi[k] + h[k]) / (s[k] + kt[k]);
        out[k] = kt[k] * phu / un->axles[k].track;
    }
}

// a finite torsional stiffness: each axle's transfer within 0.5 % of the closed form; it
// differs from the rigid body's by more than 2 % (four times that), towards the transfer of two parts
// free of each other (K_w = 0): the compliance moves the distribution from the roll
// stiffnesses' towards the sprung moments' of each axle (G&M 25.13)
Test(sim_deformable, load_transfer_of_a_two_part_body) {
    ch_vehicle* v = car_with(NULL);
    ch_sim_model* m = dt_test_model(v, CH_SIM_10DOF, 1);
    const dt_model* d = dt_of(m);
    cr_assert(d->twist && d->k_twist == 40000.0, "the file's torsional stiffness");
    for (int sgn = -1; sgn <= 1; sgn += 2) {
        ch_sim_equilibrium eq;
        dt_eval e;
        steady_turn(m, 2.0 * sgn, &eq, &e);
        double sim[2], cf[2], rigid[2], free[2];
        transfer(&e, sim);
        closed_form(v, eq.y, &e, d->k_twist, cf);
        closed_form(v, eq.y, &e, INFINITY, rigid);
        closed_form(v, eq.y, &e, 0.0, free);
        for (int k = 0; k < 2; k++) {
            CH_EXPECT_REL(sim[k], cf[k], 5e-3, k == 0 ? "front transfer" : "rear transfer");
            cr_expect(fabs(rigid[k] - sim[k]) > 0.02 * fabs(sim[k]), "axle %d: %g deformable, %g rigid",
                      k, sim[k], rigid[k]);
            cr_expect((sim[k] - rigid[k]) * (free[k] - sim[k]) > 0, "axle %d: %g between %g and %g",
                      k, sim[k], rigid[k], free[k]);
        }
        // the twist carries the moment K_w phi_t: the front's roll against the rear's
        cr_expect(fabs(eq.y[d->itw]) > 1e-4, "twist %g rad", eq.y[d->itw]);
    }
    ch_sim_model_free(m);
    ch_vehicle_free(v);
}

// a very stiff body gives the rigid model's per-axle transfer to 1e-6, and the closed form's
// rigid limit within 0.5 %
Test(sim_deformable, a_stiff_body_is_the_rigid_one) {
    ch_vehicle* vr = car_with("rigid");
    ch_vehicle* vs = car_with("1e9");
    ch_sim_model* mr = dt_test_model(vr, CH_SIM_10DOF, 1);
    ch_sim_model* ms = dt_test_model(vs, CH_SIM_10DOF, 1);
    cr_assert(!dt_of(mr)->twist && dt_of(ms)->twist);
    ((dt_model*)ms->impl)->k_twist = 1e12; // beyond the schema's range: the limit
    ch_sim_equilibrium eq, eqs;
    dt_eval er, es;
    steady_turn(ms, 3.0, &eqs, &es);
    steady_turn(mr, 3.0, &eq, &er);
    double tr[2], ts[2], cf[2];
    transfer(&er, tr);
    transfer(&es, ts);
    closed_form(vr, eq.y, &er, INFINITY, cf);
    for (int k = 0; k < 2; k++) {
        CH_EXPECT_REL(ts[k], tr[k], 1e-6, "stiff against rigid");
        CH_EXPECT_REL(tr[k], cf[k], 5e-3, "rigid against the closed form");
    }
    ch_sim_model_free(mr);
    ch_sim_model_free(ms);
    ch_vehicle_free(vr);
    ch_vehicle_free(vs);
}

// The roll plane of the two-part body on its suspensions and tires (G&M 29.4): the parts'
// rolls phi_f, phi_r (inertias J_x (1 - s), J_x s, s the rear part's share of the sprung
// load), the axles' rolls phi_u,k (m_u t^2 / 4), the energy
//   V = sum_k [S_k (phi_k - phi_u,k)^2 + K_t,k phi_u,k^2] / 2 + K_w (phi_r - phi_f)^2 / 2
// (S_k the suspension's roll stiffness less the sprung load's gravity moment W_s,k d_k).
// The torsional oscillator is its mode with the parts in opposition; its natural frequency
// [rad/s] by gsl_eigen_gensymm.
static double twist_frequency(const ch_vehicle* v, double kw) {
    const ch_unit* un = &v->units[0];
    ch_mass_state ms = ch_vehicle_mass(v, 0, 0);
    double g = v->environment.gravity, ws[2], s[2], kt[2], ju[2];
    for (int k = 0; k < 2; k++) {
        const ch_axle* ax = &un->axles[k];
        double t = ax->track;
        ws[k] = ms.axle_load[k] - ax->unsprung_mass * g;
        s[k] = ax->roll_stiffness - ws[k] * (ms.sprung_height - ax->roll_centre_height);
        kt[k] = ax->tire.vertical_stiffness * t * t / 2;
        ju[k] = ax->unsprung_mass * t * t / 4;
    }
    double share = ws[1] / (ws[0] + ws[1]);
    double Kd[16] = {s[0] + kw, -kw, -s[0], 0,
                     -kw, s[1] + kw, 0, -s[1],
                     -s[0], 0, s[0] + kt[0], 0,
                     0, -s[1], 0, s[1] + kt[1]};
    double Md[16] = {0};
    Md[0] = ms.sprung_Jx * (1 - share), Md[5] = ms.sprung_Jx * share, Md[10] = ju[0], Md[15] = ju[1];
    gsl_matrix_view K = gsl_matrix_view_array(Kd, 4, 4), M = gsl_matrix_view_array(Md, 4, 4);
    gsl_vector* w2 = gsl_vector_alloc(4);
    gsl_matrix* x = gsl_matrix_alloc(4, 4);
    gsl_eigen_gensymmv_workspace* ws4 = gsl_eigen_gensymmv_alloc(4);
    gsl_eigen_gensymmv(&K.matrix, &M.matrix, w2, x, ws4);
    double w = NAN;
    int found = 0;
    for (int i = 0; i < 4; i++) {
        double f = gsl_matrix_get(x, 0, i), r = gsl_matrix_get(x, 1, i);
        // the parts in opposition, and they (not the axles) move most
        int body = fabs(f) > fabs(gsl_matrix_get(x, 2, i)) && fabs(r) > fabs(gsl_matrix_get(x, 3, i));
        if (f * r < 0 && body) w = sqrt(gsl_vector_get(w2, i)), found++;
    }
    cr_assert_eq(found, 1, "one twist mode in the roll plane");
    gsl_eigen_gensymmv_free(ws4);
    gsl_matrix_free(x);
    gsl_vector_free(w2);
    return w;
}

// the linearised model's twist mode (ch_sim_linearize about rest, without damping and tire
// horizontal forces: the roll plane is then uncoupled) at the roll-plane oscillator's
// frequency within 1 %, for a soft body (twist below the wheel hop) and a stiff one (above)
Test(sim_deformable, twist_mode_frequency) {
    const char* stiffness[] = {"40000", "2e6"};
    for (int c = 0; c < 2; c++) {
        ch_vehicle* v = car_with(stiffness[c]);
        ch_sim_model* m = dt_test_model(v, CH_SIM_10DOF, 1);
        dt_model* d = (dt_model*)m->impl;
        d->no_damping = d->no_horizontal = 1;
        ch_sim_equilibrium eq;
        memset(&eq, 0, sizeof eq);
        ch_sim_controls_init(&eq.u);
        eq.n_states = ch_sim_model_states(m);
        cr_assert_eq(ch_sim_model_initial(m, 0.0, &eq.u, eq.y, NULL), CH_OK);
        ch_sim_linear lin;
        ch_error err;
        CH_ASSERT_OK(ch_sim_linearize(m, &eq, &lin, &err), &err);
        ch_linsys_modes* modes = NULL;
        CH_ASSERT_OK(ch_sim_linear_modes(&lin, &modes, &err), &err);
        int itw = -1; // the twist rate's linear state (the shapes' largest component is 1)
        for (int i = 0; i < lin.n_states; i++)
            if (lin.slot[i] == d->itw + 1) itw = i;
        cr_assert(itw >= 0, "phi_twist is a linear state");
        double expected = twist_frequency(v, d->k_twist), best = INFINITY;
        for (int k = 0; k < modes->count; k++) {
            const ch_linsys_mode* md = &modes->mode[k];
            double shape = hypot(modes->shape_re[k * modes->shape_len + itw],
                                 modes->shape_im[k * modes->shape_len + itw]);
            if (md->omega_n > 0 && shape > 0.3 && fabs(md->omega_n - expected) < fabs(best - expected))
                best = md->omega_n;
        }
        CH_EXPECT_REL(best, expected, 1e-2, stiffness[c]);
        ch_linsys_modes_free(modes);
        ch_sim_linear_free(&lin);
        ch_sim_model_free(m);
        ch_vehicle_free(v);
    }
}

// kinetic and potential energy of the two-part body (the rigid model's of sim_dt_energy.h, with J_x - J_xr on the body frame, J_xr (p + phi_t')^2 / 2 and K_w phi_t^2 / 2)
static double energy(const ch_sim_model* m, const double* y) {
    const dt_model* d = dt_of(m);
    double u = y[DT_U], v = y[DT_V], w = y[DT_W_], p = y[DT_P], q = y[DT_Q], r = y[DT_R];
    double pr = p + y[d->itw + 1], jf = d->jx - d->jx_twist;
    double T = 0.5 * d->ms * (u * u + v * v + w * w) +
               0.5 * (jf * p * p + d->jy * q * q + d->jz * r * r - 2 * d->jxz * p * r) +
               0.5 * d->jx_twist * pr * pr;
    dt_eval e;
    double buf[CH_SIM_MAX_STATES];
    dt_kinematics(y, &e);
    dt_suspension(d, dt_twist_suspension_state(d, y, &e, buf), &e);
    return T + d->ms * d->g * y[DT_Z] + 0.5 * d->k_twist * y[d->itw] * y[d->itw] +
           dt_test_energy_wheels(d, y, &e);
}

// without damping and tire horizontal forces a bounce-pitch-roll-twist motion keeps its
// energy: drift below 1e-6 of the motion's energy over 10 s (rk4, 0.2 ms)
Test(sim_deformable, energy_is_conserved) {
    ch_vehicle* v = car_with(NULL);
    for (int kind = CH_SIM_10DOF; kind <= CH_SIM_14DOF; kind++) {
        ch_sim_model* m = dt_test_model(v, (ch_sim_model_kind)kind, 1);
        dt_model* d = (dt_model*)m->impl;
        d->no_damping = d->no_horizontal = 1;
        double y[CH_SIM_MAX_STATES];
        cr_assert_eq(ch_sim_model_initial(m, 0.0, NULL, y, NULL), CH_OK);
        double e_static = energy(m, y);
        y[DT_Z] += 0.02, y[DT_PHI] += 0.01, y[DT_THETA] -= 0.008, y[DT_P] = 0.05, y[DT_Q] = 0.02;
        y[d->itw] = 0.01, y[d->itw + 1] = -0.1, y[d->izd + 2] = 0.1;
        ch_sim_result res;
        double motion, drift = dt_test_energy_drift(m, y, e_static, energy, &res, &motion);
        cr_expect(fabs(drift) < 1e-6 * motion, "drift %g J of %g J", drift, motion);
        cr_expect(fabs(res.final_state[d->itw] - y[d->itw]) > 1e-4, "it twisted");
        ch_sim_result_free(&res);
        ch_sim_model_free(m);
    }
    ch_vehicle_free(v);
}

static void run(const ch_sim_model* m, double speed, const ch_sim_controls* u, double duration,
                ch_sim_result* res) {
    double y[CH_SIM_MAX_STATES];
    cr_assert_eq(ch_sim_model_initial(m, speed, u, y, NULL), CH_OK);
    ch_sim_run_opts o;
    ch_sim_run_opts_init(&o);
    o.dt = 1e-3;
    o.duration = duration;
    o.record_every = 0;
    ch_error e;
    CH_ASSERT_OK(ch_sim_run(m, y, u, &o, res, &e), &e);
}

// a left and a right steer twist the body in mirror (the car is symmetric); running straight
// with drive torque it does not twist
Test(sim_deformable, mirror_and_straight_running) {
    ch_vehicle* v = car_with(NULL);
    for (int kind = CH_SIM_10DOF; kind <= CH_SIM_14DOF; kind++) {
        ch_sim_model* m = dt_test_model(v, (ch_sim_model_kind)kind, 1);
        const dt_model* d = dt_of(m);
        ch_sim_controls u;
        ch_sim_controls_init(&u);
        // driven by the front wheels' torques (14-DOF) or a force (10-DOF): the car has no engine
        u.drive_torque[0] = u.drive_torque[1] = 150;
        if (kind == CH_SIM_10DOF) u.longitudinal_force = 1000;
        ch_sim_result l, r, s;
        u.steering_wheel_angle = 0.6;
        run(m, 20, &u, 3, &l);
        u.steering_wheel_angle = -0.6;
        run(m, 20, &u, 3, &r);
        u.steering_wheel_angle = 0;
        run(m, 20, &u, 3, &s);
        double tl = l.final_state[d->itw], tr = r.final_state[d->itw];
        cr_expect(fabs(tl) > 1e-4, "twist %g rad in the turn", tl);
        CH_EXPECT_ABS(tl, -tr, 1e-9 * fabs(tl), "twist left against right");
        CH_EXPECT_ABS(l.final_state[DT_PHI], -r.final_state[DT_PHI], 1e-9 * fabs(tl), "roll");
        cr_expect(fabs(s.final_state[d->itw]) < 1e-12, "straight: twist %g rad", s.final_state[d->itw]);
        cr_expect(fabs(s.final_state[d->itw + 1]) < 1e-12, "straight: twist rate %g", s.final_state[d->itw + 1]);
        cr_expect(s.final_state[DT_U] > 21, "it accelerated (%g m/s)", s.final_state[DT_U]);
        ch_sim_result_free(&l);
        ch_sim_result_free(&r);
        ch_sim_result_free(&s);
        ch_sim_model_free(m);
    }
    ch_vehicle_free(v);
}

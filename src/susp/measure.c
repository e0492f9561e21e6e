// The kinematic quantities of a wheel at a solved pose (G&M 25.13, 26; Milliken ch. 17 for the
// constructions): the wheel's angles from the spindle's axis, the steering axis through the
// ball joints (the top mount for a MacPherson strut) and its ground point, the springs'
// lengths through the arms' rotation, and, from the pose's rate per unit travel (J q' = e6),
// the motion ratios, the instant centres and the roll centre.
#include "susp/susp_internal.h"

// the velocity of the upright's point P: v + omega x (P - t)
static void point_rate(const ch_susp_pose* p, const double* dq, const double* P, double* out) {
    double rho[3], w[3];
    v3_sub(P, p->t, rho);
    v3_cross(dq + 3, rho, w);
    for (int k = 0; k < 3; k++)
        out[k] = dq[k] + w[k];
}

// a mount on an arm: the arm turns about its pivots' axis by the angle its ball joint has
// turned; the mount's position and its velocity from the ball joint's velocity
static void arm_mount(const double* front, const double* rear, const double* outer0,
                      const double* outer, const double* outer_rate, const double* mount0,
                      double* mount, double* mount_rate) {
    double e[3], u0[3], u[3];
    v3_sub(rear, front, e);
    v3_scale(e, 1.0 / v3_norm(e));
    v3_sub(outer0, front, u0);
    v3_sub(outer, front, u);
    double a0 = v3_dot(u0, e), a = v3_dot(u, e);
    for (int k = 0; k < 3; k++) {
        u0[k] -= a0 * e[k];
        u[k] -= a * e[k];
    }
    double c[3];
    v3_cross(u0, u, c);
    double phi = atan2(v3_dot(e, c), v3_dot(u0, u));
    // Rodrigues: m = m0 cos phi + (e x m0) sin phi + e (e . m0)(1 - cos phi), about front
    double m0[3], exm[3];
    v3_sub(mount0, front, m0);
    v3_cross(e, m0, exm);
    double cp = cos(phi), sp = sin(phi), em = v3_dot(e, m0);
    for (int k = 0; k < 3; k++)
        mount[k] = front[k] + m0[k] * cp + exm[k] * sp + e[k] * em * (1 - cp);
    // phi' = (e x u) . O' / |u|^2; M' = phi' e x (M - front)
    double exu[3], rm[3], w[3];
    v3_cross(e, u, exu);
    double rate = v3_dot(exu, outer_rate) / v3_dot(u, u);
    v3_sub(mount, front, rm);
    v3_cross(e, rm, w);
    for (int k = 0; k < 3; k++)
        mount_rate[k] = rate * w[k];
}

// a spring's or damper's length between its body mount and its arm mount, and its rate
static void strut_length(const ch_susp_geometry* g, const ch_susp_pose* p, const double* dq,
                         ch_susp_arm on, const double* body, const double* arm0, double* length,
                         double* rate) {
    double M[3], Mr[3];
    if (g->kind == CH_SUSP_MACPHERSON) {
        susp_place(p, g->strut_lower, M, NULL);
        point_rate(p, dq, M, Mr);
    } else {
        const double* f = on == CH_SUSP_UPPER_ARM ? g->upper_front : g->lower_front;
        const double* r = on == CH_SUSP_UPPER_ARM ? g->upper_rear : g->lower_rear;
        const double* o0 = on == CH_SUSP_UPPER_ARM ? g->upper_outer : g->lower_outer;
        double O[3], Or[3];
        susp_place(p, o0, O, NULL);
        point_rate(p, dq, O, Or);
        arm_mount(f, r, o0, O, Or, arm0, M, Mr);
    }
    double d[3];
    v3_sub(M, body, d);
    *length = v3_norm(d);
    *rate = v3_dot(d, Mr) / *length;
}

ch_status ch_susp_evaluate(const ch_susp_geometry* g, const ch_susp_pose* p, double travel,
                           double rack, ch_susp_state* s, ch_error* err) {
    double dq[6];
    ch_status st = susp_rates(g, p, travel, rack, dq, NULL, err);
    if (st != CH_OK)
        return st;
    s->travel = travel;
    s->rack = rack;
    s->camber = ch_susp_camber_of(g, p);
    s->toe = ch_susp_toe_of(g, p);
    susp_place(p, g->wheel_centre, s->wheel_centre, NULL);
    susp_contact(g, p, s->contact);
    const double* C = s->contact;
    // the steering axis: lower ball joint to the upper one (to the top mount of a strut)
    double bottom[3], top[3], k[3];
    susp_place(p, g->lower_outer, bottom, NULL);
    if (g->kind == CH_SUSP_MACPHERSON)
        for (int i = 0; i < 3; i++)
            top[i] = g->strut_top[i];
    else
        susp_place(p, g->upper_outer, top, NULL);
    v3_sub(top, bottom, k);
    s->caster = atan2(-k[0], k[2]);
    s->kingpin = atan2(-g->side * k[1], k[2]);
    // the axis's point on the ground plane through the contact patch
    double lam = (C[2] - bottom[2]) / k[2];
    double K[3] = {bottom[0] + lam * k[0], bottom[1] + lam * k[1], C[2]};
    s->scrub_radius = g->side * (C[1] - K[1]);
    s->trail = K[0] - C[0];
    double rs, rd;
    strut_length(g, p, dq, g->spring_on, g->kind == CH_SUSP_MACPHERSON ? g->strut_top : g->spring_body,
                 g->spring_arm, &s->spring_length, &rs);
    strut_length(g, p, dq, g->damper_on, g->kind == CH_SUSP_MACPHERSON ? g->strut_top : g->damper_body,
                 g->damper_arm, &s->damper_length, &rd);
    s->motion_ratio_spring = -rs;
    s->motion_ratio_damper = -rd;
    // the front view: the upright turns about x at omega_x per unit travel; the contact
    // patch's point of the upright moves at vC, so the instant centre I satisfies
    // vC = omega_x x (C - I), and the line from C to I is normal to vC (G&M 25.13 roll centre)
    double vC[3], vW[3];
    point_rate(p, dq, C, vC);
    point_rate(p, dq, s->wheel_centre, vW);
    for (int i = 0; i < 3; i++)
        s->contact_velocity[i] = vC[i];
    double wx = dq[3];
    if (fabs(wx) > 1e-9) {
        s->ic_y = g->side * (C[1] - vC[2] / wx);
        s->ic_z = vC[1] / wx;
    } else {
        s->ic_y = s->ic_z = NAN;
    }
    // the roll centre of the symmetric axle: the line from C normal to vC meets the centre
    // plane at the height C_y vC_y / vC_z above the ground
    s->roll_centre_height = C[1] * vC[1] / vC[2];
    // the side view: the path of the contact patch (braking with outboard brakes) and of the
    // wheel centre (drive through half shafts, inboard brakes), dx/dz
    s->side_angle_contact = vC[0] / vC[2];
    s->side_angle_centre = vW[0] / vW[2];
    return CH_OK;
}

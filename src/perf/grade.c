// Gradeability and the initial choice of the transmission ratios (G&M 23.7).
#include "perf/perf_internal.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include <math.h>

#define SCAN 400

// the grade angle where m g (f cos(a) + sin(a)) = force, f = rolling / (m g) (G&M 23.7):
// sqrt(1 + f^2) sin(a + atan f) = force / (m g)
static double climb_angle(double force, double f) {
    double s = force / sqrt(1 + f * f);
    if (s >= 1)
        return M_PI / 2;
    if (s <= -1)
        return -M_PI / 2;
    return asin(s) - atan(f);
}

typedef struct {
    const ch_perf_model* m;
    int gear;
} grade_args;

// the steady-speed grade angle a gear holds at a speed, power limited
static double angle_at(double speed, void* p) {
    const grade_args* a = p;
    const ch_perf_model* m = a->m;
    double w = m->mass * m->gravity;
    double force = (ch_perf_tractive_force(m, a->gear, speed) - ch_perf_drag(m, speed)) / w;
    return climb_angle(force, ch_perf_rolling(m, speed) / w);
}

static double neg_angle(double speed, void* p) {
    return -angle_at(speed, p);
}

double ch_perf_grade_power_limited(const ch_perf_model* m, int gear, double* speed) {
    grade_args a = {m, gear};
    double lo, hi;
    ch_perf_gear_speed_range(m, gear, &lo, &hi);
    int best = 0;
    double best_angle = -INFINITY;
    for (int k = 0; k <= SCAN; k++) {
        double x = lo + (hi - lo) * k / SCAN;
        double ang = angle_at(x, &a);
        if (ang > best_angle) {
            best_angle = ang;
            best = k;
        }
    }
    double best_v = lo + (hi - lo) * best / SCAN;
    // refine an interior maximum with GSL's Brent minimiser
    if (best > 0 && best < SCAN) {
        double xl = lo + (hi - lo) * (best - 1) / SCAN, xu = lo + (hi - lo) * (best + 1) / SCAN;
        gsl_min_fminimizer* s = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
        gsl_function fn = {neg_angle, &a};
        if (s && neg_angle(best_v, &a) < neg_angle(xl, &a) &&
            neg_angle(best_v, &a) < neg_angle(xu, &a) &&
            gsl_min_fminimizer_set(s, &fn, best_v, xl, xu) == GSL_SUCCESS) {
            for (int it = 0; it < 100; it++) {
                if (gsl_min_fminimizer_iterate(s) != GSL_SUCCESS)
                    break;
                double l = gsl_min_fminimizer_x_lower(s), u = gsl_min_fminimizer_x_upper(s);
                if (gsl_min_test_interval(l, u, 0.0, 1e-10) == GSL_SUCCESS)
                    break;
            }
            double x = gsl_min_fminimizer_x_minimum(s);
            double ang = angle_at(x, &a);
            if (ang > best_angle) {
                best_angle = ang;
                best_v = x;
            }
        }
        gsl_min_fminimizer_free(s);
        ch_gsl_error_clear();
    }
    if (speed)
        *speed = best_v;
    if (!(best_angle > -M_PI / 2))
        return NAN;
    return tan(best_angle);
}

double ch_perf_grade_adhesion_limited(const ch_perf_model* m) {
    // each group of driven axles carries its share k of the drive force (23.7):
    // mu (c cos a + s sin a) = k (m g f0 cos a + m g sin a)
    //   =>  tan a = (mu c - k m g f0) / (k m g - mu s); the steepest grade is the smallest
    ch_perf_driven_group g[2];
    int n = ch_perf_driven_groups_static(m, g);
    double w = m->mass * m->gravity;
    double rolling = ch_perf_rolling(m, 0.0);
    double grade = INFINITY;
    for (int i = 0; i < n; i++) {
        double den = g[i].share * w - g[i].mu * g[i].c1;
        if (den > 0)
            grade = fmin(grade, (g[i].mu * g[i].c0 - g[i].share * rolling) / den);
    }
    return grade;
}

double ch_perf_start_grade(const ch_perf_model* m) {
    // the clutch slips: the drive gives its largest torque at V = 0 (G&M 23.9)
    double t = ch_powertrain_drive_max_torque(m->pt, NULL);
    if (ch_powertrain_kind(m->pt) == CH_DRIVE_ENGINE)
        t = fmin(t, m->clutch_max_torque);
    else
        t = ch_powertrain_drive_torque(m->pt, 0.0);
    double force = m->eta[0] * t * m->ratio[0] * m->final_drive / m->wheel_radius;
    double w = m->mass * m->gravity;
    double grade = tan(climb_angle(force / w, ch_perf_rolling(m, 0.0) / w));
    return fmin(grade, ch_perf_grade_adhesion_limited(m));
}

ch_status ch_perf_design_ratios(const ch_perf_model* m, double design_grade, double progression,
                                ch_perf_ratio_design* out, ch_error* err) {
    *out = (ch_perf_ratio_design){0};
    int n = m->n_gears;
    out->n = n;
    double w_p;
    double p_max = ch_powertrain_drive_max_power(m->pt, &w_p);
    double t_max = ch_powertrain_drive_max_torque(m->pt, NULL);
    if (!(p_max > 0 && t_max > 0 && w_p > 0))
        return ch_error_set(err, CH_E_NO_SOLUTION, NULL, 0, NULL, "the drive has no power");
    // first gear: the largest torque climbs the design grade at low speed
    double r = ch_perf_resistance(m, 0.0, design_grade);
    out->first = r * m->wheel_radius / (m->eta[0] * m->final_drive * t_max);
    // top gear: the speed at maximum power is the speed where eta P_max meets the power needed
    ch_status s = ch_perf_speed_for_power(m, m->eta[n - 1] * p_max, &out->top_speed, err);
    if (s != CH_OK)
        return s;
    out->top = w_p * m->wheel_radius / (out->top_speed * m->final_drive);
    if (n == 1) {
        out->geometric[0] = out->progressive[0] = out->top;
        return CH_OK;
    }
    double span = out->first / out->top;
    for (int i = 1; i <= n; i++)
        out->geometric[i - 1] = out->first * pow(1 / span, (double)(i - 1) / (n - 1));
    // progressive (Jante): tau_1 / tau_n = phi1^(n-1) phi2^((n-1)(n-2)/2)
    double phi2 = progression;
    double phi1 = pow(span / pow(phi2, 0.5 * (n - 1) * (n - 2)), 1.0 / (n - 1));
    for (int i = 1; i <= n; i++)
        out->progressive[i - 1] =
            out->top * pow(phi1, n - i) * pow(phi2, 0.5 * (n - i) * (n - i - 1));
    return CH_OK;
}

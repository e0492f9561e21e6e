// The quasi-steady lap: the point-mass forward-backward integration on the envelope.
//   1. the cornering limit at each point: the speed V with V^2 |kappa| = ay_max(V);
//   2. forward from the slowest corner (or from rest on a standing start),
//      V_{i+1}^2 = V_i^2 + 2 ax_max(V_i, V_i^2 kappa_i) ds, never above the limit;
//   3. backward, V_i^2 = V_{i+1}^2 - 2 ax_min(V_{i+1}, V_{i+1}^2 kappa_{i+1}) ds;
//   4. the smaller of the two, and the time as the sum of 2 ds / (V_i + V_{i+1}) (the speed
//      linear in distance over a step: the trapezoid of ds / V).
// A circuit is driven as a flying lap: both passes go once round from the slowest corner,
// where the speed is the cornering limit, so the end joins the start.
#include <math.h>
#include <string.h>

#include "lap/lap_internal.h"

ch_status ch_lap_profile_alloc(int n, ch_lap_profile* p, ch_error* err) {
    memset(p, 0, sizeof *p);
    p->speed = ch_malloc((size_t)n * sizeof(double));
    p->ax = ch_malloc((size_t)n * sizeof(double));
    p->ay = ch_malloc((size_t)n * sizeof(double));
    p->v_corner = ch_malloc((size_t)n * sizeof(double));
    p->phase = ch_malloc((size_t)n);
    if (!p->speed || !p->ax || !p->ay || !p->v_corner || !p->phase) {
        ch_lap_profile_free(p);
        return ch_error_set(err, CH_E_NOMEM, NULL, 0, NULL, "out of memory");
    }
    return CH_OK;
}

void ch_lap_profile_free(ch_lap_profile* p) {
    if (!p)
        return;
    ch_free(p->speed);
    ch_free(p->ax);
    ch_free(p->ay);
    ch_free(p->v_corner);
    ch_free(p->phase);
    memset(p, 0, sizeof *p);
}

// the cornering limit at curvature kappa: V^2 |kappa| = ay_max(V), ay_max linear between the
// envelope's speeds (a quadratic in each interval); the top speed where no corner limits
static double corner_speed(const ch_lap_envelope* e, double kappa) {
    double k = fabs(kappa);
    int n = e->n_speeds;
    double top = e->speeds[n - 1].speed;
    if (k * top * top <= e->speeds[n - 1].ay_max)
        return top;
    const ch_lap_envelope_speed* s0 = &e->speeds[0];
    if (k * s0->speed * s0->speed >= s0->ay_max)
        return sqrt(s0->ay_max / k); // below the first speed ay_max is held constant
    for (int j = 0; j + 1 < n; j++) {
        const ch_lap_envelope_speed* a = &e->speeds[j];
        const ch_lap_envelope_speed* b = &e->speeds[j + 1];
        if (k * b->speed * b->speed < b->ay_max)
            continue;
        // k V^2 - (A + B V) = 0 in [a, b]
        double B = (b->ay_max - a->ay_max) / (b->speed - a->speed);
        double A = a->ay_max - B * a->speed;
        double v = (B + sqrt(B * B + 4 * k * A)) / (2 * k);
        return fmin(fmax(v, a->speed), b->speed);
    }
    return top;
}

static double ax_limit(const ch_lap_envelope* e, double v, double kappa, int accel) {
    double hi, lo;
    ch_lap_envelope_at(e, v, v * v * kappa, &hi, &lo);
    return accel ? hi : lo;
}

ch_status ch_lap_qss(const ch_lap_envelope* e, const ch_lap_track* t, ch_lap_profile* p,
                     ch_error* err) {
    int n = t->n;
    double ds = t->ds;
    int start = 0;
    for (int i = 0; i < n; i++) {
        if (!isfinite(t->curvature[i]))
            return ch_error_set(err, CH_E_INVALID_ARG, NULL, 0, NULL,
                                "lap: the curvature at %.1f m is not a number", t->s[i]);
        p->v_corner[i] = corner_speed(e, t->curvature[i]);
        if (p->v_corner[i] < p->v_corner[start])
            start = i;
        if (!(p->v_corner[i] > 0))
            return ch_error_set(err, CH_E_NO_SOLUTION, NULL, 0, NULL,
                                "lap: no speed holds the curvature at %.0f m", t->s[i]);
    }
    if (!t->closed)
        start = 0;
    // forward: the acceleration limit, from the start (ax) and the steps (speed)
    double* fwd = p->speed;
    double* bwd = p->ax; // the backward pass borrows ax until the accelerations are computed
    int steps = t->closed ? n : n - 1;
    fwd[start] = t->standing_start ? 0.0 : p->v_corner[start];
    for (int k = 0; k < steps; k++) {
        int i = (start + k) % n, j = (i + 1) % n;
        double v = fwd[i];
        double v2 = v * v + 2 * ax_limit(e, v, t->curvature[i], 1) * ds;
        double next = v2 > 0 ? sqrt(v2) : 0.0;
        if (k + 1 < steps || !t->closed)
            fwd[j] = fmin(next, p->v_corner[j]);
    }
    // backward from the start going round (closed) or from the end (open: free)
    int end = t->closed ? start : n - 1;
    bwd[end] = t->closed ? fwd[start] : p->v_corner[end];
    for (int k = 0; k < steps; k++) {
        int j = ((end - k) % n + n) % n, i = ((j - 1) % n + n) % n;
        double v = bwd[j];
        double v2 = v * v - 2 * ax_limit(e, v, t->curvature[j], 0) * ds;
        if (k + 1 < steps || !t->closed)
            bwd[i] = fmin(sqrt(fmax(v2, 0.0)), p->v_corner[i]);
    }
    for (int i = 0; i < n; i++) {
        double f = fwd[i], b = bwd[i], c = p->v_corner[i];
        double v = fmin(f, b);
        p->phase[i] = v < c * (1 - 1e-9) ? (f <= b ? 1 : -1) : 0;
        p->speed[i] = v;
    }
    if (t->standing_start)
        p->speed[0] = 0.0;
    // accelerations and the time: the speed linear in distance over each step
    double time = 0;
    for (int i = 0; i < n; i++) {
        int j = i + 1 < n ? i + 1 : (t->closed ? 0 : -1);
        double v = p->speed[i];
        p->ay[i] = v * v * t->curvature[i];
        if (j < 0) {
            p->ax[i] = i > 0 ? p->ax[i - 1] : 0.0;
            continue;
        }
        double w = p->speed[j];
        p->ax[i] = (w * w - v * v) / (2 * ds);
        if (!(v + w > 0))
            return ch_error_set(err, CH_E_NO_SOLUTION, NULL, 0, NULL,
                                "lap: the vehicle stops at %.0f m", t->s[i]);
        time += 2 * ds / (v + w);
    }
    p->time = time;
    return CH_OK;
}

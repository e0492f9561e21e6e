// The envelope analysis: the model of the vehicle and its g-g boundary at the speeds asked
// for (or every 20 km/h up to the top speed), and the lap's own envelope.
#include <math.h>
#include <string.h>

#include "lap/lap_internal.h"

#define STEP_SPEED (20 / CH_KMH_PER_MPS)

ch_lap_envelope_opts ch_lap_envelope_opts_default(void) {
    ch_lap_envelope_opts o;
    memset(&o, 0, sizeof o);
    return o;
}

// every 20 km/h from 20 km/h up to the top speed, at most 30
static int default_speeds(const ch_lap_model* m, double* speeds) {
    int n = 0;
    for (double v = STEP_SPEED; v <= m->top_speed * (1 + 1e-9) && n < 30; v += STEP_SPEED)
        speeds[n++] = v;
    if (n == 0)
        speeds[n++] = m->top_speed;
    return n;
}

static void model_warnings(const ch_lap_model* m, ch_warnings* w) {
    if (m->roll_assumed)
        ch_warnings_add(w, "no roll stiffness data: the lateral load transfer is the rigid "
                           "body's, shared by the static axle loads");
    if (m->brake.laden < 0)
        ch_warnings_add(w, "no brake distribution data: the ideal distribution at 0.8 g");
}

ch_status ch_lap_envelope_analyze(const ch_vehicle* v, const ch_lap_envelope_opts* opts,
                                  ch_lap_envelope** out, ch_error* err) {
    *out = NULL;
    ch_lap_envelope_opts o = opts ? *opts : ch_lap_envelope_opts_default();
    ch_lap_envelope* e = ch_calloc(1, sizeof *e);
    if (!e)
        return ch_error_set(err, CH_E_NOMEM, NULL, 0, NULL, "out of memory");
    snprintf(e->vehicle_name, sizeof e->vehicle_name, "%s", v->name);
    ch_status s = ch_lap_model_build(v, o.laden, &e->model, err);
    if (s == CH_OK) {
        if (o.n_speeds == 0)
            o.n_speeds = default_speeds(&e->model, o.speeds);
        e->opts = o;
        model_warnings(&e->model, &e->warnings);
        s = ch_lap_envelope_compute(&e->model, o.speeds, o.n_speeds, o.grade, o.bank, e, err);
    }
    if (s != CH_OK) {
        ch_free(e);
        return s;
    }
    *out = e;
    return CH_OK;
}

void ch_lap_envelope_free(ch_lap_envelope* e) {
    ch_free(e);
}

int ch_lap_envelope_speeds(const ch_lap_model* m, double* speeds, int max) {
    for (int k = 0; k < max; k++)
        speeds[k] = m->top_speed * (k + 1) / max;
    return max;
}

ch_status ch_lap_envelope_for_lap(const ch_lap_model* m, const char* name, ch_lap_envelope** out,
                                  ch_error* err) {
    *out = NULL;
    ch_lap_envelope* e = ch_calloc(1, sizeof *e);
    if (!e)
        return ch_error_set(err, CH_E_NOMEM, NULL, 0, NULL, "out of memory");
    snprintf(e->vehicle_name, sizeof e->vehicle_name, "%s", name ? name : "");
    e->model = *m;
    e->opts = ch_lap_envelope_opts_default();
    e->opts.laden = m->laden;
    e->opts.n_speeds = ch_lap_envelope_speeds(m, e->opts.speeds, 48);
    model_warnings(m, &e->warnings);
    ch_status s = ch_lap_envelope_compute(m, e->opts.speeds, e->opts.n_speeds, 0, 0, e, err);
    if (s != CH_OK) {
        ch_free(e);
        return s;
    }
    *out = e;
    return CH_OK;
}

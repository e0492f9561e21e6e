// The registry's row of the performance envelope, the g-g-V diagram (G&M ch. 23-25).
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "chassis/analysis.h"
#include "chassis/lap.h"

static void defaults(void* opts) {
    *(ch_lap_envelope_opts*)opts = ch_lap_envelope_opts_default();
}

// --speeds 50,100,150: km/h, increasing
static ch_status set_speeds(void* opts, const char* text, ch_error* err) {
    ch_lap_envelope_opts* o = opts;
    int n = 0;
    const char* p = text;
    while (*p) {
        char* end;
        double v = strtod(p, &end);
        if (end == p || !(v > 0) || v > 540 || n == CH_LAP_MAX_SPEEDS ||
            (n > 0 && !(v / CH_KMH_PER_MPS > o->speeds[n - 1])) || (*end && *end != ','))
            return ch_error_set(err, CH_E_INVALID_ARG, NULL, 0, NULL,
                                "--speeds is a list of up to %d increasing speeds in (0, 540] "
                                "km/h, e.g. 50,100,150 (got '%s')",
                                CH_LAP_MAX_SPEEDS, text);
        o->speeds[n++] = v / CH_KMH_PER_MPS;
        p = *end ? end + 1 : end;
    }
    if (n == 0)
        return ch_error_set(err, CH_E_INVALID_ARG, NULL, 0, NULL, "--speeds needs a speed");
    o->n_speeds = n;
    return CH_OK;
}

static ch_status run(const ch_vehicle* v, const void* opts, void** result, ch_error* err) {
    ch_lap_envelope* e = NULL;
    ch_status s = ch_lap_envelope_analyze(v, opts, &e, err);
    *result = e;
    return s;
}

static void free_result(void* r) {
    ch_lap_envelope_free(r);
}

static void title(const void* result, char* buf, size_t size) {
    const ch_lap_envelope* e = result;
    snprintf(buf, size, "Performance envelope of %s (G&M ch. 23-25), %s", e->vehicle_name,
             e->model.laden ? "laden" : "unladen");
}

// a lap needs four wheels on two axles and a prime mover
int ch_lap_applies(const ch_vehicle* v, char* why, size_t size) {
    const ch_unit* u = &v->units[0];
    if (v->n_units != 1) {
        snprintf(why, size, "the point-mass envelope is not built for articulated vehicles");
        return 0;
    }
    if (u->n_axles != 2 || !(u->axles[0].track > 0) || !(u->axles[1].track > 0)) {
        snprintf(why, size, "the point-mass envelope needs two axles with a wheel at each end "
                            "(a single-track vehicle leans: not modelled)");
        return 0;
    }
    if (v->transmission.n_driven == 0) {
        snprintf(why, size, "no driven axle");
        return 0;
    }
    return 1;
}

static ch_plot* gg(const void* r, ch_error* err) {
    return ch_lap_plot_gg(r, err);
}

static ch_plot* limits(const void* r, ch_error* err) {
    return ch_lap_plot_limits(r, err);
}

static const ch_figure_def figures[] = {
    {"envelope-gg", "the g-g diagram at a few speeds (slices of the g-g-V surface)", gg},
    {"envelope-limits", "the largest lateral acceleration, acceleration and deceleration "
                        "against speed",
     limits},
};

#define AT(member) offsetof(ch_lap_envelope_opts, member)
static const ch_analysis_option options[] = {
    {.name = "speeds", .kind = CH_OPTION_TEXT, .metavar = "LIST", .set = set_speeds,
     .default_text = "every 20 km/h to the top speed", .example = "50,100,150",
     .help = "the speeds of the envelope, km/h, increasing, comma-separated"},
    {.name = "grade", .kind = CH_OPTION_QUANTITY, .metavar = "GRADE", .offset = AT(grade),
     .dim = CH_DIM_NONE, .min = -0.3, .max = 0.3, .help = "road grade (tan of the slope, > 0 uphill)"},
    {.name = "bank", .kind = CH_OPTION_QUANTITY, .metavar = "DEG", .offset = AT(bank),
     .dim = CH_DIM_ANGLE, .unit = CH_UNIT_DEG, .min = -30, .max = 30,
     .help = "road bank toward the inside of the turn"},
    {.name = "laden", .kind = CH_OPTION_FLAG, .offset = AT(laden), .value = 1,
     .help = "the laden state (with the payload)"},
    {.name = "unladen", .kind = CH_OPTION_FLAG, .offset = AT(laden), .value = 0,
     .help = "the unladen state (with the occupants)"},
};
#undef AT

static const ch_output_row limit_rows[] = {
    {"speeds[0].speed_kmh", NULL},
    {"speeds[0].max_lateral_acc_mps2", NULL},
    {"speeds[0].max_acc_mps2", NULL},
    {"speeds[0].max_dec_mps2", NULL},
    {"inputs.top_speed_kmh", NULL},
    {"inputs.max_power_kW", NULL},
};
static const ch_report_table report_tables[] = {
    {"The envelope at the first speed", limit_rows, (int)(sizeof limit_rows / sizeof limit_rows[0])},
};

const ch_analysis ch_analysis_envelope = {
    .id = "envelope",
    .title = "Performance envelope",
    .sections = "ch. 23-25",
    .summary = "the performance envelope, the g-g-V diagram (ch. 23-25)",
    .description =
        "For each speed the friction-limited boundary of longitudinal and lateral acceleration "
        "of the vehicle as a quasi-static point mass: wheel loads from the static loads, the "
        "aerodynamic lift per axle, the longitudinal transfer m ax h / l and the lateral "
        "transfer of each axle from the roll model (25.11); each axle's lateral force from "
        "the yaw balance; each tire's friction ellipse on its pure-slip peaks at its load; "
        "driving limited by the driven wheels through the differential and by the power at the "
        "wheels in the best gear (23.3-23.5), braking by the installed distribution (24.2).",
    .opts_size = sizeof(ch_lap_envelope_opts),
    .opts_default = defaults,
    .options = options,
    .n_options = (int)(sizeof options / sizeof options[0]),
    .run = run,
    .free = free_result,
    .output = &ch_lap_envelope_output,
    .title_of = title,
    .warnings_at = CH_OUT_COUNT_AT(ch_lap_envelope, warnings),
    .csv = &ch_lap_envelope_csv,
    .csv_digits = 10,
    .csv_doc = "one row per speed: the largest lateral acceleration, acceleration and "
               "deceleration",
    .figures = figures,
    .n_figures = (int)(sizeof figures / sizeof figures[0]),
    .report_tables = report_tables,
    .n_report_tables = (int)(sizeof report_tables / sizeof report_tables[0]),
    .applies = ch_lap_applies,
};

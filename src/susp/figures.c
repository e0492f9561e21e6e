// Figures of the suspension analysis, drawn from its result: camber and toe (bump steer)
// against travel, and the roll centre's migration in roll.
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "chassis/susp.h"

typedef double (*curve_value)(const ch_susp_curve_point* c);

static double travel_mm(const ch_susp_curve_point* c) {
    return c->travel * 1e3;
}
static double camber_deg(const ch_susp_curve_point* c) {
    return c->camber * 180 / CH_PI;
}
static double toe_deg(const ch_susp_curve_point* c) {
    return c->toe * 180 / CH_PI;
}
static double roll_deg(const ch_susp_curve_point* c) {
    return c->roll * 180 / CH_PI;
}
static double rc_roll_height_mm(const ch_susp_curve_point* c) {
    return c->roll_centre_roll_height * 1e3;
}
static double rc_roll_lateral_mm(const ch_susp_curve_point* c) {
    return c->roll_centre_roll_lateral * 1e3;
}

// one series per axle of y against x on panel
static ch_status per_axle(ch_plot* pl, int panel, const ch_susp_result* r, curve_value fx,
                          curve_value fy, ch_error* err) {
    double x[CH_SUSP_MAX_POINTS], y[CH_SUSP_MAX_POINTS];
    for (int i = 0; i < r->n_axles; i++) {
        const ch_susp_axle_result* a = &r->axles[i];
        int n = 0;
        for (int k = 0; k < a->n_points; k++)
            if (isfinite(fx(&a->curve[k])) && isfinite(fy(&a->curve[k]))) {
                x[n] = fx(&a->curve[k]);
                y[n] = fy(&a->curve[k]);
                n++;
            }
        ch_status s = ch_plot_add_series(pl, panel, x, y, (size_t)n, a->name, NULL, err);
        if (s != CH_OK)
            return s;
    }
    return CH_OK;
}

static ch_plot* figure(const ch_susp_result* r, const char* title, const char* xlabel,
                       const char* ylabel, curve_value fx, curve_value fy, ch_error* err) {
    ch_plot* pl = ch_plot_create(1, 1, err);
    if (!pl)
        return NULL;
    ch_status s;
    if ((s = ch_plot_set_title(pl, title, err)) ||
        (s = ch_plot_set_labels(pl, 0, xlabel, ylabel, err)) ||
        (s = per_axle(pl, 0, r, fx, fy, err))) {
        ch_plot_free(pl);
        return NULL;
    }
    return pl;
}

ch_plot* ch_susp_figure_named(const ch_susp_result* r, const char* name, ch_error* err) {
    char title[160];
    if (!strcmp(name, "suspension-camber")) {
        snprintf(title, sizeof title, "%s: camber against wheel travel", r->vehicle);
        return figure(r, title, "wheel travel, bump + [mm]", "camber, top outward + [deg]",
                      travel_mm, camber_deg, err);
    }
    if (!strcmp(name, "suspension-bump-steer")) {
        snprintf(title, sizeof title, "%s: bump steer, toe against wheel travel", r->vehicle);
        return figure(r, title, "wheel travel, bump + [mm]", "toe, toe-in + [deg]", travel_mm,
                      toe_deg, err);
    }
    if (!strcmp(name, "suspension-roll-centre")) {
        ch_plot* pl = ch_plot_create(2, 1, err);
        if (!pl)
            return NULL;
        snprintf(title, sizeof title, "%s: roll-centre migration in roll", r->vehicle);
        ch_status s;
        if ((s = ch_plot_set_title(pl, title, err)) ||
            (s = ch_plot_set_labels(pl, 0, "body roll [deg]", "roll-centre height [mm]", err)) ||
            (s = per_axle(pl, 0, r, roll_deg, rc_roll_height_mm, err)) ||
            (s = ch_plot_set_labels(pl, 1, "body roll [deg]", "roll-centre lateral shift [mm]",
                                    err)) ||
            (s = per_axle(pl, 1, r, roll_deg, rc_roll_lateral_mm, err))) {
            ch_plot_free(pl);
            return NULL;
        }
        return pl;
    }
    ch_error_set(err, CH_E_UNSUPPORTED, NULL, 0, NULL, "no figure %s", name);
    return NULL;
}

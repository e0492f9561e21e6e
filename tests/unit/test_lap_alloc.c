// Every failed allocation of the envelope, the lap (with its sensitivities) and the track
// reader is reported as CH_E_NOMEM and leaks nothing (tests/support/alloc_sweep.h).
#include "alloc_sweep.h"
#include "ch_test.h"

#include <stdio.h>
#include <unistd.h>

CH_TEST_SUITE(lap_alloc);

static ch_status envelope_job(void* ctx, ch_error* err) {
    ch_lap_envelope* e = NULL;
    ch_status s = ch_lap_envelope_analyze(ctx, NULL, &e, err);
    ch_lap_envelope_free(e);
    return s;
}

static ch_status lap_job(void* ctx, ch_error* err) {
    ch_lap_opts o = ch_lap_opts_default();
    snprintf(o.track, sizeof o.track, "fs-skidpad");
    ch_lap_result* r = NULL;
    ch_status s = ch_lap_analyze(ctx, &o, &r, err);
    ch_lap_result_free(r);
    return s;
}

static ch_status track_job(void* ctx, ch_error* err) {
    ch_lap_track* t = NULL;
    ch_status s = ch_lap_track_load(ctx, CH_LAP_LINE_CENTRE, 1.0, &t, err);
    ch_lap_track_free(t);
    return s;
}

Test(lap_alloc, envelope_lap_and_track, .timeout = 300) {
    ch_vehicle* v = ch_test_vehicle("saloon-a", NULL, 0);
    ch_test_sweep_stats st = ch_test_alloc_sweep("envelope saloon-a", envelope_job, v, 100);
    cr_expect_geq(st.runs, 1);
    st = ch_test_alloc_sweep("lap saloon-a", lap_job, v, 100);
    cr_expect_geq(st.runs, st.sites < st.allocations ? st.sites : st.allocations);
    ch_vehicle_free(v);
    char path[64];
    snprintf(path, sizeof path, "/tmp/chassis-lap-alloc-%d.csv", (int)getpid());
    FILE* f = fopen(path, "w");
    cr_assert(f);
    fputs("x_m,y_m\n0,0\n100,0\n100,100\n0,100\n", f);
    fclose(f);
    st = ch_test_alloc_sweep("track file", track_job, path, 100);
    cr_expect_geq(st.runs, st.sites < st.allocations ? st.sites : st.allocations);
    unlink(path);
}

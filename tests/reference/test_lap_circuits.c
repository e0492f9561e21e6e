// The built-in circuits against their published lengths: the centre lines of the TUMFTM
// racetrack-database (data/tracks/SOURCES.md) resampled through their splines give each
// circuit's length to 0.3 %, the race lines a little less (they cut the corners). Published
// lengths: Autodromo Nazionale Monza 5.793 km, Circuit de Spa-Francorchamps 7.004 km,
// Silverstone Circuit (Grand Prix) 5.891 km, Hockenheimring (Grand Prix) 4.574 km, as the
// FIA Formula One circuit data of the 2019-2024 seasons give them.
#include "ch_test.h"

#include "chassis/lap.h"

CH_TEST_SUITE(lap_circuits);

Test(lap_circuits, lengths) {
    const char* names[] = {"monza", "spa", "silverstone", "hockenheim"};
    const double published[] = {5793, 7004, 5891, 4574};
    for (int k = 0; k < 4; k++) {
        ch_lap_track* t = NULL;
        ch_error err;
        ch_error_clear(&err);
        CH_ASSERT_OK(ch_lap_track_load(names[k], CH_LAP_LINE_CENTRE, 1.0, &t, &err), &err);
        cr_expect(t->closed, "%s is a circuit", names[k]);
        CH_EXPECT_REL(t->length, published[k], 3e-3, names[k]);
        ch_lap_track_free(t);
        CH_ASSERT_OK(ch_lap_track_load(names[k], CH_LAP_LINE_GIVEN, 1.0, &t, &err), &err);
        cr_expect(t->length < published[k] && t->length > 0.97 * published[k],
                  "%s race line %g m", names[k], t->length);
        ch_lap_track_free(t);
    }
}

// Number formatting for JSON and text output: the shortest text that reads back as the same
// double, plain notation in the usual range, and no negative zero.
#include "ch_test.h"

#include <stdlib.h>
#include <string.h>

#include "chassis/json.h"

CH_TEST_SUITE(format);

static const char* fmt(double v, char* buf) {
    return ch_format_double(v, buf, 40);
}

Test(format, shortest_text_that_reads_back) {
    char buf[40];
    cr_assert_str_eq(fmt(0.1, buf), "0.1");
    cr_assert_str_eq(fmt(1.0 / 3.0, buf), "0.3333333333333333");
    cr_assert_str_eq(fmt(-2.5, buf), "-2.5");
}

Test(format, plain_notation_in_the_usual_range) {
    char buf[40];
    cr_assert_str_eq(fmt(2100, buf), "2100");
    cr_assert_str_eq(fmt(32000, buf), "32000");
    cr_assert_str_eq(fmt(0.00025, buf), "0.00025");
    cr_assert_str_eq(fmt(1e-300, buf), "1e-300"); // outside it: exponent form
}

Test(format, a_negative_zero_is_written_zero) {
    char buf[40];
    cr_assert_str_eq(fmt(-0.0, buf), "0");
    cr_assert_str_eq(fmt(0.0, buf), "0");
}

// invariant: every finite double reads back exactly (random bit patterns)
Test(format, every_finite_double_reads_back) {
    char buf[40];
    unsigned long long s = 88172645463325252ull;
    for (int i = 0; i < 200000; i++) {
        s ^= s << 13, s ^= s >> 7, s ^= s << 17;
        double v;
        memcpy(&v, &s, sizeof v);
        if (!isfinite(v))
            continue;
        double back = strtod(fmt(v, buf), NULL);
        cr_assert(back == v, "%a written '%s' reads back %a", v, buf, back);
    }
}

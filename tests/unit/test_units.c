// Unit parsing: DESIGN's forms, SI for bare numbers, dimension errors that name the
// expected dimension.
#include "ch_test.h"

#include <string.h>

CH_TEST_SUITE(units);

static double parse_ok(const char* text, ch_dim dim) {
    double v = NAN;
    ch_error err;
    ch_error_clear(&err);
    ch_status s = ch_unit_parse(text, dim, &v, &err);
    cr_assert_eq(s, CH_OK, "'%s' as %s: %s", text, ch_dim_name(dim), err.msg);
    return v;
}

static void parse_fails(const char* text, ch_dim dim, const char* expected_msg) {
    double v = 0;
    ch_error err;
    ch_error_clear(&err);
    ch_status s = ch_unit_parse(text, dim, &v, &err);
    cr_assert_eq(s, CH_E_INVALID_INPUT, "'%s' as %s should fail", text, ch_dim_name(dim));
    cr_expect_str_eq(err.msg, expected_msg, "'%s': message '%s'", text, err.msg);
}

Test(units, forms_from_the_design) {
    CH_EXPECT_REL(parse_ok("103 kW", CH_DIM_POWER), 103e3, 1e-15, "103 kW");
    CH_EXPECT_REL(parse_ok("3750 rpm", CH_DIM_ANGULAR_SPEED), 3750 * 2 * M_PI / 60, 1e-15, "rpm");
    CH_EXPECT_REL(parse_ok("2,100 mm", CH_DIM_LENGTH), 2.1, 1e-15, "2,100 mm");
    CH_EXPECT_REL(parse_ok("1,450 kg", CH_DIM_MASS), 1450, 1e-15, "1,450 kg");
    CH_EXPECT_REL(parse_ok("0.43e-8 s^2/m^2", CH_DIM_DRAG_FACTOR), 0.43e-8, 1e-15, "K");
    CH_EXPECT_REL(parse_ok("120 km/h", CH_DIM_SPEED), 120 / 3.6, 1e-15, "km/h");
    CH_EXPECT_REL(parse_ok("23 deg", CH_DIM_ANGLE), 23 * M_PI / 180, 1e-15, "deg");
    CH_EXPECT_REL(parse_ok("30 kN/m", CH_DIM_STIFFNESS), 30e3, 1e-15, "kN/m");
    CH_EXPECT_REL(parse_ok("2.5 kg m^2", CH_DIM_INERTIA), 2.5, 1e-15, "kg m^2");
    CH_EXPECT_REL(parse_ok("500 g/h", CH_DIM_MASS_FLOW), 0.5 / 3600, 1e-15, "g/h");
    CH_EXPECT_REL(parse_ok("250 g/kWh", CH_DIM_SPECIFIC_FUEL), 0.25 / 3.6e6, 1e-15, "g/kWh");
    CH_EXPECT_REL(parse_ok("2.2 bar", CH_DIM_PRESSURE), 2.2e5, 1e-15, "bar");
    CH_EXPECT_REL(parse_ok("20 degC", CH_DIM_TEMPERATURE), 293.15, 1e-15, "degC");
    CH_EXPECT_REL(parse_ok("0.37", CH_DIM_NONE), 0.37, 1e-15, "bare");
}

Test(units, bare_numbers_are_si) {
    CH_EXPECT_REL(parse_ok("1500", CH_DIM_MASS), 1500, 0, "mass");
    CH_EXPECT_REL(parse_ok("-3.5e2", CH_DIM_LENGTH), -350, 0, "exponent");
    CH_EXPECT_REL(parse_ok("  7  ", CH_DIM_TIME), 7, 0, "spaces");
    CH_EXPECT_REL(parse_ok(".5", CH_DIM_NONE), 0.5, 0, "leading point");
}

Test(units, compound_units) {
    CH_EXPECT_REL(parse_ok("3,790 kN m/rad", CH_DIM_ROT_STIFFNESS), 3.79e6, 1e-15, "kN m/rad");
    CH_EXPECT_REL(parse_ok("330 Nm", CH_DIM_TORQUE), 330, 1e-15, "Nm");
    CH_EXPECT_REL(parse_ok("1.5 Nms/rad", CH_DIM_ROT_DAMPING), 1.5, 1e-15, "Nms/rad");
    CH_EXPECT_REL(parse_ok("9.81 m/s^2", CH_DIM_ACCELERATION), 9.81, 1e-15, "m/s^2");
    CH_EXPECT_REL(parse_ok("4.4 m2", CH_DIM_AREA), 4.4, 1e-15, "m2");
    CH_EXPECT_REL(parse_ok("4.4 m\xc2\xb2", CH_DIM_AREA), 4.4, 1e-15, "superscript");
    CH_EXPECT_REL(parse_ok("1 rad/(N m)", CH_DIM_COMPLIANCE_ROT), 1, 1e-15, "parentheses");
    CH_EXPECT_REL(parse_ok("460 J/kg K", CH_DIM_SPECIFIC_HEAT), 460, 1e-15, "J/kg K");
    CH_EXPECT_REL(parse_ok("-1.5 1/rad", CH_DIM_PER_ANGLE), -1.5, 1e-15, "1/rad");
    CH_EXPECT_REL(parse_ok("60 Ah", CH_DIM_CHARGE), 216000, 1e-15, "Ah");
    CH_EXPECT_REL(parse_ok("43 MJ/kg", CH_DIM_SPECIFIC_ENERGY), 43e6, 1e-15, "MJ/kg");
    CH_EXPECT_REL(parse_ok("15 mohm", CH_DIM_RESISTANCE), 0.015, 1e-15, "mohm");
    CH_EXPECT_REL(parse_ok("5 %", CH_DIM_NONE), 0.05, 1e-15, "percent");
    CH_EXPECT_REL(parse_ok("2 min", CH_DIM_TIME), 120, 1e-15, "min is minutes, not milli-inch");
    CH_EXPECT_REL(parse_ok("3 ms", CH_DIM_TIME), 3e-3, 1e-15, "ms");
    CH_EXPECT_REL(parse_ok("1 deg/deg", CH_DIM_ANGLE_PER_ANGLE), 1, 1e-15, "deg/deg");
    CH_EXPECT_REL(parse_ok("60 mph", CH_DIM_SPEED), 26.8224, 1e-14, "mph");
}

Test(units, wrong_dimension_names_the_expected_one) {
    parse_fails("3 m", CH_DIM_MASS, "expected a mass (kg), got 'm' (a length)");
    parse_fails("3 kg", CH_DIM_LENGTH, "expected a length (m), got 'kg' (a mass)");
    parse_fails("330 N m", CH_DIM_ROT_STIFFNESS,
                "expected a torsional stiffness (N m/rad), got 'N m' (a torque)");
    parse_fails("2 degC", CH_DIM_MASS, "expected a mass (kg), got 'degC' (a temperature)");
    parse_fails("3 m", CH_DIM_NONE, "expected a dimensionless number, got 'm' (a length)");
    parse_fails("3 kg^2", CH_DIM_MASS, "expected a mass (kg), got 'kg^2' (kg^2)");
}

Test(units, malformed_values) {
    parse_fails("abc", CH_DIM_MASS, "not a number: 'abc'");
    parse_fails("0,37", CH_DIM_NONE,
                "a comma in a number must separate thousands (write 0.37, not 0,37): '0,37'");
    parse_fails("1,45 kg", CH_DIM_MASS,
                "a comma in a number must separate thousands (write 0.37, not 0,37): '1,45 kg'");
    parse_fails("3 furlong", CH_DIM_LENGTH, "unknown unit 'furlong'");
    parse_fails("nan", CH_DIM_NONE, "not a number: 'nan'");
    parse_fails("inf", CH_DIM_NONE, "not a number: 'inf'");
    parse_fails("1e999", CH_DIM_NONE, "not a finite number: '1e999'");
    parse_fails("", CH_DIM_NONE, "not a number: ''");
    parse_fails("3 kg)", CH_DIM_MASS, "unbalanced ')' in unit 'kg)'");
}

Test(units, display_conversion) {
    CH_EXPECT_REL(ch_dim_to_display(CH_DIM_SPEED, 10.0), 36.0, 1e-15, "m/s to km/h");
    CH_EXPECT_REL(ch_dim_to_display(CH_DIM_ANGULAR_SPEED, 2 * M_PI), 60.0, 1e-15, "rpm");
    cr_expect_str_eq(ch_dim_display_unit(CH_DIM_POWER), "kW");
    cr_expect_str_eq(ch_dim_name(CH_DIM_MASS), "mass");
    // a damper's speed stays in m/s, as dynamometer curves give it, and reads any speed unit
    cr_expect_str_eq(ch_dim_display_unit(CH_DIM_DAMPER_SPEED), "m/s");
    CH_EXPECT_REL(ch_dim_to_display(CH_DIM_DAMPER_SPEED, 0.25), 0.25, 1e-15, "m/s");
    CH_EXPECT_REL(parse_ok("260 mm/s", CH_DIM_DAMPER_SPEED), 0.26, 1e-15, "mm/s");
}

Test(units, conversions_are_correctly_rounded) {
    // 339 mm is stored as the double nearest to 0.339, so it prints back as 0.339
    cr_expect(parse_ok("339 mm", CH_DIM_LENGTH) == 0.339);
    cr_expect(parse_ok("2,100 mm", CH_DIM_LENGTH) == 2.1);
    cr_expect(parse_ok("1,835 mm", CH_DIM_LENGTH) == 1.835);
    cr_expect(parse_ok("250 g/kWh", CH_DIM_SPECIFIC_FUEL) == 250.0 / 3.6e9);
    cr_expect(parse_ok("120 km/h", CH_DIM_SPEED) == 120.0 / 3.6);
}

// a unit alone: its factor (and offset) to SI, si = value factor + offset
Test(units, factor_of_a_unit_alone) {
    double factor = 0, offset = 7;
    ch_error err;
    CH_ASSERT_OK(ch_unit_factor("km/h", CH_DIM_SPEED, &factor, &offset, &err), &err);
    CH_EXPECT_REL(factor, 1 / 3.6, 1e-15, "km/h");
    CH_EXPECT_ABS(offset, 0, 0, "no offset");
    CH_ASSERT_OK(ch_unit_factor("rpm", CH_DIM_ANGULAR_SPEED, &factor, NULL, &err), &err);
    CH_EXPECT_REL(factor, M_PI / 30, 1e-15, "rpm");
    CH_ASSERT_OK(ch_unit_factor("g/kWh", CH_DIM_SPECIFIC_FUEL, &factor, NULL, &err), &err);
    CH_EXPECT_REL(factor, 1e-3 / 3.6e6, 1e-15, "g/kWh in kg/J");
    CH_ASSERT_OK(ch_unit_factor("degC", CH_DIM_TEMPERATURE, &factor, &offset, &err), &err);
    CH_EXPECT_REL(factor, 1, 0, "degC");
    CH_EXPECT_REL(offset, 273.15, 1e-15, "0 degC is 273.15 K");
    // the same as parsing a value with it
    double si;
    CH_ASSERT_OK(ch_unit_parse("20 degC", CH_DIM_TEMPERATURE, &si, &err), &err);
    CH_EXPECT_REL(si, 20 * factor + offset, 1e-15, "20 degC");
    cr_expect_eq(ch_unit_factor("kg", CH_DIM_LENGTH, &factor, NULL, &err), CH_E_INVALID_INPUT);
    cr_expect(strstr(err.msg, "expected a length (m), got 'kg' (a mass)"), "%s", err.msg);
    cr_expect_eq(ch_unit_factor("furlong", CH_DIM_LENGTH, &factor, NULL, &err), CH_E_INVALID_INPUT);
}

// an acceleration in g is in standard gravities; g inside a compound unit is the gram
Test(units, an_acceleration_in_g_is_standard_gravity) {
    cr_expect_float_eq(parse_ok("0.25 g", CH_DIM_ACCELERATION), 0.25 * 9.80665, 1e-15);
    cr_expect_float_eq(parse_ok("1 gn", CH_DIM_ACCELERATION), 9.80665, 1e-15);
    cr_expect_float_eq(parse_ok("-1.5g", CH_DIM_ACCELERATION), -1.5 * 9.80665, 1e-15);
    cr_expect_float_eq(parse_ok("250 g", CH_DIM_MASS), 0.25, 1e-15);
    cr_expect_float_eq(parse_ok("2 g/cm^3", CH_DIM_DENSITY), 2000.0, 1e-12);
}

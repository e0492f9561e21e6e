// Unit parsing: "VALUE [UNIT]" into SI, checked against the expected dimension.
//
// A unit is a product of symbols, each with an optional SI prefix and exponent; a '/'
// puts every symbol after it into the denominator ("J/kg K" is J/(kg K)), parentheses
// group. Plane angle is treated as a dimension of its own, so that "N m" is refused where
// a torsional stiffness (N m/rad) is expected; rad/rad cancels to a plain number.
#include "chassis/units.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

// exponents of the base dimensions: mass, length, time, current, temperature, angle
enum { D_M, D_L, D_T, D_I, D_K, D_A, D_COUNT };
typedef struct {
    signed char e[D_COUNT];
} dims;

typedef struct {
    ch_dim id;
    const char* name;
    const char* si;
    ch_unit_id display;
} dim_info;

static const dim_info dim_table[CH_DIM_COUNT] = {
#define CH_DIM_ROW(id, name, si, disp) {id, name, si, disp},
    CH_DIM_LIST(CH_DIM_ROW)
#undef CH_DIM_ROW
};

// base-dimension exponents of each ch_dim, in the order of CH_DIM_LIST
//                                        M   L   T   I   K   A
static const dims dim_exponents[CH_DIM_COUNT] = {
    [CH_DIM_NONE] = {{0, 0, 0, 0, 0, 0}},
    [CH_DIM_MASS] = {{1, 0, 0, 0, 0, 0}},
    [CH_DIM_LENGTH] = {{0, 1, 0, 0, 0, 0}},
    [CH_DIM_AREA] = {{0, 2, 0, 0, 0, 0}},
    [CH_DIM_VOLUME] = {{0, 3, 0, 0, 0, 0}},
    [CH_DIM_TIME] = {{0, 0, 1, 0, 0, 0}},
    [CH_DIM_FREQUENCY] = {{0, 0, -1, 0, 0, 0}},
    [CH_DIM_ANGLE] = {{0, 0, 0, 0, 0, 1}},
    [CH_DIM_SPEED] = {{0, 1, -1, 0, 0, 0}},
    [CH_DIM_ACCELERATION] = {{0, 1, -2, 0, 0, 0}},
    [CH_DIM_ANGULAR_SPEED] = {{0, 0, -1, 0, 0, 1}},
    [CH_DIM_FORCE] = {{1, 1, -2, 0, 0, 0}},
    [CH_DIM_TORQUE] = {{1, 2, -2, 0, 0, 0}},
    [CH_DIM_POWER] = {{1, 2, -3, 0, 0, 0}},
    [CH_DIM_ENERGY] = {{1, 2, -2, 0, 0, 0}},
    [CH_DIM_PRESSURE] = {{1, -1, -2, 0, 0, 0}},
    [CH_DIM_TEMPERATURE] = {{0, 0, 0, 0, 1, 0}},
    [CH_DIM_INERTIA] = {{1, 2, 0, 0, 0, 0}},
    [CH_DIM_STIFFNESS] = {{1, 0, -2, 0, 0, 0}},
    [CH_DIM_DAMPING] = {{1, 0, -1, 0, 0, 0}},
    [CH_DIM_ROT_STIFFNESS] = {{1, 2, -2, 0, 0, -1}},
    [CH_DIM_ROT_DAMPING] = {{1, 2, -1, 0, 0, -1}},
    [CH_DIM_CORNERING_STIFFNESS] = {{1, 1, -2, 0, 0, -1}},
    [CH_DIM_PER_ANGLE] = {{0, 0, 0, 0, 0, -1}},
    [CH_DIM_LENGTH_PER_ANGLE] = {{0, 1, 0, 0, 0, -1}},
    [CH_DIM_COMPLIANCE_ROT] = {{-1, -2, 2, 0, 0, 1}},
    [CH_DIM_ANGLE_PER_FORCE] = {{-1, -1, 2, 0, 0, 1}},
    [CH_DIM_ANGLE_PER_ANGLE] = {{0, 0, 0, 0, 0, 0}},
    [CH_DIM_MASS_FLOW] = {{1, 0, -1, 0, 0, 0}},
    [CH_DIM_SPECIFIC_FUEL] = {{0, -2, 2, 0, 0, 0}},
    [CH_DIM_SPECIFIC_ENERGY] = {{0, 2, -2, 0, 0, 0}},
    [CH_DIM_SPECIFIC_HEAT] = {{0, 2, -2, 0, -1, 0}},
    [CH_DIM_DENSITY] = {{1, -3, 0, 0, 0, 0}},
    [CH_DIM_DRAG_FACTOR] = {{0, -2, 2, 0, 0, 0}},
    [CH_DIM_TORQUE_PER_PRESSURE] = {{0, 3, 0, 0, 0, 0}},
    [CH_DIM_VOLTAGE] = {{1, 2, -3, -1, 0, 0}},
    [CH_DIM_CURRENT] = {{0, 0, 0, 1, 0, 0}},
    [CH_DIM_CHARGE] = {{0, 0, 1, 1, 0, 0}},
    [CH_DIM_RESISTANCE] = {{1, 2, -3, -2, 0, 0}},
    [CH_DIM_THERMAL_CONDUCTANCE] = {{1, 2, -3, 0, -1, 0}},
    [CH_DIM_FORCE_PER_SPEED2] = {{1, -1, 0, 0, 0, 0}},
    // dimensions of results only (the VDV's m s^-1.75 has no integer exponents: none)
    [CH_DIM_ANGLE_PER_ACCELERATION] = {{0, -1, 2, 0, 0, 1}},
    [CH_DIM_TORQUE_PER_ACCELERATION] = {{1, 1, 0, 0, 0, 0}},
    [CH_DIM_FORCE_PER_ACCELERATION] = {{1, 0, 0, 0, 0, 0}},
    [CH_DIM_ACCELERATION_PER_ANGLE] = {{0, 1, -2, 0, 0, -1}},
    [CH_DIM_CURVATURE] = {{0, -1, 0, 0, 0, 0}},
    [CH_DIM_CURVATURE_PER_ANGLE] = {{0, -1, 0, 0, 0, -1}},
    [CH_DIM_CURVATURE_PER_SPEED] = {{0, -2, 1, 0, 0, 0}},
    [CH_DIM_CURVATURE_PER_TORQUE] = {{-1, -3, 2, 0, 0, 0}},
    [CH_DIM_ANGLE_PER_LENGTH] = {{0, -1, 0, 0, 0, 1}},
    [CH_DIM_ANGLE_PER_SPEED] = {{0, -1, 1, 0, 0, 1}},
    [CH_DIM_ANGULAR_SPEED_PER_FORCE] = {{-1, -1, 1, 0, 0, 1}},
    [CH_DIM_MOMENT_PER_SPEED] = {{1, 1, -1, 0, 0, 0}},
    [CH_DIM_TIME_ANGLE] = {{0, 0, 1, 0, 0, 1}},
    [CH_DIM_ANGLE_LENGTH] = {{0, 1, 0, 0, 0, 1}},
    [CH_DIM_ENERGY_PER_LENGTH] = {{1, 1, -2, 0, 0, 0}},
    [CH_DIM_VOLUME_PER_LENGTH] = {{0, 2, 0, 0, 0, 0}},
    [CH_DIM_MASS_PER_LENGTH] = {{1, -1, 0, 0, 0, 0}},
    [CH_DIM_VDV] = {{0, 0, 0, 0, 0, 0}},
    [CH_DIM_ROAD_PSD] = {{0, 3, 0, 0, 0, 0}},
    [CH_DIM_SPATIAL_FREQUENCY] = {{0, -1, 0, 0, 0, 0}},
    // a speed shown in m/s, as damper dynamometer curves are (a vehicle's speed: km/h)
    [CH_DIM_DAMPER_SPEED] = {{0, 1, -1, 0, 0, 0}},
};

// unit symbols: factor to SI and dimensions; "prefixable" symbols take SI prefixes
// factor to SI = mul / div; exact integers are kept apart so that "339 mm" is computed as
// 339 / 1000 (correctly rounded, 0.339) and not 339 * 0.001 (one unit in the last place off)
typedef struct {
    const char* symbol;
    double mul;
    double div;
    dims d;
    int prefixable;
} unit_symbol;

#define U_M {{1, 0, 0, 0, 0, 0}}
#define U_L {{0, 1, 0, 0, 0, 0}}
#define U_T {{0, 0, 1, 0, 0, 0}}
#define U_I {{0, 0, 0, 1, 0, 0}}
#define U_K {{0, 0, 0, 0, 1, 0}}
#define U_A {{0, 0, 0, 0, 0, 1}}
#define U_ONE {{0, 0, 0, 0, 0, 0}}
#define U_FORCE {{1, 1, -2, 0, 0, 0}}
#define U_TORQUE {{1, 2, -2, 0, 0, 0}}
#define U_ENERGY {{1, 2, -2, 0, 0, 0}}
#define U_POWER {{1, 2, -3, 0, 0, 0}}
#define U_PRESSURE {{1, -1, -2, 0, 0, 0}}
#define U_SPEED {{0, 1, -1, 0, 0, 0}}
#define U_ANGSPEED {{0, 0, -1, 0, 0, 1}}

// clang-format off
static const unit_symbol symbols[] = {
    // exact symbols first: these are matched before any prefix is tried
    {"kg", 1.0, 1.0, U_M, 0},
    {"g", 1.0, 1e3, U_M, 1},
    {"t", 1e3, 1.0, U_M, 0},   // tonne
    {"lb", 0.45359237, 1.0, U_M, 0},
    {"m", 1.0, 1.0, U_L, 1},
    {"in", 0.0254, 1.0, U_L, 0},
    {"ft", 0.3048, 1.0, U_L, 0},
    {"mi", 1609.344, 1.0, U_L, 0},
    {"s", 1.0, 1.0, U_T, 1},
    {"min", 60.0, 1.0, U_T, 0},
    {"h", 3600.0, 1.0, U_T, 0},
    {"rad", 1.0, 1.0, U_A, 1},
    {"deg", CH_PI, 180.0, U_A, 0},
    {"\xc2\xb0", CH_PI, 180.0, U_A, 0}, // degree sign
    {"rev", 2.0 * CH_PI, 1.0, U_A, 0},
    {"K", 1.0, 1.0, U_K, 0},
    {"N", 1.0, 1.0, U_FORCE, 1},
    {"Nm", 1.0, 1.0, U_TORQUE, 0},    // newton metre, as data sheets write it
    {"kNm", 1e3, 1.0, U_TORQUE, 0},
    {"Nms", 1.0, 1.0, {{1, 2, -1, 0, 0, 0}}, 0},
    {"kgf", 9.80665, 1.0, U_FORCE, 0},
    {"lbf", 4.4482216152605, 1.0, U_FORCE, 0},
    {"J", 1.0, 1.0, U_ENERGY, 1},
    {"Wh", 3600.0, 1.0, U_ENERGY, 1},
    {"cal", 4.184, 1.0, U_ENERGY, 1},
    {"W", 1.0, 1.0, U_POWER, 1},
    {"hp", 745.69987158227022, 1.0, U_POWER, 0},
    {"PS", 735.49875, 1.0, U_POWER, 0},
    {"CV", 735.49875, 1.0, U_POWER, 0},
    {"Pa", 1.0, 1.0, U_PRESSURE, 1},
    {"bar", 1e5, 1.0, U_PRESSURE, 1},
    {"psi", 6894.757293168361, 1.0, U_PRESSURE, 0},
    {"L", 1.0, 1e3, {{0, 3, 0, 0, 0, 0}}, 1},
    {"l", 1.0, 1e3, {{0, 3, 0, 0, 0, 0}}, 0},
    {"Hz", 1.0, 1.0, {{0, 0, -1, 0, 0, 0}}, 1},
    {"rpm", 2.0 * CH_PI, 60.0, U_ANGSPEED, 0},
    {"mph", 1609.344, 3600.0, U_SPEED, 0},
    {"kph", 1e3, 3600.0, U_SPEED, 0},
    {"A", 1.0, 1.0, U_I, 1},
    {"Ah", 3600.0, 1.0, {{0, 0, 1, 1, 0, 0}}, 1},
    {"V", 1.0, 1.0, {{1, 2, -3, -1, 0, 0}}, 1},
    {"ohm", 1.0, 1.0, {{1, 2, -3, -2, 0, 0}}, 1},
    {"\xce\xa9", 1.0, 1.0, {{1, 2, -3, -2, 0, 0}}, 1}, // capital omega
    {"%", 1.0, 100.0, U_ONE, 0},
    {"1", 1.0, 1.0, U_ONE, 0},
};
// clang-format on

typedef struct {
    const char* text;
    double mul;
    double div;
} si_prefix;

static const si_prefix prefixes[] = {
    {"da", 1e1, 1.0},  {"Y", 1e24, 1.0},  {"Z", 1e21, 1.0},  {"E", 1e18, 1.0},
    {"P", 1e15, 1.0},  {"T", 1e12, 1.0},  {"G", 1e9, 1.0},   {"M", 1e6, 1.0},
    {"k", 1e3, 1.0},   {"h", 1e2, 1.0},   {"d", 1.0, 1e1},   {"c", 1.0, 1e2},
    {"m", 1.0, 1e3},   {"u", 1.0, 1e6},   {"\xc2\xb5", 1.0, 1e6}, {"\xce\xbc", 1.0, 1e6},
    {"n", 1.0, 1e9},   {"p", 1.0, 1e12},  {"f", 1.0, 1e15},  {"a", 1.0, 1e18},
};

const char* ch_dim_name(ch_dim d) {
    return (d >= 0 && d < CH_DIM_COUNT) ? dim_table[d].name : "unknown dimension";
}

const char* ch_dim_si_unit(ch_dim d) {
    return (d >= 0 && d < CH_DIM_COUNT) ? dim_table[d].si : "";
}

const char* ch_dim_display_unit(ch_dim d) {
    return (d >= 0 && d < CH_DIM_COUNT) ? ch_unit_symbol(dim_table[d].display, d) : "";
}

double ch_dim_to_display(ch_dim d, double si_value) {
    if (d < 0 || d >= CH_DIM_COUNT)
        return si_value;
    return ch_unit_from_si(dim_table[d].display, si_value);
}

static int dims_equal(dims a, dims b) {
    return memcmp(a.e, b.e, sizeof a.e) == 0;
}

static const unit_symbol* find_exact(const char* s, size_t n) {
    for (size_t i = 0; i < sizeof symbols / sizeof symbols[0]; i++)
        if (strlen(symbols[i].symbol) == n && memcmp(symbols[i].symbol, s, n) == 0)
            return &symbols[i];
    return NULL;
}

// look a symbol up, exactly first and then as prefix + prefixable symbol
static int lookup_symbol(const char* s, size_t n, double* mul, double* div, dims* d) {
    const unit_symbol* u = find_exact(s, n);
    if (u) {
        *mul = u->mul;
        *div = u->div;
        *d = u->d;
        return 1;
    }
    for (size_t i = 0; i < sizeof prefixes / sizeof prefixes[0]; i++) {
        size_t pn = strlen(prefixes[i].text);
        if (n <= pn || memcmp(s, prefixes[i].text, pn) != 0)
            continue;
        u = find_exact(s + pn, n - pn);
        if (u && u->prefixable) {
            *mul = prefixes[i].mul * u->mul;
            *div = prefixes[i].div * u->div;
            *d = u->d;
            return 1;
        }
    }
    return 0;
}

// a unit symbol is letters, the degree and micro signs, omega, '%', or the number 1
static size_t symbol_length(const char* s) {
    size_t n = 0;
    if (s[0] == '1' && !isdigit((unsigned char)s[1]) && s[1] != '.')
        return 1;
    for (;;) {
        unsigned char c = (unsigned char)s[n];
        if (isalpha(c) || c == '%') {
            n++;
        } else if (c == 0xc2 && ((unsigned char)s[n + 1] == 0xb0 || (unsigned char)s[n + 1] == 0xb5)) {
            n += 2; // degree sign, micro sign
        } else if ((c == 0xce && ((unsigned char)s[n + 1] == 0xa9 || (unsigned char)s[n + 1] == 0xbc))) {
            n += 2; // capital omega, greek mu
        } else {
            return n;
        }
    }
}

// an optional exponent after a symbol: ^n, ^-n, a superscript two or three, or digits
static int parse_exponent(const char** p, int* exponent) {
    const char* s = *p;
    *exponent = 1;
    if (*s == '^') {
        s++;
        int sign = 1;
        if (*s == '-' || *s == '+') {
            sign = (*s == '-') ? -1 : 1;
            s++;
        }
        if (!isdigit((unsigned char)*s))
            return 0;
        int v = 0;
        while (isdigit((unsigned char)*s) && v < 100)
            v = v * 10 + (*s++ - '0');
        *exponent = sign * v;
    } else if ((unsigned char)s[0] == 0xc2 && ((unsigned char)s[1] == 0xb2 || (unsigned char)s[1] == 0xb3)) {
        *exponent = ((unsigned char)s[1] == 0xb2) ? 2 : 3;
        s += 2;
    } else if (isdigit((unsigned char)*s)) {
        int v = 0;
        while (isdigit((unsigned char)*s) && v < 100)
            v = v * 10 + (*s++ - '0');
        *exponent = v;
    }
    *p = s;
    return 1;
}

static int is_separator(const char* s) {
    return *s == ' ' || *s == '\t' || *s == '*' || *s == '.' ||
           ((unsigned char)s[0] == 0xc2 && (unsigned char)s[1] == 0xb7); // middle dot
}

static void describe_dims(dims d, char* buf, size_t size) {
    for (int i = 0; i < CH_DIM_COUNT; i++) {
        if (i != CH_DIM_ANGLE_PER_ANGLE && dims_equal(d, dim_exponents[i])) {
            snprintf(buf, size, "a %s", dim_table[i].name);
            return;
        }
    }
    static const char* base[D_COUNT] = {"kg", "m", "s", "A", "K", "rad"};
    size_t n = 0;
    buf[0] = '\0';
    for (int i = 0; i < D_COUNT && n < size; i++) {
        if (d.e[i] == 0)
            continue;
        int k = (d.e[i] == 1) ? snprintf(buf + n, size - n, "%s%s", n ? " " : "", base[i])
                              : snprintf(buf + n, size - n, "%s%s^%d", n ? " " : "", base[i], d.e[i]);
        if (k > 0)
            n += (size_t)k;
    }
}

static int starts_with_article_vowel(const char* s) {
    return strchr("aeiou", s[0]) != NULL;
}

// the unit's scale to SI as si = value * mul / div + offset
static ch_status unit_scale(const char* unit, ch_dim dim, double* mul_out, double* div_out,
                            double* offset, ch_error* err) {
    if (dim < 0 || dim >= CH_DIM_COUNT)
        return ch_error_set(err, CH_E_INVALID_ARG, NULL, 0, NULL, "unknown dimension");
    *offset = 0.0;

    // temperatures in degrees Celsius carry an offset and stand alone
    if (strcmp(unit, "degC") == 0 || strcmp(unit, "\xc2\xb0" "C") == 0 || strcmp(unit, "C") == 0) {
        if (dim != CH_DIM_TEMPERATURE)
            return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL,
                                "expected %s %s (%s), got '%s' (a temperature)",
                                starts_with_article_vowel(ch_dim_name(dim)) ? "an" : "a",
                                ch_dim_name(dim), dim_table[dim].si, unit);
        *mul_out = 1.0;
        *div_out = 1.0;
        *offset = 273.15;
        return CH_OK;
    }

    // an acceleration in "g" is in standard gravities (ISO 80000-3: g_n = 9.80665 m/s^2), never
    // grams: "0.8 g" of lateral acceleration; "g" inside a compound unit stays the gram
    if (dim == CH_DIM_ACCELERATION && (strcmp(unit, "g") == 0 || strcmp(unit, "gn") == 0)) {
        *mul_out = CH_G0;
        *div_out = 1.0;
        return CH_OK;
    }

    dims total = {{0}};
    double mul = 1.0, div = 1.0;
    int sign = 1;
    int stack[8];
    int depth = 0;
    const char* p = unit;
    int any = 0;
    while (*p) {
        if (is_separator(p)) {
            p += ((unsigned char)*p == 0xc2) ? 2 : 1;
            continue;
        }
        if (*p == '/') {
            sign = -1;
            p++;
            continue;
        }
        if (*p == '(') {
            if (depth >= 8)
                return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL,
                                    "unit '%s' is nested too deeply", unit);
            stack[depth++] = sign;
            p++;
            continue;
        }
        if (*p == ')') {
            if (depth == 0)
                return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL,
                                    "unbalanced ')' in unit '%s'", unit);
            sign = stack[--depth];
            p++;
            continue;
        }
        size_t n = symbol_length(p);
        if (n == 0)
            return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL,
                                "unexpected character '%c' in unit '%s'", *p, unit);
        double smul, sdiv;
        dims sd;
        if (!lookup_symbol(p, n, &smul, &sdiv, &sd))
            return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL, "unknown unit '%.*s'",
                                (int)n, p);
        const char* q = p + n;
        int e;
        if (!parse_exponent(&q, &e))
            return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL,
                                "bad exponent in unit '%s'", unit);
        e *= sign;
        if (e >= 0) {
            mul *= pow(smul, e);
            div *= pow(sdiv, e);
        } else {
            mul *= pow(sdiv, -e);
            div *= pow(smul, -e);
        }
        for (int i = 0; i < D_COUNT; i++)
            total.e[i] = (signed char)(total.e[i] + e * sd.e[i]);
        any = 1;
        p = q;
    }
    if (depth != 0)
        return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL, "unbalanced '(' in unit '%s'",
                            unit);
    if (!any)
        return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL, "empty unit");
    if (!dims_equal(total, dim_exponents[dim])) {
        char got[96];
        describe_dims(total, got, sizeof got);
        if (!got[0])
            snprintf(got, sizeof got, "a dimensionless number");
        if (dim == CH_DIM_NONE || dim == CH_DIM_ANGLE_PER_ANGLE)
            return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL,
                                "expected a dimensionless number, got '%s' (%s)", unit, got);
        return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL,
                            "expected %s %s (%s), got '%s' (%s)",
                            starts_with_article_vowel(ch_dim_name(dim)) ? "an" : "a",
                            ch_dim_name(dim), dim_table[dim].si, unit, got);
    }
    *mul_out = mul;
    *div_out = div;
    return CH_OK;
}

ch_status ch_unit_factor(const char* unit, ch_dim dim, double* factor, double* offset,
                         ch_error* err) {
    double mul, div, off;
    ch_status st = unit_scale(unit, dim, &mul, &div, &off, err);
    if (st != CH_OK)
        return st;
    *factor = mul / div;
    if (offset)
        *offset = off;
    return CH_OK;
}

// a decimal number with optional sign, thousands separators in groups of three and
// exponent; writes the plain digits to clean and returns the characters consumed, or 0
static size_t scan_number(const char* s, char* clean, size_t size, const char** why) {
    size_t i = 0, n = 0;
    *why = NULL;
#define PUT(c)                                                                                     \
    do {                                                                                           \
        if (n + 1 >= size) {                                                                       \
            *why = "number too long";                                                              \
            return 0;                                                                              \
        }                                                                                          \
        clean[n++] = (c);                                                                          \
    } while (0)
    if (s[i] == '+' || s[i] == '-')
        PUT(s[i++]);
    size_t int_digits = 0, group = 0;
    int grouped = 0;
    while (isdigit((unsigned char)s[i]) || (s[i] == ',' && int_digits > 0)) {
        if (s[i] == ',') {
            if ((!grouped && group > 3) || (grouped && group != 3) ||
                !isdigit((unsigned char)s[i + 1])) {
                *why = "a comma in a number must separate thousands (write 0.37, not 0,37)";
                return 0;
            }
            grouped = 1;
            group = 0;
            i++;
            continue;
        }
        PUT(s[i++]);
        int_digits++;
        group++;
    }
    if (grouped && group != 3) {
        *why = "a comma in a number must separate thousands (write 0.37, not 0,37)";
        return 0;
    }
    size_t frac_digits = 0;
    if (s[i] == '.') {
        PUT(s[i++]);
        while (isdigit((unsigned char)s[i])) {
            PUT(s[i++]);
            frac_digits++;
        }
    }
    if (int_digits + frac_digits == 0)
        return 0;
    if ((s[i] == 'e' || s[i] == 'E') &&
        (isdigit((unsigned char)s[i + 1]) ||
         ((s[i + 1] == '-' || s[i + 1] == '+') && isdigit((unsigned char)s[i + 2])))) {
        PUT(s[i++]);
        if (s[i] == '-' || s[i] == '+')
            PUT(s[i++]);
        while (isdigit((unsigned char)s[i]))
            PUT(s[i++]);
    }
#undef PUT
    clean[n] = '\0';
    return i;
}

ch_status ch_unit_parse(const char* text, ch_dim dim, double* out, ch_error* err) {
    if (!text || !out)
        return ch_error_set(err, CH_E_INVALID_ARG, NULL, 0, NULL, "no value");
    const char* s = text;
    while (*s == ' ' || *s == '\t')
        s++;
    char clean[64];
    const char* why;
    size_t used = scan_number(s, clean, sizeof clean, &why);
    if (used == 0)
        return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL, "%s: '%s'",
                            why ? why : "not a number", text);
    char* end;
    double v = strtod(clean, &end);
    if (*end != '\0' || !isfinite(v))
        return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL, "not a finite number: '%s'",
                            text);
    // the unit, trimmed
    const char* u = s + used;
    while (*u == ' ' || *u == '\t')
        u++;
    size_t un = strlen(u);
    while (un > 0 && (u[un - 1] == ' ' || u[un - 1] == '\t'))
        un--;
    if (un == 0) {
        *out = v;
        return CH_OK;
    }
    if (un >= 64)
        return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL, "unit too long in '%s'", text);
    char unit[64];
    memcpy(unit, u, un);
    unit[un] = '\0';
    double mul, div, offset;
    ch_status st = unit_scale(unit, dim, &mul, &div, &offset, err);
    if (st != CH_OK) {
        // "12O0 kg": a letter typed inside the number, not a unit
        int glued = (u == s + used);
        int digit_follows = 0;
        for (const char* q = unit; *q && *q != ' '; q++)
            if (isdigit((unsigned char)*q) && q > unit && isalpha((unsigned char)q[-1]) && q[-1] != 'm' &&
                q[-1] != 's')
                digit_follows = 1;
        if (glued && digit_follows)
            return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL, "not a number: '%s'", text);
        return st;
    }
    double si = v * mul / div + offset;
    if (!isfinite(si))
        return ch_error_set(err, CH_E_INVALID_INPUT, NULL, 0, NULL, "value out of range: '%s'",
                            text);
    *out = si;
    return CH_OK;
}

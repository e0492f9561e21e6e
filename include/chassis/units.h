// chassis: physical dimensions and unit parsing.
//
// Inside the library every quantity is SI (m, kg, s, N, W, Pa, J, K, rad, rad/s).
// Vehicle files and --set overrides may give a value with a unit ("103 kW", "3750 rpm",
// "2,100 mm", "0.43e-8 s^2/m^2"); a bare number is SI. A unit is parsed as a product of
// symbols with SI prefixes and exponents ("kg m^2", "N m/rad", "g/kWh") and is checked
// against the dimension the value must have.
#ifndef CHASSIS_UNITS_H
#define CHASSIS_UNITS_H

#include "chassis/base.h"

#ifdef __cplusplus
extern "C" {
#endif

// The dimensions of inputs (the schema) and of results. Each has a name for messages, its SI
// unit and the unit used for human-readable output (tables, reports), a row of CH_UNIT_LIST.
//        id                      name                      SI          display
#define CH_DIM_LIST(X)                                                                             \
    X(CH_DIM_NONE, "dimensionless number", "", CH_UNIT_SI)                                         \
    X(CH_DIM_MASS, "mass", "kg", CH_UNIT_SI)                                                       \
    X(CH_DIM_LENGTH, "length", "m", CH_UNIT_MM)                                                    \
    X(CH_DIM_AREA, "area", "m^2", CH_UNIT_SI)                                                      \
    X(CH_DIM_VOLUME, "volume", "m^3", CH_UNIT_L)                                                   \
    X(CH_DIM_TIME, "time", "s", CH_UNIT_SI)                                                        \
    X(CH_DIM_FREQUENCY, "frequency", "1/s", CH_UNIT_HZ)                                            \
    X(CH_DIM_ANGLE, "angle", "rad", CH_UNIT_DEG)                                                   \
    X(CH_DIM_SPEED, "speed", "m/s", CH_UNIT_KMH)                                                   \
    X(CH_DIM_ACCELERATION, "acceleration", "m/s^2", CH_UNIT_SI)                                    \
    X(CH_DIM_ANGULAR_SPEED, "angular speed", "rad/s", CH_UNIT_RPM)                                 \
    X(CH_DIM_FORCE, "force", "N", CH_UNIT_SI)                                                      \
    X(CH_DIM_TORQUE, "torque", "N m", CH_UNIT_SI)                                                  \
    X(CH_DIM_POWER, "power", "W", CH_UNIT_KW)                                                      \
    X(CH_DIM_ENERGY, "energy", "J", CH_UNIT_KJ)                                                    \
    X(CH_DIM_PRESSURE, "pressure", "Pa", CH_UNIT_BAR)                                              \
    X(CH_DIM_TEMPERATURE, "temperature", "K", CH_UNIT_SI)                                          \
    X(CH_DIM_INERTIA, "moment of inertia", "kg m^2", CH_UNIT_SI)                                   \
    X(CH_DIM_STIFFNESS, "stiffness", "N/m", CH_UNIT_N_PER_MM)                                      \
    X(CH_DIM_DAMPING, "damping coefficient", "N s/m", CH_UNIT_SI)                                  \
    X(CH_DIM_ROT_STIFFNESS, "torsional stiffness", "N m/rad", CH_UNIT_NM_PER_DEG)                  \
    X(CH_DIM_ROT_DAMPING, "torsional damping", "N m s/rad", CH_UNIT_SI)                            \
    X(CH_DIM_CORNERING_STIFFNESS, "force per angle", "N/rad", CH_UNIT_N_PER_DEG)                   \
    X(CH_DIM_PER_ANGLE, "coefficient per angle", "1/rad", CH_UNIT_SI)                              \
    X(CH_DIM_LENGTH_PER_ANGLE, "length per angle", "m/rad", CH_UNIT_SI)                            \
    X(CH_DIM_COMPLIANCE_ROT, "angle per torque", "rad/(N m)", CH_UNIT_DEG_PER_NM)                  \
    X(CH_DIM_ANGLE_PER_FORCE, "angle per force", "rad/N", CH_UNIT_DEG_PER_KN)                      \
    X(CH_DIM_ANGLE_PER_ANGLE, "angle per angle", "rad/rad", CH_UNIT_DEG_PER_DEG)                   \
    X(CH_DIM_MASS_FLOW, "mass flow", "kg/s", CH_UNIT_G_PER_H)                                      \
    X(CH_DIM_SPECIFIC_FUEL, "specific fuel consumption", "kg/J", CH_UNIT_G_PER_KWH)                \
    X(CH_DIM_SPECIFIC_ENERGY, "energy per mass", "J/kg", CH_UNIT_MJ_PER_KG)                        \
    X(CH_DIM_SPECIFIC_HEAT, "specific heat", "J/(kg K)", CH_UNIT_SI)                               \
    X(CH_DIM_DENSITY, "density", "kg/m^3", CH_UNIT_SI)                                             \
    X(CH_DIM_DRAG_FACTOR, "coefficient per speed squared", "s^2/m^2", CH_UNIT_SI)                  \
    X(CH_DIM_TORQUE_PER_PRESSURE, "torque per pressure", "N m/Pa", CH_UNIT_NM_PER_BAR)             \
    X(CH_DIM_VOLTAGE, "voltage", "V", CH_UNIT_SI)                                                  \
    X(CH_DIM_CURRENT, "current", "A", CH_UNIT_SI)                                                  \
    X(CH_DIM_CHARGE, "electric charge", "A s", CH_UNIT_AH)                                         \
    X(CH_DIM_RESISTANCE, "electric resistance", "ohm", CH_UNIT_MOHM)                               \
    X(CH_DIM_THERMAL_CONDUCTANCE, "heat transfer per temperature", "W/K", CH_UNIT_SI)              \
    X(CH_DIM_FORCE_PER_SPEED2, "force per speed squared", "N s^2/m^2", CH_UNIT_SI)                 \
    /* dimensions of results only */                                                             \
    X(CH_DIM_ANGLE_PER_ACCELERATION, "angle per acceleration", "rad/(m/s^2)", CH_UNIT_DEG_PER_G)  \
    X(CH_DIM_TORQUE_PER_ACCELERATION, "torque per acceleration", "N m/(m/s^2)", CH_UNIT_NM_PER_G) \
    X(CH_DIM_FORCE_PER_ACCELERATION, "force per acceleration", "N/(m/s^2)", CH_UNIT_SI)          \
    X(CH_DIM_ACCELERATION_PER_ANGLE, "acceleration per angle", "m/s^2/rad", CH_UNIT_SI)           \
    X(CH_DIM_CURVATURE, "curvature", "1/m", CH_UNIT_SI)                                            \
    X(CH_DIM_CURVATURE_PER_ANGLE, "curvature per angle", "1/(m rad)", CH_UNIT_SI)                  \
    X(CH_DIM_CURVATURE_PER_SPEED, "curvature per speed", "1/m/(m/s)", CH_UNIT_SI)                  \
    X(CH_DIM_CURVATURE_PER_TORQUE, "curvature per moment", "1/(N m^2)", CH_UNIT_SI)                \
    X(CH_DIM_ANGLE_PER_LENGTH, "angle per length", "rad/m", CH_UNIT_SI)                            \
    X(CH_DIM_ANGLE_PER_SPEED, "angle per speed", "rad/(m/s)", CH_UNIT_SI)                          \
    X(CH_DIM_ANGULAR_SPEED_PER_FORCE, "angular speed per force", "rad/(N s)", CH_UNIT_SI)          \
    X(CH_DIM_MOMENT_PER_SPEED, "moment per speed", "N m/(m/s)", CH_UNIT_SI)                        \
    X(CH_DIM_TIME_ANGLE, "time times angle", "s rad", CH_UNIT_S_DEG)                               \
    X(CH_DIM_ANGLE_LENGTH, "angle times length", "rad m", CH_UNIT_SI)                              \
    X(CH_DIM_ENERGY_PER_LENGTH, "energy per distance", "J/m", CH_UNIT_WH_PER_KM)                   \
    X(CH_DIM_VOLUME_PER_LENGTH, "volume per distance", "m^3/m", CH_UNIT_L_PER_100KM)               \
    X(CH_DIM_MASS_PER_LENGTH, "mass per distance", "kg/m", CH_UNIT_G_PER_KM)                       \
    X(CH_DIM_VDV, "vibration dose value", "m/s^1.75", CH_UNIT_SI)                                  \
    X(CH_DIM_ROAD_PSD, "road elevation PSD", "m^3", CH_UNIT_SI)                                    \
    X(CH_DIM_SPATIAL_FREQUENCY, "spatial frequency", "1/m", CH_UNIT_SI)                           \
    X(CH_DIM_DAMPER_SPEED, "damper speed", "m/s", CH_UNIT_SI)

typedef enum ch_dim {
#define CH_DIM_ENUM(id, name, si, disp) id,
    CH_DIM_LIST(CH_DIM_ENUM)
#undef CH_DIM_ENUM
        CH_DIM_COUNT
} ch_dim;

// The factors of the units below that code outside the output tables needs by name: the
// figures' axes, messages, and the model's constants that a regulation or the book gives in
// km/h, deg or rpm (written as given: `100.0 / CH_KMH_PER_MPS`). The unit table is built from
// them, so every display conversion is the table's: display = si * mul / div.
#define CH_KMH_PER_MPS 3.6                    // km/h in one m/s (exact)
#define CH_MPS_PER_KMH (1.0 / CH_KMH_PER_MPS) // m/s in one km/h, as a factor
#define CH_RAD_PER_DEG (CH_PI / 180.0)        // rad in one degree
#define CH_RPM_PER_RAD_S (30.0 / CH_PI)       // rpm in one rad/s, as a factor
#define CH_RAD_S_PER_RPM (CH_PI / 30.0)       // rad/s in one rpm, as a factor

// The units results are written in: the JSON keys that name a unit (`speed_kmh`), the text
// tables and the report. A value converts from SI as display = si * mul / div and back as
// si = display * div / mul; the two factors are the unit's definition (km/h: 3.6 and 1; deg: 1
// and pi/180; deg/g: g0 = 9.80665 and pi/180, so "per g" is per standard gravity on any
// planet), kept apart so that a conversion by an exact factor is one correctly rounded
// operation. CH_UNIT_SI stands for the SI unit of the quantity's own dimension.
//        id                      symbol      dimension                        mul       div
#define CH_UNIT_LIST(X)                                                                            \
    X(CH_UNIT_SI, "", CH_DIM_NONE, 1.0, 1.0)                                                       \
    X(CH_UNIT_PERCENT, "%", CH_DIM_NONE, 100.0, 1.0)                                               \
    X(CH_UNIT_MM, "mm", CH_DIM_LENGTH, 1e3, 1.0)                                                   \
    X(CH_UNIT_KM, "km", CH_DIM_LENGTH, 1.0, 1e3)                                                   \
    X(CH_UNIT_L, "L", CH_DIM_VOLUME, 1e3, 1.0)                                                     \
    X(CH_UNIT_HZ, "Hz", CH_DIM_FREQUENCY, 1.0, 1.0)                                                \
    X(CH_UNIT_DEG, "deg", CH_DIM_ANGLE, 1.0, CH_RAD_PER_DEG)                                       \
    X(CH_UNIT_KMH, "km/h", CH_DIM_SPEED, CH_KMH_PER_MPS, 1.0)                                      \
    X(CH_UNIT_G, "g", CH_DIM_ACCELERATION, 1.0, CH_G0)                                             \
    X(CH_UNIT_RPM, "rpm", CH_DIM_ANGULAR_SPEED, 30.0, CH_PI)                                       \
    X(CH_UNIT_DEG_PER_S, "deg/s", CH_DIM_ANGULAR_SPEED, 1.0, CH_RAD_PER_DEG)                       \
    X(CH_UNIT_KN, "kN", CH_DIM_FORCE, 1.0, 1e3)                                                    \
    X(CH_UNIT_KW, "kW", CH_DIM_POWER, 1.0, 1e3)                                                    \
    X(CH_UNIT_KJ, "kJ", CH_DIM_ENERGY, 1.0, 1e3)                                                   \
    X(CH_UNIT_WH, "Wh", CH_DIM_ENERGY, 1.0, 3600.0)                                                \
    X(CH_UNIT_KWH, "kWh", CH_DIM_ENERGY, 1.0, 3.6e6)                                               \
    X(CH_UNIT_BAR, "bar", CH_DIM_PRESSURE, 1.0, 1e5)                                               \
    X(CH_UNIT_N_PER_MM, "N/mm", CH_DIM_STIFFNESS, 1.0, 1e3)                                        \
    X(CH_UNIT_NM_PER_DEG, "N m/deg", CH_DIM_ROT_STIFFNESS, CH_RAD_PER_DEG, 1.0)                    \
    X(CH_UNIT_N_PER_DEG, "N/deg", CH_DIM_CORNERING_STIFFNESS, CH_RAD_PER_DEG, 1.0)                 \
    X(CH_UNIT_DEG_PER_NM, "deg/(N m)", CH_DIM_COMPLIANCE_ROT, 1.0, CH_RAD_PER_DEG)                 \
    X(CH_UNIT_DEG_PER_KN, "deg/kN", CH_DIM_ANGLE_PER_FORCE, 1e3, CH_RAD_PER_DEG)                   \
    X(CH_UNIT_DEG_PER_DEG, "deg/deg", CH_DIM_ANGLE_PER_ANGLE, 1.0, 1.0)                            \
    X(CH_UNIT_G_PER_H, "g/h", CH_DIM_MASS_FLOW, 3.6e6, 1.0)                                        \
    X(CH_UNIT_G_PER_S, "g/s", CH_DIM_MASS_FLOW, 1e3, 1.0)                                          \
    X(CH_UNIT_G_PER_KWH, "g/kWh", CH_DIM_SPECIFIC_FUEL, 3.6e9, 1.0)                                \
    X(CH_UNIT_MJ_PER_KG, "MJ/kg", CH_DIM_SPECIFIC_ENERGY, 1.0, 1e6)                                \
    X(CH_UNIT_NM_PER_BAR, "N m/bar", CH_DIM_TORQUE_PER_PRESSURE, 1e5, 1.0)                         \
    X(CH_UNIT_AH, "A h", CH_DIM_CHARGE, 1.0, 3600.0)                                               \
    X(CH_UNIT_MOHM, "mohm", CH_DIM_RESISTANCE, 1e3, 1.0)                                           \
    X(CH_UNIT_DEG_PER_G, "deg/g", CH_DIM_ANGLE_PER_ACCELERATION, CH_G0, CH_RAD_PER_DEG)            \
    X(CH_UNIT_NM_PER_G, "N m/g", CH_DIM_TORQUE_PER_ACCELERATION, CH_G0, 1.0)                       \
    X(CH_UNIT_S_DEG, "s deg", CH_DIM_TIME_ANGLE, 1.0, CH_RAD_PER_DEG)                              \
    X(CH_UNIT_WH_PER_KM, "Wh/km", CH_DIM_ENERGY_PER_LENGTH, 1.0, 3.6)                              \
    X(CH_UNIT_L_PER_100KM, "L/100 km", CH_DIM_VOLUME_PER_LENGTH, 1e8, 1.0)                         \
    X(CH_UNIT_G_PER_KM, "g/km", CH_DIM_MASS_PER_LENGTH, 1e6, 1.0)

typedef enum ch_unit_id {
#define CH_UNIT_ENUM(id, symbol, dim, mul, div) id,
    CH_UNIT_LIST(CH_UNIT_ENUM)
#undef CH_UNIT_ENUM
        CH_UNIT_COUNT
} ch_unit_id;

/// The conversions figures and messages make most, as the unit table makes them (the same
/// operations as ch_unit_from_si, so the same bits): m/s in km/h, rad in deg, rad/s in rpm.
static inline double ch_kmh(double mps) {
    return mps * CH_KMH_PER_MPS;
}
static inline double ch_deg(double rad) {
    return rad / CH_RAD_PER_DEG;
}
static inline double ch_rpm(double rad_s) {
    return rad_s * 30.0 / CH_PI;
}

/// The unit's symbol, e.g. "km/h"; for CH_UNIT_SI the SI unit of dim ("" for a plain number).
/// Never NULL.
CH_API const char* ch_unit_symbol(ch_unit_id u, ch_dim dim);
/// The dimension a unit measures (CH_DIM_NONE for CH_UNIT_SI, which fits every dimension).
CH_API ch_dim ch_unit_dim(ch_unit_id u);
/// The definition of u: display = si * mul / div. Nullable: mul, div.
CH_API void ch_unit_factors(ch_unit_id u, double* mul, double* div);
/// An SI value in unit u: si * mul / div (one rounding where a factor is 1).
CH_API double ch_unit_from_si(ch_unit_id u, double si);
/// A value in unit u in SI: x * div / mul.
CH_API double ch_unit_to_si(ch_unit_id u, double x);
/// The unit whose symbol is symbol among those of dimension dim (CH_UNIT_SI for its SI
/// symbol), or -1.
CH_API int ch_unit_find(const char* symbol, ch_dim dim);

/// Parse "VALUE [UNIT]" for a quantity of dimension dim where a bare number is in unit bare
/// (CH_UNIT_KMH: "90" is 90 km/h; "25 m/s" and "25m/s" are 25 m/s). Gives the value in SI and,
/// nullable, in unit bare (the number as written when it is bare, so that a range given in
/// that unit is checked without rounding). Returns CH_OK or CH_E_INVALID_INPUT as
/// ch_unit_parse. Nullable: in_bare, err.
CH_API ch_status ch_unit_parse_in(const char* text, ch_dim dim, ch_unit_id bare, double* si,
                                  double* in_bare, ch_error* err);

/// The dimension's name for messages, e.g. "mass". Never NULL.
CH_API const char* ch_dim_name(ch_dim d);
/// The SI unit, e.g. "kg m^2" ("" for dimensionless).
CH_API const char* ch_dim_si_unit(ch_dim d);
/// The unit for human-readable output, e.g. "km/h" for a speed.
CH_API const char* ch_dim_display_unit(ch_dim d);
/// Convert an SI value to the display unit (for temperature the display unit is K).
CH_API double ch_dim_to_display(ch_dim d, double si_value);

/// Parse "VALUE [UNIT]" for a quantity of dimension dim into SI.
/// VALUE is a decimal number, optionally with thousands separators in groups of three
/// ("2,100"), and optionally an exponent; UNIT is a product of symbols with SI prefixes and
/// exponents ("kg m^2", "N m/rad", "g/kWh", "s^2/m^2", "km/h", "rpm", "degC"). A bare number
/// is SI. On error err->msg names what is wrong (e.g. "expected a mass (kg), got 'm'
/// (a length)") and err->file, line and key are left to the caller.
/// Returns CH_OK or CH_E_INVALID_INPUT. Nullable: err.
CH_API ch_status ch_unit_parse(const char* text, ch_dim dim, double* out, ch_error* err);

/// Parse a unit expression alone (no number) and give its factor to SI for dimension dim:
/// si = value * factor + offset. Returns CH_OK or CH_E_INVALID_INPUT. Nullable: err, offset.
CH_API ch_status ch_unit_factor(const char* unit, ch_dim dim, double* factor, double* offset,
                                ch_error* err);

#ifdef __cplusplus
}
#endif

#endif

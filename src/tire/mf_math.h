// Elementary functions for the Magic Formula kernel: atan (also of a quotient), sin, cos, tan
// (also as a quotient), exp, log and pow, branch-free (selects, no loops, no table look-ups, no
// calls), so that GCC inlines them into the scalar evaluation and vectorises them in the batch
// loops, and both give the same bits.
//
// Method (Muller, Elementary Functions, 3rd ed. 2016, chs. 3 and 11; the argument reductions
// are Cody & Waite's): reduce the argument exactly to a short interval where the function
// needs it (not for the bounded arguments C atan(...) of the Magic Formula, nor for the slip
// and camber angles), then evaluate a polynomial whose coefficients are Chebyshev fits
// (mpmath.chebyfit, 50 digits, rounded to double; for atan a Remez minimax fit of the relative
// error) of the reduced function, of the lowest degree whose error is below 1e-14 (3e-14 for
// atan; 1e-13 is required), with Estrin's scheme to keep the dependency chains short,
// and explicit fused multiply-adds (correctly rounded: the same results on every x86-64 level
// and in every lane). At most one division per function.
//
// Accuracy against glibc (tests/unit/test_tire_math.c checks it over each whole domain):
//   mf_atan, mf_atan_q (n/d)  every double                            relative 3e-14
//   mf_atan_precise           every double                            2 ulp
//   mf_sin_b, mf_cos_b        |x| <= MF_BOUNDED_MAX = 5                 absolute 6e-15
//   mf_sincos_small, _small   |x| <= MF_SINCOS_MAX = pi/2               relative 9e-16 (both)
//   mf_sin, mf_cos            |x| <= MF_TRIG_MAX                        relative 9e-16, abs 2e-19
//   mf_tan, mf_tan_nd         |x| <= MF_TRIG_MAX                        relative 5e-16
//   mf_sincos_precise_fast    |x| <= MF_TRIG_MAX                        2 ulp, abs 2.2e-19
//   mf_exp                    |x| <= MF_EXP_MAX                         relative 3e-16
//   mf_log                    DBL_MIN <= x <= DBL_MAX                   relative 3e-16 (abs near 1)
//   mf_pow                    x normal, |y ln x| <= MF_EXP_MAX          relative (1 + |y ln x|)
//   4e-16
// (relative where the function is away from its zeros; the test gives the exact figures).
// Outside these domains the *_fast forms return finite values of no accuracy; the kernel uses
// the guarded forms below, which fall back to libm there (scalar) or mark the point for the
// scalar kernel (batch).
#ifndef CH_TIRE_MF_MATH_H
#define CH_TIRE_MF_MATH_H

#include <math.h>
#include <stdint.h>
#include <string.h>

// a * b + c rounded once (IEEE fma): the same result on every machine; the kernels are
// compiled for x86-64-v3 where it is one instruction (and call libm's fma elsewhere)
#define MF_FMA(a, b, c) __builtin_fma((a), (b), (c))

// every function here and in the kernel is inlined: a call would stop the vectoriser
#define MF_INLINE static inline __attribute__((always_inline))

#define MF_TRIG_MAX 1.0e6 // |x| up to which the Cody-Waite reduction by pi is exact
#define MF_EXP_MAX 708.0  // |x| for which exp(x) and 2^k are normal doubles

// 1.5 * 2^52: adding it rounds |v| < 2^51 to an integer (round to nearest even), whose low
// bits are then those of the sum's significand
#define MF_ROUND_MAGIC 6755399441055744.0

MF_INLINE uint64_t mf_bits(double x) {
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    return u;
}
MF_INLINE double mf_from_bits(uint64_t u) {
    double x;
    memcpy(&x, &u, sizeof x);
    return x;
}
// Selects and sign operations. The batch (MF_VECTOR) writes them as plain C, which the
// vectoriser turns into compare-and-blend and bitwise instructions. Scalar code writes them on
// 2-lane vectors (lane 0 used): GCC would otherwise turn a ?: on a comparison into a branch,
// which mispredicts on random data, or move the bits through integer registers.
#ifdef MF_VECTOR
// a > b ? x : y
MF_INLINE double mf_sel_gt(double a, double b, double x, double y) {
    return a > b ? x : y;
}
// x with its sign flipped where s is negative (or -0)
MF_INLINE double mf_xorsign(double x, double s) {
    return mf_from_bits(mf_bits(x) ^ (mf_bits(s) & 0x8000000000000000u));
}
// x with its sign flipped when bit 0 of the integer k + 1.5 * 2^52 = kd is set
MF_INLINE double mf_flip_odd(double x, double kd) {
    return mf_from_bits(mf_bits(x) ^ (mf_bits(kd) << 63));
}
#else
typedef double mf_v2d __attribute__((vector_size(16)));
typedef long long mf_v2i __attribute__((vector_size(16)));
// x in lane 0 of a vector register, the other lane left as it is (an empty asm tells GCC so;
// a vector initialiser would clear it, one more instruction per operand)
MF_INLINE mf_v2d mf_lane0(double x) {
#if defined(__clang__) // clang cannot tie a double to a vector operand; it clears lanes well
    return (mf_v2d){x, x};
#else
    mf_v2d v;
    __asm__("" : "=x"(v) : "0"(x));
    return v;
#endif
}
MF_INLINE double mf_sel_gt(double a, double b, double x, double y) {
    mf_v2i m = mf_lane0(a) > mf_lane0(b);
    mf_v2i r = (m & (mf_v2i)mf_lane0(x)) | (~m & (mf_v2i)mf_lane0(y));
    return ((mf_v2d)r)[0];
}
MF_INLINE double mf_xorsign(double x, double s) {
    mf_v2i sign = {(long long)0x8000000000000000u, (long long)0x8000000000000000u};
    return ((mf_v2d)((mf_v2i)mf_lane0(x) ^ ((mf_v2i)mf_lane0(s) & sign)))[0];
}
MF_INLINE double mf_flip_odd(double x, double kd) {
    return ((mf_v2d)((mf_v2i)mf_lane0(x) ^ ((mf_v2i)mf_lane0(kd) << 63)))[0];
}
#endif

// Polynomials below are Chebyshev fits (mpmath.chebyfit, 50 digits, rounded to double) of the
// reduced function on its interval, of the lowest degree whose error stays under 1e-14
// (relative where the function is away from zero): the kernel's outputs are compared at 1e-6
// of the peak force, so this leaves eight orders of margin. They are evaluated with Estrin's
// scheme (depth ~log2(degree)) to keep the dependency chains short.

//---------------------------------- atan ---------------------------------------------------------

// atan(n / d) for d >= 0 (and not both zero), without forming n / d: the reduction (Cephes)
// a = |n| / d <= tan(pi/8): x = a; a <= tan(3 pi/8): x = (a - 1)/(a + 1), atan = pi/4 + atan x;
// else x = -1/a, atan = pi/2 + atan x is applied to the numerator and the denominator
// (x = (|n| - d)/(|n| + d), x = -d/|n|), so the quotient of the caller and that of the
// reduction are one division. |x| <= tan(pi/8) (to rounding); atan x = x + x z P(z), z = x^2,
// P of degree 7, a minimax fit of the relative error (Remez exchange: 2.8e-14 relative).
MF_INLINE double mf_atan_q(double n, double d) {
    double a = fabs(n);
    double lo = 0.41421356237309503 * d, hi = 2.414213562373095 * d;
    double num = mf_sel_gt(a, lo, a - d, a);
    double den = mf_sel_gt(a, lo, a + d, d);
    double off = mf_sel_gt(a, lo, 0.7853981633974483, 0.0);
    num = mf_sel_gt(a, hi, -d, num);
    den = mf_sel_gt(a, hi, a, den);
    off = mf_sel_gt(a, hi, 1.5707963267948966, off);
    double x = num / den;
    double z = x * x, z2 = z * z, z4 = z2 * z2;
    double p01 = MF_FMA(0.199999996804435, z, -0.33333333331662485);
    double p23 = MF_FMA(0.11110443730445349, z, -0.14285693334642388);
    double p45 = MF_FMA(0.07567978117941651, z, -0.09079057639363732);
    double p67 = MF_FMA(0.030864536714629145, z, -0.05889012544474384);
    double p = MF_FMA(z4, MF_FMA(z2, p67, p45), MF_FMA(z2, p23, p01));
    double r = MF_FMA(x * z, p, off + x); // off + x first, off the polynomial's chain
    return copysign(r, n);
}

// atan(n / d) for any signs (d != 0): the sign of d moves to n
MF_INLINE double mf_atan_nd(double n, double d) {
    return mf_atan_q(mf_xorsign(n, d), fabs(d));
}

// atan y for every double (+-inf give +-pi/2, NaN gives NaN)
MF_INLINE double mf_atan(double y) {
    return mf_atan_q(y, 1.0);
}

// atan y for every double to a few ulp (tests/unit/test_tire_vmath.c: within 4 ulp of glibc),
// for the simulation's slip angles (src/tire/mf_vmath.h; not used by the kernel, whose
// arctangents feed shape factors; measured 2 ulp): mf_atan_q's reduction with d = 1, a longer polynomial
// (atan x = x + x z P(z), P of degree 10, a Chebyshev fit of 5e-18 relative on
// |x| <= tan(pi/8)) and the offsets pi/4, pi/2 in two parts
MF_INLINE double mf_atan_precise(double y) {
    double a = fabs(y);
    const double lo = 0.41421356237309503, hi = 2.414213562373095;
    double num = mf_sel_gt(a, lo, a - 1.0, a);
    double den = mf_sel_gt(a, lo, a + 1.0, 1.0);
    double off = mf_sel_gt(a, lo, 0.7853981633974483, 0.0);
    double off_lo = mf_sel_gt(a, lo, 3.061616997868383e-17, 0.0);
    num = mf_sel_gt(a, hi, -1.0, num);
    den = mf_sel_gt(a, hi, a, den);
    off = mf_sel_gt(a, hi, 1.5707963267948966, off);
    off_lo = mf_sel_gt(a, hi, 6.123233995736766e-17, off_lo);
    double x = num / den;
    double z = x * x, z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
    double p01 = MF_FMA(0.1999999999999552, z, -0.3333333333333333);
    double p23 = MF_FMA(0.11111111015255669, z, -0.14285714284666534);
    double p45 = MF_FMA(0.07692183190171728, z, -0.09090904578095735);
    double p67 = MF_FMA(0.05858148832731273, z, -0.06664511438164644);
    double p89 = MF_FMA(0.039231646190551486, z, -0.05085449318930035);
    double p8a = MF_FMA(z2, -0.019176872294336067, p89);
    double p07 = MF_FMA(z4, MF_FMA(z2, p67, p45), MF_FMA(z2, p23, p01));
    double p = MF_FMA(z8, p8a, p07);
    double r = off + MF_FMA(x * z, p, x + off_lo);
    return copysign(r, y);
}

//---------------------------------- sin, cos -----------------------------------------------------

// pi in three parts: the first two have 32 significant bits, so k * part is exact for
// |k| < 2^21 and x - k pi is exact to ~1e-25 absolute for |x| <= MF_TRIG_MAX
#define MF_PI_1 3.1415926534682512
#define MF_PI_2 1.2154201012607932e-10
#define MF_PI_3 4.044532497591901e-21
// pi/2 as the nearest double and the rest
#define MF_PIO2_HI 1.5707963267948966
#define MF_PIO2_LO 6.123233995736766e-17
#define MF_SINCOS_MAX 1.5707963267948966 // |x| for mf_sincos_small (pi/2 rounded down)
#define MF_BOUNDED_MAX 5.0               // |x| for mf_sin_b, mf_cos_b

// sin r on |r| <= pi/2 (and 5e-4 beyond): r + r z S(z), z = r^2, S of degree 6 (error 8e-16
// relative)
MF_INLINE double mf_sin_reduced(double r) {
    double z = r * r, z2 = z * z, z4 = z2 * z2;
    double s01 = MF_FMA(0.008333333333325888, z, -0.1666666666666665);
    double s23 = MF_FMA(2.7557318051032607e-06, z, -0.00019841269836445087);
    double s45 = MF_FMA(1.605095625303443e-10, z, -2.5051972517732007e-08);
    double s6 = -7.407819375210881e-13;
    double s = MF_FMA(z4, MF_FMA(z2, s6, s45), MF_FMA(z2, s23, s01));
    return MF_FMA(r * z, s, r);
}

// sin x and cos x together for |x| <= pi/2, no reduction: cos x = sin(pi/2 - |x|) with
// pi/2 - |x| exact near the zero of cos (Sterbenz), so both are accurate relative to
// themselves, and cos x >= 0. For the slip angle, whose tangent the kernel uses as s / c.
MF_INLINE void mf_sincos_small_fast(double x, double* s, double* c) {
    *s = mf_sin_reduced(x);
    *c = mf_sin_reduced((MF_PIO2_HI - fabs(x)) + MF_PIO2_LO);
}

// k sin x for |x| <= MF_BOUNDED_MAX without reduction, for the Magic Formula's
// D sin(C atan(...)) whose argument is bounded by |C| pi/2: k x + (k x) z S(z), S of degree 11
// (error 5e-15 absolute, relative near 0); the factor k costs no step of the chain
MF_INLINE double mf_sin_b_scaled_fast(double x, double k) {
    double z = x * x, z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
    double s01 = MF_FMA(0.008333333333333326, z, -0.16666666666666666);
    double s23 = MF_FMA(2.7557319223896797e-06, z, -0.00019841269841268649);
    double s45 = MF_FMA(1.6059043758322778e-10, z, -2.5052108381999894e-08);
    double s67 = MF_FMA(2.811446420187198e-15, z, -7.647162595899782e-13);
    double s89 = MF_FMA(1.9543749105091652e-20, z, -8.219944506704066e-18);
    double s1011 = MF_FMA(5.203351382613348e-26, z, -3.7893725903806177e-23);
    double lo = MF_FMA(z4, MF_FMA(z2, s67, s45), MF_FMA(z2, s23, s01));
    double hi = MF_FMA(z2, s1011, s89);
    double s = MF_FMA(z8, hi, lo);
    double kx = k * x;
    return MF_FMA(kx * z, s, kx);
}
MF_INLINE double mf_sin_b_fast(double x) {
    return mf_sin_b_scaled_fast(x, 1.0);
}

// cos x for |x| <= MF_BOUNDED_MAX without reduction (the weighting functions
// cos(C atan(...))): 1 + z C(z), C of degree 11 (error 5e-15 absolute)
MF_INLINE double mf_cos_b_fast(double x) {
    double z = x * x, z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
    double c01 = MF_FMA(0.0416666666666665, z, -0.5);
    double c23 = MF_FMA(2.4801587301350027e-05, z, -0.0013888888888885715);
    double c45 = MF_FMA(2.0876756778741853e-09, z, -2.755731921481824e-07);
    double c67 = MF_FMA(4.779448452228625e-14, z, -1.1470742570815343e-11);
    double c89 = MF_FMA(4.102525903696851e-19, z, -1.561736474957882e-16);
    double c1011 = MF_FMA(1.2784700024950633e-24, z, -8.686188262258122e-22);
    double lo = MF_FMA(z4, MF_FMA(z2, c67, c45), MF_FMA(z2, c23, c01));
    double hi = MF_FMA(z2, c1011, c89);
    double c = MF_FMA(z8, hi, lo);
    return MF_FMA(z, c, 1.0);
}

// sin x = (-1)^k sin(x - k pi), k = round(x / pi)
MF_INLINE double mf_sin_fast(double x) {
    double kd = x * 0.3183098861837907 + MF_ROUND_MAGIC;
    double k = kd - MF_ROUND_MAGIC;
    double r = ((x - k * MF_PI_1) - k * MF_PI_2) - k * MF_PI_3;
    return mf_flip_odd(mf_sin_reduced(r), kd);
}

// cos x = (-1)^(k+1) sin(x - (k + 1/2) pi), k = round(x / pi - 1/2)
MF_INLINE double mf_cos_fast(double x) {
    double kd = (x * 0.3183098861837907 - 0.5) + MF_ROUND_MAGIC;
    double kh = (kd - MF_ROUND_MAGIC) + 0.5;
    double r = ((x - kh * MF_PI_1) - kh * MF_PI_2) - kh * MF_PI_3;
    return -mf_flip_odd(mf_sin_reduced(r), kd);
}

// r = x - k pi/2 with |r| <= pi/4 (k = round(2 x / pi), returned as kd = k + 1.5 * 2^52, whose
// low bits are k's), sin r and cos r by their own short polynomials (S, C of degree 5, fit
// errors 2e-17 and 1e-18)
MF_INLINE double mf_quarter_sincos(double x, double* sr, double* cr) {
    double kd = x * 0.6366197723675814 + MF_ROUND_MAGIC;
    double k = kd - MF_ROUND_MAGIC;
    double r = ((x - k * (0.5 * MF_PI_1)) - k * (0.5 * MF_PI_2)) - k * (0.5 * MF_PI_3);
    double z = r * r, z2 = z * z, z4 = z2 * z2;
    double s = (MF_FMA(0.008333333333330948, z, -0.16666666666666666)) +
               z2 * (MF_FMA(2.755731610255244e-06, z, -0.00019841269836758574)) +
               z4 * (MF_FMA(1.5918129294866608e-10, z, -2.5051131845003624e-08));
    double c = (MF_FMA(-0.0013888888888887398, z, 0.041666666666666664)) +
               z2 * (MF_FMA(-2.7557317271729793e-07, z, 2.480158729876569e-05)) +
               z4 * (MF_FMA(-1.1382632425521717e-11, z, 2.08761462684032e-09));
    *sr = MF_FMA(r * z, s, r);
    *cr = MF_FMA(z2, c, 1.0 - 0.5 * z);
    return kd;
}

// tan x = *n / *d with |n|, |d| <= 1 (the division left to the caller): tan x = sin r / cos r,
// or -cos r / sin r for odd k (mf_quarter_sincos)
MF_INLINE void mf_tan_nd_fast(double x, double* n, double* d) {
    double sr, cr;
    double kd = mf_quarter_sincos(x, &sr, &cr);
    double odd = mf_flip_odd(1.0, kd); // -1 for odd k: tan x = -cr / sr
    *n = mf_sel_gt(0.0, odd, -cr, sr);
    *d = mf_sel_gt(0.0, odd, sr, cr);
}

// sin x and cos x together to about an ulp for |x| <= MF_TRIG_MAX, for the simulation's angles
// (src/tire/mf_vmath.h; the kernel keeps mf_sin, mf_cos): sin r and cos r of
// mf_quarter_sincos, then the quadrant k mod 4 (the low bits of kd) swaps them and sets their
// signs with integer operations (no select on a comparison)
MF_INLINE void mf_sincos_precise_fast(double x, double* s, double* c) {
    double sr, cr;
    double kd = mf_quarter_sincos(x, &sr, &cr);
    uint64_t bs = mf_bits(sr), bc = mf_bits(cr);
    uint64_t q = mf_bits(kd);      // k mod 4 in its low bits
    uint64_t swap = 0u - (q & 1u); // odd k: sin x = +-cos r, cos x = +-sin r
    uint64_t s0 = (bc & swap) | (bs & ~swap), c0 = (bs & swap) | (bc & ~swap);
    *s = mf_from_bits(s0 ^ ((q >> 1) << 63));              // k = 2, 3 (mod 4): negative
    *c = mf_from_bits(c0 ^ (((q ^ (q >> 1)) & 1u) << 63)); // k = 1, 2 (mod 4): negative
}

// tan x as that quotient: one division
MF_INLINE double mf_tan_fast(double x) {
    double n, d;
    mf_tan_nd_fast(x, &n, &d);
    return n / d;
}

//---------------------------------- exp, log, pow ------------------------------------------------

// ln 2 in two parts, the first of 32 bits (k * part exact for |k| < 2^21)
#define MF_LN2_1 0.6931471806019545
#define MF_LN2_2 -4.2009150726810846e-11

// exp x = 2^k exp(r), k = round(x / ln 2), |r| <= ln2 / 2; exp r = 1 + r + r^2 E(r), E of
// degree 10 (fit error 1e-18 relative); 2^k is built in the exponent field
MF_INLINE double mf_exp_fast(double x) {
    double kd = x * 1.4426950408889634 + MF_ROUND_MAGIC;
    uint64_t k = mf_bits(kd);
    kd -= MF_ROUND_MAGIC;
    double r = (x - kd * MF_LN2_1) - kd * MF_LN2_2;
    double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
    double e01 = MF_FMA(0.1666666666666667, r, 0.5);
    double e23 = MF_FMA(0.008333333333326141, r, 0.04166666666666667);
    double e45 = MF_FMA(0.00019841269874800493, r, 0.0013888888888883752);
    double e67 = MF_FMA(2.7557255425746435e-06, r, 2.4801587325533363e-05);
    double e89 = MF_FMA(2.510520637395701e-08, r, 2.7557273661348637e-07);
    double e10 = 2.0914679376583935e-09;
    double e =
        MF_FMA(r8, MF_FMA(r2, e10, e89), MF_FMA(r4, MF_FMA(r2, e67, e45), MF_FMA(r2, e23, e01)));
    double er = 1.0 + MF_FMA(r2, e, r);
    // the low 12 bits of k + 1023 are the biased exponent of 2^k (|k| <= 1022 here)
    double scale = mf_from_bits((k + 1023u) << 52);
    return er * scale;
}

// log x = e ln 2 + log m, x = 2^e m, m in [sqrt(1/2), sqrt(2)); log m = 2 atanh(s) =
// 2 s + s z L(z), s = (m - 1)/(m + 1), z = s^2 <= 0.0295, L of degree 6 (fit error 3e-16,
// 5e-18 relative to log m). Normal positive finite x only.
MF_INLINE double mf_log_fast(double x) {
    uint64_t u = mf_bits(x);
    uint64_t eb = u >> 52; // biased exponent (x > 0)
    double m = mf_from_bits((u & 0x000fffffffffffffu) | 0x3ff0000000000000u);
    double mh = 0.5 * m;
    double big = mf_sel_gt(m, 1.4142135623730951, 1.0, 0.0);
    m = mf_sel_gt(m, 1.4142135623730951, mh, m);
    // e as a double without an integer conversion: 2^52 + eb, minus 2^52 and the bias
    double ed = (mf_from_bits(eb | 0x4330000000000000u) - 4503599627370496.0) - 1023.0;
    ed = ed + big;
    double f = m - 1.0; // exact (Sterbenz)
    double s = f / (2.0 + f);
    double z = s * s, z2 = z * z, z4 = z2 * z2;
    double l =
        (MF_FMA(0.39999999999899505, z, 0.666666666666667)) +
        z2 * (MF_FMA(0.2222221113479508, z, 0.28571428625975487)) +
        z4 * ((MF_FMA(0.15331721600556042, z, 0.18182889125261723)) + z2 * 0.14616449685043406);
    double lm = MF_FMA(s * z, l, 2.0 * s);
    return ed * MF_LN2_1 + (lm + ed * MF_LN2_2);
}

//---------------------------------- guarded forms used by the kernel -----------------------------

// Each takes a flag: in the batch (MF_VECTOR) an argument outside the fast domain sets it to
// 1 and the point is evaluated again by the scalar kernel; the scalar kernel falls back to
// libm instead (a branch that is never taken for physical inputs).
#ifdef MF_VECTOR
#define MF_GUARDED(ok, fast, slow, bad) ((*(bad) = (ok) ? *(bad) : 1.0), (fast))
#else
#define MF_GUARDED(ok, fast, slow, bad) ((void)(bad), __builtin_expect((ok), 1) ? (fast) : (slow))
#endif

MF_INLINE double mf_sin(double x, double* bad) {
    return MF_GUARDED(fabs(x) <= MF_TRIG_MAX, mf_sin_fast(x), sin(x), bad);
}
MF_INLINE double mf_cos(double x, double* bad) {
    return MF_GUARDED(fabs(x) <= MF_TRIG_MAX, mf_cos_fast(x), cos(x), bad);
}
// sin and cos for |x| <= pi/2 (the slip angle); beyond, libm (scalar) or a marked point
MF_INLINE void mf_sincos_small(double x, double* s, double* c, double* bad) {
#ifdef MF_VECTOR
    *bad = fabs(x) <= MF_SINCOS_MAX ? *bad : 1.0;
    mf_sincos_small_fast(x, s, c);
#else
    (void)bad;
    if (__builtin_expect(fabs(x) <= MF_SINCOS_MAX, 1)) {
        mf_sincos_small_fast(x, s, c);
    } else {
        *s = sin(x);
        *c = cos(x);
    }
#endif
}
MF_INLINE double mf_sin_b(double x, double* bad) {
    return MF_GUARDED(fabs(x) <= MF_BOUNDED_MAX, mf_sin_b_fast(x), sin(x), bad);
}
MF_INLINE double mf_sin_b_scaled(double x, double k, double* bad) {
    return MF_GUARDED(fabs(x) <= MF_BOUNDED_MAX, mf_sin_b_scaled_fast(x, k), k * sin(x), bad);
}
MF_INLINE double mf_cos_b(double x, double* bad) {
    return MF_GUARDED(fabs(x) <= MF_BOUNDED_MAX, mf_cos_b_fast(x), cos(x), bad);
}
// sin x for |x| <= pi/2 (the camber angle) without reduction
MF_INLINE double mf_sin_small(double x, double* bad) {
    return MF_GUARDED(fabs(x) <= MF_SINCOS_MAX, mf_sin_reduced(x), sin(x), bad);
}
// tan x = *n / *d; beyond MF_TRIG_MAX, libm's tan and 1
MF_INLINE void mf_tan_nd(double x, double* n, double* d, double* bad) {
#ifdef MF_VECTOR
    *bad = fabs(x) <= MF_TRIG_MAX ? *bad : 1.0;
    mf_tan_nd_fast(x, n, d);
#else
    (void)bad;
    if (__builtin_expect(fabs(x) <= MF_TRIG_MAX, 1)) {
        mf_tan_nd_fast(x, n, d);
    } else {
        *n = tan(x);
        *d = 1.0;
    }
#endif
}
MF_INLINE double mf_tan(double x, double* bad) {
    return MF_GUARDED(fabs(x) <= MF_TRIG_MAX, mf_tan_fast(x), tan(x), bad);
}
MF_INLINE double mf_exp(double x, double* bad) {
    return MF_GUARDED(fabs(x) <= MF_EXP_MAX, mf_exp_fast(x), exp(x), bad);
}
// x^y for x > 0 (x = 0, subnormal, infinite or negative x go to libm's pow)
MF_INLINE double mf_pow(double x, double y, double* bad) {
    double xs = x >= 2.2250738585072014e-308 ? x : 1.0; // also NaN
    xs = xs <= 1.7976931348623157e308 ? xs : 1.0;
    double t = y * mf_log_fast(xs);
    t = xs == x ? t : 1e300; // x outside the domain fails the test below
    return MF_GUARDED(fabs(t) <= MF_EXP_MAX, mf_exp_fast(t), pow(x, y), bad);
}
// x^y u^v for x > 0 and u a positive normal double, as exp(y log x + v log u) (one
// exponential); outside the domain, libm's pow twice
MF_INLINE double mf_pow2(double x, double y, double u, double v, double* bad) {
    double xs = x >= 2.2250738585072014e-308 ? x : 1.0; // also NaN
    xs = xs <= 1.7976931348623157e308 ? xs : 1.0;
    double t = y * mf_log_fast(xs) + v * mf_log_fast(u);
    t = xs == x ? t : 1e300; // x outside the domain fails the test below
    return MF_GUARDED(fabs(t) <= MF_EXP_MAX, mf_exp_fast(t), pow(x, y) * pow(u, v), bad);
}

#endif

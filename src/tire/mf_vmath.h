// Internal: the Magic Formula kernel's own sine, cosine and arctangent (mf_math.h) on short
// arrays, for the simulation's per-evaluation trigonometry (the body's three angles, the
// wheels' steer, the axles' compliance steer, the slip angles): one call runs the polynomials
// over 4 values at once in one vector register (AVX-512VL or AVX2 with FMA; SSE2 otherwise)
// instead of a libm call per value. Accuracy (tests/unit/test_tire_vmath.c, against glibc on
// random inputs): sin and cos within 2 ulp where |value| >= 1e-3 (2.2e-19 absolute nearer
// their zeros) for |x| <= MF_TRIG_MAX = 1e6, beyond it libm's values; atan within 2 ulp (the
// test's bound 4) for every double. The same bits on every instruction-set level (explicit
// fused multiply-adds) and for every position in the array.
#ifndef CH_TIRE_MF_VMATH_H
#define CH_TIRE_MF_VMATH_H

// s[i] = sin x[i], c[i] = cos x[i] for i < n (n >= 0; x, s, c must not overlap)
void ch_vm_sincos(int n, const double* x, double* s, double* c);
// y[i] = atan x[i] for i < n (x and y may be the same array)
void ch_vm_atan(int n, const double* x, double* y);

#endif

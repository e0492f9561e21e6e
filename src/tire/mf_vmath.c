// The kernel's sine, cosine and arctangent on short arrays (mf_vmath.h). Blocks of 4 values: a constant
// trip count, so that each clone's loop is one vector of 4 doubles with no remainder (as the
// tire's small batches, mf_batch.c); the last block padded with zeros. Compiled, like
// mf_batch.c, without errno semantics and trapping math (no -ffast-math: IEEE semantics and
// the order of operations are kept).
#if !defined(__clang__)
#pragma GCC optimize("no-math-errno", "no-trapping-math", "tree-loop-vectorize",                   \
                     "vect-cost-model=dynamic")
#endif

#include <math.h>

#define MF_VECTOR 1
#include "tire/mf_vmath.h"
#include "tire/tire_internal.h"

#define VM_W 4

// the argument reduction by pi is exact up to MF_TRIG_MAX; the caller redoes larger ones
CH_CLONES void ch_vm_sincos4(const double* restrict x, double* restrict s, double* restrict c);
CH_CLONES void ch_vm_sincos4(const double* restrict x, double* restrict s, double* restrict c) {
    for (int i = 0; i < VM_W; i++) {
        mf_sincos_precise_fast(x[i], &s[i], &c[i]);
    }
}

void ch_vm_sincos(int n, const double* x, double* s, double* c) {
    for (int i0 = 0; i0 < n; i0 += VM_W) {
        int m = n - i0 < VM_W ? n - i0 : VM_W;
        double xb[VM_W] = {0}, sb[VM_W], cb[VM_W];
        for (int j = 0; j < m; j++) xb[j] = x[i0 + j];
        ch_vm_sincos4(xb, sb, cb);
        for (int j = 0; j < m; j++) {
            double v = xb[j];
            int ok = fabs(v) <= MF_TRIG_MAX;
            s[i0 + j] = ok ? sb[j] : sin(v);
            c[i0 + j] = ok ? cb[j] : cos(v);
        }
    }
}

CH_CLONES void ch_vm_atan4(const double* restrict x, double* restrict y);
CH_CLONES void ch_vm_atan4(const double* restrict x, double* restrict y) {
    for (int i = 0; i < VM_W; i++) y[i] = mf_atan_precise(x[i]);
}

void ch_vm_atan(int n, const double* x, double* y) {
    for (int i0 = 0; i0 < n; i0 += VM_W) {
        int m = n - i0 < VM_W ? n - i0 : VM_W;
        double xb[VM_W] = {0}, yb[VM_W];
        for (int j = 0; j < m; j++) xb[j] = x[i0 + j];
        ch_vm_atan4(xb, yb);
        for (int j = 0; j < m; j++) y[i0 + j] = yb[j];
    }
}

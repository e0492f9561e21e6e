// The pure lateral force at a prepared load: the kernel's Fy0 (Pacejka 2012, 4.E19 - 4.E30)
// split where the slip angle enters. ch_tire_fy_load_prepare runs the load-, pressure- and
// camber-dependent part of mf_kernel_pre once (the stiffness shape's arctangent and sine,
// sin(gamma), the coefficient polynomials); ch_tire_fy_at_load runs the rest (the slip angle's
// sine and cosine, the curve) with the same inline functions, hence the same bits as
// ch_tire_eval_fy_pure. What the fast path does not cover (the book's kinds, the low-speed
// model, friction decay, non-finite inputs) is handed to ch_tire_eval_fy_pure.
#include <float.h>
#include <math.h>
#include <string.h>

#include "tire/tire_internal.h"

// the terms of mf_fy0_load that Fy0 uses, kept in ch_tire_fy_load under the same names
#define FY_LOAD_TERMS(X)                                                                           \
    X(kya) X(kya_p) X(shy_a) X(shy_b) X(ey0) X(ey_a) X(ey_b) X(qy) X(cy) X(dy) X(svy)

CH_CLONES void ch_tire_fy_load_prepare(const ch_tire* t, const ch_tire_input* in,
                                       ch_tire_fy_load* s) {
    memset(s, 0, sizeof *s);
    s->tire = in ? t : NULL; // nothing to prepare: every call gives 0
    if (!in)
        return;
    s->in = *in;
    if (!t || !ch_tire_is_mf(t->kind) || !isfinite(in->fz) || !isfinite(in->gamma) ||
        !isfinite(in->p) || !isfinite(in->kappa))
        return;
    mf_consts c0;
    ch_mf_consts_init(t, in->ignore_limits, &c0);
    const mf_consts* c = &c0;
    if (c->decay)
        return; // the friction decay depends on the slip speed: every point is general
    // mf_point_prepare and mf_kernel_pre as the fast scalar path runs them (rs = 1)
    mf_point q = mf_point_prepare(c, in->fz, 0.0, 0.0, in->gamma, HUGE_VAL, in->p, 0);
    double bad = 0.0;
    mf_load_in li = mf_load_inputs(c, &q, &bad);
    double lmuy = MFP(LMUY);
    mf_fy0_load l = mf_lateral_load(c, q.fz, li.dfz, li.dpi, li.fz0p, li.gamma_s, li.shape, q.rs,
                                    lmuy, lmuy, c->is52);
    s->fast = 1;
    s->is52 = c->is52;
    s->vxlow = c->vxlow;
    s->alpha_lo = c->sat_alp_lo;
    s->alpha_hi = c->sat_alp_hi;
#define FY_TERM_STORE(f) s->f = l.f;
    FY_LOAD_TERMS(FY_TERM_STORE)
#undef FY_TERM_STORE
}

// the slip part of the fast scalar path (mf_point_prepare's clamp of alpha, mf_kernel_pre's
// sine and cosine, mf_lateral_slip, mf_lateral_fy0)
MF_INLINE double fy_at_load(const ch_tire_fy_load* s, double alpha, double vx, int is52) {
    double bad = 0.0;
    alpha = mf_clamp(alpha, s->alpha_lo, s->alpha_hi);
    double sa, ca;
    mf_sincos_small(alpha, &sa, &ca, &bad);
    double sn = sa * mf_sign(vx);
    mf_fy0_load l;
#define FY_TERM_LOAD(f) l.f = s->f;
    FY_LOAD_TERMS(FY_TERM_LOAD)
#undef FY_TERM_LOAD
    l.muy = l.shy = l.by = 0.0; // not used by Fy0
    mf_fy0 ly = mf_lateral_slip(&l, sn, ca, is52);
    return mf_lateral_fy0(&ly, vx, &bad);
}

CH_CLONES double ch_tire_fy_at_load(const ch_tire_fy_load* s, double alpha, double vx) {
    double avx = fabs(vx);
    // one branch for everything the fast path leaves out (not taken in a sweep)
    if (!((s->fast != 0) & (avx > s->vxlow) & (avx <= DBL_MAX) & (fabs(alpha) <= DBL_MAX))) {
        ch_tire_input q = s->in;
        q.alpha = alpha;
        q.vx = vx;
        return ch_tire_eval_fy_pure(s->tire, &q);
    }
    return s->is52 ? fy_at_load(s, alpha, vx, 1) : fy_at_load(s, alpha, vx, 0);
}

// Magic Formula 5.2 / 6.1 / 6.2: the parameter table, the constants of one tire and the
// scalar evaluation with the effective rolling radius and the loaded radius.
#include <ctype.h>
#include <math.h>
#include <string.h>
#include <strings.h>

#include "tire/tire_internal.h"

const char* const ch_mf_param_names[MF_PARAM_COUNT] = {
#define CH_MF_NAME(name, dim, def) #name,
    CH_MF_PARAM_LIST(CH_MF_NAME)
#undef CH_MF_NAME
};

const ch_dim ch_mf_param_dims[MF_PARAM_COUNT] = {
#define CH_MF_DIM(name, dim, def) dim,
    CH_MF_PARAM_LIST(CH_MF_DIM)
#undef CH_MF_DIM
};

const double ch_mf_param_defaults[MF_PARAM_COUNT] = {
#define CH_MF_DEF(name, dim, def) def,
    CH_MF_PARAM_LIST(CH_MF_DEF)
#undef CH_MF_DEF
};

_Static_assert(MF_PARAM_COUNT <= CH_TIRE_MF_CAPACITY, "CH_TIRE_MF_CAPACITY too small");

int ch_mf_param_index(const char* name) {
    if (!name)
        return -1;
    for (int i = 0; i < MF_PARAM_COUNT; i++)
        if (strcasecmp(name, ch_mf_param_names[i]) == 0)
            return i;
    return -1;
}

void ch_mf_defaults(ch_tire_mf* mf, ch_tire_kind kind) {
    memset(mf, 0, sizeof *mf);
    for (int i = 0; i < MF_PARAM_COUNT; i++)
        mf->p[i] = ch_mf_param_defaults[i];
    mf->p[MF_FITTYP] = kind == CH_TIRE_MF52 ? 6 : (kind == CH_TIRE_MF61 ? 61 : 62);
}

static double given_or(const ch_tire_mf* mf, int i, double absent) {
    return ch_mf_given(mf, i) ? mf->p[i] : absent;
}

// inlined into the scalar entry points, where what an evaluation does not use is dropped
MF_INLINE void mf_consts_fill(const ch_tire* t, int ignore_limits, mf_consts* c) {
    const ch_tire_mf* mf = &t->m.mf;
    c->p = mf->p;
    // SIGN_CONVENTION 1: the peak factor carries the sign of the force (the book's print)
    c->sgn_dy = t->sign_convention == 1 ? -1.0 : 1.0;
    c->vxlow = mf->p[MF_VXLOW] > 0.0 ? mf->p[MF_VXLOW] : 1.0;
    double infl = mf->p[MF_INFLPRES];
    c->p_default = infl > 0.0 ? infl : mf->p[MF_NOMPRES];
    c->alp_lo = given_or(mf, MF_ALPMIN, -HUGE_VAL);
    c->alp_hi = given_or(mf, MF_ALPMAX, HUGE_VAL);
    c->cam_lo = given_or(mf, MF_CAMMIN, -HUGE_VAL);
    c->cam_hi = given_or(mf, MF_CAMMAX, HUGE_VAL);
    c->kpu_lo = given_or(mf, MF_KPUMIN, -HUGE_VAL);
    c->kpu_hi = given_or(mf, MF_KPUMAX, HUGE_VAL);
    c->fz_max = given_or(mf, MF_FZMAX, HUGE_VAL);
    c->fz_min = given_or(mf, MF_FZMIN, 0.0);
    c->fz_min = c->fz_min > 0.0 ? c->fz_min : 0.0;
    c->fz_cap = MF_FZ_CAP * mf->p[MF_FNOMIN];
    c->pres_lo = given_or(mf, MF_PRESMIN, -HUGE_VAL);
    c->pres_hi = given_or(mf, MF_PRESMAX, HUGE_VAL);
    // saturation (MFeval useMode 1xx) or none (2xx: evaluated as given, flags still set)
    int sat = !ignore_limits;
    c->sat_alp_lo = sat ? c->alp_lo : -HUGE_VAL;
    c->sat_alp_hi = sat ? c->alp_hi : HUGE_VAL;
    c->sat_cam_lo = sat ? c->cam_lo : -HUGE_VAL;
    c->sat_cam_hi = sat ? c->cam_hi : HUGE_VAL;
    c->sat_kpu_lo = sat ? c->kpu_lo : -HUGE_VAL;
    c->sat_kpu_hi = sat ? c->kpu_hi : HUGE_VAL;
    c->sat_fz_max = sat ? c->fz_max : HUGE_VAL;
    c->sat_fz_min = sat ? c->fz_min : 0.0;
    c->sat_pres_lo = sat ? c->pres_lo : -HUGE_VAL;
    c->sat_pres_hi = sat ? c->pres_hi : HUGE_VAL;
    c->is52 = t->kind == CH_TIRE_MF52;
    double pi0 = mf->p[MF_NOMPRES];
    c->inv_pi0 = (!c->is52 && pi0 > 0.0) ? 1.0 / pi0 : 0.0;
    c->my_p_scale = pi0 > 0.0 ? 1.0 / pi0 : 0.0;
    c->my_p_offset = pi0 > 0.0 ? 0.0 : 1.0;
    c->inv_fz0p = 1.0 / (mf->p[MF_LFZO] * mf->p[MF_FNOMIN]);
    c->inv_fz0 = 1.0 / mf->p[MF_FNOMIN];
    c->inv_v0 = 1.0 / mf->p[MF_LONGVL];
    c->inv_fz_min = 1.0 / c->fz_min;
    c->decay = mf->p[MF_LMUV] != 0.0;
}

void ch_mf_consts_init(const ch_tire* t, int ignore_limits, mf_consts* c) {
    mf_consts_fill(t, ignore_limits, c);
}

// Effective rolling radius and loaded radius (Besselink, Schmeitz & Pacejka 2010, eqs. 1, 4,
// 5, 7; Pacejka 2012 eq. A3.3), as MFeval computes them when the wheel speed is not an input:
// omega from Vx (1 + kappa) / Re, iterated to 1e-9 m. The 6.1 loaded-radius form is used for
// 6.2 as well (6.2's camber terms are left out).
// inlined into the cloned evaluation, so that its fused multiply-adds are instructions there
MF_INLINE void mf_radii(const mf_consts* c, const mf_result* r, double vx, ch_tire_output* out) {
    const double* p = c->p;
    double r0 = p[MF_UNLOADED_RADIUS], fz0 = p[MF_FNOMIN], v0 = p[MF_LONGVL];
    double cz0 = p[MF_VERTICAL_STIFFNESS];
    out->loaded_radius = 0.0;
    out->effective_radius = 0.0;
    if (!(cz0 > 0.0) || !(r0 > 0.0) || !(fz0 > 0.0) || !(v0 > 0.0))
        return;
    double cz = cz0 * (1.0 + p[MF_PFZ1] * r->dpi);
    if (!(cz > 0.0))
        return;
    double fzr = r->ufz / fz0;
    double defl = (fz0 / cz) * (p[MF_DREFF] * mf_atan(p[MF_BREFF] * fzr) + p[MF_FREFF] * fzr);
    double re = r0 * 0.965, re_old = r0, omega = 0.0, romega = r0 * p[MF_Q_RE0];
    for (int it = 0; it < 30 && fabs(re_old - re) > 1e-9; it++) {
        re_old = re;
        omega = (r->ukappa * vx + vx) / re;
        double w = omega * r0 / v0;
        romega = r0 * (p[MF_Q_RE0] + p[MF_Q_V1] * w * w);
        re = romega - defl;
    }
    out->effective_radius = re;
    // loaded radius: solve Fz = (Q_FZ2 (rho/R0)^2 + Q_FZ1 rho/R0) (1 + speed - Fx - Fy terms) Fz0
    double q2 = p[MF_Q_FZ2];
    double q1sq = (cz0 * r0 / fz0) * (cz0 * r0 / fz0) - 4.0 * q2;
    if (q1sq < 0.0)
        return;
    double q1 = sqrt(q1sq);
    double fxe = p[MF_Q_FCX] * out->fx / fz0, fye = p[MF_Q_FCY] * out->fy / fz0;
    double ext = (1.0 + p[MF_Q_V2] * (r0 / v0) * fabs(omega) - fxe * fxe - fye * fye) *
                 (1.0 + p[MF_PFZ1] * r->dpi) * fz0;
    double fz_m = out->fz < c->fz_min ? c->fz_min : out->fz;
    if (!(ext > 0.0))
        return;
    double cc = -fz_m / ext, x;
    if (q2 != 0.0) {
        double disc = q1 * q1 - 4.0 * q2 * cc;
        x = disc >= 0.0 ? (-q1 + sqrt(disc)) / (2.0 * q2) : 0.0;
    } else {
        x = q1 > 0.0 ? -cc / q1 : 0.0;
    }
    double rho = x * r0 > 0.0 ? x * r0 : 0.0;
    double rl = romega - rho;
    out->loaded_radius = rl > 0.0 ? rl : 0.0;
}


// One point with the scalar kernel, in one of its compile-time variants: the fast one (speed
// above VXLOW, LMUV = 0) or the general one, for MF 5.2 or 6.x; out_set is one of MF_OUT_*.
MF_INLINE void mf_eval_point(const mf_consts* c, double fz, double kappa, double alpha,
                             double gamma, double vx, double p, int out_set, mf_result* r) {
    int general = !(fabs(vx) > c->vxlow) || c->decay;
    mf_point q = general ? mf_point_prepare(c, fz, kappa, alpha, gamma, vx, p, 1)
                         : mf_point_prepare(c, fz, kappa, alpha, gamma, vx, p, 0);
    if (c->is52) {
        if (general)
            mf_kernel(c, &q, out_set, 1, 1, r);
        else
            mf_kernel(c, &q, out_set, 1, 0, r);
    } else {
        if (general)
            mf_kernel(c, &q, out_set, 0, 1, r);
        else
            mf_kernel(c, &q, out_set, 0, 0, r);
    }
    r->ufz = q.ufz;
    r->ukappa = q.ukappa;
}

// also the batch's path for points it cannot vectorise
CH_CLONES void ch_mf_eval_point(const mf_consts* c, double fz, double kappa, double alpha,
                                double gamma, double vx, double p, int pure_fy_only, mf_result* r) {
    if (pure_fy_only)
        mf_eval_point(c, fz, kappa, alpha, gamma, vx, p, MF_OUT_FY_PURE, r);
    else
        mf_eval_point(c, fz, kappa, alpha, gamma, vx, p, MF_OUT_ALL, r);
}

CH_CLONES void ch_mf_eval(const ch_tire* t, const ch_tire_input* in, ch_tire_output* out) {
    mf_consts c;
    mf_consts_fill(t, in->ignore_limits, &c);
    mf_result r;
    mf_eval_point(&c, in->fz, in->kappa, in->alpha, in->gamma, in->vx, in->p, MF_OUT_ALL, &r);
    out->fx = r.fx;
    out->fy = r.fy;
    out->fz = r.fz;
    out->mx = r.mx;
    out->my = r.my;
    out->mz = r.mz;
    out->flags = r.flags;
    out->mu_x = fabs(r.mux);
    out->mu_y = fabs(r.muy);
    out->pneumatic_trail = r.t;
    mf_radii(&c, &r, in->vx, out);
}

// pure lateral force: everything inlined, so that only what Fy0 needs is computed (no flags,
// no other limits)
CH_CLONES double ch_mf_eval_fy_pure(const ch_tire* t, const ch_tire_input* in) {
    mf_consts c;
    mf_consts_fill(t, in->ignore_limits, &c);
    mf_result r;
    mf_eval_point(&c, in->fz, 0.0, in->alpha, in->gamma, in->vx, in->p, MF_OUT_FY_PURE, &r);
    return r.fy;
}

// Fx, Fy, Mz of the combined-slip evaluation, without the moments Mx, My and the radii (the
// same operations as ch_mf_eval up to Mz, hence the same bits)
CH_CLONES void ch_mf_eval_forces(const ch_tire* t, const ch_tire_input* in, ch_tire_forces* out) {
    mf_consts c;
    mf_consts_fill(t, in->ignore_limits, &c);
    mf_result r;
    mf_eval_point(&c, in->fz, in->kappa, in->alpha, in->gamma, in->vx, in->p, MF_OUT_FORCES, &r);
    out->fx = r.fx;
    out->fy = r.fy;
    out->mz = r.mz;
    out->flags = r.flags;
}

void ch_mf_stiffness(const ch_tire* t, double fz, double vx, double* kxk, double* kya, double* dfz,
                     double* dpi) {
    mf_consts c;
    ch_mf_consts_init(t, 0, &c);
    mf_result r;
    ch_mf_eval_point(&c, fz, 0.0, 0.0, 0.0, vx, 0.0, 0, &r);
    double fz0p = t->m.mf.p[MF_LFZO] * t->m.mf.p[MF_FNOMIN];
    *kxk = r.kxk;
    *kya = r.kya;
    *dfz = (r.fz - fz0p) / fz0p;
    *dpi = r.dpi;
}

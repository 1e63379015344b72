/*
 * osf_table_fixed.c - fixed kind: the kind-specific part of osf_table_load (osf_table.c
 * does the image checks). Every binary64 field is decoded to its Q (correctly rounded)
 * and range-checked against the limits of the range table (osf_fixed.h); the kernel
 * constants are derived in load-time wide values (osf_fxw) straight from the image's
 * binary64 patterns and rounded once to their Q.
 */
#include "osf_fixed.h"

#if defined(OSF_NUMERIC_FIXED)

#define H_F64_COUNT 13u

/* Limits of a field, Q40 (osf_fixed.h); which lower limits are open is a bit mask. */
typedef struct {
    int64_t lo;
    int64_t hi;
} fx_range;

/* Header fields, in osf_field order from OSF_FIELD_G. */
static const fx_range header_range[H_F64_COUNT] = {
    {OSF_FX_P_G_MIN, OSF_FX_P_G_MAX},
    {OSF_FX_P_MASS_MIN, OSF_FX_P_MASS_MAX},
    {OSF_FX_P_INV_MASS_MIN, OSF_FX_P_ONE},
    {0, OSF_FX_P_R_M_MAX},                       /* rm_cutoff (open) */
    {0, OSF_FX_P_ONE},                           /* rm_ext_lo factor (open) */
    {OSF_FX_P_ONE, OSF_FX_P_RM_EXT_HI_MAX},      /* rm_ext_hi factor */
    {OSF_FX_P_Z_HARD_MIN, 0},                    /* z_fit_min */
    {0, OSF_FX_P_Z_HARD_MAX},                    /* z_fit_max (open) */
    {OSF_FX_P_V_I_MIN, OSF_FX_P_V_I_MAX},
    {OSF_FX_P_V_I_MIN, OSF_FX_P_V_I_MAX},
    {OSF_FX_P_RHO_MIN, OSF_FX_P_RHO_MAX},
    {OSF_FX_P_RHO_MIN, OSF_FX_P_RHO_MAX},
    {0, OSF_FX_P_GAMMA_MAX},
};
#define HEADER_OPEN 0x0098u /* bits 3, 4, 7: rm_cutoff, rm_ext_lo, z_fit_max */

/* Profile fields, in osf_field order from OSF_FIELD_H. */
static const fx_range profile_range[OSF_IMAGE_PROFILE_F64] = {
    {OSF_FX_P_H_MIN, OSF_FX_P_H_MAX},
    {OSF_FX_P_D_REF_MIN, OSF_FX_P_D_REF_MAX},
    {OSF_FX_P_S_MIN, OSF_FX_P_S_MAX},
    {OSF_FX_P_N_FILL_MIN, OSF_FX_P_N_FILL_MAX},
    {OSF_FX_P_I_MIN, OSF_FX_P_I_MAX},
    {OSF_FX_P_C_Z_MIN, OSF_FX_P_C_Z_MAX},
    {0, OSF_FX_P_S_MAX},                         /* s_fb */
    {0, OSF_FX_P_I_MAX},                         /* i_fb */
    {0, OSF_FX_P_R_M_MAX},                       /* r_m_test (open) */
    {OSF_FX_P_V_I_MIN, OSF_FX_P_V_I_MAX},        /* v_i_test */
    {0, OSF_FX_P_C_K_MAX},                       /* c_k_test (open) */
    {0, OSF_FX_P_ONE},                           /* cos_gamma_test */
    {0, OSF_FX_P_S_MAX},                         /* sqrt_s (open) */
    {0, OSF_FX_P_S_1P5_MAX},                     /* s_1p5 (open) */
    {OSF_FX_P_CK_PRE_MIN, OSF_FX_P_C_K_MAX},     /* ck_prefactor */
    {0, OSF_FX_P_HN_MAX},                        /* hn (open) */
};
#define PROFILE_OPEN 0xB500u /* bits 8, 10, 12, 13, 15: r_m_test, c_k_test, sqrt_s, s_1p5, hn */

/* The osf_field of each binary64 field, in image order (for the diagnosis). */
static const osf_field header_field[H_F64_COUNT] = {
    OSF_FIELD_G,         OSF_FIELD_MASS,      OSF_FIELD_INV_MASS, OSF_FIELD_RM_CUTOFF,
    OSF_FIELD_RM_EXT_LO, OSF_FIELD_RM_EXT_HI, OSF_FIELD_Z_FIT_MIN, OSF_FIELD_Z_FIT_MAX,
    OSF_FIELD_V_I_MIN,   OSF_FIELD_V_I_MAX,   OSF_FIELD_RHO_MIN,  OSF_FIELD_RHO_MAX,
    OSF_FIELD_GAMMA_MAX,
};
static const osf_field profile_field[OSF_IMAGE_PROFILE_F64] = {
    OSF_FIELD_H,        OSF_FIELD_D_REF,     OSF_FIELD_S,          OSF_FIELD_N_FILL,
    OSF_FIELD_I_CHUTE,  OSF_FIELD_C_Z,       OSF_FIELD_S_FB,       OSF_FIELD_I_FB,
    OSF_FIELD_R_M_TEST, OSF_FIELD_V_I_TEST,  OSF_FIELD_C_K_TEST,   OSF_FIELD_COS_GAMMA_TEST,
    OSF_FIELD_SQRT_S,   OSF_FIELD_S_1P5,     OSF_FIELD_CK_PREFACTOR, OSF_FIELD_HN,
};

/* Decode field i of a block to Q40 and range-check it there. */
static osf_status field(const uint8_t *f64, uint32_t i, const fx_range *r, uint32_t open,
                        int64_t *out)
{
    int64_t v = 0;
    bool ok;
    osf_fxd d = osf__fx_decode(osf__rd_u64(f64 + 8u * i), OSF_Q_PARAM, &v);
    if (d == OSF_FXD_NOT_FINITE) {
        return OSF_E_FIELD_NOT_FINITE;
    }
    if (d != OSF_FXD_OK) {
        return OSF_E_FIELD_RANGE;
    }
    ok = ((open >> i) & 1u) != 0u ? (v > r->lo) : (v >= r->lo);
    if (!ok || v > r->hi) {
        return OSF_E_FIELD_RANGE;
    }
    *out = v;
    return OSF_OK;
}

/* An envelope field (already range-checked in Q40) decoded again, straight to its Q. */
static int32_t field_q(const uint8_t *f64, uint32_t i, uint32_t q)
{
    int64_t v = 0;
    (void)osf__fx_decode(osf__rd_u64(f64 + 8u * i), q, &v); /* finite, <= 400 x 2^22 */
    return (int32_t)v;
}

/* A precomputed field agrees with its value from the sources: |a - b| <= |b| 2^-30. */
static bool close_rel(const osf_fxw *a, const osf_fxw *b)
{
    osf_fxw d;
    osf_fxw lim = *b;
    osf__fxw_sub(&d, a, b);
    d.neg = 0u;
    lim.neg = 0u;
    osf__fxw_scale2(&lim, -OSF_FX_RTOL_LOG2);
    return osf__fxw_cmp(&d, &lim) <= 0;
}

/* a > bound / 2^q */
static bool above(const osf_fxw *a, int64_t bound, uint32_t q)
{
    osf_fxw b;
    osf__fxw_q(&b, bound, q);
    return osf__fxw_cmp(a, &b) > 0;
}

/* round(a 2^q) (ties to even) for a value the caller has bounded below 2^31 / 2^q in
 * magnitude (range table), so the int32 holds it. */
static int32_t narrow(const osf_fxw *a, uint32_t q)
{
    int64_t v = 0;
    (void)osf__fxw_to_q(a, q, &v); /* fits: bounded by the caller */
    return (int32_t)v;
}

osf_status osf__load_header_fields(const uint8_t *f64, osf_table *t, osf_field *bad)
{
    /* where the 8 parameters go (Q40); the 5 envelope fields get their own Q below */
    osf_param *const dst[8] = {&t->g,     &t->mass,  &t->inv_mass,  &t->rm_cutoff,
                               &t->rm_lo, &t->rm_hi, &t->z_fit_min, &t->z_fit_max};
    int64_t v = 0;
    uint32_t i;

    for (i = 0u; i < H_F64_COUNT; i++) {
        osf_status st = field(f64, i, &header_range[i], HEADER_OPEN, &v);
        if (st != OSF_OK) {
            *bad = header_field[i];
            return st;
        }
        if (i < 8u) {
            *dst[i] = v; /* rm_lo, rm_hi: the factors until osf__load_rm_range */
        }
    }
    t->v_i_min = field_q(f64, 8u, OSF_Q_SPEED);
    t->v_i_max = field_q(f64, 9u, OSF_Q_SPEED);
    t->rho_min = field_q(f64, 10u, OSF_Q_DENSITY);
    t->rho_max = field_q(f64, 11u, OSF_Q_DENSITY);
    t->gamma_max = field_q(f64, 12u, OSF_Q_ANGLE);
    {
        osf_fxw a;
        osf_fxw b;
        osf__fxw_field(&a, f64, 1u);
        osf__fxw_field(&b, f64, 2u);
        osf__fxw_mul(&a, &a, &b);
        osf__fxw_q(&b, 1, 0u);
        if (!close_rel(&a, &b)) {
            *bad = OSF_FIELD_INV_MASS;
            return OSF_E_FIELD_DERIVED;
        }
    }
    if (!(t->v_i_min < t->v_i_max)) {
        *bad = OSF_FIELD_V_I_MAX;
        return OSF_E_FIELD_RANGE;
    }
    if (!(t->rho_min < t->rho_max)) {
        *bad = OSF_FIELD_RHO_MAX;
        return OSF_E_FIELD_RANGE;
    }
    /* rho_shift: rho_max << shift in [2^30, 2^31); rho_max >= 0.01 (Q30 > 2^23) bounds it by 7 */
    t->rho_shift = 0u;
    for (i = 0u; i < 8u; i++) {
        if (((uint32_t)t->rho_max << t->rho_shift) < (UINT32_C(1) << 30)) {
            t->rho_shift++;
        }
    }
    return OSF_OK;
}

/* Indices of the header and profile binary64 fields used below. */
#define HG 0u
#define HINV_MASS 2u
#define HV_MIN 8u
#define HV_MAX 9u
#define HRHO_MIN 10u
#define HRHO_MAX 11u
#define PH 0u
#define PD_REF 1u
#define PS 2u
#define PN_FILL 3u
#define PI_CHUTE 4u
#define PC_Z 5u
#define PS_FB 6u
#define PI_FB 7u
#define PSQRT_S 12u
#define PS_1P5 13u
#define PCK_PRE 14u
#define PHN 15u

/* The 12 stored fields, in image order; the 4 derived ones are only checked. */
static void store(osf_profile *p, uint32_t i, osf_param v)
{
    switch (i) {
    case 0u: p->h = v; break;
    case 1u: p->d_ref = v; break;
    case 2u: p->s = v; break;
    case 3u: p->n_fill = v; break;
    case 4u: p->i_chute = v; break;
    case 5u: p->c_z = v; break;
    case 6u: p->s_fb = v; break;
    case 7u: p->i_fb = v; break;
    case 8u: p->r_m_test = v; break;
    case 9u: p->v_i_test = v; break;
    case 10u: p->c_k_test = v; break;
    case 11u: p->cos_gamma_test = v; break;
    default: break; /* sqrt_s, s_1p5, ck_prefactor, hn */
    }
}

/* Consistency of sqrt_s, s_1p5, hn and ck_prefactor with their sources (as the double
 * kind), in wide values. OSF_FIELD_NONE when all agree. */
static osf_field derived_ok(const uint8_t *f64, osf_fxw *w)
{
    osf_fxw *s = &w[0];
    osf_fxw *sq = &w[1];
    osf_fxw *x = &w[2];
    osf_fxw *y = &w[3];
    osf_fxw *z = &w[4];
    osf__fxw_field(s, f64, PS);
    osf__fxw_field(sq, f64, PSQRT_S);
    osf__fxw_mul(x, sq, sq);
    if (!close_rel(x, s)) {
        return OSF_FIELD_SQRT_S;
    }
    osf__fxw_mul(x, s, sq);
    osf__fxw_field(y, f64, PS_1P5);
    if (!close_rel(y, x)) {
        return OSF_FIELD_S_1P5;
    }
    osf__fxw_field(x, f64, PH);
    osf__fxw_field(y, f64, PN_FILL);
    osf__fxw_mul(x, x, y);
    osf__fxw_field(y, f64, PHN);
    if (!close_rel(y, x)) {
        return OSF_FIELD_HN;
    }
    /* (2 sqrt(S) / D_ref - S_fb I_fb / S) C_z / I_chute */
    osf__fxw_field(y, f64, PD_REF);
    osf__fxw_div(x, sq, y);
    osf__fxw_scale2(x, 1); /* x 2, exact */
    osf__fxw_field(y, f64, PS_FB);
    osf__fxw_field(z, f64, PI_FB);
    osf__fxw_mul(y, y, z);
    osf__fxw_div(y, y, s);
    osf__fxw_sub(x, x, y);
    osf__fxw_field(y, f64, PC_Z);
    osf__fxw_mul(x, x, y);
    osf__fxw_field(y, f64, PI_CHUTE);
    osf__fxw_div(x, x, y);
    osf__fxw_field(y, f64, PCK_PRE);
    return close_rel(y, x) ? OSF_FIELD_NONE : OSF_FIELD_CK_PREFACTOR;
}

/*
 * Kernel constants and the envelope, in wide values (no overflow, 2^-62 relative): the
 * fixed-only bounds of the range table, k_zc = hn C_z <= 64, at rho_max R_m = s_1p5
 * rho_max / m <= 10 and its C_z term A = k_zc R_m <= 16; then Z at the two corners of the
 * envelope inside [-2, 1.2] (Z rises with rho and V_i, falls with cos gamma):
 *   z_hi = A - k_zg1 cos(gamma_max) (v_i_min / v_i_max)^2,
 *   z_lo = A rho_min / rho_max - k_zg1,  k_zg1 = hn g D_ref / v_i_min^2,
 * which also bounds k_zg1 by 18. R_m and A are stored at rho_ref (x rho_ref / rho_max <= 2).
 */
static osf_status kernel(const uint8_t *hdr_f64, const uint8_t *f64, const osf_table *t,
                         osf_profile *p, osf_field *bad, osf_fxw *w)
{
    osf_fxw *hn = &w[0];
    osf_fxw *x = &w[1];
    osf_fxw *y = &w[2];
    osf_fxw *kz = &w[3];
    osf_fxw *krm = &w[4];
    osf_fxw *kzr = &w[5];
    osf__fxw_field(hn, f64, PHN);
    osf__fxw_field(y, f64, PC_Z);
    osf__fxw_mul(kz, hn, y); /* k_zc */
    if (above(kz, OSF_FX_K_ZC_MAX, OSF_Q_K_ZC)) {
        *bad = OSF_FIELD_HN;
        return OSF_E_FIELD_RANGE;
    }
    p->k_zc = narrow(kz, OSF_Q_K_ZC); /* <= 64 */
    osf__fxw_field(x, f64, PS_1P5);
    osf__fxw_field(y, hdr_f64, HINV_MASS);
    osf__fxw_mul(krm, x, y);
    osf__fxw_field(y, hdr_f64, HRHO_MAX);
    osf__fxw_mul(krm, krm, y);  /* R_m at rho_max */
    osf__fxw_mul(kzr, kz, krm); /* its C_z term of Z */
    if (above(krm, OSF_FX_R_M_MAX, OSF_Q_RATIO) || above(kzr, OSF_FX_K_ZR1_MAX, OSF_Q_RATIO)) {
        return OSF_E_ENVELOPE_Z; /* *bad stays OSF_FIELD_NONE */
    }

    /* k_zg1 = H n_fill g D_ref / v_i_min^2 (kz from here on) */
    osf__fxw_field(x, hdr_f64, HG);
    osf__fxw_mul(kz, hn, x);
    osf__fxw_field(x, f64, PD_REF);
    osf__fxw_mul(kz, kz, x);
    osf__fxw_field(x, hdr_f64, HV_MIN);
    osf__fxw_mul(y, x, x);
    osf__fxw_div(kz, kz, y);

    /* envelope corners */
    osf__fxw_field(y, hdr_f64, HV_MAX);
    osf__fxw_div(x, x, y); /* v_i_min / v_i_max */
    osf__fxw_mul(x, x, x);
    osf__fxw_mul(x, x, kz);
    osf__fxw_q(y, osf__fx_cos_q30(t->gamma_max), OSF_FXQ_UNIT);
    osf__fxw_mul(x, x, y);
    osf__fxw_sub(x, kzr, x);
    if (above(x, OSF_FX_Z_HARD_MAX, OSF_Q_RATIO)) {
        return OSF_E_ENVELOPE_Z;
    }
    osf__fxw_field(x, hdr_f64, HRHO_MIN);
    osf__fxw_field(y, hdr_f64, HRHO_MAX);
    osf__fxw_div(x, x, y);
    osf__fxw_mul(x, x, kzr);
    osf__fxw_sub(x, x, kz);
    osf__fxw_q(y, OSF_FX_Z_HARD_MIN, OSF_Q_RATIO);
    if (osf__fxw_cmp(x, y) < 0) {
        return OSF_E_ENVELOPE_Z;
    }
    p->k_zg1 = narrow(kz, OSF_FXQ_K_ZG1); /* z_lo >= -2 bounds it by 18 */

    /* R_m and A at rho_ref = 2^(1 - rho_shift): x rho_ref / rho_max (<= 2) */
    osf__fxw_q(x, 2, t->rho_shift);
    osf__fxw_field(y, hdr_f64, HRHO_MAX);
    osf__fxw_div(x, x, y);
    osf__fxw_mul(krm, krm, x);
    osf__fxw_mul(kzr, kzr, x);
    /* k_ck in [0.01, 5] and k_f = S / 2 in [0.05, 1000]: one rounding from binary64 */
    osf__fxw_field(x, f64, PCK_PRE);
    osf__fxw_field(y, f64, PS);
    osf__fxw_scale2(y, -1); /* S / 2, exact */
    /* bounded by 20, 32, 5 and 1000: they fit Q26, Q25, Q28 and Q21 */
    p->k_rm1 = narrow(krm, OSF_FXQ_K_RM1);
    p->k_zr1 = narrow(kzr, OSF_FXQ_K_ZR1);
    p->k_ck = narrow(x, OSF_Q_K_CK);
    p->k_f = narrow(y, OSF_Q_K_F);
    return OSF_OK;
}

osf_status osf__load_profile_fields(const uint8_t *hdr_f64, const uint8_t *f64,
                                    const osf_table *t, osf_profile *p, osf_field *bad)
{
    osf_fxw w[6];
    uint32_t i;
    for (i = 0u; i < OSF_IMAGE_PROFILE_F64; i++) {
        int64_t v = 0;
        osf_status st = field(f64, i, &profile_range[i], PROFILE_OPEN, &v);
        if (st != OSF_OK) {
            *bad = profile_field[i];
            return st;
        }
        store(p, i, v);
    }
    /* one set of wide registers for both steps (the loader's stack) */
    *bad = derived_ok(f64, w);
    if (*bad != OSF_FIELD_NONE) {
        return OSF_E_FIELD_DERIVED;
    }
    return kernel(hdr_f64, f64, t, p, bad, w);
}

/*
 * rm_lo / rm_hi = the header's factors (left in rm_lo / rm_hi) x the lowest / highest
 * tested R_m. Scaling and overflow: Q40 x Q40 in a wide value, rounded back to Q40; the
 * product is at most 1 x 10 and 100 x 10 (headroom 8.4e3). rm_cutoff, rm_lo, z_fit_min/max
 * are within [-2, 10]: their Q26 copies fit.
 */
void osf__load_rm_range(const uint8_t *f64, osf_table *t)
{
    int64_t rm_min = t->profile[0].r_m_test;
    int64_t rm_max = rm_min;
    int64_t v = 0;
    uint32_t i;
    (void)f64;
    for (i = 1u; i < t->count; i++) {
        int64_t x = t->profile[i].r_m_test;
        rm_min = (x < rm_min) ? x : rm_min;
        rm_max = (x > rm_max) ? x : rm_max;
    }
    {
        osf_fxw a;
        osf_fxw b;
        osf__fxw_q(&a, t->rm_lo, OSF_Q_PARAM);
        osf__fxw_q(&b, rm_min, OSF_Q_PARAM);
        osf__fxw_mul(&a, &a, &b);
        (void)osf__fxw_to_q(&a, OSF_Q_PARAM, &v);
        t->rm_lo = v;
        (void)osf__fxw_to_q(&a, OSF_Q_RATIO, &v); /* <= 10 */
        t->fl_rm_lo = (osf_ratio)v;
        osf__fxw_q(&a, t->rm_hi, OSF_Q_PARAM);
        osf__fxw_q(&b, rm_max, OSF_Q_PARAM);
        osf__fxw_mul(&a, &a, &b);
        (void)osf__fxw_to_q(&a, OSF_Q_PARAM, &v);
        t->rm_hi = v;
        (void)osf__fxw_to_q(&a, OSF_Q_RATIO, &v); /* <= 1000 x 2^26: int64 */
        t->fl_rm_hi = (v > INT32_MAX) ? INT32_MAX : (osf_ratio)v;
    }
    /* the other thresholds in Q26 for the per-call flags (round to nearest from Q40);
     * rm_lo and rm_hi above straight from their wide products (no Q40 step) */
    t->fl_rm_cutoff = (osf_ratio)osf__fx_rnd(t->rm_cutoff, OSF_Q_PARAM - OSF_Q_RATIO);
    t->fl_z_min = (osf_ratio)osf__fx_rnd(t->z_fit_min, OSF_Q_PARAM - OSF_Q_RATIO);
    t->fl_z_max = (osf_ratio)osf__fx_rnd(t->z_fit_max, OSF_Q_PARAM - OSF_Q_RATIO);
}

#else
typedef int osf__table_fixed_unused; /* other kinds: osf_table.c */
#endif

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

/* The distinct field limits, Q40 (osf_fixed.h), by index: each field's range names two. */
#define L_ZERO 0u
#define L_G_MIN 1u
#define L_G_MAX 2u
#define L_MASS_MIN 3u
#define L_MASS_MAX 4u
#define L_INV_MASS_MIN 5u
#define L_ONE 6u
#define L_R_M_MAX 7u
#define L_RM_EXT_HI_MAX 8u
#define L_Z_HARD_MIN 9u
#define L_Z_HARD_MAX 10u
#define L_V_I_MIN 11u
#define L_V_I_MAX 12u
#define L_RHO_MIN 13u
#define L_RHO_MAX 14u
#define L_GAMMA_MAX 15u
#define L_H_MIN 16u
#define L_H_MAX 17u
#define L_D_REF_MIN 18u
#define L_D_REF_MAX 19u
#define L_S_MIN 20u
#define L_S_MAX 21u
#define L_N_FILL_MIN 22u
#define L_N_FILL_MAX 23u
#define L_I_MIN 24u
#define L_I_MAX 25u
#define L_C_Z_MIN 26u
#define L_C_Z_MAX 27u
#define L_C_K_MAX 28u
#define L_CK_PRE_MIN 29u
#define L_S_1P5_MAX 30u
#define L_HN_MAX 31u
#define L_COUNT 32u

static const int64_t limit[L_COUNT] = {
    0,                     OSF_FX_P_G_MIN,        OSF_FX_P_G_MAX,      OSF_FX_P_MASS_MIN,
    OSF_FX_P_MASS_MAX,     OSF_FX_P_INV_MASS_MIN, OSF_FX_P_ONE,        OSF_FX_P_R_M_MAX,
    OSF_FX_P_RM_EXT_HI_MAX, OSF_FX_P_Z_HARD_MIN,  OSF_FX_P_Z_HARD_MAX, OSF_FX_P_V_I_MIN,
    OSF_FX_P_V_I_MAX,      OSF_FX_P_RHO_MIN,      OSF_FX_P_RHO_MAX,    OSF_FX_P_GAMMA_MAX,
    OSF_FX_P_H_MIN,        OSF_FX_P_H_MAX,        OSF_FX_P_D_REF_MIN,  OSF_FX_P_D_REF_MAX,
    OSF_FX_P_S_MIN,        OSF_FX_P_S_MAX,        OSF_FX_P_N_FILL_MIN, OSF_FX_P_N_FILL_MAX,
    OSF_FX_P_I_MIN,        OSF_FX_P_I_MAX,        OSF_FX_P_C_Z_MIN,    OSF_FX_P_C_Z_MAX,
    OSF_FX_P_C_K_MAX,      OSF_FX_P_CK_PRE_MIN,   OSF_FX_P_S_1P5_MAX,  OSF_FX_P_HN_MAX,
};

/* A field's range: limit indices; open: the value must be > lo (else >= lo). */
typedef struct {
    uint8_t lo;
    uint8_t hi;
    uint8_t open;
} fx_range;
#define CLOSED 0u
#define OPEN 1u

/* Header fields, in osf_field order from OSF_FIELD_G. */
static const fx_range header_range[H_F64_COUNT] = {
    {L_G_MIN, L_G_MAX, CLOSED},
    {L_MASS_MIN, L_MASS_MAX, CLOSED},
    {L_INV_MASS_MIN, L_ONE, CLOSED},
    {L_ZERO, L_R_M_MAX, OPEN},         /* rm_cutoff */
    {L_ZERO, L_ONE, OPEN},             /* rm_ext_lo factor */
    {L_ONE, L_RM_EXT_HI_MAX, CLOSED},  /* rm_ext_hi factor */
    {L_Z_HARD_MIN, L_ZERO, CLOSED},    /* z_fit_min */
    {L_ZERO, L_Z_HARD_MAX, OPEN},      /* z_fit_max */
    {L_V_I_MIN, L_V_I_MAX, CLOSED},
    {L_V_I_MIN, L_V_I_MAX, CLOSED},
    {L_RHO_MIN, L_RHO_MAX, CLOSED},
    {L_RHO_MIN, L_RHO_MAX, CLOSED},
    {L_ZERO, L_GAMMA_MAX, CLOSED},
};

/* Profile fields, in osf_field order from OSF_FIELD_H. */
static const fx_range profile_range[OSF_IMAGE_PROFILE_F64] = {
    {L_H_MIN, L_H_MAX, CLOSED},
    {L_D_REF_MIN, L_D_REF_MAX, CLOSED},
    {L_S_MIN, L_S_MAX, CLOSED},
    {L_N_FILL_MIN, L_N_FILL_MAX, CLOSED},
    {L_I_MIN, L_I_MAX, CLOSED},
    {L_C_Z_MIN, L_C_Z_MAX, CLOSED},
    {L_ZERO, L_S_MAX, CLOSED},         /* s_fb */
    {L_ZERO, L_I_MAX, CLOSED},         /* i_fb */
    {L_ZERO, L_R_M_MAX, OPEN},         /* r_m_test */
    {L_V_I_MIN, L_V_I_MAX, CLOSED},    /* v_i_test */
    {L_ZERO, L_C_K_MAX, OPEN},         /* c_k_test */
    {L_ZERO, L_ONE, CLOSED},           /* cos_gamma_test */
    {L_ZERO, L_S_MAX, OPEN},           /* sqrt_s */
    {L_ZERO, L_S_1P5_MAX, OPEN},       /* s_1p5 */
    {L_CK_PRE_MIN, L_C_K_MAX, CLOSED}, /* ck_prefactor */
    {L_ZERO, L_HN_MAX, OPEN},          /* hn */
};

/* Decode field i of a block to Q40 and range-check it there. */
OSF_NOINLINE static osf_status field(const uint8_t *f64, uint32_t i, const fx_range *r,
                                     int64_t *out)
{
    int64_t v = 0;
    int64_t lo = limit[r->lo];
    bool ok;
    osf_fxd d = osf__fx_decode(osf__rd_u64(f64 + 8u * i), OSF_Q_PARAM, &v);
    if (d == OSF_FXD_NOT_FINITE) {
        return OSF_E_FIELD_NOT_FINITE;
    }
    if (d != OSF_FXD_OK) {
        return OSF_E_FIELD_RANGE;
    }
    ok = (r->open != 0u) ? (v > lo) : (v >= lo);
    if (!ok || v > limit[r->hi]) {
        return OSF_E_FIELD_RANGE;
    }
    *out = v;
    return OSF_OK;
}

/* An envelope field (already range-checked in Q40, <= 400) decoded again, straight to its
 * Q: fits int32. */
OSF_NOINLINE static int32_t field_q(const uint8_t *f64, uint32_t i, uint32_t q)
{
    int64_t v = 0;
    (void)osf__fx_decode(osf__rd_u64(f64 + 8u * i), q, &v); /* finite, in range */
    return (int32_t)v;
}

/* A precomputed field agrees with its value from the sources: |a - b| <= |b| 2^-30. */
OSF_NOINLINE static bool close_rel(const osf_fxw *a, const osf_fxw *b)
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
OSF_NOINLINE static bool above(const osf_fxw *a, int64_t bound, uint32_t q)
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

/* The 8 header parameters as checked, Q40 (rm_lo, rm_hi: the factors until
 * osf__load_rm_range); the envelope fields are decoded again to their own Q. */
OSF_NOINLINE static void store_header(osf_table *t, uint32_t i, osf_param v)
{
    osf_param *const dst[8] = {&t->g,     &t->mass,  &t->inv_mass,  &t->rm_cutoff,
                               &t->rm_lo, &t->rm_hi, &t->z_fit_min, &t->z_fit_max};
    if (i < 8u) {
        *dst[i] = v;
    }
}

/* mass x inv_mass = 1 within the tolerance (header fields 1 and 2). */
static bool inv_mass_ok(const uint8_t *f64)
{
    osf_fxw a;
    osf_fxw b;
    osf__fxw_field(&a, f64, 1u);
    osf__fxw_field(&b, f64, 2u);
    osf__fxw_mul(&a, &a, &b);
    osf__fxw_q(&b, 1, 0u);
    return close_rel(&a, &b);
}

osf_status osf__load_header_fields(const uint8_t *f64, osf_table *t, osf_field *bad)
{
    int64_t v = 0;
    uint32_t i;

    for (i = 0u; i < H_F64_COUNT; i++) {
        osf_status st = field(f64, i, &header_range[i], &v);
        if (st != OSF_OK) {
            *bad = osf__field_at(OSF_FIELD_G, i);
            return st;
        }
        store_header(t, i, v);
    }
    /* the 5 envelope fields in their own Q */
    t->v_i_min = field_q(f64, 8u, OSF_Q_SPEED);
    t->v_i_max = field_q(f64, 9u, OSF_Q_SPEED);
    t->rho_min = field_q(f64, 10u, OSF_Q_DENSITY);
    t->rho_max = field_q(f64, 11u, OSF_Q_DENSITY);
    t->gamma_max = field_q(f64, 12u, OSF_Q_ANGLE);
    if (!inv_mass_ok(f64)) {
        *bad = OSF_FIELD_INV_MASS;
        return OSF_E_FIELD_DERIVED;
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
OSF_NOINLINE static void store(osf_profile *p, uint32_t i, osf_param v)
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
 * kind), in wide values straight from the image (p unused). */
osf_field osf__load_profile_derived(const uint8_t *f64, const osf_profile *p)
{
    osf_fxw w[4];
    osf_fxw *s = &w[0];
    osf_fxw *sq = &w[1];
    osf_fxw *x = &w[2];
    osf_fxw *y = &w[3];
    (void)p;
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
    /* (2 sqrt(S) / D_ref - S_fb I_fb / S) C_z / I_chute; sq is free after the first term */
    osf__fxw_field(y, f64, PD_REF);
    osf__fxw_div(x, sq, y);
    osf__fxw_scale2(x, 1); /* x 2, exact */
    osf__fxw_field(y, f64, PS_FB);
    osf__fxw_field(sq, f64, PI_FB);
    osf__fxw_mul(y, y, sq);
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
 *   z_hi = k_zr rho_max - k_zg1 cos(gamma_max) (v_i_min / v_i_max)^2,
 *   z_lo = k_zr rho_min - k_zg1,  k_zr = k_zc s_1p5 / m,  k_zg1 = hn g D_ref / v_i_min^2,
 * which also bounds k_zg1 by 18. k_rm1 and k_zr1 are the per-unit-rho values times
 * rho_ref = 2^(1 - rho_shift) (exact; <= 2 x their value at rho_max). Four wide values.
 */
osf_status osf__load_profile_kernel(const uint8_t *hdr_f64, const uint8_t *f64,
                                    const osf_table *t, osf_profile *p, osf_field *bad)
{
    osf_fxw w[4];
    osf_fxw *x = &w[0];
    osf_fxw *y = &w[1];
    osf_fxw *kzr = &w[2]; /* k_zc, then k_zr (per unit rho) */
    osf_fxw *kzg = &w[3]; /* R_m and A at rho_max, then k_zg1 */
    int32_t to_ref = 1 - (int32_t)t->rho_shift;
    osf__fxw_field(x, f64, PHN);
    osf__fxw_field(y, f64, PC_Z);
    osf__fxw_mul(kzr, x, y); /* k_zc */
    if (above(kzr, OSF_FX_K_ZC_MAX, OSF_Q_K_ZC)) {
        *bad = OSF_FIELD_HN;
        return OSF_E_FIELD_RANGE;
    }
    p->k_zc = narrow(kzr, OSF_Q_K_ZC); /* <= 64 */
    osf__fxw_field(x, f64, PS_1P5);
    osf__fxw_field(y, hdr_f64, HINV_MASS);
    osf__fxw_mul(x, x, y);    /* R_m per unit rho */
    osf__fxw_mul(kzr, kzr, x); /* k_zr: its C_z term of Z */
    osf__fxw_field(y, hdr_f64, HRHO_MAX);
    osf__fxw_mul(kzg, x, y); /* R_m at rho_max */
    if (above(kzg, OSF_FX_R_M_MAX, OSF_Q_RATIO)) {
        return OSF_E_ENVELOPE_Z; /* *bad stays OSF_FIELD_NONE */
    }
    osf__fxw_mul(kzg, kzr, y); /* A at rho_max */
    if (above(kzg, OSF_FX_K_ZR1_MAX, OSF_Q_RATIO)) {
        return OSF_E_ENVELOPE_Z;
    }
    osf__fxw_scale2(x, to_ref);
    p->k_rm1 = narrow(x, OSF_FXQ_K_RM1); /* <= 20 */

    /* k_zg1 = H n_fill g D_ref / v_i_min^2 */
    osf__fxw_field(x, f64, PHN);
    osf__fxw_field(y, hdr_f64, HG);
    osf__fxw_mul(kzg, x, y);
    osf__fxw_field(y, f64, PD_REF);
    osf__fxw_mul(kzg, kzg, y);
    osf__fxw_field(x, hdr_f64, HV_MIN);
    osf__fxw_mul(y, x, x);
    osf__fxw_div(kzg, kzg, y);

    /* envelope corners */
    osf__fxw_field(y, hdr_f64, HV_MAX);
    osf__fxw_div(x, x, y); /* v_i_min / v_i_max */
    osf__fxw_mul(x, x, x);
    osf__fxw_mul(x, x, kzg);
    osf__fxw_q(y, osf__fx_cos_q30(t->gamma_max), OSF_FXQ_UNIT);
    osf__fxw_mul(x, x, y);
    osf__fxw_field(y, hdr_f64, HRHO_MAX);
    osf__fxw_mul(y, kzr, y);
    osf__fxw_sub(x, y, x); /* z_hi */
    if (above(x, OSF_FX_Z_HARD_MAX, OSF_Q_RATIO)) {
        return OSF_E_ENVELOPE_Z;
    }
    osf__fxw_field(x, hdr_f64, HRHO_MIN);
    osf__fxw_mul(x, kzr, x);
    osf__fxw_sub(x, x, kzg); /* z_lo */
    osf__fxw_q(y, OSF_FX_Z_HARD_MIN, OSF_Q_RATIO);
    if (osf__fxw_cmp(x, y) < 0) {
        return OSF_E_ENVELOPE_Z;
    }
    p->k_zg1 = narrow(kzg, OSF_FXQ_K_ZG1); /* z_lo >= -2 bounds it by 18 */
    osf__fxw_scale2(kzr, to_ref);
    p->k_zr1 = narrow(kzr, OSF_FXQ_K_ZR1); /* <= 32 */
    /* k_ck in [0.01, 5] and k_f = S / 2 in [0.05, 1000]: one rounding from binary64 */
    osf__fxw_field(x, f64, PCK_PRE);
    p->k_ck = narrow(x, OSF_Q_K_CK);
    osf__fxw_field(y, f64, PS);
    osf__fxw_scale2(y, -1); /* S / 2, exact */
    p->k_f = narrow(y, OSF_Q_K_F);
    return OSF_OK;
}

osf_status osf__load_profile_fields(const uint8_t *f64, osf_profile *p, osf_field *bad)
{
    uint32_t i;
    for (i = 0u; i < OSF_IMAGE_PROFILE_F64; i++) {
        int64_t v = 0;
        osf_status st = field(f64, i, &profile_range[i], &v);
        if (st != OSF_OK) {
            *bad = osf__field_at(OSF_FIELD_H, i);
            return st;
        }
        store(p, i, v);
    }
    return OSF_OK;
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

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

typedef struct {
    uint32_t q;   /* fractional bits the field is decoded to */
    int64_t lo;   /* limits in that Q (osf_fixed.h) */
    int64_t hi;
    bool lo_open; /* value must be > lo (else >= lo) */
} fx_range;

#define QP OSF_Q_PARAM

/* Header fields, in osf_field order from OSF_FIELD_G. */
static const fx_range header_range[H_F64_COUNT] = {
    {QP, OSF_FX_P_G_MIN, OSF_FX_P_G_MAX, false},
    {QP, OSF_FX_P_MASS_MIN, OSF_FX_P_MASS_MAX, false},
    {QP, OSF_FX_P_INV_MASS_MIN, OSF_FX_P_ONE, false},
    {QP, 0, OSF_FX_P_R_M_MAX, true},                        /* rm_cutoff */
    {QP, 0, OSF_FX_P_ONE, true},                            /* rm_ext_lo factor */
    {QP, OSF_FX_P_ONE, OSF_FX_P_RM_EXT_HI_MAX, false},      /* rm_ext_hi factor */
    {QP, OSF_FX_P_Z_HARD_MIN, 0, false},                    /* z_fit_min */
    {QP, 0, OSF_FX_P_Z_HARD_MAX, true},                     /* z_fit_max */
    {OSF_Q_SPEED, OSF_FX_V_I_MIN, OSF_FX_V_I_MAX, false},
    {OSF_Q_SPEED, OSF_FX_V_I_MIN, OSF_FX_V_I_MAX, false},
    {OSF_Q_DENSITY, OSF_FX_RHO_MIN, OSF_FX_RHO_MAX, false},
    {OSF_Q_DENSITY, OSF_FX_RHO_MIN, OSF_FX_RHO_MAX, false},
    {OSF_Q_ANGLE, 0, OSF_FX_GAMMA_MAX, false},
};

/* Profile fields, in osf_field order from OSF_FIELD_H. */
static const fx_range profile_range[OSF_IMAGE_PROFILE_F64] = {
    {QP, OSF_FX_P_H_MIN, OSF_FX_P_H_MAX, false},
    {QP, OSF_FX_P_D_REF_MIN, OSF_FX_P_D_REF_MAX, false},
    {QP, OSF_FX_P_S_MIN, OSF_FX_P_S_MAX, false},
    {QP, OSF_FX_P_N_FILL_MIN, OSF_FX_P_N_FILL_MAX, false},
    {QP, OSF_FX_P_I_MIN, OSF_FX_P_I_MAX, false},
    {QP, OSF_FX_P_C_Z_MIN, OSF_FX_P_C_Z_MAX, false},
    {QP, 0, OSF_FX_P_S_MAX, false},                         /* s_fb */
    {QP, 0, OSF_FX_P_I_MAX, false},                         /* i_fb */
    {QP, 0, OSF_FX_P_R_M_MAX, true},                        /* r_m_test */
    {QP, OSF_FX_P_V_I_MIN, OSF_FX_P_V_I_MAX, false},        /* v_i_test */
    {QP, 0, OSF_FX_P_C_K_MAX, true},                        /* c_k_test */
    {QP, 0, OSF_FX_P_ONE, false},                           /* cos_gamma_test */
    {QP, 0, OSF_FX_P_S_MAX, true},                          /* sqrt_s */
    {QP, 0, OSF_FX_P_S_1P5_MAX, true},                      /* s_1p5 */
    {QP, OSF_FX_P_CK_PRE_MIN, OSF_FX_P_C_K_MAX, false},     /* ck_prefactor */
    {QP, 0, OSF_FX_P_HN_MAX, true},                         /* hn */
};

/* Decode one binary64 field to its Q and range-check it there. */
static osf_status field(const uint8_t *f64, uint32_t i, const fx_range *r, int64_t *out)
{
    int64_t v = 0;
    bool ok;
    osf_fxd d = osf__fx_decode(osf__rd_u64(f64 + 8u * i), r->q, &v);
    if (d == OSF_FXD_NOT_FINITE) {
        return OSF_E_FIELD_NOT_FINITE;
    }
    if (d != OSF_FXD_OK) {
        return OSF_E_FIELD_RANGE;
    }
    ok = r->lo_open ? (v > r->lo) : (v >= r->lo);
    if (!ok || v > r->hi) {
        return OSF_E_FIELD_RANGE;
    }
    *out = v;
    return OSF_OK;
}

/* Wide value of field i of a block of binary64 fields (already checked finite). */
static osf_fxw wide(const uint8_t *f64, uint32_t i)
{
    return osf__fxw_from_f64(osf__rd_u64(f64 + 8u * i));
}

static bool close_rel(osf_fxw a, osf_fxw b)
{
    return osf__fxw_close(a, b, OSF_FX_RTOL_LOG2);
}

/* A wide value rounded to Q q; false if it does not fit int32 (the callers bound it). */
static bool narrow(osf_fxw a, uint32_t q, int32_t *out)
{
    int64_t v = 0;
    if (!osf__fxw_to_q(a, q, &v) || v > INT32_MAX || v < INT32_MIN) {
        return false;
    }
    *out = (int32_t)v;
    return true;
}

osf_status osf__load_header_fields(const uint8_t *f64, osf_table *t, osf_field *bad)
{
    int64_t v[H_F64_COUNT];
    uint32_t i;

    for (i = 0u; i < H_F64_COUNT; i++) {
        osf_status st = field(f64, i, &header_range[i], &v[i]);
        if (st != OSF_OK) {
            *bad = (osf_field)((uint32_t)OSF_FIELD_G + i);
            return st;
        }
    }
    t->g = v[0];
    t->mass = v[1];
    t->inv_mass = v[2];
    t->rm_cutoff = v[3];
    t->rm_lo = v[4]; /* factors until osf__load_rm_range */
    t->rm_hi = v[5];
    t->z_fit_min = v[6];
    t->z_fit_max = v[7];
    t->v_i_min = (osf_speed)v[8]; /* within their int32 limits */
    t->v_i_max = (osf_speed)v[9];
    t->rho_min = (osf_density)v[10];
    t->rho_max = (osf_density)v[11];
    t->gamma_max = (osf_angle)v[12];
    if (!close_rel(osf__fxw_mul(wide(f64, 1u), wide(f64, 2u)), osf__fxw_from_q(1, 0u))) {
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
enum { HG = 0, HINV_MASS = 2, HV_MIN = 8, HV_MAX = 9, HRHO_MIN = 10, HRHO_MAX = 11 };
enum {
    PH = 0, PD_REF = 1, PS = 2, PN_FILL = 3, PI_CHUTE = 4, PC_Z = 5, PS_FB = 6, PI_FB = 7,
    PSQRT_S = 12, PS_1P5 = 13, PCK_PRE = 14, PHN = 15
};

/*
 * Derived constants and the envelope, all in wide values (no overflow, 2^-62 relative):
 * consistency of sqrt_s, s_1p5, hn, ck_prefactor with their sources (as the double kind),
 * then the fixed-only bounds of the range table: k_zc = hn C_z <= 64, k_rm1 = rho_max
 * s_1p5 / m <= 10 and k_zr1 = k_zc k_rm1 <= 16; then Z at the two corners of the
 * envelope inside [-2, 1.2] (Z rises with rho and V_i, falls with cos gamma):
 *   z_hi = k_zr1 - k_zg1 cos(gamma_max) (v_i_min / v_i_max)^2,  z_lo = k_zr1 rho_min /
 *   rho_max - k_zg1, which also bounds k_zg1 <= 18.
 */
osf_status osf__load_profile_fields(const uint8_t *hdr_f64, const uint8_t *f64,
                                    const osf_table *t, osf_profile *p, osf_field *bad)
{
    int64_t v[OSF_IMAGE_PROFILE_F64];
    osf_fxw s, sqrt_s, s_1p5, hn, k_zc, k_rm1, k_zr1, k_zg1, ref, cosg, r, z;
    uint32_t i;

    for (i = 0u; i < OSF_IMAGE_PROFILE_F64; i++) {
        osf_status st = field(f64, i, &profile_range[i], &v[i]);
        if (st != OSF_OK) {
            *bad = (osf_field)((uint32_t)OSF_FIELD_H + i);
            return st;
        }
    }
    p->h = v[0];
    p->d_ref = v[1];
    p->s = v[2];
    p->n_fill = v[3];
    p->i_chute = v[4];
    p->c_z = v[5];
    p->s_fb = v[6];
    p->i_fb = v[7];
    p->r_m_test = v[8];
    p->v_i_test = v[9];
    p->c_k_test = v[10];
    p->cos_gamma_test = v[11];

    s = wide(f64, PS);
    sqrt_s = wide(f64, PSQRT_S);
    s_1p5 = wide(f64, PS_1P5);
    hn = wide(f64, PHN);
    if (!close_rel(osf__fxw_mul(sqrt_s, sqrt_s), s)) {
        *bad = OSF_FIELD_SQRT_S;
        return OSF_E_FIELD_DERIVED;
    }
    if (!close_rel(s_1p5, osf__fxw_mul(s, sqrt_s))) {
        *bad = OSF_FIELD_S_1P5;
        return OSF_E_FIELD_DERIVED;
    }
    if (!close_rel(hn, osf__fxw_mul(wide(f64, PH), wide(f64, PN_FILL)))) {
        *bad = OSF_FIELD_HN;
        return OSF_E_FIELD_DERIVED;
    }
    /* (2 sqrt(S) / D_ref - S_fb I_fb / S) C_z / I_chute */
    ref = osf__fxw_div(sqrt_s, wide(f64, PD_REF));
    ref.e += 1; /* x 2, exact (a zero mantissa stays zero) */
    ref = osf__fxw_sub(ref, osf__fxw_div(osf__fxw_mul(wide(f64, PS_FB), wide(f64, PI_FB)), s));
    ref = osf__fxw_div(osf__fxw_mul(ref, wide(f64, PC_Z)), wide(f64, PI_CHUTE));
    if (!close_rel(wide(f64, PCK_PRE), ref)) {
        *bad = OSF_FIELD_CK_PREFACTOR;
        return OSF_E_FIELD_DERIVED;
    }

    /* fixed-only bounds (range table) */
    k_zc = osf__fxw_mul(hn, wide(f64, PC_Z));
    if (!narrow(k_zc, OSF_Q_K_ZC, &p->k_zc) || p->k_zc > OSF_FX_K_ZC_MAX) {
        *bad = OSF_FIELD_HN;
        return OSF_E_FIELD_RANGE;
    }
    /* R_m and the C_z term of Z at rho_max: bounded (range table) */
    k_rm1 = osf__fxw_mul(osf__fxw_mul(s_1p5, wide(hdr_f64, HINV_MASS)), wide(hdr_f64, HRHO_MAX));
    k_zr1 = osf__fxw_mul(k_zc, k_rm1);
    if (osf__fxw_cmp(k_rm1, osf__fxw_from_q(OSF_FX_R_M_MAX, OSF_Q_RATIO)) > 0 ||
        osf__fxw_cmp(k_zr1, osf__fxw_from_q(OSF_FX_K_ZR1_MAX, OSF_Q_RATIO)) > 0) {
        return OSF_E_ENVELOPE_Z; /* *bad stays OSF_FIELD_NONE */
    }
    /* stored at rho_ref = 2^(1 - rho_shift) instead: x rho_ref / rho_max, at most 2 */
    {
        osf_fxw to_ref = osf__fxw_div(osf__fxw_from_q(2, t->rho_shift), wide(hdr_f64, HRHO_MAX));
        if (!narrow(osf__fxw_mul(k_rm1, to_ref), OSF_FXQ_K_RM1, &p->k_rm1) ||
            !narrow(osf__fxw_mul(k_zr1, to_ref), OSF_FXQ_K_ZR1, &p->k_zr1)) {
            return OSF_E_ENVELOPE_Z; /* unreachable: 20 and 32 fit Q26 and Q25 */
        }
    }

    /* k_zg1 = H n_fill g D_ref / v_i_min^2 */
    k_zg1 = osf__fxw_mul(osf__fxw_mul(hn, wide(hdr_f64, HG)), wide(f64, PD_REF));
    k_zg1 = osf__fxw_div(k_zg1, osf__fxw_mul(wide(hdr_f64, HV_MIN), wide(hdr_f64, HV_MIN)));

    /* envelope corners */
    cosg = osf__fxw_from_q(osf__fx_cos_q30(t->gamma_max), OSF_FXQ_UNIT);
    r = osf__fxw_div(wide(hdr_f64, HV_MIN), wide(hdr_f64, HV_MAX));
    z = osf__fxw_sub(k_zr1, osf__fxw_mul(osf__fxw_mul(k_zg1, cosg), osf__fxw_mul(r, r)));
    if (osf__fxw_cmp(z, osf__fxw_from_q(OSF_FX_Z_HARD_MAX, OSF_Q_RATIO)) > 0) {
        return OSF_E_ENVELOPE_Z;
    }
    r = osf__fxw_div(wide(hdr_f64, HRHO_MIN), wide(hdr_f64, HRHO_MAX));
    z = osf__fxw_sub(osf__fxw_mul(k_zr1, r), k_zg1);
    if (osf__fxw_cmp(z, osf__fxw_from_q(OSF_FX_Z_HARD_MIN, OSF_Q_RATIO)) < 0) {
        return OSF_E_ENVELOPE_Z;
    }
    if (!narrow(k_zg1, OSF_FXQ_K_ZG1, &p->k_zg1)) {
        return OSF_E_ENVELOPE_Z; /* unreachable: z_lo >= -2 bounds k_zg1 by 18 */
    }
    /* k_ck in [0.01, 5] and k_f = S / 2 in [0.05, 1000]: one rounding from binary64 */
    s.e -= 1; /* S / 2, exact */
    if (!narrow(wide(f64, PCK_PRE), OSF_Q_K_CK, &p->k_ck) || !narrow(s, OSF_Q_K_F, &p->k_f)) {
        *bad = OSF_FIELD_S; /* unreachable: both bounded by their field ranges */
        return OSF_E_FIELD_RANGE;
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
    (void)osf__fxw_to_q(osf__fxw_mul(osf__fxw_from_q(t->rm_lo, OSF_Q_PARAM),
                                     osf__fxw_from_q(rm_min, OSF_Q_PARAM)),
                        OSF_Q_PARAM, &v);
    t->rm_lo = v;
    (void)osf__fxw_to_q(osf__fxw_mul(osf__fxw_from_q(t->rm_hi, OSF_Q_PARAM),
                                     osf__fxw_from_q(rm_max, OSF_Q_PARAM)),
                        OSF_Q_PARAM, &v);
    t->rm_hi = v;
    /* the same thresholds in Q26 for the per-call flags (round to nearest from Q40) */
    t->fl_rm_cutoff = (osf_ratio)osf__fx_rnd(t->rm_cutoff, OSF_Q_PARAM - OSF_Q_RATIO);
    t->fl_rm_lo = (osf_ratio)osf__fx_rnd(t->rm_lo, OSF_Q_PARAM - OSF_Q_RATIO);
    v = osf__fx_rnd(t->rm_hi, OSF_Q_PARAM - OSF_Q_RATIO); /* <= 1000 x 2^26: int64 */
    t->fl_rm_hi = (v > INT32_MAX) ? INT32_MAX : (osf_ratio)v;
    t->fl_z_min = (osf_ratio)osf__fx_rnd(t->z_fit_min, OSF_Q_PARAM - OSF_Q_RATIO);
    t->fl_z_max = (osf_ratio)osf__fx_rnd(t->z_fit_max, OSF_Q_PARAM - OSF_Q_RATIO);
}

#else
typedef int osf__table_fixed_unused; /* other kinds: osf_table.c */
#endif

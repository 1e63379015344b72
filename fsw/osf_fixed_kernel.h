/* SPDX-License-Identifier: Apache-2.0 */
/*
 * osf_fixed_kernel.h - private to fsw/, fixed kind: the per-call and per-profile integer
 * arithmetic of Eqs. 1, 2, 8, 9, 10 that the core's osf_predict.c inlines (the kernel's
 * predict half; its load half is osf_fixed_load.c). Q formats and ranges: the range
 * table in osf_fixed.h.
 */
#ifndef OSF_FIXED_KERNEL_H
#define OSF_FIXED_KERNEL_H

#include "osf_fixed.h"

#define OSF_K_ZERO 0

/** Per-call terms shared by every profile. */
typedef struct {
    uint64_t qv;   /* rho V_i^2, Pa, Q45 (twice the Q44 value, exactly) */
    uint32_t rho1; /* rho / rho_ref, Q32 unsigned (times members_open / members:
                      osf__k_share) */
    uint32_t u1;   /* cos(gamma) (v_i_min / V_i)^2, Q31 unsigned */
} osf__call;

/** The running sum of F_max for the envelope's mean, F split at bit 32: hi = sum(F >> 32),
 *  lo = sum(F mod 2^32). */
typedef struct {
    uint64_t hi;
    uint64_t lo;
} osf__sum;

/** The input against the table's envelope (the statuses of osf_predict), then the
 *  per-call terms into *c (osf_fixed_call.c). */
osf_status osf__kernel_begin(const osf_table *t, const osf_input *in, osf__call *c);

/* Scaling and overflow: round(p / 2^n) to nearest, ties up, for any unsigned p and n in
 * [1, 63]: the quotient plus the bit below it, no addition that could carry out. */
static inline uint64_t osf__k_rndu(uint64_t p, uint32_t n)
{
    uint32_t n1 = n - 1u;
    uint64_t half = (p >> n1) & UINT64_C(1);
    return (p >> n) + half;
}

/* Scaling and overflow: round(a b / 2^32) to nearest, ties up, for a < 2^63 and b < 2^32
 * (the F_max chain, all positive; the caller guarantees a result below 2^63): the high
 * partial product (a >> 32) b plus the low one's high word and rounding bit, with no
 * carry to detect (the 96-bit product's bits above 2^32 are exact sums). */
static inline uint64_t osf__k_mulu_rnd32(uint64_t a, uint32_t b)
{
    uint64_t p_hi = (a >> 32) * (uint64_t)b;         /* < 2^63 */
    uint64_t p_lo = (a & 0xFFFFFFFFu) * (uint64_t)b; /* < 2^64 */
    return p_hi + (p_lo >> 32) + ((p_lo >> 31) & 1u);
}

/* Scaling and overflow: round(x / 2^32) to nearest, ties up, for |x| < 2^62 and a result
 * in (-2^30, 2^30). x + 2^62 is non-negative (as osf__fx_rnd: no shift of a negative
 * value, no wrap); its high word is floor(x / 2^32) + 2^30 < 2^31, bit 31 the rounding
 * bit. On 32-bit targets: the product's high word plus one bit. */
static inline int32_t osf__k_rnd32(int64_t x)
{
    uint64_t u = (uint64_t)(x + (INT64_C(1) << 62));
    uint32_t hi = (uint32_t)(u >> 32);
    uint32_t half = (uint32_t)(u >> 31) & 1u;
    uint32_t sum = hi + half; /* round(x / 2^32) + 2^30, in [0, 2^31) */
    return (int32_t)sum - (INT32_C(1) << 30);
}

/*
 * osf_predict_cluster: members_open k of the table's N members share its mass, so R_m and
 * the C_z term of Z scale by k / N: one factor on rho1 per call. Scaling and overflow:
 * k / N in (0, 1] by the Q30 division (1 <= k < N <= OSF_MAX_MEMBERS; at least 2^30 / 83,
 * relative rounding below 2^-23); rho1 s (Q31 x Q30, rho1 halved exactly from its Q32
 * form) is exact in int64 (< 2^61), rounded back to Q31 (< 2^31) and doubled to Q32. k == N
 * keeps rho1 as it is (no division: the cost of osf_predict, which is this at k = N, bit
 * for bit).
 */
static inline void osf__k_share(osf__call *c, uint32_t open, uint32_t members)
{
    if (open != members) {
        int32_t s = osf__fx_div_q30(open, members);       /* Q30 */
        int32_t rho31 = (int32_t)(c->rho1 >> 1);          /* Q31, exact: rho1 is even */
        c->rho1 = 2u * (uint32_t)osf__fx_mul(rho31, s, OSF_FXQ_UNIT);
    }
}

/* Scaling and overflow: -round(-y / 2^32) for y = a b >= 0 (a, b < 2^32), to nearest with
 * ties up as every rounding here: -round(-y / 2^32) = floor((y + 2^31 - 1) / 2^32), the
 * high word plus 1 when the low word exceeds 2^31. Below 2^32 for the caller's y < 2^62. */
static inline uint32_t osf__k_rnd32_neg(uint32_t a, uint32_t b)
{
    uint64_t y = (uint64_t)a * (uint64_t)b;
    return (uint32_t)(y >> 32) + (((uint32_t)y > 0x80000000u) ? 1u : 0u);
}

/* The sign bit of a - b (1 when a < b), for Q26 values whose true difference lies in
 * (-2^31, 2^31): taken modulo 2^32 in unsigned arithmetic (no signed overflow), bit 31 of
 * the result is the sign. */
static inline uint32_t osf__k_lt(int32_t a, int32_t b)
{
    return ((uint32_t)a - (uint32_t)b) >> 31;
}

/*
 * Eq. 9: the quartic for Z >= 0, its linearisation for Z < 0. Scaling and overflow: Z is
 * Q26 in [-2, 1.2] (load-time envelope check, or the run-time check of osf_profile_at);
 * coefficients and partials Q28. Each product Z p is formed as Z' p' with Z' = 16 Z (Q30,
 * in [-2, 1.2]: fits int32, -2 exactly) and p' = 4 p (Q30), 64 times Z p (Q60, below
 * 2^62), and rounded by 32 bits: the same value round(Z p / 2^26) in Q28 as from the Q54
 * product, but a narrowing by a whole word (the high word plus a carry) on 32-bit targets.
 * For Z >= 0 the partials' signs are fixed, so the first three products are unsigned:
 * p1 = -J4 < 0; p2 = -J3 + round(Z p1) <= -J3 < 0, in [-0.638, -0.4933]; p3 = J2 +
 * round(Z p2) in [0.887, 1.652] > 0; p4 = -J1 + round(Z p3) in [-1.813, 0.169] (|4 p| <=
 * 1.813 in Q30: headroom 1.10), signed. J in [0.101, 4.63] (headroom 1.7).
 * Z's flag into *zf on the same side: z_min is in [-2, 0] and z_max in (0, 1.2], so Z below
 * the fit can only be a negative Z and Z at or above its end only a non-negative one; one
 * comparison each, as the sign of a difference within [-3.2, 3.2].
 */
static inline int32_t osf__k_j(const osf_table *t, int32_t z, uint32_t *zf)
{
    int32_t z30 = z * 16; /* Z, Q30 */
    uint32_t uz;          /* Z, Q30, Z >= 0 */
    int32_t p;            /* Horner partial, Q30 (4 times the Q28 partial) */
    if (z < 0) {
        *zf = osf__k_lt(z, t->k.z_min) * OSF_FLAG_Z_BELOW_FIT;
        return OSF_FX_ONE_Q28 - osf__k_rnd32(INT64_C(4) * (int64_t)OSF_FX_J1 * (int64_t)z30);
    }
    *zf = (osf__k_lt(z, t->k.z_max) ^ 1u) * OSF_FLAG_Z_ABOVE_FIT;
    uz = (uint32_t)z30;
    p = 4 * (-OSF_FX_J3 - (int32_t)osf__k_rnd32_neg(uz, 4u * (uint32_t)OSF_FX_J4)); /* p2 */
    p = 4 * (OSF_FX_J2 - (int32_t)osf__k_rnd32_neg(uz, (uint32_t)-p));             /* p3 */
    p = 4 * (-OSF_FX_J1 + (int32_t)osf__k_rndu((uint64_t)uz * (uint64_t)(uint32_t)p, 32u));
    return OSF_FX_ONE_Q28 + osf__k_rnd32((int64_t)z30 * (int64_t)p);
}

/*
 * Flags of R_m (Q26) against the table's Q26 copies of its thresholds, each decided by the
 * sign of a difference, branch-free. Scaling and overflow: R_m in [0, 10], rm_cutoff and
 * rm_lo in (0, 10], rm_hi in (0, 2^31 - 1] (saturated): every difference lies in
 * (-2^31, 2^31).
 */
static inline uint32_t osf__k_rm_flags(const osf_table *t, osf_ratio r_m)
{
    uint32_t f = osf__k_lt(t->k.rm_cutoff, r_m) * OSF_FLAG_RM_ABOVE_CUTOFF;
    f |= (osf__k_lt(r_m, t->k.rm_lo) | osf__k_lt(t->k.rm_hi, r_m)) * OSF_FLAG_RM_EXTRAPOLATED;
    return f;
}

/*
 * Eqs. 8 and 1 for one profile. Scaling and overflow: C_k = k_ck J (both positive) is
 * exact in Q56 uint64 (<= 23.1, headroom 11), rounded to Q26 for the result (headroom
 * 1.38) and to Q27 in 32 unsigned bits for F_max (<= 23.1 < 32, headroom 1.38); qs = qv
 * k_f (Q34, <= 2.56e8, headroom 2.1; as Q35 below 2^63, headroom 1.05) and F = qs C_k
 * (Q30, <= 5.92e9, headroom 1.45) by the 96-bit product rounded by 32 bits
 * (osf__k_mulu_rnd32): the values of Q44 x Q21 and Q34 x Q27 products rounded by 31.
 */
static inline void osf__k_eval(const osf_table *t, const osf_profile *p, const osf__call *c,
                               int32_t r_m, int32_t z, osf_profile_result *out)
{
    uint32_t zf;
    int32_t j = osf__k_j(t, z, &zf); /* Q28, > 0 */
    uint64_t ck56 = (uint64_t)(uint32_t)p->k.ck * (uint64_t)(uint32_t)j;
    uint32_t ck27 = (uint32_t)osf__k_rndu(ck56, OSF_Q_K_CK + OSF_FXQ_J - OSF_FXQ_CK_F);
    /* qs = qv k_f: Q45 x Q21 rounded by 32 bits to Q34 (the value of the Q44 x Q21
     * product rounded by 31), then doubled to Q35 exactly for F_max's 32-bit rounding */
    uint64_t qs = osf__k_mulu_rnd32(c->qv, (uint32_t)p->k.f) << 1;
    uint32_t j26 = ((uint32_t)j + 2u) >> 2u; /* J in (0.1, 4.63]: Q28 -> Q26 rounded,
                                                 unsigned (no wrap below 2^31) */
    out->r_m = r_m;
    out->z = z;
    out->j = (osf_ratio)j26;
    out->c_k = (osf_ratio)osf__k_rndu(ck56, OSF_Q_K_CK + OSF_FXQ_J - OSF_Q_RATIO);
    out->f_max = (osf_force)osf__k_mulu_rnd32(qs, ck27); /* Q35 x Q27 -> Q30 */
    out->flags = osf__k_rm_flags(t, r_m) | zf;
}

/*
 * osf_predict, one profile. Scaling and overflow (range table): R_m = k_rm1 rho1 (both
 * non-negative) is exact in Q58 uint64 (<= 10) and rounded by 32 bits to Q26; A = k_zr1
 * rho1 (Q25 x Q32) and B = k_zg1 u1 (Q26 x Q31) are exact non-negative Q57 products (<= 16
 * and <= 18, below 2^62), their difference within [-18, 16] (|A - B| < 2^62) rounded to
 * Q26.
 */
static inline void osf__k_predict(const osf_table *t, const osf_profile *p,
                                  const osf__call *c, osf_profile_result *out)
{
    uint64_t rm58 = (uint64_t)(uint32_t)p->k.rm1 * (uint64_t)c->rho1;
    int32_t r_m = (int32_t)osf__k_rndu(rm58, OSF_FXQ_K_RM1 + OSF_FXQ_RHO1 - OSF_Q_RATIO);
    uint64_t a = (uint64_t)(uint32_t)p->k.zr1 * (uint64_t)c->rho1; /* Q57 */
    uint64_t b = (uint64_t)(uint32_t)p->k.zg1 * (uint64_t)c->u1;   /* Q57 */
    int32_t z = (int32_t)osf__fx_rnd((int64_t)a - (int64_t)b, OSF_FXQ_Z57 - OSF_Q_RATIO);
    osf__k_eval(t, p, c, r_m, z, out);
}

/*
 * osf_profile_at: R_m as given, in (0, OSF_LIM_R_M_MAX]; Z into *z. Scaling and overflow:
 * A = k_zc R_m is exact in Q50 (k_zc <= 64 Q24, R_m <= 10 Q26: <= 640, headroom 12.8);
 * B = k_zg1 u1 (<= 18, Q57) rounded to Q50; Z checked against the hard range in Q50
 * before it is narrowed to Q26.
 */
static inline osf_status osf__k_at_z(const osf_profile *p, const osf__call *c, osf_ratio r_m,
                                     osf_ratio *z)
{
    int64_t a;   /* Q50 */
    int64_t b;   /* Q50 */
    int64_t z50; /* Q50 */
    if (!(r_m > 0 && r_m <= OSF_FX_R_M_MAX)) {
        return OSF_E_R_M_RANGE;
    }
    a = (int64_t)p->k.zc * (int64_t)r_m;
    b = (int64_t)osf__k_rndu((uint64_t)(uint32_t)p->k.zg1 * (uint64_t)c->u1,
                             OSF_FXQ_Z57 - OSF_FXQ_Z50);
    z50 = a - b;
    if (!(z50 >= OSF_FX_Z_HARD_MIN_Q50 && z50 <= OSF_FX_Z_HARD_MAX_Q50)) {
        return OSF_E_Z_RANGE;
    }
    *z = (osf_ratio)osf__fx_rnd(z50, OSF_FXQ_Z50 - OSF_Q_RATIO);
    return OSF_OK;
}

/* Scaling and overflow: each F value is in [0, 5.92e9 x 2^30) < 2^63; hi gathers its
 * high words (each < 2^31: <= 2^41 for 1024 profiles), lo its low words (< 2^42). */
static inline void osf__k_sum_add(osf__sum *s, osf_force f)
{
    uint64_t u = (uint64_t)f;
    s->hi += u >> 32;
    s->lo += u & 0xFFFFFFFFu;
}

/*
 * Mean of count F values, rounded to nearest (ties up), with 32-bit divisions only (n =
 * count <= OSF_MAX_PROFILES <= 1024). Scaling and overflow: the sum is H 2^32 + L with
 * H = hi + (lo >> 32) < 2^42 and L < 2^32; long division by n in digits of 21, 21, 16 and
 * 16 bits, each partial dividend below n 2^21 <= 2^31 (the last one with n / 2 added:
 * below n 2^16 + n). The mean, < 2^63, is floor(H / n) 2^32 (floor(H / n) < 2^31) plus
 * the last two digits.
 */
static inline osf_force osf__k_mean(const osf__sum *s, uint32_t n)
{
    uint64_t h = s->hi + (s->lo >> 32);
    uint32_t l = (uint32_t)(s->lo & 0xFFFFFFFFu);
    uint32_t x = (uint32_t)(h >> 21);             /* < 2^21 */
    uint32_t q1 = x / n;
    uint32_t q2;
    uint32_t q3;
    uint32_t q4;
    uint64_t mean;
    x = ((x - q1 * n) << 21) | (uint32_t)(h & 0x1FFFFFu);
    q2 = x / n;
    x = ((x - q2 * n) << 16) | (l >> 16);
    q3 = x / n;
    x = ((x - q3 * n) << 16) + (l & 0xFFFFu) + n / 2u;
    q4 = x / n;
    mean = (((uint64_t)q1 << 53) | ((uint64_t)q2 << 32)) + ((uint64_t)q3 << 16) + (uint64_t)q4;
    return (osf_force)mean;
}

#endif /* OSF_FIXED_KERNEL_H */

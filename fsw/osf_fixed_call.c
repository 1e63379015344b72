/* SPDX-License-Identifier: Apache-2.0 */
/*
 * osf_fixed_call.c - fixed kind: what a call does once before its profiles (the input
 * checks and the per-call terms of Eqs. 1 and 10), the cosine, and the out-of-line
 * integer helpers of osf_fixed.h (the Q30 division, the Q30 cosine) that the loader
 * shares.
 */
#include "osf_fixed_kernel.h"

int32_t osf__fx_div_q30(uint32_t a, uint32_t b)
{
    uint32_t rem = a;
    uint32_t q = 0u;
    uint32_t i;
    for (i = 0u; i < 31u; i++) { /* quotient bits 2^0 .. 2^-30 */
        uint32_t bit = 0u;
        if (rem >= b) {
            bit = 1u;
            rem -= b;
        }
        q = (q << 1) | bit;
        rem <<= 1; /* rem < b < 2^31 before: < 2^32 */
    }
    if (rem >= b) { /* rem is now 2 x remainder: round half up */
        q++;
    }
    return (int32_t)q;
}

/*
 * The speed ratio. Scaling and overflow: b in [2^24, 2^31) is shifted left by s in [1, 7]
 * to d in [2^31, 2^32) (the shift in three tests on the sign of a difference, then one
 * more bit), and a by the same s to A <= d < 2^32 (a <= b); q = floor(A 2^31 / d) =
 * floor(a 2^31 / b) <= 2^31 in two digits of 16 bits, the numerator A 2^31 < 2^63 and each
 * remainder in 64 bits. With dt = floor(d / 2^16) + 1 in (2^15, 2^16] (dt 2^16 > d) a digit
 * estimated by the 32-bit division of the remainder's top bits by dt is never high, and
 * short by at most 1 (first digit, <= 2^15: (T + 1/2) / (dt) < 1 of the quotient T) or 2
 * (second, < 2^16: (T + 1) / dt < 2): one test and two make them exact, the remainder
 * then below d 2^16 and below d. round(a 2^30 / b) = floor((q + 1) /
 * 2). The setting of d's top bit (already set) and the bound 2^30 on the result (a <= b)
 * change nothing; they state to an interval analysis what the normalisation guarantees.
 */
int32_t osf__fx_ratio_q30(uint32_t a, uint32_t b)
{
    uint32_t x = b;
    uint32_t s;
    uint32_t k;
    uint32_t d;
    uint32_t dt;
    uint32_t an;
    uint32_t t;
    uint32_t q;
    uint64_t dd;
    uint64_t r;
    s = ((x - 0x08000000u) >> 31) << 2; /* x < 2^27: 4 */
    x <<= s;
    k = ((x - 0x20000000u) >> 31) << 1; /* x < 2^29: 2 */
    x <<= k;
    s += k;
    k = (x - 0x40000000u) >> 31;        /* x < 2^30: 1 */
    x <<= k;
    s += k + 1u;
    d = (x << 1) | 0x80000000u;         /* [2^31, 2^32) */
    an = a << s;                        /* <= d */
    dt = (d >> 16) + 1u;
    dd = (uint64_t)d << 16;
    /* first digit: floor(A 2^31 / (d 2^16)), the numerator's top word is A / 2 */
    t = (an >> 1) / dt;
    r = ((uint64_t)an << 31) - (uint64_t)t * dd;
    if (r >= dd) {
        r -= dd;
        t++;
    }
    q = t << 16;
    /* second digit: floor(r / d), r < d 2^16 */
    t = (uint32_t)(r >> 16) / dt;
    r -= (uint64_t)t * (uint64_t)d;
    for (k = 0u; k < 2u; k++) {
        if (r >= (uint64_t)d) {
            r -= (uint64_t)d;
            t++;
        }
    }
    q = (q + t + 1u) >> 1; /* q + t <= 2^31 */
    q = (q < 0x40000000u) ? q : 0x40000000u;
    return (int32_t)q;
}

/* The cosine coefficients' magnitudes |OSF_FX_COS_C4| .. |OSF_FX_COS_C0|, Q60: their
 * signs alternate (C0 > 0, C1 < 0, ...), and so do the Horner partials'. */
static const uint64_t cos_mag[5] = {
    (uint64_t)OSF_FX_COS_C4, (uint64_t)-OSF_FX_COS_C3, (uint64_t)OSF_FX_COS_C2,
    (uint64_t)-OSF_FX_COS_C1, (uint64_t)OSF_FX_COS_C0};

/* Scaling and overflow: round(v / 2^n), ties up, for n in [1, 63] and a result below 2^32
 * (the caller's), in 32-bit halves: the quotient's low word plus the bit below it. Formed
 * from narrowed words, so the compiler keeps the result one word wide (rounded as a 64-bit
 * value and then narrowed, it widened it again in the products that use it). */
static inline uint32_t rnd_word(uint64_t v, uint32_t n)
{
    uint32_t n1 = n - 1u;
    return (uint32_t)(v >> n) + ((uint32_t)(v >> n1) & 1u);
}

/*
 * Cosine: the polynomial of osf_internal.h (OSF_COS_C0..C5 rounded to Q60), Horner in
 * t = x^2. Scaling and overflow: x <= pi/2 in Q30, x^2 exact in Q60 (< 2.47 x 2^60), t
 * rounded to Q29 (< 2^31); every partial sum |p| <= 1 stays Q60 in int64 (headroom 8).
 * For t in [0, 2.47] the partials' signs alternate as the coefficients' do (p5 = C5 < 0,
 * p4 in [2.41e-5, 2.48e-5], p3 in [-1.389e-3, -1.328e-3], p2 in [0.0382, 0.0417], p1 in
 * [-0.5, -0.397]), so each step p_{k-1} = C_{k-1} + p_k t is, in magnitudes, m_{k-1} =
 * |C_{k-1}| - round(m_k t) with m_k = |p_k| < 2^63: the product of the magnitudes rounded
 * half up by the 96-bit product (osf__fx_mulu32, shift 29), that is the signed product
 * rounded half away from zero. The last step gives p0 itself (its sign is C0's; it may dip
 * below 0 at pi/2). Result rounded to Q30 and clamped to [0, 1] (the fit may dip 2.2e-10
 * below 0 at pi/2).
 */
int32_t osf__fx_cos_q30(int32_t x_q30)
{
    int32_t x = (x_q30 > 0) ? x_q30 : 0;
    uint64_t x2;  /* Q60 */
    uint32_t t;   /* Q29 */
    int64_t m;    /* Q60, |p_k| while k >= 1, then p0 */
    int64_t c;    /* Q30 */
    uint32_t k;
    x = (x < OSF_FX_HALF_PI_Q30) ? x : OSF_FX_HALF_PI_Q30;
    x2 = (uint64_t)(uint32_t)x * (uint32_t)x;
    t = rnd_word(x2, 2 * OSF_FXQ_UNIT - OSF_FXQ_T);
    m = -OSF_FX_COS_C5;
    for (k = 0u; k < 5u; k++) {
        m = (int64_t)cos_mag[k] - (int64_t)osf__fx_mulu32((uint64_t)m, t, OSF_FXQ_T);
    }
    c = osf__fx_rnd(m, OSF_FXQ_POLY - OSF_FXQ_UNIT);
    c = (c > 0) ? c : 0;
    c = (c < OSF_FX_ONE_Q30) ? c : OSF_FX_ONE_Q30;
    return (int32_t)c;
}

/* Public cosine. Scaling and overflow: Q30 angle in (any int32: clamped to [0, pi/2]),
 * the Q30 cosine in [0, 2^30] rounded to Q26 (cannot overflow). */
osf_ratio osf_cos(osf_angle x)
{
    return (osf_ratio)osf__fx_rnd(osf__fx_cos_q30(x), OSF_FXQ_UNIT - OSF_Q_RATIO);
}

/*
 * The input against the table's envelope (integers are always finite: the *_NOT_FINITE
 * statuses cannot occur here), then the per-call terms into *c.
 * Scaling and overflow (inputs validated: v_i_min <= V <= v_i_max <= 400, 0 < rho <=
 * rho_max <= 1.6): V^2 exact in Q44 (<= 1.6e5, headroom 3.3); qv = V^2 rho back to Q44
 * (<= 2.56e5, headroom 2), then doubled exactly to Q45 (below 2^63: headroom 1.02);
 * rho1 = rho << (rho_shift + 1) is rho / rho_ref exactly in Q32 unsigned (< 1 since
 * rho <= rho_max < rho_ref); r = v_i_min / V in (0, 1] Q30 (osf__fx_ratio_q30); r^2
 * and r^2 cos rounded back to Q30, both in [0, 1], u1 = r^2 cos then doubled exactly into
 * Q31 unsigned (<= 2^31).
 */
osf_status osf__kernel_begin(const osf_table *t, const osf_input *in, osf__call *c)
{
    uint32_t v;
    uint64_t v2;
    int32_t r;
    int32_t r2;
    int32_t u1;
    if (!(in->v_i_mps >= t->v_i_min && in->v_i_mps <= t->v_i_max)) {
        return OSF_E_V_I_RANGE;
    }
    if (!(in->rho_kgpm3 >= t->rho_min && in->rho_kgpm3 <= t->rho_max)) {
        return OSF_E_RHO_RANGE;
    }
    if (!(in->gamma_from_vertical_rad >= 0 && in->gamma_from_vertical_rad <= t->gamma_max)) {
        return OSF_E_GAMMA_RANGE;
    }
    v = (uint32_t)in->v_i_mps;                               /* Q22, > 0 */
    v2 = (uint64_t)v * (uint64_t)v;                          /* Q44 */
    r = osf__fx_ratio_q30((uint32_t)t->v_i_min, v);          /* Q30 */
    r2 = (int32_t)osf__fx_mul(r, r, OSF_FXQ_UNIT);           /* Q30 */
    c->qv = osf__fx_mulu32(v2, (uint32_t)in->rho_kgpm3, OSF_Q_DENSITY) << 1; /* Q45 */
    c->rho1 = (uint32_t)in->rho_kgpm3 << (t->k.rho_shift + 1u); /* Q32, < 2^32 */
    u1 = (int32_t)osf__fx_mul(r2, osf__fx_cos_q30(in->gamma_from_vertical_rad),
                              OSF_FXQ_UNIT);                 /* Q30, [0, 2^30] */
    c->u1 = 2u * (uint32_t)u1;                               /* Q31, exact */
    return OSF_OK;
}

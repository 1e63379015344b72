/*
 * osf_predict_fixed.c - fixed kind: Eqs. 1, 2, 8, 9, 10 over every profile, flags,
 * envelope, and the cosine, in integers only. Same structure as osf_predict.c (double
 * and float); Q formats and ranges: the range table in osf_fixed.h.
 */
#include "osf_fixed.h"

#if defined(OSF_NUMERIC_FIXED)

/* ---------------------------------------------------------------- helpers */

int64_t osf__fx_mul64(int64_t a, int32_t b, uint32_t n)
{
    uint64_t ua = (a < 0) ? (0u - (uint64_t)a) : (uint64_t)a;
    uint32_t ub = (b < 0) ? (0u - (uint32_t)b) : (uint32_t)b;
    uint64_t r = osf__fx_mulu(ua, ub, n); /* |result| < 2^62 (caller) */
    return ((a < 0) != (b < 0)) ? -(int64_t)r : (int64_t)r;
}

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
 * Cosine: the polynomial of osf_internal.h (OSF_COS_C0..C5 rounded to Q60), Horner in
 * t = x^2. Scaling and overflow: x <= pi/2 in Q30, x^2 exact in Q60 (< 2.47 x 2^60), t
 * rounded to Q29 (< 2^31); every partial sum |p| <= 1 stays Q60 in int64 (headroom 8)
 * and p t is formed by osf__fx_mul64 (96-bit). Result rounded to Q30 and clamped to
 * [0, 1] (the fit may dip 2.2e-10 below 0 at pi/2).
 */
int32_t osf__fx_cos_q30(int32_t x_q30)
{
    int32_t x = (x_q30 > 0) ? x_q30 : 0;
    int64_t x2;   /* Q60 */
    int32_t t;    /* Q29 */
    int64_t p;    /* Q60 */
    int64_t c;    /* Q30 */
    x = (x < OSF_FX_HALF_PI_Q30) ? x : OSF_FX_HALF_PI_Q30;
    x2 = (int64_t)x * (int64_t)x;
    t = (int32_t)osf__fx_rnd(x2, 2 * OSF_FXQ_UNIT - OSF_FXQ_T);
    p = OSF_FX_COS_C5;
    p = OSF_FX_COS_C4 + osf__fx_mul64(p, t, OSF_FXQ_T);
    p = OSF_FX_COS_C3 + osf__fx_mul64(p, t, OSF_FXQ_T);
    p = OSF_FX_COS_C2 + osf__fx_mul64(p, t, OSF_FXQ_T);
    p = OSF_FX_COS_C1 + osf__fx_mul64(p, t, OSF_FXQ_T);
    p = OSF_FX_COS_C0 + osf__fx_mul64(p, t, OSF_FXQ_T);
    c = osf__fx_rnd(p, OSF_FXQ_POLY - OSF_FXQ_UNIT);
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

/* ---------------------------------------------------------------- per call */

/* Per-call terms shared by every profile. */
typedef struct {
    uint64_t qv;   /* rho V_i^2, Pa, Q44 */
    int32_t rho1;  /* rho / rho_ref, Q31 */
    int32_t u1;    /* cos(gamma) (v_i_min / V_i)^2, Q30 */
} call_terms;

static osf_status check_input(const osf_table *t, const osf_input *in)
{
    /* Integers are always finite: the *_NOT_FINITE statuses cannot occur here. */
    if (!(in->v_i_mps >= t->v_i_min && in->v_i_mps <= t->v_i_max)) {
        return OSF_E_V_I_RANGE;
    }
    if (!(in->rho_kgpm3 >= t->rho_min && in->rho_kgpm3 <= t->rho_max)) {
        return OSF_E_RHO_RANGE;
    }
    if (!(in->gamma_from_vertical_rad >= 0 && in->gamma_from_vertical_rad <= t->gamma_max)) {
        return OSF_E_GAMMA_RANGE;
    }
    return OSF_OK;
}

/*
 * Scaling and overflow (inputs validated: v_i_min <= V <= v_i_max <= 400, 0 < rho <=
 * rho_max <= 1.6): V^2 exact in Q44 (<= 1.6e5, headroom 3.3); qv = V^2 rho back to Q44
 * (<= 2.56e5, headroom 2); rho1 = rho << rho_shift is rho / rho_ref exactly in Q31
 * (< 1 since rho <= rho_max < rho_ref); r = v_i_min / V in (0, 1] Q30 by the 32-bit
 * division; r^2 and r^2 cos rounded back to Q30, both in [0, 1].
 */
static call_terms terms(const osf_table *t, const osf_input *in)
{
    call_terms c;
    uint32_t v = (uint32_t)in->v_i_mps;                          /* Q22, > 0 */
    uint64_t v2 = (uint64_t)v * (uint64_t)v;                     /* Q44 */
    int32_t r = osf__fx_div_q30((uint32_t)t->v_i_min, v);      /* Q30 */
    int32_t r2 = (int32_t)osf__fx_mul(r, r, OSF_FXQ_UNIT);       /* Q30 */
    uint32_t rho1;                                                /* Q31 */
    c.qv = osf__fx_mulu(v2, (uint32_t)in->rho_kgpm3, OSF_Q_DENSITY);
    rho1 = (uint32_t)in->rho_kgpm3 << t->rho_shift; /* < 2^31 */
    c.rho1 = (int32_t)rho1;
    c.u1 = (int32_t)osf__fx_mul(r2, osf__fx_cos_q30(in->gamma_from_vertical_rad), OSF_FXQ_UNIT);
    return c;
}

/*
 * Eq. 9: the quartic for Z >= 0, its linearisation for Z < 0. Scaling and overflow: Z is
 * Q26 in [-2, 1.2] (load-time envelope check, or the run-time check of
 * osf_profile_at); coefficients and partials Q28 with |p| <= 1.813 (headroom 4.4); each
 * Z p is exact in int64 (Q54) and rounded back to Q28; J in [0.101, 4.63] (headroom 1.7).
 */
static int32_t j_of_z(int32_t z)
{
    int32_t p; /* Horner partial, Q28 */
    if (z < 0) {
        return OSF_FX_ONE_Q28 - (int32_t)osf__fx_mul(OSF_FX_J1, z, OSF_Q_RATIO);
    }
    p = -OSF_FX_J4;
    p = -OSF_FX_J3 + (int32_t)osf__fx_mul(z, p, OSF_Q_RATIO);
    p = OSF_FX_J2 + (int32_t)osf__fx_mul(z, p, OSF_Q_RATIO);
    p = -OSF_FX_J1 + (int32_t)osf__fx_mul(z, p, OSF_Q_RATIO);
    return OSF_FX_ONE_Q28 + (int32_t)osf__fx_mul(z, p, OSF_Q_RATIO);
}

/* Flags: R_m and Z (Q26) against the table's Q26 copies of its thresholds. */
static uint32_t flags_of(const osf_table *t, osf_ratio r_m, osf_ratio z)
{
    uint32_t f = 0u;
    f |= (r_m > t->fl_rm_cutoff) ? OSF_FLAG_RM_ABOVE_CUTOFF : 0u;
    f |= (r_m < t->fl_rm_lo || r_m > t->fl_rm_hi) ? OSF_FLAG_RM_EXTRAPOLATED : 0u;
    f |= (z < t->fl_z_min) ? OSF_FLAG_Z_BELOW_FIT : 0u;
    f |= (z >= t->fl_z_max) ? OSF_FLAG_Z_ABOVE_FIT : 0u;
    return f;
}

/*
 * Eqs. 8 and 1 for one profile. Scaling and overflow: C_k = k_ck J is exact in Q56 int64
 * (<= 23.1, headroom 5.5), rounded to Q26 for the result (headroom 1.38) and to Q27 in
 * 32 unsigned bits for F_max (<= 23.1 < 32, headroom 1.38); qs = qv k_f (Q34, <= 2.56e8,
 * headroom 2.1) and F = qs C_k (Q30, <= 5.92e9, headroom 1.45) by the 96-bit product.
 */
static inline void eval(const osf_table *t, const osf_profile *p, const call_terms *c,
                        int32_t r_m, int32_t z, osf_profile_result *out)
{
    int32_t j = j_of_z(z); /* Q28, > 0 */
    int64_t ck56 = (int64_t)p->k_ck * (int64_t)j;
    uint32_t ck27 = (uint32_t)osf__fx_rnd(ck56, OSF_Q_K_CK + OSF_FXQ_J - OSF_FXQ_CK_F);
    /* qs = qv k_f, Q34 */
    uint64_t qs = osf__fx_mulu(c->qv, (uint32_t)p->k_f, OSF_FXQ_V2 + OSF_Q_K_F - OSF_FXQ_QS);
    out->r_m = r_m;
    out->z = z;
    /* J in (0.1, 4.63]: rounded Q28 -> Q26 in 32 unsigned bits (no wrap below 2^31) */
    {
        uint32_t j26 = ((uint32_t)j + 2u) >> 2u; /* Q28 -> Q26 (OSF_FXQ_J - OSF_Q_RATIO = 2) */
        out->j = (osf_ratio)j26;
    }
    out->c_k = (osf_ratio)osf__fx_rnd(ck56, OSF_Q_K_CK + OSF_FXQ_J - OSF_Q_RATIO);
    out->f_max = (osf_force)osf__fx_mulu(qs, ck27, OSF_FXQ_QS + OSF_FXQ_CK_F - OSF_Q_FORCE);
    out->flags = flags_of(t, r_m, z);
}

static osf_status check_call(const osf_table *t, const osf_input *in)
{
    osf_status st = osf__check_table(t, in);
    return (st != OSF_OK) ? st : check_input(t, in);
}

/*
 * Mean of count F values (each in [0, 5.92e9 x 2^30) < 2^63), rounded to nearest, with
 * 32-bit divisions only (count <= OSF_MAX_PROFILES <= 1024 < 2^16). Scaling and
 * overflow: the sum is kept as hi = sum(F >> 10) (<= 1024 x 2^53 = 2^63) and lo =
 * sum(F & 1023) (< 2^20); hi / n by four 16-bit long-division digits (each partial
 * dividend < n 2^16 <= 2^26); mean = (hi / n) 2^10 + ((hi % n) 2^10 + lo + n/2) / n.
 */
static int64_t mean_of(uint64_t hi, uint32_t lo, uint32_t n)
{
    uint64_t q = 0u;
    uint32_t rem = 0u;
    uint32_t i;
    uint32_t tail;
    uint64_t mean;
    for (i = 0u; i < 4u; i++) {
        uint32_t sh = 48u - 16u * i;
        uint64_t digit = (hi >> sh) & 0xFFFFu;
        uint32_t cur = (rem << 16) | (uint32_t)digit;
        uint32_t d = cur / n;
        rem = cur - d * n;
        q = (q << 16) | d;
    }
    tail = ((rem << 10) + lo + n / 2u) / n;
    mean = (q << 10) + tail;
    return (int64_t)mean;
}

/*
 * Scaling and overflow, per profile (range table): R_m = k_rm1 rho1 is Q57 in int64 (<= 10,
 * headroom 6.4) rounded to Q26; A = k_zr1 rho1 (Q25 x Q31) and B = k_zg1 u1 (Q26 x Q30) are
 * exact Q56 products (<= 16 and <= 18; the difference within [-18, 16], headroom 7.1),
 * Z = A - B rounded to Q26; the envelope keeps F_max (< 2^63) in uint64 and the mean's
 * sums as described at mean_of.
 */
osf_status osf_predict(const osf_table *table, const osf_input *input, osf_result *result)
{
    osf_status st;
    call_terms c;
    uint64_t sum_hi = 0u;
    uint32_t sum_lo = 0u;
    uint32_t i;

    if (result == NULL) {
        return OSF_E_NULL;
    }
    osf__zero_result(result);
    st = check_call(table, input);
    if (st != OSF_OK) {
        return st;
    }
    c = terms(table, input);
    result->envelope.flags = 0u;
    for (i = 0u; i < table->count; i++) {
        const osf_profile *p = &table->profile[i];
        osf_profile_result *r = &result->profile[i];
        /* Eq. 2 (Q57 -> Q26) and Eq. 10 in Q56: A = k_zr1 rho1 (<= 16), B = k_zg1 u1 (<= 18) */
        int32_t r_m = (int32_t)osf__fx_mul(p->k_rm1, c.rho1, OSF_FXQ_K_RM1 + OSF_FXQ_RHO1 -
                                                                 OSF_Q_RATIO); /* Q26 */
        int64_t a = (int64_t)p->k_zr1 * (int64_t)c.rho1;                   /* Q56 */
        int64_t b = (int64_t)p->k_zg1 * (int64_t)c.u1;                     /* Q56 */
        int32_t z = (int32_t)osf__fx_rnd(a - b, OSF_FXQ_Z56 - OSF_Q_RATIO); /* Q26 */
        uint64_t f;
        eval(table, p, &c, r_m, z, r);
        osf__envelope_add(&result->envelope, i, r->f_max, r->flags);
        f = (uint64_t)r->f_max;
        sum_hi += f >> 10;
        sum_lo += (uint32_t)(f & 1023u);
    }
    result->count = table->count;
    result->envelope.mean = mean_of(sum_hi, sum_lo, table->count);
    return OSF_OK;
}

/*
 * Scaling and overflow: A = k_zc R_m is exact in Q50 (k_zc <= 64 Q24, R_m <= 10 Q26:
 * <= 640, headroom 12.8); B = k_zg1 u1 (<= 18) rounded from Q56 to Q50; Z checked
 * against the hard range in Q50 before it is narrowed to Q26.
 */
osf_status osf_profile_at(const osf_table *table, uint32_t index, const osf_input *input,
                          osf_ratio r_m, osf_profile_result *out)
{
    osf_status st;
    call_terms c;
    const osf_profile *p;
    int64_t a;   /* Q50 */
    int64_t b;   /* Q50 */
    int64_t z50; /* Q50 */

    if (out == NULL) {
        return OSF_E_NULL;
    }
    osf__zero_profile(out);
    st = check_call(table, input);
    if (st != OSF_OK) {
        return st;
    }
    if (index >= table->count) {
        return OSF_E_INDEX;
    }
    if (!(r_m > 0 && r_m <= OSF_FX_R_M_MAX)) {
        return OSF_E_R_M_RANGE;
    }
    p = &table->profile[index];
    c = terms(table, input);
    a = (int64_t)p->k_zc * (int64_t)r_m;
    b = osf__fx_rnd((int64_t)p->k_zg1 * (int64_t)c.u1, OSF_FXQ_Z56 - OSF_FXQ_Z50);
    z50 = a - b;
    if (!(z50 >= OSF_FX_Z_HARD_MIN_Q50 && z50 <= OSF_FX_Z_HARD_MAX_Q50)) {
        return OSF_E_Z_RANGE;
    }
    eval(table, p, &c, r_m, (int32_t)osf__fx_rnd(z50, OSF_FXQ_Z50 - OSF_Q_RATIO), out);
    return OSF_OK;
}

#endif

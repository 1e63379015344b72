/* SPDX-License-Identifier: Apache-2.0 */
/*
 * osf_real.h - private to fsw/, double and float kinds: the real type's helpers and the
 * per-call and per-profile arithmetic of Eqs. 1, 2, 8, 9, 10 that the core's
 * osf_predict.c inlines (the kernel's predict half; its load half is osf_real_load.c).
 */
#ifndef OSF_REAL_H
#define OSF_REAL_H

#include <float.h>

#include "osf_internal.h"

#if defined(OSF_NUMERIC_DOUBLE)
#define OSF_R(x) (x)
#define OSF_REAL_MAX DBL_MAX
#else
#define OSF_R(x) ((osf_real)(x))
#define OSF_REAL_MAX FLT_MAX
#endif
#define OSF_K_ZERO OSF_R(0.0)
/* Finite test without libm: NaN fails every comparison, Inf fails the bound. */
#define OSF_IS_FINITE(x) ((x) == (x) && (x) <= OSF_REAL_MAX && (x) >= -OSF_REAL_MAX)

/** A binary64 bit pattern (finite) in the build's real type, correctly rounded. */
osf_param osf__f64_decode(uint64_t bits);

/** Per-call terms shared by every profile. */
typedef struct {
    osf_real u;   /* cos(gamma) / V_i^2, s^2/m^2 (gravity term of Eq. 10 per g D_ref) */
    osf_real qv;  /* rho V_i^2 = 2 q, Pa */
    osf_real rho; /* rho for R_m and Z: times members_open / members (osf__k_share) */
} osf__call;

/** The running sum of F_max for the envelope's mean. */
typedef struct {
    osf_real sum;
} osf__sum;

/** The input against the table's envelope (the statuses of osf_predict), then the
 *  per-call terms into *c (osf_real_call.c). */
osf_status osf__kernel_begin(const osf_table *t, const osf_input *in, osf__call *c);

/* osf_predict_cluster: members_open of the table's members share its mass, so R_m, and
 * with it the C_z term of Z, scale by k / N: one factor on the call's rho (F_max keeps the
 * true rho in qv). k == N multiplies by exactly 1, so osf_predict is this at k = N. */
static inline void osf__k_share(osf__call *c, uint32_t open, uint32_t members)
{
    c->rho *= (osf_real)open / (osf_real)members;
}

#if defined(OSF_NUMERIC_FLOAT)
/* A float's bit pattern as a uint32_t (C99 6.5.2.3: a union member read after another was
 * stored reinterprets its bytes). For +0 and positive finite floats the integer order is
 * the real order (IEEE 754 binary32, asserted: a sign bit, then a biased exponent above the
 * fraction), and their patterns are below 2^31, so the difference of two of them, taken
 * modulo 2^32, has bit 31 set exactly when the first is the smaller float. */
OSF_STATIC_ASSERT(FLT_RADIX == 2 && FLT_MANT_DIG == 24 && FLT_MAX_EXP == 128 &&
                      sizeof(osf_real) == sizeof(uint32_t),
                  float_is_ieee_binary32);
static inline uint32_t osf__f_bits(osf_real x)
{
    union {
        osf_real r;
        uint32_t u;
    } v;
    v.r = x;
    return v.u;
}

/* R_m's flags, float kind: from the signs of differences of bit patterns (R_m and its three
 * bounds are positive: the load's limits, and osf_profile_at's R_m check), branch-free and
 * with no FPU comparison; on the M4F a float comparison is two instructions (compare, then
 * move the FPU flags) before its conditional OR. */
static inline uint32_t osf__k_rm_flags(const osf_table *t, osf_real r_m)
{
    uint32_t b = osf__f_bits(r_m);
    uint32_t f = ((osf__f_bits(t->rm_cutoff) - b) >> 31) * OSF_FLAG_RM_ABOVE_CUTOFF;
    f |= (((b - osf__f_bits(t->rm_lo)) | (osf__f_bits(t->rm_hi) - b)) >> 31) *
         OSF_FLAG_RM_EXTRAPOLATED;
    return f;
}
#else
/* R_m's flags, double kind: one comparison and one conditional OR each, the two ends of the
 * range apart (no short-circuit branch between them). On 32-bit targets the bit patterns
 * of doubles take 64-bit differences and a trip through memory: the comparisons are
 * cheaper there. */
static inline uint32_t osf__k_rm_flags(const osf_table *t, osf_real r_m)
{
    uint32_t f = 0u;
    if (r_m > t->rm_cutoff) {
        f |= OSF_FLAG_RM_ABOVE_CUTOFF;
    }
    if (r_m < t->rm_lo) {
        f |= OSF_FLAG_RM_EXTRAPOLATED;
    }
    if (r_m > t->rm_hi) {
        f |= OSF_FLAG_RM_EXTRAPOLATED;
    }
    return f;
}
#endif

/*
 * Eqs. 8-10 and 1 for one profile at mass ratio r_m and scaling parameter z. Eq. 9: the
 * quartic for Z >= 0 and its linearization for Z < 0 (paper, section V.A), with
 * Z's flag on the same side: z_fit_min is in [-2, 0] and z_fit_max in (0, 1.2] (the load's
 * limits), so only a negative Z can be below the fit and only a non-negative one at or
 * above its end; one comparison each.
 */
static inline void osf__k_eval(const osf_table *t, const osf_profile *p, const osf__call *c,
                               osf_real r_m, osf_real z, osf_profile_result *out)
{
    uint32_t f = osf__k_rm_flags(t, r_m);
    osf_real j;
    osf_real ck;
    if (z < OSF_R(0.0)) {
        j = OSF_R(1.0) - OSF_R(OSF_J1) * z;
        if (z < t->z_fit_min) {
            f |= OSF_FLAG_Z_BELOW_FIT;
        }
    } else {
        j = OSF_R(1.0) +
            z * (-OSF_R(OSF_J1) +
                 z * (OSF_R(OSF_J2) + z * (-OSF_R(OSF_J3) + z * (-OSF_R(OSF_J4)))));
        if (z >= t->z_fit_max) {
            f |= OSF_FLAG_Z_ABOVE_FIT;
        }
    }
    ck = p->k.ck * j;
    out->r_m = r_m;
    out->z = z;
    out->j = j;
    out->c_k = ck;
    out->f_max = c->qv * p->k.f * ck;
    out->flags = f;
}

/* osf_predict, one profile: Eq. 2 (R_m = rho k_rm) and Eq. 10, then Eqs. 8, 9, 1. */
static inline void osf__k_predict(const osf_table *t, const osf_profile *p,
                                  const osf__call *c, osf_profile_result *out)
{
    osf_real r_m = p->k.rm * c->rho;
    osf_real z = p->k.zr * c->rho - p->k.zg * c->u;
    osf__k_eval(t, p, c, r_m, z, out);
}

/* osf_profile_at: R_m as given (finite, in (0, OSF_LIM_R_M_MAX]); Z into *z, checked
 * against the computable range at run time. */
static inline osf_status osf__k_at_z(const osf_profile *p, const osf__call *c, osf_ratio r_m,
                                     osf_ratio *z)
{
    if (!OSF_IS_FINITE(r_m)) {
        return OSF_E_R_M_NOT_FINITE;
    }
    if (!(r_m > OSF_R(0.0) && r_m <= OSF_R(OSF_LIM_R_M_MAX))) {
        return OSF_E_R_M_RANGE;
    }
    *z = p->k.zc * r_m - p->k.zg * c->u;
    if (!(*z >= OSF_R(OSF_Z_HARD_MIN) && *z <= OSF_R(OSF_Z_HARD_MAX))) {
        return OSF_E_Z_RANGE;
    }
    return OSF_OK;
}

static inline void osf__k_sum_add(osf__sum *s, osf_force f)
{
    s->sum += f;
}

static inline osf_force osf__k_mean(const osf__sum *s, uint32_t n)
{
    return s->sum / (osf_real)n;
}

#endif /* OSF_REAL_H */

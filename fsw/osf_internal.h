/*
 * osf_internal.h - private to fsw/: byte decoding, binary64 decoding, numeric helpers.
 */
#ifndef OSF_INTERNAL_H
#define OSF_INTERNAL_H

#include "osf.h"

/* Compile-time assert (C99: a negative array size is a constraint violation). */
#define OSF_STATIC_ASSERT(cond, name) typedef char osf_static_assert_##name[(cond) ? 1 : -1]

/* Little-endian field readers over a bounds-checked image (callers check length first). */
uint32_t osf__rd_u16(const uint8_t *p);
uint32_t osf__rd_u32(const uint8_t *p);
uint64_t osf__rd_u64(const uint8_t *p);

/** CRC-32 (IEEE 802.3, reflected, poly 0xEDB88320, init and final xor 0xFFFFFFFF). */
uint32_t osf__crc32(const uint8_t *data, size_t len);

/** True when a binary64 bit pattern is NaN or infinite. */
bool osf__f64_is_nonfinite(uint64_t bits);

/** Decode a binary64 bit pattern to the build's parameter type (finite input only). */
osf_param osf__f64_decode(uint64_t bits);

/*
 * Kind-specific part of osf_table_load, for the header's 13 and then each profile's 16
 * binary64 fields starting at f64, in three steps the loader calls one after the other
 * (not nested: each step gets the stack alone): decode and range-check the fields
 * (osf__load_*_fields); check the 4 precomputed fields against their sources
 * (osf__load_profile_derived: the failing field, OSF_FIELD_NONE if all agree); derive the
 * kernel constants and check the envelope (osf__load_profile_kernel; hdr_f64: the
 * header's fields, for the fixed kind's wide derivations). *bad names the failing field
 * (OSF_FIELD_NONE for OSF_E_ENVELOPE_Z). osf_table.c (double, float), osf_table_fixed.c.
 */
osf_status osf__load_header_fields(const uint8_t *f64, osf_table *t, osf_field *bad);
/* The field i places after first (the osf_field members of a block are contiguous). */
osf_field osf__field_at(osf_field first, uint32_t i);
osf_status osf__load_profile_fields(const uint8_t *f64, osf_profile *p, osf_field *bad);
osf_field osf__load_profile_derived(const uint8_t *f64, const osf_profile *p);
osf_status osf__load_profile_kernel(const uint8_t *hdr_f64, const uint8_t *f64,
                                    const osf_table *t, osf_profile *p, osf_field *bad);
/** After every profile: rm_lo / rm_hi = header factors x lowest / highest tested R_m. */
void osf__load_rm_range(const uint8_t *f64, osf_table *t);

/* round(m / 2^n) to nearest, ties to even, for n in [1, 64]: the one rounding of every
 * binary64 decode (the float kind's narrowing, the fixed kind's Q values). Two shifts and
 * a mask that wraps to all ones at n = 64, so no shift count reaches 64. */
static inline uint64_t osf__shr_rne(uint64_t m, uint32_t n)
{
    uint32_t n1 = n - 1u;
    uint64_t half = UINT64_C(1) << n1;
    uint64_t keep = (m >> n1) >> 1;
    uint64_t rem = m & ((half << 1) - 1u);
    if (rem > half || (rem == half && (keep & 1u) != 0u)) {
        keep++;
    }
    return keep;
}

/* osf_result.c: outputs zeroed and flagged OSF_FLAG_INVALID (every error path). */
void osf__zero_profile(osf_profile_result *r);
void osf__zero_result(osf_result *r);

/* osf_predict's envelope, one profile at a time (i = 0 starts it) from its F_max and flags,
 * passed by value so they stay in registers (through a result pointer the M4F reloads them:
 * 2 instructions a profile); the mean is the kind's own (its sum differs). */
static inline void osf__envelope_add(osf_envelope *e, uint32_t i, osf_force f,
                                     uint32_t flags)
{
    if (i == 0u || f > e->max) {
        e->max = f;
        e->max_index = i;
    }
    if (i == 0u || f < e->min) {
        e->min = f;
    }
    e->flags |= flags;
}

/*
 * Shared gate of predict and profile_at: OSF_E_NULL (t or in NULL), OSF_E_TABLE_INVALID
 * (not loaded, or count overwritten after load), else OSF_OK. Inline so that the caller's
 * analysis (and compiler) sees 1 <= count <= OSF_MAX_PROFILES afterwards.
 */
static inline osf_status osf__check_table(const osf_table *t, const osf_input *in)
{
    if (t == NULL || in == NULL) {
        return OSF_E_NULL;
    }
    if (t->magic_ok != OSF_TABLE_VALID || t->count == 0u ||
        t->count > (uint32_t)OSF_MAX_PROFILES) {
        return OSF_E_TABLE_INVALID;
    }
    return OSF_OK;
}

#if defined(OSF_NUMERIC_DOUBLE) || defined(OSF_NUMERIC_FLOAT)
#include <float.h>
#if defined(OSF_NUMERIC_DOUBLE)
#define OSF_R(x) (x)
#define OSF_REAL_MAX DBL_MAX
#define OSF_KIND_RTOL 1.0e-9 /* derived-constant check; image values are binary64 */
#else
#define OSF_R(x) ((osf_real)(x))
#define OSF_REAL_MAX FLT_MAX
#define OSF_KIND_RTOL 4.0e-6 /* a few binary32 roundings of the sources */
#endif
/* Finite test without libm: NaN fails every comparison, Inf fails the bound. */
#define OSF_IS_FINITE(x) ((x) == (x) && (x) <= OSF_REAL_MAX && (x) >= -OSF_REAL_MAX)
#endif

/* Eq. 9 coefficients (the paper's fit on 0 <= Z < 0.8). */
#define OSF_J1 1.813
#define OSF_J2 1.6522
#define OSF_J3 0.4933
#define OSF_J4 0.1205

/*
 * Cosine on [0, pi/2]: cos(x) = sum_k OSF_COS_Ck (x^2)^k, a minimax fit (Remez, absolute
 * error) of degree 5 in x^2. Worst |error| against libm cos over [0, pi/2]: 2.19e-10
 * (at x = 1.110); checked by tests/test_cos.c. The same coefficients serve every kind.
 */
#define OSF_COS_C0 0.99999999978065424
#define OSF_COS_C1 (-0.49999999358475111)
#define OSF_COS_C2 0.041666636258137886
#define OSF_COS_C3 (-0.0013888361400710876)
#define OSF_COS_C4 2.4760161361254592e-05
#define OSF_COS_C5 (-2.605149521106691e-07)
#define OSF_COS_MAX_ABS_ERR 2.2e-10
#define OSF_HALF_PI 1.5707963267948966

/* Keep a static helper of the table loader out of line: GCC would copy it into every
 * caller, which costs flash, and deepens one frame with every copy's locals. Load path
 * only (osf_predict inlines on purpose). The budgets are measured with GCC. */
#if defined(__GNUC__)
#define OSF_NOINLINE __attribute__((noinline))
#else
#define OSF_NOINLINE
#endif

#endif /* OSF_INTERNAL_H */

/* SPDX-License-Identifier: Apache-2.0 */
/*
 * test_fixed_wide.c - the load-time wide arithmetic (osf_fxw, fsw/osf_wide.c) as the fixed
 * kind uses it to derive its kernel constants (with division and rounding to Q, which only
 * that kind has), on the values the loader reads:
 *   - 1e5 random pairs of binary64 fields: products, quotients and differences within
 *     2^-60 (relative; differences relative to the larger operand) of long double, and
 *     the exact order;
 *   - the edges: zeros, equal and opposite operands, scaling, rounding to Q at 2^63;
 *   - every helper bit for bit at its carry and remainder edges against 128-bit integer
 *     arithmetic of the rules it documents;
 *   - rounding to Q at every shift with the kept, half and sticky bits set one by one.
 * The decode of the fields themselves: tests/test_decode_binary64.c.
 * Usage: test_fixed_wide
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "osf_test.h"
#include "osf_test_host.h"
#include "osf_wide.h"

#if !defined(OSF_NUMERIC_FIXED)
#error "test_fixed_wide: the fixed kind's suite (NUMERIC=fixed)"
#endif

static uint64_t rng_state = 0x9E3779B97F4A7C15ull;
static uint64_t rnd64(void) { return osf_test_rand64(&rng_state); }
static uint64_t rnd_pattern(void) { return osf_test_rand_binary64(&rng_state); }

/* A wide value from a binary64 pattern, through the loader's field reader (LE bytes). */
static void wide_of(osf_fxw *w, uint64_t bits)
{
    uint8_t le[8];
    int k;
    for (k = 0; k < 8; k++) {
        le[k] = (uint8_t)(bits >> (8 * k));
    }
    osf__fxw_field(w, le, 0u);
}

/* osf_fxw against long double: products, quotients, differences, rounding to Q. */
static void wide_arith(void)
{
    long double worst = 0;
    int i;
    for (i = 0; i < 100000; i++) {
        uint64_t ba = rnd_pattern(), bb = rnd_pattern();
        long double a = (long double)osf_test_f64(ba), b = (long double)osf_test_f64(bb);
        osf_fxw wa, wb;
        long double r[3], want[3];
        int k;
        osf_fxw w[3];
        wide_of(&wa, ba);
        wide_of(&wb, bb);
        osf__fxw_mul(&w[0], &wa, &wb);
        osf__fxw_div(&w[1], &wa, &wb);
        osf__fxw_sub(&w[2], &wa, &wb);
        want[0] = a * b;
        want[1] = a / b;
        want[2] = a - b;
        for (k = 0; k < 3; k++) {
            long double e;
            r[k] = ldexpl((long double)(((uint64_t)w[k].hi << 32) | w[k].lo), w[k].e) *
                   (w[k].neg ? -1.0L : 1.0L);
            e = fabsl(r[k] - want[k]) / fabsl(want[k]);
            if (k == 2) {
                /* subtraction: relative to the larger operand (cancellation) */
                e = fabsl(r[k] - want[k]) / (fabsl(a) > fabsl(b) ? fabsl(a) : fabsl(b));
            }
            worst = e > worst ? e : worst;
            if (!(e <= 0x1p-60L)) {
                OSF_CHECK(0, "fxw op %d on %.17Lg, %.17Lg: %.20Lg want %.20Lg", k, a, b, r[k],
                          want[k]);
            }
        }
        OSF_CHECK(osf__fxw_cmp(&wa, &wb) == (a < b ? -1 : a > b ? 1 : 0), "fxw_cmp %.17Lg %.17Lg",
                  a, b);
    }
    printf("measured osf_fxw mul/div/sub: worst relative error vs long double %.3Lg\n", worst);
}

/* The wide values at their edges: zeros, equal and opposite operands, a rounding that
 * lands on 2^63 (refused), scaling zero. */
static long double wv(const osf_fxw *w)
{
    return ldexpl((long double)(((uint64_t)w->hi << 32) | w->lo), w->e) * (w->neg ? -1.0L : 1.0L);
}

static void wide_edges(void)
{
    osf_fxw z, a, b, r;
    int64_t v = 5;
    osf__fxw_q(&z, 0, 0u);
    osf__fxw_q(&a, 3, 1u);  /* 1.5 */
    osf__fxw_q(&b, -5, 2u); /* -1.25 */
    osf__fxw_mul(&r, &z, &a);
    OSF_CHECK(wv(&r) == 0.0L, "0 x 1.5 = 0");
    osf__fxw_mul(&r, &a, &z);
    OSF_CHECK(wv(&r) == 0.0L, "1.5 x 0 = 0");
    osf__fxw_mul(&r, &a, &b);
    OSF_CHECK(wv(&r) == -1.875L, "1.5 x -1.25 = %.20Lg", wv(&r));
    osf__fxw_div(&r, &z, &a);
    OSF_CHECK(wv(&r) == 0.0L, "0 / 1.5 = 0");
    osf__fxw_div(&r, &b, &a);
    OSF_CHECK(fabsl(wv(&r) + 1.25L / 1.5L) <= 0x1p-62L, "-1.25 / 1.5 = %.20Lg", wv(&r));
    osf__fxw_sub(&r, &a, &z);
    OSF_CHECK(wv(&r) == 1.5L, "1.5 - 0 = 1.5");
    osf__fxw_sub(&r, &z, &a);
    OSF_CHECK(wv(&r) == -1.5L, "0 - 1.5 = -1.5");
    osf__fxw_sub(&r, &z, &b);
    OSF_CHECK(wv(&r) == 1.25L, "0 - -1.25 = 1.25, got %.20Lg", wv(&r));
    osf__fxw_sub(&r, &b, &z);
    OSF_CHECK(wv(&r) == -1.25L, "-1.25 - 0 = -1.25");
    osf__fxw_sub(&r, &a, &a);
    OSF_CHECK(wv(&r) == 0.0L, "1.5 - 1.5 = 0");
    osf__fxw_sub(&r, &a, &b);
    OSF_CHECK(wv(&r) == 2.75L, "1.5 - -1.25 = %.20Lg", wv(&r));
    osf__fxw_sub(&r, &b, &a);
    OSF_CHECK(wv(&r) == -2.75L, "-1.25 - 1.5 = %.20Lg", wv(&r));
    OSF_CHECK(osf__fxw_cmp(&z, &z) == 0 && osf__fxw_cmp(&a, &a) == 0 && osf__fxw_cmp(&b, &b) == 0,
              "cmp of equal values");
    OSF_CHECK(osf__fxw_cmp(&z, &a) == -1 && osf__fxw_cmp(&a, &z) == 1 && osf__fxw_cmp(&z, &b) == 1 &&
                  osf__fxw_cmp(&b, &z) == -1 && osf__fxw_cmp(&b, &a) == -1,
              "cmp across zero and sign");
    {
        osf_fxw c;
        osf__fxw_q(&c, -1, 0u); /* -1 > -1.25: same sign, smaller magnitude */
        OSF_CHECK(osf__fxw_cmp(&c, &b) == 1 && osf__fxw_cmp(&b, &c) == -1, "cmp of negatives");
        osf__fxw_q(&c, 7, 3u); /* 0.875 vs 1.5: exponent decides */
        OSF_CHECK(osf__fxw_cmp(&c, &a) == -1, "cmp by exponent");
        osf__fxw_q(&c, 13, 3u); /* 1.625 vs 1.5: same exponent, mantissa decides */
        OSF_CHECK(osf__fxw_cmp(&c, &a) == 1 && osf__fxw_cmp(&a, &c) == -1, "cmp by mantissa");
    }
    r = z;
    osf__fxw_scale2(&r, 5);
    OSF_CHECK(wv(&r) == 0.0L && r.hi == 0u && r.lo == 0u, "0 x 2^5 stays 0");
    r = a;
    osf__fxw_scale2(&r, -3);
    OSF_CHECK(wv(&r) == 0.1875L, "1.5 x 2^-3");
    OSF_CHECK(osf__fxw_to_q(&z, 40u, &v) && v == 0, "0 to Q40");
    OSF_CHECK(osf__fxw_to_q(&b, 2u, &v) && v == -5, "-1.25 to Q2 = -5, got %lld", (long long)v);
    r = a;
    osf__fxw_scale2(&r, 64); /* 1.5 x 2^64 >= 2^63 */
    v = 7;
    OSF_CHECK(!osf__fxw_to_q(&r, 0u, &v) && v == 7, "1.5 x 2^64 to Q0: refused");
    osf__fxw_scale2(&r, -4); /* 1.5 x 2^60 fits */
    OSF_CHECK(osf__fxw_to_q(&r, 0u, &v) && v == 3 * (INT64_C(1) << 59), "1.5 x 2^60 to Q0");
    /* (2^32 + 1)(2^32 - 1) / 2 = 2^63 - 1/2: rounds (tie, to even) to 2^63, refused */
    {
        osf_fxw p, q2;
        osf__fxw_q(&p, (INT64_C(1) << 32) + 1, 0u);
        osf__fxw_q(&q2, (INT64_C(1) << 32) - 1, 0u);
        osf__fxw_mul(&r, &p, &q2);
        osf__fxw_scale2(&r, -1);
        v = 7;
        OSF_CHECK(!osf__fxw_to_q(&r, 0u, &v) && v == 7, "2^63 - 1/2 rounds to 2^63: refused");
        osf__fxw_scale2(&r, -1);
        OSF_CHECK(osf__fxw_to_q(&r, 0u, &v) && v == INT64_C(1) << 62,
                  "2^62 - 1/4 rounds to 2^62: got %lld", (long long)v);
    }
}

/*
 * The wide helpers bit for bit at their carry and remainder edges (osf_fixed.h: "rounded
 * once"), against 128-bit integer arithmetic of the rules the helpers document:
 *   mul  the 128-bit product of the mantissas, normalised to bit 127, its top 64 bits
 *        rounded half up on bit 63 of the low word (a carry out of 2^64 - 1 gives 2^63,
 *        exponent + 1); exponent a.e + b.e + 64
 *   div  q = floor(A 2^63 / b.m), A = a.m (a.m >= b.m) or 2 a.m (exponent - 1), rounded
 *        up when twice the remainder >= b.m; exponent a.e - b.e - 63
 *   sub  the larger magnitude halved, the smaller shifted right by one more than the
 *        exponent difference (both truncated), added or subtracted, renormalised
 *   to_q round(m 2^(e + q)) ties to even, refused from 2^63 on
 * Mantissas with every 32-bit half at 0, 1, 2^31 - 1, 2^31, 2^32 - 1 (the partial
 * products' carries), plus random ones.
 */
__extension__ typedef unsigned __int128 u128;

static osf_fxw fxw_make(uint64_t m, int e, int neg)
{
    osf_fxw w;
    w.hi = (uint32_t)(m >> 32);
    w.lo = (uint32_t)m;
    w.e = (int16_t)e;
    w.neg = (uint16_t)neg;
    return w;
}

static uint64_t fxw_m(const osf_fxw *w) { return ((uint64_t)w->hi << 32) | w->lo; }

static int fxw_same(const osf_fxw *got, uint64_t m, int e, int neg)
{
    if (m == 0u) {
        return fxw_m(got) == 0u;
    }
    return fxw_m(got) == m && got->e == e && (got->neg != 0u) == (neg != 0);
}

/* u128 normalised so that bit 127 is set; *e adjusted */
static u128 norm128(u128 p, int *e)
{
    while (p != 0u && (p >> 127) == 0u) {
        p <<= 1;
        (*e)--;
    }
    return p;
}

static void wide_exact_pair(uint64_t ma, int ea, int na, uint64_t mb, int eb, int nb)
{
    osf_fxw a = fxw_make(ma, ea, na), b = fxw_make(mb, eb, nb), r;
    /* mul */
    {
        int e = ea + eb + 64;
        u128 p = norm128((u128)ma * mb, &e);
        uint64_t hi = (uint64_t)(p >> 64), lo = (uint64_t)p;
        if ((lo >> 63) != 0u) {
            hi++;
            if (hi == 0u) {
                hi = UINT64_C(1) << 63;
                e++;
            }
        }
        osf__fxw_mul(&r, &a, &b);
        OSF_CHECK(fxw_same(&r, hi, e, na ^ nb), "fxw_mul %016llx 2^%d x %016llx 2^%d: got %016llx 2^%d",
                  (unsigned long long)ma, ea, (unsigned long long)mb, eb,
                  (unsigned long long)fxw_m(&r), (int)r.e);
    }
    /* div */
    {
        int e = ea - eb - 63;
        u128 num = (u128)ma << 63, q, rem;
        if (ma < mb) {
            num <<= 1;
            e--;
        }
        q = num / mb;
        rem = num % mb;
        if (2u * rem >= mb) {
            q++;
        }
        osf__fxw_div(&r, &a, &b);
        OSF_CHECK(q < ((u128)1 << 64) && fxw_same(&r, (uint64_t)q, e, na ^ nb),
                  "fxw_div %016llx / %016llx: got %016llx 2^%d want %016llx 2^%d",
                  (unsigned long long)ma, (unsigned long long)mb, (unsigned long long)fxw_m(&r),
                  (int)r.e, (unsigned long long)(uint64_t)q, e);
    }
    /* sub: a - b */
    {
        int a_big = ea > eb || (ea == eb && ma >= mb);
        uint64_t mbig = a_big ? ma : mb, msmall = a_big ? mb : ma;
        int ebig = a_big ? ea : eb, esmall = a_big ? eb : ea;
        int sbig = a_big ? na : !nb, ssmall = a_big ? !nb : na;
        unsigned d = (unsigned)(ebig - esmall);
        u128 big = mbig >> 1, small = d + 1u >= 64u ? 0u : msmall >> (d + 1u), m;
        int e = ebig + 1, neg = sbig;
        m = sbig == ssmall ? big + small : big - small;
        e += 64; /* as a 128-bit value with bit 127 set, then the top 64 bits */
        m = norm128(m << 64, &e);
        e -= 64;
        osf__fxw_sub(&r, &a, &b);
        OSF_CHECK(fxw_same(&r, (uint64_t)(m >> 64), e, neg),
                  "fxw_sub %016llx 2^%d (%d) - %016llx 2^%d (%d): got %016llx 2^%d (%d) want %016llx 2^%d",
                  (unsigned long long)ma, ea, na, (unsigned long long)mb, eb, nb,
                  (unsigned long long)fxw_m(&r), (int)r.e, (int)r.neg,
                  (unsigned long long)(uint64_t)(m >> 64), e);
    }
    /* to_q at every shift around the int64 edges and the half */
    {
        int n;
        for (n = -2; n <= 67; n++) {
            /* a 2^q with e + q = -n */
            int q = -n - ea;
            int64_t v = 7;
            bool ok;
            if (q < 0 || q > 127) {
                continue;
            }
            ok = osf__fxw_to_q(&a, (uint32_t)q, &v);
            if (n <= 0) {
                OSF_CHECK(!ok && v == 7, "fxw_to_q %016llx 2^%d q%d >= 2^63: refused",
                          (unsigned long long)ma, ea, q);
            } else {
                u128 keep = n >= 64 ? 0u : (u128)(ma >> n);
                u128 rem = n >= 64 ? (u128)ma : (u128)(ma & ((UINT64_C(1) << n) - 1u));
                u128 half = (u128)1 << (n - 1);
                if (rem > half || (rem == half && (keep & 1u) != 0u)) {
                    keep++;
                }
                if (keep > (u128)INT64_MAX) {
                    OSF_CHECK(!ok && v == 7, "fxw_to_q %016llx >> %d: refused", (unsigned long long)ma, n);
                } else {
                    int64_t want = na ? -(int64_t)keep : (int64_t)keep;
                    OSF_CHECK(ok && v == want, "fxw_to_q %016llx >> %d (neg %d): got %lld want %lld",
                              (unsigned long long)ma, n, na, (long long)v, (long long)want);
                }
            }
        }
    }
}

static void wide_exact(void)
{
    static const uint32_t halves[] = {0u, 1u, 0x7FFFFFFFu, 0x80000000u, 0xFFFFFFFFu};
    uint64_t ms[32];
    unsigned n = 0, i, j;
    for (i = 0; i < 5; i++) {
        for (j = 0; j < 5; j++) {
            uint64_t m = ((uint64_t)halves[i] << 32) | halves[j];
            if ((m >> 63) != 0u) {
                ms[n++] = m;
            }
        }
    }
    ms[n++] = UINT64_C(0xB504F333F9DE6484); /* sqrt(2) 2^63 */
    ms[n++] = UINT64_C(0xAAAAAAAAAAAAAAAB); /* 4/3 2^63, rounded up */
    ms[n++] = UINT64_C(0xFFFFFFFDFFFFFFFF); /* over 2^63: a remainder 2^63 - 2^33 - 1, whose
                                               first digit estimate is 2 low (osf_wide.c) */
    ms[n++] = UINT64_C(0xFFFF800000000000); /* over 2^63: exactly 2 - 2^-16, the estimate 2
                                               low and the remainder then exactly 2d, d, 0 */
    ms[n++] = UINT64_C(0xFFFFFFFFFFFFFFFE); /* halved: INT64_MAX exactly, the largest Q value */
    for (i = 0; i < n; i++) {
        for (j = 0; j < n; j++) {
            static const int des[] = {0, 1, 31, 32, 61, 62, 63, 64, 65};
            unsigned k;
            for (k = 0; k < sizeof des / sizeof des[0]; k++) {
                wide_exact_pair(ms[i], 3 + des[k], 0, ms[j], 3, (int)(k & 1u));
                wide_exact_pair(ms[i], -3, (int)(k & 1u), ms[j], -3 + des[k], 1);
            }
        }
    }
    for (i = 0; i < 20000; i++) {
        uint64_t a = rnd64() | (UINT64_C(1) << 63), b = rnd64() | (UINT64_C(1) << 63);
        int ea = (int)(rnd64() % 140u) - 70, eb = (int)(rnd64() % 140u) - 70;
        wide_exact_pair(a, ea, (int)(rnd64() & 1u), b, eb, (int)(rnd64() & 1u));
    }
}

/*
 * Rounding to Q (osf__fxw_to_q) decided by the low bits alone: round(m / 2^n) to nearest,
 * ties to even, for every shift n in [1, 64] (m 2^-n to Q0) of mantissas built bit by bit
 * as keep 2^n + half 2^(n-1) + rest: keep's two low bits 00, 01, 10 and 11 (the tie goes
 * to even: down on 00 and 10, up on 01 and 11), the half bit clear or set, and rest 0 (an
 * exact tie), one bit at 0, 31, 32 (the two sides of the 32-bit word boundary, where the
 * shifts above 32 look only at the high word for the kept and half bits) or n - 2, or all
 * n - 1 bits below the half. The expected value is integer arithmetic on the parts (keep,
 * plus 1 when half is set and rest != 0 or keep is odd), not a shift of m; both signs.
 */
static void wide_to_q_rounding_bits(void)
{
    unsigned n;
    for (n = 1u; n <= 64u; n++) {
        const unsigned rest_bits[] = {0u, 31u, 32u, n - 2u};
        uint64_t keep_top = n == 64u ? 0u : UINT64_C(1) << (63u - n); /* bit 63 of m */
        unsigned low, half, r;
        for (low = 0u; low < 4u; low++) {
            /* keep in [2^(63-n), 2^(64-n)) with the low bits given (where it has them) */
            uint64_t keep;
            if (n == 64u) {
                keep = 0u;
            } else if (n == 63u) {
                keep = 1u;
            } else {
                keep = keep_top | low;
            }
            for (half = 0u; half < 2u; half++) {
                for (r = 0u; r < 6u; r++) {
                    uint64_t rest = 0u, m, want;
                    int neg;
                    if (r >= 1u && r <= 4u) {
                        if (rest_bits[r - 1u] >= n - 1u) {
                            continue; /* not below the half bit */
                        }
                        rest = UINT64_C(1) << rest_bits[r - 1u];
                    } else if (r == 5u) {
                        if (n < 2u) {
                            continue;
                        }
                        rest = (UINT64_C(1) << (n - 1u)) - 1u;
                    }
                    m = (n == 64u ? 0u : keep << n) | ((uint64_t)half << (n - 1u)) | rest;
                    if ((m >> 63) == 0u) {
                        continue; /* n = 64 with the half bit clear: not a wide mantissa */
                    }
                    want = keep + ((half != 0u && (rest != 0u || (keep & 1u) != 0u)) ? 1u : 0u);
                    for (neg = 0; neg < 2; neg++) {
                        osf_fxw a = fxw_make(m, -(int)n, neg);
                        int64_t v = 7;
                        int64_t w = neg ? -(int64_t)want : (int64_t)want;
                        OSF_CHECK(osf__fxw_to_q(&a, 0u, &v) && v == w,
                                  "to_q %016llx 2^-%u (keep %llx, half %u, rest %llx, neg %d): "
                                  "got %lld want %lld",
                                  (unsigned long long)m, n, (unsigned long long)keep, half,
                                  (unsigned long long)rest, neg, (long long)v, (long long)w);
                    }
                }
            }
        }
    }
}

int main(void)
{
    wide_arith();
    wide_edges();
    wide_exact();
    wide_to_q_rounding_bits();
    return osf_test_end("test_fixed_wide");
}

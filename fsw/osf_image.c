/*
 * osf_image.c - byte-level decoding of the table image: integers, CRC-32, binary64.
 * Integer code only, so every numeric kind and byte order decodes the same image.
 */
#include "osf_internal.h"

uint32_t osf__rd_u16(const uint8_t *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8);
}

uint32_t osf__rd_u32(const uint8_t *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) |
           ((uint32_t)p[3] << 24);
}

uint64_t osf__rd_u64(const uint8_t *p)
{
    return (uint64_t)osf__rd_u32(p) | ((uint64_t)osf__rd_u32(p + 4) << 32);
}

/* Bitwise CRC-32: 8 iterations per byte, no 1 KiB table in RAM or flash. */
uint32_t osf__crc32(const uint8_t *data, size_t len)
{
    uint32_t crc = 0xFFFFFFFFu;
    size_t i;
    for (i = 0u; i < len; i++) {
        uint32_t k;
        crc ^= (uint32_t)data[i];
        for (k = 0u; k < 8u; k++) {
            uint32_t mask = 0u - (crc & 1u);
            crc = (crc >> 1) ^ (0xEDB88320u & mask);
        }
    }
    return crc ^ 0xFFFFFFFFu;
}

#define F64_EXP_MASK 0x7FFu
#define F64_FRAC_MASK 0x000FFFFFFFFFFFFFULL

bool osf__f64_is_nonfinite(uint64_t bits)
{
    return (uint32_t)((bits >> 52) & F64_EXP_MASK) == F64_EXP_MASK;
}

#if defined(OSF_NUMERIC_DOUBLE)

osf_param osf__f64_decode(uint64_t bits)
{
    union {
        uint64_t u;
        double d;
    } pun;
    pun.u = bits;
    return pun.d;
}

#elif defined(OSF_NUMERIC_FLOAT)

/*
 * binary64 -> binary32 bit pattern, round to nearest, ties to even, in integer
 * arithmetic (an FPU-only-single target has no double hardware). Overflow gives
 * +-Inf, which the range checks reject; tiny values go subnormal or to zero.
 */
static uint32_t f64_to_f32_bits(uint64_t bits)
{
    uint32_t sign = (uint32_t)(bits >> 63) << 31;
    int32_t exp = (int32_t)(uint32_t)((bits >> 52) & F64_EXP_MASK);
    uint64_t sig = bits & F64_FRAC_MASK;
    int32_t biased;
    uint32_t shift;
    uint64_t keep;

    if (exp == 0 && sig == 0u) {
        return sign;
    }
    if (exp == 0) {
        /* binary64 subnormal: far below binary32's range, rounds to zero */
        return sign;
    }
    sig |= 1ULL << 52;
    biased = exp - 1023 + 127;
    if (biased >= 255) {
        return sign | 0x7F800000u;
    }
    shift = 29u;
    if (biased < 1) {
        int32_t extra = 1 - biased;
        if (extra > 30) {
            return sign; /* below half the smallest subnormal */
        }
        shift += (uint32_t)extra;
        biased = 0;
    }
    keep = osf__shr_rne(sig, shift);
    if (biased == 0) {
        /* subnormal; a carry into bit 23 yields the smallest normal, as it should */
        return sign | (uint32_t)keep;
    }
    if (keep == (1ULL << 24)) {
        keep >>= 1;
        biased++;
        if (biased >= 255) {
            return sign | 0x7F800000u;
        }
    }
    return sign | ((uint32_t)biased << 23) | ((uint32_t)keep & 0x007FFFFFu);
}

osf_param osf__f64_decode(uint64_t bits)
{
    union {
        uint32_t u;
        float f;
    } pun;
    pun.u = f64_to_f32_bits(bits);
    return pun.f;
}

#endif

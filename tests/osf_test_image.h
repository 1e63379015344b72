/*
 * osf_test_image.h - test-side reading and patching of OSFT images, written from the
 * README byte map and the CRC-32 definition (reflected 0xEDB88320), independent of fsw/.
 */
#ifndef OSF_TEST_IMAGE_H
#define OSF_TEST_IMAGE_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

static inline uint32_t osft_rd32(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static inline void osft_put32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)v;
    p[1] = (uint8_t)(v >> 8);
    p[2] = (uint8_t)(v >> 16);
    p[3] = (uint8_t)(v >> 24);
}

static inline double osft_rdf64(const uint8_t *p)
{
    uint64_t u = (uint64_t)osft_rd32(p) | (uint64_t)osft_rd32(p + 4) << 32;
    double d;
    memcpy(&d, &u, sizeof(d));
    return d;
}

static inline void osft_put_f64(uint8_t *p, double d)
{
    uint64_t u;
    memcpy(&u, &d, sizeof(u));
    osft_put32(p, (uint32_t)u);
    osft_put32(p + 4, (uint32_t)(u >> 32));
}

static inline uint32_t osft_crc32(const uint8_t *d, size_t n)
{
    uint32_t crc = 0xFFFFFFFFu;
    size_t i;
    int k;
    for (i = 0; i < n; i++) {
        crc ^= d[i];
        for (k = 0; k < 8; k++) crc = (crc & 1u) ? (crc >> 1) ^ 0xEDB88320u : crc >> 1;
    }
    return ~crc;
}

/* Re-seal an image after patching it: CRC over all bytes before the last four. */
static inline void osft_fix_crc(uint8_t *img, size_t len)
{
    osft_put32(img + len - 4, osft_crc32(img, len - 4));
}

#endif /* OSF_TEST_IMAGE_H */

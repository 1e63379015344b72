/*
 * Host port (x86-64): nanoseconds of
 * CLOCK_MONOTONIC, low 32 bits (wraps after 4.29 s; differences stay right).
 */
#include <time.h>

#include "osf_port.h"

const char *osf_port_counter_unit(void)
{
    return "ns (CLOCK_MONOTONIC)";
}

uint32_t osf_port_elapsed(uint32_t t0, uint32_t t1)
{
    return t1 - t0;
}

void osf_port_counter_init(void)
{
}

uint32_t osf_port_counter(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint32_t)((uint64_t)ts.tv_sec * 1000000000u + (uint64_t)ts.tv_nsec);
}

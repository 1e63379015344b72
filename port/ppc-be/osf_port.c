/*
 * PowerPC port (32-bit, big-endian; Linux user mode under qemu-ppc): the time base, low
 * 32 bits (mftb is readable from user mode). It ticks at the board's time-base frequency,
 * a fixed fraction of the core clock, not once per cycle.
 */
#include "osf_port.h"

const char *osf_port_counter_unit(void)
{
    return "time-base ticks (mftb)";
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
    uint32_t tb;
    __asm__ volatile("mftb %0" : "=r"(tb));
    return tb;
}

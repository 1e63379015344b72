/*
 * RISC-V port (machine mode, as QEMU virt runs with -bios none): mcycle, low 32 bits.
 * Under QEMU with -icount shift=0 mcycle advances one per retired instruction.
 */
#include "osf_port.h"

const char *osf_port_counter_unit(void)
{
    return "cycles (mcycle)";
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
    uint32_t c;
    __asm__ volatile("csrr %0, mcycle" : "=r"(c));
    return c;
}

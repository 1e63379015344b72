/*
 * Cortex-M3/M4 port: the cycle counter is the DWT's CYCCNT (ARMv7-M architecture manual,
 * C1.8): enable trace in DEMCR, clear CYCCNT, set CYCCNTENA. QEMU does not model the DWT.
 */
#include "osf_port.h"

#define DEMCR (*(volatile uint32_t *)0xE000EDFCu)
#define DWT_CTRL (*(volatile uint32_t *)0xE0001000u)
#define DWT_CYCCNT (*(volatile uint32_t *)0xE0001004u)
#define DEMCR_TRCENA (1u << 24)
#define DWT_CTRL_CYCCNTENA 1u

const char osf_port_counter_unit[] = "cycles (DWT CYCCNT)";

void osf_port_counter_init(void)
{
    DEMCR |= DEMCR_TRCENA;
    DWT_CYCCNT = 0u;
    DWT_CTRL |= DWT_CTRL_CYCCNTENA;
}

uint32_t osf_port_counter(void)
{
    return DWT_CYCCNT;
}

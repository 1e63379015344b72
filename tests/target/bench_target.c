/* SPDX-License-Identifier: Apache-2.0 */
/*
 * bench_target.c - the measured calls of the target budgets.
 *
 * Pass 1 brackets every measured call with osf_bench_mark(); port/insn-count.awk counts,
 * in QEMU's one-line-per-instruction trace, the instructions executed inside the flight
 * module (and any libgcc helper it calls) between consecutive marks. Call order
 * (port/bench-metrics.awk relies on it):
 *   call 0: osf_table_load(osft_t16)       call 1: osf_table_load(osft_t8)
 *   call 2+2i: osf_predict(t16, input i)   call 3+2i: osf_predict(t8, input i)
 *   call 2+2n (n inputs, after the "calls" count): osf_table_load(osft_t32), the largest
 *   call 3+2n: osf_table_verify(t16)       call 4+2n: osf_table_verify(t8)
 *   call 5+2n+i: osf_predict(t32, input i), the longest call a default build can make
 * Pass 2 runs the same calls between two reads of the port's counter (osf_port.h) and
 * prints the differences ("hook" lines): cycles on hardware; under QEMU with -icount
 * shift=0, instructions (RV32 mcycle) or instructions / 40 (Cortex-M SysTick), a
 * cross-check of the trace count.
 * Pass 3 paints 4 KiB below the stack pointer, makes each call and reports the deepest
 * word it changed: the measured stack, to hold against the static worst case.
 */
#include <stdint.h>
#include <stdio.h>

#include "lib/osfh_kind.h"
#include "osf.h"
#include "osf_port.h"
#include "target_tables.h"

#define PAINT_WORDS 1024u
#define PAINT 0xA5C3E1F7u

static osf_table tab16;
static osf_table tab8;
static osf_table tab32;
static osf_result res;
static osf_input inputs[OSFT_INPUTS];
static int failures;

/* The trace marker: its first instruction's address is what the counter looks for. */
__attribute__((noinline)) void osf_bench_mark(void)
{
    __asm__ volatile("" ::: "memory");
}

static void expect_ok(osf_status st, const char *what, int i)
{
    if (st != OSF_OK) {
        printf("FAIL %s %d: %s\n", what, i, osf_status_name(st));
        failures++;
    }
}

static void pass_trace(void)
{
    int i;
    osf_bench_mark();
    expect_ok(osf_table_load(osft_t16, osft_t16_len, &tab16, NULL), "load t16", 0);
    osf_bench_mark();
    expect_ok(osf_table_load(osft_t8, osft_t8_len, &tab8, NULL), "load t8", 0);
    osf_bench_mark();
    for (i = 0; i < OSFT_INPUTS; i++) {
        expect_ok(osf_predict(&tab16, &inputs[i], &res), "predict t16", i);
        osf_bench_mark();
        expect_ok(osf_predict(&tab8, &inputs[i], &res), "predict t8", i);
        osf_bench_mark();
    }
    expect_ok(osf_table_load(osft_t32, osft_t32_len, &tab32, NULL), "load t32", 0);
    osf_bench_mark();
    expect_ok(osf_table_verify(&tab16), "verify t16", 0);
    osf_bench_mark();
    expect_ok(osf_table_verify(&tab8), "verify t8", 0);
    osf_bench_mark();
    for (i = 0; i < OSFT_INPUTS; i++) {
        expect_ok(osf_predict(&tab32, &inputs[i], &res), "predict t32", i);
        osf_bench_mark();
    }
}

static void pass_hook(void)
{
    uint32_t t0;
    uint32_t t1;
    int i;
    osf_port_counter_init();
    t0 = osf_port_counter();
    (void)osf_table_load(osft_t16, osft_t16_len, &tab16, NULL);
    t1 = osf_port_counter();
    printf("hook 0 %lu\n", (unsigned long)osf_port_elapsed(t0, t1));
    t0 = osf_port_counter();
    (void)osf_table_load(osft_t8, osft_t8_len, &tab8, NULL);
    t1 = osf_port_counter();
    printf("hook 1 %lu\n", (unsigned long)osf_port_elapsed(t0, t1));
    for (i = 0; i < OSFT_INPUTS; i++) {
        t0 = osf_port_counter();
        (void)osf_predict(&tab16, &inputs[i], &res);
        t1 = osf_port_counter();
        printf("hook %d %lu\n", 2 + 2 * i, (unsigned long)osf_port_elapsed(t0, t1));
        t0 = osf_port_counter();
        (void)osf_predict(&tab8, &inputs[i], &res);
        t1 = osf_port_counter();
        printf("hook %d %lu\n", 3 + 2 * i, (unsigned long)osf_port_elapsed(t0, t1));
    }
    printf("hook_unit %s\n", osf_port_counter_unit());
}

/* Bytes below the caller's stack pointer that one call wrote (noinline: own frame). */
__attribute__((noinline)) static uint32_t stack_of(int which, int i)
{
    uintptr_t sp;
    volatile uint32_t *w;
    uint32_t k;
    OSF_PORT_SP(sp);
    w = (volatile uint32_t *)(sp & ~(uintptr_t)3u) - PAINT_WORDS;
    for (k = 0u; k < PAINT_WORDS; k++) {
        w[k] = PAINT;
    }
    if (which == 0) {
        (void)osf_table_load(osft_t16, osft_t16_len, &tab16, NULL);
    } else {
        (void)osf_predict(&tab16, &inputs[i], &res);
    }
    for (k = 0u; k < PAINT_WORDS && w[k] == PAINT; k++) {
    }
    return (PAINT_WORDS - k) * 4u;
}

static void pass_stack(void)
{
    uint32_t worst = 0u;
    int i;
    printf("stack_load %lu\n", (unsigned long)stack_of(0, 0));
    for (i = 0; i < OSFT_INPUTS; i++) {
        uint32_t s = stack_of(1, i);
        worst = s > worst ? s : worst;
    }
    printf("stack_predict %lu\n", (unsigned long)worst);
}

int main(void)
{
    int i;
    for (i = 0; i < OSFT_INPUTS; i++) {
        inputs[i].v_i_mps = osfh_speed(osft_inputs[i][0]);
        inputs[i].rho_kgpm3 = osfh_density(osft_inputs[i][1]);
        inputs[i].gamma_from_vertical_rad = osfh_angle(osft_inputs[i][2]);
    }
    pass_trace();
    printf("calls %d inputs %d profiles %d %d %d\n", 2 + 2 * OSFT_INPUTS, OSFT_INPUTS,
           OSFT_PROFILES, OSFT_PROFILES_SMALL, OSFT_PROFILES_LOAD);
    pass_hook();
    pass_stack();
    printf("bench_target: %s\n", failures == 0 ? "ok" : "FAILED");
    return failures == 0 ? 0 : 1;
}

/*
 * Minimal start-up for the Arm MPS2 boards under QEMU (mps2-an386: Cortex-M4F,
 * mps2-an500: Cortex-M7): a vector table whose reset handler enables the FPU and
 * enters newlib's _start (which clears .bss, sets up the heap and stack over
 * semihosting, calls main and exits through semihosting), and a SysTick handler a
 * program may replace (the test harness counts the counter's wraps). Not generated; not part of
 * the library: only for running the tests and the example on an emulated board.
 */
#include <stdint.h>

extern void _start(void);
extern uint32_t __stack_top;

void forcestab_reset(void);
void forcestab_fault(void);
void forcestab_systick(void);

/* Reset: enable CP10/CP11 (the FPU) before any floating-point instruction, then start. */
void forcestab_reset(void)
{
    volatile uint32_t *const cpacr = (volatile uint32_t *)0xE000ED88u;
    *cpacr |= (0xFu << 20);
    __asm__ volatile("dsb\n\tisb");
    _start();
    for (;;) {
    }
}

/* Any fault: report through semihosting SYS_EXIT with an error code. */
void forcestab_fault(void)
{
    register uint32_t op __asm__("r0") = 0x18u;  /* SYS_EXIT */
    register uint32_t arg __asm__("r1") = 0x20024u; /* ADP_Stopped_InternalError */
    __asm__ volatile("bkpt 0xab" : : "r"(op), "r"(arg));
    for (;;) {
    }
}

/* SysTick: nothing, unless the program defines its own forcestab_systick (a strong definition). */
__attribute__((weak)) void forcestab_systick(void)
{
}

/* The vector table: the initial stack pointer, then the reset, fault and SysTick handlers. */
struct forcestab_vectors {
    uint32_t *stack;
    void (*handlers[15])(void);
};

__attribute__((section(".vectors"), used)) static const struct forcestab_vectors vectors = {
    &__stack_top,
    {forcestab_reset, forcestab_fault, forcestab_fault, forcestab_fault, forcestab_fault, forcestab_fault, 0, 0, 0,
     0, forcestab_fault, forcestab_fault, 0, forcestab_fault, forcestab_systick},
};

/* Bare-metal Cortex-M7 port of the HAL: a memory-mapped UART (STM32F7 USART register layout, RM0385 section
 * 34.8: CR1 0x00, BRR 0x0C, ISR 0x1C, ICR 0x20, RDR 0x24, TDR 0x28) at FSW_M7_UART_BASE, received bytes buffered by
 * its interrupt in a ring; SysTick (ARMv7-M B3.3) for the 1 ms tick, its counter for the microseconds. Compiles and
 * links; not run here (no board in the loop). Clock and base address are this generic part's assumptions. */
#include <stdint.h>

#include "fsw_target/fsw_hal.h"

#ifndef FSW_M7_UART_BASE
#define FSW_M7_UART_BASE 0x40011000u
#endif
#ifndef FSW_M7_CORE_HZ
#define FSW_M7_CORE_HZ 216000000u
#endif
#ifndef FSW_M7_UART_HZ
#define FSW_M7_UART_HZ 108000000u
#endif
#ifndef FSW_M7_BAUD
#define FSW_M7_BAUD 115200u
#endif

#define REG(off) (*(volatile uint32_t *)(FSW_M7_UART_BASE + (off)))
#define UART_CR1 REG(0x00u)
#define UART_BRR REG(0x0Cu)
#define UART_ISR REG(0x1Cu)
#define UART_ICR REG(0x20u)
#define UART_RDR REG(0x24u)
#define UART_TDR REG(0x28u)
#define ISR_ORE (1u << 3)
#define ISR_RXNE (1u << 5)
#define ISR_TXE (1u << 7)
#define CR1_UE (1u << 0)
#define CR1_RE (1u << 2)
#define CR1_TE (1u << 3)
#define CR1_RXNEIE (1u << 5)

#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)
#define NVIC_ISER1 (*(volatile uint32_t *)0xE000E104u)

/* Receive ring sized from the baud rate: the input of FSW_M7_RX_HOLD_MS at FSW_M7_BAUD (10 bits a byte), rounded up
 * to a power of two. The main loop reads the ring between frames; the longest it does not read while the host may
 * be sending is one frame's processing (an ephemeris: microseconds; the fsw step after a RAWX: about 1-2 ms at
 * 216 MHz), because the host sends an epoch's input only after the whole previous answer, which ends with
 * SEPNAV-FIX (docs/hil.md). 20 ms is ten times that: 230 bytes at 115200 baud -> 256. */
#ifndef FSW_M7_RX_HOLD_MS
#define FSW_M7_RX_HOLD_MS 20u
#endif
#define RING_NEED ((FSW_M7_BAUD / 10u) * FSW_M7_RX_HOLD_MS / 1000u)
#define RING                                                                                                          \
    (RING_NEED <= 64u     ? 64u                                                                                      \
     : RING_NEED <= 128u  ? 128u                                                                                     \
     : RING_NEED <= 256u  ? 256u                                                                                     \
     : RING_NEED <= 512u  ? 512u                                                                                     \
     : RING_NEED <= 1024u ? 1024u                                                                                    \
     : RING_NEED <= 2048u ? 2048u                                                                                    \
                          : 4096u)

static volatile uint8_t g_ring[RING];
static volatile uint32_t g_head, g_tail; /* written by the interrupt / by the reader only */
static volatile uint32_t g_overruns;
static volatile uint32_t g_ms;
static int g_init;

void fsw_m7_systick_handler(void);
void fsw_m7_uart_handler(void);

void fsw_m7_systick_handler(void)
{
    g_ms++;
}

void fsw_m7_uart_handler(void)
{
    uint32_t isr = UART_ISR;
    if ((isr & ISR_ORE) != 0u) {
        UART_ICR = ISR_ORE;
        g_overruns++;
    }
    while ((UART_ISR & ISR_RXNE) != 0u) {
        const uint8_t b = (uint8_t)(UART_RDR & 0xFFu);
        const uint32_t next = (g_head + 1u) & (RING - 1u);
        if (next == g_tail) {
            g_overruns++; /* ring full: the byte is lost; the UBX checksum catches the damaged frame */
        } else {
            g_ring[g_head] = b;
            g_head = next;
        }
    }
}

static void init_once(void)
{
    if (g_init) {
        return;
    }
    g_init = 1;
    SYST_RVR = FSW_M7_CORE_HZ / 1000u - 1u;
    SYST_CVR = 0u;
    SYST_CSR = 0x7u; /* core clock, interrupt, enable */
    UART_CR1 = 0u;
    UART_BRR = (FSW_M7_UART_HZ + FSW_M7_BAUD / 2u) / FSW_M7_BAUD; /* 16x oversampling */
    UART_CR1 = CR1_UE | CR1_RE | CR1_TE | CR1_RXNEIE;              /* 8N1 is the reset state of CR1/CR2 */
    NVIC_ISER1 = 1u << (37u - 32u);
}

long fsw_hal_uart_read(uint8_t *buf, size_t cap)
{
    size_t n = 0u;
    init_once();
    while (n < cap && g_tail != g_head) {
        buf[n++] = g_ring[g_tail];
        g_tail = (g_tail + 1u) & (RING - 1u);
    }
    return (long)n;
}

long fsw_hal_uart_write(const uint8_t *buf, size_t n)
{
    size_t i;
    init_once();
    for (i = 0u; i < n; ++i) {
        while ((UART_ISR & ISR_TXE) == 0u) {
        }
        UART_TDR = buf[i];
    }
    return (long)n;
}

uint64_t fsw_hal_time_us(void)
{
    uint32_t ms, cvr;
    init_once();
    do {
        ms = g_ms;
        cvr = SYST_CVR;
    } while (ms != g_ms);
    return (uint64_t)ms * 1000u + (uint64_t)((FSW_M7_CORE_HZ / 1000u - 1u - cvr) / (FSW_M7_CORE_HZ / 1000000u));
}

void fsw_hal_idle(uint32_t max_us)
{
    (void)max_us; /* the next SysTick (1 ms) or UART interrupt wakes the core */
    __asm__ volatile("wfi");
}

int fsw_hal_stop_requested(void)
{
    return 0;
}

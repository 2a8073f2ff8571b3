/* Entry of the bare-metal images: SysTick, the board (clocks, UART), the application with the default
 * configuration and GPS - UTC 0 s until a RAWX says otherwise (the simulator convention, docs/hil.md), SEPNAV-BOOT,
 * then the application's loop forever. */
#include "fsw_cm.h"
#include "fsw_target/fsw_app.h"
#include "fsw_target/fsw_ubx_pil.h"

int main(void);

static fsw_app_t g_app;

int main(void)
{
    fsw_nav_config_t cfg;
    fsw_cm_time_init();
    fsw_cm_board_init();
    fsw_nav_config_default(&cfg);
    if (fsw_app_init(&g_app, &cfg, FSW_APP_DEFAULT_LEAP_S) != FSW_OK) {
        for (;;) {
            __asm__ volatile("wfi"); /* the default configuration is valid: not reached */
        }
    }
    fsw_cm_pil_boot(&g_app);
    (void)fsw_app_run(&g_app); /* returns only if the link fails, which a UART does not */
    fsw_cm_system_reset(FSW_UBX_RESET_OTHER, 0u, 0u);
}

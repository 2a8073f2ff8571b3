/* A board's own limits for the flight module, the way a user supplies them: one header named by FSW_CONFIG_FILE,
 * included by fsw_config.h before its defaults (test_fsw_user_config builds a copy of the module with it). */
#ifndef FSW_USER_CONFIG_H
#define FSW_USER_CONFIG_H

#define FSW_MAX_CHANNELS 8
#define FSW_MAX_OBS 16
#define FSW_MAX_FIX_SATS 5
#define FSW_DEFAULT_HOT_S 20.0
#define FSW_DEFAULT_MAX_TIME_JUMP_S 120.0

#endif

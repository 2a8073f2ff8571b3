/* Channel tracking (issue 3 item 2): one state machine per channel, IDLE -> ACQUIRING -> TRACKING -> LOST,
 * driven by C/N0 with hysteresis, lock time since the start of TRACKING, pseudorange/Doppler continuity, and
 * allocation of free or weak channels to the strongest new signals. */
#ifndef FSW_TRACKING_H
#define FSW_TRACKING_H

#include <stdint.h>
#include "fsw/fsw_config.h"
#include "fsw/fsw_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* channel_state_t.STATE_* */
typedef enum fsw_channel_state {
    FSW_CH_IDLE = 0,
    FSW_CH_ACQUIRING = 1,
    FSW_CH_TRACKING = 2,
    FSW_CH_LOST = 3
} fsw_channel_state_t;

typedef struct fsw_channel {
    double lock_start_tow_s; /* receiver time TRACKING began (lock time = now - start) */
    double last_pr_m;        /* previous epoch's pseudorange, for the continuity check */
    int32_t lock_start_week;
    float last_doppler_hz;
    float cn0_dbhz;          /* last C/N0 */
    int16_t prn;             /* 0 when idle */
    int8_t system;           /* fsw_system_t, 0 when idle */
    int8_t signal;           /* fsw_signal_t of the tracked signal (a change of signal is a new signal) */
    int8_t state;            /* fsw_channel_state_t */
    uint8_t above;           /* consecutive epochs at or above the acquisition threshold */
    uint8_t below;           /* consecutive epochs below the tracking threshold while TRACKING */
    uint8_t has_last;        /* last_pr_m / last_doppler_hz hold the previous epoch */
} fsw_channel_t;

typedef struct fsw_tracking_config {
    double acq_cn0_dbhz;          /* ACQUIRING -> TRACKING after acq_epochs epochs at or above this */
    double trk_cn0_dbhz;          /* TRACKING -> LOST after lose_epochs epochs below this */
    int acq_epochs;
    int lose_epochs;
    int channels;                 /* channels the receiver allocates, 1..FSW_MAX_CHANNELS (fsw_nav_config_check):
                                     only ch[0 .. channels-1] take signals, the rest stay IDLE */
    double max_gap_s;             /* a longer gap between epochs drops every lock */
    double pr_jump_m;             /* |dP - rate * dt| above this drops lock */
    double max_doppler_rate_hz_s; /* |dD| above rate * dt + doppler_jump_hz drops lock */
    double doppler_jump_hz;
} fsw_tracking_config_t;

/* Advances every channel by one epoch at receiver time now, dt_s after the previous epoch (0 on the first).
 * Only the first cfg->channels channels (taken as 0..FSW_MAX_CHANNELS: a value outside is clamped) are used; the
 * ones beyond are cleared to IDLE with ch_obs -1. obs[i] is used only where valid[i] is non-zero. ch_obs[c] receives the index of channel c's observation this
 * epoch, or -1. Continuity rejections are added to rejected[FSW_REJ_OBS_CONTINUITY]. */
void fsw_tracking_update(fsw_channel_t ch[FSW_MAX_CHANNELS], const fsw_tracking_config_t *cfg, fsw_gps_time_t now,
                         double dt_s, const fsw_obs_t *obs, const uint8_t *valid, int n_obs,
                         int16_t ch_obs[FSW_MAX_CHANNELS], uint32_t rejected[FSW_REJ_COUNT]);

/* Seconds the channel has been TRACKING at time now (0 in any other state). */
double fsw_channel_lock_time(const fsw_channel_t *ch, fsw_gps_time_t now);

#ifdef __cplusplus
}
#endif

#endif

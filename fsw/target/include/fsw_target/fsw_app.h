/* The target application: UBX bytes in (UBX-MGA-INI-TIME_GNSS, -MGA-GPS-EPH, -MGA-GLO-EPH, -MGA-GLO-TIMEOFFSET,
 * -MGA-GAL-EPH, -MGA-GAL-TIMEOFFSET, -MGA-BDS-EPH, -RXM-RAWX, CFG-RST cold start) -> the fsw core -> per measurement
 * epoch UBX-NAV-PVT, NAV-SAT, SEPNAV-FIX and NMEA GGA, RMC, GSA (one per enabled system) and the GPGSV, GLGSV, GAGSV,
 * GBGSV sets of the enabled systems out.
 * Portable C99 on the HAL (fsw_hal.h); all state in one caller-owned struct; no allocation. */
#ifndef FSW_APP_H
#define FSW_APP_H

#include <stdint.h>

#include "fsw/fsw_nav.h"
#include "fsw_target/fsw_nmea.h"
#include "fsw_target/fsw_ubx.h"
#include "fsw_target/fsw_ubx_msg.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Largest RAWX accepted: FSW_APP_MAX_MEAS measurements (longer frames: FSW_UBX_REJ_LENGTH), by default what one
 * fsw_epoch_t holds (FSW_MAX_OBS), at most 32. A board sets FSW_MAX_OBS (SEPNAV_FSW_DEFINITIONS) to its receiver's
 * epoch, which sizes both. */
#ifndef FSW_APP_MAX_MEAS
#define FSW_APP_MAX_MEAS (FSW_MAX_OBS < 32 ? FSW_MAX_OBS : 32)
#endif
/* GPS - UTC (s) the application starts with, until a RAWX brings a valid leapS: 18 since 2017-01-01 (IERS
 * Bulletin C). It converts GLONASS tb (a 15-minute index of UTC(SU) + 3 h) to GPS time and back, and gives NAV-PVT
 * and NMEA their UTC. */
#ifndef FSW_APP_DEFAULT_LEAP_S
#define FSW_APP_DEFAULT_LEAP_S 18
#endif
#define FSW_APP_RX_CAP (FSW_UBX_RAWX_HEADER + FSW_UBX_RAWX_BLOCK * FSW_APP_MAX_MEAS)
/* one output message at a time: NAV-SAT 8 + 8 + 12 x FSW_MAX_CHANNELS (592 at the default 48, 304 on the boards' 24),
 * NAV-PVT 100, SEPNAV-FIX <= 72, NMEA 82 */
#define FSW_APP_TX_CAP (FSW_UBX_OVERHEAD + FSW_UBX_NAV_SAT_HEADER + FSW_UBX_NAV_SAT_BLOCK * FSW_MAX_CHANNELS)
/* The answer to a RAWX is written into the buffer that held the RAWX (dead once decoded into the epoch): one
 * buffer, the larger of the two. */
#define FSW_APP_BUF_CAP (FSW_APP_RX_CAP > FSW_APP_TX_CAP ? FSW_APP_RX_CAP : FSW_APP_TX_CAP)

/* Why a well-framed message was not used; fsw_app_t.dropped counts each. */
typedef enum fsw_app_drop {
    FSW_APP_DROP_UNKNOWN = 0,   /* class/id (or MGA type) not handled */
    FSW_APP_DROP_DECODE = 1,    /* known message, decoder refused it (length, version, range) */
    FSW_APP_DROP_NO_TIME = 2,   /* ephemeris / Galileo time offset before any time (INI-TIME or RAWX) to resolve
                                   its week */
    FSW_APP_DROP_EPH = 3,       /* the core refused the ephemeris (or the Galileo time offset) */
    FSW_APP_DROP_EPOCH = 4,     /* the core refused the epoch (time backwards, bad time) */
    FSW_APP_DROP_OUTPUT = 5,    /* an output message could not be encoded */
    FSW_APP_DROP_COUNT = 6
} fsw_app_drop_t;

typedef struct fsw_app {
    fsw_nav_state_t nav;
    fsw_ubx_parser_t rx;
    uint8_t buf[FSW_APP_BUF_CAP]; /* the frame being received; the answer being sent */
    fsw_epoch_t epoch;
    fsw_nav_output_t out;
    fsw_gps_time_t time;  /* latest INI-TIME or RAWX time */
    uint8_t has_time;
    int8_t leap_s;        /* GPS - UTC for GLONASS tb and UTC output; from RAWX once received */
    double tau_gps_s;     /* from MGA-GLO-TIMEOFFSET */
    uint32_t msgs[16];    /* handled messages by fsw_ubx_msg_kind_t */
    uint32_t dropped[FSW_APP_DROP_COUNT];
    uint32_t epochs_out;  /* epochs answered */
    int link_failed;
} fsw_app_t;

/* Checks cfg (fsw_nav_init) and resets app. leap_s: GPS - UTC until a RAWX says otherwise. */
fsw_status_t fsw_app_init(fsw_app_t *app, const fsw_nav_config_t *cfg, int leap_s);

/* Processes received bytes (frames may be split across calls); answers each RAWX through fsw_hal_uart_write. */
void fsw_app_feed(fsw_app_t *app, const uint8_t *bytes, size_t n);

/* Runs until fsw_hal_stop_requested() or the link fails: read, feed, idle. Returns 0 on a requested stop, 1 on a
 * link failure. */
int fsw_app_run(fsw_app_t *app);

#ifdef __cplusplus
}
#endif

#endif

/* Plain input structs of the flight module. Field names and units mirror the LCM contract (the .lcm files in lcmtypes/) so the
 * host glue and the target's UBX decoder copy fields one to one; the core itself knows nothing of LCM. */
#ifndef FSW_TYPES_H
#define FSW_TYPES_H

#include <stdint.h>
#include "fsw/fsw_config.h"

#ifdef __cplusplus
extern "C" {
#endif

/* gnss_obs_t.SYSTEM_* */
typedef enum fsw_system {
    FSW_SYS_NONE = 0,
    FSW_SYS_GPS = 1,
    FSW_SYS_GLONASS = 2,
    FSW_SYS_GALILEO = 3,
    FSW_SYS_BEIDOU = 4
} fsw_system_t;
#define FSW_SYS_COUNT 5 /* arrays indexed by fsw_system_t (entry 0 unused) */

/* A GPS-time instant as full week and seconds of week: differences are formed as (dweek * 604800 + dtow) so no
 * precision is lost to a large absolute second count. */
typedef struct fsw_gps_time {
    int32_t week;
    double tow_s;
} fsw_gps_time_t;

/* GPS LNAV ephemeris (lcmtypes/gps_ephemeris_t.lcm, IS-GPS-200 subframes 1-3), angles in radians. */
typedef struct fsw_gps_ephemeris {
    int16_t prn;
    int16_t week;
    double toe_s, toc_s;
    double sqrt_a, e, i0, omega0, omega, m0;
    double delta_n, idot, omega_dot;
    double cuc, cus, cic, cis, crc, crs;
    double af0, af1, af2, tgd_s;
    int16_t iode;
    int8_t health;
    double ura_m;
    double fit_interval_s; /* 0 means the default 4 h */
} fsw_gps_ephemeris_t;

/* GLONASS immediate data (lcmtypes/glonass_ephemeris_t.lcm): PZ-90 ECEF state at tb, tb in GPS time. */
typedef struct fsw_glo_ephemeris {
    int16_t slot;
    int8_t freq_channel;
    int16_t week;
    double tb_tow_s;
    double pos_m[3];
    double vel_m_s[3];
    double acc_m_s2[3];
    double tau_n_s;   /* GLONASS time minus satellite time at tb, s */
    double gamma_n;   /* relative frequency offset */
    double tau_gps_s; /* GPS time minus GLONASS time (fractional part), s */
    int8_t health;
} fsw_glo_ephemeris_t;

/* Galileo or BeiDou Keplerian ephemeris (lcmtypes/kepler_ephemeris_t.lcm: Galileo OS SIS ICD 5.1.1-5.1.5, BeiDou
 * BDS-SIS-ICD-B1I 5.2.4), week and toe/toc in the system's own time (GST, BDT), angles in radians. */
#define FSW_NAV_GAL_INAV 1
#define FSW_NAV_GAL_FNAV 2
#define FSW_NAV_BDS_D1 3
#define FSW_NAV_BDS_D2 4
typedef struct fsw_kepler_ephemeris {
    int8_t system;   /* FSW_SYS_GALILEO or FSW_SYS_BEIDOU */
    int8_t nav_type; /* FSW_NAV_*: decides the group delay of the single-frequency (E1, B1I) user */
    int16_t prn;
    int16_t week;    /* GST or BDT week of toe */
    double toe_s, toc_s;
    double sqrt_a, e, i0, omega0, omega, m0;
    double delta_n, idot, omega_dot;
    double cuc, cus, cic, cis, crc, crs;
    double af0, af1, af2;
    double tgd1_s;   /* Galileo BGD(E1,E5a), BeiDou TGD1 */
    double tgd2_s;   /* Galileo BGD(E1,E5b), BeiDou TGD2 */
    int16_t iod, iodc;
    int8_t health;
    double accuracy_m;
} fsw_kepler_ephemeris_t;

/* Broadcast offset of a system's time from GPS time (lcmtypes/system_time_offset_t.lcm): Galileo GGTO, BeiDou
 * BDT-GPST without the defined 14 s. offset(t) = a0_s + a1 (t - t_ref), t in the system's own time. */
typedef struct fsw_time_offset {
    int8_t system;
    int16_t week;
    double t_ref_s;
    double a0_s;
    double a1;
} fsw_time_offset_t;

/* One observation (lcmtypes/gnss_obs_t.lcm). */
/* The signal of an observation (lcmtypes/gnss_obs_t.lcm SIGNAL_*): FSW_SIG_PRIMARY is the system's first open civil
 * signal (GPS L1 C/A, GLONASS L1OF, Galileo E1, BeiDou B1I), FSW_SIG_B1C BeiDou B1C (1575.42 MHz). A zeroed
 * fsw_obs_t is of the primary signal. */
typedef enum fsw_signal { FSW_SIG_PRIMARY = 0, FSW_SIG_B1C = 1 } fsw_signal_t;

typedef struct fsw_obs {
    int8_t system;   /* fsw_system_t */
    int8_t signal;   /* fsw_signal_t; FSW_SIG_B1C only with FSW_SYS_BEIDOU (else FSW_REJ_OBS_SYSTEM) */
    int16_t prn;     /* GPS PRN, GLONASS slot, Galileo SVID or BeiDou PRN */
    double pseudorange_m;
    double doppler_hz; /* positive when approaching */
    float cn0_dbhz;
} fsw_obs_t;

/* One receiver epoch (lcmtypes/gnss_measurements_t.lcm): receiver time in the GPS time scale. */
typedef struct fsw_epoch {
    int16_t week;
    double tow_s;
    int16_t num_obs;
    fsw_obs_t obs[FSW_MAX_OBS];
} fsw_epoch_t;

/* Satellite state at a GPS-time instant: ECEF (WGS-84 / PZ-90 treated as identical) position and velocity, and the
 * satellite clock offset from GPS time (satellite minus GPS, including relativity and group delay). */
typedef struct fsw_sat_state {
    double pos_m[3];
    double vel_m_s[3];
    double clock_s;
    double clock_drift;
} fsw_sat_state_t;

/* Why an input item was rejected or a satellite left out; the state counts each (fsw_nav_state_t.rejected). */
typedef enum fsw_reject {
    FSW_REJ_OBS_NOT_FINITE = 0,  /* NaN or infinite pseudorange, Doppler or C/N0 */
    FSW_REJ_OBS_PSEUDORANGE = 1, /* outside the band possible between the ground and the maximum altitude */
    FSW_REJ_OBS_CN0 = 2,         /* C/N0 outside the configured band */
    FSW_REJ_OBS_DOPPLER = 3,     /* |Doppler| above the configured maximum */
    FSW_REJ_OBS_SYSTEM = 4,      /* system unknown or disabled (cfg.use_gps .. use_beidou), or a signal it lacks */
    FSW_REJ_OBS_PRN = 5,         /* PRN / slot outside 1..FSW_MAX_*_SATS */
    FSW_REJ_OBS_DUPLICATE = 6,   /* the same satellite more than once in one epoch (every copy rejected) */
    FSW_REJ_OBS_CAPACITY = 7,    /* num_obs beyond FSW_MAX_OBS (or negative) */
    FSW_REJ_OBS_CONTINUITY = 8,  /* pseudorange or Doppler jump beyond the dynamics: lock dropped */
    FSW_REJ_EPOCH_TIME = 9,      /* epoch week/tow not finite or out of range */
    FSW_REJ_EPOCH_BACKWARDS = 10, /* epoch not later than the last accepted one */
    FSW_REJ_EPH_NOT_FINITE = 11, /* ephemeris with a NaN or infinite field */
    FSW_REJ_EPH_RANGE = 12,      /* ephemeris with an unknown PRN/slot or an absurd orbit or clock */
    FSW_REJ_EPH_UNHEALTHY = 13,  /* ephemeris flags the satellite unhealthy (stored one dropped) */
    FSW_REJ_SAT_NO_EPH = 14,     /* tracked satellite without ephemeris (per epoch) */
    FSW_REJ_SAT_EPH_STALE = 15,  /* tracked satellite whose ephemeris is outside its validity (per epoch) */
    FSW_REJ_SAT_EXCLUDED = 16,   /* excluded from the fix by the residual test */
    FSW_REJ_EPOCH_JUMP = 17,     /* epoch implausibly far ahead of the last accepted one (cfg.max_time_jump_s) */
    FSW_REJ_EPH_TIME = 18,       /* ephemeris reference time implausibly far from the receiver's time */
    FSW_REJ_FIX_ACCURACY = 19,   /* limited fix refused: predicted 3-D accuracy above cfg.limited_acc_max_m */
    FSW_REJ_COUNT = 20
} fsw_reject_t;

#ifdef __cplusplus
}
#endif

#endif

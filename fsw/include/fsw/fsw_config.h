/* Capacities and defaults of the flight module, one place. Every value is behind #ifndef so a board overrides it
 * with -D on the compiler line, or in its own header named by FSW_CONFIG_FILE, which is included first (the
 * littlefs LFS_CONFIG / lwIP lwipopts.h pattern): build with -DFSW_CONFIG_FILE='"board_fsw_config.h"' (or <...>)
 * and that header's #defines win over every default below. The whole firmware must see the same values: capacities
 * change sizeof(fsw_nav_state_t); defaults only seed fsw_nav_config_default(). Bounds and meaning of each runtime
 * setting: the configuration table (fsw_config_table.h, docs/fsw.md). */
#ifndef FSW_CONFIG_H
#define FSW_CONFIG_H

#ifdef FSW_CONFIG_FILE
#include FSW_CONFIG_FILE
#endif

/* ---- capacities ---- */
#ifndef FSW_MAX_CHANNELS
/* receiver channels (one satellite each), the most the setting `channels` (tracking.channels) may use. 48 since
 * issue 16: with GPS, GLONASS, Galileo and BeiDou a 200 km orbit sees 24.6 satellites per epoch on average and up to
 * 41, so 24 would make the four-system answer a 24-channel receiver's. 40 B of state each (48: 1,920 B). The
 * emulated boards and board-m7 keep 24 (their GPS + GLONASS image, docs/hil.md). */
#define FSW_MAX_CHANNELS 48
#endif
#ifndef FSW_MAX_GPS_SATS
#define FSW_MAX_GPS_SATS 32 /* GPS PRNs 1..FSW_MAX_GPS_SATS are known */
#endif
#ifndef FSW_MAX_GLO_SATS
#define FSW_MAX_GLO_SATS 24 /* GLONASS orbital slots 1..FSW_MAX_GLO_SATS are known */
#endif
#ifndef FSW_GPS_EPH_SLOTS
#define FSW_GPS_EPH_SLOTS FSW_MAX_GPS_SATS /* stored GPS ephemerides (one per PRN; fewer evicts the oldest toe) */
#endif
#ifndef FSW_GLO_EPH_SLOTS
#define FSW_GLO_EPH_SLOTS FSW_MAX_GLO_SATS /* stored GLONASS ephemerides (one per slot; fewer evicts the oldest tb) */
#endif
#ifndef FSW_MAX_GAL_SATS
#define FSW_MAX_GAL_SATS 36 /* Galileo SVIDs 1..FSW_MAX_GAL_SATS are known */
#endif
#ifndef FSW_MAX_BDS_SATS
#define FSW_MAX_BDS_SATS 63 /* BeiDou PRNs 1..FSW_MAX_BDS_SATS are known (GEO: 1-5 and 59-63) */
#endif
#ifndef FSW_KEP_EPH_SLOTS
/* stored Galileo and BeiDou ephemerides, one shared pool (one per satellite; when full a new satellite's replaces
 * the one with the oldest toe). 136 B each. 0 leaves the two systems out of the state (and every Galileo / BeiDou
 * ephemeris is refused, FSW_REJ_EPH_RANGE): with FSW_MAX_CHANNELS 24 and FSW_MAX_OFFSET_UNKNOWNS 1 too (the boards)
 * the GPS + GLONASS state, 8,024 B on Cortex-M7 (8,984 B with 48 channels; 17,240 B at the defaults). */
#define FSW_KEP_EPH_SLOTS 64
#endif
#ifndef FSW_MAX_OFFSET_UNKNOWNS
/* inter-system time offsets the full problem may estimate beside x, y, z, b (GLONASS, Galileo, BeiDou: lsq.estimate_*):
 * the solver's normal equations are 4 + this wide, which bounds its stack; 1 keeps today's five unknowns */
#define FSW_MAX_OFFSET_UNKNOWNS 3
#endif
#ifndef FSW_MAX_OBS
#define FSW_MAX_OBS 64 /* observations accepted in one fsw_epoch_t */
#endif
#ifndef FSW_MAX_FIX_SATS
#define FSW_MAX_FIX_SATS 12 /* group members used in one least-squares fix (strongest C/N0 first); bounds stack */
#endif

/* ---- continuity (paper, section RADIONAVIGATION: hot / warm / cold) ---- */
#ifndef FSW_DEFAULT_HOT_S
#define FSW_DEFAULT_HOT_S 30.0
#endif
#ifndef FSW_DEFAULT_WARM_S
#define FSW_DEFAULT_WARM_S 90.0
#endif
#ifndef FSW_DEFAULT_COLD_S
#define FSW_DEFAULT_COLD_S 180.0
#endif

/* ---- channel tracking ---- */
#ifndef FSW_DEFAULT_ACQ_CN0_DBHZ
#define FSW_DEFAULT_ACQ_CN0_DBHZ 33.0 /* typical acquisition threshold 32-35 dB-Hz */
#endif
#ifndef FSW_DEFAULT_TRK_CN0_DBHZ
#define FSW_DEFAULT_TRK_CN0_DBHZ 26.0 /* typical tracking threshold 25-28 dB-Hz */
#endif
#ifndef FSW_DEFAULT_ACQ_EPOCHS
#define FSW_DEFAULT_ACQ_EPOCHS 1 /* consecutive epochs above the acquisition threshold before TRACKING */
#endif
#ifndef FSW_DEFAULT_LOSE_EPOCHS
#define FSW_DEFAULT_LOSE_EPOCHS 1 /* consecutive epochs below the tracking threshold before LOST */
#endif
#ifndef FSW_DEFAULT_CHANNELS
#define FSW_DEFAULT_CHANNELS FSW_MAX_CHANNELS /* channels allocated (setting `channels`, 1..FSW_MAX_CHANNELS) */
#endif
#ifndef FSW_DEFAULT_MAX_GAP_S
#define FSW_DEFAULT_MAX_GAP_S 10.0 /* a longer gap between epochs breaks every lock */
#endif
#ifndef FSW_DEFAULT_PR_JUMP_M
#define FSW_DEFAULT_PR_JUMP_M 300.0 /* pseudorange step beyond the Doppler-predicted change that drops lock */
#endif
#ifndef FSW_DEFAULT_MAX_RANGE_RATE_M_S
#define FSW_DEFAULT_MAX_RANGE_RATE_M_S 12000.0 /* LEO-to-GNSS range rate plus clock drift, bounds |dP/dt| */
#endif
#ifndef FSW_DEFAULT_MAX_DOPPLER_RATE_HZ_S
#define FSW_DEFAULT_MAX_DOPPLER_RATE_HZ_S 200.0 /* LEO range acceleration ~15 m/s^2 is ~80 Hz/s at L1 */
#endif
#ifndef FSW_DEFAULT_DOPPLER_JUMP_HZ
#define FSW_DEFAULT_DOPPLER_JUMP_HZ 50.0 /* Doppler step tolerance on top of the rate bound */
#endif

/* ---- input validity bands ---- */
#ifndef FSW_DEFAULT_CN0_MIN_DBHZ
#define FSW_DEFAULT_CN0_MIN_DBHZ 0.0
#endif
#ifndef FSW_DEFAULT_CN0_MAX_DBHZ
#define FSW_DEFAULT_CN0_MAX_DBHZ 70.0
#endif
#ifndef FSW_DEFAULT_MAX_DOPPLER_HZ
#define FSW_DEFAULT_MAX_DOPPLER_HZ 80000.0 /* 12 km/s over the L1 wavelength is ~63 kHz */
#endif
#ifndef FSW_DEFAULT_MAX_ALT_M
#define FSW_DEFAULT_MAX_ALT_M 2000.0e3 /* receiver between the ground and this height (issue 3) */
#endif
#ifndef FSW_DEFAULT_CLOCK_MARGIN_M
#define FSW_DEFAULT_CLOCK_MARGIN_M 299792.458 /* receiver clock offset allowed in a pseudorange: 1 ms */
#endif

/* ---- ephemeris ---- */
#ifndef FSW_DEFAULT_GLO_MAX_AGE_S
#define FSW_DEFAULT_GLO_MAX_AGE_S 900.0 /* GLONASS state vector used within +/-15 min of tb */
#endif
#ifndef FSW_DEFAULT_GPS_FIT_S
#define FSW_DEFAULT_GPS_FIT_S 14400.0 /* IS-GPS-200 20.3.3.4.3.1: fit interval 4 h when the flag is 0 */
#endif
#ifndef FSW_DEFAULT_KEP_FIT_S
/* Galileo and BeiDou ephemerides used within +/- half of this of toe: Galileo data sets are valid for 4 h (OS SIS
 * ICD 5.1.9.2); BeiDou's are refreshed hourly and fit for longer, 4 h keeps one assisted set through an orbit */
#define FSW_DEFAULT_KEP_FIT_S 14400.0
#endif
#ifndef FSW_GLO_RK4_STEP_S
#define FSW_GLO_RK4_STEP_S 60.0 /* Runge-Kutta step for the GLONASS equations of motion (ICD A.3.1.2) */
#endif

/* ---- least squares ---- */
#ifndef FSW_DEFAULT_LSQ_MAX_ITER
#define FSW_DEFAULT_LSQ_MAX_ITER 12
#endif
#ifndef FSW_DEFAULT_LSQ_TOL_M
#define FSW_DEFAULT_LSQ_TOL_M 1.0e-4 /* Gauss-Newton stops when the correction is below this, m */
#endif
#ifndef FSW_DEFAULT_GDOP_MAX
#define FSW_DEFAULT_GDOP_MAX 50.0
#endif
#ifndef FSW_DEFAULT_SIGMA0_M
#define FSW_DEFAULT_SIGMA0_M 1.2 /* pseudorange sigma at the reference C/N0, m: the DLL thermal noise (Betz) of a
                                    1 Hz loop, 1 chip spacing, 20 ms integration at 45 dB-Hz is 1.17 m (issue 18) */
#endif
#ifndef FSW_DEFAULT_SIGMA_CN0_REF_DBHZ
#define FSW_DEFAULT_SIGMA_CN0_REF_DBHZ 45.0
#endif
#ifndef FSW_DEFAULT_SIGMA_GLO_SCALE
#define FSW_DEFAULT_SIGMA_GLO_SCALE 2.0 /* GLONASS C/A chips are twice as long (0.511 vs 1.023 MHz): twice the noise */
#endif
#ifndef FSW_DEFAULT_SIGMA_MIN_M
#define FSW_DEFAULT_SIGMA_MIN_M 0.3
#endif
#ifndef FSW_DEFAULT_CHI2_Z
#define FSW_DEFAULT_CHI2_Z 3.0902 /* one-sided normal quantile of the chi-square test: false alarm 1e-3 */
#endif
/* Elevation weight model of ground receivers (off in the spacecraft default, FSW_WEIGHT_CN0; docs/fsw.md):
 * sigma^2 = g (a^2 + b^2 / sin(el)) + (t / (sin(el) + 0.1))^2 + (k I)^2, the error budget RTKLIB 2.4.2's single
 * point positioning uses by default (its code error model, the ephemeris URA, the code bias, the Saastamoinen and
 * broadcast-ionosphere variances), not fitted to any data set. a: the elevation-independent part, URA index 0
 * (2.4 m) with RTKLIB's 0.3 m code bias and 0.3 m code floor, sqrt(2.4^2 + 2 0.3^2) = 2.44 m; b: its code term
 * over sin(el), 0.3 m (100 x 0.003 m); t = FSW_SAAS_ERR_M, the Saastamoinen model's error, while that troposphere
 * is applied; k = FSW_KLOBUCHAR_ERR_FRAC, half the Klobuchar delay I applied (RTKLIB's ERR_BRDCI). */
#ifndef FSW_DEFAULT_WEIGHT_MODEL
#define FSW_DEFAULT_WEIGHT_MODEL 0
#endif
#ifndef FSW_DEFAULT_SIGMA_EL_A_M
#define FSW_DEFAULT_SIGMA_EL_A_M 2.44
#endif
#ifndef FSW_DEFAULT_SIGMA_EL_B_M
#define FSW_DEFAULT_SIGMA_EL_B_M 0.30
#endif
/* Compile-time, not settings: the state has no room for more runtime settings within its 8 KiB budget. */
#ifndef FSW_SAAS_ERR_M
#define FSW_SAAS_ERR_M 0.3 /* error of the Saastamoinen model at the zenith, m (mapped by 1 / (sin(el) + 0.1)) */
#endif
#ifndef FSW_TROPO_REL_HUMIDITY
#define FSW_TROPO_REL_HUMIDITY 0.7 /* Saastamoinen's standard atmosphere: relative humidity at sea level (RTKLIB's) */
#endif
#ifndef FSW_KLOBUCHAR_ERR_FRAC
#define FSW_KLOBUCHAR_ERR_FRAC 0.5 /* error of the broadcast ionosphere: this fraction of its delay */
#endif
#ifndef FSW_GROUND_GLO_SIGMA_SCALE
#define FSW_GROUND_GLO_SIGMA_SCALE FSW_DEFAULT_SIGMA_GLO_SCALE /* GLONASS code terms: half the chip rate */
#endif
#ifndef FSW_DEFAULT_TROPO_MAX_HEIGHT_M
#define FSW_DEFAULT_TROPO_MAX_HEIGHT_M 50.0e3 /* no troposphere above this height (issue 3) */
#endif

/* ---- accuracy of the fix (issue 18, docs/fsw.md "Accuracy and the clock model") ---- */
#ifndef FSW_DEFAULT_CLOCK_BIAS_SIGMA_M
#define FSW_DEFAULT_CLOCK_BIAS_SIGMA_M 299792.458 /* before the first full fix the clock is known to 1 ms */
#endif
#ifndef FSW_DEFAULT_CLOCK_DRIFT_SIGMA_M_S
#define FSW_DEFAULT_CLOCK_DRIFT_SIGMA_M_S 0.2 /* drift of a full fix's Doppler solution: ~0.1 Hz per satellite x DOP */
#endif
#ifndef FSW_DEFAULT_CLOCK_WFM_M2_S
#define FSW_DEFAULT_CLOCK_WFM_M2_S 0.009 /* c^2 h0 / 2 of a typical TCXO, h0 = 2e-19 s */
#endif
#ifndef FSW_DEFAULT_CLOCK_RWFM_M2_S3
#define FSW_DEFAULT_CLOCK_RWFM_M2_S3 0.0355 /* c^2 2 pi^2 h_-2 of a typical TCXO, h_-2 = 2e-20 / s */
#endif
#ifndef FSW_DEFAULT_LIMITED_ACC_MAX_M
#define FSW_DEFAULT_LIMITED_ACC_MAX_M 300.0 /* 1 sigma 3-D: 3 sigma is then the paper's 1 km limited threshold */
#endif

/* ---- plausibility of the receiver's time and of ephemerides (issue 17) ---- */
#ifndef FSW_DEFAULT_MAX_TIME_JUMP_S
#define FSW_DEFAULT_MAX_TIME_JUMP_S 600.0 /* an epoch further ahead of the last accepted one is an implausible jump */
#endif
#ifndef FSW_DEFAULT_TIME_CONFIRM_EPOCHS
#define FSW_DEFAULT_TIME_CONFIRM_EPOCHS 3 /* consecutive consistent refused epochs that re-anchor the time line */
#endif
#ifndef FSW_DEFAULT_EPH_MAX_OFFSET_S
#define FSW_DEFAULT_EPH_MAX_OFFSET_S 14400.0 /* ephemeris reference time at most this far from the receiver's time */
#endif

#endif

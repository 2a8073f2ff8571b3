/* The configuration table: every runtime setting of fsw_nav_config_t, once. Each row is
 *   X(key, member, type, lo, hi, flags, unit, meaning)
 * key: the name in configuration files (fsw_node --config, --print-config, docs/fsw.md); member: the field of
 * fsw_nav_config_t; type DOUBLE or INT; the bounds [lo, hi] (flags LO_OPEN / HI_OPEN exclude an end), each exactly a
 * float (the validator stores them as floats: half the flash; test_config_table checks it); the unit and a
 * one-line meaning. The validator (fsw_nav_config.c, no strings: what a board links) and the descriptive table
 * (fsw_config_table.c: keys, units, meanings for the node, the replay and the docs) both expand this list, so a
 * setting's bounds cannot differ between them. Defaults are fsw_config.h's (fsw_nav_config_default).
 *
 * Rows are R(a, kind, b): rules between two fields that fsw_nav_config_check also enforces. */
#ifndef FSW_CONFIG_FIELDS_H
#define FSW_CONFIG_FIELDS_H

#include "fsw/fsw_config_table.h"

#define FSW_CFG_CLOSED 0u
#define FSW_CFG_LO_OPEN FSW_FIELD_LO_OPEN
#define FSW_CFG_HI_OPEN FSW_FIELD_HI_OPEN

/* clang-format off */
#define FSW_CONFIG_FIELDS(X) \
    X(hot_s, mode_threshold_s[FSW_MODE_HOT], DOUBLE, 0.0, 1.0e6, CLOSED, "s", \
      "continuous tracking a satellite needs to be in the hot group (paper: 30 s)") \
    X(warm_s, mode_threshold_s[FSW_MODE_WARM], DOUBLE, 0.0, 1.0e6, CLOSED, "s", \
      "continuous tracking a satellite needs to be in the warm group (paper: 90 s)") \
    X(cold_s, mode_threshold_s[FSW_MODE_COLD], DOUBLE, 0.0, 1.0e6, CLOSED, "s", \
      "continuous tracking a satellite needs to be in the cold group (paper: 180 s)") \
    X(fix_mode, fix_mode, INT, 0, 2, CLOSED, "", "group the fix is computed from: 0 hot, 1 warm, 2 cold") \
    X(use_gps, use_gps, INT, 0, 1, CLOSED, "", "1: GPS observations used; 0: rejected (FSW_REJ_OBS_SYSTEM)") \
    X(use_glonass, use_glonass, INT, 0, 1, CLOSED, "", "1: GLONASS observations used; 0: rejected") \
    X(use_galileo, use_galileo, INT, 0, 1, CLOSED, "", "1: Galileo (E1) observations used; 0: rejected") \
    X(use_beidou, use_beidou, INT, 0, 1, CLOSED, "", "1: BeiDou (B1I or B1C) observations used; 0: rejected") \
    X(acq_cn0_dbhz, tracking.acq_cn0_dbhz, DOUBLE, 0.0, 100.0, CLOSED, "dB-Hz", \
      "C/N0 at or above which a signal is acquired (ACQUIRING -> TRACKING)") \
    X(trk_cn0_dbhz, tracking.trk_cn0_dbhz, DOUBLE, 0.0, 100.0, CLOSED, "dB-Hz", \
      "C/N0 below which a tracked signal counts towards losing lock") \
    X(acq_epochs, tracking.acq_epochs, INT, 1, 255, CLOSED, "epochs", \
      "consecutive epochs at or above acq_cn0_dbhz before TRACKING") \
    X(lose_epochs, tracking.lose_epochs, INT, 1, 255, CLOSED, "epochs", \
      "consecutive epochs below trk_cn0_dbhz before LOST") \
    X(channels, tracking.channels, INT, 1, FSW_MAX_CHANNELS, CLOSED, "", \
      "receiver channels (one satellite each) the tracking allocates; the rest of the FSW_MAX_CHANNELS stay idle") \
    X(max_gap_s, tracking.max_gap_s, DOUBLE, 0.0, 1.0e6, LO_OPEN, "s", \
      "a longer gap between accepted epochs drops every lock") \
    X(pr_jump_m, tracking.pr_jump_m, DOUBLE, 0.0, 1.0e9, LO_OPEN, "m", \
      "pseudorange step beyond the Doppler-predicted change that drops lock") \
    X(max_doppler_rate_hz_s, tracking.max_doppler_rate_hz_s, DOUBLE, 0.0, 1.0e6, CLOSED, "Hz/s", \
      "Doppler rate bound of the continuity check") \
    X(doppler_jump_hz, tracking.doppler_jump_hz, DOUBLE, 0.0, 1.0e6, CLOSED, "Hz", \
      "Doppler step tolerated on top of max_doppler_rate_hz_s times the epoch interval") \
    X(glo_max_age_s, glo_max_age_s, DOUBLE, 0.0, 86400.0, LO_OPEN, "s", \
      "a GLONASS ephemeris is used within +/- this of tb") \
    X(max_iter, lsq.max_iter, INT, 1, 100, CLOSED, "", "Gauss-Newton iteration cap") \
    X(tol_m, lsq.tol_m, DOUBLE, 0.0, 1.0e6, LO_OPEN, "m", \
      "Gauss-Newton has converged when its correction is below this") \
    X(gdop_max, lsq.gdop_max, DOUBLE, 1.0, 1.0e10, CLOSED, "", \
      "weaker geometry is refused (FSW_E_GDOP); below 1 almost every fix would be") \
    X(sigma0_m, sigma0_m, DOUBLE, 0.0, 1.0e6, LO_OPEN, "m", \
      "pseudorange sigma at sigma_cn0_ref_dbhz, scaled by 10^((ref - C/N0)/20)") \
    X(sigma_cn0_ref_dbhz, sigma_cn0_ref_dbhz, DOUBLE, 0.0, 100.0, CLOSED, "dB-Hz", \
      "C/N0 at which the pseudorange sigma is sigma0_m") \
    X(sigma_min_m, sigma_min_m, DOUBLE, 0.0, 1.0e6, LO_OPEN, "m", "floor of the pseudorange sigma") \
    X(sigma_glo_scale, sigma_glo_scale, DOUBLE, 0.0, 1.0e3, LO_OPEN, "", \
      "GLONASS sigma over the GPS sigma at the same C/N0") \
    X(chi2_enable, lsq.chi2_enable, INT, 0, 1, CLOSED, "", "1: chi-square test of the residuals when redundant") \
    X(chi2_z, lsq.chi2_z, DOUBLE, 0.0, 100.0, CLOSED, "", \
      "normal quantile of the chi-square test (3.09: false alarm 1e-3)") \
    X(fde_enable, lsq.fde_enable, INT, 0, 1, CLOSED, "", \
      "1: single-fault exclusion with at least unknowns + 2 satellites") \
    X(estimate_isb, lsq.estimate_isb, INT, 0, 1, CLOSED, "", \
      "1: GLONASS minus GPS receiver offset as a fifth unknown (5+ satellites of both systems)") \
    X(estimate_gal_offset, lsq.estimate_gal_offset, INT, 0, 1, CLOSED, "", \
      "1: the Galileo offset left after the broadcast GGTO as an unknown (one more satellite); 0: GGTO alone") \
    X(estimate_bds_offset, lsq.estimate_bds_offset, INT, 0, 1, CLOSED, "", \
      "1: the BeiDou offset left after the broadcast BDT-GPST as an unknown (one more satellite); 0: broadcast alone") \
    X(iono_enable, lsq.iono_enable, INT, 0, 2, CLOSED, "", \
      "Klobuchar ionosphere: 0 off, 1 on, 2 only below tropo_max_height_m") \
    X(iono_alpha0, lsq.iono_alpha[0], DOUBLE, -1.0, 1.0, CLOSED, "s", "Klobuchar alpha_0 (IS-GPS-200 20.3.3.5.2.5)") \
    X(iono_alpha1, lsq.iono_alpha[1], DOUBLE, -1.0, 1.0, CLOSED, "s/semicircle", "Klobuchar alpha_1") \
    X(iono_alpha2, lsq.iono_alpha[2], DOUBLE, -1.0, 1.0, CLOSED, "s/semicircle^2", "Klobuchar alpha_2") \
    X(iono_alpha3, lsq.iono_alpha[3], DOUBLE, -1.0, 1.0, CLOSED, "s/semicircle^3", "Klobuchar alpha_3") \
    X(iono_beta0, lsq.iono_beta[0], DOUBLE, -1.0e8, 1.0e8, CLOSED, "s", "Klobuchar beta_0") \
    X(iono_beta1, lsq.iono_beta[1], DOUBLE, -1.0e8, 1.0e8, CLOSED, "s/semicircle", "Klobuchar beta_1") \
    X(iono_beta2, lsq.iono_beta[2], DOUBLE, -1.0e8, 1.0e8, CLOSED, "s/semicircle^2", "Klobuchar beta_2") \
    X(iono_beta3, lsq.iono_beta[3], DOUBLE, -1.0e8, 1.0e8, CLOSED, "s/semicircle^3", "Klobuchar beta_3") \
    X(tropo_enable, lsq.tropo_enable, INT, 0, 1, CLOSED, "", "1: troposphere delay in the model") \
    X(tropo_max_height_m, lsq.tropo_max_height_m, DOUBLE, 0.0, 1.0e7, CLOSED, "m", \
      "no troposphere at or above; also the ground gate of iono_enable 2 and elev_mask_rad") \
    X(tropo_model, lsq.tropo_model, INT, 0, 1, CLOSED, "", \
      "0: 2.3 m zenith, 7 km scale height, Black-Eisner; 1: Saastamoinen, standard atmosphere") \
    X(weight_model, lsq.weight_model, INT, 0, 1, CLOSED, "", \
      "pseudorange weights: 0 from C/N0 (sigma0_m ...); 1 ground: sigma_el_a_m^2 + sigma_el_b_m^2/sin^2(el) + (0.5 Klobuchar)^2") \
    X(sigma_el_a_m, lsq.sigma_el_a_m, DOUBLE, 0.0, 1.0e6, LO_OPEN, "m", \
      "elevation weight model: the elevation-independent sigma term (weight_model 1)") \
    X(sigma_el_b_m, lsq.sigma_el_b_m, DOUBLE, 0.0, 1.0e6, CLOSED, "m", \
      "elevation weight model: the term divided by sin(el) (weight_model 1; el held at >= 3 deg)") \
    X(elev_mask_rad, elev_mask_rad, DOUBLE, 0.0, 1.5625, CLOSED, "rad", \
      "satellites below this elevation at the last ground fix are left out of the fix (0: off; 1.5625 rad: 89.5 deg)") \
    X(clock_bias_prior_m, clock_bias_prior_m, DOUBLE, -1.0e9, 1.0e9, CLOSED, "m", \
      "receiver clock bias a limited fix holds before the first full fix") \
    X(clock_drift_prior_m_s, clock_drift_prior_m_s, DOUBLE, -1.0e6, 1.0e6, CLOSED, "m/s", \
      "receiver clock drift before the first full fix") \
    X(clock_bias_sigma_m, clock_bias_sigma_m, DOUBLE, 0.0, 1.0e9, CLOSED, "m", \
      "1 sigma of clock_bias_prior_m: the held clock's uncertainty before the first full fix (1 ms unless synchronised)") \
    X(clock_drift_sigma_m_s, clock_drift_sigma_m_s, DOUBLE, 0.0, 1.0e6, CLOSED, "m/s", \
      "1 sigma of the drift a full fix measured: the held clock's uncertainty grows by it times the time since") \
    X(clock_wfm_m2_s, clock_wfm_m2_s, DOUBLE, 0.0, 1.0e6, CLOSED, "m^2/s", \
      "oscillator white frequency noise c^2 h0 / 2: the held clock's variance grows by it times the time since") \
    X(clock_rwfm_m2_s3, clock_rwfm_m2_s3, DOUBLE, 0.0, 1.0e6, CLOSED, "m^2/s^3", \
      "oscillator random-walk frequency noise c^2 2 pi^2 h_-2: the variance grows by it times dt^3 / 3") \
    X(limited_acc_max_m, limited_acc_max_m, DOUBLE, 0.0, 1.0e9, CLOSED, "m", \
      "a limited fix whose predicted 3-D accuracy (1 sigma) is worse is refused (FSW_E_ACCURACY)") \
    X(cn0_min_dbhz, cn0_min_dbhz, DOUBLE, 0.0, 100.0, CLOSED, "dB-Hz", "observations below this C/N0 are rejected") \
    X(cn0_max_dbhz, cn0_max_dbhz, DOUBLE, 0.0, 200.0, CLOSED, "dB-Hz", "observations above this C/N0 are rejected") \
    X(max_doppler_hz, max_doppler_hz, DOUBLE, 0.0, 1.0e7, LO_OPEN, "Hz", \
      "observations with a larger absolute Doppler are rejected") \
    X(max_alt_m, max_alt_m, DOUBLE, 0.0, 1.0e8, CLOSED, "m", \
      "the receiver is between the ground and this height: pseudorange band and fix radius band") \
    X(clock_margin_m, clock_margin_m, DOUBLE, 0.0, 1.0e10, CLOSED, "m", \
      "receiver clock offset allowed on top of the geometric pseudorange band") \
    X(max_time_jump_s, max_time_jump_s, DOUBLE, 1.0, 1.0e7, CLOSED, "s", \
      "an epoch further ahead of the last accepted one is refused (FSW_E_TIME_JUMP)") \
    X(time_confirm_epochs, time_confirm_epochs, INT, 2, 255, CLOSED, "epochs", \
      "consecutive refused epochs, each consistent with the one before, that re-anchor the time line") \
    X(eph_max_offset_s, eph_max_offset_s, DOUBLE, 1.0, 1.0e7, CLOSED, "s", \
      "an ephemeris whose reference time is further from the last accepted epoch is refused")

#define FSW_CONFIG_RULES(R) \
    R(trk_cn0_dbhz, LE, acq_cn0_dbhz) \
    R(hot_s, LE, warm_s) \
    R(warm_s, LE, cold_s) \
    R(cn0_min_dbhz, LT, cn0_max_dbhz) \
    R(use_gps, ANY, use_beidou)
/* clang-format on */

/* Field indices, in table order: FSW_CFI_hot_s, ... */
#define FSW_CFI_ROW(key, member, type, lo, hi, flags, unit, meaning) FSW_CFI_##key,
enum fsw_config_field_index { FSW_CONFIG_FIELDS(FSW_CFI_ROW) FSW_CFI_COUNT };

/* Checks one value against field index's bounds (finite, integer for INT fields, within [lo, hi]): the one bound
 * check, used by the validator and by fsw_config_field_set. */
fsw_status_t fsw_config_check_value(int index, double value);

#endif

/* fsw_nav_step: one epoch through tracking -> continuity -> ephemeris -> least squares (issue 3 item 5). */
#include "fsw/fsw_nav.h"
#include "fsw/fsw_constants.h"
#include "fsw/fsw_lsq.h"
#include "fsw_geodesy.h"
#include "fsw_math.h"
#include "fsw_nav_internal.h"
#include "fsw_time.h"

/* Channel and observation indices travel as int8_t to keep fsw_nav_step's frame small. */
typedef char fsw_nav_check_obs_index[(FSW_MAX_OBS <= 127 && FSW_MAX_CHANNELS <= 127) ? 1 : -1];

#define LN10_OVER_20 0.11512925464970229 /* ln(10) / 20: dB to amplitude ratio */
#define WARM_START_MAX_AGE_S 600.0        /* start Gauss-Newton from the last fix if it is younger than this */
#define WARM_START_CARRY_MAX_S 60.0       /* ... and carry it on at the last velocity over gaps up to this */

static void output_reset(fsw_nav_output_t *out)
{
    unsigned char *b = (unsigned char *)out;
    for (unsigned long i = 0; i < (unsigned long)sizeof *out; ++i) {
        b[i] = 0u;
    }
    out->status = FSW_E_NOT_FEASIBLE;
    out->problem = FSW_PROBLEM_NONE;
}

static void report_channels(const fsw_nav_state_t *st, fsw_gps_time_t now, fsw_nav_output_t *out)
{
    /* the receiver's channels (tracking.channels, checked at init); the ones beyond stay idle and unreported */
    const int n_ch = st->cfg.tracking.channels;
    out->num_channels = (int16_t)n_ch;
    for (int c = 0; c < n_ch; ++c) {
        const fsw_channel_t *k = &st->ch[c];
        fsw_channel_report_t *r = &out->channels[c];
        r->system = k->system;
        r->prn = k->prn;
        r->state = k->state;
        r->cn0_dbhz = k->cn0_dbhz;
        r->lock_time_s = st->has_time ? fsw_channel_lock_time(k, now) : 0.0;
    }
}

/* The epoch's rejections (collected in out->rejected) into the state's totals. */
static void add_counts(fsw_nav_state_t *st, const fsw_nav_output_t *out)
{
    for (int r = 0; r < FSW_REJ_COUNT; ++r) {
        st->rejected[r] += out->rejected[r];
    }
}

/* Ephemeris of the channel's satellite valid at now? Counts why not. */
static int channel_usable(const fsw_nav_state_t *st, const fsw_channel_t *k, fsw_gps_time_t now,
                          uint32_t rej[FSW_REJ_COUNT])
{
    double age;
    fsw_status_t s;
    if (k->system == FSW_SYS_GPS || k->system == FSW_SYS_GALILEO || k->system == FSW_SYS_BEIDOU) {
        /* the Keplerian pool holds Galileo and BeiDou in the GPS slot form: the same age test */
        const fsw_gps_eph_slot_t *e =
            (k->system == FSW_SYS_GPS) ? fsw_eph_find_gps(st, k->prn) : fsw_eph_find_kep(st, k->system, k->prn);
        if (e == 0) {
            rej[FSW_REJ_SAT_NO_EPH] += 1u;
            return 0;
        }
        s = fsw_gps_eph_age(e, now, &age);
    } else {
        const fsw_glo_eph_slot_t *e = fsw_eph_find_glo(st, k->prn);
        if (e == 0) {
            rej[FSW_REJ_SAT_NO_EPH] += 1u;
            return 0;
        }
        s = fsw_glo_eph_age(e, now, st->cfg.glo_max_age_s, &age);
    }
    if (s != FSW_OK) {
        rej[FSW_REJ_SAT_EPH_STALE] += 1u;
        return 0;
    }
    return 1;
}

/* Satellite state at the transmission instant t_tx = t_rx - P/c - dt_sv(t_tx) (GPS time; the receiver clock
 * cancels because P contains it), and the least-squares view of the measurement. */
FSW_NOINLINE static fsw_status_t make_lsq_sat(const fsw_nav_state_t *st, const fsw_channel_t *k, const fsw_obs_t *o,
                                 fsw_gps_time_t now, fsw_lsq_sat_t *out)
{
    fsw_sat_state_t ss;
    const fsw_gps_time_t t0 = fsw_time_add(now, -o->pseudorange_m / FSW_C_M_S);
    double lambda;
    fsw_status_t s = FSW_OK;
    float iono_scale = 1.0f;
    if (k->system == FSW_SYS_GPS) {
        s = fsw_gps_sat_state(fsw_eph_find_gps(st, k->prn), t0, &ss);
        lambda = FSW_C_M_S / FSW_GPS_L1_HZ;
    } else if (k->system == FSW_SYS_GALILEO || k->system == FSW_SYS_BEIDOU) {
        s = fsw_kep_sat_state(fsw_eph_find_kep(st, k->system, k->prn), t0, &ss);
        /* The satellite clock against GPS time: against its system's time plus that time's broadcast offset from
         * GPS time (GGTO, BDT-GPST: satellite - GPS = (satellite - system) + (system - GPS)). */
        ss.clock_s += fsw_system_time_offset(st, k->system, t0);
        const double f = (k->system == FSW_SYS_GALILEO)  ? FSW_GAL_E1_HZ
                         : (k->signal == FSW_SIG_B1C) ? FSW_BDS_B1C_HZ
                                                      : FSW_BDS_B1I_HZ;
        lambda = FSW_C_M_S / f;
        iono_scale = (float)((FSW_GPS_L1_HZ / f) * (FSW_GPS_L1_HZ / f));
    } else {
        const fsw_glo_eph_slot_t *e = fsw_eph_find_glo(st, k->prn);
        fsw_glo_node_t *node = (st->glo_nodes != 0 && e != 0) ? &st->glo_nodes[e - st->glo] : 0;
        s = fsw_glo_sat_state_node(e, t0, node, &ss);
        const double f = fsw_glo_l1_hz(e->freq_channel);
        lambda = FSW_C_M_S / f;
        iono_scale = (float)((FSW_GPS_L1_HZ / f) * (FSW_GPS_L1_HZ / f)); /* ionosphere scales with 1/f^2 */
    }
    if (s != FSW_OK) {
        return s;
    }
    /* One ephemeris evaluation at t0, then the satellite clock's own shift of the transmit time (|dt_sv| < 1 ms) on
     * the velocity: the neglected 0.5 |a| dt_sv^2 is below 1e-6 m, and the clock changes by < 1e-14 s. */
    const double dt_sv = ss.clock_s;
    for (int a = 0; a < 3; ++a) {
        ss.pos_m[a] -= ss.vel_m_s[a] * dt_sv;
    }
    for (int a = 0; a < 3; ++a) {
        out->pos_m[a] = ss.pos_m[a];
        out->vel_m_s[a] = (float)ss.vel_m_s[a];
    }
    out->pr_m = o->pseudorange_m + FSW_C_M_S * ss.clock_s;
    out->rr_m_s = -lambda * o->doppler_hz + FSW_C_M_S * ss.clock_drift;
    out->has_rr = 1;
    /* Code-tracking noise scales as 1/sqrt(C/N0) (DLL jitter, Kaplan & Hegarty ch. 8): 10^(dC/N0 / 20). */
    double sigma = st->cfg.sigma0_m * fsw_exp(LN10_OVER_20 * (st->cfg.sigma_cn0_ref_dbhz - (double)o->cn0_dbhz));
    if (k->system == FSW_SYS_GLONASS) {
        sigma *= st->cfg.sigma_glo_scale;
    }
    out->sigma_m = (float)(sigma > st->cfg.sigma_min_m ? sigma : st->cfg.sigma_min_m);
    out->iono_scale = iono_scale;
    out->system = k->system;
    out->prn = k->prn;
    return FSW_OK;
}

/* 1-sigma uncertainty of the clock a limited fix holds (fsw_nav_config_t, "accuracy"): the configured prior before
 * the first full fix; after one, its estimate's variance grown over dt by the drift's error and the oscillator's
 * white and random-walk frequency noise (the two-state clock model: b' = d + w_b, d' = w_d). */
static double held_clock_sigma(const fsw_nav_state_t *st, fsw_gps_time_t now)
{
    const fsw_nav_config_t *c = &st->cfg;
    if (!st->has_full_fix) {
        return c->clock_bias_sigma_m;
    }
    const double dt = fsw_fabs(fsw_time_diff(now, st->full_time.week, st->full_time.tow_s));
    const double sd = c->clock_drift_sigma_m_s * dt;
    return fsw_sqrt(st->full_bias_var_m2 + sd * sd + c->clock_wfm_m2_s * dt + c->clock_rwfm_m2_s3 * dt * dt * dt / 3.0);
}

/* What the least squares starts from this epoch: the problem, the clock to hold or start at (and how well it is
 * known), the last fix. */
static void lsq_prior_from(const fsw_nav_state_t *st, int full, double bias_m, fsw_gps_time_t now,
                           fsw_lsq_prior_t *p)
{
    fsw_lsq_prior_default(p);
    fsw_lsq_radius_band(st->cfg.max_alt_m, &p->min_radius_m, &p->max_radius_m);
    p->estimate_clock = full;
    p->clock_bias_m = bias_m;
    p->clock_sigma_m = full ? 0.0 : held_clock_sigma(st, now);
    p->tow_s = now.tow_s;
    const double age = st->has_fix ? fsw_time_diff(now, st->fix_time.week, st->fix_time.tow_s) : 0.0;
    if (st->has_fix && fsw_fabs(age) < WARM_START_MAX_AGE_S) {
        /* Over a short gap the last velocity brings the start within metres (0.5 g t^2: 5 m after 1 s in LEO), which
         * saves one Gauss-Newton iteration; over longer ones the orbit's curvature makes a straight line no better. */
        const double carry = (age > 0.0 && age <= WARM_START_CARRY_MAX_S) ? age : 0.0;
        for (int k = 0; k < 3; ++k) {
            p->x0_m[k] = st->fix_pos_m[k] + (double)st->fix_vel_m_s[k] * carry;
        }
    }
}

/* Tracking and continuity of one epoch: validates the observations, advances the channels, evaluates the groups
 * into out, and returns the fix group (all its channels' indices in idx, strongest first) with each channel's observation
 * index in ch_obs (-1: none, or no valid ephemeris). Not inlined: its locals then share stack with the fix's. */
FSW_NOINLINE static int nav_track(fsw_nav_state_t *st, const fsw_epoch_t *meas, int n_obs, fsw_gps_time_t now,
                                  double dt, int8_t ch_obs[FSW_MAX_CHANNELS], int8_t idx[FSW_MAX_CHANNELS],
                                  fsw_nav_output_t *out)
{
    uint32_t *rej = out->rejected;
    uint8_t valid[FSW_MAX_OBS];
    uint8_t usable[FSW_MAX_CHANNELS];
    int16_t obs_of[FSW_MAX_CHANNELS], sel[FSW_MAX_CHANNELS];
    fsw_obs_validate(st, meas->obs, n_obs, valid, rej);
    fsw_tracking_update(st->ch, &st->cfg.tracking, now, dt, meas->obs, valid, n_obs, obs_of, rej);
    for (int c = 0; c < FSW_MAX_CHANNELS; ++c) {
        usable[c] = (uint8_t)(st->ch[c].state == FSW_CH_TRACKING && obs_of[c] >= 0 &&
                              channel_usable(st, &st->ch[c], now, rej));
        ch_obs[c] = (int8_t)obs_of[c];
    }
    fsw_feasibility_t fz;
    fsw_continuity_evaluate(st->ch, usable, st->cfg.mode_threshold_s, now, &fz);
    for (int m = 0; m < FSW_MODE_COUNT; ++m) {
        out->limited_feasible[m] = fz.limited[m];
        out->full_feasible[m] = fz.full[m];
        out->group_size[m] = fz.group_size[m];
    }
    const int n_sel = fsw_continuity_select(st->ch, usable, st->cfg.mode_threshold_s[st->cfg.fix_mode], now,
                                            FSW_MAX_CHANNELS, sel);
    for (int j = 0; j < n_sel; ++j) {
        idx[j] = (int8_t)sel[j];
    }
    return n_sel;
}

/* One accepted epoch: tracking and continuity (nav_track, whose locals are dead by the time the least-squares
 * workspace below is live), then the fix from the selected group. */
/* Ground receivers: the elevation mask seen from the last fix, while that fix is recent and below the ground gate
 * (lsq.tropo_max_height_m). */
typedef struct {
    int active;
    fsw_local_frame_t frame;
    double sin_mask;
} elevation_mask_t;

FSW_NOINLINE static void elevation_mask_from(const fsw_nav_state_t *st, fsw_gps_time_t now, elevation_mask_t *m)
{
    m->active = 0;
    if (!(st->cfg.elev_mask_rad > 0.0) || !st->has_fix ||
        !(fsw_fabs(fsw_time_diff(now, st->fix_time.week, st->fix_time.tow_s)) < WARM_START_MAX_AGE_S)) {
        return;
    }
    fsw_local_frame(st->fix_pos_m, &m->frame);
    if (!(m->frame.h < st->cfg.lsq.tropo_max_height_m)) {
        return;
    }
    /* el >= mask as sin el >= sin mask (both in [-90, 90] deg, where sine increases): one sine per epoch instead of
     * an atan2 per satellite. */
    m->sin_mask = fsw_sin(st->cfg.elev_mask_rad);
    m->active = 1;
}

static int above_mask(const elevation_mask_t *m, const fsw_nav_state_t *st, const fsw_lsq_sat_t *sat)
{
    const double los[3] = {sat->pos_m[0] - st->fix_pos_m[0], sat->pos_m[1] - st->fix_pos_m[1],
                           sat->pos_m[2] - st->fix_pos_m[2]};
    fsw_look_t lk;
    fsw_look_of(&m->frame, los, &lk);
    return lk.sin_el >= m->sin_mask;
}

/* The fix group's satellite states, strongest first, built in out->sats: in orbit the group's FSW_MAX_FIX_SATS
 * strongest; on the ground, under the elevation mask, a masked satellite's place goes to the next strongest (a
 * GPS + GLONASS station tracks about 20, and its 12 strongest are not all above the mask). Returns how many;
 * n_eph: with a usable ephemeris, n_cons: candidates considered. Not inlined, so the mask's frame is dead before
 * the least squares' stack is live. */
FSW_NOINLINE static int build_fix_sats(const fsw_nav_state_t *st, const fsw_epoch_t *meas, const int8_t *ch_obs,
                                       const int8_t *idx, int n_sel, fsw_gps_time_t now, fsw_nav_output_t *out,
                                       int *n_eph, int *n_cons)
{
    elevation_mask_t mask;
    elevation_mask_from(st, now, &mask);
    const int n_cand = (mask.active || n_sel < FSW_MAX_FIX_SATS) ? n_sel : FSW_MAX_FIX_SATS;
    int n = 0, j = 0;
    *n_eph = 0;
    for (; j < n_cand && n < FSW_MAX_FIX_SATS; ++j) {
        const int c = idx[j];
        if (make_lsq_sat(st, &st->ch[c], &meas->obs[ch_obs[c]], now, &out->sats[n]) != FSW_OK) {
            out->rejected[FSW_REJ_SAT_EPH_STALE] += 1u;
            continue;
        }
        *n_eph += 1;
        if (!mask.active || above_mask(&mask, st, &out->sats[n])) {
            ++n;
        }
    }
    *n_cons = j;
    return n;
}

/* A fix refused by its validation still says what it was refused for: the geometry (FSW_E_GDOP) and the residual
 * (FSW_E_CHI2, after exclusion failed: the all-in solution's) go out with the status; the position does not. */
static void report_refusal(const fsw_lsq_result_t *res, fsw_status_t s, fsw_nav_output_t *out)
{
    if (s == FSW_E_GDOP || s == FSW_E_CHI2) {
        out->gdop = res->gdop;
        out->pdop = res->pdop;
        out->residual_rms_m = res->residual_rms_m;
    }
}

FSW_NOINLINE static void nav_fix(fsw_nav_state_t *st, const fsw_epoch_t *meas, int n_obs, fsw_gps_time_t now,
                                 double dt, fsw_nav_output_t *out)
{
    /* 2. tracking; 3. continuity */
    int8_t ch_obs[FSW_MAX_CHANNELS];
    int8_t idx[FSW_MAX_CHANNELS];
    const int n_sel = nav_track(st, meas, n_obs, now, dt, ch_obs, idx, out);
    st->last_time = now;
    st->has_time = 1;
    st->epochs += 1u;
    report_channels(st, now, out);

    /* 1. satellite states of the fix group */
    fsw_lsq_sat_t *sats = out->sats;
    int n_eph = 0, n_cons = 0;
    const int n = build_fix_sats(st, meas, ch_obs, idx, n_sel, now, out, &n_eph, &n_cons);
    out->num_sats = (int16_t)n;
    if (n < 3) {
        out->status = (n_cons > n_eph) ? FSW_E_NO_EPHEMERIS : (n_eph > n ? FSW_E_TOO_FEW_SATS : FSW_E_NOT_FEASIBLE);
        return;
    }
    /* 4. least squares: full with 4+, limited with 3 (clock held from the last full fix, or the prior) */
    const int full = (n >= 4);
    double bias = st->cfg.clock_bias_prior_m, drift = st->cfg.clock_drift_prior_m_s;
    if (st->has_full_fix) {
        drift = st->full_drift_m_s;
        bias = st->full_bias_m + drift * fsw_time_diff(now, st->full_time.week, st->full_time.tow_s);
    }
    fsw_lsq_result_t *res = &out->lsq;
    lsq_prior_from(st, full, bias, now, &out->lsq_prior);
    fsw_status_t s = fsw_lsq_position_checked(sats, n, &st->cfg.lsq, &out->lsq_prior, res);
    out->problem = (int8_t)(full ? FSW_PROBLEM_FULL : FSW_PROBLEM_LIMITED);
    out->iterations = (int16_t)res->iterations;
    out->h_acc_m = res->h_acc_m;
    out->v_acc_m = res->v_acc_m;
    out->acc_3d_m = res->acc_3d_m;
    for (int k = 0; k < 6; ++k) {
        out->pos_cov_enu_m2[k] = res->pos_cov_enu_m2[k];
    }
    out->clock_sigma_m = fsw_sqrt(res->clock_var_m2);
    if (s == FSW_OK && !full && !(res->acc_3d_m <= st->cfg.limited_acc_max_m)) {
        /* 5. integrity: a limited fix the held clock's uncertainty makes worse than the bound is not published */
        s = FSW_E_ACCURACY;
        out->rejected[FSW_REJ_FIX_ACCURACY] += 1u;
    }
    out->status = s;
    if (s != FSW_OK) {
        report_refusal(res, s, out);
        return;
    }
    (void)fsw_lsq_velocity(sats, n, full, drift, res);
    for (int a = 0; a < 3; ++a) {
        out->pos_ecef_m[a] = res->pos_m[a];
        out->vel_ecef_m_s[a] = res->vel_valid ? res->vel_m_s[a] : 0.0;
        st->fix_pos_m[a] = res->pos_m[a];
        st->fix_vel_m_s[a] = res->vel_valid ? (float)res->vel_m_s[a] : 0.0f;
    }
    out->vel_valid = (uint8_t)res->vel_valid;
    out->clock_bias_m = res->clock_bias_m;
    out->clock_drift_m_s = res->vel_valid ? res->clock_drift_m_s : drift;
    out->isb_m = res->isb_m;
    out->gdop = res->gdop;
    out->pdop = res->pdop;
    out->hdop = res->hdop;
    out->vdop = res->vdop;
    out->tdop = res->tdop;
    out->residual_rms_m = res->residual_rms_m;
    for (int j = 0; j < n; ++j) {
        if (j == res->excluded) {
            out->excluded_system = sats[j].system;
            out->excluded_prn = sats[j].prn;
            out->rejected[FSW_REJ_SAT_EXCLUDED] += 1u;
            continue;
        }
        out->used_system[out->num_used] = sats[j].system;
        out->used_prn[out->num_used] = sats[j].prn;
        out->num_used = (int16_t)(out->num_used + 1);
    }
    st->has_fix = 1;
    st->fix_time = now;
    if (full) {
        st->has_full_fix = 1;
        st->full_time = now;
        st->full_bias_m = res->clock_bias_m;
        st->full_bias_var_m2 = res->clock_var_m2;
        st->full_drift_m_s = res->vel_valid ? res->clock_drift_m_s : st->full_drift_m_s;
    }
}

/* An epoch refused for its time (not after the last accepted one, or more than max_time_jump_s after it) is one
 * more on a candidate time line when it follows the previous refused epoch by 0 < step <= max_time_jump_s, else it
 * starts one. Returns 1 when the line is time_confirm_epochs long: the receiver's time really moved (a reset, a
 * long outage, a wrong first epoch), which one stray message cannot fake, as the next sane epoch breaks its line. */
static int time_line_confirmed(fsw_nav_state_t *st, double dt)
{
    const double step = dt - st->cand_dt_s;
    if (st->cand_count > 0u && step > 0.0 && step <= st->cfg.max_time_jump_s) {
        st->cand_count = (uint8_t)(st->cand_count < 255u ? st->cand_count + 1u : 255u);
    } else {
        st->cand_count = 1u;
    }
    st->cand_dt_s = dt;
    return st->cand_count >= (unsigned)st->cfg.time_confirm_epochs;
}

/* Re-anchors on a confirmed new time line: lock times and the last fix belong to the old line, so every channel
 * starts again and the next fix is a cold one (ephemerides are kept: their own validity is checked at use). */
static void time_line_restart(fsw_nav_state_t *st)
{
    unsigned char *b = (unsigned char *)st->ch;
    for (unsigned long i = 0; i < (unsigned long)sizeof st->ch; ++i) {
        b[i] = 0u;
    }
    for (int a = 0; a < 3; ++a) {
        st->fix_vel_m_s[a] = 0.0f;
    }
    st->has_time = 0u;
    st->has_fix = 0u;
    st->has_full_fix = 0u;
    st->time_resyncs += 1u;
}

fsw_status_t fsw_nav_step(fsw_nav_state_t *st, const fsw_epoch_t *meas, fsw_nav_output_t *out)
{
    if (st == 0 || meas == 0 || out == 0) {
        return FSW_E_NULL;
    }
    output_reset(out); /* out->rejected counts this epoch's rejections from here on */
    if (st->init_magic != FSW_NAV_MAGIC) {
        out->status = FSW_E_RANGE;
        return FSW_E_RANGE;
    }
    uint32_t *rej = out->rejected;
    const fsw_gps_time_t now = {meas->week, meas->tow_s};

    /* The epoch as a whole: time valid and moving forward, else nothing changes but the counters. */
    if (!fsw_is_finite(meas->tow_s) || meas->tow_s < 0.0 || meas->tow_s >= FSW_SECONDS_PER_WEEK || meas->week < 0) {
        rej[FSW_REJ_EPOCH_TIME] = 1u;
        add_counts(st, out);
        report_channels(st, st->last_time, out);
        out->status = FSW_E_RANGE;
        return FSW_E_RANGE;
    }
    double dt = st->has_time ? fsw_time_diff(now, st->last_time.week, st->last_time.tow_s) : 0.0;
    if (st->has_time && !(dt > 0.0 && dt <= st->cfg.max_time_jump_s)) {
        if (!time_line_confirmed(st, dt)) {
            const int backwards = !(dt > 0.0);
            rej[backwards ? FSW_REJ_EPOCH_BACKWARDS : FSW_REJ_EPOCH_JUMP] = 1u;
            add_counts(st, out);
            report_channels(st, st->last_time, out);
            out->status = backwards ? FSW_E_TIME_BACKWARDS : FSW_E_TIME_JUMP;
            return out->status;
        }
        time_line_restart(st);
        dt = 0.0;
    }
    st->cand_count = 0u;
    int n_obs = meas->num_obs;
    if (n_obs < 0) {
        rej[FSW_REJ_OBS_CAPACITY] += 1u;
        n_obs = 0;
    } else if (n_obs > FSW_MAX_OBS) {
        rej[FSW_REJ_OBS_CAPACITY] += (uint32_t)(n_obs - FSW_MAX_OBS);
        n_obs = FSW_MAX_OBS;
    }

    nav_fix(st, meas, n_obs, now, dt, out);
    add_counts(st, out);
    return FSW_OK;
}

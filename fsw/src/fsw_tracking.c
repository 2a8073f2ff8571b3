/* Channel state machines and channel allocation. */
#include "fsw/fsw_tracking.h"
#include "fsw/fsw_constants.h"
#include "fsw_math.h"
#include "fsw_time.h"

/* Continuity uses the nominal L1 wavelength of each system; a GLONASS FDMA channel differs from 1602 MHz by at
 * most 0.25 %, i.e. ~25 m over a second at 10 km/s, far inside the pseudorange jump tolerance. */
#define LAMBDA_GPS_M (FSW_C_M_S / FSW_GPS_L1_HZ)
#define LAMBDA_GLO_M (FSW_C_M_S / FSW_GLO_L1_BASE_HZ)
#define LAMBDA_BDS_M (FSW_C_M_S / FSW_BDS_B1I_HZ) /* Galileo E1 and BeiDou B1C are on GPS L1's carrier */

static void channel_clear(fsw_channel_t *c)
{
    fsw_channel_t z = {0.0, 0.0, 0, 0.0f, 0.0f, 0, 0, 0, FSW_CH_IDLE, 0, 0, 0};
    *c = z;
}

static void channel_lose(fsw_channel_t *c)
{
    c->state = FSW_CH_LOST;
    c->above = 0;
    c->below = 0;
}

static void channel_start_lock(fsw_channel_t *c, fsw_gps_time_t now)
{
    c->state = FSW_CH_TRACKING;
    c->lock_start_week = now.week;
    c->lock_start_tow_s = now.tow_s;
    c->below = 0;
}

double fsw_channel_lock_time(const fsw_channel_t *ch, fsw_gps_time_t now)
{
    if (ch == 0 || ch->state != FSW_CH_TRACKING) {
        return 0.0;
    }
    return fsw_time_diff(now, ch->lock_start_week, ch->lock_start_tow_s);
}

/* Is the change from the previous epoch beyond what the dynamics allow? Pseudorange against the trapezoidal
 * integral of the Doppler-derived range rate (-lambda D); Doppler against a rate bound. */
static int continuity_broken(const fsw_channel_t *c, const fsw_obs_t *o, const fsw_tracking_config_t *cfg,
                             double dt)
{
    if (!c->has_last || dt <= 0.0) {
        return 0;
    }
    const double lambda = (c->system == FSW_SYS_GLONASS)                             ? LAMBDA_GLO_M
                          : (c->system == FSW_SYS_BEIDOU && c->signal != FSW_SIG_B1C) ? LAMBDA_BDS_M
                                                                                     : LAMBDA_GPS_M;
    const double d_prev = (double)c->last_doppler_hz;
    const double predicted = -lambda * 0.5 * (d_prev + o->doppler_hz) * dt;
    if (fsw_fabs((o->pseudorange_m - c->last_pr_m) - predicted) > cfg->pr_jump_m) {
        return 1;
    }
    return fsw_fabs(o->doppler_hz - d_prev) > cfg->max_doppler_rate_hz_s * dt + cfg->doppler_jump_hz;
}

static void remember(fsw_channel_t *c, const fsw_obs_t *o)
{
    c->last_pr_m = o->pseudorange_m;
    c->last_doppler_hz = (float)o->doppler_hz;
    c->cn0_dbhz = o->cn0_dbhz;
    c->has_last = 1;
}

static void count_above(fsw_channel_t *c, const fsw_obs_t *o, const fsw_tracking_config_t *cfg, fsw_gps_time_t now)
{
    if ((double)o->cn0_dbhz >= cfg->acq_cn0_dbhz) {
        if (c->above < 255u) {
            c->above = (uint8_t)(c->above + 1u);
        }
    } else {
        c->above = 0;
    }
    if ((int)c->above >= cfg->acq_epochs) {
        channel_start_lock(c, now);
    } else {
        c->state = FSW_CH_ACQUIRING;
    }
}

/* Is candidate a stronger than b? C/N0 first, then the lower system and PRN, so the order is total. */
static int stronger(const fsw_obs_t *a, const fsw_obs_t *b)
{
    if (a->cn0_dbhz != b->cn0_dbhz) {
        return a->cn0_dbhz > b->cn0_dbhz;
    }
    if (a->system != b->system) {
        return a->system < b->system;
    }
    return a->prn < b->prn;
}

void fsw_tracking_update(fsw_channel_t ch[FSW_MAX_CHANNELS], const fsw_tracking_config_t *cfg, fsw_gps_time_t now,
                         double dt_s, const fsw_obs_t *obs, const uint8_t *valid, int n_obs,
                         int16_t ch_obs[FSW_MAX_CHANNELS], uint32_t rejected[FSW_REJ_COUNT])
{
    uint8_t taken[FSW_MAX_OBS];
    if (n_obs > FSW_MAX_OBS) {
        n_obs = FSW_MAX_OBS;
    }
    for (int i = 0; i < n_obs; ++i) {
        taken[i] = 0;
    }
    const int gap = dt_s > cfg->max_gap_s;
    /* the receiver's channels (tracking.channels): the validator keeps it in 1..FSW_MAX_CHANNELS; clamped here so a
     * direct caller's value can never index past the array */
    const int n_ch = cfg->channels < 0 ? 0 : (cfg->channels > FSW_MAX_CHANNELS ? FSW_MAX_CHANNELS : cfg->channels);
    for (int c = n_ch; c < FSW_MAX_CHANNELS; ++c) {
        if (ch[c].state != FSW_CH_IDLE) {
            channel_clear(&ch[c]);
        }
        ch_obs[c] = -1;
    }

    for (int c = 0; c < n_ch; ++c) {
        fsw_channel_t *k = &ch[c];
        ch_obs[c] = -1;
        if (k->state == FSW_CH_IDLE) {
            continue;
        }
        if (gap) { /* continuity cannot be asserted across the gap */
            if (k->state == FSW_CH_TRACKING) {
                channel_lose(k);
            }
            k->has_last = 0;
        }
        int found = -1;
        for (int i = 0; i < n_obs; ++i) {
            if (valid[i] && !taken[i] && obs[i].system == k->system && obs[i].prn == k->prn &&
                obs[i].signal == k->signal) {
                found = i;
                break;
            }
        }
        if (found < 0) { /* the signal disappeared */
            if (k->state == FSW_CH_TRACKING) {
                channel_lose(k);
                k->has_last = 0;
            } else {
                channel_clear(k);
            }
            continue;
        }
        taken[found] = 1;
        ch_obs[c] = (int16_t)found;
        const fsw_obs_t *o = &obs[found];
        if (k->state == FSW_CH_TRACKING) {
            if (continuity_broken(k, o, cfg, dt_s)) {
                channel_lose(k);
                rejected[FSW_REJ_OBS_CONTINUITY] += 1u;
                ch_obs[c] = -1;
            } else if ((double)o->cn0_dbhz < cfg->trk_cn0_dbhz) {
                k->below = (uint8_t)(k->below < 255u ? k->below + 1u : 255u);
                if ((int)k->below >= cfg->lose_epochs) {
                    channel_lose(k);
                }
            } else {
                k->below = 0;
            }
        } else { /* ACQUIRING or LOST: (re)acquire */
            count_above(k, o, cfg, now);
        }
        remember(k, o);
    }

    /* Allocation: strongest unassigned signals above the acquisition threshold get an idle channel, or else take
     * the weakest channel that is not TRACKING if it is weaker than them. */
    for (;;) {
        int best = -1;
        for (int i = 0; i < n_obs; ++i) {
            if (valid[i] && !taken[i] && (double)obs[i].cn0_dbhz >= cfg->acq_cn0_dbhz &&
                (best < 0 || stronger(&obs[i], &obs[best]))) {
                best = i;
            }
        }
        if (best < 0) {
            break;
        }
        taken[best] = 1;
        int slot = -1;
        for (int c = 0; c < n_ch && slot < 0; ++c) {
            if (ch[c].state == FSW_CH_IDLE) {
                slot = c;
            }
        }
        if (slot < 0) {
            for (int c = 0; c < n_ch; ++c) {
                if (ch[c].state != FSW_CH_TRACKING && ch[c].cn0_dbhz < obs[best].cn0_dbhz &&
                    (slot < 0 || ch[c].cn0_dbhz < ch[slot].cn0_dbhz)) {
                    slot = c;
                }
            }
        }
        if (slot < 0) {
            break; /* every channel busy with a stronger or tracked signal; weaker candidates fare no better */
        }
        fsw_channel_t *k = &ch[slot];
        channel_clear(k);
        k->system = obs[best].system;
        k->signal = obs[best].signal;
        k->prn = obs[best].prn;
        count_above(k, &obs[best], cfg, now);
        remember(k, &obs[best]);
        ch_obs[slot] = (int16_t)best;
    }
}

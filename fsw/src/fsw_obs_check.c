/* Observation validation (issue 3, Bad input): each bad item is rejected and counted by reason; the rest of the
 * epoch goes on. */
#include "fsw_math.h"
#include "fsw_nav_internal.h"

static fsw_reject_t obs_fault(const fsw_nav_state_t *st, const fsw_obs_t *o)
{
    const fsw_nav_config_t *c = &st->cfg;
    if (!(o->system == FSW_SYS_GPS && c->use_gps) && !(o->system == FSW_SYS_GLONASS && c->use_glonass) &&
        !(o->system == FSW_SYS_GALILEO && c->use_galileo) && !(o->system == FSW_SYS_BEIDOU && c->use_beidou)) {
        return FSW_REJ_OBS_SYSTEM;
    }
    /* B1C is BeiDou's only second signal here (fsw_signal_t). */
    if (o->signal != FSW_SIG_PRIMARY && !(o->signal == FSW_SIG_B1C && o->system == FSW_SYS_BEIDOU)) {
        return FSW_REJ_OBS_SYSTEM;
    }
    const int max_prn = (o->system == FSW_SYS_GPS)       ? FSW_MAX_GPS_SATS
                        : (o->system == FSW_SYS_GLONASS) ? FSW_MAX_GLO_SATS
                        : (o->system == FSW_SYS_GALILEO) ? FSW_MAX_GAL_SATS
                                                         : FSW_MAX_BDS_SATS;
    if (o->prn < 1 || o->prn > max_prn) {
        return FSW_REJ_OBS_PRN;
    }
    if (!fsw_is_finite(o->pseudorange_m) || !fsw_is_finite(o->doppler_hz) || !fsw_is_finite((double)o->cn0_dbhz)) {
        return FSW_REJ_OBS_NOT_FINITE;
    }
    if (o->pseudorange_m < st->pr_min_m || o->pseudorange_m > st->pr_max_m) {
        return FSW_REJ_OBS_PSEUDORANGE;
    }
    if ((double)o->cn0_dbhz < c->cn0_min_dbhz || (double)o->cn0_dbhz > c->cn0_max_dbhz) {
        return FSW_REJ_OBS_CN0;
    }
    if (fsw_fabs(o->doppler_hz) > c->max_doppler_hz) {
        return FSW_REJ_OBS_DOPPLER;
    }
    return FSW_REJ_COUNT; /* no fault */
}

void fsw_obs_validate(const fsw_nav_state_t *st, const fsw_obs_t *obs, int n, uint8_t *valid,
                      uint32_t rej[FSW_REJ_COUNT])
{
    for (int i = 0; i < n; ++i) {
        const fsw_reject_t r = obs_fault(st, &obs[i]);
        valid[i] = (uint8_t)(r == FSW_REJ_COUNT);
        if (!valid[i]) {
            rej[r] += 1u;
        }
    }
    /* Duplicates: a satellite reported twice cannot be told apart, so every copy is rejected. Each pair is compared
     * once (j > i) and marks both copies. */
    uint8_t dup[FSW_MAX_OBS];
    for (int i = 0; i < n; ++i) {
        dup[i] = 0;
    }
    for (int i = 0; i < n; ++i) {
        if (obs[i].system < FSW_SYS_GPS || obs[i].system > FSW_SYS_BEIDOU) {
            continue;
        }
        for (int j = i + 1; j < n; ++j) {
            if (obs[j].system == obs[i].system && obs[j].prn == obs[i].prn) {
                dup[i] = 1;
                dup[j] = 1;
            }
        }
        if (dup[i] && valid[i]) {
            valid[i] = 0;
            rej[FSW_REJ_OBS_DUPLICATE] += 1u;
        }
    }
}

/* UBX-RXM-RAWX (UBX-13003221 R25 32.18.4), version 0x01: one receiver epoch of raw measurements; the gnssId / sigId
 * of Galileo and BeiDou as UBX-18010854 R04 appendix B "Signal identifiers" has them. */
#include "fsw_target/fsw_ubx_msg.h"

#include <string.h>

#include "fsw/fsw_ephemeris.h"
#include "fsw/fsw_util.h"
#include "fsw_ubx_field.h"

fsw_ubx_status_t fsw_ubx_rawx_encode(const fsw_epoch_t *e, const int8_t *glo_freq, int8_t leap_s, uint8_t *out,
                                     size_t cap, size_t *n)
{
    uint8_t *pl;
    size_t len;
    int i;
    if (e == NULL) {
        return FSW_UBX_E_NULL;
    }
    if (e->num_obs < 0 || e->num_obs > FSW_MAX_OBS || e->num_obs > 255 || e->week < 0) {
        return FSW_UBX_E_RANGE;
    }
    if (!fsw_is_finite(e->tow_s)) {
        return FSW_UBX_E_NOT_FINITE;
    }
    len = FSW_UBX_RAWX_HEADER + FSW_UBX_RAWX_BLOCK * (size_t)e->num_obs;
    FSW_UBX_TRY(fsw_ubx_out_check(out, cap, len, n));
    pl = out + 6;
    memset(pl, 0, len);
    fsw_ubx_put_r8(pl + 0, e->tow_s);
    fsw_ubx_put_u2(pl + 8, (uint16_t)e->week);
    pl[10] = (uint8_t)leap_s;
    pl[11] = (uint8_t)e->num_obs;
    pl[12] = 0x01u; /* recStat: leapSec valid */
    pl[13] = 0x01u; /* version */
    for (i = 0; i < e->num_obs; ++i) {
        const fsw_obs_t *o = &e->obs[i];
        uint8_t *b = pl + FSW_UBX_RAWX_HEADER + FSW_UBX_RAWX_BLOCK * (size_t)i;
        int32_t cno;
        if (!fsw_is_finite(o->pseudorange_m) || !fsw_is_finite(o->doppler_hz) ||
            !fsw_is_finite((double)o->cn0_dbhz)) {
            return FSW_UBX_E_NOT_FINITE;
        }
        if (o->system == FSW_SYS_GPS) {
            if (o->prn < 1 || o->prn > 32) {
                return FSW_UBX_E_RANGE;
            }
            b[20] = FSW_UBX_GNSS_GPS;
            b[22] = 0u; /* L1 C/A */
            b[23] = 0u;
        } else if (o->system == FSW_SYS_GLONASS) {
            int k = 0;
            if (o->prn < 1 || o->prn > FSW_MAX_GLO_SATS) {
                return FSW_UBX_E_RANGE;
            }
            if (glo_freq != NULL) {
                k = glo_freq[o->prn];
            }
            if (k < -7 || k > 6) {
                return FSW_UBX_E_RANGE;
            }
            b[20] = FSW_UBX_GNSS_GLONASS;
            b[22] = 0u;                /* L1OF */
            b[23] = (uint8_t)(k + 7); /* freqId = k + 7 */
        } else if (o->system == FSW_SYS_GALILEO) {
            if (o->prn < 1 || o->prn > FSW_UBX_GAL_SV_MAX) {
                return FSW_UBX_E_RANGE;
            }
            b[20] = FSW_UBX_GNSS_GALILEO;
            b[22] = 0u; /* E1 C */
            b[23] = 0u;
        } else if (o->system == FSW_SYS_BEIDOU) {
            if (o->prn < 1 || o->prn > FSW_UBX_BDS_SV_MAX) {
                return FSW_UBX_E_RANGE;
            }
            b[20] = FSW_UBX_GNSS_BEIDOU;
            /* B1C (sigId 5), or B1I: D2 (1) from the GEOs, D1 (0) from the others */
            b[22] = (uint8_t)(o->signal == FSW_SIG_B1C ? FSW_UBX_SIG_BDS_B1C : fsw_bds_is_geo(o->prn) ? 1u : 0u);
            b[23] = 0u;
        } else {
            return FSW_UBX_E_RANGE;
        }
        if (o->signal != FSW_SIG_PRIMARY && !(o->signal == FSW_SIG_B1C && o->system == FSW_SYS_BEIDOU)) {
            return FSW_UBX_E_RANGE;
        }
        if (fsw_fabs(o->doppler_hz) > 3.0e38) {
            return FSW_UBX_E_RANGE;
        }
        FSW_UBX_TRY(fsw_ubx_quantize((double)o->cn0_dbhz, 1.0, 0.0, 255.0, &cno));
        fsw_ubx_put_r8(b + 0, o->pseudorange_m);
        fsw_ubx_put_r8(b + 8, 0.0);                  /* cpMes: no carrier phase */
        fsw_ubx_put_r4(b + 16, (float)o->doppler_hz); /* doMes, Hz, positive approaching */
        b[21] = (uint8_t)o->prn;
        fsw_ubx_put_u2(b + 24, 0u);                  /* locktime (carrier phase lock): none */
        b[26] = (uint8_t)cno;
        b[27] = 0x05u; /* prStdev: 0.01 * 2^5 = 0.32 m (nominal; the core weights by C/N0) */
        b[28] = 0x0Fu; /* cpStdev: not valid */
        b[29] = 0x05u;
        b[30] = 0x01u; /* trkStat: prValid */
    }
    *n = fsw_ubx_frame_finish(out, FSW_UBX_CLS_RXM, FSW_UBX_ID_RXM_RAWX, (uint16_t)len);
    return FSW_UBX_OK;
}

fsw_ubx_status_t fsw_ubx_rawx_decode(const uint8_t *pl, uint16_t len, fsw_epoch_t *e, fsw_ubx_rawx_info_t *info)
{
    unsigned nm, i;
    uint16_t week;
    double tow;
    if (pl == NULL || e == NULL || info == NULL) {
        return FSW_UBX_E_NULL;
    }
    memset(info, 0, sizeof *info);
    FSW_UBX_TRY(fsw_ubx_blocks(pl, len, FSW_UBX_RAWX_HEADER, 11u, FSW_UBX_RAWX_BLOCK, 255u, &nm));
    if (pl[13] != 0x01u) {
        return FSW_UBX_E_TYPE;
    }
    tow = fsw_ubx_get_r8(pl);
    week = fsw_ubx_get_u2(pl + 8);
    if (!fsw_is_finite(tow) || tow < 0.0 || tow >= FSW_SECONDS_PER_WEEK || week > (uint16_t)FSW_GPS_WEEK_MAX) {
        return FSW_UBX_E_RANGE;
    }
    info->leap_s = (int8_t)fsw_ubx_get_i1(pl[10]);
    info->rec_stat = pl[12];
    info->num_meas = (uint8_t)nm;
    e->week = (int16_t)week;
    e->tow_s = tow;
    e->num_obs = 0;
    for (i = 0u; i < nm; ++i) {
        const uint8_t *b = pl + FSW_UBX_RAWX_HEADER + FSW_UBX_RAWX_BLOCK * (size_t)i;
        fsw_obs_t *o;
        const uint8_t gnss = b[20], sv = b[21], sig = b[22], trk = b[30];
        const int sys = fsw_ubx_system(gnss);
        /* the first civil signal of each system: sigId 0, and for Galileo E1 B (1) as well as E1 C (0), for BeiDou
         * B1I D2 (1) as well as D1 (0); and BeiDou B1C (5) */
        const unsigned sig_max = (sys == FSW_SYS_GALILEO || sys == FSW_SYS_BEIDOU) ? 1u : 0u;
        const int b1c = sys == FSW_SYS_BEIDOU && sig == FSW_UBX_SIG_BDS_B1C;
        if (sys == FSW_SYS_NONE || (sig > sig_max && !b1c) || (trk & 0x01u) == 0u || e->num_obs >= FSW_MAX_OBS) {
            info->skipped++;
            continue;
        }
        o = &e->obs[e->num_obs];
        o->system = (int8_t)sys;
        o->signal = (int8_t)(b1c ? FSW_SIG_B1C : FSW_SIG_PRIMARY);
        o->prn = (int16_t)sv; /* range checked by the core (FSW_REJ_OBS_PRN) */
        o->pseudorange_m = fsw_ubx_get_r8(b);
        o->doppler_hz = (double)fsw_ubx_get_r4(b + 16);
        o->cn0_dbhz = (float)b[26];
        e->num_obs++;
    }
    return FSW_UBX_OK;
}

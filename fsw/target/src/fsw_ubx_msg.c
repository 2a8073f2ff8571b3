/* UBX message codecs: UBX-13003221 R25 chapter 32 (field tables of each message named below). */
#include "fsw_target/fsw_ubx_msg.h"

#include <math.h>
#include <string.h>

#include "fsw/fsw_constants.h"

#define GPS_PI 3.1415926535898 /* IS-GPS-200 20.3.3.4.3: semicircles to radians */
#define SEC_PER_DAY 86400
#define SEC_PER_WEEK 604800

const char *fsw_ubx_status_str(fsw_ubx_status_t s)
{
    switch (s) {
    case FSW_UBX_OK: return "ok";
    case FSW_UBX_E_NULL: return "null pointer";
    case FSW_UBX_E_LENGTH: return "payload length not the message's";
    case FSW_UBX_E_TYPE: return "message type or version not supported";
    case FSW_UBX_E_RANGE: return "value outside the field's range";
    case FSW_UBX_E_NOT_FINITE: return "value not finite";
    case FSW_UBX_E_SPACE: return "output buffer too small";
    case FSW_UBX_E_GRID: return "time not on the field's grid";
    case FSW_UBX_E_TIME: return "reference time not valid";
    default: return "unknown ubx status";
    }
}

fsw_ubx_msg_kind_t fsw_ubx_classify(const fsw_ubx_frame_t *f)
{
    if (f == NULL) {
        return FSW_UBX_MSG_UNKNOWN;
    }
    if (f->cls == FSW_UBX_CLS_RXM && f->id == FSW_UBX_ID_RXM_RAWX) {
        return FSW_UBX_MSG_RXM_RAWX;
    }
    if (f->cls == FSW_UBX_CLS_NAV && f->id == FSW_UBX_ID_NAV_PVT) {
        return FSW_UBX_MSG_NAV_PVT;
    }
    if (f->cls == FSW_UBX_CLS_NAV && f->id == FSW_UBX_ID_NAV_SAT) {
        return FSW_UBX_MSG_NAV_SAT;
    }
    if (f->cls == FSW_UBX_CLS_SEPNAV && f->id == FSW_UBX_ID_SEPNAV_FIX) {
        return FSW_UBX_MSG_SEPNAV_FIX;
    }
    if (f->cls == FSW_UBX_CLS_CFG && f->id == FSW_UBX_ID_CFG_RST) {
        return FSW_UBX_MSG_CFG_RST;
    }
    if (f->cls == FSW_UBX_CLS_MGA && f->len >= 1u && f->payload != NULL) {
        const uint8_t type = f->payload[0];
        if (f->id == FSW_UBX_ID_MGA_GPS && type == 0x01u) {
            return FSW_UBX_MSG_MGA_GPS_EPH;
        }
        if (f->id == FSW_UBX_ID_MGA_GLO && type == 0x01u) {
            return FSW_UBX_MSG_MGA_GLO_EPH;
        }
        if (f->id == FSW_UBX_ID_MGA_GLO && type == 0x03u) {
            return FSW_UBX_MSG_MGA_GLO_TIMEOFFSET;
        }
        if (f->id == FSW_UBX_ID_MGA_INI && type == 0x11u) {
            return FSW_UBX_MSG_MGA_INI_TIME_GNSS;
        }
    }
    return FSW_UBX_MSG_UNKNOWN;
}

/* ------------------------------------------------------------------------------------------ quantization */

/* I1 field: two's complement without an implementation-defined conversion. */
static int get_i1(uint8_t b)
{
    return b < 128u ? (int)b : (int)b - 256;
}

static int is_fin(double v)
{
    return v == v && v - v == 0.0;
}

/* round(v / scale) into [lo, hi]; FSW_UBX_E_NOT_FINITE or FSW_UBX_E_RANGE otherwise. */
static fsw_ubx_status_t q_int(double v, double scale, double lo, double hi, int32_t *out)
{
    double x;
    if (!is_fin(v)) {
        return FSW_UBX_E_NOT_FINITE;
    }
    x = v / scale;
    x = x < 0.0 ? -floor(-x + 0.5) : floor(x + 0.5);
    if (!(x >= lo && x <= hi)) {
        return FSW_UBX_E_RANGE;
    }
    *out = (int32_t)x;
    return FSW_UBX_OK;
}

/* Unsigned 32-bit fields go through a double too (exact below 2^53). */
static fsw_ubx_status_t q_u32(double v, double scale, uint32_t *out)
{
    double x;
    if (!is_fin(v)) {
        return FSW_UBX_E_NOT_FINITE;
    }
    x = floor(v / scale + 0.5);
    if (!(x >= 0.0 && x <= 4294967295.0)) {
        return FSW_UBX_E_RANGE;
    }
    *out = (uint32_t)x;
    return FSW_UBX_OK;
}

#define Q(call)                      \
    do {                             \
        fsw_ubx_status_t q_s_ = call; \
        if (q_s_ != FSW_UBX_OK) {    \
            return q_s_;             \
        }                            \
    } while (0)

static fsw_ubx_status_t out_check(uint8_t *out, size_t cap, size_t len, size_t *n)
{
    if (out == NULL || n == NULL) {
        return FSW_UBX_E_NULL;
    }
    *n = 0u;
    if (cap < len + FSW_UBX_OVERHEAD) {
        return FSW_UBX_E_SPACE;
    }
    return FSW_UBX_OK;
}

/* --------------------------------------------------------------------------------------- UBX-RXM-RAWX */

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
    if (!is_fin(e->tow_s)) {
        return FSW_UBX_E_NOT_FINITE;
    }
    len = FSW_UBX_RAWX_HEADER + FSW_UBX_RAWX_BLOCK * (size_t)e->num_obs;
    Q(out_check(out, cap, len, n));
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
        if (!is_fin(o->pseudorange_m) || !is_fin(o->doppler_hz) || !is_fin((double)o->cn0_dbhz)) {
            return FSW_UBX_E_NOT_FINITE;
        }
        if (o->system == FSW_SYS_GPS) {
            if (o->prn < 1 || o->prn > 32) {
                return FSW_UBX_E_RANGE;
            }
            b[20] = FSW_UBX_GNSS_GPS;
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
            b[23] = (uint8_t)(k + 7); /* freqId = k + 7 */
        } else {
            return FSW_UBX_E_RANGE;
        }
        if (fabs(o->doppler_hz) > 3.0e38) {
            return FSW_UBX_E_RANGE;
        }
        Q(q_int((double)o->cn0_dbhz, 1.0, 0.0, 255.0, &cno));
        fsw_ubx_put_r8(b + 0, o->pseudorange_m);
        fsw_ubx_put_r8(b + 8, 0.0);                  /* cpMes: no carrier phase */
        fsw_ubx_put_r4(b + 16, (float)o->doppler_hz); /* doMes, Hz, positive approaching */
        b[21] = (uint8_t)o->prn;
        b[22] = 0u;                                  /* sigId 0: L1 C/A */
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
    if (len < FSW_UBX_RAWX_HEADER) {
        return FSW_UBX_E_LENGTH;
    }
    nm = pl[11];
    if ((size_t)len != FSW_UBX_RAWX_HEADER + FSW_UBX_RAWX_BLOCK * (size_t)nm) {
        return FSW_UBX_E_LENGTH;
    }
    if (pl[13] != 0x01u) {
        return FSW_UBX_E_TYPE;
    }
    tow = fsw_ubx_get_r8(pl);
    week = fsw_ubx_get_u2(pl + 8);
    if (!is_fin(tow) || tow < 0.0 || tow >= (double)SEC_PER_WEEK || week > 32767u) {
        return FSW_UBX_E_RANGE;
    }
    info->leap_s = (int8_t)get_i1(pl[10]);
    info->rec_stat = pl[12];
    info->num_meas = (uint8_t)nm;
    e->week = (int16_t)week;
    e->tow_s = tow;
    e->num_obs = 0;
    for (i = 0u; i < nm; ++i) {
        const uint8_t *b = pl + FSW_UBX_RAWX_HEADER + FSW_UBX_RAWX_BLOCK * (size_t)i;
        fsw_obs_t *o;
        const uint8_t gnss = b[20], sv = b[21], sig = b[22], trk = b[30];
        if ((gnss != FSW_UBX_GNSS_GPS && gnss != FSW_UBX_GNSS_GLONASS) || sig != 0u || (trk & 0x01u) == 0u ||
            e->num_obs >= FSW_MAX_OBS) {
            info->skipped++;
            continue;
        }
        o = &e->obs[e->num_obs];
        o->system = (int8_t)(gnss == FSW_UBX_GNSS_GPS ? FSW_SYS_GPS : FSW_SYS_GLONASS);
        o->prn = (int16_t)sv; /* range checked by the core (FSW_REJ_OBS_PRN) */
        o->pseudorange_m = fsw_ubx_get_r8(b);
        o->doppler_hz = (double)fsw_ubx_get_r4(b + 16);
        o->cn0_dbhz = (float)b[26];
        e->num_obs++;
    }
    return FSW_UBX_OK;
}

/* ------------------------------------------------------------------------------------ UBX-MGA-GPS-EPH */

/* URA index upper bounds (IS-GPS-200 20.3.3.3.1.3), m; index 15: no accuracy prediction. */
static const double ura_bound[15] = {2.40, 3.40, 4.85, 6.85, 9.65, 13.65, 24.0, 48.0, 96.0, 192.0, 384.0, 768.0,
                                     1536.0, 3072.0, 6144.0};
/* ... and nominal values 2^(1 + N/2) (N <= 6), 2^(N - 2) (N >= 6). */
static const double ura_nominal[16] = {2.0, 2.8, 4.0, 5.7, 8.0, 11.3, 16.0, 32.0, 64.0, 128.0, 256.0, 512.0,
                                       1024.0, 2048.0, 4096.0, 6144.0};

static uint8_t ura_index(double ura_m)
{
    uint8_t i;
    for (i = 0u; i < 15u; ++i) {
        if (ura_m <= ura_bound[i]) {
            return i;
        }
    }
    return 15u;
}

/* Week of a time of week nearest to ref. */
static int16_t nearest_week(double tow_s, fsw_gps_time_t ref)
{
    double d = tow_s - ref.tow_s;
    int32_t w = ref.week;
    if (d > 0.5 * SEC_PER_WEEK) {
        w--;
    } else if (d < -0.5 * SEC_PER_WEEK) {
        w++;
    }
    return (int16_t)w;
}

static int ref_valid(fsw_gps_time_t ref)
{
    return ref.week >= 0 && ref.week <= 32767 && is_fin(ref.tow_s) && ref.tow_s >= 0.0 &&
           ref.tow_s < (double)SEC_PER_WEEK;
}

/* An angle in semicircles wrapped into [-1, 1): broadcast angles are signed 32-bit semicircle fields. */
static double wrap_sc(double rad)
{
    double sc = rad / GPS_PI;
    if (is_fin(sc) && (sc >= 1.0 || sc < -1.0)) {
        sc -= 2.0 * floor((sc + 1.0) / 2.0);
    }
    return sc;
}

fsw_ubx_status_t fsw_ubx_mga_gps_eph_encode(const fsw_gps_ephemeris_t *g, uint8_t *out, size_t cap, size_t *n)
{
    uint8_t *pl;
    int32_t v;
    uint32_t u;
    const double p31 = ldexp(1.0, -31), p43 = ldexp(1.0, -43), p29 = ldexp(1.0, -29), p5 = ldexp(1.0, -5);
    if (g == NULL) {
        return FSW_UBX_E_NULL;
    }
    Q(out_check(out, cap, FSW_UBX_MGA_GPS_EPH_LEN, n));
    if (g->prn < 1 || g->prn > 32 || g->health < 0 || g->health > 63 || g->iode < 0 || g->iode > 1023) {
        return FSW_UBX_E_RANGE;
    }
    if (!is_fin(g->toe_s) || !is_fin(g->toc_s) || !is_fin(g->ura_m) || !is_fin(g->fit_interval_s)) {
        return FSW_UBX_E_NOT_FINITE;
    }
    if (fmod(g->toe_s, 16.0) != 0.0 || fmod(g->toc_s, 16.0) != 0.0) {
        return FSW_UBX_E_GRID; /* toe, toc: U2 scale 2^4 s */
    }
    pl = out + 6;
    memset(pl, 0, FSW_UBX_MGA_GPS_EPH_LEN);
    pl[0] = 0x01u; /* type */
    pl[1] = 0x00u; /* version */
    pl[2] = (uint8_t)g->prn;
    pl[4] = (uint8_t)(g->fit_interval_s > 4.0 * 3600.0 ? 1u : 0u);
    pl[5] = ura_index(g->ura_m);
    pl[6] = (uint8_t)g->health;
    Q(q_int(g->tgd_s, p31, -128.0, 127.0, &v));
    pl[7] = (uint8_t)(int8_t)v;
    fsw_ubx_put_u2(pl + 8, (uint16_t)g->iode); /* IODC, low 8 bits = IODE */
    Q(q_int(g->toc_s, 16.0, 0.0, 65535.0, &v));
    fsw_ubx_put_u2(pl + 10, (uint16_t)v);
    Q(q_int(g->af2, ldexp(1.0, -55), -128.0, 127.0, &v));
    pl[13] = (uint8_t)(int8_t)v;
    Q(q_int(g->af1, p43, -32768.0, 32767.0, &v));
    fsw_ubx_put_i2(pl + 14, (int16_t)v);
    Q(q_int(g->af0, p31, -2147483648.0, 2147483647.0, &v));
    fsw_ubx_put_i4(pl + 16, v);
    Q(q_int(g->crs, p5, -32768.0, 32767.0, &v));
    fsw_ubx_put_i2(pl + 20, (int16_t)v);
    Q(q_int(g->delta_n / GPS_PI, p43, -32768.0, 32767.0, &v));
    fsw_ubx_put_i2(pl + 22, (int16_t)v);
    Q(q_int(wrap_sc(g->m0), p31, -2147483648.0, 2147483647.0, &v));
    fsw_ubx_put_i4(pl + 24, v);
    Q(q_int(g->cuc, p29, -32768.0, 32767.0, &v));
    fsw_ubx_put_i2(pl + 28, (int16_t)v);
    Q(q_int(g->cus, p29, -32768.0, 32767.0, &v));
    fsw_ubx_put_i2(pl + 30, (int16_t)v);
    Q(q_u32(g->e, ldexp(1.0, -33), &u));
    fsw_ubx_put_u4(pl + 32, u);
    Q(q_u32(g->sqrt_a, ldexp(1.0, -19), &u));
    fsw_ubx_put_u4(pl + 36, u);
    Q(q_int(g->toe_s, 16.0, 0.0, 65535.0, &v));
    fsw_ubx_put_u2(pl + 40, (uint16_t)v);
    Q(q_int(g->cic, p29, -32768.0, 32767.0, &v));
    fsw_ubx_put_i2(pl + 42, (int16_t)v);
    Q(q_int(wrap_sc(g->omega0), p31, -2147483648.0, 2147483647.0, &v));
    fsw_ubx_put_i4(pl + 44, v);
    Q(q_int(g->cis, p29, -32768.0, 32767.0, &v));
    fsw_ubx_put_i2(pl + 48, (int16_t)v);
    Q(q_int(g->crc, p5, -32768.0, 32767.0, &v));
    fsw_ubx_put_i2(pl + 50, (int16_t)v);
    Q(q_int(g->i0 / GPS_PI, p31, -2147483648.0, 2147483647.0, &v));
    fsw_ubx_put_i4(pl + 52, v);
    Q(q_int(wrap_sc(g->omega), p31, -2147483648.0, 2147483647.0, &v));
    fsw_ubx_put_i4(pl + 56, v);
    Q(q_int(g->omega_dot / GPS_PI, p43, -2147483648.0, 2147483647.0, &v));
    fsw_ubx_put_i4(pl + 60, v);
    Q(q_int(g->idot / GPS_PI, p43, -32768.0, 32767.0, &v));
    fsw_ubx_put_i2(pl + 64, (int16_t)v);
    *n = fsw_ubx_frame_finish(out, FSW_UBX_CLS_MGA, FSW_UBX_ID_MGA_GPS, FSW_UBX_MGA_GPS_EPH_LEN);
    return FSW_UBX_OK;
}

fsw_ubx_status_t fsw_ubx_mga_gps_eph_decode(const uint8_t *pl, uint16_t len, fsw_gps_time_t ref,
                                            fsw_gps_ephemeris_t *g)
{
    const double p31 = ldexp(1.0, -31), p43 = ldexp(1.0, -43), p29 = ldexp(1.0, -29), p5 = ldexp(1.0, -5);
    if (pl == NULL || g == NULL) {
        return FSW_UBX_E_NULL;
    }
    if (len != FSW_UBX_MGA_GPS_EPH_LEN) {
        return FSW_UBX_E_LENGTH;
    }
    if (pl[0] != 0x01u || pl[1] != 0x00u) {
        return FSW_UBX_E_TYPE;
    }
    if (!ref_valid(ref)) {
        return FSW_UBX_E_TIME;
    }
    memset(g, 0, sizeof *g);
    g->prn = (int16_t)pl[2];
    g->fit_interval_s = pl[4] != 0u ? 6.0 * 3600.0 : 0.0;
    g->ura_m = ura_nominal[pl[5] & 0x0Fu];
    g->health = (int8_t)(pl[6] & 0x3Fu);
    g->tgd_s = (double)get_i1(pl[7]) * p31;
    g->iode = (int16_t)(fsw_ubx_get_u2(pl + 8) & 0xFFu);
    g->toc_s = (double)fsw_ubx_get_u2(pl + 10) * 16.0;
    g->af2 = (double)get_i1(pl[13]) * ldexp(1.0, -55);
    g->af1 = (double)fsw_ubx_get_i2(pl + 14) * p43;
    g->af0 = (double)fsw_ubx_get_i4(pl + 16) * p31;
    g->crs = (double)fsw_ubx_get_i2(pl + 20) * p5;
    g->delta_n = (double)fsw_ubx_get_i2(pl + 22) * p43 * GPS_PI;
    g->m0 = (double)fsw_ubx_get_i4(pl + 24) * p31 * GPS_PI;
    g->cuc = (double)fsw_ubx_get_i2(pl + 28) * p29;
    g->cus = (double)fsw_ubx_get_i2(pl + 30) * p29;
    g->e = (double)fsw_ubx_get_u4(pl + 32) * ldexp(1.0, -33);
    g->sqrt_a = (double)fsw_ubx_get_u4(pl + 36) * ldexp(1.0, -19);
    g->toe_s = (double)fsw_ubx_get_u2(pl + 40) * 16.0;
    g->cic = (double)fsw_ubx_get_i2(pl + 42) * p29;
    g->omega0 = (double)fsw_ubx_get_i4(pl + 44) * p31 * GPS_PI;
    g->cis = (double)fsw_ubx_get_i2(pl + 48) * p29;
    g->crc = (double)fsw_ubx_get_i2(pl + 50) * p5;
    g->i0 = (double)fsw_ubx_get_i4(pl + 52) * p31 * GPS_PI;
    g->omega = (double)fsw_ubx_get_i4(pl + 56) * p31 * GPS_PI;
    g->omega_dot = (double)fsw_ubx_get_i4(pl + 60) * p43 * GPS_PI;
    g->idot = (double)fsw_ubx_get_i2(pl + 64) * p43 * GPS_PI;
    if (g->toe_s >= (double)SEC_PER_WEEK || g->toc_s >= (double)SEC_PER_WEEK) {
        return FSW_UBX_E_RANGE;
    }
    g->week = nearest_week(g->toe_s, ref);
    return FSW_UBX_OK;
}

/* ------------------------------------------------------------------------------------ UBX-MGA-GLO-EPH */

/* Seconds of the GLONASS day (UTC(SU) + 3 h) of a GPS time of week. */
static double glo_day_s(double tow_s, int leap_s)
{
    double t = fmod(tow_s - (double)leap_s + 10800.0, (double)SEC_PER_DAY);
    return t < 0.0 ? t + (double)SEC_PER_DAY : t;
}

fsw_ubx_status_t fsw_ubx_mga_glo_eph_encode(const fsw_glo_ephemeris_t *g, int leap_s, uint8_t *out, size_t cap,
                                            size_t *n)
{
    uint8_t *pl;
    int32_t v;
    int i;
    double tday;
    const double p11 = ldexp(1.0, -11), p20 = ldexp(1.0, -20), p30 = ldexp(1.0, -30);
    if (g == NULL) {
        return FSW_UBX_E_NULL;
    }
    Q(out_check(out, cap, FSW_UBX_MGA_GLO_EPH_LEN, n));
    if (g->slot < 1 || g->slot > FSW_MAX_GLO_SATS || g->freq_channel < -7 || g->freq_channel > 6 ||
        g->health < 0 || leap_s < -128 || leap_s > 127) {
        return FSW_UBX_E_RANGE;
    }
    if (!is_fin(g->tb_tow_s)) {
        return FSW_UBX_E_NOT_FINITE;
    }
    tday = glo_day_s(g->tb_tow_s, leap_s);
    if (fmod(tday, 900.0) != 0.0) {
        return FSW_UBX_E_GRID; /* tb: 15-minute index of the GLONASS day */
    }
    pl = out + 6;
    memset(pl, 0, FSW_UBX_MGA_GLO_EPH_LEN);
    pl[0] = 0x01u;
    pl[1] = 0x00u;
    pl[2] = (uint8_t)g->slot;
    pl[4] = 0u;    /* FT: accuracy index 0 (1 m) */
    pl[5] = (uint8_t)g->health;
    pl[6] = 1u;    /* M: GLONASS-M */
    pl[7] = (uint8_t)g->freq_channel;
    for (i = 0; i < 3; ++i) {
        Q(q_int(g->pos_m[i] * 1e-3, p11, -2147483648.0, 2147483647.0, &v));
        fsw_ubx_put_i4(pl + 8 + 4 * i, v);
        Q(q_int(g->vel_m_s[i] * 1e-3, p20, -2147483648.0, 2147483647.0, &v));
        fsw_ubx_put_i4(pl + 20 + 4 * i, v);
        Q(q_int(g->acc_m_s2[i] * 1e-3, p30, -128.0, 127.0, &v));
        pl[32 + i] = (uint8_t)(int8_t)v;
    }
    pl[35] = (uint8_t)(tday / 900.0);
    Q(q_int(g->gamma_n, ldexp(1.0, -40), -32768.0, 32767.0, &v));
    fsw_ubx_put_i2(pl + 36, (int16_t)v);
    pl[38] = 0u; /* E: age of data, days */
    pl[39] = 0u; /* deltaTau: L1/L2 delay, not used */
    Q(q_int(g->tau_n_s, p30, -2147483648.0, 2147483647.0, &v));
    fsw_ubx_put_i4(pl + 40, v);
    *n = fsw_ubx_frame_finish(out, FSW_UBX_CLS_MGA, FSW_UBX_ID_MGA_GLO, FSW_UBX_MGA_GLO_EPH_LEN);
    return FSW_UBX_OK;
}

fsw_ubx_status_t fsw_ubx_mga_glo_eph_decode(const uint8_t *pl, uint16_t len, fsw_gps_time_t ref, int leap_s,
                                            double tau_gps_s, fsw_glo_ephemeris_t *g)
{
    const double p11 = ldexp(1.0, -11), p20 = ldexp(1.0, -20), p30 = ldexp(1.0, -30);
    double ref_day, tb_day, d, t;
    int32_t week;
    int i;
    if (pl == NULL || g == NULL) {
        return FSW_UBX_E_NULL;
    }
    if (len != FSW_UBX_MGA_GLO_EPH_LEN) {
        return FSW_UBX_E_LENGTH;
    }
    if (pl[0] != 0x01u || pl[1] != 0x00u) {
        return FSW_UBX_E_TYPE;
    }
    if (!ref_valid(ref) || leap_s < -128 || leap_s > 127 || !is_fin(tau_gps_s)) {
        return FSW_UBX_E_TIME;
    }
    if (pl[35] > 95u) {
        return FSW_UBX_E_RANGE;
    }
    memset(g, 0, sizeof *g);
    g->slot = (int16_t)pl[2];
    g->health = (int8_t)(pl[5] & 0x07u);
    g->freq_channel = (int8_t)get_i1(pl[7]);
    for (i = 0; i < 3; ++i) {
        g->pos_m[i] = (double)fsw_ubx_get_i4(pl + 8 + 4 * i) * p11 * 1e3;
        g->vel_m_s[i] = (double)fsw_ubx_get_i4(pl + 20 + 4 * i) * p20 * 1e3;
        g->acc_m_s2[i] = (double)get_i1(pl[32 + i]) * p30 * 1e3;
    }
    g->gamma_n = (double)fsw_ubx_get_i2(pl + 36) * ldexp(1.0, -40);
    g->tau_n_s = (double)fsw_ubx_get_i4(pl + 40) * p30;
    g->tau_gps_s = tau_gps_s;
    /* tb in GPS time: the instant within 12 h of ref whose GLONASS time of day is tb. */
    tb_day = (double)pl[35] * 900.0;
    ref_day = glo_day_s(ref.tow_s, leap_s);
    d = tb_day - ref_day;
    if (d > 0.5 * SEC_PER_DAY) {
        d -= (double)SEC_PER_DAY;
    } else if (d < -0.5 * SEC_PER_DAY) {
        d += (double)SEC_PER_DAY;
    }
    t = ref.tow_s + d;
    week = ref.week;
    if (t < 0.0) {
        t += (double)SEC_PER_WEEK;
        week--;
    } else if (t >= (double)SEC_PER_WEEK) {
        t -= (double)SEC_PER_WEEK;
        week++;
    }
    if (week < 0) {
        return FSW_UBX_E_TIME;
    }
    /* tb is whole seconds: remove the rounding that ref's fraction brought in */
    g->tb_tow_s = floor(t + 0.5);
    g->week = (int16_t)week;
    return FSW_UBX_OK;
}

fsw_ubx_status_t fsw_ubx_mga_glo_timeoffset_encode(double tau_gps_s, uint16_t day_n, uint8_t *out, size_t cap,
                                                   size_t *n)
{
    uint8_t *pl;
    int32_t v;
    Q(out_check(out, cap, FSW_UBX_MGA_GLO_TIMEOFFSET_LEN, n));
    Q(q_int(tau_gps_s, ldexp(1.0, -31), -2147483648.0, 2147483647.0, &v));
    pl = out + 6;
    memset(pl, 0, FSW_UBX_MGA_GLO_TIMEOFFSET_LEN);
    pl[0] = 0x03u;
    pl[1] = 0x00u;
    fsw_ubx_put_u2(pl + 2, day_n);
    fsw_ubx_put_i4(pl + 4, 0);  /* tauC: GLONASS - UTC(SU), not used */
    fsw_ubx_put_i4(pl + 8, v);  /* tauGps */
    *n = fsw_ubx_frame_finish(out, FSW_UBX_CLS_MGA, FSW_UBX_ID_MGA_GLO, FSW_UBX_MGA_GLO_TIMEOFFSET_LEN);
    return FSW_UBX_OK;
}

fsw_ubx_status_t fsw_ubx_mga_glo_timeoffset_decode(const uint8_t *pl, uint16_t len, double *tau_gps_s)
{
    if (pl == NULL || tau_gps_s == NULL) {
        return FSW_UBX_E_NULL;
    }
    if (len != FSW_UBX_MGA_GLO_TIMEOFFSET_LEN) {
        return FSW_UBX_E_LENGTH;
    }
    if (pl[0] != 0x03u || pl[1] != 0x00u) {
        return FSW_UBX_E_TYPE;
    }
    *tau_gps_s = (double)fsw_ubx_get_i4(pl + 8) * ldexp(1.0, -31);
    return FSW_UBX_OK;
}

/* ------------------------------------------------------------------------------- UBX-MGA-INI-TIME_GNSS */

fsw_ubx_status_t fsw_ubx_mga_ini_time_encode(fsw_gps_time_t t, double acc_s, uint8_t *out, size_t cap, size_t *n)
{
    uint8_t *pl;
    double s, ns, acc_whole;
    uint32_t acc_ns;
    Q(out_check(out, cap, FSW_UBX_MGA_INI_TIME_LEN, n));
    if (!ref_valid(t) || !is_fin(acc_s) || acc_s < 0.0 || acc_s > 65535.0) {
        return FSW_UBX_E_RANGE;
    }
    s = floor(t.tow_s);
    ns = floor((t.tow_s - s) * 1e9 + 0.5);
    if (ns >= 1e9) {
        ns = 999999999.0;
    }
    acc_whole = floor(acc_s);
    acc_ns = (uint32_t)floor((acc_s - acc_whole) * 1e9);
    pl = out + 6;
    memset(pl, 0, FSW_UBX_MGA_INI_TIME_LEN);
    pl[0] = 0x11u;
    pl[1] = 0x00u;
    pl[2] = 0x00u; /* ref: on receipt of the message */
    pl[3] = FSW_UBX_GNSS_GPS;
    fsw_ubx_put_u2(pl + 6, (uint16_t)t.week);
    fsw_ubx_put_u4(pl + 8, (uint32_t)s);
    fsw_ubx_put_u4(pl + 12, (uint32_t)ns);
    fsw_ubx_put_u2(pl + 16, (uint16_t)acc_whole);
    fsw_ubx_put_u4(pl + 20, acc_ns);
    *n = fsw_ubx_frame_finish(out, FSW_UBX_CLS_MGA, FSW_UBX_ID_MGA_INI, FSW_UBX_MGA_INI_TIME_LEN);
    return FSW_UBX_OK;
}

fsw_ubx_status_t fsw_ubx_mga_ini_time_decode(const uint8_t *pl, uint16_t len, fsw_gps_time_t *t)
{
    uint32_t s, ns;
    uint16_t week;
    if (pl == NULL || t == NULL) {
        return FSW_UBX_E_NULL;
    }
    if (len != FSW_UBX_MGA_INI_TIME_LEN) {
        return FSW_UBX_E_LENGTH;
    }
    if (pl[0] != 0x11u || pl[1] != 0x00u) {
        return FSW_UBX_E_TYPE;
    }
    if (pl[3] != FSW_UBX_GNSS_GPS) {
        return FSW_UBX_E_TYPE; /* only GPS time is accepted */
    }
    week = fsw_ubx_get_u2(pl + 6);
    s = fsw_ubx_get_u4(pl + 8);
    ns = fsw_ubx_get_u4(pl + 12);
    if (week > 32767u || s >= (uint32_t)SEC_PER_WEEK || ns >= 1000000000u) {
        return FSW_UBX_E_RANGE;
    }
    t->week = (int32_t)week;
    t->tow_s = (double)s + (double)ns * 1e-9;
    return FSW_UBX_OK;
}

/* ------------------------------------------------------------------------------------------ UBX-CFG-RST */

fsw_ubx_status_t fsw_ubx_cfg_rst_encode(uint16_t nav_bbr_mask, uint8_t reset_mode, uint8_t *out, size_t cap,
                                        size_t *n)
{
    Q(out_check(out, cap, FSW_UBX_CFG_RST_LEN, n));
    fsw_ubx_put_u2(out + 6, nav_bbr_mask);
    out[8] = reset_mode;
    out[9] = 0u;
    *n = fsw_ubx_frame_finish(out, FSW_UBX_CLS_CFG, FSW_UBX_ID_CFG_RST, FSW_UBX_CFG_RST_LEN);
    return FSW_UBX_OK;
}

fsw_ubx_status_t fsw_ubx_cfg_rst_decode(const uint8_t *pl, uint16_t len, uint16_t *nav_bbr_mask)
{
    if (pl == NULL || nav_bbr_mask == NULL) {
        return FSW_UBX_E_NULL;
    }
    if (len != FSW_UBX_CFG_RST_LEN) {
        return FSW_UBX_E_LENGTH;
    }
    *nav_bbr_mask = fsw_ubx_get_u2(pl);
    return FSW_UBX_OK;
}

/* ------------------------------------------------------------------------------------------ geodesy */

void fsw_wgs84_geo_to_ecef(double lat_rad, double lon_rad, double h_m, double ecef_m[3])
{
    const double e2 = FSW_WGS84_F * (2.0 - FSW_WGS84_F);
    const double sl = sin(lat_rad), cl = cos(lat_rad);
    const double nr = FSW_WGS84_A / sqrt(1.0 - e2 * sl * sl);
    ecef_m[0] = (nr + h_m) * cl * cos(lon_rad);
    ecef_m[1] = (nr + h_m) * cl * sin(lon_rad);
    ecef_m[2] = (nr * (1.0 - e2) + h_m) * sl;
}

/* Iterative latitude (converges to 1e-12 rad within a few passes for heights below 10^4 km). */
void fsw_wgs84_ecef_to_geo(const double r[3], double *lat_rad, double *lon_rad, double *h_m)
{
    const double e2 = FSW_WGS84_F * (2.0 - FSW_WGS84_F);
    const double p = sqrt(r[0] * r[0] + r[1] * r[1]);
    double lat, h = 0.0, nr = FSW_WGS84_A;
    int k;
    *lon_rad = atan2(r[1], r[0]);
    if (p < 1e-3) {
        *lat_rad = r[2] >= 0.0 ? 0.5 * 3.14159265358979323846 : -0.5 * 3.14159265358979323846;
        *h_m = fabs(r[2]) - FSW_WGS84_A * (1.0 - FSW_WGS84_F);
        return;
    }
    lat = atan2(r[2], p * (1.0 - e2));
    for (k = 0; k < 10; ++k) {
        const double sl = sin(lat);
        double lat_new;
        nr = FSW_WGS84_A / sqrt(1.0 - e2 * sl * sl);
        h = p / cos(lat) - nr;
        lat_new = atan2(r[2], p * (1.0 - e2 * nr / (nr + h)));
        if (fabs(lat_new - lat) < 1e-13) {
            lat = lat_new;
            break;
        }
        lat = lat_new;
    }
    {
        const double sl = sin(lat);
        nr = FSW_WGS84_A / sqrt(1.0 - e2 * sl * sl);
        /* height from the better-conditioned component */
        h = fabs(lat) < 0.785398 ? p / cos(lat) - nr : r[2] / sl - nr * (1.0 - e2);
    }
    *lat_rad = lat;
    *h_m = h;
}

/* ------------------------------------------------------------------------------------------ UTC */

static int is_leap(int y)
{
    return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
}

fsw_ubx_status_t fsw_gps_to_utc(fsw_gps_time_t t, int leap_s, fsw_utc_t *u)
{
    static const uint8_t mdays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    double whole, frac, secs;
    long days, sod;
    int y = 1980, m = 0;
    if (u == NULL) {
        return FSW_UBX_E_NULL;
    }
    if (!ref_valid(t) || leap_s < -128 || leap_s > 127) {
        return FSW_UBX_E_RANGE;
    }
    /* 1980-01-06 is day 5 of 1980 (0-based) */
    secs = (double)t.week * (double)SEC_PER_WEEK + t.tow_s - (double)leap_s + 5.0 * SEC_PER_DAY;
    if (secs < 0.0) {
        return FSW_UBX_E_RANGE;
    }
    whole = floor(secs);
    frac = secs - whole;
    days = (long)floor(whole / SEC_PER_DAY);
    sod = (long)(whole - (double)days * SEC_PER_DAY);
    while (days >= (is_leap(y) ? 366L : 365L)) {
        days -= is_leap(y) ? 366L : 365L;
        y++;
    }
    while (m < 12) {
        long md = (long)mdays[m] + (m == 1 && is_leap(y) ? 1L : 0L);
        if (days < md) {
            break;
        }
        days -= md;
        m++;
    }
    u->year = (uint16_t)y;
    u->month = (uint8_t)(m + 1);
    u->day = (uint8_t)(days + 1);
    u->hour = (uint8_t)(sod / 3600L);
    u->min = (uint8_t)((sod / 60L) % 60L);
    u->sec = (uint8_t)(sod % 60L);
    u->nano_ns = (uint32_t)floor(frac * 1e9 + 0.5);
    if (u->nano_ns > 999999999u) {
        u->nano_ns = 999999999u;
    }
    return FSW_UBX_OK;
}

/* --------------------------------------------------------------------------------------- UBX-NAV-PVT */

fsw_ubx_status_t fsw_ubx_nav_pvt_encode(const fsw_ubx_nav_pvt_t *m, uint8_t *out, size_t cap, size_t *n)
{
    uint8_t *pl;
    if (m == NULL) {
        return FSW_UBX_E_NULL;
    }
    Q(out_check(out, cap, FSW_UBX_NAV_PVT_LEN, n));
    pl = out + 6;
    memset(pl, 0, FSW_UBX_NAV_PVT_LEN);
    fsw_ubx_put_u4(pl + 0, m->itow_ms);
    fsw_ubx_put_u2(pl + 4, m->year);
    pl[6] = m->month;
    pl[7] = m->day;
    pl[8] = m->hour;
    pl[9] = m->min;
    pl[10] = m->sec;
    pl[11] = m->valid;
    fsw_ubx_put_u4(pl + 12, m->t_acc_ns);
    fsw_ubx_put_i4(pl + 16, m->nano_ns);
    pl[20] = m->fix_type;
    pl[21] = m->flags;
    pl[22] = m->flags2;
    pl[23] = m->num_sv;
    fsw_ubx_put_i4(pl + 24, m->lon_e7);
    fsw_ubx_put_i4(pl + 28, m->lat_e7);
    fsw_ubx_put_i4(pl + 32, m->height_mm);
    fsw_ubx_put_i4(pl + 36, m->hmsl_mm);
    fsw_ubx_put_u4(pl + 40, m->h_acc_mm);
    fsw_ubx_put_u4(pl + 44, m->v_acc_mm);
    fsw_ubx_put_i4(pl + 48, m->vel_n_mm_s);
    fsw_ubx_put_i4(pl + 52, m->vel_e_mm_s);
    fsw_ubx_put_i4(pl + 56, m->vel_d_mm_s);
    fsw_ubx_put_i4(pl + 60, m->gspeed_mm_s);
    fsw_ubx_put_i4(pl + 64, m->head_mot_e5);
    fsw_ubx_put_u4(pl + 68, m->s_acc_mm_s);
    fsw_ubx_put_u4(pl + 72, m->head_acc_e5);
    fsw_ubx_put_u2(pl + 76, m->pdop_e2);
    *n = fsw_ubx_frame_finish(out, FSW_UBX_CLS_NAV, FSW_UBX_ID_NAV_PVT, FSW_UBX_NAV_PVT_LEN);
    return FSW_UBX_OK;
}

fsw_ubx_status_t fsw_ubx_nav_pvt_decode(const uint8_t *pl, uint16_t len, fsw_ubx_nav_pvt_t *m)
{
    if (pl == NULL || m == NULL) {
        return FSW_UBX_E_NULL;
    }
    if (len != FSW_UBX_NAV_PVT_LEN) {
        return FSW_UBX_E_LENGTH;
    }
    memset(m, 0, sizeof *m);
    m->itow_ms = fsw_ubx_get_u4(pl + 0);
    m->year = fsw_ubx_get_u2(pl + 4);
    m->month = pl[6];
    m->day = pl[7];
    m->hour = pl[8];
    m->min = pl[9];
    m->sec = pl[10];
    m->valid = pl[11];
    m->t_acc_ns = fsw_ubx_get_u4(pl + 12);
    m->nano_ns = fsw_ubx_get_i4(pl + 16);
    m->fix_type = pl[20];
    m->flags = pl[21];
    m->flags2 = pl[22];
    m->num_sv = pl[23];
    m->lon_e7 = fsw_ubx_get_i4(pl + 24);
    m->lat_e7 = fsw_ubx_get_i4(pl + 28);
    m->height_mm = fsw_ubx_get_i4(pl + 32);
    m->hmsl_mm = fsw_ubx_get_i4(pl + 36);
    m->h_acc_mm = fsw_ubx_get_u4(pl + 40);
    m->v_acc_mm = fsw_ubx_get_u4(pl + 44);
    m->vel_n_mm_s = fsw_ubx_get_i4(pl + 48);
    m->vel_e_mm_s = fsw_ubx_get_i4(pl + 52);
    m->vel_d_mm_s = fsw_ubx_get_i4(pl + 56);
    m->gspeed_mm_s = fsw_ubx_get_i4(pl + 60);
    m->head_mot_e5 = fsw_ubx_get_i4(pl + 64);
    m->s_acc_mm_s = fsw_ubx_get_u4(pl + 68);
    m->head_acc_e5 = fsw_ubx_get_u4(pl + 72);
    m->pdop_e2 = fsw_ubx_get_u2(pl + 76);
    if (m->lat_e7 < -900000000 || m->lat_e7 > 900000000 || m->lon_e7 < -1800000000 || m->lon_e7 > 1800000000) {
        return FSW_UBX_E_RANGE;
    }
    return FSW_UBX_OK;
}

#define DEG_PER_RAD 57.295779513082320876798
static const double k_pi = 3.14159265358979323846;

fsw_ubx_status_t fsw_ubx_nav_pvt_from_output(const fsw_nav_output_t *o, fsw_gps_time_t t, int leap_s,
                                             fsw_ubx_nav_pvt_t *m)
{
    fsw_utc_t u;
    double itow;
    if (o == NULL || m == NULL) {
        return FSW_UBX_E_NULL;
    }
    memset(m, 0, sizeof *m);
    Q(fsw_gps_to_utc(t, leap_s, &u));
    itow = floor(t.tow_s * 1e3 + 0.5);
    m->itow_ms = (uint32_t)(itow >= 604800000.0 ? 604799999.0 : itow);
    m->year = u.year;
    m->month = u.month;
    m->day = u.day;
    m->hour = u.hour;
    m->min = u.min;
    m->sec = u.sec;
    m->nano_ns = (int32_t)u.nano_ns;
    m->valid = 0x07u;
    m->t_acc_ns = 0xFFFFFFFFu;
    m->h_acc_mm = 0xFFFFFFFFu;
    m->v_acc_mm = 0xFFFFFFFFu;
    m->s_acc_mm_s = 0xFFFFFFFFu;
    m->head_acc_e5 = 0xFFFFFFFFu;
    m->pdop_e2 = 9999u;
    if (o->status == FSW_OK && o->problem != FSW_PROBLEM_NONE) {
        double lat, lon, h, sl, cl, so, co, vn, ve, vd, gs;
        int32_t v;
        const double zero[3] = {0.0, 0.0, 0.0};
        const double *x = o->pos_ecef_m, *w = o->vel_valid ? o->vel_ecef_m_s : zero;
        fsw_wgs84_ecef_to_geo(x, &lat, &lon, &h);
        Q(q_int(lat * DEG_PER_RAD, 1e-7, -900000000.0, 900000000.0, &m->lat_e7));
        Q(q_int(lon * DEG_PER_RAD, 1e-7, -1800000000.0, 1800000000.0, &m->lon_e7));
        Q(q_int(h, 1e-3, -2147483648.0, 2147483647.0, &m->height_mm));
        m->hmsl_mm = m->height_mm; /* no geoid model onboard: MSL reported as ellipsoidal height */
        sl = sin(lat);
        cl = cos(lat);
        so = sin(lon);
        co = cos(lon);
        vn = -sl * co * w[0] - sl * so * w[1] + cl * w[2];
        ve = -so * w[0] + co * w[1];
        vd = -cl * co * w[0] - cl * so * w[1] - sl * w[2];
        Q(q_int(vn, 1e-3, -2147483648.0, 2147483647.0, &m->vel_n_mm_s));
        Q(q_int(ve, 1e-3, -2147483648.0, 2147483647.0, &m->vel_e_mm_s));
        Q(q_int(vd, 1e-3, -2147483648.0, 2147483647.0, &m->vel_d_mm_s));
        gs = sqrt(vn * vn + ve * ve);
        Q(q_int(gs, 1e-3, 0.0, 2147483647.0, &m->gspeed_mm_s));
        if (gs > 0.0) {
            double hd = atan2(ve, vn) * DEG_PER_RAD;
            if (hd < 0.0) {
                hd += 360.0;
            }
            Q(q_int(hd, 1e-5, 0.0, 36000000.0, &m->head_mot_e5));
        }
        if (is_fin(o->pdop) && o->pdop >= 0.0) {
            Q(q_int(o->pdop < 655.35 ? o->pdop : 655.35, 0.01, 0.0, 65535.0, &v));
            m->pdop_e2 = (uint16_t)v;
        }
        m->fix_type = o->problem == FSW_PROBLEM_FULL ? 3u : 2u; /* limited (clock held) reported as 2 */
        m->flags = 0x01u;                                         /* gnssFixOK */
        m->num_sv = (uint8_t)(o->num_used > 0 ? o->num_used : 0);
    }
    return FSW_UBX_OK;
}

void fsw_ubx_nav_pvt_to_ecef(const fsw_ubx_nav_pvt_t *m, double pos_m[3], double vel_m_s[3])
{
    const double lat = (double)m->lat_e7 * 1e-7 * k_pi / 180.0;
    const double lon = (double)m->lon_e7 * 1e-7 * k_pi / 180.0;
    const double vn = (double)m->vel_n_mm_s * 1e-3, ve = (double)m->vel_e_mm_s * 1e-3,
                 vd = (double)m->vel_d_mm_s * 1e-3;
    const double sl = sin(lat), cl = cos(lat), so = sin(lon), co = cos(lon);
    fsw_wgs84_geo_to_ecef(lat, lon, (double)m->height_mm * 1e-3, pos_m);
    vel_m_s[0] = -sl * co * vn - so * ve - cl * co * vd;
    vel_m_s[1] = -sl * so * vn + co * ve - cl * so * vd;
    vel_m_s[2] = cl * vn - sl * vd;
}

/* --------------------------------------------------------------------------------------- UBX-NAV-SAT */

static uint32_t itow_of(fsw_gps_time_t t)
{
    double itow = floor(t.tow_s * 1e3 + 0.5);
    return (uint32_t)(itow >= 604800000.0 ? 604799999.0 : itow);
}

/* Pseudorange residual of a fix-group satellite against the solution: the least squares' model without the
 * atmosphere (pr = |R3(we tau) s - x| + b + [GLONASS] isb, tau = range / c, two light-time passes as in fsw_lsq.c).
 * Its own small code here: the core does not expose per-satellite residuals. */
static double pr_residual(const fsw_nav_output_t *o, const fsw_lsq_sat_t *ls)
{
    double r, d[3];
    int pass;
    d[0] = ls->pos_m[0] - o->pos_ecef_m[0];
    d[1] = ls->pos_m[1] - o->pos_ecef_m[1];
    d[2] = ls->pos_m[2] - o->pos_ecef_m[2];
    r = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (pass = 0; pass < 2; ++pass) {
        const double th = FSW_GPS_OMEGA_E * r / FSW_C_M_S, c = cos(th), sn = sin(th);
        d[0] = c * ls->pos_m[0] + sn * ls->pos_m[1] - o->pos_ecef_m[0];
        d[1] = -sn * ls->pos_m[0] + c * ls->pos_m[1] - o->pos_ecef_m[1];
        r = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    }
    return ls->pr_m - r - o->clock_bias_m - (ls->system == FSW_SYS_GLONASS ? o->isb_m : 0.0);
}

int fsw_ubx_nav_sat_sv_from_output(const fsw_nav_output_t *o, int c, fsw_ubx_nav_sat_sv_t *sv)
{
    const fsw_channel_report_t *ch;
    const int fix = o->status == FSW_OK && o->problem != FSW_PROBLEM_NONE;
    int i, k;
    uint32_t q;
    int32_t cno;
    if (c < 0 || c >= o->num_channels || c >= FSW_MAX_CHANNELS) {
        return 0;
    }
    ch = &o->channels[c];
    if (ch->prn <= 0 || ch->prn > 255 || (ch->system != FSW_SYS_GPS && ch->system != FSW_SYS_GLONASS)) {
        return 0;
    }
    memset(sv, 0, sizeof *sv);
    sv->gnss_id = ch->system == FSW_SYS_GLONASS ? FSW_UBX_GNSS_GLONASS : FSW_UBX_GNSS_GPS;
    sv->sv_id = (uint8_t)ch->prn;
    cno = is_fin((double)ch->cn0_dbhz) ? (int32_t)floor((double)ch->cn0_dbhz + 0.5) : 0;
    sv->cno = (uint8_t)(cno < 0 ? 0 : (cno > 255 ? 255 : cno));
    q = ch->state == FSW_CH_TRACKING ? 4u : (ch->state == FSW_CH_ACQUIRING ? 1u : (ch->state == FSW_CH_LOST ? 3u : 0u));
    sv->flags = q;
    for (i = 0; i < o->num_used && i < FSW_MAX_FIX_SATS; ++i) {
        if (o->used_system[i] == ch->system && o->used_prn[i] == ch->prn) {
            sv->flags |= FSW_UBX_NAV_SAT_SV_USED;
        }
    }
    for (k = 0; fix && k < o->num_sats && k < FSW_MAX_FIX_SATS; ++k) {
        const fsw_lsq_sat_t *ls = &o->sats[k];
        if (ls->system == ch->system && ls->prn == ch->prn) {
            /* topocentric direction of the satellite from the fix (ENU) */
            double lat, lon, h, az, res;
            const double d[3] = {ls->pos_m[0] - o->pos_ecef_m[0], ls->pos_m[1] - o->pos_ecef_m[1],
                                 ls->pos_m[2] - o->pos_ecef_m[2]};
            fsw_wgs84_ecef_to_geo(o->pos_ecef_m, &lat, &lon, &h);
            {
                const double sl = sin(lat), cl = cos(lat), so = sin(lon), co = cos(lon);
                const double e = -so * d[0] + co * d[1];
                const double nn = -sl * co * d[0] - sl * so * d[1] + cl * d[2];
                const double u = cl * co * d[0] + cl * so * d[1] + sl * d[2];
                const double el = atan2(u, sqrt(e * e + nn * nn)) * DEG_PER_RAD;
                az = atan2(e, nn) * DEG_PER_RAD;
                if (az < 0.0) {
                    az += 360.0;
                }
                sv->elev_deg = (int8_t)floor(el + 0.5);
                sv->azim_deg = (int16_t)((int)floor(az + 0.5) % 360);
            }
            res = pr_residual(o, ls) * 10.0; /* 0.1 m */
            if (is_fin(res)) {
                res = floor(res + 0.5);
                sv->pr_res_dm = (int16_t)(res > 32767.0 ? 32767.0 : (res < -32767.0 ? -32767.0 : res));
            }
            sv->flags |= FSW_UBX_NAV_SAT_ORBIT_EPH;
            break;
        }
    }
    return 1;
}

fsw_ubx_status_t fsw_ubx_nav_sat_from_output(const fsw_nav_output_t *o, fsw_gps_time_t t, fsw_ubx_nav_sat_t *m)
{
    int c;
    if (o == NULL || m == NULL) {
        return FSW_UBX_E_NULL;
    }
    if (!ref_valid(t)) {
        return FSW_UBX_E_RANGE;
    }
    memset(m, 0, sizeof *m);
    m->itow_ms = itow_of(t);
    for (c = 0; c < o->num_channels && c < FSW_MAX_CHANNELS; ++c) {
        m->num_svs = (uint8_t)(m->num_svs + fsw_ubx_nav_sat_sv_from_output(o, c, &m->sv[m->num_svs]));
    }
    return FSW_UBX_OK;
}

static void put_nav_sat_block(uint8_t *b, const fsw_ubx_nav_sat_sv_t *sv)
{
    b[0] = sv->gnss_id;
    b[1] = sv->sv_id;
    b[2] = sv->cno;
    b[3] = (uint8_t)sv->elev_deg;
    fsw_ubx_put_i2(b + 4, sv->azim_deg);
    fsw_ubx_put_i2(b + 6, sv->pr_res_dm);
    fsw_ubx_put_u4(b + 8, sv->flags);
}

fsw_ubx_status_t fsw_ubx_nav_sat_encode(const fsw_ubx_nav_sat_t *m, uint8_t *out, size_t cap, size_t *n)
{
    uint8_t *pl;
    size_t len;
    unsigned i;
    if (m == NULL) {
        return FSW_UBX_E_NULL;
    }
    if (m->num_svs > FSW_UBX_NAV_SAT_MAX) {
        return FSW_UBX_E_RANGE;
    }
    len = FSW_UBX_NAV_SAT_HEADER + FSW_UBX_NAV_SAT_BLOCK * (size_t)m->num_svs;
    Q(out_check(out, cap, len, n));
    pl = out + 6;
    memset(pl, 0, FSW_UBX_NAV_SAT_HEADER);
    fsw_ubx_put_u4(pl, m->itow_ms);
    pl[4] = 1u; /* version */
    pl[5] = m->num_svs;
    for (i = 0u; i < m->num_svs; ++i) {
        put_nav_sat_block(pl + FSW_UBX_NAV_SAT_HEADER + FSW_UBX_NAV_SAT_BLOCK * i, &m->sv[i]);
    }
    *n = fsw_ubx_frame_finish(out, FSW_UBX_CLS_NAV, FSW_UBX_ID_NAV_SAT, (uint16_t)len);
    return FSW_UBX_OK;
}

fsw_ubx_status_t fsw_ubx_nav_sat_encode_output(const fsw_nav_output_t *o, fsw_gps_time_t t, uint8_t *out, size_t cap,
                                               size_t *n)
{
    uint8_t *pl;
    unsigned ns = 0u;
    int c;
    if (o == NULL) {
        return FSW_UBX_E_NULL;
    }
    if (!ref_valid(t)) {
        return FSW_UBX_E_RANGE;
    }
    /* room for every channel: the blocks are written before their number is known */
    Q(out_check(out, cap, FSW_UBX_NAV_SAT_HEADER + FSW_UBX_NAV_SAT_BLOCK * (size_t)FSW_MAX_CHANNELS, n));
    pl = out + 6;
    memset(pl, 0, FSW_UBX_NAV_SAT_HEADER);
    fsw_ubx_put_u4(pl, itow_of(t));
    pl[4] = 1u; /* version */
    for (c = 0; c < o->num_channels && c < FSW_MAX_CHANNELS; ++c) {
        fsw_ubx_nav_sat_sv_t sv;
        if (fsw_ubx_nav_sat_sv_from_output(o, c, &sv)) {
            put_nav_sat_block(pl + FSW_UBX_NAV_SAT_HEADER + FSW_UBX_NAV_SAT_BLOCK * ns++, &sv);
        }
    }
    pl[5] = (uint8_t)ns;
    *n = fsw_ubx_frame_finish(out, FSW_UBX_CLS_NAV, FSW_UBX_ID_NAV_SAT,
                              (uint16_t)(FSW_UBX_NAV_SAT_HEADER + FSW_UBX_NAV_SAT_BLOCK * ns));
    return FSW_UBX_OK;
}

fsw_ubx_status_t fsw_ubx_nav_sat_decode(const uint8_t *pl, uint16_t len, fsw_ubx_nav_sat_t *m)
{
    unsigned i, ns;
    if (pl == NULL || m == NULL) {
        return FSW_UBX_E_NULL;
    }
    if (len < FSW_UBX_NAV_SAT_HEADER) {
        return FSW_UBX_E_LENGTH;
    }
    ns = pl[5];
    if ((size_t)len != FSW_UBX_NAV_SAT_HEADER + FSW_UBX_NAV_SAT_BLOCK * (size_t)ns) {
        return FSW_UBX_E_LENGTH;
    }
    if (pl[4] != 1u) {
        return FSW_UBX_E_TYPE;
    }
    memset(m, 0, sizeof *m);
    m->itow_ms = fsw_ubx_get_u4(pl);
    for (i = 0u; i < ns; ++i) {
        const uint8_t *b = pl + FSW_UBX_NAV_SAT_HEADER + FSW_UBX_NAV_SAT_BLOCK * i;
        fsw_ubx_nav_sat_sv_t *sv;
        if (m->num_svs >= FSW_UBX_NAV_SAT_MAX) {
            m->skipped++;
            continue;
        }
        sv = &m->sv[m->num_svs++];
        sv->gnss_id = b[0];
        sv->sv_id = b[1];
        sv->cno = b[2];
        sv->elev_deg = (int8_t)get_i1(b[3]);
        sv->azim_deg = fsw_ubx_get_i2(b + 4);
        sv->pr_res_dm = fsw_ubx_get_i2(b + 6);
        sv->flags = fsw_ubx_get_u4(b + 8);
    }
    return FSW_UBX_OK;
}

/* ------------------------------------------------------------------------------------- SEPNAV-FIX */

fsw_ubx_status_t fsw_ubx_sepnav_fix_from_output(const fsw_nav_output_t *o, fsw_gps_time_t t,
                                                fsw_ubx_sepnav_fix_t *m)
{
    int i, k;
    if (o == NULL || m == NULL) {
        return FSW_UBX_E_NULL;
    }
    if (!ref_valid(t)) {
        return FSW_UBX_E_RANGE;
    }
    memset(m, 0, sizeof *m);
    m->itow_ms = itow_of(t);
    m->week = (int16_t)t.week;
    m->tow_s = t.tow_s;
    m->status = (int8_t)o->status;
    m->problem = (uint8_t)(o->problem >= 0 ? o->problem : 0);
    for (k = 0; k < FSW_MODE_COUNT && k < 3; ++k) {
        if (o->limited_feasible[k]) {
            m->feasible = (uint8_t)(m->feasible | (1u << k));
        }
        if (o->full_feasible[k]) {
            m->feasible = (uint8_t)(m->feasible | (1u << (3 + k)));
        }
    }
    m->iterations = (uint8_t)(o->iterations < 0 ? 0 : (o->iterations > 255 ? 255 : o->iterations));
    m->clock_bias_m = o->clock_bias_m;
    m->gdop = (float)o->gdop;
    m->pdop = (float)o->pdop;
    m->residual_rms_m = (float)o->residual_rms_m;
    for (i = 0; i < o->num_used && i < FSW_MAX_FIX_SATS; ++i) {
        m->used_gnss[i] = o->used_system[i] == FSW_SYS_GLONASS ? FSW_UBX_GNSS_GLONASS : FSW_UBX_GNSS_GPS;
        m->used_sv[i] = (uint8_t)o->used_prn[i];
        m->num_used++;
    }
    return FSW_UBX_OK;
}

fsw_ubx_status_t fsw_ubx_sepnav_fix_encode(const fsw_ubx_sepnav_fix_t *m, uint8_t *out, size_t cap, size_t *n)
{
    uint8_t *pl;
    size_t len;
    unsigned i;
    if (m == NULL) {
        return FSW_UBX_E_NULL;
    }
    if (m->num_used > FSW_MAX_FIX_SATS || m->week < 0) {
        return FSW_UBX_E_RANGE;
    }
    len = FSW_UBX_SEPNAV_FIX_HEADER + 2u * (size_t)m->num_used;
    Q(out_check(out, cap, len, n));
    pl = out + 6;
    memset(pl, 0, len);
    fsw_ubx_put_u4(pl + 0, m->itow_ms);
    fsw_ubx_put_u2(pl + 4, (uint16_t)m->week);
    pl[6] = (uint8_t)m->status;
    pl[7] = m->problem;
    pl[8] = m->feasible;
    pl[9] = m->iterations;
    pl[10] = m->num_used;
    fsw_ubx_put_r8(pl + 12, m->tow_s);
    fsw_ubx_put_r8(pl + 20, m->clock_bias_m);
    fsw_ubx_put_r4(pl + 28, m->gdop);
    fsw_ubx_put_r4(pl + 32, m->pdop);
    fsw_ubx_put_r4(pl + 36, m->residual_rms_m);
    for (i = 0u; i < m->num_used; ++i) {
        pl[40u + 2u * i] = m->used_gnss[i];
        pl[41u + 2u * i] = m->used_sv[i];
    }
    *n = fsw_ubx_frame_finish(out, FSW_UBX_CLS_SEPNAV, FSW_UBX_ID_SEPNAV_FIX, (uint16_t)len);
    return FSW_UBX_OK;
}

fsw_ubx_status_t fsw_ubx_sepnav_fix_decode(const uint8_t *pl, uint16_t len, fsw_ubx_sepnav_fix_t *m)
{
    unsigned i, nu;
    if (pl == NULL || m == NULL) {
        return FSW_UBX_E_NULL;
    }
    if (len < FSW_UBX_SEPNAV_FIX_HEADER) {
        return FSW_UBX_E_LENGTH;
    }
    nu = pl[10];
    if (nu > FSW_MAX_FIX_SATS) {
        return FSW_UBX_E_RANGE;
    }
    if ((size_t)len != FSW_UBX_SEPNAV_FIX_HEADER + 2u * (size_t)nu) {
        return FSW_UBX_E_LENGTH;
    }
    memset(m, 0, sizeof *m);
    m->itow_ms = fsw_ubx_get_u4(pl);
    m->week = fsw_ubx_get_i2(pl + 4);
    m->status = (int8_t)get_i1(pl[6]);
    m->problem = pl[7];
    m->feasible = pl[8];
    m->iterations = pl[9];
    m->num_used = (uint8_t)nu;
    m->tow_s = fsw_ubx_get_r8(pl + 12);
    m->clock_bias_m = fsw_ubx_get_r8(pl + 20);
    m->gdop = fsw_ubx_get_r4(pl + 28);
    m->pdop = fsw_ubx_get_r4(pl + 32);
    m->residual_rms_m = fsw_ubx_get_r4(pl + 36);
    for (i = 0u; i < nu; ++i) {
        m->used_gnss[i] = pl[40u + 2u * i];
        m->used_sv[i] = pl[41u + 2u * i];
    }
    if (m->problem > FSW_PROBLEM_FULL || m->week < 0 || !is_fin(m->tow_s)) {
        return FSW_UBX_E_RANGE;
    }
    return FSW_UBX_OK;
}

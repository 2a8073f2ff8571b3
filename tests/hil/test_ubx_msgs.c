/* UBX message codecs: round trips with each field's quantization, the satellite-state effect of the ephemeris
 * quantization, week/day resolution, bad lengths and values. Portable (runs under qemu-mips, big-endian). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <string.h>
#include <cmocka.h>

#include "fsw/fsw_ephemeris.h"
#include "fsw/fsw_util.h"
#include "fsw_target/fsw_ubx.h"
#include "fsw_target/fsw_ubx_msg.h"
#include "fsw_target/fsw_nmea_fix.h"

#define GPS_PI 3.1415926535898

static uint8_t out[4096];

/* Parses a frame back out of bytes (the encoders' output must be a valid frame). */
static fsw_ubx_frame_t reparse(const uint8_t *b, size_t n)
{
    static uint8_t buf[4096];
    fsw_ubx_parser_t p;
    fsw_ubx_frame_t f, got;
    size_t i;
    int count = 0;
    memset(&got, 0, sizeof got);
    fsw_ubx_parser_init(&p, buf, sizeof buf);
    for (i = 0; i < n; ++i) {
        if (fsw_ubx_parser_push(&p, b[i], &f)) {
            got = f;
            count++;
        }
    }
    assert_int_equal(count, 1);
    assert_int_equal(p.rejected[FSW_UBX_REJ_GARBAGE], 0);
    return got;
}

static void check_truncations_rejected(const fsw_ubx_frame_t *f, int (*dec)(const uint8_t *, uint16_t))
{
    uint16_t len;
    for (len = 0; len < f->len; ++len) {
        assert_int_not_equal(dec(f->payload, len), FSW_UBX_OK);
    }
}

/* ------------------------------------------------------------------------------------------ RAWX */

static fsw_epoch_t make_epoch(void)
{
    fsw_epoch_t e;
    memset(&e, 0, sizeof e);
    e.week = 2345;
    e.tow_s = 345600.123456789;
    e.num_obs = 3;
    e.obs[0].system = FSW_SYS_GPS;
    e.obs[0].prn = 5;
    e.obs[0].pseudorange_m = 21234567.8912345;
    e.obs[0].doppler_hz = -2345.678;
    e.obs[0].cn0_dbhz = 41.6f;
    e.obs[1].system = FSW_SYS_GLONASS;
    e.obs[1].prn = 17;
    e.obs[1].pseudorange_m = 19876543.21;
    e.obs[1].doppler_hz = 4321.5;
    e.obs[1].cn0_dbhz = 35.4f;
    e.obs[2].system = FSW_SYS_GPS;
    e.obs[2].prn = 32;
    e.obs[2].pseudorange_m = 24000000.0;
    e.obs[2].doppler_hz = 0.25;
    e.obs[2].cn0_dbhz = 29.5f;
    return e;
}

static int dec_rawx(const uint8_t *pl, uint16_t len)
{
    fsw_epoch_t e;
    fsw_ubx_rawx_info_t info;
    return fsw_ubx_rawx_decode(pl, len, &e, &info);
}

static void test_rawx_round_trip(void **state)
{
    fsw_epoch_t e = make_epoch(), d;
    int8_t freq[FSW_MAX_GLO_SATS + 1];
    fsw_ubx_rawx_info_t info;
    fsw_ubx_frame_t f;
    size_t n;
    int i;
    (void)state;
    memset(freq, 0, sizeof freq);
    freq[17] = -7;
    assert_int_equal(fsw_ubx_rawx_encode(&e, freq, 18, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(n, 8 + 16 + 3 * 32);
    f = reparse(out, n);
    assert_int_equal(fsw_ubx_classify(&f), FSW_UBX_MSG_RXM_RAWX);
    /* wire layout spot checks (section "UBX-RXM-RAWX"): numMeas at 11, version 1 at 13, gnssId/svId/freqId */
    assert_int_equal(f.payload[11], 3);
    assert_int_equal(f.payload[13], 1);
    assert_int_equal(f.payload[16 + 32 + 20], 6);
    assert_int_equal(f.payload[16 + 32 + 21], 17);
    assert_int_equal(f.payload[16 + 32 + 23], 0); /* k = -7 -> freqId 0 */
    assert_int_equal(f.payload[16 + 26], 42);     /* 41.6 dB-Hz -> 42 */
    assert_int_equal(fsw_ubx_rawx_decode(f.payload, f.len, &d, &info), FSW_UBX_OK);
    assert_int_equal(info.leap_s, 18);
    assert_int_equal(info.num_meas, 3);
    assert_int_equal(info.skipped, 0);
    assert_int_equal(d.week, e.week);
    assert_true(d.tow_s == e.tow_s); /* R8: exact */
    assert_int_equal(d.num_obs, 3);
    for (i = 0; i < 3; ++i) {
        assert_int_equal(d.obs[i].system, e.obs[i].system);
        assert_int_equal(d.obs[i].prn, e.obs[i].prn);
        assert_true(d.obs[i].pseudorange_m == e.obs[i].pseudorange_m);
        /* R4 Doppler: relative rounding 2^-24 */
        assert_true(fabs(d.obs[i].doppler_hz - e.obs[i].doppler_hz) <= fabs(e.obs[i].doppler_hz) * 6e-8);
        assert_true(fabs((double)d.obs[i].cn0_dbhz - (double)e.obs[i].cn0_dbhz) <= 0.5);
        assert_true(d.obs[i].cn0_dbhz == floorf(d.obs[i].cn0_dbhz)); /* whole dB-Hz */
    }
    check_truncations_rejected(&f, dec_rawx);
}

static void test_rawx_skips_other_gnss_signals_and_invalid(void **state)
{
    fsw_epoch_t e = make_epoch(), d;
    fsw_ubx_rawx_info_t info;
    size_t n;
    (void)state;
    assert_int_equal(fsw_ubx_rawx_encode(&e, NULL, 18, out, sizeof out, &n), FSW_UBX_OK);
    out[6 + 16 + 20] = 1;           /* block 0: SBAS (Galileo, gnssId 2, is taken since issue 16) */
    out[6 + 16 + 32 + 22] = 2;      /* block 1: another signal */
    out[6 + 16 + 64 + 30] = 0;      /* block 2: pseudorange not valid */
    fsw_ubx_frame_finish(out, FSW_UBX_CLS_RXM, FSW_UBX_ID_RXM_RAWX, (uint16_t)(n - 8));
    assert_int_equal(fsw_ubx_rawx_decode(out + 6, (uint16_t)(n - 8), &d, &info), FSW_UBX_OK);
    assert_int_equal(d.num_obs, 0);
    assert_int_equal(info.skipped, 3);
    /* numMeas inconsistent with the length */
    out[6 + 11] = 4;
    assert_int_equal(fsw_ubx_rawx_decode(out + 6, (uint16_t)(n - 8), &d, &info), FSW_UBX_E_LENGTH);
    out[6 + 11] = 3;
    out[6 + 13] = 0; /* version 0 */
    assert_int_equal(fsw_ubx_rawx_decode(out + 6, (uint16_t)(n - 8), &d, &info), FSW_UBX_E_TYPE);
}

static void test_rawx_encode_refuses_bad_input(void **state)
{
    fsw_epoch_t e = make_epoch();
    int8_t freq[FSW_MAX_GLO_SATS + 1];
    size_t n;
    (void)state;
    memset(freq, 0, sizeof freq);
    assert_int_equal(fsw_ubx_rawx_encode(&e, NULL, 18, out, 50, &n), FSW_UBX_E_SPACE);
    assert_int_equal(n, 0);
    e.obs[1].pseudorange_m = NAN;
    assert_int_equal(fsw_ubx_rawx_encode(&e, NULL, 18, out, sizeof out, &n), FSW_UBX_E_NOT_FINITE);
    e = make_epoch();
    e.obs[0].system = 5; /* no system (3 and 4, Galileo and BeiDou: test_ubx_kep.c) */
    assert_int_equal(fsw_ubx_rawx_encode(&e, NULL, 18, out, sizeof out, &n), FSW_UBX_E_RANGE);
    e = make_epoch();
    freq[17] = 7; /* k outside -7..6 */
    assert_int_equal(fsw_ubx_rawx_encode(&e, freq, 18, out, sizeof out, &n), FSW_UBX_E_RANGE);
    e.num_obs = -1;
    assert_int_equal(fsw_ubx_rawx_encode(&e, NULL, 18, out, sizeof out, &n), FSW_UBX_E_RANGE);
    assert_int_equal(fsw_ubx_rawx_encode(NULL, NULL, 18, out, sizeof out, &n), FSW_UBX_E_NULL);
}

/* ------------------------------------------------------------------------------------ MGA-GPS-EPH */

static fsw_gps_ephemeris_t make_gps(void)
{
    fsw_gps_ephemeris_t g;
    memset(&g, 0, sizeof g);
    g.prn = 12;
    g.week = 2345;
    g.toe_s = 352800.0;
    g.toc_s = 352800.0;
    g.sqrt_a = 5153.64123456;
    g.e = 0.0123456789;
    g.i0 = 0.9612345678;
    g.omega0 = -2.123456789;
    g.omega = 0.7654321234;
    g.m0 = 1.2345678901;
    g.delta_n = 4.567e-9;
    g.idot = -3.21e-10;
    g.omega_dot = -8.1234e-9;
    g.cuc = 1.234e-6;
    g.cus = 7.89e-6;
    g.cic = -1.1e-7;
    g.cis = 9.3e-8;
    g.crc = 234.56789;
    g.crs = -45.678;
    g.af0 = 1.23456e-4;
    g.af1 = -2.34e-12;
    g.af2 = 0.0;
    g.tgd_s = -1.1e-8;
    g.iode = 77;
    g.health = 0;
    g.ura_m = 2.0;
    g.fit_interval_s = 0.0;
    return g;
}

static int dec_gps(const uint8_t *pl, uint16_t len)
{
    fsw_gps_ephemeris_t g;
    fsw_gps_time_t ref = {2345, 350000.0};
    return fsw_ubx_mga_gps_eph_decode(pl, len, ref, &g);
}

static void test_gps_eph_round_trip_within_half_lsb(void **state)
{
    fsw_gps_ephemeris_t g = make_gps(), d;
    fsw_gps_time_t ref = {2345, 350000.0};
    fsw_ubx_frame_t f;
    size_t n;
    const double sc31 = ldexp(1.0, -31) * GPS_PI, sc43 = ldexp(1.0, -43) * GPS_PI;
    (void)state;
    assert_int_equal(fsw_ubx_mga_gps_eph_encode(&g, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(n, 68 + 8);
    f = reparse(out, n);
    assert_int_equal(fsw_ubx_classify(&f), FSW_UBX_MSG_MGA_GPS_EPH);
    assert_int_equal(fsw_ubx_mga_gps_eph_decode(f.payload, f.len, ref, &d), FSW_UBX_OK);
    assert_int_equal(d.prn, 12);
    assert_int_equal(d.week, 2345);
    assert_int_equal(d.iode, 77);
    assert_true(d.toe_s == g.toe_s && d.toc_s == g.toc_s);
    assert_true(fabs(d.sqrt_a - g.sqrt_a) <= 0.5 * ldexp(1.0, -19) * (1 + 1e-9));
    assert_true(fabs(d.e - g.e) <= 0.5 * ldexp(1.0, -33) * (1 + 1e-9));
    assert_true(fabs(d.i0 - g.i0) <= 0.5 * sc31 * (1 + 1e-9));
    assert_true(fabs(d.omega0 - g.omega0) <= 0.5 * sc31 * (1 + 1e-9));
    assert_true(fabs(d.omega - g.omega) <= 0.5 * sc31 * (1 + 1e-9));
    assert_true(fabs(d.m0 - g.m0) <= 0.5 * sc31 * (1 + 1e-9));
    assert_true(fabs(d.delta_n - g.delta_n) <= 0.5 * sc43 * (1 + 1e-9));
    assert_true(fabs(d.idot - g.idot) <= 0.5 * sc43 * (1 + 1e-9));
    assert_true(fabs(d.omega_dot - g.omega_dot) <= 0.5 * sc43 * (1 + 1e-9));
    assert_true(fabs(d.cuc - g.cuc) <= 0.5 * ldexp(1.0, -29));
    assert_true(fabs(d.cic - g.cic) <= 0.5 * ldexp(1.0, -29));
    assert_true(fabs(d.crc - g.crc) <= 0.5 * ldexp(1.0, -5));
    assert_true(fabs(d.crs - g.crs) <= 0.5 * ldexp(1.0, -5));
    assert_true(fabs(d.af0 - g.af0) <= 0.5 * ldexp(1.0, -31));
    assert_true(fabs(d.af1 - g.af1) <= 0.5 * ldexp(1.0, -43));
    assert_true(fabs(d.tgd_s - g.tgd_s) <= 0.5 * ldexp(1.0, -31));
    /* and it is a quantization, not a copy: the mean anomaly moved */
    assert_true(d.m0 != g.m0);
    assert_true(d.ura_m == 2.0);
    assert_true(d.fit_interval_s == 0.0);
    /* re-encoding the decoded values gives the same bytes (values on the grid are exact) */
    {
        uint8_t again[128];
        size_t n2;
        assert_int_equal(fsw_ubx_mga_gps_eph_encode(&d, again, sizeof again, &n2), FSW_UBX_OK);
        assert_int_equal(n2, n);
        assert_memory_equal(again, out, n);
    }
    check_truncations_rejected(&f, dec_gps);
}

static void test_gps_eph_quantization_effect_on_satellite_state(void **state)
{
    fsw_gps_ephemeris_t g = make_gps(), d;
    fsw_gps_eph_slot_t s0, s1;
    fsw_gps_time_t ref = {2345, 350000.0};
    size_t n;
    double worst_m = 0.0, worst_clk = 0.0;
    int k;
    (void)state;
    assert_int_equal(fsw_gps_eph_check(&g), FSW_OK);
    assert_int_equal(fsw_ubx_mga_gps_eph_encode(&g, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(fsw_ubx_mga_gps_eph_decode(out + 6, 68, ref, &d), FSW_UBX_OK);
    assert_int_equal(fsw_gps_eph_check(&d), FSW_OK);
    fsw_gps_eph_pack(&g, &s0);
    fsw_gps_eph_pack(&d, &s1);
    for (k = -7200; k <= 7200; k += 600) {
        fsw_gps_time_t t = {2345, 352800.0 + (double)k};
        fsw_sat_state_t a, b;
        double dr;
        assert_int_equal(fsw_gps_sat_state(&s0, t, &a), FSW_OK);
        assert_int_equal(fsw_gps_sat_state(&s1, t, &b), FSW_OK);
        dr = sqrt((a.pos_m[0] - b.pos_m[0]) * (a.pos_m[0] - b.pos_m[0]) +
                  (a.pos_m[1] - b.pos_m[1]) * (a.pos_m[1] - b.pos_m[1]) +
                  (a.pos_m[2] - b.pos_m[2]) * (a.pos_m[2] - b.pos_m[2]));
        worst_m = dr > worst_m ? dr : worst_m;
        worst_clk = fabs(a.clock_s - b.clock_s) * 299792458.0 > worst_clk ? fabs(a.clock_s - b.clock_s) * 299792458.0
                                                                         : worst_clk;
    }
    /* centimetres in position; clock within half an LSB of af0 and of TGD (2^-31 s each) plus half an LSB of af1
     * (2^-43) over the 2 h from toc: 0.07 + 0.07 + 0.12 m */
    print_message("gps eph quantization: position %.4f m, clock %.4f m\n", worst_m, worst_clk);
    assert_true(worst_m < 0.10);
    assert_true(worst_m > 0.0);
    assert_true(worst_clk < (ldexp(1.0, -31) + 0.5 * ldexp(1.0, -43) * 7200.0) * 299792458.0 * 1.01);
}

static void test_gps_eph_week_resolution_and_errors(void **state)
{
    fsw_gps_ephemeris_t g = make_gps(), d;
    size_t n;
    (void)state;
    g.toe_s = g.toc_s = 16.0; /* start of week 2346 seen from the end of week 2345 */
    assert_int_equal(fsw_ubx_mga_gps_eph_encode(&g, out, sizeof out, &n), FSW_UBX_OK);
    {
        fsw_gps_time_t ref = {2345, 604000.0};
        assert_int_equal(fsw_ubx_mga_gps_eph_decode(out + 6, 68, ref, &d), FSW_UBX_OK);
        assert_int_equal(d.week, 2346);
    }
    {
        fsw_gps_time_t ref = {2346, 100.0};
        assert_int_equal(fsw_ubx_mga_gps_eph_decode(out + 6, 68, ref, &d), FSW_UBX_OK);
        assert_int_equal(d.week, 2346);
    }
    {
        fsw_gps_time_t bad = {-1, 0.0};
        assert_int_equal(fsw_ubx_mga_gps_eph_decode(out + 6, 68, bad, &d), FSW_UBX_E_TIME);
    }
    out[6 + 1] = 1; /* version */
    {
        fsw_gps_time_t ref = {2346, 100.0};
        assert_int_equal(fsw_ubx_mga_gps_eph_decode(out + 6, 68, ref, &d), FSW_UBX_E_TYPE);
    }
    g = make_gps();
    g.toe_s = 352801.0;
    assert_int_equal(fsw_ubx_mga_gps_eph_encode(&g, out, sizeof out, &n), FSW_UBX_E_GRID);
    g = make_gps();
    g.af0 = 1.5; /* I4 2^-31 s: |af0| < 1 s */
    assert_int_equal(fsw_ubx_mga_gps_eph_encode(&g, out, sizeof out, &n), FSW_UBX_E_RANGE);
    g = make_gps();
    g.crs = 1100.0; /* I2 2^-5 m: below 1024 m */
    assert_int_equal(fsw_ubx_mga_gps_eph_encode(&g, out, sizeof out, &n), FSW_UBX_E_RANGE);
    g = make_gps();
    g.e = NAN;
    assert_int_equal(fsw_ubx_mga_gps_eph_encode(&g, out, sizeof out, &n), FSW_UBX_E_NOT_FINITE);
    g = make_gps();
    g.prn = 33;
    assert_int_equal(fsw_ubx_mga_gps_eph_encode(&g, out, sizeof out, &n), FSW_UBX_E_RANGE);
    /* angles beyond +-pi are the same angle wrapped: decoded within half an LSB of the wrapped value */
    g = make_gps();
    g.m0 = 5.5;
    g.omega0 = -4.0;
    assert_int_equal(fsw_ubx_mga_gps_eph_encode(&g, out, sizeof out, &n), FSW_UBX_OK);
    {
        fsw_gps_time_t ref = {2345, 350000.0};
        assert_int_equal(fsw_ubx_mga_gps_eph_decode(out + 6, 68, ref, &d), FSW_UBX_OK);
        assert_true(fabs(d.m0 - (5.5 - 2.0 * GPS_PI)) <= ldexp(1.0, -31) * GPS_PI);
        assert_true(fabs(d.omega0 - (-4.0 + 2.0 * GPS_PI)) <= ldexp(1.0, -31) * GPS_PI);
    }
    g = make_gps();
    g.ura_m = 5.0;
    g.fit_interval_s = 6.0 * 3600.0;
    assert_int_equal(fsw_ubx_mga_gps_eph_encode(&g, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(out[6 + 5], 3); /* URA index 3: 4.85 < 5 <= 6.85 m */
    assert_int_equal(out[6 + 4], 1); /* fit interval flag */
}

/* ------------------------------------------------------------------------------------ MGA-GLO-EPH */

static fsw_glo_ephemeris_t make_glo(void)
{
    fsw_glo_ephemeris_t g;
    memset(&g, 0, sizeof g);
    g.slot = 9;
    g.freq_channel = -2;
    g.week = 2345;
    g.tb_tow_s = 345600.0 + 900.0 + 18.0; /* GLONASS day 15-min mark with GPS - UTC = 18 s */
    g.pos_m[0] = 12345678.91;
    g.pos_m[1] = -20987654.32;
    g.pos_m[2] = 8765432.1;
    g.vel_m_s[0] = 1234.5678;
    g.vel_m_s[1] = 567.891;
    g.vel_m_s[2] = -3012.3456;
    g.acc_m_s2[0] = 1.9e-6;
    g.acc_m_s2[1] = -2.8e-6;
    g.acc_m_s2[2] = 9.3e-7;
    g.tau_n_s = -3.4567e-5;
    g.gamma_n = 1.8e-12;
    g.tau_gps_s = 2.5e-8;
    g.health = 0;
    return g;
}

static int dec_glo(const uint8_t *pl, uint16_t len)
{
    fsw_glo_ephemeris_t g;
    fsw_gps_time_t ref = {2345, 346000.0};
    return fsw_ubx_mga_glo_eph_decode(pl, len, ref, 18, 0.0, &g);
}

static void test_glo_eph_round_trip_and_tb(void **state)
{
    fsw_glo_ephemeris_t g = make_glo(), d;
    fsw_gps_time_t ref = {2345, 346000.0};
    fsw_ubx_frame_t f;
    size_t n;
    int i;
    (void)state;
    assert_int_equal(fsw_ubx_mga_glo_eph_encode(&g, 18, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(n, 48 + 8);
    f = reparse(out, n);
    assert_int_equal(fsw_ubx_classify(&f), FSW_UBX_MSG_MGA_GLO_EPH);
    /* tb: GPS tow 346518 -> UTC 346500 -> Moscow (+3 h) 357300 s of week -> day 4, 11700 s = index 13 */
    assert_int_equal(f.payload[35], 13);
    assert_int_equal((int8_t)f.payload[7], -2);
    assert_int_equal(fsw_ubx_mga_glo_eph_decode(f.payload, f.len, ref, 18, 2.5e-8, &d), FSW_UBX_OK);
    assert_int_equal(d.slot, 9);
    assert_int_equal(d.freq_channel, -2);
    assert_int_equal(d.week, 2345);
    assert_true(d.tb_tow_s == g.tb_tow_s);
    assert_true(d.tau_gps_s == 2.5e-8);
    for (i = 0; i < 3; ++i) {
        assert_true(fabs(d.pos_m[i] - g.pos_m[i]) <= 0.5 * ldexp(1.0, -11) * 1e3 + 1e-9); /* 0.244 m */
        assert_true(fabs(d.vel_m_s[i] - g.vel_m_s[i]) <= 0.5 * ldexp(1.0, -20) * 1e3 + 1e-12);
        assert_true(fabs(d.acc_m_s2[i] - g.acc_m_s2[i]) <= 0.5 * ldexp(1.0, -30) * 1e3 + 1e-15);
    }
    assert_true(fabs(d.pos_m[0] - g.pos_m[0]) > 1e-3); /* really quantized */
    assert_true(fabs(d.tau_n_s - g.tau_n_s) <= 0.5 * ldexp(1.0, -30));
    assert_true(fabs(d.gamma_n - g.gamma_n) <= 0.5 * ldexp(1.0, -40));
    check_truncations_rejected(&f, dec_glo);
}

static void test_glo_eph_quantization_effect_on_satellite_state(void **state)
{
    fsw_glo_ephemeris_t g = make_glo(), d;
    fsw_glo_eph_slot_t s0, s1;
    fsw_gps_time_t ref = {2345, 346000.0};
    size_t n;
    double worst_m = 0.0, worst_clk = 0.0;
    int k;
    (void)state;
    assert_int_equal(fsw_glo_eph_check(&g), FSW_OK);
    assert_int_equal(fsw_ubx_mga_glo_eph_encode(&g, 18, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(fsw_ubx_mga_glo_eph_decode(out + 6, 48, ref, 18, g.tau_gps_s, &d), FSW_UBX_OK);
    assert_int_equal(fsw_glo_eph_check(&d), FSW_OK);
    fsw_glo_eph_pack(&g, &s0);
    fsw_glo_eph_pack(&d, &s1);
    for (k = -900; k <= 900; k += 300) {
        fsw_gps_time_t t = {2345, g.tb_tow_s + (double)k};
        fsw_sat_state_t a, b;
        double dr = 0.0;
        int i;
        assert_int_equal(fsw_glo_sat_state(&s0, t, &a), FSW_OK);
        assert_int_equal(fsw_glo_sat_state(&s1, t, &b), FSW_OK);
        for (i = 0; i < 3; ++i) {
            dr += (a.pos_m[i] - b.pos_m[i]) * (a.pos_m[i] - b.pos_m[i]);
        }
        dr = sqrt(dr);
        worst_m = dr > worst_m ? dr : worst_m;
        if (fabs(a.clock_s - b.clock_s) * 299792458.0 > worst_clk) {
            worst_clk = fabs(a.clock_s - b.clock_s) * 299792458.0;
        }
    }
    print_message("glonass eph quantization: position %.4f m, clock %.4f m\n", worst_m, worst_clk);
    /* position: half of 2^-11 km per axis at tb (0.42 m 3-D) plus the velocity LSB (2^-20 km/s) over 15 min;
     * clock: half of 2^-30 s (tau, 0.14 m) plus half of 2^-40 (gamma) over 15 min */
    assert_true(worst_m > 0.0);
    assert_true(worst_m < 0.5 * sqrt(3.0) * ldexp(1.0, -11) * 1e3 + 0.5 * sqrt(3.0) * ldexp(1.0, -20) * 1e3 * 900.0 + 0.05);
    assert_true(worst_clk < (0.5 * ldexp(1.0, -30) + 0.5 * ldexp(1.0, -40) * 900.0) * 299792458.0 * 1.01);
}

static void test_glo_eph_day_and_week_crossing(void **state)
{
    fsw_glo_ephemeris_t g = make_glo(), d;
    size_t n;
    (void)state;
    /* tb at GPS tow 18 s of week 2346 (Saturday/Sunday boundary), decoded from late in week 2345 */
    g.week = 2346;
    g.tb_tow_s = 18.0 + 900.0;
    assert_int_equal(fsw_ubx_mga_glo_eph_encode(&g, 18, out, sizeof out, &n), FSW_UBX_OK);
    {
        fsw_gps_time_t ref = {2345, 604000.0};
        assert_int_equal(fsw_ubx_mga_glo_eph_decode(out + 6, 48, ref, 18, 0.0, &d), FSW_UBX_OK);
        assert_int_equal(d.week, 2346);
        assert_true(d.tb_tow_s == 918.0);
    }
    /* not on the 15-minute grid for this leap second count */
    assert_int_equal(fsw_ubx_mga_glo_eph_encode(&g, 17, out, sizeof out, &n), FSW_UBX_E_GRID);
    /* acceleration beyond I1 2^-30 km/s^2 */
    g = make_glo();
    g.acc_m_s2[2] = 1e-3;
    assert_int_equal(fsw_ubx_mga_glo_eph_encode(&g, 18, out, sizeof out, &n), FSW_UBX_E_RANGE);
    g = make_glo();
    g.freq_channel = 7;
    assert_int_equal(fsw_ubx_mga_glo_eph_encode(&g, 18, out, sizeof out, &n), FSW_UBX_E_RANGE);
    /* tb index above 95 */
    g = make_glo();
    assert_int_equal(fsw_ubx_mga_glo_eph_encode(&g, 18, out, sizeof out, &n), FSW_UBX_OK);
    out[6 + 35] = 96;
    {
        fsw_gps_time_t ref = {2345, 346000.0};
        assert_int_equal(fsw_ubx_mga_glo_eph_decode(out + 6, 48, ref, 18, 0.0, &d), FSW_UBX_E_RANGE);
    }
}

static void test_glo_timeoffset_and_ini_time(void **state)
{
    double tau = 0.0;
    fsw_gps_time_t t = {2345, 123456.789012345}, u;
    fsw_ubx_frame_t f;
    size_t n;
    (void)state;
    assert_int_equal(fsw_ubx_mga_glo_timeoffset_encode(-3.3e-7, 1234, out, sizeof out, &n), FSW_UBX_OK);
    f = reparse(out, n);
    assert_int_equal(fsw_ubx_classify(&f), FSW_UBX_MSG_MGA_GLO_TIMEOFFSET);
    assert_int_equal(fsw_ubx_mga_glo_timeoffset_decode(f.payload, f.len, &tau), FSW_UBX_OK);
    assert_true(fabs(tau + 3.3e-7) <= 0.5 * ldexp(1.0, -31));
    assert_int_equal(fsw_ubx_mga_glo_timeoffset_decode(f.payload, 19, &tau), FSW_UBX_E_LENGTH);
    assert_int_equal(fsw_ubx_mga_glo_timeoffset_encode(2.0, 0, out, sizeof out, &n), FSW_UBX_E_RANGE);

    assert_int_equal(fsw_ubx_mga_ini_time_encode(t, 0.5, out, sizeof out, &n), FSW_UBX_OK);
    f = reparse(out, n);
    assert_int_equal(fsw_ubx_classify(&f), FSW_UBX_MSG_MGA_INI_TIME_GNSS);
    assert_int_equal(fsw_ubx_mga_ini_time_decode(f.payload, f.len, &u), FSW_UBX_OK);
    assert_int_equal(u.week, 2345);
    assert_true(fabs(u.tow_s - t.tow_s) < 1e-9);
    assert_int_equal(fsw_ubx_mga_ini_time_decode(f.payload, 23, &u), FSW_UBX_E_LENGTH);
    out[6 + 3] = 6; /* GLONASS time base: refused */
    assert_int_equal(fsw_ubx_mga_ini_time_decode(out + 6, 24, &u), FSW_UBX_E_TYPE);
    t.tow_s = 604800.0;
    assert_int_equal(fsw_ubx_mga_ini_time_encode(t, 0.5, out, sizeof out, &n), FSW_UBX_E_RANGE);
}

/* ------------------------------------------------------------------------------------ NAV-PVT, FIX */

static fsw_nav_output_t make_output(void)
{
    fsw_nav_output_t o;
    const double d2r = 3.14159265358979323846 / 180.0;
    memset(&o, 0, sizeof o);
    o.status = FSW_OK;
    o.problem = FSW_PROBLEM_FULL;
    o.limited_feasible[0] = 1;
    o.limited_feasible[1] = 1;
    o.full_feasible[0] = 1;
    o.num_used = 5;
    o.used_system[0] = FSW_SYS_GPS;
    o.used_prn[0] = 3;
    o.used_system[1] = FSW_SYS_GLONASS;
    o.used_prn[1] = 24;
    o.used_system[2] = FSW_SYS_GPS;
    o.used_prn[2] = 11;
    o.used_system[3] = FSW_SYS_GPS;
    o.used_prn[3] = 19;
    o.used_system[4] = FSW_SYS_GLONASS;
    o.used_prn[4] = 1;
    fsw_geodetic_to_ecef(51.7 * d2r, -0.3 * d2r, 432100.123, o.pos_ecef_m);
    o.vel_ecef_m_s[0] = 1234.5;
    o.vel_ecef_m_s[1] = -6543.21;
    o.vel_ecef_m_s[2] = 3456.789;
    o.vel_valid = 1;
    o.clock_bias_m = 12345.678;
    o.gdop = 2.345;
    o.pdop = 1.987;
    o.residual_rms_m = 3.21;
    o.iterations = 6;
    return o;
}

static int dec_pvt(const uint8_t *pl, uint16_t len)
{
    fsw_ubx_nav_pvt_t m;
    return fsw_ubx_nav_pvt_decode(pl, len, &m);
}

static int dec_fix(const uint8_t *pl, uint16_t len)
{
    fsw_ubx_sepnav_fix_t m;
    return fsw_ubx_sepnav_fix_decode(pl, len, &m);
}

static void test_nav_pvt_round_trip_to_ecef(void **state)
{
    fsw_nav_output_t o = make_output();
    fsw_gps_time_t t = {2345, 345678.25};
    fsw_ubx_nav_pvt_t m, d;
    fsw_ubx_frame_t f;
    double pos[3], vel[3], dp = 0.0, dv = 0.0;
    size_t n;
    int i;
    (void)state;
    assert_int_equal(fsw_ubx_nav_pvt_from_output(&o, t, 18, &m), FSW_UBX_OK);
    assert_int_equal(m.fix_type, 3);
    assert_int_equal(m.num_sv, 5);
    assert_int_equal(m.itow_ms, 345678250u);
    assert_int_equal(m.pdop_e2, 199);
    assert_int_equal(fsw_ubx_nav_pvt_encode(&m, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(n, 92 + 8);
    f = reparse(out, n);
    assert_int_equal(fsw_ubx_classify(&f), FSW_UBX_MSG_NAV_PVT);
    assert_int_equal(fsw_ubx_nav_pvt_decode(f.payload, f.len, &d), FSW_UBX_OK);
    /* Field by field: padding bytes of a struct take unspecified values on any member store (C99 6.2.6.1). */
    assert_true(d.itow_ms == m.itow_ms && d.year == m.year && d.month == m.month && d.day == m.day &&
                d.hour == m.hour && d.min == m.min && d.sec == m.sec && d.valid == m.valid);
    assert_true(d.t_acc_ns == m.t_acc_ns && d.nano_ns == m.nano_ns && d.fix_type == m.fix_type &&
                d.flags == m.flags && d.flags2 == m.flags2 && d.num_sv == m.num_sv);
    assert_true(d.lon_e7 == m.lon_e7 && d.lat_e7 == m.lat_e7 && d.height_mm == m.height_mm &&
                d.hmsl_mm == m.hmsl_mm && d.h_acc_mm == m.h_acc_mm && d.v_acc_mm == m.v_acc_mm);
    assert_true(d.vel_n_mm_s == m.vel_n_mm_s && d.vel_e_mm_s == m.vel_e_mm_s && d.vel_d_mm_s == m.vel_d_mm_s &&
                d.gspeed_mm_s == m.gspeed_mm_s && d.head_mot_e5 == m.head_mot_e5 && d.s_acc_mm_s == m.s_acc_mm_s &&
                d.head_acc_e5 == m.head_acc_e5 && d.pdop_e2 == m.pdop_e2);
    fsw_ubx_nav_pvt_to_ecef(&d, pos, vel);
    for (i = 0; i < 3; ++i) {
        dp += (pos[i] - o.pos_ecef_m[i]) * (pos[i] - o.pos_ecef_m[i]);
        dv += (vel[i] - o.vel_ecef_m_s[i]) * (vel[i] - o.vel_ecef_m_s[i]);
    }
    /* 1e-7 deg (1.1 cm at the surface, 1.2 cm at 430 km) and 1 mm: below 2 cm 3-D; 1 mm/s per axis */
    assert_true(sqrt(dp) < 0.02);
    assert_true(sqrt(dv) < 0.002);
    assert_true(sqrt(dp) > 0.0);
    check_truncations_rejected(&f, dec_pvt);
    /* no fix */
    o.status = FSW_E_TOO_FEW_SATS;
    assert_int_equal(fsw_ubx_nav_pvt_from_output(&o, t, 18, &m), FSW_UBX_OK);
    assert_int_equal(m.fix_type, 0);
    assert_int_equal(m.flags & 1, 0);
    /* limited problem: 2 */
    o = make_output();
    o.problem = FSW_PROBLEM_LIMITED;
    assert_int_equal(fsw_ubx_nav_pvt_from_output(&o, t, 18, &m), FSW_UBX_OK);
    assert_int_equal(m.fix_type, 2);
    /* out-of-range latitude on the wire */
    fsw_ubx_put_i4(out + 6 + 28, 900000001);
    assert_int_equal(fsw_ubx_nav_pvt_decode(out + 6, 92, &d), FSW_UBX_E_RANGE);
}

static void test_sepnav_fix_round_trip(void **state)
{
    fsw_nav_output_t o = make_output();
    fsw_gps_time_t t = {2345, 345678.123456789};
    fsw_ubx_sepnav_fix_t m, d;
    fsw_ubx_frame_t f;
    size_t n;
    (void)state;
    assert_int_equal(fsw_ubx_sepnav_fix_from_output(&o, t, &m), FSW_UBX_OK);
    assert_int_equal(m.feasible, 0x0B); /* limited hot+warm, full hot */
    assert_int_equal(fsw_ubx_sepnav_fix_encode(&m, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(n, 40 + 10 + 8);
    f = reparse(out, n);
    assert_int_equal(fsw_ubx_classify(&f), FSW_UBX_MSG_SEPNAV_FIX);
    assert_int_equal(fsw_ubx_sepnav_fix_decode(f.payload, f.len, &d), FSW_UBX_OK);
    assert_true(d.tow_s == t.tow_s);
    assert_int_equal(d.week, 2345);
    assert_int_equal(d.status, 0);
    assert_int_equal(d.problem, 2);
    assert_int_equal(d.num_used, 5);
    assert_int_equal(d.used_gnss[1], 6);
    assert_int_equal(d.used_sv[1], 24);
    assert_true(d.clock_bias_m == 12345.678);
    assert_true(fabs((double)d.gdop - 2.345) < 1e-6);
    check_truncations_rejected(&f, dec_fix);
    o.status = FSW_E_GDOP;
    o.num_used = 0;
    assert_int_equal(fsw_ubx_sepnav_fix_from_output(&o, t, &m), FSW_UBX_OK);
    assert_int_equal(fsw_ubx_sepnav_fix_encode(&m, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(fsw_ubx_sepnav_fix_decode(out + 6, (uint16_t)(n - 8), &d), FSW_UBX_OK);
    assert_int_equal(d.status, FSW_E_GDOP);
    out[6 + 10] = 13; /* numUsed above FSW_MAX_FIX_SATS */
    assert_int_equal(fsw_ubx_sepnav_fix_decode(out + 6, (uint16_t)(n - 8), &d), FSW_UBX_E_RANGE);
}

static int dec_sat(const uint8_t *pl, uint16_t len)
{
    static fsw_ubx_nav_sat_t m;
    return fsw_ubx_nav_sat_decode(pl, len, &m);
}

static void set_channel(fsw_nav_output_t *o, int c, int sys, int prn, int st, float cn0)
{
    o->channels[c].system = (int8_t)sys;
    o->channels[c].prn = (int16_t)prn;
    o->channels[c].state = (int8_t)st;
    o->channels[c].cn0_dbhz = cn0;
}

static void test_nav_sat_round_trip(void **state)
{
    fsw_nav_output_t o = make_output();
    fsw_gps_time_t t = {2345, 345678.25};
    static fsw_ubx_nav_sat_t m, d;
    fsw_ubx_frame_t f;
    size_t n;
    int i;
    (void)state;
    o.num_channels = 4;
    set_channel(&o, 0, FSW_SYS_GPS, 3, FSW_CH_TRACKING, 44.6f);
    set_channel(&o, 1, FSW_SYS_GLONASS, 24, FSW_CH_TRACKING, 38.2f);
    set_channel(&o, 2, FSW_SYS_GPS, 30, FSW_CH_LOST, 0.0f);
    o.channels[3].system = FSW_SYS_NONE; /* idle channel: not reported */
    /* satellite 3 straight above the fix: elevation 90 */
    o.num_sats = 1;
    o.sats[0].system = FSW_SYS_GPS;
    o.sats[0].prn = 3;
    for (i = 0; i < 3; ++i) {
        o.sats[0].pos_m[i] = o.pos_ecef_m[i] * 4.0;
    }
    assert_int_equal(fsw_ubx_nav_sat_from_output(&o, t, &m), FSW_UBX_OK);
    assert_int_equal(m.num_svs, 3);
    assert_int_equal(m.sv[0].cno, 45);
    assert_int_equal(m.sv[0].flags, 4u | 8u | 0x100u);
    assert_true(m.sv[0].elev_deg >= 89);                 /* geocentric vs geodetic up: within a degree */
    assert_int_equal(m.sv[1].gnss_id, 6);
    assert_int_equal(m.sv[1].flags, 4u | 8u);            /* used, no orbit block here */
    assert_int_equal(m.sv[2].flags, 3u);                 /* lost, not used */
    assert_int_equal(fsw_ubx_nav_sat_encode(&m, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(n, 8 + 8 + 3 * 12);
    f = reparse(out, n);
    assert_int_equal(fsw_ubx_classify(&f), FSW_UBX_MSG_NAV_SAT);
    assert_int_equal(fsw_ubx_nav_sat_decode(f.payload, f.len, &d), FSW_UBX_OK);
    assert_int_equal(d.num_svs, 3);
    assert_int_equal(d.itow_ms, 345678250u);
    assert_memory_equal(d.sv, m.sv, 3 * sizeof m.sv[0]);
    check_truncations_rejected(&f, dec_sat);
    out[6 + 4] = 0; /* version 0 */
    assert_int_equal(fsw_ubx_nav_sat_decode(out + 6, (uint16_t)(n - 8), &d), FSW_UBX_E_TYPE);
}

/* Light-time range with the Earth's rotation, iterated to convergence: the test's own model of prRes. */
static double sagnac_range(const double s[3], const double x[3])
{
    double r = 2.0e7;
    int k;
    for (k = 0; k < 6; ++k) {
        const double th = 7.2921151467e-5 * r / 299792458.0;
        const double d[3] = {cos(th) * s[0] + sin(th) * s[1] - x[0], -sin(th) * s[0] + cos(th) * s[1] - x[1],
                             s[2] - x[2]};
        r = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    }
    return r;
}

static void test_nav_sat_residuals_and_gsv(void **state)
{
    fsw_nav_output_t o = make_output();
    fsw_gps_time_t t = {2345, 345678.25};
    static fsw_ubx_nav_sat_t m, d;
    /* encode_output needs room for a block per channel (FSW_MAX_CHANNELS, 48: 592 bytes): exactly that much */
    static uint8_t out2[FSW_UBX_OVERHEAD + FSW_UBX_NAV_SAT_HEADER + FSW_UBX_NAV_SAT_BLOCK * FSW_MAX_CHANNELS];
    fsw_nmea_gsv_t g;
    size_t n, n2;
    int i;
    const struct { int8_t sys; int16_t prn; double pos[3]; double extra_m; int16_t want_dm; } sv[5] = {
        {FSW_SYS_GPS, 3, {0.0, 0.0, 26560.0e3}, 12.34, 123},          /* on the axis: no Sagnac term */
        {FSW_SYS_GLONASS, 24, {0.0, 0.0, -19100.0e3}, -3.21, -32},     /* GLONASS: isb in the model */
        {FSW_SYS_GPS, 30, {20000.0e3, 10000.0e3, 10000.0e3}, 0.26, 3}, /* off the axis: Sagnac ~ 10 m */
        {FSW_SYS_GPS, 5, {-15000.0e3, 15000.0e3, 15000.0e3}, 5000.0, 32767}, /* clamped */
        {FSW_SYS_GPS, 7, {15000.0e3, -15000.0e3, 15000.0e3}, -5000.0, -32767},
    };
    (void)state;
    o.pos_ecef_m[0] = 0.0;
    o.pos_ecef_m[1] = 0.0;
    o.pos_ecef_m[2] = 6871.0e3;
    o.clock_bias_m = 1234.5;
    o.isb_m = -7.5;
    o.num_channels = 7;
    o.num_sats = 5;
    for (i = 0; i < 5; ++i) {
        set_channel(&o, i, sv[i].sys, sv[i].prn, FSW_CH_TRACKING, 40.0f + (float)i);
        o.sats[i].system = sv[i].sys;
        o.sats[i].prn = sv[i].prn;
        memcpy(o.sats[i].pos_m, sv[i].pos, sizeof sv[i].pos);
        o.sats[i].pr_m = sagnac_range(sv[i].pos, o.pos_ecef_m) + o.clock_bias_m +
                         (sv[i].sys == FSW_SYS_GLONASS ? o.isb_m : 0.0) + sv[i].extra_m;
    }
    set_channel(&o, 5, FSW_SYS_GPS, 9, FSW_CH_ACQUIRING, 30.0f); /* not in the fix group: no residual, direction */
    set_channel(&o, 6, FSW_SYS_GLONASS, 2, FSW_CH_TRACKING, 120.0f); /* above the GSV field: 99 */
    assert_int_equal(fsw_ubx_nav_sat_from_output(&o, t, &m), FSW_UBX_OK);
    assert_int_equal(m.num_svs, 7);
    for (i = 0; i < 5; ++i) {
        assert_int_equal(m.sv[i].pr_res_dm, sv[i].want_dm);
        assert_true((m.sv[i].flags & FSW_UBX_NAV_SAT_ORBIT_EPH) != 0u);
    }
    assert_int_equal(m.sv[0].elev_deg, 90);
    assert_int_equal(m.sv[1].elev_deg, -90);
    assert_int_equal(m.sv[5].pr_res_dm, 0);
    assert_int_equal(m.sv[5].flags & FSW_UBX_NAV_SAT_ORBIT_EPH, 0u);
    /* no fix: no residuals */
    o.status = FSW_E_TOO_FEW_SATS;
    assert_int_equal(fsw_ubx_nav_sat_from_output(&o, t, &d), FSW_UBX_OK);
    assert_int_equal(d.sv[0].pr_res_dm, 0);
    assert_int_equal(d.sv[0].flags & FSW_UBX_NAV_SAT_ORBIT_EPH, 0u);
    o.status = FSW_OK;
    /* the direct encoder writes the same frame as from_output + encode; it needs room for every channel */
    assert_int_equal(fsw_ubx_nav_sat_encode(&m, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(fsw_ubx_nav_sat_encode_output(&o, t, out2, sizeof out2, &n2), FSW_UBX_OK);
    assert_int_equal(n2, n);
    assert_memory_equal(out2, out, n);
    assert_int_equal(fsw_ubx_nav_sat_encode_output(&o, t, out2, 8 + 8 + 12 * FSW_MAX_CHANNELS - 1, &n2),
                     FSW_UBX_E_SPACE);
    assert_int_equal(fsw_ubx_nav_sat_encode_output(NULL, t, out2, sizeof out2, &n2), FSW_UBX_E_NULL);
    /* round trip: residuals survive the wire (I2, 0.1 m) */
    assert_int_equal(fsw_ubx_nav_sat_decode(out + 6, (uint16_t)(n - 8), &d), FSW_UBX_OK);
    assert_int_equal(d.sv[3].pr_res_dm, 32767);
    assert_int_equal(d.sv[4].pr_res_dm, -32767);
    assert_int_equal(d.sv[1].pr_res_dm, -32);
    /* GSV from the same output: GPS 3, 30, 5, 7, 9 (two sentences), GLONASS 24 + 64, 2 + 64 */
    assert_int_equal(fsw_nmea_gsv_from_output(&o, FSW_UBX_GNSS_GPS, 1, &g), 1);
    assert_string_equal(g.talker, "GP");
    assert_int_equal(g.total, 2);
    assert_int_equal(g.in_view, 5);
    assert_int_equal(g.n, 4);
    assert_int_equal(g.sat[0].id, 3);
    assert_int_equal(g.sat[0].elev_deg, 90);
    assert_int_equal(g.sat[0].snr_dbhz, 40);
    assert_int_equal(fsw_nmea_gsv_from_output(&o, FSW_UBX_GNSS_GPS, 2, &g), 1);
    assert_int_equal(g.n, 1);
    assert_int_equal(g.sat[0].id, 9);
    assert_int_equal(g.sat[0].elev_deg, -1); /* not in the fix group */
    assert_int_equal(g.sat[0].snr_dbhz, -1); /* acquiring: no SNR */
    assert_int_equal(fsw_nmea_gsv_from_output(&o, FSW_UBX_GNSS_GPS, 3, &g), 0);
    assert_int_equal(fsw_nmea_gsv_from_output(&o, FSW_UBX_GNSS_GLONASS, 1, &g), 1);
    assert_string_equal(g.talker, "GL");
    assert_int_equal(g.total, 1);
    assert_int_equal(g.n, 2);
    assert_int_equal(g.sat[0].id, 88);
    assert_int_equal(g.sat[0].elev_deg, -1); /* below the horizon: the field cannot carry it */
    assert_int_equal(g.sat[1].id, 66);
    assert_int_equal(g.sat[1].snr_dbhz, 99);
    o.num_channels = 0;
    assert_int_equal(fsw_nmea_gsv_from_output(&o, FSW_UBX_GNSS_GLONASS, 1, &g), 1);
    assert_int_equal(g.in_view, 0);
    assert_int_equal(g.n, 0);
}

#if FSW_MAX_CHANNELS >= 48
/* 48 tracking channels of the four systems (the default build since issue 16), no fix: one NAV-SAT frame of 48 blocks,
 * checked byte by byte against the u-blox protocol description of UBX-NAV-SAT (payload 8 + 12 numSvs bytes, the
 * length little-endian) and decoded back. */
static void test_nav_sat_of_48_channels(void **state)
{
    static const int sys[4] = {FSW_SYS_GPS, FSW_SYS_GLONASS, FSW_SYS_GALILEO, FSW_SYS_BEIDOU};
    static const uint8_t gnss[4] = {0u, 6u, 2u, 3u}; /* gnssId of GPS, GLONASS, Galileo, BeiDou */
    fsw_nav_output_t o;
    fsw_gps_time_t t = {2345, 345678.25};
    static fsw_ubx_nav_sat_t d;
    static uint8_t frame[8 + 8 + 12 * 48];
    size_t n = 0;
    int c;
    (void)state;
    memset(&o, 0, sizeof o);
    o.status = FSW_E_TOO_FEW_SATS;
    o.num_channels = 48;
    for (c = 0; c < 48; ++c) {
        set_channel(&o, c, sys[c % 4], 1 + c / 4, FSW_CH_TRACKING, 30.0f + (float)(c % 20));
    }
    assert_int_equal(fsw_ubx_nav_sat_encode_output(&o, t, frame, sizeof frame, &n), FSW_UBX_OK);
    assert_int_equal(n, 592);
    assert_int_equal(frame[0], 0xB5);
    assert_int_equal(frame[1], 0x62);
    assert_int_equal(frame[2], 0x01); /* class NAV */
    assert_int_equal(frame[3], 0x35); /* id SAT */
    assert_int_equal(frame[4], 0x48); /* length 584 = 0x0248, little-endian */
    assert_int_equal(frame[5], 0x02);
    assert_int_equal(frame[6 + 4], 1);  /* version */
    assert_int_equal(frame[6 + 5], 48); /* numSvs */
    for (c = 0; c < 48; ++c) {
        const uint8_t *b = frame + 6 + 8 + 12 * c;
        assert_int_equal(b[0], gnss[c % 4]);
        assert_int_equal(b[1], 1 + c / 4);
        assert_int_equal(b[2], 30 + c % 20);
        assert_int_equal(b[8] & 7u, 4u); /* qualityInd 4: code locked */
    }
    assert_int_equal(fsw_ubx_nav_sat_decode(frame + 6, 584u, &d), FSW_UBX_OK);
    assert_int_equal(d.num_svs, 48);
    assert_int_equal(d.skipped, 0);
    assert_int_equal(d.sv[47].gnss_id, 3u);
    assert_int_equal(d.sv[47].sv_id, 12u);
    /* one byte short of a block per channel: refused, nothing written past the buffer */
    assert_int_equal(fsw_ubx_nav_sat_encode_output(&o, t, frame, sizeof frame - 1u, &n), FSW_UBX_E_SPACE);
}
#endif

static void test_status_strings(void **state)
{
    int s;
    (void)state;
    for (s = 0; s >= -8; --s) {
        assert_non_null(fsw_ubx_status_str((fsw_ubx_status_t)s));
        assert_string_not_equal(fsw_ubx_status_str((fsw_ubx_status_t)s), "unknown ubx status");
    }
    assert_string_equal(fsw_ubx_status_str((fsw_ubx_status_t)-99), "unknown ubx status");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rawx_round_trip),
        cmocka_unit_test(test_rawx_skips_other_gnss_signals_and_invalid),
        cmocka_unit_test(test_rawx_encode_refuses_bad_input),
        cmocka_unit_test(test_gps_eph_round_trip_within_half_lsb),
        cmocka_unit_test(test_gps_eph_quantization_effect_on_satellite_state),
        cmocka_unit_test(test_gps_eph_week_resolution_and_errors),
        cmocka_unit_test(test_glo_eph_round_trip_and_tb),
        cmocka_unit_test(test_glo_eph_quantization_effect_on_satellite_state),
        cmocka_unit_test(test_glo_eph_day_and_week_crossing),
        cmocka_unit_test(test_glo_timeoffset_and_ini_time),
        cmocka_unit_test(test_nav_pvt_round_trip_to_ecef),
        cmocka_unit_test(test_sepnav_fix_round_trip),
        cmocka_unit_test(test_nav_sat_round_trip),
        cmocka_unit_test(test_nav_sat_residuals_and_gsv),
#if FSW_MAX_CHANNELS >= 48
        cmocka_unit_test(test_nav_sat_of_48_channels),
#endif
        cmocka_unit_test(test_status_strings),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

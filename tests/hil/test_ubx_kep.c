/* Galileo and BeiDou through the UBX codecs (issue 16): MGA-GAL-EPH, MGA-BDS-EPH and MGA-GAL-TIMEOFFSET round trips
 * against the fsw structs (every field within half an LSB, the range ends, the satellite-state effect of the
 * quantization), week resolution across the GST / BDT week ends, everything a field cannot carry refused by the
 * encoder, every hostile byte refused by the decoder; RXM-RAWX of all four systems (gnssId, svId, sigId), NAV-SAT,
 * SEPNAV-FIX and the GSV / GSA sentences with Galileo and BeiDou satellites. Portable (qemu-mips, big-endian). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <string.h>
#include <cmocka.h>

#include "fsw/fsw_ephemeris.h"
#include "fsw/fsw_util.h"
#include "fsw_target/fsw_nmea.h"
#include "fsw_target/fsw_nmea_fix.h"
#include "fsw_target/fsw_ubx.h"
#include "fsw_target/fsw_ubx_msg.h"

#define ICD_PI 3.1415926535898 /* the semicircle of the Galileo and BeiDou ICDs (the GPS value) */
#define C_M_S 299792458.0

static uint8_t out[4096];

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
    return got;
}

static const fsw_gps_time_t k_ref = {2345, 350000.0};

static int dec_gal(const uint8_t *pl, uint16_t len)
{
    fsw_kepler_ephemeris_t k;
    return fsw_ubx_mga_gal_eph_decode(pl, len, k_ref, &k);
}

static int dec_bds(const uint8_t *pl, uint16_t len)
{
    fsw_kepler_ephemeris_t k;
    return fsw_ubx_mga_bds_eph_decode(pl, len, k_ref, &k);
}

static int dec_ggto(const uint8_t *pl, uint16_t len)
{
    fsw_time_offset_t o;
    return fsw_ubx_mga_gal_timeoffset_decode(pl, len, k_ref, &o);
}

static void check_truncations_rejected(const fsw_ubx_frame_t *f, int (*dec)(const uint8_t *, uint16_t))
{
    uint16_t len;
    for (len = 0; len < f->len; ++len) {
        assert_int_equal(dec(f->payload, len), FSW_UBX_E_LENGTH);
    }
    assert_int_equal(dec(f->payload, (uint16_t)(f->len + 1u)), FSW_UBX_E_LENGTH);
}

/* ------------------------------------------------------------------------------------------ ephemerides */

static fsw_kepler_ephemeris_t make_gal(void)
{
    fsw_kepler_ephemeris_t g;
    memset(&g, 0, sizeof g);
    g.system = FSW_SYS_GALILEO;
    g.nav_type = FSW_NAV_GAL_INAV;
    g.prn = 19;
    g.week = 2345 - 1024;
    g.toe_s = 352800.0;
    g.toc_s = 352800.0;
    g.sqrt_a = 5440.61234567;
    g.e = 0.000456789;
    g.i0 = 0.977384381;
    g.omega0 = -1.23456789;
    g.omega = 0.567891234;
    g.m0 = 2.34567891;
    g.delta_n = 3.1234e-9;
    g.idot = -2.1234e-10;
    g.omega_dot = -5.61234e-9;
    g.cuc = 1.2345e-6;
    g.cus = 7.654e-6;
    g.cic = -1.21e-7;
    g.cis = 8.7e-8;
    g.crc = 187.65432;
    g.crs = -34.5678;
    g.af0 = -6.54321e-4;
    g.af1 = -1.2345e-12;
    g.af2 = 0.0;
    g.tgd1_s = 3.7e-9;
    g.tgd2_s = 4.1e-9;
    g.iod = 77;
    g.iodc = 77;
    g.health = 0;
    g.accuracy_m = 3.12;
    return g;
}

/* A BeiDou MEO (D1) ephemeris, toe on the BDT 8 s grid; or the GEO (D2) PRN 59 over 80 deg E. */
static fsw_kepler_ephemeris_t make_bds(int geo)
{
    fsw_kepler_ephemeris_t b;
    memset(&b, 0, sizeof b);
    b.system = FSW_SYS_BEIDOU;
    b.nav_type = geo ? FSW_NAV_BDS_D2 : FSW_NAV_BDS_D1;
    b.prn = geo ? 59 : 23;
    b.week = 2345 - 1356;
    b.toe_s = 352792.0; /* GPS 352806 s */
    b.toc_s = 352792.0;
    if (geo) {
        const double we = 7.2921150e-5, a = cbrt(3.986004418e14 / (we * we));
        b.sqrt_a = sqrt(a);
        b.e = 0.0002;
        b.i0 = 5.0 * 3.14159265358979323846 / 180.0; /* in the GEO broadcast frame */
        b.omega0 = 3.14159265358979323846 + we * b.toe_s; /* beyond +-pi: wrapped */
        b.m0 = 80.0 * 3.14159265358979323846 / 180.0 + 3.14159265358979323846;
        b.omega = 0.0;
    } else {
        b.sqrt_a = 5282.61234567;
        b.e = 0.00123456;
        b.i0 = 0.959931089;
        b.omega0 = 2.3456789;
        b.omega = -0.87654321;
        b.m0 = -2.7654321;
        b.delta_n = 4.0123e-9;
        b.omega_dot = -6.71234e-9;
    }
    b.idot = 1.9876e-10;
    b.cuc = -3.4567e-6;
    b.cus = 9.8765e-6;
    b.cic = 2.345e-8;
    b.cis = -4.56e-8;
    b.crc = 234.567;
    b.crs = 12.3456;
    b.af0 = 1.1234e-4;
    b.af1 = 3.3e-12;
    b.af2 = 2.0e-19;
    b.tgd1_s = -2.34e-9;
    b.tgd2_s = 0.0;
    b.iod = 1;
    b.iodc = 2;
    b.health = 0;
    b.accuracy_m = 2.0;
    return b;
}

/* Every double field of a within half an LSB of b's (the LSBs of the message's fields), and quantized, not copied,
 * where the value is off the grid. lsb[] in the order of the array below. */
static void assert_half_lsb(const fsw_kepler_ephemeris_t *d, const fsw_kepler_ephemeris_t *k, const double lsb[19])
{
    const double x[19] = {d->sqrt_a, d->e, d->i0, d->omega0, d->omega, d->m0, d->delta_n, d->idot, d->omega_dot,
                          d->cuc, d->cus, d->cic, d->cis, d->crc, d->crs, d->af0, d->af1, d->af2, k->system == FSW_SYS_GALILEO ? d->tgd2_s : d->tgd1_s};
    const double y[19] = {k->sqrt_a, k->e, k->i0, k->omega0, k->omega, k->m0, k->delta_n, k->idot, k->omega_dot,
                          k->cuc, k->cus, k->cic, k->cis, k->crc, k->crs, k->af0, k->af1, k->af2, k->system == FSW_SYS_GALILEO ? k->tgd2_s : k->tgd1_s};
    int i;
    for (i = 0; i < 19; ++i) {
        double dy = y[i] - x[i];
        /* angles are wrapped into [-pi, pi) on the wire */
        if (i >= 3 && i <= 5) {
            dy = fmod(dy + 3.0 * ICD_PI, 2.0 * ICD_PI) - ICD_PI;
        }
        if (!(fabs(dy) <= 0.5 * lsb[i] * (1.0 + 1e-9))) {
            fail_msg("field %d: %.17g -> %.17g, more than half an LSB (%.3g)", i, y[i], x[i], lsb[i]);
        }
    }
}

static void test_gal_eph_round_trip_within_half_lsb(void **state)
{
    fsw_kepler_ephemeris_t g = make_gal(), d;
    fsw_ubx_frame_t f;
    size_t n, n2;
    uint8_t again[128];
    const double sc31 = 0x1p-31 * ICD_PI, sc43 = 0x1p-43 * ICD_PI;
    const double lsb[19] = {0x1p-19, 0x1p-33, sc31, sc31, sc31, sc31, sc43, sc43, sc43, 0x1p-29, 0x1p-29,
                            0x1p-29, 0x1p-29, 0x1p-5, 0x1p-5, 0x1p-34, 0x1p-46, 0x1p-59, 0x1p-32};
    (void)state;
    assert_int_equal(fsw_kep_eph_check(&g), FSW_OK);
    assert_int_equal(fsw_ubx_mga_gal_eph_encode(&g, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(n, 76 + 8);
    f = reparse(out, n);
    assert_int_equal(f.cls, 0x13);
    assert_int_equal(f.id, 0x02);
    assert_int_equal(fsw_ubx_classify(&f), FSW_UBX_MSG_MGA_GAL_EPH);
    /* spot checks of the layout (UBX-18010854 5.12.4.1) */
    assert_int_equal(f.payload[0], 1);
    assert_int_equal(f.payload[2], 19);
    assert_int_equal(fsw_ubx_get_u2(f.payload + 4), 77);
    assert_int_equal(fsw_ubx_get_u2(f.payload + 50), 352800 / 60);
    assert_int_equal(fsw_ubx_get_u2(f.payload + 62), 352800 / 60);
    assert_int_equal(f.payload[61], 107); /* SISA 3.12 m: 200 + 16 x 7 cm */
    assert_int_equal(fsw_ubx_get_u4(f.payload + 16), (uint32_t)floor(5440.61234567 * 524288.0 + 0.5));
    assert_int_equal(fsw_ubx_get_i2(f.payload + 64), (int16_t)floor(4.1e-9 * 4294967296.0 + 0.5)); /* BGD(E1,E5b) */
    assert_int_equal(fsw_ubx_mga_gal_eph_decode(f.payload, f.len, k_ref, &d), FSW_UBX_OK);
    assert_int_equal(d.system, FSW_SYS_GALILEO);
    assert_int_equal(d.nav_type, FSW_NAV_GAL_INAV);
    assert_int_equal(d.prn, 19);
    assert_int_equal(d.week, 2345 - 1024);
    assert_int_equal(d.iod, 77);
    assert_int_equal(d.iodc, 77);
    assert_int_equal(d.health, 0);
    assert_true(d.toe_s == g.toe_s && d.toc_s == g.toc_s);
    assert_true(d.accuracy_m == 3.12);
    assert_true(d.tgd1_s == 0.0); /* BGD(E1,E5a) is not in the message */
    assert_half_lsb(&d, &g, lsb);
    assert_true(d.m0 != g.m0 && d.sqrt_a != g.sqrt_a); /* quantized, not copied */
    assert_int_equal(fsw_kep_eph_check(&d), FSW_OK);
    /* values on the grid are exact: re-encoding the decoded values gives the same bytes */
    assert_int_equal(fsw_ubx_mga_gal_eph_encode(&d, again, sizeof again, &n2), FSW_UBX_OK);
    assert_int_equal(n2, n);
    assert_memory_equal(again, out, n);
    check_truncations_rejected(&f, dec_gal);
}

static void test_bds_eph_round_trip_within_half_lsb(void **state)
{
    const double sc31 = 0x1p-31 * ICD_PI, sc43 = 0x1p-43 * ICD_PI;
    const double lsb[19] = {0x1p-19, 0x1p-33, sc31, sc31, sc31, sc31, sc43, sc43, sc43, 0x1p-31, 0x1p-31,
                            0x1p-31, 0x1p-31, 0x1p-6, 0x1p-6, 0x1p-33, 0x1p-50, 0x1p-66, 1e-10};
    int geo;
    (void)state;
    for (geo = 0; geo < 2; ++geo) {
        fsw_kepler_ephemeris_t b = make_bds(geo), d;
        fsw_ubx_frame_t f;
        size_t n, n2;
        uint8_t again[128];
        assert_int_equal(fsw_kep_eph_check(&b), FSW_OK);
        assert_int_equal(fsw_ubx_mga_bds_eph_encode(&b, out, sizeof out, &n), FSW_UBX_OK);
        assert_int_equal(n, 88 + 8);
        f = reparse(out, n);
        assert_int_equal(f.id, 0x03);
        assert_int_equal(fsw_ubx_classify(&f), FSW_UBX_MSG_MGA_BDS_EPH);
        /* layout (UBX-18010854 5.12.2.1) */
        assert_int_equal(f.payload[2], geo ? 59 : 23);
        assert_int_equal(f.payload[5], 2);  /* IODC (AODC) */
        assert_int_equal(f.payload[23], 1); /* IODE (AODE) */
        assert_int_equal(f.payload[22], 0); /* URAI: 2.0 m */
        assert_int_equal(fsw_ubx_get_u4(f.payload + 24), 352792u / 8u);
        assert_int_equal(fsw_ubx_get_i2(f.payload + 20), -23); /* TGD1 -2.34 ns in 0.1 ns */
        assert_int_equal(fsw_ubx_get_i4(f.payload + 60), (int32_t)floor(-3.4567e-6 * 2147483648.0 + 0.5)); /* rad */
        assert_int_equal(fsw_ubx_mga_bds_eph_decode(f.payload, f.len, k_ref, &d), FSW_UBX_OK);
        assert_int_equal(d.system, FSW_SYS_BEIDOU);
        assert_int_equal(d.nav_type, geo ? FSW_NAV_BDS_D2 : FSW_NAV_BDS_D1); /* from the PRN */
        assert_int_equal(d.prn, b.prn);
        assert_int_equal(d.week, 2345 - 1356);
        assert_int_equal(d.iod, 1);
        assert_int_equal(d.iodc, 2);
        assert_true(d.toe_s == b.toe_s && d.toc_s == b.toc_s);
        assert_true(d.accuracy_m == 2.0);
        assert_true(d.tgd2_s == 0.0);
        assert_half_lsb(&d, &b, lsb);
        assert_int_equal(fsw_kep_eph_check(&d), FSW_OK);
        assert_int_equal(fsw_ubx_mga_bds_eph_encode(&d, again, sizeof again, &n2), FSW_UBX_OK);
        assert_memory_equal(again, out, n);
        check_truncations_rejected(&f, dec_bds);
    }
}

/* The satellite through the quantized ephemeris against the exact one over toe +- 2 h: position and clock. */
static void quantization_effect(const fsw_kepler_ephemeris_t *k, const fsw_kepler_ephemeris_t *d, double *pos_m,
                                double *clk_m)
{
    fsw_kep_eph_slot_t s0, s1;
    const fsw_gps_time_t toe = fsw_system_to_gps_time(k->system, k->week, k->toe_s);
    int t;
    fsw_kep_eph_pack(k, &s0);
    fsw_kep_eph_pack(d, &s1);
    *pos_m = *clk_m = 0.0;
    for (t = -7200; t <= 7200; t += 600) {
        const fsw_gps_time_t at = fsw_time_add(toe, (double)t);
        fsw_sat_state_t a, b;
        double dr = 0.0;
        int i;
        assert_int_equal(fsw_kep_sat_state(&s0, at, &a), FSW_OK);
        assert_int_equal(fsw_kep_sat_state(&s1, at, &b), FSW_OK);
        for (i = 0; i < 3; ++i) {
            dr += (a.pos_m[i] - b.pos_m[i]) * (a.pos_m[i] - b.pos_m[i]);
        }
        *pos_m = fmax(*pos_m, sqrt(dr));
        *clk_m = fmax(*clk_m, fabs(a.clock_s - b.clock_s) * C_M_S);
    }
}

static void test_kep_quantization_effect_on_satellite_state(void **state)
{
    fsw_kepler_ephemeris_t g = make_gal(), d;
    double pos, clk;
    size_t n;
    int geo;
    (void)state;
    assert_int_equal(fsw_ubx_mga_gal_eph_encode(&g, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(fsw_ubx_mga_gal_eph_decode(out + 6, 76, k_ref, &d), FSW_UBX_OK);
    quantization_effect(&g, &d, &pos, &clk);
    print_message("galileo eph quantization: position %.4f m, clock %.4f m\n", pos, clk);
    /* centimetres; clock within half an LSB of af0 (2^-34 s) and of BGD (2^-32 s) plus af1's (2^-46) over 2 h, and
     * the float af1 of the slot (24 bits) */
    assert_true(pos > 0.0 && pos < 0.10);
    assert_true(clk < (0x1p-35 + 0x1p-33 + 0x1p-47 * 7200.0) * C_M_S * 1.05);
    for (geo = 0; geo < 2; ++geo) {
        fsw_kepler_ephemeris_t b = make_bds(geo);
        assert_int_equal(fsw_ubx_mga_bds_eph_encode(&b, out, sizeof out, &n), FSW_UBX_OK);
        assert_int_equal(fsw_ubx_mga_bds_eph_decode(out + 6, 88, k_ref, &d), FSW_UBX_OK);
        quantization_effect(&b, &d, &pos, &clk);
        print_message("beidou %s eph quantization: position %.4f m, clock %.4f m\n", geo ? "GEO" : "MEO", pos, clk);
        /* the GEO's orbit is 1.5 times larger: its angles' LSBs are 1.5 times more metres */
        assert_true(pos > 0.0 && pos < 0.15);
        assert_true(clk < (0x1p-34 + 0.5e-10 + 0x1p-51 * 7200.0 + 0x1p-67 * 7200.0 * 7200.0) * C_M_S * 1.05);
    }
}

static void test_kep_eph_range_ends(void **state)
{
    /* the extremes every field can carry come back exactly (or within half an LSB) */
    fsw_kepler_ephemeris_t g = make_gal(), d, b;
    size_t n;
    (void)state;
    g.prn = 36;
    g.iod = g.iodc = 1023;
    g.health = 7; /* HS 3, DVS 1 */
    g.toe_s = 604740.0;
    g.toc_s = 0.0;
    g.af0 = -0.125;                  /* I4 2^-34: the lowest */
    g.af1 = (double)INT32_MAX * 0x1p-46;
    g.af2 = -128.0 * 0x1p-59;
    g.tgd2_s = 32767.0 * 0x1p-32;
    g.sqrt_a = (double)UINT32_MAX * 0x1p-19;
    g.e = 0.0;
    g.crs = -1024.0;
    g.accuracy_m = 6.0;
    assert_int_equal(fsw_ubx_mga_gal_eph_encode(&g, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(fsw_ubx_mga_gal_eph_decode(out + 6, 76, k_ref, &d), FSW_UBX_OK);
    assert_int_equal(d.prn, 36);
    assert_int_equal(d.iod, 1023);
    assert_int_equal(d.health, 7);
    assert_int_equal(out[6 + 68], 3);
    assert_int_equal(out[6 + 69], 1);
    assert_true(d.toe_s == 604740.0 && d.toc_s == 0.0);
    assert_true(d.af0 == -0.125 && d.af1 == g.af1 && d.af2 == g.af2 && d.tgd2_s == g.tgd2_s);
    assert_true(d.sqrt_a == g.sqrt_a && d.crs == -1024.0);
    assert_true(d.accuracy_m == 6.0);
    /* SISA steps (Galileo OS SIS ICD 5.1.11), each value decoded to its index's */
    {
        const struct { double m; int index; double back; } s[] = {
            {0.0, 0, 0.0},     {0.005, 1, 0.01},  {0.49, 49, 0.49}, {0.495, 50, 0.5},  {0.98, 74, 0.98},
            {0.99, 75, 1.0},   {1.96, 99, 1.96},  {1.97, 100, 2.0}, {3.12, 107, 3.12}, {5.99, 125, 6.0},
            {6.001, 255, -1.0}, {-1.0, 255, -1.0}, {1e9, 255, -1.0}};
        unsigned i;
        for (i = 0; i < sizeof s / sizeof s[0]; ++i) {
            g = make_gal();
            g.accuracy_m = s[i].m;
            assert_int_equal(fsw_ubx_mga_gal_eph_encode(&g, out, sizeof out, &n), FSW_UBX_OK);
            assert_int_equal(out[6 + 61], s[i].index);
            assert_int_equal(fsw_ubx_mga_gal_eph_decode(out + 6, 76, k_ref, &d), FSW_UBX_OK);
            assert_true(d.accuracy_m == s[i].back);
        }
    }
    /* BeiDou: PRN 1 (GEO) and 63 (GEO), AODE / AODC 31, SatH1 1, URA index 15 */
    b = make_bds(1);
    b.prn = 1;
    b.iod = b.iodc = 31;
    b.health = 1;
    b.accuracy_m = 1e4;
    b.toe_s = b.toc_s = 604792.0;
    b.tgd1_s = -32768.0 * 1e-10;
    assert_int_equal(fsw_ubx_mga_bds_eph_encode(&b, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(fsw_ubx_mga_bds_eph_decode(out + 6, 88, k_ref, &d), FSW_UBX_OK);
    assert_int_equal(d.prn, 1);
    assert_int_equal(d.nav_type, FSW_NAV_BDS_D2);
    assert_int_equal(d.iod, 31);
    assert_int_equal(d.iodc, 31);
    assert_int_equal(d.health, 1);
    assert_int_equal(out[6 + 22], 15);
    assert_true(d.accuracy_m == 6144.0);
    assert_true(d.toe_s == 604792.0);
    assert_true(fabs(d.tgd1_s + 3.2768e-6) < 1e-18);
    b.prn = 63;
    assert_int_equal(fsw_ubx_mga_bds_eph_encode(&b, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(out[6 + 2], 63);
}

static void test_kep_week_resolution(void **state)
{
    fsw_kepler_ephemeris_t g = make_gal(), b = make_bds(0), d;
    size_t n;
    (void)state;
    /* Galileo: toe 60 s into GST week 1322 seen from the end of GPS week 2345 (GST 1321) */
    g.week = 1322;
    g.toe_s = g.toc_s = 60.0;
    assert_int_equal(fsw_ubx_mga_gal_eph_encode(&g, out, sizeof out, &n), FSW_UBX_OK);
    {
        const fsw_gps_time_t late = {2345, 604500.0}, early = {2346, 30.0}, before_gst = {1023, 100.0};
        assert_int_equal(fsw_ubx_mga_gal_eph_decode(out + 6, 76, late, &d), FSW_UBX_OK);
        assert_int_equal(d.week, 1322);
        assert_int_equal(fsw_ubx_mga_gal_eph_decode(out + 6, 76, early, &d), FSW_UBX_OK);
        assert_int_equal(d.week, 1322);
        assert_int_equal(fsw_ubx_mga_gal_eph_decode(out + 6, 76, before_gst, &d), FSW_UBX_E_TIME);
    }
    {
        const fsw_gps_time_t bad = {-1, 0.0};
        assert_int_equal(fsw_ubx_mga_gal_eph_decode(out + 6, 76, bad, &d), FSW_UBX_E_TIME);
    }
    /* BeiDou: BDT is 14 s behind GPS time, so GPS 2346 / 10 s is still BDT week 989 (604796 s); toe 604792 of BDT
     * week 989 is resolved there, and toe 8 s of BDT week 990 from GPS 2346 / 30 s */
    b.week = 989;
    b.toe_s = b.toc_s = 604792.0;
    assert_int_equal(fsw_ubx_mga_bds_eph_encode(&b, out, sizeof out, &n), FSW_UBX_OK);
    {
        const fsw_gps_time_t t = {2346, 10.0};
        assert_int_equal(fsw_ubx_mga_bds_eph_decode(out + 6, 88, t, &d), FSW_UBX_OK);
        assert_int_equal(d.week, 989);
        assert_true(fsw_time_diff(fsw_system_to_gps_time(FSW_SYS_BEIDOU, d.week, d.toe_s), 2346, 10.0) == -4.0);
    }
    b.week = 990;
    b.toe_s = b.toc_s = 8.0;
    assert_int_equal(fsw_ubx_mga_bds_eph_encode(&b, out, sizeof out, &n), FSW_UBX_OK);
    {
        const fsw_gps_time_t t = {2346, 30.0}, before_bdt = {1355, 0.0};
        assert_int_equal(fsw_ubx_mga_bds_eph_decode(out + 6, 88, t, &d), FSW_UBX_OK);
        assert_int_equal(d.week, 990);
        assert_int_equal(fsw_ubx_mga_bds_eph_decode(out + 6, 88, before_bdt, &d), FSW_UBX_E_TIME);
    }
}

static void test_kep_eph_encode_refuses_what_no_field_carries(void **state)
{
    fsw_kepler_ephemeris_t g, b;
    size_t n = 99;
    (void)state;
#define GAL_REFUSED(stmt, want)                                                                  \
    do {                                                                                         \
        g = make_gal();                                                                          \
        stmt;                                                                                    \
        assert_int_equal(fsw_ubx_mga_gal_eph_encode(&g, out, sizeof out, &n), (want));           \
    } while (0)
#define BDS_REFUSED(stmt, want)                                                                  \
    do {                                                                                         \
        b = make_bds(0);                                                                         \
        stmt;                                                                                    \
        assert_int_equal(fsw_ubx_mga_bds_eph_encode(&b, out, sizeof out, &n), (want));           \
    } while (0)
    GAL_REFUSED(g.nav_type = FSW_NAV_GAL_FNAV, FSW_UBX_E_RANGE); /* no field for BGD(E1,E5a) */
    GAL_REFUSED(g.system = FSW_SYS_BEIDOU, FSW_UBX_E_RANGE);
    GAL_REFUSED(g.prn = 0, FSW_UBX_E_RANGE);
    GAL_REFUSED(g.prn = 37, FSW_UBX_E_RANGE);
    GAL_REFUSED(g.iod = 1024; g.iodc = 1024, FSW_UBX_E_RANGE);
    GAL_REFUSED(g.iodc = 76, FSW_UBX_E_RANGE); /* one IODnav on the wire */
    GAL_REFUSED(g.health = 8, FSW_UBX_E_RANGE);
    GAL_REFUSED(g.health = -1, FSW_UBX_E_RANGE);
    GAL_REFUSED(g.toe_s = 352801.0, FSW_UBX_E_GRID); /* 60 s */
    GAL_REFUSED(g.toc_s = 352830.0, FSW_UBX_E_GRID);
    GAL_REFUSED(g.toe_s = 604800.0, FSW_UBX_E_RANGE);
    GAL_REFUSED(g.toe_s = -60.0, FSW_UBX_E_RANGE);
    GAL_REFUSED(g.toe_s = NAN, FSW_UBX_E_NOT_FINITE);
    GAL_REFUSED(g.accuracy_m = INFINITY, FSW_UBX_E_NOT_FINITE);
    GAL_REFUSED(g.m0 = NAN, FSW_UBX_E_NOT_FINITE);
    GAL_REFUSED(g.af0 = 0.125, FSW_UBX_E_RANGE); /* I4 2^-34: below 0.125 s */
    GAL_REFUSED(g.af2 = 1e-15, FSW_UBX_E_RANGE); /* I1 2^-59 */
    GAL_REFUSED(g.crc = 1024.0, FSW_UBX_E_RANGE);
    GAL_REFUSED(g.tgd2_s = 8e-6, FSW_UBX_E_RANGE);
    GAL_REFUSED(g.e = -1e-9, FSW_UBX_E_RANGE);
    GAL_REFUSED(g.sqrt_a = 8192.0, FSW_UBX_E_RANGE);
    BDS_REFUSED(b.nav_type = FSW_NAV_BDS_D2, FSW_UBX_E_RANGE); /* D2 on a MEO: the message has no nav type */
    BDS_REFUSED(b.prn = 60; b.nav_type = FSW_NAV_BDS_D1, FSW_UBX_E_RANGE);
    BDS_REFUSED(b.system = FSW_SYS_GALILEO, FSW_UBX_E_RANGE);
    BDS_REFUSED(b.prn = 64, FSW_UBX_E_RANGE);
    BDS_REFUSED(b.iod = 32, FSW_UBX_E_RANGE);
    BDS_REFUSED(b.iodc = -1, FSW_UBX_E_RANGE);
    BDS_REFUSED(b.health = 2, FSW_UBX_E_RANGE);
    BDS_REFUSED(b.toe_s = 352786.0, FSW_UBX_E_GRID); /* GPS 352800 - 14 s: not on the BDT 8 s grid */
    BDS_REFUSED(b.toc_s = 352796.0, FSW_UBX_E_GRID);
    BDS_REFUSED(b.toe_s = 604800.0, FSW_UBX_E_RANGE);
    BDS_REFUSED(b.tgd1_s = 3.3e-6, FSW_UBX_E_RANGE); /* I2 0.1 ns */
    BDS_REFUSED(b.tgd1_s = NAN, FSW_UBX_E_NOT_FINITE);
    BDS_REFUSED((void)0, FSW_UBX_OK); /* the baseline encodes */
    GAL_REFUSED((void)0, FSW_UBX_OK);
#undef GAL_REFUSED
#undef BDS_REFUSED
    assert_int_equal(fsw_ubx_mga_gal_eph_encode(NULL, out, sizeof out, &n), FSW_UBX_E_NULL);
    g = make_gal();
    assert_int_equal(fsw_ubx_mga_gal_eph_encode(&g, out, 83, &n), FSW_UBX_E_SPACE);
    assert_int_equal(n, 0);
    b = make_bds(0);
    assert_int_equal(fsw_ubx_mga_bds_eph_encode(&b, out, 95, &n), FSW_UBX_E_SPACE);
}

/* A decoder given a frame with one byte changed refuses it (and the struct it was given is not the app's state: the
 * application keeps nothing of a refused message, see test_target_app.c). */
static void expect_decode(int bds, size_t at, uint8_t v, int want)
{
    fsw_kepler_ephemeris_t k = bds ? make_bds(0) : make_gal(), d;
    size_t n;
    assert_int_equal(bds ? fsw_ubx_mga_bds_eph_encode(&k, out, sizeof out, &n)
                         : fsw_ubx_mga_gal_eph_encode(&k, out, sizeof out, &n),
                     FSW_UBX_OK);
    out[6 + at] = v;
    if (at == 4 && !bds) {
        out[6 + 5] = (uint8_t)(v == 0x00 ? 0x04 : 0x00); /* iodNav 1024 */
    }
    assert_int_equal(bds ? fsw_ubx_mga_bds_eph_decode(out + 6, 88, k_ref, &d)
                         : fsw_ubx_mga_gal_eph_decode(out + 6, 76, k_ref, &d),
                     want);
}

static void test_kep_eph_decode_refuses_hostile_bytes(void **state)
{
    (void)state;
    expect_decode(0, 0, 0x02, FSW_UBX_E_TYPE);  /* GAL-ALM's type */
    expect_decode(0, 1, 0x01, FSW_UBX_E_TYPE);  /* version */
    expect_decode(0, 2, 0, FSW_UBX_E_RANGE);     /* svId 0 */
    expect_decode(0, 2, 37, FSW_UBX_E_RANGE);    /* svId 37 */
    expect_decode(0, 4, 0x00, FSW_UBX_E_RANGE);  /* iodNav 1024 */
    expect_decode(0, 61, 126, FSW_UBX_E_RANGE);  /* spare SISA index */
    expect_decode(0, 61, 254, FSW_UBX_E_RANGE);
    expect_decode(0, 68, 4, FSW_UBX_E_RANGE);    /* HS: 2 bits */
    expect_decode(0, 69, 2, FSW_UBX_E_RANGE);    /* DVS: 1 bit */
    expect_decode(0, 70, 4, FSW_UBX_E_RANGE);
    expect_decode(0, 71, 2, FSW_UBX_E_RANGE);
    expect_decode(0, 51, 0x27, FSW_UBX_E_RANGE); /* toe 0x27xx x 60 s >= one week */
    expect_decode(0, 63, 0x27, FSW_UBX_E_RANGE); /* toc */
    expect_decode(0, 61, 255, FSW_UBX_OK);       /* NAPA is a value */
    expect_decode(1, 0, 0x02, FSW_UBX_E_TYPE);
    expect_decode(1, 1, 0x01, FSW_UBX_E_TYPE);
    expect_decode(1, 2, 0, FSW_UBX_E_RANGE);
    expect_decode(1, 2, 64, FSW_UBX_E_RANGE);
    expect_decode(1, 4, 2, FSW_UBX_E_RANGE);  /* SatH1: 1 bit */
    expect_decode(1, 5, 32, FSW_UBX_E_RANGE); /* AODC: 5 bits */
    expect_decode(1, 23, 32, FSW_UBX_E_RANGE); /* AODE */
    expect_decode(1, 22, 16, FSW_UBX_E_RANGE); /* URAI: 4 bits */
    expect_decode(1, 26, 0x01, FSW_UBX_E_RANGE); /* toe 2^16 x 8 s: beyond the week */
    expect_decode(1, 18, 0x01, FSW_UBX_E_RANGE); /* toc */
    /* not finite or absurd values are the core's to refuse (counted there): a zero sqrtA decodes */
    expect_decode(1, 31, 0x00, FSW_UBX_OK);
    {
        fsw_kepler_ephemeris_t k = make_bds(0), d;
        size_t n;
        const fsw_gps_time_t bad = {0, NAN};
        assert_int_equal(fsw_ubx_mga_bds_eph_encode(&k, out, sizeof out, &n), FSW_UBX_OK);
        assert_int_equal(fsw_ubx_mga_bds_eph_decode(out + 6, 88, bad, &d), FSW_UBX_E_TIME);
        assert_int_equal(fsw_ubx_mga_bds_eph_decode(NULL, 88, k_ref, &d), FSW_UBX_E_NULL);
        assert_int_equal(fsw_ubx_mga_gal_eph_decode(out + 6, 76, k_ref, NULL), FSW_UBX_E_NULL);
    }
}

/* ------------------------------------------------------------------------------------------ GGTO */

static double offset_at(const fsw_time_offset_t *o, int32_t week, double sow)
{
    return o->a0_s + o->a1 * ((double)(week - o->week) * 604800.0 + (sow - o->t_ref_s));
}

static void test_gal_timeoffset_round_trip_and_reference(void **state)
{
    fsw_time_offset_t o, d;
    fsw_ubx_frame_t f;
    size_t n;
    int k;
    (void)state;
    memset(&o, 0, sizeof o);
    o.system = FSW_SYS_GALILEO;
    o.week = 1321;
    o.t_ref_s = 345600.0; /* on the hour */
    o.a0_s = 23.4567e-9;
    o.a1 = -1.2345e-14;
    assert_int_equal(fsw_ubx_mga_gal_timeoffset_encode(&o, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(n, 12 + 8);
    f = reparse(out, n);
    assert_int_equal(fsw_ubx_classify(&f), FSW_UBX_MSG_MGA_GAL_TIMEOFFSET);
    assert_int_equal(f.payload[0], 3);
    assert_int_equal(f.payload[8], 96);
    assert_int_equal(f.payload[9], 1321 & 63);
    assert_int_equal(fsw_ubx_mga_gal_timeoffset_decode(f.payload, f.len, k_ref, &d), FSW_UBX_OK);
    assert_int_equal(d.system, FSW_SYS_GALILEO);
    assert_int_equal(d.week, 1321);
    assert_true(d.t_ref_s == 345600.0);
    assert_true(fabs(d.a0_s - o.a0_s) <= 0.5 * 0x1p-35);
    assert_true(fabs(d.a1 - o.a1) <= 0.5 * 0x1p-51);
    assert_int_equal(fsw_time_offset_check(&d), FSW_OK);
    check_truncations_rejected(&f, dec_ggto);
    /* a reference off the hour (the simulator's: the trial start) moves to the nearest hour with a0 along the line:
     * the same offset at every instant, to the quantization */
    o.t_ref_s = 345600.0 + 1799.0;
    assert_int_equal(fsw_ubx_mga_gal_timeoffset_encode(&o, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(fsw_ubx_mga_gal_timeoffset_decode(out + 6, 12, k_ref, &d), FSW_UBX_OK);
    assert_true(d.t_ref_s == 345600.0);
    for (k = -3; k <= 3; ++k) {
        const double t = 345600.0 + 3600.0 * k;
        assert_true(fabs(offset_at(&d, 1321, t) - offset_at(&o, 1321, t)) <=
                    0.5 * 0x1p-35 + 0.5 * 0x1p-51 * 12000.0);
    }
    /* nearest hour at the week's end: the next week's hour 0 */
    o.t_ref_s = 604500.0;
    assert_int_equal(fsw_ubx_mga_gal_timeoffset_encode(&o, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(out[6 + 8], 0);
    assert_int_equal(out[6 + 9], 1322 & 63);
    assert_int_equal(fsw_ubx_mga_gal_timeoffset_decode(out + 6, 12, k_ref, &d), FSW_UBX_OK);
    assert_int_equal(d.week, 1322);
    assert_true(fabs(offset_at(&d, 1321, 604500.0) - o.a0_s) <= 0.5 * 0x1p-35 + 0.5 * 0x1p-51 * 300.0);
    /* range ends */
    o.t_ref_s = 0.0;
    o.a0_s = -32768.0 * 0x1p-35;
    o.a1 = 32767.0 * 0x1p-51;
    assert_int_equal(fsw_ubx_mga_gal_timeoffset_encode(&o, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(fsw_ubx_mga_gal_timeoffset_decode(out + 6, 12, k_ref, &d), FSW_UBX_OK);
    assert_true(d.a0_s == o.a0_s && d.a1 == o.a1);
}

static void test_gal_timeoffset_week_and_refusals(void **state)
{
    fsw_time_offset_t o, d;
    size_t n;
    (void)state;
    memset(&o, 0, sizeof o);
    o.system = FSW_SYS_GALILEO;
    o.week = 1280; /* WN0G 0 */
    o.t_ref_s = 7200.0;
    assert_int_equal(fsw_ubx_mga_gal_timeoffset_encode(&o, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(out[6 + 9], 0);
    {
        /* 6 bits resolved around the target's GST week: from 1279 (63) forward, from 1300 back, 32 weeks apart */
        const fsw_gps_time_t a = {1024 + 1279, 604000.0}, b = {1024 + 1300, 0.0}, c = {1024 + 1313, 0.0},
                             before = {1000, 0.0};
        assert_int_equal(fsw_ubx_mga_gal_timeoffset_decode(out + 6, 12, a, &d), FSW_UBX_OK);
        assert_int_equal(d.week, 1280);
        assert_int_equal(fsw_ubx_mga_gal_timeoffset_decode(out + 6, 12, b, &d), FSW_UBX_OK);
        assert_int_equal(d.week, 1280);
        assert_int_equal(fsw_ubx_mga_gal_timeoffset_decode(out + 6, 12, c, &d), FSW_UBX_OK);
        assert_int_equal(d.week, 1280 + 64); /* 1313 is nearer 1344 than 1280 */
        assert_int_equal(fsw_ubx_mga_gal_timeoffset_decode(out + 6, 12, before, &d), FSW_UBX_E_TIME);
    }
    out[6 + 8] = 168; /* t0G beyond the week */
    assert_int_equal(fsw_ubx_mga_gal_timeoffset_decode(out + 6, 12, k_ref, &d), FSW_UBX_E_RANGE);
    out[6 + 8] = 2;
    out[6 + 9] = 64; /* WN0G beyond 6 bits */
    assert_int_equal(fsw_ubx_mga_gal_timeoffset_decode(out + 6, 12, k_ref, &d), FSW_UBX_E_RANGE);
    out[6 + 9] = 0;
    out[6 + 0] = 0x02; /* GAL-ALM */
    assert_int_equal(fsw_ubx_mga_gal_timeoffset_decode(out + 6, 12, k_ref, &d), FSW_UBX_E_TYPE);
    /* the encoder: BeiDou's offset has no UBX message */
    o.system = FSW_SYS_BEIDOU;
    assert_int_equal(fsw_ubx_mga_gal_timeoffset_encode(&o, out, sizeof out, &n), FSW_UBX_E_RANGE);
    o.system = FSW_SYS_GALILEO;
    o.a0_s = 1e-6; /* beyond I2 2^-35 s (954 ns) */
    assert_int_equal(fsw_ubx_mga_gal_timeoffset_encode(&o, out, sizeof out, &n), FSW_UBX_E_RANGE);
    o.a0_s = 0.0;
    o.a1 = 2e-11;
    assert_int_equal(fsw_ubx_mga_gal_timeoffset_encode(&o, out, sizeof out, &n), FSW_UBX_E_RANGE);
    o.a1 = NAN;
    assert_int_equal(fsw_ubx_mga_gal_timeoffset_encode(&o, out, sizeof out, &n), FSW_UBX_E_NOT_FINITE);
    o.a1 = 0.0;
    o.t_ref_s = 604800.0;
    assert_int_equal(fsw_ubx_mga_gal_timeoffset_encode(&o, out, sizeof out, &n), FSW_UBX_E_RANGE);
    o.t_ref_s = 0.0;
    o.week = -1;
    assert_int_equal(fsw_ubx_mga_gal_timeoffset_encode(&o, out, sizeof out, &n), FSW_UBX_E_RANGE);
    assert_int_equal(fsw_ubx_mga_gal_timeoffset_encode(NULL, out, sizeof out, &n), FSW_UBX_E_NULL);
}

/* ------------------------------------------------------------------------------------------ RAWX */

static void test_rawx_four_systems(void **state)
{
    fsw_epoch_t e, d;
    fsw_ubx_rawx_info_t info;
    fsw_ubx_frame_t f;
    size_t n;
    int i;
    const struct { int8_t sys; int16_t prn; uint8_t gnss, sig; } k[] = {
        {FSW_SYS_GPS, 32, 0, 0},     {FSW_SYS_GLONASS, 24, 6, 0}, {FSW_SYS_GALILEO, 1, 2, 0},
        {FSW_SYS_GALILEO, 36, 2, 0}, {FSW_SYS_BEIDOU, 1, 3, 1},   {FSW_SYS_BEIDOU, 6, 3, 0},
        {FSW_SYS_BEIDOU, 58, 3, 0},  {FSW_SYS_BEIDOU, 59, 3, 1},  {FSW_SYS_BEIDOU, 63, 3, 1}};
    const int nk = (int)(sizeof k / sizeof k[0]);
    (void)state;
    memset(&e, 0, sizeof e);
    e.week = 2345;
    e.tow_s = 345678.9;
    e.num_obs = (int16_t)nk;
    for (i = 0; i < nk; ++i) {
        e.obs[i].system = k[i].sys;
        e.obs[i].prn = k[i].prn;
        e.obs[i].pseudorange_m = 2.2e7 + 1.0e6 * i + 0.125;
        e.obs[i].doppler_hz = -3000.0 + 500.0 * i;
        e.obs[i].cn0_dbhz = (float)(30 + i);
    }
    assert_int_equal(fsw_ubx_rawx_encode(&e, NULL, 18, out, sizeof out, &n), FSW_UBX_OK);
    f = reparse(out, n);
    for (i = 0; i < nk; ++i) {
        const uint8_t *b = f.payload + 16 + 32 * i;
        assert_int_equal(b[20], k[i].gnss);
        assert_int_equal(b[21], k[i].prn);
        assert_int_equal(b[22], k[i].sig); /* BeiDou GEOs broadcast D2 */
        assert_int_equal(b[23], k[i].sys == FSW_SYS_GLONASS ? 7 : 0);
    }
    assert_int_equal(fsw_ubx_rawx_decode(f.payload, f.len, &d, &info), FSW_UBX_OK);
    assert_int_equal(info.skipped, 0);
    assert_int_equal(d.num_obs, nk);
    for (i = 0; i < nk; ++i) {
        assert_int_equal(d.obs[i].system, k[i].sys);
        assert_int_equal(d.obs[i].prn, k[i].prn);
        assert_true(d.obs[i].pseudorange_m == e.obs[i].pseudorange_m);
        assert_true(d.obs[i].doppler_hz == e.obs[i].doppler_hz);
    }
    /* E1 B (sigId 1) is Galileo's first signal too; E5b I (5) and B2I (2) are not; QZSS (5), SBAS (1) not taken */
    out[6 + 16 + 32 * 2 + 22] = 1;
    out[6 + 16 + 32 * 3 + 22] = 5;
    out[6 + 16 + 32 * 5 + 22] = 2;
    out[6 + 16 + 32 * 6 + 20] = 5;
    out[6 + 16 + 32 * 0 + 20] = 1;
    out[6 + 16 + 32 * 1 + 22] = 1; /* GLONASS sigId 1: not L1OF */
    assert_int_equal(fsw_ubx_rawx_decode(out + 6, (uint16_t)(n - 8), &d, &info), FSW_UBX_OK);
    assert_int_equal(info.skipped, 5);
    assert_int_equal(d.num_obs, nk - 5);
    assert_int_equal(d.obs[0].system, FSW_SYS_GALILEO);
    assert_int_equal(d.obs[0].prn, 1);
    /* an svId beyond the system's passes to the core, which refuses and counts it (FSW_REJ_OBS_PRN) */
    out[6 + 16 + 32 * 2 + 21] = 40;
    assert_int_equal(fsw_ubx_rawx_decode(out + 6, (uint16_t)(n - 8), &d, &info), FSW_UBX_OK);
    assert_int_equal(d.obs[0].prn, 40);
    /* the encoder refuses svIds beyond each system's numbering */
    {
        const struct { int8_t sys; int16_t prn; } bad[] = {
            {FSW_SYS_GALILEO, 0}, {FSW_SYS_GALILEO, 37}, {FSW_SYS_BEIDOU, 0}, {FSW_SYS_BEIDOU, 64}, {5, 1}};
        unsigned j;
        for (j = 0; j < sizeof bad / sizeof bad[0]; ++j) {
            fsw_epoch_t b = e;
            b.obs[4].system = bad[j].sys;
            b.obs[4].prn = bad[j].prn;
            assert_int_equal(fsw_ubx_rawx_encode(&b, NULL, 18, out, sizeof out, &n), FSW_UBX_E_RANGE);
        }
    }
}

/* BeiDou B1C: sigId 5 both ways (UBX-18010854 appendix B), next to B1I D1 (0); B1C on another system is refused
 * by the encoder and a sigId 5 block of GPS skipped by the decoder. */
static void test_rawx_beidou_b1c(void **state)
{
    fsw_epoch_t e, d;
    fsw_ubx_rawx_info_t info;
    fsw_ubx_frame_t f;
    size_t n;
    (void)state;
    memset(&e, 0, sizeof e);
    e.week = 2345;
    e.tow_s = 1000.0;
    e.num_obs = 3;
    e.obs[0].system = FSW_SYS_BEIDOU;
    e.obs[0].signal = FSW_SIG_B1C;
    e.obs[0].prn = 30;
    e.obs[1].system = FSW_SYS_BEIDOU;
    e.obs[1].prn = 31;
    e.obs[2].system = FSW_SYS_GPS;
    e.obs[2].prn = 7;
    for (int i = 0; i < 3; ++i) {
        e.obs[i].pseudorange_m = 2.3e7 + 1.0e5 * i;
        e.obs[i].doppler_hz = 1234.5;
        e.obs[i].cn0_dbhz = 40.0f;
    }
    assert_int_equal(fsw_ubx_rawx_encode(&e, NULL, 18, out, sizeof out, &n), FSW_UBX_OK);
    f = reparse(out, n);
    assert_int_equal(f.payload[16 + 22], FSW_UBX_SIG_BDS_B1C);
    assert_int_equal(f.payload[16 + 32 + 22], 0);
    assert_int_equal(fsw_ubx_rawx_decode(f.payload, f.len, &d, &info), FSW_UBX_OK);
    assert_int_equal(info.skipped, 0);
    assert_int_equal(d.obs[0].signal, FSW_SIG_B1C);
    assert_int_equal(d.obs[1].signal, FSW_SIG_PRIMARY);
    assert_int_equal(d.obs[2].signal, FSW_SIG_PRIMARY);
    out[6 + 16 + 32 * 2 + 22] = FSW_UBX_SIG_BDS_B1C; /* sigId 5 on GPS (L5 Q there): not taken */
    assert_int_equal(fsw_ubx_rawx_decode(out + 6, (uint16_t)(n - 8), &d, &info), FSW_UBX_OK);
    assert_int_equal(info.skipped, 1);
    e.obs[2].signal = FSW_SIG_B1C;
    assert_int_equal(fsw_ubx_rawx_encode(&e, NULL, 18, out, sizeof out, &n), FSW_UBX_E_RANGE);
}

/* ------------------------------------------------------------------------------------------ NAV-SAT, NMEA */

static void set_channel(fsw_nav_output_t *o, int c, int sys, int prn, int st, float cn0)
{
    o->channels[c].system = (int8_t)sys;
    o->channels[c].prn = (int16_t)prn;
    o->channels[c].state = (int8_t)st;
    o->channels[c].cn0_dbhz = cn0;
}

static double sagnac_range(const double s[3], const double x[3])
{
    double r = 2.0e7;
    int k;
    for (k = 0; k < 6; ++k) {
        const double th = 7.2921151467e-5 * r / C_M_S;
        const double dd[3] = {cos(th) * s[0] + sin(th) * s[1] - x[0], -sin(th) * s[0] + cos(th) * s[1] - x[1],
                              s[2] - x[2]};
        r = sqrt(dd[0] * dd[0] + dd[1] * dd[1] + dd[2] * dd[2]);
    }
    return r;
}

static void test_nav_sat_fix_and_nmea_four_systems(void **state)
{
    fsw_nav_output_t o;
    const fsw_gps_time_t t = {2345, 345678.25};
    static fsw_ubx_nav_sat_t m, d;
    fsw_ubx_sepnav_fix_t fx, fd;
    fsw_nmea_fix_t nf;
    fsw_ubx_nav_pvt_t pvt;
    fsw_nmea_gsv_t g;
    char line[FSW_NMEA_MAX_LEN + 1];
    size_t n;
    int i;
    const struct { int8_t sys; int16_t prn; double pos[3]; double extra_m; } sv[4] = {
        {FSW_SYS_GPS, 3, {0.0, 0.0, 26560.0e3}, 1.0},
        {FSW_SYS_GLONASS, 24, {0.0, 19100.0e3, 19100.0e3}, -2.0},
        {FSW_SYS_GALILEO, 36, {29600.0e3, 0.0, 0.0}, 3.4},
        {FSW_SYS_BEIDOU, 59, {0.0, -42164.0e3, 0.0}, -5.6}};
    (void)state;
    memset(&o, 0, sizeof o);
    o.status = FSW_OK;
    o.problem = FSW_PROBLEM_FULL;
    o.pos_ecef_m[0] = 6871.0e3 * 0.6;
    o.pos_ecef_m[1] = 6871.0e3 * 0.0;
    o.pos_ecef_m[2] = 6871.0e3 * 0.8;
    o.clock_bias_m = -321.0;
    o.isb_m = 12.5; /* GLONASS only: Galileo and BeiDou are on GPS time through their broadcast offsets */
    o.pdop = 1.5;
    o.hdop = 1.0;
    o.vdop = 1.1;
    o.num_channels = 6;
    o.num_used = 4;
    o.num_sats = 4;
    for (i = 0; i < 4; ++i) {
        set_channel(&o, i, sv[i].sys, sv[i].prn, FSW_CH_TRACKING, 40.0f + (float)i);
        o.used_system[i] = sv[i].sys;
        o.used_prn[i] = sv[i].prn;
        o.sats[i].system = sv[i].sys;
        o.sats[i].prn = sv[i].prn;
        memcpy(o.sats[i].pos_m, sv[i].pos, sizeof sv[i].pos);
        o.sats[i].pr_m = sagnac_range(sv[i].pos, o.pos_ecef_m) + o.clock_bias_m +
                         (sv[i].sys == FSW_SYS_GLONASS ? o.isb_m : 0.0) + sv[i].extra_m;
    }
    set_channel(&o, 4, FSW_SYS_GALILEO, 5, FSW_CH_ACQUIRING, 30.0f);
    set_channel(&o, 5, FSW_SYS_BEIDOU, 20, FSW_CH_LOST, 0.0f);
    assert_int_equal(fsw_ubx_nav_sat_from_output(&o, t, &m), FSW_UBX_OK);
    assert_int_equal(m.num_svs, 6);
    {
        const uint8_t gnss[6] = {0, 6, 2, 3, 2, 3};
        const uint8_t id[6] = {3, 24, 36, 59, 5, 20};
        for (i = 0; i < 6; ++i) {
            assert_int_equal(m.sv[i].gnss_id, gnss[i]);
            assert_int_equal(m.sv[i].sv_id, id[i]);
        }
    }
    for (i = 0; i < 4; ++i) {
        assert_int_equal(m.sv[i].pr_res_dm, (int)floor(sv[i].extra_m * 10.0 + 0.5));
        assert_int_equal(m.sv[i].flags, 4u | 8u | 0x100u);
    }
    assert_int_equal(m.sv[4].flags, 1u);
    assert_int_equal(m.sv[5].flags, 3u);
    assert_int_equal(fsw_ubx_nav_sat_encode(&m, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(fsw_ubx_nav_sat_decode(out + 6, (uint16_t)(n - 8), &d), FSW_UBX_OK);
    assert_memory_equal(d.sv, m.sv, 6 * sizeof m.sv[0]);
    /* SEPNAV-FIX: the gnssIds of the satellites used */
    assert_int_equal(fsw_ubx_sepnav_fix_from_output(&o, t, &fx), FSW_UBX_OK);
    assert_int_equal(fsw_ubx_sepnav_fix_encode(&fx, out, sizeof out, &n), FSW_UBX_OK);
    assert_int_equal(fsw_ubx_sepnav_fix_decode(out + 6, (uint16_t)(n - 8), &fd), FSW_UBX_OK);
    assert_int_equal(fd.num_used, 4);
    assert_int_equal(fd.used_gnss[2], 2);
    assert_int_equal(fd.used_sv[2], 36);
    assert_int_equal(fd.used_gnss[3], 3);
    assert_int_equal(fd.used_sv[3], 59);
    assert_int_equal(fsw_ubx_system(fd.used_gnss[3]), FSW_SYS_BEIDOU);
    /* GSV: GA and GB sets (NMEA 4.11 talkers), ids as in NAV-SAT */
    assert_int_equal(fsw_nmea_gsv_from_output(&o, FSW_UBX_GNSS_GALILEO, 1, &g), 1);
    assert_string_equal(g.talker, "GA");
    assert_int_equal(g.in_view, 2);
    assert_int_equal(g.sat[0].id, 36);
    assert_int_equal(g.sat[0].snr_dbhz, 42);
    assert_int_equal(g.sat[1].id, 5);
    assert_int_equal(g.sat[1].elev_deg, -1);
    assert_true(fsw_nmea_write_gsv(&g, line, sizeof line) > 0);
    assert_int_equal(memcmp(line, "$GAGSV,1,1,02,36,", 17), 0);
    assert_int_equal(fsw_nmea_gsv_from_output(&o, FSW_UBX_GNSS_BEIDOU, 1, &g), 1);
    assert_string_equal(g.talker, "GB");
    assert_int_equal(g.sat[0].id, 59);
    assert_int_equal(g.sat[1].id, 20);
    assert_int_equal(g.sat[1].snr_dbhz, -1);
    assert_int_equal(fsw_nmea_gsv_from_output(&o, 1u /* SBAS */, 1, &g), 0);
    /* GSA: one sentence per system with the NMEA 4.10 system ID, each with the ids of that system */
    assert_int_equal(fsw_ubx_nav_pvt_from_output(&o, t, 18, &pvt), FSW_UBX_OK);
    fsw_nmea_fix_from_pvt(&o, &pvt, &nf);
    assert_int_equal(nf.system_id, 0);
    assert_int_equal(nf.num_prn, 4);
    {
        const uint8_t gnss[4] = {0, 6, 2, 3};
        const char *want[4] = {",03,,,,,,,,,,,,1.5,1.0,1.1,1*", ",88,,,,,,,,,,,,1.5,1.0,1.1,2*",
                               ",36,,,,,,,,,,,,1.5,1.0,1.1,3*", ",59,,,,,,,,,,,,1.5,1.0,1.1,4*"};
        for (i = 0; i < 4; ++i) {
            fsw_nmea_fix_t back;
            const char *body;
            fsw_nmea_reader_t r;
            size_t j, len;
            fsw_nmea_fix_gsa_system(&o, gnss[i], &nf);
            assert_int_equal(nf.system_id, i + 1);
            assert_int_equal(nf.num_prn, 1);
            len = fsw_nmea_write_gsa(&nf, line, sizeof line);
            assert_true(len > 0);
            assert_int_equal(memcmp(line, "$GNGSA,A,3", 10), 0);
            assert_non_null(strstr(line, want[i]));
            fsw_nmea_reader_init(&r);
            for (j = 0; j < len; ++j) {
                if (fsw_nmea_reader_push(&r, line[j], &body)) {
                    memset(&back, 0, sizeof back);
                    assert_int_equal(fsw_nmea_parse(body, &back), FSW_NMEA_GSA);
                    assert_int_equal(back.system_id, i + 1);
                    assert_int_equal(back.prn[0], nf.prn[0]);
                }
            }
            assert_int_equal(r.sentences, 1);
        }
    }
    /* no fix: each system's GSA is empty */
    o.status = FSW_E_TOO_FEW_SATS;
    assert_int_equal(fsw_ubx_nav_pvt_from_output(&o, t, 18, &pvt), FSW_UBX_OK);
    fsw_nmea_fix_from_pvt(&o, &pvt, &nf);
    fsw_nmea_fix_gsa_system(&o, FSW_UBX_GNSS_BEIDOU, &nf);
    assert_int_equal(nf.num_prn, 0);
    assert_true(fsw_nmea_write_gsa(&nf, line, sizeof line) > 0);
    {
        const char *want = "$GNGSA,A,1,,,,,,,,,,,,,1.5,1.0,1.1,4*";
        assert_int_equal(strncmp(line, want, strlen(want)), 0);
    }
    /* the NMEA numbering helpers */
    assert_int_equal(fsw_nmea_sv_id(FSW_UBX_GNSS_GLONASS, 1), 65);
    assert_int_equal(fsw_nmea_sv_id(FSW_UBX_GNSS_BEIDOU, 63), 63);
    assert_int_equal(fsw_nmea_system_id(5u), 0);
    assert_null(fsw_nmea_talker(5u));
    assert_int_equal(fsw_ubx_gnss_id(FSW_SYS_NONE), -1);
    assert_int_equal(fsw_ubx_system(5u), FSW_SYS_NONE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_gal_eph_round_trip_within_half_lsb),
        cmocka_unit_test(test_bds_eph_round_trip_within_half_lsb),
        cmocka_unit_test(test_kep_quantization_effect_on_satellite_state),
        cmocka_unit_test(test_kep_eph_range_ends),
        cmocka_unit_test(test_kep_week_resolution),
        cmocka_unit_test(test_kep_eph_encode_refuses_what_no_field_carries),
        cmocka_unit_test(test_kep_eph_decode_refuses_hostile_bytes),
        cmocka_unit_test(test_gal_timeoffset_round_trip_and_reference),
        cmocka_unit_test(test_gal_timeoffset_week_and_refusals),
        cmocka_unit_test(test_rawx_four_systems),
        cmocka_unit_test(test_rawx_beidou_b1c),
        cmocka_unit_test(test_nav_sat_fix_and_nmea_four_systems),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

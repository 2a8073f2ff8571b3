/* The target application end to end in one process, on a fake HAL: UBX bytes in (cold start, time, quantized
 * MGA-GPS-EPH ephemerides, RAWX epochs of a LEO receiver, with garbage and arbitrary chunking), NAV-PVT,
 * NAV-SAT, SEPNAV-FIX and NMEA (GGA, RMC, GSA, GPGSV/GLGSV) out, one answer per epoch; the decoded fix agrees with
 * the truth, NAV-SAT residuals are at the ephemeris quantization, GSV repeats NAV-SAT. Portable: runs under
 * qemu-mips (big-endian), where the whole UBX path is exercised with the opposite host byte order. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <string.h>
#include <cmocka.h>

#include "fsw_target/fsw_app.h"
#include "fsw_target/fsw_hal.h"
#include "fsw_testnav.h"

/* ---- fake HAL: output captured */
static uint8_t g_out[1u << 18];
static size_t g_out_len;
static int g_fail_writes;

long fsw_hal_uart_read(uint8_t *buf, size_t cap)
{
    (void)buf;
    (void)cap;
    return -1;
}
long fsw_hal_uart_write(const uint8_t *buf, size_t n)
{
    if (g_fail_writes) {
        return -1;
    }
    if (g_out_len + n > sizeof g_out) {
        return -1;
    }
    memcpy(g_out + g_out_len, buf, n);
    g_out_len += n;
    return (long)n;
}
uint64_t fsw_hal_time_us(void)
{
    return 0u;
}
void fsw_hal_idle(uint32_t max_us)
{
    (void)max_us;
}
int fsw_hal_stop_requested(void)
{
    return 0;
}

static fsw_app_t g_app;
static uint8_t g_in[1u << 18];
static size_t g_in_len;

static void put(const uint8_t *b, size_t n)
{
    assert_true(g_in_len + n <= sizeof g_in);
    memcpy(g_in + g_in_len, b, n);
    g_in_len += n;
}

static uint32_t g_rng = 7u;
static uint32_t rnd(void)
{
    g_rng = g_rng * 1103515245u + 12345u;
    return g_rng >> 8;
}

/* Feeds g_in in random chunks of 1..97 bytes. */
static void feed_chunked(void)
{
    size_t i = 0;
    while (i < g_in_len) {
        size_t k = 1u + rnd() % 97u;
        if (k > g_in_len - i) {
            k = g_in_len - i;
        }
        fsw_app_feed(&g_app, g_in + i, k);
        i += k;
    }
    g_in_len = 0;
}

typedef struct answers {
    int pvt, sat, fix, gga, rmc, gsa, fixes;
    int gsv[2], gsv_sets[2]; /* GPGSV, GLGSV sentences, and sets (sentence 1 of n) */
    int res;                 /* NAV-SAT residuals of fix-group satellites */
    int worst_res_dm;
    double worst_err_m;
    double last_tow;
} answers_t;

static void parse_output(const tn_world_t *w, answers_t *a)
{
    static uint8_t buf[1024];
    fsw_ubx_parser_t p;
    fsw_nmea_reader_t r;
    fsw_nmea_fix_t nf;
    fsw_ubx_nav_pvt_t pvt;
    static fsw_ubx_nav_sat_t sat;
    int have_pvt = 0;
    size_t i;
    memset(a, 0, sizeof *a);
    memset(&nf, 0, sizeof nf);
    fsw_ubx_parser_init(&p, buf, sizeof buf);
    fsw_nmea_reader_init(&r);
    for (i = 0; i < g_out_len; ++i) {
        fsw_ubx_frame_t f;
        const char *body;
        if (fsw_ubx_parser_idle(&p) && g_out[i] != FSW_UBX_SYNC1 && fsw_nmea_reader_push(&r, (char)g_out[i], &body)) {
            int k = fsw_nmea_parse(body, &nf);
            assert_true(k > 0);
            a->gga += k == FSW_NMEA_GGA;
            a->rmc += k == FSW_NMEA_RMC;
            a->gsa += k == FSW_NMEA_GSA;
            if (k == FSW_NMEA_GSV) {
                /* after the NAV-SAT of its epoch: the same satellites of its system, in NAV-SAT's order */
                fsw_nmea_gsv_t g;
                const int glo = body[1] == 'L';
                unsigned j, seen = 0, q;
                assert_int_equal(fsw_nmea_parse_gsv(body, &g), FSW_NMEA_GSV);
                a->gsv[glo]++;
                a->gsv_sets[glo] += g.num == 1u;
                for (j = 0; j < sat.num_svs; ++j) {
                    if ((sat.sv[j].gnss_id == FSW_UBX_GNSS_GLONASS) != glo) {
                        continue;
                    }
                    q = seen++ - 4u * (g.num - 1u);
                    if (q < g.n) {
                        assert_int_equal(g.sat[q].id, glo ? sat.sv[j].sv_id + 64u : sat.sv[j].sv_id);
                        if ((sat.sv[j].flags & FSW_UBX_NAV_SAT_ORBIT_EPH) != 0u && sat.sv[j].elev_deg >= 0) {
                            assert_int_equal(g.sat[q].elev_deg, sat.sv[j].elev_deg);
                            assert_int_equal(g.sat[q].azim_deg, sat.sv[j].azim_deg);
                        } else {
                            assert_int_equal(g.sat[q].elev_deg, -1);
                        }
                        assert_int_equal(g.sat[q].snr_dbhz, (sat.sv[j].flags & 7u) == 4u ? (int)sat.sv[j].cno : -1);
                    }
                }
                assert_int_equal(g.in_view, seen);
            }
        }
        if (!fsw_ubx_parser_push(&p, g_out[i], &f)) {
            continue;
        }
        if (fsw_ubx_classify(&f) == FSW_UBX_MSG_NAV_PVT) {
            assert_int_equal(fsw_ubx_nav_pvt_decode(f.payload, f.len, &pvt), FSW_UBX_OK);
            have_pvt = 1;
            a->pvt++;
        } else if (fsw_ubx_classify(&f) == FSW_UBX_MSG_NAV_SAT) {
            assert_int_equal(fsw_ubx_nav_sat_decode(f.payload, f.len, &sat), FSW_UBX_OK);
            assert_int_equal(sat.itow_ms, pvt.itow_ms);
            a->sat++;
            {
                unsigned j;
                for (j = 0; j < sat.num_svs; ++j) {
                    if ((sat.sv[j].flags & FSW_UBX_NAV_SAT_ORBIT_EPH) != 0u) {
                        const int r = sat.sv[j].pr_res_dm < 0 ? -sat.sv[j].pr_res_dm : sat.sv[j].pr_res_dm;
                        a->res++;
                        a->worst_res_dm = r > a->worst_res_dm ? r : a->worst_res_dm;
                    }
                }
            }
        } else if (fsw_ubx_classify(&f) == FSW_UBX_MSG_SEPNAV_FIX) {
            fsw_ubx_sepnav_fix_t fx;
            int used = 0;
            unsigned j;
            assert_int_equal(fsw_ubx_sepnav_fix_decode(f.payload, f.len, &fx), FSW_UBX_OK);
            assert_true(have_pvt);
            assert_int_equal(fx.itow_ms, pvt.itow_ms);
            assert_int_equal(sat.itow_ms, fx.itow_ms);
            for (j = 0; j < sat.num_svs; ++j) {
                used += (sat.sv[j].flags & 8u) != 0u;
                if (fx.status == 0 && (sat.sv[j].flags & 8u) != 0u) {
                    assert_true(sat.sv[j].elev_deg >= -90 && sat.sv[j].elev_deg <= 90);
                    assert_true((sat.sv[j].flags & 0x700u) == 0x100u); /* orbit from ephemeris */
                }
            }
            assert_int_equal(used, fx.num_used); /* NAV-SAT svUsed agrees with SEPNAV-FIX */
            a->fix++;
            a->last_tow = fx.tow_s;
            if (fx.status == 0 && fx.problem != 0) {
                double pos[3], vel[3], truth[3], tv[3], d = 0.0;
                int k;
                fsw_ubx_nav_pvt_to_ecef(&pvt, pos, vel);
                /* truth at the true reception time: the receiver tow minus the clock bias */
                tn_receiver(w, fx.tow_s - fx.clock_bias_m / 299792458.0, truth, tv);
                for (k = 0; k < 3; ++k) {
                    d += (pos[k] - truth[k]) * (pos[k] - truth[k]);
                }
                d = sqrt(d);
                a->worst_err_m = d > a->worst_err_m ? d : a->worst_err_m;
                a->fixes++;
            }
        } else {
            fail_msg("unexpected output frame %02x %02x", f.cls, f.id);
        }
    }
    assert_int_equal(p.rejected[FSW_UBX_REJ_CHECKSUM], 0);
    assert_int_equal(r.rejected[FSW_NMEA_REJ_CHECKSUM], 0);
}

static void test_app_loop_with_quantized_ephemerides(void **state)
{
    tn_world_t w;
    fsw_nav_config_t cfg;
    uint8_t f[2048];
    size_t n;
    int i, k;
    fsw_gps_time_t t0 = {TN_WEEK, TN_TOE - 60.0};
    answers_t a;
    (void)state;
    tn_world_init(&w, 1, 400e3, 1500.0, 0.05);
    fsw_nav_config_default(&cfg);
    assert_int_equal(fsw_app_init(&g_app, &cfg, 18), FSW_OK);
    g_out_len = 0;
    /* an ephemeris before any time is dropped and counted */
    assert_int_equal(fsw_ubx_mga_gps_eph_encode(&w.eph[0], f, sizeof f, &n), FSW_UBX_OK);
    put(f, n);
    feed_chunked();
    assert_int_equal(g_app.dropped[FSW_APP_DROP_NO_TIME], 1);
    /* cold start, time, ephemerides (garbage in between) */
    assert_int_equal(fsw_ubx_cfg_rst_encode(0xFFFFu, 2u, f, sizeof f, &n), FSW_UBX_OK);
    put(f, n);
    assert_int_equal(fsw_ubx_mga_ini_time_encode(t0, 10.0, f, sizeof f, &n), FSW_UBX_OK);
    put(f, n);
    for (i = 0; i < TN_NUM_SATS; ++i) {
        const uint8_t junk[5] = {0xB5, 0x00, 0x24, 0x62, 0xB5};
        assert_int_equal(fsw_ubx_mga_gps_eph_encode(&w.eph[i], f, sizeof f, &n), FSW_UBX_OK);
        put(f, n);
        put(junk, sizeof junk);
    }
    feed_chunked();
    assert_int_equal(g_app.msgs[FSW_UBX_MSG_MGA_GPS_EPH], TN_NUM_SATS);
    assert_int_equal(g_app.dropped[FSW_APP_DROP_EPH], 0);
    /* 45 epochs at 1 Hz: the hot mode (30 s of continuity) gives fixes from about epoch 30 */
    for (k = 0; k < 45; ++k) {
        fsw_epoch_t e;
        tn_epoch(&w, TN_TOE + (double)k, 5.0 * 3.14159265358979 / 180.0, 24, &e);
        assert_int_equal(fsw_ubx_rawx_encode(&e, NULL, 18, f, sizeof f, &n), FSW_UBX_OK);
        put(f, n);
        if (k % 7 == 3) {
            /* a corrupted copy: checksum reject, nothing answered */
            f[20] ^= 0x40u;
            put(f, n);
        }
    }
    feed_chunked();
    assert_int_equal(g_app.epochs_out, 45);
    assert_true(g_app.rx.rejected[FSW_UBX_REJ_CHECKSUM] >= 6u);
    parse_output(&w, &a);
    assert_int_equal(a.pvt, 45);
    assert_int_equal(a.sat, 45);
    assert_int_equal(a.fix, 45);
    assert_int_equal(a.gga, 45);
    assert_int_equal(a.rmc, 45);
    assert_int_equal(a.gsa, 45);
    assert_int_equal(a.gsv_sets[0], 45); /* one GPGSV set an epoch (24 channels: up to 6 sentences) */
    assert_int_equal(a.gsv_sets[1], 45); /* and one GLGSV set, "$GLGSV,1,1,00": this world is GPS only */
    assert_int_equal(a.gsv[1], 45);
    assert_true(a.gsv[0] > 45);
    assert_true(a.fixes >= 10);
    print_message("target app: %d fixes of 45 epochs, worst error %.3f m; %d NAV-SAT residuals, worst %.1f m; %d "
                  "GPGSV\n", a.fixes, a.worst_err_m, a.res, 0.1 * a.worst_res_dm, a.gsv[0]);
    /* noise-free pseudoranges: residuals are the ephemeris quantization (decimetres at most) */
    assert_true(a.res >= 4 * a.fixes);
    assert_true(a.worst_res_dm <= 10);
    /* noise-free pseudoranges; what remains is the ephemeris quantization (cm) and the 1e-7 deg / mm output grid */
    assert_true(a.worst_err_m < 1.0);
    assert_true(fabs(a.last_tow - (TN_TOE + 44.0)) < 1.0);

    /* a cold start forgets ephemerides: the next epoch has no fix */
    g_out_len = 0;
    assert_int_equal(fsw_ubx_cfg_rst_encode(0xFFFFu, 2u, f, sizeof f, &n), FSW_UBX_OK);
    put(f, n);
    {
        fsw_epoch_t e;
        tn_epoch(&w, TN_TOE + 50.0, 0.1, 24, &e);
        assert_int_equal(fsw_ubx_rawx_encode(&e, NULL, 18, f, sizeof f, &n), FSW_UBX_OK);
        put(f, n);
    }
    feed_chunked();
    parse_output(&w, &a);
    assert_int_equal(a.fix, 1);
    assert_int_equal(a.fixes, 0);
}

static void test_app_bad_frames_counted(void **state)
{
    fsw_nav_config_t cfg;
    uint8_t f[256], pl[64];
    size_t n;
    (void)state;
    fsw_nav_config_default(&cfg);
    assert_int_equal(fsw_app_init(&g_app, &cfg, 0), FSW_OK);
    g_out_len = 0;
    memset(pl, 0, sizeof pl);
    n = fsw_ubx_frame_write(f, sizeof f, 0x0B, 0x01, pl, 8); /* unknown class */
    fsw_app_feed(&g_app, f, n);
    pl[0] = 0x01;
    n = fsw_ubx_frame_write(f, sizeof f, FSW_UBX_CLS_MGA, FSW_UBX_ID_MGA_GPS, pl, 60); /* short EPH */
    fsw_app_feed(&g_app, f, n);
    n = fsw_ubx_frame_write(f, sizeof f, FSW_UBX_CLS_RXM, FSW_UBX_ID_RXM_RAWX, pl, 17); /* bad RAWX length */
    fsw_app_feed(&g_app, f, n);
    assert_int_equal(g_app.dropped[FSW_APP_DROP_UNKNOWN], 1);
    assert_int_equal(g_app.dropped[FSW_APP_DROP_NO_TIME], 1); /* no time yet: checked before decoding */
    assert_int_equal(g_app.dropped[FSW_APP_DROP_DECODE], 1);
    assert_int_equal(g_out_len, 0);
    /* a RAWX whose epoch goes backwards is still answered (status says why) */
    {
        fsw_epoch_t e;
        memset(&e, 0, sizeof e);
        e.week = 2300;
        e.tow_s = 100.0;
        assert_int_equal(fsw_ubx_rawx_encode(&e, NULL, 0, f, sizeof f, &n), FSW_UBX_OK);
        fsw_app_feed(&g_app, f, n);
        e.tow_s = 99.0;
        assert_int_equal(fsw_ubx_rawx_encode(&e, NULL, 0, f, sizeof f, &n), FSW_UBX_OK);
        fsw_app_feed(&g_app, f, n);
        assert_int_equal(g_app.epochs_out, 2);
        assert_int_equal(g_app.dropped[FSW_APP_DROP_EPOCH], 1);
    }
    /* a failing link is noticed */
    g_fail_writes = 1;
    {
        fsw_epoch_t e;
        memset(&e, 0, sizeof e);
        e.week = 2300;
        e.tow_s = 200.0;
        assert_int_equal(fsw_ubx_rawx_encode(&e, NULL, 0, f, sizeof f, &n), FSW_UBX_OK);
        fsw_app_feed(&g_app, f, n);
    }
    g_fail_writes = 0;
    assert_true(g_app.link_failed);
    assert_int_equal(fsw_app_run(&g_app), 1);
    assert_int_equal(fsw_app_init(NULL, &cfg, 0), FSW_E_NULL);
    assert_int_equal(fsw_app_init(&g_app, &cfg, 200), FSW_E_RANGE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_app_loop_with_quantized_ephemerides),
        cmocka_unit_test(test_app_bad_frames_counted),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

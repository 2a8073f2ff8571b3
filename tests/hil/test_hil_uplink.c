/* hil_stub's LCM -> UBX translation: the strongest-N truncation (an N-channel receiver), oversized and
 * undecodable messages counted, epochs registered in flight, a trial start as a cold start that forgets them; and
 * the bounds check that stands before the generated LCM decoders (every truncation, negative and inflated
 * counts refused; what it passes decodes). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "fsw_target/fsw_ubx.h"
#include "fsw_target/fsw_ubx_msg.h"
#include "hil_uplink.h"
#include "lcmtypes/sepnav_gnss_obs_t.h"
#include "lcmtypes/sepnav_wire_check.h"

static fsw_epoch_t epoch_with_cn0(const float *cn0, int n)
{
    fsw_epoch_t e;
    int i;
    memset(&e, 0, sizeof e);
    e.week = 2300;
    e.tow_s = 1000.0;
    e.num_obs = (int16_t)n;
    for (i = 0; i < n; ++i) {
        e.obs[i].system = FSW_SYS_GPS;
        e.obs[i].prn = (int16_t)(i + 1);
        e.obs[i].pseudorange_m = 2.0e7 + i;
        e.obs[i].cn0_dbhz = cn0[i];
    }
    return e;
}

static void test_keep_strongest_in_original_order(void **state)
{
    const float cn0[8] = {30.0f, 45.0f, 41.0f, 45.0f, 20.0f, 50.0f, 41.0f, 10.0f};
    fsw_epoch_t e = epoch_with_cn0(cn0, 8);
    (void)state;
    assert_int_equal(hil_keep_strongest(&e, 4), 4);
    assert_int_equal(e.num_obs, 4);
    /* 50 (prn 6), 45 (2), 45 (4), then the earlier of the two 41s (prn 3), in their original order */
    assert_int_equal(e.obs[0].prn, 2);
    assert_int_equal(e.obs[1].prn, 3);
    assert_int_equal(e.obs[2].prn, 4);
    assert_int_equal(e.obs[3].prn, 6);
    /* nothing to drop */
    assert_int_equal(hil_keep_strongest(&e, 4), 0);
    assert_int_equal(hil_keep_strongest(&e, 32), 0);
    assert_int_equal(e.num_obs, 4);
}

static void test_keep_strongest_never_keeps_more_than_n(void **state)
{
    /* NaN C/N0 ranks weakest: the epoch still holds exactly n (before, NaNs were never "weaker" and all kept) */
    const float cn0[6] = {NAN, 35.0f, NAN, 40.0f, 30.0f, NAN};
    fsw_epoch_t e = epoch_with_cn0(cn0, 6);
    uint32_t x = 7u;
    int trial;
    (void)state;
    assert_int_equal(hil_keep_strongest(&e, 2), 4);
    assert_int_equal(e.num_obs, 2);
    assert_int_equal(e.obs[0].prn, 2);
    assert_int_equal(e.obs[1].prn, 4);
    for (trial = 0; trial < 2000; ++trial) {
        float c[FSW_MAX_OBS];
        int n, keep, i, j, weaker_kept = 0;
        x = x * 1103515245u + 12345u;
        n = 1 + (int)((x >> 8) % FSW_MAX_OBS);
        keep = 1 + (int)((x >> 20) % 40u);
        for (i = 0; i < n; ++i) {
            x = x * 1103515245u + 12345u;
            c[i] = (x >> 28) == 0u ? NAN : (float)((x >> 16) % 30u) + 20.0f; /* many ties */
        }
        e = epoch_with_cn0(c, n);
        hil_keep_strongest(&e, keep);
        assert_int_equal(e.num_obs, n < keep ? n : keep);
        /* kept in original order, and no dropped observation stronger than a kept one */
        for (i = 1; i < e.num_obs; ++i) {
            assert_true(e.obs[i].prn > e.obs[i - 1].prn);
        }
        for (i = 0; i < n; ++i) {
            int kept = 0;
            for (j = 0; j < e.num_obs; ++j) {
                kept |= e.obs[j].prn == i + 1;
            }
            for (j = 0; !kept && j < e.num_obs; ++j) {
                const float k = e.obs[j].cn0_dbhz;
                weaker_kept += c[i] == c[i] && (k != k || k < c[i]);
            }
        }
        assert_int_equal(weaker_kept, 0);
    }
}

/* ---- the uplink over a real queue */

static uint8_t g_ring[1u << 16];
static hil_txq_t g_q;
static hil_pending_set_t g_pend;
static hil_counters_t g_c;
static hil_uplink_t g_up;

static int setup(void **state)
{
    (void)state;
    memset(&g_c, 0, sizeof g_c);
    hil_txq_init(&g_q, g_ring, sizeof g_ring, 1e9, 0);
    hil_pending_clear(&g_pend);
    hil_uplink_init(&g_up, 0, 12, &g_q, &g_pend, &g_c);
    return 0;
}

/* The frames queued so far, parsed: their kinds in order. */
static int queued_kinds(fsw_ubx_msg_kind_t *kinds, int cap)
{
    static uint8_t buf[4096];
    fsw_ubx_parser_t p;
    int n = 0;
    size_t i;
    fsw_ubx_parser_init(&p, buf, sizeof buf);
    for (i = 0; i < g_q.len; ++i) {
        fsw_ubx_frame_t f;
        if (fsw_ubx_parser_push(&p, g_ring[(g_q.head + i) % g_q.cap], &f) && n < cap) {
            kinds[n++] = fsw_ubx_classify(&f);
        }
    }
    return n;
}

static sepnav_gnss_measurements_t meas(sepnav_gnss_obs_t *obs, int n, int64_t epoch)
{
    sepnav_gnss_measurements_t m;
    int i;
    memset(&m, 0, sizeof m);
    m.utime = epoch < INT64_MAX / 1000000 ? 1000000 * epoch : INT64_MAX; /* the test sends epoch INT64_MAX too */
    m.trial = 3;
    m.epoch = epoch;
    m.week = 2300;
    m.tow_s = 100.0 + (double)epoch;
    m.num_obs = (int16_t)n;
    m.obs = obs;
    for (i = 0; i < n; ++i) {
        memset(&obs[i], 0, sizeof obs[i]);
        obs[i].system = SEPNAV_GNSS_OBS_T_SYSTEM_GPS;
        obs[i].prn = (int16_t)(1 + i % 32);
        obs[i].pseudorange_m = 2.1e7 + 10.0 * i;
        obs[i].cn0_dbhz = (float)(20 + i % 30);
    }
    return m;
}

static void test_epoch_truncated_registered_and_answered_by_trial(void **state)
{
    sepnav_gnss_obs_t obs[20];
    sepnav_gnss_measurements_t m = meas(obs, 20, 5);
    sepnav_trial_t t;
    fsw_ubx_msg_kind_t kinds[8];
    hil_pending_t *p;
    (void)state;
    hil_uplink_meas(&g_up, &m, 777u);
    assert_int_equal(g_c.epochs_sent, 1);
    assert_int_equal(g_c.epochs_truncated, 1);
    assert_int_equal(g_c.obs_truncated, 8);
    assert_int_equal(g_up.epoch.num_obs, 12);
    assert_int_equal(queued_kinds(kinds, 8), 1);
    assert_int_equal(kinds[0], FSW_UBX_MSG_RXM_RAWX);
    p = hil_pending_find(&g_pend, 2300, 105.0);
    assert_non_null(p);
    assert_int_equal(p->epoch, 5);
    assert_int_equal(p->trial, 3);
    assert_int_equal(p->utime, 5000000);
    assert_int_equal(p->t_queued_us, 777u);
    /* a trial start: cold start queued, epochs in flight forgotten */
    memset(&t, 0, sizeof t);
    t.event = SEPNAV_TRIAL_T_EVENT_START;
    hil_uplink_trial(&g_up, &t);
    assert_int_equal(g_c.trials, 1);
    assert_null(hil_pending_find(&g_pend, 2300, 105.0));
    assert_int_equal(queued_kinds(kinds, 8), 2);
    assert_int_equal(kinds[1], FSW_UBX_MSG_CFG_RST);
    t.event = SEPNAV_TRIAL_T_EVENT_END;
    hil_uplink_trial(&g_up, &t);
    assert_int_equal(g_c.trials, 1);
}

static void test_oversized_message_counted_and_still_answered(void **state)
{
    /* num_obs 10,000 (the 230 KB message of issue 17.8): the first FSW_MAX_OBS kept, the rest counted */
    sepnav_gnss_obs_t *obs = calloc(10000, sizeof *obs);
    sepnav_gnss_measurements_t m;
    (void)state;
    assert_non_null(obs);
    m = meas(obs, 10000, 1);
    hil_uplink_meas(&g_up, &m, 0u);
    assert_int_equal(g_c.lcm[HIL_LCM_MEAS].oversized, 1);
    assert_int_equal(g_c.obs_beyond_capacity, 10000 - FSW_MAX_OBS);
    assert_int_equal(g_c.epochs_sent, 1);
    assert_int_equal(g_up.epoch.num_obs, 12);
    free(obs);
}

static void test_unanswered_epochs_overwritten_are_counted(void **state)
{
    sepnav_gnss_obs_t obs[4];
    int64_t k;
    (void)state;
    for (k = 0; k < (int64_t)HIL_PENDING_MAX + 10; ++k) {
        sepnav_gnss_measurements_t m = meas(obs, 4, k);
        hil_uplink_meas(&g_up, &m, 0u);
    }
    assert_int_equal(g_c.epochs_sent, HIL_PENDING_MAX + 10u);
    assert_int_equal(g_c.epochs_overwritten, 10);
    assert_null(hil_pending_find(&g_pend, 2300, 100.0)); /* the oldest is gone */
    assert_non_null(hil_pending_find(&g_pend, 2300, 100.0 + (double)(HIL_PENDING_MAX + 9)));
}

static void test_epochs_never_received_are_counted(void **state)
{
    /* a message LCM dropped before hil_stub saw it (e.g. too large for the kernel's receive buffer) leaves a jump */
    sepnav_gnss_obs_t obs[4];
    const int64_t epochs[7] = {0, 1, 3, 7, 7, 6, INT64_MAX};
    sepnav_trial_t t;
    int k;
    (void)state;
    for (k = 0; k < 7; ++k) {
        sepnav_gnss_measurements_t m = meas(obs, 4, epochs[k]);
        hil_uplink_meas(&g_up, &m, 0u);
    }
    assert_int_equal(g_c.epoch_gaps, 3);
    assert_int_equal(g_c.epochs_skipped, 1u + 3u + (uint64_t)(INT64_MAX - 6 - 1));
    assert_int_equal(g_c.epochs_not_increasing, 2);
    /* a new trial starts its own count; another trial's epoch number is not a jump */
    memset(&t, 0, sizeof t);
    t.event = SEPNAV_TRIAL_T_EVENT_START;
    hil_uplink_trial(&g_up, &t);
    {
        sepnav_gnss_measurements_t m = meas(obs, 4, 0);
        hil_uplink_meas(&g_up, &m, 0u);
        m = meas(obs, 4, 1);
        m.trial = 4;
        hil_uplink_meas(&g_up, &m, 0u);
    }
    assert_int_equal(g_c.epoch_gaps, 3);
    assert_int_equal(g_c.epochs_not_increasing, 2);
}

static void test_gps_eph_time_first_then_encode_errors_counted(void **state)
{
    sepnav_gps_ephemeris_t g;
    fsw_ubx_msg_kind_t kinds[8];
    (void)state;
    memset(&g, 0, sizeof g);
    g.prn = 5;
    g.week = 2300;
    g.toe_s = 7200.0;
    g.toc_s = 7200.0;
    g.sqrt_a = 5153.7;
    g.e = 0.01;
    hil_uplink_gps_eph(&g_up, &g);
    hil_uplink_gps_eph(&g_up, &g);
    assert_int_equal(queued_kinds(kinds, 8), 3);
    assert_int_equal(kinds[0], FSW_UBX_MSG_MGA_INI_TIME_GNSS); /* once per trial, before the first ephemeris */
    assert_int_equal(kinds[1], FSW_UBX_MSG_MGA_GPS_EPH);
    assert_int_equal(kinds[2], FSW_UBX_MSG_MGA_GPS_EPH);
    assert_int_equal(g_c.gps_eph_sent, 2);
    assert_int_equal(g_c.time_sent, 1);
    g.toe_s = 7201.0; /* off the 16 s grid */
    hil_uplink_gps_eph(&g_up, &g);
    assert_int_equal(g_c.encode_errors, 1);
    assert_int_equal(g_c.gps_eph_sent, 2);
}

/* ---- Galileo and BeiDou (issue 16) */

static sepnav_kepler_ephemeris_t kep(int8_t system, int16_t prn)
{
    sepnav_kepler_ephemeris_t k;
    memset(&k, 0, sizeof k);
    k.system = system;
    k.prn = prn;
    k.nav_type = system == SEPNAV_GNSS_OBS_T_SYSTEM_GALILEO ? SEPNAV_KEPLER_EPHEMERIS_T_NAV_GAL_INAV
                                                            : SEPNAV_KEPLER_EPHEMERIS_T_NAV_BDS_D1;
    k.week = (int16_t)(system == SEPNAV_GNSS_OBS_T_SYSTEM_GALILEO ? 2300 - 1024 : 2300 - 1356);
    k.toe_s = system == SEPNAV_GNSS_OBS_T_SYSTEM_GALILEO ? 7200.0 : 7192.0; /* each system's grid */
    k.toc_s = k.toe_s;
    k.sqrt_a = 5440.6;
    k.e = 0.001;
    k.accuracy_m = 3.12;
    return k;
}

static void test_kep_eph_and_time_offsets(void **state)
{
    sepnav_kepler_ephemeris_t k;
    sepnav_system_time_offset_t o;
    sepnav_trial_t t;
    fsw_ubx_msg_kind_t kinds[16];
    (void)state;
    k = kep(SEPNAV_GNSS_OBS_T_SYSTEM_GALILEO, 11);
    hil_uplink_kep_eph(&g_up, &k, FSW_SYS_GALILEO);
    k = kep(SEPNAV_GNSS_OBS_T_SYSTEM_BEIDOU, 59); /* GEO: D2 */
    k.nav_type = SEPNAV_KEPLER_EPHEMERIS_T_NAV_BDS_D2;
    hil_uplink_kep_eph(&g_up, &k, FSW_SYS_BEIDOU);
    assert_int_equal(queued_kinds(kinds, 16), 3);
    assert_int_equal(kinds[0], FSW_UBX_MSG_MGA_INI_TIME_GNSS); /* the time first: it resolves GST / BDT weeks */
    assert_int_equal(kinds[1], FSW_UBX_MSG_MGA_GAL_EPH);
    assert_int_equal(kinds[2], FSW_UBX_MSG_MGA_BDS_EPH);
    assert_int_equal(g_c.gal_eph_sent, 1);
    assert_int_equal(g_c.bds_eph_sent, 1);
    assert_int_equal(g_c.time_sent, 1);
    /* a record of the other system on a channel is refused whole (the channel names the system) */
    hil_uplink_kep_eph(&g_up, &k, FSW_SYS_GALILEO);
    assert_int_equal(g_c.lcm[HIL_LCM_GAL_EPH].undecodable, 1);
    /* a BeiDou toe 14 s off GPS's grid is not on BDT's 8 s grid: no field carries it, counted */
    k = kep(SEPNAV_GNSS_OBS_T_SYSTEM_BEIDOU, 23);
    k.toe_s = k.toc_s = 7200.0 - 14.0;
    hil_uplink_kep_eph(&g_up, &k, FSW_SYS_BEIDOU);
    assert_int_equal(g_c.encode_errors, 1);
    assert_int_equal(g_c.bds_eph_sent, 1);
    /* Galileo's GGTO: once per value (a repeat is not sent again), BeiDou's counted: no UBX message carries it */
    memset(&o, 0, sizeof o);
    o.system = SEPNAV_GNSS_OBS_T_SYSTEM_GALILEO;
    o.week = 2300 - 1024;
    o.t_ref_s = 7000.0;
    o.a0_s = 12e-9;
    hil_uplink_time_offset(&g_up, &o);
    hil_uplink_time_offset(&g_up, &o);
    o.system = SEPNAV_GNSS_OBS_T_SYSTEM_BEIDOU;
    hil_uplink_time_offset(&g_up, &o);
    o.system = SEPNAV_GNSS_OBS_T_SYSTEM_GPS;
    hil_uplink_time_offset(&g_up, &o);
    assert_int_equal(g_c.ggto_sent, 1);
    assert_int_equal(g_c.bdt_offset_unsent, 1);
    assert_int_equal(g_c.lcm[HIL_LCM_TIME_OFFSET].undecodable, 1);
    assert_int_equal(queued_kinds(kinds, 16), 4);
    assert_int_equal(kinds[3], FSW_UBX_MSG_MGA_GAL_TIMEOFFSET);
    o.system = SEPNAV_GNSS_OBS_T_SYSTEM_GALILEO;
    o.a0_s = 2e-6; /* beyond A0G's field */
    hil_uplink_time_offset(&g_up, &o);
    assert_int_equal(g_c.encode_errors, 2);
    /* a new trial (a cold start: the target forgets it) sends the same GGTO again, after the time */
    memset(&t, 0, sizeof t);
    t.event = SEPNAV_TRIAL_T_EVENT_START;
    hil_uplink_trial(&g_up, &t);
    o.a0_s = 12e-9;
    hil_uplink_time_offset(&g_up, &o);
    assert_int_equal(g_c.ggto_sent, 2);
    assert_int_equal(queued_kinds(kinds, 16), 7);
    assert_int_equal(kinds[4], FSW_UBX_MSG_CFG_RST);
    assert_int_equal(kinds[5], FSW_UBX_MSG_MGA_INI_TIME_GNSS);
    assert_int_equal(kinds[6], FSW_UBX_MSG_MGA_GAL_TIMEOFFSET);
}

static void test_rawx_of_four_systems_counted(void **state)
{
    sepnav_gnss_obs_t obs[8];
    sepnav_gnss_measurements_t m = meas(obs, 8, 0);
    int i;
    (void)state;
    for (i = 0; i < 8; ++i) {
        obs[i].system = (int8_t)(1 + i % 4);
        obs[i].prn = (int16_t)(1 + i);
    }
    hil_uplink_meas(&g_up, &m, 0u);
    assert_int_equal(g_c.epochs_sent, 1);
    assert_int_equal(g_c.encode_errors, 0);
    for (i = 0; i < 4; ++i) {
        assert_int_equal(g_c.obs_sent[i], 2);
    }
    obs[3].prn = 64; /* BeiDou 64: no svId */
    hil_uplink_meas(&g_up, &m, 0u);
    assert_int_equal(g_c.encode_errors, 1);
    assert_int_equal(g_c.epochs_sent, 1);
}

/* ---- bounds of encoded messages */

static void test_wire_check_measurements(void **state)
{
    sepnav_gnss_obs_t obs[13];
    sepnav_gnss_measurements_t m = meas(obs, 13, 2), d;
    const int size = sepnav_gnss_measurements_t_encoded_size(&m);
    uint8_t *buf = malloc((size_t)size + 16u);
    int len;
    (void)state;
    assert_non_null(buf);
    len = sepnav_gnss_measurements_t_encode(buf, 0, size, &m);
    assert_int_equal(len, size);
    assert_int_equal(size, 8 + 32 + 13 * 24); /* fingerprint, header (num_obs at 38), 24 bytes an observation */
    assert_true(sepnav_wire_gnss_measurements_ok(buf, (uint32_t)len));
    memset(&d, 0, sizeof d);
    assert_int_equal(sepnav_gnss_measurements_t_decode(buf, 0, len, &d), len);
    assert_int_equal(d.num_obs, 13);
    sepnav_gnss_measurements_t_decode_cleanup(&d);
    for (int cut = 0; cut < len; ++cut) {
        assert_false(sepnav_wire_gnss_measurements_ok(buf, (uint32_t)cut));
    }
    assert_true(sepnav_wire_gnss_measurements_ok(buf, (uint32_t)len + 16u)); /* trailing bytes, as the decoder */
    buf[38] = 0x7F; /* num_obs 32525: more than the bytes carry */
    assert_false(sepnav_wire_gnss_measurements_ok(buf, (uint32_t)len));
    buf[38] = 0xFF; /* negative: the decoder would ask malloc for ~2^64 bytes */
    buf[39] = 0xFE;
    assert_false(sepnav_wire_gnss_measurements_ok(buf, (uint32_t)len));
    assert_false(sepnav_wire_gnss_measurements_ok(NULL, 100u));
    free(buf);
}

static void test_wire_check_trial(void **state)
{
    char name0[] = "alpha_k_rad", name1[] = "omega_rad_s", scen[] = "spin_sep3";
    char *names[2] = {name0, name1};
    double values[2] = {0.1, 0.2};
    sepnav_trial_t t, d;
    uint8_t buf[512];
    int len, cut;
    (void)state;
    memset(&t, 0, sizeof t);
    t.trial = 4;
    t.scenario = scen;
    t.num_params = 2;
    t.param_name = names;
    t.param_value = values;
    len = sepnav_trial_t_encode(buf, 0, (int)sizeof buf, &t);
    assert_true(len > 0);
    assert_true(sepnav_wire_trial_ok(buf, (uint32_t)len));
    memset(&d, 0, sizeof d);
    assert_int_equal(sepnav_trial_t_decode(buf, 0, len, &d), len);
    assert_string_equal(d.param_name[1], "omega_rad_s");
    sepnav_trial_t_decode_cleanup(&d);
    for (cut = 0; cut < len; ++cut) {
        assert_false(sepnav_wire_trial_ok(buf, (uint32_t)cut));
    }
    /* scenario length negative, then beyond the bytes, then without its NUL */
    buf[21] = 0xFF;
    assert_false(sepnav_wire_trial_ok(buf, (uint32_t)len));
    buf[21] = 0x00;
    buf[24] = 0x7F;
    assert_false(sepnav_wire_trial_ok(buf, (uint32_t)len));
    buf[24] = (uint8_t)sizeof scen;
    assert_true(sepnav_wire_trial_ok(buf, (uint32_t)len));
    buf[25 + sizeof scen - 1u] = 'x';
    assert_false(sepnav_wire_trial_ok(buf, (uint32_t)len));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_keep_strongest_in_original_order),
        cmocka_unit_test(test_keep_strongest_never_keeps_more_than_n),
        cmocka_unit_test_setup(test_epoch_truncated_registered_and_answered_by_trial, setup),
        cmocka_unit_test_setup(test_oversized_message_counted_and_still_answered, setup),
        cmocka_unit_test_setup(test_unanswered_epochs_overwritten_are_counted, setup),
        cmocka_unit_test_setup(test_epochs_never_received_are_counted, setup),
        cmocka_unit_test_setup(test_gps_eph_time_first_then_encode_errors_counted, setup),
        cmocka_unit_test_setup(test_kep_eph_and_time_offsets, setup),
        cmocka_unit_test_setup(test_rawx_of_four_systems_counted, setup),
        cmocka_unit_test(test_wire_check_measurements),
        cmocka_unit_test(test_wire_check_trial),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* One message must not poison the fsw node (issue 17 items 1, 2, 3, 8): each message found to end navigation is
 * sent between the epochs of a navigating trial, and the node must answer and fix the next sane epoch as it did
 * before; a genuine new trial must still cold-start. Then the property: a long random interleaving of valid epochs
 * and hostile messages, after which the node fixes again within the hot mode's 30 s plus a 5 s margin. The node runs
 * in-process on memq:// (the code the fsw_node process runs). Build with -DNH_BASELINE to run the scenarios against
 * a node without the counters this round added (how the failing-first runs were made). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "fsw_testgeo.h"
#include "lcmtypes/sepnav_channels.h"
#include "node_harness.h"

#define HOT_S 30
#define MARGIN_S 5 /* time_confirm_epochs - 1 refused epochs to re-anchor a forged time line, acquisition, rounding */

static nh_t H;

/* A trial navigating: epochs 0..39, the first fix at 30 s of continuous tracking, every one after it a fix. */
static int64_t navigating(void)
{
    nh_open(&H);
    nh_start_trial(&H, 7, 5000);
    int status = 0;
    for (int64_t k = 0; k < 40; ++k) {
        assert_true(nh_epoch(&H, k, &status));
        assert_int_equal(status, k < HOT_S ? FSW_E_NOT_FEASIBLE : FSW_OK);
    }
    return 40;
}

/* The next epochs from k on are all answered, each with a fix. */
static void still_fixing(int64_t k, int n)
{
    for (int64_t j = k; j < k + n; ++j) {
        int status = 0;
        if (!nh_epoch(&H, j, &status) || status != FSW_OK) {
            print_error("epoch %lld after the message: status %d (1: not answered)\n", (long long)j, status);
            fail();
        }
    }
}

static void test_node_epoch_counter_int64_max(void **state)
{
    (void)state;
    const int64_t k = navigating();
    sepnav_gnss_measurements_t m;
    sepnav_gnss_obs_t obs[FSW_MAX_OBS];
    nh_make_meas(&H, k, &m, obs);
    m.epoch = INT64_MAX;
    const long answers = H.answers;
    nh_publish_meas(&H, &m);
    assert_int_equal(H.answers, answers); /* never echoed */
    still_fixing(k, 20);
#ifndef NH_BASELINE
    assert_int_equal(H.node->stats.epoch_jumps, 1);
#endif
    nh_close(&H);
}

/* An epoch whose time is far ahead (tow + 1e5 s, or week 9999) is refused as a jump and answered as such; the
 * epoch after it, sane, fixes. Either as an extra message or in place of an epoch. */
static void far_ahead(int week_9999, int replaces)
{
    const int64_t k = navigating();
    sepnav_gnss_measurements_t m;
    sepnav_gnss_obs_t obs[FSW_MAX_OBS];
    nh_make_meas(&H, k, &m, obs);
    if (week_9999) {
        m.week = 9999;
    } else {
        m.tow_s += 1.0e5;
    }
    nh_publish_meas(&H, &m);
#ifndef NH_BASELINE
    assert_int_equal(H.last.epoch, k);
    assert_int_equal(H.last.status, FSW_E_TIME_JUMP);
    assert_int_equal(H.node->stats.time_refused, 1);
    assert_int_equal(H.node->nav.rejected[FSW_REJ_EPOCH_JUMP], 1);
#endif
    still_fixing(replaces ? k + 1 : k, 20);
    nh_close(&H);
}

static void test_node_tow_1e5_s_ahead(void **state)
{
    (void)state;
    far_ahead(0, 0);
    far_ahead(0, 1);
}

static void test_node_week_9999(void **state)
{
    (void)state;
    far_ahead(1, 0);
    far_ahead(1, 1);
}

static void test_node_measurement_of_another_trial(void **state)
{
    (void)state;
    const int64_t k = navigating();
    sepnav_gnss_measurements_t m;
    sepnav_gnss_obs_t obs[FSW_MAX_OBS];
    nh_make_meas(&H, k, &m, obs);
    m.trial = 99;
    const long answers = H.answers;
    nh_publish_meas(&H, &m);
    assert_int_equal(H.answers, answers);
    still_fixing(k, 20); /* no cold start: the assisted ephemerides are still there */
#ifndef NH_BASELINE
    assert_int_equal(H.node->stats.foreign_trial, 1);
    assert_int_equal(H.node->stats.trials, 1);
#endif
    nh_close(&H);
}

static void test_node_repeated_trial_start(void **state)
{
    (void)state;
    const int64_t k = navigating();
    sepnav_trial_t t;
    nh_trial_message(&H, SEPNAV_TRIAL_T_EVENT_START, &t);
    nh_publish_trial(&H, &t);
    nh_publish_trial(&H, &t);
    still_fixing(k, 20);
#ifndef NH_BASELINE
    assert_int_equal(H.node->stats.trial_repeats, 2);
    assert_int_equal(H.node->stats.trials, 1);
#endif
    nh_close(&H);
}

/* Trial messages of random content that decode (the structure is valid, the fields are anything): none of them
 * stops the current trial's navigation. */
static void test_node_random_trial_messages_that_decode(void **state)
{
    (void)state;
    int64_t k = navigating();
    tg_rng_t rng = {777};
    char scenario[40];
    char *names[4];
    char name_buf[4][12];
    double values[4];
    for (int i = 0; i < 60; ++i) {
        sepnav_trial_t t;
        memset(&t, 0, sizeof t);
        t.utime = (int64_t)(tg_uniform(&rng) * 1e12) - 100;
        t.trial = (int32_t)(tg_uniform(&rng) * 2000.0) - 20;
        t.event = (int8_t)(tg_uniform(&rng) < 0.7 ? SEPNAV_TRIAL_T_EVENT_START : (int)(tg_uniform(&rng) * 256.0) - 128);
        const int len = (int)(tg_uniform(&rng) * 39.0);
        for (int c = 0; c < len; ++c) scenario[c] = (char)(1 + (int)(tg_uniform(&rng) * 254.0));
        scenario[len] = '\0';
        t.scenario = scenario;
        t.seed = (int64_t)(tg_uniform(&rng) * 1e15);
        t.num_epochs = (int64_t)(tg_uniform(&rng) * 1e6) - 1000;
        t.num_params = (int16_t)(tg_uniform(&rng) * 4.0);
        for (int p = 0; p < t.num_params; ++p) {
            snprintf(name_buf[p], sizeof name_buf[p], "p%d", (int)(tg_uniform(&rng) * 1000.0));
            names[p] = name_buf[p];
            values[p] = tg_gauss(&rng) * 1e6;
        }
        t.param_name = names;
        t.param_value = values;
        nh_publish_trial(&H, &t);
        still_fixing(k++, 1);
    }
    still_fixing(k, 10);
    nh_close(&H);
}

/* A genuine new trial still cold-starts: no fix before 30 s of the new trial, the first at 30 s; a new run of the
 * same trial number after its end, too. */
static void test_node_genuine_new_trial_cold_starts(void **state)
{
    (void)state;
    for (int same_number = 0; same_number < 2; ++same_number) {
        navigating();
        nh_end_trial(&H);
        H.t0 += 3600.0; /* the new trial's world starts later */
        nh_start_trial(&H, same_number ? 7 : 8, 5000);
        for (int64_t k = 0; k <= HOT_S + 3; ++k) {
            int status = 0;
            assert_true(nh_epoch(&H, k, &status));
            assert_int_equal(status, k < HOT_S ? FSW_E_NOT_FEASIBLE : FSW_OK);
        }
#ifndef NH_BASELINE
        assert_int_equal(H.node->stats.trials, 2);
#endif
        nh_close(&H);
    }
}

/* Issue 17 item 2: an ephemeris of week 9999 (healthy, or flagged unhealthy) for a satellite in the fix is refused
 * and counted; the fixes after it are bit for bit those of a node that never saw it. */
static void test_node_ephemeris_of_week_9999(void **state)
{
    (void)state;
    double clean[20][3];
    const int64_t k = navigating();
    const int prn = (int)H.node->out.used_prn[0];
    for (int j = 0; j < 20; ++j) {
        int status = 0;
        assert_true(nh_epoch(&H, k + j, &status));
        memcpy(clean[j], H.last.pos, sizeof clean[j]);
    }
    nh_close(&H);
    for (int unhealthy = 0; unhealthy < 2; ++unhealthy) {
        navigating();
        for (int i = 0; i < TN_NUM_SATS; ++i) {
            if (H.world.eph[i].prn != prn) continue;
            fsw_gps_ephemeris_t e = H.world.eph[i];
            e.week = 9999;
            e.health = (int8_t)unhealthy;
            nh_publish_gps_eph(&H, &e);
        }
        for (int j = 0; j < 20; ++j) {
            int status = 0;
            assert_true(nh_epoch(&H, k + j, &status));
            assert_int_equal(status, FSW_OK);
            assert_memory_equal(clean[j], H.last.pos, sizeof clean[j]);
        }
#ifndef NH_BASELINE
        assert_int_equal(H.node->nav.rejected[FSW_REJ_EPH_TIME], 1);
        assert_int_equal(H.node->stats.eph_rejected, 1);
#endif
        nh_close(&H);
    }
}

/* Issue 17 item 3: a measurement whose num_obs promises more than it carries is counted and decodes nothing. */
static void test_node_truncated_measurement(void **state)
{
    (void)state;
    const int64_t k = navigating();
    sepnav_gnss_measurements_t m;
    sepnav_gnss_obs_t obs[FSW_MAX_OBS];
    nh_make_meas(&H, k, &m, obs);
    const int n = sepnav_gnss_measurements_t_encoded_size(&m);
    unsigned char *buf = malloc((size_t)n);
    assert_non_null(buf);
    assert_int_equal(sepnav_gnss_measurements_t_encode(buf, 0, n, &m), n);
    const long answers = H.answers;
    for (int cut = 1; cut < 3 * 24; ++cut) {
        nh_publish(&H, SEPNAV_CH_GNSS_MEAS, buf, (size_t)(n - cut)); /* the last observations cut short */
    }
    assert_int_equal(H.answers, answers);
#ifndef NH_BASELINE
    assert_int_equal(H.node->stats.truncated, 3 * 24 - 1);
#endif
    free(buf);
    still_fixing(k, 5);
    nh_close(&H);
}

/* Issue 17 item 8: a measurement of 10,000 observations (230 KB) is counted as oversized; its first FSW_MAX_OBS are
 * used (here the epoch's own, then unknown-system fillers) and it is answered with a fix. */
static void test_node_oversized_measurement(void **state)
{
    (void)state;
    const int64_t k = navigating();
    sepnav_gnss_measurements_t m;
    sepnav_gnss_obs_t obs[FSW_MAX_OBS];
    nh_make_meas(&H, k, &m, obs);
    sepnav_gnss_obs_t *big = calloc(10000, sizeof *big);
    assert_non_null(big);
    memcpy(big, obs, (size_t)m.num_obs * sizeof *big);
    for (int i = m.num_obs; i < 10000; ++i) {
        big[i].system = 7;
        big[i].prn = (int16_t)(i % 30000);
        big[i].pseudorange_m = 2.2e7;
        big[i].cn0_dbhz = 40.0f;
    }
    m.num_obs = 10000;
    m.obs = big;
    nh_publish_meas(&H, &m);
    free(big);
    assert_int_equal(H.last.epoch, k);
    assert_int_equal(H.last.status, FSW_OK);
#ifndef NH_BASELINE
    assert_int_equal(H.node->stats.oversized, 1);
    assert_true(H.node->stats.largest_message >= 230000u);
    assert_int_equal(H.node->stats.obs_dropped, 10000 - FSW_MAX_OBS);
#endif
    still_fixing(k + 1, 5);
    nh_close(&H);
}

/* ---- the property ---- */

static void random_bytes(tg_rng_t *r, unsigned char *b, size_t n)
{
    for (size_t i = 0; i < n; ++i) b[i] = (unsigned char)(tg_uniform(r) * 256.0);
}

/* One hostile message of a random kind, around epoch k of the world. */
static void hostile(tg_rng_t *r, int64_t k)
{
    sepnav_gnss_measurements_t m;
    sepnav_gnss_obs_t obs[FSW_MAX_OBS];
    nh_make_meas(&H, k, &m, obs);
    unsigned char bytes[600];
    const int kind = (int)(tg_uniform(r) * 12.0);
    switch (kind) {
    case 0: m.epoch = tg_uniform(r) < 0.5 ? INT64_MAX : -(int64_t)(tg_uniform(r) * 1e9) - 1; break;
    case 1: m.tow_s += (tg_uniform(r) < 0.5 ? 1.0 : -1.0) * tg_uniform(r) * 1e6; break;
    case 2: m.week = (int16_t)(tg_uniform(r) * 20000.0) - 1000; break;
    case 3: m.trial = (int32_t)(tg_uniform(r) * 1000.0) + 100000; break; /* never an announced trial below */
    case 4: /* a plausible time a little ahead, with garbage observations */
        m.tow_s += tg_uniform(r) * 500.0;
        for (int i = 0; i < m.num_obs; ++i) obs[i].pseudorange_m += tg_gauss(r) * 1e5;
        break;
    case 5: m.tow_s = tg_uniform(r) < 0.5 ? NAN : INFINITY; break;
    case 6: {
        sepnav_trial_t t;
        nh_trial_message(&H, SEPNAV_TRIAL_T_EVENT_START, &t);
        if (tg_uniform(r) < 0.5) t.trial = (int32_t)(tg_uniform(r) * 5000.0);
        nh_publish_trial(&H, &t);
        return;
    }
    case 7: { /* random bytes on a random channel */
        static const char *channels[] = {SEPNAV_CH_TRIAL, SEPNAV_CH_GNSS_MEAS, SEPNAV_CH_GPS_EPH, SEPNAV_CH_GLO_EPH};
        const size_t n = (size_t)(tg_uniform(r) * sizeof bytes);
        random_bytes(r, bytes, n);
        nh_publish(&H, channels[(int)(tg_uniform(r) * 4.0)], bytes, n);
        return;
    }
    case 8: { /* a measurement cut short, its num_obs promising more */
        const int n = sepnav_gnss_measurements_t_encoded_size(&m);
        unsigned char *b = malloc((size_t)n);
        assert_non_null(b);
        sepnav_gnss_measurements_t_encode(b, 0, n, &m);
        nh_publish(&H, SEPNAV_CH_GNSS_MEAS, b, (size_t)(n - 1 - (int)(tg_uniform(r) * 40.0)));
        free(b);
        return;
    }
    case 9: { /* an ephemeris of an absurd week */
        fsw_gps_ephemeris_t e = H.world.eph[(int)(tg_uniform(r) * TN_NUM_SATS)];
        e.week = (int16_t)(tg_uniform(r) < 0.5 ? 9999 : 1000);
        nh_publish_gps_eph(&H, &e);
        return;
    }
    case 10: { /* an end message of the current trial, or of another */
        sepnav_trial_t t;
        nh_trial_message(&H, SEPNAV_TRIAL_T_EVENT_END, &t);
        if (tg_uniform(r) < 0.5) t.trial = 12345;
        nh_publish_trial(&H, &t);
        return;
    }
    default: /* a measurement of the world's epoch repeated, or a late one */
        if (tg_uniform(r) < 0.5 && k > 0) nh_make_meas(&H, k - 1 - (int64_t)(tg_uniform(r) * 5.0), &m, obs);
        break;
    }
    nh_publish_meas(&H, &m);
}

/* For 1500 epochs, before each one, up to three hostile messages with probability 0.3; then only the world. The node
 * must never stop answering for long, and once the hostile messages stop it fixes within 30 s + 5 s. Several seeds. */
static void test_node_property_recovers_within_hot_plus_margin(void **state)
{
    (void)state;
    for (uint64_t seed = 1; seed <= 4; ++seed) {
        tg_rng_t r = {seed * 0x9e3779b97f4a7c15ull};
        nh_open(&H);
        nh_start_trial(&H, 7, 5000);
        int64_t k = 0;
        long fixes_during = 0;
        for (; k < 1500; ++k) {
            while (tg_uniform(&r) < 0.3) hostile(&r, k);
            int status = 0;
            if (nh_epoch(&H, k, &status) && status == FSW_OK) ++fixes_during;
        }
        int64_t first_fix = -1;
        for (int64_t j = 0; j <= HOT_S + MARGIN_S && first_fix < 0; ++j) {
            int status = 0;
            if (nh_epoch(&H, k + j, &status) && status == FSW_OK) first_fix = j;
        }
        print_message("seed %llu: %ld fixes in 1500 hostile epochs; first fix %lld s after the last hostile message\n",
                      (unsigned long long)seed, fixes_during, (long long)first_fix);
        if (first_fix < 0) {
#ifndef NH_BASELINE
            fsw_lcm_node_stats_json(&H.node->stats, stderr);
#endif
            print_error("no fix within %d s after the hostile messages stopped (trial %d, last status %d)\n",
                        HOT_S + MARGIN_S, (int)H.node->trial, (int)H.last.status);
            fail();
        }
        still_fixing(k + first_fix + 1, 30);
        nh_close(&H);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_node_epoch_counter_int64_max),
        cmocka_unit_test(test_node_tow_1e5_s_ahead),
        cmocka_unit_test(test_node_week_9999),
        cmocka_unit_test(test_node_measurement_of_another_trial),
        cmocka_unit_test(test_node_repeated_trial_start),
        cmocka_unit_test(test_node_random_trial_messages_that_decode),
        cmocka_unit_test(test_node_genuine_new_trial_cold_starts),
        cmocka_unit_test(test_node_ephemeris_of_week_9999),
        cmocka_unit_test(test_node_truncated_measurement),
        cmocka_unit_test(test_node_oversized_measurement),
        cmocka_unit_test(test_node_property_recovers_within_hot_plus_margin),
    };
    return cmocka_run_group_tests_name("fsw_node_hostile", tests, NULL, NULL);
}

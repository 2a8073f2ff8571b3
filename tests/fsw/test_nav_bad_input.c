/* Every bad-input class of issue 3: the bad item is rejected and counted by reason, the rest of the epoch goes on,
 * the state stays consistent, nothing crashes. Each test injects one class into an otherwise good epoch stream. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <math.h>
#include <cmocka.h>

#include "fsw/fsw_nav.h"
#include "fsw_testnav.h"

#define DEG (3.14159265358979323846 / 180.0)

static fsw_nav_state_t g_st;
static fsw_epoch_t g_ep;
static tn_world_t g_w;

static void start(void)
{
    tn_world_init(&g_w, 1, 200.0e3, 100.0, 0.0);
    fsw_nav_config_t cfg;
    fsw_nav_config_default(&cfg);
    assert_int_equal(fsw_nav_init(&g_st, &cfg), FSW_OK);
    for (int i = 0; i < TN_NUM_SATS; ++i) {
        assert_int_equal(fsw_nav_add_gps_ephemeris(&g_st, &g_w.eph[i]), FSW_OK);
    }
}

/* Runs 31 good epochs (to the first hot fix) with corrupt() applied to the last one. */
typedef void (*corrupt_fn)(fsw_epoch_t *e);

static fsw_nav_output_t run_with(corrupt_fn corrupt)
{
    start();
    fsw_nav_output_t out;
    static const fsw_epoch_t zero_epoch;
    for (int k = 0; k <= 30; ++k) {
        g_ep = zero_epoch; /* unused obs slots are zero, whatever an earlier test left there */
        tn_epoch(&g_w, TN_TOE + k, -5.0 * DEG, 9, &g_ep);
        if (k == 30) {
            corrupt(&g_ep);
        }
        assert_int_equal(fsw_nav_step(&g_st, &g_ep, &out), FSW_OK);
    }
    return out;
}

static void assert_fix_still_good(const fsw_nav_output_t *o, int n_used)
{
    double pos[3], vel[3];
    tn_receiver(&g_w, TN_TOE + 30, pos, vel);
    assert_int_equal(o->status, FSW_OK);
    assert_int_equal(o->num_used, n_used);
    const double d = sqrt((o->pos_ecef_m[0] - pos[0]) * (o->pos_ecef_m[0] - pos[0]) +
                          (o->pos_ecef_m[1] - pos[1]) * (o->pos_ecef_m[1] - pos[1]) +
                          (o->pos_ecef_m[2] - pos[2]) * (o->pos_ecef_m[2] - pos[2]));
    assert_true(d < 1e-3);
}

static void nan_pr(fsw_epoch_t *e) { e->obs[2].pseudorange_m = NAN; }
static void inf_doppler(fsw_epoch_t *e) { e->obs[2].doppler_hz = -INFINITY; }
static void nan_cn0(fsw_epoch_t *e) { e->obs[2].cn0_dbhz = NAN; }
static void pr_low(fsw_epoch_t *e) { e->obs[2].pseudorange_m = 1.0e6; }
static void pr_high(fsw_epoch_t *e) { e->obs[2].pseudorange_m = 4.0e7; }
static void cn0_high(fsw_epoch_t *e) { e->obs[2].cn0_dbhz = 99.0f; }
static void cn0_neg(fsw_epoch_t *e) { e->obs[2].cn0_dbhz = -5.0f; }
static void doppler_big(fsw_epoch_t *e) { e->obs[2].doppler_hz = 2.0e5; }
static void bad_system(fsw_epoch_t *e) { e->obs[2].system = 5; } /* after BeiDou (4): no system */
static void bad_prn(fsw_epoch_t *e) { e->obs[2].prn = 40; }
static void b1c_on_gps(fsw_epoch_t *e) { e->obs[2].signal = FSW_SIG_B1C; } /* the epoch is GPS: no B1C */
static void bad_signal(fsw_epoch_t *e) { e->obs[2].signal = 7; }

static void check_one_rejected(corrupt_fn f, fsw_reject_t reason)
{
    const fsw_nav_output_t o = run_with(f);
    assert_int_equal(o.rejected[reason], 1);
    assert_int_equal(g_st.rejected[reason], 1);
    /* The satellite's channel lost lock (its measurement is unusable this epoch), the other 8 still fix. */
    assert_fix_still_good(&o, 8);
    for (int k = 0; k < 3; ++k) {
        assert_true(isfinite(o.pos_ecef_m[k]) && isfinite(o.vel_ecef_m_s[k]));
    }
}

static void test_bad_obs_not_finite_rejected(void **state)
{
    (void)state;
    check_one_rejected(nan_pr, FSW_REJ_OBS_NOT_FINITE);
    check_one_rejected(inf_doppler, FSW_REJ_OBS_NOT_FINITE);
    check_one_rejected(nan_cn0, FSW_REJ_OBS_NOT_FINITE);
}

static void test_bad_obs_pseudorange_outside_physical_band_rejected(void **state)
{
    (void)state;
    check_one_rejected(pr_low, FSW_REJ_OBS_PSEUDORANGE);
    check_one_rejected(pr_high, FSW_REJ_OBS_PSEUDORANGE);
    /* The band covers a 2000 km receiver at the limb and a ground receiver at the zenith. */
    start();
    assert_true(g_st.pr_min_m < 26560e3 - 8378e3 - 1e5 && g_st.pr_min_m > 1.0e7);
    assert_true(g_st.pr_max_m > 25.8e6 + 5.4e6 && g_st.pr_max_m < 3.4e7);
}

static void test_bad_obs_cn0_and_doppler_out_of_range_rejected(void **state)
{
    (void)state;
    check_one_rejected(cn0_high, FSW_REJ_OBS_CN0);
    check_one_rejected(cn0_neg, FSW_REJ_OBS_CN0);
    check_one_rejected(doppler_big, FSW_REJ_OBS_DOPPLER);
}

static void test_bad_obs_unknown_system_or_prn_rejected(void **state)
{
    (void)state;
    check_one_rejected(bad_system, FSW_REJ_OBS_SYSTEM);
    check_one_rejected(bad_prn, FSW_REJ_OBS_PRN);
    /* A signal the system does not have: B1C is BeiDou's (fsw_signal_t). */
    check_one_rejected(b1c_on_gps, FSW_REJ_OBS_SYSTEM);
    check_one_rejected(bad_signal, FSW_REJ_OBS_SYSTEM);
}

static void dup(fsw_epoch_t *e)
{
    e->obs[e->num_obs] = e->obs[1];
    e->obs[e->num_obs].pseudorange_m += 50.0;
    e->num_obs++;
}

static void test_bad_obs_duplicate_satellite_rejects_every_copy(void **state)
{
    (void)state;
    const fsw_nav_output_t o = run_with(dup);
    assert_int_equal(o.rejected[FSW_REJ_OBS_DUPLICATE], 2);
    assert_fix_still_good(&o, 8);
}

static void too_many(fsw_epoch_t *e) { e->num_obs = FSW_MAX_OBS + 7; }
static void negative(fsw_epoch_t *e) { e->num_obs = -3; }

static void test_bad_epoch_obs_count_clamped_and_counted(void **state)
{
    (void)state;
    /* The slots past the 9 real observations are zero: system 0 (rejected as unknown system). */
    fsw_nav_output_t o = run_with(too_many);
    assert_int_equal(o.rejected[FSW_REJ_OBS_CAPACITY], 7);
    assert_int_equal(o.rejected[FSW_REJ_OBS_SYSTEM], FSW_MAX_OBS - 9);
    assert_fix_still_good(&o, 9);
    o = run_with(negative);
    assert_int_equal(o.rejected[FSW_REJ_OBS_CAPACITY], 1);
    assert_int_equal(o.status, FSW_E_NOT_FEASIBLE);
}

static void test_bad_epoch_time_backwards_or_invalid_leaves_state_unchanged(void **state)
{
    (void)state;
    start();
    fsw_nav_output_t out;
    for (int k = 0; k <= 30; ++k) {
        tn_epoch(&g_w, TN_TOE + k, -5.0 * DEG, 9, &g_ep);
        fsw_nav_step(&g_st, &g_ep, &out);
    }
    const fsw_nav_state_t before = g_st;
    /* Same time again, earlier time, NaN, negative and beyond-the-week tow, negative week. */
    tn_epoch(&g_w, TN_TOE + 30, -5.0 * DEG, 9, &g_ep);
    assert_int_equal(fsw_nav_step(&g_st, &g_ep, &out), FSW_E_TIME_BACKWARDS);
    assert_int_equal(out.status, FSW_E_TIME_BACKWARDS);
    tn_epoch(&g_w, TN_TOE + 10, -5.0 * DEG, 9, &g_ep);
    assert_int_equal(fsw_nav_step(&g_st, &g_ep, &out), FSW_E_TIME_BACKWARDS);
    assert_int_equal(out.num_channels, FSW_MAX_CHANNELS); /* channels still reported */
    const double bad_tow[] = {NAN, -1.0, 604800.0, INFINITY};
    for (int k = 0; k < 4; ++k) {
        g_ep.tow_s = bad_tow[k];
        assert_int_equal(fsw_nav_step(&g_st, &g_ep, &out), FSW_E_RANGE);
    }
    tn_epoch(&g_w, TN_TOE + 31, -5.0 * DEG, 9, &g_ep);
    g_ep.week = -1;
    assert_int_equal(fsw_nav_step(&g_st, &g_ep, &out), FSW_E_RANGE);
    assert_int_equal(g_st.rejected[FSW_REJ_EPOCH_BACKWARDS], 2);
    assert_int_equal(g_st.rejected[FSW_REJ_EPOCH_TIME], 5);
    /* Apart from the counters and the candidate time line (two refused epochs, not the three that re-anchor) the
     * state is what it was. */
    assert_int_equal(g_st.cand_count, 1); /* NaN and out-of-week times are no candidates; TOE+10 started a line */
    fsw_nav_state_t cmp = g_st;
    for (int r = 0; r < FSW_REJ_COUNT; ++r) {
        cmp.rejected[r] = before.rejected[r];
    }
    cmp.cand_count = before.cand_count;
    cmp.cand_dt_s = before.cand_dt_s;
    assert_memory_equal(&cmp, &before, sizeof cmp);
    /* And the next good epoch carries on with the fix. */
    tn_epoch(&g_w, TN_TOE + 31, -5.0 * DEG, 9, &g_ep);
    assert_int_equal(fsw_nav_step(&g_st, &g_ep, &out), FSW_OK);
    assert_int_equal(out.status, FSW_OK);
}

static void test_bad_ephemeris_rejected_and_counted(void **state)
{
    (void)state;
    start();
    fsw_gps_ephemeris_t e = g_w.eph[3];
    e.e = NAN;
    assert_int_equal(fsw_nav_add_gps_ephemeris(&g_st, &e), FSW_E_NOT_FINITE);
    e = g_w.eph[3];
    e.sqrt_a = 100.0;
    assert_int_equal(fsw_nav_add_gps_ephemeris(&g_st, &e), FSW_E_RANGE);
    e = g_w.eph[3];
    e.prn = 0;
    assert_int_equal(fsw_nav_add_gps_ephemeris(&g_st, &e), FSW_E_RANGE);
    assert_int_equal(g_st.rejected[FSW_REJ_EPH_NOT_FINITE], 1);
    assert_int_equal(g_st.rejected[FSW_REJ_EPH_RANGE], 2);
    /* Unhealthy: rejected and the stored ephemeris of that PRN dropped. */
    e = g_w.eph[3];
    e.health = 0x3f;
    assert_int_equal(fsw_nav_add_gps_ephemeris(&g_st, &e), FSW_E_EPH_UNHEALTHY);
    assert_int_equal(g_st.rejected[FSW_REJ_EPH_UNHEALTHY], 1);
    for (int i = 0; i < FSW_GPS_EPH_SLOTS; ++i) {
        assert_int_not_equal(g_st.gps[i].prn, e.prn);
    }
    fsw_glo_ephemeris_t g = {0};
    assert_int_equal(fsw_nav_add_glo_ephemeris(&g_st, &g), FSW_E_RANGE);
    g.slot = 3;
    g.pos_m[0] = 25.5e6;
    g.vel_m_s[1] = 3000.0;
    g.health = 1;
    assert_int_equal(fsw_nav_add_glo_ephemeris(&g_st, &g), FSW_E_EPH_UNHEALTHY);
    g.health = 0;
    g.tau_gps_s = NAN;
    assert_int_equal(fsw_nav_add_glo_ephemeris(&g_st, &g), FSW_E_NOT_FINITE);
    g.tau_gps_s = 0.0;
    assert_int_equal(fsw_nav_add_glo_ephemeris(&g_st, &g), FSW_OK);
    g.health = 1;
    assert_int_equal(fsw_nav_add_glo_ephemeris(&g_st, &g), FSW_E_EPH_UNHEALTHY);
    for (int i = 0; i < FSW_GLO_EPH_SLOTS; ++i) {
        assert_int_not_equal(g_st.glo[i].slot, 3);
    }
}

static void test_bad_stale_ephemeris_leaves_the_group(void **state)
{
    (void)state;
    start();
    /* Epochs 2 h 10 s after toe: beyond the 4 h fit interval, every satellite is stale, no group. */
    fsw_nav_output_t out;
    for (int k = 0; k <= 30; ++k) {
        tn_epoch(&g_w, TN_TOE + 7210.0 + k, -5.0 * DEG, 9, &g_ep);
        assert_int_equal(fsw_nav_step(&g_st, &g_ep, &out), FSW_OK);
    }
    assert_int_equal(out.status, FSW_E_NOT_FEASIBLE);
    assert_int_equal(out.group_size[FSW_MODE_HOT], 0);
    assert_int_equal(out.rejected[FSW_REJ_SAT_EPH_STALE], 9);
}

static void test_bad_arguments_and_configuration(void **state)
{
    (void)state;
    fsw_nav_config_t cfg;
    fsw_nav_output_t out;
    fsw_nav_config_default(&cfg);
    fsw_nav_config_default(NULL);
    assert_int_equal(fsw_nav_init(NULL, &cfg), FSW_E_NULL);
    assert_int_equal(fsw_nav_init(&g_st, NULL), FSW_E_NULL);
    assert_int_equal(fsw_nav_step(NULL, &g_ep, &out), FSW_E_NULL);
    assert_int_equal(fsw_nav_add_gps_ephemeris(NULL, &g_w.eph[0]), FSW_E_NULL);
    assert_int_equal(fsw_nav_add_glo_ephemeris(&g_st, NULL), FSW_E_NULL);
    /* Each bad configuration field is refused, and the refused state cannot be stepped. */
    fsw_nav_config_t bad[12];
    for (int k = 0; k < 12; ++k) {
        bad[k] = cfg;
    }
    bad[0].tracking.trk_cn0_dbhz = 40.0; /* above the acquisition threshold: no hysteresis */
    bad[1].tracking.acq_epochs = 0;
    bad[2].mode_threshold_s[1] = 10.0;   /* warm shorter than hot */
    bad[3].fix_mode = 3;
    bad[4].sigma0_m = 0.0;
    bad[5].lsq.max_iter = 0;
    bad[6].lsq.gdop_max = NAN;
    bad[7].use_gps = 0; /* no system at all */
    bad[7].use_glonass = 0;
    bad[7].use_galileo = 0;
    bad[7].use_beidou = 0;
    bad[8].cn0_max_dbhz = -1.0;
    bad[9].tracking.max_gap_s = 0.0;
    bad[10].glo_max_age_s = -5.0;
    bad[11].lsq.iono_alpha[2] = INFINITY;
    for (int k = 0; k < 12; ++k) {
        const fsw_status_t s = fsw_nav_init(&g_st, &bad[k]);
        assert_true(s == FSW_E_RANGE || s == FSW_E_NOT_FINITE);
        assert_int_equal(fsw_nav_step(&g_st, &g_ep, &out), FSW_E_RANGE);
        assert_int_equal(fsw_nav_add_gps_ephemeris(&g_st, &g_w.eph[0]), FSW_E_RANGE);
        assert_int_equal(fsw_nav_add_glo_ephemeris(&g_st, (const fsw_glo_ephemeris_t *)&out), FSW_E_RANGE);
    }
}

static void test_bad_disabled_system_rejected(void **state)
{
    (void)state;
    tn_world_init(&g_w, 1, 200.0e3, 0.0, 0.0);
    fsw_nav_config_t cfg;
    fsw_nav_config_default(&cfg);
    cfg.use_gps = 0;
    /* one system left on is enough (a Galileo-only receiver is a configuration) */
    cfg.use_glonass = 0;
    cfg.use_beidou = 0;
    assert_int_equal(fsw_nav_init(&g_st, &cfg), FSW_OK);
    tn_epoch(&g_w, TN_TOE, -5.0 * DEG, 9, &g_ep);
    fsw_nav_output_t out;
    assert_int_equal(fsw_nav_step(&g_st, &g_ep, &out), FSW_OK);
    assert_int_equal(out.rejected[FSW_REJ_OBS_SYSTEM], 9);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_obs_not_finite_rejected),
        cmocka_unit_test(test_bad_obs_pseudorange_outside_physical_band_rejected),
        cmocka_unit_test(test_bad_obs_cn0_and_doppler_out_of_range_rejected),
        cmocka_unit_test(test_bad_obs_unknown_system_or_prn_rejected),
        cmocka_unit_test(test_bad_obs_duplicate_satellite_rejects_every_copy),
        cmocka_unit_test(test_bad_epoch_obs_count_clamped_and_counted),
        cmocka_unit_test(test_bad_epoch_time_backwards_or_invalid_leaves_state_unchanged),
        cmocka_unit_test(test_bad_ephemeris_rejected_and_counted),
        cmocka_unit_test(test_bad_stale_ephemeris_leaves_the_group),
        cmocka_unit_test(test_bad_arguments_and_configuration),
        cmocka_unit_test(test_bad_disabled_system_rejected),
    };
    return cmocka_run_group_tests_name("fsw_nav_bad_input", tests, NULL, NULL);
}

/* fsw_nav_step end to end on the test-side GNSS world (fsw_testnav): cold start, fix accuracy on the ground and
 * in LEO, feasibility flags on schedule, the limited problem with the clock held, channel reports, determinism. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <string.h>
#include <math.h>
#include <cmocka.h>

#include "fsw/fsw_nav.h"
#include "fsw_testnav.h"

#define DEG (3.14159265358979323846 / 180.0)

static double dist(const double a[3], const double b[3])
{
    return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

static void load_ephemerides(fsw_nav_state_t *st, const tn_world_t *w)
{
    for (int i = 0; i < TN_NUM_SATS; ++i) {
        assert_int_equal(fsw_nav_add_gps_ephemeris(st, &w->eph[i]), FSW_OK);
    }
}

static fsw_nav_state_t g_st;   /* large objects outside the test's stack */
static fsw_nav_state_t g_st2;
static fsw_epoch_t g_ep;

static void run_cold_start(int leo, double height, double bias, double drift, int tropo)
{
    tn_world_t w;
    tn_world_init(&w, leo, height, bias, drift);
    fsw_nav_config_t cfg;
    fsw_nav_config_default(&cfg);
    cfg.lsq.tropo_enable = tropo;
    assert_int_equal(fsw_nav_init(&g_st, &cfg), FSW_OK);
    load_ephemerides(&g_st, &w);
    fsw_nav_output_t out;
    const double t0 = TN_TOE + 100.0;
    for (int k = 0; k <= 35; ++k) {
        const double T = t0 + k;
        tn_epoch(&w, T, leo ? -5.0 * DEG : 5.0 * DEG, 12, &g_ep);
        assert_true(g_ep.num_obs >= 5);
        assert_int_equal(fsw_nav_step(&g_st, &g_ep, &out), FSW_OK);
        if (k < 30) {
            /* not yet 30 s of continuous tracking: no group, no fix */
            assert_int_equal(out.status, FSW_E_NOT_FEASIBLE);
            assert_false(out.limited_feasible[FSW_MODE_HOT]);
            continue;
        }
        assert_int_equal(out.status, FSW_OK);
        assert_int_equal(out.problem, FSW_PROBLEM_FULL);
        assert_true(out.full_feasible[FSW_MODE_HOT] && out.limited_feasible[FSW_MODE_HOT]);
        assert_false(out.limited_feasible[FSW_MODE_WARM]);
        assert_int_equal(out.num_used, g_ep.num_obs);
        assert_int_equal(out.num_sats, out.num_used); /* the fix group as the solver saw it, none excluded */
        for (int j = 0; j < out.num_sats; ++j) {
            assert_int_equal(out.sats[j].prn, out.used_prn[j]);
            assert_true(out.sats[j].sigma_m > 0.0f && isfinite(out.sats[j].pr_m));
        }
        double pos[3], vel[3];
        tn_receiver(&w, T, pos, vel);
        assert_true(dist(out.pos_ecef_m, pos) < 1e-3);
        assert_true(fabs(out.clock_bias_m - (bias + drift * (T - TN_TOE))) < 1e-3);
        assert_true(out.vel_valid);
        assert_true(dist(out.vel_ecef_m_s, vel) < 1e-3);
        assert_true(fabs(out.clock_drift_m_s - drift) < 1e-3);
        assert_true(out.gdop > out.pdop && out.pdop > 0.0);
    }
}

static void test_nav_cold_start_fix_within_1mm_on_the_ground(void **state)
{
    (void)state;
    run_cold_start(0, 150.0, 12345.6, 0.8, 0); /* synthetic data carry no troposphere */
}

static void test_nav_cold_start_fix_within_1mm_at_200km_and_2000km(void **state)
{
    (void)state;
    run_cold_start(1, 200.0e3, -98765.4, -2.5, 1); /* troposphere on: no effect above 50 km */
    run_cold_start(1, 2000.0e3, 250.0, 0.0, 1);
}

static void test_nav_limited_problem_holds_the_clock_from_the_last_full_fix(void **state)
{
    (void)state;
    tn_world_t w;
    tn_world_init(&w, 1, 200.0e3, 5000.0, 1.5);
    fsw_nav_config_t cfg;
    fsw_nav_config_default(&cfg);
    assert_int_equal(fsw_nav_init(&g_st, &cfg), FSW_OK);
    load_ephemerides(&g_st, &w);
    fsw_nav_output_t out;
    const double t0 = TN_TOE + 200.0;
    /* 31 epochs with 6 satellites (full fix at 30 s), then only 3 of them for 10 s: limited problem. */
    for (int k = 0; k <= 40; ++k) {
        const double T = t0 + k;
        tn_epoch(&w, T, -5.0 * DEG, k <= 30 ? 6 : 3, &g_ep);
        assert_int_equal(fsw_nav_step(&g_st, &g_ep, &out), FSW_OK);
        if (k < 30) {
            continue;
        }
        double pos[3], vel[3];
        tn_receiver(&w, T, pos, vel);
        assert_int_equal(out.status, FSW_OK);
        if (k == 30) {
            assert_int_equal(out.problem, FSW_PROBLEM_FULL);
        } else {
            assert_int_equal(out.problem, FSW_PROBLEM_LIMITED);
            assert_true(out.limited_feasible[FSW_MODE_HOT]);
            assert_false(out.full_feasible[FSW_MODE_HOT]);
            assert_int_equal(out.num_used, 3);
            /* bias propagated with the drift of the full fix: exact for this linear clock */
            assert_true(fabs(out.clock_bias_m - (5000.0 + 1.5 * (T - TN_TOE))) < 1e-3);
            assert_true(dist(out.pos_ecef_m, pos) < 1e-2);
            assert_true(out.vel_valid);
            assert_true(dist(out.vel_ecef_m_s, vel) < 1e-2);
        }
    }
}

static void test_nav_limited_problem_before_any_full_fix_uses_the_prior(void **state)
{
    (void)state;
    tn_world_t w;
    tn_world_init(&w, 1, 200.0e3, -300.0, 0.0);
    fsw_nav_config_t cfg;
    fsw_nav_config_default(&cfg);
    cfg.clock_bias_prior_m = -300.0;
    cfg.clock_bias_sigma_m = 1.0; /* a synchronised clock: the default 1 ms would refuse the fix (test_accuracy) */
    assert_int_equal(fsw_nav_init(&g_st, &cfg), FSW_OK);
    load_ephemerides(&g_st, &w);
    fsw_nav_output_t out;
    for (int k = 0; k <= 30; ++k) {
        tn_epoch(&w, TN_TOE + k, -5.0 * DEG, 3, &g_ep);
        assert_int_equal(fsw_nav_step(&g_st, &g_ep, &out), FSW_OK);
    }
    double pos[3], vel[3];
    tn_receiver(&w, TN_TOE + 30, pos, vel);
    assert_int_equal(out.status, FSW_OK);
    assert_int_equal(out.problem, FSW_PROBLEM_LIMITED);
    assert_true(dist(out.pos_ecef_m, pos) < 1e-2);
}

static void test_nav_channel_report_and_counters(void **state)
{
    (void)state;
    tn_world_t w;
    tn_world_init(&w, 0, 0.0, 0.0, 0.0);
    fsw_nav_config_t cfg;
    fsw_nav_config_default(&cfg);
    cfg.lsq.tropo_enable = 0;
    assert_int_equal(fsw_nav_init(&g_st, &cfg), FSW_OK);
    /* Ephemeris for all but PRN of the first visible satellite. */
    tn_epoch(&w, TN_TOE, 5.0 * DEG, 12, &g_ep);
    const int missing = g_ep.obs[0].prn;
    for (int i = 0; i < TN_NUM_SATS; ++i) {
        if (w.eph[i].prn != missing) {
            fsw_nav_add_gps_ephemeris(&g_st, &w.eph[i]);
        }
    }
    fsw_nav_output_t out;
    for (int k = 0; k <= 30; ++k) {
        tn_epoch(&w, TN_TOE + k, 5.0 * DEG, 12, &g_ep);
        fsw_nav_step(&g_st, &g_ep, &out);
    }
    assert_int_equal(out.num_channels, FSW_MAX_CHANNELS);
    int tracking = 0;
    for (int c = 0; c < FSW_MAX_CHANNELS; ++c) {
        if (out.channels[c].state == FSW_CH_TRACKING) {
            ++tracking;
            assert_true(fabs(out.channels[c].lock_time_s - 30.0) < 1e-6);
            assert_true(out.channels[c].cn0_dbhz >= 40.0f);
        }
    }
    assert_int_equal(tracking, g_ep.num_obs);
    assert_int_equal(out.group_size[FSW_MODE_HOT], g_ep.num_obs - 1); /* the one without ephemeris is out */
    assert_int_equal(out.rejected[FSW_REJ_SAT_NO_EPH], 1);
    assert_int_equal(g_st.rejected[FSW_REJ_SAT_NO_EPH], 31);
    for (int j = 0; j < out.num_used; ++j) {
        assert_int_not_equal(out.used_prn[j], missing);
        assert_int_equal(out.used_system[j], FSW_SYS_GPS);
    }
}

/* "My receiver has N channels" (tracking.channels): 12 satellites offered to 5 configured channels. The 5 strongest
 * (C/N0, then PRN) get channels, every other channel stays idle, the report has 5 entries, and the full fix comes at
 * 30 s from those 5. */
static void test_nav_configured_channels_take_the_strongest(void **state)
{
    (void)state;
    tn_world_t w;
    tn_world_init(&w, 1, 200.0e3, 100.0, 0.0);
    fsw_nav_config_t cfg;
    fsw_nav_config_default(&cfg);
    assert_int_equal(cfg.tracking.channels, FSW_MAX_CHANNELS);
    cfg.tracking.channels = 5;
    assert_int_equal(fsw_nav_init(&g_st, &cfg), FSW_OK);
    load_ephemerides(&g_st, &w);
    fsw_nav_output_t out;
    for (int k = 0; k <= 30; ++k) {
        tn_epoch(&w, TN_TOE + 100.0 + k, -5.0 * DEG, 12, &g_ep);
        assert_int_equal(fsw_nav_step(&g_st, &g_ep, &out), FSW_OK);
    }
    assert_true(g_ep.num_obs > 5);
    assert_int_equal(out.num_channels, 5);
    for (int c = 5; c < FSW_MAX_CHANNELS; ++c) {
        assert_int_equal(g_st.ch[c].state, FSW_CH_IDLE);
    }
    /* the weakest tracked signal is at least as strong as every one left out */
    float weakest = 1e9f;
    for (int c = 0; c < 5; ++c) {
        assert_int_equal(out.channels[c].state, FSW_CH_TRACKING);
        weakest = out.channels[c].cn0_dbhz < weakest ? out.channels[c].cn0_dbhz : weakest;
    }
    int left_out = 0;
    for (int i = 0; i < g_ep.num_obs; ++i) {
        int tracked = 0;
        for (int c = 0; c < 5; ++c) {
            tracked |= out.channels[c].prn == g_ep.obs[i].prn;
        }
        if (!tracked) {
            ++left_out;
            assert_true(g_ep.obs[i].cn0_dbhz <= weakest);
        }
    }
    assert_int_equal(left_out, g_ep.num_obs - 5);
    assert_int_equal(out.status, FSW_OK);
    assert_int_equal(out.problem, FSW_PROBLEM_FULL);
    assert_int_equal(out.num_used, 5);
    assert_int_equal(out.group_size[FSW_MODE_HOT], 5);
}

static void test_nav_same_inputs_give_bit_identical_outputs(void **state)
{
    (void)state;
    tn_world_t w;
    tn_world_init(&w, 1, 400.0e3, 777.0, 0.3);
    fsw_nav_config_t cfg;
    fsw_nav_config_default(&cfg);
    assert_int_equal(fsw_nav_init(&g_st, &cfg), FSW_OK);
    assert_int_equal(fsw_nav_init(&g_st2, &cfg), FSW_OK);
    load_ephemerides(&g_st, &w);
    load_ephemerides(&g_st2, &w);
    fsw_nav_output_t a, b;
    for (int k = 0; k <= 40; ++k) {
        tn_epoch(&w, TN_TOE + 500 + k, -5.0 * DEG, 10, &g_ep);
        fsw_nav_step(&g_st, &g_ep, &a);
        fsw_nav_step(&g_st2, &g_ep, &b);
        assert_memory_equal(&a, &b, sizeof a);
    }
    assert_int_equal(a.status, FSW_OK);
    assert_memory_equal(&g_st, &g_st2, sizeof g_st);
}

/* The first fix has no prior position: it starts from Bancroft's closed form (fsw_lsq.c), so it converges as fast as
 * a fix started 1 s (7.8 km along the orbit, carried at the last velocity) from the truth; both need at most 3 steps
 * (5 from the Earth's centre before issue 15). */
static void test_nav_first_and_warm_fixes_converge_in_few_iterations(void **state)
{
    (void)state;
    tn_world_t w;
    tn_world_init(&w, 1, 200.0e3, 0.0, 0.0);
    fsw_nav_config_t cfg;
    fsw_nav_config_default(&cfg);
    assert_int_equal(fsw_nav_init(&g_st, &cfg), FSW_OK);
    load_ephemerides(&g_st, &w);
    fsw_nav_output_t out;
    int first = 0;
    for (int k = 0; k <= 32; ++k) {
        tn_epoch(&w, TN_TOE + k, -5.0 * DEG, 8, &g_ep);
        fsw_nav_step(&g_st, &g_ep, &out);
        if (k == 30) {
            first = out.iterations;
        }
    }
    assert_int_equal(out.status, FSW_OK);
    assert_true(first >= 1 && first <= 3);
    assert_true(out.iterations <= first);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_nav_cold_start_fix_within_1mm_on_the_ground),
        cmocka_unit_test(test_nav_cold_start_fix_within_1mm_at_200km_and_2000km),
        cmocka_unit_test(test_nav_limited_problem_holds_the_clock_from_the_last_full_fix),
        cmocka_unit_test(test_nav_limited_problem_before_any_full_fix_uses_the_prior),
        cmocka_unit_test(test_nav_channel_report_and_counters),
        cmocka_unit_test(test_nav_configured_channels_take_the_strongest),
        cmocka_unit_test(test_nav_same_inputs_give_bit_identical_outputs),
        cmocka_unit_test(test_nav_first_and_warm_fixes_converge_in_few_iterations),
    };
    return cmocka_run_group_tests_name("fsw_nav", tests, NULL, NULL);
}

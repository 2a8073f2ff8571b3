/* The littlefs-style hook of fsw_config.h: a copy of the module built with -DFSW_CONFIG_FILE='"fsw_user_config.h"'
 * takes its capacities and defaults from that header, leaves the others at fsw_config.h's values, and navigates
 * with them (the first fix after the header's 20 s hot threshold). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "fsw/fsw_nav.h"
#include "fsw_testnav.h"

#ifndef FSW_USER_CONFIG_H
#error "fsw_config.h did not include the FSW_CONFIG_FILE header"
#endif

static fsw_nav_state_t g_st;
static fsw_epoch_t g_ep;

static void test_user_config_header_sets_capacities_and_defaults(void **state)
{
    (void)state;
    assert_int_equal(FSW_MAX_CHANNELS, 8);
    assert_int_equal(FSW_MAX_OBS, 16);
    assert_int_equal(sizeof g_st.ch / sizeof g_st.ch[0], 8);
    assert_int_equal(sizeof g_ep.obs / sizeof g_ep.obs[0], 16);
    assert_int_equal(FSW_MAX_GPS_SATS, 32); /* not in the header: fsw_config.h's default */
    fsw_nav_config_t cfg;
    fsw_nav_config_default(&cfg);
    assert_true(cfg.mode_threshold_s[FSW_MODE_HOT] == 20.0);
    assert_true(cfg.mode_threshold_s[FSW_MODE_WARM] == 90.0);
    assert_true(cfg.max_time_jump_s == 120.0);
}

static void test_user_config_module_navigates_with_them(void **state)
{
    (void)state;
    tn_world_t w;
    tn_world_init(&w, 0, 100.0, 500.0, 0.1);
    fsw_nav_config_t cfg;
    fsw_nav_config_default(&cfg);
    cfg.lsq.tropo_enable = 0;
    assert_int_equal(fsw_nav_init(&g_st, &cfg), FSW_OK);
    for (int i = 0; i < TN_NUM_SATS; ++i) {
        assert_int_equal(fsw_nav_add_gps_ephemeris(&g_st, &w.eph[i]), FSW_OK);
    }
    fsw_nav_output_t out;
    int first_fix = -1;
    for (int k = 0; k <= 25 && first_fix < 0; ++k) {
        tn_epoch(&w, TN_TOE + 100.0 + k, 0.1, 8, &g_ep);
        assert_int_equal(fsw_nav_step(&g_st, &g_ep, &out), FSW_OK);
        if (out.status == FSW_OK) {
            first_fix = k;
        }
    }
    assert_int_equal(first_fix, 20);
    assert_int_equal(out.num_channels, 8);
}

/* Under the ground elevation mask a masked satellite's place in the fix goes to the next strongest: with 8 tracked
 * and FSW_MAX_FIX_SATS 5, every fix after the first uses min(5, satellites above the mask), all above it (before,
 * the 5 strongest were taken first and the mask then left fewer). */
static void test_masked_satellites_give_their_place_to_the_next(void **state)
{
    (void)state;
    const double deg = 3.14159265358979323846 / 180.0, mask = 15.0 * deg;
    tn_world_t w;
    tn_world_init(&w, 0, 100.0, 500.0, 0.1);
    fsw_nav_config_t cfg;
    fsw_nav_config_default(&cfg);
    cfg.lsq.tropo_enable = 0;
    cfg.elev_mask_rad = mask;
    assert_int_equal(fsw_nav_init(&g_st, &cfg), FSW_OK);
    for (int i = 0; i < TN_NUM_SATS; ++i) {
        assert_int_equal(fsw_nav_add_gps_ephemeris(&g_st, &w.eph[i]), FSW_OK);
    }
    fsw_nav_output_t out;
    int checked = 0, took_weaker = 0;
    for (int k = 0; k < 60; ++k) {
        const double T = TN_TOE + 100.0 + k;
        tn_epoch(&w, T, 2.0 * deg, 8, &g_ep);
        assert_int_equal(fsw_nav_step(&g_st, &g_ep, &out), FSW_OK);
        if (k <= 21 || out.status != FSW_OK) {
            continue; /* the first fix has no previous fix to take the mask from */
        }
        int above = 0, strongest_above = 0;
        for (int j = 0; j < g_ep.num_obs; ++j) {
            for (int i = 0; i < TN_NUM_SATS; ++i) {
                if (w.eph[i].prn == g_ep.obs[j].prn && tn_elevation(&w, i, T) > mask + 0.5 * deg) {
                    ++above;
                }
            }
        }
        for (int j = 0; j < out.num_used; ++j) {
            for (int i = 0; i < TN_NUM_SATS; ++i) {
                if (w.eph[i].prn == out.used_prn[j]) {
                    assert_true(tn_elevation(&w, i, T) > mask - 0.5 * deg); /* geodetic vs geocentric up */
                    strongest_above += 1;
                }
            }
        }
        assert_int_equal(strongest_above, out.num_used);
        assert_true(out.num_used >= (above < 5 ? above : 5));
        took_weaker += g_ep.num_obs > 5 && above >= 5;
        ++checked;
    }
    assert_true(checked >= 30);
    assert_true(took_weaker > 0); /* the case the rule is for did occur */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_user_config_header_sets_capacities_and_defaults),
        cmocka_unit_test(test_user_config_module_navigates_with_them),
        cmocka_unit_test(test_masked_satellites_give_their_place_to_the_next),
    };
    return cmocka_run_group_tests_name("fsw_user_config", tests, NULL, NULL);
}

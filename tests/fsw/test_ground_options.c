/* The ground receiver's options (issue 8): the Saastamoinen troposphere (standard-atmosphere values, gate,
 * clamps), Klobuchar "automatic by height" (applied on the ground, not in orbit), the elevation mask in
 * fsw_nav_step (applied from the last fix below the ground gate, never in orbit), and their configuration checks. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <math.h>
#include <cmocka.h>
#include "fsw/fsw_constants.h"
#include "fsw/fsw_lsq.h"
#include "fsw/fsw_nav.h"
#include "fsw_atmosphere.h"
#include "fsw_geodesy.h"
#include "fsw_testcase.h"
#include "fsw_testnav.h"

#define DEG (3.14159265358979323846 / 180.0)

static void test_saastamoinen_standard_atmosphere(void **state)
{
    (void)state;
    /* Sea level at 45 deg: hydrostatic zenith delay 0.0022768 * 1013.25 hPa = 2.3070 m; the wet part of the 70 %
     * humid standard atmosphere (FSW_TROPO_REL_HUMIDITY; e = 11.9 hPa at 288.15 K) adds about 0.12 m. */
    const double z = fsw_tropo_saastamoinen_m(45.0 * DEG, 0.0, 90.0 * DEG, 50e3);
    assert_true(z > 2.307 + 0.10 && z < 2.307 + 0.14);
    /* The standard atmosphere's value at GEONET 0759 (35.16 deg, 68.38 m, el 30 deg), from the published formulas with
     * the humidity held at 70 % at every height (RTKLIB's tropmodel; with its 273.16 K it is 0.14 mm more): 4.815200 m.
     * The exp(-6.396e-4 h) humidity decay SepNav used before gives 4.805171 m. */
    assert_true(fabs(fsw_tropo_saastamoinen_m(35.16 * DEG, 68.38, 30.0 * DEG, 50e3) - 4.815200) < 2e-6);
    /* 1 / sin el mapping */
    assert_true(fabs(fsw_tropo_saastamoinen_m(45.0 * DEG, 0.0, 30.0 * DEG, 50e3) - 2.0 * z) < 1e-9);
    /* the hydrostatic part depends on latitude through the gravity term: slightly larger at the poles */
    assert_true(fsw_tropo_saastamoinen_m(90.0 * DEG, 0.0, 90.0 * DEG, 50e3) <
                fsw_tropo_saastamoinen_m(0.0, 0.0, 90.0 * DEG, 50e3));
    /* decreasing with height; 2 km of standard atmosphere holds ~22 % of the pressure */
    double prev = z;
    for (double h = 500.0; h < 44e3; h += 500.0) {
        const double d = fsw_tropo_saastamoinen_m(45.0 * DEG, h, 90.0 * DEG, 50e3);
        assert_true(d < prev && d > 0.0);
        prev = d;
    }
    const double z2 = fsw_tropo_saastamoinen_m(45.0 * DEG, 2000.0, 90.0 * DEG, 50e3);
    assert_true(z2 > 0.74 * z && z2 < 0.82 * z);
    /* gate, no pressure left above 44.3 km, clamps: never NaN or negative */
    assert_true(fsw_tropo_saastamoinen_m(45.0 * DEG, 50e3, 90.0 * DEG, 50e3) == 0.0);
    assert_true(fsw_tropo_saastamoinen_m(45.0 * DEG, 45e3, 90.0 * DEG, 1e7) == 0.0);
    assert_true(fsw_tropo_saastamoinen_m(45.0 * DEG, 300e3, 0.1, 1e7) == 0.0);
    assert_true(fsw_tropo_saastamoinen_m(45.0 * DEG, -200.0, 90.0 * DEG, 50e3) == z);
    const double horizon = fsw_tropo_saastamoinen_m(45.0 * DEG, 0.0, -10.0 * DEG, 50e3);
    assert_true(horizon == fsw_tropo_saastamoinen_m(45.0 * DEG, 0.0, 3.0 * DEG, 50e3));
    assert_true(horizon > 40.0 && horizon < 50.0);
}

/* Synthetic geometry at a site with the delays of the models added (evaluated at the truth). */
static void make_case(double height_m, int add_tropo, int add_iono, const double alpha[4], const double beta[4],
                      fsw_lsq_sat_t sats[8], tc_truth_t *t)
{
    tg_rng_t rng = {23};
    t->bias_m = 777.0;
    tg_geodetic_to_ecef(52.0 * DEG, 13.0 * DEG, height_m, t->rx);
    tg_sat_t geo[TC_MAX];
    tc_random_geometry(t, 8, 0, 10.0, 85.0, &rng, geo);
    tc_fill(t, geo, 8, 3.0, sats);
    double la, lo, h, e[3], n[3], u[3];
    fsw_ecef_to_geodetic(t->rx, &la, &lo, &h);
    fsw_enu_axes(la, lo, e, n, u);
    for (int i = 0; i < 8; ++i) {
        const double los[3] = {sats[i].pos_m[0] - t->rx[0], sats[i].pos_m[1] - t->rx[1], sats[i].pos_m[2] - t->rx[2]};
        double az, el;
        fsw_az_el(e, n, u, los, &az, &el);
        sats[i].iono_scale = 1.0f;
        if (add_tropo) {
            sats[i].pr_m += fsw_tropo_saastamoinen_m(la, h, el, 50e3);
        }
        if (add_iono) {
            sats[i].pr_m += fsw_klobuchar_m(la, lo, az, el, 50000.0, alpha, beta);
        }
    }
}

static void test_lsq_saastamoinen_and_automatic_klobuchar(void **state)
{
    (void)state;
    const double alpha[4] = {1.1e-8, 1.5e-8, -6.0e-8, -6.0e-8}, beta[4] = {90112.0, 0.0, -196608.0, -65536.0};
    fsw_lsq_options_t opt;
    fsw_lsq_options_default(&opt);
    opt.tropo_model = FSW_TROPO_SAASTAMOINEN;
    opt.iono_enable = 2;
    for (int k = 0; k < 4; ++k) {
        opt.iono_alpha[k] = alpha[k];
        opt.iono_beta[k] = beta[k];
    }
    fsw_lsq_prior_t pr;
    fsw_lsq_prior_default(&pr);
    pr.tow_s = 50000.0;
    fsw_lsq_result_t res;
    fsw_lsq_sat_t sats[8];
    tc_truth_t t = {{0}, {0}, 0.0, 0, 0};
    /* on the ground both models are applied */
    make_case(300.0, 1, 1, alpha, beta, sats, &t);
    assert_int_equal(fsw_lsq_position(sats, 8, &opt, &pr, &res), FSW_OK);
    assert_true(tc_dist(res.pos_m, t.rx) < 2e-3);
    opt.tropo_model = FSW_TROPO_SIMPLE; /* the other model leaves decimetres */
    assert_int_equal(fsw_lsq_position(sats, 8, &opt, &pr, &res), FSW_OK);
    assert_true(tc_dist(res.pos_m, t.rx) > 0.02);
    /* at 200 km neither delay exists and the automatic ionosphere stays off; forcing it on biases the fix */
    opt.tropo_model = FSW_TROPO_SAASTAMOINEN;
    make_case(200e3, 0, 0, alpha, beta, sats, &t);
    assert_int_equal(fsw_lsq_position(sats, 8, &opt, &pr, &res), FSW_OK);
    assert_true(tc_dist(res.pos_m, t.rx) < 2e-3);
    opt.iono_enable = 1;
    assert_int_equal(fsw_lsq_position(sats, 8, &opt, &pr, &res), FSW_OK);
    assert_true(tc_dist(res.pos_m, t.rx) > 1.0);
}

static fsw_nav_state_t g_st;
static fsw_epoch_t g_ep;

/* Runs 40 epochs at 1 Hz; returns the output of the last, and the number of epochs whose fix left satellites out. */
static int run_mask(int leo, double mask_deg, fsw_nav_output_t *out, const tn_world_t *w)
{
    fsw_nav_config_t cfg;
    fsw_nav_config_default(&cfg);
    cfg.lsq.tropo_enable = 0; /* the test world has no atmosphere */
    cfg.elev_mask_rad = mask_deg * DEG;
    assert_int_equal(fsw_nav_init(&g_st, &cfg), FSW_OK);
    for (int i = 0; i < TN_NUM_SATS; ++i) {
        assert_int_equal(fsw_nav_add_gps_ephemeris(&g_st, &w->eph[i]), FSW_OK);
    }
    int masked = 0;
    for (int k = 0; k < 40; ++k) {
        const double T = TN_TOE + 100.0 + k;
        tn_epoch(w, T, leo ? -5.0 * DEG : 2.0 * DEG, 12, &g_ep);
        assert_int_equal(fsw_nav_step(&g_st, &g_ep, out), FSW_OK);
        if (k == 30) {
            /* first fix: no previous fix, so no mask yet */
            assert_int_equal(out->num_used, g_ep.num_obs);
        }
        if (k > 30 && out->status == FSW_OK) {
            for (int j = 0; j < out->num_used; ++j) {
                for (int i = 0; i < TN_NUM_SATS; ++i) {
                    if (w->eph[i].prn == out->used_prn[j]) {
                        /* geodetic vs the helper's geocentric up: a few tenths of a degree */
                        assert_true(leo || tn_elevation(w, i, T) > (mask_deg - 0.5) * DEG);
                    }
                }
            }
            if (out->num_used < g_ep.num_obs) {
                ++masked;
            }
        }
    }
    return masked;
}

static void test_elevation_mask_on_the_ground_only(void **state)
{
    (void)state;
    tn_world_t w;
    fsw_nav_output_t out;
    tn_world_init(&w, 0, 150.0, 1000.0, 0.3);
    assert_int_equal(run_mask(0, 0.0, &out, &w), 0); /* off: every satellite above 2 deg is used */
    const int masked = run_mask(0, 15.0, &out, &w);
    assert_int_equal(masked, 9); /* every fix after the first */
    assert_int_equal(out.status, FSW_OK);
    /* a mask that leaves fewer than three satellites: refused cleanly */
    (void)run_mask(0, 80.0, &out, &w);
    assert_int_equal(out.status, FSW_E_TOO_FEW_SATS);
    /* in orbit the mask never applies */
    tn_world_t leo;
    tn_world_init(&leo, 1, 200e3, 1000.0, 0.3);
    assert_int_equal(run_mask(1, 15.0, &out, &leo), 0);
    assert_int_equal(out.status, FSW_OK);
}

static void test_configuration_checks(void **state)
{
    (void)state;
    fsw_nav_config_t cfg;
    fsw_nav_config_default(&cfg);
    assert_int_equal(cfg.lsq.tropo_model, FSW_TROPO_SIMPLE);
    assert_true(cfg.elev_mask_rad == 0.0);
    cfg.lsq.iono_enable = 2;
    cfg.lsq.tropo_model = FSW_TROPO_SAASTAMOINEN;
    cfg.elev_mask_rad = 10.0 * DEG;
    assert_int_equal(fsw_nav_init(&g_st, &cfg), FSW_OK);
    cfg.lsq.iono_enable = 3;
    assert_int_equal(fsw_nav_init(&g_st, &cfg), FSW_E_RANGE);
    cfg.lsq.iono_enable = -1;
    assert_int_equal(fsw_nav_init(&g_st, &cfg), FSW_E_RANGE);
    cfg.lsq.iono_enable = 0;
    cfg.lsq.tropo_model = 2;
    assert_int_equal(fsw_nav_init(&g_st, &cfg), FSW_E_RANGE);
    cfg.lsq.tropo_model = FSW_TROPO_SIMPLE;
    cfg.elev_mask_rad = -0.1;
    assert_int_equal(fsw_nav_init(&g_st, &cfg), FSW_E_RANGE);
    cfg.elev_mask_rad = 90.0 * DEG;
    assert_int_equal(fsw_nav_init(&g_st, &cfg), FSW_E_RANGE);
    cfg.elev_mask_rad = NAN;
    assert_int_equal(fsw_nav_init(&g_st, &cfg), FSW_E_NOT_FINITE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_saastamoinen_standard_atmosphere),
        cmocka_unit_test(test_lsq_saastamoinen_and_automatic_klobuchar),
        cmocka_unit_test(test_elevation_mask_on_the_ground_only),
        cmocka_unit_test(test_configuration_checks),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

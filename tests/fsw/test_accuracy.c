/* The fix's accuracy (issue 18): the covariance fsw_lsq_position reports against a brute-force one (the solver's
 * own numerical Jacobian with respect to every pseudorange and the held clock, times the measurement variances
 * this file computes independently) for the full problem, the limited problem with an uncertain clock and the
 * ground elevation weighting; a Monte Carlo check that the stated 1/2/3-sigma 3-D bounds hold about 20/74/97 %;
 * and in fsw_nav_step the held clock's uncertainty growing with the time since the last full fix, and the refusal
 * of a limited fix worse than the configured bound (FSW_E_ACCURACY, its own reject counter). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <math.h>
#include <cmocka.h>

#include "fsw/fsw_lsq.h"
#include "fsw/fsw_nav.h"
#include "fsw_testcase.h"
#include "fsw_testnav.h"

#define DEG (3.14159265358979323846 / 180.0)

/* Local east, north, up unit vectors at geodetic latitude/longitude (closed form, test side). */
static void enu_axes(double lat, double lon, double ax[3][3])
{
    ax[0][0] = -sin(lon);
    ax[0][1] = cos(lon);
    ax[0][2] = 0.0;
    ax[1][0] = -sin(lat) * cos(lon);
    ax[1][1] = -sin(lat) * sin(lon);
    ax[1][2] = cos(lat);
    ax[2][0] = cos(lat) * cos(lon);
    ax[2][1] = cos(lat) * sin(lon);
    ax[2][2] = sin(lat);
}

/* Packed upper triangle (ee, en, eu, nn, nu, uu) of A P A^T for a full 3 x 3 ECEF covariance p. */
static void to_enu(const double p[3][3], const double ax[3][3], double out[6])
{
    int k = 0;
    for (int i = 0; i < 3; ++i) {
        for (int j = i; j < 3; ++j) {
            double s = 0.0;
            for (int a = 0; a < 3; ++a) {
                for (int b = 0; b < 3; ++b) {
                    s += ax[i][a] * p[a][b] * ax[j][b];
                }
            }
            out[k++] = s;
        }
    }
}

/* Brute force: J = d pos / d pr_i (central differences of 50 m through the whole solver, tolerance 1e-6 m), and for the
 * limited problem d pos / d b0; P = J diag(var) J^T + sigma_b^2 j_b j_b^T, compared entry by entry in ENU. */
static void check_against_numerical(fsw_lsq_sat_t *sats, int n, const double var[], const fsw_lsq_options_t *opt,
                                    fsw_lsq_prior_t *pr, double lat, double lon)
{
    fsw_lsq_result_t res, rp, rm;
    assert_int_equal(opt->chi2_enable, 0); /* a 50 m step must move the fix, not trip the exclusion */
    assert_int_equal(fsw_lsq_position(sats, n, opt, pr, &res), FSW_OK);
    double p[3][3] = {{0.0}};
    const double d = 50.0;
    for (int i = 0; i <= n; ++i) {
        double j[3];
        if (i < n) {
            sats[i].pr_m += d;
            assert_int_equal(fsw_lsq_position(sats, n, opt, pr, &rp), FSW_OK);
            sats[i].pr_m -= 2.0 * d;
            assert_int_equal(fsw_lsq_position(sats, n, opt, pr, &rm), FSW_OK);
            sats[i].pr_m += d;
        } else {
            if (pr->estimate_clock) {
                break;
            }
            pr->clock_bias_m += d;
            assert_int_equal(fsw_lsq_position(sats, n, opt, pr, &rp), FSW_OK);
            pr->clock_bias_m -= 2.0 * d;
            assert_int_equal(fsw_lsq_position(sats, n, opt, pr, &rm), FSW_OK);
            pr->clock_bias_m += d;
        }
        for (int a = 0; a < 3; ++a) {
            j[a] = (rp.pos_m[a] - rm.pos_m[a]) / (2.0 * d);
        }
        const double v = (i < n) ? var[i] : pr->clock_sigma_m * pr->clock_sigma_m;
        for (int a = 0; a < 3; ++a) {
            for (int b = 0; b < 3; ++b) {
                p[a][b] += j[a] * v * j[b];
            }
        }
    }
    double ax[3][3], enu[6];
    enu_axes(lat, lon, ax);
    to_enu(p, ax, enu);
    const double scale = enu[0] + enu[3] + enu[5];
    /* 2e-5: the solver's Jacobian leaves out the Sagnac rotation's own dependence on x (we |s| / c ~ 6e-6 of a
     * line of sight), which the numerical one includes; any modelling error (a weight, the clock share, an axis)
     * is orders of magnitude larger. */
    for (int k = 0; k < 6; ++k) {
        if (!(fabs(res.pos_cov_enu_m2[k] - enu[k]) < 2e-5 * scale)) {
            print_error("cov[%d] %.9g, numerical %.9g\n", k, res.pos_cov_enu_m2[k], enu[k]);
        }
        assert_true(fabs(res.pos_cov_enu_m2[k] - enu[k]) < 2e-5 * scale);
    }
    assert_true(fabs(res.h_acc_m - sqrt(enu[0] + enu[3])) < 2e-5 * sqrt(scale));
    assert_true(fabs(res.v_acc_m - sqrt(enu[5])) < 2e-5 * sqrt(scale));
    assert_true(fabs(res.acc_3d_m - sqrt(scale)) < 2e-5 * sqrt(scale));
}

static void sats_with_sigmas(double lat_deg, double lon_deg, double h, int n, int n_glo, double el_min_deg,
                             double el_max_deg, unsigned seed, tc_truth_t *t, fsw_lsq_sat_t *sats, double var[])
{
    tg_rng_t rng = {seed};
    tg_sat_t geo[TC_MAX];
    assert_true(n <= TC_MAX);
    t->vr[0] = t->vr[1] = t->vr[2] = 0.0;
    t->bias_m = 1234.5;
    t->drift_m_s = 0.0;
    t->isb_m = 0.0;
    tg_geodetic_to_ecef(lat_deg * DEG, lon_deg * DEG, h, t->rx);
    tc_random_geometry(t, n, n_glo, el_min_deg, el_max_deg, &rng, geo);
    tc_fill(t, geo, n, 1.0, sats);
    for (int i = 0; i < n; ++i) {
        sats[i].sigma_m = (float)(0.5 + 6.0 * tg_uniform(&rng)); /* unequal weights: W matters */
        var[i] = (double)sats[i].sigma_m * (double)sats[i].sigma_m;
    }
}

static void test_accuracy_full_problem_covariance_is_the_numerical_one(void **state)
{
    (void)state;
    const double heights[] = {200.0e3, 2000.0e3};
    for (int k = 0; k < 2; ++k) {
        tc_truth_t t;
        fsw_lsq_sat_t sats[TC_MAX];
        double var[TC_MAX];
        sats_with_sigmas(48.0, -20.0 + 40.0 * k, heights[k], 7, 2 * k, -10.0, 85.0, 40u + (unsigned)k, &t, sats, var);
        fsw_lsq_options_t opt;
        fsw_lsq_options_default(&opt);
        opt.tol_m = 1e-6;
        opt.chi2_enable = 0;
        opt.estimate_isb = k; /* the second case has five unknowns */
        fsw_lsq_prior_t pr;
        fsw_lsq_prior_default(&pr);
        check_against_numerical(sats, 7, var, &opt, &pr, 48.0 * DEG, (-20.0 + 40.0 * k) * DEG);
    }
}

static void test_accuracy_limited_problem_carries_the_held_clock(void **state)
{
    (void)state;
    tc_truth_t t;
    fsw_lsq_sat_t sats[3];
    double var[3];
    sats_with_sigmas(-35.0, 120.0, 200.0e3, 3, 0, 15.0, 85.0, 7u, &t, sats, var);
    fsw_lsq_options_t opt;
    fsw_lsq_options_default(&opt);
    opt.tol_m = 1e-6;
    opt.chi2_enable = 0;
    fsw_lsq_prior_t pr;
    fsw_lsq_prior_default(&pr);
    pr.estimate_clock = 0;
    pr.clock_bias_m = t.bias_m;
    const double sigmas[] = {0.0, 30.0, 3.0e5};
    double acc_prev = 0.0;
    for (int k = 0; k < 3; ++k) {
        pr.clock_sigma_m = sigmas[k];
        check_against_numerical(sats, 3, var, &opt, &pr, -35.0 * DEG, 120.0 * DEG);
        fsw_lsq_result_t res;
        assert_int_equal(fsw_lsq_position(sats, 3, &opt, &pr, &res), FSW_OK);
        assert_true(res.acc_3d_m > acc_prev); /* a less known clock, a less accurate fix */
        assert_true(fabs(res.clock_var_m2 - sigmas[k] * sigmas[k]) <= 1e-9 * (1.0 + sigmas[k] * sigmas[k]));
        acc_prev = res.acc_3d_m;
    }
    /* A 1 ms clock makes the limited fix useless, and says so: hundreds of km. */
    assert_true(acc_prev > 1.0e5);
    /* The prior's sigma is checked. */
    fsw_lsq_result_t res;
    pr.clock_sigma_m = -1.0;
    assert_int_equal(fsw_lsq_position(sats, 3, &opt, &pr, &res), FSW_E_RANGE);
    pr.clock_sigma_m = NAN;
    assert_int_equal(fsw_lsq_position(sats, 3, &opt, &pr, &res), FSW_E_RANGE);
}

/* Ground weights (weight_model 1): the covariance follows var_i = a^2 + b^2 / max(sin el_i, sin 3 deg) (GPS, no
 * ionosphere applied), with the elevations computed here from the test geometry (geodetic up at the truth). */
static void test_accuracy_ground_elevation_weighting(void **state)
{
    (void)state;
    tc_truth_t t;
    fsw_lsq_sat_t sats[TC_MAX];
    double var[TC_MAX];
    const double lat = 52.0 * DEG, lon = 13.0 * DEG;
    sats_with_sigmas(52.0, 13.0, 100.0, 8, 0, 1.0, 40.0, 99u, &t, sats, var);
    double ax[3][3];
    enu_axes(lat, lon, ax);
    int low = 0;
    for (int i = 0; i < 8; ++i) {
        /* the satellite in the reception instant's axes: rotated by the Earth over the light time */
        const double *sp = sats[i].pos_m;
        const double r0 = sqrt((sp[0] - t.rx[0]) * (sp[0] - t.rx[0]) + (sp[1] - t.rx[1]) * (sp[1] - t.rx[1]) +
                               (sp[2] - t.rx[2]) * (sp[2] - t.rx[2]));
        double th = 7.2921151467e-5 * r0 / 299792458.0, r = r0, d[3];
        for (int it = 0; it < 3; ++it) {
            d[0] = cos(th) * sp[0] + sin(th) * sp[1] - t.rx[0];
            d[1] = -sin(th) * sp[0] + cos(th) * sp[1] - t.rx[1];
            d[2] = sp[2] - t.rx[2];
            r = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
            th = 7.2921151467e-5 * r / 299792458.0;
        }
        const double se = (d[0] * ax[2][0] + d[1] * ax[2][1] + d[2] * ax[2][2]) / r;
        low += se < 0.2;
        const double sf = se > sin(3.0 * DEG) ? se : sin(3.0 * DEG);
        var[i] = 2.0 * 2.0 + 4.0 * 4.0 / sf;
    }
    assert_true(low >= 1); /* the geometry has a satellite below 11.5 deg, where the 1/sin term dominates */
    fsw_lsq_options_t opt;
    fsw_lsq_options_default(&opt);
    opt.tol_m = 1e-6;
    opt.chi2_enable = 0;
    opt.tropo_enable = 0;
    opt.iono_enable = 0;
    opt.weight_model = FSW_WEIGHT_ELEVATION;
    opt.sigma_el_a_m = 2.0;
    opt.sigma_el_b_m = 4.0;
    fsw_lsq_prior_t pr;
    fsw_lsq_prior_default(&pr);
    check_against_numerical(sats, 8, var, &opt, &pr, lat, lon);
    /* In orbit (above the ground gate) the weighting is off: the covariance is the C/N0 one. */
    sats_with_sigmas(52.0, 13.0, 400.0e3, 8, 0, -10.0, 85.0, 99u, &t, sats, var);
    check_against_numerical(sats, 8, var, &opt, &pr, lat, lon);
}

/* Squared Mahalanobis distance of the ENU error e under the packed covariance c (Cholesky, test side). */
static double mahalanobis2(const double c[6], const double e[3])
{
    const double l00 = sqrt(c[0]);
    const double l10 = c[1] / l00, l20 = c[2] / l00;
    const double l11 = sqrt(c[3] - l10 * l10);
    const double l21 = (c[4] - l20 * l10) / l11;
    const double l22 = sqrt(c[5] - l20 * l20 - l21 * l21);
    const double y0 = e[0] / l00;
    const double y1 = (e[1] - l10 * y0) / l11;
    const double y2 = (e[2] - l20 * y0 - l21 * y1) / l22;
    return y0 * y0 + y1 * y1 + y2 * y2;
}

/* 1200 noisy limited fixes (a third of the variance from the held clock): the 1/2/3-sigma 3-D bounds hold the
 * chi-square(3) fractions 19.87 / 73.85 / 97.07 %; binomial standard errors at n = 1200 are 1.2 / 1.3 / 0.5 %, the
 * tolerance 4 of them. */
static void test_accuracy_monte_carlo_coverage_of_the_limited_fix(void **state)
{
    (void)state;
    tc_truth_t t;
    fsw_lsq_sat_t sats[3], noisy[3];
    double var[3];
    sats_with_sigmas(10.0, 60.0, 200.0e3, 3, 0, 15.0, 85.0, 3u, &t, sats, var);
    fsw_lsq_options_t opt;
    fsw_lsq_options_default(&opt);
    fsw_lsq_prior_t pr;
    fsw_lsq_prior_default(&pr);
    pr.estimate_clock = 0;
    pr.clock_sigma_m = 8.0;
    double ax[3][3];
    enu_axes(10.0 * DEG, 60.0 * DEG, ax);
    tg_rng_t rng = {2024};
    const int n = 1200;
    int inside[3] = {0, 0, 0};
    for (int k = 0; k < n; ++k) {
        for (int i = 0; i < 3; ++i) {
            noisy[i] = sats[i];
            noisy[i].pr_m += sqrt(var[i]) * tg_gauss(&rng);
        }
        pr.clock_bias_m = t.bias_m + pr.clock_sigma_m * tg_gauss(&rng);
        fsw_lsq_result_t res;
        assert_int_equal(fsw_lsq_position(noisy, 3, &opt, &pr, &res), FSW_OK);
        const double d[3] = {res.pos_m[0] - t.rx[0], res.pos_m[1] - t.rx[1], res.pos_m[2] - t.rx[2]};
        double e[3];
        for (int a = 0; a < 3; ++a) {
            e[a] = d[0] * ax[a][0] + d[1] * ax[a][1] + d[2] * ax[a][2];
        }
        const double m2 = mahalanobis2(res.pos_cov_enu_m2, e);
        for (int s = 0; s < 3; ++s) {
            inside[s] += m2 <= (double)((s + 1) * (s + 1));
        }
    }
    const double expect[3] = {0.1987, 0.7385, 0.9707};
    for (int s = 0; s < 3; ++s) {
        const double f = (double)inside[s] / n;
        const double se = sqrt(expect[s] * (1.0 - expect[s]) / n);
        assert_true(fabs(f - expect[s]) < 4.0 * se);
    }
}

static fsw_nav_state_t g_st;
static fsw_epoch_t g_ep;

static void load_ephemerides(const tn_world_t *w)
{
    for (int i = 0; i < TN_NUM_SATS; ++i) {
        assert_int_equal(fsw_nav_add_gps_ephemeris(&g_st, &w->eph[i]), FSW_OK);
    }
}

/* After a full fix the held clock's sigma is sqrt(var_b + (s_d dt)^2 + q_wfm dt + q_rwfm dt^3 / 3), dt from that
 * fix; the limited fix's accuracy follows it until the bound refuses it, with its own status and counter, and a
 * refused fix is not a fix (no position, the state's last fix unchanged). */
static void test_accuracy_held_clock_sigma_grows_until_the_limited_fix_is_refused(void **state)
{
    (void)state;
    tn_world_t w;
    tn_world_init(&w, 1, 200.0e3, 5000.0, 1.5);
    fsw_nav_config_t cfg;
    fsw_nav_config_default(&cfg);
    cfg.clock_drift_sigma_m_s = 0.5;
    cfg.clock_wfm_m2_s = 0.02;
    cfg.clock_rwfm_m2_s3 = 0.5;
    cfg.limited_acc_max_m = 200.0;
    assert_int_equal(fsw_nav_init(&g_st, &cfg), FSW_OK);
    load_ephemerides(&w);
    fsw_nav_output_t out;
    const double t0 = TN_TOE + 200.0;
    double var_full = -1.0, sigma_prev = 0.0, full_t = 0.0;
    int refused = 0, limited = 0;
    for (int k = 0; k <= 90; ++k) {
        const double T = t0 + k;
        tn_epoch(&w, T, -5.0 * DEG, k <= 30 ? 6 : 3, &g_ep);
        assert_int_equal(fsw_nav_step(&g_st, &g_ep, &out), FSW_OK);
        if (k < 30) {
            continue;
        }
        if (k == 30) {
            assert_int_equal(out.status, FSW_OK);
            assert_int_equal(out.problem, FSW_PROBLEM_FULL);
            assert_true(out.clock_sigma_m > 0.0 && out.acc_3d_m > 0.0);
            var_full = out.clock_sigma_m * out.clock_sigma_m;
            full_t = T;
            continue;
        }
        assert_int_equal(out.problem, FSW_PROBLEM_LIMITED);
        const double dt = T - full_t;
        const double expect = sqrt(var_full + 0.25 * dt * dt + 0.02 * dt + 0.5 * dt * dt * dt / 3.0);
        if (!(fabs(out.clock_sigma_m - expect) < 1e-7 * expect)) {
            print_error("dt %g: clock sigma %.9g, expected %.9g\n", dt, out.clock_sigma_m, expect);
        }
        assert_true(fabs(out.clock_sigma_m - expect) < 1e-7 * expect); /* dt in receiver time: 5e-9 apart */
        assert_true(out.clock_sigma_m > sigma_prev);
        sigma_prev = out.clock_sigma_m;
        assert_true(out.acc_3d_m > 0.0);
        if (out.acc_3d_m <= 200.0) {
            assert_int_equal(out.status, FSW_OK);
            assert_int_equal(refused, 0); /* once too uncertain, it only gets worse */
            ++limited;
        } else {
            assert_int_equal(out.status, FSW_E_ACCURACY);
            assert_int_equal(out.rejected[FSW_REJ_FIX_ACCURACY], 1);
            assert_true(out.pos_ecef_m[0] == 0.0 && out.pos_ecef_m[1] == 0.0 && out.pos_ecef_m[2] == 0.0);
            assert_true(g_st.fix_time.tow_s < T); /* not the state's last fix either */
            ++refused;
        }
    }
    assert_true(limited >= 3 && refused >= 10);
    assert_int_equal(g_st.rejected[FSW_REJ_FIX_ACCURACY], (unsigned)refused);
    assert_string_equal(fsw_status_str(FSW_E_ACCURACY), "predicted accuracy above limit");
}

/* Before any full fix the held clock is the configured prior with its sigma: 1 ms (the default) refuses the
 * limited fix; a synchronised clock (sigma 5 m, prior = truth) publishes it with its accuracy. */
static void test_accuracy_limited_fix_before_the_first_full_fix(void **state)
{
    (void)state;
    tn_world_t w;
    tn_world_init(&w, 1, 200.0e3, -300.0, 0.0);
    for (int sync = 0; sync < 2; ++sync) {
        fsw_nav_config_t cfg;
        fsw_nav_config_default(&cfg);
        cfg.clock_bias_prior_m = -300.0;
        if (sync) {
            cfg.clock_bias_sigma_m = 5.0;
        }
        assert_int_equal(fsw_nav_init(&g_st, &cfg), FSW_OK);
        load_ephemerides(&w);
        fsw_nav_output_t out;
        for (int k = 0; k <= 30; ++k) {
            tn_epoch(&w, TN_TOE + k, -5.0 * DEG, 3, &g_ep);
            assert_int_equal(fsw_nav_step(&g_st, &g_ep, &out), FSW_OK);
        }
        assert_int_equal(out.problem, FSW_PROBLEM_LIMITED);
        assert_true(fabs(out.clock_sigma_m - cfg.clock_bias_sigma_m) < 1e-9 * cfg.clock_bias_sigma_m);
        if (sync) {
            assert_int_equal(out.status, FSW_OK);
            assert_true(out.acc_3d_m > 5.0 && out.acc_3d_m < cfg.limited_acc_max_m);
            assert_true(out.h_acc_m > 0.0 && out.v_acc_m > 0.0);
        } else {
            assert_int_equal(out.status, FSW_E_ACCURACY);
            assert_true(out.acc_3d_m > 1.0e4);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_accuracy_full_problem_covariance_is_the_numerical_one),
        cmocka_unit_test(test_accuracy_limited_problem_carries_the_held_clock),
        cmocka_unit_test(test_accuracy_ground_elevation_weighting),
        cmocka_unit_test(test_accuracy_monte_carlo_coverage_of_the_limited_fix),
        cmocka_unit_test(test_accuracy_held_clock_sigma_grows_until_the_limited_fix_is_refused),
        cmocka_unit_test(test_accuracy_limited_fix_before_the_first_full_fix),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}

/* The ground receiver's weights and validation (issue 19 item 2): the elevation variance model
 * sigma^2 = a^2 + b^2 / sin(el) + (t / (sin(el) + 0.1))^2 + (k I)^2 (values, floor, use in the least squares only
 * near the ground), the chi-square threshold's false-alarm rate against an independent chi-square tail, and the GDOP limit. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <math.h>
#include <cmocka.h>
#include "fsw/fsw_constants.h"
#include "fsw/fsw_lsq.h"
#include "fsw_geodesy.h"
#include "fsw_pr_weight.h"
#include "fsw_testcase.h"

#define DEG (3.14159265358979323846 / 180.0)

static void test_elevation_variance_values_and_floor(void **state)
{
    (void)state;
    const double s15 = sin(15.0 * DEG);
    assert_true(fabs(fsw_pr_variance_elevation(2.4, 1.5, 1.0, 0.0, 0, 0) - (5.76 + 2.25)) < 1e-12);
    assert_true(fabs(fsw_pr_variance_elevation(2.4, 1.5, 0.5, 0.0, 0, 0) - (5.76 + 4.5)) < 1e-12); /* 30 deg: b^2 / 0.5 */
    /* RTKLIB 2.4.2's defaults at 15 deg: 100^2 (0.003^2 + 0.003^2 / sin(el)) + 0.3^2 code bias + URA 2.4^2 */
    assert_true(fabs(fsw_pr_variance_elevation(sqrt(5.76 + 0.09 + 0.09), 0.3, s15, 0.0, 0, 0) -
                     (0.09 + 0.09 / s15 + 0.09 + 5.76)) < 1e-12);
    /* ... plus the Saastamoinen model's error (0.3 / (sin(el) + 0.1))^2 while that troposphere is applied */
    assert_true(fabs(fsw_pr_variance_elevation(0.3, 0.3, s15, 0.0, 0, 1) -
                     (0.09 + 0.09 / s15 + 0.09 / ((s15 + 0.1) * (s15 + 0.1)))) < 1e-12);
    /* the broadcast ionosphere's error: half the delay applied (FSW_KLOBUCHAR_ERR_FRAC) */
    assert_true(fabs(fsw_pr_variance_elevation(2.4, 1.5, 1.0, 6.0, 0, 0) - (5.76 + 2.25 + 9.0)) < 1e-12);
    /* below 3 deg (and below the horizon, at an estimate far off) the variance is the one at 3 deg: finite */
    const double v3 = fsw_pr_variance_elevation(2.4, 1.5, sin(3.0 * DEG), 0.0, 0, 1);
    assert_true(fsw_pr_variance_elevation(2.4, 1.5, sin(1.0 * DEG), 0.0, 0, 1) == v3);
    assert_true(fsw_pr_variance_elevation(2.4, 1.5, -0.5, 0.0, 0, 1) == v3);
    assert_true(v3 > 5.76 + 2.25 / 0.0524 * 0.99 && isfinite(v3));
    /* GLONASS: the code terms FSW_GROUND_GLO_SIGMA_SCALE (2) times larger, the ionosphere's and troposphere's not */
    assert_true(fabs(fsw_pr_variance_elevation(2.4, 1.5, 1.0, 6.0, 1, 1) - (4.0 * (5.76 + 2.25) + 9.0 + 0.09 / 1.21)) <
                1e-12);
    /* b = 0 without the troposphere: constant */
    assert_true(fsw_pr_variance_elevation(3.0, 0.0, 0.1, 0.0, 0, 0) == 9.0);
}

/* Regularised upper incomplete gamma Q(s, x) (the chi-square tail is Q(dof/2, t/2)): the series of P for x < s + 1,
 * else Lentz's continued fraction; written here from the definitions, independent of the module. */
static double gamma_q(double s, double x)
{
    const double lg = lgamma(s);
    if (x < s + 1.0) {
        double term = 1.0 / s, sum = term;
        for (int n = 1; n < 1000; ++n) {
            term *= x / (s + n);
            sum += term;
            if (fabs(term) < fabs(sum) * 1e-16) {
                break;
            }
        }
        return 1.0 - sum * exp(-x + s * log(x) - lg);
    }
    const double tiny = 1e-300;
    double b = x + 1.0 - s, c = 1.0 / tiny, d = 1.0 / b, h = d;
    for (int i = 1; i < 1000; ++i) {
        const double an = -i * (i - s);
        b += 2.0;
        d = an * d + b;
        d = fabs(d) < tiny ? tiny : d;
        c = b + an / c;
        c = fabs(c) < tiny ? tiny : c;
        d = 1.0 / d;
        const double del = d * c;
        h *= del;
        if (fabs(del - 1.0) < 1e-16) {
            break;
        }
    }
    return exp(-x + s * log(x) - lg) * h;
}

static void test_chi2_threshold_false_alarm_rate(void **state)
{
    (void)state;
    /* the independent tail itself: chi-square 0.999 quantiles of the tables (3.84 / 0.05 at 1 dof) */
    assert_true(fabs(gamma_q(0.5, 3.841459 / 2.0) - 0.05) < 1e-6);
    assert_true(fabs(gamma_q(5.0, 29.588 / 2.0) - 0.001) < 1e-6);
    /* Wilson-Hilferty at the normal quantiles of 1e-3 (the default chi2_z) and 1e-2: the false-alarm rate the
     * threshold really has stays within 20 % of the stated one from 1 to 30 degrees of freedom (measured: 0.84 to
     * 0.97 x 1e-3, 0.99 to 1.03 x 1e-2). */
    const double z[2] = {3.0902, 2.3263}, pfa[2] = {1e-3, 1e-2};
    for (int k = 0; k < 2; ++k) {
        for (int dof = 1; dof <= 30; ++dof) {
            const double t = fsw_chi2_threshold(dof, z[k]);
            const double q = gamma_q(0.5 * dof, 0.5 * t);
            assert_true(q > 0.8 * pfa[k] && q < 1.2 * pfa[k]);
        }
    }
}

/* Eight satellites over a ground site, noise-free ranges with an error of err_m on the lowest one. */
static int ground_case_err(double height_m, fsw_lsq_sat_t sats[8], tc_truth_t *t, double err_m)
{
    tg_rng_t rng = {41};
    t->bias_m = 1234.0;
    tg_geodetic_to_ecef(36.1 * DEG, 140.1 * DEG, height_m, t->rx);
    tg_sat_t geo[TC_MAX];
    tc_random_geometry(t, 8, 0, 10.0, 85.0, &rng, geo);
    tc_fill(t, geo, 8, 3.0, sats);
    double la, lo, h, e[3], n[3], u[3];
    fsw_ecef_to_geodetic(t->rx, &la, &lo, &h);
    fsw_enu_axes(la, lo, e, n, u);
    int low = 0;
    double el_low = 10.0;
    for (int i = 0; i < 8; ++i) {
        const double los[3] = {sats[i].pos_m[0] - t->rx[0], sats[i].pos_m[1] - t->rx[1], sats[i].pos_m[2] - t->rx[2]};
        double az, el;
        fsw_az_el(e, n, u, los, &az, &el);
        if (el < el_low) {
            el_low = el;
            low = i;
        }
    }
    sats[low].pr_m += err_m;
    return low;
}

static int ground_case(double height_m, fsw_lsq_sat_t sats[8], tc_truth_t *t)
{
    return ground_case_err(height_m, sats, t, 15.0);
}

static void ground_options(fsw_lsq_options_t *o, int weight_model)
{
    fsw_lsq_options_default(o);
    o->tropo_enable = 0; /* the ranges carry no atmosphere */
    o->chi2_enable = 0;
    o->weight_model = weight_model;
}

static void test_elevation_weights_in_the_least_squares(void **state)
{
    (void)state;
    fsw_lsq_sat_t sats[8];
    tc_truth_t t;
    ground_case(40.0, sats, &t);
    fsw_lsq_prior_t pr;
    fsw_lsq_prior_default(&pr);
    fsw_lsq_options_t o;
    fsw_lsq_result_t r0, r1, r2, r3;

    /* The low satellite's error moves the equal-weight fix by metres; down-weighted by the elevation model, less. */
    ground_options(&o, FSW_WEIGHT_CN0);
    assert_int_equal(fsw_lsq_position(sats, 8, &o, &pr, &r0), FSW_OK);
    ground_options(&o, FSW_WEIGHT_ELEVATION);
    o.sigma_el_a_m = 0.1;
    o.sigma_el_b_m = 3.0;
    assert_int_equal(fsw_lsq_position(sats, 8, &o, &pr, &r1), FSW_OK);
    const double e0 = tc_dist(r0.pos_m, t.rx), e1 = tc_dist(r1.pos_m, t.rx);
    print_message("15 m on the lowest satellite: equal weights %.3f m, elevation weights (0.1 m, 3 m) %.3f m\n", e0, e1);
    assert_true(e0 > 1.0);
    /* sigma^2 grows as 1 / sin(el): the lowest satellite's weight is at most sin(el_low) / sin(el_high) of another's */
    assert_true(e1 < 0.75 * e0);

    /* b = 0 and a = the satellites' sigma_m (3 m): the same weights, so the same fix and chi-square. */
    ground_options(&o, FSW_WEIGHT_ELEVATION);
    o.sigma_el_a_m = 3.0;
    o.sigma_el_b_m = 0.0;
    assert_int_equal(fsw_lsq_position(sats, 8, &o, &pr, &r2), FSW_OK);
    assert_true(tc_dist(r2.pos_m, r0.pos_m) < 1e-6);
    assert_true(fabs(r2.chi2 - r0.chi2) < 1e-9 * r0.chi2);
    /* chi-square scales with 1 / a^2 at b = 0 */
    o.sigma_el_a_m = 6.0;
    assert_int_equal(fsw_lsq_position(sats, 8, &o, &pr, &r3), FSW_OK);
    assert_true(fabs(r3.chi2 * 4.0 - r0.chi2) < 1e-6 * r0.chi2);

    /* In orbit (500 km, above the 50 km ground gate) the model is off: the C/N0 sigma, bit for bit. */
    ground_case(500e3, sats, &t);
    ground_options(&o, FSW_WEIGHT_CN0);
    assert_int_equal(fsw_lsq_position(sats, 8, &o, &pr, &r0), FSW_OK);
    ground_options(&o, FSW_WEIGHT_ELEVATION);
    assert_int_equal(fsw_lsq_position(sats, 8, &o, &pr, &r1), FSW_OK);
    for (int k = 0; k < 3; ++k) {
        assert_true(r0.pos_m[k] == r1.pos_m[k]);
    }
    assert_true(r0.chi2 == r1.chi2);

    /* the table's bounds: a > 0, b >= 0, model 0 or 1 */
    ground_options(&o, FSW_WEIGHT_ELEVATION);
    o.sigma_el_a_m = 0.0;
    assert_int_equal(fsw_lsq_options_check(&o), FSW_E_RANGE);
    o.sigma_el_a_m = 1.0;
    o.sigma_el_b_m = -1.0;
    assert_int_equal(fsw_lsq_options_check(&o), FSW_E_RANGE);
    o.sigma_el_b_m = NAN;
    assert_int_equal(fsw_lsq_options_check(&o), FSW_E_NOT_FINITE);
    o.sigma_el_b_m = 0.0;
    o.weight_model = 2;
    assert_int_equal(fsw_lsq_options_check(&o), FSW_E_RANGE);
}

static void test_gdop_limit_and_chi2_refusals(void **state)
{
    (void)state;
    fsw_lsq_sat_t sats[8];
    tc_truth_t t;
    ground_case(40.0, sats, &t);
    fsw_lsq_prior_t pr;
    fsw_lsq_prior_default(&pr);
    fsw_lsq_options_t o;
    fsw_lsq_result_t r;
    ground_options(&o, FSW_WEIGHT_ELEVATION);
    assert_int_equal(fsw_lsq_position(sats, 8, &o, &pr, &r), FSW_OK);
    const double g = r.gdop;
    assert_true(g > 1.0 && g < 30.0);
    /* refused just below the fix's GDOP, accepted at it */
    o.gdop_max = g * (1.0 - 1e-9);
    assert_int_equal(fsw_lsq_position(sats, 8, &o, &pr, &r), FSW_E_GDOP);
    assert_true(fabs(r.gdop - g) < 1e-9 * g);
    o.gdop_max = g;
    assert_int_equal(fsw_lsq_position(sats, 8, &o, &pr, &r), FSW_OK);

    /* With the default elevation weights a 5 m error on a low satellite is within its variance at 1e-3; a 150 m
     * error is not, and exclusion removes exactly that satellite. */
    ground_case_err(40.0, sats, &t, 5.0);
    ground_options(&o, FSW_WEIGHT_ELEVATION);
    o.chi2_enable = 1;
    o.fde_enable = 0;
    assert_int_equal(fsw_lsq_position(sats, 8, &o, &pr, &r), FSW_OK);
    assert_true(r.chi2 < r.chi2_threshold);
    const int low = ground_case(40.0, sats, &t);
    sats[low].pr_m += 135.0;
    assert_int_equal(fsw_lsq_position(sats, 8, &o, &pr, &r), FSW_E_CHI2);
    assert_true(r.chi2 > r.chi2_threshold && r.chi2_threshold > 0.0);
    o.fde_enable = 1;
    assert_int_equal(fsw_lsq_position(sats, 8, &o, &pr, &r), FSW_OK);
    assert_int_equal(r.excluded, low);
    assert_true(tc_dist(r.pos_m, t.rx) < 1e-3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_elevation_variance_values_and_floor),
        cmocka_unit_test(test_chi2_threshold_false_alarm_rate),
        cmocka_unit_test(test_elevation_weights_in_the_least_squares),
        cmocka_unit_test(test_gdop_limit_and_chi2_refusals),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}

// The accuracy scoring alone (sim/sil/accuracy_coverage.hpp, issue 18): the chi-square(3) fractions against a
// numerical integral of its density; Mahalanobis distances; synthetic fixes with Gaussian errors of a known,
// correlated ENU covariance are covered about 20/74/97 % (and an overconfident covariance is not); the limited
// fixes' errors land in the before/after-first-full-fix bins; refused fixes are counted, not scored; the score
// survives trial_result_t and adds up across trials.
#include <cmath>
#include <map>
#include <random>

#include "environment/earth_frames.hpp"
#include "fsw/fsw_status.h"
#include "sil/accuracy_coverage.hpp"

#include <cstdarg>
#include <cstddef>
#include <csetjmp>
extern "C" {
#include <cmocka.h>
}

using namespace sepnav;

namespace {

// P(chi2_3 <= x) by Simpson's rule over the density sqrt(t) exp(-t/2) / (sqrt(2 pi)).
double chi2_3_numeric(double x)
{
    const int n = 20000;
    const double h = x / n;
    double s = 0.0;
    for (int i = 0; i <= n; ++i) {
        const double t = i * h;
        const double f = std::sqrt(t) * std::exp(-0.5 * t) / std::sqrt(2.0 * M_PI);
        s += (i == 0 || i == n) ? f : (i % 2 ? 4.0 * f : 2.0 * f);
    }
    return s * h / 3.0;
}

void test_chi2_3_fractions(void**)
{
    for (int k = 1; k <= 3; ++k) assert_true(std::fabs(expected_coverage(k) - chi2_3_numeric(k * k)) < 1e-6);
    assert_true(std::fabs(expected_coverage(1) - 0.19875) < 1e-5);
    assert_true(std::fabs(expected_coverage(2) - 0.73854) < 1e-5);
    assert_true(std::fabs(expected_coverage(3) - 0.97071) < 1e-5);
    assert_true(chi2_3_cdf(0.0) == 0.0 && chi2_3_cdf(-1.0) == 0.0);
}

void test_mahalanobis(void**)
{
    const std::array<double, 6> diag = {4.0, 0.0, 0.0, 9.0, 0.0, 16.0};
    assert_true(std::fabs(mahalanobis2(diag, Eigen::Vector3d(2.0, 3.0, 4.0)) - 3.0) < 1e-12);
    assert_true(mahalanobis2({}, Eigen::Vector3d(1.0, 0.0, 0.0)) < 0.0);  // no covariance
    const std::array<double, 6> bad = {1.0, 2.0, 0.0, 1.0, 0.0, 1.0};  // not positive definite
    assert_true(mahalanobis2(bad, Eigen::Vector3d(1.0, 0.0, 0.0)) < 0.0);
    // ENU axes: a pure height error at a point on the equator, longitude 90 deg, is "up".
    const Eigen::Vector3d p(0.0, 6.5e6, 0.0);
    const Eigen::Vector3d e = ecef_to_enu_at(p, Eigen::Vector3d(0.0, 10.0, 0.0));
    assert_true(std::fabs(e.z() - 10.0) < 1e-9 && std::fabs(e.x()) < 1e-9 && std::fabs(e.y()) < 1e-9);
}

struct World {
    KeyedSeries<nav_solution_t> sols;
    KeyedSeries<attitude_t> truth;
};

// n fixes at 200 km with ENU errors drawn from cov_true; each fix states cov_stated.
World synthetic(int n, const Eigen::Matrix3d& cov_true, const std::array<double, 6>& cov_stated, uint32_t seed,
                int8_t problem = nav_solution_t::PROBLEM_FULL)
{
    World w;
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g(0.0, 1.0);
    const Eigen::Matrix3d l = cov_true.llt().matrixL();
    for (int i = 0; i < n; ++i) {
        attitude_t a{};
        a.utime = static_cast<int64_t>(i) * 1000000;
        const double lon = 0.001 * i, lat = 0.3;
        const Eigen::Vector3d r = geodetic_to_ecef({lat, lon, 200e3});
        for (int k = 0; k < 3; ++k) a.r_ecef_m[k] = r[k];
        const Eigen::Vector3d e_enu = l * Eigen::Vector3d(g(rng), g(rng), g(rng));
        const Eigen::Vector3d east(-std::sin(lon), std::cos(lon), 0.0);
        const Eigen::Vector3d north(-std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat));
        const Eigen::Vector3d up(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
        const Eigen::Vector3d fix = r + e_enu.x() * east + e_enu.y() * north + e_enu.z() * up;
        nav_solution_t s{};
        s.utime = a.utime;
        s.epoch = i;
        s.status = 0;
        s.problem = problem;
        for (int k = 0; k < 3; ++k) s.pos_ecef_m[k] = fix[k];
        for (int k = 0; k < 6; ++k) s.pos_cov_enu_m2[k] = cov_stated[static_cast<size_t>(k)];
        w.sols[i] = s;
        w.truth[a.utime] = a;
    }
    return w;
}

// 3000 fixes: binomial standard errors 0.7 / 0.8 / 0.3 %; tolerance 4 of them.
void test_gaussian_fixes_are_covered_as_chi2_3(void**)
{
    Eigen::Matrix3d c;
    c << 25.0, 6.0, -3.0, 6.0, 16.0, 2.0, -3.0, 2.0, 100.0;
    const std::array<double, 6> stated = {25.0, 6.0, -3.0, 16.0, 2.0, 100.0};
    const int n = 3000;
    const World w = synthetic(n, c, stated, 7);
    const AccuracyCoverage a = score_accuracy(w.sols, w.truth, 1e9);
    assert_int_equal(a.scored, n);
    for (int k = 1; k <= 3; ++k) {
        const double p = expected_coverage(k);
        assert_true(std::fabs(a.fraction(k) - p) < 4.0 * std::sqrt(p * (1.0 - p) / n));
    }
    // Stated twice too small (an overconfident receiver): far fewer inside, the test can fail.
    std::array<double, 6> small = stated;
    for (double& v : small) v *= 0.25;
    const AccuracyCoverage b = score_accuracy(synthetic(n, c, small, 7).sols, w.truth, 1e9);
    assert_true(b.fraction(3) < 0.8 && b.fraction(1) < 0.05);
    // The window leaves late epochs out.
    assert_int_equal(score_accuracy(w.sols, w.truth, 99.5).scored, 100);
}

void test_limited_bins_refusals_and_round_trip(void**)
{
    Eigen::Matrix3d c = Eigen::Matrix3d::Identity();
    World w = synthetic(6, c, {1.0, 0.0, 0.0, 1.0, 0.0, 1.0}, 3, nav_solution_t::PROBLEM_LIMITED);
    // epoch 0: limited, error moved to ~289 km; 1: refused; 2: full; 3..5 limited after it, one 1.4 km off
    w.sols[0].pos_ecef_m[0] += 289e3;
    w.sols[1].status = FSW_E_ACCURACY;
    w.sols[2].problem = nav_solution_t::PROBLEM_FULL;
    w.sols[4].pos_ecef_m[1] += 1400.0;
    w.sols[5].pos_cov_enu_m2[0] = 0.0;  // no covariance: counted apart
    for (int k = 0; k < 6; ++k) w.sols[5].pos_cov_enu_m2[k] = 0.0;
    const AccuracyCoverage a = score_accuracy(w.sols, w.truth, 1e9);
    assert_int_equal(a.limited_refused, 1);
    assert_int_equal(a.limited_before_full.total(), 1);
    assert_int_equal(a.limited_before_full.count[7], 1);  // [1e5, inf)
    assert_true(std::fabs(a.limited_before_full.max_m - 289e3) < 10.0);
    assert_int_equal(a.limited_after_full.total(), 3);
    assert_int_equal(a.limited_after_full.at_or_above(1e3), 1);
    assert_int_equal(a.without_covariance, 1);
    assert_int_equal(a.scored, 4);
    trial_result_t r{};
    store_accuracy(a, r);
    AccuracyCoverage b = load_accuracy(r);
    b.merge(a);
    assert_int_equal(b.scored, 8);
    assert_int_equal(b.limited_refused, 2);
    assert_int_equal(b.limited_after_full.total(), 6);
    assert_true(std::fabs(b.limited_before_full.max_m - a.limited_before_full.max_m) < 1e-9);
    // trials.csv cells and summary.json give the same score back
    const AccuracyCoverage from_cells = accuracy_from_cells(accuracy_cells(b));
    const AccuracyCoverage from_json = accuracy_from_json(accuracy_to_json(b));
    for (const AccuracyCoverage* x : {&from_cells, &from_json}) {
        assert_int_equal(x->scored, b.scored);
        assert_true(x->inside == b.inside);
        assert_int_equal(x->limited_refused, b.limited_refused);
        assert_true(x->limited_after_full.count == b.limited_after_full.count);
        assert_true(std::fabs(x->limited_before_full.max_m - b.limited_before_full.max_m) < 1e-9);
    }
    assert_int_equal(accuracy_cells(b).size(), accuracy_columns().size());
    assert_int_equal(accuracy_from_cells({}).scored, 0);  // a row without these cells
}

}  // namespace

int main()
{
    const CMUnitTest tests[] = {
        cmocka_unit_test(test_chi2_3_fractions),
        cmocka_unit_test(test_mahalanobis),
        cmocka_unit_test(test_gaussian_fixes_are_covered_as_chi2_3),
        cmocka_unit_test(test_limited_bins_refusals_and_round_trip),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}

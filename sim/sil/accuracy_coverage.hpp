// Accuracy coverage (issue 18): does each published fix's stated accuracy hold its true error?
// For a fix with position covariance P (nav_solution_t.pos_cov_enu_m2, local east/north/up axes at the fix) and
// true error e (fix minus truth, same axes), d^2 = e^T P^-1 e is chi-square with 3 degrees of freedom when the
// error is Gaussian with covariance P, so the k-sigma 3-D bound {d <= k} holds F(k^2) of the fixes, with
//   F(x) = P(chi2_3 <= x) = erf(sqrt(x / 2)) - sqrt(2 x / pi) exp(-x / 2):  F(1) = 0.1987, F(4) = 0.7385,
//   F(9) = 0.9707.
// Also the limited fixes' 3-D error before and after the trial's first full fix (the held clock's two regimes:
// the a-priori clock, then the last full fix's clock carried on by its drift), binned so that trials add up, and
// the limited fixes the receiver refused for their predicted accuracy (FSW_E_ACCURACY).
#pragma once

#include <array>
#include <cstdint>
#include <map>

#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "lcmtypes/sepnav/attitude_t.hpp"
#include "lcmtypes/sepnav/nav_solution_t.hpp"
#include "lcmtypes/sepnav/trial_result_t.hpp"
#include "sil/keyed_series.hpp"

namespace sepnav {

// P(chi2_3 <= x); 0 for x <= 0.
double chi2_3_cdf(double x);

// The expected fraction inside the k-sigma 3-D bound, k = 1, 2, 3: chi2_3_cdf(k^2).
double expected_coverage(int k);

// e^T P^-1 e for the packed ENU covariance (ee, en, eu, nn, nu, uu); negative when P is not positive definite
// (zero, or a transport that carried no covariance).
double mahalanobis2(const std::array<double, 6>& cov_enu, const Eigen::Vector3d& err_enu);

// The ECEF error vector err in the local east/north/up axes at the (geodetic) position pos_ecef.
Eigen::Vector3d ecef_to_enu_at(const Eigen::Vector3d& pos_ecef, const Eigen::Vector3d& err_ecef);

// Limited fixes' 3-D errors by bin: [0, 10), [10, 100), [100, 300), [300, 1e3), [1e3, 3e3), [3e3, 1e4),
// [1e4, 1e5), [1e5, inf) m.
constexpr int kErrorBins = 8;
extern const double kErrorBinUpperM[kErrorBins - 1];
struct ErrorBins {
    std::array<int64_t, kErrorBins> count{};
    double max_m = -1.0;  // -1: none
    void add(double err_m);
    void merge(const ErrorBins& o);
    int64_t total() const;
    int64_t at_or_above(double m) const;  // fixes in bins starting at or above m (m must be a bin edge)
};

struct AccuracyCoverage {
    int64_t scored = 0;                    // published fixes with a positive-definite covariance
    std::array<int64_t, 3> inside{};       // ... whose true error is inside the 1/2/3-sigma 3-D bound
    int64_t without_covariance = 0;        // published fixes without one (not scored)
    int64_t limited_refused = 0;           // limited fixes refused for their predicted accuracy (status -19)
    ErrorBins limited_before_full;         // published limited fixes before the trial's first full fix
    ErrorBins limited_after_full;          // ... after it
    double fraction(int k) const;          // inside[k - 1] / scored (0 when nothing was scored)
    void merge(const AccuracyCoverage& o);
};

// Scores one trial: solutions by epoch (time order), truth attitude_t by utime; epochs later than window_s after
// the scenario start are left out (the assessor's window). A fix is published when status is 0 and problem is
// not NONE, with truth at its utime.
AccuracyCoverage score_accuracy(const KeyedSeries<nav_solution_t>& solutions, const KeyedSeries<attitude_t>& truth,
                                double window_s);

// The trial_result_t fields accuracy_* / limited_* from a score, and back (a campaign adds the trials up).
void store_accuracy(const AccuracyCoverage& a, trial_result_t& r);
AccuracyCoverage load_accuracy(const trial_result_t& r);

// JSON (trial results, summary.json) and a one-paragraph text form (sepnav sil, make run):
//   {"fixes", "inside_1sigma" ... "fraction_1sigma" ..., "expected_1sigma" ..., "outside_3sigma", "no_covariance",
//    "limited_refused", "limited_before_first_full": {"fixes", "bins_m", "counts", "max_m"}, "limited_after_first_full"}
nlohmann::json accuracy_to_json(const AccuracyCoverage& a);

// A score as campaign table cells (trials.csv): accuracy_columns() names them (sil_acc_fixes,
// sil_acc_inside_{1,2,3}sigma, sil_acc_no_covariance, sil_limited_refused, sil_limited_{before,after}_full_<lo>m per
// bin by its lower edge and _max_m); accuracy_from_cells reads them back (an empty cell counts 0).
const std::vector<std::string>& accuracy_columns();
std::vector<std::string> accuracy_cells(const AccuracyCoverage& a);
AccuracyCoverage accuracy_from_cells(const std::vector<std::string>& cells);
std::string accuracy_to_text(const AccuracyCoverage& a);
AccuracyCoverage accuracy_from_json(const nlohmann::json& j);  // accuracy_to_json's inverse

}  // namespace sepnav

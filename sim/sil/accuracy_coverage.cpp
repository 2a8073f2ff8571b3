#include "sil/accuracy_coverage.hpp"

#include <cmath>
#include <cstdio>

#include "environment/earth_frames.hpp"
#include "fsw/fsw_status.h"

namespace sepnav {

const double kErrorBinUpperM[kErrorBins - 1] = {10.0, 100.0, 300.0, 1e3, 3e3, 1e4, 1e5};

double chi2_3_cdf(double x)
{
    if (!(x > 0.0)) return 0.0;
    return std::erf(std::sqrt(0.5 * x)) - std::sqrt(2.0 * x / M_PI) * std::exp(-0.5 * x);
}

double expected_coverage(int k) { return chi2_3_cdf(static_cast<double>(k * k)); }

double mahalanobis2(const std::array<double, 6>& c, const Eigen::Vector3d& e)
{
    Eigen::Matrix3d p;
    p << c[0], c[1], c[2], c[1], c[3], c[4], c[2], c[4], c[5];
    if (!p.allFinite()) return -1.0;
    const Eigen::LLT<Eigen::Matrix3d> llt(p);
    if (llt.info() != Eigen::Success || !(llt.matrixL()(0, 0) > 0.0)) return -1.0;
    return e.dot(llt.solve(e));
}

Eigen::Vector3d ecef_to_enu_at(const Eigen::Vector3d& pos_ecef, const Eigen::Vector3d& err_ecef)
{
    const Geodetic g = ecef_to_geodetic(pos_ecef);
    const double sl = std::sin(g.lat_rad), cl = std::cos(g.lat_rad);
    const double so = std::sin(g.lon_rad), co = std::cos(g.lon_rad);
    const Eigen::Vector3d east(-so, co, 0.0), north(-sl * co, -sl * so, cl), up(cl * co, cl * so, sl);
    return {east.dot(err_ecef), north.dot(err_ecef), up.dot(err_ecef)};
}

void ErrorBins::add(double err_m)
{
    int b = 0;
    while (b < kErrorBins - 1 && !(err_m < kErrorBinUpperM[b])) ++b;
    ++count[static_cast<size_t>(b)];
    if (err_m > max_m) max_m = err_m;
}

void ErrorBins::merge(const ErrorBins& o)
{
    for (int b = 0; b < kErrorBins; ++b) count[static_cast<size_t>(b)] += o.count[static_cast<size_t>(b)];
    if (o.max_m > max_m) max_m = o.max_m;
}

int64_t ErrorBins::total() const
{
    int64_t n = 0;
    for (const int64_t c : count) n += c;
    return n;
}

int64_t ErrorBins::at_or_above(double m) const
{
    int64_t n = 0;
    for (int b = 0; b < kErrorBins; ++b) {
        if (b > 0 && kErrorBinUpperM[b - 1] >= m) n += count[static_cast<size_t>(b)];
    }
    return n;
}

double AccuracyCoverage::fraction(int k) const
{
    return scored > 0 ? static_cast<double>(inside[static_cast<size_t>(k - 1)]) / static_cast<double>(scored) : 0.0;
}

void AccuracyCoverage::merge(const AccuracyCoverage& o)
{
    scored += o.scored;
    for (size_t k = 0; k < 3; ++k) inside[k] += o.inside[k];
    without_covariance += o.without_covariance;
    limited_refused += o.limited_refused;
    limited_before_full.merge(o.limited_before_full);
    limited_after_full.merge(o.limited_after_full);
}

AccuracyCoverage score_accuracy(const KeyedSeries<nav_solution_t>& solutions, const KeyedSeries<attitude_t>& truth,
                                double window_s)
{
    AccuracyCoverage a;
    bool had_full = false;
    for (const auto& [epoch, s] : solutions) {
        (void)epoch;
        if (static_cast<double>(s.utime) * 1e-6 > window_s + 1e-9) continue;
        if (s.status == FSW_E_ACCURACY && s.problem == nav_solution_t::PROBLEM_LIMITED) {
            ++a.limited_refused;
            continue;
        }
        const auto it = truth.find(s.utime);
        if (s.status != 0 || s.problem == nav_solution_t::PROBLEM_NONE || it == truth.end()) continue;
        const Eigen::Vector3d pos(s.pos_ecef_m[0], s.pos_ecef_m[1], s.pos_ecef_m[2]);
        const Eigen::Vector3d tru(it->second.r_ecef_m[0], it->second.r_ecef_m[1], it->second.r_ecef_m[2]);
        const Eigen::Vector3d err = pos - tru;
        if (s.problem == nav_solution_t::PROBLEM_LIMITED) {
            (had_full ? a.limited_after_full : a.limited_before_full).add(err.norm());
        } else {
            had_full = true;
        }
        std::array<double, 6> cov{};
        for (size_t k = 0; k < 6; ++k) cov[k] = s.pos_cov_enu_m2[k];
        const double d2 = mahalanobis2(cov, ecef_to_enu_at(pos, err));
        if (d2 < 0.0) {
            ++a.without_covariance;
            continue;
        }
        ++a.scored;
        for (size_t k = 0; k < 3; ++k) {
            const double kk = static_cast<double>((k + 1) * (k + 1));
            if (d2 <= kk) ++a.inside[k];
        }
    }
    return a;
}

void store_accuracy(const AccuracyCoverage& a, trial_result_t& r)
{
    r.accuracy_fixes = a.scored;
    for (size_t k = 0; k < 3; ++k) r.accuracy_inside[k] = a.inside[k];
    r.accuracy_no_covariance = a.without_covariance;
    r.limited_refused = a.limited_refused;
    for (size_t b = 0; b < kErrorBins; ++b) {
        r.limited_before_full_bins[b] = a.limited_before_full.count[b];
        r.limited_after_full_bins[b] = a.limited_after_full.count[b];
    }
    r.limited_before_full_max_m = a.limited_before_full.max_m;
    r.limited_after_full_max_m = a.limited_after_full.max_m;
}

namespace {
nlohmann::json bins_to_json(const ErrorBins& b)
{
    nlohmann::json edges = nlohmann::json::array();
    for (const double e : kErrorBinUpperM) edges.push_back(e);
    return {{"fixes", b.total()}, {"bin_upper_m", edges}, {"counts", b.count}, {"at_or_above_1km", b.at_or_above(1e3)},
            {"max_m", b.max_m}};
}

std::string bins_to_text(const char* what, const ErrorBins& b)
{
    char line[256];
    if (b.total() == 0) {
        std::snprintf(line, sizeof line, "  limited fixes %s: none published\n", what);
        return line;
    }
    std::snprintf(line, sizeof line,
                  "  limited fixes %s: %lld published, %lld below 100 m, %lld at or above 1 km, largest %.0f m\n",
                  what, static_cast<long long>(b.total()), static_cast<long long>(b.count[0] + b.count[1]),
                  static_cast<long long>(b.at_or_above(1e3)), b.max_m);
    return line;
}
}  // namespace

nlohmann::json accuracy_to_json(const AccuracyCoverage& a)
{
    nlohmann::json j;
    j["fixes"] = a.scored;
    for (int k = 1; k <= 3; ++k) {
        const std::string s = std::to_string(k) + "sigma";
        j["inside_" + s] = a.inside[static_cast<size_t>(k - 1)];
        j["fraction_" + s] = a.fraction(k);
        j["expected_" + s] = expected_coverage(k);
    }
    j["outside_3sigma"] = a.scored - a.inside[2];
    j["no_covariance"] = a.without_covariance;
    j["limited_refused"] = a.limited_refused;
    j["limited_before_first_full"] = bins_to_json(a.limited_before_full);
    j["limited_after_first_full"] = bins_to_json(a.limited_after_full);
    return j;
}

AccuracyCoverage accuracy_from_json(const nlohmann::json& j)
{
    AccuracyCoverage a;
    a.scored = j.at("fixes").get<int64_t>();
    for (int k = 1; k <= 3; ++k) a.inside[static_cast<size_t>(k - 1)] = j.at("inside_" + std::to_string(k) + "sigma").get<int64_t>();
    a.without_covariance = j.at("no_covariance").get<int64_t>();
    a.limited_refused = j.at("limited_refused").get<int64_t>();
    for (const auto& [key, e] : {std::make_pair("limited_before_first_full", &a.limited_before_full),
                                 std::make_pair("limited_after_first_full", &a.limited_after_full)}) {
        e->count = j.at(key).at("counts").get<std::array<int64_t, kErrorBins>>();
        e->max_m = j.at(key).at("max_m").get<double>();
    }
    return a;
}

std::string accuracy_to_text(const AccuracyCoverage& a)
{
    char line[320];
    std::snprintf(line, sizeof line,
                  "  accuracy: %lld published fixes scored; true error inside the 1/2/3-sigma 3-D bound: %.1f / %.1f / "
                  "%.1f %% (expected %.1f / %.1f / %.1f %%); %lld outside 3 sigma; %lld without a covariance; %lld "
                  "limited fixes refused for their predicted accuracy\n",
                  static_cast<long long>(a.scored), 100.0 * a.fraction(1), 100.0 * a.fraction(2),
                  100.0 * a.fraction(3), 100.0 * expected_coverage(1), 100.0 * expected_coverage(2),
                  100.0 * expected_coverage(3), static_cast<long long>(a.scored - a.inside[2]),
                  static_cast<long long>(a.without_covariance), static_cast<long long>(a.limited_refused));
    return std::string(line) + bins_to_text("before the first full fix", a.limited_before_full) +
           bins_to_text("after it", a.limited_after_full);
}

const std::vector<std::string>& accuracy_columns()
{
    static const std::vector<std::string> c = [] {
        std::vector<std::string> v = {"sil_acc_fixes", "sil_acc_inside_1sigma", "sil_acc_inside_2sigma",
                                      "sil_acc_inside_3sigma", "sil_acc_no_covariance", "sil_limited_refused"};
        for (const char* when : {"before", "after"}) {
            for (int b = 0; b < kErrorBins; ++b) {
                const double lo = b == 0 ? 0.0 : kErrorBinUpperM[b - 1];
                v.push_back(std::string("sil_limited_") + when + "_full_" + std::to_string(static_cast<long>(lo)) + "m");
            }
            v.push_back(std::string("sil_limited_") + when + "_full_max_m");
        }
        return v;
    }();
    return c;
}

std::vector<std::string> accuracy_cells(const AccuracyCoverage& a)
{
    std::vector<std::string> c = {std::to_string(a.scored), std::to_string(a.inside[0]), std::to_string(a.inside[1]),
                                  std::to_string(a.inside[2]), std::to_string(a.without_covariance),
                                  std::to_string(a.limited_refused)};
    for (const ErrorBins* e : {&a.limited_before_full, &a.limited_after_full}) {
        for (const int64_t n : e->count) c.push_back(std::to_string(n));
        char m[32];
        std::snprintf(m, sizeof m, "%.17g", e->max_m);
        c.emplace_back(m);
    }
    return c;
}

AccuracyCoverage accuracy_from_cells(const std::vector<std::string>& cells)
{
    AccuracyCoverage a;
    if (cells.size() != accuracy_columns().size()) return a;
    size_t i = 0;
    const auto num = [&cells, &i]() { const std::string& s = cells[i++]; return s.empty() ? 0.0 : std::stod(s); };
    const auto cnt = [&num]() { return static_cast<int64_t>(num()); };
    a.scored = cnt();
    for (size_t k = 0; k < 3; ++k) a.inside[k] = cnt();
    a.without_covariance = cnt();
    a.limited_refused = cnt();
    for (ErrorBins* e : {&a.limited_before_full, &a.limited_after_full}) {
        for (int64_t& n : e->count) n = cnt();
        const std::string& m = cells[i++];
        e->max_m = m.empty() ? -1.0 : std::stod(m);
    }
    return a;
}

AccuracyCoverage load_accuracy(const trial_result_t& r)
{
    AccuracyCoverage a;
    a.scored = r.accuracy_fixes;
    for (size_t k = 0; k < 3; ++k) a.inside[k] = r.accuracy_inside[k];
    a.without_covariance = r.accuracy_no_covariance;
    a.limited_refused = r.limited_refused;
    for (size_t b = 0; b < kErrorBins; ++b) {
        a.limited_before_full.count[b] = r.limited_before_full_bins[b];
        a.limited_after_full.count[b] = r.limited_after_full_bins[b];
    }
    a.limited_before_full.max_m = r.limited_before_full_max_m;
    a.limited_after_full.max_m = r.limited_after_full_max_m;
    return a;
}

}  // namespace sepnav

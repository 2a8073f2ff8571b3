#include "sil/assessor.hpp"

#include <algorithm>
#include <cmath>

#include "sil/accuracy_coverage.hpp"
#include "sil/first_fix.hpp"

namespace sepnav {

namespace {
// One solution against the truth at its epoch: the single rule finish() and decided() share.
struct EpochScore {
    bool has_fix = false;  // a solved problem with truth to compare
    double err = -1.0;     // 3-D error against truth, m (when has_fix)
};

EpochScore score_epoch(const nav_solution_t& s, const KeyedSeries<attitude_t>& truth)
{
    EpochScore e;
    // Truth at the measurement epoch: the simulator publishes attitude_t with the same utime.
    const auto it = truth.find(s.utime);
    e.has_fix = s.status == 0 && s.problem != nav_solution_t::PROBLEM_NONE && it != truth.end();
    if (e.has_fix) {
        double d2 = 0.0;
        for (int i = 0; i < 3; ++i) {
            const double d = s.pos_ecef_m[i] - it->second.r_ecef_m[i];
            d2 += d * d;
        }
        e.err = std::sqrt(d2);
    }
    return e;
}

// Problem p (0 limited, 1 full) mode m feasible at this epoch; a fix serves it (a full fix serves the limited
// problem too).
bool feasible_in(const nav_solution_t& s, int p, int m) { return p == 0 ? s.limited_feasible[m] : s.full_feasible[m]; }
bool serves(const nav_solution_t& s, const EpochScore& e, int p)
{
    return e.has_fix && s.problem >= (p == 0 ? nav_solution_t::PROBLEM_LIMITED : nav_solution_t::PROBLEM_FULL);
}
}  // namespace

void Assessor::reset(int32_t trial, const AssessorOptions& opt)
{
    opt_ = opt;
    reset(trial);
}

void Assessor::reset(int32_t trial)
{
    trial_ = trial;
    truth_.clear();
    solutions_.clear();
    references_.clear();
    duplicates_ = 0;
    stopped_at_s_ = -1.0;
    for (bool& b : success_) b = false;
    fixed_[0] = fixed_[1] = false;
    decided_ = false;
}

void Assessor::on_truth(const attitude_t& a)
{
    if (a.trial == trial_) truth_[a.utime] = a;
}

void Assessor::on_solution(const nav_solution_t& s)
{
    if (s.trial != trial_) return;
    if (!solutions_.emplace(s.epoch, s)) {
        ++duplicates_;
        return;
    }
    if (decided_ || static_cast<double>(s.utime) * 1e-6 > opt_.window_s + 1e-9) return;
    const EpochScore e = score_epoch(s, truth_);
    const bool within = e.has_fix && e.err <= opt_.first_fix_threshold_m;
    fixed_[0] = fixed_[0] || within;
    fixed_[1] = fixed_[1] || (within && s.problem == nav_solution_t::PROBLEM_FULL);
    bool all = fixed_[0] && fixed_[1];
    for (int p = 0; p < 2; ++p) {
        const double threshold = p == 0 ? opt_.limited_threshold_m : opt_.full_threshold_m;
        for (int m = 0; m < 3; ++m) {
            bool& ok = success_[p * 3 + m];
            ok = ok || (feasible_in(s, p, m) && serves(s, e, p) && std::isfinite(e.err) && e.err < threshold);
            all = all && ok;
        }
    }
    decided_ = all;
}

void Assessor::on_reference(int64_t epoch, int64_t utime, const Eigen::Vector3d& pos_ecef_m)
{
    references_.emplace(epoch, std::make_pair(utime, pos_ecef_m));
}

trial_result_t Assessor::finish(int64_t epochs_published, int64_t missed_epochs) const
{
    trial_result_t r{};
    r.trial = trial_;
    r.epochs = epochs_published;
    r.solutions = static_cast<int64_t>(solutions_.size());
    r.missed_epochs = missed_epochs;
    int64_t window_epochs = 0;
    int64_t feasible[6] = {0};
    int64_t with_error[6] = {0};
    double sum[6] = {0}, sum2[6] = {0}, emax[6] = {0};
    for (int k = 0; k < 6; ++k) {
        r.success[k] = false;
        r.first_feasible_s[k] = -1.0;
    }
    int64_t last_utime = 0;
    const double end_s = stopped_at_s_ >= 0.0 ? std::min(stopped_at_s_, opt_.window_s) : opt_.window_s;
    FirstFixTracker first_fix[2] = {FirstFixTracker(end_s), FirstFixTracker(end_s)};  // any, full
    for (const auto& [epoch, s] : solutions_) {
        (void)epoch;
        last_utime = std::max(last_utime, s.utime);
        const double t_s = static_cast<double>(s.utime) * 1e-6;
        if (t_s > opt_.window_s + 1e-9) continue;
        ++window_epochs;
        const EpochScore e = score_epoch(s, truth_);
        const bool within = e.has_fix && e.err <= opt_.first_fix_threshold_m;
        first_fix[0].add(t_s, within);
        first_fix[1].add(t_s, within && s.problem == nav_solution_t::PROBLEM_FULL);
        for (int p = 0; p < 2; ++p) {
            const bool fix_serves = serves(s, e, p);
            const double threshold = p == 0 ? opt_.limited_threshold_m : opt_.full_threshold_m;
            for (int m = 0; m < 3; ++m) {
                const int k = p * 3 + m;
                if (!feasible_in(s, p, m)) continue;
                ++feasible[k];
                if (r.first_feasible_s[k] < 0.0) r.first_feasible_s[k] = t_s;
                if (fix_serves && std::isfinite(e.err)) {
                    ++with_error[k];
                    sum[k] += e.err;
                    sum2[k] += e.err * e.err;
                    emax[k] = std::max(emax[k], e.err);
                    if (e.err < threshold) r.success[k] = true;
                }
            }
        }
    }
    for (int k = 0; k < 6; ++k) {
        r.feasible_fraction[k] = window_epochs > 0 ? static_cast<double>(feasible[k]) / window_epochs : 0.0;
        if (with_error[k] > 0) {
            r.error_mean_m[k] = sum[k] / static_cast<double>(with_error[k]);
            r.error_rms_m[k] = std::sqrt(sum2[k] / static_cast<double>(with_error[k]));
            r.error_max_m[k] = emax[k];
        } else {
            r.error_mean_m[k] = r.error_rms_m[k] = r.error_max_m[k] = -1.0;
        }
    }
    r.utime = last_utime;
    r.first_fix_threshold_m = opt_.first_fix_threshold_m;
    for (int p = 0; p < 2; ++p) {
        r.first_fix_s[p] = first_fix[p].first_s();
        r.longest_outage_s[p] = first_fix[p].longest_outage_s();
    }

    // Reference solution: against truth, and against the fsw's full fixes of the same epochs.
    double ref2 = 0.0, refmax = 0.0, d2 = 0.0, dmax = 0.0;
    int64_t nref = 0, npair = 0;
    for (const auto& [epoch, ref] : references_) {
        const auto it = truth_.find(ref.first);
        if (it == truth_.end()) continue;
        const Eigen::Vector3d truth_pos(it->second.r_ecef_m[0], it->second.r_ecef_m[1], it->second.r_ecef_m[2]);
        const double e = (ref.second - truth_pos).norm();
        ++nref;
        ref2 += e * e;
        refmax = std::max(refmax, e);
        const auto sit = solutions_.find(epoch);
        if (sit != solutions_.end() && sit->second.status == 0 &&
            sit->second.problem == nav_solution_t::PROBLEM_FULL) {
            const Eigen::Vector3d fsw(sit->second.pos_ecef_m[0], sit->second.pos_ecef_m[1], sit->second.pos_ecef_m[2]);
            const double d = (fsw - ref.second).norm();
            ++npair;
            d2 += d * d;
            dmax = std::max(dmax, d);
        }
    }
    r.reference_fixes = nref;
    r.reference_error_rms_m = nref ? std::sqrt(ref2 / static_cast<double>(nref)) : -1.0;
    r.reference_error_max_m = nref ? refmax : -1.0;
    r.fsw_reference_pairs = npair;
    r.fsw_minus_reference_rms_m = npair ? std::sqrt(d2 / static_cast<double>(npair)) : -1.0;
    r.fsw_minus_reference_max_m = npair ? dmax : -1.0;
    store_accuracy(score_accuracy(solutions_, truth_, opt_.window_s), r);
    return r;
}

}  // namespace sepnav

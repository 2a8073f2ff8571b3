// The assessor: scores a trial's nav_solution_t stream against the truth attitude_t stream for limited/full x
// hot/warm/cold (issue 5, "Assessor"). A pure model: feed it messages in any order, then finish().
//   success[p][m]: at some epoch inside the window the case was feasible and the epoch's fix (a full fix serves
//   the limited problem too) was within the problem's error threshold of truth;
//   first_feasible_s: first epoch time (since separation) the case was feasible;
//   feasible_fraction: feasible epochs over window epochs; error statistics over feasible epochs with a fix;
//   first_fix_s / longest_outage_s: the time to the first fix within first_fix_threshold_m of truth, either problem
//   and full, and the longest outage after it (sil/first_fix.hpp).
// decided(): the trial's reported outcomes can no longer change (the campaign's early stop, issue 15.2): all six
//   cases succeeded (so their first-feasible times are set: a success is a feasible epoch) and both first fixes
//   within the threshold have happened. The rest of the window then moves only the feasible fractions, the error
//   statistics, the longest outage, the accuracy counts and the reference's statistics (docs/campaign.md).
#pragma once

#include <cstdint>
#include <map>
#include <utility>

#include <Eigen/Dense>

#include "lcmtypes/sepnav/attitude_t.hpp"
#include "lcmtypes/sepnav/nav_solution_t.hpp"
#include "lcmtypes/sepnav/trial_result_t.hpp"
#include "sil/keyed_series.hpp"

namespace sepnav {

struct AssessorOptions {
    double window_s = 5400.0;             // trial window from separation (default: one orbital period, set by caller)
    double full_threshold_m = 100.0;      // fix error below which the full problem counts as solved
    double limited_threshold_m = 1000.0;  // ... the limited problem
    double first_fix_threshold_m = 100.0; // a fix within this error counts for the time to first fix (first_fix.hpp)
};

class Assessor {
public:
    explicit Assessor(const AssessorOptions& opt = {}) : opt_(opt) {}

    void reset(int32_t trial);
    // A new trial with new options; the message buffers of earlier trials are kept (no allocation per trial).
    void reset(int32_t trial, const AssessorOptions& opt);
    void on_truth(const attitude_t& a);
    void on_solution(const nav_solution_t& s);
    // An independent reference position for an epoch (Ceres, reference_fix.hpp).
    void on_reference(int64_t epoch, int64_t utime, const Eigen::Vector3d& pos_ecef_m);
    // The trial was stopped at t_s (since separation; the last epoch run) before its window's end: the longest
    // outage is counted up to it instead of the window's end.
    void stopped_at(double t_s) { stopped_at_s_ = t_s; }
    // Scores what arrived. epochs_published and missed_epochs come from the lockstep publisher.
    trial_result_t finish(int64_t epochs_published, int64_t missed_epochs) const;
    bool decided() const { return decided_; }

    int64_t solutions() const { return static_cast<int64_t>(solutions_.size()); }
    int64_t duplicates() const { return duplicates_; }

private:
    AssessorOptions opt_;
    int32_t trial_ = -1;
    KeyedSeries<attitude_t> truth_;           // by utime
    KeyedSeries<nav_solution_t> solutions_;   // by epoch (a duplicate keeps the first)
    std::map<int64_t, std::pair<int64_t, Eigen::Vector3d>> references_;  // epoch -> (utime, position)
    int64_t duplicates_ = 0;
    double stopped_at_s_ = -1.0;
    // decided(): what on_solution has seen so far of the six successes and the two first fixes.
    bool success_[6] = {false, false, false, false, false, false};
    bool fixed_[2] = {false, false};
    bool decided_ = false;
};

}  // namespace sepnav

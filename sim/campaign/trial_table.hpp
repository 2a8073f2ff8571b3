// The per-trial table of a campaign (DIR/trials.csv): one typed TrialRow per trial with every drawn parameter and
// every outcome of each estimator run, and its CSV form. The column list (name, type, member) is in one place,
// trial_table.cpp; an estimator not run has empty cells. Numbers are written with 17 significant digits, which
// read back to the same double, so a resumed campaign keeps its rows byte for byte.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "campaign/cone_estimator.hpp"
#include "lcmtypes/sepnav/trial_result_t.hpp"
#include "sil/lockstep.hpp"
#include "sil/accuracy_coverage.hpp"

namespace sepnav {

// The draws of sim/separation and the GNSS epoch (both estimators).
struct DrawCells {
    double epoch_offset_s = 0.0;
    int gps_week_start = 0;
    double gps_tow_start_s = 0.0, orbital_period_s = 0.0, window_s = 0.0;
    std::array<double, 3> stage_omega_rad_s{}, sep_error_rad_s{};
    double jx_kgm2 = 0.0, jn_kgm2 = 0.0, raan_rad = 0.0, arg_latitude_rad = 0.0;
    double alpha0_eq1_rad = 0.0, angle_of_attack0_rad = 0.0, alpha_k_rad = 0.0, psi_dot_rad_s = 0.0, phi_dot_rad_s = 0.0;
    std::array<double, 3> ns_omega_rad_s{};
    double alpha_max_eq10_rad = 0.0;  // NaN (an empty cell) without a restoring moment
};

struct ConeCells {
    ConeAxis axis = ConeAxis::Momentum;
    double alpha_deg = 0.0, delta_c_deg = 0.0;
    std::array<double, kOutcomes> critical_deg{};
    std::array<bool, kOutcomes> success{};
};

struct SilCells {
    int64_t epochs = 0, solutions = 0, missed_epochs = 0;
    std::array<bool, kOutcomes> success{};
    std::array<double, kOutcomes> first_feasible_s{}, error_rms_m{};
    // Time to first fix (issue 14, trial_result_t; sil/first_fix.hpp): the threshold, and [0] either problem,
    // [1] a full fix: seconds from separation to the first fix within it and the longest outage after it (-1: never).
    // Without a trial result (an invalid trial) the threshold is NaN (an empty cell) and the times -1.
    double first_fix_threshold_m = 0.0;
    std::array<double, 2> first_fix_s{}, longest_outage_s{};
    // The early stop (issue 15.2): the time of the last epoch run when the trial ended once its outcomes were
    // decided, -1 when it ran its whole window (the feasible fractions, error statistics, longest outage and
    // accuracy cells cover the epochs run).
    double stopped_at_s = -1.0;
    // The loop's account (sil/lockstep.hpp): an invalid trial lost data and is never scored into P (issue 17.6).
    bool valid = true;
    int64_t answered_epochs = 0, corrupted_epochs = 0;
    int64_t faults_injected = 0;
    std::string invalid_reason;     // empty when valid; never holds a comma
    std::string inputs_fnv1a64;     // fingerprint of the SIL's inputs (fsw configuration, fault injection)
    // The stated accuracy's score (issue 18), one cell per accuracy_columns() entry (sil/accuracy_coverage.hpp).
    std::vector<std::string> accuracy;
};

struct TrialRow {
    std::uint64_t trial = 0;
    std::uint64_t seed = 0;
    std::string scenario_fnv1a64;  // FNV-1a of the scenario text (campaign.json), so rows of another are recognised
    DrawCells draw;
    std::optional<ConeCells> cone;
    std::optional<SilCells> sil;
};

std::string format_number(double v);  // %.17g, "inf"/"-inf"; NaN is an empty cell

void fill_draw(TrialRow& row, std::uint64_t seed, const std::string& scenario_fingerprint, const TrialDraw& d);
void fill_cone(TrialRow& row, const ConeOutcome& c);
// The assessor's result and the loop's account of the trial; inputs: the SIL inputs' fingerprint.
// stopped_at_s: TrialRunResult::stopped_at_s.
void fill_sil(TrialRow& row, const trial_result_t& r, const LoopAccount& loop, const std::string& inputs_fnv1a64,
              double stopped_at_s = -1.0);
AccuracyCoverage accuracy_of_row(const TrialRow& row);  // the sil_acc_* / sil_limited_* cells (issue 18)

const std::vector<std::string>& trial_columns();
std::string csv_header();
std::string csv_line(const TrialRow& row);

struct DroppedLine {
    std::size_t line = 0;   // 1-based line number in the file (0: not from a file)
    std::string why;
};

// One line of cells back into a row; false (and why) when it is not a complete row of this version.
bool parse_trial_row(const std::string& line, TrialRow& row, std::string* why);

struct TrialCsv {
    std::map<std::uint64_t, TrialRow> rows;  // a repeated trial keeps the later row
    std::vector<DroppedLine> dropped;        // lines that are not complete rows (a run killed mid-write)
};
// Reads a trials.csv written by this version: the header must match trial_columns() (else an error naming the
// file and the first differing column). A missing file is an empty table.
TrialCsv read_trial_csv(const std::string& path);

}  // namespace sepnav

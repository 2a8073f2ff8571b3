// The Monte Carlo campaign (issue 6): trials 0..N-1 of a scenario, each depending only on (seed, trial), run on J
// worker threads (each with its own in-process SIL loop on its own local bus), resumable from the
// output folder, with a progress bar on a terminal and periodic lines otherwise.
//
// Output folder:
//   trials.csv      one row per trial (campaign/trial_table.hpp), sorted by trial when the campaign ends
//   campaign.json   what the rows depend on (seed, scenario, data files, code version; the SIL's fsw configuration
//                   and fault injection), checked on resume: a mismatch is refused, naming what differs
//   cone_table.csv  P(A | delta_c) on a grid with P(delta_c) (cone estimator)
//   summary.json    {"trials", "probabilities", "ci95" (Wilson), "estimators", "scenario", "code_version", ...}
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

namespace sepnav {

struct CampaignOptions {
    std::string scenario_path;  // empty: the defaults
    std::uint64_t trials = 100;
    int jobs = 1;
    std::uint64_t seed = 1;
    std::string out_dir = "campaign-out";
    std::string estimator;      // empty: the scenario's [campaign] estimator
    std::string fsw_config;     // fsw_node --config file for the SIL estimator
    std::string inject;         // fault injection of the SIL estimator's loop (sil/fault_injection.hpp spec)
    bool allow_code_change = false;  // resume a folder started by another code version
    bool full_window = false;   // the SIL estimator runs every trial's whole window (overrides sil_early_stop)
    std::string cone_memo_dir;  // cone memo folder (campaign/cone_memo.hpp); empty: none
    double progress_interval_s = 10.0;  // plain progress lines (not a terminal)
    int progress = -1;          // -1 auto (isatty(stderr)), 0 plain lines, 1 bar
    bool quiet = false;         // no progress at all
    std::FILE* progress_stream = stderr;
};

struct CampaignResult {
    nlohmann::json summary;
    std::uint64_t trials_invalid = 0;  // SIL trials whose loop lost data (never scored into P)
    std::uint64_t trials_run = 0;      // computed in this invocation (the others were resumed)
    std::uint64_t trials_resumed = 0;
    std::uint64_t cone_memo_hits = 0;   // trials whose critical cosines came from the cone memo (this rank)
    std::uint64_t cone_memo_added = 0;  // computed and written to it (this rank)
    double wall_s = 0.0;
};

// Throws std::runtime_error (bad folder, mismatched resume) and io::ScenarioError (bad scenario).
CampaignResult run_campaign(const CampaignOptions& opt);

// The 2 x 3 table with CIs as text, for the console.
std::string format_summary_table(const nlohmann::json& summary);

// Code version compiled in (PROJECT_VERSION-git describe --dirty, refreshed at every build).
const char* code_version();

}  // namespace sepnav

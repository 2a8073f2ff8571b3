// sepnav campaign: a Monte Carlo campaign of a scenario (issue 6) with the paper's cone estimator, the SIL (the
// fsw through the in-process loop) or both; trials.csv and summary.json in --out (sim/campaign/campaign_runner.hpp).
// Under `mpirun -n K` the trials are sharded over the ranks and rank 0 writes the outputs (docs/campaign.md).
// Exit status 3 (kExitInvalidTrials) when some SIL trial's loop lost data (issue 17.6).
#include <cstdio>
#include <memory>
#include <thread>

#include "app/command_registry.hpp"
#include "campaign/campaign_runner.hpp"

namespace sepnav::app {
namespace {

void run(const CampaignOptions& o, bool json)
{
    CampaignResult r;
    try {
        r = run_campaign(o);
    } catch (const std::runtime_error& e) {
        // Scenario and folder errors name the file, line, key or value; report them as usage errors (exit 2).
        throw UsageError(e.what());
    }
    if (r.summary.is_null()) return;  // an MPI rank other than 0: rank 0 merges and reports
    if (json) {
        std::printf("%s\n", r.summary.dump(2).c_str());
    } else {
        std::printf("%s", format_summary_table(r.summary).c_str());
        const auto& est = r.summary.at("estimators");
        std::printf("%llu trials run, %llu resumed, %.1f s; outputs in %s (trials.csv, summary.json%s%s)\n",
                    static_cast<unsigned long long>(r.trials_run), static_cast<unsigned long long>(r.trials_resumed),
                    r.wall_s, o.out_dir.c_str(), est.contains("cone") ? ", cone_table.csv" : "",
                    est.contains("sil") ? ", first_fix_cdf.csv" : "");
    }
    std::fflush(stdout);
    if (r.trials_invalid > 0) {
        std::fprintf(stderr,
                     "campaign: %llu SIL trials invalid: their loop lost data (trials.csv sil_valid = 0, "
                     "sil_invalid_reason); they are counted apart and not scored (exit status %d)\n",
                     static_cast<unsigned long long>(r.trials_invalid), kExitInvalidTrials);
        throw CLI::RuntimeError(kExitInvalidTrials);
    }
}

void setup(CLI::App& parent)
{
    auto o = std::make_shared<CampaignOptions>();
    auto json = std::make_shared<bool>(false);
    auto plain = std::make_shared<bool>(false);
    const unsigned hw = std::thread::hardware_concurrency();
    o->jobs = hw ? static_cast<int>(hw) : 1;
    CLI::App* sub = parent.add_subcommand("campaign", "Monte Carlo campaign: probability of the limited/full fix in hot/warm/cold modes");
    sub->add_option("--scenario", o->scenario_path, "scenario TOML (sim/scenarios/campaign/*.toml; default: the paper's defaults)");
    sub->add_option("--trials", o->trials, "number of trials (trial i depends only on (seed, i))")->required()->check(CLI::PositiveNumber);
    sub->add_option("--jobs,-j", o->jobs, "worker threads (default: the machine's cores)")->check(CLI::Range(1, 1024));
    sub->add_option("--seed", o->seed, "campaign seed");
    sub->add_option("--out", o->out_dir, "output folder; finished trials already in its trials.csv are kept")->capture_default_str();
    sub->add_option("--estimator", o->estimator, "cone | sil | both (default: the scenario's [campaign] estimator)")
        ->check(CLI::IsMember({"cone", "sil", "both"}));
    sub->add_option("--fsw-config", o->fsw_config, "fsw configuration file (fsw_node --config format) for the SIL estimator");
    sub->add_option("--inject", o->inject,
                    "fault injection in the SIL estimator's loop: drop=P,corrupt=P,delay=P,reorder=P[,channels=A+B]"
                    "[,epochs=A-B][,seed=S] (docs/sil.md); trials that lose data are marked invalid");
    sub->add_flag("--full-window", o->full_window,
                  "SIL estimator: run every trial's whole window instead of stopping once its outcomes are decided "
                  "(the feasible fractions, error statistics, longest outage and accuracy counts then cover the whole window)");
    sub->add_option("--cone-memo", o->cone_memo_dir,
                    "folder of the cone memo: trials' critical cone angles kept under a key of exactly what their "
                    "geometry depends on, so campaigns sharing trials' geometry compute it once (docs/campaign.md)");
    sub->add_flag("--allow-code-change", o->allow_code_change,
                  "resume a folder started by another code version (its rows are kept as they are)");
    sub->add_option("--progress-interval", o->progress_interval_s, "seconds between plain progress lines")
        ->check(CLI::PositiveNumber & finite_number());
    sub->add_flag("--plain-progress", *plain, "periodic progress lines even on a terminal");
    sub->add_flag("--quiet", o->quiet, "no progress output");
    sub->add_flag("--json", *json, "print summary.json instead of the table");
    sub->callback([o, json, plain] {
        if (*plain) o->progress = 0;
        run(*o, *json);
    });
}

const bool registered = register_command("campaign", &setup);

}  // namespace
}  // namespace sepnav::app

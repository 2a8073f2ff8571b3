#include "campaign/campaign_runner.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "campaign/campaign_config.hpp"
#include "campaign/campaign_store.hpp"
#include "campaign/cone_estimator.hpp"
#include "campaign/cone_memo.hpp"
#include "campaign/estimator_summary.hpp"
#include "campaign/first_fix_summary.hpp"
#include "campaign/sil_estimator.hpp"
#include "campaign/trial_scheduler.hpp"
#include "campaign/trial_table.hpp"
#include "io/physics_keys.hpp"
#include "sil/fsw_config_file.hpp"
#include "sil/sil_config.hpp"

extern "C" {
#include "fsw/fsw_config_table.h"
}

#include "sepnav_code_version.h"  // generated at build time (cmake/SepnavCodeVersion.cmake)

namespace sepnav {

using Clock = std::chrono::steady_clock;

const char* code_version() { return SEPNAV_CODE_VERSION; }

namespace {

bool read_text(const std::string& path, std::string& out)
{
    std::ifstream f(path, std::ios::binary);
    if (!f) return false;
    std::ostringstream ss;
    ss << f.rdbuf();
    out = ss.str();
    return static_cast<bool>(f) || f.eof();
}

std::string read_scenario_text(const std::string& path)
{
    std::string text;
    if (!read_text(path, text)) throw std::runtime_error("campaign: cannot read scenario '" + path + "'");
    return text;
}

// The data files the scenario names (every key called `file` or `*_file`), by their content: an almanac or an
// antenna table edited between two runs changes the trials as much as the scenario text does.
FingerprintPart data_files_part(const io::Scenario& sc, const io::ScenarioSchema& schema)
{
    FingerprintPart p{"data files", "", ""};
    for (const std::string& section : schema.sections())
        for (const io::KeySpec& k : schema.keys(section)) {
            const bool file_key = k.key == "file" || (k.key.size() > 5 && k.key.compare(k.key.size() - 5, 5, "_file") == 0);
            if (!file_key || k.type != io::ValueType::String) continue;
            std::string path = sc.get_string(section, k.key);
            if (path.empty()) continue;
            if (path.front() != '/' && !sc.base_dir().empty()) path = sc.base_dir() + "/" + path;
            std::string content;
            const std::string hash = read_text(path, content) ? hex64(fnv1a64(content)) : "unreadable";
            p.value += "[" + section + "] " + k.key + "=" + hash + ";";
            p.about += (p.about.empty() ? "" : ", ") + path + " (" + hash + ")";
        }
    if (p.about.empty()) p.about = "none";
    return p;
}

// The fsw configuration the SIL runs, by value: the defaults, --fsw-config and the scenario's modes applied, read
// key by key through the fsw's configuration table (every runtime setting; no padding bytes).
std::string config_fingerprint(const fsw_nav_config_t& cfg)
{
    std::string all;
    char b[64];
    for (int i = 0; i < fsw_config_field_count(); ++i) {
        std::snprintf(b, sizeof b, "=%.17g;", fsw_config_field_get(&cfg, i));
        all += fsw_config_field(i)->key;
        all += b;
    }
    return hex64(fnv1a64(all));
}

std::string format_duration(double s)
{
    if (!std::isfinite(s) || s < 0) return "--";
    const long t = std::lround(s);
    char b[32];
    if (t >= 3600)
        std::snprintf(b, sizeof b, "%ldh%02ldm", t / 3600, (t / 60) % 60);
    else if (t >= 60)
        std::snprintf(b, sizeof b, "%ldm%02lds", t / 60, t % 60);
    else
        std::snprintf(b, sizeof b, "%lds", t);
    return b;
}

class Progress {
public:
    Progress(const CampaignOptions& o, std::uint64_t total, std::uint64_t done0)
        : out_(o.progress_stream), total_(total), done0_(done0), interval_(o.progress_interval_s), quiet_(o.quiet)
    {
        bar_ = o.progress < 0 ? (out_ && isatty(fileno(out_))) : o.progress == 1;
        start_ = last_ = Clock::now();
    }
    void update(std::uint64_t done_now, bool final = false)
    {
        if (quiet_ || !out_) return;
        const auto now = Clock::now();
        const double since_last = std::chrono::duration<double>(now - last_).count();
        if (!final && since_last < (bar_ ? 0.2 : interval_)) return;
        last_ = now;
        const double el = std::chrono::duration<double>(now - start_).count();
        const std::uint64_t ran = done_now - done0_;
        const double rate = el > 0 ? ran / el : 0.0;
        const double eta = rate > 0 ? (total_ - done_now) / rate : NAN;
        if (bar_) {
            const int width = 30;
            const int fill = total_ ? static_cast<int>(width * done_now / total_) : width;
            std::string b(static_cast<std::size_t>(fill), '#');
            b.resize(width, '.');
            std::fprintf(out_, "\r[%s] %llu/%llu  %.1f trials/s  ETA %s   ", b.c_str(),
                         static_cast<unsigned long long>(done_now), static_cast<unsigned long long>(total_), rate,
                         format_duration(eta).c_str());
            if (final) std::fprintf(out_, "\n");
        } else {
            std::fprintf(out_, "campaign: %llu/%llu trials (%.0f%%), %.1f trials/s, elapsed %s, ETA %s\n",
                         static_cast<unsigned long long>(done_now), static_cast<unsigned long long>(total_),
                         total_ ? 100.0 * done_now / total_ : 100.0, rate, format_duration(el).c_str(),
                         format_duration(eta).c_str());
        }
        std::fflush(out_);
    }

private:
    std::FILE* out_;
    std::uint64_t total_, done0_;
    double interval_;
    bool quiet_;
    bool bar_ = false;
    Clock::time_point start_, last_;
};

// One worker thread's estimators: its own atmosphere model and, for the SIL, its own loop.
class CampaignWorker : public TrialWorker {
public:
    CampaignWorker(const TrialConfig& physics, const SilConfig& sil, const ConeEstimator* cone, ConeMemo* memo,
                   const SilEstimatorSettings* sil_settings, std::uint64_t seed, const std::string& fingerprint)
        : physics_(physics), sil_(sil), cone_(cone), memo_(memo), seed_(seed), fingerprint_(fingerprint),
          atmosphere_(make_atmosphere(physics.atmosphere))
    {
        if (sil_settings) sil_est_ = std::make_unique<SilEstimator>(physics, sil, *sil_settings);
    }
    void run(std::uint64_t trial, TrialRow& row) override
    {
        const TrialDraw d = draw_trial_context(physics_, sil_, *atmosphere_, seed_, trial);
        fill_draw(row, seed_, fingerprint_, d);
        if (cone_ && !row.cone) fill_cone(row, cone_->evaluate(d, memo_));
        if (sil_est_ && !row.sil) sil_est_->evaluate(trial, row);
    }

private:
    const TrialConfig& physics_;
    const SilConfig& sil_;
    const ConeEstimator* cone_;
    ConeMemo* memo_;
    std::uint64_t seed_;
    const std::string& fingerprint_;
    std::shared_ptr<const AtmosphereModel> atmosphere_;
    std::unique_ptr<SilEstimator> sil_est_;
};

}  // namespace

CampaignResult run_campaign(const CampaignOptions& opt)
{
    const auto t_start = Clock::now();
    if (opt.trials == 0) throw std::runtime_error("campaign: --trials must be at least 1");
    if (opt.jobs < 1) throw std::runtime_error("campaign: --jobs must be at least 1");
    if (opt.trials > static_cast<std::uint64_t>(INT32_MAX)) throw std::runtime_error("campaign: too many trials");

    const io::ScenarioSchema schema = campaign_schema();
    const std::string text = opt.scenario_path.empty() ? std::string() : read_scenario_text(opt.scenario_path);
    const io::Scenario sc = opt.scenario_path.empty() ? io::default_scenario(schema) : io::load_scenario(opt.scenario_path, schema);
    const TrialConfig physics = io::trial_config_from(sc);
    const SilConfig sil = sil_config_from(sc);
    const CampaignConfig cc = campaign_config_from(sc);
    const std::string estimator = opt.estimator.empty() ? cc.estimator : opt.estimator;
    if (estimator != "cone" && estimator != "sil" && estimator != "both")
        throw std::runtime_error("campaign: --estimator '" + estimator + "' is not cone, sil or both");
    const bool want_cone = estimator != "sil", want_sil = estimator != "cone";
    const std::string scenario_name = opt.scenario_path.empty() ? "defaults" : opt.scenario_path;

    // Configuration errors before the output folder is touched.
    std::unique_ptr<ConeEstimator> cone;
    if (want_cone) cone = std::make_unique<ConeEstimator>(physics, sil, cc);
    std::unique_ptr<ConeMemo> memo;
    if (cone && !opt.cone_memo_dir.empty()) memo = std::make_unique<ConeMemo>(opt.cone_memo_dir, cone->memo_fingerprint());
    SilEstimatorSettings sil_settings;
    fsw_nav_config_default(&sil_settings.fsw);
    if (!opt.fsw_config.empty()) sil_settings.fsw = load_fsw_config_file(opt.fsw_config);
    // Modes given in the scenario apply to both estimators: the fsw's continuity thresholds follow them.
    if (cc.modes_given) {
        sil_settings.fsw.mode_threshold_s[0] = cc.hot_s;
        sil_settings.fsw.mode_threshold_s[1] = cc.warm_s;
        sil_settings.fsw.mode_threshold_s[2] = cc.cold_s;
    }
    sil_settings.run = TrialRunOptions::from(sil, scenario_name, opt.seed);
    sil_settings.run.reference_every = cc.sil_reference_every;
    sil_settings.early_stop = cc.sil_early_stop && !opt.full_window;
    try {
        if (!opt.inject.empty()) sil_settings.faults = parse_fault_spec(opt.inject);
    } catch (const std::invalid_argument& e) {
        throw std::runtime_error(std::string("campaign: ") + e.what());
    }
    if (sil_settings.faults.active() && !want_sil)
        throw std::runtime_error("campaign: --inject faults the SIL estimator's loop; this run has --estimator " + estimator);

    CampaignFingerprint fp;
    fp.seed = opt.seed;
    fp.scenario_file = scenario_name;
    fp.scenario_fnv1a64 = hex64(fnv1a64(text));
    fp.code_version = code_version();
    fp.allow_code_change = opt.allow_code_change;
    fp.parts.push_back(data_files_part(sc, schema));
    if (want_sil) {
        const std::string cfg = config_fingerprint(sil_settings.fsw);
        fp.sil_parts.push_back({"fsw configuration", cfg,
                                (opt.fsw_config.empty() ? std::string("defaults") : "--fsw-config " + opt.fsw_config) +
                                    (cc.modes_given ? " with the scenario's modes" : "") + " (" + cfg + ")"});
        const std::string faults = sil_settings.faults.active() ? sil_settings.faults.canonical() : "none";
        fp.sil_parts.push_back({"fault injection", faults, faults == "none" ? "none" : "--inject " + faults});
        // Rows of the two trial lengths differ in their partial fields: a folder holds one.
        const std::string length = sil_settings.early_stop ? "decided" : "window";
        fp.sil_parts.push_back({"trial length", length,
                                sil_settings.early_stop ? "decided (early stop)" : "the whole window (--full-window or sil_early_stop = false)"});
        std::string all;
        for (const FingerprintPart& p : fp.sil_parts) all += p.name + "=" + p.value + ";";
        fp.sil_inputs_fnv1a64 = hex64(fnv1a64(all));
        sil_settings.inputs_fnv1a64 = fp.sil_inputs_fnv1a64;
    }

    // MPI: rank 0 owns the folder (resume check, trials.csv, summary); the scheduler shares the pending trials.
    const TrialScheduler scheduler(opt.jobs);
    const bool root = scheduler.root();
    CampaignStore store(opt.out_dir);
    std::FILE* notes = opt.quiet ? nullptr : opt.progress_stream;
    std::map<std::uint64_t, TrialRow> rows;
    std::vector<std::uint64_t> pending;
    std::string setup_error;
    if (root) {
        try {
            store.open(fp, notes);
            rows = store.load_rows(fp, notes);
            for (std::uint64_t i = 0; i < opt.trials; ++i) {
                auto it = rows.find(i);
                if (it == rows.end() || (want_cone && !it->second.cone) || (want_sil && !it->second.sil))
                    pending.push_back(i);
            }
            store.begin_append();
        } catch (const std::exception& e) {
            setup_error = e.what();
        }
    }
    scheduler.share_setup(setup_error);
    const std::vector<std::uint64_t> mine = scheduler.share_pending(pending, rows);
    const std::uint64_t resumed = opt.trials - pending.size();

    // With K ranks the bar shows rank 0's share (its trials plus the resumed ones); other ranks are quiet.
    CampaignOptions popt = opt;
    if (!root) popt.quiet = true;
    Progress progress(popt, resumed + mine.size(), resumed);
    if (!popt.quiet && opt.progress_stream)
        std::fprintf(opt.progress_stream, "campaign: %llu trials (%llu resumed from %s), estimator %s, %d jobs%s\n",
                     static_cast<unsigned long long>(opt.trials), static_cast<unsigned long long>(resumed),
                     store.csv_path().string().c_str(), estimator.c_str(), opt.jobs,
                     scheduler.ranks() > 1 ? (", " + std::to_string(scheduler.ranks()) + " MPI ranks (progress of rank 0)").c_str() : "");
    std::uint64_t done = resumed;
    std::vector<std::uint64_t> computed;
    std::exception_ptr failure;
    scheduler.run(
        mine, rows,
        [&] {
            return std::make_unique<CampaignWorker>(physics, sil, cone.get(), memo.get(),
                                                    want_sil ? &sil_settings : nullptr, opt.seed, fp.scenario_fnv1a64);
        },
        [&](const TrialRow* r) {
            if (r) {
                if (root) store.append(*r);
                ++done;
            } else {
                progress.update(done);
            }
        },
        computed, failure);
    if (root) store.end_append();
    // What this rank computed goes into the memo even when a trial failed: every value in it is a finished one.
    std::uint64_t memo_hits = 0, memo_added = 0;
    if (memo) {
        memo_hits = memo->hits();
        try {
            memo_added = memo->flush(scheduler.rank());
        } catch (const std::exception& e) {
            // A cache that cannot be written costs only time: the rows are in trials.csv already.
            std::fprintf(stderr, "campaign: warning: %s (the rows are not affected)\n", e.what());
        }
        if (!popt.quiet && opt.progress_stream)
            std::fprintf(opt.progress_stream, "cone memo %s: %llu trials' critical cosines taken from it (%zu kept "
                         "there), %llu computed and added\n", memo->folder().string().c_str(),
                         static_cast<unsigned long long>(memo_hits), memo->loaded(),
                         static_cast<unsigned long long>(memo_added));
    }
    scheduler.gather(rows, computed, failure);
    if (!root) {
        CampaignResult res;
        res.cone_memo_hits = memo_hits;
        res.cone_memo_added = memo_added;
        res.trials_run = computed.size();
        res.wall_s = std::chrono::duration<double>(Clock::now() - t_start).count();
        return res;
    }
    if (failure) {
        store.rewrite(rows);
        std::rethrow_exception(failure);
    }
    progress.update(done, true);
    store.rewrite(rows);

    // Summary over trials 0..N-1.
    std::vector<const TrialRow*> all;
    for (std::uint64_t i = 0; i < opt.trials; ++i) all.push_back(&rows.at(i));
    nlohmann::json estimators;
    if (want_cone) {
        std::string table;
        estimators["cone"] = cone_summary(*cone, cc, all, &table);
        store.write_file("cone_table.csv", table);
    }
    if (want_sil) {
        std::string cdf;
        estimators["sil"] = sil_summary(all, &cdf);
        store.write_file("first_fix_cdf.csv", cdf);
    }
    const std::string primary = want_sil ? "sil" : "cone";
    nlohmann::json s;
    s["trials"] = opt.trials;
    // The primary estimator's trials that count (the cone's always do; a SIL trial whose loop lost data does not).
    s["trials_valid"] = estimators[primary]["trials_valid"];
    s["trials_invalid"] = estimators[primary]["trials_invalid"];
    s["probabilities"] = estimators[primary]["probabilities"];
    s["ci95"] = estimators[primary]["ci95"];
    if (want_sil && sil_settings.faults.active()) s["fault_injection"] = sil_settings.faults.canonical();
    s["primary_estimator"] = primary;
    s["estimators"] = estimators;
    s["seed"] = opt.seed;
    s["scenario"] = {{"file", scenario_name}, {"fnv1a64", fp.scenario_fnv1a64}, {"text", text}};
    s["code_version"] = code_version();
    s["trials_csv"] = "trials.csv";
    store.write_file("summary.json", s.dump(2) + "\n");

    CampaignResult res;
    res.summary = s;
    res.trials_invalid = want_sil ? estimators["sil"]["trials_invalid"].get<std::uint64_t>() : 0;
    res.trials_run = pending.size();
    res.trials_resumed = resumed;
    res.cone_memo_hits = memo_hits;
    res.cone_memo_added = memo_added;
    res.wall_s = std::chrono::duration<double>(Clock::now() - t_start).count();
    return res;
}

std::string format_summary_table(const nlohmann::json& s)
{
    std::string out;
    char line[256];
    for (const auto& [name, est] : s.at("estimators").items()) {
        const auto trials = static_cast<unsigned long long>(s.at("trials").get<std::uint64_t>());
        const auto invalid = static_cast<unsigned long long>(est.value("trials_invalid", std::uint64_t{0}));
        if (invalid == 0) {
            std::snprintf(line, sizeof line, "%s estimator, %llu trials: P (95%% Wilson interval)\n", name.c_str(), trials);
        } else {
            std::snprintf(line, sizeof line,
                          "%s estimator, %llu trials, %llu valid, %llu invalid (their loop lost data: not scored): P "
                          "over the valid trials (95%% Wilson interval)\n",
                          name.c_str(), trials, trials - invalid, invalid);
        }
        out += line;
        if (est.at("probabilities").is_null()) {
            out += "  no valid trial: no probability\n";
            continue;
        }
        out += "  problem  hot                     warm                    cold\n";
        for (const char* pr : {"limited", "full"}) {
            std::snprintf(line, sizeof line, "  %-7s", pr);
            out += line;
            for (const char* mo : {"hot", "warm", "cold"}) {
                const double p = est.at("probabilities").at(pr).at(mo).get<double>();
                const auto& ci = est.at("ci95").at(pr).at(mo);
                std::snprintf(line, sizeof line, "  %.3f [%.3f, %.3f]   ", p, ci.at(0).get<double>(), ci.at(1).get<double>());
                out += line;
            }
            out += "\n";
        }
        if (est.contains("first_fix")) out += first_fix_to_text(est.at("first_fix"));
        if (est.contains("accuracy")) out += accuracy_to_text(accuracy_from_json(est.at("accuracy")));
        if (est.contains("total_probability")) {
            out += "  total probability over delta_c (" + est.at("delta_c_law").get<std::string>() + "):\n";
            for (const char* pr : {"limited", "full"}) {
                std::snprintf(line, sizeof line, "  %-7s  %.3f                   %.3f                   %.3f\n", pr,
                              est.at("total_probability").at(pr).at("hot").get<double>(),
                              est.at("total_probability").at(pr).at("warm").get<double>(),
                              est.at("total_probability").at(pr).at("cold").get<double>());
                out += line;
            }
        }
    }
    return out;
}

}  // namespace sepnav

// sepnav sil: run trials through the software-in-the-loop. Without --lcm (or with memq://) the fsw and the
// assessor run in this process on one local bus (sil/bus.hpp); with a udpm URL this process is the simulator only and
// the fsw_node and `sepnav assess` processes answer (tools/sil_run starts all three in a private namespace).
// Exit status 3 (kExitInvalidTrials) when a trial's loop lost data: that trial is printed as invalid.
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/command_registry.hpp"
#include "app/scenario_options.hpp"
#include "io/physics_keys.hpp"
#include "lcmtypes/sepnav_channels.h"
#include "sil/fault_injection.hpp"
#include "sil/fsw_config_file.hpp"
#include "sil/in_process.hpp"
#include "sil/log_tap.hpp"
#include "sil/result_format.hpp"
#include "sil/sil_config.hpp"
#include "sil/sky_message.hpp"
#include "sil/trial_runner.hpp"
#include "lcmtypes/sepnav_channels.h"

namespace sepnav::app {
namespace {

struct Options {
    std::string scenario;
    int trials = 1;
    int first_trial = 0;
    std::uint64_t seed = 1;
    std::string lcm_url;
    std::string log;
    std::string fsw_config;
    std::string out;
    std::string inject;
    bool realtime = false;
    bool json = false;
    bool verbose = false;
    bool no_sky = false;
    double duration_s = -1.0;
    int inject_duplicates = 0;
    int reference_every = 30;
};

FaultSpec fault_spec(const Options& o, bool in_process)
{
    FaultSpec f;
    try {
        if (!o.inject.empty()) f = parse_fault_spec(o.inject);
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("sil: ") + e.what());
    }
    if (o.inject_duplicates > 0) f.duplicate_every = o.inject_duplicates;
    // Across processes the simulator reaches only what it publishes and what it receives.
    if (!in_process)
        for (const char* ch : {SEPNAV_CH_NAV_SOLUTION, SEPNAV_CH_CHANNELS})
            if (f.channels.count(ch))
                throw UsageError(std::string("sil: --inject channels=") + ch + " needs the in-process mode (the fsw "
                                 "node's outputs do not pass through the simulator across processes)");
    return f;
}

void run(const Options& o)
{
    const io::ScenarioSchema schema = app_schema();
    const io::Scenario sc = o.scenario.empty() ? io::default_scenario(schema) : io::load_scenario(o.scenario, schema);
    const TrialConfig physics = io::trial_config_from(sc);
    SilConfig sil = sil_config_from(sc);
    if (o.duration_s >= 0.0) sil.duration_s = o.duration_s;

    TrialRunOptions ro = TrialRunOptions::from(sil, o.scenario.empty() ? "defaults" : o.scenario, o.seed);
    ro.realtime = o.realtime;
    ro.reference_every = o.reference_every;
    ro.verbose = o.verbose;
    ro.progress = true;
    if (!o.no_sky) {
        // The sky shows the satellites behind the Earth too: their geometry is computed (no limb gate).
        sil.meas.limb_gate = false;
        ro.on_epoch = [](SourceEpoch& out, const TrialWorld& world, const WorldEpoch& ep, int64_t utime,
                         int32_t trial) { out.add(SEPNAV_CH_SKY, sky_message(world, ep, utime, trial)); };
    }

    const bool in_process = o.lcm_url.empty() || o.lcm_url.rfind("memq://", 0) == 0;
    const FaultSpec spec = fault_spec(o, in_process);
    std::unique_ptr<FaultInjector> faults;
    if (spec.active()) faults = std::make_unique<FaultInjector>(spec, o.seed);
    std::unique_ptr<InProcessLoop> loop;
    std::unique_ptr<lcm::LCM> lc;
    std::unique_ptr<Bus> bus;
    std::unique_ptr<LogTap> tap;
    LoopBus where;
    if (in_process) {
        fsw_nav_config_t cfg;
        fsw_nav_config_default(&cfg);
        if (!o.fsw_config.empty()) cfg = load_fsw_config_file(o.fsw_config);
        loop = std::make_unique<InProcessLoop>(InProcessOptions{&cfg, o.log, true, faults.get(), false});
        where = loop->bus();
    } else {
        if (!o.fsw_config.empty()) throw UsageError("sil: --fsw-config is for the in-process mode; give it to fsw_node");
        lc = std::make_unique<lcm::LCM>(o.lcm_url);
        if (!lc->good()) throw UsageError("sil: cannot open LCM '" + o.lcm_url + "'");
        bus = Bus::over(*lc);
        // The simulator logs what it sees on the bus: in lockstep, all of an epoch's messages arrive before it goes
        // on, so the log is complete (a separate logger process can fall behind and drop).
        if (!o.log.empty()) tap = std::make_unique<LogTap>(*bus, o.log);
        where.bus = bus.get();
    }

    nlohmann::json all = nlohmann::json::array();
    int invalid = 0;
    for (int i = 0; i < o.trials; ++i) {
        const int trial = o.first_trial + i;
        TrialWorld world(physics, sil, o.seed, static_cast<std::uint64_t>(trial));
        const TrialRunResult r = run_trial(where, world, trial, ro, faults.get());
        nlohmann::json j = result_to_json(r.result);
        j["seed"] = o.seed;
        j["ephemerides_published"] = r.loop.ephemerides_published;
        j["valid"] = r.loop.valid();
        j["loop"] = loop_to_json(r.loop);
        for (const auto& [name, value] : world.drawn_parameters()) j["parameters"][name] = value;
        all.push_back(j);
        if (o.json) {
            std::printf("%s\n", j.dump().c_str());
        } else {
            std::printf("%s%s", result_to_text(r.result).c_str(), loop_to_text(r.loop).c_str());
        }
        std::fflush(stdout);
        if (!r.loop.valid()) {
            ++invalid;
            std::fprintf(stderr, "sil: trial %d is invalid (not scored): %s\n", trial, r.loop.invalid_reason().c_str());
        }
    }
    if (in_process && o.verbose) {
        const auto& s = loop->fsw_stats();
        std::fprintf(stderr, "sil: fsw %llu epochs, %llu fixes, %llu ephemerides rejected, %llu duplicate, %llu late, %llu undecodable\n",
                     static_cast<unsigned long long>(s.meas_received), static_cast<unsigned long long>(s.fixes), static_cast<unsigned long long>(s.eph_rejected),
                     static_cast<unsigned long long>(s.duplicate_epochs), static_cast<unsigned long long>(s.late_epochs),
                     static_cast<unsigned long long>(s.decode_errors));
    }
    if (!o.out.empty()) {
        std::ofstream f(o.out);
        if (!f) throw UsageError("sil: cannot write '" + o.out + "'");
        f << all.dump(2) << "\n";
    }
    if (invalid > 0) {
        std::fprintf(stderr, "sil: %d of %d trials invalid: their loop lost data (exit status %d)\n", invalid, o.trials,
                     kExitInvalidTrials);
        throw CLI::RuntimeError(kExitInvalidTrials);
    }
}

void setup(CLI::App& parent)
{
    auto o = std::make_shared<Options>();
    CLI::App* sub = parent.add_subcommand("sil", "Run trials through the software-in-the-loop (simulator, fsw, assessor)");
    sub->add_option("--scenario", o->scenario, "scenario TOML file (default: the paper's defaults)");
    sub->add_option("--trials", o->trials, "number of trials")->check(CLI::PositiveNumber);
    sub->add_option("--first-trial", o->first_trial, "index of the first trial")->check(CLI::NonNegativeNumber);
    sub->add_option("--seed", o->seed, "campaign seed: trial i's draws depend only on (seed, i)");
    sub->add_option("--lcm", o->lcm_url, "LCM URL: memq:// (default: in-process, on a local bus) or udpm://... (inside tools/netns_run)");
    sub->add_option("--log", o->log, "write every message on the bus to this LCM log file (both modes)");
    sub->add_option("--fsw-config", o->fsw_config, "fsw configuration file (fsw_node --config format), in-process");
    sub->add_option("--duration", o->duration_s, "trial window in s (overrides [sil] duration_s; 0: one orbit)");
    sub->add_option("--out", o->out, "write the trial results as JSON to this file");
    sub->add_option("--inject", o->inject,
                    "fault injection: drop=P,corrupt=P,delay=P,reorder=P[,channels=A+B][,epochs=A-B][,seed=S]"
                    "[,duplicate_every=N] (docs/sil.md)");
    sub->add_option("--inject-duplicates", o->inject_duplicates,
                    "fault injection: every Nth epoch is sent twice and followed by a late copy of the previous one")
        ->check(CLI::NonNegativeNumber);
    sub->add_option("--reference-every", o->reference_every,
                    "the assessor's Ceres reference solution on every Nth epoch (0: off)")->check(CLI::NonNegativeNumber);
    sub->add_flag("--realtime", o->realtime, "pace epochs to the wall clock instead of lockstep (HIL)");
    sub->add_flag("--no-sky", o->no_sky, "do not publish the truth sky (SEPNAV_SKY, for plots and lcm-spy)");
    sub->add_flag("--json", o->json, "print one JSON object per trial");
    sub->add_flag("--verbose", o->verbose, "print missed epochs and fsw counters");
    sub->callback([o] { run(*o); });
}

const bool registered = register_command("sil", &setup);

}  // namespace
}  // namespace sepnav::app

// sepnav assess: the assessor as a process on LCM (SIL mode (a)). Scores each trial from the bus and publishes
// trial_result_t; runs until SIGINT/SIGTERM, or until --trials trials are scored.
#include <csignal>
#include <cstdio>

#include "app/command_registry.hpp"
#include "sil/assessor_node.hpp"
#include "sil/result_format.hpp"

namespace sepnav::app {
namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

struct Options {
    std::string lcm_url;
    int trials = 0;
    bool quiet = false;
};

void run(const Options& o)
{
    lcm::LCM lc(o.lcm_url);
    if (!lc.good()) throw UsageError("assess: cannot open LCM '" + o.lcm_url + "'");
    const std::unique_ptr<Bus> bus = Bus::over(lc);
    AssessorNode node(*bus);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    int64_t printed = 0;
    while (!g_stop && (o.trials == 0 || node.trials_scored() < o.trials)) {
        // A signal interrupts the wait (EINTR): that is the normal way out, not a failure.
        if (lc.handleTimeout(100) < 0 && !g_stop) throw std::runtime_error("assess: LCM receive failed");
        if (!o.quiet && node.trials_scored() > printed) {
            printed = node.trials_scored();
            std::fprintf(stderr, "assess: %s", result_to_text(node.last_result()).c_str());
        }
    }
    std::fprintf(stderr, "assess: %lld trials scored, %lld undecodable messages\n",
                 static_cast<long long>(node.trials_scored()), static_cast<long long>(node.decode_errors()));
}

void setup(CLI::App& parent)
{
    auto o = std::make_shared<Options>();
    CLI::App* sub = parent.add_subcommand("assess", "Score SIL trials from LCM (the assessor process)");
    sub->add_option("--lcm", o->lcm_url, "LCM URL (udpm inside tools/netns_run)");
    sub->add_option("--trials", o->trials, "exit after scoring this many trials (0: until a signal)");
    sub->add_flag("--quiet", o->quiet, "do not print each trial's result");
    sub->callback([o] { run(*o); });
}

const bool registered = register_command("assess", &setup);

}  // namespace
}  // namespace sepnav::app

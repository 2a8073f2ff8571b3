// One SIL trial on an LCM bus (issue 5, "Lockstep and modes"): the trial's TrialWorld as an epoch source of the
// lockstep engine (sil/lockstep.hpp): trial_t start, the ephemerides in force, then for each epoch attitude_t and
// gnss_measurements_t, each epoch acknowledged by the assessor (which proves the fsw answered and the assessor
// scored it) before the next; then trial_t end and the assessor's trial_result_t.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "io/progress_line.hpp"
#include "lcmtypes/sepnav/trial_result_t.hpp"
#include "sil/lockstep.hpp"
#include "sil/trial_world.hpp"

namespace sepnav {

struct TrialRunOptions {
    std::string scenario_name = "scenario";
    std::uint64_t seed = 1;
    double timeout_s = 2.0;        // lockstep wait per epoch
    int max_consecutive_missed = 5;
    bool realtime = false;
    double full_threshold_m = 100.0;
    double limited_threshold_m = 1000.0;
    double first_fix_threshold_m = 100.0;
    int reference_every = 30;      // the assessor's Ceres reference solution on every Nth epoch (0: off)
    // Called for each epoch after its attitude_t is queued, before its measurements: extra truth for viewers
    // (`sepnav sil` adds sky_t here, sil/sky_message.hpp); unset in campaigns.
    std::function<void(SourceEpoch&, const TrialWorld&, const WorldEpoch&, int64_t utime, int32_t trial)> on_epoch;
    // The campaign's early stop (issue 15.2): asked before every epoch after the first; true ends the trial there,
    // its trial_t end carrying stopped_at_s (the last epoch's time). The campaign asks its in-process assessor
    // (AssessorNode::decided); unset, a trial runs its whole window.
    std::function<bool()> decided;
    bool verbose = false;
    bool progress = false;         // a progress line on stderr for a long trial (io/progress_line.hpp)

    // The scenario's [sil] lockstep and scoring settings, for trials of seed named scenario_name.
    static TrialRunOptions from(const SilConfig& sil, const std::string& scenario_name, std::uint64_t seed);
};

struct TrialRunResult {
    trial_result_t result{};   // the assessor's (when loop.have_result; else zeros, with the loop's counts)
    LoopAccount loop;          // the engine's account of every epoch, and whether the trial is valid
    double stopped_at_s = -1.0;  // the early stop's last epoch, s since separation (-1: the whole window ran)
};

// The TrialWorld's epochs as the engine's source.
class TrialWorldSource : public EpochSource {
public:
    TrialWorldSource(TrialWorld& world, int32_t trial, const TrialRunOptions& opt);
    int32_t trial() const override { return trial_; }
    trial_t start_message() override;
    bool next(SourceEpoch& out) override;
    trial_t end_message(const LoopAccount& account) override;
    double stopped_at_s() const { return stopped_at_s_; }

private:
    trial_t message(int8_t event, int64_t epochs, int64_t missed, int64_t utime) const;
    TrialWorld& world_;
    int32_t trial_;
    const TrialRunOptions& opt_;
    int64_t k_ = 0;
    double last_t_s_ = 0.0;      // time of the last epoch given
    double stopped_at_s_ = -1.0; // set when opt.decided ended the trial
    io::ProgressLine progress_;  // silent unless opt.progress and the trial runs long
    // Data set last sent, by PRN / slot (the store's entries are stable for the trial, so identity is the key), and
    // the time up to which it certainly stays the one in force (EphemerisStore::in_force_until): before it the
    // epoch's lookup would find it again, already sent, so it is skipped.
    struct Sent {
        const void* data_set = nullptr;
        GpsTime until{-1, 0.0};
    };
    std::vector<Sent> sent_gps_, sent_glo_, sent_gal_, sent_bds_;
};

// faults and observer optional (not owned). Throws PeerLost when a peer across processes stops answering.
TrialRunResult run_trial(const LoopBus& bus, TrialWorld& world, int32_t trial, const TrialRunOptions& opt,
                         FaultInjector* faults = nullptr, LockstepObserver* observer = nullptr);

}  // namespace sepnav

// The campaign's SIL estimator: the time-domain simulation of a trial with the real fsw module, through the same
// lockstep engine as `sepnav sil` (sim/sil: TrialWorld -> in-process loop on a local bus -> assessor). One per worker
// thread: it owns its loop (its own local bus) and its fault injector.
#pragma once

#include <cstdint>
#include <memory>

#include "campaign/trial_table.hpp"
#include "sil/fault_injection.hpp"
#include "sil/in_process.hpp"
#include "sil/trial_runner.hpp"

namespace sepnav {

struct SilEstimatorSettings {
    TrialRunOptions run;
    fsw_nav_config_t fsw{};
    FaultSpec faults;  // fault injection (inactive by default)
    std::string inputs_fnv1a64;  // the fingerprint of these settings, written into each row
    bool early_stop = true;      // end a trial once its reported outcomes are decided ([campaign] sil_early_stop)
};

class SilEstimator {
public:
    SilEstimator(const TrialConfig& physics, const SilConfig& sil, const SilEstimatorSettings& settings);
    SilEstimator(const SilEstimator&) = delete;
    SilEstimator& operator=(const SilEstimator&) = delete;
    // Runs trial through the loop and fills row's SIL cells.
    void evaluate(std::uint64_t trial, TrialRow& row);

private:
    const TrialConfig& physics_;
    const SilConfig& sil_;
    const SilEstimatorSettings& settings_;
    TrialRunOptions run_;  // settings_.run with this loop's early stop
    std::unique_ptr<FaultInjector> faults_;
    std::unique_ptr<InProcessLoop> loop_;
};

}  // namespace sepnav

#include "campaign/sil_estimator.hpp"

namespace sepnav {

SilEstimator::SilEstimator(const TrialConfig& physics, const SilConfig& sil, const SilEstimatorSettings& settings)
    : physics_(physics), sil_(sil), settings_(settings)
{
    if (settings.faults.active()) faults_ = std::make_unique<FaultInjector>(settings.faults, settings.run.seed);
    // Quiet: a campaign under fault injection would print every undecodable message; the loop counts them.
    loop_ = std::make_unique<InProcessLoop>(InProcessOptions{&settings.fsw, "", true, faults_.get(), true});
    run_ = settings.run;
    // The early stop asks this loop's own assessor, which has scored every epoch acknowledged so far.
    if (settings.early_stop) run_.decided = [this] { return loop_->assessor().decided(); };
}

void SilEstimator::evaluate(std::uint64_t trial, TrialRow& row)
{
    TrialWorld world(physics_, sil_, settings_.run.seed, trial);
    const TrialRunResult r = run_trial(loop_->bus(), world, static_cast<int32_t>(trial), run_, faults_.get());
    fill_sil(row, r.result, r.loop, settings_.inputs_fnv1a64, r.stopped_at_s);
}

}  // namespace sepnav

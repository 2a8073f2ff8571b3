#include "sil/trial_runner.hpp"

#include <cmath>

#include "lcmtypes/sepnav_channels.h"
#include "sil/lcm_messages.hpp"

namespace sepnav {

TrialRunOptions TrialRunOptions::from(const SilConfig& sil, const std::string& scenario_name, std::uint64_t seed)
{
    TrialRunOptions o;
    o.scenario_name = scenario_name;
    o.seed = seed;
    o.timeout_s = sil.lockstep_timeout_s;
    o.full_threshold_m = sil.full_threshold_m;
    o.limited_threshold_m = sil.limited_threshold_m;
    o.first_fix_threshold_m = sil.first_fix_threshold_m;
    return o;
}

TrialWorldSource::TrialWorldSource(TrialWorld& world, int32_t trial, const TrialRunOptions& opt)
    : world_(world), trial_(trial), opt_(opt),
      progress_("sepnav sil: trial " + std::to_string(trial), static_cast<double>(world.num_epochs()), "epochs", 10.0,
                10.0, opt.progress ? stderr : nullptr)
{
}

trial_t TrialWorldSource::message(int8_t event, int64_t epochs, int64_t missed, int64_t utime) const
{
    trial_t t;
    t.utime = utime;
    t.trial = trial_;
    t.event = event;
    t.scenario = opt_.scenario_name;
    t.seed = static_cast<int64_t>(opt_.seed);
    t.num_epochs = epochs;
    auto params = world_.drawn_parameters();
    params.emplace_back("full_threshold_m", opt_.full_threshold_m);
    params.emplace_back("limited_threshold_m", opt_.limited_threshold_m);
    params.emplace_back("first_fix_threshold_m", opt_.first_fix_threshold_m);
    params.emplace_back("missed_epochs", static_cast<double>(missed));
    params.emplace_back("reference_every", static_cast<double>(opt_.reference_every));
    if (event == trial_t::EVENT_END && stopped_at_s_ >= 0.0) params.emplace_back("stopped_at_s", stopped_at_s_);
    for (const auto& [name, value] : params) {
        t.param_name.push_back(name);
        t.param_value.push_back(value);
    }
    t.num_params = static_cast<int16_t>(t.param_name.size());
    return t;
}

trial_t TrialWorldSource::start_message() { return message(trial_t::EVENT_START, world_.num_epochs(), 0, 0); }

trial_t TrialWorldSource::end_message(const LoopAccount& a)
{
    const int64_t end_utime = static_cast<int64_t>(std::llround(world_.window_s() * 1e6));
    return message(trial_t::EVENT_END, a.epochs_published, a.missed, end_utime);
}

bool TrialWorldSource::next(SourceEpoch& out)
{
    if (k_ >= world_.num_epochs() || stopped_at_s_ >= 0.0) return false;
    if (k_ > 0 && opt_.decided && opt_.decided()) {
        stopped_at_s_ = last_t_s_;
        return false;
    }
    const int64_t k = k_++;
    progress_.update(static_cast<double>(k));
    const WorldEpoch& ep = world_.epoch(k);
    const EphemerisStore& store = world_.ephemerides();
    // The satellite's entry (nullptr for a negative id, which is never skipped nor recorded).
    auto entry = [](std::vector<Sent>& sent, int id) -> Sent* {
        if (id < 0) return nullptr;
        if (sent.size() <= static_cast<size_t>(id)) sent.resize(static_cast<size_t>(id) + 1);
        return &sent[static_cast<size_t>(id)];
    };
    auto still_in_force = [&](const Sent* s) { return s && s->data_set && gps_diff_s(s->until, ep.gps_time) >= 0.0; };
    auto already_sent = [&](Sent* s, GnssSystem system, int id, const void* e) {
        if (!s) return false;
        const bool sent = s->data_set == e;
        s->data_set = e;
        s->until = store.in_force_until(system, id, ep.gps_time);
        return sent;
    };
    const int64_t utime = static_cast<int64_t>(std::llround(ep.t_s * 1e6));
    out.clear();
    out.index = k;
    out.t_s = ep.t_s;
    last_t_s_ = ep.t_s;
    // Ephemerides in force at this epoch not yet sent: every satellite of the constellations when assisted,
    // otherwise the satellites reported this epoch.
    for (const auto& tr : ep.gnss.truth) {
        if (!world_.assisted() && !tr.reported) continue;
        if (tr.system == GnssSystem::Gps) {
            Sent* s = entry(sent_gps_, tr.id);
            if (still_in_force(s)) continue;
            const GpsEphemeris* e = store.gps_at(tr.id, ep.gps_time);
            if (!e || already_sent(s, tr.system, tr.id, e)) continue;
            out.add(SEPNAV_CH_GPS_EPH, to_lcm(*e, utime));
        } else if (tr.system == GnssSystem::Glonass) {
            Sent* s = entry(sent_glo_, tr.id);
            if (still_in_force(s)) continue;
            const GlonassEphemeris* e = store.glonass_at(tr.id, ep.gps_time);
            if (!e || already_sent(s, tr.system, tr.id, e)) continue;
            out.add(SEPNAV_CH_GLO_EPH, to_lcm(*e, utime));
        } else {
            const bool gal = tr.system == GnssSystem::Galileo;
            Sent* s = entry(gal ? sent_gal_ : sent_bds_, tr.id);
            if (still_in_force(s)) continue;
            const KeplerEphemeris* e = store.kepler_at(tr.system, tr.id, ep.gps_time);
            if (!e || already_sent(s, tr.system, tr.id, e)) continue;
            out.add(gal ? SEPNAV_CH_GAL_EPH : SEPNAV_CH_BDS_EPH, to_lcm(*e, utime));
        }
        ++out.ephemerides;
    }
    // The Galileo and BeiDou time offsets with the first epoch (one reference time per trial).
    if (k == 0)
        for (const SystemTimeOffset& o : world_.ephemerides().time_offsets())
            out.add(SEPNAV_CH_TIME_OFFSET, to_lcm(o, utime));
    out.add(SEPNAV_CH_ATTITUDE, to_lcm(ep.sample, ep.ecef, utime, trial_));
    if (opt_.on_epoch) opt_.on_epoch(out, world_, ep, utime, trial_);
    out.add(SEPNAV_CH_GNSS_MEAS, to_lcm(ep.gnss, utime, trial_, k));
    return true;
}

TrialRunResult run_trial(const LoopBus& bus, TrialWorld& world, int32_t trial, const TrialRunOptions& opt,
                         FaultInjector* faults, LockstepObserver* observer)
{
    LockstepOptions lo;
    lo.answer = AnswerSignal::Ack;
    lo.timeout_s = opt.timeout_s;
    lo.max_consecutive_missed = opt.max_consecutive_missed;
    lo.realtime = opt.realtime;
    lo.rate_hz = world.rate_hz();
    lo.await_result = true;
    lo.verbose = opt.verbose;
    lo.name = "sil";
    LockstepEngine engine(bus, lo, faults);
    TrialWorldSource source(world, trial, opt);
    const LockstepRun run = engine.run(source, observer);
    TrialRunResult out;
    out.loop = run.account;
    out.stopped_at_s = source.stopped_at_s();
    if (run.account.have_result) {
        out.result = run.result;
    } else {
        // No (or a damaged) result: the loop's own counts, and nothing solved.
        out.result.trial = trial;
        out.result.epochs = run.account.epochs_published;
        out.result.solutions = run.account.answered;
        out.result.missed_epochs = run.account.missed;
        for (int k = 0; k < 6; ++k) {
            out.result.first_feasible_s[k] = -1.0;
            out.result.error_mean_m[k] = out.result.error_rms_m[k] = out.result.error_max_m[k] = -1.0;
        }
        out.result.reference_error_rms_m = out.result.reference_error_max_m = -1.0;
        out.result.fsw_minus_reference_rms_m = out.result.fsw_minus_reference_max_m = -1.0;
    }
    return out;
}

}  // namespace sepnav

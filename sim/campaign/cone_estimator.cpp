#include "campaign/cone_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "campaign/campaign_runner.hpp"
#include "campaign/cone_geometry.hpp"
#include "campaign/cone_memo.hpp"
#include "campaign/four_largest.hpp"
#include "environment/constants.hpp"
#include "gnss/signal.hpp"
#include "gnss/sidereal_time.hpp"
#include "separation/trial_rng.hpp"
#include "sil/trial_world.hpp"

namespace sepnav {

namespace {
// sim/sil/trial_world.cpp's stream of the GNSS epoch offset: the cone estimator must draw the same epoch as the
// SIL for a (seed, trial) (tests/sim/campaign checks the two agree).
constexpr std::uint64_t kStreamEpochOffset = 0x5e9a7a11c0ffee01ULL;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr float kBlockedCos = kConeBlockedCos;
}  // namespace

const char* problem_name(int problem) { return problem == 0 ? "limited" : "full"; }
const char* mode_name(int mode) { return mode == 0 ? "hot" : mode == 1 ? "warm" : "cold"; }

TrialDraw draw_trial_context(const TrialConfig& physics, const SilConfig& sil, const AtmosphereModel& atmosphere,
                             std::uint64_t seed, std::uint64_t trial)
{
    TrialDraw d;
    d.trial = trial;
    TrialRng offset_rng(seed ^ kStreamEpochOffset, trial);
    d.epoch_offset_s = sil.epoch_offset_random ? offset_rng.uniform(0.0, sil.epoch_offset_span_s) : 0.0;
    d.t0 = gps_add_s(GpsTime{sil.start_week, sil.start_tow_s}, d.epoch_offset_s);
    d.theta0_rad = gmst_rad(gps_julian_date(d.t0));
    TrialConfig p = physics;
    p.dynamics.earth_rotation_angle0_rad = d.theta0_rad;
    d.init = draw_trial(p, seed, trial, atmosphere);
    d.window_s = sil.duration_s > 0.0 ? sil.duration_s : d.init.orbital_period_s;
    return d;
}

std::array<double, kOutcomes> critical_half_angles(const std::vector<float>& angles, int satellites, int epochs,
                                                   const std::array<int, kModes>& window_epochs)
{
    // Work in cosines (a larger angle is a smaller cosine): a window's largest angle is its smallest cosine, and
    // the k-th smallest angle over the satellites is the k-th largest cosine. One acos per result.
    std::vector<float> cosines(angles.size());
    for (std::size_t i = 0; i < angles.size(); ++i)
        cosines[i] = std::isfinite(angles[i]) ? static_cast<float>(std::cos(angles[i])) : kBlockedCos;
    const auto c = critical_cosines(cosines, satellites, epochs, window_epochs);
    std::array<double, kOutcomes> out;
    for (int k = 0; k < kOutcomes; ++k) out[k] = c[k] < -1.0f ? kInf : std::acos(static_cast<double>(c[k]));
    return out;
}

namespace {

// critical_cosines on values[s * epochs + e]; span (nullable): per satellite the epochs [first, second) outside
// which every value is kConeBlockedCos.
std::array<float, kOutcomes> critical_search(const float* values, int satellites, int epochs,
                                             const std::array<int, kModes>& window_epochs,
                                             const std::pair<int, int>* span)
{
    std::array<float, kOutcomes> out;
    out.fill(kBlockedCos);
    auto first = [&](int s) { return span ? std::max(0, span[s].first) : 0; };
    auto last = [&](int s) { return span ? std::min(epochs, span[s].second) : epochs; };
    // Only satellites inside the antenna limit at some epoch can be members of a group.
    int active = 0;
    for (int s = 0; s < satellites && active < 3; ++s) {
        const float* a = values + static_cast<std::size_t>(s) * epochs;
        active += first(s) < last(s) && std::any_of(a + first(s), a + last(s), [](float v) { return v > kBlockedCos; });
    }
    if (active < 3) return out;
    for (int m = 0; m < kModes; ++m)
        if (window_epochs[m] < 1)
            throw std::invalid_argument("critical_half_angles: window of " + std::to_string(window_epochs[m]) +
                                        " epochs");
    // A satellite's window minimum is above kBlockedCos only for windows inside one of its runs of unblocked
    // epochs, so only those windows are visited: per run the sliding-window minimum of the cosine (van Herk /
    // Gil-Werman: block-wise prefix and suffix minima, min over [t, t+L) = min(suffix[t], prefix[t+L-1])), each
    // pushed into its start's four largest. The 3rd and 4th largest window minima of a start are the smallest
    // cone half-angles that keep a group of 3 (4) satellites inside for the whole window; their maximum over the
    // starts is the result (a start where fewer than 3 satellites are unblocked keeps kBlockedCos).
    thread_local std::vector<float> prefix, suffix;
    thread_local std::vector<FourLargest> top[kModes];
    prefix.resize(static_cast<std::size_t>(epochs));
    suffix.resize(static_cast<std::size_t>(epochs));
    for (int m = 0; m < kModes; ++m)
        if (window_epochs[m] <= epochs)
            top[m].assign(static_cast<std::size_t>(epochs - window_epochs[m] + 1), FourLargest(kBlockedCos));
    for (int s = 0; s < satellites; ++s) {
        const float* a = values + static_cast<std::size_t>(s) * epochs;
        const int end = last(s);
        for (int r0 = first(s); r0 < end;) {
            if (!(a[r0] > kBlockedCos)) {
                // Mostly blocked: skip eight at a time (a fixed-length test the compiler turns into vector code).
                ++r0;
                while (r0 + 8 <= end) {
                    bool any = false;
                    for (int k = 0; k < 8; ++k) any |= a[r0 + k] > kBlockedCos;
                    if (any) break;
                    r0 += 8;
                }
                continue;
            }
            int r1 = r0 + 1;
            while (r1 < end && a[r1] > kBlockedCos) ++r1;
            for (int m = 0; m < kModes; ++m) {
                const int L = window_epochs[m];
                if (L > r1 - r0) continue;  // no window of this mode fits the run (nor the trial)
                for (int b = r0; b < r1; b += L) {
                    const int e_end = std::min(r1, b + L);
                    float run = a[b];
                    for (int e = b; e < e_end; ++e) prefix[e] = run = std::min(run, a[e]);
                    run = a[e_end - 1];
                    for (int e = e_end - 1; e >= b; --e) suffix[e] = run = std::min(run, a[e]);
                }
                FourLargest* tm = top[m].data();
                for (int t = r0; t + L <= r1; ++t) tm[t].push(std::min(suffix[t], prefix[t + L - 1]));
            }
            r0 = r1;
        }
    }
    for (int m = 0; m < kModes; ++m) {
        if (window_epochs[m] > epochs) continue;  // the window is longer than the trial: never solved
        float best3 = kBlockedCos, best4 = kBlockedCos;
        for (const FourLargest& s4 : top[m]) {
            best3 = std::max(best3, s4.v[2]);
            best4 = std::max(best4, s4.v[3]);
        }
        out[0 * kModes + m] = best3;
        out[1 * kModes + m] = best4;
    }
    return out;
}

}  // namespace

std::array<float, kOutcomes> critical_cosines(const std::vector<float>& cosines, int satellites, int epochs,
                                              const std::array<int, kModes>& window_epochs)
{
    if (satellites <= 0 || epochs <= 0) {
        std::array<float, kOutcomes> out;
        out.fill(kBlockedCos);
        return out;
    }
    if (cosines.size() != static_cast<std::size_t>(satellites) * static_cast<std::size_t>(epochs))
        throw std::invalid_argument("critical_half_angles: angles must hold satellites x epochs values");
    return critical_search(cosines.data(), satellites, epochs, window_epochs, nullptr);
}

std::array<float, kOutcomes> critical_cosines(const ConeNeededValues& nv, const std::array<int, kModes>& window_epochs)
{
    if (nv.satellites <= 0 || nv.epochs <= 0) {
        std::array<float, kOutcomes> out;
        out.fill(kBlockedCos);
        return out;
    }
    return critical_search(nv.values.data(), nv.satellites, nv.epochs, window_epochs, nv.span.data());
}

double conditional_probability(const std::vector<std::array<double, kOutcomes>>& critical, int outcome,
                               double delta_c_rad)
{
    if (critical.empty()) return 0.0;
    std::size_t k = 0;
    for (const auto& c : critical)
        if (c[outcome] < 0.5 * delta_c_rad) ++k;
    return static_cast<double>(k) / static_cast<double>(critical.size());
}

ConeEstimator::ConeEstimator(const TrialConfig& physics, const SilConfig& sil, const CampaignConfig& campaign)
    : physics_(physics), sil_(sil), campaign_(campaign)
{
    axis_ = campaign.cone_axis;
    // Auto: aerodynamically stabilized when the moment is restoring and modelled, else torque-free (spin).
    const bool aero = physics.satellite.static_stability > 0.0 && physics.satellite.aero_model != AeroTorqueModel::None;
    if (axis_ == ConeAxis::Auto) axis_ = aero ? ConeAxis::Velocity : ConeAxis::Momentum;
    if (axis_ == ConeAxis::Velocity && !(physics.satellite.static_stability > 0.0))
        throw std::invalid_argument("[campaign] cone_axis = \"velocity\" needs [satellite] static_stability > 0 "
                                    "(alpha_max of eq. 10 exists only for a restoring aerodynamic moment), got " +
                                    std::to_string(physics.satellite.static_stability));
    // The cone generalises 180 deg - 2 alpha to 2 (limit - alpha), limit the largest off-boresight angle the
    // antenna receives: 90 deg for the paper's hemisphere, the last row of a gain table (patch: 100 deg).
    const AntennaPattern& ant = sil.meas.antenna;
    antenna_limit_rad_ = (ant.kind == AntennaPattern::Kind::Hemisphere || ant.table.empty())
                             ? 0.5 * constants::kPi
                             : ant.table.back().first * constants::kDegToRad;
    const double hot_warm_cold[kModes] = {campaign.hot_s, campaign.warm_s, campaign.cold_s};
    // The fsw counts lock time from the first tracked epoch, so T seconds of continuity need T/dt + 1 epochs.
    for (int m = 0; m < kModes; ++m)
        window_epochs_[m] = static_cast<int>(std::ceil(hot_warm_cold[m] / campaign.cone_step_s - 1e-9)) + 1;
    if (sil.use_gps) gps_ = make_gps_constellation(sil);
    if (sil.use_glonass) glo_ = make_glonass_constellation(sil);
    if (sil.use_galileo) gal_ = make_galileo_constellation(sil);
    if (sil.use_beidou) bds_ = make_beidou_constellation(sil);
    for (const Constellation* c : {&gps_, &glo_, &gal_, &bds_})
        for (const SatelliteRecord& s : c->sats)
            if ((s.health == 0 || sil.meas.report_unhealthy) && broadcasts_tracked_signal(s, sil.meas.beidou_signal))
                sats_.push_back(&s);
}

int ConeEstimator::epochs(const TrialDraw& draw) const
{
    return static_cast<int>(std::floor(draw.window_s / campaign_.cone_step_s + 1e-9)) + 1;
}

std::array<float, kOutcomes> ConeEstimator::critical_cosines_of(const TrialDraw& draw, ConeAxis axis) const
{
    // Per-thread scratch: the half-megabyte buffers are reused from trial to trial instead of mapped anew.
    thread_local ConeGeometry geo;
    thread_local ConeNeededValues needed;
    geo.build(draw, axis, sats_, physics_, sil_, campaign_, antenna_limit_rad_);
    // Only the values the search needs (cone_geometry.hpp): the same results as on cone_cosines' full array.
    fill_needed_cone_values(geo, window_epochs_, needed);
    return critical_cosines(needed, window_epochs_);
}

std::array<double, kOutcomes> ConeEstimator::critical_for(const TrialDraw& draw, ConeAxis axis) const
{
    const auto cc = critical_cosines_of(draw, axis);
    std::array<double, kOutcomes> crit;
    for (int k = 0; k < kOutcomes; ++k) crit[k] = cc[k] < -1.0f ? kInf : std::acos(static_cast<double>(cc[k]));
    return crit;
}

std::vector<float> ConeEstimator::cone_cosines(const TrialDraw& draw, ConeAxis axis) const
{
    ConeGeometry geo;
    geo.build(draw, axis, sats_, physics_, sil_, campaign_, antenna_limit_rad_);
    const int epochs = geo.epochs(), nsat = geo.satellites();
    std::vector<float> out(static_cast<std::size_t>(nsat) * epochs);
    for (int s = 0; s < nsat; ++s)
        for (int e = 0; e < epochs; ++e) out[static_cast<std::size_t>(s) * epochs + e] = geo.value(s, e);
    return out;
}

ConeMemoKey ConeEstimator::memo_fingerprint() const
{
    // What ConeGeometry::build, fill_needed_cone_values and the search read besides the draw (cone_memo.hpp).
    MemoHasher h;
    h.text("sepnav cone memo").text(code_version());
    h.word(static_cast<std::uint64_t>(axis_)).number(antenna_limit_rad_);
    for (int m = 0; m < kModes; ++m) h.word(static_cast<std::uint64_t>(window_epochs_[m]));
    h.number(campaign_.cone_step_s).number(campaign_.cone_sat_node_step_s).number(campaign_.cone_node_step_s);
    h.word(sil_.meas.earth_blockage ? 1 : 0).number(sil_.meas.grazing_margin_m);
    h.word(axis_ == ConeAxis::Velocity && physics_.dynamics.corotating_atmosphere ? 1 : 0);
    h.word(sats_.size());
    for (const SatelliteRecord* s : sats_) {
        const KeplerOrbit& o = s->orbit;
        h.word(static_cast<std::uint64_t>(s->system)).word(static_cast<std::uint64_t>(s->id));
        h.word(static_cast<std::uint64_t>(static_cast<std::int64_t>(o.t_ref.week))).number(o.t_ref.tow_s);
        for (double x : {o.sqrt_a, o.e, o.i_ref, o.idot, o.node_lon_ref, o.node_dot, o.argp, o.m_ref, o.delta_n, o.gm,
                         o.earth_rate})
            h.number(x);
    }
    const auto g = h.digest();
    return {g[0], g[1]};
}

ConeOutcome ConeEstimator::evaluate(const TrialDraw& draw, ConeMemo* memo) const
{
    ConeOutcome o;
    o.axis = axis_;
    if (axis_ == ConeAxis::Momentum) {
        // Eq. 5's alpha_k in [0, pi]; past 90 deg the axis precesses about -K (see cone_cosines).
        const double ak = draw.init.spin.alpha_k_rad;
        o.alpha_rad = std::min(ak, constants::kPi - ak);
    } else {
        if (!(draw.init.aero.a_coef > 0.0))
            throw std::runtime_error("trial " + std::to_string(draw.trial) +
                                     ": no restoring aerodynamic moment (a of eq. 8 <= 0), alpha_max undefined");
        o.alpha_rad = draw.init.aero.alpha_max();  // root of eq. 10
    }
    o.delta_c_rad = 2.0 * (antenna_limit_rad_ - o.alpha_rad);
    std::array<float, kOutcomes> cc;
    const ConeMemoKey key = memo ? cone_memo_key(draw, axis_) : ConeMemoKey{};
    if (!memo || !memo->find(key, cc)) {
        cc = critical_cosines_of(draw, axis_);
        if (memo) memo->add(key, cc);
    }
    for (int k = 0; k < kOutcomes; ++k)
        o.critical_half_angle_rad[k] = cc[k] < -1.0f ? kInf : std::acos(static_cast<double>(cc[k]));
    for (int i = 0; i < kOutcomes; ++i) o.success[i] = o.critical_half_angle_rad[i] < 0.5 * o.delta_c_rad;
    return o;
}

}  // namespace sepnav

#include "campaign/cone_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>
#include <string>

#include "environment/constants.hpp"
#include "environment/earth_frames.hpp"
#include "gnss/kepler_orbit.hpp"
#include "gnss/signal.hpp"
#include "gnss/sidereal_time.hpp"
#include "dynamics/orbit.hpp"
#include "gnss/visibility.hpp"
#include "separation/trial_rng.hpp"
#include "sil/trial_world.hpp"

namespace sepnav {

namespace {
// sim/sil/trial_world.cpp's stream of the GNSS epoch offset: the cone estimator must draw the same epoch as the
// SIL for a (seed, trial) (tests/sim/campaign checks the two agree).
constexpr std::uint64_t kStreamEpochOffset = 0x5e9a7a11c0ffee01ULL;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr float kBlockedCos = -2.0f;  // below any cosine: blocked, or outside every cone
}  // namespace

std::array<float, kOutcomes> critical_cosines(const std::vector<float>& cosines, int satellites, int epochs,
                                              const std::array<int, kModes>& window_epochs);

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

std::array<float, kOutcomes> critical_cosines(const std::vector<float>& cosines, int satellites, int epochs,
                                              const std::array<int, kModes>& window_epochs)
{
    std::array<float, kOutcomes> out;
    out.fill(kBlockedCos);
    if (satellites <= 0 || epochs <= 0) return out;
    if (cosines.size() != static_cast<std::size_t>(satellites) * static_cast<std::size_t>(epochs))
        throw std::invalid_argument("critical_half_angles: angles must hold satellites x epochs values");
    // Only satellites inside the antenna limit at some epoch can be members of a group.
    std::vector<int> active;
    for (int s = 0; s < satellites; ++s) {
        const float* a = cosines.data() + static_cast<std::size_t>(s) * epochs;
        if (std::any_of(a, a + epochs, [](float v) { return v > kBlockedCos; })) active.push_back(s);
    }
    const int na = static_cast<int>(active.size());
    if (na < 3) return out;
    // Satellites inside the limit at each epoch: a window that starts where fewer than 3 are cannot hold a group.
    std::vector<int> count(static_cast<std::size_t>(epochs), 0);
    for (int j = 0; j < na; ++j) {
        const float* a = cosines.data() + static_cast<std::size_t>(active[j]) * epochs;
        for (int e = 0; e < epochs; ++e) count[static_cast<std::size_t>(e)] += a[e] > kBlockedCos;
    }
    thread_local std::vector<float> wmin, prefix, suffix;
    prefix.resize(static_cast<std::size_t>(epochs));
    suffix.resize(static_cast<std::size_t>(epochs));
    for (int m = 0; m < kModes; ++m) {
        const int L = window_epochs[m];
        if (L < 1) throw std::invalid_argument("critical_half_angles: window of " + std::to_string(L) + " epochs");
        if (L > epochs) continue;  // the window is longer than the trial: never solved
        const int starts = epochs - L + 1;
        wmin.assign(static_cast<std::size_t>(na) * starts, 0.0f);  // [start][active satellite]
        // Sliding-window minimum of the cosine per satellite (van Herk / Gil-Werman: block-wise prefix and
        // suffix minima, min over [t, t+L) = min(suffix[t], prefix[t+L-1])).
        for (int j = 0; j < na; ++j) {
            const float* a = cosines.data() + static_cast<std::size_t>(active[j]) * epochs;
            for (int b = 0; b < epochs; b += L) {
                const int e_end = std::min(epochs, b + L);
                float run = a[b];
                for (int e = b; e < e_end; ++e) prefix[e] = run = std::min(run, a[e]);
                run = a[e_end - 1];
                for (int e = e_end - 1; e >= b; --e) suffix[e] = run = std::min(run, a[e]);
            }
            for (int t = 0; t < starts; ++t) wmin[static_cast<std::size_t>(t) * na + j] = std::min(suffix[t], prefix[t + L - 1]);
        }
        // For each window start, the 3rd and 4th largest window minima over the satellites: the smallest cone
        // half-angle that keeps a group of 3 (4) satellites inside for the whole window.
        float best3 = kBlockedCos, best4 = kBlockedCos;
        for (int t = 0; t < starts; ++t) {
            if (count[static_cast<std::size_t>(t)] < 3 || count[static_cast<std::size_t>(t + L - 1)] < 3) continue;
            float s4[4] = {kBlockedCos, kBlockedCos, kBlockedCos, kBlockedCos};
            const float* w = wmin.data() + static_cast<std::size_t>(t) * na;
            for (int j = 0; j < na; ++j) {
                const float v = w[j];
                if (v <= s4[3]) continue;
                int i = 3;
                while (i > 0 && s4[i - 1] < v) {
                    s4[i] = s4[i - 1];
                    --i;
                }
                s4[i] = v;
            }
            best3 = std::max(best3, s4[2]);
            best4 = std::max(best4, s4[3]);
        }
        out[0 * kModes + m] = best3;
        out[1 * kModes + m] = best4;
    }
    return out;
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

std::array<double, kOutcomes> ConeEstimator::critical_for(const TrialDraw& draw, ConeAxis axis) const
{
    // Per-thread scratch: the half-megabyte buffers are reused from trial to trial instead of mapped anew.
    thread_local std::vector<float> cosines;
    fill_cone_cosines(draw, axis, cosines);
    const auto cc = critical_cosines(cosines, satellites(), epochs(draw), window_epochs_);
    std::array<double, kOutcomes> crit;
    for (int k = 0; k < kOutcomes; ++k) crit[k] = cc[k] < -1.0f ? kInf : std::acos(static_cast<double>(cc[k]));
    return crit;
}

std::vector<float> ConeEstimator::cone_cosines(const TrialDraw& draw, ConeAxis axis) const
{
    std::vector<float> out;
    fill_cone_cosines(draw, axis, out);
    return out;
}

void ConeEstimator::fill_cone_cosines(const TrialDraw& draw, ConeAxis axis, std::vector<float>& cosines) const
{
    using namespace constants;
    const double step = campaign_.cone_step_s;
    const int epochs = this->epochs(draw);
    const int nsat = static_cast<int>(sats_.size());

    // Satellite Earth-fixed states at nodes every hs seconds; cubic Hermite in between: the error is below
    // hs^4/384 max|x|, with |x| ~ (2 pi/T)^4 a ~ 1.3e-8 m/s^4 for a 12 h orbit seen from the rotating Earth
    // (Earth rate and orbit rate add up to about 2.2e-4 rad/s), i.e. 0.3 m at hs = 300 s.
    const double hs = campaign_.cone_sat_node_step_s;
    const int snodes = static_cast<int>(std::ceil(draw.window_s / hs)) + 2;
    std::vector<StateEcef> node_states(static_cast<std::size_t>(nsat) * snodes);
    for (int s = 0; s < nsat; ++s)
        for (int j = 0; j < snodes; ++j)
            node_states[static_cast<std::size_t>(s) * snodes + j] = kepler_state_ecef(sats_[s]->orbit, gps_add_s(draw.t0, j * hs));
    const double h = campaign_.cone_node_step_s;
    const int nodes = static_cast<int>(std::ceil(draw.window_s / h)) + 2;

    // Receiver: the two-body orbit of the separation state (drag and J2 move it by far less than the
    // visibility geometry resolves over one orbit; the SIL estimator has them).
    // The receiver's states at the same nodes (Kepler's equation), Hermite in between: the fourth derivative of a
    // 200 km orbit is omega^4 r ~ 1.3e-5 m/s^4, so the error is below h^4/384 * 1.3e-5 = 4 cm for h = 60 s.
    const OrbitState rx0{draw.init.state.r_eci_m, draw.init.state.v_eci_m_s};
    const KeplerElements el0 = state_to_elements(rx0, kEarthGm);
    std::vector<OrbitState> rx_nodes(static_cast<std::size_t>(nodes));
    for (int j = 0; j < nodes; ++j) rx_nodes[j] = elements_to_state(kepler_advance(el0, j * h, kEarthGm), kEarthGm);

    // Cone axis in ECI for the momentum case: K = R_IB J omega_b, turned to -K when omega_x < 0 (alpha_k > 90 deg,
    // the axis then precesses about -K at 180 deg - alpha_k).
    Eigen::Vector3d k_eci = Eigen::Vector3d::UnitX();
    if (axis == ConeAxis::Momentum) {
        const Eigen::Matrix3d r_ib = draw.init.state.q_ib.toRotationMatrix();
        const Eigen::Vector3d k_b = draw.init.inertia * draw.init.state.omega_b;
        k_eci = r_ib * k_b;
        if (draw.init.state.omega_b.x() < 0.0) k_eci = -k_eci;
        if (k_eci.norm() == 0.0) k_eci = r_ib * Eigen::Vector3d::UnitX();  // at rest: the body axis itself
        k_eci.normalize();
    }

    // Cosine of the angle between the cone axis and each line of sight; kBlockedCos where the Earth (with the
    // grazing margin) blocks it or the satellite is beyond the antenna's limit (no cone can contain it).
    const double cos_limit = std::cos(antenna_limit_rad_);
    const double m = sil_.meas.grazing_margin_m;
    const bool blockage = sil_.meas.earth_blockage;
    const Eigen::Vector3d inv_axes(1.0 / (kWgs84A + m), 1.0 / (kWgs84A + m), 1.0 / (kWgs84A * (1.0 - kWgs84F) + m));
    cosines.assign(static_cast<std::size_t>(nsat) * epochs, kBlockedCos);
    for (int e = 0; e < epochs; ++e) {
        const double t = e * step;
        const int j = std::min(static_cast<int>(t / h), nodes - 2);
        const double tau = (t - j * h) / h;
        const double tau2 = tau * tau, tau3 = tau2 * tau;
        const double h00 = 2 * tau3 - 3 * tau2 + 1, h10 = (tau3 - 2 * tau2 + tau) * h, h01 = -2 * tau3 + 3 * tau2,
                     h11 = (tau3 - tau2) * h;
        // Derivatives of the Hermite basis (for the receiver's velocity, the aero cone axis).
        const double d00 = (6 * tau2 - 6 * tau) / h, d10 = 3 * tau2 - 4 * tau + 1, d01 = (-6 * tau2 + 6 * tau) / h,
                     d11 = 3 * tau2 - 2 * tau;
        const OrbitState& n0 = rx_nodes[j];
        const OrbitState& n1 = rx_nodes[j + 1];
        OrbitState rx;
        rx.r_m = h00 * n0.r_m + h10 * n0.v_m_s + h01 * n1.r_m + h11 * n1.v_m_s;
        rx.v_m_s = d00 * n0.r_m + d10 * n0.v_m_s + d01 * n1.r_m + d11 * n1.v_m_s;
        const double theta = earth_rotation_angle(t, draw.theta0_rad);
        const Eigen::Matrix3d c2e = eci_to_ecef(theta);
        const StateEcef rx_e = eci_to_ecef_state(rx.r_m, rx.v_m_s, theta);
        Eigen::Vector3d axis_e;
        if (axis == ConeAxis::Momentum) {
            axis_e = c2e * k_eci;
        } else {
            // Velocity relative to the air: the Earth-fixed velocity when the atmosphere co-rotates.
            axis_e = physics_.dynamics.corotating_atmosphere ? rx_e.v_m_s : Eigen::Vector3d(c2e * rx.v_m_s);
            axis_e.normalize();
        }
        // Height for earth_occultation's below-the-margin rule (|r| less the ellipsoid radius: within 10 m).
        const double height = approx_ellipsoidal_height_m(rx_e.r_m);
        const Eigen::Vector3d p_mapped = rx_e.r_m.cwiseProduct(inv_axes);
        const bool above_margin = p_mapped.squaredNorm() > 1.0;
        const OccultationGate gate(rx_e.r_m, height, m);
        const int js = std::min(static_cast<int>(t / hs), snodes - 2);
        const double us = (t - js * hs) / hs, us2 = us * us, us3 = us2 * us;
        const double g00 = 2 * us3 - 3 * us2 + 1, g10 = (us3 - 2 * us2 + us) * hs, g01 = -2 * us3 + 3 * us2,
                     g11 = (us3 - us2) * hs;
        for (int s = 0; s < nsat; ++s) {
            const StateEcef& a = node_states[static_cast<std::size_t>(s) * snodes + js];
            const StateEcef& b = node_states[static_cast<std::size_t>(s) * snodes + js + 1];
            const Eigen::Vector3d r_sv = g00 * a.r_m + g10 * a.v_m_s + g01 * b.r_m + g11 * b.v_m_s;
            const Eigen::Vector3d los = r_sv - rx_e.r_m;
            const double c = axis_e.dot(los) / los.norm();
            float out = kBlockedCos;
            if (c > cos_limit) {
                // A ray leaving a point outside the inflated ellipsoid and moving away from its centre in the
                // mapped (unit-sphere) coordinates cannot meet it: exact shortcut; otherwise sim/gnss decides.
                // Without [gnss] earth_blockage every line of sight counts as clear (the paper's cone alone).
                const bool clear = !blockage || (above_margin && p_mapped.dot(los.cwiseProduct(inv_axes)) >= 0.0) ||
                                   gate.clear(r_sv);
                if (clear) out = static_cast<float>(std::min(1.0, c));
            }
            cosines[static_cast<std::size_t>(s) * epochs + e] = out;
        }
    }
}

ConeOutcome ConeEstimator::evaluate(const TrialDraw& draw) const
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
    o.critical_half_angle_rad = critical_for(draw, axis_);
    for (int i = 0; i < kOutcomes; ++i) o.success[i] = o.critical_half_angle_rad[i] < 0.5 * o.delta_c_rad;
    return o;
}

}  // namespace sepnav

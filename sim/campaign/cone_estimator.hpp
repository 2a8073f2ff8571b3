// The paper's navigation-probability method (section RADIONAVIGATION OF NANOSATELLITE): the NS antenna, a
// hemisphere about the longitudinal axis, sees at every instant of the precession only the directions inside a
// "visibility cone" of apex angle
//     delta_c = 180 deg - 2 alpha_k     spin-stabilized: cone about the angular momentum K (fixed in inertial space)
//     delta_c = 180 deg - 2 alpha_max   aerodynamically stabilized: cone about the velocity vector
// (alpha_k of eq. 5, alpha_max the root of eq. 10). A navigation problem is solved when the same group of at least
// 3 (limited) or 4 (full) satellites stays continuously inside the cone and above the Earth for 30 / 90 / 180 s
// (hot / warm / cold) within one orbital period. P(A) follows by total probability over delta_c:
//     P(A) = sum_i P(A | delta_c^i) P(delta_c^i).
//
// Here each trial draws its separation (sim/separation, the same (seed, trial) streams as the SIL's TrialWorld, so
// both estimators see the same trial), its orbit and GNSS epoch, and its cone axis; the receiver moves on the
// two-body orbit of its separation state over the window; the satellites on their mean orbits (sim/gnss). For
// each satellite and epoch the angle between the cone axis and the line of sight is kept (infinite when the
// Earth, with the grazing margin, blocks it: sim/gnss earth_occultation). For a window of L epochs the smallest
// cone half-angle that keeps k satellites inside for the whole window is the k-th smallest of the satellites'
// sliding-window maxima of that angle; its minimum over the window start is the trial's "critical half-angle"
// theta*_{k,T}. The trial solves problem (k, T) iff delta_c / 2 > theta*_{k,T}, so one geometry pass gives the
// outcome for every delta_c, and P(A | delta_c) over a set of geometries is the fraction with theta* < delta_c/2:
// monotone in delta_c by construction. docs/campaign.md lists the choices where the paper is silent.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "campaign/campaign_config.hpp"
#include "gnss/constellation.hpp"
#include "gnss/gps_time.hpp"
#include "separation/initial_state.hpp"
#include "sil/sil_config.hpp"

namespace sepnav {

class ConeMemo;
struct ConeMemoKey;

constexpr int kProblems = 2;  // 0 limited (3 satellites), 1 full (4)
constexpr int kModes = 3;     // 0 hot, 1 warm, 2 cold
constexpr int kOutcomes = kProblems * kModes;  // index problem * 3 + mode, as trial_result_t
const char* problem_name(int problem);
const char* mode_name(int mode);

// The per-trial context both estimators share: the draws of sim/separation with the GNSS epoch of the SIL.
struct TrialDraw {
    std::uint64_t trial = 0;
    double epoch_offset_s = 0.0;
    GpsTime t0;                 // GPS time of NS separation
    double theta0_rad = 0.0;    // Earth rotation angle at t0
    double window_s = 0.0;
    TrialInitialState init;
};

// The epoch offset and initial state exactly as sim/sil TrialWorld draws them (tested against it).
TrialDraw draw_trial_context(const TrialConfig& physics, const SilConfig& sil, const AtmosphereModel& atmosphere,
                             std::uint64_t seed, std::uint64_t trial);

struct ConeOutcome {
    ConeAxis axis = ConeAxis::Momentum;  // the axis used (never Auto)
    double alpha_rad = 0.0;     // alpha_k (folded to [0, 90 deg]) or alpha_max
    double delta_c_rad = 0.0;   // cone apex angle, 2 (antenna_limit - alpha); <= 0: nothing is ever inside
    std::array<double, kOutcomes> critical_half_angle_rad{};  // theta*; +inf when no cone <= the antenna limit works
    std::array<bool, kOutcomes> success{};
};

// theta*_{k,T} from the angles of every satellite at every epoch, angles[s * epochs + e] in rad (+inf where the
// satellite is blocked or beyond the antenna limit); window_epochs[m] epochs per mode. Exposed for tests.
std::array<double, kOutcomes> critical_half_angles(const std::vector<float>& angles, int satellites, int epochs,
                                                   const std::array<int, kModes>& window_epochs);

// The same search on cosines (kConeBlockedCos, -2, where blocked): the six results as the critical cones'
// cosines, kConeBlockedCos where no cone works. Exposed for tests.
std::array<float, kOutcomes> critical_cosines(const std::vector<float>& cosines, int satellites, int epochs,
                                              const std::array<int, kModes>& window_epochs);

class ConeEstimator {
public:
    ConeEstimator(const TrialConfig& physics, const SilConfig& sil, const CampaignConfig& campaign);

    // Thread-safe (const, no shared scratch). memo (nullable, cone_memo.hpp): the critical cosines are taken from
    // it when it holds this trial's geometry, and added to it when computed.
    ConeOutcome evaluate(const TrialDraw& draw, ConeMemo* memo = nullptr) const;
    // The per-campaign part of the memo's key: everything the critical cosines depend on besides the trial's draw
    // (cone_memo.hpp), the code version among them.
    ConeMemoKey memo_fingerprint() const;
    // Same geometry with the cone axis given (unit vector in ECI; ignored for the velocity axis) and a cone
    // alpha; used by tests and the P(A | delta_c) tables.
    std::array<double, kOutcomes> critical_for(const TrialDraw& draw, ConeAxis axis) const;

    // The geometry itself: cosine of the angle between the cone axis and each satellite's line of sight,
    // [satellite * epochs(draw) + epoch], epochs every cone_step_s from separation; -2 where the Earth blocks the
    // satellite or it lies beyond the antenna limit from the axis.
    std::vector<float> cone_cosines(const TrialDraw& draw, ConeAxis axis) const;
    int epochs(const TrialDraw& draw) const;
    const SatelliteRecord& satellite(int s) const { return *sats_[static_cast<std::size_t>(s)]; }

    // The paper's total-probability form over a campaign's trials: P(A) = sum_i P(A | delta_c^i) P(delta_c^i),
    // P(A | delta_c) from the trials' critical half-angles (conditional_probability) on the [campaign]
    // delta_c_grid_step_deg grid,
    // P(delta_c) from eq. 6 (momentum axis: alpha_k with the nominal inertia) or the trials' own delta_c
    // (velocity axis: the empirical alpha_max). Defined in cone_total_probability.cpp.
    struct TotalProbability {
        std::array<double, kOutcomes> p{};
        bool analytic = false;   // P(delta_c) from eq. 6
        std::string table_csv;   // per bin: delta_c range, P(delta_c), P(A | delta_c) of the six outcomes
    };
    TotalProbability total_probability(const std::vector<std::array<double, kOutcomes>>& critical_rad,
                                       const std::vector<double>& delta_c_rad) const;

    ConeAxis axis() const { return axis_; }
    double antenna_limit_rad() const { return antenna_limit_rad_; }
    const std::array<int, kModes>& window_epochs() const { return window_epochs_; }
    int satellites() const { return static_cast<int>(sats_.size()); }

private:
    std::array<float, kOutcomes> critical_cosines_of(const TrialDraw& draw, ConeAxis axis) const;

    TrialConfig physics_;
    SilConfig sil_;
    CampaignConfig campaign_;
    ConeAxis axis_;
    double antenna_limit_rad_;
    std::array<int, kModes> window_epochs_{};
    Constellation gps_, glo_, gal_, bds_;
    std::vector<const SatelliteRecord*> sats_;
};

// P(A | delta_c) of a set of trials: the fraction whose critical half-angle is below delta_c / 2.
double conditional_probability(const std::vector<std::array<double, kOutcomes>>& critical, int outcome,
                               double delta_c_rad);

}  // namespace sepnav

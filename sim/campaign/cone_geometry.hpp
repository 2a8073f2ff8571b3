// One cone-estimator trial's geometry: the receiver on the two-body orbit of its separation state, the navigation
// satellites on their mean orbits, both Hermite-interpolated between nodes, and per epoch the cone axis and the
// Earth-blockage test. It answers, for any satellite s and epoch e (every [campaign] cone_step_s from separation),
// the cosine of the angle between the cone axis and the line of sight, and the value the estimator keeps: that
// cosine as a float, or kConeBlockedCos where the Earth (with the grazing margin) blocks the line of sight or the
// satellite lies beyond the antenna limit. Every caller gets the same value for (s, e) from the same expressions,
// so the full array (cone_cosines) and the pruned search (critical_for) agree bit for bit.
//
// cosine_rate_bound(): an upper bound on |d cos / dt| of every satellite's cosine, from the trial's own extremes:
//     |d(a . u)/dt| <= |da/dt| + |du/dt|,   |du/dt| <= |d los/dt| / |los|   (a the axis, u = los / |los|),
//     |d los/dt| <= max |v_sv| + max |v_rx|   (Earth-fixed speeds),   |los| >= min |r_sv| - max |r_rx|,
//     |da/dt| = omega_E for the momentum axis (fixed in inertial space, seen from the rotating Earth);
//     velocity axis: |dv/dt| / |v| + omega_E (inertial velocity), (|a| + 2 omega_E |v| + omega_E^2 r) /
//     (|v| - omega_E r) (the Earth-fixed one, when the atmosphere co-rotates).
// The extremes come from the interpolation nodes, widened for the interpolants between them and by a safety
// factor (the bound only decides which values are computed: it must never be below the truth).
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "campaign/campaign_config.hpp"
#include "campaign/cone_estimator.hpp"
#include "environment/earth_frames.hpp"
#include "gnss/constellation.hpp"
#include "gnss/visibility.hpp"

namespace sepnav {

inline constexpr float kConeBlockedCos = -2.0f;  // below any cosine: blocked, or outside every cone

// Holds its buffers from trial to trial (half a megabyte for one orbit: reused, not mapped anew per trial).
class ConeGeometry {
public:
    // The geometry of one trial. axis: Momentum or Velocity (never Auto); sats: the estimator's satellites (they
    // outlive the geometry's use).
    void build(const TrialDraw& draw, ConeAxis axis, const std::vector<const SatelliteRecord*>& sats,
               const TrialConfig& physics, const SilConfig& sil, const CampaignConfig& campaign,
               double antenna_limit_rad);

    int epochs() const { return static_cast<int>(epochs_.size()); }
    int satellites() const { return nsat_; }
    // The kept value of satellite s at epoch e; cos_out receives the cosine itself (before the limit and the
    // Earth test), for the bounds of the pruned search.
    float value(int s, int e, double& cos_out) const;
    float value(int s, int e) const
    {
        double c;
        return value(s, e, c);
    }
    double cos_limit() const { return cos_limit_; }
    // Upper bound on |d cos / dt| per second (header); +inf when the trial's extremes give none (a receiver as
    // high as the satellites).
    double cosine_rate_bound() const { return rate_bound_; }
    double step_s() const { return step_s_; }

private:
    struct Epoch {
        Eigen::Vector3d r_rx;       // receiver, Earth-fixed
        Eigen::Vector3d axis;       // cone axis, Earth-fixed unit vector
        Eigen::Vector3d p_mapped;   // receiver in the coordinates where the inflated ellipsoid is the unit sphere
        bool above_margin;
        OccultationGate gate;
        int js;                     // satellite node interval
        double g00, g10, g01, g11;  // its Hermite basis
    };
    int nsat_ = 0;
    int snodes_ = 0;
    double step_s_ = 0.0;
    double cos_limit_ = 0.0;
    bool blockage_ = true;
    Eigen::Vector3d inv_axes_;
    std::vector<StateEcef> node_states_;  // [satellite * snodes + node]
    std::vector<Epoch> epochs_;
    double rate_bound_ = 0.0;
};

// The values the critical search (critical_cosines) needs, every other one left at kConeBlockedCos; the search
// then returns what it returns on the full array, bit for bit. Why: let tau be the 4-satellite minimum over one
// window of the longest mode that fits (its 4th largest window minimum at one start, computed exactly). Every
// result F of the six (k = 3, 4 satellites; any mode that fits) is a maximum over window starts of a k-th
// largest window minimum, so F >= tau. A value below tau lies below F: at the start that attains F the k
// satellites that attain it have window minima >= F, so no value of theirs inside that window is below tau, and
// lowering values elsewhere only lowers other starts' k-th largest. So values that are surely below tau (or
// surely at or below the antenna limit's cosine, which are kConeBlockedCos anyway) need not be computed: the
// cosine is sampled exactly every kConeCoarseSpacingS seconds (at least every epoch) and bounded in between by the
// geometry's rate bound.
inline constexpr double kConeCoarseSpacingS = 64.0;  // measured: 32 epochs of 2 s ran faster than 8 or 16
struct ConePruneStats {
    std::uint64_t values = 0;    // satellites x epochs of the trial
    std::uint64_t computed = 0;  // of them evaluated
};
// One trial's needed values, kept from trial to trial so that only what the last trial wrote is cleared (not the
// whole satellites x epochs array): values[s * epochs + e], kConeBlockedCos outside each satellite's span
// [span[s].first, span[s].second) (empty when first >= second).
struct ConeNeededValues {
    int satellites = 0, epochs = 0;
    std::vector<float> values;
    std::vector<std::pair<int, int>> span;
    bool clean = true;  // the spans hold every value above kConeBlockedCos (false while filling)
};
void fill_needed_cone_values(const ConeGeometry& geo, const std::array<int, kModes>& window_epochs,
                             ConeNeededValues& out, ConePruneStats* stats = nullptr);
// critical_cosines over them (the spans bound what it reads).
std::array<float, kOutcomes> critical_cosines(const ConeNeededValues& needed, const std::array<int, kModes>& window_epochs);

}  // namespace sepnav

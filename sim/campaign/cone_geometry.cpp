#include "campaign/cone_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "campaign/cone_estimator.hpp"
#include "dynamics/orbit.hpp"
#include "environment/constants.hpp"
#include "gnss/kepler_orbit.hpp"
#include "separation/initial_state.hpp"
#include "sil/sil_config.hpp"

namespace sepnav {

void ConeGeometry::build(const TrialDraw& draw, ConeAxis axis, const std::vector<const SatelliteRecord*>& sats,
                         const TrialConfig& physics, const SilConfig& sil, const CampaignConfig& campaign,
                         double antenna_limit_rad)
{
    using namespace constants;
    step_s_ = campaign.cone_step_s;
    const int epochs = static_cast<int>(std::floor(draw.window_s / step_s_ + 1e-9)) + 1;
    nsat_ = static_cast<int>(sats.size());

    // Satellite Earth-fixed states at nodes every hs seconds; cubic Hermite in between: the error is below
    // hs^4/384 max|x|, with |x| ~ (2 pi/T)^4 a ~ 1.3e-8 m/s^4 for a 12 h orbit seen from the rotating Earth
    // (Earth rate and orbit rate add up to about 2.2e-4 rad/s), i.e. 0.3 m at hs = 300 s.
    const double hs = campaign.cone_sat_node_step_s;
    snodes_ = static_cast<int>(std::ceil(draw.window_s / hs)) + 2;
    node_states_.resize(static_cast<std::size_t>(nsat_) * snodes_);
    for (int s = 0; s < nsat_; ++s)
        for (int j = 0; j < snodes_; ++j)
            node_states_[static_cast<std::size_t>(s) * snodes_ + j] =
                kepler_state_ecef(sats[static_cast<std::size_t>(s)]->orbit, gps_add_s(draw.t0, j * hs));
    const double h = campaign.cone_node_step_s;
    const int nodes = static_cast<int>(std::ceil(draw.window_s / h)) + 2;

    // Receiver: the two-body orbit of the separation state (drag and J2 move it by far less than the
    // visibility geometry resolves over one orbit; the SIL estimator has them).
    // The receiver's states at the same nodes (Kepler's equation), Hermite in between: the fourth derivative of a
    // 200 km orbit is omega^4 r ~ 1.3e-5 m/s^4, so the error is below h^4/384 * 1.3e-5 = 4 cm for h = 60 s.
    const OrbitState rx0{draw.init.state.r_eci_m, draw.init.state.v_eci_m_s};
    const KeplerElements el0 = state_to_elements(rx0, kEarthGm);
    thread_local std::vector<OrbitState> rx_nodes;
    rx_nodes.resize(static_cast<std::size_t>(nodes));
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

    cos_limit_ = std::cos(antenna_limit_rad);
    const double m = sil.meas.grazing_margin_m;
    blockage_ = sil.meas.earth_blockage;
    inv_axes_ = Eigen::Vector3d(1.0 / (kWgs84A + m), 1.0 / (kWgs84A + m), 1.0 / (kWgs84A * (1.0 - kWgs84F) + m));
    epochs_.clear();
    epochs_.reserve(static_cast<std::size_t>(epochs));
    for (int e = 0; e < epochs; ++e) {
        const double t = e * step_s_;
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
        const StateEcef rx_e = eci_to_ecef_state(rx.r_m, rx.v_m_s, c2e);
        Eigen::Vector3d axis_e;
        if (axis == ConeAxis::Momentum) {
            axis_e = c2e * k_eci;
        } else {
            // Velocity relative to the air: the Earth-fixed velocity when the atmosphere co-rotates.
            axis_e = physics.dynamics.corotating_atmosphere ? rx_e.v_m_s : Eigen::Vector3d(c2e * rx.v_m_s);
            axis_e.normalize();
        }
        // Height for earth_occultation's below-the-margin rule (|r| less the ellipsoid radius: within 10 m). The
        // gate uses only min(margin, height): at |r| - a >= margin (the ellipsoid radius is at most a) that bound
        // gives the same gate without the ellipsoid radius's square roots.
        const double r_minus_a = rx_e.r_m.norm() - kWgs84A;
        const double height = r_minus_a >= m ? r_minus_a : approx_ellipsoidal_height_m(rx_e.r_m);
        const Eigen::Vector3d p_mapped = rx_e.r_m.cwiseProduct(inv_axes_);
        const int js = std::min(static_cast<int>(t / hs), snodes_ - 2);
        const double us = (t - js * hs) / hs, us2 = us * us, us3 = us2 * us;
        epochs_.push_back(Epoch{rx_e.r_m, axis_e, p_mapped, p_mapped.squaredNorm() > 1.0,
                                OccultationGate(rx_e.r_m, height, m), js, 2 * us3 - 3 * us2 + 1,
                                (us3 - 2 * us2 + us) * hs, -2 * us3 + 3 * us2, (us3 - us2) * hs});
    }

    // The rate bound (header). Extremes over the nodes, widened: the interpolants stay within metres (and their
    // speeds within m/s) of the nodes' orbits at the steps the configuration allows.
    double rsv_min = std::numeric_limits<double>::infinity(), vsv_max = 0.0;
    for (const StateEcef& n : node_states_) {
        rsv_min = std::min(rsv_min, n.r_m.norm());
        vsv_max = std::max(vsv_max, n.v_m_s.norm());
    }
    double rrx_min = std::numeric_limits<double>::infinity(), rrx_max = 0.0, vrx_min = rrx_min, vrx_max = 0.0;
    for (const OrbitState& n : rx_nodes) {
        rrx_min = std::min(rrx_min, n.r_m.norm());
        rrx_max = std::max(rrx_max, n.r_m.norm());
        vrx_min = std::min(vrx_min, n.v_m_s.norm());
        vrx_max = std::max(vrx_max, n.v_m_s.norm());
    }
    constexpr double kSafety = 1.25, kWidenM = 50e3, kWidenMS = 100.0;
    const double los_min = rsv_min - rrx_max - 2.0 * kWidenM;
    const double w = kEarthRate;
    double axis_rate = w;
    if (axis != ConeAxis::Momentum) {
        const double a_max = kSafety * kEarthGm / std::pow(std::max(rrx_min - kWidenM, 1e6), 2.0);
        const double v_lo = vrx_min / kSafety - kWidenMS, v_hi = kSafety * vrx_max + kWidenMS;
        if (physics.dynamics.corotating_atmosphere) {
            const double ve_lo = v_lo - w * (rrx_max + kWidenM);
            axis_rate = ve_lo > 0.0 ? (a_max + 2.0 * w * v_hi + w * w * (rrx_max + kWidenM)) / ve_lo
                                    : std::numeric_limits<double>::infinity();
        } else {
            axis_rate = v_lo > 0.0 ? a_max / v_lo + w : std::numeric_limits<double>::infinity();
        }
    }
    const double los_speed = kSafety * (vsv_max + vrx_max + w * rrx_max) + 2.0 * kWidenMS;
    rate_bound_ = (los_min > 1e6 && nsat_ > 0) ? kSafety * (axis_rate + los_speed / los_min)
                                              : std::numeric_limits<double>::infinity();
    if (!std::isfinite(rate_bound_)) rate_bound_ = std::numeric_limits<double>::infinity();
}

float ConeGeometry::value(int s, int e, double& cos_out) const
{
    const Epoch& ep = epochs_[static_cast<std::size_t>(e)];
    const StateEcef& a = node_states_[static_cast<std::size_t>(s) * snodes_ + ep.js];
    const StateEcef& b = node_states_[static_cast<std::size_t>(s) * snodes_ + ep.js + 1];
    const Eigen::Vector3d r_sv = ep.g00 * a.r_m + ep.g10 * a.v_m_s + ep.g01 * b.r_m + ep.g11 * b.v_m_s;
    const Eigen::Vector3d los = r_sv - ep.r_rx;
    const double c = ep.axis.dot(los) / los.norm();
    cos_out = c;
    if (!(c > cos_limit_)) return kConeBlockedCos;
    // A ray leaving a point outside the inflated ellipsoid and moving away from its centre in the mapped
    // (unit-sphere) coordinates cannot meet it: exact shortcut; otherwise sim/gnss decides. Without [gnss]
    // earth_blockage every line of sight counts as clear (the paper's cone alone).
    const bool clear =
        !blockage_ || (ep.above_margin && ep.p_mapped.dot(los.cwiseProduct(inv_axes_)) >= 0.0) || ep.gate.clear(r_sv);
    return clear ? static_cast<float>(std::min(1.0, c)) : kConeBlockedCos;
}

}  // namespace sepnav

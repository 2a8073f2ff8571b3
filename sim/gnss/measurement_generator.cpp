#include "gnss/measurement_generator.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "environment/constants.hpp"
#include "environment/earth_frames.hpp"
#include "gnss/input_error.hpp"
#include "gnss/visibility.hpp"

namespace sepnav {

namespace {

// R3(theta) v for the tiny Earth-rotation angle during the signal flight (theta = omega_e tau < 1e-5 rad): the
// truncated series for sin and cos are exact to double precision there and avoid a sincos per iteration.
Eigen::Vector3d rotate_small(const Eigen::Vector3d& v, double th)
{
    // th = omega_e tau < 1e-5 rad: the series to th^3 is exact in double precision (next terms < 1e-21).
    const double t2 = th * th;
    const double c = 1.0 - 0.5 * t2;
    const double s = th * (1.0 - t2 / 6.0);
    return {c * v.x() + s * v.y(), -s * v.x() + c * v.y(), v.z()};
}

// The limb gate: the line of sight from r_rx to a point within slack_m of p_sv passes closer to the Earth's centre
// than the polar radius, so it crosses the ellipsoid (which holds that sphere) whatever the grazing margin. The
// distance from the centre to the segment moves by at most slack_m when its end moves by slack_m.
bool certainly_blocked(const Eigen::Vector3d& r_rx, const Eigen::Vector3d& p_sv, double slack_m)
{
    using namespace constants;
    const Eigen::Vector3d d = p_sv - r_rx;
    const double s_star = std::clamp(-r_rx.dot(d) / d.squaredNorm(), 0.0, 1.0);
    const double b = kWgs84A * (1.0 - kWgs84F);
    return (r_rx + s_star * d).norm() < b - slack_m;
}

// Highest Earth-fixed speed of a navigation satellite (MEO ~3.9 km/s inertial plus omega_e r ~2 km/s; GEO/IGSO
// less), with margin; and the slack for the light time (v tau ~ 0.4 km) and the receiver's own motion being known.
constexpr double kLimbGateSpeedMS = 8000.0;
constexpr double kLimbGateSlackM = 2000.0;

}  // namespace

double carrier_frequency_hz(GnssSystem system, int k, int signal)
{
    switch (system) {
    case GnssSystem::Gps: return constants::kGpsL1Hz;
    case GnssSystem::Glonass: return constants::kGloL1BaseHz + k * constants::kGloL1StepHz;
    case GnssSystem::Galileo: return constants::kGalE1Hz;
    case GnssSystem::Beidou: return signal == kSignalB1C ? constants::kBdsB1CHz : constants::kBdsB1IHz;
    }
    return constants::kGpsL1Hz;
}

void validate(const MeasurementConfig& c)
{
    if (!(c.grazing_margin_m >= 0.0 && c.grazing_margin_m < 1e6))
        throw GnssInputError("measurement: grazing_margin_m " + std::to_string(c.grazing_margin_m) + " outside [0, 1e6)");
    if (!(c.cn0_floor_dbhz >= 0.0 && c.cn0_floor_dbhz <= 60.0))
        throw GnssInputError("measurement: cn0_floor_dbhz " + std::to_string(c.cn0_floor_dbhz) + " outside [0, 60]");
    if (!(c.fading_sigma_db >= 0.0 && c.fading_sigma_db <= 20.0))
        throw GnssInputError("measurement: fading_sigma_db " + std::to_string(c.fading_sigma_db) + " outside [0, 20]");
    if (!(c.fading_tau_s >= 0.0 && c.fading_tau_s <= 1e5))
        throw GnssInputError("measurement: fading_tau_s " + std::to_string(c.fading_tau_s) + " outside [0, 1e5]");
    if (!(c.sat_state_node_step_s == 0.0 ||
          (c.sat_state_node_step_s > 0.0 && c.sat_state_node_step_s <= 60.0 &&
           std::fmod(604800.0, c.sat_state_node_step_s) == 0.0)))
        throw GnssInputError("measurement: sat_state_node_step_s " + std::to_string(c.sat_state_node_step_s) +
                             " must be 0 (direct) or divide the GPS week within (0, 60] s");
    validate(c.link);
    validate(c.tracking);
    validate(c.antenna);
}

MeasurementGenerator::MeasurementGenerator(const EphemerisStore& eph, const Constellation& gps,
                                           const Constellation& glonass, const MeasurementConfig& cfg,
                                           std::uint64_t seed)
    : MeasurementGenerator(eph, StoreConstellations{&gps, &glonass, nullptr, nullptr}, cfg, seed)
{
}

MeasurementGenerator::MeasurementGenerator(const EphemerisStore& eph, const StoreConstellations& cons,
                                           const MeasurementConfig& cfg, std::uint64_t seed)
    : eph_(eph), cfg_(cfg), rng_(seed)
{
    validate(cfg_);
    // Order: GPS, GLONASS, Galileo, BeiDou, each by id. A satellite's deviates are keyed by its place in this list,
    // so adding systems after the first two leaves a GPS + GLONASS trial's noise as it was.
    for (const Constellation* c : {cons.gps, cons.glonass, cons.galileo, cons.beidou}) {
        if (!c) continue;
        std::vector<Sat> list;
        for (const SatelliteRecord& s : c->sats) {
            Sat sat;
            sat.system = s.system;
            sat.id = s.id;
            sat.freq_channel = s.freq_channel;
            sat.health = s.health;
            sat.high_orbit = s.orbit_type != kOrbitMeo;
            sat.signal = signal_of(s.system, cfg_.beidou_signal);
            sat.has_signal = broadcasts_tracked_signal(s, cfg_.beidou_signal);
            sat.link = link_reference(sat.system, cfg_.link, sat.high_orbit, sat.signal);
            list.push_back(sat);
        }
        std::sort(list.begin(), list.end(), [](const Sat& a, const Sat& b) { return a.id < b.id; });
        sats_.insert(sats_.end(), list.begin(), list.end());
    }
    if (cfg_.sat_state_node_step_s > 0.0) {
        interp_.reserve(sats_.size());
        for (const Sat& s : sats_) interp_.emplace_back(eph_, s.system, s.id, cfg_.sat_state_node_step_s);
    }
}

void MeasurementGenerator::truth_for(SatelliteTruth& t, Sat& s, SatStateInterpolator* interp, const ReceiverInput& in,
                                     double dt_s, double rx_height_m, double iono_fraction) const
{
    using namespace constants;
    t.system = s.system;
    t.id = s.id;
    t.freq_channel = s.freq_channel;
    t.healthy = s.health == 0;
    if (cfg_.limb_gate && cfg_.earth_blockage && s.have_pos &&
        certainly_blocked(in.r_ecef_m, s.last_pos,
                          kLimbGateSpeedMS * std::fabs(gps_diff_s(in.t, s.last_pos_t)) + kLimbGateSlackM)) {
        t.limb_gated = true;
        return;
    }
    auto state_at = [&](const GpsTime& when) {
        if (interp) return interp->state(when);
        return eph_.state(s.system, s.id, when);
    };
    // Light-time solution: the satellite position at transmit time, carried into the Earth-fixed axes of the
    // reception time by the rotation omega_e tau (Sagnac). The ephemeris is evaluated once, at the previous
    // epoch's tau (tau changes by < 1e-4 s between 1 Hz epochs); within that step the satellite moves on a straight
    // line at its velocity, whose error 0.5 |a| dtau^2 is below 3e-9 m for dtau < 1e-4 s. A larger step (the first
    // epoch) re-evaluates the ephemeris at the new estimate. tau converges to 1e-13 s (30 um of range). The first
    // guess is the previous tau carried on at its rate: off by ~1e-8 s, so two fixed-point steps (each contracting
    // by |rho_dot| / c < 3e-5) reach the tolerance.
    double tau_ref = s.last_tau_s;
    double tau = tau_ref;
    const double tau_guess = tau_ref + s.last_tau_rate * dt_s;
    SatTruthState st;
    Eigen::Vector3d sv_pos = Eigen::Vector3d::Zero();
    for (int pass = 0; pass < 6; ++pass) {
        st = state_at(gps_add_s(in.t, -tau_ref));
        if (!st.valid) return;
        tau = pass == 0 ? tau_guess : tau_ref;
        for (int k = 0; k < 10; ++k) {
            sv_pos = st.pos_m + st.vel_m_s * (tau_ref - tau);
            const double tau_new = (rotate_small(sv_pos, kEarthRate * tau) - in.r_ecef_m).norm() / kSpeedOfLight;
            const bool done = std::fabs(tau_new - tau) < 1e-13;
            tau = tau_new;
            if (done) break;
        }
        if (std::fabs(tau - tau_ref) < 1e-4) break;
        tau_ref = tau;
    }
    sv_pos = st.pos_m + st.vel_m_s * (tau_ref - tau);
    st.clock_s += st.clock_drift * (tau_ref - tau);
    const Eigen::Vector3d s_rot = rotate_small(sv_pos, kEarthRate * tau);
    s.last_tau_s = tau;
    s.last_pos = s_rot;
    s.last_pos_t = in.t;
    s.have_pos = true;
    t.signal_travel_s = tau;
    t.t_transmit = gps_add_s(in.t, -tau);
    t.ephemeris_valid = true;
    t.sat_pos_m = s_rot;
    t.sat_vel_m_s = rotate_small(st.vel_m_s, kEarthRate * tau);
    t.sat_clock_s = st.clock_s;
    t.sat_clock_drift = st.clock_drift;
    const Eigen::Vector3d los = s_rot - in.r_ecef_m;
    t.geometric_range_m = los.norm();
    const Eigen::Vector3d u = los / t.geometric_range_m;
    // d rho/dt with tau_dot = rho_dot / c: rho_dot = A / (1 + B / c), A = u.(R v_sv - v_rx),
    // B = u.(R v_sv + omega_e z x s) (derivative of R3(omega_e tau) r_sv(t - tau)).
    const Eigen::Vector3d wz(0.0, 0.0, kEarthRate);
    const double a = u.dot(t.sat_vel_m_s - in.v_ecef_m_s);
    const double b = u.dot(t.sat_vel_m_s + wz.cross(s_rot));
    t.range_rate_m_s = a / (1.0 + b / kSpeedOfLight);
    s.last_tau_rate = t.range_rate_m_s / kSpeedOfLight;

    const OccultationResult occ = earth_occultation(in.r_ecef_m, rx_height_m, s_rot, cfg_.grazing_margin_m);
    t.earth_clear = occ.clear;
    t.grazing_height_m = occ.grazing_height_m;
    const double off = off_boresight_angle(in.boresight_ecef, los);
    t.off_boresight_deg = off * kRadToDeg;
    const AntennaGain g = antenna_gain(cfg_.antenna, off);
    t.in_antenna_pattern = g.received;
    t.visible = (t.earth_clear || !cfg_.earth_blockage) && t.in_antenna_pattern;
    // Signal quantities only where a signal arrives (a satellite without the tracked signal, e.g. a BeiDou GEO for a
    // B1C receiver, is in view but never reported).
    if (!t.visible || !s.has_signal) return;
    t.cn0_dbhz = carrier_to_noise_dbhz(s.link, t.geometric_range_m, g.gain_dbic, cfg_.link) + s.fading_db;
    const TrackingSigmas sigmas = tracking_sigmas(s.system, std::max(t.cn0_dbhz, 1.0), cfg_.tracking, s.signal);
    t.pseudorange_sigma_m = sigmas.code_m;
    t.doppler_sigma_hz = sigmas.doppler_hz;
    t.iono_delay_m = ionosphere_delay_m(cfg_.ionosphere, in.r_ecef_m, s_rot, in.t.tow_s,
                                        carrier_frequency_hz(s.system, s.freq_channel, s.signal), iono_fraction);
    t.reported = t.visible && (t.healthy || cfg_.report_unhealthy) && t.cn0_dbhz >= cfg_.cn0_floor_dbhz;
}

GnssEpoch MeasurementGenerator::measure(const ReceiverInput& in)
{
    GnssEpoch ep;
    measure(in, ep);
    return ep;
}

void MeasurementGenerator::measure(const ReceiverInput& in, GnssEpoch& ep)
{
    using namespace constants;
    if (!in.r_ecef_m.allFinite() || !in.v_ecef_m_s.allFinite() || !in.boresight_ecef.allFinite() ||
        !std::isfinite(in.clock_bias_s) || !std::isfinite(in.clock_drift) || !std::isfinite(in.t.tow_s))
        throw GnssInputError("measurement: receiver input has a non-finite value (position, velocity, boresight, clock or time)");
    if (in.r_ecef_m.norm() < 0.5 * kWgs84A)
        throw GnssInputError("measurement: receiver position " + std::to_string(in.r_ecef_m.norm()) +
                             " m from the Earth's centre is not near the surface or above");
    if (in.boresight_ecef.norm() < 1e-12) throw GnssInputError("measurement: antenna boresight vector is zero");
    double dt = 0.0;
    if (have_last_) {
        dt = gps_diff_s(in.t, last_t_);
        if (dt < 0.0)
            throw GnssInputError("measurement: epoch time went backwards by " + std::to_string(-dt) + " s");
    }
    have_last_ = true;
    last_t_ = in.t;

    const double rx_height = std::isnan(in.height_m) ? ecef_to_geodetic(in.r_ecef_m).height_m : in.height_m;
    const double iono_fraction =
        cfg_.ionosphere.enabled ? electron_content_fraction_above(cfg_.ionosphere, rx_height) : 0.0;
    ep.receiver_time = gps_add_s(in.t, in.clock_bias_s);
    ep.obs.clear();
    ep.truth.clear();
    ep.obs.reserve(sats_.size());
    ep.truth.reserve(sats_.size());
    for (size_t i = 0; i < sats_.size(); ++i) {
        Sat& s = sats_[i];
        // Deviates keyed by (epoch, satellite, use): fading (b = 2i), code and Doppler noise (b = 2i + 1).
        if (cfg_.fading_sigma_db > 0.0) {
            const double z_fade = rng_.pair(epoch_count_, 2 * i).z0;
            // First-order Gauss-Markov with stationary sigma: x' = phi x + sqrt(1 - phi^2) sigma z.
            const double phi = (cfg_.fading_tau_s > 0.0 && dt > 0.0) ? std::exp(-dt / cfg_.fading_tau_s) : 0.0;
            s.fading_db = phi * s.fading_db + std::sqrt(1.0 - phi * phi) * cfg_.fading_sigma_db * z_fade;
        }
        SatelliteTruth& t = ep.truth.emplace_back();
        truth_for(t, s, interp_.empty() ? nullptr : &interp_[i], in, dt, rx_height, iono_fraction);
        if (t.reported) {
            GnssObservation o;
            o.system = s.system;
            o.id = s.id;
            o.freq_channel = s.freq_channel;
            o.signal = s.signal;
            const double f = carrier_frequency_hz(s.system, s.freq_channel, s.signal);
            o.pseudorange_m = t.geometric_range_m + kSpeedOfLight * (in.clock_bias_s - t.sat_clock_s) + t.iono_delay_m;
            o.doppler_hz = -f / kSpeedOfLight * (t.range_rate_m_s + kSpeedOfLight * (in.clock_drift - t.sat_clock_drift));
            if (cfg_.noise) {
                const CounterNormal::Pair z = rng_.pair(epoch_count_, 2 * i + 1);
                o.pseudorange_m += t.pseudorange_sigma_m * z.z0;
                o.doppler_hz += t.doppler_sigma_hz * z.z1;
            }
            o.cn0_dbhz = t.cn0_dbhz;
            ep.obs.push_back(o);
        }
    }
    ++epoch_count_;
}

}  // namespace sepnav

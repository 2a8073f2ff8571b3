#include "gnss/ephemeris_glonass.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "environment/constants.hpp"
#include "gnss/input_error.hpp"
#include "gnss/luni_solar.hpp"

namespace sepnav {

Eigen::Vector3d glonass_acceleration(const Eigen::Vector3d& r, const Eigen::Vector3d& v, const Eigen::Vector3d& acc_ls)
{
    using namespace constants;
    const double r2 = r.squaredNorm();
    const double rn = std::sqrt(r2);
    const double mu_r3 = kPz90Gm / (r2 * rn);
    const double j2 = 1.5 * kPz90J2 * kPz90Gm * kPz90A * kPz90A / (r2 * r2 * rn);
    const double z2 = 5.0 * r.z() * r.z() / r2;
    const double w2 = kPz90Rate * kPz90Rate;
    return {-mu_r3 * r.x() - j2 * r.x() * (1.0 - z2) + w2 * r.x() + 2.0 * kPz90Rate * v.y() + acc_ls.x(),
            -mu_r3 * r.y() - j2 * r.y() * (1.0 - z2) + w2 * r.y() - 2.0 * kPz90Rate * v.x() + acc_ls.y(),
            -mu_r3 * r.z() - j2 * r.z() * (3.0 - z2) + acc_ls.z()};
}

void glonass_rk4_step(Eigen::Vector3d& r, Eigen::Vector3d& v, const Eigen::Vector3d& a_ls, double h)
{
    const Eigen::Vector3d k1r = v, k1v = glonass_acceleration(r, v, a_ls);
    const Eigen::Vector3d k2r = v + 0.5 * h * k1v, k2v = glonass_acceleration(r + 0.5 * h * k1r, k2r, a_ls);
    const Eigen::Vector3d k3r = v + 0.5 * h * k2v, k3v = glonass_acceleration(r + 0.5 * h * k2r, k3r, a_ls);
    const Eigen::Vector3d k4r = v + h * k3v, k4v = glonass_acceleration(r + h * k3r, k4r, a_ls);
    r += h / 6.0 * (k1r + 2.0 * k2r + 2.0 * k3r + k4r);
    v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
}

namespace {

GlonassSatState clock_part(const GlonassEphemeris& eph, double dt, GlonassSatState s)
{
    s.clock_s = -eph.tau_n_s + eph.gamma_n * dt - eph.tau_gps_s;
    s.clock_drift = eph.gamma_n;
    return s;
}

void check_step(double step_s)
{
    if (!(step_s > 0.0 && step_s <= 300.0))
        throw GnssInputError("glonass RK4 step " + std::to_string(step_s) + " s outside (0, 300]");
}

}  // namespace

void validate(const GlonassEphemeris& e)
{
    auto bad = [&](const char* field, double v, const char* what) {
        throw GnssInputError("GLONASS ephemeris slot " + std::to_string(e.slot) + ": field '" + field + "' value " +
                             std::to_string(v) + ": " + what);
    };
    if (!e.pos_m.allFinite() || !(e.pos_m.norm() >= 2e7 && e.pos_m.norm() <= 3e7))
        bad("pos_m", e.pos_m.norm(), "|pos| not within [2e7, 3e7] m");
    if (!e.vel_m_s.allFinite() || !(e.vel_m_s.norm() <= 5e3)) bad("vel_m_s", e.vel_m_s.norm(), "|vel| above 5 km/s");
    if (!e.acc_m_s2.allFinite() || !(e.acc_m_s2.norm() <= 1e-4))
        bad("acc_m_s2", e.acc_m_s2.norm(), "|acc| above 1e-4 m/s^2");
    if (!(e.tb_tow_s >= 0.0 && e.tb_tow_s < 604800.0)) bad("tb_tow_s", e.tb_tow_s, "outside [0, 604800)");
    if (!std::isfinite(e.tau_n_s) || !std::isfinite(e.gamma_n) || !std::isfinite(e.tau_gps_s))
        bad("tau_n_s/gamma_n/tau_gps_s", e.tau_n_s, "not finite");
    if (e.freq_channel < -7 || e.freq_channel > 6) bad("freq_channel", e.freq_channel, "outside [-7, 6]");
}

GlonassSatState glonass_ephemeris_state(const GlonassEphemeris& eph, const GpsTime& t, double max_step_s)
{
    check_step(max_step_s);
    validate(eph);
    const double dt = gps_diff_s(t, GpsTime{eph.week, eph.tb_tow_s});
    const int n = static_cast<int>(std::ceil(std::fabs(dt) / max_step_s));
    Eigen::Vector3d r = eph.pos_m, v = eph.vel_m_s;
    for (int k = 0; k < n; ++k) glonass_rk4_step(r, v, eph.acc_m_s2, dt / n);
    GlonassSatState s;
    s.pos_m = r;
    s.vel_m_s = v;
    return clock_part(eph, dt, s);
}

GlonassTrack::GlonassTrack(const GlonassEphemeris& eph, double step_s, double span_s) : eph_(eph), step_(step_s)
{
    check_step(step_s);
    validate(eph);
    last_node_ = static_cast<size_t>(std::max(0, static_cast<int>(std::ceil(span_s / step_s))));
    for (auto* nodes : {&r_fwd_, &v_fwd_, &r_bwd_, &v_bwd_}) nodes->reserve(last_node_ + 1);
    r_fwd_.push_back(eph.pos_m);
    v_fwd_.push_back(eph.vel_m_s);
    r_bwd_.push_back(eph.pos_m);
    v_bwd_.push_back(eph.vel_m_s);
}

GlonassSatState GlonassTrack::state(const GpsTime& t) const
{
    const double dt = gps_diff_s(t, GpsTime{eph_.week, eph_.tb_tow_s});
    std::vector<Eigen::Vector3d>& rs = dt >= 0.0 ? r_fwd_ : r_bwd_;
    std::vector<Eigen::Vector3d>& vs = dt >= 0.0 ? v_fwd_ : v_bwd_;
    const double adt = std::fabs(dt);
    size_t k = static_cast<size_t>(std::floor(adt / step_));
    if (k > last_node_) {
        // Beyond the span: integrate on from its last node (rare; the ephemeris is then stale).
        k = last_node_;
    }
    while (rs.size() <= k) {
        Eigen::Vector3d r = rs.back(), v = vs.back();
        glonass_rk4_step(r, v, eph_.acc_m_s2, dt >= 0.0 ? step_ : -step_);
        rs.push_back(r);
        vs.push_back(v);
    }
    Eigen::Vector3d r = rs[k], v = vs[k];
    double rest = adt - static_cast<double>(k) * step_;
    while (rest > 1e-12) {
        const double h = std::min(rest, step_);
        glonass_rk4_step(r, v, eph_.acc_m_s2, dt >= 0.0 ? h : -h);
        rest -= h;
    }
    GlonassSatState s;
    s.pos_m = r;
    s.vel_m_s = v;
    return clock_part(eph_, dt, s);
}

GlonassEphemerisChain::GlonassEphemerisChain(const SatelliteRecord& sat, const GpsTime& t_start, const GpsTime& t_end,
                                             const GlonassEphemerisOptions& opt)
    : sat_(sat), opt_(opt)
{
    check_step(opt.step_s);
    if (!(opt.tb_interval_s >= 60.0 && opt.tb_interval_s <= 7200.0))
        throw GnssInputError("glonass tb_interval_s " + std::to_string(opt.tb_interval_s) + " outside [60, 7200]");
    const double span = gps_diff_s(t_end, t_start);
    if (!(span >= 0.0 && span <= 30.0 * 86400.0))
        throw GnssInputError("glonass ephemeris span " + std::to_string(span) + " s outside [0, 30 days]");

    // First tb: the grid point whose interval contains t_start. The grid lies on UTC (a real tb is a 15-minute
    // index of UTC(SU) + 3 h): in GPS time it is shifted by GPS-UTC, 18 s since 2017. A grid on GPS time instead
    // puts tb off the 15-minute UTC grid, which UBX MGA-GLO-EPH cannot carry and RINEX readers such as RTKLIB
    // round to the grid (18 s of orbit, 60 km, off).
    const double half = 0.5 * opt.tb_interval_s;
    const GpsTime week_start{t_start.week, 0.0};
    const double phase = opt.tb_phase_s + (opt.tb_on_utc ? static_cast<double>(gps_minus_utc_at(t_start)) : 0.0);
    const double k0 = std::floor((t_start.tow_s - phase + half) / opt.tb_interval_s);
    GpsTime tb = gps_add_s(week_start, phase + k0 * opt.tb_interval_s);
    // Every tb of the span up front (time arithmetic only): the last is the first whose interval reaches t_end.
    while (true) {
        tbs_.push_back(tb);
        if (gps_diff_s(tb, t_end) + half > 0.0) break;
        tb = gps_add_s(tb, opt.tb_interval_s);
    }
    half_steps_ = static_cast<int>(std::ceil(half / opt.step_s));
    h_ = half / half_steps_;
}

Eigen::Vector3d GlonassEphemerisChain::acc_at(const Eigen::Vector3d& pos, const GpsTime& when) const
{
    return opt_.luni_solar ? luni_solar_acceleration_ecef(pos, when) : Eigen::Vector3d::Zero();
}

GlonassEphemeris GlonassEphemerisChain::next()
{
    if (made_ >= count()) throw std::logic_error("GlonassEphemerisChain::next: past the last tb of the span");
    const GpsTime& tb = tbs_[static_cast<size_t>(made_)];
    if (made_ == 0) {
        const StateEcef s0 = kepler_state_ecef(sat_.orbit, tb);
        r_ = s0.r_m;
        v_ = s0.v_m_s;
        acc_ = acc_at(r_, tb);
    } else {
        // Integrate from the previous tb to the interval boundary with its acceleration, then on to this tb with
        // this one's (its value here, estimated from the state here by a first predictor pass).
        for (int k = 0; k < half_steps_; ++k) glonass_rk4_step(r_, v_, acc_, h_);
        Eigen::Vector3d r_pred = r_, v_pred = v_;
        for (int k = 0; k < half_steps_; ++k) glonass_rk4_step(r_pred, v_pred, acc_, h_);
        const Eigen::Vector3d acc_next = acc_at(r_pred, tb);
        for (int k = 0; k < half_steps_; ++k) glonass_rk4_step(r_, v_, acc_next, h_);
        acc_ = acc_next;
    }
    ++made_;
    GlonassEphemeris e;
    e.slot = sat_.id;
    e.freq_channel = sat_.freq_channel;
    e.week = tb.week;
    e.tb_tow_s = tb.tow_s;
    e.pos_m = r_;
    e.vel_m_s = v_;
    e.acc_m_s2 = acc_;
    const double dt_clock = gps_diff_s(tb, sat_.orbit.t_ref);
    e.tau_n_s = -(sat_.clock_af0_s + sat_.clock_af1 * dt_clock);
    e.gamma_n = sat_.clock_af1;
    e.tau_gps_s = opt_.tau_gps_s;
    e.health = sat_.health;
    return e;
}

std::vector<GlonassEphemeris> make_glonass_ephemerides(const SatelliteRecord& sat, const GpsTime& t_start,
                                                       const GpsTime& t_end, const GlonassEphemerisOptions& opt)
{
    GlonassEphemerisChain chain(sat, t_start, t_end, opt);
    std::vector<GlonassEphemeris> out;
    out.reserve(static_cast<size_t>(chain.count()));
    while (chain.made() < chain.count()) out.push_back(chain.next());
    return out;
}

}  // namespace sepnav

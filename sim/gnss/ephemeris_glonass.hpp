// GLONASS broadcast ephemeris (ICD L1/L2 edition 5.1, immediate data; fields as lcmtypes/glonass_ephemeris_t.lcm
// without utime), the simulator's own RK4 integration of the PZ-90 equations of motion (ICD A.3.1.2: central
// term, J2, Earth rotation terms, and the broadcast luni-solar acceleration held constant), and the generation of
// a chain of ephemeris states at successive tb from one continuous truth trajectory.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "gnss/constellation.hpp"

namespace sepnav {

struct GlonassEphemeris {
    int slot = 0;
    int freq_channel = 0;
    int week = 0;            // GPS week of tb
    double tb_tow_s = 0.0;   // tb in GPS time, seconds of week
    Eigen::Vector3d pos_m = Eigen::Vector3d::Zero();    // PZ-90 ECEF at tb
    Eigen::Vector3d vel_m_s = Eigen::Vector3d::Zero();
    Eigen::Vector3d acc_m_s2 = Eigen::Vector3d::Zero(); // luni-solar, constant over the interval
    double tau_n_s = 0.0;    // GLONASS time - SV time at tb
    double gamma_n = 0.0;    // relative frequency offset
    double tau_gps_s = 0.0;  // GPS time - GLONASS time, fractional part
    int health = 0;
};

struct GlonassSatState {
    Eigen::Vector3d pos_m;
    Eigen::Vector3d vel_m_s;
    double clock_s = 0.0;      // SV time - GPS time: -tau_n + gamma_n (t - tb) - tau_gps
    double clock_drift = 0.0;  // gamma_n
};

// Throws GnssInputError naming the field for an ephemeris that cannot describe a GLONASS orbit (non-finite values,
// |pos| outside [2e7, 3e7] m, |vel| above 5 km/s, |acc| above 1e-4 m/s^2, tb outside the week, channel outside
// -7..+6). Checked by glonass_ephemeris_state and the GlonassTrack constructor.
void validate(const GlonassEphemeris& eph);

// Right-hand side of the ICD A.3.1.2 equations: acceleration in the rotating PZ-90 frame.
Eigen::Vector3d glonass_acceleration(const Eigen::Vector3d& r, const Eigen::Vector3d& v, const Eigen::Vector3d& acc_ls);

// One classical RK4 step of (r, v) over h seconds (h may be negative).
void glonass_rk4_step(Eigen::Vector3d& r, Eigen::Vector3d& v, const Eigen::Vector3d& acc_ls, double h);

// Reference propagation: from tb to t in ceil(|t - tb| / max_step_s) equal RK4 steps.
GlonassSatState glonass_ephemeris_state(const GlonassEphemeris& eph, const GpsTime& t, double max_step_s = 10.0);

// Fast propagation for one ephemeris: RK4 nodes at tb + k*step over +-span are integrated once; a query takes
// the node nearest tb-side and one partial RK4 step, which is the same scheme as integrating from tb with that
// step and a final shorter one. The nodes are integrated when a query first reaches them (each direction is one
// sequential integration, so a node is the same doubles whenever it is made): a track queried only near tb, or
// on one side, costs only that. state() is const but fills the node cache, so one track serves one thread.
class GlonassTrack {
public:
    explicit GlonassTrack(const GlonassEphemeris& eph, double step_s = 10.0, double span_s = 1200.0);
    GlonassSatState state(const GpsTime& t) const;
    const GlonassEphemeris& ephemeris() const { return eph_; }

private:
    GlonassEphemeris eph_;
    double step_;
    size_t last_node_ = 0;  // nodes 0..last_node_ each way cover the span
    mutable std::vector<Eigen::Vector3d> r_fwd_, v_fwd_, r_bwd_, v_bwd_;  // index k: tb +/- k*step, as far as made
};

struct GlonassEphemerisOptions {
    double tb_interval_s = 1800.0;   // tb every 30 min, each ephemeris used for +-15 min
    double tb_phase_s = 900.0;       // tb at 900 + 1800 k s of the day in UTC (interval centres; the GLONASS
                                     // ICD's tb is a 15-minute index of UTC(SU) + 3 h)
    bool tb_on_utc = true;           // the grid in UTC (GPS time + GPS-UTC at the start); false: in GPS time
    double step_s = 10.0;            // RK4 step of the truth chain
    bool luni_solar = true;          // fill acc_m_s2 from the Sun/Moon model (else zero)
    double tau_gps_s = 0.0;          // GPS - GLONASS fractional offset broadcast and applied in the truth
};

// Ephemerides of one satellite with tb covering [t_start, t_end]. The state at the first tb is the mean orbit's
// Earth-fixed state; each following one is that state integrated on by the ICD equations, with each interval's
// own luni-solar acceleration over its half of the gap, so the ephemerides are samples of one trajectory and
// switching between them at interval boundaries is continuous to the RK4 error.
//
// The chain one tb at a time, so a trial that stops early integrates only as far as it got (issue 15.2): next()
// integrates on from the previous tb, the same operations in the same order as the whole chain, so the k-th
// ephemeris is the same doubles however far the chain is taken. The tb times are all known at construction.
// Throws GnssInputError on a bad step, interval or span.
class GlonassEphemerisChain {
public:
    GlonassEphemerisChain(const SatelliteRecord& sat, const GpsTime& t_start, const GpsTime& t_end,
                          const GlonassEphemerisOptions& opt = {});
    int count() const { return static_cast<int>(tbs_.size()); }  // ephemerides of the span
    int made() const { return made_; }                           // returned by next() so far
    const std::vector<GpsTime>& tbs() const { return tbs_; }
    // The ephemeris at tbs()[made()]; throws std::logic_error past the last one.
    GlonassEphemeris next();

private:
    Eigen::Vector3d acc_at(const Eigen::Vector3d& pos, const GpsTime& when) const;

    SatelliteRecord sat_;
    GlonassEphemerisOptions opt_;
    std::vector<GpsTime> tbs_;
    int half_steps_ = 0;  // RK4 steps over half an interval
    double h_ = 0.0;      // their length
    int made_ = 0;
    Eigen::Vector3d r_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero(), acc_ = Eigen::Vector3d::Zero();
};

// The whole chain at once.
std::vector<GlonassEphemeris> make_glonass_ephemerides(const SatelliteRecord& sat, const GpsTime& t_start,
                                                       const GpsTime& t_end,
                                                       const GlonassEphemerisOptions& opt = {});

}  // namespace sepnav

#include "gnss/constellation_from_ephemeris.hpp"

#include <cmath>
#include <cstdio>
#include <map>

#include "environment/constants.hpp"
#include "gnss/input_error.hpp"

namespace sepnav {

namespace {

// The mean orbit of a GPS-form ephemeris whose node is Earth-fixed (GPS, Galileo, BeiDou MEO / IGSO): the inverse
// of make_gps_ephemeris / make_kepler_ephemeris with t_ref = toe. Omega_k(t_k = 0) = Omega_0 - omega_e toe
// (IS-GPS-200 Table 20-IV) is the Greenwich node at toe; toe in seconds of the system's own week.
KeplerOrbit earth_fixed_orbit(const GpsTime& t_ref, double toe_sow_s, double sqrt_a, double e, double i0,
                              double idot, double omega0, double omega_dot, double omega, double m0, double delta_n,
                              double mu, double omega_e)
{
    KeplerOrbit o;
    o.t_ref = t_ref;
    o.sqrt_a = sqrt_a;
    o.e = e;
    o.i_ref = i0;
    o.idot = idot;
    o.node_lon_ref = omega0 - omega_e * toe_sow_s;
    o.node_dot = omega_dot;  // with earth_rate = omega_e, node_dot - earth_rate is the broadcast Omega_dot - omega_e
    o.argp = omega;
    o.m_ref = m0;
    o.delta_n = delta_n;
    o.gm = mu;
    o.earth_rate = omega_e;
    return o;
}

// BeiDou GEO: the elements describe the orbit in the GK frame, the inertial frame of toe turned by R_X(+5 deg)
// (BDS-SIS-ICD-B1I 5.2.4.12). Undo make_kepler_ephemeris's turn: orbit_in = R_x(+5 deg) R_z(Omega') R_x(i')
// R_z(omega') (active rotations), then read node, inclination and perigee of the true orbit from it.
KeplerOrbit geo_orbit(const KeplerEphemeris& eph, const GpsTime& t_ref)
{
    const double node_gk = eph.omega0 - constants::kBdsEarthRate * eph.toe_s;
    const Eigen::Matrix3d m = Eigen::AngleAxisd(kBdsGeoTiltRad, Eigen::Vector3d::UnitX()).toRotationMatrix() *
                              (Eigen::AngleAxisd(node_gk, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(eph.i0, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(eph.omega, Eigen::Vector3d::UnitZ()))
                                  .toRotationMatrix();
    KeplerOrbit o;
    o.t_ref = t_ref;
    o.sqrt_a = eph.sqrt_a;
    o.e = eph.e;
    const double sin_i = std::hypot(m(0, 2), m(1, 2));
    o.i_ref = std::atan2(sin_i, m(2, 2));
    if (sin_i > 1e-12) {
        o.node_lon_ref = std::atan2(m(0, 2), -m(1, 2));
        o.argp = std::atan2(m(2, 0), m(2, 1));
    } else {
        // Equatorial: node and perigee are one angle about z.
        o.node_lon_ref = 0.0;
        o.argp = std::atan2(m(1, 0), m(0, 0));
    }
    o.m_ref = eph.m0;
    o.idot = 0.0;
    o.node_dot = 0.0;
    o.delta_n = eph.delta_n;
    o.gm = constants::kBdsGm;
    o.earth_rate = constants::kBdsEarthRate;
    return o;
}

// The clock polynomial at toe (the record's af0 / af1 / af2 hold at toc).
void set_clock(SatelliteRecord& s, double af0, double af1, double af2, double toe_minus_toc_s)
{
    s.clock_af0_s = af0 + af1 * toe_minus_toc_s + af2 * toe_minus_toc_s * toe_minus_toc_s;
    s.clock_af1 = af1 + 2.0 * af2 * toe_minus_toc_s;
}

// toe - toc in seconds, across a week end (both are seconds of the same week's neighbourhood).
double toe_minus_toc(double toe_s, double toc_s)
{
    double d = toe_s - toc_s;
    if (d > 302400.0) d -= constants::kSecondsPerWeek;
    if (d < -302400.0) d += constants::kSecondsPerWeek;
    return d;
}

std::string format_days(double s)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", s / 86400.0);
    return buf;
}

template <class Eph, class TimeOf, class Prefer>
Constellation pick(const std::vector<Eph>& ephs, GnssSystem system, const GpsTime& near, const std::string& name,
                   const EphemerisPickOptions& opt, TimeOf time_of, Prefer prefer)
{
    std::map<int, const Eph*> best;
    std::map<int, double> best_dt;
    for (const Eph& e : ephs) {
        const double dt = std::fabs(gps_diff_s(time_of(e), near));
        auto it = best.find(e.prn);
        if (it == best.end() || dt < best_dt[e.prn] || (dt == best_dt[e.prn] && prefer(e, *it->second))) {
            best[e.prn] = &e;
            best_dt[e.prn] = dt;
        }
    }
    if (best.empty())
        throw GnssInputError(name + ": no " + gnss_system_name(system) + " ephemeris in the file");
    Constellation c;
    c.system = system;
    c.source = name;
    for (const auto& [prn, e] : best) {
        if (best_dt[prn] > opt.max_age_s) {
            const GpsTime t = time_of(*e);
            throw GnssInputError(name + ": " + gnss_system_name(system) + " PRN " + std::to_string(prn) +
                                 ": the nearest ephemeris (toe GPS week " + std::to_string(t.week) + " tow " +
                                 std::to_string(t.tow_s) + " s) is " + format_days(best_dt[prn]) +
                                 " days from the trial start (at most " + format_days(opt.max_age_s) +
                                 "): set [gnss] start_week / start_tow_s near the file's time");
        }
        c.sats.push_back(satellite_from_ephemeris(*e));
    }
    return c;
}

}  // namespace

SatelliteRecord satellite_from_ephemeris(const GpsEphemeris& eph)
{
    validate(eph);
    SatelliteRecord s;
    s.system = GnssSystem::Gps;
    s.id = eph.prn;
    s.health = eph.health;
    s.orbit_type = kOrbitMeo;
    s.orbit = earth_fixed_orbit(GpsTime{eph.week, eph.toe_s}, eph.toe_s, eph.sqrt_a, eph.e, eph.i0, eph.idot,
                                eph.omega0, eph.omega_dot, eph.omega, eph.m0, eph.delta_n, constants::kGpsGm,
                                constants::kEarthRate);
    set_clock(s, eph.af0, eph.af1, eph.af2, toe_minus_toc(eph.toe_s, eph.toc_s));
    s.tgd_s = eph.tgd_s;
    return s;
}

SatelliteRecord satellite_from_ephemeris(const KeplerEphemeris& eph)
{
    validate(eph);
    SatelliteRecord s;
    s.system = eph.system;
    s.id = eph.prn;
    s.health = eph.health;
    const GpsTime t_ref = from_system_time(eph.system, eph.week, eph.toe_s);
    const bool bds = eph.system == GnssSystem::Beidou;
    if (bds && is_beidou_geo_prn(eph.prn)) {
        s.orbit_type = kOrbitGeo;
        s.orbit = geo_orbit(eph, t_ref);
    } else {
        // IGSO: geosynchronous (a about 42,164 km) and inclined; BeiDou MEO has a about 27,906 km.
        s.orbit_type = bds && eph.sqrt_a * eph.sqrt_a > 36.0e6 ? kOrbitIgso : kOrbitMeo;
        const double mu = bds ? constants::kBdsGm : constants::kGalGm;
        const double omega_e = bds ? constants::kBdsEarthRate : constants::kGalEarthRate;
        s.orbit = earth_fixed_orbit(t_ref, eph.toe_s, eph.sqrt_a, eph.e, eph.i0, eph.idot, eph.omega0,
                                    eph.omega_dot, eph.omega, eph.m0, eph.delta_n, mu, omega_e);
    }
    set_clock(s, eph.af0, eph.af1, eph.af2, toe_minus_toc(eph.toe_s, eph.toc_s));
    // The group delay an E1 / B1I single-frequency user applies (kepler_single_frequency_clock_s).
    s.tgd_s = eph.system == GnssSystem::Galileo ? (eph.nav_type == kNavGalFnav ? eph.tgd1_s : eph.tgd2_s)
                                                 : eph.tgd1_s;
    return s;
}

Constellation constellation_from_ephemerides(const std::vector<GpsEphemeris>& ephs, const GpsTime& near,
                                             const std::string& name, const EphemerisPickOptions& opt)
{
    return pick(
        ephs, GnssSystem::Gps, near, name, opt, [](const GpsEphemeris& e) { return GpsTime{e.week, e.toe_s}; },
        [](const GpsEphemeris&, const GpsEphemeris&) { return false; });
}

Constellation constellation_from_ephemerides(const std::vector<KeplerEphemeris>& ephs, GnssSystem system,
                                             const GpsTime& near, const std::string& name,
                                             const EphemerisPickOptions& opt)
{
    if (system != GnssSystem::Galileo && system != GnssSystem::Beidou)
        throw GnssInputError(name + ": constellation_from_ephemerides: " + gnss_system_name(system) +
                             " has no Keplerian ephemeris message here");
    std::vector<KeplerEphemeris> mine;
    for (const KeplerEphemeris& e : ephs)
        if (e.system == system) mine.push_back(e);
    return pick(
        mine, system, near, name, opt,
        [](const KeplerEphemeris& e) { return from_system_time(e.system, e.week, e.toe_s); },
        [](const KeplerEphemeris& a, const KeplerEphemeris& b) {
            return a.nav_type == kNavGalInav && b.nav_type == kNavGalFnav;
        });
}

}  // namespace sepnav

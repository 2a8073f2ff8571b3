#include "gnss/ephemeris_kepler.hpp"

#include <cmath>
#include <string>

#include "environment/constants.hpp"
#include "gnss/input_error.hpp"

namespace sepnav {

namespace {

double wrap_pi(double a)
{
    a = std::fmod(a + constants::kPi, 2.0 * constants::kPi);
    if (a < 0.0) a += 2.0 * constants::kPi;
    return a - constants::kPi;
}

struct SystemConstants {
    double mu, omega_e, f;
};

SystemConstants constants_of(GnssSystem s)
{
    using namespace constants;
    if (s == GnssSystem::Galileo) return {kGalGm, kGalEarthRate, kGalF};
    return {kBdsGm, kBdsEarthRate, kBdsF};
}

KeplerBroadcastOrbit orbit_of(const KeplerEphemeris& e)
{
    KeplerBroadcastOrbit o;
    o.toe_s = e.toe_s;
    o.sqrt_a = e.sqrt_a;
    o.e = e.e;
    o.i0 = e.i0;
    o.omega0 = e.omega0;
    o.omega = e.omega;
    o.m0 = e.m0;
    o.delta_n = e.delta_n;
    o.idot = e.idot;
    o.omega_dot = e.omega_dot;
    o.cuc = e.cuc;
    o.cus = e.cus;
    o.cic = e.cic;
    o.cis = e.cis;
    o.crc = e.crc;
    o.crs = e.crs;
    return o;
}

std::string sat_name(const SatelliteRecord& s)
{
    return std::string(gnss_system_name(s.system)) + " PRN " + std::to_string(s.id);
}

}  // namespace

KeplerAlgorithmState kepler_user_algorithm(const KeplerBroadcastOrbit& el, double tk, double mu, double omega_e,
                                           KeplerNodeFrame frame)
{
    // IS-GPS-200 Table 20-IV (the GPS code this was factored from keeps its results bit for bit: same operations
    // in the same order).
    const double a = el.sqrt_a * el.sqrt_a;
    const double n0 = std::sqrt(mu / (a * a * a));
    const double n = n0 + el.delta_n;
    const double mk = el.m0 + n * tk;
    const double ek = solve_kepler(mk, el.e);
    const double se = std::sin(ek), ce = std::cos(ek);
    const double one_minus = 1.0 - el.e * ce;
    const double root = std::sqrt(1.0 - el.e * el.e);
    const double nu = std::atan2(root * se, ce - el.e);
    const double phi = nu + el.omega;
    const double s2 = std::sin(2.0 * phi), c2 = std::cos(2.0 * phi);
    const double du = el.cus * s2 + el.cuc * c2;
    const double dr = el.crs * s2 + el.crc * c2;
    const double di = el.cis * s2 + el.cic * c2;
    const double u = phi + du;
    const double r = a * one_minus + dr;
    const double inc = el.i0 + di + el.idot * tk;
    const double xp = r * std::cos(u), yp = r * std::sin(u);
    const bool geo = frame == KeplerNodeFrame::BdsGeo;
    // Earth-fixed node, or (BeiDou GEO) the node in the inertial frame of toe: no -omega_e t_k.
    const double node = geo ? el.omega0 + el.omega_dot * tk - omega_e * el.toe_s
                            : el.omega0 + (el.omega_dot - omega_e) * tk - omega_e * el.toe_s;
    const double so = std::sin(node), co = std::cos(node), si = std::sin(inc), ci = std::cos(inc);

    KeplerAlgorithmState st;
    st.pos_m = Eigen::Vector3d(xp * co - yp * ci * so, xp * so + yp * ci * co, yp * si);

    // Rates (IS-GPS-200 Table 20-IV, SV velocity).
    const double edot = n / one_minus;
    const double nudot = edot * root / one_minus;
    const double incdot = el.idot + 2.0 * nudot * (el.cis * c2 - el.cic * s2);
    const double udot = nudot + 2.0 * nudot * (el.cus * c2 - el.cuc * s2);
    const double rdot = el.e * a * edot * se + 2.0 * nudot * (el.crs * c2 - el.crc * s2);
    const double nodedot = geo ? el.omega_dot : el.omega_dot - omega_e;
    const double xpdot = rdot * std::cos(u) - r * udot * std::sin(u);
    const double ypdot = rdot * std::sin(u) + r * udot * std::cos(u);
    st.vel_m_s = Eigen::Vector3d(
        xpdot * co - ypdot * ci * so + yp * si * incdot * so - (xp * so + yp * ci * co) * nodedot,
        xpdot * so + ypdot * ci * co - yp * si * incdot * co + (xp * co - yp * ci * so) * nodedot,
        ypdot * si + yp * ci * incdot);
    st.sin_ek = se;
    st.cos_ek = ce;
    st.ek_dot = edot;
    if (!geo) return st;

    // BeiDou GEO: [X Y Z] = R_Z(omega_e t_k) R_X(-5 deg) [X_GK Y_GK Z_GK], with the ICD's R_X(p) = [[1,0,0],
    // [0,cos p,sin p],[0,-sin p,cos p]], R_Z(p) = [[cos p,sin p,0],[-sin p,cos p,0],[0,0,1]]. Velocity: the same
    // rotations of the GK-frame velocity, plus the derivative of R_Z, which is -omega_e z x r.
    const double cx = std::cos(-kBdsGeoTiltRad), sx = std::sin(-kBdsGeoTiltRad);
    const double p = omega_e * tk;
    const double cz = std::cos(p), sz = std::sin(p);
    auto rotate = [&](const Eigen::Vector3d& g) {
        const Eigen::Vector3d q(g.x(), cx * g.y() + sx * g.z(), -sx * g.y() + cx * g.z());
        return Eigen::Vector3d(cz * q.x() + sz * q.y(), -sz * q.x() + cz * q.y(), q.z());
    };
    st.pos_m = rotate(st.pos_m);
    st.vel_m_s = rotate(st.vel_m_s) + omega_e * Eigen::Vector3d(st.pos_m.y(), -st.pos_m.x(), 0.0);
    return st;
}

KeplerEphemeris make_kepler_ephemeris(const SatelliteRecord& sat, const GpsTime& toe, const KeplerEphemerisOptions& opt)
{
    using namespace constants;
    if (sat.system != GnssSystem::Galileo && sat.system != GnssSystem::Beidou)
        throw GnssInputError("make_kepler_ephemeris: " + sat_name(sat) + ": system is not Galileo or BeiDou (" +
                             std::string(gnss_system_name(sat.system)) + " has its own ephemeris)");
    const bool bds = sat.system == GnssSystem::Beidou;
    const bool geo = bds && is_beidou_geo_prn(sat.id);
    if ((sat.orbit_type == kOrbitGeo) != geo || (!bds && sat.orbit_type != kOrbitMeo))
        throw GnssInputError("make_kepler_ephemeris: " + sat_name(sat) + ": field 'orbit_type' value " +
                             std::to_string(sat.orbit_type) +
                             (bds ? ": a BeiDou satellite is GEO (orbit_type 2) exactly when its PRN is 1-5 or 59-63"
                                  : ": Galileo satellites are MEO (orbit_type 0)"));
    const SystemConstants sc = constants_of(sat.system);
    const SystemTime ts = to_system_time(sat.system, toe);
    const KeplerOrbit& o = sat.orbit;
    const double dt = gps_diff_s(toe, o.t_ref);
    const double a = o.sqrt_a * o.sqrt_a;
    const double n = std::sqrt(o.gm / (a * a * a)) + o.delta_n;

    KeplerEphemeris e;
    e.system = sat.system;
    e.prn = sat.id;
    e.nav_type = !bds ? kNavGalInav : geo ? kNavBdsD2 : kNavBdsD1;
    e.week = ts.week;
    e.toe_s = ts.sow_s;
    e.toc_s = ts.sow_s;
    e.sqrt_a = o.sqrt_a;
    e.e = o.e;
    // The user's mean motion sqrt(mu / A^3) + delta_n must be the orbit's sqrt(gm / a^3) + delta_n (the same
    // number when gm is the system's mu, as the constellations here make it).
    e.delta_n = o.delta_n + (std::sqrt(o.gm / (a * a * a)) - std::sqrt(sc.mu / (a * a * a)));
    if (!geo) {
        e.i0 = o.i_ref + o.idot * dt;
        // Omega_k(t_k = 0) = Omega_0 - omega_e toe must equal the Greenwich node longitude at toe; toe is in
        // seconds of the SYSTEM week (BDT sow is GPS tow - 14 s).
        e.omega0 = wrap_pi(o.node_lon_ref + (o.node_dot - o.earth_rate) * dt + sc.omega_e * ts.sow_s);
        e.omega = o.argp;
        e.m0 = wrap_pi(o.m_ref + n * dt);
        e.idot = o.idot;
        // The node's Earth-fixed rate Omega_dot - omega_e must be the orbit's node_dot - earth_rate.
        e.omega_dot = o.node_dot + (sc.omega_e - o.earth_rate);
    } else {
        if (o.node_dot != 0.0 || o.idot != 0.0 || o.earth_rate != sc.omega_e)
            throw GnssInputError("make_kepler_ephemeris: " + sat_name(sat) +
                                 ": a GEO ephemeris needs a two-body orbit turning with the BDS earth rate (node_dot " +
                                 std::to_string(o.node_dot) + ", idot " + std::to_string(o.idot) + ", earth_rate " +
                                 std::to_string(o.earth_rate) + ")");
        // The orbit in the inertial frame aligned with ECEF at toe: node at its Greenwich longitude then, fixed.
        const double node_in = o.node_lon_ref - o.earth_rate * dt;
        const Eigen::Matrix3d orbit_in = (Eigen::AngleAxisd(node_in, Eigen::Vector3d::UnitZ()) *
                                          Eigen::AngleAxisd(o.i_ref, Eigen::Vector3d::UnitX()) *
                                          Eigen::AngleAxisd(o.argp, Eigen::Vector3d::UnitZ()))
                                             .toRotationMatrix();
        // Into the broadcast (GK) frame: the inverse of the user's R_X(-5 deg), an active turn by -5 deg about x.
        const Eigen::Matrix3d m = Eigen::AngleAxisd(-kBdsGeoTiltRad, Eigen::Vector3d::UnitX()).toRotationMatrix() *
                                  orbit_in;
        // m = R_z(Omega') R_x(i') R_z(omega') (active): the elements in the GK frame. i' is near 5 deg for a GEO,
        // so the node is well defined.
        const double inc_gk = std::atan2(std::hypot(m(0, 2), m(1, 2)), m(2, 2));
        const double node_gk = std::atan2(m(0, 2), -m(1, 2));
        const double argp_gk = std::atan2(m(2, 0), m(2, 1));
        const double mean_anom = o.m_ref + n * dt;
        e.i0 = inc_gk;
        // Omega_k(t_k = 0) = Omega_0 - omega_e toe is the GK-frame node.
        e.omega0 = wrap_pi(node_gk + sc.omega_e * ts.sow_s);
        if (o.e == 0.0) {
            e.omega = 0.0;  // circular: perigee at the node, m0 is the argument of latitude
            e.m0 = wrap_pi(argp_gk + mean_anom);
        } else {
            e.omega = wrap_pi(argp_gk);
            e.m0 = wrap_pi(mean_anom);
        }
        e.idot = 0.0;
        e.omega_dot = 0.0;
    }
    e.af0 = sat.clock_af0_s + sat.clock_af1 * dt;
    e.af1 = sat.clock_af1;
    e.af2 = 0.0;
    if (!bds) {
        e.tgd1_s = sat.tgd_s;  // BGD(E1,E5a): the model has one group delay per satellite
        e.tgd2_s = sat.tgd_s;  // BGD(E1,E5b), what an E1 I/NAV user applies
        // IODnav: a new issue at every toe (10-min steps give unique values over a week's 1008 modulo 1024).
        const long step = static_cast<long>(ts.week) * 1008 + static_cast<long>(ts.sow_s / 600.0);
        e.iod = static_cast<int>(step % 1024);
        e.iodc = e.iod;
        e.accuracy_m = opt.galileo_sisa_m;
    } else {
        e.tgd1_s = sat.tgd_s;
        e.tgd2_s = 0.0;
        e.iod = 0;
        e.iodc = 0;
        e.accuracy_m = opt.beidou_ura_m;
    }
    e.health = sat.health;
    return e;
}

void validate(const KeplerEphemeris& e)
{
    const bool gal = e.system == GnssSystem::Galileo, bds = e.system == GnssSystem::Beidou;
    const std::string who = std::string(gal ? "Galileo" : bds ? "BeiDou" : "Kepler") + " ephemeris PRN " +
                            std::to_string(e.prn) + ": field '";
    auto bad = [&](const char* field, double v, const char* what) {
        throw GnssInputError(who + field + "' value " + std::to_string(v) + ": " + what);
    };
    if (!gal && !bds) bad("system", static_cast<int>(e.system), "not Galileo (3) or BeiDou (4)");
    if (gal && (e.prn < 1 || e.prn > 36)) bad("prn", e.prn, "outside the Galileo SVIDs 1..36");
    if (bds && (e.prn < 1 || e.prn > 63)) bad("prn", e.prn, "outside the BeiDou PRNs 1..63");
    if (gal && e.nav_type != kNavGalInav && e.nav_type != kNavGalFnav)
        bad("nav_type", e.nav_type, "not I/NAV (1) or F/NAV (2)");
    if (bds && e.nav_type != kNavBdsD1 && e.nav_type != kNavBdsD2) bad("nav_type", e.nav_type, "not D1 (3) or D2 (4)");
    const double all[] = {e.toe_s, e.toc_s, e.sqrt_a, e.e, e.i0, e.omega0, e.omega, e.m0, e.delta_n, e.idot,
                          e.omega_dot, e.cuc, e.cus, e.cic, e.cis, e.crc, e.crs, e.af0, e.af1, e.af2, e.tgd1_s,
                          e.tgd2_s, e.accuracy_m};
    const char* names[] = {"toe_s", "toc_s", "sqrt_a", "e", "i0", "omega0", "omega", "m0", "delta_n", "idot",
                           "omega_dot", "cuc", "cus", "cic", "cis", "crc", "crs", "af0", "af1", "af2", "tgd1_s",
                           "tgd2_s", "accuracy_m"};
    for (size_t k = 0; k < sizeof(all) / sizeof(all[0]); ++k)
        if (!std::isfinite(all[k])) bad(names[k], all[k], "not finite");
    if (!(e.sqrt_a >= 4500.0 && e.sqrt_a <= 7000.0)) bad("sqrt_a", e.sqrt_a, "outside [4500, 7000] m^0.5");
    if (!(e.e >= 0.0 && e.e <= 0.1)) bad("e", e.e, "outside [0, 0.1]");
    if (!(e.toe_s >= 0.0 && e.toe_s < 604800.0)) bad("toe_s", e.toe_s, "outside [0, 604800)");
    if (!(e.toc_s >= 0.0 && e.toc_s < 604800.0)) bad("toc_s", e.toc_s, "outside [0, 604800)");
    if (e.week < 0) bad("week", e.week, "negative");
}

KeplerSatState kepler_ephemeris_state(const KeplerEphemeris& eph, const GpsTime& t)
{
    validate(eph);
    const SystemConstants sc = constants_of(eph.system);
    const bool geo = eph.system == GnssSystem::Beidou && is_beidou_geo_prn(eph.prn);
    // t_k and the clock's dt in the system's time: its toe / toc in GPS time (exact for whole-second toe), then
    // differences in GPS time, which keep their nanosecond resolution.
    const double tk = gps_diff_s(t, from_system_time(eph.system, eph.week, eph.toe_s));
    const double tc = gps_diff_s(t, from_system_time(eph.system, eph.week, eph.toc_s));
    const KeplerAlgorithmState k = kepler_user_algorithm(orbit_of(eph), tk, sc.mu, sc.omega_e,
                                                         geo ? KeplerNodeFrame::BdsGeo : KeplerNodeFrame::EarthFixed);
    KeplerSatState st;
    st.pos_m = k.pos_m;
    st.vel_m_s = k.vel_m_s;
    st.relativistic_s = sc.f * eph.e * eph.sqrt_a * k.sin_ek;
    st.clock_s = eph.af0 + eph.af1 * tc + eph.af2 * tc * tc + st.relativistic_s;
    st.clock_drift = eph.af1 + 2.0 * eph.af2 * tc + sc.f * eph.e * eph.sqrt_a * k.cos_ek * k.ek_dot;
    return st;
}

}  // namespace sepnav

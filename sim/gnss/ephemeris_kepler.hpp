// Galileo and BeiDou broadcast Keplerian ephemeris (fields as lcmtypes/kepler_ephemeris_t.lcm without utime,
// which the publisher sets), its generation from a constellation satellite, and the user algorithm for truth
// positions. Both systems broadcast GPS's 16 orbit parameters for GPS's user algorithm (IS-GPS-200 Table 20-IV)
// with their own constants: Galileo OS SIS ICD 5.1.1 (mu, omega_e, GST), BDS-SIS-ICD-B1I 5.2.4.12 (CGCS2000 mu,
// omega_e, BDT), and BeiDou GEO satellites (PRN 1-5, 59-63) with their own node and frame rotation.
//
// kepler_user_algorithm below is that common algorithm, shared with gps_ephemeris_state.
#pragma once

#include <Eigen/Dense>

#include "environment/constants.hpp"
#include "gnss/constellation.hpp"
#include "gnss/system_time.hpp"

namespace sepnav {

// ---- The shared user algorithm ---------------------------------------------------------------------------------

// The 16 orbit parameters and toe (seconds of the system's week: it enters as the -omega_e toe of the node).
struct KeplerBroadcastOrbit {
    double toe_s = 0.0;
    double sqrt_a = 0.0, e = 0.0, i0 = 0.0, omega0 = 0.0, omega = 0.0, m0 = 0.0;
    double delta_n = 0.0, idot = 0.0, omega_dot = 0.0;
    double cuc = 0.0, cus = 0.0, cic = 0.0, cis = 0.0, crc = 0.0, crs = 0.0;
};

enum class KeplerNodeFrame {
    EarthFixed,  // GPS, Galileo, BeiDou MEO/IGSO: Omega_k = Omega0 + (Omega_dot - omega_e) t_k - omega_e toe
    BdsGeo,      // BeiDou GEO (BDS-SIS-ICD-B1I 5.2.4.12): inertial node, then R_Z(omega_e t_k) R_X(-5 deg)
};

struct KeplerAlgorithmState {
    Eigen::Vector3d pos_m;    // ECEF of the system's frame at the time toe + t_k
    Eigen::Vector3d vel_m_s;  // its time derivative (Earth-fixed velocity)
    double sin_ek = 0.0, cos_ek = 0.0;  // of the eccentric anomaly, for the relativistic clock term
    double ek_dot = 0.0;                // dE_k/dt, rad/s
};

// Position and velocity at t_k seconds from toe, with the system's mu and omega_e (IS-GPS-200 Table 20-IV and its
// velocity equations; BDS-SIS-ICD-B1I 5.2.4.12 for the GEO frame). The elements are not checked here: the
// callers validate their ephemeris first.
KeplerAlgorithmState kepler_user_algorithm(const KeplerBroadcastOrbit& el, double tk, double mu, double omega_e,
                                           KeplerNodeFrame frame = KeplerNodeFrame::EarthFixed);

// ---- Galileo / BeiDou ephemeris --------------------------------------------------------------------------------

// kepler_ephemeris_t NAV_*: the message the data come from.
inline constexpr int kNavGalInav = 1;
inline constexpr int kNavGalFnav = 2;
inline constexpr int kNavBdsD1 = 3;  // MEO / IGSO
inline constexpr int kNavBdsD2 = 4;  // GEO

// The BeiDou GEO broadcast frame is the inertial frame of toe turned by R_X(-5 deg)^T = R_X(+5 deg) (passive):
// BDS-SIS-ICD-B1I 5.2.4.12 takes positions back with R_X(-5 deg).
inline constexpr double kBdsGeoTiltRad = 5.0 * constants::kDegToRad;

// BeiDou GEO PRNs (BDS-SIS-ICD-B1I 5.2.4.12): their ephemerides use the GEO algorithm, whatever nav_type says.
inline bool is_beidou_geo_prn(int prn) { return (prn >= 1 && prn <= 5) || (prn >= 59 && prn <= 63); }

struct KeplerEphemeris {
    GnssSystem system = GnssSystem::Galileo;
    int prn = 0;                // Galileo SVID 1..36, BeiDou PRN 1..63
    int nav_type = kNavGalInav;
    int week = 0;               // week of toe in the system's own time: GST week (Galileo), BDT week (BeiDou)
    double toe_s = 0.0;         // seconds of that week (GST / BDT)
    double toc_s = 0.0;
    double sqrt_a = 0.0;
    double e = 0.0;
    double i0 = 0.0;
    double omega0 = 0.0;
    double omega = 0.0;
    double m0 = 0.0;
    double delta_n = 0.0;
    double idot = 0.0;
    double omega_dot = 0.0;
    double cuc = 0.0, cus = 0.0, cic = 0.0, cis = 0.0, crc = 0.0, crs = 0.0;
    double af0 = 0.0, af1 = 0.0, af2 = 0.0;  // SV clock minus the system time (GST / BDT)
    double tgd1_s = 0.0;  // Galileo BGD(E1,E5a); BeiDou TGD1 (B1I)
    double tgd2_s = 0.0;  // Galileo BGD(E1,E5b); BeiDou TGD2 (B2I)
    int iod = 0;          // Galileo IODnav (10 bits); BeiDou AODE (5 bits)
    int iodc = 0;         // Galileo IODnav again; BeiDou AODC (5 bits)
    int health = 0;       // 0 healthy
    double accuracy_m = 0.0;  // Galileo SISA, BeiDou URA
};

struct KeplerSatState {
    Eigen::Vector3d pos_m;
    Eigen::Vector3d vel_m_s;
    double clock_s = 0.0;        // SV clock minus the system time: af0 + af1 dt + af2 dt^2 + relativistic, no TGD/BGD
    double clock_drift = 0.0;    // d(clock_s)/dt, s/s
    double relativistic_s = 0.0; // F e sqrt(A) sin E_k, F = -2 sqrt(mu) / c^2
};

struct KeplerEphemerisOptions {
    double galileo_sisa_m = 3.12;  // the SISA the Galileo satellites broadcast in service
    double beidou_ura_m = 2.0;     // URA index 0 nominal value
};

// Ephemeris with toe = toc = `toe` (given in GPS time, stored as the system's week and seconds of week),
// describing the satellite's mean orbit exactly (harmonic terms zero):
// - nav_type I/NAV for Galileo, D1 for BeiDou MEO/IGSO and D2 for GEO; af0 is the clock model at toe.
// - group delays: Galileo tgd1_s = tgd2_s = sat.tgd_s (an E1 I/NAV user applies BGD(E1,E5b)); BeiDou tgd1_s =
//   sat.tgd_s (TGD1, B1I), tgd2_s = 0.
// - iod: Galileo IODnav, new at every toe (10 bits); BeiDou AODE = AODC = 0 (they are ages of the data in hours in
//   BDS-SIS-ICD-B1I, and these sets are fresh; a BeiDou set is told apart by its toe).
// - MEO / IGSO: omega0 makes Omega_0 - omega_e toe (toe in seconds of the SYSTEM week: BDT is 14 s behind GPS)
//   the Greenwich node at toe. A KeplerOrbit whose gm or earth_rate is not the system's is still reproduced
//   exactly: the differences go into delta_n and omega_dot.
// - BeiDou GEO: the orbit at toe in the inertial frame aligned with ECEF at toe, rotated into the broadcast frame
//   (R_X(+5 deg) of it) and converted to elements; for a circular orbit omega = 0 and m0 is the argument of
//   latitude. The GEO frame cannot carry a drift of the true node or inclination, so the orbit must be two-body
//   (node_dot = idot = 0) and turn with the BDS earth rate, as make_beidou_nominal's are.
// Throws GnssInputError for a GPS or GLONASS satellite, a BeiDou satellite whose orbit_type (GEO or not) disagrees
// with its PRN (the user algorithm is chosen by PRN), or a GEO orbit outside the cases above.
KeplerEphemeris make_kepler_ephemeris(const SatelliteRecord& sat, const GpsTime& toe,
                                      const KeplerEphemerisOptions& opt = {});

// Throws GnssInputError naming the system, PRN, field and value for an ephemeris that cannot describe a Galileo or
// BeiDou orbit: system other than Galileo / BeiDou, PRN outside Galileo 1..36 / BeiDou 1..63, nav_type not of
// the system, non-finite values, sqrt_a outside [4500, 7000] m^0.5 (Galileo about 5440, BeiDou MEO 5282, IGSO /
// GEO 6493), e outside [0, 0.1], toe / toc outside the week, week < 0. kepler_ephemeris_state checks it on every
// call, so it never returns NaN.
void validate(const KeplerEphemeris& eph);

// The user algorithm at GPS time t (converted to the system's time for t_k and the clock's dt): ECEF position and
// velocity (GTRF / CGCS2000, both aligned with WGS-84 to centimetres), clock without group delay.
KeplerSatState kepler_ephemeris_state(const KeplerEphemeris& eph, const GpsTime& t);

// Satellite clock offset as a single-frequency user applies it: Galileo E1 with I/NAV data minus BGD(E1,E5b)
// (tgd2_s), with F/NAV data minus BGD(E1,E5a) (tgd1_s) (Galileo OS SIS ICD, broadcast group delay); BeiDou B1I
// minus TGD1 (BDS-SIS-ICD-B1I, equipment group delay differential).
inline double kepler_single_frequency_clock_s(const KeplerEphemeris& eph, const KeplerSatState& st)
{
    if (eph.system == GnssSystem::Galileo) return st.clock_s - (eph.nav_type == kNavGalFnav ? eph.tgd1_s : eph.tgd2_s);
    return st.clock_s - eph.tgd1_s;
}

}  // namespace sepnav

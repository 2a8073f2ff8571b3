// Carrier-to-noise density from the specified minimum received power of each system:
//   C/N0 [dB-Hz] = P_min + 20 log10(R_ref / R) + G_ant - (N0 + NF)
// P_min: GPS L1 C/A -158.5 dBW (IS-GPS-200 3.3.1.6), GLONASS L1 -161 dBW (ICD 5.1 3.3.1.6), Galileo E1 -157 dBW
// (OS SIS ICD 2.3.1, E1-B and E1-C together: a receiver tracking both has their power), BeiDou B1I -163 dBW (BDS-
// SIS-ICD-B1I 4.5, MEO, IGSO and GEO alike, so the higher orbits' longer reference range is this budget's) or B1C
// -159 dBW MEO / -161 dBW IGSO (BDS-SIS-ICD-B1C 1.0, data and pilot together; no GEO broadcasts it), all at
// the output of a 3 dBi linearly polarised antenna (equivalent to 0 dBic for the RHCP signal) for a user on the
// ground seeing the satellite at 5 deg elevation, so R_ref is that slant range to the nominal orbit radius and
// G_ant is the antenna's RHCP gain in dBic. N0 = -204 dBW/Hz (thermal, 290 K), NF the receiver noise figure.
// Optional fading (a dB offset per satellite) is drawn by the measurement generator and added by the caller.
#pragma once

#include "gnss/constellation.hpp"
#include "gnss/signal.hpp"

namespace sepnav {

struct LinkBudgetConfig {
    double gps_min_power_dbw = -158.5;
    double glonass_min_power_dbw = -161.0;
    double galileo_min_power_dbw = -157.0;
    double beidou_min_power_dbw = -163.0;
    // B1C, data and pilot together (BDS-SIS-ICD-B1C 1.0, received power on the ground): MEO -159 dBW, IGSO -161 dBW.
    double beidou_b1c_meo_min_power_dbw = -159.0;
    double beidou_b1c_igso_min_power_dbw = -161.0;
    double gps_orbit_radius_m = 26559.7e3;     // nominal radius for the reference range
    double glonass_orbit_radius_m = 25508.0e3;
    double galileo_orbit_radius_m = 29599.8e3;
    double beidou_meo_radius_m = 27906.1e3;
    double beidou_geo_radius_m = 42164.2e3;    // IGSO and GEO
    double reference_elevation_deg = 5.0;
    double noise_density_dbw_hz = -204.0;
    double noise_figure_db = 2.0;
};

// Slant range from a ground user (WGS-84 equatorial radius) to an orbit of radius r at elevation el.
double reference_range_m(double orbit_radius_m, double elevation_deg);
// Throws GnssInputError for out-of-range configuration or a non-positive range.
// high_orbit: a BeiDou IGSO or GEO satellite (its reference range is to the geosynchronous radius).
// signal: gnss_obs_t SIGNAL_* (BeiDou B1I or B1C).
double carrier_to_noise_dbhz(GnssSystem system, double range_m, double antenna_gain_dbic, const LinkBudgetConfig& cfg,
                             bool high_orbit = false, int signal = kSignalPrimary);

// The same in two parts: what the formula takes from the configuration for one satellite (P_min and R_ref, fixed
// for it: the measurement generator computes them once instead of a sincos and a sqrt every epoch), then C/N0
// at a range from them; carrier_to_noise_dbhz is the second applied to the first.
struct LinkReference {
    double min_power_dbw = 0.0;
    double reference_range_m = 0.0;
};
LinkReference link_reference(GnssSystem system, const LinkBudgetConfig& cfg, bool high_orbit = false,
                             int signal = kSignalPrimary);
double carrier_to_noise_dbhz(const LinkReference& ref, double range_m, double antenna_gain_dbic,
                             const LinkBudgetConfig& cfg);
void validate(const LinkBudgetConfig& cfg);

}  // namespace sepnav

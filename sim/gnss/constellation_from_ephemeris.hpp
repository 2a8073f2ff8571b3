// Constellations from broadcast ephemerides, e.g. a RINEX navigation file's records (docs/gnss-sim.md,
// "Constellations from files"). Each satellite's mean orbit is its ephemeris without the six harmonic terms
// (Cuc .. Crs, up to a few hundred metres of short-period motion): the same reading the almanac sources make, so
// the truth orbits are two-body ellipses with the broadcast secular rates (delta_n, Omega_dot, IDOT), and the
// ephemerides the simulator broadcasts from them describe them exactly. The clock is the broadcast polynomial
// moved to toe; the group delay the single-frequency user applies (GPS T_GD, Galileo BGD(E1,E5b) from I/NAV or
// BGD(E1,E5a) from F/NAV, BeiDou TGD1) becomes the satellite's tgd_s.
//
// BeiDou GEO records (PRN 1-5, 59-63) carry their elements in the BDS-SIS-ICD-B1I 5.2.4.12 frame (the inertial
// frame of toe tilted by 5 deg): they are turned back into the Earth-fixed node and inclination of the true orbit,
// and their Omega_dot and IDOT (a slow drift of that tilted frame) are dropped, because make_kepler_ephemeris can
// only broadcast a two-body GEO (over a trial's one or two orbits of the CubeSat the dropped drift moves a GEO by
// well under a kilometre at 36,000 km range).
#pragma once

#include <string>
#include <vector>

#include "gnss/constellation.hpp"
#include "gnss/ephemeris_gps.hpp"
#include "gnss/ephemeris_kepler.hpp"

namespace sepnav {

// One satellite from one ephemeris (validate() first: GnssInputError naming the field). BeiDou orbit_type from the
// PRN (GEO) and the orbit (IGSO: semi-major axis above 36,000 km), Galileo and GPS MEO.
SatelliteRecord satellite_from_ephemeris(const GpsEphemeris& eph);
SatelliteRecord satellite_from_ephemeris(const KeplerEphemeris& eph);

struct EphemerisPickOptions {
    // Refuse a satellite whose nearest ephemeris is farther than this from `near`: a mean orbit from one
    // ephemeris drifts from the real one by kilometres a day (its delta_n and rates hold over the fit interval).
    double max_age_s = 7.0 * 86400.0;
};

// One satellite per PRN of `system`: the ephemeris whose toe is nearest `near` (Galileo I/NAV before F/NAV at the
// same toe; on a tie the first in the list). GnssInputError when `name` holds no ephemeris of the system, or when
// a satellite's nearest one is farther than opt.max_age_s from `near` (naming the PRN, its toe and the distance).
Constellation constellation_from_ephemerides(const std::vector<GpsEphemeris>& ephs, const GpsTime& near,
                                             const std::string& name, const EphemerisPickOptions& opt = {});
Constellation constellation_from_ephemerides(const std::vector<KeplerEphemeris>& ephs, GnssSystem system,
                                             const GpsTime& near, const std::string& name,
                                             const EphemerisPickOptions& opt = {});

}  // namespace sepnav

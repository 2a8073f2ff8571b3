// Cubic Hermite interpolation of one satellite's truth state between nodes of the broadcast-ephemeris solution,
// for the measurement generator's per-epoch light-time solutions: the ephemeris (GPS Keplerian elements, or the
// GLONASS Runge-Kutta track) is evaluated at nodes every `node_step_s` seconds of the GPS week, and in between
// the position (with the velocity as its derivative) and the clock (with its drift) follow the cubic Hermite
// polynomial of the two nodes. Both nodes of a segment use the same data set, the one in force at the query time,
// so switching ephemerides at an interval boundary switches segments exactly as the direct evaluation does.
//
// Error: h^4/384 |x''''| for position; with the Earth-fixed angular rate of a GNSS satellite below 2.2e-4 rad/s
// and h = 20 s, below 3e-5 m (velocity below 5e-6 m/s); tests/sim/gnss/test_gnss_sat_state_interpolation checks
// it against the direct evaluation (worst measured: 1.0e-5 m, 1.5e-6 m/s).
#pragma once

#include "gnss/ephemeris_store.hpp"

namespace sepnav {

class SatStateInterpolator {
public:
    static constexpr double kDefaultNodeStepS = 20.0;

    // node_step_s must divide the GPS week (604800 s) and lie in (0, 60]; throws GnssInputError otherwise.
    SatStateInterpolator(const EphemerisStore& store, GnssSystem system, int id,
                         double node_step_s = kDefaultNodeStepS);

    // The truth state at t, as EphemerisStore::gps_state / glonass_state would give it (within the error above).
    SatTruthState state(const GpsTime& t);

private:
    const void* data_set_at(const GpsTime& t) const;
    SatTruthState direct(const void* data_set, const GpsTime& t) const;

    const EphemerisStore& store_;
    GnssSystem system_;
    int id_;
    double h_;
    const void* seg_data_ = nullptr;  // data set of the current segment (nullptr: none yet)
    bool seg_uniform_ = false;        // the same data set is in force at both ends, so everywhere in between
    GpsTime seg_t0_;
    SatTruthState n0_, n1_;
};

}  // namespace sepnav

// One trial's simulated world: the separation draw and 6-DOF propagator (sim/separation, sim/dynamics), the
// constellations shifted by the trial's epoch offset, the trial's broadcast ephemerides, the receiver clock and
// the measurement generator (sim/gnss). It produces, epoch by epoch, the truth and the measurements as plain
// structs; the publisher turns them into messages. Every random draw depends only on (seed, trial index).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gnss/constellation.hpp"
#include "gnss/ephemeris_store.hpp"
#include "gnss/gps_time.hpp"
#include "gnss/measurement_generator.hpp"
#include "gnss/receiver_clock.hpp"
#include "separation/initial_state.hpp"
#include "sil/sil_config.hpp"

namespace sepnav {

struct WorldEpoch {
    int64_t index = 0;
    double t_s = 0.0;        // since separation
    GpsTime gps_time;        // true GPS time of the epoch
    SixDofSample sample;
    StateEcef ecef;
    GnssEpoch gnss;
};

class TrialWorld {
public:
    TrialWorld(const TrialConfig& physics, const SilConfig& sil, std::uint64_t seed, std::uint64_t trial_index);

    double window_s() const { return window_s_; }
    int64_t num_epochs() const { return num_epochs_; }
    const TrialInitialState& initial() const { return init_; }
    const EphemerisStore& ephemerides() const { return *eph_; }
    const GpsTime& start_time() const { return t0_; }
    double epoch_offset_s() const { return epoch_offset_s_; }
    double earth_rotation_angle0_rad() const { return theta0_; }
    bool assisted() const { return sil_.assisted; }
    double rate_hz() const { return sil_.rate_hz; }
    const AntennaPattern& antenna() const { return sil_.meas.antenna; }

    // Epoch k (0, 1, ... num_epochs-1), in increasing order. The reference is to the world's own epoch, valid until
    // the next call: its lists are rewritten in place, so a trial's epochs allocate nothing after the first.
    const WorldEpoch& epoch(int64_t k);

    // The drawn parameters of the trial, names with units, for trial_t.
    std::vector<std::pair<std::string, double>> drawn_parameters() const;

private:
    TrialConfig physics_;
    SilConfig sil_;
    std::uint64_t trial_index_;
    TrialInitialState init_;
    std::shared_ptr<const AtmosphereModel> atmosphere_;
    std::unique_ptr<SixDofPropagator> prop_;
    Constellation gps_, glo_, gal_, bds_;
    std::unique_ptr<EphemerisStore> eph_;
    std::unique_ptr<MeasurementGenerator> gen_;
    std::unique_ptr<ReceiverClock> clock_;
    GpsTime t0_;
    double epoch_offset_s_ = 0.0;
    double theta0_ = 0.0;
    double window_s_ = 0.0;
    int64_t num_epochs_ = 0;
    double last_t_s_ = 0.0;
    WorldEpoch epoch_;  // the latest epoch(k)
};

// Builds the constellations a SilConfig names: nominal tables, almanac files (GPS YUMA / SEM, GLONASS .agl,
// Galileo XML) or a RINEX navigation file's ephemerides (GPS, Galileo, BeiDou: the one nearest the scenario's
// start, [gnss] start_week / start_tow_s, per satellite; constellation_from_ephemeris.hpp). Files throw
// GnssInputError / rinex::RinexError naming file:line and field.
Constellation make_gps_constellation(const SilConfig& sil);
Constellation make_glonass_constellation(const SilConfig& sil);
Constellation make_galileo_constellation(const SilConfig& sil);  // nominal: Walker 24/3/1 and [gnss] galileo_spares
Constellation make_beidou_constellation(const SilConfig& sil);   // [gnss] beidou_orbits groups, nominal or file

}  // namespace sepnav

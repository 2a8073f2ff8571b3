// GNSS measurement generation for one receiver epoch: for every satellite of the constellations, the truth
// geometry (light-time solution in Earth-fixed axes with the Earth's rotation during the signal's flight), Earth
// occultation, antenna gain, C/N0 with optional fading, and, for the signals above the C/N0 floor, a pseudorange
// and a Doppler with thermal noise whose sigma follows C/N0. Deterministic for a seed: the deviates of satellite i
// at epoch n are a pure function of (seed, n, i) (gnss/counter_normal.hpp), drawn only where they are used.
//
//   PR      = rho + c (b_rx - dt_sv) + I + eps_PR
//   Doppler = -(f_carrier / c) (rho_dot + c (d_rx - dt_sv_dot)) + eps_D       (positive when approaching)
// rho: |R3(omega_e tau) r_sv(t - tau) - r_rx(t)| with tau = rho / c, r_sv from the broadcast ephemeris in force
// at the transmit time; dt_sv: the satellite clock offset to GPS time as the user corrects it (GPS: af0 + af1 dt
// + af2 dt^2 + F e sqrt(A) sin E - T_GD; GLONASS: -tau_n + gamma_n (t - tb) - tau_GPS) at the transmit time;
// b_rx, d_rx: receiver clock bias and drift; the measurement time tag is t + b_rx (receiver time).
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <vector>

#include "gnss/antenna.hpp"
#include "gnss/ephemeris_store.hpp"
#include "gnss/ionosphere.hpp"
#include "gnss/link_budget.hpp"
#include "gnss/counter_normal.hpp"
#include "gnss/sat_state_interpolator.hpp"
#include "gnss/signal.hpp"
#include "gnss/tracking_noise.hpp"

namespace sepnav {

struct MeasurementConfig {
    double grazing_margin_m = 50e3;
    // false: the Earth never blocks a line of sight (earth_clear is still computed and reported, but a signal
    // inside the antenna pattern arrives through the Earth). Not physical: the reading of the paper, whose
    // visibility rule is the antenna cone alone (docs/reproduction.md, the Earth-blockage variant).
    bool earth_blockage = true;
    // Skip the light-time solution, antenna and link budget of a satellite certainly behind the Earth (the last
    // position computed, moved by at most 8 km/s since, still puts the line of sight deep inside the polar-radius
    // sphere). Only with earth_blockage. Its truth then carries no geometry (SatelliteTruth::limb_gated), so a
    // viewer of the whole sky (`sepnav sil`'s sky_t) turns it off; campaigns keep it on. The satellites skipped
    // are never reported either way: only the light-time start of a satellite that rises again differs (it
    // converges to the same 1e-13 s tolerance).
    bool limb_gate = true;
    AntennaPattern antenna = hemisphere_pattern(0.0);  // the paper's ideal antenna by default
    LinkBudgetConfig link;
    TrackingNoiseConfig tracking;
    IonosphereConfig ionosphere;
    double cn0_floor_dbhz = 28.0;   // signals below are not reported (tracking threshold 25-28 dB-Hz)
    bool noise = true;              // false: noise-free pseudorange and Doppler (truth geometry + clocks + iono)
    double fading_sigma_db = 0.0;   // log-normal fading, first-order Gauss-Markov in dB; 0 = off
    double fading_tau_s = 10.0;     // its correlation time
    bool report_unhealthy = false;  // unhealthy satellites are not tracked unless set
    // BeiDou B1I (1561.098 MHz, every BeiDou satellite) or B1C (1575.42 MHz, BeiDou-3 MEO / IGSO only: the others
    // are never reported): gnss/signal.hpp.
    BeidouSignal beidou_signal = BeidouSignal::B1I;
    // Satellite truth states: cubic Hermite between ephemeris nodes this far apart (gnss/sat_state_interpolator.hpp,
    // error below 3e-5 m at 20 s), or 0 for a direct ephemeris evaluation at every light-time solution.
    double sat_state_node_step_s = SatStateInterpolator::kDefaultNodeStepS;
};

void validate(const MeasurementConfig& cfg);

struct ReceiverInput {
    GpsTime t;                    // true GPS time of signal reception
    Eigen::Vector3d r_ecef_m;     // receiver antenna phase centre, Earth-fixed
    Eigen::Vector3d v_ecef_m_s;   // its Earth-fixed velocity
    Eigen::Vector3d boresight_ecef;  // antenna boresight (body +x) in Earth-fixed axes; need not be unit length
    double clock_bias_s = 0.0;    // receiver time - GPS time
    double clock_drift = 0.0;     // s/s
    // Geodetic height of r_ecef_m when the caller already has it (the SIL world: the 6-DOF sample's), else NaN and
    // measure() computes it (ecef_to_geodetic: some 8 atan2 an epoch).
    double height_m = std::numeric_limits<double>::quiet_NaN();
};

struct GnssObservation {
    GnssSystem system = GnssSystem::Gps;
    int id = 0;                   // PRN or slot
    int freq_channel = 0;
    double pseudorange_m = 0.0;
    double doppler_hz = 0.0;
    double cn0_dbhz = 0.0;
    int signal = kSignalPrimary;  // gnss_obs_t SIGNAL_*: the signal the code and Doppler are of
};

struct SatelliteTruth {
    GnssSystem system = GnssSystem::Gps;
    int id = 0;
    int freq_channel = 0;
    bool ephemeris_valid = false;
    bool healthy = true;
    GpsTime t_transmit;            // t - signal_travel_s (rounded to the tow double's resolution, ~3e-11 s)
    double signal_travel_s = 0.0;  // tau, exact: use this, not t - t_transmit, to rebuild the range
    Eigen::Vector3d sat_pos_m = Eigen::Vector3d::Zero();  // at transmit time, in Earth-fixed axes of reception time
    Eigen::Vector3d sat_vel_m_s = Eigen::Vector3d::Zero();
    double sat_clock_s = 0.0;
    double sat_clock_drift = 0.0;
    double geometric_range_m = 0.0;
    double range_rate_m_s = 0.0;
    double iono_delay_m = 0.0;
    double off_boresight_deg = 0.0;
    double grazing_height_m = 0.0;
    bool earth_clear = false;
    bool in_antenna_pattern = false;
    bool visible = false;          // (earth_clear or no earth_blockage) && in_antenna_pattern
    double cn0_dbhz = 0.0;         // including fading; 0 when not visible (as are the sigmas and iono)
    double pseudorange_sigma_m = 0.0;
    double doppler_sigma_hz = 0.0;
    bool reported = false;         // visible, healthy (or allowed) and above the C/N0 floor
    // The limb gate (MeasurementConfig::limb_gate): deep below the Earth's limb, nothing but system, id and health
    // computed (earth_clear, visible and reported false; ephemeris_valid false: no geometry).
    bool limb_gated = false;
};

struct GnssEpoch {
    GpsTime receiver_time;         // t + clock bias: the tag of the measurements
    std::vector<GnssObservation> obs;
    std::vector<SatelliteTruth> truth;  // every satellite of the constellations: GPS, GLONASS, Galileo, BeiDou, by id
};

// Holds a reference to the ephemeris store, which must outlive it; one generator per trial (it keeps the fading
// state, the previous light times and the random stream).
class MeasurementGenerator {
public:
    MeasurementGenerator(const EphemerisStore& ephemerides, const Constellation& gps, const Constellation& glonass,
                         const MeasurementConfig& cfg, std::uint64_t seed);
    MeasurementGenerator(const EphemerisStore& ephemerides, const StoreConstellations& constellations,
                         const MeasurementConfig& cfg, std::uint64_t seed);
    // Epochs must come in non-decreasing time (fading state advances with time). Throws GnssInputError for
    // non-finite receiver input or a zero boresight.
    GnssEpoch measure(const ReceiverInput& in);
    // The same into `out`, whose vectors keep their capacity: a caller measuring every epoch allocates nothing
    // after the first (its contents are replaced, not appended to).
    void measure(const ReceiverInput& in, GnssEpoch& out);

private:
    struct Sat {
        GnssSystem system = GnssSystem::Gps;
        int id = 0;
        int freq_channel = 0;
        int health = 0;
        bool high_orbit = false;    // BeiDou IGSO / GEO (link budget reference range)
        int signal = kSignalPrimary;  // the tracked signal (gnss/signal.hpp)
        bool has_signal = true;       // the satellite broadcasts it (B1C: not the GEO or BeiDou-2 satellites)
        LinkReference link;           // its link budget's P_min and R_ref (fixed: computed once)
        double fading_db = 0.0;
        double last_tau_s = 0.075;  // light time of the previous epoch: starts the next iteration near its root
        double last_tau_rate = 0.0; // its rate (range rate / c): extrapolated to the new epoch's first guess
        // The limb gate (issue 15.2): the last position computed (Earth-fixed, m) and its epoch.
        Eigen::Vector3d last_pos = Eigen::Vector3d::Zero();
        GpsTime last_pos_t;
        bool have_pos = false;
    };
    // Fills t, a default SatelliteTruth (in place in the epoch's list: it is some 30 doubles).
    void truth_for(SatelliteTruth& t, Sat& s, SatStateInterpolator* interp, const ReceiverInput& in, double dt_s,
                   double rx_height_m, double iono_fraction) const;

    const EphemerisStore& eph_;
    MeasurementConfig cfg_;
    CounterNormal rng_;
    std::uint64_t epoch_count_ = 0;  // measure() calls so far: the epoch index of the deviates
    std::vector<Sat> sats_;
    std::vector<SatStateInterpolator> interp_;  // one per entry of sats_, empty when node step is 0
    bool have_last_ = false;
    GpsTime last_t_;
};

// Carrier frequency of a system's signal (gnss_obs_t SIGNAL_*; GLONASS L1 on channel k).
double carrier_frequency_hz(GnssSystem system, int freq_channel, int signal = kSignalPrimary);

}  // namespace sepnav

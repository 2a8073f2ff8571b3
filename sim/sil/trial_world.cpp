#include "sil/trial_world.hpp"

#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "environment/constants.hpp"
#include "gnss/almanac_galileo_xml.hpp"
#include "gnss/almanac_glonass_agl.hpp"
#include "gnss/almanac_sem.hpp"
#include "gnss/almanac_yuma.hpp"
#include "gnss/constellation_beidou_nominal.hpp"
#include "gnss/constellation_from_ephemeris.hpp"
#include "gnss/constellation_galileo_nominal.hpp"
#include "gnss/constellation_glonass_nominal.hpp"
#include "gnss/constellation_gps_nominal.hpp"
#include "gnss/input_error.hpp"
#include "gnss/sidereal_time.hpp"
#include "rinex/rinex_nav.hpp"
#include "separation/trial_rng.hpp"

namespace sepnav {

namespace {
// Stream identifiers: the GNSS side of a trial draws from its own streams, so adding a physics draw never shifts
// the constellation offset or the noise of an existing (seed, trial).
constexpr std::uint64_t kStreamEpochOffset = 0x5e9a7a11c0ffee01ULL;
constexpr std::uint64_t kStreamNoise = 0x5e9a7a11c0ffee02ULL;
constexpr std::uint64_t kStreamClock = 0x5e9a7a11c0ffee03ULL;
constexpr std::uint64_t kStreamSatClocks = 0x5e9a7a11c0ffee04ULL;
constexpr std::uint64_t kStreamTimeOffsets = 0x5e9a7a11c0ffee05ULL;
}  // namespace

namespace {

// The scenario's start (before the per-trial offset): file constellations take the ephemeris nearest it, and a
// Galileo almanac's 2-bit week is resolved around it, so the cone estimator and every SIL trial see one
// constellation.
GpsTime scenario_start(const SilConfig& sil) { return GpsTime{sil.start_week, sil.start_tow_s}; }

// A RINEX navigation file read once per process (a campaign builds its constellations for every trial; a day of
// four-system records is some thousands of ephemerides).
std::shared_ptr<const rinex::NavData> nav_file(const std::string& path)
{
    static std::mutex mutex;
    static std::map<std::string, std::shared_ptr<const rinex::NavData>> cache;
    const std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(path);
    if (it != cache.end()) return it->second;
    auto data = std::make_shared<const rinex::NavData>(rinex::read_nav_file(path));
    cache.emplace(path, data);
    return data;
}

}  // namespace

Constellation make_gps_constellation(const SilConfig& sil)
{
    if (sil.gps_source == "yuma") return load_yuma_almanac(sil.gps_file);
    if (sil.gps_source == "sem") return load_sem_almanac(sil.gps_file);
    if (sil.gps_source == "rinex")
        return constellation_from_ephemerides(nav_file(sil.gps_file)->gps, scenario_start(sil), sil.gps_file);
    return load_gps_nominal(std::string(SEPNAV_GNSS_DATA_DIR) + "/gps-nominal-24-slots.csv");
}

Constellation make_glonass_constellation(const SilConfig& sil)
{
    if (sil.glonass_source == "agl") return load_glonass_agl(sil.glonass_file);
    return make_glonass_nominal();
}

Constellation make_galileo_constellation(const SilConfig& sil)
{
    if (sil.galileo_source == "xml") return load_galileo_almanac_xml(sil.galileo_file, scenario_start(sil));
    if (sil.galileo_source == "rinex")
        return constellation_from_ephemerides(nav_file(sil.galileo_file)->galileo, GnssSystem::Galileo,
                                              scenario_start(sil), sil.galileo_file);
    return make_galileo_nominal(galileo_options(sil));
}

Constellation make_beidou_constellation(const SilConfig& sil)
{
    if (sil.beidou_source != "rinex") return make_beidou_nominal(beidou_options(sil));
    Constellation c = constellation_from_ephemerides(nav_file(sil.beidou_file)->beidou, GnssSystem::Beidou,
                                                     scenario_start(sil), sil.beidou_file);
    // [gnss] beidou_orbits chooses the groups of a file's satellites too.
    const BeidouNominalOptions groups = beidou_options(sil);
    std::vector<SatelliteRecord> kept;
    for (const SatelliteRecord& s : c.sats)
        if ((s.orbit_type == kOrbitMeo && groups.meo) || (s.orbit_type == kOrbitIgso && groups.igso) ||
            (s.orbit_type == kOrbitGeo && groups.geo))
            kept.push_back(s);
    if (kept.empty())
        throw GnssInputError(sil.beidou_file + ": no BeiDou satellite of the groups [gnss] beidou_orbits = \"" +
                             sil.beidou_orbits + "\" names");
    c.sats = std::move(kept);
    return c;
}

TrialWorld::TrialWorld(const TrialConfig& physics, const SilConfig& sil, std::uint64_t seed, std::uint64_t trial_index)
    : physics_(physics), sil_(sil), trial_index_(trial_index)
{
    // GPS time of separation: the scenario's start plus the trial's offset (which rotates the constellations
    // under the orbit; the orbit's node and latitude are drawn by the separation model).
    TrialRng offset_rng(seed ^ kStreamEpochOffset, trial_index);
    epoch_offset_s_ = sil.epoch_offset_random ? offset_rng.uniform(0.0, sil.epoch_offset_span_s) : 0.0;
    t0_ = gps_add_s(GpsTime{sil.start_week, sil.start_tow_s}, epoch_offset_s_);
    // ECI is aligned with the Earth's rotation angle at t0 (GMST; UT1 taken as GPS time less 18 s is below the
    // metre level in angle terms that matter here: both the dynamics and the ECEF conversion use this theta0).
    theta0_ = gmst_rad(gps_julian_date(t0_));
    physics_.dynamics.earth_rotation_angle0_rad = theta0_;

    atmosphere_ = make_atmosphere(physics_.atmosphere);
    init_ = draw_trial(physics_, seed, trial_index, *atmosphere_);
    prop_ = make_trial_propagator(physics_, init_, atmosphere_);

    window_s_ = sil.duration_s > 0.0 ? sil.duration_s : init_.orbital_period_s;
    const double dt = 1.0 / sil.rate_hz;
    num_epochs_ = static_cast<int64_t>(std::floor(window_s_ / dt + 1e-9)) + 1;

    if (sil.use_gps) gps_ = make_gps_constellation(sil);
    gps_.system = GnssSystem::Gps;
    if (sil.use_glonass) glo_ = make_glonass_constellation(sil);
    glo_.system = GnssSystem::Glonass;
    // Nominal constellations have no clocks of their own: draw them per trial, so the fsw's satellite clock,
    // relativistic and group-delay corrections are exercised (almanac files carry their own af0/af1).
    TrialRng sat_clock_rng(seed ^ kStreamSatClocks, trial_index);
    if (sil.use_gps && sil.gps_source == "nominal") draw_satellite_clocks(gps_, sat_clock_rng.next_u64(), {}, &t0_);
    if (sil.use_glonass && sil.glonass_source == "nominal") draw_satellite_clocks(glo_, sat_clock_rng.next_u64(), {}, &t0_);
    // Galileo and BeiDou after the first two (their draws come later in the stream, so a GPS + GLONASS trial's are
    // unchanged), and their time offsets from GPS time from a stream of their own.
    gal_.system = GnssSystem::Galileo;
    bds_.system = GnssSystem::Beidou;
    std::vector<SystemTimeOffset> offsets;
    TrialRng offset_draw(seed ^ kStreamTimeOffsets, trial_index);
    // (A file's satellites keep their broadcast clocks; the draw is taken from the stream all the same, so the
    // BeiDou clocks of a trial do not depend on where the Galileo constellation came from.)
    if (sil.use_galileo) {
        gal_ = make_galileo_constellation(sil);
        const std::uint64_t gal_clock_seed = sat_clock_rng.next_u64();
        if (sil.galileo_source == "nominal") draw_satellite_clocks(gal_, gal_clock_seed, {}, &t0_);
        offsets.push_back(draw_system_time_offset(GnssSystem::Galileo, t0_, offset_draw.next_u64(), sil.time_offset));
    }
    if (sil.use_beidou) {
        bds_ = make_beidou_constellation(sil);
        const std::uint64_t bds_clock_seed = sat_clock_rng.next_u64();
        if (sil.beidou_source == "nominal") draw_satellite_clocks(bds_, bds_clock_seed, {}, &t0_);
        offsets.push_back(draw_system_time_offset(GnssSystem::Beidou, t0_, offset_draw.next_u64(), sil.time_offset));
    }
    const StoreConstellations cons{&gps_, &glo_, sil.use_galileo ? &gal_ : nullptr, sil.use_beidou ? &bds_ : nullptr};
    // Ephemerides over the window, with margin for the light time and the receiver clock.
    eph_ = std::make_unique<EphemerisStore>(cons, offsets, gps_add_s(t0_, -60.0), gps_add_s(t0_, window_s_ + 60.0));
    gen_ = std::make_unique<MeasurementGenerator>(*eph_, cons, sil.meas,
                                                  TrialRng(seed ^ kStreamNoise, trial_index).next_u64());
    clock_ = std::make_unique<ReceiverClock>(sil.clock, TrialRng(seed ^ kStreamClock, trial_index).next_u64());
}

const WorldEpoch& TrialWorld::epoch(int64_t k)
{
    WorldEpoch& w = epoch_;  // every field is set below
    w.index = k;
    w.t_s = static_cast<double>(k) / sil_.rate_hz;
    if (w.t_s < last_t_s_) throw std::logic_error("TrialWorld::epoch: epochs must come in increasing order");
    clock_->advance(w.t_s - last_t_s_);
    last_t_s_ = w.t_s;
    prop_->advance_to(w.t_s);
    w.sample = prop_->sample();
    const double theta = earth_rotation_angle(w.t_s, theta0_);
    w.ecef = eci_to_ecef_state(w.sample.r_eci_m, w.sample.v_eci_m_s, theta);
    w.gps_time = gps_add_s(t0_, w.t_s);

    ReceiverInput in;
    in.t = w.gps_time;
    in.r_ecef_m = w.ecef.r_m;
    in.v_ecef_m_s = w.ecef.v_m_s;
    // Antenna boresight: body +x (the paper's assumption), body -> ECI by the conjugate of q_eci_body.
    const Eigen::Vector3d x_eci = w.sample.q_eci_body.conjugate() * Eigen::Vector3d::UnitX();
    in.boresight_ecef = eci_to_ecef(theta) * x_eci;
    in.clock_bias_s = clock_->bias_s();
    in.clock_drift = clock_->drift();
    // The sample's altitude is the height of the same position when its ECEF conversion gave the same bits (the
    // same rotation of the same vector; checked, not assumed).
    if (std::memcmp(w.sample.r_ecef_m.data(), w.ecef.r_m.data(), 3 * sizeof(double)) == 0)
        in.height_m = w.sample.altitude_m;
    gen_->measure(in, w.gnss);
    return w;
}

std::vector<std::pair<std::string, double>> TrialWorld::drawn_parameters() const
{
    const auto& d = init_.draw;
    std::vector<std::pair<std::string, double>> p = {
        {"trial_index", static_cast<double>(trial_index_)},
        {"epoch_offset_s", epoch_offset_s_},
        {"gps_week_start", static_cast<double>(t0_.week)},
        {"gps_tow_start_s", t0_.tow_s},
        {"orbital_period_s", init_.orbital_period_s},
        {"window_s", window_s_},
        {"alpha0_eq1_rad", init_.alpha0_eq1_rad},
        {"angle_of_attack0_rad", init_.angle_of_attack0_rad},
        {"alpha_k_rad", init_.spin.alpha_k_rad},
        {"psi_dot_rad_s", init_.spin.psi_dot_rad_s},
        {"phi_dot_rad_s", init_.spin.phi_dot_rad_s},
        {"ns_omega_x_rad_s", init_.state.omega_b.x()},
        {"ns_omega_y_rad_s", init_.state.omega_b.y()},
        {"ns_omega_z_rad_s", init_.state.omega_b.z()},
        {"jx_kgm2", init_.inertia(0, 0)},
        {"jn_kgm2", init_.inertia(1, 1)},
        {"raan_rad", d.raan_rad},
        {"arg_latitude_rad", d.arg_latitude_rad},
    };
    // alpha_max of eq. 10 only where the aerodynamic moment is restoring (a > 0).
    if (init_.aero.a_coef > 0.0) p.emplace_back("alpha_max_eq10_rad", init_.aero.alpha_max());
    return p;
}

}  // namespace sepnav

#include "rinex/station_sim.hpp"

#include <cmath>

#include "environment/earth_frames.hpp"
#include "gnss/constellation_beidou_nominal.hpp"
#include "gnss/constellation_galileo_nominal.hpp"
#include "gnss/constellation_glonass_nominal.hpp"
#include "gnss/constellation_gps_nominal.hpp"
#include "gnss/measurement_generator.hpp"
#include "rinex/rinex_writer.hpp"

namespace sepnav::rinex {

double saastamoinen_delay_m(double lat_rad, double height_m, double el_rad)
{
    const double h = std::max(height_m, 0.0);
    if (1.0 - 2.2557e-5 * h <= 0.0) return 0.0;
    const double p = 1013.25 * std::pow(1.0 - 2.2557e-5 * h, 5.2568);
    const double t = std::max(288.15 - 0.0065 * h, 216.65);
    const double e = 6.108 * 0.5 * std::exp(-6.396e-4 * h) * std::exp((17.15 * t - 4684.0) / (t - 38.45));
    const double zhd = 0.0022768 * p / (1.0 - 0.00266 * std::cos(2.0 * lat_rad) - 0.00028 * h / 1000.0);
    const double zwd = 0.002277 * (1255.0 / t + 0.05) * e;
    return (zhd + zwd) / std::sin(std::max(el_rad, 3.0 * M_PI / 180.0));
}

StationSimResult write_station_rinex(const StationSimConfig& cfg)
{
    if (cfg.epochs < 1 || !(cfg.interval_s > 0.0)) throw RinexError("station: expected epochs >= 1 and interval > 0");
    if (!cfg.gps && !cfg.glonass && !cfg.galileo && !cfg.beidou)
        throw RinexError("station: expected at least one of GPS, GLONASS, Galileo, BeiDou");
    Constellation gps, glo, gal, bds;
    if (cfg.gps) {
        gps = load_gps_nominal(std::string(SEPNAV_GNSS_DATA_DIR) + "/gps-nominal-24-slots.csv");
        draw_satellite_clocks(gps, cfg.seed * 2 + 1, {}, &cfg.start);
    }
    if (cfg.glonass) {
        glo = make_glonass_nominal();
        draw_satellite_clocks(glo, cfg.seed * 2 + 2, {}, &cfg.start);
    }
    // Galileo and BeiDou after GPS and GLONASS, from seeds of their own: a GPS + GLONASS station is as before.
    std::vector<SystemTimeOffset> offsets;
    gal.system = GnssSystem::Galileo;
    bds.system = GnssSystem::Beidou;
    if (cfg.galileo) {
        gal = make_galileo_nominal();
        draw_satellite_clocks(gal, cfg.seed * 4 + 3, {}, &cfg.start);
        offsets.push_back(draw_system_time_offset(GnssSystem::Galileo, cfg.start, cfg.seed * 4 + 5));
    }
    if (cfg.beidou) {
        bds = make_beidou_nominal();
        draw_satellite_clocks(bds, cfg.seed * 4 + 4, {}, &cfg.start);
        offsets.push_back(draw_system_time_offset(GnssSystem::Beidou, cfg.start, cfg.seed * 4 + 6));
    }
    const double span = (cfg.epochs - 1) * cfg.interval_s;
    EphemerisStoreOptions eo;
    eo.glonass.tau_gps_s = 2.5e-8;
    const StoreConstellations cons{&gps, &glo, cfg.galileo ? &gal : nullptr, cfg.beidou ? &bds : nullptr};
    const EphemerisStore store(cons, offsets, gps_add_s(cfg.start, -900.0), gps_add_s(cfg.start, span + 900.0), eo);
    MeasurementConfig mc;
    mc.noise = cfg.noise;
    mc.ionosphere.enabled = cfg.ionosphere;
    mc.beidou_signal = cfg.beidou_signal;
    MeasurementGenerator gen(store, cons, mc, cfg.seed);

    StationSimResult res;
    res.time_offsets = offsets;
    res.ecef_m = geodetic_to_ecef({cfg.lat_rad, cfg.lon_rad, cfg.height_m});
    NavHeader nh;
    nh.has_iono_alpha = nh.has_iono_beta = true;
    for (int k = 0; k < 4; ++k) {
        nh.iono_alpha[k] = mc.ionosphere.alpha[static_cast<std::size_t>(k)];
        nh.iono_beta[k] = mc.ionosphere.beta[static_cast<std::size_t>(k)];
    }
    nh.has_tau_gps = cfg.glonass;
    nh.tau_gps_s = eo.glonass.tau_gps_s;
    nh.leap_seconds = 18;
    nh.time_offsets = offsets;
    NavWriter nw(cfg.nav_path, nh);
    for (const auto& [prn, v] : store.gps())
        for (const GpsEphemeris& e : v) {
            nw.write(e);
            ++res.ephemerides;
        }
    for (const auto& [slot, v] : store.glonass())
        for (const GlonassEphemeris& e : v) {
            nw.write(e);
            ++res.ephemerides;
        }
    for (const auto* sys : {&store.galileo(), &store.beidou()})
        for (const auto& [prn, v] : *sys)
            for (const KeplerEphemeris& e : v) {
                nw.write(e);
                ++res.ephemerides;
            }
    nw.close();

    ObsWriterHeader oh;
    oh.marker_name = "SEPNAV-STATION";
    oh.marker_type = "GEODETIC";
    oh.interval_s = cfg.interval_s;
    oh.approx_position_m = {res.ecef_m.x(), res.ecef_m.y(), res.ecef_m.z()};
    oh.gps = cfg.gps;
    oh.glonass = cfg.glonass;
    oh.galileo = cfg.galileo;
    oh.beidou = cfg.beidou;
    oh.beidou_b1c = cfg.beidou_signal == BeidouSignal::B1C;
    for (const auto& [slot, v] : store.glonass()) oh.glonass_channels[slot] = v.front().freq_channel;
    const Geodetic g{cfg.lat_rad, cfg.lon_rad, cfg.height_m};
    const Eigen::Vector3d up(std::cos(g.lat_rad) * std::cos(g.lon_rad), std::cos(g.lat_rad) * std::sin(g.lon_rad),
                             std::sin(g.lat_rad));
    std::vector<SatObservation> sats;
    std::unique_ptr<ObsWriter> ow;
    for (int k = 0; k < cfg.epochs; ++k) {
        ReceiverInput in;
        in.t = gps_add_s(cfg.start, k * cfg.interval_s);
        in.r_ecef_m = res.ecef_m;
        in.v_ecef_m_s.setZero();
        in.boresight_ecef = up;
        in.clock_bias_s = 3.2e-4 + 2e-8 * k * cfg.interval_s;
        in.clock_drift = 2e-8;
        const GnssEpoch ep = gen.measure(in);
        if (!ow) {
            oh.first_obs = ep.receiver_time;
            ow = std::make_unique<ObsWriter>(cfg.obs_path, oh);
        }
        sats.clear();
        for (const GnssObservation& o : ep.obs) {
            SatObservation s;
            s.system = o.system == GnssSystem::Gps       ? 'G'
                       : o.system == GnssSystem::Glonass ? 'R'
                       : o.system == GnssSystem::Galileo ? 'E'
                                                         : 'C';
            ++res.observations_per_system[static_cast<int>(o.system)];
            s.prn = o.id;
            s.has_pseudorange = s.has_doppler = s.has_cn0 = true;
            s.pseudorange_m = o.pseudorange_m;
            s.doppler_hz = o.doppler_hz;
            s.cn0_dbhz = o.cn0_dbhz;
            s.signal = o.signal;
            if (cfg.troposphere)
                for (const SatelliteTruth& t : ep.truth)
                    if (t.system == o.system && t.id == o.id)
                        s.pseudorange_m += saastamoinen_delay_m(cfg.lat_rad, cfg.height_m, std::asin(up.dot((t.sat_pos_m - res.ecef_m).normalized())));
            sats.push_back(s);
        }
        ow->write_epoch(ep.receiver_time, sats);
        res.observations += static_cast<long>(sats.size());
        ++res.epochs;
    }
    ow->close();
    return res;
}

}  // namespace sepnav::rinex

// A simulated ground station written as RINEX 3.04 files: nominal GPS, GLONASS, Galileo and BeiDou constellations
// (any subset) with drawn satellite clocks, their broadcast ephemerides (navigation file, with the Klobuchar
// coefficients, GLGP, and the drawn Galileo / BeiDou offsets from GPS time as GAGP and GPUT + BDUT), and the
// simulator's measurement model (sim/gnss/measurement_generator.hpp) for a receiver at a fixed
// point with its antenna to the zenith, plus a Saastamoinen troposphere of the standard atmosphere mapped by
// 1 / sin(el) (the simulator itself has none). For trying `sepnav replay` without receiver data, and its benchmark.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <string>

#include <vector>

#include "gnss/gps_time.hpp"
#include "gnss/signal.hpp"
#include "gnss/system_time_offset.hpp"

namespace sepnav::rinex {

struct StationSimConfig {
    double lat_rad = 0.83, lon_rad = 0.31, height_m = 150.0;
    GpsTime start{2305, 172800.0};
    int epochs = 2880;
    double interval_s = 30.0;
    bool gps = true, glonass = false, galileo = false, beidou = false;
    BeidouSignal beidou_signal = BeidouSignal::B1I;  // B1C: BeiDou-3 MEO / IGSO only, written as C1P
    bool noise = true, ionosphere = true, troposphere = true;
    std::uint64_t seed = 1;
    std::string obs_path, nav_path;
};

struct StationSimResult {
    Eigen::Vector3d ecef_m;
    long epochs = 0, observations = 0, ephemerides = 0;
    long observations_per_system[5] = {0, 0, 0, 0, 0};  // by GnssSystem value (1 GPS .. 4 BeiDou)
    std::vector<SystemTimeOffset> time_offsets;         // the truth Galileo / BeiDou offsets (also in the nav file)
};

StationSimResult write_station_rinex(const StationSimConfig& cfg);

// Saastamoinen (1972) hydrostatic + wet zenith delays of the standard atmosphere (1013.25 hPa, 288.15 K, 50 %
// relative humidity at sea level) at the receiver height, mapped by 1 / sin(el) (el at least 3 deg); zero at or
// above 44.3 km. The simulator-side twin of the fsw's model (C++, no shared code).
double saastamoinen_delay_m(double lat_rad, double height_m, double el_rad);

}  // namespace sepnav::rinex

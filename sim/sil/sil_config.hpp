// Scenario sections of the software-in-the-loop: [gnss] (constellations, start time), [antenna], [receiver]
// (measurement rate, clock, C/N0 floor) and [sil] (trial window, scoring thresholds, lockstep).
#pragma once

#include <cstdint>
#include <string>

#include "gnss/constellation_beidou_nominal.hpp"
#include "gnss/constellation_galileo_nominal.hpp"
#include "gnss/measurement_generator.hpp"
#include "gnss/receiver_clock.hpp"
#include "gnss/system_time_offset.hpp"
#include "io/scenario.hpp"

namespace sepnav {

struct SilConfig {
    // [gnss]
    bool use_gps = true;
    bool use_glonass = true;
    bool use_galileo = false;
    bool use_beidou = false;
    SystemTimeOffsetDraw time_offset;        // Galileo / BeiDou offsets from GPS time, drawn per trial
    std::string galileo_spares;              // "plane:u_deg,..." (plane 1..3 or A..C): spares after the 24 slots
    std::string beidou_orbits = "meo+igso+geo";  // the BeiDou-3 groups flown
    std::string gps_source = "nominal";      // nominal | yuma | sem | rinex
    std::string gps_file;                    // almanac for yuma/sem, navigation file for rinex
    std::string glonass_source = "nominal";  // nominal | agl
    std::string glonass_file;
    std::string galileo_source = "nominal";  // nominal | xml (GSC almanac) | rinex
    std::string galileo_file;
    std::string beidou_source = "nominal";   // nominal | rinex
    std::string beidou_file;
    int start_week = 2400;                   // GPS week of the trial start (before the per-trial offset)
    double start_tow_s = 0.0;
    bool epoch_offset_random = true;         // trial start shifted uniformly in [0, epoch_offset_span_s)
    double epoch_offset_span_s = 86164.0905; // one sidereal day: the GPS ground-track repeat
    bool assisted = true;                    // all ephemerides published at trial start (else when first reported)
    // [antenna], [receiver]
    MeasurementConfig meas;
    ReceiverClockConfig clock;
    double rate_hz = 1.0;
    // [sil]
    double duration_s = 0.0;                 // 0: one orbital period from separation
    double full_threshold_m = 100.0;
    double limited_threshold_m = 1000.0;
    double first_fix_threshold_m = 100.0;    // the time to first fix counts fixes within this error (issue 14)
    double lockstep_timeout_s = 2.0;
};

namespace io {
class ScenarioSchema;
}

void register_sil_keys(io::ScenarioSchema& schema);
// Every section this build knows: the physics sections and the SIL's.
io::ScenarioSchema sil_schema();
SilConfig sil_config_from(const io::Scenario& sc);
// [gnss] systems: "gps+galileo", "all", ...; throws std::invalid_argument naming the bad part.
void parse_systems(const std::string& text, SilConfig& c);
// The nominal constellations' options from [gnss] galileo_spares / beidou_orbits; std::invalid_argument naming the
// bad part.
GalileoNominalOptions galileo_options(const SilConfig& c);
BeidouNominalOptions beidou_options(const SilConfig& c);
// The canonical name of the systems c uses ("gps+glonass+galileo+beidou").
std::string systems_name(const SilConfig& c);

}  // namespace sepnav

#include "sil/sil_config.hpp"

#include <cmath>
#include <stdexcept>

#include "io/physics_keys.hpp"
#include "io/scenario_schema.hpp"
#include "sil/trial_world.hpp"

namespace sepnav {

namespace {
// The most measurement epochs one SIL trial may have ([sil] duration_s * [receiver] rate_hz; one orbit of the
// highest orbit the scenario allows at the highest rate is 4.5e6): the lockstep loop runs every one of them.
constexpr double kMaxEpochsPerTrial = 1e7;
}  // namespace

void register_sil_keys(io::ScenarioSchema& s)
{
    using namespace io;
    const SilConfig d{};
    s.add_section("gnss", "navigation constellations and the trial's GPS time");
    s.add_key("gnss", string_key("systems", "gps+glonass", {},
                                 "systems tracked: any of gps, glonass, galileo, beidou joined by '+' (e.g. "
                                 "gps+galileo), or all"));
    s.add_key("gnss", string_key("galileo_spares", "", {},
                                 "Galileo spares beside the 24 slots: plane:argument of latitude at the epoch, deg, "
                                 "comma separated (plane 1-3 or A-C), e.g. \"A:22.5,C:202.5\"; SVIDs 25, 26, ..."));
    s.add_key("gnss", string_key("beidou_orbits", d.beidou_orbits, {},
                                 "BeiDou-3 groups: any of meo (24), igso (3), geo (3) joined by '+'"));
    s.add_key("gnss", float_key("time_offset_sigma_ns", d.time_offset.a0_sigma_s * 1e9, 0.0, 1000.0,
                                "Galileo GGTO and BeiDou BDT-GPST: 1-sigma of the per-trial draw, ns (broadcast as "
                                "drawn)"));
    s.add_key("gnss", string_key("gps_source", d.gps_source, {"nominal", "yuma", "sem", "rinex"},
                                 "GPS constellation: SPS PS 24-slot table, an almanac file, or a RINEX navigation "
                                 "file's ephemerides"));
    s.add_key("gnss", string_key("gps_file", "", {},
                                 "almanac file for gps_source yuma/sem, navigation file for rinex (relative to the "
                                 "scenario)"));
    s.add_key("gnss", string_key("glonass_source", d.glonass_source, {"nominal", "agl"},
                                 "GLONASS constellation: Walker 24/3/1 or an IAC .agl almanac"));
    s.add_key("gnss", string_key("glonass_file", "", {}, "almanac file for glonass_source agl"));
    s.add_key("gnss", string_key("galileo_source", d.galileo_source, {"nominal", "xml", "rinex"},
                                 "Galileo constellation: Walker 24/3/1 (+ galileo_spares), a GSC XML almanac, or a "
                                 "RINEX 3 navigation file's ephemerides"));
    s.add_key("gnss", string_key("galileo_file", "", {}, "almanac (xml) or navigation file (rinex) for galileo_source"));
    s.add_key("gnss", string_key("beidou_signal", "b1i", {"b1i", "b1c"},
                                 "the BeiDou signal the receiver tracks: B1I (1561.098 MHz, every satellite) or B1C "
                                 "(1575.42 MHz, BeiDou-3 MEO and IGSO only)"));
    s.add_key("gnss", string_key("beidou_source", d.beidou_source, {"nominal", "rinex"},
                                 "BeiDou constellation: BeiDou-3 nominal, or a RINEX 3 navigation file's ephemerides "
                                 "(beidou_orbits chooses the groups of either)"));
    s.add_key("gnss", string_key("beidou_file", "", {}, "navigation file for beidou_source rinex"));
    s.add_key("gnss", int_key("start_week", d.start_week, 1, 9999, "GPS week of the trial start"));
    s.add_key("gnss", float_key("start_tow_s", d.start_tow_s, 0.0, 604800.0, "GPS seconds of week of the start", false, true));
    s.add_key("gnss", bool_key("epoch_offset_random", d.epoch_offset_random,
                               "shift each trial's start uniformly over epoch_offset_span_s"));
    s.add_key("gnss", float_key("epoch_offset_span_s", d.epoch_offset_span_s, 0.0, 604800.0, "span of the start shift, s"));
    s.add_key("gnss", bool_key("assisted", d.assisted, "publish every ephemeris at trial start"));
    s.add_key("gnss", float_key("grazing_margin_km", d.meas.grazing_margin_m / 1e3, 0.0, 1000.0,
                                "Earth-occultation margin above the ellipsoid, km"));
    s.add_key("gnss", bool_key("earth_blockage", d.meas.earth_blockage,
                               "the Earth blocks lines of sight (false: the paper's antenna-cone-only reading)"));

    s.add_section("antenna", "receiving antenna, boresight along body +x");
    s.add_key("antenna", string_key("pattern", "hemisphere", {"hemisphere", "patch", "file"},
                                    "the paper's ideal hemisphere, the built-in patch table, or a CSV table"));
    s.add_key("antenna", string_key("file", "", {}, "gain table CSV for pattern = file"));
    s.add_key("antenna", float_key("hemisphere_gain_dbic", 0.0, -30.0, 30.0, "gain of the hemisphere pattern, dBic"));

    s.add_section("receiver", "measurement generation and receiver clock");
    s.add_key("receiver", float_key("rate_hz", d.rate_hz, 0.0, 100.0,
                                    "measurement epochs per second; at most " + format_value(kMaxEpochsPerTrial) +
                                        " epochs per trial (duration_s * rate_hz)", true));
    s.add_key("receiver", float_key("cn0_floor_dbhz", d.meas.cn0_floor_dbhz, 0.0, 60.0, "signals below are not reported"));
    s.add_key("receiver", float_key("noise_figure_db", d.meas.link.noise_figure_db, 0.0, 20.0, "receiver noise figure, dB"));
    s.add_key("receiver", bool_key("noise", d.meas.noise, "thermal noise on pseudorange and Doppler"));
    s.add_key("receiver", float_key("fading_sigma_db", d.meas.fading_sigma_db, 0.0, 20.0, "log-normal fading, dB (0 off)"));
    s.add_key("receiver", bool_key("ionosphere", d.meas.ionosphere.enabled, "Klobuchar delay scaled above the receiver"));
    s.add_key("receiver", float_key("clock_bias0_s", d.clock.bias0_s, -1.0, 1.0, "initial clock bias, s"));
    s.add_key("receiver", float_key("clock_drift0", d.clock.drift0, -1e-3, 1e-3, "initial clock drift, s/s"));

    s.add_section("sil", "software-in-the-loop trial window, scoring and lockstep");
    s.add_key("sil", float_key("duration_s", d.duration_s, 0.0, 864000.0, "trial window, s (0: one orbital period)"));
    s.add_key("sil", float_key("full_threshold_m", d.full_threshold_m, 0.0, 1e7, "full problem solved below this error, m", true));
    s.add_key("sil", float_key("limited_threshold_m", d.limited_threshold_m, 0.0, 1e7,
                               "limited problem solved below this error, m", true));
    s.add_key("sil", float_key("first_fix_threshold_m", d.first_fix_threshold_m, 0.0, 1e7,
                               "time to first fix: a fix within this 3-D error of truth counts, m (default the "
                               "full problem's 100 m)", true));
    s.add_key("sil", float_key("lockstep_timeout_s", d.lockstep_timeout_s, 0.0, 600.0,
                               "wait for the fsw's solution before counting a missed epoch, s", true));
    // The keys against each other, and the almanac files read as the trials read them (io::ScenarioSchema::add_check).
    s.add_check([](const io::Scenario& sc) {
        const SilConfig c = sil_config_from(sc);
        auto load = [&](const char* key, const std::string& file, auto&& make) {
            try {
                if (!file.empty()) io::require_regular_file(file, "an almanac or navigation file");
                (void)make(c);
            } catch (const std::exception& e) {
                sc.raise_at("gnss", key, e.what());
            }
        };
        if (c.use_gps && c.gps_source != "nominal") load("gps_file", c.gps_file, make_gps_constellation);
        if (c.use_glonass && c.glonass_source != "nominal") load("glonass_file", c.glonass_file, make_glonass_constellation);
        if (c.use_galileo && c.galileo_source != "nominal")
            load("galileo_file", c.galileo_file, make_galileo_constellation);
        if (c.use_beidou && c.beidou_source != "nominal") load("beidou_file", c.beidou_file, make_beidou_constellation);
    });
}

io::ScenarioSchema sil_schema()
{
    io::ScenarioSchema s = io::full_schema();
    register_sil_keys(s);
    return s;
}

namespace {
std::string resolve(const io::Scenario& sc, const std::string& path)
{
    if (path.empty() || path.front() == '/' || sc.base_dir().empty()) return path;
    return sc.base_dir() + "/" + path;
}
}  // namespace

void parse_systems(const std::string& text, SilConfig& c)
{
    c.use_gps = c.use_glonass = c.use_galileo = c.use_beidou = false;
    if (text == "all") {
        c.use_gps = c.use_glonass = c.use_galileo = c.use_beidou = true;
        return;
    }
    size_t start = 0;
    while (true) {
        const size_t plus = text.find('+', start);
        const std::string name = text.substr(start, plus == std::string::npos ? std::string::npos : plus - start);
        bool* flag = name == "gps"       ? &c.use_gps
                     : name == "glonass" ? &c.use_glonass
                     : name == "galileo" ? &c.use_galileo
                     : name == "beidou"  ? &c.use_beidou
                                         : nullptr;
        if (!flag)
            throw std::invalid_argument("'" + text + "': unknown system '" + name +
                                        "' (known: gps, glonass, galileo, beidou, joined by '+', or all)");
        if (*flag) throw std::invalid_argument("'" + text + "': system '" + name + "' named twice");
        *flag = true;
        if (plus == std::string::npos) break;
        start = plus + 1;
    }
}

GalileoNominalOptions galileo_options(const SilConfig& c)
{
    GalileoNominalOptions o;
    const std::string& t = c.galileo_spares;
    size_t start = 0;
    while (start < t.size()) {
        const size_t comma = t.find(',', start);
        const std::string item = t.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        const size_t colon = item.find(':');
        if (colon == std::string::npos || colon == 0)
            throw std::invalid_argument("'" + item + "': a spare is plane:argument of latitude (deg), e.g. A:22.5");
        const std::string plane = item.substr(0, colon);
        GalileoSpare sp;
        if (plane == "A" || plane == "1") sp.plane = 1;
        else if (plane == "B" || plane == "2") sp.plane = 2;
        else if (plane == "C" || plane == "3") sp.plane = 3;
        else throw std::invalid_argument("'" + item + "': plane '" + plane + "' is not 1-3 or A-C");
        size_t used = 0;
        const std::string u = item.substr(colon + 1);
        try {
            sp.arg_latitude_deg = std::stod(u, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used == 0 || used != u.size() || !std::isfinite(sp.arg_latitude_deg))
            throw std::invalid_argument("'" + item + "': argument of latitude '" + u + "' is not a number");
        o.spares.push_back(sp);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (o.spares.size() > 12)
        throw std::invalid_argument(std::to_string(o.spares.size()) + " spares: at most 12 (SVIDs up to 36)");
    return o;
}

BeidouNominalOptions beidou_options(const SilConfig& c)
{
    BeidouNominalOptions o;
    o.meo = o.igso = o.geo = false;
    const std::string& t = c.beidou_orbits;
    size_t start = 0;
    while (true) {
        const size_t plus = t.find('+', start);
        const std::string name = t.substr(start, plus == std::string::npos ? std::string::npos : plus - start);
        bool* flag = name == "meo" ? &o.meo : name == "igso" ? &o.igso : name == "geo" ? &o.geo : nullptr;
        if (!flag)
            throw std::invalid_argument("'" + t + "': unknown group '" + name + "' (known: meo, igso, geo, joined by '+')");
        if (*flag) throw std::invalid_argument("'" + t + "': group '" + name + "' named twice");
        *flag = true;
        if (plus == std::string::npos) break;
        start = plus + 1;
    }
    return o;
}

std::string systems_name(const SilConfig& c)
{
    std::string s;
    auto add = [&](bool on, const char* n) {
        if (!on) return;
        if (!s.empty()) s += "+";
        s += n;
    };
    add(c.use_gps, "gps");
    add(c.use_glonass, "glonass");
    add(c.use_galileo, "galileo");
    add(c.use_beidou, "beidou");
    return s;
}

SilConfig sil_config_from(const io::Scenario& sc)
{
    SilConfig c;
    const std::string systems = sc.get_string("gnss", "systems");
    try {
        parse_systems(systems, c);
    } catch (const std::exception& e) {
        sc.raise_at("gnss", "systems", e.what());
    }
    c.time_offset.a0_sigma_s = sc.get_float("gnss", "time_offset_sigma_ns") * 1e-9;
    c.galileo_spares = sc.get_string("gnss", "galileo_spares");
    c.beidou_orbits = sc.get_string("gnss", "beidou_orbits");
    try {
        (void)galileo_options(c);
    } catch (const std::exception& e) {
        sc.raise_at("gnss", "galileo_spares", e.what());
    }
    try {
        (void)beidou_options(c);
    } catch (const std::exception& e) {
        sc.raise_at("gnss", "beidou_orbits", e.what());
    }
    c.gps_source = sc.get_string("gnss", "gps_source");
    c.gps_file = resolve(sc, sc.get_string("gnss", "gps_file"));
    c.glonass_source = sc.get_string("gnss", "glonass_source");
    c.glonass_file = resolve(sc, sc.get_string("gnss", "glonass_file"));
    if (c.gps_source != "nominal" && c.gps_file.empty()) sc.raise_at("gnss", "gps_file", "needed for gps_source " + c.gps_source);
    if (c.glonass_source != "nominal" && c.glonass_file.empty())
        sc.raise_at("gnss", "glonass_file", "needed for glonass_source " + c.glonass_source);
    c.galileo_source = sc.get_string("gnss", "galileo_source");
    c.galileo_file = resolve(sc, sc.get_string("gnss", "galileo_file"));
    c.beidou_source = sc.get_string("gnss", "beidou_source");
    c.meas.beidou_signal = sc.get_string("gnss", "beidou_signal") == "b1c" ? BeidouSignal::B1C : BeidouSignal::B1I;
    c.beidou_file = resolve(sc, sc.get_string("gnss", "beidou_file"));
    if (c.galileo_source != "nominal" && c.galileo_file.empty())
        sc.raise_at("gnss", "galileo_file", "needed for galileo_source " + c.galileo_source);
    if (c.beidou_source != "nominal" && c.beidou_file.empty())
        sc.raise_at("gnss", "beidou_file", "needed for beidou_source " + c.beidou_source);
    if (c.galileo_source != "nominal" && !c.galileo_spares.empty())
        sc.raise_at("gnss", "galileo_spares",
                    "spares are slots of the nominal constellation; galileo_source " + c.galileo_source +
                        " takes its satellites from the file");
    c.start_week = static_cast<int>(sc.get_int("gnss", "start_week"));
    c.start_tow_s = sc.get_float("gnss", "start_tow_s");
    c.epoch_offset_random = sc.get_bool("gnss", "epoch_offset_random");
    c.epoch_offset_span_s = sc.get_float("gnss", "epoch_offset_span_s");
    c.assisted = sc.get_bool("gnss", "assisted");
    c.meas.grazing_margin_m = sc.get_float("gnss", "grazing_margin_km") * 1e3;
    c.meas.earth_blockage = sc.get_bool("gnss", "earth_blockage");

    const std::string pattern = sc.get_string("antenna", "pattern");
    if (pattern == "hemisphere") {
        c.meas.antenna = hemisphere_pattern(sc.get_float("antenna", "hemisphere_gain_dbic"));
    } else if (pattern == "patch") {
        c.meas.antenna = default_patch_pattern();
    } else {
        const std::string file = resolve(sc, sc.get_string("antenna", "file"));
        if (file.empty()) sc.raise_at("antenna", "file", "needed for pattern = file");
        try {
            io::require_regular_file(file, "an antenna gain table (CSV)");
            c.meas.antenna = load_antenna_pattern_csv(file);
        } catch (const std::exception& e) {
            sc.raise_at("antenna", "file", e.what());
        }
    }

    c.rate_hz = sc.get_float("receiver", "rate_hz");
    c.meas.cn0_floor_dbhz = sc.get_float("receiver", "cn0_floor_dbhz");
    c.meas.link.noise_figure_db = sc.get_float("receiver", "noise_figure_db");
    c.meas.noise = sc.get_bool("receiver", "noise");
    c.meas.fading_sigma_db = sc.get_float("receiver", "fading_sigma_db");
    c.meas.ionosphere.enabled = sc.get_bool("receiver", "ionosphere");
    c.clock.bias0_s = sc.get_float("receiver", "clock_bias0_s");
    c.clock.drift0 = sc.get_float("receiver", "clock_drift0");

    c.duration_s = sc.get_float("sil", "duration_s");
    if (c.duration_s * c.rate_hz > kMaxEpochsPerTrial)
        sc.raise_at(sc.is_set("sil", "duration_s") ? "sil" : "receiver", sc.is_set("sil", "duration_s") ? "duration_s" : "rate_hz",
                    "[sil] duration_s = " + io::format_value(c.duration_s) + " at [receiver] rate_hz = " +
                        io::format_value(c.rate_hz) + " is more than " + io::format_value(kMaxEpochsPerTrial) +
                        " epochs per trial");
    c.full_threshold_m = sc.get_float("sil", "full_threshold_m");
    c.limited_threshold_m = sc.get_float("sil", "limited_threshold_m");
    c.first_fix_threshold_m = sc.get_float("sil", "first_fix_threshold_m");
    c.lockstep_timeout_s = sc.get_float("sil", "lockstep_timeout_s");
    return c;
}

}  // namespace sepnav

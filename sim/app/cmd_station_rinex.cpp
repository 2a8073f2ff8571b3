// sepnav station-rinex: a simulated ground station's observations and the broadcast ephemerides as RINEX 3.04
// files (sim/rinex/station_sim.hpp), e.g. to try `sepnav replay` (docs/replay.md) or to benchmark it.
#include <cmath>
#include <cstdio>
#include <memory>

#include "app/command_registry.hpp"
#include "rinex/station_sim.hpp"

namespace sepnav::app {
namespace {

struct Options {
    double lat_deg = 47.55, lon_deg = 17.76, height_m = 150.0;
    int week = 2305;
    double tow_s = 172800.0;
    int epochs = 2880;
    double interval_s = 30.0;
    std::string systems = "gps";
    std::string beidou_signal = "b1i";
    std::uint64_t seed = 1;
    bool no_noise = false, no_iono = false, no_tropo = false;
    std::string obs, nav;
};

void run(const Options& o)
{
    rinex::StationSimConfig c;
    c.lat_rad = o.lat_deg * M_PI / 180.0;
    c.lon_rad = o.lon_deg * M_PI / 180.0;
    c.height_m = o.height_m;
    c.start = GpsTime{o.week, o.tow_s};
    c.epochs = o.epochs;
    c.interval_s = o.interval_s;
    // Any of gps, glonass, galileo, beidou joined by '+', or all (the scenario's [gnss] systems spelling).
    c.gps = c.glonass = c.galileo = c.beidou = o.systems == "all";
    c.beidou_signal = o.beidou_signal == "b1c" ? BeidouSignal::B1C : BeidouSignal::B1I;
    if (o.systems != "all") {
        std::size_t a = 0;
        for (;;) {
            const std::size_t b = o.systems.find('+', a);
            const std::string w = o.systems.substr(a, b == std::string::npos ? std::string::npos : b - a);
            bool* flag = w == "gps"       ? &c.gps
                         : w == "glonass" ? &c.glonass
                         : w == "galileo" ? &c.galileo
                         : w == "beidou"  ? &c.beidou
                                          : nullptr;
            if (!flag || *flag)
                throw UsageError("station-rinex: --systems must be all or gps, glonass, galileo, beidou joined by '+' "
                                 "(each once), got '" +
                                 o.systems + "'");
            *flag = true;
            if (b == std::string::npos) break;
            a = b + 1;
        }
    }
    c.noise = !o.no_noise;
    c.ionosphere = !o.no_iono;
    c.troposphere = !o.no_tropo;
    c.seed = o.seed;
    c.obs_path = o.obs;
    c.nav_path = o.nav;
    const rinex::StationSimResult r = rinex::write_station_rinex(c);
    std::printf("station-rinex: %ld epochs, %ld observations (GPS %ld, GLONASS %ld, Galileo %ld, BeiDou %ld), %ld "
                "ephemerides; station ECEF %.4f %.4f %.4f m\n",
                r.epochs, r.observations, r.observations_per_system[1], r.observations_per_system[2],
                r.observations_per_system[3], r.observations_per_system[4], r.ephemerides, r.ecef_m.x(), r.ecef_m.y(),
                r.ecef_m.z());
}

void setup(CLI::App& parent)
{
    auto o = std::make_shared<Options>();
    CLI::App* sub = parent.add_subcommand("station-rinex", "Write a simulated ground station's RINEX 3 observation and navigation files");
    sub->add_option("--obs", o->obs, "observation file to write")->required();
    sub->add_option("--nav", o->nav, "navigation file to write")->required();
    sub->add_option("--lat-deg", o->lat_deg, "geodetic latitude, deg")->check(finite_number())->check(CLI::Range(-90.0, 90.0));
    sub->add_option("--lon-deg", o->lon_deg, "longitude, deg")->check(finite_number())->check(CLI::Range(-180.0, 360.0));
    sub->add_option("--height-m", o->height_m, "ellipsoidal height, m")->check(finite_number())->check(CLI::Range(-500.0, 9000.0));
    sub->add_option("--week", o->week, "GPS week of the first epoch")->check(CLI::Range(1, 9999));
    sub->add_option("--tow", o->tow_s, "GPS seconds of week of the first epoch")->check(finite_number())->check(CLI::Range(0.0, 604799.0));
    sub->add_option("--epochs", o->epochs, "number of epochs (default 2880)")->check(CLI::Range(1, 10000000));
    sub->add_option("--interval", o->interval_s, "epoch interval, s (default 30)")->check(finite_number())->check(CLI::Range(0.01, 3600.0));
    sub->add_option("--beidou-signal", o->beidou_signal,
                    "BeiDou signal: b1i (C2I, every satellite) or b1c (C1P, BeiDou-3 MEO / IGSO only)")
        ->check(CLI::IsMember({"b1i", "b1c"}));
    sub->add_option("--systems", o->systems,
                    "gps (default), or any of gps, glonass, galileo, beidou joined by '+', or all");
    sub->add_option("--seed", o->seed, "random seed (clocks, noise)");
    sub->add_flag("--no-noise", o->no_noise, "noise-free pseudoranges and Doppler");
    sub->add_flag("--no-iono", o->no_iono, "no ionospheric delay");
    sub->add_flag("--no-tropo", o->no_tropo, "no tropospheric delay");
    sub->callback([o] { run(*o); });
}

const bool registered = register_command("station-rinex", &setup);

}  // namespace
}  // namespace sepnav::app

// sepnav sil2rinex: a SepNav run's LCM log (`sepnav sil --log FILE`, or lcm-logger of a three-process run) as
// RINEX 3.04 files, so third-party GNSS tools can process it: the measurements of one trial as an observation
// file (GPS / GLONASS / Galileo C1C, D1C, S1C, BeiDou C2I, D2I, S2I; GPS time), every broadcast ephemeris published
// (GPS, GLONASS, Galileo, BeiDou) as a mixed navigation file with the trial's Galileo / BeiDou time offsets in its
// header (TIME SYSTEM CORR GAGP, GPUT + BDUT).
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

#include <lcm/lcm-cpp.hpp>

#include "app/command_registry.hpp"
#include "lcmtypes/sepnav/glonass_ephemeris_t.hpp"
#include "lcmtypes/sepnav/gnss_measurements_t.hpp"
#include "lcmtypes/sepnav/gps_ephemeris_t.hpp"
#include "lcmtypes/sepnav/kepler_ephemeris_t.hpp"
#include "lcmtypes/sepnav/system_time_offset_t.hpp"
#include "lcmtypes/sepnav/trial_t.hpp"
#include "lcmtypes/sepnav_channels.h"
#include "rinex/rinex_writer.hpp"
#include "sil/lcm_decode.hpp"
#include "sil/lcm_messages.hpp"

namespace sepnav::app {
namespace {

struct Options {
    std::string log, obs, nav;
    int trial = -1;
};

template <class M>
bool decode(const lcm::LogEvent* ev, M& m)
{
    return m.decode(ev->data, 0, static_cast<int>(ev->datalen)) >= 0;
}

void run(const Options& o)
{
    // Pass 1: ephemerides, GLONASS channels, the trial and its first epoch.
    std::vector<GpsEphemeris> gps;
    std::vector<GlonassEphemeris> glo;
    std::vector<KeplerEphemeris> kep;
    std::set<std::pair<int, double>> seen_gps, seen_glo, seen_kep;
    std::map<int, int> channels;
    // The Galileo / BeiDou offsets are drawn per trial and published with its first epoch: kept by the trial of the
    // SEPNAV_TRIAL start before them (-1: none seen), one per system.
    std::map<int, std::map<int, SystemTimeOffset>> offsets;
    int current_trial = -1;
    int trial = o.trial;
    bool have_first = false, any_glonass = false, any_gps = false, any_galileo = false, any_beidou = false, any_b1i = false, any_b1c = false;
    GpsTime first;
    long undecodable = 0;
    {
        lcm::LogFile log(o.log, "r");
        if (!log.good()) throw UsageError("sil2rinex: cannot read LCM log '" + o.log + "'");
        while (const lcm::LogEvent* ev = log.readNextEvent()) {
            if (ev->channel == SEPNAV_CH_GPS_EPH) {
                gps_ephemeris_t m{};
                if (!decode(ev, m)) {
                    ++undecodable;
                    continue;
                }
                if (seen_gps.insert({m.prn, m.week * 604800.0 + m.toe_s}).second) gps.push_back(from_lcm(m));
            } else if (ev->channel == SEPNAV_CH_GLO_EPH) {
                glonass_ephemeris_t m{};
                if (!decode(ev, m)) {
                    ++undecodable;
                    continue;
                }
                channels[m.slot] = m.freq_channel;
                if (seen_glo.insert({m.slot, m.week * 604800.0 + m.tb_tow_s}).second) glo.push_back(from_lcm(m));
            } else if (ev->channel == SEPNAV_CH_GAL_EPH || ev->channel == SEPNAV_CH_BDS_EPH) {
                kepler_ephemeris_t m{};
                if (!decode(ev, m)) {
                    ++undecodable;
                    continue;
                }
                KeplerEphemeris e;
                try {
                    e = from_lcm(m);
                } catch (const std::invalid_argument&) {
                    ++undecodable;
                    continue;
                }
                if (seen_kep.insert({m.system * 1000 + m.prn * 8 + m.nav_type, m.week * 604800.0 + m.toe_s}).second)
                    kep.push_back(e);
            } else if (ev->channel == SEPNAV_CH_TIME_OFFSET) {
                system_time_offset_t m{};
                if (!decode(ev, m)) {
                    ++undecodable;
                    continue;
                }
                try {
                    const SystemTimeOffset off = from_lcm(m);
                    offsets[current_trial].emplace(static_cast<int>(off.system), off);
                } catch (const std::exception&) {
                    ++undecodable;
                }
            } else if (ev->channel == SEPNAV_CH_TRIAL) {
                trial_t m{};
                if (decode(ev, m) && m.event == trial_t::EVENT_START) current_trial = m.trial;
            } else if (ev->channel == SEPNAV_CH_GNSS_MEAS) {
                gnss_measurements_t m{};
                if (!decode(ev, m)) {
                    if (is_measurements_before_signal(ev->data, static_cast<std::size_t>(ev->datalen)))
                        throw UsageError("sil2rinex: '" + o.log + "' was written before gnss_obs_t had its signal " +
                                         "field (its " + SEPNAV_CH_GNSS_MEAS + " messages carry the older " +
                                         "gnss_measurements_t fingerprint 0x32b48d5009403c5a; docs/icd.md, " +
                                         "\"Old logs\"): run the trial again with this sepnav");
                    ++undecodable;
                    continue;
                }
                if (trial < 0) trial = m.trial;
                if (m.trial != trial) continue;
                if (!have_first) {
                    first = GpsTime{m.week, m.tow_s};
                    have_first = true;
                }
                for (const gnss_obs_t& ob : m.obs) {
                    (ob.system == gnss_obs_t::SYSTEM_GLONASS   ? any_glonass
                     : ob.system == gnss_obs_t::SYSTEM_GALILEO ? any_galileo
                     : ob.system == gnss_obs_t::SYSTEM_BEIDOU  ? any_beidou
                                                               : any_gps) = true;
                    if (ob.system == gnss_obs_t::SYSTEM_BEIDOU)
                        (ob.signal == gnss_obs_t::SIGNAL_B1C ? any_b1c : any_b1i) = true;
                }
            }
        }
    }
    if (!have_first)
        throw UsageError("sil2rinex: no " + std::string(SEPNAV_CH_GNSS_MEAS) + " message" +
                         (o.trial >= 0 ? " of trial " + std::to_string(o.trial) : std::string()) + " in '" + o.log + "'");
    rinex::NavHeader nh;
    nh.has_tau_gps = !glo.empty();
    nh.tau_gps_s = glo.empty() ? 0.0 : glo.front().tau_gps_s;
    nh.leap_seconds = 18;
    {
        const auto it = offsets.count(trial) ? offsets.find(trial) : offsets.find(-1);
        if (it != offsets.end())
            for (const auto& [sys, off] : it->second) nh.time_offsets.push_back(off);
    }
    rinex::NavWriter nw(o.nav, nh);
    for (const GpsEphemeris& e : gps) nw.write(e);
    for (const GlonassEphemeris& e : glo) nw.write(e);
    long n_gal = 0, n_bds = 0;
    for (const KeplerEphemeris& e : kep) {
        nw.write(e);
        ++(e.system == GnssSystem::Galileo ? n_gal : n_bds);
    }
    nw.close();

    // Pass 2: the trial's epochs in order (duplicated and late copies are left out).
    rinex::ObsWriterHeader oh;
    oh.first_obs = first;
    oh.glonass_channels = channels;
    oh.gps = any_gps || !(any_glonass || any_galileo || any_beidou);
    oh.glonass = any_glonass;
    oh.galileo = any_galileo;
    oh.beidou = any_beidou;
    if (any_b1i && any_b1c)
        throw UsageError("sil2rinex: '" + o.log + "' has BeiDou observations of both B1I and B1C (trial " +
                         std::to_string(trial) + "): a RINEX file here carries one BeiDou signal");
    oh.beidou_b1c = any_b1c;
    rinex::ObsWriter ow(o.obs, oh);
    lcm::LogFile log(o.log, "r");
    long last_epoch = -1, skipped = 0, observations = 0;
    std::vector<rinex::SatObservation> sats;
    while (const lcm::LogEvent* ev = log.readNextEvent()) {
        if (ev->channel != SEPNAV_CH_GNSS_MEAS) continue;
        gnss_measurements_t m{};
        if (!decode(ev, m) || m.trial != trial) continue;
        if (m.epoch <= last_epoch) {
            ++skipped;
            continue;
        }
        last_epoch = m.epoch;
        sats.clear();
        for (const gnss_obs_t& ob : m.obs) {
            rinex::SatObservation s;
            s.system = ob.system == gnss_obs_t::SYSTEM_GLONASS   ? 'R'
                       : ob.system == gnss_obs_t::SYSTEM_GALILEO ? 'E'
                       : ob.system == gnss_obs_t::SYSTEM_BEIDOU  ? 'C'
                                                                 : 'G';
            s.prn = ob.prn;
            s.has_pseudorange = s.has_doppler = s.has_cn0 = true;
            s.pseudorange_m = ob.pseudorange_m;
            s.doppler_hz = ob.doppler_hz;
            s.cn0_dbhz = ob.cn0_dbhz;
            s.signal = ob.signal;
            sats.push_back(s);
        }
        observations += static_cast<long>(sats.size());
        ow.write_epoch(GpsTime{m.week, m.tow_s}, sats);
    }
    ow.close();
    std::printf("sil2rinex: trial %d: %ld epochs, %ld observations -> %s; %zu GPS + %zu GLONASS + %ld Galileo + %ld "
                "BeiDou ephemerides and %zu time offsets -> %s; %ld duplicate/late epochs and %ld undecodable messages "
                "left out\n",
                trial, ow.epochs(), observations, o.obs.c_str(), gps.size(), glo.size(), n_gal, n_bds,
                nh.time_offsets.size(), o.nav.c_str(), skipped, undecodable);
}

void setup(CLI::App& parent)
{
    auto o = std::make_shared<Options>();
    CLI::App* sub = parent.add_subcommand("sil2rinex", "Write a SepNav run's LCM log as RINEX 3 observation and navigation files");
    sub->add_option("--log", o->log, "LCM log of the run (sepnav sil --log, lcm-logger)")->required();
    sub->add_option("--obs", o->obs, "RINEX 3 observation file to write")->required();
    sub->add_option("--nav", o->nav, "RINEX 3 navigation file to write")->required();
    sub->add_option("--trial", o->trial, "trial to write (default: the first in the log)")->check(CLI::NonNegativeNumber);
    sub->callback([o] { run(*o); });
}

const bool registered = register_command("sil2rinex", &setup);

}  // namespace
}  // namespace sepnav::app

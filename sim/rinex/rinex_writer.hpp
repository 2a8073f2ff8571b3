// RINEX 3.04 writers: an observation file (GPS, GLONASS and Galileo with types C1C D1C S1C, BeiDou B1I with C2I D2I
// S2I; GPS time) and a mixed navigation file (GPS LNAV, GLONASS, Galileo I/NAV or F/NAV and BeiDou D1/D2 records,
// IONOSPHERIC CORR GPSA/GPSB, TIME SYSTEM CORR GLGP, GAGP and GPUT + BDUT), so a SepNav run can be processed by
// third-party GNSS tools (3.04 Tables A1-A3, A5, A6, A8, A10, A14). Records are written as they come (no buffering
// beyond the stream's); write errors raise RinexError naming the file.
#pragma once

#include <array>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "rinex/rinex_nav.hpp"
#include "rinex/rinex_obs.hpp"

namespace sepnav::rinex {

struct ObsWriterHeader {
    std::string program = "sepnav";
    std::string run_by = "SepNav";
    std::string marker_name = "SEPNAV";
    std::string marker_type = "SPACEBORNE";  // 3.04 section 5.4: a receiver on a spacecraft
    std::string receiver_type = "SEPNAV SIM";
    std::string antenna_type = "SEPNAV";
    std::array<double, 3> approx_position_m{0.0, 0.0, 0.0};
    double interval_s = 0.0;            // written when > 0
    GpsTime first_obs;
    std::map<int, int> glonass_channels;  // slot -> k (GLONASS SLOT / FRQ #)
    bool gps = true, glonass = true;
    bool galileo = false, beidou = false;
    bool beidou_b1c = false;  // BeiDou observations are B1C (C1P D1P S1P), else B1I (C2I D2I S2I)
};

class ObsWriter {
public:
    ObsWriter(const std::string& path, const ObsWriterHeader& h);
    // One epoch (flag 0): satellites of the header's systems with their pseudorange, Doppler and C/N0 (missing
    // values are written blank); satellites of other systems are left out.
    void write_epoch(const GpsTime& t, const std::vector<SatObservation>& sats);
    void close();
    long epochs() const { return epochs_; }

private:
    void check();
    bool wanted(char system) const;
    std::string path_;
    std::ofstream out_;
    long epochs_ = 0;
    bool gps_, glonass_, galileo_, beidou_;
    bool beidou_b1c_;
};

class NavWriter {
public:
    // h.time_offsets: a Galileo offset is written as GAGP (a0 = A0G = GST - GPST), a BeiDou one as BDUT with a
    // zero GPUT beside it (RINEX 3.04 has no BeiDou - GPS entry: see rinex_nav.hpp); their reference times are moved
    // to the whole second the I6 field holds (a0 follows by a1 times the fraction).
    NavWriter(const std::string& path, const NavHeader& h);
    void write(const GpsEphemeris& e);
    void write(const GlonassEphemeris& e);
    // Galileo (3.04 Table A8: data sources 513 I/NAV E1-B with the E5b,E1 clock, or 258 F/NAV E5a-I with the E5a,E1
    // clock; the GAL week aligned to the GPS week; health 0..7 in the HS/DVS bits of the message's signal) or
    // BeiDou (Table A14: BDT epoch and week). Throws RinexError for a toc off the whole second or a health the
    // record cannot carry, GnssInputError for an ephemeris validate() refuses.
    void write(const KeplerEphemeris& e);
    void close();

private:
    void check();
    std::string path_;
    std::ofstream out_;
};

}  // namespace sepnav::rinex

// Streaming reader of RINEX observation files, versions 2.10/2.11 (Gurtner & Estey, RINEX 2.11, Tables A1/A2 and
// sections 5.4, 8) and 3.00-3.05 (IGS/RTCM RINEX 3.04, section 5 and Tables A1-A3). One epoch at a time: memory
// is bounded by the number of satellites of one epoch, whatever the file's length.
//
// Kept per satellite (GPS and GLONASS; in RINEX 3 also Galileo and BeiDou; other systems are skipped and counted):
// the pseudorange of the system's first open civil signal (RINEX 2 "C1"; RINEX 3 GPS / GLONASS L1 C/A "C1C",
// Galileo E1 "C1C" else "C1X", BeiDou B1I "C2I" (RINEX 3.02: "C1I"); rinex_obs.cpp signal_codes), its Doppler
// ("D1"/"D1C"/..., Hz, positive approaching: RINEX 2.11 section 3) and signal strength ("S1"/"S1C"/..., dB-Hz in
// RINEX 3 (3.04 section 5.7); receiver units in RINEX 2); when no S1 is present, the
// signal strength indicator SSI 1-9 of the pseudorange (3.04 Table 7 / 2.11 section 5.9: 1 < 12 dB-Hz, n: 6n..6n+5,
// 9 >= 54) gives the middle of its class. Every other observation type is skipped and its values counted.
// Epoch flags (2.11 section 5.4, 3.04 section 5.3): 0 and 1 (power failure before) are observation epochs;
// 2 (start moving), 3 (new site), 4 (header records follow; new SYS / # / OBS TYPES take effect), 5 (external
// event) are event records whose special records are consumed; 6 (cycle slip records) are skipped; all counted.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gnss/signal.hpp"
#include "gnss/gps_time.hpp"
#include "rinex/crinex.hpp"
#include "rinex/rinex_io.hpp"

namespace sepnav::rinex {

struct ObsHeader {
    double version = 0.0;
    char system = 'G';                 // 'G' GPS, 'R' GLONASS, 'M' mixed, ... (RINEX VERSION / TYPE)
    std::string time_system = "GPS";   // of the epochs: GPS, GLO (UTC-based), GAL, BDT
    std::map<char, std::vector<std::string>> obs_types;  // per system; RINEX 2: one list under key ' '
    bool has_approx_position = false;
    std::array<double, 3> approx_position_m{0.0, 0.0, 0.0};
    double interval_s = 0.0;           // 0 when absent
    std::string marker_name;
    std::map<int, int> glonass_channels;  // slot -> FDMA channel (GLONASS SLOT / FRQ #)
    bool has_first_obs = false;
    GpsTime first_obs;
};

struct SatObservation {
    char system = 'G';
    int prn = 0;
    bool has_pseudorange = false, has_doppler = false, has_cn0 = false;
    double pseudorange_m = 0.0;
    double doppler_hz = 0.0;
    double cn0_dbhz = 0.0;
    int signal = kSignalPrimary;  // gnss_obs_t SIGNAL_*: BeiDou B1C when the reader was asked for it
};

struct ObsEpoch {
    GpsTime time;                // receiver time in the GPS scale
    int flag = 0;                // 0 or 1
    bool has_clock_offset = false;
    double clock_offset_s = 0.0;
    int line = 0;                // line of the epoch record
    std::vector<SatObservation> sats;  // GPS and GLONASS (RINEX 3: and Galileo 'E', BeiDou 'C')
};

struct ObsStats {
    long epochs = 0;              // observation epochs returned
    long power_failure_epochs = 0;
    long event_records = 0;       // flags 2-5
    long header_event_records = 0;  // flag 4 (part of event_records)
    long cycle_slip_records = 0;  // flag 6 epochs skipped
    long satellites_other_systems = 0;  // satellite records of other systems skipped (QZSS, SBAS, IRNSS; RINEX 2: E, C too)
    long values_skipped = 0;      // non-blank values of observation types that are not used
    std::map<std::string, long> skipped_types;  // "G:L1C" -> values skipped
};

class ObsReader {
public:
    // Reads the header; throws RinexError (file:line) when it is malformed, not an observation file, a version
    // other than 2.10/2.11/3.0x or without types. Plain, gzip (.gz) or compress (.Z) files, each also as
    // Hatanaka compact RINEX 1.0 / 3.0 (crinex.hpp: errors then name the compact file's lines).
    // beidou: the BeiDou signal whose codes are read (B1I "2I"/"1I", or B1C "1P", "1X", "1D": pilot, pilot and
    // data, data); the other systems have one signal here.
    explicit ObsReader(const std::string& path, BeidouSignal beidou = BeidouSignal::B1I);
    const ObsHeader& header() const { return hdr_; }
    // Next observation epoch into ep (its vector is reused); false at the end of the file. Every check a user of
    // the epochs relies on is made here, so `rinex-check` and `replay` refuse the same files: epochs must come
    // strictly later than the previous one, and a file cut inside its last line (no end of line) is refused
    // when the cut falls inside a value.
    bool next(ObsEpoch& ep);
    bool compact() const { return crx_ != nullptr; }
    const ObsStats& stats() const { return stats_; }
    const std::string& path() const { return file_.path(); }

private:
    struct Columns {
        int pr = -1, doppler = -1, snr = -1;
        double pr_scale = 1.0, doppler_scale = 1.0, snr_scale = 1.0;  // SYS / SCALE FACTOR
        std::vector<std::string> skipped;  // "G:L1C" per index ("" when used)
    };
    void read_header();
    bool header_record(const std::string& line, bool in_event);
    void update_columns();
    bool read_epoch_v2(ObsEpoch& ep);
    bool read_epoch_v3(ObsEpoch& ep);
    void parse_values(const std::string& data, char sys, const Columns& cols, SatObservation& so);
    const Columns* columns_for(char sys) const;
    GpsTime epoch_time(int y, int mo, int d, int h, int mi, double s) const;
    void check_complete_last_line(const std::string& line, std::size_t first_value_col);
    bool read_epoch(ObsEpoch& ep);

    LineSource file_;
    BeidouSignal beidou_ = BeidouSignal::B1I;  // before the header is read: update_columns uses it
    std::unique_ptr<CompactRinexLines> crx_;
    LineInput* src_ = &file_;  // file_, or crx_ decoding it
    bool have_last_ = false;
    GpsTime last_time_;
    ObsHeader hdr_;
    ObsStats stats_;
    std::map<char, Columns> cols_;
    std::map<std::string, int> scale_;  // "GC1C" -> factor
    std::map<char, int> scale_all_;
    char pending_types_sys_ = 0;   // continuation of SYS / # / OBS TYPES or # / TYPES OF OBSERV
    int pending_types_left_ = 0;
    int pending_slots_left_ = 0;
    std::vector<std::pair<char, int>> sat_list_;
    std::string line_;
};

}  // namespace sepnav::rinex

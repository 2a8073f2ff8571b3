#include "rinex/rinex_obs.hpp"

#include <cmath>
#include <cstdio>

namespace sepnav::rinex {

namespace {

std::string label_of(const std::string& line) { return trim(field(line, 60, 20)); }

// RINEX 3: GPS, GLONASS, Galileo, BeiDou; RINEX 2 files are read for GPS and GLONASS only.
bool used_system(char s, bool v2) { return s == 'G' || s == 'R' || (!v2 && (s == 'E' || s == 'C')); }

// The codes of the first open civil signal of each system, in order of preference (3.04 Tables 4-6, 9): GPS L1 C/A
// and GLONASS L1OF "1C"; Galileo E1 "1C" (E1-C pilot), else "1X" (E1 B+C, written by many receivers: the same
// signal and code phase); BeiDou B1I "2I" (3.01, 3.03 and later), which RINEX 3.02 wrote as "1I" (3.03 release
// notes: "changed the BeiDou B1 observation codes back to the RINEX 3.01 convention"): a 3.02 file's 1I first,
// and 1I after 2I elsewhere (3.03+ defines no 1I for BeiDou; files rewritten by tools that kept it are read).
std::vector<std::string> signal_codes(char sys, double version, BeidouSignal beidou)
{
    if (sys == 'E') return {"1C", "1X"};
    // BeiDou B1C (3.04 Table 9, band 1): 1P pilot, 1X data + pilot, 1D data.
    if (sys == 'C' && beidou == BeidouSignal::B1C) return {"1P", "1X", "1D"};
    if (sys == 'C') return version > 3.015 && version < 3.025 ? std::vector<std::string>{"1I", "2I"}
                                                             : std::vector<std::string>{"2I", "1I"};
    return {"1C"};
}

}  // namespace

ObsReader::ObsReader(const std::string& path, BeidouSignal beidou) : file_(path), beidou_(beidou) { read_header(); }

void ObsReader::read_header()
{
    if (!src_->next(line_)) src_->raise("a RINEX VERSION / TYPE record", "end of file");
    if (label_of(line_).rfind("CRINEX", 0) == 0) {
        // Hatanaka compact RINEX: the decoder hands over the RINEX lines it stands for.
        crx_ = std::make_unique<CompactRinexLines>(file_, line_);
        src_ = crx_.get();
        if (!src_->next(line_)) src_->raise("a RINEX VERSION / TYPE record", "end of file");
    }
    const std::string lab = label_of(line_);
    if (lab != "RINEX VERSION / TYPE") src_->raise("a RINEX VERSION / TYPE record in columns 61-80", line_);
    hdr_.version = parse_double(*src_, field(line_, 0, 9), "a format version (F9.2)");
    const bool v2 = hdr_.version >= 1.995 && hdr_.version <= 2.115;
    const bool v3 = hdr_.version >= 2.995 && hdr_.version < 3.055;
    if (!v2 && !v3) src_->raise("RINEX version 2.00-2.11 or 3.00-3.05", trim(field(line_, 0, 9)));
    const std::string type = field(line_, 20, 1);
    if (type != "O") src_->raise("file type 'O' (observation data) in column 21", type);
    const std::string sys = field(line_, 40, 1);
    hdr_.system = is_blank(sys) ? 'G' : sys[0];
    if (std::string("GRMESCJI").find(hdr_.system) == std::string::npos)
        src_->raise("satellite system G, R, M, E, S, C, J or I in column 41", sys);
    // The epochs' time system when TIME OF FIRST OBS does not say (3.04 Table A1: the system's own for a file of
    // one system; mixed files must give it).
    hdr_.time_system = hdr_.system == 'R' ? "GLO" : hdr_.system == 'E' ? "GAL" : hdr_.system == 'C' ? "BDT" : "GPS";
    for (;;) {
        if (!src_->next(line_)) src_->raise("END OF HEADER", "end of file");
        if (!header_record(line_, false)) break;
    }
    if (pending_types_left_ > 0) src_->raise("continuation of the observation types", line_);
    if (hdr_.obs_types.empty())
        src_->raise(hdr_.version < 3 ? "a # / TYPES OF OBSERV record before END OF HEADER"
                                   : "a SYS / # / OBS TYPES record before END OF HEADER",
                  "END OF HEADER");
    update_columns();
}

// One header record (also inside a flag-4 event). False at END OF HEADER.
bool ObsReader::header_record(const std::string& line, bool in_event)
{
    const std::string lab = label_of(line);
    if (line.size() < 61 && !is_blank(line) && !in_event)
        src_->raise("a header label in columns 61-80", line);
    if (lab == "END OF HEADER") return false;
    const bool v2 = hdr_.version < 3.0;
    if (lab == "# / TYPES OF OBSERV" && v2) {
        // Table A1: I6, 9(4X,A2); continuation lines 6X, 9(4X,A2).
        if (pending_types_left_ == 0) {
            const int n = parse_int(*src_, field(line, 0, 6), "a number of observation types (I6)");
            if (n < 1 || n > 99) src_->raise("1 to 99 observation types", field(line, 0, 6));
            hdr_.obs_types[' '].clear();
            pending_types_left_ = n;
        }
        for (int k = 0; k < 9 && pending_types_left_ > 0; ++k, --pending_types_left_) {
            const std::string t = trim(field(line, static_cast<std::size_t>(10 + 6 * k), 2));
            if (t.size() != 2) src_->raise("an observation type (A2) in columns " + std::to_string(11 + 6 * k), t);
            hdr_.obs_types[' '].push_back(t);
        }
        if (in_event) update_columns();
    } else if (lab == "SYS / # / OBS TYPES" && !v2) {
        // 3.04 Table A1: A1, 2X, I3, 13(1X,A3); continuation lines 7X, 13(1X,A3).
        if (pending_types_left_ == 0) {
            const std::string s = field(line, 0, 1);
            if (is_blank(s)) src_->raise("a satellite system code in column 1", s);
            pending_types_sys_ = s[0];
            const int n = parse_int(*src_, field(line, 3, 3), "a number of observation types (I3)");
            if (n < 1 || n > 999) src_->raise("1 to 999 observation types", field(line, 3, 3));
            hdr_.obs_types[pending_types_sys_].clear();
            pending_types_left_ = n;
        }
        for (int k = 0; k < 13 && pending_types_left_ > 0; ++k, --pending_types_left_) {
            const std::string t = trim(field(line, static_cast<std::size_t>(7 + 4 * k), 3));
            if (t.size() != 3) src_->raise("an observation type (A3) in columns " + std::to_string(8 + 4 * k), t);
            hdr_.obs_types[pending_types_sys_].push_back(t);
        }
        if (in_event) update_columns();
    } else if (lab == "TIME OF FIRST OBS") {
        const int y = parse_int(*src_, field(line, 0, 6), "a year (I6)");
        const int mo = parse_int(*src_, field(line, 6, 6), "a month (I6)");
        const int d = parse_int(*src_, field(line, 12, 6), "a day (I6)");
        const int h = parse_int(*src_, field(line, 18, 6), "an hour (I6)");
        const int mi = parse_int(*src_, field(line, 24, 6), "a minute (I6)");
        const double s = parse_double(*src_, field(line, 30, 13), "seconds (F13.7)");
        const std::string ts = trim(field(line, 48, 3));
        if (!ts.empty()) {
            if (ts != "GPS" && ts != "GLO" && ts != "GAL" && ts != "BDT")
                src_->raise("time system GPS, GLO, GAL or BDT in columns 49-51", ts);
            hdr_.time_system = ts;
        }
        if (y < 1980 || mo < 1 || mo > 12 || d < 1 || d > 31 || h < 0 || h > 23 || mi < 0 || mi > 59 || s < 0.0 ||
            s >= 61.0)
            src_->raise("a calendar date and time", trim(field(line, 0, 43)));
        hdr_.first_obs = epoch_time(y, mo, d, h, mi, s);
        hdr_.has_first_obs = true;
    } else if (lab == "APPROX POSITION XYZ") {
        for (int k = 0; k < 3; ++k)
            hdr_.approx_position_m[static_cast<std::size_t>(k)] =
                parse_double(*src_, field(line, static_cast<std::size_t>(14 * k), 14), "a coordinate (F14.4)");
        hdr_.has_approx_position = true;
    } else if (lab == "INTERVAL") {
        hdr_.interval_s = parse_double(*src_, field(line, 0, 10), "an interval in seconds (F10.3)");
        if (hdr_.interval_s < 0.0) src_->raise("a non-negative interval", field(line, 0, 10));
    } else if (lab == "MARKER NAME") {
        hdr_.marker_name = trim(field(line, 0, 60));
    } else if (lab == "GLONASS SLOT / FRQ #") {
        // 3.02+ Table A1: I3, 1X, 8(A1,I2.2,1X,I2,1X); continuation lines 4X, 8(...). Read as tokens "Rnn k" so
        // the 6-column entries some 3.01 writers use ("R11 -5R19 +3") are read too.
        if (pending_slots_left_ == 0) {
            pending_slots_left_ = parse_int(*src_, field(line, 0, 3), "a number of satellites (I3)");
            if (pending_slots_left_ < 0 || pending_slots_left_ > 99)
                src_->raise("0 to 99 GLONASS satellites", field(line, 0, 3));
        }
        const std::string body = field(line, 3, 57);
        std::size_t i = 0;
        while (pending_slots_left_ > 0) {
            while (i < body.size() && body[i] == ' ') ++i;
            if (i >= body.size()) break;
            if (body[i] != 'R' || i + 3 > body.size()) src_->raise("a GLONASS satellite 'Rnn'", body.substr(i, 3));
            const int slot = parse_int(*src_, body.substr(i + 1, 2), "a slot number");
            std::size_t j = i + 3;
            while (j < body.size() && body[j] == ' ') ++j;
            std::size_t k = j;
            while (k < body.size() && body[k] != ' ' && body[k] != 'R') ++k;
            const std::string chs = body.substr(j, k - j);
            const int ch = parse_int(*src_, chs, "a frequency channel (I2)");
            if (ch < -7 || ch > 13) src_->raise("a frequency channel in -7..13", chs);
            hdr_.glonass_channels[slot] = ch;
            --pending_slots_left_;
            i = k;
        }
    } else if (lab == "SYS / SCALE FACTOR" && !v2) {
        // 3.04 Table A1: A1, 1X, I4 (1, 10, 100, 1000), 2X, I2, 12(1X,A3); blank count: every type of the system.
        // The file's values are the observations times the factor.
        const std::string s = field(line, 0, 1);
        if (!is_blank(s)) {
            const int f = parse_int(*src_, field(line, 2, 4), "a scale factor (I4)");
            if (f != 1 && f != 10 && f != 100 && f != 1000) src_->raise("a scale factor 1, 10, 100 or 1000", field(line, 2, 4));
            const int n = parse_int_or(*src_, field(line, 8, 2), "a number of observation types (I2)", 0);
            if (n == 0) {
                scale_all_[s[0]] = f;
            } else {
                for (int k = 0; k < n && k < 12; ++k)
                    scale_[std::string(1, s[0]) + trim(field(line, static_cast<std::size_t>(11 + 4 * k), 3))] = f;
            }
            update_columns();
        }
    } else if (lab == "SYS / SCALE FACTOR") {
        // 3.04 Table A1 continuation (more than 12 types) or RINEX 2: not used by the L1 observables here.
    }
    // Every other record (comments, antenna, receiver, ...) is not needed here (2.11 section 6.9: unknown header
    // records are to be skipped).
    return true;
}

void ObsReader::update_columns()
{
    cols_.clear();
    for (const auto& entry : hdr_.obs_types) {
        const char sys = entry.first;  // named, not a structured binding: lambdas capture it (C++17)
        const std::vector<std::string>& types = entry.second;
        Columns c;
        c.skipped.assign(types.size(), std::string());
        const bool v2 = sys == ' ';
        // The first type of the preference list that the header declares (RINEX 2: C1, D1, S1).
        const std::vector<std::string> codes =
            v2 ? std::vector<std::string>{"1"} : signal_codes(sys, hdr_.version, beidou_);
        const auto pick = [&](char kind) {
            for (const std::string& code : codes)
                for (std::size_t i = 0; i < types.size(); ++i)
                    if (types[i] == std::string(1, kind) + code) return static_cast<int>(i);
            return -1;
        };
        c.pr = pick('C');
        c.doppler = pick('D');
        c.snr = pick('S');
        for (std::size_t i = 0; i < types.size(); ++i) {
            const int idx = static_cast<int>(i);
            if (idx != c.pr && idx != c.doppler && idx != c.snr) c.skipped[i] = std::string(1, v2 ? '*' : sys) + ":" + types[i];
        }
        if (!v2) {
            const auto factor = [&](int idx) {
                if (idx < 0) return 1.0;
                const auto sf = scale_.find(std::string(1, sys) + types[static_cast<std::size_t>(idx)]);
                const auto sa = scale_all_.find(sys);
                return static_cast<double>(sf != scale_.end() ? sf->second : (sa != scale_all_.end() ? sa->second : 1));
            };
            c.pr_scale = factor(c.pr);
            c.doppler_scale = factor(c.doppler);
            c.snr_scale = factor(c.snr);
        }
        cols_[sys] = c;
    }
}

const ObsReader::Columns* ObsReader::columns_for(char sys) const
{
    const auto it = cols_.find(hdr_.version < 3.0 ? ' ' : sys);
    return it == cols_.end() ? nullptr : &it->second;
}

GpsTime ObsReader::epoch_time(int y, int mo, int d, int h, int mi, double s) const
{
    // A date the GPS scale cannot hold (before 1980-01-06, a month or day out of range) is the file's error, named
    // at its line like every other (the calendar conversion's own GnssInputError has no file:line; fuzz_rinex_obs).
    try {
        if (hdr_.time_system == "GLO") return gps_from_utc(y, mo, d, h, mi, s);
        const GpsTime t = gps_from_calendar(y, mo, d, h, mi, s);
        if (hdr_.time_system == "BDT") return gps_add_s(t, 14.0);  // BDT = GPS - 14 s (3.04 section 3.6)
        return t;
    } catch (const RinexError&) {
        throw;
    } catch (const GnssInputError& e) {
        src_->raise("an epoch date the GPS time scale holds (1980-01-06 or later)", e.what());
    }
}

bool ObsReader::next(ObsEpoch& ep)
{
    if (!(hdr_.version < 3.0 ? read_epoch_v2(ep) : read_epoch_v3(ep))) return false;
    // Receiver time must move forward (a replay publishes the epochs in order; a file whose epochs go back is
    // a concatenation or a corrupt one).
    if (have_last_ && !(gps_diff_s(ep.time, last_time_) > 0.0)) {
        const Calendar c = calendar_from_gps(ep.time), p = calendar_from_gps(last_time_);
        char got[96];
        std::snprintf(got, sizeof got, "%04d-%02d-%02d %02d:%02d:%010.7f after %04d-%02d-%02d %02d:%02d:%010.7f", c.year,
                      c.month, c.day, c.hour, c.minute, c.second, p.year, p.month, p.day, p.hour, p.minute, p.second);
        src_->raise_at(ep.line, "an epoch later than the previous one (GPS time)", got);
    }
    have_last_ = true;
    last_time_ = ep.time;
    return true;
}

void ObsReader::check_complete_last_line(const std::string& line, std::size_t first_value_col)
{
    // The file ends inside this line (no end of line). Values are F14.3 in 16-column fields (with LLI and SSI):
    // a line that stops inside a value's 14 columns was cut there, and the value's first digits would be read as
    // a number (a cut "21962924.531" read as 2196292 m). A line that stops at a field's end is a complete
    // record whose trailing blanks were not written (RINEX 2.11 section 6.3), and is read.
    if (!src_->line_unterminated() || line.size() <= first_value_col) return;
    const std::size_t in_field = (line.size() - first_value_col) % 16;
    const std::string part = line.substr(line.size() - in_field);
    if (in_field > 0 && in_field < 14 && !is_blank(part))
        src_->raise("a complete last line (the file ends inside an observation value: truncated?)", line);
}

void ObsReader::parse_values(const std::string& data, char sys, const Columns& cols, SatObservation& so)
{
    // data holds the satellite's values back to back, 16 columns each: F14.3, LLI (I1), SSI (I1).
    const std::size_t n = cols.skipped.size();
    int ssi = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const std::string v = field(data, 16 * i, 14);
        if (is_blank(v)) continue;
        const std::string& skip = cols.skipped[i];
        if (!skip.empty()) {
            ++stats_.values_skipped;
            ++stats_.skipped_types[skip];
            continue;
        }
        const int idx = static_cast<int>(i);
        const std::string what = "an observation value (F14.3) of " +
                                 (hdr_.version < 3.0 ? hdr_.obs_types[' '][i] : hdr_.obs_types[sys][i]) + " for " +
                                 std::string(1, sys) + (so.prn < 10 ? "0" : "") + std::to_string(so.prn);
        const double x = parse_double(*src_, v, what);
        if (x == 0.0) continue;  // 2.11 section 6.4: missing observations may be written as 0.0
        if (idx == cols.pr) {
            so.pseudorange_m = x / cols.pr_scale;
            so.has_pseudorange = true;
            const std::string s = field(data, 16 * i + 15, 1);
            if (!is_blank(s)) {
                if (s[0] < '0' || s[0] > '9') src_->raise("a signal strength indicator 0-9 (I1) for " + what, s);
                ssi = s[0] - '0';
            }
        } else if (idx == cols.doppler) {
            so.doppler_hz = x / cols.doppler_scale;
            so.has_doppler = true;
        } else if (idx == cols.snr) {
            so.cn0_dbhz = x / cols.snr_scale;
            so.has_cn0 = x > 0.0;
        }
    }
    if (!so.has_cn0 && ssi > 0) {
        so.cn0_dbhz = 6.0 * ssi + 3.0;  // middle of the SSI class (3.04 Table 7)
        so.has_cn0 = true;
    }
}

bool ObsReader::read_epoch_v2(ObsEpoch& ep)
{
    for (;;) {
        if (!src_->next(line_)) return false;
        if (is_blank(line_)) continue;
        const int line_no = src_->line_no();
        // Table A2: 1X,I2.2,4(1X,I2),F11.7,2X,I1,I3,12(A1,I2),F12.9; continuation 32X,12(A1,I2).
        const std::string fl = field(line_, 28, 1);
        const int flag = parse_int(*src_, fl, "an epoch flag 0-6 in column 29 of an epoch record");
        if (flag < 0 || flag > 6) src_->raise("an epoch flag 0-6 in column 29", fl);
        const int nsat = parse_int(*src_, field(line_, 29, 3), "a number of satellites or records (I3) in columns 30-32");
        if (nsat < 0) src_->raise("a non-negative number of satellites", field(line_, 29, 3));
        if (flag >= 2 && flag <= 5) {
            ++stats_.event_records;
            if (flag == 4) ++stats_.header_event_records;
            for (int k = 0; k < nsat; ++k) {
                if (!src_->next(line_))
                    src_->raise("special record " + std::to_string(k + 1) + " of " + std::to_string(nsat) +
                                  " of the event at line " + std::to_string(line_no),
                              "end of file");
                if (flag == 4 || flag == 3) header_record(line_, true);
            }
            if (pending_types_left_ > 0) src_->raise("continuation of the observation types", line_);
            continue;
        }
        const int yy = parse_int(*src_, field(line_, 1, 2), "a 2-digit year in columns 2-3 of an epoch record");
        const int mo = parse_int(*src_, field(line_, 4, 2), "a month in columns 5-6");
        const int d = parse_int(*src_, field(line_, 7, 2), "a day in columns 8-9");
        const int h = parse_int(*src_, field(line_, 10, 2), "an hour in columns 11-12");
        const int mi = parse_int(*src_, field(line_, 13, 2), "a minute in columns 14-15");
        const double s = parse_double(*src_, field(line_, 15, 11), "seconds (F11.7) in columns 16-26");
        if (mo < 1 || mo > 12 || d < 1 || d > 31 || h < 0 || h > 23 || mi < 0 || mi > 59 || s < 0.0 || s >= 61.0)
            src_->raise("an epoch date and time", trim(field(line_, 0, 26)));
        sat_list_.clear();
        std::string cur = line_;
        for (int k = 0; k < nsat; ++k) {
            if (k > 0 && k % 12 == 0) {
                if (!src_->next(cur))
                    src_->raise("a continuation of the satellite list of the epoch at line " + std::to_string(line_no),
                              "end of file");
            }
            const std::string id = field(cur, static_cast<std::size_t>(32 + 3 * (k % 12)), 3);
            if (id.size() != 3) src_->raise("satellite " + std::to_string(k + 1) + " of " + std::to_string(nsat) +
                                              " (A1,I2) in the epoch's satellite list", trim(cur));
            const char sys = id[0] == ' ' ? 'G' : id[0];
            const int prn = parse_int(*src_, id.substr(1), "a satellite number (A1,I2)");
            if (prn < 1) src_->raise("a satellite number of at least 1", id);
            sat_list_.emplace_back(sys, prn);
        }
        const Columns* cols = columns_for(' ');
        const std::size_t ntypes = cols->skipped.size();
        const std::size_t lines_per_sat = (ntypes + 4) / 5;
        if (flag == 6) {
            ++stats_.cycle_slip_records;
            for (std::size_t k = 0; k < sat_list_.size() * lines_per_sat; ++k)
                if (!src_->next(line_)) src_->raise("cycle slip records of the epoch at line " + std::to_string(line_no), "end of file");
            continue;
        }
        ep.time = epoch_time(full_year(yy), mo, d, h, mi, s);
        ep.flag = flag;
        ep.line = line_no;
        const std::string clk = field(line_, 68, 12);
        ep.has_clock_offset = !is_blank(clk);
        ep.clock_offset_s = ep.has_clock_offset ? parse_double(*src_, clk, "a receiver clock offset (F12.9)") : 0.0;
        ep.sats.clear();
        std::string data;
        for (const auto& [sys, prn] : sat_list_) {
            data.clear();
            for (std::size_t l = 0; l < lines_per_sat; ++l) {
                if (!src_->next(line_))
                    src_->raise("the observation record of " + std::string(1, sys) + std::to_string(prn) +
                                  " (epoch at line " + std::to_string(line_no) + ")",
                              "end of file");
                check_complete_last_line(line_, 0);
                std::string part = line_.substr(0, std::min<std::size_t>(line_.size(), 80));
                part.resize(80, ' ');
                data += part;
            }
            if (!used_system(sys, true)) {
                ++stats_.satellites_other_systems;
                continue;
            }
            SatObservation so;
            so.system = sys;
            so.prn = prn;
            so.signal = sys == 'C' && beidou_ == BeidouSignal::B1C ? kSignalB1C : kSignalPrimary;
            parse_values(data, sys, *cols, so);
            ep.sats.push_back(so);
        }
        if (flag == 1) ++stats_.power_failure_epochs;
        ++stats_.epochs;
        return true;
    }
}

bool ObsReader::read_epoch_v3(ObsEpoch& ep)
{
    for (;;) {
        if (!src_->next(line_)) return false;
        if (is_blank(line_)) continue;
        const int line_no = src_->line_no();
        // 3.04 Table A2: A1 '>', 1X,I4, 4(1X,I2.2), F11.7, 2X,I1, I3, 6X, F15.12.
        if (line_[0] != '>') src_->raise("an epoch record starting with '>'", line_);
        const std::string fl = field(line_, 31, 1);
        const int flag = parse_int(*src_, fl, "an epoch flag 0-6 in column 32 of an epoch record");
        if (flag < 0 || flag > 6) src_->raise("an epoch flag 0-6 in column 32", fl);
        const int nsat = parse_int(*src_, field(line_, 32, 3), "a number of satellites or records (I3) in columns 33-35");
        if (nsat < 0) src_->raise("a non-negative number of satellites", field(line_, 32, 3));
        if (flag >= 2 && flag <= 6) {
            if (flag == 6) ++stats_.cycle_slip_records;
            else ++stats_.event_records;
            if (flag == 4) ++stats_.header_event_records;
            for (int k = 0; k < nsat; ++k) {
                if (!src_->next(line_))
                    src_->raise("record " + std::to_string(k + 1) + " of " + std::to_string(nsat) +
                                  " of the event at line " + std::to_string(line_no),
                              "end of file");
                if (flag == 4 || flag == 3) header_record(line_, true);
            }
            if (pending_types_left_ > 0) src_->raise("continuation of the observation types", line_);
            continue;
        }
        const int y = parse_int(*src_, field(line_, 2, 4), "a year in columns 3-6 of an epoch record");
        const int mo = parse_int(*src_, field(line_, 7, 2), "a month in columns 8-9");
        const int d = parse_int(*src_, field(line_, 10, 2), "a day in columns 11-12");
        const int h = parse_int(*src_, field(line_, 13, 2), "an hour in columns 14-15");
        const int mi = parse_int(*src_, field(line_, 16, 2), "a minute in columns 17-18");
        const double s = parse_double(*src_, field(line_, 18, 11), "seconds (F11.7) in columns 19-29");
        if (y < 1980 || mo < 1 || mo > 12 || d < 1 || d > 31 || h < 0 || h > 23 || mi < 0 || mi > 59 || s < 0.0 ||
            s >= 61.0)
            src_->raise("an epoch date and time", trim(field(line_, 0, 29)));
        ep.time = epoch_time(y, mo, d, h, mi, s);
        ep.flag = flag;
        ep.line = line_no;
        const std::string clk = field(line_, 41, 15);
        ep.has_clock_offset = !is_blank(clk);
        ep.clock_offset_s = ep.has_clock_offset ? parse_double(*src_, clk, "a receiver clock offset (F15.12)") : 0.0;
        ep.sats.clear();
        for (int k = 0; k < nsat; ++k) {
            if (!src_->next(line_))
                src_->raise("observation record " + std::to_string(k + 1) + " of " + std::to_string(nsat) +
                              " of the epoch at line " + std::to_string(line_no),
                          "end of file");
            const std::string id = field(line_, 0, 3);
            if (id.size() != 3 || id[0] == '>' || id[0] == ' ')
                src_->raise("a satellite (A1,I2.2) in columns 1-3 of observation record " + std::to_string(k + 1) +
                              " of " + std::to_string(nsat) + " of the epoch at line " + std::to_string(line_no),
                          id);
            const char sys = id[0];
            const int prn = parse_int(*src_, id.substr(1), "a satellite number (A1,I2.2)");
            if (prn < 1) src_->raise("a satellite number of at least 1", id);
            if (!used_system(sys, false)) {
                ++stats_.satellites_other_systems;
                continue;
            }
            check_complete_last_line(line_, 3);
            const Columns* cols = columns_for(sys);
            if (!cols) src_->raise("a satellite of a system declared in SYS / # / OBS TYPES", id);
            SatObservation so;
            so.system = sys;
            so.prn = prn;
            so.signal = sys == 'C' && beidou_ == BeidouSignal::B1C ? kSignalB1C : kSignalPrimary;
            parse_values(line_.size() > 3 ? line_.substr(3) : std::string(), sys, *cols, so);
            ep.sats.push_back(so);
        }
        if (flag == 1) ++stats_.power_failure_epochs;
        ++stats_.epochs;
        return true;
    }
}

}  // namespace sepnav::rinex

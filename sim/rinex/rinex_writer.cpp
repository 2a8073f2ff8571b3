#include "rinex/rinex_writer.hpp"

#include <cmath>
#include <cstdio>
#include <ctime>

#include "environment/constants.hpp"

namespace sepnav::rinex {

namespace {

std::string creation_date()
{
    char buf[32];
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&now, &tm);
    std::strftime(buf, sizeof buf, "%Y%m%d %H%M%S UTC", &tm);
    return buf;
}

std::string pad(const std::string& s, std::size_t w)
{
    std::string r = s.substr(0, w);
    r.resize(w, ' ');
    return r;
}

std::string sat_id(char sys, int prn)
{
    char b[8];
    std::snprintf(b, sizeof b, "%c%02d", sys, prn);
    return b;
}

// The calendar epoch of a record: 1X,I4,5(1X,I2.2) with integer seconds (nav), or F11.7 seconds (obs).
std::string nav_epoch(const Calendar& c)
{
    char b[40];
    std::snprintf(b, sizeof b, " %04d %02d %02d %02d %02d %02d", c.year, c.month, c.day, c.hour, c.minute,
                  static_cast<int>(std::lround(c.second)));
    return b;
}

// Calendar with the seconds rounded to whole seconds and carried (nav record epochs are whole seconds).
Calendar rounded(const GpsTime& t, bool utc)
{
    GpsTime r = t;
    r.tow_s = std::round(r.tow_s);
    if (r.tow_s >= 604800.0) r = gps_add_s(GpsTime{r.week, 0.0}, r.tow_s);
    return utc ? utc_from_gps(r) : calendar_from_gps(r);
}

std::string d19(double v) { return format_d(v, 19, 12); }

// The offset's reference time moved to a whole second of the system's week (the T field is an integer), a0
// carried along by a1.
SystemTimeOffset on_whole_second(const SystemTimeOffset& o)
{
    const SystemTime st = to_system_time(o.system, o.t_ref);
    const GpsTime t = from_system_time(o.system, st.week, std::floor(st.sow_s));
    SystemTimeOffset r = o;
    r.a0_s = o.a0_s + o.a1 * gps_diff_s(t, o.t_ref);
    r.t_ref = t;
    return r;
}

}  // namespace

ObsWriter::ObsWriter(const std::string& path, const ObsWriterHeader& h)
    : path_(path), out_(path), gps_(h.gps), glonass_(h.glonass), galileo_(h.galileo), beidou_(h.beidou),
      beidou_b1c_(h.beidou_b1c)
{
    if (!out_) throw RinexError(path + ":0: expected a writable file, got '" + path + "'");
    const int nsys = (h.gps ? 1 : 0) + (h.glonass ? 1 : 0) + (h.galileo ? 1 : 0) + (h.beidou ? 1 : 0);
    const char sys = nsys != 1 ? 'M' : h.glonass ? 'R' : h.galileo ? 'E' : h.beidou ? 'C' : 'G';
    char b[96];
    std::snprintf(b, sizeof b, "%9.2f%11s%-20s%c%19s", 3.04, "", "OBSERVATION DATA", sys, "");
    out_ << header_line(b, "RINEX VERSION / TYPE") << '\n';
    out_ << header_line(pad(h.program, 20) + pad(h.run_by, 20) + pad(creation_date(), 20), "PGM / RUN BY / DATE")
         << '\n';
    out_ << header_line(h.marker_name, "MARKER NAME") << '\n';
    out_ << header_line(pad(h.marker_type, 20), "MARKER TYPE") << '\n';
    out_ << header_line(pad("", 20) + pad(h.run_by, 40), "OBSERVER / AGENCY") << '\n';
    out_ << header_line(pad("0", 20) + pad(h.receiver_type, 20) + pad("", 20), "REC # / TYPE / VERS") << '\n';
    out_ << header_line(pad("0", 20) + pad(h.antenna_type, 20), "ANT # / TYPE") << '\n';
    out_ << header_line(format_f(h.approx_position_m[0], 14, 4) + format_f(h.approx_position_m[1], 14, 4) +
                            format_f(h.approx_position_m[2], 14, 4),
                        "APPROX POSITION XYZ")
         << '\n';
    out_ << header_line(format_f(0.0, 14, 4) + format_f(0.0, 14, 4) + format_f(0.0, 14, 4), "ANTENNA: DELTA H/E/N")
         << '\n';
    if (h.gps) out_ << header_line("G    3 C1C D1C S1C", "SYS / # / OBS TYPES") << '\n';
    if (h.glonass) out_ << header_line("R    3 C1C D1C S1C", "SYS / # / OBS TYPES") << '\n';
    // Galileo E1 code C1C (the attribute of the E1-C pilot, what u-blox and most single-frequency receivers write;
    // the reader takes C1X too) and BeiDou B1I C2I (band 2 in RINEX 3.01 and 3.03+; 3.02 wrote it as band 1),
    // 3.04 Tables 6 and 9.
    if (h.galileo) out_ << header_line("E    3 C1C D1C S1C", "SYS / # / OBS TYPES") << '\n';
    // BeiDou B1C as its pilot component (3.04 Table 9: band 1, attribute P).
    if (h.beidou)
        out_ << header_line(h.beidou_b1c ? "C    3 C1P D1P S1P" : "C    3 C2I D2I S2I", "SYS / # / OBS TYPES") << '\n';
    out_ << header_line("DBHZ", "SIGNAL STRENGTH UNIT") << '\n';
    if (h.interval_s > 0.0) out_ << header_line(format_f(h.interval_s, 10, 3), "INTERVAL") << '\n';
    const Calendar c = calendar_from_gps(h.first_obs);
    std::snprintf(b, sizeof b, "%6d%6d%6d%6d%6d%13.7f%5s%3s", c.year, c.month, c.day, c.hour, c.minute, c.second, "",
                  "GPS");
    out_ << header_line(b, "TIME OF FIRST OBS") << '\n';
    if (h.glonass) {
        std::snprintf(b, sizeof b, "%3d ", static_cast<int>(h.glonass_channels.size()));
        std::string line = b;
        int k = 0;
        for (const auto& [slot, ch] : h.glonass_channels) {
            if (k > 0 && k % 8 == 0) {
                out_ << header_line(line, "GLONASS SLOT / FRQ #") << '\n';
                line = "    ";
            }
            std::snprintf(b, sizeof b, "%s %2d ", sat_id('R', slot).c_str(), ch);
            line += b;
            ++k;
        }
        out_ << header_line(line, "GLONASS SLOT / FRQ #") << '\n';
        out_ << header_line(" C1C    0.000 C1P    0.000 C2C    0.000 C2P    0.000", "GLONASS COD/PHS/BIS") << '\n';
    }
    out_ << header_line("", "END OF HEADER") << '\n';
    check();
}

bool ObsWriter::wanted(char system) const
{
    return (system == 'G' && gps_) || (system == 'R' && glonass_) || (system == 'E' && galileo_) ||
           (system == 'C' && beidou_);
}

void ObsWriter::write_epoch(const GpsTime& t, const std::vector<SatObservation>& sats)
{
    int n = 0;
    for (const SatObservation& s : sats)
        if (wanted(s.system)) ++n;
    if (n > 999) throw RinexError(path_ + ": expected at most 999 satellites in an epoch, got '" + std::to_string(n) + "'");
    const Calendar c = calendar_from_gps(t);
    char b[96];
    std::snprintf(b, sizeof b, "> %04d %02d %02d %02d %02d%11.7f  0%3d", c.year, c.month, c.day, c.hour, c.minute,
                  c.second, n);
    out_ << b << '\n';
    for (const SatObservation& s : sats) {
        if (!wanted(s.system)) continue;
        if (s.system == 'C' && (s.signal == kSignalB1C) != beidou_b1c_)
            throw RinexError(path_ + ": expected BeiDou " + (beidou_b1c_ ? "B1C" : "B1I") + " observations (one signal " +
                             "per file, as the header declares), got " + (beidou_b1c_ ? "B1I" : "B1C") + " of " +
                             sat_id(s.system, s.prn));
        std::string line = sat_id(s.system, s.prn);
        line += (s.has_pseudorange ? format_f(s.pseudorange_m, 14, 3) : std::string(14, ' ')) + "  ";
        line += (s.has_doppler ? format_f(s.doppler_hz, 14, 3) : std::string(14, ' ')) + "  ";
        line += (s.has_cn0 ? format_f(s.cn0_dbhz, 14, 3) : std::string(14, ' '));
        while (!line.empty() && line.back() == ' ') line.pop_back();
        out_ << line << '\n';
    }
    ++epochs_;
    check();
}

void ObsWriter::close()
{
    out_.close();
    if (out_.fail()) throw RinexError(path_ + ": expected a successful write, got 'close failed'");
}

void ObsWriter::check()
{
    if (!out_) throw RinexError(path_ + ": expected a successful write, got 'write failed'");
}

NavWriter::NavWriter(const std::string& path, const NavHeader& h) : path_(path), out_(path)
{
    if (!out_) throw RinexError(path + ":0: expected a writable file, got '" + path + "'");
    char b[96];
    std::snprintf(b, sizeof b, "%9.2f%11s%-20s%-20s", 3.04, "", "N: GNSS NAV DATA", "M: MIXED");
    out_ << header_line(b, "RINEX VERSION / TYPE") << '\n';
    out_ << header_line(pad("sepnav", 20) + pad("SepNav", 20) + pad(creation_date(), 20), "PGM / RUN BY / DATE")
         << '\n';
    if (h.has_iono_alpha)
        out_ << header_line("GPSA " + format_d(h.iono_alpha[0], 12, 4) + format_d(h.iono_alpha[1], 12, 4) +
                                format_d(h.iono_alpha[2], 12, 4) + format_d(h.iono_alpha[3], 12, 4),
                            "IONOSPHERIC CORR")
             << '\n';
    if (h.has_iono_beta)
        out_ << header_line("GPSB " + format_d(h.iono_beta[0], 12, 4) + format_d(h.iono_beta[1], 12, 4) +
                                format_d(h.iono_beta[2], 12, 4) + format_d(h.iono_beta[3], 12, 4),
                            "IONOSPHERIC CORR")
             << '\n';
    if (h.has_tau_gps) {
        std::snprintf(b, sizeof b, "GLGP %s%s%7d%5d", format_d(h.tau_gps_s, 17, 10).c_str(),
                      format_d(0.0, 16, 9).c_str(), 0, 0);
        out_ << header_line(b, "TIME SYSTEM CORR") << '\n';
    }
    for (const SystemTimeOffset& o0 : h.time_offsets) {
        const SystemTimeOffset o = on_whole_second(o0);
        const SystemTime st = to_system_time(o.system, o.t_ref);
        const auto corr = [&](const char* type, double a0, double a1, int t_s, int week) {
            std::snprintf(b, sizeof b, "%s %s%s %6d %4d", type, format_d(a0, 17, 10).c_str(), format_d(a1, 16, 9).c_str(),
                          t_s, week);
            out_ << header_line(b, "TIME SYSTEM CORR") << '\n';
        };
        if (o.system == GnssSystem::Galileo) {
            // W: the GPS-aligned week (3.04 Table A5 "GPS/GAL week, continuous"), T: seconds of it.
            corr("GAGP", o.a0_s, o.a1, static_cast<int>(o.t_ref.tow_s), o.t_ref.week);
        } else if (o.system == GnssSystem::Beidou) {
            corr("GPUT", 0.0, 0.0, static_cast<int>(o.t_ref.tow_s), o.t_ref.week);
            corr("BDUT", o.a0_s, o.a1, static_cast<int>(st.sow_s), st.week);
        } else {
            throw RinexError(path + ": expected a Galileo or BeiDou time offset, got system '" +
                             std::to_string(static_cast<int>(o.system)) + "'");
        }
    }
    if (h.leap_seconds >= 0) {
        std::snprintf(b, sizeof b, "%6d", h.leap_seconds);
        out_ << header_line(b, "LEAP SECONDS") << '\n';
    }
    out_ << header_line("", "END OF HEADER") << '\n';
    check();
}

void NavWriter::write(const GpsEphemeris& e)
{
    validate(e);
    const GpsTime toc = gps_add_s(GpsTime{e.week, 0.0}, e.toc_s);
    if (std::fabs(toc.tow_s - std::round(toc.tow_s)) > 1e-9)
        throw RinexError(path_ + ": expected a whole-second toc for G" + std::to_string(e.prn) + ", got '" +
                         std::to_string(e.toc_s) + "'");
    out_ << sat_id('G', e.prn) << nav_epoch(rounded(toc, false)) << d19(e.af0) << d19(e.af1) << d19(e.af2) << '\n';
    const auto orbit = [&](double a, double b, double c, double d) {
        out_ << "    " << d19(a) << d19(b) << d19(c) << d19(d) << '\n';
    };
    orbit(e.iode, e.crs, e.delta_n, e.m0);
    orbit(e.cuc, e.e, e.cus, e.sqrt_a);
    orbit(e.toe_s, e.cic, e.omega0, e.cis);
    orbit(e.i0, e.crc, e.omega, e.omega_dot);
    orbit(e.idot, 1.0, e.week, 0.0);                 // codes on L2: C/A
    orbit(e.ura_m, e.health, e.tgd_s, e.iode);       // IODC: its 8 LSBs equal IODE
    orbit(e.toe_s - 7200.0 < 0 ? 0.0 : e.toe_s - 7200.0, e.fit_interval_s > 0 ? e.fit_interval_s / 3600.0 : 4.0, 0.0,
          0.0);
    check();
}

void NavWriter::write(const GlonassEphemeris& e)
{
    validate(e);
    const Calendar c = rounded(GpsTime{e.week, e.tb_tow_s}, true);
    // Message frame time tk: seconds of the UTC week; the simulator has no frame, so tb - 900 s (start of interval).
    const double tk = std::fmod(std::fmod(e.tb_tow_s - 900.0, 604800.0) + 604800.0, 604800.0);
    out_ << sat_id('R', e.slot) << nav_epoch(c) << d19(-e.tau_n_s) << d19(e.gamma_n) << d19(tk) << '\n';
    const auto orbit = [&](double a, double b, double cc, double d) {
        out_ << "    " << d19(a) << d19(b) << d19(cc) << d19(d) << '\n';
    };
    orbit(e.pos_m[0] / 1e3, e.vel_m_s[0] / 1e3, e.acc_m_s2[0] / 1e3, e.health);
    orbit(e.pos_m[1] / 1e3, e.vel_m_s[1] / 1e3, e.acc_m_s2[1] / 1e3, e.freq_channel);
    orbit(e.pos_m[2] / 1e3, e.vel_m_s[2] / 1e3, e.acc_m_s2[2] / 1e3, 0.0);
    check();
}

void NavWriter::write(const KeplerEphemeris& e)
{
    validate(e);
    const bool gal = e.system == GnssSystem::Galileo;
    const std::string who = sat_id(gal ? 'E' : 'C', e.prn);
    // Week labels in the GPS form: Galileo's GAL week is the GPS week (3.04 A8), BeiDou's calendar is BDT's, which
    // calendar_from_gps gives from the BDT week + 1356 (BDT week 0 and GPS week 1356 both start on 2006-01-01).
    const int label_week = gal ? e.week + constants::kGstWeekOffset : e.week + constants::kBdtWeekOffset;
    GpsTime toc = gps_add_s(GpsTime{label_week, 0.0}, e.toc_s);
    if (std::fabs(toc.tow_s - std::round(toc.tow_s)) > 1e-9)
        throw RinexError(path_ + ": expected a whole-second toc for " + who + ", got '" + std::to_string(e.toc_s) + "'");
    int health = e.health;
    if (health < 0 || health > (gal ? 7 : 1))
        throw RinexError(path_ + ": expected a health of " + (gal ? "0-7 (HS and DVS bits)" : "0-1 (SatH1)") + " for " +
                         who + ", got '" + std::to_string(e.health) + "'");
    const bool fnav = gal && e.nav_type == kNavGalFnav;
    if (fnav) health <<= 3;  // E5a DVS / HS bits
    out_ << who << nav_epoch(rounded(toc, false)) << d19(e.af0) << d19(e.af1) << d19(e.af2) << '\n';
    const auto orbit = [&](double a, double b, double c, double d) {
        out_ << "    " << d19(a) << d19(b) << d19(c) << d19(d) << '\n';
    };
    const double ttm = e.toe_s >= 600.0 ? e.toe_s - 600.0 : e.toe_s;  // transmission: no frame here, toe - 10 min
    orbit(e.iod, e.crs, e.delta_n, e.m0);
    orbit(e.cuc, e.e, e.cus, e.sqrt_a);
    orbit(e.toe_s, e.cic, e.omega0, e.cis);
    orbit(e.i0, e.crc, e.omega, e.omega_dot);
    if (gal) {
        orbit(e.idot, fnav ? 258.0 : 513.0, label_week, 0.0);  // data sources, GAL (GPS-aligned) week
        orbit(e.accuracy_m, health, e.tgd1_s, e.tgd2_s);        // SISA, health, BGD E5a/E1, BGD E5b/E1
        orbit(ttm, 0.0, 0.0, 0.0);
    } else {
        orbit(e.idot, 0.0, e.week, 0.0);                        // BDT week
        orbit(e.accuracy_m, health, e.tgd1_s, e.tgd2_s);        // accuracy, SatH1, TGD1, TGD2
        orbit(ttm, e.iodc, 0.0, 0.0);                           // AODC
    }
    check();
}

void NavWriter::close()
{
    out_.close();
    if (out_.fail()) throw RinexError(path_ + ": expected a successful write, got 'close failed'");
}

void NavWriter::check()
{
    if (!out_) throw RinexError(path_ + ": expected a successful write, got 'write failed'");
}

}  // namespace sepnav::rinex

#include "rinex/rinex_nav.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "environment/constants.hpp"

namespace sepnav::rinex {

namespace {

std::string label_of(const std::string& line) { return trim(field(line, 60, 20)); }

const double kBlank = std::numeric_limits<double>::quiet_NaN();

// Broadcast orbit lines after the first line of a RINEX 3 record, per system (3.04 Tables A6-A11; GLONASS has a
// fourth line from 3.05 on).
int orbit_lines_v3(char sys, double version)
{
    switch (sys) {
    case 'G': case 'E': case 'C': case 'J': case 'I': return 7;
    case 'R': return version >= 3.045 ? 4 : 3;
    case 'S': return 3;
    default: return -1;
    }
}

// A number of a record as the message shows it: integers without an exponent.
std::string value_text(double v)
{
    char b[48];
    std::snprintf(b, sizeof b, "%.12g", v);
    return b;
}

}  // namespace

std::vector<SystemTimeOffset> time_offsets_of(const NavHeader& h, std::string* beidou_source)
{
    std::vector<SystemTimeOffset> out;
    if (h.gagp.present) {
        // GAGP / GPGA: W is the GPS-aligned week (3.04 Table A5 "GPS/GAL week, continuous"), T seconds of it.
        SystemTimeOffset o;
        o.system = GnssSystem::Galileo;
        o.t_ref = GpsTime{h.gagp.week, static_cast<double>(h.gagp.t_ref_s)};
        o.a0_s = h.gagp.a0_s;
        o.a1 = h.gagp.a1;
        out.push_back(o);
    }
    std::string src;
    if (h.bdgp.present) {
        SystemTimeOffset o;
        o.system = GnssSystem::Beidou;
        o.t_ref = from_system_time(GnssSystem::Beidou, h.bdgp.week, h.bdgp.t_ref_s);
        o.a0_s = h.bdgp.a0_s;
        o.a1 = h.bdgp.a1;
        out.push_back(o);
        src = "BDGP";
    } else if (h.bdut.present && h.gput.present) {
        // (BDT - UTC - leap_BDS) - (GPST - UTC - leap_GPS) = BDT - GPST + 14 s, at BDUT's reference time. Both are
        // a day's broadcast parameters: reference times weeks apart (a BDUT week written as a GPS week, say) would
        // carry a1 over that span into a0, so no offset is made of them.
        SystemTimeOffset o;
        o.system = GnssSystem::Beidou;
        o.t_ref = from_system_time(GnssSystem::Beidou, h.bdut.week, h.bdut.t_ref_s);
        const GpsTime tg{h.gput.week, static_cast<double>(h.gput.t_ref_s)};
        double apart_s = gps_diff_s(o.t_ref, tg);
        src = "BDUT-GPUT";
        // DLR's merged BRDM files write BDUT's reference as a GPS week and GPS seconds ("14 2253": BDT 0 s of BDT
        // week 897): read so when the BDT reading lies weeks from GPUT and the GPS one does not.
        const GpsTime as_gps{h.bdut.week, static_cast<double>(h.bdut.t_ref_s)};
        if (std::fabs(apart_s) > 2.0 * 604800.0 && std::fabs(gps_diff_s(as_gps, tg)) <= 2.0 * 604800.0) {
            o.t_ref = as_gps;
            apart_s = gps_diff_s(as_gps, tg);
            src = "BDUT-GPUT (BDUT's reference time read as GPS week and seconds)";
        }
        if (std::fabs(apart_s) <= 2.0 * 604800.0) {
            o.a0_s = h.bdut.a0_s - (h.gput.a0_s + h.gput.a1 * apart_s);
            o.a1 = h.bdut.a1 - h.gput.a1;
            out.push_back(o);
        } else {
            src = "none (BDUT and GPUT reference times " + std::to_string(static_cast<long>(apart_s / 86400.0)) +
                  " days apart)";
        }
    }
    if (beidou_source) *beidou_source = src;
    return out;
}

NavReader::NavReader(const std::string& path) : src_(path) { read_header(); }

void NavReader::read_header()
{
    if (!src_.next(line_)) src_.raise("a RINEX VERSION / TYPE record", "end of file");
    if (label_of(line_) != "RINEX VERSION / TYPE") src_.raise("a RINEX VERSION / TYPE record in columns 61-80", line_);
    hdr_.version = parse_double(src_, field(line_, 0, 9), "a format version (F9.2)");
    const bool v2 = hdr_.version >= 1.995 && hdr_.version <= 2.115;
    const bool v3 = hdr_.version >= 2.995 && hdr_.version < 3.055;
    if (!v2 && !v3) src_.raise("RINEX version 2.00-2.11 or 3.00-3.05", trim(field(line_, 0, 9)));
    const std::string type = field(line_, 20, 1);
    if (v2) {
        if (type == "N") hdr_.system = 'G';
        else if (type == "G") hdr_.system = 'R';
        else src_.raise("file type 'N' (GPS navigation) or 'G' (GLONASS navigation) in column 21", type);
    } else {
        if (type != "N") src_.raise("file type 'N' (navigation data) in column 21", type);
        const std::string sys = field(line_, 40, 1);
        hdr_.system = is_blank(sys) ? 'G' : sys[0];
        if (std::string("GRMECJIS").find(hdr_.system) == std::string::npos)
            src_.raise("satellite system G, R, M, E, C, J, I or S in column 41", sys);
    }
    for (;;) {
        if (!src_.next(line_)) src_.raise("END OF HEADER", "end of file");
        const std::string lab = label_of(line_);
        if (lab == "END OF HEADER") break;
        if (line_.size() < 61 && !is_blank(line_)) src_.raise("a header label in columns 61-80", line_);
        if (v2 && (lab == "ION ALPHA" || lab == "ION BETA")) {
            // 2.11 Table A3: 2X,4D12.4.
            double* dst = lab == "ION ALPHA" ? hdr_.iono_alpha : hdr_.iono_beta;
            for (int k = 0; k < 4; ++k)
                dst[k] = parse_double(src_, field(line_, static_cast<std::size_t>(2 + 12 * k), 12),
                                      "a Klobuchar coefficient (D12.4) in columns " + std::to_string(3 + 12 * k) +
                                          "-" + std::to_string(14 + 12 * k));
            (lab == "ION ALPHA" ? hdr_.has_iono_alpha : hdr_.has_iono_beta) = true;
        } else if (!v2 && lab == "IONOSPHERIC CORR") {
            // 3.04 Table A5: A4,1X,4D12.4 (GPSA / GPSB; GAL, QZS*, BDS*, IRN* are other models).
            const std::string t = trim(field(line_, 0, 4));
            if (t == "GPSA" || t == "GPSB") {
                double* dst = t == "GPSA" ? hdr_.iono_alpha : hdr_.iono_beta;
                for (int k = 0; k < 4; ++k)
                    dst[k] = parse_double(src_, field(line_, static_cast<std::size_t>(5 + 12 * k), 12),
                                          "a Klobuchar coefficient (D12.4) in columns " + std::to_string(6 + 12 * k) +
                                              "-" + std::to_string(17 + 12 * k));
                (t == "GPSA" ? hdr_.has_iono_alpha : hdr_.has_iono_beta) = true;
            }
        } else if (!v2 && lab == "TIME SYSTEM CORR") {
            // 3.04 Table A5: A4,1X,D17.10,D16.9,...; GLGP: a0 = tau_GPS (GPS - GLONASS).
            const std::string t = trim(field(line_, 0, 4));
            if (t == "GLGP") {
                hdr_.tau_gps_s = parse_double(src_, field(line_, 5, 17), "a0 (D17.10) of GLGP in columns 6-22");
                if (std::fabs(hdr_.tau_gps_s) > 1e-3) src_.raise("|tau_GPS| below 1 ms", field(line_, 5, 17));
                hdr_.has_tau_gps = true;
            } else if (t == "GAGP" || t == "GPGA" || t == "GPUT" || t == "BDUT" || t == "BDGP") {
                read_time_system_corr();
            }
        } else if (lab == "LEAP SECONDS") {
            hdr_.leap_seconds = parse_int(src_, field(line_, 0, 6), "leap seconds (I6)");
        }
    }
    try {
        hdr_.time_offsets = time_offsets_of(hdr_, &hdr_.beidou_offset_source);
    } catch (const GnssInputError& e) {
        src_.raise("TIME SYSTEM CORR reference times a time offset can be made of", e.what());
    }
}

void NavReader::read_time_system_corr()
{
    // 3.04 Table A5: A4,1X, a0 D17.10, a1 D16.9, T 1X,I6 (seconds of the week), W 1X,I4 (continuous week: GPS week
    // for GPUT and GAGP/GPGA, BDT week for BDUT). GAGP (GPGA in 3.00/3.01): a0 = A0G, a1 = A1G (GST - GPST, Galileo
    // OS SIS ICD 5.1.8); GPUT / BDUT: the system's time minus UTC beyond the leap seconds; BDGP (not in 3.04): BDT -
    // GPST (A0GPS, A1GPS; BDS-SIS-ICD-B1I 5.2.4.18).
    const std::string t = trim(field(line_, 0, 4));
    TimeSystemCorr c;
    c.present = true;
    c.line = src_.line_no();
    c.a0_s = parse_double(src_, field(line_, 5, 17), "a0 (D17.10) of " + t + " in columns 6-22");
    c.a1 = parse_double(src_, field(line_, 22, 16), "a1 (D16.9) of " + t + " in columns 23-38");
    c.t_ref_s = parse_int(src_, field(line_, 38, 7), "a reference time T (I7, seconds of the week) of " + t +
                                                          " in columns 39-45");
    c.week = parse_int(src_, field(line_, 45, 5), "a reference week W (I5) of " + t + " in columns 46-50");
    if (!(std::fabs(c.a0_s) <= 1e-3)) src_.raise("|a0| of " + t + " at most 1 ms", trim(field(line_, 5, 17)));
    if (!(std::fabs(c.a1) <= 1e-9)) src_.raise("|a1| of " + t + " at most 1e-9 s/s", trim(field(line_, 22, 16)));
    if (c.t_ref_s < 0 || c.t_ref_s >= 604800)
        src_.raise("a reference time T of " + t + " in 0-604799 s of the week", trim(field(line_, 38, 7)));
    if (c.week < 1 || c.week > 9999)
        src_.raise("a reference week W of " + t + " in 1-9999 (continuous: " +
                       (t[0] == 'B' ? std::string("BDT") : std::string("GPS")) + " week)",
                   trim(field(line_, 45, 5)));
    TimeSystemCorr& dst = (t == "GAGP" || t == "GPGA") ? hdr_.gagp : t == "GPUT" ? hdr_.gput : t == "BDUT" ? hdr_.bdut : hdr_.bdgp;
    if (!dst.present) dst = c;  // the first of a type (a merged file may repeat it)
}

void NavReader::read_orbits(int n, double* v, int first_col)
{
    for (int l = 0; l < n; ++l) {
        if (!src_.next(line_))
            src_.raise("broadcast orbit line " + std::to_string(l + 1) + " of the record at line " +
                          std::to_string(record_line_),
                      "end of file");
        // The file ends inside this line (no end of line): a non-blank field shorter than its 19 columns was cut
        // there (" 1.234567890123D-04" cut to " 1.2345" would read as 1.2345); a cut at a field's end leaves
        // complete values and blank (optional) ones, and is read.
        if (src_.line_unterminated() && line_.size() > static_cast<std::size_t>(first_col)) {
            const std::size_t in_field = (line_.size() - static_cast<std::size_t>(first_col)) % 19;
            if (in_field > 0 && !is_blank(line_.substr(line_.size() - in_field)))
                src_.raise("a complete last line (the file ends inside a D19.12 number: truncated?)", line_);
        }
        for (int k = 0; k < 4; ++k) {
            const std::string f = field(line_, static_cast<std::size_t>(first_col + 19 * k), 19);
            v[4 * l + k] = is_blank(f) ? kBlank
                                       : parse_double(src_, f,
                                                      "a number (D19.12) in columns " +
                                                          std::to_string(first_col + 1 + 19 * k) + "-" +
                                                          std::to_string(first_col + 19 + 19 * k) +
                                                          " of broadcast orbit line " + std::to_string(l + 1));
        }
    }
}

double NavReader::need(const double* v, int idx, const char* name) const
{
    if (std::isnan(v[idx]))
        src_.raise_at(record_line_ + 1 + idx / 4,
                      std::string(name) + " in broadcast orbit line " + std::to_string(idx / 4 + 1), "blank");
    return v[idx];
}

int NavReader::whole(const double* v, int idx, const char* name, int lo, int hi) const
{
    const double x = need(v, idx, name);
    if (!(x >= lo && x <= hi) || x != std::floor(x))
        src_.raise_at(record_line_ + 1 + idx / 4,
                      std::string(name) + " " + std::to_string(lo) + "-" + std::to_string(hi) + " (a whole number) in broadcast orbit line " +
                          std::to_string(idx / 4 + 1),
                      value_text(x));
    return static_cast<int>(x);
}

KeplerEphemeris NavReader::kepler_record(char sys, int prn, const GpsTime& toc_label, const double* c, const double* o)
{
    const bool gal = sys == 'E';
    KeplerEphemeris e;
    e.system = gal ? GnssSystem::Galileo : GnssSystem::Beidou;
    e.prn = prn;
    // Line 1: IODnav (Galileo, 10 bits) / AODE (BeiDou, 5 bits), Crs, Delta n, M0.
    e.iod = gal ? whole(o, 0, "IODnav", 0, 1023) : whole(o, 0, "AODE", 0, 31);
    e.crs = need(o, 1, "Crs");
    e.delta_n = need(o, 2, "Delta n");
    e.m0 = need(o, 3, "M0");
    e.cuc = need(o, 4, "Cuc");
    e.e = need(o, 5, "e");
    e.cus = need(o, 6, "Cus");
    e.sqrt_a = need(o, 7, "sqrt(A)");
    const double toe = need(o, 8, "Toe");
    if (!(toe >= 0.0 && toe < 604800.0))
        src_.raise_at(record_line_ + 3, std::string("Toe in 0-604800 s of the ") + (gal ? "GAL" : "BDT") + " week", value_text(toe));
    e.toe_s = toe;
    e.cic = need(o, 9, "Cic");
    e.omega0 = need(o, 10, "OMEGA0");
    e.cis = need(o, 11, "Cis");
    e.i0 = need(o, 12, "i0");
    e.crc = need(o, 13, "Crc");
    e.omega = need(o, 14, "omega");
    e.omega_dot = need(o, 15, "OMEGA DOT");
    e.idot = need(o, 16, "IDOT");
    // Line 5: the week of toe. Galileo: the GAL week, continuous and aligned to the GPS week (3.04 A8), so GST week =
    // it - 1024. BeiDou: the BDT week. Either must lie within half a week of the epoch (toc) of the record: a GST
    // week written where the GPS-aligned one belongs is 1024 weeks off and is refused here, not read as 1999.
    const int w = gal ? whole(o, 18, "GAL week", 0, 9999) : whole(o, 18, "BDT week", 0, 9999);
    const int label_week = gal ? w : w + constants::kBdtWeekOffset;
    if (!(std::fabs(gps_diff_s(GpsTime{label_week, toe}, toc_label)) <= 302400.0)) {
        const int near = gal ? toc_label.week : toc_label.week - constants::kBdtWeekOffset;
        src_.raise_at(record_line_ + 5,
                      gal ? "a GAL week (3.04 Table A8: continuous, aligned to the GPS week) near the epoch's week " +
                                std::to_string(near) + " in broadcast orbit line 5"
                          : "a BDT week (3.04 Table A14: weeks from 2006-01-01 BDT) near the epoch's week " +
                                std::to_string(near) + " in broadcast orbit line 5",
                      value_text(o[18]));
    }
    e.week = gal ? w - constants::kGstWeekOffset : w;
    if (e.week < 0)
        src_.raise_at(record_line_ + 5,
                      gal ? "a GAL week of at least 1024 (Galileo system time starts at GPS week 1024)"
                          : "a BDT week of at least 0",
                      value_text(o[18]));
    e.toc_s = gps_diff_s(toc_label, GpsTime{label_week, 0.0});
    e.af0 = c[0];
    e.af1 = c[1];
    e.af2 = c[2];
    if (gal) {
        // Data sources (3.04 A8): bit 0 I/NAV E1-B, 1 F/NAV E5a-I, 2 I/NAV E5b-I, 8 clock for E5a,E1, 9 for E5b,E1.
        const int ds = whole(o, 17, "Galileo data sources", 0, 1023);
        const bool inav = (ds & 5) != 0, fnav = (ds & 2) != 0;
        const bool clk_e5a = (ds & 256) != 0, clk_e5b = (ds & 512) != 0;
        const std::string got = std::to_string(ds);
        if (inav == fnav)
            src_.raise_at(record_line_ + 5,
                          "Galileo data sources of one message: bit 0 or 2 (I/NAV) or bit 1 (F/NAV), not " +
                              std::string(inav ? "both" : "neither") + ", in broadcast orbit line 5",
                          got);
        if (clk_e5a && clk_e5b)
            src_.raise_at(record_line_ + 5, "Galileo data sources with bit 8 (E5a,E1 clock) or bit 9 (E5b,E1 clock), not both",
                          got);
        if ((inav && clk_e5a) || (fnav && clk_e5b))
            src_.raise_at(record_line_ + 5,
                          "Galileo data sources whose clock is the message's: I/NAV with bit 9 (E5b,E1), F/NAV with bit 8 "
                          "(E5a,E1)",
                          got);
        e.nav_type = inav ? kNavGalInav : kNavGalFnav;
        // Line 6: SISA (m; -1: no accuracy prediction), SV health (9 bits), BGD E5a/E1, BGD E5b/E1.
        e.accuracy_m = std::isnan(o[20]) ? -1.0 : o[20];
        const int health = whole(o, 21, "Galileo SV health", 0, 511);
        e.health = inav ? (health & 7) : ((health >> 3) & 7);  // the record's own signal: E1-B or E5a HS / DVS
        e.tgd1_s = inav ? (std::isnan(o[22]) ? 0.0 : o[22]) : need(o, 22, "BGD E5a/E1");
        e.tgd2_s = inav ? need(o, 23, "BGD E5b/E1") : (std::isnan(o[23]) ? 0.0 : o[23]);
        e.iodc = e.iod;
    } else {
        e.nav_type = is_beidou_geo_prn(prn) ? kNavBdsD2 : kNavBdsD1;
        // Line 6: SV accuracy (m), SatH1, TGD1 B1/B3, TGD2 B2/B3. Line 7: transmission time, AODC.
        e.accuracy_m = std::isnan(o[20]) ? 0.0 : o[20];
        e.health = whole(o, 21, "SatH1", 0, 1);
        e.tgd1_s = need(o, 22, "TGD1 B1/B3");
        e.tgd2_s = std::isnan(o[23]) ? 0.0 : o[23];
        e.iodc = std::isnan(o[25]) ? 0 : whole(o, 25, "AODC", 0, 31);
    }
    try {
        validate(e);
    } catch (const GnssInputError& err) {
        src_.raise_at(record_line_, std::string("a ") + (gal ? "Galileo" : "BeiDou") + " ephemeris describing an orbit",
                      err.what());
    }
    return e;
}

NavReader::Kind NavReader::next(GpsEphemeris& gps, GlonassEphemeris& glo, KeplerEphemeris& kep)
{
    const bool v2 = hdr_.version < 3.0;
    for (;;) {
        if (!src_.next(line_)) return Kind::End;
        if (is_blank(line_)) continue;
        record_line_ = src_.line_no();
        char sys = 'G';
        int prn = 0, y = 0, mo = 0, d = 0, h = 0, mi = 0;
        double s = 0.0;
        double c[3];
        int col0 = 0;
        if (v2) {
            // 2.11 Tables A4 / A11: I2,1X,I2.2,4(1X,I2),F5.1,3D19.12.
            sys = hdr_.system;
            prn = parse_int(src_, field(line_, 0, 2), "a satellite number (I2) in columns 1-2 of a record");
            y = full_year(parse_int(src_, field(line_, 3, 2), "a 2-digit year in columns 4-5"));
            mo = parse_int(src_, field(line_, 6, 2), "a month in columns 7-8");
            d = parse_int(src_, field(line_, 9, 2), "a day in columns 10-11");
            h = parse_int(src_, field(line_, 12, 2), "an hour in columns 13-14");
            mi = parse_int(src_, field(line_, 15, 2), "a minute in columns 16-17");
            s = parse_double(src_, field(line_, 17, 5), "seconds (F5.1) in columns 18-22");
            col0 = 22;
        } else {
            // 3.04 Tables A6 / A10: A1,I2.2,1X,I4,5(1X,I2.2),3D19.12.
            const std::string id = field(line_, 0, 3);
            if (id.size() < 3 || id[0] == ' ') src_.raise("a satellite (A1,I2.2) in columns 1-3 of a record", line_);
            sys = id[0];
            const int lines = orbit_lines_v3(sys, hdr_.version);
            if (lines < 0) src_.raise("a satellite system G, R, E, C, J, I or S in column 1 of a record", id);
            if (sys != 'G' && sys != 'R' && sys != 'E' && sys != 'C') {
                for (int l = 0; l < lines; ++l)
                    if (!src_.next(line_))
                        src_.raise("broadcast orbit line " + std::to_string(l + 1) + " of the record at line " +
                                      std::to_string(record_line_),
                                  "end of file");
                ++stats_.other_system_records;
                continue;
            }
            prn = parse_int(src_, id.substr(1), "a satellite number (I2.2) in columns 2-3");
            y = parse_int(src_, field(line_, 4, 4), "a year in columns 5-8");
            mo = parse_int(src_, field(line_, 9, 2), "a month in columns 10-11");
            d = parse_int(src_, field(line_, 12, 2), "a day in columns 13-14");
            h = parse_int(src_, field(line_, 15, 2), "an hour in columns 16-17");
            mi = parse_int(src_, field(line_, 18, 2), "a minute in columns 19-20");
            s = parse_double(src_, field(line_, 21, 2), "seconds in columns 22-23");
            col0 = 23;
        }
        // (GPS time starts 1980-01-06: an earlier date would reach the calendar conversion, whose error has no line.)
        if (y < 1980 || (y == 1980 && mo == 1 && d < 6) || mo < 1 || mo > 12 || d < 1 || d > 31 || h < 0 || h > 23 ||
            mi < 0 || mi > 59 || s < 0.0 || s >= 61.0)
            src_.raise("an epoch date and time", trim(field(line_, 0, col0)));
        for (int k = 0; k < 3; ++k) {
            const std::string f = field(line_, static_cast<std::size_t>(col0 + 19 * k), 19);
            c[k] = parse_double(src_, f, "a clock parameter (D19.12) in columns " + std::to_string(col0 + 1 + 19 * k) +
                                             "-" + std::to_string(col0 + 19 + 19 * k));
        }
        const int ocol = v2 ? 3 : 4;
        if (sys == 'E' || sys == 'C') {
            // 3.04 Tables A8 (Galileo) and A14 (BeiDou): 7 broadcast orbit lines. The epoch is in the system's
            // time, whose calendar labels are GPS's (Galileo) or 14 s behind (BeiDou): gps_from_calendar gives the
            // week / seconds label in the system's own scale (BDT week + 1356 for BeiDou, see kepler_record).
            if (sys == 'E' && (prn < 1 || prn > 36)) src_.raise_at(record_line_, "a Galileo SVID 1-36", std::to_string(prn));
            if (sys == 'C' && (prn < 1 || prn > 63)) src_.raise_at(record_line_, "a BeiDou PRN 1-63", std::to_string(prn));
            double o[28];
            read_orbits(7, o, 4);
            kep = kepler_record(sys, prn, gps_from_calendar(y, mo, d, h, mi, s), c, o);
            if (sys == 'E') {
                ++stats_.galileo;
                return Kind::Galileo;
            }
            ++stats_.beidou;
            return Kind::Beidou;
        }
        if (sys == 'G') {
            if (prn < 1 || prn > 32) src_.raise_at(record_line_, "a GPS PRN 1-32", std::to_string(prn));
            double o[28];
            read_orbits(7, o, ocol);
            GpsEphemeris e;
            e.prn = prn;
            // IODE 0-1023 checked as a double before the cast (a value beyond int is undefined behaviour to cast:
            // found by the rinex_nav fuzzer, tests/fuzz/corpus/rinex_nav/ubsan_iode_*).
            const double iode = need(o, 0, "IODE");
            if (!(iode >= 0.0 && iode <= 1023.0) || iode != std::floor(iode))
                src_.raise_at(record_line_ + 1, "IODE 0-1023", format_d(iode, 1, 6));
            e.iode = static_cast<int>(iode);
            e.crs = need(o, 1, "Crs");
            e.delta_n = need(o, 2, "Delta n");
            e.m0 = need(o, 3, "M0");
            e.cuc = need(o, 4, "Cuc");
            e.e = need(o, 5, "e");
            e.cus = need(o, 6, "Cus");
            e.sqrt_a = need(o, 7, "sqrt(A)");
            e.toe_s = need(o, 8, "Toe");
            e.cic = need(o, 9, "Cic");
            e.omega0 = need(o, 10, "OMEGA0");
            e.cis = need(o, 11, "Cis");
            e.i0 = need(o, 12, "i0");
            e.crc = need(o, 13, "Crc");
            e.omega = need(o, 14, "omega");
            e.omega_dot = need(o, 15, "OMEGA DOT");
            e.idot = need(o, 16, "IDOT");
            const double week = need(o, 18, "GPS week");
            if (week < 0 || week > 9999 || week != std::floor(week))
                src_.raise_at(record_line_ + 5, "a continuous GPS week", format_d(week, 1, 6));
            e.week = static_cast<int>(week);
            e.ura_m = std::isnan(o[20]) ? 0.0 : o[20];
            const double health = need(o, 21, "SV health");
            if (health < 0 || health > 63 || health != std::floor(health))
                src_.raise_at(record_line_ + 6, "SV health 0-63", format_d(health, 1, 6));
            e.health = static_cast<int>(health);
            e.tgd_s = need(o, 22, "TGD");
            const double fit_h = std::isnan(o[25]) ? 0.0 : o[25];
            // Fit interval in hours (2.11 section 6.6); 0, blank or the 0/1 flag some writers put: the 4 h default.
            e.fit_interval_s = fit_h >= 4.0 ? fit_h * 3600.0 : 0.0;
            e.af0 = c[0];
            e.af1 = c[1];
            e.af2 = c[2];
            const GpsTime toc = gps_from_calendar(y, mo, d, h, mi, s);
            e.toc_s = gps_diff_s(toc, GpsTime{e.week, 0.0});
            e.iode &= 0xff;
            try {
                validate(e);
            } catch (const GnssInputError& err) {
                src_.raise_at(record_line_, "a GPS ephemeris describing an orbit", err.what());
            }
            gps = e;
            ++stats_.gps;
            return Kind::Gps;
        }
        // GLONASS: 2.11 Table A11 / 3.04 Table A10.
        if (prn < 1 || prn > 24) src_.raise_at(record_line_, "a GLONASS slot 1-24", std::to_string(prn));
        const int lines = v2 ? 3 : orbit_lines_v3('R', hdr_.version);
        double o[16];
        read_orbits(lines, o, ocol);
        GlonassEphemeris e;
        e.slot = prn;
        e.tau_n_s = -c[0];  // the file holds -TauN
        e.gamma_n = c[1];
        for (int k = 0; k < 3; ++k) {
            e.pos_m[k] = 1e3 * need(o, 4 * k, "position (km)");
            e.vel_m_s[k] = 1e3 * need(o, 4 * k + 1, "velocity (km/s)");
            e.acc_m_s2[k] = 1e3 * need(o, 4 * k + 2, "acceleration (km/s2)");
        }
        const double health = need(o, 3, "health");
        const double ch = need(o, 7, "frequency number");
        if (ch < -7 || ch > 13 || ch != std::floor(ch))
            src_.raise_at(record_line_ + 2, "a frequency number -7..13", format_d(ch, 1, 6));
        if (health < 0 || health > 7 || health != std::floor(health))
            src_.raise_at(record_line_ + 1, "health (Bn) 0-7", format_d(health, 1, 6));
        e.freq_channel = static_cast<int>(ch);
        e.health = static_cast<int>(health);
        const GpsTime tb = gps_from_utc(y, mo, d, h, mi, s);  // epochs of GLONASS records are UTC
        e.week = tb.week;
        e.tb_tow_s = tb.tow_s;
        e.tau_gps_s = hdr_.tau_gps_s;
        try {
            validate(e);
        } catch (const GnssInputError& err) {
            src_.raise_at(record_line_, "a GLONASS ephemeris describing an orbit", err.what());
        }
        glo = e;
        ++stats_.glonass;
        return Kind::Glonass;
    }
}

NavData read_nav_file(const std::string& path)
{
    NavReader r(path);
    NavData d;
    GpsEphemeris g;
    GlonassEphemeris q;
    KeplerEphemeris e;
    for (;;) {
        const NavReader::Kind k = r.next(g, q, e);
        if (k == NavReader::Kind::End) break;
        if (k == NavReader::Kind::Gps) d.gps.push_back(g);
        else if (k == NavReader::Kind::Glonass) d.glonass.push_back(q);
        else if (k == NavReader::Kind::Galileo) d.galileo.push_back(e);
        else d.beidou.push_back(e);
    }
    d.header = r.header();
    d.stats = r.stats();
    return d;
}

}  // namespace sepnav::rinex

// Every malformed-input class of the RINEX readers gives a RinexError "file:line: expected X, got 'Y'" naming the
// right line, never a crash, NaN or a silently wrong value.
#include "../common/cmocka_cpp.hpp"

#include <zlib.h>

#include "rinex/rinex_nav.hpp"
#include "rinex/rinex_obs.hpp"
#include "rinex_test_util.hpp"

using namespace sepnav::rinex;
using rinex_test::H;
using rinex_test::write_file;

namespace {

// Reads the whole file as observations (kind 'o') or navigation ('n') and returns the error message ("" if none).
std::string read_all(const std::string& path, char kind)
{
    try {
        if (kind == 'o') {
            ObsReader r(path);
            ObsEpoch ep;
            while (r.next(ep)) {
            }
        } else {
            read_nav_file(path);
        }
    } catch (const RinexError& e) {
        return e.what();
    }
    return "";
}

// The error of `text` must start with "<path>:<line>: expected" and contain `what`.
void expect_error(const std::string& name, const std::string& text, char kind, int line, const std::string& what)
{
    const std::string p = write_file(name, text);
    const std::string msg = read_all(p, kind);
    const std::string prefix = p + ":" + std::to_string(line) + ": expected ";
    if (msg.rfind(prefix, 0) != 0 || msg.find(what) == std::string::npos) {
        std::fprintf(stderr, "%s: got message '%s'\n  wanted prefix '%s' and '%s'\n", name.c_str(), msg.c_str(),
                     prefix.c_str(), what.c_str());
        fail();
    }
}

std::string obs_header_v3()
{
    return H("     3.04           OBSERVATION DATA    G", "RINEX VERSION / TYPE") +
           H("G    2 C1C S1C", "SYS / # / OBS TYPES") + H("", "END OF HEADER");
}
std::string obs_header_v2()
{
    return H("     2.11           OBSERVATION DATA    G", "RINEX VERSION / TYPE") +
           H("     2    C1    S1", "# / TYPES OF OBSERV") + H("", "END OF HEADER");
}
const char* kEpoch3 = "> 2024 03 10 00 00  0.0000000  0  2\n";
const char* kGood3 = "G05  21000000.123          45.000\n";

std::string nav_v3_header()
{
    return H("     3.04           N: GNSS NAV DATA    G", "RINEX VERSION / TYPE") + H("", "END OF HEADER");
}
std::string gps_record_v3(const std::string& sqrt_a = "5.153600000000E+03", const std::string& m0 = "1.234567890123E+00")
{
    std::string s;
    s += "G05 2024 03 10 02 00 00-1.234567890123E-04-2.273736754432E-12 0.000000000000E+00\n";
    s += "     4.200000000000E+01-3.125000000000E+01 4.500000000000E-09 " + m0 + "\n";
    s += "    -1.600000000000E-06 1.000000000000E-02 8.500000000000E-06 " + sqrt_a + "\n";
    s += "     7.200000000000E+03 1.117587089539E-08-2.000000000000E+00-2.980232238770E-08\n";
    s += "     9.600000000000E-01 2.500000000000E+02 1.500000000000E+00-8.000000000000E-09\n";
    s += "     3.000000000000E-10 1.000000000000E+00 2.305000000000E+03 0.000000000000E+00\n";
    s += "     2.000000000000E+00 0.000000000000E+00-1.024454832077E-08 4.200000000000E+01\n";
    s += "     0.000000000000E+00 4.000000000000E+00\n";
    return s;
}

void test_header_errors(void** state)
{
    (void)state;
    const std::string missing = rinex_test::tmp_path("does-not-exist.rnx");
    const std::string m = read_all(missing, 'o');
    assert_true(m.rfind(missing + ":0: expected a readable file", 0) == 0);
    expect_error("empty.rnx", "", 'o', 0, "a RINEX VERSION / TYPE record");
    expect_error("nolabel.rnx", "hello world\n", 'o', 1, "RINEX VERSION / TYPE record in columns 61-80");
    expect_error("v4.rnx", H("     4.01           OBSERVATION DATA    G", "RINEX VERSION / TYPE"), 'o', 1,
                 "RINEX version 2.00-2.11 or 3.00-3.05, got '4.01'");
    expect_error("navasobs.rnx", nav_v3_header(), 'o', 1, "file type 'O'");
    expect_error("obsasnav.rnx", obs_header_v3(), 'n', 1, "file type 'N'");
    // Compact RINEX is read (test_rinex_hatanaka); a file of the first CRINEX record alone is cut short.
    expect_error("crinex.crx", H("3.0                 COMPACT RINEX FORMAT", "CRINEX VERS   / TYPE"), 'o', 1,
                 "a CRINEX PROG / DATE record, got 'end of file'");
    expect_error("badver.rnx", H("     x.yz           OBSERVATION DATA    G", "RINEX VERSION / TYPE"), 'o', 1,
                 "a format version (F9.2), got '     x.yz'");
    expect_error("badsys.rnx", H("     3.04           OBSERVATION DATA    Q", "RINEX VERSION / TYPE"), 'o', 1,
                 "satellite system");
    expect_error("notypes.rnx", H("     3.04           OBSERVATION DATA    G", "RINEX VERSION / TYPE") +
                                    H("", "END OF HEADER"),
                 'o', 2, "a SYS / # / OBS TYPES record");
    expect_error("noend.rnx", H("     3.04           OBSERVATION DATA    G", "RINEX VERSION / TYPE") +
                                  H("G    2 C1C S1C", "SYS / # / OBS TYPES"),
                 'o', 2, "END OF HEADER, got 'end of file'");
    expect_error("badcount.rnx", H("     2.11           OBSERVATION DATA    G", "RINEX VERSION / TYPE") +
                                     H("     x    C1    S1", "# / TYPES OF OBSERV") + H("", "END OF HEADER"),
                 'o', 2, "a number of observation types");
    expect_error("shorttypes.rnx", H("     2.11           OBSERVATION DATA    G", "RINEX VERSION / TYPE") +
                                       H("     3    C1    S1", "# / TYPES OF OBSERV") + H("", "END OF HEADER"),
                 'o', 2, "an observation type (A2)");
    expect_error("badfirst.rnx", H("     3.04           OBSERVATION DATA    G", "RINEX VERSION / TYPE") +
                                     H("G    2 C1C S1C", "SYS / # / OBS TYPES") +
                                     H("  2024    13    10     0     0    0.0000000     GPS", "TIME OF FIRST OBS") +
                                     H("", "END OF HEADER"),
                 'o', 3, "a calendar date and time");
    expect_error("badtimesys.rnx", H("     3.04           OBSERVATION DATA    G", "RINEX VERSION / TYPE") +
                                       H("G    2 C1C S1C", "SYS / # / OBS TYPES") +
                                       H("  2024     3    10     0     0    0.0000000     XYZ", "TIME OF FIRST OBS") +
                                       H("", "END OF HEADER"),
                 'o', 3, "time system GPS, GLO, GAL or BDT");
    expect_error("badslot.rnx", H("     3.04           OBSERVATION DATA    R", "RINEX VERSION / TYPE") +
                                    H("R    2 C1C S1C", "SYS / # / OBS TYPES") + H("  1 R07 99", "GLONASS SLOT / FRQ #") +
                                    H("", "END OF HEADER"),
                 'o', 3, "a frequency channel in -7..13");
}

void test_obs_record_errors(void** state)
{
    (void)state;
    const std::string h3 = obs_header_v3();  // 3 lines
    expect_error("nogt.rnx", h3 + "G05  21000000.123\n", 'o', 4, "an epoch record starting with '>'");
    expect_error("badflag.rnx", h3 + "> 2024 03 10 00 00  0.0000000  9  1\n" + kGood3, 'o', 4, "an epoch flag 0-6");
    expect_error("badnsat.rnx", h3 + "> 2024 03 10 00 00  0.0000000  0  x\n", 'o', 4, "a number of satellites");
    expect_error("baddate.rnx", h3 + "> 2024 02 10 25 00  0.0000000  0  1\n" + kGood3, 'o', 4,
                 "an epoch date and time");
    expect_error("truncated.rnx", h3 + kEpoch3 + kGood3, 'o', 5, "observation record 2 of 2 of the epoch at line 4, got 'end of file'");
    expect_error("badvalue.rnx", h3 + kEpoch3 + kGood3 + "G06  2100000x.123          45.000\n", 'o', 6,
                 "an observation value (F14.3) of C1C for G06, got '  2100000x.123'");
    expect_error("nanvalue.rnx", h3 + kEpoch3 + kGood3 + "G06           nan          45.000\n", 'o', 6,
                 "an observation value");
    expect_error("badsat.rnx", h3 + kEpoch3 + kGood3 + "Gxx  21000000.123\n", 'o', 6, "a satellite number");
    expect_error("undeclared.rnx", h3 + kEpoch3 + kGood3 + "R06  21000000.123\n", 'o', 6,
                 "a satellite of a system declared in SYS / # / OBS TYPES");
    expect_error("badssi.rnx", h3 + kEpoch3 + kGood3 + "G06  21000000.123 x\n", 'o', 6, "a signal strength indicator");
    expect_error("eventtrunc.rnx", h3 + "> 2024 03 10 00 00  0.0000000  4  2\n" + H("x", "COMMENT"), 'o', 5,
                 "record 2 of 2 of the event at line 4, got 'end of file'");

    const std::string h2 = obs_header_v2();
    // A date before GPS time began (1980-01-01; 2-digit years are 1980-2079, the fuzzer found -4): named at its
    // line, not the calendar conversion's bare error (tests/fuzz/corpus/rinex_obs/epoch_date_before_gps_epoch).
    expect_error("v2before.rnx", h2 + " 80  1  1  0  0  0.0000000  0  1G05\n  21000000.123          45.000\n", 'o', 4,
                 "an epoch date the GPS time scale holds");
    expect_error("v2trunc.rnx", h2 + " 24  3 10  0  0  0.0000000  0  2G05G06\n  21000000.123          45.000\n", 'o',
                 5, "the observation record of G6 (epoch at line 4), got 'end of file'");
    expect_error("v2satlist.rnx", h2 + " 24  3 10  0  0  0.0000000  0 13G01G02G03G04G05G06G07G08G09G10G11G12\n", 'o',
                 4, "a continuation of the satellite list of the epoch at line 4, got 'end of file'");
    expect_error("v2shortlist.rnx", h2 + " 24  3 10  0  0  0.0000000  0  2G05\n", 'o', 4,
                 "satellite 2 of 2 (A1,I2)");
    expect_error("v2badsec.rnx", h2 + " 24  3 10  0  0  0.00000x0  0  1G05\n", 'o', 4, "seconds (F11.7)");

    // Binary garbage and a corrupt gzip stream.
    expect_error("binary.rnx", h3 + std::string("> 2024\0 03", 10) + "\n", 'o', 4, "text, got 'binary data'");
    const std::string gz = rinex_test::tmp_path("corrupt.rnx.gz");
    {
        gzFile f = gzopen(gz.c_str(), "wb");
        const std::string t = h3 + kEpoch3 + kGood3 + kGood3;
        gzwrite(f, t.data(), static_cast<unsigned>(t.size()));
        gzclose(f);
        std::fstream s(gz, std::ios::in | std::ios::out | std::ios::binary);
        s.seekp(30);
        s.write("\xff\xff\xff\xff\xff\xff\xff\xff", 8);
    }
    const std::string m = read_all(gz, 'o');
    assert_true(m.rfind(gz + ":", 0) == 0);
    assert_true(m.find(": expected ") != std::string::npos);
    // A line without end within the limit.
    expect_error("longline.rnx", h3 + std::string(70000, '>') + "\n", 'o', 4, "a line of at most 65536 characters");
}

void test_nav_errors(void** state)
{
    (void)state;
    const std::string h = nav_v3_header();  // 2 lines
    std::string rec = gps_record_v3();
    expect_error("navtrunc.rnx", h + rec.substr(0, rec.find('\n', rec.find('\n', rec.find('\n') + 1) + 1) + 1), 'n',
                 5, "broadcast orbit line 3 of the record at line 3, got 'end of file'");
    expect_error("navbadnum.rnx", h + gps_record_v3("5.153600000000E+0X"), 'n', 5,
                 "a number (D19.12) in columns 62-80 of broadcast orbit line 2");
    expect_error("navorbit.rnx", h + gps_record_v3("1.000000000000E+02"), 'n', 3,
                 "a GPS ephemeris describing an orbit");
    expect_error("navblank.rnx", h + gps_record_v3("5.153600000000E+03", "                   "), 'n', 4,
                 "M0 in broadcast orbit line 1, got 'blank'");
    expect_error("navsys.rnx", h + "X05 2024 03 10 02 00 00-1.234567890123E-04-2.273736754432E-12 0.000000000000E+00\n",
                 'n', 3, "a satellite system G, R, E, C, J, I or S");
    expect_error("navprn.rnx", h + "G45" + rec.substr(3), 'n', 3, "a GPS PRN 1-32");
    expect_error("navdate.rnx", h + "G05 2024 13 10 02 00 00" + rec.substr(23), 'n', 3, "an epoch date and time");
    std::string other = "E11 2024 03 10 02 00 00-1.234567890123E-04-2.273736754432E-12 0.000000000000E+00\n";
    other += "     1.000000000000E+00 1.000000000000E+00 1.000000000000E+00 1.000000000000E+00\n";
    expect_error("navothertrunc.rnx", h + other, 'n', 4, "broadcast orbit line 2 of the record at line 3");
    expect_error("navion.rnx",
                 H("     2.11           N: GPS NAV DATA", "RINEX VERSION / TYPE") +
                     H("    0.1118D-07 -0.7451D-08 -0.5960Q-07  0.1192D-06", "ION ALPHA") + H("", "END OF HEADER"),
                 'n', 2, "a Klobuchar coefficient (D12.4) in columns 27-38");
    expect_error("navtype2.rnx", H("     2.11           H: GEO NAV MSG DATA", "RINEX VERSION / TYPE"), 'n', 1,
                 "file type 'N' (GPS navigation) or 'G' (GLONASS navigation)");
    std::string glo = "R07 2024 03 10 00 15 00-1.234567890123E-05 9.094947017729E-13 8.100000000000E+02\n";
    glo += "     1.234567891200E+04 1.200000000000E+00 9.313225746155E-10 0.000000000000E+00\n";
    glo += "    -1.500000000000E+04-2.000000000000E+00-1.862645149231E-09 2.000000000000E+01\n";
    glo += "     1.600000000000E+04 2.500000000000E+00 0.000000000000E+00 0.000000000000E+00\n";
    expect_error("navglofreq.rnx", h + glo, 'n', 5, "a frequency number -7..13");
}

// Galileo and BeiDou (issue 16): every bad field of their records and of the TIME SYSTEM CORR lines names the line,
// the field and the value.
void test_galileo_beidou_errors(void** state)
{
    (void)state;
    using rinex_test::c01_orbit;
    using rinex_test::e01_orbit;
    using rinex_test::kC01Clock;
    using rinex_test::kE01Clock;
    using rinex_test::kNone;
    using rinex_test::nav_record;
    const std::string h = nav_v3_header();  // 2 lines: the record at 3, its orbit line k at 3 + k
    const std::string e_epoch = "E01 2017 01 01 00 10 00", c_epoch = "C01 2020 05 15 00 00 00";
    const auto gal = [&](int index, double v) {
        std::vector<double> o = e01_orbit();
        o[static_cast<std::size_t>(index)] = v;
        return h + nav_record(e_epoch, kE01Clock, o);
    };
    const auto bds = [&](int index, double v) {
        std::vector<double> o = c01_orbit();
        o[static_cast<std::size_t>(index)] = v;
        return h + nav_record(c_epoch, kC01Clock, o);
    };
    // Both records as published are read.
    assert_int_equal(read_nav_file(write_file("gal_ok.rnx", gal(0, 1.0))).galileo.size(), 1);
    assert_int_equal(read_nav_file(write_file("bds_ok.rnx", bds(0, 1.0))).beidou.size(), 1);

    expect_error("gal_svid.rnx", h + nav_record("E37 2017 01 01 00 10 00", kE01Clock, e01_orbit()), 'n', 3,
                 "a Galileo SVID 1-36, got '37'");
    expect_error("bds_prn.rnx", h + nav_record("C64 2020 05 15 00 00 00", kC01Clock, c01_orbit()), 'n', 3,
                 "a BeiDou PRN 1-63, got '64'");
    expect_error("gal_iod.rnx", gal(0, 1024.0), 'n', 4, "IODnav 0-1023 (a whole number) in broadcast orbit line 1, got '1024'");
    expect_error("gal_iod_frac.rnx", gal(0, 1.5), 'n', 4, "IODnav 0-1023 (a whole number) in broadcast orbit line 1, got '1.5'");
    expect_error("bds_aode.rnx", bds(0, 32.0), 'n', 4, "AODE 0-31 (a whole number) in broadcast orbit line 1, got '32'");
    expect_error("bds_aodc.rnx", bds(25, 40.0), 'n', 10, "AODC 0-31 (a whole number) in broadcast orbit line 7, got '40'");
    expect_error("gal_blank.rnx", gal(5, kNone), 'n', 5, "e in broadcast orbit line 2, got 'blank'");
    expect_error("gal_toe.rnx", gal(8, 604800.0), 'n', 6, "Toe in 0-604800 s of the GAL week, got '604800'");
    // The GST week (GPS week - 1024) where the GPS-aligned GAL week belongs, and a GPS week where the BDT week does.
    expect_error("gal_gst_week.rnx", gal(18, 906.0), 'n', 8,
                 "a GAL week (3.04 Table A8: continuous, aligned to the GPS week) near the epoch's week 1930 in broadcast "
                 "orbit line 5, got '906'");
    expect_error("bds_gps_week.rnx", bds(18, 2105.0), 'n', 8,
                 "a BDT week (3.04 Table A14: weeks from 2006-01-01 BDT) near the epoch's week 749 in broadcast orbit "
                 "line 5, got '2105'");
    expect_error("bds_week_blank.rnx", bds(18, kNone), 'n', 8, "BDT week in broadcast orbit line 5, got 'blank'");
    expect_error("gal_ds_none.rnx", gal(17, 512.0), 'n', 8,
                 "Galileo data sources of one message: bit 0 or 2 (I/NAV) or bit 1 (F/NAV), not neither, in broadcast "
                 "orbit line 5, got '512'");
    expect_error("gal_ds_both.rnx", gal(17, 515.0), 'n', 8, "not both, in broadcast orbit line 5, got '515'");
    expect_error("gal_ds_clocks.rnx", gal(17, 769.0), 'n', 8,
                 "Galileo data sources with bit 8 (E5a,E1 clock) or bit 9 (E5b,E1 clock), not both, got '769'");
    expect_error("gal_ds_clock.rnx", gal(17, 257.0), 'n', 8,
                 "Galileo data sources whose clock is the message's: I/NAV with bit 9 (E5b,E1), F/NAV with bit 8 "
                 "(E5a,E1), got '257'");
    expect_error("gal_ds_frac.rnx", gal(17, 513.5), 'n', 8, "Galileo data sources 0-1023 (a whole number)");
    expect_error("gal_health.rnx", gal(21, 512.0), 'n', 9, "Galileo SV health 0-511 (a whole number) in broadcast orbit line 6, got '512'");
    expect_error("gal_bgd.rnx", gal(23, kNone), 'n', 9, "BGD E5b/E1 in broadcast orbit line 6, got 'blank'");
    expect_error("gal_fnav_bgd.rnx", h + nav_record(e_epoch, kE01Clock, e01_orbit(258.0, 1930.0, 0.0, kNone, 1e-9)), 'n',
                 9, "BGD E5a/E1 in broadcast orbit line 6, got 'blank'");
    expect_error("bds_sath1.rnx", bds(21, 2.0), 'n', 9, "SatH1 0-1 (a whole number) in broadcast orbit line 6, got '2'");
    expect_error("bds_tgd1.rnx", bds(22, kNone), 'n', 9, "TGD1 B1/B3 in broadcast orbit line 6, got 'blank'");
    expect_error("gal_orbit.rnx", gal(7, 100.0), 'n', 3,
                 "a Galileo ephemeris describing an orbit, got 'Galileo ephemeris PRN 1: field 'sqrt_a' value 100");
    expect_error("bds_orbit.rnx", bds(5, 0.5), 'n', 3, "a BeiDou ephemeris describing an orbit, got 'BeiDou ephemeris PRN 1: field 'e'");
    {
        std::string r = gal(0, 1.0);
        r.replace(r.find("5.440626512527E+03"), 18, "5.440626512527E+0X");
        expect_error("gal_num.rnx", r, 'n', 5, "a number (D19.12) in columns 62-80 of broadcast orbit line 2, got ' 5.440626512527E+0X'");
        const std::string cut = gal(0, 1.0).substr(0, gal(0, 1.0).rfind("     1.264"));
        expect_error("gal_trunc.rnx", cut, 'n', 9, "broadcast orbit line 7 of the record at line 3, got 'end of file'");
    }
    // TIME SYSTEM CORR (3.04 Table A5).
    const auto corr = [](const std::string& line) {
        return H("     3.04           N: GNSS NAV DATA    M", "RINEX VERSION / TYPE") + H(line, "TIME SYSTEM CORR") +
               H("", "END OF HEADER");
    };
    expect_error("tsc_a0.rnx", corr("GAGP  3.62992965x2E-08-7.701946323E-16 172800 2305"), 'n', 2,
                 "a0 (D17.10) of GAGP in columns 6-22, got ' 3.62992965x2E-08'");
    expect_error("tsc_a1.rnx", corr("BDUT  3.6299296502E-08-7.7019463Q3E-16 172800  949"), 'n', 2,
                 "a1 (D16.9) of BDUT in columns 23-38, got '-7.7019463Q3E-16'");
    expect_error("tsc_big.rnx", corr("GAGP  3.6299296502E-02-7.701946323E-16 172800 2305"), 'n', 2,
                 "|a0| of GAGP at most 1 ms, got '3.6299296502E-02'");
    expect_error("tsc_rate.rnx", corr("GPUT  3.6299296502E-09-7.701946323E-06 172800 2305"), 'n', 2,
                 "|a1| of GPUT at most 1e-9 s/s, got '-7.701946323E-06'");
    expect_error("tsc_t.rnx", corr("GAGP  3.6299296502E-08-7.701946323E-16 604800 2305"), 'n', 2,
                 "a reference time T of GAGP in 0-604799 s of the week, got '604800'");
    expect_error("tsc_tx.rnx", corr("GAGP  3.6299296502E-08-7.701946323E-16 17280x 2305"), 'n', 2,
                 "a reference time T (I7, seconds of the week) of GAGP in columns 39-45, got ' 17280x'");
    expect_error("tsc_w.rnx", corr("GAGP  3.6299296502E-08-7.701946323E-16 172800    0"), 'n', 2,
                 "a reference week W of GAGP in 1-9999 (continuous: GPS week), got '0'");
    expect_error("tsc_wb.rnx", corr("BDGP  3.6299296502E-08-7.701946323E-16 172800"), 'n', 2,
                 "a reference week W (I5) of BDGP in columns 46-50, got '     '");
    expect_error("tsc_wbd.rnx", corr("BDUT  3.6299296502E-08-7.701946323E-16 172800    0"), 'n', 2,
                 "(continuous: BDT week), got '0'");

    // Observations of Galileo and BeiDou: their values and their systems' declarations are checked as GPS's.
    const std::string ho = H("     3.04           OBSERVATION DATA    M", "RINEX VERSION / TYPE") +
                           H("E    2 C1C S1C", "SYS / # / OBS TYPES") + H("", "END OF HEADER");
    expect_error("obs_e.rnx", ho + kEpoch3 + "E11  23000000.789          45.000\nE12  2300000x.789\n", 'o', 6,
                 "an observation value (F14.3) of C1C for E12, got '  2300000x.789'");
    expect_error("obs_c.rnx", ho + kEpoch3 + "E11  23000000.789          45.000\nC19  24000000.500\n", 'o', 6,
                 "a satellite of a system declared in SYS / # / OBS TYPES, got 'C19'");
}

// Issue 17 item 7: what `replay` refuses, the reader (and so `rinex-check`) refuses; a file cut inside its last
// line is not read as a shorter value; binary bytes never reach a message raw.
void test_epochs_back_in_time_cut_last_lines_and_binary_bytes(void** state)
{
    (void)state;
    const std::string h3 = obs_header_v3();  // 3 lines
    // A year back (a concatenation of two files), and the same epoch twice.
    expect_error("yearback.rnx", h3 + kEpoch3 + kGood3 + kGood3 + "> 2023 03 10 00 00 30.0000000  0  1\n" + kGood3, 'o',
                 7, "an epoch later than the previous one (GPS time), got '2023-03-10 00:00:30.0000000 after "
                    "2024-03-10 00:00:00.0000000'");
    expect_error("sameepoch.rnx", h3 + kEpoch3 + kGood3 + kGood3 + kEpoch3 + kGood3 + kGood3, 'o', 7,
                 "an epoch later than the previous one");
    const std::string h2 = obs_header_v2();
    expect_error("v2back.rnx", h2 + " 24  3 10  0  1  0.0000000  0  1G05\n  21000000.123          45.000\n" +
                                   " 24  3 10  0  0 30.0000000  0  1G05\n  21000000.123          45.000\n",
                 'o', 6, "an epoch later than the previous one");

    // The last line cut inside a value (no end of line): refused, not read as 2100000 m.
    expect_error("cutvalue3.rnx", h3 + kEpoch3 + kGood3 + "G06  2100000", 'o', 6,
                 "a complete last line (the file ends inside an observation value: truncated?), got 'G06  2100000'");
    expect_error("cutvalue2.rnx", h2 + " 24  3 10  0  0  0.0000000  0  1G05\n  2196292", 'o', 5, "a complete last line");
    expect_error("cutssi2.rnx", h2 + " 24  3 10  0  0  0.0000000  0  1G05\n  21962924.531 7      45.", 'o', 5,
                 "a complete last line");
    // Cut where a field ends, or complete without the final end of line: read, every value intact.
    for (const std::string& tail : {std::string("G06  21000000.123"), std::string("G06  21000000.123          45.000")}) {
        const std::string p = write_file("cutfield3.rnx", h3 + kEpoch3 + kGood3 + tail);
        ObsReader r(p);
        ObsEpoch ep;
        assert_true(r.next(ep));
        assert_int_equal(ep.sats.size(), 2);
        assert_true(ep.sats[1].has_pseudorange && ep.sats[1].pseudorange_m == 21000000.123);
        assert_false(r.next(ep));
    }
    // Navigation: the last orbit line cut inside a D19.12 number.
    const std::string nh = nav_v3_header();
    std::string rec = gps_record_v3();
    rec.pop_back();  // complete, only the final end of line missing: read
    {
        const NavData d = read_nav_file(write_file("navnoeol.rnx", nh + rec));
        assert_int_equal(d.gps.size(), 1);
    }
    expect_error("navcut.rnx", nh + rec.substr(0, rec.size() - 30), 'n', 10,
                 "a complete last line (the file ends inside a D19.12 number: truncated?)");

    // Binary bytes in a field are written as \xNN in the message.
    const std::string p = write_file("bytes.rnx", h3 + kEpoch3 + kGood3 + "G06  2100\x01\x7f\xfe\x80.123\n");
    const std::string m = read_all(p, 'o');
    assert_true(m.find("'  2100\\x01\\x7f\\xfe\\x80.123'") != std::string::npos);
    for (const char c : m) assert_true(static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7f);
}

}  // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_header_errors),
        cmocka_unit_test(test_obs_record_errors),
        cmocka_unit_test(test_nav_errors),
        cmocka_unit_test(test_galileo_beidou_errors),
        cmocka_unit_test(test_epochs_back_in_time_cut_last_lines_and_binary_bytes),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}

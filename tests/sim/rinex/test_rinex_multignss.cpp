// Galileo and BeiDou in RINEX 3 (issue 16): the navigation records (3.04 Tables A8 and A14) and TIME SYSTEM CORR
// lines (Table A5) read from hand-made files with known answers (two records as published: a Galileo E01 of
// 2017-01-01 and a BeiDou C01 of 2020-05-15), the E1 / B1I observation codes (3.02's C1I too), the writers' output
// read back to the last digit RINEX carries, and a simulated four-system station replayed through the fsw: every
// epoch fixed within millimetres of the station without noise (each system alone too, and metres off without the
// header's time offsets), within the usual statistics with noise and atmosphere.
#include "../common/cmocka_cpp.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "gnss/constellation_beidou_nominal.hpp"
#include "gnss/constellation_galileo_nominal.hpp"
#include "gnss/constellation_gps_nominal.hpp"
#include "gnss/ephemeris_store.hpp"
#include "io/physics_keys.hpp"
#include "rinex/pos_reader.hpp"
#include "rinex/replay.hpp"
#include "rinex/rinex_writer.hpp"
#include "rinex/station_sim.hpp"
#include "rinex_test_util.hpp"
#include "sil/sil_config.hpp"
#include "sil/trial_world.hpp"

using namespace sepnav;
using namespace sepnav::rinex;
using rinex_test::H;
using rinex_test::write_file;

namespace {

using rinex_test::c01_orbit;
using rinex_test::e01_orbit;
using rinex_test::kC01Clock;
using rinex_test::kE01Clock;
using rinex_test::kNone;
using rinex_test::nav_record;

std::string nav_header(const std::string& version, const std::string& corr_lines)
{
    return H("     " + version + "           N: GNSS NAV DATA    M: MIXED", "RINEX VERSION / TYPE") + corr_lines +
           H("    18", "LEAP SECONDS") + H("", "END OF HEADER");
}

void test_galileo_and_beidou_records(void** state)
{
    (void)state;
    std::string s = nav_header("3.04", "");
    s += nav_record("E01 2017 01 01 00 10 00", kE01Clock, e01_orbit());
    // The same data set from F/NAV (E5a-I, clock E5a,E1), health E5a DVS (bit 3), no BGD E5b/E1.
    s += nav_record("E01 2017 01 01 00 10 00", kE01Clock, e01_orbit(258.0, 1930.0, 8.0, -6.286427378654e-09, kNone));
    s += nav_record("C01 2020 05 15 00 00 00", kC01Clock, c01_orbit());
    s += nav_record("C19 2020 05 15 00 00 00", kC01Clock, c01_orbit(749.0, 1.0, 31.0));
    s += nav_record("J01 2020 05 15 00 00 00", kC01Clock, c01_orbit());  // QZSS: skipped
    const NavData d = read_nav_file(write_file("nav_gal_bds.rnx", s));
    assert_int_equal(d.galileo.size(), 2);
    assert_int_equal(d.beidou.size(), 2);
    assert_int_equal(d.stats.galileo, 2);
    assert_int_equal(d.stats.beidou, 2);
    assert_int_equal(d.stats.other_system_records, 1);

    const KeplerEphemeris& e = d.galileo[0];
    assert_int_equal(static_cast<int>(e.system), static_cast<int>(GnssSystem::Galileo));
    assert_int_equal(e.prn, 1);
    assert_int_equal(e.nav_type, kNavGalInav);
    assert_int_equal(e.week, 1930 - 1024);  // the GST week of the contract
    SEPNAV_ASSERT_NEAR(e.toe_s, 600.0, 0.0);
    SEPNAV_ASSERT_NEAR(e.toc_s, 600.0, 0.0);
    assert_true(e.af0 == kE01Clock[0] && e.af1 == kE01Clock[1] && e.af2 == 0.0);
    const std::vector<double> o = e01_orbit();
    assert_int_equal(e.iod, 1);
    assert_int_equal(e.iodc, 1);
    assert_true(e.crs == o[1] && e.delta_n == o[2] && e.m0 == o[3] && e.cuc == o[4] && e.e == o[5] && e.cus == o[6]);
    assert_true(e.sqrt_a == o[7] && e.cic == o[9] && e.omega0 == o[10] && e.cis == o[11] && e.i0 == o[12]);
    assert_true(e.crc == o[13] && e.omega == o[14] && e.omega_dot == o[15] && e.idot == o[16]);
    assert_true(e.accuracy_m == 3.12 && e.health == 0);
    assert_true(e.tgd1_s == o[22] && e.tgd2_s == o[23]);  // BGD(E1,E5a), BGD(E1,E5b)
    // toe in GPS time: 2017-01-01 00:10:00 (GPS week 1930), the orbit a Galileo one.
    const GpsTime toe = from_system_time(GnssSystem::Galileo, e.week, e.toe_s);
    assert_int_equal(toe.week, 1930);
    const double r = kepler_ephemeris_state(e, toe).pos_m.norm();
    assert_true(std::fabs(r - 29.6e6) < 0.1e6);
    const KeplerEphemeris& f = d.galileo[1];
    assert_int_equal(f.nav_type, kNavGalFnav);
    assert_int_equal(f.health, 1);  // E5a DVS, the F/NAV record's own signal
    assert_true(f.tgd1_s == o[22] && f.tgd2_s == 0.0);

    const KeplerEphemeris& c = d.beidou[0];
    const std::vector<double> q = c01_orbit();
    assert_int_equal(static_cast<int>(c.system), static_cast<int>(GnssSystem::Beidou));
    assert_int_equal(c.prn, 1);
    assert_int_equal(c.nav_type, kNavBdsD2);  // GEO
    assert_int_equal(c.week, 749);
    SEPNAV_ASSERT_NEAR(c.toe_s, 432000.0, 0.0);
    SEPNAV_ASSERT_NEAR(c.toc_s, 432000.0, 0.0);  // the epoch is BDT, not GPS time
    assert_int_equal(c.iod, 1);
    assert_int_equal(c.iodc, 0);
    assert_true(c.af0 == kC01Clock[0] && c.af1 == kC01Clock[1] && c.sqrt_a == q[7] && c.i0 == q[12]);
    assert_true(c.omega0 == q[10] && c.omega == q[14] && c.m0 == q[3] && c.e == q[5] && c.idot == q[16]);
    assert_true(c.accuracy_m == 2.0 && c.health == 0 && c.tgd1_s == -5.5e-9 && c.tgd2_s == -1.0e-8);
    const GpsTime ctoe = from_system_time(GnssSystem::Beidou, c.week, c.toe_s);
    assert_int_equal(ctoe.week, 2105);
    SEPNAV_ASSERT_NEAR(ctoe.tow_s, 432014.0, 0.0);  // BDT = GPST - 14 s
    // A geostationary orbit (the GEO algorithm, chosen by PRN): 42164 km over the equator (the broadcast frame's
    // i0 of 4.6 deg is the -5 deg tilt's), at the longitude the elements give, Omega0 - omega_e toe + omega + M0 =
    // 144.6 deg E (C01 since 2019 is BeiDou-2 G8 at 144.5 deg E).
    const Eigen::Vector3d p = kepler_ephemeris_state(c, ctoe).pos_m;
    assert_true(std::fabs(p.norm() - 42164e3) < 50e3);
    std::fprintf(stderr, "C01 at toe: %.1f km, latitude %.3f deg, longitude %.3f deg\n", p.norm() / 1e3,
                 std::asin(p.z() / p.norm()) * 180.0 / M_PI, std::atan2(p.y(), p.x()) * 180.0 / M_PI);
    assert_true(std::fabs(std::asin(p.z() / p.norm())) * 180.0 / M_PI < 2.0);
    SEPNAV_ASSERT_NEAR(std::atan2(p.y(), p.x()) * 180.0 / M_PI, 144.6, 0.2);
    const KeplerEphemeris& m = d.beidou[1];
    assert_int_equal(m.prn, 19);
    assert_int_equal(m.nav_type, kNavBdsD1);
    assert_int_equal(m.health, 1);
    assert_int_equal(m.iod, 31);
}

void test_time_system_corrections(void** state)
{
    (void)state;
    const std::string gagp = H("GAGP  3.6299296502E-08-7.701946323E-16 172800 2305", "TIME SYSTEM CORR");
    const std::string gput = H("GPUT  2.0000000000E-09 1.000000000E-15  61440 2305", "TIME SYSTEM CORR");
    const std::string bdut = H("BDUT  5.0000000000E-09-2.000000000E-15  86386  949", "TIME SYSTEM CORR");
    const std::string bdgp = H("BDGP -4.0000000000E-09 3.000000000E-15   3600  949", "TIME SYSTEM CORR");
    const std::string glgp = H("GLGP -1.8626451492E-09 0.000000000E+00      0    0", "TIME SYSTEM CORR");
    {
        const NavData d = read_nav_file(write_file("tsc1.rnx", nav_header("3.04", glgp + gagp + gput + bdut)));
        assert_true(d.header.has_tau_gps);
        assert_int_equal(d.header.time_offsets.size(), 2);
        const SystemTimeOffset& g = d.header.time_offsets[0];
        assert_int_equal(static_cast<int>(g.system), static_cast<int>(GnssSystem::Galileo));
        assert_true(g.a0_s == 3.6299296502e-08 && g.a1 == -7.701946323e-16);  // A0G, A1G: GST - GPST
        assert_int_equal(g.t_ref.week, 2305);                                 // the GPS-aligned week
        SEPNAV_ASSERT_NEAR(g.t_ref.tow_s, 172800.0, 0.0);
        // BeiDou from BDUT - GPUT at BDUT's reference time (BDT week 949, 86386 s: GPS 2305, 86400 s).
        const SystemTimeOffset& b = d.header.time_offsets[1];
        assert_int_equal(static_cast<int>(b.system), static_cast<int>(GnssSystem::Beidou));
        assert_string_equal(d.header.beidou_offset_source.c_str(), "BDUT-GPUT");
        assert_int_equal(b.t_ref.week, 2305);
        SEPNAV_ASSERT_NEAR(b.t_ref.tow_s, 86400.0, 0.0);
        SEPNAV_ASSERT_NEAR(b.a0_s, 5e-9 - (2e-9 + 1e-15 * (86400.0 - 61440.0)), 1e-22);
        SEPNAV_ASSERT_NEAR(b.a1, -3e-15, 1e-28);
    }
    {
        // A BDGP line (not in RINEX 3.04; GNSSTk's name) is taken over BDUT - GPUT; BDUT alone gives nothing.
        const NavData d = read_nav_file(write_file("tsc2.rnx", nav_header("3.04", gput + bdut + bdgp)));
        assert_int_equal(d.header.time_offsets.size(), 1);
        assert_string_equal(d.header.beidou_offset_source.c_str(), "BDGP");
        const SystemTimeOffset& b = d.header.time_offsets[0];
        assert_true(b.a0_s == -4e-9 && b.a1 == 3e-15);
        SEPNAV_ASSERT_NEAR(gps_diff_s(b.t_ref, from_system_time(GnssSystem::Beidou, 949, 3600.0)), 0.0, 0.0);
        const NavData u = read_nav_file(write_file("tsc3.rnx", nav_header("3.04", bdut)));
        assert_int_equal(u.header.time_offsets.size(), 0);
        // A BDUT whose W is the GPS week (2305 read as BDT week 2305 lies 1356 weeks after GPUT's) is read as GPS
        // week and seconds, as DLR's merged files write it (tests/data/rinex-brdm-2023073).
        const std::string bdut_gps_week = H("BDUT  5.0000000000E-09-2.000000000E-15  86386 2305", "TIME SYSTEM CORR");
        const NavData w = read_nav_file(write_file("tsc5.rnx", nav_header("3.04", gput + bdut_gps_week)));
        assert_int_equal(w.header.time_offsets.size(), 1);
        assert_true(w.header.beidou_offset_source.find("read as GPS week and seconds") != std::string::npos);
        SEPNAV_ASSERT_NEAR(gps_diff_s(w.header.time_offsets[0].t_ref, GpsTime{2305, 86386.0}), 0.0, 0.0);
        SEPNAV_ASSERT_NEAR(w.header.time_offsets[0].a0_s, 5e-9 - (2e-9 + 1e-15 * (86386.0 - 61440.0)), 1e-22);
        // Neither reading near GPUT (GPS week 2400 is 95 weeks later): no offset, and why.
        const std::string bdut_far = H("BDUT  5.0000000000E-09-2.000000000E-15  86386 2400", "TIME SYSTEM CORR");
        const NavData f = read_nav_file(write_file("tsc6.rnx", nav_header("3.04", gput + bdut_far)));
        assert_int_equal(f.header.time_offsets.size(), 0);
        assert_true(f.header.beidou_offset_source.rfind("none (BDUT and GPUT reference times", 0) == 0);
    }
    {
        // RINEX 3.00 / 3.01 named the Galileo entry GPGA (GPS to GAL), with the same A0G, A1G.
        const std::string gpga = H("GPGA  3.6299296502E-08-7.701946323E-16 172800 2305", "TIME SYSTEM CORR");
        const NavData d = read_nav_file(write_file("tsc4.rnx", nav_header("3.01", gpga)));
        assert_int_equal(d.header.time_offsets.size(), 1);
        assert_true(d.header.time_offsets[0].a0_s == 3.6299296502e-08);
    }
}

std::string obs_value(double v)
{
    char b[32];
    std::snprintf(b, sizeof b, "%14.3f  ", v);
    return std::isnan(v) ? std::string(16, ' ') : std::string(b);
}

void test_galileo_and_beidou_observations(void** state)
{
    (void)state;
    std::string s;
    s += H("     3.04           OBSERVATION DATA    M", "RINEX VERSION / TYPE");
    s += H("G    2 C1C S1C", "SYS / # / OBS TYPES");
    s += H("E    5 C1C L1C D1C S1C C1X", "SYS / # / OBS TYPES");
    s += H("C    4 C2I L2I D2I S2I", "SYS / # / OBS TYPES");
    s += H("J    1 C1C", "SYS / # / OBS TYPES");
    s += H("  2024     3    10     0     0    0.0000000     GPS", "TIME OF FIRST OBS");
    s += H("", "END OF HEADER");
    s += "> 2024 03 10 00 00  0.0000000  0  4\n";
    s += "G05" + obs_value(21000000.123) + obs_value(45.25) + "\n";
    s += "E11" + obs_value(23000000.789) + obs_value(120000000.123) + obs_value(-1234.567) + obs_value(44.5) +
         obs_value(23000001.0) + "\n";
    s += "C19" + obs_value(24000000.5) + obs_value(kNone) + obs_value(-2345.678) + obs_value(40.0) + "\n";
    s += "J01" + obs_value(25000000.0) + "\n";
    ObsReader r(write_file("obs_gal_bds.rnx", s));
    ObsEpoch ep;
    assert_true(r.next(ep));
    assert_int_equal(ep.sats.size(), 3);
    const SatObservation& e = ep.sats[1];
    assert_int_equal(e.system, 'E');
    assert_int_equal(e.prn, 11);
    SEPNAV_ASSERT_NEAR(e.pseudorange_m, 23000000.789, 1e-9);  // C1C, not C1X
    SEPNAV_ASSERT_NEAR(e.doppler_hz, -1234.567, 1e-9);
    SEPNAV_ASSERT_NEAR(e.cn0_dbhz, 44.5, 1e-12);
    const SatObservation& c = ep.sats[2];
    assert_int_equal(c.system, 'C');
    assert_int_equal(c.prn, 19);
    SEPNAV_ASSERT_NEAR(c.pseudorange_m, 24000000.5, 1e-9);
    SEPNAV_ASSERT_NEAR(c.doppler_hz, -2345.678, 1e-9);
    SEPNAV_ASSERT_NEAR(c.cn0_dbhz, 40.0, 1e-12);
    assert_int_equal(r.stats().satellites_other_systems, 1);  // J01
    assert_int_equal(r.stats().skipped_types.at("E:L1C"), 1);
    assert_int_equal(r.stats().skipped_types.at("E:C1X"), 1);

    // BeiDou B1I by version: 3.02 wrote it C1I (preferred there), 3.03+ C2I (preferred; a lone C1I still read).
    const auto bds_pr = [](const std::string& version, const std::string& types, const std::string& values) {
        std::string t = H("     " + version + "           OBSERVATION DATA    C", "RINEX VERSION / TYPE");
        t += H(types, "SYS / # / OBS TYPES") + H("", "END OF HEADER");
        t += "> 2024 03 10 00 00  0.0000000  0  1\nC06" + values + "\n";
        ObsReader rr(write_file("bds_" + version + ".rnx", t));
        ObsEpoch x;
        assert_true(rr.next(x));
        assert_int_equal(x.sats.size(), 1);
        SEPNAV_ASSERT_NEAR(x.time.tow_s, 14.0, 0.0);  // a BeiDou file's epochs are BDT (no TIME OF FIRST OBS)
        return x.sats[0].pseudorange_m;
    };
    const std::string two = obs_value(21000000.0) + obs_value(22000000.0);
    SEPNAV_ASSERT_NEAR(bds_pr("3.02", "C    2 C2I C1I", two), 22000000.0, 0.0);
    SEPNAV_ASSERT_NEAR(bds_pr("3.04", "C    2 C2I C1I", two), 21000000.0, 0.0);
    SEPNAV_ASSERT_NEAR(bds_pr("3.03", "C    1 C1I", obs_value(23000000.0)), 23000000.0, 0.0);
    SEPNAV_ASSERT_NEAR(bds_pr("3.05", "C    2 C1P C2I", two), 22000000.0, 0.0);  // C1P is B1C, not B1I

    // The writer: a mixed file of the four systems (a QZSS satellite left out), read back to F14.3.
    ObsWriterHeader hw;
    hw.galileo = hw.beidou = true;
    hw.first_obs = GpsTime{2305, 0.0};
    hw.glonass_channels = {{7, 1}};
    const std::string p = rinex_test::tmp_path("obs_four_MO.rnx");
    std::vector<SatObservation> v;
    for (const char sys : {'G', 'R', 'E', 'C', 'J'}) {
        SatObservation o;
        o.system = sys;
        o.prn = sys == 'R' ? 7 : 19;
        o.has_pseudorange = o.has_doppler = o.has_cn0 = true;
        o.pseudorange_m = 2.1e7 + 1234.5678 * (1 + static_cast<int>(v.size()));
        o.doppler_hz = -1500.25 + 100.0 * static_cast<double>(v.size());
        o.cn0_dbhz = 40.125 + static_cast<double>(v.size());
        v.push_back(o);
    }
    {
        ObsWriter w(p, hw);
        w.write_epoch(hw.first_obs, v);
        w.write_epoch(gps_add_s(hw.first_obs, 30.0), v);
        w.close();
    }
    ObsReader back(p);
    assert_int_equal(back.header().system, 'M');
    assert_string_equal(back.header().obs_types.at('C').at(0).c_str(), "C2I");
    int epochs = 0;
    while (back.next(ep)) {
        ++epochs;
        assert_int_equal(ep.sats.size(), 4);
        for (std::size_t k = 0; k < 4; ++k) {
            assert_int_equal(ep.sats[k].system, v[k].system);
            assert_int_equal(ep.sats[k].prn, v[k].prn);
            SEPNAV_ASSERT_NEAR(ep.sats[k].pseudorange_m, v[k].pseudorange_m, 5.0001e-4);
            SEPNAV_ASSERT_NEAR(ep.sats[k].doppler_hz, v[k].doppler_hz, 5.0001e-4);
            SEPNAV_ASSERT_NEAR(ep.sats[k].cn0_dbhz, v[k].cn0_dbhz, 5.0001e-4);
        }
    }
    assert_int_equal(epochs, 2);
    assert_int_equal(back.stats().values_skipped, 0);
}

// Nominal Galileo and BeiDou constellations with drawn clocks, a day of their ephemerides, and the two offsets.
struct KeplerDay {
    Constellation gal, bds;
    std::unique_ptr<EphemerisStore> store;
    std::vector<SystemTimeOffset> offsets;
};

std::unique_ptr<KeplerDay> kepler_day()
{
    auto k = std::make_unique<KeplerDay>();
    const GpsTime t0{2305, 172800.0};
    k->gal = make_galileo_nominal();
    draw_satellite_clocks(k->gal, 31, {}, &t0);
    k->bds = make_beidou_nominal();
    draw_satellite_clocks(k->bds, 32, {}, &t0);
    // Reference times off the whole second, as a SIL trial's (its start carries a random epoch offset).
    k->offsets = {draw_system_time_offset(GnssSystem::Galileo, gps_add_s(t0, 0.37), 33),
                  draw_system_time_offset(GnssSystem::Beidou, gps_add_s(t0, 12.625), 34)};
    const StoreConstellations c{nullptr, nullptr, &k->gal, &k->bds};
    k->store = std::make_unique<EphemerisStore>(c, k->offsets, t0, gps_add_s(t0, 86400.0));
    return k;
}

// 13 significant digits (D19.12); zero stays zero.
void near_rel(double a, double b, const char* what, int prn)
{
    if (!(std::fabs(a - b) <= 1e-12 * std::fabs(b))) {
        std::fprintf(stderr, "%s of %d: %.17g vs %.17g\n", what, prn, a, b);
        fail();
    }
}

void compare(const KeplerEphemeris& a, const KeplerEphemeris& b)
{
    assert_int_equal(static_cast<int>(a.system), static_cast<int>(b.system));
    assert_int_equal(a.prn, b.prn);
    assert_int_equal(a.nav_type, b.nav_type);
    assert_int_equal(a.week, b.week);
    assert_int_equal(a.iod, b.iod);
    assert_int_equal(a.iodc, b.iodc);
    assert_int_equal(a.health, b.health);
    assert_true(a.toe_s == b.toe_s && a.toc_s == b.toc_s);
    const double* x[] = {&a.sqrt_a, &a.e,   &a.i0,  &a.omega0, &a.omega, &a.m0,  &a.delta_n, &a.idot,
                         &a.omega_dot, &a.cuc, &a.cus, &a.cic, &a.cis, &a.crc, &a.crs, &a.af0,
                         &a.af1,    &a.af2, &a.tgd1_s, &a.tgd2_s, &a.accuracy_m};
    const double* y[] = {&b.sqrt_a, &b.e,   &b.i0,  &b.omega0, &b.omega, &b.m0,  &b.delta_n, &b.idot,
                         &b.omega_dot, &b.cuc, &b.cus, &b.cic, &b.cis, &b.crc, &b.crs, &b.af0,
                         &b.af1,    &b.af2, &b.tgd1_s, &b.tgd2_s, &b.accuracy_m};
    const char* names[] = {"sqrt_a", "e",   "i0",  "omega0", "omega", "m0",  "delta_n", "idot", "omega_dot", "cuc",
                           "cus",    "cic", "cis", "crc",    "crs",   "af0", "af1",     "af2",  "tgd1",      "tgd2",
                           "accuracy"};
    for (std::size_t k = 0; k < sizeof x / sizeof x[0]; ++k) near_rel(*x[k], *y[k], names[k], b.prn);
}

// The SIL's constellations from a RINEX navigation file (gps_source / galileo_source / beidou_source = rinex): a
// file written from the nominal GPS, Galileo and BeiDou-3 constellations gives, in a trial, the same satellites at
// the same places as the nominal trial (to the centimetre: RINEX's 12 digits), and the same satellites reported.
void test_sil_constellations_from_a_navigation_file(void** state)
{
    (void)state;
    SilConfig nominal;
    parse_systems("all", nominal);
    nominal.duration_s = 120.0;
    const GpsTime t0{nominal.start_week, nominal.start_tow_s};
    Constellation gps = make_gps_constellation(nominal), gal = make_galileo_constellation(nominal),
                  bds = make_beidou_constellation(nominal);
    for (Constellation* c : {&gps, &gal, &bds}) draw_satellite_clocks(*c, 41, {}, &t0);
    const StoreConstellations cons{&gps, nullptr, &gal, &bds};
    // Around the start: the picked records are the ones nearest it, whichever toe grid each system has.
    const EphemerisStore store(cons, {}, gps_add_s(t0, -7200.0), gps_add_s(t0, 7200.0));
    const std::string p = rinex_test::tmp_path("sil_constellations_MN.rnx");
    {
        NavHeader h;
        h.leap_seconds = 18;
        NavWriter w(p, h);
        for (const auto& [prn, v] : store.gps())
            for (const GpsEphemeris& e : v) w.write(e);
        for (const auto* m : {&store.galileo(), &store.beidou()})
            for (const auto& [prn, v] : *m)
                for (const KeplerEphemeris& e : v) w.write(e);
        w.close();
    }
    SilConfig files = nominal;
    files.gps_source = files.galileo_source = files.beidou_source = "rinex";
    files.gps_file = files.galileo_file = files.beidou_file = p;
    assert_int_equal(make_galileo_constellation(files).sats.size(), gal.sats.size());
    assert_int_equal(make_beidou_constellation(files).sats.size(), bds.sats.size());
    // beidou_orbits chooses a file's groups too.
    SilConfig meo_only = files;
    meo_only.beidou_orbits = "meo";
    assert_int_equal(make_beidou_constellation(meo_only).sats.size(), 24);

    const TrialConfig physics = io::trial_config_from(io::default_scenario(sil_schema()));
    TrialWorld a(physics, nominal, 7, 3), b(physics, files, 7, 3);
    double worst = 0.0;
    long same_sets = 0, epochs = 0, truths = 0;
    for (int64_t k = 0; k < a.num_epochs(); k += 10) {
        const WorldEpoch wa = a.epoch(k), wb = b.epoch(k);
        assert_int_equal(wa.gnss.truth.size(), wb.gnss.truth.size());
        for (size_t i = 0; i < wa.gnss.truth.size(); ++i) {
            const SatelliteTruth &x = wa.gnss.truth[i], &y = wb.gnss.truth[i];
            assert_int_equal(static_cast<int>(x.system), static_cast<int>(y.system));
            assert_int_equal(x.id, y.id);
            if (x.system == GnssSystem::Glonass || !x.ephemeris_valid) continue;
            worst = std::max(worst, (x.sat_pos_m - y.sat_pos_m).norm());
            ++truths;
        }
        auto ids = [](const GnssEpoch& g) {
            std::vector<std::pair<int, int>> v;
            for (const GnssObservation& o : g.obs) v.emplace_back(static_cast<int>(o.system), o.id);
            return v;
        };
        same_sets += ids(wa.gnss) == ids(wb.gnss) ? 1 : 0;
        ++epochs;
    }
    std::fprintf(stderr, "file vs nominal constellations: %ld satellite states, worst %.3g m; same reported set in "
                         "%ld of %ld epochs\n", truths, worst, same_sets, epochs);
    assert_true(truths > 30 * epochs);
    assert_true(worst < 0.02);
    assert_int_equal(same_sets, epochs);
    // A real file (tests/data/rinex-brdm-2023073): its two GPS, two Galileo and two BeiDou GEO satellites, the
    // records nearest a start on 2023-03-14 01:00 GPS.
    SilConfig real = files;
    real.gps_file = real.galileo_file = real.beidou_file =
        std::string(SEPNAV_TEST_DATA_DIR) + "/rinex-brdm-2023073/BRDM00DLR_S_20230730000_01D_MN.rnx";
    real.start_week = 2253;
    real.start_tow_s = 176400.0;
    assert_int_equal(make_gps_constellation(real).sats.size(), 2);
    assert_int_equal(make_galileo_constellation(real).sats.size(), 2);
    const Constellation real_bds = make_beidou_constellation(real);
    assert_int_equal(real_bds.sats.size(), 2);
    for (const SatelliteRecord& s : real_bds.sats) assert_int_equal(s.orbit_type, kOrbitGeo);
    assert_true(gps_diff_s(real_bds.sats[0].orbit.t_ref, GpsTime{2253, 176414.0}) == 0.0);  // C01 toe nearest
    // Its header writes BDUT's reference time as GPS week 2253, 14 s (BDT 0 s): BDT - GPST = BDUT - GPUT there,
    // -0.931 ns - (2.794 ns + 1.6875e-14 (14 - 503808 s)) = +4.777 ns.
    const NavData rd = read_nav_file(real.gps_file);
    assert_true(rd.header.beidou_offset_source.find("GPS week") != std::string::npos);
    bool bds_offset = false;
    for (const SystemTimeOffset& o : rd.header.time_offsets)
        if (o.system == GnssSystem::Beidou) {
            bds_offset = true;
            assert_true(gps_diff_s(o.t_ref, GpsTime{2253, 14.0}) == 0.0);
            assert_true(std::fabs(o.a0_s - (-9.3132257462e-10 - (2.7939677238e-09 + 1.687538997e-14 * (14.0 - 503808.0)))) <
                        1e-18);
        }
    assert_true(bds_offset);
    // The SIL's configuration check reads the files as the trials will, and names the key for a bad one.
    SilConfig stale = files;
    stale.start_week += 3;
    bool threw = false;
    try {
        (void)make_galileo_constellation(stale);
    } catch (const GnssInputError& e) {
        threw = std::string(e.what()).find("days from the trial start") != std::string::npos;
    }
    assert_true(threw);
}

void test_writer_read_back(void** state)
{
    (void)state;
    auto day = kepler_day();
    NavHeader h;
    h.time_offsets = day->offsets;
    h.leap_seconds = 18;
    std::vector<KeplerEphemeris> written;
    for (const auto* m : {&day->store->galileo(), &day->store->beidou()})
        for (const auto& [prn, v] : *m)
            for (const KeplerEphemeris& e : v) written.push_back(e);
    // Variants the simulator does not make: F/NAV with an unhealthy E5a, an unhealthy BeiDou MEO, AODE / AODC set.
    KeplerEphemeris fnav = written.front();
    fnav.nav_type = kNavGalFnav;
    fnav.health = 5;
    fnav.tgd1_s = -3.25e-9;
    written.push_back(fnav);
    KeplerEphemeris sick = written.back();
    for (const KeplerEphemeris& e : written)
        if (e.system == GnssSystem::Beidou && e.nav_type == kNavBdsD1) sick = e;
    sick.health = 1;
    sick.iod = 17;
    sick.iodc = 9;
    written.push_back(sick);
    const std::string p = rinex_test::tmp_path("kepler_roundtrip_MN.rnx");
    {
        NavWriter w(p, h);
        for (const KeplerEphemeris& e : written) w.write(e);
        KeplerEphemeris bad = written.front();
        bad.health = 8;  // beyond the HS / DVS bits
        bool threw = false;
        try {
            w.write(bad);
        } catch (const RinexError& err) {
            threw = std::string(err.what()).find("expected a health of 0-7") != std::string::npos;
        }
        assert_true(threw);
        w.close();
    }
    const NavData d = read_nav_file(p);
    std::size_t ng = 0, nb = 0;
    for (const KeplerEphemeris& e : written) ++(e.system == GnssSystem::Galileo ? ng : nb);
    assert_int_equal(d.galileo.size(), ng);
    assert_int_equal(d.beidou.size(), nb);
    assert_true(ng > 24 * 12 && nb > 30 * 12);
    std::size_t ig = 0, ib = 0, geo = 0;
    double worst_m = 0.0, worst_clock_s = 0.0;
    for (const KeplerEphemeris& b : written) {
        const KeplerEphemeris& a = b.system == GnssSystem::Galileo ? d.galileo[ig++] : d.beidou[ib++];
        compare(a, b);
        geo += a.nav_type == kNavBdsD2 ? 1 : 0;
        const GpsTime t = gps_add_s(from_system_time(b.system, b.week, b.toe_s), 3600.0);
        const KeplerSatState sa = kepler_ephemeris_state(a, t), sb = kepler_ephemeris_state(b, t);
        worst_m = std::max(worst_m, (sa.pos_m - sb.pos_m).norm());
        worst_clock_s = std::max(worst_clock_s, std::fabs(kepler_single_frequency_clock_s(a, sa) -
                                                          kepler_single_frequency_clock_s(b, sb)));
    }
    std::fprintf(stderr, "%zu Galileo + %zu BeiDou records (%zu GEO): positions within %.3g m, clocks %.3g s\n", ng, nb,
                 geo, worst_m, worst_clock_s);
    assert_true(geo > 0);
    assert_true(worst_m < 1e-4);
    assert_true(worst_clock_s < 1e-15);
    // The offsets: re-referenced to a whole second (I6), a0 to D17.10 and a1 to D16.9: the same at any time of the
    // day to 1e-18 s.
    assert_int_equal(d.header.time_offsets.size(), 2);
    assert_string_equal(d.header.beidou_offset_source.c_str(), "BDUT-GPUT");
    for (std::size_t k = 0; k < 2; ++k) {
        const SystemTimeOffset &a = d.header.time_offsets[k], &b = day->offsets[k];
        assert_int_equal(static_cast<int>(a.system), static_cast<int>(b.system));
        assert_true(std::fabs(gps_diff_s(a.t_ref, b.t_ref)) < 1.0);
        for (double dt : {0.0, 3600.0, 43200.0, 86400.0}) {
            const GpsTime t = gps_add_s(b.t_ref, dt);
            SEPNAV_ASSERT_NEAR(a.at(t), b.at(t), 1e-18);
        }
    }
}

// ---- replay of a simulated four-system station ----------------------------------------------------------------

struct StationFiles {
    std::string obs, nav;
    Eigen::Vector3d ecef;
    StationSimResult res;
};

StationFiles station(const std::string& name, bool noise, int epochs, BeidouSignal beidou = BeidouSignal::B1I)
{
    StationSimConfig c;
    c.gps = c.glonass = c.galileo = c.beidou = true;
    c.beidou_signal = beidou;
    c.noise = c.ionosphere = c.troposphere = noise;
    c.epochs = epochs;
    c.interval_s = 30.0;
    c.seed = 7;
    StationFiles f;
    f.obs = rinex_test::tmp_path(name + "_MO.rnx");
    f.nav = rinex_test::tmp_path(name + "_MN.rnx");
    c.obs_path = f.obs;
    c.nav_path = f.nav;
    f.res = write_station_rinex(c);
    f.ecef = f.res.ecef_m;
    return f;
}

ReplayOptions options(const StationFiles& f, bool atmosphere)
{
    ReplayOptions o;
    o.obs_path = f.obs;
    o.nav_paths = {f.nav};
    o.reference = ReferenceTrajectory::fixed(f.ecef);
    fsw_nav_config_default(&o.fsw);
    apply_ground_options(o.fsw, read_nav_files(o.nav_paths).header, 30.0, true);
    if (!atmosphere) {
        o.fsw.lsq.iono_enable = 0;
        o.fsw.lsq.tropo_enable = 0;
    }
    return o;
}

// The messages of some systems only (mask bit k: system k), and the fsw configured for the same systems.
void only(ReplayOptions& o, int mask)
{
    o.use_gps = (mask & 2) != 0;
    o.use_glonass = (mask & 4) != 0;
    o.use_galileo = (mask & 8) != 0;
    o.use_beidou = (mask & 16) != 0;
    o.fsw.use_gps = o.use_gps;
    o.fsw.use_glonass = o.use_glonass;
    o.fsw.use_galileo = o.use_galileo;
    o.fsw.use_beidou = o.use_beidou;
}

// The navigation file without some TIME SYSTEM CORR lines (those whose type is in `drop`).
std::string without_corr(const std::string& nav, const std::string& name, const std::vector<std::string>& drop)
{
    std::ifstream in(nav);
    std::string text, line;
    while (std::getline(in, line)) {
        bool keep = true;
        for (const std::string& t : drop) keep = keep && !(line.rfind(t, 0) == 0 && line.find("TIME SYSTEM CORR") != std::string::npos);
        if (keep) text += line + "\n";
    }
    return write_file(name, text);
}

// BeiDou B1C through RINEX: station-rinex writes C1P / D1P / S1P (3.04 Table 9), replay --beidou-signal b1c reads
// them as SIGNAL_B1C and fixes BeiDou alone to the millimetre (its Doppler on 1575.42 MHz); asked for B1I, the
// same file has no BeiDou observation to give.
void test_beidou_b1c_station_through_rinex(void** state)
{
    (void)state;
    const int n = 60;
    const StationFiles f = station("st4_b1c", false, n, BeidouSignal::B1C);
    {
        std::ifstream in(f.obs);
        std::string line;
        bool declared = false;
        while (std::getline(in, line) && line.find("END OF HEADER") == std::string::npos)
            declared = declared || line.rfind("C    3 C1P D1P S1P", 0) == 0;
        assert_true(declared);
    }
    ReplayOptions b1c = options(f, false);
    only(b1c, 16);
    b1c.beidou_signal = BeidouSignal::B1C;
    std::vector<ReplayEpoch> v;
    const ReplaySummary r = run_replay(b1c, [&](const ReplayEpoch& e) { v.push_back(e); });
    long used = 0;
    for (const ReplayEpoch& e : v) used += e.used_per_system[4];
    std::fprintf(stderr, "BeiDou B1C alone: %ld fixes, RMS 3-D %.4f m, max %.4f m; %ld satellite uses\n", r.fixes,
                 r.errors.rms_3d_m, r.errors.max_3d_m, used);
    assert_int_equal(r.fixes, n);
    assert_true(used >= 4 * n);
    assert_true(r.errors.max_3d_m < 5e-3);
    ReplayOptions b1i = options(f, false);
    only(b1i, 16);
    const ReplaySummary none = run_replay(b1i, [](const ReplayEpoch&) {});
    assert_int_equal(none.fixes, 0);
}

void test_four_system_station_noise_free(void** state)
{
    (void)state;
    const int n = 120;
    const StationFiles f = station("st4_clean", false, n);
    for (int sys = 1; sys <= 4; ++sys) assert_true(f.res.observations_per_system[sys] > 5 * n);
    std::vector<ReplayEpoch> eps;
    ReplayOptions o = options(f, false);
    const ReplaySummary s = run_replay(o, [&](const ReplayEpoch& e) { eps.push_back(e); });
    assert_int_equal(s.epochs, n);
    assert_int_equal(s.fixes, n);
    assert_int_equal(s.time_offsets_published, 2);
    assert_true(s.galileo_ephemerides > 0 && s.beidou_ephemerides > 0);
    long used[5] = {0, 0, 0, 0, 0};
    for (const ReplayEpoch& e : eps)
        for (int k = 1; k <= 4; ++k) used[k] += e.used_per_system[k];
    std::fprintf(stderr, "four systems, no noise: %ld fixes, RMS 3-D %.4f m, max %.4f m; satellites used G %ld R %ld E "
                         "%ld C %ld\n",
                 s.fixes, s.errors.rms_3d_m, s.errors.max_3d_m, used[1], used[2], used[3], used[4]);
    // The fsw takes the 12 strongest satellites (FSW_MAX_FIX_SATS): here GPS and Galileo ones (Galileo E1's
    // higher C/N0), so the Galileo ephemerides, offset and observations are in every fix; GLONASS and BeiDou are
    // held on their own below.
    assert_true(used[3] >= n && used[1] > 0);
    // The files' 1 mm pseudorange resolution is all that is left.
    assert_true(s.errors.max_3d_m < 3e-3);
    std::fprintf(stderr, "  offsets from GPS time: Galileo %.3f ns, BeiDou %.3f ns\n", f.res.time_offsets[0].a0_s * 1e9,
                 f.res.time_offsets[1].a0_s * 1e9);
    // Each system alone, and GPS with each other system, from the same files (BeiDou with its GEO and IGSO
    // satellites): with GPS beside it a system's offset from GPS time matters, and its satellites are in the fixes.
    const char* names[] = {"", "GPS", "GLONASS", "Galileo", "BeiDou"};
    for (const int mask : {2, 4, 8, 16, 2 | 4, 2 | 8, 2 | 16}) {
        ReplayOptions sub = options(f, false);
        only(sub, mask);
        std::vector<ReplayEpoch> v;
        const ReplaySummary r = run_replay(sub, [&](const ReplayEpoch& e) { v.push_back(e); });
        long u[5] = {0, 0, 0, 0, 0};
        for (const ReplayEpoch& e : v)
            for (int k = 1; k <= 4; ++k) u[k] += e.used_per_system[k];
        std::string label;
        for (int k = 1; k <= 4; ++k)
            if (mask & (1 << k)) label += std::string(label.empty() ? "" : " + ") + names[k];
        std::fprintf(stderr, "  %s: %ld fixes, RMS 3-D %.4f m, max %.4f m; used G %ld R %ld E %ld C %ld\n", label.c_str(),
                     r.fixes, r.errors.rms_3d_m, r.errors.max_3d_m, u[1], u[2], u[3], u[4]);
        for (int k = 1; k <= 4; ++k) {
            if (mask & (1 << k)) assert_true(u[k] >= n);  // every system asked for is in the fixes
            else assert_int_equal(u[k], 0);
        }
        assert_int_equal(r.fixes, n);
        assert_true(r.errors.max_3d_m < 5e-3);
    }
    // Without the header's offsets from GPS time the Galileo and BeiDou satellites are their offsets (tens of ns
    // at most, metres) off in clock against GPS's: the fixes move by metres.
    ReplayOptions bare = options(f, false);
    bare.nav_paths = {without_corr(f.nav, "st4_no_offsets_MN.rnx", {"GAGP", "GPUT", "BDUT"})};
    const ReplaySummary b = run_replay(bare);
    ReplayOptions bare_c = options(f, false);
    only(bare_c, 2 | 16);
    bare_c.nav_paths = {without_corr(f.nav, "st4_no_bds_offset_MN.rnx", {"BDUT"})};
    const ReplaySummary bc = run_replay(bare_c);
    std::fprintf(stderr, "  without the time offsets: %ld fixes, RMS 3-D %.3f m (%ld offsets published); GPS + BeiDou "
                         "without BDUT: RMS 3-D %.3f m (%ld)\n",
                 b.fixes, b.errors.rms_3d_m, b.time_offsets_published, bc.errors.rms_3d_m, bc.time_offsets_published);
    assert_int_equal(b.time_offsets_published, 0);
    assert_int_equal(bc.time_offsets_published, 0);
    // A GAGP referenced ten weeks away (a wrong week) is left out, not carried by its rate over the span.
    std::ifstream in(f.nav);
    std::string text, line;
    while (std::getline(in, line)) {
        if (line.rfind("GAGP", 0) == 0) line.replace(46, 4, std::to_string(std::stoi(line.substr(46, 4)) + 10));
        text += line + "\n";
    }
    ReplayOptions far = options(f, false);
    far.nav_paths = {write_file("st4_far_gagp_MN.rnx", text)};
    const ReplaySummary fs = run_replay(far);
    assert_int_equal(fs.time_offsets_stale, 1);
    assert_int_equal(fs.time_offsets_published, 1);
    assert_true(b.errors.rms_3d_m > 0.5);
    assert_true(bc.errors.rms_3d_m > 100.0 * s.errors.rms_3d_m);
}

// An independent reader of the writer's files: RTKLIB's rnx2rtkp (Debian's rtklib, 2.4.3; not installed by `make
// setup`, so the test is skipped without it) fixes the noise-free four-system station from them, per system and
// together (its own ephemeris code, GAL week, BDT epochs and GEO rotation; it estimates the inter-system clock
// offsets itself), to the files' 1 mm resolution.
void test_rtklib_reads_the_written_files(void** state)
{
    (void)state;
    if (std::system("command -v rnx2rtkp > /dev/null 2>&1") != 0) {
        std::fprintf(stderr, "rnx2rtkp not installed: skipped\n");
        skip();
    }
    const int n = 60;
    const StationFiles f = station("st4_rtklib", false, n);
    const char* names[] = {"GPS + GLONASS + Galileo + BeiDou", "Galileo", "BeiDou"};
    const int navsys[] = {1 + 4 + 8 + 32, 8, 32};  // RTKLIB's pos1-navsys bits: GPS 1, GLO 4, GAL 8, CMP 32
    for (int k = 0; k < 3; ++k) {
        const std::string conf = write_file("rtklib.conf", "pos1-posmode =single\npos1-elmask =10\npos1-ionoopt =off\n"
                                                           "pos1-tropopt =off\npos1-navsys =" +
                                                               std::to_string(navsys[k]) +
                                                               "\nout-solformat =xyz\nout-outhead =on\n");
        const std::string pos = rinex_test::tmp_path("st4_rtklib_" + std::to_string(k) + ".pos");
        const std::string cmd = "rnx2rtkp -k " + conf + " -o " + pos + " " + f.obs + " " + f.nav + " > /dev/null 2>&1";
        assert_int_equal(std::system(cmd.c_str()), 0);
        const SolutionFile sol = read_solution_file(pos);
        double worst = 0.0, sum = 0.0;
        for (const SolutionRecord& r : sol.records) {
            const double d = (r.pos_m - f.ecef).norm();
            worst = std::max(worst, d);
            sum += d * d;
        }
        std::fprintf(stderr, "RTKLIB on the written files, %s: %ld fixes, RMS 3-D %.4f m, max %.4f m\n", names[k],
                     sol.fixes(), std::sqrt(sum / static_cast<double>(std::max<std::size_t>(sol.records.size(), 1))),
                     worst);
        assert_int_equal(sol.fixes(), n);
        assert_true(worst < 5e-3);
    }
}

void test_four_system_station_with_noise(void** state)
{
    (void)state;
    const int n = 200;
    const StationFiles f = station("st4_noise", true, n);
    std::vector<ReplayEpoch> eps;
    const ReplaySummary s = run_replay(options(f, true), [&](const ReplayEpoch& e) { eps.push_back(e); });
    double pdop = 0.0;
    for (const ReplayEpoch& e : eps)
        if (e.fix) pdop += e.pdop / n;
    std::fprintf(stderr, "four systems with noise and atmosphere: %ld fixes, RMS E %.3f N %.3f U %.3f 3-D %.3f m, p95 "
                         "3-D %.3f m, mean U %.3f m, PDOP %.2f\n",
                 s.fixes, s.errors.rms_e_m, s.errors.rms_n_m, s.errors.rms_u_m, s.errors.rms_3d_m, s.errors.p95_3d_m,
                 s.errors.mean_u_m, pdop);
    assert_int_equal(s.fixes, n);
    // The bounds of the GPS + GLONASS station (test_rinex_replay): 1-2 m code noise, 3-D error ~ sigma * PDOP.
    assert_true(s.errors.rms_3d_m < 2.0 * pdop);
    assert_true(s.errors.p95_3d_m < 4.0 * pdop);
    assert_true(std::fabs(s.errors.mean_e_m) < 0.5 && std::fabs(s.errors.mean_n_m) < 0.5 &&
                std::fabs(s.errors.mean_u_m) < 1.0);
    // The Ceres reference with its own Galileo / BeiDou propagators and the published offsets agrees.
    ReplayOptions c = options(f, true);
    c.reference_every = 10;
    const ReplaySummary r = run_replay(c);
    std::fprintf(stderr, "  Ceres reference: %ld of %ld, RMS 3-D %.3f m\n", r.ceres_fixes, r.ceres_epochs,
                 r.ceres_errors.rms_3d_m);
    assert_int_equal(r.ceres_fixes, r.ceres_epochs);
    assert_true(r.ceres_errors.rms_3d_m < 4.0);
}

}  // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_galileo_and_beidou_records),
        cmocka_unit_test(test_time_system_corrections),
        cmocka_unit_test(test_galileo_and_beidou_observations),
        cmocka_unit_test(test_writer_read_back),
        cmocka_unit_test(test_sil_constellations_from_a_navigation_file),
        cmocka_unit_test(test_beidou_b1c_station_through_rinex),
        cmocka_unit_test(test_four_system_station_noise_free),
        cmocka_unit_test(test_four_system_station_with_noise),
        cmocka_unit_test(test_rtklib_reads_the_written_files),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}

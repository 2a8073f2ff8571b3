// Constellations from broadcast ephemerides and from Galileo XML almanacs: every nominal satellite (GPS, Galileo,
// BeiDou MEO / IGSO / GEO, and an inclined eccentric GEO) survives ephemeris -> satellite -> ephemeris with its
// positions to the micrometre; a GEO record's dropped drift and harmonics stay within their bound; the pick of
// the nearest toe (I/NAV before F/NAV) and its age limit; the XML almanac's values against the ICD's user
// algorithm on the raw semicircles, the week resolved from 2 bits, and every malformed file named by line and field.
#include "environment/constants.hpp"
#include "gnss/almanac_galileo_xml.hpp"
#include "gnss/constellation_beidou_nominal.hpp"
#include "gnss/constellation_from_ephemeris.hpp"
#include "gnss/constellation_galileo_nominal.hpp"
#include "gnss/ephemeris_gps.hpp"
#include "gnss/ephemeris_kepler.hpp"
#include "gnss_test_util.hpp"  // last: cmocka.h

using namespace sepnav;
using namespace sepnav::constants;
using gnss_test::assert_near;
using gnss_test::expect_input_error;

namespace {

const GpsTime kToe{2366, 7200.0 * 40};
const GpsTime kWeekStart{2367, 0.0};  // BDT 1010 / 604786: the BDT week turns 14 s later

// The satellite's orbit against the ephemeris it was read from, over +-2 h of toe.
template <class Eph, class State>
double worst_position_gap(const KeplerOrbit& a, const Eph& e, const GpsTime& around, State state)
{
    double worst = 0.0;
    for (double dt = -7200.0; dt <= 7200.0; dt += 900.0) {
        const GpsTime t = gps_add_s(around, dt);
        worst = std::max(worst, (kepler_state_ecef(a, t).r_m - state(e, t).pos_m).norm());
    }
    return worst;
}

SatelliteRecord inclined_eccentric_geo()
{
    SatelliteRecord s;
    s.system = GnssSystem::Beidou;
    s.id = 3;
    s.orbit_type = kOrbitGeo;
    KeplerOrbit& o = s.orbit;
    o.t_ref = kToe;
    o.sqrt_a = std::sqrt(beidou_geosynchronous_semi_major_axis_m());
    o.e = 3e-4;
    o.i_ref = 1.7 * kDegToRad;
    o.node_lon_ref = 71.0 * kDegToRad;
    o.argp = 40.0 * kDegToRad;
    o.m_ref = 1.2;
    o.gm = kBdsGm;
    o.earth_rate = kBdsEarthRate;
    s.clock_af0_s = 2e-5;
    s.clock_af1 = 1e-12;
    s.tgd_s = -3e-9;
    return s;
}

void test_round_trip_keeps_every_nominal_satellite(void**)
{
    Constellation gal = make_galileo_nominal({});
    Constellation bds = make_beidou_nominal({});
    bds.sats.push_back(inclined_eccentric_geo());
    draw_satellite_clocks(gal, 5, {}, &kToe);
    double worst = 0.0;
    int n = 0;
    for (const Constellation* c : {&gal, &bds})
        for (const GpsTime& toe : {kToe, kWeekStart})
            for (const SatelliteRecord& s : c->sats) {
                const KeplerEphemeris e = make_kepler_ephemeris(s, toe);
                const SatelliteRecord back = satellite_from_ephemeris(e);
                assert_int_equal(back.id, s.id);
                assert_int_equal(back.orbit_type, s.orbit_type);
                worst = std::max(worst, worst_position_gap(back.orbit, e, toe, kepler_ephemeris_state));
                // The clock at toe and the group delay the E1 / B1I user applies.
                const double dt = gps_diff_s(toe, s.orbit.t_ref);
                assert_near(back.clock_af0_s, s.clock_af0_s + s.clock_af1 * dt, 1e-18, "af0 at toe (s)");
                assert_near(back.tgd_s, s.tgd_s, 0.0, "group delay (s)");
                // And the ephemeris made again from the satellite is the one read.
                const KeplerEphemeris again = make_kepler_ephemeris(back, toe);
                assert_near((kepler_ephemeris_state(again, toe).pos_m - kepler_ephemeris_state(e, toe).pos_m).norm(),
                            0.0, 1e-6, "ephemeris again (m)");
                ++n;
            }
    assert_int_equal(n, 2 * (24 + 31));
    assert_near(worst, 0.0, 1e-6, "satellite from its ephemeris vs the ephemeris, +-2 h (m)");

    Constellation gps = load_gps_nominal(gnss_test::data_path("gps-nominal-24-slots.csv"));
    draw_satellite_clocks(gps, 6, {}, &kToe);
    worst = 0.0;
    for (const SatelliteRecord& s : gps.sats) {
        const GpsEphemeris e = make_gps_ephemeris(s, kToe);
        const SatelliteRecord back = satellite_from_ephemeris(e);
        worst = std::max(worst, worst_position_gap(back.orbit, e, kToe, gps_ephemeris_state));
        assert_near(back.tgd_s, s.tgd_s, 0.0, "GPS T_GD (s)");
    }
    assert_near(worst, 0.0, 1e-6, "GPS satellite from its ephemeris (m)");
}

void test_geo_record_drift_and_harmonics_are_dropped_within_their_bound(void**)
{
    // A GEO record as a real D2 message carries it: the tilted frame drifting (Omega_dot, IDOT) and harmonics of
    // a few hundred metres. The mean orbit drops them: within the bound over +-1 h of toe.
    KeplerEphemeris e = make_kepler_ephemeris(inclined_eccentric_geo(), kToe);
    e.omega_dot = -3e-9;
    e.idot = 2e-10;
    e.crs = 150.0;
    e.crc = -200.0;
    e.cuc = 8e-6;
    e.cis = 3e-6;
    const SatelliteRecord s = satellite_from_ephemeris(e);
    assert_true(s.orbit.node_dot == 0.0 && s.orbit.idot == 0.0);
    double worst = 0.0;
    for (double dt = -3600.0; dt <= 3600.0; dt += 600.0) {
        const GpsTime t = gps_add_s(kToe, dt);
        worst = std::max(worst, (kepler_state_ecef(s.orbit, t).r_m - kepler_ephemeris_state(e, t).pos_m).norm());
    }
    // |dr| <= 250 m, |du| r <= 8.5e-6 * 42,164 km = 360 m, |di| r <= 3.2e-6 r = 135 m, drift 3.6e3 s * 3e-9 r.
    assert_true(worst > 50.0);
    assert_true(worst < 1000.0);
}

void test_pick_takes_the_nearest_toe_and_refuses_stale_files(void**)
{
    const Constellation gal = make_galileo_nominal({});
    std::vector<KeplerEphemeris> ephs;
    for (double h : {0.0, 2.0, 4.0}) ephs.push_back(make_kepler_ephemeris(gal.sats[0], gps_add_s(kToe, h * 3600)));
    KeplerEphemeris fnav = ephs[1];
    fnav.nav_type = kNavGalFnav;
    fnav.tgd1_s = 7e-9;
    ephs.insert(ephs.begin(), fnav);  // F/NAV first in the file, same toe as an I/NAV record
    ephs.push_back(make_kepler_ephemeris(gal.sats[1], kToe));
    const Constellation c =
        constellation_from_ephemerides(ephs, GnssSystem::Galileo, gps_add_s(kToe, 2.4 * 3600), "nav.rnx");
    assert_int_equal(static_cast<int>(c.sats.size()), 2);
    assert_int_equal(c.sats[0].id, gal.sats[0].id);
    assert_near(gps_diff_s(c.sats[0].orbit.t_ref, kToe), 7200.0, 0.0, "picked toe (s from the first)");
    assert_near(c.sats[0].tgd_s, ephs[2].tgd2_s, 0.0, "I/NAV preferred: BGD(E1,E5b)");
    // F/NAV alone: its BGD(E1,E5a).
    assert_near(satellite_from_ephemeris(fnav).tgd_s, 7e-9, 0.0, "F/NAV: BGD(E1,E5a)");
    expect_input_error([&] { constellation_from_ephemerides(ephs, GnssSystem::Beidou, kToe, "nav.rnx"); },
                       {"nav.rnx", "no BeiDou ephemeris"});
    expect_input_error(
        [&] { constellation_from_ephemerides(ephs, GnssSystem::Galileo, gps_add_s(kToe, 9 * 86400.0), "nav.rnx"); },
        {"nav.rnx", "Galileo PRN", "days from the trial start", "start_week"});
    KeplerEphemeris bad = ephs[1];
    bad.sqrt_a = 100.0;
    expect_input_error([&] { satellite_from_ephemeris(bad); }, {"sqrt_a", "100"});
}

// Two satellites in the GSC layout (values chosen here, in the ICD's units), with a comment and attributes.
const char* kXml = R"(<?xml version="1.0" encoding="UTF-8"?>
<signalData>
  <header><GAL-header><issueDate>2025-05-10T00:00:00.0Z</issueDate></GAL-header></header>
  <body>
    <Almanacs>
      <!-- <svAlmanac><SVID>99</SVID></svAlmanac> is only a comment -->
      <svAlmanac>
        <SVID>11</SVID>
        <almanac>
          <aSqRoot>0.01171875</aSqRoot>
          <ecc>0.000244140625</ecc>
          <deltai>0.0048828125</deltai>
          <omega0>0.25</omega0>
          <omegaDot>-1.7462298274040222E-9</omegaDot>
          <w>-0.5</w>
          <m0>0.75</m0>
          <af0>1.0E-4</af0>
          <af1>-2.0E-12</af1>
          <iod>5</iod>
          <t0a>345600</t0a>
          <wna>2</wna>
        </almanac>
        <svINAVSignalStatus><statusE1B>0</statusE1B><statusE5b>0</statusE5b></svINAVSignalStatus>
      </svAlmanac>
      <svAlmanac id="x">
        <SVID>12</SVID>
        <almanac><aSqRoot>-0.0078125</aSqRoot><ecc>0.0001</ecc><deltai>-0.001</deltai><omega0>-0.5</omega0>
          <omegaDot>-1.8E-9</omegaDot><w>0.1</w><m0>-0.9</m0><af0>0</af0><af1>0</af1><iod>5</iod>
          <t0a>345600</t0a><wna>2</wna></almanac>
        <svINAVSignalStatus><statusE1B>2</statusE1B></svINAVSignalStatus>
      </svAlmanac>
    </Almanacs>
  </body>
</signalData>
)";

void test_galileo_xml_almanac_follows_the_icd(void**)
{
    const std::vector<GalileoAlmanacEntry> es = parse_galileo_almanac_xml(kXml, "alm.xml");
    assert_int_equal(static_cast<int>(es.size()), 2);
    assert_int_equal(es[0].svid, 11);
    assert_int_equal(es[0].source_line, 7);
    assert_int_equal(es[1].health_e1b, 2);
    // GST week 1345 = GPS 2369; wna 2 nearest a start in GPS week 2371 (GST 1347, 1347 mod 4 = 3): GST 1346.
    const GpsTime near{2371, 100.0};
    const Constellation c = galileo_almanac_to_constellation(es, near, "alm.xml");
    assert_int_equal(static_cast<int>(c.sats.size()), 2);
    const SatelliteRecord& s = c.sats[0];
    assert_int_equal(s.orbit.t_ref.week, 1346 + 1024);
    assert_near(s.orbit.t_ref.tow_s, 345600.0, 0.0, "t0a (GPS tow)");
    assert_int_equal(c.sats[1].health, 2);
    // The ICD's user algorithm on the raw values (semicircles, the reference A^1/2 and i).
    KeplerBroadcastOrbit raw;
    raw.toe_s = 345600.0;
    raw.sqrt_a = 5440.588203494 + 0.01171875;
    raw.e = 0.000244140625;
    raw.i0 = 56.0 * kDegToRad + 0.0048828125 * kPi;
    raw.omega0 = 0.25 * kPi;
    raw.omega_dot = -1.7462298274040222E-9 * kPi;
    raw.omega = -0.5 * kPi;
    raw.m0 = 0.75 * kPi;
    double worst = 0.0;
    for (double tk = -21600.0; tk <= 21600.0; tk += 1800.0) {
        const Eigen::Vector3d icd = kepler_user_algorithm(raw, tk, kGalGm, kGalEarthRate).pos_m;
        worst = std::max(worst, (kepler_state_ecef(s.orbit, gps_add_s(s.orbit.t_ref, tk)).r_m - icd).norm());
    }
    assert_near(worst, 0.0, 1e-6, "almanac orbit vs the ICD algorithm on the file's values (m)");
    assert_near(s.clock_af0_s, 1e-4, 0.0, "af0");
    // A start 5 weeks later resolves wna 2 to the week nearest it instead.
    const Constellation later = galileo_almanac_to_constellation(es, GpsTime{2376, 0.0}, "alm.xml");
    assert_int_equal(later.sats[0].orbit.t_ref.week, 1350 + 1024);
}

std::string replaced(const std::string& from, const std::string& to)
{
    std::string t = kXml;
    const size_t p = t.find(from);
    assert_true(p != std::string::npos);
    return t.replace(p, from.size(), to);
}

void test_galileo_xml_errors_name_line_and_field(void**)
{
    expect_input_error([] { parse_galileo_almanac_xml(replaced("<ecc>0.000244140625</ecc>", "<ecc>abc</ecc>"), "a.xml"); },
                       {"a.xml:11", "ecc", "abc"});
    expect_input_error([] { parse_galileo_almanac_xml(replaced("<ecc>0.000244140625</ecc>", "<ecc>0.5</ecc>"), "a.xml"); },
                       {"a.xml:11", "ecc", "0.5"});
    expect_input_error([] { parse_galileo_almanac_xml(replaced("<wna>2</wna>", ""), "a.xml"); },
                       {"a.xml:7", "wna", "missing"});
    expect_input_error([] { parse_galileo_almanac_xml(replaced("<SVID>12</SVID>", "<SVID>11</SVID>"), "a.xml"); },
                       {"a.xml:25", "SVID", "11", "twice", "line 7"});
    expect_input_error([] { parse_galileo_almanac_xml(replaced("<SVID>12</SVID>", "<SVID>37</SVID>"), "a.xml"); },
                       {"a.xml:26", "SVID", "37"});
    expect_input_error([] { parse_galileo_almanac_xml(replaced("</svAlmanac>\n    </Almanacs>", "</Almanacs>"), "a.xml"); },
                       {"a.xml:25", "svAlmanac"});
    expect_input_error([] { parse_galileo_almanac_xml(replaced("<m0>0.75</m0>", "<m0>0.75"), "a.xml"); },
                       {"a.xml:16", "m0", "</m0>"});
    expect_input_error([] { parse_galileo_almanac_xml(replaced("is only a comment -->", "is not closed"), "a.xml"); },
                       {"a.xml:6", "comment"});
    expect_input_error([] { parse_galileo_almanac_xml("<GPS><almanac/></GPS>", "b.xml"); },
                       {"b.xml", "no <svAlmanac>"});
    expect_input_error([] { load_galileo_almanac_xml("/nonexistent/alm.xml", kToe); }, {"/nonexistent/alm.xml"});
    // The shipped example reads.
    const Constellation ex = load_galileo_almanac_xml(gnss_test::data_path("example-galileo-almanac.xml"), kToe);
    assert_true(ex.sats.size() >= 24);
}

}  // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_round_trip_keeps_every_nominal_satellite),
        cmocka_unit_test(test_geo_record_drift_and_harmonics_are_dropped_within_their_bound),
        cmocka_unit_test(test_pick_takes_the_nearest_toe_and_refuses_stale_files),
        cmocka_unit_test(test_galileo_xml_almanac_follows_the_icd),
        cmocka_unit_test(test_galileo_xml_errors_name_line_and_field),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}

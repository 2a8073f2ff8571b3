// BeiDou B1C beside B1I (gnss/signal.hpp): the link budget's -159 / -161 dBW (MEO / IGSO), the 1.023 Mcps code
// noise, the satellites that broadcast it (BeiDou-3 MEO and IGSO, never a GEO or a BeiDou-2 PRN), and the
// observations of a B1C receiver against a B1I one on the same trial: the same pseudoranges noise-free, Doppler
// scaled by the carrier ratio 1575.42 / 1561.098, signal code SIGNAL_B1C, C/N0 4 dB (MEO) or 2 dB (IGSO) higher.
#include <map>
#include <memory>

#include "environment/constants.hpp"
#include "environment/earth_frames.hpp"
#include "gnss/constellation_beidou_nominal.hpp"
#include "gnss/measurement_generator.hpp"
#include "gnss_test_util.hpp"  // last: cmocka.h

using namespace sepnav;
using namespace sepnav::constants;
using gnss_test::assert_near;

namespace {

const GpsTime kT0{2366, 200000.0};

void test_link_budget_and_code_noise(void**)
{
    const LinkBudgetConfig c;
    const double r = reference_range_m(c.beidou_meo_radius_m, c.reference_elevation_deg);
    const double r_geo = reference_range_m(c.beidou_geo_radius_m, c.reference_elevation_deg);
    assert_near(carrier_to_noise_dbhz(GnssSystem::Beidou, r, 0.0, c, false, kSignalB1C) -
                    carrier_to_noise_dbhz(GnssSystem::Beidou, r, 0.0, c, false, kSignalPrimary),
                4.0, 1e-9, "B1C - B1I, MEO (dB)");
    assert_near(carrier_to_noise_dbhz(GnssSystem::Beidou, r_geo, 0.0, c, true, kSignalB1C), -161.0 + 204.0 - 2.0, 1e-9,
                "B1C IGSO at its reference range (dB-Hz)");
    // B1C's 1.023 Mcps codes: GPS C/A's noise, half the chip of B1I's 2.046 Mcps no longer.
    const TrackingNoiseConfig t;
    assert_near(code_noise_sigma_m(GnssSystem::Beidou, 40.0, t, kSignalB1C), code_noise_sigma_m(GnssSystem::Gps, 40.0, t),
                1e-12, "B1C code noise (m)");
    assert_near(chip_length_m(GnssSystem::Beidou, kSignalB1C), 2.0 * chip_length_m(GnssSystem::Beidou), 1e-9,
                "B1C chip vs B1I chip (m)");
    assert_near(carrier_frequency_hz(GnssSystem::Beidou, 0, kSignalB1C), 1575.42e6, 0.0, "B1C carrier (Hz)");
}

void test_which_satellites_broadcast_b1c(void**)
{
    Constellation bds = make_beidou_nominal({});
    SatelliteRecord bds2 = bds.sats.front();
    bds2.id = 11;  // a BeiDou-2 MEO PRN
    bds.sats.push_back(bds2);
    int meo = 0, igso = 0, geo = 0;
    for (const SatelliteRecord& s : bds.sats) {
        assert_true(broadcasts_tracked_signal(s, BeidouSignal::B1I));
        if (!broadcasts_tracked_signal(s, BeidouSignal::B1C)) {
            assert_true(s.orbit_type == kOrbitGeo || s.id < 19);
            continue;
        }
        (s.orbit_type == kOrbitMeo ? meo : s.orbit_type == kOrbitIgso ? igso : geo)++;
    }
    assert_int_equal(meo, 24);
    assert_int_equal(igso, 3);
    assert_int_equal(geo, 0);
}

void test_a_b1c_receiver_against_a_b1i_one(void**)
{
    Constellation bds = make_beidou_nominal({});
    draw_satellite_clocks(bds, 5, {}, &kT0);
    const StoreConstellations cons{nullptr, nullptr, nullptr, &bds};
    const EphemerisStore store(cons, {}, gps_add_s(kT0, -600.0), gps_add_s(kT0, 3600.0));
    MeasurementConfig b1i;
    b1i.noise = false;
    b1i.ionosphere.enabled = false;
    b1i.antenna = hemisphere_pattern(0.0);
    b1i.cn0_floor_dbhz = 0.0;
    MeasurementConfig b1c = b1i;
    b1c.beidou_signal = BeidouSignal::B1C;
    MeasurementGenerator gi(store, cons, b1i, 1), gc(store, cons, b1c, 1);
    // A receiver 500 km above 110 deg E near the equator (the three GEOs and the IGSO figure-eight overhead),
    // antenna to the zenith.
    ReceiverInput in;
    in.r_ecef_m = geodetic_to_ecef({0.1, 110.0 * kDegToRad, 500e3});
    in.v_ecef_m_s = Eigen::Vector3d(0.0, 0.0, 1000.0);
    in.boresight_ecef = in.r_ecef_m.normalized();
    in.clock_bias_s = 1e-4;
    in.clock_drift = 1e-8;
    int compared = 0, geo_in_b1i = 0;
    for (int k = 0; k < 3; ++k) {
        in.t = gps_add_s(kT0, 60.0 * k);
        const GnssEpoch ei = gi.measure(in), ec = gc.measure(in);
        std::map<int, GnssObservation> by_prn;
        for (const GnssObservation& o : ei.obs) {
            assert_int_equal(o.signal, kSignalPrimary);
            by_prn[o.id] = o;
            geo_in_b1i += is_beidou_geo_prn(o.id) ? 1 : 0;
        }
        for (const GnssObservation& o : ec.obs) {
            assert_int_equal(o.signal, kSignalB1C);
            assert_false(is_beidou_geo_prn(o.id));
            const GnssObservation& r = by_prn.at(o.id);
            assert_near(o.pseudorange_m, r.pseudorange_m, 1e-6, "noise-free pseudorange, B1C vs B1I (m)");
            assert_near(o.doppler_hz / r.doppler_hz, 1575.42 / 1561.098, 1e-12, "Doppler ratio");
            const bool igso = o.id >= 38 && o.id <= 40;
            assert_near(o.cn0_dbhz - r.cn0_dbhz, igso ? 2.0 : 4.0, 1e-9, "C/N0 gain (dB)");
            ++compared;
        }
        // Every B1I satellite but the GEOs is a B1C one.
        int b1c_expected = 0;
        for (const GnssObservation& o : ei.obs) b1c_expected += is_beidou_geo_prn(o.id) ? 0 : 1;
        assert_int_equal(static_cast<int>(ec.obs.size()), b1c_expected);
    }
    assert_true(compared > 30);
    assert_true(geo_in_b1i > 0);
}

}  // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_link_budget_and_code_noise),
        cmocka_unit_test(test_which_satellites_broadcast_b1c),
        cmocka_unit_test(test_a_b1c_receiver_against_a_b1i_one),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}

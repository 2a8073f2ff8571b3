// Visibility and signal models on hand-checkable geometries: Earth occultation with the grazing margin, the
// two antenna patterns and the CSV loader, the link budget, the tracking-noise formulas and the receiver clock.
#include "environment/constants.hpp"
#include "environment/earth_frames.hpp"
#include "gnss/antenna.hpp"
#include "gnss/link_budget.hpp"
#include "gnss/receiver_clock.hpp"
#include "gnss/tracking_noise.hpp"
#include "gnss/visibility.hpp"
#include "gnss/ionosphere.hpp"
#include "gnss_test_util.hpp"  // last: cmocka.h

using namespace sepnav;
using namespace sepnav::constants;
using gnss_test::assert_near;
using gnss_test::data_path;
using gnss_test::expect_input_error;

namespace {

// Receiver on the equator at 200 km; a satellite 26000 km away in the equatorial plane along a direction
// depressed by `dep` below the local horizontal. In that plane the inflated ellipsoid is a circle of radius
// a + m, so the ray clears it iff R cos(dep) >= a + m, and grazes at height R cos(dep) - a.
Eigen::Vector3d sat_at_depression(double R, double dep)
{
    const Eigen::Vector3d rx(R, 0, 0);
    return rx + 26000e3 * Eigen::Vector3d(-std::sin(dep), std::cos(dep), 0.0);
}

void test_occultation_clears_the_inflated_ellipsoid_exactly_at_the_tangent(void**)
{
    const double R = kWgs84A + 200e3, m = 50e3;
    const double tangent = std::acos((kWgs84A + m) / R);
    const Eigen::Vector3d rx(R, 0, 0);
    const OccultationResult above = earth_occultation(rx, sat_at_depression(R, tangent - 1e-4), m);
    const OccultationResult below = earth_occultation(rx, sat_at_depression(R, tangent + 1e-4), m);
    assert_true(above.clear);
    assert_false(below.clear);
    assert_near(above.grazing_height_m, R * std::cos(tangent - 1e-4) - kWgs84A, 1.0, "grazing height (m)");
    // A ray grazing at ~30 km is blocked by the 50 km margin and passes a 20 km one.
    const double dep30 = std::acos((kWgs84A + 30e3) / R);
    assert_false(earth_occultation(rx, sat_at_depression(R, dep30), 50e3).clear);
    assert_true(earth_occultation(rx, sat_at_depression(R, dep30), 20e3).clear);
    assert_near(earth_occultation(rx, sat_at_depression(R, dep30), 20e3).grazing_height_m, 30e3, 1.0, "30 km graze");
    // Straight up is clear; straight through the Earth is not.
    assert_true(earth_occultation(rx, Eigen::Vector3d(R + 20000e3, 0, 0), m).clear);
    assert_false(earth_occultation(rx, Eigen::Vector3d(-R - 20000e3, 0, 0), m).clear);
    // A receiver below the margin height still sees up.
    const Eigen::Vector3d low(kWgs84A + 10e3, 0, 0);
    assert_true(earth_occultation(low, Eigen::Vector3d(kWgs84A + 20000e3, 1000e3, 0), m).clear);
    // Over the pole the polar radius b applies: a ray passing 2 km inside the circle of radius b + m is blocked
    // (near the pole the inflated ellipsoid's radius is within 1.5 km of b + m); one clearing radius a + m is not.
    const double b = kWgs84A * (1 - kWgs84F);
    const Eigen::Vector3d pole(0, 0, b + 200e3);
    for (const auto& [radius, clear] : {std::pair<double, bool>{b + m - 2e3, false}, {kWgs84A + m + 1.0, true}}) {
        const double dep = std::acos(radius / (b + 200e3));
        const Eigen::Vector3d sv = pole + 26000e3 * Eigen::Vector3d(std::cos(dep), 0, -std::sin(dep));
        assert_int_equal(earth_occultation(pole, sv, m).clear, clear);
    }
    expect_input_error([&] { earth_occultation(rx, rx * 4, -1.0); }, {"grazing_margin_m"});
}

// The cone estimator's per-epoch gate gives earth_occultation's verdict, on random receivers (below and above the
// margin) and satellites, including near-tangent rays; and refuses what it refuses.
void test_occultation_gate_equals_earth_occultation(void**)
{
    std::uint64_t x = 88172645463325252ull;
    auto uniform = [&x]() {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        return static_cast<double>(x >> 11) / 9007199254740992.0;
    };
    auto unit = [&]() {
        const double z = 2.0 * uniform() - 1.0, phi = 2.0 * kPi * uniform();
        return Eigen::Vector3d(std::sqrt(1 - z * z) * std::cos(phi), std::sqrt(1 - z * z) * std::sin(phi), z);
    };
    int blocked = 0, near_tangent = 0;
    for (int i = 0; i < 20000; ++i) {
        const double h = i % 10 == 0 ? 30e3 * uniform() : 150e3 + 900e3 * uniform();
        const Eigen::Vector3d rx = unit() * (kWgs84A + h);
        const double margin = i % 3 == 0 ? 0.0 : 50e3;
        Eigen::Vector3d sv = unit() * 26560e3;
        if (i % 4 == 0) {  // a ray along the local tangent plane, tilted a little: grazing the inflated ellipsoid
            const Eigen::Vector3d up = rx.normalized();
            const Eigen::Vector3d t = (unit() - unit().dot(up) * up).normalized();
            sv = rx + 30000e3 * (t - (0.25 + 0.02 * uniform()) * up).normalized();
            ++near_tangent;
        }
        const OccultationGate gate(rx, h, margin);
        const bool want = earth_occultation(rx, h, sv, margin).clear;
        blocked += !want;
        assert_int_equal(gate.clear(sv), want);
    }
    assert_true(blocked > 2000 && blocked < 18000);
    assert_true(near_tangent == 5000);
    expect_input_error([] { OccultationGate(Eigen::Vector3d(kWgs84A + 1e5, 0, 0), 1e5, -1.0); }, {"grazing_margin_m"});
    expect_input_error([] { OccultationGate(Eigen::Vector3d(NAN, 0, 0), 1e5, 50e3); }, {"not finite"});
    const OccultationGate ok(Eigen::Vector3d(kWgs84A + 1e5, 0, 0), 1e5, 50e3);
    expect_input_error([&ok] { (void)ok.clear(Eigen::Vector3d(INFINITY, 0, 0)); }, {"not finite"});
}

void test_hemisphere_pattern_receives_iff_off_boresight_below_90_deg(void**)
{
    const AntennaPattern p = hemisphere_pattern(1.5);
    assert_true(antenna_gain(p, 89.9 * kDegToRad).received);
    assert_false(antenna_gain(p, 90.1 * kDegToRad).received);
    assert_near(antenna_gain(p, 10 * kDegToRad).gain_dbic, 1.5, 0.0, "gain");
    const Eigen::Vector3d bore(0, 0, 2.0);  // need not be unit
    assert_near(off_boresight_angle(bore, Eigen::Vector3d(1, 0, 1)) * kRadToDeg, 45.0, 1e-9, "angle");
    expect_input_error([&] { off_boresight_angle(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 0, 0)); }, {"boresight"});
}

void test_patch_table_interpolates_and_cuts_beyond_last_angle(void**)
{
    const AntennaPattern p = default_patch_pattern();
    assert_near(antenna_gain(p, 0.0).gain_dbic, 3.0, 1e-12, "0 deg");
    assert_near(antenna_gain(p, 90 * kDegToRad).gain_dbic, -5.0, 1e-12, "90 deg");
    assert_near(antenna_gain(p, 85 * kDegToRad).gain_dbic, -4.25, 1e-12, "85 deg");
    assert_true(antenna_gain(p, 100 * kDegToRad).received);
    assert_false(antenna_gain(p, 100.01 * kDegToRad).received);
    // The shipped CSV holds the same table.
    const AntennaPattern f = load_antenna_pattern_csv(data_path("patch-antenna.csv"));
    assert_int_equal(f.table.size(), p.table.size());
    for (size_t k = 0; k < p.table.size(); ++k) {
        assert_near(f.table[k].first, p.table[k].first, 0.0, "angle");
        assert_near(f.table[k].second, p.table[k].second, 0.0, "gain");
    }
    const std::string h = "off_boresight_deg,gain_dbic\n";
    expect_input_error([&] { parse_antenna_pattern_csv(h + "0,3\n50,1\n40,0\n", "a.csv"); }, {"a.csv:4:", "increase"});
    expect_input_error([&] { parse_antenna_pattern_csv(h + "5,3\n50,1\n", "a.csv"); }, {"a.csv:2:", "0 deg"});
    expect_input_error([&] { parse_antenna_pattern_csv(h + "0,3\n50,x\n", "a.csv"); }, {"a.csv:3:", "gain_dbic", "not a number"});
    expect_input_error([&] { parse_antenna_pattern_csv("angle,gain\n0,3\n", "a.csv"); }, {"a.csv:1:", "header"});
    expect_input_error([&] { parse_antenna_pattern_csv(h + "0,3\n", "a.csv"); }, {"a.csv", "two rows"});
    expect_input_error([&] { parse_antenna_pattern_csv(h + "0,3\n190,1\n", "a.csv"); }, {"a.csv:3:", "off_boresight_deg", "outside"});
}

void test_cn0_follows_minimum_power_range_gain_and_noise(void**)
{
    const LinkBudgetConfig c;
    const double r_ref = reference_range_m(26559.7e3, 5.0);
    assert_near(r_ref, 25232595.458, 1e-2, "GPS reference range (m)");
    // At the reference range, 0 dBic: -158.5 - (-204 + 2) = 43.5 dB-Hz; half the range: +6.02 dB.
    assert_near(carrier_to_noise_dbhz(GnssSystem::Gps, r_ref, 0.0, c), 43.5, 1e-9, "GPS C/N0");
    assert_near(carrier_to_noise_dbhz(GnssSystem::Gps, 0.5 * r_ref, 3.0, c), 43.5 + 20 * std::log10(2.0) + 3.0, 1e-9, "GPS near");
    const double r_glo = reference_range_m(25508e3, 5.0);
    assert_near(carrier_to_noise_dbhz(GnssSystem::Glonass, r_glo, -5.0, c), 41.0 - 5.0, 1e-9, "GLONASS C/N0");
    LinkBudgetConfig nf = c;
    nf.noise_figure_db = 5.0;
    assert_near(carrier_to_noise_dbhz(GnssSystem::Gps, r_ref, 0.0, nf), 40.5, 1e-9, "noise figure");
    expect_input_error([&] { carrier_to_noise_dbhz(GnssSystem::Gps, 0.0, 0.0, c); }, {"range"});
    nf.noise_figure_db = -1.0;
    expect_input_error([&] { validate(nf); }, {"noise_figure_db"});
}

void test_tracking_noise_matches_the_dll_and_fll_formulas(void**)
{
    const TrackingNoiseConfig c;
    // Hand values at 45 dB-Hz, B_L = 1 Hz, d = 1 chip, T = 20 ms: 1.16712 m; FLL B_n = 2 Hz: 0.126671 Hz.
    assert_near(code_noise_sigma_m(GnssSystem::Gps, 45.0, c), 1.1671204206, 1e-9, "DLL sigma (m)");
    assert_near(code_noise_sigma_m(GnssSystem::Glonass, 45.0, c), 1.1671204206 * 1.023 / 0.511, 1e-8, "GLONASS chip");
    assert_near(doppler_noise_sigma_hz(45.0, c), 0.1266712914, 1e-9, "FLL sigma (Hz)");
    // 10 dB less C/N0 gives about sqrt(10) more noise.
    assert_true(code_noise_sigma_m(GnssSystem::Gps, 35.0, c) / code_noise_sigma_m(GnssSystem::Gps, 45.0, c) > 3.1);
    TrackingNoiseConfig bad = c;
    bad.correlator_spacing_chips = 1.5;
    expect_input_error([&] { validate(bad); }, {"correlator_spacing_chips"});
}

void test_receiver_clock_noise_free_is_linear_and_noisy_matches_q(void**)
{
    ReceiverClockConfig q;
    q.h0 = 0.0;
    q.h_minus2 = 0.0;
    ReceiverClock quiet(q, 1);
    for (int k = 0; k < 100; ++k) quiet.advance(1.0);
    assert_near(quiet.bias_s(), q.bias0_s + q.drift0 * 100.0, 1e-18, "linear bias");

    const ReceiverClockConfig c;
    const int seeds = 4000, steps = 50;
    double sb = 0.0, sd = 0.0;
    for (int s = 0; s < seeds; ++s) {
        ReceiverClock clk(c, static_cast<std::uint64_t>(1000 + s));
        for (int k = 0; k < steps; ++k) clk.advance(1.0);
        const double eb = clk.bias_s() - (c.bias0_s + c.drift0 * steps), ed = clk.drift() - c.drift0;
        sb += eb * eb;
        sd += ed * ed;
    }
    const double sf = 0.5 * c.h0, sg = 2 * kPi * kPi * c.h_minus2, t = steps;
    const double var_b = sf * t + sg * t * t * t / 3.0, var_d = sg * t;
    // 4000 samples: the variance estimate is within ~2.2% (1 sigma); allow 10%.
    assert_near(sb / seeds / var_b, 1.0, 0.10, "bias variance ratio");
    assert_near(sd / seeds / var_d, 1.0, 0.10, "drift variance ratio");
    ReceiverClock bad(c, 1);
    expect_input_error([&] { bad.advance(-1.0); }, {"step"});
}

void test_ionosphere_klobuchar_scaled_for_height_and_frequency(void**)
{
    IonosphereConfig c;
    c.enabled = true;
    assert_near(electron_content_fraction_above(c, 0.0), 1.0, 1e-12, "fraction at ground");
    const double f200 = electron_content_fraction_above(c, 200e3), f500 = electron_content_fraction_above(c, 500e3);
    assert_true(f200 > f500 && f200 < 1.0 && f500 > 0.0);
    // Night floor of the model: 5 ns vertical at zenith times the obliquity factor 1 + 16 (0.53 - 0.5)^3.
    const Geodetic g{0.0, 0.0, 0.0};
    assert_near(klobuchar_delay_s(c, g, 0.0, 0.5 * kPi, 0.0), 5e-9 * (1 + 16 * std::pow(0.03, 3)), 1e-15, "night");
    const Eigen::Vector3d rx = geodetic_to_ecef({0.3, 0.5, 200e3});
    const Eigen::Vector3d sv = rx * 4.0;
    const double gps = ionosphere_delay_m(c, rx, sv, 50400.0, kGpsL1Hz, f200);
    const double glo = ionosphere_delay_m(c, rx, sv, 50400.0, kGloL1BaseHz, f200);
    assert_true(gps > 0.0);
    assert_near(glo / gps, std::pow(kGpsL1Hz / kGloL1BaseHz, 2), 1e-12, "frequency scaling");
    c.enabled = false;
    assert_near(ionosphere_delay_m(c, rx, sv, 50400.0, kGpsL1Hz, f200), 0.0, 0.0, "disabled");
}

}  // namespace

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_occultation_clears_the_inflated_ellipsoid_exactly_at_the_tangent),
        cmocka_unit_test(test_occultation_gate_equals_earth_occultation),
        cmocka_unit_test(test_hemisphere_pattern_receives_iff_off_boresight_below_90_deg),
        cmocka_unit_test(test_patch_table_interpolates_and_cuts_beyond_last_angle),
        cmocka_unit_test(test_cn0_follows_minimum_power_range_gain_and_noise),
        cmocka_unit_test(test_tracking_noise_matches_the_dll_and_fll_formulas),
        cmocka_unit_test(test_receiver_clock_noise_free_is_linear_and_noisy_matches_q),
        cmocka_unit_test(test_ionosphere_klobuchar_scaled_for_height_and_frequency),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}

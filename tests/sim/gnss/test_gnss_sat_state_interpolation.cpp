// The measurement generator's two speed-ups keep their promises: the Hermite satellite states agree with the direct
// ephemeris evaluation (GPS Keplerian and GLONASS Runge-Kutta, across data-set switches, forwards and backwards in
// time) to 0.1 mm / 0.01 mm/s / 1e-15 s; noise-free measurements with and without interpolation agree to 0.1 mm;
// the counter-based deviates are standard normal, uncorrelated, and a pure function of their key.
#include <cmath>
#include <memory>

#include "gnss/constellation_glonass_nominal.hpp"
#include "gnss/constellation_gps_nominal.hpp"
#include "gnss/counter_normal.hpp"
#include "gnss/measurement_generator.hpp"
#include "gnss/sat_state_interpolator.hpp"
#include "environment/earth_frames.hpp"
#include "gnss_test_util.hpp"  // last: cmocka.h

using namespace sepnav;
using gnss_test::data_path;
using gnss_test::expect_input_error;

namespace {

const GpsTime kT0{2366, 205000.0};  // 2 h 53 min before a GPS toe switch, GLONASS switches every 30 min

const gnss_test::GnssWorld& world()
{
    static gnss_test::GnssWorld w = gnss_test::make_world(kT0, 0.0, 12000.0, 3, 4);
    return w;
}

struct Worst {
    double pos = 0.0, vel = 0.0, clk = 0.0;
    long samples = 0;
};

void compare(GnssSystem sys, int id, double t_from, double t_to, double step, Worst& w)
{
    const EphemerisStore& st = *world().store;
    SatStateInterpolator in(st, sys, id);
    for (double t = t_from; step > 0 ? t <= t_to : t >= t_to; t += step) {
        const GpsTime when = gps_add_s(kT0, t);
        const SatTruthState a = in.state(when);
        const SatTruthState b = sys == GnssSystem::Gps ? st.gps_state(id, when) : st.glonass_state(id, when);
        assert_int_equal(a.valid, b.valid);
        if (!b.valid) continue;
        w.pos = std::max(w.pos, (a.pos_m - b.pos_m).norm());
        w.vel = std::max(w.vel, (a.vel_m_s - b.vel_m_s).norm());
        w.clk = std::max(w.clk, std::fabs(a.clock_s - b.clock_s) + std::fabs(a.clock_drift - b.clock_drift));
        ++w.samples;
    }
}

void test_hermite_states_match_the_direct_ephemeris_evaluation(void**)
{
    Worst w;
    for (const SatelliteRecord& s : world().gps.sats) compare(s.system, s.id, 0.0, 11500.0, 0.93, w);
    for (const SatelliteRecord& s : world().glo.sats) compare(s.system, s.id, 0.0, 11500.0, 0.93, w);
    // Backwards and with jumps (a light-time solution may step back; a campaign may skip).
    for (const SatelliteRecord& s : world().gps.sats) compare(s.system, s.id, 11000.0, 100.0, -47.3, w);
    for (const SatelliteRecord& s : world().glo.sats) compare(s.system, s.id, 11000.0, 100.0, -47.3, w);
    print_message("%ld samples: worst %.3g m, %.3g m/s, %.3g s + s/s\n", w.samples, w.pos, w.vel, w.clk);
    assert_true(w.samples > 500000);
    assert_true(w.pos < 1e-4);
    assert_true(w.vel < 1e-5);
    assert_true(w.clk < 1e-15);
}

void test_bad_node_step_and_unknown_satellite(void**)
{
    const EphemerisStore& st = *world().store;
    expect_input_error([&] { SatStateInterpolator(st, GnssSystem::Gps, 1, 0.0); }, {"node step", "0"});
    expect_input_error([&] { SatStateInterpolator(st, GnssSystem::Gps, 1, 11.0); }, {"node step", "divide"});
    expect_input_error([&] { SatStateInterpolator(st, GnssSystem::Gps, 1, 120.0); }, {"node step", "120"});
    SatStateInterpolator unknown(st, GnssSystem::Gps, 99, 20.0);
    assert_false(unknown.state(kT0).valid);
    SatStateInterpolator late(st, GnssSystem::Glonass, 1, 20.0);
    assert_false(late.state(gps_add_s(kT0, 86400.0)).valid);
    MeasurementConfig c;
    c.sat_state_node_step_s = 13.0;
    expect_input_error([&] { MeasurementGenerator(st, world().gps, world().glo, c, 1); },
                       {"sat_state_node_step_s", "13"});
}

ReceiverInput receiver(double dt)
{
    const Eigen::Vector3d r0 = geodetic_to_ecef({0.3, -1.1, 200e3});
    const double radius = r0.norm(), n = std::sqrt(constants::kEarthGm / (radius * radius * radius));
    const Eigen::Vector3d up = r0.normalized(), along = Eigen::Vector3d::UnitZ().cross(up).normalized();
    ReceiverInput in;
    in.t = gps_add_s(kT0, dt);
    in.r_ecef_m = radius * (std::cos(n * dt) * up + std::sin(n * dt) * along);
    in.v_ecef_m_s = radius * n * (-std::sin(n * dt) * up + std::cos(n * dt) * along);
    in.boresight_ecef = in.r_ecef_m;
    in.clock_bias_s = 1e-4;
    in.clock_drift = 2e-8;
    return in;
}

void test_noise_free_measurements_agree_with_and_without_interpolation(void**)
{
    MeasurementConfig direct, interp;
    direct.noise = interp.noise = false;
    direct.sat_state_node_step_s = 0.0;
    MeasurementGenerator a(*world().store, world().gps, world().glo, direct, 5);
    MeasurementGenerator b(*world().store, world().gps, world().glo, interp, 5);
    double worst_pr = 0.0, worst_dop = 0.0;
    long n = 0;
    for (double t = 0.0; t < 7300.0; t += 1.0) {
        const GnssEpoch ea = a.measure(receiver(t)), eb = b.measure(receiver(t));
        assert_int_equal(ea.obs.size(), eb.obs.size());
        for (size_t k = 0; k < ea.obs.size(); ++k) {
            assert_int_equal(ea.obs[k].id, eb.obs[k].id);
            worst_pr = std::max(worst_pr, std::fabs(ea.obs[k].pseudorange_m - eb.obs[k].pseudorange_m));
            worst_dop = std::max(worst_dop, std::fabs(ea.obs[k].doppler_hz - eb.obs[k].doppler_hz));
            ++n;
        }
    }
    print_message("%ld observations: worst pseudorange %.3g m, Doppler %.3g Hz\n", n, worst_pr, worst_dop);
    assert_true(n > 50000);
    assert_true(worst_pr < 1e-4);
    assert_true(worst_dop < 1e-4);
}

void test_counter_normals_are_standard_uncorrelated_and_pure(void**)
{
    const CounterNormal g(42);
    const long n = 200000;
    double s0 = 0, s1 = 0, q0 = 0, q1 = 0, c01 = 0, cnext = 0, prev = 0;
    long tail = 0;
    for (long i = 0; i < n; ++i) {
        const CounterNormal::Pair p = g.pair(static_cast<std::uint64_t>(i / 97), static_cast<std::uint64_t>(i % 97));
        assert_true(std::isfinite(p.z0) && std::isfinite(p.z1));
        s0 += p.z0;
        s1 += p.z1;
        q0 += p.z0 * p.z0;
        q1 += p.z1 * p.z1;
        c01 += p.z0 * p.z1;
        cnext += p.z0 * prev;
        prev = p.z0;
        if (std::fabs(p.z0) > 3.0) ++tail;
    }
    // 5-sigma bounds of the sample statistics for n = 2e5.
    const double se = 5.0 / std::sqrt(static_cast<double>(n));
    assert_true(std::fabs(s0 / n) < se && std::fabs(s1 / n) < se);
    assert_true(std::fabs(q0 / n - 1.0) < 5.0 * std::sqrt(2.0 / n) && std::fabs(q1 / n - 1.0) < 5.0 * std::sqrt(2.0 / n));
    assert_true(std::fabs(c01 / n) < se && std::fabs(cnext / n) < se);
    const double p_tail = static_cast<double>(tail) / n;  // 0.0027 for N(0, 1)
    assert_true(std::fabs(p_tail - 0.0026998) < 5.0 * std::sqrt(0.0027 / n));
    // Pure function of (seed, a, b); another seed gives another stream.
    assert_true(g.pair(7, 3).z0 == CounterNormal(42).pair(7, 3).z0);
    assert_true(g.pair(7, 3).z0 != CounterNormal(43).pair(7, 3).z0);
    assert_true(g.pair(7, 3).z0 != g.pair(3, 7).z0);
}

}  // namespace

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hermite_states_match_the_direct_ephemeris_evaluation),
        cmocka_unit_test(test_bad_node_step_and_unknown_satellite),
        cmocka_unit_test(test_noise_free_measurements_agree_with_and_without_interpolation),
        cmocka_unit_test(test_counter_normals_are_standard_uncorrelated_and_pure),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}

// The ephemeris store's made-on-demand parts (issue 15.2) against what they replace: GLONASS data sets and states
// made as far as queried, in any order, are the same doubles as the whole chain and tracks made up front; and
// in_force_until's promise holds (the selection at every later time up to it is the one at the time asked).
#include <cstring>

#include "gnss/constellation_glonass_nominal.hpp"
#include "gnss/constellation_gps_nominal.hpp"
#include "gnss/ephemeris_glonass.hpp"
#include "gnss/ephemeris_store.hpp"
#include "gnss_test_util.hpp"  // last: cmocka.h

using namespace sepnav;
using gnss_test::data_path;

namespace {

bool same_bits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same(const GlonassEphemeris& a, const GlonassEphemeris& b)
{
    return a.slot == b.slot && a.freq_channel == b.freq_channel && a.week == b.week && same_bits(a.tb_tow_s, b.tb_tow_s) &&
           same_bits(a.pos_m, b.pos_m) && same_bits(a.vel_m_s, b.vel_m_s) && same_bits(a.acc_m_s2, b.acc_m_s2) &&
           same_bits(a.tau_n_s, b.tau_n_s) && same_bits(a.gamma_n, b.gamma_n) && same_bits(a.tau_gps_s, b.tau_gps_s) &&
           a.health == b.health;
}

const GpsTime kT0{2366, 604800.0 - 2000.0};  // the span crosses a week boundary
constexpr double kSpan = 10800.0;

void test_glonass_made_late_and_out_of_order_is_the_whole_chain(void**)
{
    const Constellation glo = make_glonass_nominal();
    const EphemerisStore store(Constellation{}, glo, kT0, gps_add_s(kT0, kSpan));
    const EphemerisStoreOptions opt;
    for (const SatelliteRecord& s : glo.sats) {
        const std::vector<GlonassEphemeris> whole = make_glonass_ephemerides(s, kT0, gps_add_s(kT0, kSpan), opt.glonass);
        // The last interval first (the chain is made through it), then back to the start.
        for (double dt : {kSpan, 0.0, 0.5 * kSpan, 1234.5}) {
            const GpsTime t = gps_add_s(kT0, dt);
            const GlonassEphemeris* e = store.glonass_at(s.id, t);
            assert_non_null(e);
            const size_t k = static_cast<size_t>(e - store.glonass_at(s.id, kT0));
            assert_true(k < whole.size());
            assert_true(same(*e, whole[k]));
            // The state through the store's track (nodes made on demand) is the eager track's.
            const GlonassSatState ref = GlonassTrack(whole[k], opt.glonass.step_s, 0.5 * opt.glonass.tb_interval_s + 60.0).state(t);
            const SatTruthState got = store.glonass_state(s.id, t);
            assert_true(got.valid);
            assert_true(same_bits(got.pos_m, ref.pos_m) && same_bits(got.vel_m_s, ref.vel_m_s) &&
                        same_bits(got.clock_s, ref.clock_s));
        }
        // The whole map makes every data set; each is the chain's.
        const std::vector<GlonassEphemeris>& all = store.glonass().at(s.id);
        assert_int_equal(all.size(), whole.size());
        for (size_t k = 0; k < whole.size(); ++k) assert_true(same(all[k], whole[k]));
    }
}

void test_in_force_until_keeps_its_promise(void**)
{
    const Constellation gps = load_gps_nominal(data_path("gps-nominal-24-slots.csv"));
    const Constellation glo = make_glonass_nominal();
    const EphemerisStore store(gps, glo, kT0, gps_add_s(kT0, kSpan));
    int promises = 0;
    for (GnssSystem system : {GnssSystem::Gps, GnssSystem::Glonass}) {
        const int id = 3;
        for (double dt = -200.0; dt <= kSpan + 4000.0; dt += 37.3) {
            const GpsTime t = gps_add_s(kT0, dt);
            const void* at_t = system == GnssSystem::Gps ? static_cast<const void*>(store.gps_at(id, t))
                                                         : static_cast<const void*>(store.glonass_at(id, t));
            const GpsTime until = store.in_force_until(system, id, t);
            const double ahead = gps_diff_s(until, t);
            assert_true(ahead >= 0.0);
            if (!at_t) assert_true(ahead == 0.0);  // nothing promised where nothing is in force
            if (ahead > 0.0) ++promises;
            // Every time up to `until` (and `until` itself) selects the same data set.
            for (double f : {0.25, 0.5, 0.999, 1.0}) {
                const GpsTime u = gps_add_s(t, f * ahead);
                const void* at_u = system == GnssSystem::Gps ? static_cast<const void*>(store.gps_at(id, u))
                                                             : static_cast<const void*>(store.glonass_at(id, u));
                assert_true(at_u == at_t);
            }
            // Just past a promise that ends at a boundary the selection changes within 2 ms.
            if (at_t && ahead > 0.0) {
                const GpsTime past = gps_add_s(until, 2e-3);
                const void* at_past = system == GnssSystem::Gps ? static_cast<const void*>(store.gps_at(id, past))
                                                                : static_cast<const void*>(store.glonass_at(id, past));
                assert_true(at_past != at_t);
            }
        }
    }
    assert_true(promises > 100);
    // Unknown satellites and systems without data: no promise.
    assert_true(gps_diff_s(store.in_force_until(GnssSystem::Gps, 31, kT0), kT0) == 0.0);
    assert_true(gps_diff_s(store.in_force_until(GnssSystem::Galileo, 1, kT0), kT0) == 0.0);
}

}  // namespace

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_glonass_made_late_and_out_of_order_is_the_whole_chain),
        cmocka_unit_test(test_in_force_until_keeps_its_promise),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}

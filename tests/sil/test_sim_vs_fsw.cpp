// The simulator and the flight module check each other:
//  - satellite positions and clocks from the same broadcast ephemerides, computed by the simulator's Eigen code
//    and by the fsw's C code (after the LCM message and the fsw adapter), agree to 1 mm and 1 ps;
//  - noise-free measurements through the in-process SIL give fsw fixes within 0.1 m of truth.
#include <cmath>
#include <vector>

#include "io/physics_keys.hpp"
#include "lcmtypes/sepnav/attitude_t.hpp"
#include "lcmtypes/sepnav/nav_solution_t.hpp"
#include "lcmtypes/sepnav_channels.h"
#include "rinex/rinex_nav.hpp"
#include "sil/in_process.hpp"
#include "sil/lcm_messages.hpp"
#include "sil/reference_fix.hpp"
#include "sil/trial_runner.hpp"
#include "sil/trial_world.hpp"

extern "C" {
#include "fsw/fsw_ephemeris.h"
#include "fsw_lcm_convert.h"
}

// cmocka last: it defines macros (fail, ...) that clash with the standard library.
#include <cstdarg>
#include <cstddef>
#include <csetjmp>
extern "C" {
#include <cmocka.h>
}

using namespace sepnav;

namespace {

TrialConfig default_physics()
{
    const io::ScenarioSchema schema = sil_schema();
    return io::trial_config_from(io::default_scenario(schema));
}

// The C++ message encoded and decoded by the generated C code: the bytes the fsw node would receive.
template <class CppMsg, class CMsg>
void through_bytes(const CppMsg& m, CMsg* out, int (*decode)(const void*, int, int, CMsg*))
{
    std::vector<uint8_t> buf(static_cast<std::size_t>(m.getEncodedSize()));
    assert_true(m.encode(buf.data(), 0, static_cast<int>(buf.size())) == static_cast<int>(buf.size()));
    assert_true(decode(buf.data(), 0, static_cast<int>(buf.size()), out) == static_cast<int>(buf.size()));
}

// A Galileo / BeiDou ephemeris as the fsw stores it after the contract's bytes: encoded, decoded by the C decoder,
// converted, checked and packed into the GPS-time slot.
fsw_kep_eph_slot_t fsw_slot_after_the_bytes(const KeplerEphemeris& e)
{
    sepnav_kepler_ephemeris_t msg;
    through_bytes(to_lcm(e, 0), &msg, &sepnav_kepler_ephemeris_t_decode);
    fsw_kepler_ephemeris_t fe;
    fsw_lcm_to_kep_eph(&msg, &fe);
    assert_int_equal(fsw_kep_eph_check(&fe), FSW_OK);
    fsw_kep_eph_slot_t slot;
    fsw_kep_eph_pack(&fe, &slot);
    return slot;
}

double dist(const Eigen::Vector3d& a, const double b[3])
{
    return std::sqrt((a.x() - b[0]) * (a.x() - b[0]) + (a.y() - b[1]) * (a.y() - b[1]) +
                     (a.z() - b[2]) * (a.z() - b[2]));
}

void test_gps_positions_agree_between_sim_and_fsw(void**)
{
    SilConfig sil;
    sil.duration_s = 600.0;
    TrialWorld world(default_physics(), sil, 5, 0);
    double worst_m = 0.0, worst_clk = 0.0;
    int n = 0;
    for (const auto& [prn, ephs] : world.ephemerides().gps()) {
        (void)prn;
        for (const auto& e : ephs) {
            sepnav_gps_ephemeris_t msg;
            through_bytes(to_lcm(e, 0), &msg, &sepnav_gps_ephemeris_t_decode);
            fsw_gps_ephemeris_t fe;
            fsw_lcm_to_gps_eph(&msg, &fe);
            if (fsw_gps_eph_check(&fe) != FSW_OK) {
                print_error("rejected: prn %d week %d toe %.1f toc %.1f sqrt_a %.3f e %g af0 %g af1 %g\n", fe.prn,
                            fe.week, fe.toe_s, fe.toc_s, fe.sqrt_a, fe.e, fe.af0, fe.af1);
            }
            assert_int_equal(fsw_gps_eph_check(&fe), FSW_OK);
            fsw_gps_eph_slot_t slot;
            fsw_gps_eph_pack(&fe, &slot);
            for (double dt = -7000.0; dt <= 7000.0; dt += 997.0) {
                const GpsTime t = gps_add_s(GpsTime{e.week, e.toe_s}, dt);
                const GpsSatState s = gps_ephemeris_state(e, t);
                fsw_sat_state_t f;
                assert_int_equal(fsw_gps_sat_state(&slot, fsw_gps_time_t{t.week, t.tow_s}, &f), FSW_OK);
                worst_m = std::max(worst_m, dist(s.pos_m, f.pos_m));
                worst_clk = std::max(worst_clk, std::fabs(gps_l1_clock_s(e, s) - f.clock_s));
                ++n;
            }
        }
    }
    print_message("GPS: %d states, worst position difference %.3g m, clock %.3g s\n", n, worst_m, worst_clk);
    assert_true(n > 300);
    assert_true(worst_m < 1e-3);
    assert_true(worst_clk < 1e-12);
}

void test_glonass_positions_agree_between_sim_and_fsw(void**)
{
    SilConfig sil;
    sil.duration_s = 600.0;
    TrialWorld world(default_physics(), sil, 5, 0);
    double worst_m = 0.0, worst_clk = 0.0;
    int n = 0;
    for (const auto& [slot_id, ephs] : world.ephemerides().glonass()) {
        (void)slot_id;
        for (const auto& e : ephs) {
            sepnav_glonass_ephemeris_t msg;
            through_bytes(to_lcm(e, 0), &msg, &sepnav_glonass_ephemeris_t_decode);
            fsw_glo_ephemeris_t fe;
            fsw_lcm_to_glo_eph(&msg, &fe);
            assert_int_equal(fsw_glo_eph_check(&fe), FSW_OK);
            fsw_glo_eph_slot_t slot;
            fsw_glo_eph_pack(&fe, &slot);
            for (double dt = -900.0; dt <= 900.0; dt += 150.0) {
                const GpsTime t = gps_add_s(GpsTime{e.week, e.tb_tow_s}, dt);
                const GlonassSatState s = glonass_ephemeris_state(e, t);
                fsw_sat_state_t f;
                assert_int_equal(fsw_glo_sat_state(&slot, fsw_gps_time_t{t.week, t.tow_s}, &f), FSW_OK);
                worst_m = std::max(worst_m, dist(s.pos_m, f.pos_m));
                worst_clk = std::max(worst_clk, std::fabs(s.clock_s - f.clock_s));
                ++n;
            }
        }
    }
    print_message("GLONASS: %d states, worst position difference %.3g m, clock %.3g s\n", n, worst_m, worst_clk);
    assert_true(n > 300);
    assert_true(worst_m < 1e-3);
    assert_true(worst_clk < 1e-12);
}

// Galileo and BeiDou (MEO, IGSO and GEO): the kepler_ephemeris_t bytes into the fsw's GPS-time slot form, and the
// time offsets from system_time_offset_t: the satellite's clock against GPS time as each side applies it.
void test_galileo_beidou_positions_agree_between_sim_and_fsw(void**)
{
    SilConfig sil;
    sil.duration_s = 600.0;
    sil.use_galileo = sil.use_beidou = true;
    TrialWorld world(default_physics(), sil, 5, 0);
    const EphemerisStore& store = world.ephemerides();
    assert_int_equal(static_cast<int>(store.time_offsets().size()), 2);
    double offset_at_ref[5] = {0, 0, 0, 0, 0};
    fsw_time_offset_t off[5];
    for (const SystemTimeOffset& o : store.time_offsets()) {
        sepnav_system_time_offset_t msg;
        through_bytes(to_lcm(o, 0), &msg, &sepnav_system_time_offset_t_decode);
        fsw_lcm_to_time_offset(&msg, &off[msg.system]);
        assert_int_equal(fsw_time_offset_check(&off[msg.system]), FSW_OK);
        offset_at_ref[msg.system] = o.a0_s;
    }
    double worst_m = 0.0, worst_v = 0.0, worst_clk = 0.0;
    int n = 0, geo = 0;
    for (const auto* map : {&store.galileo(), &store.beidou()}) {
        for (const auto& [prn, ephs] : *map) {
            for (const auto& e : ephs) {
                sepnav_kepler_ephemeris_t msg;
                through_bytes(to_lcm(e, 0), &msg, &sepnav_kepler_ephemeris_t_decode);
                const fsw_kep_eph_slot_t slot = fsw_slot_after_the_bytes(e);
                geo += slot.geo;
                const GpsTime toe = from_system_time(e.system, e.week, e.toe_s);
                const fsw_time_offset_t& o = off[msg.system];
                const fsw_gps_time_t tref = fsw_system_to_gps_time(o.system, o.week, o.t_ref_s);
                for (double dt = -7000.0; dt <= 7000.0; dt += 997.0) {
                    const GpsTime t = gps_add_s(toe, dt);
                    const SatTruthState s = store.state_of(e, t);
                    fsw_sat_state_t f;
                    assert_int_equal(fsw_kep_sat_state(&slot, fsw_gps_time_t{t.week, t.tow_s}, &f), FSW_OK);
                    // the fsw adds the broadcast offset (fsw_nav.c make_lsq_sat): here the same sum by hand
                    const double fsw_clock = f.clock_s + o.a0_s + o.a1 * ((t.week - tref.week) * 604800.0 +
                                                                        (t.tow_s - tref.tow_s));
                    worst_m = std::max(worst_m, dist(s.pos_m, f.pos_m));
                    worst_v = std::max(worst_v, dist(s.vel_m_s, f.vel_m_s));
                    worst_clk = std::max(worst_clk, std::fabs(s.clock_s - fsw_clock));
                    ++n;
                }
                (void)prn;
            }
        }
    }
    print_message("Galileo + BeiDou: %d states (%d of GEO data sets), worst position %.3g m, velocity %.3g m/s, "
                  "clock %.3g s; offsets %.3g / %.3g ns\n",
                  n, geo, worst_m, worst_v, worst_clk, offset_at_ref[3] * 1e9, offset_at_ref[4] * 1e9);
    assert_true(n > 600);
    assert_true(geo > 0);
    assert_true(worst_m < 1e-3);
    assert_true(worst_v < 1e-4);
    assert_true(worst_clk < 1e-12);
}

// Real broadcast records (tests/data/rinex-brdm-2023073: an excerpt of DLR's merged BRDM file of 2023-03-14, GPS,
// GLONASS, Galileo, BeiDou GEO C01 / C02): the simulator's and the fsw's user algorithms on the same bytes agree
// to the millimetre, the GEOs stay geostationary over +-3 h (a wrong sign of the ICD's 5 deg tilt would swing them
// by degrees of latitude), and consecutive data
// sets of a satellite meet between their reference times (a wrong GEO rotation or time scale would put them
// kilometres apart).
void test_real_multignss_records_agree_between_sim_and_fsw(void**)
{
    const rinex::NavData d =
        rinex::read_nav_file(std::string(SEPNAV_TEST_DATA_DIR) + "/rinex-brdm-2023073/BRDM00DLR_S_20230730000_01D_MN.rnx");
    assert_int_equal(static_cast<int>(d.gps.size()), 6);
    assert_int_equal(static_cast<int>(d.galileo.size()), 6);
    assert_int_equal(static_cast<int>(d.beidou.size()), 6);
    double worst_m = 0.0, worst_v = 0.0, worst_meet = 0.0;
    std::vector<KeplerEphemeris> all = d.galileo;
    all.insert(all.end(), d.beidou.begin(), d.beidou.end());
    for (size_t i = 0; i < all.size(); ++i) {
        const KeplerEphemeris& e = all[i];
        const fsw_kep_eph_slot_t slot = fsw_slot_after_the_bytes(e);
        const GpsTime toe = from_system_time(e.system, e.week, e.toe_s);
        for (double dt = -3600.0; dt <= 3600.0; dt += 599.0) {
            const GpsTime t = gps_add_s(toe, dt);
            const KeplerSatState s = kepler_ephemeris_state(e, t);
            fsw_sat_state_t f;
            assert_int_equal(fsw_kep_sat_state(&slot, fsw_gps_time_t{t.week, t.tow_s}, &f), FSW_OK);
            worst_m = std::max(worst_m, dist(s.pos_m, f.pos_m));
            worst_v = std::max(worst_v, dist(s.vel_m_s, f.vel_m_s));
        }
        // The next data set of the same satellite, where the two reference times meet.
        if (i + 1 < all.size() && all[i + 1].prn == e.prn && all[i + 1].system == e.system) {
            const GpsTime mid = gps_add_s(toe, 0.5 * gps_diff_s(from_system_time(all[i + 1].system, all[i + 1].week,
                                                                                  all[i + 1].toe_s), toe));
            worst_meet = std::max(worst_meet, (kepler_ephemeris_state(e, mid).pos_m -
                                               kepler_ephemeris_state(all[i + 1], mid).pos_m).norm());
        }
        if (e.system == GnssSystem::Beidou) {
            // Geostationary over +-3 h: radius, latitude and longitude nearly fixed (the GK frame's i0 is 5.2 deg,
            // the true inclination 1-2 deg; the wrong sign of the tilt would give ~10 deg and swing the latitude).
            double lat_max = 0.0, lon_min = 1e9, lon_max = -1e9;
            for (double dt = -10800.0; dt <= 10800.0; dt += 900.0) {
                const Eigen::Vector3d r = kepler_ephemeris_state(e, gps_add_s(toe, dt)).pos_m;
                assert_true(std::fabs(r.norm() - 42164.2e3) < 100e3);
                const double lon = std::atan2(r.y(), r.x()) * 180.0 / M_PI;
                lat_max = std::max(lat_max, std::fabs(std::asin(r.z() / r.norm()) * 180.0 / M_PI));
                lon_min = std::min(lon_min, lon);
                lon_max = std::max(lon_max, lon);
            }
            print_message("C%02d, toe %.0f: |latitude| <= %.3f deg, longitude %.3f .. %.3f deg E over +-3 h\n", e.prn,
                          e.toe_s, lat_max, lon_min, lon_max);
            assert_true(lat_max < 3.0);
            assert_true(lon_max - lon_min < 0.5);
        } else {
            assert_true(std::fabs(kepler_ephemeris_state(e, toe).pos_m.norm() - 29600e3) < 100e3);
        }
    }
    for (size_t i = 0; i + 1 < d.gps.size(); ++i)
        if (d.gps[i + 1].prn == d.gps[i].prn) {
            const GpsTime a{d.gps[i].week, d.gps[i].toe_s}, b{d.gps[i + 1].week, d.gps[i + 1].toe_s};
            const GpsTime mid = gps_add_s(a, 0.5 * gps_diff_s(b, a));
            worst_meet = std::max(worst_meet, (gps_ephemeris_state(d.gps[i], mid).pos_m -
                                               gps_ephemeris_state(d.gps[i + 1], mid).pos_m).norm());
        }
    print_message("real records: sim vs fsw worst position %.3g m, velocity %.3g m/s; consecutive data sets meet "
                  "within %.3g m\n", worst_m, worst_v, worst_meet);
    assert_true(worst_m < 1e-3);
    assert_true(worst_v < 1e-4);
    assert_true(worst_meet < 10.0);
}

// Every system through the in-process SIL, noise-free: fsw fixes from mixed groups within 0.1 m of truth.
void test_four_system_noise_free_fixes_within_0_1_m(void**)
{
    SilConfig sil;
    sil.duration_s = 600.0;
    sil.meas.noise = false;
    sil.use_galileo = sil.use_beidou = true;
    const TrialConfig physics = default_physics();
    InProcessLoop loop;
    TrialRunOptions ro;
    int with_fix = 0;
    for (int trial = 0; trial < 3; ++trial) {
        TrialWorld world(physics, sil, 21, static_cast<std::uint64_t>(trial));
        const TrialRunResult r = run_trial(loop.bus(), world, trial, ro);
        assert_true(r.loop.valid());
        assert_int_equal(r.loop.missed, 0);
        const double full_max = r.result.error_max_m[3];
        print_message("four systems, trial %d: worst full-fix error %.3g m; reference %lld fixes worst %.3g m\n",
                      trial, full_max, static_cast<long long>(r.result.reference_fixes),
                      r.result.reference_error_max_m);
        if (full_max >= 0.0) {
            ++with_fix;
            assert_true(full_max < 0.1);
        }
        if (r.result.reference_fixes > 0) assert_true(r.result.reference_error_max_m < 0.1);
    }
    assert_true(with_fix >= 2);
}

// BeiDou B1C ([gnss] beidou_signal = b1c) through the in-process SIL, noise-free: the fixes within 0.1 m and their
// velocities within 5 cm/s of the truth. The Doppler of a B1C observation is on 1575.42 MHz: read at B1I's
// 1561.098 MHz it would be 0.9 % off (tens of m/s of range rate in orbit), which this velocity check sees.
struct VelocityCheck : LockstepObserver {
    double worst_m_s = 0.0;
    int fixes = 0;
    void on_epoch_done(const SourceEpoch& epoch, bool answered, const nav_solution_t* answer) override
    {
        if (!answered || !answer || answer->problem != nav_solution_t::PROBLEM_FULL || answer->status != 0) return;
        for (const BusMessage& m : epoch.messages) {
            if (m.channel != SEPNAV_CH_ATTITUDE) continue;
            attitude_t a;
            if (a.decode(m.bytes.data(), 0, static_cast<int>(m.bytes.size())) < 0) continue;
            const double d = std::sqrt(std::pow(a.v_ecef_m_s[0] - answer->vel_ecef_m_s[0], 2) +
                                       std::pow(a.v_ecef_m_s[1] - answer->vel_ecef_m_s[1], 2) +
                                       std::pow(a.v_ecef_m_s[2] - answer->vel_ecef_m_s[2], 2));
            worst_m_s = std::max(worst_m_s, d);
            ++fixes;
        }
    }
};

void test_beidou_b1c_noise_free_fixes_and_velocities(void**)
{
    SilConfig sil;
    sil.duration_s = 400.0;
    sil.meas.noise = false;
    sil.use_galileo = sil.use_beidou = true;
    sil.use_gps = sil.use_glonass = false;  // Galileo + BeiDou only: BeiDou carries half of every fix
    sil.meas.beidou_signal = BeidouSignal::B1C;
    const TrialConfig physics = default_physics();
    InProcessLoop loop;
    TrialRunOptions ro;
    VelocityCheck vc;
    int with_fix = 0;
    for (int trial = 0; trial < 3; ++trial) {
        TrialWorld world(physics, sil, 23, static_cast<std::uint64_t>(trial));
        const TrialRunResult r = run_trial(loop.bus(), world, trial, ro, nullptr, &vc);
        assert_true(r.loop.valid());
        const double full_max = r.result.error_max_m[3];
        if (full_max >= 0.0) {
            ++with_fix;
            assert_true(full_max < 0.1);
        }
    }
    print_message("Galileo + BeiDou B1C: %d full fixes, worst velocity error %.3g m/s\n", vc.fixes, vc.worst_m_s);
    assert_true(with_fix >= 2);
    assert_true(vc.fixes > 100);
    assert_true(vc.worst_m_s < 0.05);
}

void test_noise_free_measurements_give_fixes_within_0_1_m(void**)
{
    SilConfig sil;
    sil.duration_s = 900.0;
    sil.meas.noise = false;
    const TrialConfig physics = default_physics();
    InProcessLoop loop;
    TrialRunOptions ro;
    int trials_with_fix = 0;
    for (int trial = 0; trial < 4; ++trial) {
        TrialWorld world(physics, sil, 21, static_cast<std::uint64_t>(trial));
        const TrialRunResult r = run_trial(loop.bus(), world, trial, ro);
        assert_int_equal(r.result.solutions, r.loop.epochs_published);
        assert_true(r.loop.valid());
        assert_int_equal(r.loop.missed, 0);
        const double full_max = r.result.error_max_m[3];  // full, hot
        if (full_max >= 0.0) {
            ++trials_with_fix;
            print_message("trial %d: worst full-fix error %.3g m; Ceres reference %lld fixes, worst %.3g m, "
                          "fsw minus reference worst %.3g m over %lld epochs\n",
                          trial, full_max, static_cast<long long>(r.result.reference_fixes),
                          r.result.reference_error_max_m, r.result.fsw_minus_reference_max_m,
                          static_cast<long long>(r.result.fsw_reference_pairs));
            assert_true(full_max < 0.1);
            assert_true(r.result.fsw_reference_pairs > 0);
            assert_true(r.result.fsw_minus_reference_max_m < 0.1);
        }
        if (r.result.reference_fixes > 0) assert_true(r.result.reference_error_max_m < 0.1);
    }
    assert_true(trials_with_fix >= 2);
}

void test_reference_fix_needs_four_satellites_with_ephemeris(void**)
{
    SilConfig sil;
    sil.duration_s = 60.0;
    sil.meas.noise = false;
    TrialWorld world(default_physics(), sil, 21, 0);
    EphemerisCache cache;
    const WorldEpoch ep = world.epoch(0);
    for (const auto& tr : ep.gnss.truth) {
        if (tr.system == GnssSystem::Gps) {
            if (const GpsEphemeris* e = world.ephemerides().gps_at(tr.id, ep.gps_time)) cache.add(to_lcm(*e, 0));
        } else if (const GlonassEphemeris* e = world.ephemerides().glonass_at(tr.id, ep.gps_time)) {
            cache.add(to_lcm(*e, 0));
        }
    }
    gnss_measurements_t m = to_lcm(ep.gnss, 0, 0, 0);
    assert_true(m.num_obs >= 4);
    const ReferenceFix full = reference_fix(m, cache, std::nullopt);
    assert_true(full.ok);
    assert_true((full.pos_ecef_m - ep.ecef.r_m).norm() < 0.01);
    // Three satellites: no solution. Unknown satellites are not used.
    m.obs.resize(3);
    m.num_obs = 3;
    assert_false(reference_fix(m, cache, std::nullopt).ok);
    EphemerisCache empty;
    const ReferenceFix none = reference_fix(to_lcm(ep.gnss, 0, 0, 0), empty, std::nullopt);
    assert_false(none.ok);
    assert_int_equal(none.used, 0);
}

}  // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_gps_positions_agree_between_sim_and_fsw),
        cmocka_unit_test(test_glonass_positions_agree_between_sim_and_fsw),
        cmocka_unit_test(test_galileo_beidou_positions_agree_between_sim_and_fsw),
        cmocka_unit_test(test_real_multignss_records_agree_between_sim_and_fsw),
        cmocka_unit_test(test_four_system_noise_free_fixes_within_0_1_m),
        cmocka_unit_test(test_beidou_b1c_noise_free_fixes_and_velocities),
        cmocka_unit_test(test_noise_free_measurements_give_fixes_within_0_1_m),
        cmocka_unit_test(test_reference_fix_needs_four_satellites_with_ephemeris),
    };
    return cmocka_run_group_tests_name("sim_vs_fsw", tests, nullptr, nullptr);
}

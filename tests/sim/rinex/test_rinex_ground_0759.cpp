// A real station hour against RTKLIB (issue 19 item 2; tests/data/rinex-0759/README.md): RTKLIB's .pos files read
// and scored to the statistics printed beside them, every other solution form (llh in degrees and d m s, UTC and
// JST, week/tow, CSV, replay.csv) read to the same positions and times, malformed solution files refused at their
// line; and the replay with the ground options holds RTKLIB's own numbers: at least as many fixes at 10 and 15 deg,
// 3-D RMS and 95th percentile no worse, the epochs it refuses refused for their GDOP.
#include "../common/cmocka_cpp.hpp"

#include "rinex/pos_reader.hpp"
#include "rinex/replay.hpp"
#include "rinex/solution_compare.hpp"
#include "rinex_test_util.hpp"

extern "C" {
#include "fsw/fsw_config_table.h"
}

using namespace sepnav;
using namespace sepnav::rinex;

namespace {

const std::string kDir = SEPNAV_TEST_DATA_DIR;
const Eigen::Vector3d kRef(-3976219.187, 3382371.604, 3652511.141);

std::string pos_path(int mask) { return kDir + "/rtklib-single-el" + std::to_string(mask) + ".pos"; }

// The replay exactly as `sepnav replay --elev-mask-deg M` runs it on these files (30 s, no Doppler).
std::vector<ReplayEpoch> replay_0759(int mask_deg, ReplaySummary& sum)
{
    ReplayOptions ro;
    ro.obs_path = kDir + "/07590920.05o";
    ro.nav_paths = {kDir + "/07590920.05n"};
    ro.reference = ReferenceTrajectory::fixed(kRef);
    fsw_nav_config_default(&ro.fsw);
    apply_ground_options(ro.fsw, read_nav_files(ro.nav_paths).header, 30.0, false);
    assert_int_equal(fsw_nav_config_set(&ro.fsw, "elev_mask_rad", mask_deg * M_PI / 180.0), FSW_OK);
    std::vector<ReplayEpoch> eps;
    sum = run_replay(ro, [&eps](const ReplayEpoch& e) { eps.push_back(e); });
    return eps;
}

// RTKLIB's statistics in the data's README (computed there from the .pos files against the reference).
struct Published {
    int mask;
    long fixes;
    double h_rms, u_rms, rms_3d, p95_3d, max_3d;
};
const Published kRtklib[2] = {{10, 120, 1.082, 1.494, 1.844, 2.586, 2.88}, {15, 115, 1.250, 2.194, 2.525, 2.756, 17.08}};

void test_rtklib_pos_files_read_and_scored(void**)
{
    const ReferenceTrajectory ref = ReferenceTrajectory::fixed(kRef);
    for (const Published& p : kRtklib) {
        const SolutionFile f = read_solution_file(pos_path(p.mask));
        assert_string_equal(f.format.c_str(), "RTKLIB .pos (xyz)");
        assert_string_equal(f.time_system.c_str(), "GPST");
        assert_int_equal(f.fixes(), p.fixes);
        assert_int_equal(f.records.front().time.week, 1316);
        SEPNAV_ASSERT_NEAR(f.records.front().time.tow_s, 518400.0, 1e-9);
        for (const SolutionRecord& r : f.records) {
            assert_int_equal(r.quality, 5);
            assert_true(r.num_sats >= 5 && r.num_sats <= 9);
        }
        const Comparison c = compare_solutions(f, f, ref);
        assert_int_equal(c.both_fixed, p.fixes);
        // 3-D figures exactly as published; the README's H/U split differs by 3 mm (its local frame) and its 95 %
        // interpolates between ranks where error_stats takes the nearest rank (2.756 against 2.798 m at 15 deg).
        SEPNAV_ASSERT_NEAR(c.a.all.rms_3d_m, p.rms_3d, 0.0006);
        SEPNAV_ASSERT_NEAR(c.a.all.max_3d_m, p.max_3d, 0.006);
        SEPNAV_ASSERT_NEAR(c.a.all.rms_h_m, p.h_rms, 0.006);
        SEPNAV_ASSERT_NEAR(c.a.all.rms_u_m, p.u_rms, 0.006);
        SEPNAV_ASSERT_NEAR(c.a.all.p95_3d_m, p.p95_3d, 0.05);
        SEPNAV_ASSERT_NEAR(c.a_minus_b.max_3d_m, 0.0, 0.0);
    }
}

void test_replay_holds_rtklib_at_10_and_15_deg(void**)
{
    const ReferenceTrajectory ref = ReferenceTrajectory::fixed(kRef);
    for (const Published& p : kRtklib) {
        ReplaySummary sum;
        const std::vector<ReplayEpoch> eps = replay_0759(p.mask, sum);
        assert_int_equal(sum.epochs, 120);
        const SolutionFile ours = solution_from_replay(eps, "replay");
        const SolutionFile rtk = read_solution_file(pos_path(p.mask));
        const Comparison c = compare_solutions(ours, rtk, ref);
        std::fprintf(stderr,
                     "0759 %d deg: sepnav %ld fixes, H %.3f U %.3f 3-D %.3f m, 95%% %.3f m, max %.3f m; RTKLIB %ld fixes, "
                     "3-D %.3f m, 95%% %.3f m; sepnav - RTKLIB 3-D RMS %.3f m on %ld epochs\n",
                     p.mask, c.a.fixes, c.a.all.rms_h_m, c.a.all.rms_u_m, c.a.all.rms_3d_m, c.a.all.p95_3d_m,
                     c.a.all.max_3d_m, c.b.fixes, c.b.all.rms_3d_m, c.b.all.p95_3d_m, c.a_minus_b.rms_3d_m, c.both_fixed);
        // At least as many valid epochs as RTKLIB; 3-D RMS no worse, 95th percentile no worse than the reference
        // coordinate resolves (1 mm): measured 1.833 / 2.554 m against 1.844 / 2.586 m at 10 deg, 2.516 / 2.7984 m
        // against 2.525 / 2.7981 m at 15 deg (docs/replay.md "Against RTKLIB"). Epoch by epoch within 2 mm of
        // RTKLIB's fixes (measured 0.7 / 1.5 mm) except the first epoch, where the fsw has no previous fix to take
        // the mask from and uses one satellite more (1.58 m from RTKLIB's, and 1.2 m nearer the reference).
        assert_true(c.a.fixes >= c.b.fixes);
        assert_int_equal(c.both_fixed, c.b.fixes);
        assert_true(c.a.all.rms_3d_m <= c.b.all.rms_3d_m);
        assert_true(c.a.all.p95_3d_m <= c.b.all.p95_3d_m + 0.001);
        assert_true(c.a_minus_b.rms_3d_m < 0.2);
        bool first = true;
        for (const CompareRow& r : c.rows) {
            if (!(r.fix_a && r.fix_b)) continue;
            if (!first) assert_true(r.a_minus_b.norm() < 0.002);
            first = false;
        }
        // Every epoch RTKLIB solved the fsw solved too, and what it refused it refused for a stated reason: at 15 deg
        // the last epochs' five satellites give GDOP above the ground limit 30, reported with the refusal.
        assert_int_equal(c.only_b, 0);
        for (const ReplayEpoch& e : eps) {
            if (e.fix) continue;
            assert_int_equal(e.status, FSW_E_GDOP);
            assert_true(e.gdop > 30.0);
        }
    }
}

// The replay's own statistics at both masks, pinned to half a millimetre: measured after issue 19.2's RTKLIB error
// budget (sigma^2 = a^2 + b^2 / sin(el) + Saastamoinen and Klobuchar variances, 70 % humidity at every height), so a change of the
// arithmetic that moves the fixes shows here (docs/performance.md, tools/bench/fsw_epoch_bench.sh).
struct Pinned {
    int mask;
    long fixes;
    double h_rms, u_rms, rms_3d, p95_3d, max_3d;
};
const Pinned kPinned[2] = {{10, 120, 1.075370, 1.484173, 1.832810, 2.554404, 2.882837},
                           {15, 115, 1.240937, 2.188848, 2.516144, 2.798427, 17.078725}};

void test_replay_statistics_do_not_move(void**)
{
    const ReferenceTrajectory ref = ReferenceTrajectory::fixed(kRef);
    for (const Pinned& p : kPinned) {
        ReplaySummary sum;
        const std::vector<ReplayEpoch> eps = replay_0759(p.mask, sum);
        const SolutionFile ours = solution_from_replay(eps, "replay");
        const Comparison c = compare_solutions(ours, ours, ref);
        std::fprintf(stderr, "0759 %d deg pinned: %ld fixes, H %.6f U %.6f 3-D %.6f 95%% %.6f max %.6f m\n", p.mask,
                     c.a.fixes, c.a.all.rms_h_m, c.a.all.rms_u_m, c.a.all.rms_3d_m, c.a.all.p95_3d_m, c.a.all.max_3d_m);
        assert_int_equal(c.a.fixes, p.fixes);
        SEPNAV_ASSERT_NEAR(c.a.all.rms_h_m, p.h_rms, 0.0005);
        SEPNAV_ASSERT_NEAR(c.a.all.rms_u_m, p.u_rms, 0.0005);
        SEPNAV_ASSERT_NEAR(c.a.all.rms_3d_m, p.rms_3d, 0.0005);
        SEPNAV_ASSERT_NEAR(c.a.all.p95_3d_m, p.p95_3d, 0.0005);
        SEPNAV_ASSERT_NEAR(c.a.all.max_3d_m, p.max_3d, 0.0005);
    }
}

// ---- the other solution forms, written by the test from the xyz file with its own conversions ----

// WGS-84 geodetic coordinates by fixed-point iteration on the latitude (not the library's Bowring form).
void to_geodetic(const Eigen::Vector3d& r, double& lat, double& lon, double& h)
{
    const double a = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2.0 - f);
    const double p = std::hypot(r.x(), r.y());
    lon = std::atan2(r.y(), r.x());
    lat = std::atan2(r.z(), p);
    for (int i = 0; i < 50; ++i) {
        const double n = a / std::sqrt(1.0 - e2 * std::sin(lat) * std::sin(lat));
        h = p / std::cos(lat) - n;
        lat = std::atan2(r.z(), p * (1.0 - e2 * n / (n + h)));
    }
}

std::string dms(double deg)
{
    const double a = std::fabs(deg);
    const int d = static_cast<int>(a);
    const int m = static_cast<int>((a - d) * 60.0);
    const double s = (a - d - m / 60.0) * 3600.0;
    char b[64];
    std::snprintf(b, sizeof b, "%s%d %02d %09.6f", deg < 0 ? "-" : "", d, m, s);
    return b;
}

void test_solution_forms_read_to_the_same_positions(void**)
{
    const SolutionFile xyz = read_solution_file(pos_path(15));
    std::string deg = "% program   : RTKLIB ver.2.4.2\n%\n%  GPST                  latitude(deg) longitude(deg)  height(m)   Q  "
                      "ns   sdn(m)   sde(m)   sdu(m)  sdne(m)  sdeu(m)  sdun(m) age(s)  ratio\n";
    std::string dmsf = "%  UTC                   latitude(d'\")   longitude(d'\")  height(m)   Q  ns\n";
    std::string jst = "%  JST                   x-ecef(m)      y-ecef(m)      z-ecef(m)   Q  ns\n";
    std::string wk = "%  GPST            x-ecef(m)      y-ecef(m)      z-ecef(m)   Q  ns\n";
    std::string csv = "# a trajectory\nweek,tow_s,x_m,y_m,z_m\n";
    for (const SolutionRecord& r : xyz.records) {
        double lat = 0, lon = 0, h = 0;
        to_geodetic(r.pos_m, lat, lon, h);
        lat *= 180.0 / M_PI;
        lon *= 180.0 / M_PI;
        // calendar strings of the GPS time (2005-04-02 is day 6 of week 1316; GPS - UTC = 13 s in 2005)
        const double sod = r.time.tow_s - 6.0 * 86400.0;
        const auto hms = [](double s, int day) {
            char b[64];
            std::snprintf(b, sizeof b, "2005/04/%02d %02d:%02d:%06.3f", day, static_cast<int>(s / 3600.0),
                          static_cast<int>(std::fmod(s, 3600.0) / 60.0), std::fmod(s, 60.0));
            return std::string(b);
        };
        char b[256];
        std::snprintf(b, sizeof b, "%s %14.9f %14.9f %10.4f   5   8   4.1 5.0 4.0 -4.0 3.5 -3.0 0.00 0.0\n",
                      hms(sod, 2).c_str(), lat, lon, h);
        deg += b;
        // 00:00 GPST is 23:59:47 UTC of the day before; CRLF lines
        const std::string utc = sod < 13.0 ? hms(sod - 13.0 + 86400.0, 1) : hms(sod - 13.0, 2);
        std::snprintf(b, sizeof b, "%s %s %s %10.4f   5   8\r\n", utc.c_str(), dms(lat).c_str(), dms(lon).c_str(), h);
        dmsf += b;
        std::snprintf(b, sizeof b, "%s %14.4f %14.4f %14.4f   5   8\n", hms(sod - 13.0 + 9.0 * 3600.0, 2).c_str(),
                      r.pos_m.x(), r.pos_m.y(), r.pos_m.z());
        jst += b;
        std::snprintf(b, sizeof b, "%d %10.3f %14.4f %14.4f %14.4f   5   8\n", r.time.week, r.time.tow_s, r.pos_m.x(),
                      r.pos_m.y(), r.pos_m.z());
        wk += b;
        std::snprintf(b, sizeof b, "%d,%.3f,%.4f,%.4f,%.4f\n", r.time.week, r.time.tow_s, r.pos_m.x(), r.pos_m.y(),
                      r.pos_m.z());
        csv += b;
    }
    const std::pair<std::string, std::string> forms[] = {{deg, "RTKLIB .pos (llh)"},
                                                         {dmsf, "RTKLIB .pos (llh)"},
                                                         {jst, "RTKLIB .pos (xyz)"},
                                                         {wk, "RTKLIB .pos (xyz)"},
                                                         {csv, "CSV week,tow_s,x_m,y_m,z_m"}};
    int k = 0;
    for (const auto& [text, format] : forms) {
        const SolutionFile f = read_solution_file(rinex_test::write_file("form" + std::to_string(k++) + ".pos", text));
        assert_string_equal(f.format.c_str(), format.c_str());
        assert_int_equal(static_cast<long>(f.records.size()), static_cast<long>(xyz.records.size()));
        for (std::size_t i = 0; i < f.records.size(); ++i) {
            SEPNAV_ASSERT_NEAR(gps_diff_s(f.records[i].time, xyz.records[i].time), 0.0, 1e-6);
            // 1e-9 deg is 0.1 mm; d m s with 6 decimals of seconds 0.03 mm
            SEPNAV_ASSERT_NEAR((f.records[i].pos_m - xyz.records[i].pos_m).norm(), 0.0, 1e-3);
        }
    }
}

void test_replay_csv_round_trip(void**)
{
    std::string t = "epoch,week,tow_s,num_obs,answered,status,problem,num_used,fix,x_m,y_m,z_m,gdop,reason\n";
    t += "0,1316,518400.0000000,8,1,-10,2,0,0,0.0000,0.0000,0.0000,31.700,GDOP above limit\n";
    t += "1,1316,518430.0000000,8,1,0,2,8,1,-3976218.3692,3382371.2431,3652511.7667,2.015,ok\n";
    const SolutionFile f = read_solution_file(rinex_test::write_file("r.csv", t));
    assert_string_equal(f.format.c_str(), "sepnav replay.csv");
    assert_int_equal(static_cast<long>(f.records.size()), 2);
    assert_false(f.records[0].fix);
    assert_int_equal(f.records[0].status, -10);
    assert_true(f.records[1].fix);
    assert_int_equal(f.records[1].num_sats, 8);
    const Comparison c = compare_solutions(f, read_solution_file(pos_path(10)), ReferenceTrajectory::fixed(kRef));
    assert_int_equal(c.a.fixes, 1);
    assert_int_equal(c.both_fixed, 1);
    assert_int_equal(c.only_b, 119);
    assert_int_equal(static_cast<long>(c.rows.size()), 120);
    assert_true(comparison_csv(c).find("1316,518430.000,1,1,0,8,1,1,5,7,1,") != std::string::npos);
}

// Each malformed solution file is refused naming its line, the expectation and the text.
void test_bad_solution_files_refused_at_their_line(void**)
{
    const std::string head = "%  GPST                  x-ecef(m)      y-ecef(m)      z-ecef(m)   Q  ns\n";
    const std::string good = "2005/04/02 00:00:00.000  -3976219.2244   3382373.3920   3652513.1662   5   7\n";
    struct Case {
        std::string text, expect;
    };
    const Case cases[] = {
        {head + good + "2005/04/02 00:00:30.000  -3976219.2244   3382373.3920   3652513.16x2   5   7\n",
         ":3: expected an ECEF coordinate in m, got '3652513.16x2'"},
        {head + good + "2005/04/02 00:00:30.000  -3976219.2244   3382373.3920   3652513.1662   9   7\n",
         ":3: expected the quality flag Q (1-6)"},
        {head + good + good, ":3: expected times increasing from line to line"},
        {head + good + "2005/04/02 00:00:30.000  -3976219.2244   3382373.3920\n", ":3: expected a solution line"},
        {head + "2005/13/02 00:00:00.000  -3976219.2244   3382373.3920   3652513.1662   5   7\n",
         ":2: expected a valid calendar time"},
        {head + "2005-04-02 00:00:00.000  -3976219.2244   3382373.3920   3652513.1662   5   7\n",
         ":2: expected a GPS week, got '2005-04-02'"},
        {head + "2005/04/02 00-00-00.000  -3976219.2244   3382373.3920   3652513.1662   5   7\n",
         ":2: expected a time as yyyy/mm/dd hh:mm:ss.sss or week tow"},
        {head + "2005/04/02 00:00:00.000  0.0 0.0 0.0   5   7\n", ":2: expected an ECEF position of a receiver"},
        {head + "2005/04/02 00:00:00.000  -3976219.2244   3382373.3920   nan   5   7\n",
         ":2: expected an ECEF coordinate in m, got 'nan'"},
        {"%  GPST    e-baseline(m)  n-baseline(m)  u-baseline(m)   Q  ns\n", ":1: expected RTKLIB solutions as x-ecef"},
        {"$GPGGA,000000.00,3542.0,N,13945.0,E,1,08,1.0,10.0,M,0.0,M,,*47\n", ":1: expected an RTKLIB .pos"},
        {"%  UTC    latitude(deg) longitude(deg)  height(m)   Q  ns\n2005/04/02 00:00:00.000 95.0 139.0 10.0 5 7\n",
         ":2: expected latitude within +/-90 deg"},
        {head + good.substr(0, good.size() - 1), ":2: expected a last line with its end of line"},
        {"% only comments\n", ":1: expected at least one solution line, got 'end of file'"},
        {"week,tow_s,x_m,y_m,z_m\n1316,518400,-3976219.2,3382373.3\n", ":2: expected 5 comma-separated values"},
        {"1316,604800,-3976219.2,3382373.3,3652513.1\n", ":1: expected a GPS week 0-9999 and 0 <= tow < 604800"},
        {"epoch,week,tow_s,fix,x_m,y_m,z_m\n", ":1: expected a replay.csv header with a 'status' column"},
        {"epoch,week,tow_s,status,num_used,fix,x_m,y_m,z_m\n0,1316,518400,0,8,2,1,2,3\n", ":2: expected fix 0 or 1"},
    };
    int k = 0;
    for (const Case& c : cases) {
        const std::string p = rinex_test::write_file("bad" + std::to_string(k++) + ".pos", c.text);
        std::string what;
        try {
            read_solution_file(p);
        } catch (const RinexError& e) {
            what = e.what();
        }
        if (what.find(p + c.expect) == std::string::npos) {
            print_error("case %d: got '%s', expected '%s%s'\n", k - 1, what.c_str(), p.c_str(), c.expect.c_str());
            fail();
        }
    }
    std::string what;
    try {
        read_solution_file(kDir + "/no-such.pos");
    } catch (const RinexError& e) {
        what = e.what();
    }
    assert_true(what.find("no-such.pos:0: expected a readable file") != std::string::npos);
}

}  // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rtklib_pos_files_read_and_scored),
        cmocka_unit_test(test_replay_holds_rtklib_at_10_and_15_deg),
        cmocka_unit_test(test_replay_statistics_do_not_move),
        cmocka_unit_test(test_solution_forms_read_to_the_same_positions),
        cmocka_unit_test(test_replay_csv_round_trip),
        cmocka_unit_test(test_bad_solution_files_refused_at_their_line),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}

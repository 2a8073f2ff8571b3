// The cone memo (issue 15.3): campaigns that share trials' geometry take the critical cosines from it and their
// trials.csv stays byte-identical to a run without it; campaigns whose geometry differs (the momentum axis of
// other separation rates, another grazing margin) get no value from it; a damaged, truncated, foreign or
// contradictory memo file stops the campaign with the file named, and leaves the next valid run unchanged.
#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "campaign/campaign_runner.hpp"
#include "campaign/cone_memo.hpp"

#include "common/test_files.hpp"

#include "common/cmocka_cpp.hpp"

using namespace sepnav;
namespace fs = std::filesystem;

using test::slurp;

static const fs::path kTmp = SEPNAV_TEST_TMP_DIR;
static const fs::path kCampaigns = fs::path(SEPNAV_SCENARIO_DIR) / "campaign";

static CampaignOptions options(const fs::path& scenario, const std::string& out, std::uint64_t n, const fs::path& memo)
{
    CampaignOptions o;
    o.scenario_path = scenario.string();
    o.out_dir = (kTmp / out).string();
    fs::remove_all(o.out_dir);
    o.trials = n;
    o.jobs = 2;
    o.seed = 3;
    o.quiet = true;
    o.estimator = "cone";
    o.cone_memo_dir = memo.string();
    return o;
}

static std::string rows_of(const CampaignOptions& o) { return slurp(fs::path(o.out_dir) / "trials.csv"); }

static std::vector<fs::path> memo_files(const fs::path& memo)
{
    std::vector<fs::path> out;
    if (!fs::exists(memo)) return out;
    for (const auto& d : fs::recursive_directory_iterator(memo))
        if (d.path().extension() == ".conememo") out.push_back(d.path());
    return out;
}

static void test_aero_grid_points_share_the_velocity_axis_geometry(void**)
{
    const fs::path memo = kTmp / "memo_aero";
    fs::remove_all(memo);
    // Without the memo: the reference rows of both scenarios.
    CampaignOptions a0 = options(kCampaigns / "aero_dx010_sep3.toml", "aero_a0", 24, ""),
                    b0 = options(kCampaigns / "aero_dx015_sep1.toml", "aero_b0", 24, "");
    const CampaignResult ra0 = run_campaign(a0);
    run_campaign(b0);
    assert_int_equal(ra0.cone_memo_hits + ra0.cone_memo_added, 0);
    // dx = 0.10 at 3 deg/s fills the memo; dx = 0.15 at 1 deg/s takes every trial from it (the velocity axis
    // follows the orbit, whatever the separation rates and the static stability).
    CampaignOptions a = options(kCampaigns / "aero_dx010_sep3.toml", "aero_a", 24, memo),
                    b = options(kCampaigns / "aero_dx015_sep1.toml", "aero_b", 24, memo);
    const CampaignResult ra = run_campaign(a);
    assert_int_equal(ra.cone_memo_hits, 0);
    assert_int_equal(ra.cone_memo_added, 24);
    assert_int_equal(memo_files(memo).size(), 1);
    const CampaignResult rb = run_campaign(b);
    assert_int_equal(rb.cone_memo_hits, 24);
    assert_int_equal(rb.cone_memo_added, 0);
    assert_int_equal(memo_files(memo).size(), 1);  // nothing new: no file
    assert_true(rows_of(a) == rows_of(a0));
    assert_true(rows_of(b) == rows_of(b0));
    // More trials: the first 24 from the memo, the rest computed and added in a second file.
    CampaignOptions c = options(kCampaigns / "aero_dx010_sep3.toml", "aero_c", 30, memo),
                    c0 = options(kCampaigns / "aero_dx010_sep3.toml", "aero_c0", 30, "");
    const CampaignResult rc = run_campaign(c);
    run_campaign(c0);
    assert_int_equal(rc.cone_memo_hits, 24);
    assert_int_equal(rc.cone_memo_added, 6);
    assert_int_equal(memo_files(memo).size(), 2);
    assert_true(rows_of(c) == rows_of(c0));
}

static void test_other_geometry_gets_nothing_from_the_memo(void**)
{
    const fs::path memo = kTmp / "memo_spin";
    fs::remove_all(memo);
    // The momentum axis K moves with the separation rates: spin at 3 and 2 deg/s share no trial.
    CampaignOptions a = options(kCampaigns / "spin_sep3.toml", "spin_a", 16, memo),
                    b = options(kCampaigns / "spin_sep2.toml", "spin_b", 16, memo),
                    b0 = options(kCampaigns / "spin_sep2.toml", "spin_b0", 16, "");
    run_campaign(a);
    const CampaignResult rb = run_campaign(b);
    run_campaign(b0);
    assert_int_equal(rb.cone_memo_hits, 0);
    assert_int_equal(rb.cone_memo_added, 16);
    assert_true(rows_of(b) == rows_of(b0));
    // The same scenario again: every trial from the memo.
    CampaignOptions a2 = options(kCampaigns / "spin_sep3.toml", "spin_a2", 16, memo);
    const CampaignResult ra2 = run_campaign(a2);
    assert_int_equal(ra2.cone_memo_hits, 16);
    assert_true(rows_of(a2) == rows_of(a));
    // Another grazing margin is another geometry: its own folder, nothing taken.
    const std::string text = slurp(kCampaigns / "spin_sep3.toml");
    const std::string marker = "[gnss]\n";
    const auto at = text.find(marker);
    assert_true(at != std::string::npos);
    const std::string margin0 = text.substr(0, at + marker.size()) + "grazing_margin_km = 0.0\n" +
                                text.substr(at + marker.size());
    const std::string path = test::write_scenario(kTmp, "spin_margin0.toml", margin0);
    CampaignOptions m = options(path, "spin_m", 16, memo);
    const CampaignResult rm = run_campaign(m);
    assert_int_equal(rm.cone_memo_hits, 0);
    assert_int_equal(rm.cone_memo_added, 16);
    std::size_t folders = 0;
    for (const auto& d : fs::directory_iterator(memo)) folders += d.is_directory();
    assert_int_equal(folders, 2);
}

static void expect_refused(const CampaignOptions& o, const fs::path& file, const char* what)
{
    try {
        run_campaign(o);
        fail_msg("a damaged memo file was accepted (%s)", what);
    } catch (const std::runtime_error& e) {
        const std::string m = e.what();
        if (m.find(file.string()) == std::string::npos || m.find(what) == std::string::npos)
            fail_msg("message '%s' does not name %s and '%s'", m.c_str(), file.string().c_str(), what);
    }
}

static void test_damaged_memo_files_are_refused_by_name(void**)
{
    const fs::path memo = kTmp / "memo_damaged";
    fs::remove_all(memo);
    const fs::path scen = kCampaigns / "aero_dx010_sep2.toml";
    CampaignOptions o = options(scen, "damaged", 8, memo);
    run_campaign(o);
    const auto files = memo_files(memo);
    assert_int_equal(files.size(), 1);
    const fs::path f = files.at(0);
    const std::string good = slurp(f);
    auto write = [&](const std::string& bytes) { std::ofstream(f, std::ios::binary | std::ios::trunc) << bytes; };
    std::string flipped = good;
    flipped[40 + 16 + 3] ^= 0x01;  // a bit of the first record's first value (header: 40 bytes)
    write(flipped);
    expect_refused(options(scen, "damaged2", 8, memo), f, "check word");
    write(good.substr(0, good.size() - 5));  // cut short
    expect_refused(options(scen, "damaged3", 8, memo), f, "bytes");
    std::string huge = good;  // a record count no file holds: refused before anything is allocated for it
    std::memset(&huge[32], 0xff, 8);
    write(huge);
    expect_refused(options(scen, "damaged3b", 8, memo), f, "records its header gives");
    write("not a memo at all, just text\n");
    expect_refused(options(scen, "damaged4", 8, memo), f, "magic");
    std::string format = good;
    format[8] = 9;
    write(format);
    expect_refused(options(scen, "damaged5", 8, memo), f, "format 9");
    write(good);
    const fs::path dir_named_like_a_file = f.parent_path() / "0-0-0.conememo";
    fs::create_directory(dir_named_like_a_file);
    expect_refused(options(scen, "damaged5b", 8, memo), dir_named_like_a_file, "not a regular file");
    fs::remove(dir_named_like_a_file);
    // A file of another configuration's folder moved here.
    std::string foreign = good;
    foreign[16] ^= 0x40;
    write(foreign);
    expect_refused(options(scen, "damaged6", 8, memo), f, "fingerprint");

    // Two files that give one key different values: the second written through the API in a scratch folder of the
    // same fingerprint, then moved beside the first.
    write(good);
    const fs::path folder = f.parent_path();
    const std::string fp_hex = folder.filename().string();
    ConeMemoKey fp{std::stoull(fp_hex.substr(0, 16), nullptr, 16), std::stoull(fp_hex.substr(16), nullptr, 16)};
    ConeMemoKey key;
    std::memcpy(&key.hi, good.data() + 40, 8);
    std::memcpy(&key.lo, good.data() + 48, 8);
    const fs::path other = kTmp / "memo_other";
    fs::remove_all(other);
    {
        ConeMemo m(other, fp);
        std::array<float, kOutcomes> v;
        v.fill(0.5f);
        m.add(key, v);
        assert_int_equal(m.flush(7), 1);
    }
    const auto others = memo_files(other);
    assert_int_equal(others.size(), 1);
    const fs::path moved = folder / others.at(0).filename();
    fs::rename(others.at(0), moved);
    try {
        run_campaign(options(scen, "damaged7", 8, memo));
        fail_msg("contradictory memo files were accepted");
    } catch (const std::runtime_error& e) {
        const std::string m = e.what();
        assert_true(m.find("differs from another file") != std::string::npos);
    }
    fs::remove(moved);
    // Repaired: the next run takes every trial from the memo and its rows are those of the first run.
    CampaignOptions again = options(scen, "damaged8", 8, memo);
    const CampaignResult r = run_campaign(again);
    assert_int_equal(r.cone_memo_hits, 8);
    assert_true(rows_of(again) == rows_of(o));
}

static void test_hasher_separates_near_inputs(void**)
{
    // -0.0 and 0.0, a swapped pair, a one-ulp change and a longer sequence: all different keys.
    auto key = [](std::initializer_list<double> xs) {
        MemoHasher h;
        for (double x : xs) h.number(x);
        return h.digest();
    };
    const auto k0 = key({0.0, 1.0}), k1 = key({-0.0, 1.0}), k2 = key({1.0, 0.0}),
               k3 = key({0.0, std::nextafter(1.0, 2.0)}), k4 = key({0.0, 1.0, 0.0});
    assert_true(k0 != k1);
    assert_true(k0 != k2);
    assert_true(k0 != k3);
    assert_true(k0 != k4);
    assert_true(k0 == key({0.0, 1.0}));
    assert_true(MemoHasher().text("ab").digest() != MemoHasher().text("abc").digest());
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_aero_grid_points_share_the_velocity_axis_geometry),
        cmocka_unit_test(test_other_geometry_gets_nothing_from_the_memo),
        cmocka_unit_test(test_damaged_memo_files_are_refused_by_name),
        cmocka_unit_test(test_hasher_separates_near_inputs),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}

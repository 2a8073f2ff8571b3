// `sepnav campaign` as a user runs it: the 2 x 3 table and the output folder, --json equal to summary.json, plain
// progress lines when stderr is not a terminal, and exit status 2 with file:line, key and value for bad input.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "common/cmocka_cpp.hpp"

namespace fs = std::filesystem;

struct Run {
    int status;
    std::string out;
};

static Run run(const std::string& args)
{
    const std::string cmd = std::string(SEPNAV_EXE) + " " + args + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    assert_non_null(p);
    std::string out;
    char buf[4096];
    std::size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    const int st = pclose(p);
    return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

static void expect_contains(const std::string& text, const std::string& part)
{
    if (text.find(part) == std::string::npos) fail_msg("'%s' not in output:\n%s", part.c_str(), text.c_str());
}

static void test_table_json_and_progress(void**)
{
    const fs::path out = fs::path(SEPNAV_TEST_TMP_DIR) / "cli_out";
    fs::remove_all(out);
    const std::string sc = std::string(SEPNAV_SCENARIO_DIR) + "/campaign/spin_sep3.toml";
    const Run r = run("campaign --scenario " + sc + " --trials 30 --jobs 2 --out " + out.string() + " --progress-interval 0.01");
    assert_int_equal(r.status, 0);
    expect_contains(r.out, "cone estimator, 30 trials");
    expect_contains(r.out, "limited");
    expect_contains(r.out, "campaign: 30/30 trials (100%)");  // plain progress line (stderr is a pipe)
    expect_contains(r.out, out.string());
    assert_true(fs::exists(out / "trials.csv") && fs::exists(out / "summary.json") && fs::exists(out / "cone_table.csv"));
    // --json on the finished folder resumes everything and prints summary.json.
    const Run j = run("campaign --scenario " + sc + " --trials 30 --out " + out.string() + " --json --quiet");
    assert_int_equal(j.status, 0);
    nlohmann::json printed = nlohmann::json::parse(j.out), saved;
    std::ifstream(out / "summary.json") >> saved;
    assert_true(printed == saved);
    assert_int_equal(printed.at("trials").get<int>(), 30);
}

static void test_bad_input_exits_2(void**)
{
    const fs::path bad = fs::path(SEPNAV_TEST_TMP_DIR) / "bad_step.toml";
    std::ofstream(bad) << "# comment\n[campaign]\ncone_step_s = 50\n";
    Run r = run("campaign --scenario " + bad.string() + " --trials 2 --out " + (fs::path(SEPNAV_TEST_TMP_DIR) / "cli_bad").string());
    assert_int_equal(r.status, 2);
    expect_contains(r.out, "bad_step.toml:3");
    expect_contains(r.out, "cone_step_s");
    expect_contains(r.out, "50");
    r = run("campaign --trials 2 --estimator magic");
    assert_int_equal(r.status != 0, 1);
    expect_contains(r.out, "magic");
    r = run("campaign --scenario /nonexistent/x.toml --trials 2 --out " + (fs::path(SEPNAV_TEST_TMP_DIR) / "cli_bad2").string());
    assert_int_equal(r.status, 2);
    expect_contains(r.out, "/nonexistent/x.toml");
    // A damaged cone memo file: exit 2 naming it, with the fix. The memo's progress line names its folder.
    const fs::path memo = fs::path(SEPNAV_TEST_TMP_DIR) / "cli_memo";
    fs::remove_all(memo);
    for (const char* d : {"cli_memo_a", "cli_memo_b"}) fs::remove_all(fs::path(SEPNAV_TEST_TMP_DIR) / d);
    const std::string sc = std::string(SEPNAV_SCENARIO_DIR) + "/campaign/aero_dx010_sep1.toml";
    r = run("campaign --scenario " + sc + " --trials 3 --jobs 1 --cone-memo " + memo.string() + " --out " +
            (fs::path(SEPNAV_TEST_TMP_DIR) / "cli_memo_a").string());
    assert_int_equal(r.status, 0);
    expect_contains(r.out, "cone memo " + memo.string());
    expect_contains(r.out, "0 trials' critical cosines taken from it (0 kept there), 3 computed and added");
    fs::path file;
    for (const auto& d : fs::recursive_directory_iterator(memo))
        if (d.path().extension() == ".conememo") file = d.path();
    assert_false(file.empty());
    std::ofstream(file, std::ios::binary | std::ios::app) << "x";
    r = run("campaign --scenario " + sc + " --trials 3 --jobs 1 --cone-memo " + memo.string() + " --out " +
            (fs::path(SEPNAV_TEST_TMP_DIR) / "cli_memo_b").string());
    assert_int_equal(r.status, 2);
    expect_contains(r.out, file.string());
    expect_contains(r.out, "remove " + file.parent_path().string());
}

static void test_lost_data_exits_3(void**)
{
    // Issue 17.6: a SIL campaign whose loop lost data writes its outputs, counts the invalid trials apart and
    // exits 3 (before: exit 0 with the lost trials scored as failures).
    const fs::path sc = fs::path(SEPNAV_TEST_TMP_DIR) / "short_sil.toml";
    std::ofstream(sc) << "[satellite]\nstatic_stability = 0.0\n[sil]\nduration_s = 20.0\n";
    const fs::path out = fs::path(SEPNAV_TEST_TMP_DIR) / "cli_lost";
    // Fresh folders: one left by an earlier build (another code version) would be refused.
    for (const char* suffix : {"", "_bad", "_clean"}) fs::remove_all(out.string() + suffix);
    const std::string base = "campaign --scenario " + sc.string() + " --trials 6 --estimator sil --out " + out.string();
    Run r = run(base + " --inject drop=1,channels=SEPNAV_GNSS_MEAS,epochs=3-3 --quiet");
    assert_int_equal(r.status, 3);
    expect_contains(r.out, "6 trials, 0 valid, 6 invalid");
    expect_contains(r.out, "no valid trial: no probability");
    expect_contains(r.out, "campaign: 6 SIL trials invalid");
    nlohmann::json s;
    std::ifstream(out / "summary.json") >> s;
    assert_int_equal(s.at("trials_invalid").get<int>(), 6);
    assert_int_equal(s.at("estimators").at("sil").at("invalid_reasons").at("epochs missed").get<int>(), 6);
    assert_true(s.at("probabilities").is_null());
    // A bad spec is bad input: exit 2, the item named.
    r = run(base + "_bad --inject corrupt=1.5 --quiet");
    assert_int_equal(r.status, 2);
    expect_contains(r.out, "'corrupt=1.5': expected a fraction from 0 to 1");
    // Without faults the same campaign is valid: exit 0.
    r = run("campaign --scenario " + sc.string() + " --trials 6 --estimator sil --quiet --out " + out.string() + "_clean");
    assert_int_equal(r.status, 0);
}

static void test_make_run_prints_the_median_time_to_first_fix(void**)
{
    // make run's command (tools/run_main.sh) on fewer trials: the table ends with the SIL's median time to first
    // fix, either problem and full, with their intervals and the never-fixed counts (issue 14).
    const fs::path out = fs::path(SEPNAV_TEST_TMP_DIR) / "cli_make_run";
    fs::remove_all(out);
    const std::string sc = std::string(SEPNAV_SCENARIO_DIR) + "/campaign/make_run_default.toml";
    const Run r = run("campaign --scenario " + sc + " --trials 3 --jobs 2 --seed 1 --quiet --out " + out.string());
    assert_int_equal(r.status, 0);
    expect_contains(r.out, "sil estimator, 3 trials");
    expect_contains(r.out, "time to first fix within 100 m of truth, median [95% interval] over 3 valid trials: either problem ");
    expect_contains(r.out, "(never fixed: ");
    expect_contains(r.out, "; full ");
    assert_true(fs::exists(out / "first_fix_cdf.csv"));
    // The line's median is summary.json's.
    nlohmann::json s;
    std::ifstream(out / "summary.json") >> s;
    const auto& med = s.at("estimators").at("sil").at("first_fix").at("first_fix_any").at("p50").at("value_s");
    char want[64];
    if (med.is_null())
        std::snprintf(want, sizeof want, "either problem beyond the window [");
    else
        std::snprintf(want, sizeof want, "either problem %.0f s [", med.get<double>());
    expect_contains(r.out, want);
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table_json_and_progress),
        cmocka_unit_test(test_bad_input_exits_2),
        cmocka_unit_test(test_lost_data_exits_3),
        cmocka_unit_test(test_make_run_prints_the_median_time_to_first_fix),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}

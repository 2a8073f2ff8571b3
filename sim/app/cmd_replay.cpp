// sepnav replay: RINEX observation and navigation files through the flight module, scored against a reference
// (docs/replay.md). In-process (a local bus, the same fsw LCM adapter fsw_node runs) by default; with --lcm udpm://...
// an fsw_node inside the same private network namespace answers.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <sys/stat.h>

#include "app/command_registry.hpp"
#include "app/compare_report.hpp"
#include "rinex/replay.hpp"

extern "C" {
#include "fsw/fsw_config_table.h"
#include "fsw_node_config.h"
}

namespace sepnav::app {
namespace {

struct Options {
    std::string obs;
    std::vector<std::string> nav;
    std::vector<double> ref_ecef;
    std::string ref_traj;
    std::string lcm_url;
    std::string out_dir;
    std::string fsw_config;
    std::string systems = "all";
    std::string beidou_signal = "b1i";
    double default_cn0 = 45.0;
    double timeout_s = 2.0;
    double elev_mask_deg = -1.0;
    int reference_every = 0;
    std::string compare_pos;
    bool no_ground = false;
    bool json = false;
};

void run(const Options& o)
{
    rinex::ReplayOptions ro;
    ro.obs_path = o.obs;
    ro.nav_paths = o.nav;
    ro.lcm_url = o.lcm_url;
    ro.timeout_s = o.timeout_s;
    ro.default_cn0_dbhz = o.default_cn0;
    ro.reference_every = o.reference_every;
    ro.reference_ground_models = !o.no_ground;
    {
        // Any of gps, glonass, galileo, beidou joined by '+', or all (the scenario's [gnss] systems spelling).
        ro.use_gps = ro.use_glonass = ro.use_galileo = ro.use_beidou = o.systems == "all";
        if (o.systems != "all") {
            std::size_t a = 0;
            for (;;) {
                const std::size_t b = o.systems.find('+', a);
                const std::string w = o.systems.substr(a, b == std::string::npos ? std::string::npos : b - a);
                bool* flag = w == "gps"       ? &ro.use_gps
                             : w == "glonass" ? &ro.use_glonass
                             : w == "galileo" ? &ro.use_galileo
                             : w == "beidou"  ? &ro.use_beidou
                                              : nullptr;
                if (!flag || *flag)
                    throw UsageError("replay: --systems must be all or gps, glonass, galileo, beidou joined by '+' "
                                     "(each once), got '" +
                                     o.systems + "'");
                *flag = true;
                if (b == std::string::npos) break;
                a = b + 1;
            }
        }
    }
    ro.beidou_signal = o.beidou_signal == "b1c" ? BeidouSignal::B1C : BeidouSignal::B1I;
    if (!o.ref_ecef.empty() && !o.ref_traj.empty()) throw UsageError("replay: give --ref-ecef or --ref-traj, not both");
    if (!o.ref_ecef.empty()) {
        const Eigen::Vector3d p(o.ref_ecef[0], o.ref_ecef[1], o.ref_ecef[2]);
        if (p.norm() < 6.0e6 || p.norm() > 5.0e7)
            throw UsageError("replay: --ref-ecef must be an ECEF position in metres (|r| 6000-50000 km)");
        ro.reference = rinex::ReferenceTrajectory::fixed(p);
    } else if (!o.ref_traj.empty()) {
        ro.reference = rinex::ReferenceTrajectory::load(o.ref_traj);
    }

    // The fsw configuration: defaults, the ground receiver's options (from the files), then the user's file.
    fsw_nav_config_default(&ro.fsw);
    ro.fsw.use_gps = ro.use_gps ? 1 : 0;
    ro.fsw.use_glonass = ro.use_glonass ? 1 : 0;
    ro.fsw.use_galileo = ro.use_galileo ? 1 : 0;
    ro.fsw.use_beidou = ro.use_beidou ? 1 : 0;
    double interval = 0.0;
    bool doppler = false;
    {
        rinex::ObsReader peek(o.obs);
        interval = peek.header().interval_s;
        for (const auto& [sys, types] : peek.header().obs_types)
            for (const std::string& t : types)
                if (t == "D1" || t == "D1C" || (sys == 'E' && t == "D1X") || (sys == 'C' && (t == "D2I" || t == "D1I")))
                    doppler = true;
        if (interval <= 0.0) {
            rinex::ObsEpoch a, b;
            if (peek.next(a) && peek.next(b)) interval = gps_diff_s(b.time, a.time);
        }
    }
    if (!o.no_ground) {
        const rinex::NavData nav = rinex::read_nav_files(o.nav);
        rinex::apply_ground_options(ro.fsw, nav.header, interval, doppler);
        if (o.elev_mask_deg >= 0.0 && fsw_nav_config_set(&ro.fsw, "elev_mask_rad", o.elev_mask_deg * M_PI / 180.0) != FSW_OK)
            throw UsageError("replay: --elev-mask-deg refused by the fsw configuration table");
    }
    const bool in_process = o.lcm_url.empty() || o.lcm_url.rfind("memq://", 0) == 0;
    if (!o.fsw_config.empty()) {
        if (!in_process) throw UsageError("replay: --fsw-config is for the in-process mode; give it to fsw_node");
        char err[512];
        if (fsw_node_config_load(o.fsw_config.c_str(), &ro.fsw, err, sizeof err) != 0) throw UsageError(err);
    }

    std::unique_ptr<std::ofstream> csv;
    if (!o.out_dir.empty()) {
        ::mkdir(o.out_dir.c_str(), 0755);
        csv = std::make_unique<std::ofstream>(o.out_dir + "/replay.csv");
        if (!*csv) throw UsageError("replay: cannot write '" + o.out_dir + "/replay.csv'");
        *csv << "epoch,week,tow_s,num_obs,answered,status,problem,num_used,fix,x_m,y_m,z_m,clock_bias_m,gdop,pdop,"
                "residual_rms_m,has_ref,e_m,n_m,u_m,err_3d_m,ceres_fix,ceres_x_m,ceres_y_m,ceres_z_m,ceres_e_m,ceres_n_m,"
                "ceres_u_m,reason\n";
    }
    std::vector<rinex::ReplayEpoch> kept;  // for --compare-pos
    const auto on_epoch = [&](const rinex::ReplayEpoch& r) {
        if (!o.compare_pos.empty()) kept.push_back(r);
        if (!csv) return;
        char b[512];
        std::snprintf(b, sizeof b, "%ld,%d,%.7f,%d,%d,%d,%d,%d,%d,%.4f,%.4f,%.4f,%.4f,%.3f,%.3f,%.4f,%d,%.4f,%.4f,%.4f,%.4f\n",
                      r.epoch, r.time.week, r.time.tow_s, r.num_obs, r.answered ? 1 : 0, r.status, r.problem,
                      r.num_used, r.fix ? 1 : 0, r.pos_m.x(), r.pos_m.y(), r.pos_m.z(), r.clock_bias_m, r.gdop, r.pdop,
                      r.residual_rms_m, r.has_ref ? 1 : 0, r.enu_m.x(), r.enu_m.y(), r.enu_m.z(),
                      r.has_ref ? r.enu_m.norm() : 0.0);
        *csv << b;
        b[0] = '\0';
        std::snprintf(b, sizeof b, "%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n", r.ceres_fix ? 1 : 0, r.ceres_pos_m.x(),
                      r.ceres_pos_m.y(), r.ceres_pos_m.z(), r.ceres_enu_m.x(), r.ceres_enu_m.y(), r.ceres_enu_m.z());
        csv->seekp(-1, std::ios::cur);  // replace the newline of the first part
        *csv << ',' << b;
        // Why there is no fix (the fsw's refusal, e.g. "GDOP above limit", "residual test failed"), or "ok".
        csv->seekp(-1, std::ios::cur);
        *csv << ',' << (r.answered ? fsw_status_str(static_cast<fsw_status_t>(r.status)) : "not answered") << '\n';
    };
    // A bad --compare-pos file is refused before the replay runs.
    const rinex::SolutionFile other = o.compare_pos.empty() ? rinex::SolutionFile{} : rinex::read_solution_file(o.compare_pos);
    const rinex::ReplaySummary s = rinex::run_replay(ro, on_epoch);
    if (csv) {
        csv->close();
        if (csv->fail()) throw UsageError("replay: writing '" + o.out_dir + "/replay.csv' failed");
    }
    // The fsw settings the summary reports, read by key through the fsw's configuration table.
    const auto fsw_value = [&ro](const char* key) {
        return fsw_config_field_get(&ro.fsw, fsw_config_field_index(key, std::strlen(key)));
    };
    nlohmann::json skipped = nlohmann::json::object();
    for (const auto& [k, v] : s.obs_stats.skipped_types) skipped[k] = v;
    nlohmann::json j = {
        {"obs", o.obs},
        {"nav", o.nav},
        {"lcm", in_process ? "memq://" : o.lcm_url},
        {"epochs", s.epochs},
        {"answered", s.answered},
        {"fixes", s.fixes},
        {"full_fixes", s.full_fixes},
        {"limited_fixes", s.limited_fixes},
        {"fixes_per_epoch", s.fixes_per_epoch},
        {"observations", s.observations},
        {"gps_ephemerides", s.gps_ephemerides},
        {"glonass_ephemerides", s.glonass_ephemerides},
        {"galileo_ephemerides", s.galileo_ephemerides},
        {"beidou_ephemerides", s.beidou_ephemerides},
        {"time_offsets_published", s.time_offsets_published},
        {"time_offsets_stale", s.time_offsets_stale},
        {"systems", o.systems},
        {"beidou_signal", o.beidou_signal},
        {"ephemerides_published", s.ephemerides_published},
        {"scored", s.scored},
        {"errors", error_stats_json(s.errors)},
        {"ceres_reference",
         {{"every", o.reference_every},
          {"epochs", s.ceres_epochs},
          {"fixes", s.ceres_fixes},
          {"errors", error_stats_json(s.ceres_errors)},
          {"fsw_minus_ceres", error_stats_json(s.fsw_minus_ceres)}}},
        {"rinex",
         {{"power_failure_epochs", s.obs_stats.power_failure_epochs},
          {"event_records", s.obs_stats.event_records},
          {"cycle_slip_records", s.obs_stats.cycle_slip_records},
          {"satellites_other_systems", s.obs_stats.satellites_other_systems},
          {"values_skipped", s.obs_stats.values_skipped},
          {"skipped_types", skipped}}},
        {"fsw",
         {{"iono_enable", static_cast<int>(fsw_value("iono_enable"))},
          {"tropo_enable", static_cast<int>(fsw_value("tropo_enable"))},
          {"tropo_model", static_cast<int>(fsw_value("tropo_model"))},
          {"elev_mask_deg", fsw_value("elev_mask_rad") * 180.0 / M_PI},
          {"gdop_max", fsw_value("gdop_max")},
          {"chi2_enable", static_cast<int>(fsw_value("chi2_enable"))},
          {"chi2_z", fsw_value("chi2_z")},
          {"weight_model", static_cast<int>(fsw_value("weight_model"))},
          {"sigma_el_a_m", fsw_value("sigma_el_a_m")},
          {"sigma_el_b_m", fsw_value("sigma_el_b_m")},
          {"hot_s", fsw_value("hot_s")},
          {"max_gap_s", fsw_value("max_gap_s")},
          {"pr_jump_m", fsw_value("pr_jump_m")}}},
        {"interval_s", interval},
        {"wall_s", s.wall_s},
    };
    std::optional<rinex::Comparison> cmp;
    const rinex::SolutionFile ours = rinex::solution_from_replay(kept, o.obs);
    const CompareLabels labels{"sepnav", "other"};
    if (!o.compare_pos.empty()) {
        cmp = rinex::compare_solutions(ours, other, ro.reference);
        j["compare"] = comparison_json(*cmp, ours, other, labels);
        if (!o.out_dir.empty()) write_comparison(o.out_dir, *cmp, ours, other, labels);
    }
    if (!o.out_dir.empty()) {
        std::ofstream f(o.out_dir + "/summary.json");
        f << j.dump(2) << "\n";
        if (!f) throw UsageError("replay: cannot write '" + o.out_dir + "/summary.json'");
    }
    if (o.json) {
        std::printf("%s\n", j.dump().c_str());
    } else {
        std::printf("replay: %ld epochs, %ld fixes (%.3f per epoch: %ld full, %ld limited), %ld scored\n", s.epochs,
                    s.fixes, s.fixes_per_epoch, s.full_fixes, s.limited_fixes, s.scored);
        if (s.scored > 0)
            std::printf("error: RMS E %.3f N %.3f U %.3f m, horizontal %.3f m, 3-D %.3f m; 95%%: horizontal %.3f m, "
                        "vertical %.3f m, 3-D %.3f m\n",
                        s.errors.rms_e_m, s.errors.rms_n_m, s.errors.rms_u_m, s.errors.rms_h_m, s.errors.rms_3d_m,
                        s.errors.p95_h_m, s.errors.p95_v_m, s.errors.p95_3d_m);
        if (s.ceres_fixes > 0)
            std::printf("Ceres reference: %ld fixes of %ld epochs; error RMS 3-D %.3f m, 95%% 3-D %.3f m; fsw minus "
                        "reference RMS 3-D %.3f m\n",
                        s.ceres_fixes, s.ceres_epochs, s.ceres_errors.rms_3d_m, s.ceres_errors.p95_3d_m,
                        s.fsw_minus_ceres.rms_3d_m);
        std::printf("wall time %.3f s\n", s.wall_s);
    }
    if (cmp && !o.json) print_comparison(*cmp, ours, other, labels);
}

void setup(CLI::App& parent)
{
    auto o = std::make_shared<Options>();
    CLI::App* sub = parent.add_subcommand("replay", "Replay RINEX observation/navigation files through the fsw and score the fixes");
    sub->add_option("--obs", o->obs, "RINEX 2.10/2.11/3.0x observation file (plain or .gz)")->required();
    sub->add_option("--nav", o->nav, "RINEX navigation file (GPS, GLONASS, Galileo, BeiDou or mixed; repeatable)")->required();
    sub->add_option("--ref-ecef", o->ref_ecef, "reference position X Y Z, WGS-84 ECEF metres")
        ->expected(3)->check(finite_number());
    sub->add_option("--ref-traj", o->ref_traj, "reference trajectory CSV: week,tow_s,x_m,y_m,z_m");
    sub->add_option("--lcm", o->lcm_url, "LCM URL: memq:// (default, fsw in-process) or udpm://... (inside tools/netns_run)");
    sub->add_option("--out", o->out_dir, "write DIR/replay.csv and DIR/summary.json");
    sub->add_option("--fsw-config", o->fsw_config, "fsw configuration file (fsw_node --config format), applied last");
    sub->add_option("--beidou-signal", o->beidou_signal,
                    "BeiDou observations read from the file: b1i (C2I, or C1I in 3.02) or b1c (C1P, C1X, C1D)")
        ->check(CLI::IsMember({"b1i", "b1c"}));
    sub->add_option("--systems", o->systems,
                    "systems to replay: all (default) or any of gps, glonass, galileo, beidou joined by '+'");
    sub->add_option("--default-cn0", o->default_cn0, "C/N0 in dB-Hz for observations without S1 or SSI (default 45)")
        ->check(finite_number())->check(CLI::Range(0.0, 70.0));
    sub->add_option("--timeout", o->timeout_s, "lockstep wait per epoch, s (default 2)")
        ->check(finite_number())->check(CLI::Range(0.001, 600.0));
    sub->add_option("--elev-mask-deg", o->elev_mask_deg, "elevation mask of the ground options, deg (default 10)")
        ->check(finite_number())->check(CLI::Range(0.0, 89.0));
    sub->add_option("--reference-every", o->reference_every,
                    "the Ceres reference solution on every Nth epoch, scored like the fsw's (0: off, default)")
        ->check(CLI::NonNegativeNumber);
    sub->add_option("--compare-pos", o->compare_pos,
                    "also compare the fixes with another tool's solution file (RTKLIB .pos, CSV): DIR/compare.csv, .json");
    sub->add_flag("--no-ground-options", o->no_ground,
                  "do not apply the ground receiver's options (Klobuchar from the nav header, Saastamoinen, mask, gap)");
    sub->add_flag("--json", o->json, "print the summary as one JSON object");
    sub->callback([o] { run(*o); });
}

const bool registered = register_command("replay", &setup);

}  // namespace
}  // namespace sepnav::app

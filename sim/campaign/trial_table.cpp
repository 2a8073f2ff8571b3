#include "campaign/trial_table.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <stdexcept>

#include "environment/constants.hpp"
#include "gnss/text_fields.hpp"

namespace sepnav {

namespace {

// One column: its name, how a row writes it, and how a cell is read back into a row (false: malformed).
struct Column {
    std::string name;
    std::function<std::string(const TrialRow&)> write;
    std::function<bool(TrialRow&, const std::string&)> read;
};

bool read_double(const std::string& s, double& v)
{
    if (s.empty()) {
        v = std::nan("");
        return true;
    }
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);  // accepts "inf"
    return *end == '\0' && !std::isnan(v);
}

template <class Int>
bool read_int(const std::string& s, Int& v)
{
    if (s.empty()) return false;
    char* end = nullptr;
    errno = 0;
    const long long x = std::strtoll(s.c_str(), &end, 10);
    v = static_cast<Int>(x);
    return *end == '\0' && errno == 0 && static_cast<long long>(v) == x;
}

bool read_u64(const std::string& s, std::uint64_t& v)
{
    if (s.empty() || s[0] == '-') return false;
    char* end = nullptr;
    errno = 0;
    v = std::strtoull(s.c_str(), &end, 10);
    return *end == '\0' && errno == 0;
}

bool read_flag(const std::string& s, bool& v)
{
    v = s == "1";
    return s == "0" || s == "1";
}

std::string outcome_name(int k) { return std::string(problem_name(k / kModes)) + "_" + mode_name(k % kModes); }

// Accessors of an optional block's member: empty cells when the block is absent.
template <class Block, class T>
Column block_column(std::string name, std::optional<Block> TrialRow::*block, std::function<T&(Block&)> member,
                    std::function<std::string(const T&)> fmt, std::function<bool(const std::string&, T&)> parse)
{
    return {std::move(name),
            [=](const TrialRow& r) {
                const auto& b = r.*block;
                return b ? fmt(member(const_cast<Block&>(*b))) : std::string();
            },
            [=](TrialRow& r, const std::string& cell) {
                auto& b = r.*block;
                return !b || parse(cell, member(*b));
            }};
}

std::vector<Column> make_columns()
{
    using F = std::function<std::string(const double&)>;
    const F num = [](const double& v) { return format_number(v); };
    const std::function<bool(const std::string&, double&)> pnum = [](const std::string& s, double& v) { return read_double(s, v); };
    const std::function<std::string(const bool&)> flag = [](const bool& b) { return std::string(b ? "1" : "0"); };
    const std::function<bool(const std::string&, bool&)> pflag = [](const std::string& s, bool& b) { return read_flag(s, b); };
    const std::function<std::string(const int64_t&)> i64 = [](const int64_t& v) { return std::to_string(v); };
    const std::function<bool(const std::string&, int64_t&)> pi64 = [](const std::string& s, int64_t& v) { return read_int(s, v); };

    std::vector<Column> c;
    c.push_back({"trial", [](const TrialRow& r) { return std::to_string(r.trial); },
                 [](TrialRow& r, const std::string& s) { return read_u64(s, r.trial); }});
    c.push_back({"seed", [](const TrialRow& r) { return std::to_string(r.seed); },
                 [](TrialRow& r, const std::string& s) { return read_u64(s, r.seed); }});
    c.push_back({"scenario_fnv1a64", [](const TrialRow& r) { return r.scenario_fnv1a64; },
                 [](TrialRow& r, const std::string& s) {
                     r.scenario_fnv1a64 = s;
                     return !s.empty();
                 }});
    auto draw = [&](std::string name, std::function<double&(DrawCells&)> m) {
        c.push_back({std::move(name), [=](const TrialRow& r) { return format_number(m(const_cast<DrawCells&>(r.draw))); },
                     [=](TrialRow& r, const std::string& s) { return read_double(s, m(r.draw)); }});
    };
    draw("epoch_offset_s", [](DrawCells& d) -> double& { return d.epoch_offset_s; });
    c.push_back({"gps_week_start", [](const TrialRow& r) { return std::to_string(r.draw.gps_week_start); },
                 [](TrialRow& r, const std::string& s) { return read_int(s, r.draw.gps_week_start); }});
    draw("gps_tow_start_s", [](DrawCells& d) -> double& { return d.gps_tow_start_s; });
    draw("orbital_period_s", [](DrawCells& d) -> double& { return d.orbital_period_s; });
    draw("window_s", [](DrawCells& d) -> double& { return d.window_s; });
    const char* xyz = "xyz";
    for (int i = 0; i < 3; ++i)
        draw(std::string("stage_omega_") + xyz[i] + "_rad_s", [i](DrawCells& d) -> double& { return d.stage_omega_rad_s[static_cast<std::size_t>(i)]; });
    for (int i = 0; i < 3; ++i)
        draw(std::string("sep_error_") + xyz[i] + "_rad_s", [i](DrawCells& d) -> double& { return d.sep_error_rad_s[static_cast<std::size_t>(i)]; });
    draw("jx_kgm2", [](DrawCells& d) -> double& { return d.jx_kgm2; });
    draw("jn_kgm2", [](DrawCells& d) -> double& { return d.jn_kgm2; });
    draw("raan_rad", [](DrawCells& d) -> double& { return d.raan_rad; });
    draw("arg_latitude_rad", [](DrawCells& d) -> double& { return d.arg_latitude_rad; });
    draw("alpha0_eq1_rad", [](DrawCells& d) -> double& { return d.alpha0_eq1_rad; });
    draw("angle_of_attack0_rad", [](DrawCells& d) -> double& { return d.angle_of_attack0_rad; });
    draw("alpha_k_rad", [](DrawCells& d) -> double& { return d.alpha_k_rad; });
    draw("psi_dot_rad_s", [](DrawCells& d) -> double& { return d.psi_dot_rad_s; });
    draw("phi_dot_rad_s", [](DrawCells& d) -> double& { return d.phi_dot_rad_s; });
    for (int i = 0; i < 3; ++i)
        draw(std::string("ns_omega_") + xyz[i] + "_rad_s", [i](DrawCells& d) -> double& { return d.ns_omega_rad_s[static_cast<std::size_t>(i)]; });
    draw("alpha_max_eq10_rad", [](DrawCells& d) -> double& { return d.alpha_max_eq10_rad; });

    // Cone estimator.
    c.push_back(block_column<ConeCells, ConeAxis>(
        "cone_axis", &TrialRow::cone, [](ConeCells& b) -> ConeAxis& { return b.axis; },
        [](const ConeAxis& a) { return std::string(to_string(a)); },
        [](const std::string& s, ConeAxis& a) {
            a = s == "velocity" ? ConeAxis::Velocity : ConeAxis::Momentum;
            return s == "velocity" || s == "momentum";
        }));
    c.push_back(block_column<ConeCells, double>("cone_alpha_deg", &TrialRow::cone, [](ConeCells& b) -> double& { return b.alpha_deg; }, num, pnum));
    c.push_back(block_column<ConeCells, double>("delta_c_deg", &TrialRow::cone, [](ConeCells& b) -> double& { return b.delta_c_deg; }, num, pnum));
    for (int k = 0; k < kOutcomes; ++k)
        c.push_back(block_column<ConeCells, double>("cone_critical_" + outcome_name(k) + "_deg", &TrialRow::cone,
                                                    [k](ConeCells& b) -> double& { return b.critical_deg[static_cast<std::size_t>(k)]; }, num, pnum));
    for (int k = 0; k < kOutcomes; ++k)
        c.push_back(block_column<ConeCells, bool>("cone_" + outcome_name(k), &TrialRow::cone,
                                                  [k](ConeCells& b) -> bool& { return b.success[static_cast<std::size_t>(k)]; }, flag, pflag));

    // SIL estimator.
    c.push_back(block_column<SilCells, int64_t>("sil_epochs", &TrialRow::sil, [](SilCells& b) -> int64_t& { return b.epochs; }, i64, pi64));
    c.push_back(block_column<SilCells, int64_t>("sil_solutions", &TrialRow::sil, [](SilCells& b) -> int64_t& { return b.solutions; }, i64, pi64));
    c.push_back(block_column<SilCells, int64_t>("sil_missed_epochs", &TrialRow::sil, [](SilCells& b) -> int64_t& { return b.missed_epochs; }, i64, pi64));
    for (int k = 0; k < kOutcomes; ++k)
        c.push_back(block_column<SilCells, bool>("sil_" + outcome_name(k), &TrialRow::sil,
                                                 [k](SilCells& b) -> bool& { return b.success[static_cast<std::size_t>(k)]; }, flag, pflag));
    for (int k = 0; k < kOutcomes; ++k)
        c.push_back(block_column<SilCells, double>("sil_first_feasible_" + outcome_name(k) + "_s", &TrialRow::sil,
                                                   [k](SilCells& b) -> double& { return b.first_feasible_s[static_cast<std::size_t>(k)]; }, num, pnum));
    for (int k = 0; k < kOutcomes; ++k)
        c.push_back(block_column<SilCells, double>("sil_error_rms_" + outcome_name(k) + "_m", &TrialRow::sil,
                                                   [k](SilCells& b) -> double& { return b.error_rms_m[static_cast<std::size_t>(k)]; }, num, pnum));
    // Time to first fix (issue 14): read strictly, a time is -1 (never) or a finite number of seconds >= 0.
    const std::function<bool(const std::string&, double&)> ptime = [](const std::string& s, double& v) {
        return !s.empty() && read_double(s, v) && std::isfinite(v) && (v == -1.0 || v >= 0.0);
    };
    c.push_back(block_column<SilCells, double>("sil_first_fix_threshold_m", &TrialRow::sil,
                                               [](SilCells& b) -> double& { return b.first_fix_threshold_m; }, num,
                                               [](const std::string& s, double& v) {
                                                   // empty: no trial result (checked against the row below)
                                                   return read_double(s, v) && (std::isnan(v) || (std::isfinite(v) && v > 0.0));
                                               }));
    const char* fix_kind[2] = {"any", "full"};
    for (std::size_t k = 0; k < 2; ++k)
        c.push_back(block_column<SilCells, double>(std::string("sil_first_fix_") + fix_kind[k] + "_s", &TrialRow::sil,
                                                   [k](SilCells& b) -> double& { return b.first_fix_s[k]; }, num, ptime));
    for (std::size_t k = 0; k < 2; ++k)
        c.push_back(block_column<SilCells, double>(std::string("sil_longest_outage_") + fix_kind[k] + "_s", &TrialRow::sil,
                                                   [k](SilCells& b) -> double& { return b.longest_outage_s[k]; }, num, ptime));
    c.push_back(block_column<SilCells, double>("sil_stopped_at_s", &TrialRow::sil,
                                               [](SilCells& b) -> double& { return b.stopped_at_s; }, num, ptime));
    const std::function<std::string(const std::string&)> text = [](const std::string& v) { return v; };
    const std::function<bool(const std::string&, std::string&)> ptext = [](const std::string& s, std::string& v) {
        v = s;
        return true;
    };
    c.push_back(block_column<SilCells, bool>("sil_valid", &TrialRow::sil, [](SilCells& b) -> bool& { return b.valid; }, flag, pflag));
    c.push_back(block_column<SilCells, int64_t>("sil_answered_epochs", &TrialRow::sil, [](SilCells& b) -> int64_t& { return b.answered_epochs; }, i64, pi64));
    c.push_back(block_column<SilCells, int64_t>("sil_corrupted_epochs", &TrialRow::sil, [](SilCells& b) -> int64_t& { return b.corrupted_epochs; }, i64, pi64));
    c.push_back(block_column<SilCells, int64_t>("sil_faults_injected", &TrialRow::sil, [](SilCells& b) -> int64_t& { return b.faults_injected; }, i64, pi64));
    c.push_back(block_column<SilCells, std::string>("sil_invalid_reason", &TrialRow::sil, [](SilCells& b) -> std::string& { return b.invalid_reason; }, text, ptext));
    c.push_back(block_column<SilCells, std::string>("sil_inputs_fnv1a64", &TrialRow::sil, [](SilCells& b) -> std::string& { return b.inputs_fnv1a64; }, text, ptext));
    // The accuracy score's cells (issue 18): numbers or empty (0), as accuracy_from_cells reads them.
    const std::vector<std::string>& acc = accuracy_columns();
    for (std::size_t i = 0; i < acc.size(); ++i)
        c.push_back(block_column<SilCells, std::string>(
            acc[i], &TrialRow::sil,
            [i](SilCells& b) -> std::string& {
                if (b.accuracy.size() <= i) b.accuracy.resize(accuracy_columns().size());
                return b.accuracy[i];
            },
            text, [](const std::string& s, std::string& v) {
                double x = 0.0;
                v = s;
                return read_double(s, x);
            }));
    return c;
}

const std::vector<Column>& columns()
{
    static const std::vector<Column> c = make_columns();
    return c;
}

std::size_t index_of(const std::string& name)
{
    const auto& c = columns();
    for (std::size_t i = 0; i < c.size(); ++i)
        if (c[i].name == name) return i;
    throw std::logic_error("trial table: no column '" + name + "'");
}

}  // namespace

const std::vector<std::string>& trial_columns()
{
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const Column& c : columns()) n.push_back(c.name);
        return n;
    }();
    return names;
}

std::string format_number(double v)
{
    if (std::isnan(v)) return "";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

void fill_draw(TrialRow& row, std::uint64_t seed, const std::string& scenario_fingerprint, const TrialDraw& d)
{
    const TrialInitialState& in = d.init;
    DrawCells& c = row.draw;
    row.trial = d.trial;
    row.seed = seed;
    row.scenario_fnv1a64 = scenario_fingerprint;
    c.epoch_offset_s = d.epoch_offset_s;
    c.gps_week_start = d.t0.week;
    c.gps_tow_start_s = d.t0.tow_s;
    c.orbital_period_s = in.orbital_period_s;
    c.window_s = d.window_s;
    for (int i = 0; i < 3; ++i) {
        const auto j = static_cast<std::size_t>(i);
        c.stage_omega_rad_s[j] = in.draw.stage_omega_b[i];
        c.sep_error_rad_s[j] = in.draw.sep_error_b[i];
        c.ns_omega_rad_s[j] = in.state.omega_b[i];
    }
    c.jx_kgm2 = in.draw.ns_jx;
    c.jn_kgm2 = in.draw.ns_jn;
    c.raan_rad = in.draw.raan_rad;
    c.arg_latitude_rad = in.draw.arg_latitude_rad;
    c.alpha0_eq1_rad = in.alpha0_eq1_rad;
    c.angle_of_attack0_rad = in.angle_of_attack0_rad;
    c.alpha_k_rad = in.spin.alpha_k_rad;
    c.psi_dot_rad_s = in.spin.psi_dot_rad_s;
    c.phi_dot_rad_s = in.spin.phi_dot_rad_s;
    // alpha_max of eq. 10 only where the aerodynamic moment is restoring (a > 0), as the SIL's trial_t.
    c.alpha_max_eq10_rad = in.aero.a_coef > 0.0 ? in.aero.alpha_max() : std::nan("");
}

void fill_cone(TrialRow& row, const ConeOutcome& c)
{
    ConeCells b;
    b.axis = c.axis;
    b.alpha_deg = c.alpha_rad * constants::kRadToDeg;
    b.delta_c_deg = c.delta_c_rad * constants::kRadToDeg;
    for (std::size_t k = 0; k < static_cast<std::size_t>(kOutcomes); ++k) {
        b.critical_deg[k] = c.critical_half_angle_rad[k] * constants::kRadToDeg;
        b.success[k] = c.success[k];
    }
    row.cone = b;
}

void fill_sil(TrialRow& row, const trial_result_t& r, const LoopAccount& loop, const std::string& inputs_fnv1a64,
              double stopped_at_s)
{
    SilCells b;
    b.valid = loop.valid();
    b.answered_epochs = loop.answered;
    b.corrupted_epochs = loop.corrupted;
    b.faults_injected = loop.faults.total();
    b.invalid_reason = loop.invalid_reason();
    b.inputs_fnv1a64 = inputs_fnv1a64;
    b.epochs = r.epochs;
    b.solutions = r.solutions;
    b.missed_epochs = r.missed_epochs;
    for (std::size_t k = 0; k < static_cast<std::size_t>(kOutcomes); ++k) {
        b.success[k] = r.success[k];
        b.first_feasible_s[k] = r.first_feasible_s[k];
        b.error_rms_m[k] = r.error_rms_m[k];
    }
    // Without the assessor's result (lost or harmed: an invalid trial) there is no time to first fix: never, and no
    // threshold (an empty cell), rather than the zeros of an empty result, which would read as a fix at separation.
    b.first_fix_threshold_m = loop.have_result ? r.first_fix_threshold_m : std::nan("");
    for (std::size_t k = 0; k < 2; ++k) {
        b.first_fix_s[k] = loop.have_result ? r.first_fix_s[k] : -1.0;
        b.longest_outage_s[k] = loop.have_result ? r.longest_outage_s[k] : -1.0;
    }
    b.stopped_at_s = stopped_at_s;
    b.accuracy = accuracy_cells(load_accuracy(r));
    row.sil = b;
}

AccuracyCoverage accuracy_of_row(const TrialRow& row)
{
    return row.sil ? accuracy_from_cells(row.sil->accuracy) : AccuracyCoverage{};
}

std::string csv_header()
{
    std::string s;
    for (const auto& c : trial_columns()) s += (s.empty() ? "" : ",") + c;
    return s;
}

std::string csv_line(const TrialRow& row)
{
    std::string s;
    bool first = true;
    for (const Column& c : columns()) {
        if (!first) s += ',';
        s += c.write(row);
        first = false;
    }
    return s;
}

bool parse_trial_row(const std::string& line, TrialRow& row, std::string* why)
{
    const auto cells = split_csv(line);
    const auto& cols = columns();
    if (cells.size() != cols.size()) {
        if (why) *why = std::to_string(cells.size()) + " cells, expected " + std::to_string(cols.size());
        return false;
    }
    row = TrialRow{};
    // An estimator's block is there when its first outcome is.
    if (!cells[index_of("cone_limited_hot")].empty()) row.cone.emplace();
    if (!cells[index_of("sil_limited_hot")].empty()) row.sil.emplace();
    for (std::size_t i = 0; i < cols.size(); ++i) {
        if (!cols[i].read(row, cells[i])) {
            if (why) *why = "column '" + cols[i].name + "' value '" + cells[i].substr(0, 40) + "' is malformed";
            return false;
        }
    }
    // The time to first fix's cells against each other: an outage exactly when a fix; a full fix is a fix.
    if (row.sil) {
        const SilCells& b = *row.sil;
        if (std::isnan(b.first_fix_threshold_m) &&
            (b.valid || b.first_fix_s[0] != -1.0 || b.first_fix_s[1] != -1.0)) {
            if (why)
                *why = "sil_first_fix_threshold_m is empty (no trial result) in a row that is valid or has a first fix";
            return false;
        }
        const char* kind[2] = {"any", "full"};
        for (std::size_t k = 0; k < 2; ++k)
            if ((b.first_fix_s[k] < 0.0) != (b.longest_outage_s[k] < 0.0)) {
                if (why)
                    *why = std::string("sil_first_fix_") + kind[k] + "_s " + format_number(b.first_fix_s[k]) +
                           " and sil_longest_outage_" + kind[k] + "_s " + format_number(b.longest_outage_s[k]) +
                           " disagree (-1 in both or in neither)";
                return false;
            }
        if (b.first_fix_s[1] >= 0.0 && !(b.first_fix_s[0] >= 0.0 && b.first_fix_s[0] <= b.first_fix_s[1])) {
            if (why)
                *why = "sil_first_fix_full_s " + format_number(b.first_fix_s[1]) + " is before sil_first_fix_any_s " +
                       format_number(b.first_fix_s[0]) + " (a full fix is a fix of either problem)";
            return false;
        }
    }
    return true;
}

TrialCsv read_trial_csv(const std::string& path)
{
    TrialCsv out;
    std::ifstream f(path);
    if (!f) return out;
    std::string line;
    if (!std::getline(f, line)) return out;
    const auto head = split_csv(line);
    const auto& cols = trial_columns();
    for (std::size_t i = 0; i < std::max(head.size(), cols.size()); ++i) {
        const std::string got = i < head.size() ? head[i] : "(missing)";
        const std::string want = i < cols.size() ? cols[i] : "(none)";
        if (got != want)
            throw std::runtime_error(path + ":1: column " + std::to_string(i + 1) + " is '" + got + "', expected '" +
                                     want + "' (trials.csv of another SepNav version; use another --out)");
    }
    std::size_t n = 1;
    while (std::getline(f, line)) {
        ++n;
        if (line.empty()) continue;
        TrialRow row;
        std::string why;
        if (!parse_trial_row(line, row, &why)) {
            out.dropped.push_back({n, why});
            continue;
        }
        out.rows[row.trial] = std::move(row);
    }
    return out;
}

}  // namespace sepnav

#include "campaign/estimator_summary.hpp"

#include <map>
#include <set>

#include "campaign/first_fix_summary.hpp"
#include "campaign/wilson.hpp"
#include "environment/constants.hpp"

namespace sepnav {

nlohmann::json probability_block(const std::array<std::uint64_t, kOutcomes>& k, std::uint64_t n, nlohmann::json* ci)
{
    nlohmann::json p;
    for (int i = 0; i < kOutcomes; ++i) {
        const char* pr = problem_name(i / kModes);
        const char* mo = mode_name(i % kModes);
        const std::uint64_t ki = k[static_cast<std::size_t>(i)];
        p[pr][mo] = n ? static_cast<double>(ki) / static_cast<double>(n) : 0.0;
        const Interval w = wilson_interval(ki, n);
        (*ci)[pr][mo] = {w.lo, w.hi};
    }
    return p;
}

nlohmann::json cone_summary(const ConeEstimator& cone, const CampaignConfig& cc, const std::vector<const TrialRow*>& rows,
                            std::string* table_csv)
{
    std::array<std::uint64_t, kOutcomes> k{};
    std::vector<std::array<double, kOutcomes>> critical;
    std::vector<double> delta_c;
    for (const TrialRow* r : rows) {
        const ConeCells& c = *r->cone;
        std::array<double, kOutcomes> crit{};
        for (std::size_t i = 0; i < static_cast<std::size_t>(kOutcomes); ++i) {
            if (c.success[i]) ++k[i];
            crit[i] = c.critical_deg[i] * constants::kDegToRad;
        }
        critical.push_back(crit);
        delta_c.push_back(c.delta_c_deg * constants::kDegToRad);
    }
    nlohmann::json ci;
    nlohmann::json p = probability_block(k, rows.size(), &ci);
    nlohmann::json s = {{"probabilities", p}, {"ci95", ci}, {"trials_valid", rows.size()}, {"trials_invalid", 0}};
    const ConeEstimator::TotalProbability total = cone.total_probability(critical, delta_c);
    nlohmann::json tp;
    for (int i = 0; i < kOutcomes; ++i) tp[problem_name(i / kModes)][mode_name(i % kModes)] = total.p[static_cast<std::size_t>(i)];
    s["total_probability"] = tp;
    s["delta_c_law"] = total.analytic ? "eq. 6 (analytic alpha_k law, nominal inertia)" : "empirical alpha_max of the trials";
    s["axis"] = to_string(cone.axis());
    s["antenna_limit_deg"] = cone.antenna_limit_rad() * constants::kRadToDeg;
    s["step_s"] = cc.cone_step_s;
    s["table"] = "cone_table.csv";
    if (table_csv) *table_csv = total.table_csv;
    return s;
}

nlohmann::json sil_summary(const std::vector<const TrialRow*>& rows, std::string* first_fix_cdf_csv)
{
    std::array<std::uint64_t, kOutcomes> k{};
    std::uint64_t valid = 0;
    std::map<std::string, std::uint64_t> reasons;
    AccuracyCoverage accuracy;  // the stated accuracy's score over the valid trials (issue 18)
    std::vector<const SilCells*> valid_cells;  // the time to first fix over the valid trials (issue 14)
    for (const TrialRow* r : rows) {
        const SilCells& c = *r->sil;
        if (!c.valid) {
            // Each reason once per trial, without its numbers: "3 epochs missed (first 10)" counts as "epochs missed".
            std::set<std::string> kinds;
            std::size_t a = 0;
            while (a < c.invalid_reason.size()) {
                std::size_t b = c.invalid_reason.find("; ", a);
                if (b == std::string::npos) b = c.invalid_reason.size();
                std::string part = c.invalid_reason.substr(a, b - a);
                a = b + 2;
                const std::size_t paren = part.find(" (");
                if (paren != std::string::npos) part.resize(paren);
                const std::size_t colon = part.find(':');
                if (colon != std::string::npos) part.resize(colon);
                const std::size_t digits = part.find_first_not_of("0123456789");
                if (digits > 0 && digits != std::string::npos && part[digits] == ' ') part.erase(0, digits + 1);
                kinds.insert(part);
            }
            for (const std::string& kind : kinds) ++reasons[kind];
            continue;
        }
        ++valid;
        valid_cells.push_back(&c);
        accuracy.merge(accuracy_of_row(*r));
        for (std::size_t i = 0; i < static_cast<std::size_t>(kOutcomes); ++i)
            if (c.success[i]) ++k[i];
    }
    nlohmann::json s;
    if (valid > 0) {
        nlohmann::json ci;
        s["probabilities"] = probability_block(k, valid, &ci);
        s["ci95"] = ci;
    } else {
        s["probabilities"] = nullptr;
        s["ci95"] = nullptr;
    }
    s["trials_valid"] = valid;
    s["trials_invalid"] = rows.size() - valid;
    s["invalid_reasons"] = nlohmann::json::object();
    for (const auto& [why, n] : reasons) s["invalid_reasons"][why] = n;
    s["accuracy"] = accuracy_to_json(accuracy);
    s["first_fix"] = first_fix_summary(valid_cells, first_fix_cdf_csv);
    // The early stop (issue 15.2): how many trials ended once decided, and which of their fields then cover only
    // the epochs run (the flags, first-feasible times and first fixes are those of the whole window).
    std::uint64_t stopped = 0;
    double epochs_run = 0.0;
    for (const TrialRow* r : rows) {
        if (r->sil->stopped_at_s >= 0.0) ++stopped;
        epochs_run += static_cast<double>(r->sil->epochs);
    }
    nlohmann::json es;
    es["trials_stopped"] = stopped;
    es["epochs_run"] = epochs_run;
    es["partial_fields_when_stopped"] = {"sil_epochs", "sil_solutions", "sil_error_rms_*", "sil_longest_outage_*",
                                         "sil_acc_*", "sil_limited_*", "accuracy", "first_fix.longest_outage_*"};
    s["early_stop"] = es;
    return s;
}

}  // namespace sepnav

#include "campaign/campaign_config.hpp"

#include <stdexcept>

#include "campaign/cone_estimator.hpp"
#include "io/physics_keys.hpp"
#include "sil/sil_config.hpp"

namespace sepnav {

namespace {
// The most visibility samples of one cone-estimator trial ([sil] duration_s / [campaign] cone_step_s; one orbit of
// the highest orbit allowed at the smallest step is 4.5e5): about 55 satellites x 4 bytes each.
constexpr double kMaxConeSamples = 2e6;
}  // namespace

const char* to_string(ConeAxis a)
{
    switch (a) {
    case ConeAxis::Momentum: return "momentum";
    case ConeAxis::Velocity: return "velocity";
    case ConeAxis::Auto: break;
    }
    return "auto";
}

void register_campaign_keys(io::ScenarioSchema& s)
{
    using namespace io;
    const CampaignConfig d{};
    s.add_section("campaign", "Monte Carlo campaign: estimators and the cone estimator's sampling (docs/campaign.md)");
    s.add_key("campaign", string_key("estimator", d.estimator, {"cone", "sil", "both"},
                                     "cone (the paper's visibility-cone method), sil (the fsw through the SIL), both"));
    s.add_key("campaign", string_key("cone_axis", "auto", {"auto", "momentum", "velocity"},
                                     "axis of the visibility cone: angular momentum (spin), velocity (aero); auto: "
                                     "velocity when static_stability > 0 and aero_model is not none"));
    // Steps bounded below by what the estimator can hold: one float per satellite and sample of the window.
    s.add_key("campaign", float_key("cone_step_s", d.cone_step_s, 0.1, 30.0,
                                    "cone estimator visibility sampling, s; at most " +
                                        format_value(kMaxConeSamples) + " samples per trial window"));
    s.add_key("campaign", float_key("cone_node_step_s", d.cone_node_step_s, 1.0, 600.0,
                                    "receiver state nodes for Hermite interpolation, s"));
    s.add_key("campaign", float_key("cone_sat_node_step_s", d.cone_sat_node_step_s, 1.0, 1800.0,
                                    "navigation satellite state nodes for Hermite interpolation, s"));
    s.add_key("campaign", float_key("delta_c_grid_step_deg", d.delta_c_grid_step_deg, 0.01, 45.0,
                                    "grid step of the P(A | delta_c) table, deg"));
    s.add_key("campaign", int_key("sil_reference_every", d.sil_reference_every, 0, 1000000,
                                  "SIL estimator: the assessor's Ceres reference solution on every Nth epoch (0: off)"));
    s.add_key("campaign", bool_key("sil_early_stop", d.sil_early_stop,
                                   "SIL estimator: end a trial once its six success flags, first-feasible times and "
                                   "first fixes are decided (the feasible fractions, error statistics, longest outage "
                                   "and accuracy counts then cover the epochs run); false (or campaign --full-window): "
                                   "every trial runs its whole window"));
    s.add_key("campaign", float_key("hot_s", d.hot_s, 0.0, 3600.0, "continuity of the hot mode, s", true));
    s.add_key("campaign", float_key("warm_s", d.warm_s, 0.0, 3600.0, "continuity of the warm mode, s", true));
    s.add_key("campaign", float_key("cold_s", d.cold_s, 0.0, 3600.0, "continuity of the cold mode, s", true));
    // The keys against each other and the cone estimator's own set-up, as `campaign` runs them before it touches
    // the output folder (io::ScenarioSchema::add_check).
    s.add_check([](const io::Scenario& sc) {
        const CampaignConfig c = campaign_config_from(sc);
        try {
            (void)ConeEstimator(io::trial_config_from(sc), sil_config_from(sc), c);
        } catch (const std::invalid_argument& e) {
            sc.raise_at("campaign", "cone_axis", e.what());
        }
    });
}

io::ScenarioSchema campaign_schema()
{
    io::ScenarioSchema s = sil_schema();
    register_campaign_keys(s);
    return s;
}

CampaignConfig campaign_config_from(const io::Scenario& sc)
{
    CampaignConfig c;
    c.estimator = sc.get_string("campaign", "estimator");
    const std::string axis = sc.get_string("campaign", "cone_axis");
    c.cone_axis = axis == "momentum" ? ConeAxis::Momentum : axis == "velocity" ? ConeAxis::Velocity : ConeAxis::Auto;
    c.cone_step_s = sc.get_float("campaign", "cone_step_s");
    c.cone_node_step_s = sc.get_float("campaign", "cone_node_step_s");
    c.cone_sat_node_step_s = sc.get_float("campaign", "cone_sat_node_step_s");
    c.delta_c_grid_step_deg = sc.get_float("campaign", "delta_c_grid_step_deg");
    c.sil_early_stop = sc.get_bool("campaign", "sil_early_stop");
    c.sil_reference_every = static_cast<int>(sc.get_int("campaign", "sil_reference_every"));
    c.hot_s = sc.get_float("campaign", "hot_s");
    c.warm_s = sc.get_float("campaign", "warm_s");
    c.cold_s = sc.get_float("campaign", "cold_s");
    c.modes_given = sc.is_set("campaign", "hot_s") || sc.is_set("campaign", "warm_s") || sc.is_set("campaign", "cold_s");
    if (!(c.hot_s <= c.warm_s && c.warm_s <= c.cold_s)) {
        // At the key the file gave among the pair out of order, with all three values.
        const bool first = !(c.hot_s <= c.warm_s);
        const char* a = first ? "hot_s" : "warm_s";
        const char* b = first ? "warm_s" : "cold_s";
        sc.raise_at("campaign", sc.is_set("campaign", a) ? a : b,
                    "modes must satisfy hot_s <= warm_s <= cold_s (hot_s = " + io::format_value(c.hot_s) +
                        ", warm_s = " + io::format_value(c.warm_s) + ", cold_s = " + io::format_value(c.cold_s) + ")");
    }
    if (c.cone_step_s > c.hot_s) sc.raise_at("campaign", "cone_step_s", "must not exceed hot_s");
    const double window_s = sc.get_float("sil", "duration_s");
    if (window_s / c.cone_step_s > kMaxConeSamples)
        sc.raise_at("campaign", "cone_step_s", "[sil] duration_s = " + io::format_value(window_s) + " at cone_step_s = " +
                                                   io::format_value(c.cone_step_s) + " is more than " +
                                                   io::format_value(kMaxConeSamples) + " samples");
    return c;
}

}  // namespace sepnav

#include "campaign/campaign_config.hpp"

#include "sil/sil_config.hpp"

namespace sepnav {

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
    s.add_key("campaign", float_key("cone_step_s", d.cone_step_s, 0.0, 30.0, "cone estimator visibility sampling, s", true));
    s.add_key("campaign", float_key("cone_node_step_s", d.cone_node_step_s, 0.0, 600.0,
                                    "receiver state nodes for Hermite interpolation, s", true));
    s.add_key("campaign", float_key("cone_sat_node_step_s", d.cone_sat_node_step_s, 0.0, 1800.0,
                                    "navigation satellite state nodes for Hermite interpolation, s", true));
    s.add_key("campaign", float_key("delta_c_grid_step_deg", d.delta_c_grid_step_deg, 0.0, 45.0,
                                    "grid step of the P(A | delta_c) table, deg", true));
    s.add_key("campaign", int_key("sil_reference_every", d.sil_reference_every, 0, 1000000,
                                  "SIL estimator: the assessor's Ceres reference solution on every Nth epoch (0: off)"));
    s.add_key("campaign", float_key("hot_s", d.hot_s, 0.0, 3600.0, "continuity of the hot mode, s", true));
    s.add_key("campaign", float_key("warm_s", d.warm_s, 0.0, 3600.0, "continuity of the warm mode, s", true));
    s.add_key("campaign", float_key("cold_s", d.cold_s, 0.0, 3600.0, "continuity of the cold mode, s", true));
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
    c.sil_reference_every = static_cast<int>(sc.get_int("campaign", "sil_reference_every"));
    c.hot_s = sc.get_float("campaign", "hot_s");
    c.warm_s = sc.get_float("campaign", "warm_s");
    c.cold_s = sc.get_float("campaign", "cold_s");
    c.modes_given = sc.is_set("campaign", "hot_s") || sc.is_set("campaign", "warm_s") || sc.is_set("campaign", "cold_s");
    if (!(c.hot_s <= c.warm_s && c.warm_s <= c.cold_s))
        sc.raise_at("campaign", "warm_s", "modes must satisfy hot_s <= warm_s <= cold_s");
    if (c.cone_step_s > c.hot_s) sc.raise_at("campaign", "cone_step_s", "must not exceed hot_s");
    return c;
}

}  // namespace sepnav

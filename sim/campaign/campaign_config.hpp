// The [campaign] scenario section (estimators and the cone estimator's sampling) and the schema of everything a
// campaign scenario may contain: the physics sections, the SIL's ([gnss], [antenna], [receiver], [sil]) and this.
#pragma once

#include <string>

#include "io/scenario.hpp"
#include "io/scenario_schema.hpp"

namespace sepnav {

enum class ConeAxis { Auto, Momentum, Velocity };

struct CampaignConfig {
    std::string estimator = "cone";   // cone | sil | both
    ConeAxis cone_axis = ConeAxis::Auto;
    double cone_step_s = 2.0;         // visibility sampling of the cone estimator (1 s gives the same outcomes: docs)
    double cone_node_step_s = 60.0;   // receiver states are Hermite-interpolated between these nodes
    double cone_sat_node_step_s = 300.0;  // the navigation satellites' states, likewise
    double delta_c_grid_step_deg = 1.0;  // grid of the P(A | delta_c) table
    double hot_s = 30.0, warm_s = 90.0, cold_s = 180.0;  // paper: "hot", "warm", "cold" continuity
    // The assessor's Ceres cross-check on every Nth epoch of a SIL trial (0: off, the default: trials.csv keeps
    // only the fsw's outcomes, and the reference costs as much as the fsw; `sepnav sil` runs it every 30th).
    int sil_reference_every = 0;
    // The SIL estimator's early stop (issue 15.2): a trial ends once its six success flags, first-feasible times
    // and first fixes are decided (Assessor::decided); false runs every trial's whole window.
    bool sil_early_stop = true;
    bool modes_given = false;  // the scenario set one of them: the SIL's fsw then uses the same thresholds
};

void register_campaign_keys(io::ScenarioSchema& schema);
io::ScenarioSchema campaign_schema();
CampaignConfig campaign_config_from(const io::Scenario& sc);
const char* to_string(ConeAxis a);

}  // namespace sepnav
